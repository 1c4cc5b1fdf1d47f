// Stitching across feature edges (paper appendix E) on hand-made cut meshes whose two sides carry
// different refinements, and the whole feature-aligned pipeline on the cube.

#include <CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h>
#include <CGAL/Penner_parameterization/features/Feature_cut_mesh.h>
#include <CGAL/Penner_parameterization/layout/stitch_feature_edges.h>
#include <CGAL/Penner_parameterization/validation/validate_parameterization.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <vector>

namespace {

namespace PP = CGAL::Penner_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Uv = CGAL::Epick::Point_2;

// Two triangles A B C (above) and B A D (below) in the plane z = 0, sharing the feature edge A B.
Mesh kite()
{
  Mesh m;
  const auto a = m.add_vertex(Point(0, 0, 0)), b = m.add_vertex(Point(1, 0, 0)), c = m.add_vertex(Point(0.4, 1, 0)),
             d = m.add_vertex(Point(0.7, -0.8, 0));
  m.add_face(a, b, c);
  m.add_face(b, a, d);
  auto feature = PP::edge_is_feature_map(m);
  for (auto e : m.edges()) put(feature, e, !m.is_border(e));
  return m;
}

// A refined cut mesh as the layout would give it: on the feature side of each cut face, points at the
// parameters `inserted[face]` (from the side's source in the face's orientation), faces fanned from
// the opposite corner, uv = (x, y), the refined-mesh properties indexed by the cut mesh.
Mesh refine_cut_mesh(const Mesh& input, const PP::Feature_cut_mesh<Point>& cut, const std::map<std::size_t, std::vector<double>>& inserted)
{
  Mesh r;
  const Mesh& c = cut.mesh;
  auto input_vertex = PP::vertex_input_vertex_map(r);
  auto input_edge = PP::edge_input_edge_map(r);
  auto input_face = PP::face_input_face_map(r);
  auto uv = PP::halfedge_uv_map(r);
  const auto ancestor = cut.edge_ancestor_map();
  std::map<std::size_t, Mesh::Vertex_index> copy;
  for (auto v : c.vertices()) {
    copy[std::size_t(v)] = r.add_vertex(c.point(v));
    put(input_vertex, copy[std::size_t(v)], std::size_t(v));
  }
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> edge_label; // refined vertex pair -> cut edge
  for (auto f : c.faces()) {
    Mesh::Halfedge_index side = c.halfedge(f);
    for (auto h : CGAL::halfedges_around_face(c.halfedge(f), c))
      if (!input.is_border(get(ancestor, c.edge(h))) && c.is_border(c.opposite(h))) side = h;
    const auto x = copy[std::size_t(c.source(side))], y = copy[std::size_t(c.target(side))];
    const auto q = copy[std::size_t(c.target(c.next(side)))];
    std::vector<Mesh::Vertex_index> chain{x};
    const auto it = inserted.find(std::size_t(f));
    if (it != inserted.end())
      for (double s : it->second) {
        const Point p = CGAL::barycenter(c.point(c.source(side)), 1 - s, c.point(c.target(side)), s);
        chain.push_back(r.add_vertex(p));
      }
    chain.push_back(y);
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
      const auto g = r.add_face(chain[i], chain[i + 1], q);
      EXPECT_NE(g, Mesh::null_face());
      put(input_face, g, std::size_t(f));
      edge_label[{std::size_t(chain[i]), std::size_t(chain[i + 1])}] = std::size_t(c.edge(side));
    }
    edge_label[{std::size_t(y), std::size_t(q)}] = std::size_t(c.edge(c.next(side)));
    edge_label[{std::size_t(q), std::size_t(x)}] = std::size_t(c.edge(c.prev(side)));
  }
  for (auto h : r.halfedges()) {
    if (r.is_border(h)) continue;
    const Point& p = r.point(r.target(h));
    put(uv, h, Uv(p.x(), p.y()));
    const auto label = edge_label.find({std::size_t(r.source(h)), std::size_t(r.target(h))});
    if (label != edge_label.end()) put(input_edge, r.edge(h), label->second);
  }
  return r;
}

struct Stitch_case
{
  const char* name;
  // increasing parameters from A (above) and from B (below: its side runs B -> A)
  std::vector<double> above, below;
  std::size_t insertions, merged;
};

} // namespace

TEST(LayoutStitching, TwoSidesWithDifferentRefinementsBecomeOneManifoldMesh)
{
  const Stitch_case cases[] = {{"interleaved", {0.3, 0.6}, {1 - 0.45}, 3, 0},
                               {"equal parameters", {0.5, 0.8}, {0.2, 0.5}, 0, 2},
                               {"one side empty", {0.25, 0.5, 0.75}, {}, 3, 0},
                               {"both empty", {}, {}, 0, 0}};
  for (const Stitch_case& k : cases) {
    Mesh input = kite();
    const PP::Feature_cut_mesh<Point> cut = PP::build_feature_cut_mesh(input);
    ASSERT_EQ(cut.number_of_components, 2u);
    const Mesh charts = refine_cut_mesh(input, cut, {{0, k.above}, {1, k.below}});
    Mesh stitched;
    const PP::Stitching_report report = PP::stitch_feature_edges(input, cut, charts, stitched);
    EXPECT_EQ(report.stitched_edges, 1u) << k.name;
    EXPECT_EQ(report.insertions, k.insertions) << k.name;
    EXPECT_EQ(report.merged_points, k.merged) << k.name;
    EXPECT_TRUE(stitched.is_valid(false)) << k.name;
    EXPECT_TRUE(CGAL::is_triangle_mesh(stitched)) << k.name;
    // one mesh: the feature edge is interior; the border is the kite's four edges and their pieces
    std::size_t border_edges = 0;
    for (auto e : stitched.edges()) border_edges += stitched.is_border(e) ? 1 : 0;
    EXPECT_EQ(border_edges, 4u) << k.name;
    // every input vertex once
    const auto input_vertex = PP::vertex_input_vertex_map(stitched);
    std::multiset<std::size_t> seen;
    for (auto v : stitched.vertices())
      if (get(input_vertex, v) != PP::Refined_mesh_property_names::no_index) seen.insert(get(input_vertex, v));
    EXPECT_EQ(seen, (std::multiset<std::size_t>{0, 1, 2, 3})) << k.name;
    const std::size_t feature_points = k.above.size() + k.below.size() - k.merged;
    EXPECT_EQ(stitched.number_of_vertices(), 4 + feature_points) << k.name;
    // every input face keeps its 3D area
    const auto input_face = PP::face_input_face_map(stitched);
    std::map<std::size_t, double> area;
    for (auto f : stitched.faces()) area[get(input_face, f)] += CGAL::Polygon_mesh_processing::face_area(f, stitched);
    for (auto f : input.faces()) {
      const double expected = CGAL::Polygon_mesh_processing::face_area(f, input);
      EXPECT_NEAR(area[std::size_t(f)], expected, 1e-12 * expected) << k.name << " face " << std::size_t(f);
    }
    // the points of the stitched edge lie on the 3D edge and the map is continuous across it
    for (auto v : stitched.vertices()) {
      if (get(input_vertex, v) == PP::Refined_mesh_property_names::no_index) {
        EXPECT_EQ(stitched.point(v).y(), 0.) << k.name;
      }
    }
    PP::Validation_options<Point> options;
    options.is_feature_edge = PP::feature_edge_predicate(stitched);
    const PP::Parameterization_validation check = PP::validate_parameterization(stitched, PP::halfedge_uv_map(stitched), options);
    EXPECT_EQ(check.inverted, 0u) << k.name;
    EXPECT_EQ(check.degenerate, 0u) << k.name;
    EXPECT_LE(check.max_seam_angle_error, 1e-12) << k.name;
    EXPECT_LE(check.max_seam_length_error, 1e-12) << k.name;
    EXPECT_EQ(check.max_feature_alignment_error, 0.) << k.name << ": the feature edge is the u axis";
  }
}

TEST(LayoutStitching, ABrokenSideIsAnErrorNamingTheEdge)
{
  Mesh input = kite();
  const PP::Feature_cut_mesh<Point> cut = PP::build_feature_cut_mesh(input);
  Mesh charts = refine_cut_mesh(input, cut, {{0, {0.5}}, {1, {}}});
  // the inserted point claims to be an input vertex: the side passes through a vertex
  auto input_vertex = PP::vertex_input_vertex_map(charts);
  for (auto v : charts.vertices())
    if (get(input_vertex, v) == PP::Refined_mesh_property_names::no_index) put(input_vertex, v, std::size_t(0));
  Mesh stitched;
  try {
    PP::stitch_feature_edges(input, cut, charts, stitched);
    ADD_FAILURE() << "no error";
  } catch (const PP::Stitching_error& e) {
    const auto feature = PP::edge_is_feature_map(input);
    std::size_t expected = 0;
    for (auto ed : input.edges())
      if (get(feature, ed)) expected = std::size_t(ed);
    EXPECT_EQ(e.input_edge, expected);
    EXPECT_NE(std::string(e.what()).find("input edge " + std::to_string(expected)), std::string::npos) << e.what();
  }
  EXPECT_TRUE(stitched.is_empty());
}

TEST(FeatureAlignedParameterization, CubeFacesAreEqualSquaresWithEveryEdgeOnAnIsoLine)
{
  Mesh cube;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(CGAL::data_file_path("meshes/cube.off"), cube));
  Mesh refined;
  const auto r = PP::compute_feature_aligned_parameterization(cube, refined);
  ASSERT_TRUE(r.ok()) << r.message;
  const PP::Parameterization_validation& v = r.validation;
  EXPECT_EQ(v.inverted + v.degenerate, 0u);
  EXPECT_LE(v.max_seam_angle_error, 1e-10);
  EXPECT_LE(v.max_seam_length_error, 1e-10);
  EXPECT_LE(v.max_cone_error, 1e-10);
  EXPECT_EQ(v.hard_feature_edges + v.soft_feature_edges, 12u);
  EXPECT_EQ(v.soft_misaligned, 0u);
  EXPECT_LE(v.max_hard_alignment_error, 1e-10);
  EXPECT_LE(v.max_soft_alignment_error, 1e-10);
  // every cube edge has one uv length s on both sides, and every input triangle the uv area s^2 / 2:
  // its two legs are cube edges, axis-aligned and of length s, hence perpendicular, so each square
  // face of the cube is an s x s square in uv
  const auto uv = PP::halfedge_uv_map(refined);
  const auto input_edge = PP::edge_input_edge_map(refined);
  const auto input_face = PP::face_input_face_map(refined);
  const auto feature = PP::edge_is_feature_map(refined);
  std::map<std::pair<std::size_t, std::size_t>, double> side_length; // (input edge, input face)
  std::map<std::size_t, double> face_area;
  for (auto f : refined.faces()) {
    const auto h0 = refined.halfedge(f), h1 = refined.next(h0), h2 = refined.next(h1);
    const Uv a = get(uv, h0), b = get(uv, h1), c = get(uv, h2);
    face_area[get(input_face, f)] += 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
    for (auto h : {h0, h1, h2})
      if (get(feature, refined.edge(h)))
        side_length[{get(input_edge, refined.edge(h)), get(input_face, f)}] +=
          std::sqrt(CGAL::squared_distance(get(uv, refined.prev(h)), get(uv, h)));
  }
  ASSERT_EQ(side_length.size(), 24u) << "12 edges, two sides each";
  const double s = side_length.begin()->second;
  for (const auto& entry : side_length) EXPECT_NEAR(entry.second, s, 1e-10 * s);
  ASSERT_EQ(face_area.size(), 12u);
  for (const auto& entry : face_area) EXPECT_NEAR(entry.second, s * s / 2, 1e-10 * s * s) << "input face " << entry.first;
}

TEST(LayoutAlignment, EveryChartIsRotatedUntilItsHardSideIsExactlyOnAnIsoLine)
{
  Mesh input = kite();
  auto hard = PP::edge_is_hard_map(input);
  for (auto e : input.edges()) put(hard, e, !input.is_border(e));
  const PP::Feature_cut_mesh<Point> cut = PP::build_feature_cut_mesh(input);
  Mesh charts = refine_cut_mesh(input, cut, {{0, {0.3, 0.7}}, {1, {0.5}}});
  // each chart turned by its own angle, as an independent layout would place it
  auto uv = PP::halfedge_uv_map(charts);
  const auto input_face = PP::face_input_face_map(charts);
  for (auto f : charts.faces()) {
    const double angle = get(input_face, f) == 0 ? 0.3 : -1.2;
    for (auto h : CGAL::halfedges_around_face(charts.halfedge(f), charts)) {
      const Uv p = get(uv, h);
      put(uv, h, Uv(std::cos(angle) * p.x() - std::sin(angle) * p.y() + 5, std::sin(angle) * p.x() + std::cos(angle) * p.y()));
    }
  }
  const PP::Chart_alignment_report report = PP::align_to_hard_features(input, cut, charts);
  EXPECT_EQ(report.charts, 2u);
  EXPECT_EQ(report.charts_with_hard, 2u);
  EXPECT_EQ(report.rotated, 2u);
  EXPECT_NEAR(report.max_rotation, CGAL_PI / 2 - 1.2, 1e-12) << "each chart turns to its nearest axis";
  EXPECT_EQ(report.snapped_lines, 2u);
  EXPECT_EQ(report.unsnapped_lines, 0u);
  // the feature side of each chart: one exact constant coordinate, and the charts are still rigid copies
  const auto input_edge = PP::edge_input_edge_map(charts);
  const auto ancestor = cut.edge_ancestor_map();
  std::size_t sides = 0;
  for (auto f : charts.faces()) {
    for (auto h : CGAL::halfedges_around_face(charts.halfedge(f), charts)) {
      const std::size_t c = get(input_edge, charts.edge(h));
      if (c == PP::Refined_mesh_property_names::no_index || input.is_border(get(ancestor, Mesh::Edge_index(Mesh::size_type(c)))))
        continue;
      ++sides;
      const Uv a = get(uv, charts.prev(h)), b = get(uv, h);
      EXPECT_TRUE(a.x() == b.x() || a.y() == b.y()) << a << " " << b;
      const Point& p = charts.point(charts.source(h));
      const Point& q = charts.point(charts.target(h));
      EXPECT_NEAR(std::sqrt(CGAL::squared_distance(a, b)), std::sqrt(CGAL::squared_distance(p, q)), 1e-14);
    }
    const auto h0 = charts.halfedge(f), h1 = charts.next(h0), h2 = charts.next(h1);
    EXPECT_EQ(CGAL::orientation(get(uv, h0), get(uv, h1), get(uv, h2)), CGAL::POSITIVE);
  }
  EXPECT_EQ(sides, 5u) << "three pieces above, two below";
}

TEST(FeatureAlignedParameterization, NamedParametersReachTheStages)
{
  Mesh cube;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(CGAL::data_file_path("meshes/cube.off"), cube));
  Mesh refined;
  // no edge of the cube is sharper than 100 degrees: no features, the feature-free map
  const auto none = PP::compute_feature_aligned_parameterization(cube, refined, CGAL::parameters::sharpness_angle(100.));
  EXPECT_FALSE(none.has_features);
  EXPECT_EQ(none.features.feature_edges, 0u);
  EXPECT_TRUE(none.ok()) << none.message;
  // features and hard edges given as maps: every cube edge a feature, all hard
  auto given = cube.add_property_map<Mesh::Edge_index, bool>("e:test_given", false).first;
  for (auto e : cube.edges()) {
    const auto h = cube.halfedge(e);
    const auto n0 = CGAL::Polygon_mesh_processing::compute_face_normal(cube.face(h), cube);
    const auto n1 = CGAL::Polygon_mesh_processing::compute_face_normal(cube.face(cube.opposite(h)), cube);
    put(given, e, n0 * n1 < 0.5); // the diagonals of the square faces are flat
  }
  PP::Parameterization_visitor visitor;
  std::vector<PP::Pipeline_stage> stages;
  visitor.stage_started = [&](PP::Pipeline_stage s) {
    stages.push_back(s);
    return true;
  };
  const auto all_hard = PP::compute_feature_aligned_parameterization(
    cube, refined, PP::parameters::hard_edge_map(given, CGAL::parameters::edge_is_constrained_map(given).visitor(visitor)));
  ASSERT_TRUE(all_hard.ok()) << all_hard.message;
  EXPECT_EQ(all_hard.features.detected, 12u);
  EXPECT_EQ(all_hard.features.hard, 12u) << "the hard set is the one given, not a spanning forest (7 edges)";
  EXPECT_EQ(all_hard.validation.hard_feature_edges, 12u);
  EXPECT_EQ(all_hard.validation.max_hard_alignment_error, 0.);
  EXPECT_EQ(stages.size(), 8u) << "every stage announced once, the optimization last";
  EXPECT_EQ(stages.back(), PP::Pipeline_stage::optimization);
  // a visitor that stops the run before the stitching
  visitor.stage_started = [](PP::Pipeline_stage s) { return s != PP::Pipeline_stage::stitching; };
  const auto cancelled = PP::compute_feature_aligned_parameterization(cube, refined, CGAL::parameters::visitor(visitor));
  EXPECT_EQ(cancelled.status, PP::Feature_aligned_parameterization_result<Point>::Status::cancelled);
  EXPECT_NE(cancelled.message.find("stitching"), std::string::npos) << cancelled.message;
}

// The rotation of a chart rounds its uv, and a triangle thinner than that can come out non-positive
// (manual, section PennerFeatureMap): its vertex inside the chart and off the seams moves off the line
// through the other two, by the least that leaves every triangle around it positive, and nothing else
// moves; a seam vertex (two uv) is left as it is.
TEST(LayoutAlignment, ARoundingFlipIsNudgedBackByItsFreeVertex)
{
  using H = Mesh::Halfedge_index;
  for (bool seam : {false, true}) {
    Mesh mesh;
    const auto r0 = mesh.add_vertex(Point(0, 0, 0)), r1 = mesh.add_vertex(Point(1, 0, 0)), r2 = mesh.add_vertex(Point(1, 1, 0)),
               r3 = mesh.add_vertex(Point(0, 1, 0)), x = mesh.add_vertex(Point(0.5, 0.1, 0));
    const std::vector<Mesh::Face_index> faces = {mesh.add_face(x, r0, r1), mesh.add_face(x, r1, r2), mesh.add_face(x, r2, r3),
                                                 mesh.add_face(x, r3, r0)};
    auto uv = mesh.add_property_map<H, Uv>("h:test_uv").first;
    for (H h : mesh.halfedges()) {
      if (!mesh.is_border(h)) put(uv, h, Uv(mesh.point(mesh.target(h)).x(), mesh.point(mesh.target(h)).y()));
    }
    // x 1e-17 below the side r0 r1: the sliver (x, r0, r1) is negative, as a rounding would leave it
    for (H h : CGAL::halfedges_around_target(mesh.halfedge(x), mesh)) put(uv, h, Uv(0.5, -1e-17));
    if (seam) put(uv, mesh.halfedge(faces[2]), Uv(0.5, -1e-17 + 0.25)); // x's corner in (x, r2, r3): another piece
    auto positive = [&](Mesh::Face_index f) {
      const H h = mesh.halfedge(f);
      return CGAL::orientation(get(uv, h), get(uv, mesh.next(h)), get(uv, mesh.prev(h))) == CGAL::POSITIVE;
    };
    ASSERT_FALSE(positive(faces[0]));
    const std::map<H, Uv> before = [&] {
      std::map<H, Uv> m;
      for (H h : mesh.halfedges()) {
        if (!mesh.is_border(h)) m.emplace(h, get(uv, h));
      }
      return m;
    }();
    const std::size_t nudged = PP::internal::nudge_rounding_flips(mesh, uv, faces);
    double moved = 0.;
    for (const auto& [h, p] : before) {
      const double d = std::hypot(get(uv, h).x() - p.x(), get(uv, h).y() - p.y());
      if (mesh.target(h) != x) {
        EXPECT_EQ(d, 0.) << "a vertex other than x moved";
      }
      moved = std::max(moved, d);
    }
    if (seam) {
      EXPECT_EQ(nudged, 0u);
      EXPECT_EQ(moved, 0.);
      continue;
    }
    EXPECT_EQ(nudged, 1u);
    for (auto f : faces) EXPECT_TRUE(positive(f)) << f;
    EXPECT_GT(moved, 0.);
    EXPECT_LE(moved, 1e-12) << "more than the least step that makes the sliver positive";
  }
}

// Two slivers stacked along one line, both flattened by the rounding (manual, section
// PennerFeatureMap): (x, y, z) needs x below the line y z, (x, z, b) needs x above the line z b, so x
// alone cannot move, and the single-vertex nudge mends (x, z, b) by moving b but leaves (x, y, z).
// Moved together, b below and x between, every triangle is positive again; y and z, on the chart's
// border, stay where they are.
TEST(LayoutAlignment, FlattenedStackedSliversAreUntangledTogether)
{
  using H = Mesh::Halfedge_index;
  Mesh mesh;
  auto vertex = [&](double u, double v) { return mesh.add_vertex(Point(u, v, 0)); };
  const auto z = vertex(0, 0), y = vertex(1, 0), x = vertex(1.05, 0), b = vertex(1.1, 0), a = vertex(0.5, 1),
             c = vertex(0.5, -1), d = vertex(2, 0);
  const std::vector<Mesh::Face_index> faces = {mesh.add_face(x, y, z), mesh.add_face(x, z, b), mesh.add_face(x, b, a),
                                               mesh.add_face(x, a, y), mesh.add_face(b, z, c), mesh.add_face(b, c, d),
                                               mesh.add_face(b, d, a)};
  for (auto f : faces) ASSERT_NE(f, Mesh::null_face());
  ASSERT_FALSE(mesh.is_border(x));
  ASSERT_FALSE(mesh.is_border(b));
  auto uv = mesh.add_property_map<H, Uv>("h:test_uv").first;
  for (H h : mesh.halfedges()) {
    if (!mesh.is_border(h)) put(uv, h, Uv(mesh.point(mesh.target(h)).x(), mesh.point(mesh.target(h)).y()));
  }
  auto positive = [&](Mesh::Face_index f) {
    const H h = mesh.halfedge(f);
    return CGAL::orientation(get(uv, h), get(uv, mesh.next(h)), get(uv, mesh.prev(h))) == CGAL::POSITIVE;
  };
  ASSERT_FALSE(positive(faces[0]));
  ASSERT_FALSE(positive(faces[1]));
  for (std::size_t i = 2; i < faces.size(); ++i) ASSERT_TRUE(positive(faces[i])) << i;
  const std::size_t nudged = PP::internal::nudge_rounding_flips(mesh, uv, faces);
  for (auto f : faces) EXPECT_TRUE(positive(f)) << f;
  EXPECT_GE(nudged, 2u) << "x and b both move";
  for (H h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    const Point& p = mesh.point(mesh.target(h));
    const double d = std::hypot(get(uv, h).x() - p.x(), get(uv, h).y() - p.y());
    if (mesh.target(h) == x || mesh.target(h) == b) {
      EXPECT_LE(d, 1e-7) << "more than the search's largest step";
    } else {
      EXPECT_EQ(d, 0.) << "a border vertex moved: " << mesh.target(h);
    }
  }
  std::cout << "stacked slivers: " << nudged << " vertices moved, x at v = " << get(uv, mesh.halfedge(x)).y()
            << ", b at v = " << get(uv, mesh.halfedge(b)).y() << '\n';
}
