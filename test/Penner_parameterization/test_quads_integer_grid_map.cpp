// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// compute_integer_grid_map(): from the pipeline's seamless map to an integer-grid map (manual:
// section PennerIntegerGridMap). Every property is checked here again, independently of
// validate_integer_grid_map(), in exact rational arithmetic on the output's double coordinates.

#include <CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h>
#include <CGAL/Penner_parameterization/quads/compute_integer_grid_map.h>
#include <CGAL/Penner_parameterization/quads/compute_tmesh.h>
#include <CGAL/Penner_parameterization/quads/internal/seamless_mesh_map.h>

#include "quads_test_support.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <utility>

namespace {

namespace PP = CGAL::Penner_parameterization;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Q = CGAL::Exact_rational; // the independent checks
using Exact = CGAL::Penner_parameterization::internal::Exact; // the T-mesh's own numbers
using penner_quads_test::make_flat_torus;
using penner_quads_test::read_data_mesh;

struct Igm_check
{
  std::size_t not_positive = 0, inexact_seams = 0, non_integer_translations = 0, cones_off_grid = 0, hard_off_grid = 0,
              hard_sides = 0, feature_off_grid = 0, feature_sides = 0, cone_corners = 0, cones = 0;
  Q area = 0; ///< the uv area, which is the number of quads of an integer-grid map without boundary
};

bool is_integer(double x) { return std::floor(x) == x; }

// the map of `igm` as a user who knows only its property maps sees it
Igm_check check_integer_grid_map(Mesh& igm)
{
  using H = Mesh::Halfedge_index;
  Igm_check c;
  auto uv = PP::halfedge_uv_map(igm);
  auto hard = PP::edge_is_hard_map(igm);
  auto feature = get(CGAL::edge_is_feature, igm);
  for (auto f : igm.faces()) {
    const H h0 = igm.halfedge(f), h1 = igm.next(h0), h2 = igm.next(h1);
    const K::Point_2 a = get(uv, h0), b = get(uv, h1), d = get(uv, h2);
    if (CGAL::orientation(a, b, d) != CGAL::POSITIVE) ++c.not_positive;
    c.area += ((Q(b.x()) - Q(a.x())) * (Q(d.y()) - Q(a.y())) - (Q(b.y()) - Q(a.y())) * (Q(d.x()) - Q(a.x()))) / 2;
  }
  for (auto e : igm.edges()) {
    if (igm.is_border(e)) continue;
    const H h = igm.halfedge(e, 0), o = igm.opposite(h);
    // h runs from a0 to b0 in its face, o from b1' to a1' in the other: the ends of the same vertices
    const K::Point_2 a0 = get(uv, igm.prev(h)), b0 = get(uv, h), a1 = get(uv, o), b1 = get(uv, igm.prev(o));
    bool found = false;
    for (int k = 0; k < 4 && !found; ++k) {
      auto rotate = [k](const K::Point_2& p) -> std::pair<Q, Q> {
        const Q x(p.x()), y(p.y());
        if (k == 0) return {x, y};
        if (k == 1) return {-y, x};
        if (k == 2) return {-x, -y};
        return {y, -x};
      };
      const auto ra = rotate(a0), rb = rotate(b0);
      const Q tu = Q(a1.x()) - ra.first, tv = Q(a1.y()) - ra.second;
      if (Q(b1.x()) - rb.first != tu || Q(b1.y()) - rb.second != tv) continue;
      found = true;
      if (!is_integer(CGAL::to_double(tu)) || !is_integer(CGAL::to_double(tv)) || Q(CGAL::to_double(tu)) != tu ||
          Q(CGAL::to_double(tv)) != tv)
        ++c.non_integer_translations;
    }
    if (!found) ++c.inexact_seams;
    for (H s : {h, o}) {
      const K::Point_2 p = get(uv, igm.prev(s)), q = get(uv, s);
      const bool on_grid = (p.x() == q.x() && is_integer(p.x())) || (p.y() == q.y() && is_integer(p.y()));
      if (get(hard, e)) {
        ++c.hard_sides;
        c.hard_off_grid += !on_grid;
      }
      if (get(feature, e)) {
        ++c.feature_sides;
        c.feature_off_grid += !on_grid;
      }
    }
  }
  // the cones: interior vertices whose uv angle sum is not 2 pi
  for (auto v : igm.vertices()) {
    if (igm.is_border(v)) continue;
    double angle = 0.;
    for (H h : CGAL::halfedges_around_target(igm.halfedge(v), igm)) {
      if (igm.is_border(h)) continue;
      const K::Point_2 p = get(uv, h), n = get(uv, igm.next(h)), m = get(uv, igm.prev(h));
      angle += std::abs(std::atan2((n.x() - p.x()) * (m.y() - p.y()) - (n.y() - p.y()) * (m.x() - p.x()),
                                   (n.x() - p.x()) * (m.x() - p.x()) + (n.y() - p.y()) * (m.y() - p.y())));
    }
    if (std::abs(angle - 2 * CGAL_PI) < 1e-6) continue;
    ++c.cones;
    for (H h : CGAL::halfedges_around_target(igm.halfedge(v), igm)) {
      if (igm.is_border(h)) continue;
      ++c.cone_corners;
      if (!is_integer(get(uv, h).x()) || !is_integer(get(uv, h).y())) ++c.cones_off_grid;
    }
  }
  return c;
}

// the cube (side 2): six patches, its twelve edges hard; a quad size of 2/n gives n x n quads per face
TEST(IntegerGridMap, CubeHasNByNQuadsPerFace)
{
  const Mesh mesh = read_data_mesh("cube.off");
  Mesh refined;
  const auto seamless = PP::compute_feature_aligned_parameterization(mesh, refined);
  ASSERT_TRUE(seamless.has_map()) << seamless.message;
  for (int n : {1, 2, 3}) {
    PP::Integer_grid_map_options<K::Point_3> options;
    options.quad_size = 2. / n;
    Mesh igm;
    const PP::Integer_grid_map_result r = PP::compute_integer_grid_map(refined, igm, options);
    std::cout << "cube n=" << n << ": " << PP::to_string(r.status) << " " << r.message << ", patches " << r.tmesh.patches
              << ", arcs " << r.tmesh.arcs << ", quads " << r.quads << ", total deviation " << r.total_deviation
              << ", optimized " << r.optimized << "\n";
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.tmesh.patches, 6u);
    EXPECT_EQ(r.tmesh.arcs, 12u);
    EXPECT_EQ(r.quads, std::size_t(6 * n * n));
    EXPECT_LT(r.total_deviation, 1e-6 * 12);
    const Igm_check c = check_integer_grid_map(igm);
    EXPECT_EQ(c.not_positive, 0u);
    EXPECT_EQ(c.inexact_seams, 0u);
    EXPECT_EQ(c.non_integer_translations, 0u);
    EXPECT_EQ(c.hard_off_grid, 0u);
    EXPECT_EQ(c.cones_off_grid, 0u);
    EXPECT_EQ(c.cones, 8u);
    // the hard edges are a spanning tree of the cube's 8 corners (manual: section PennerPipeline), all 12
    // edges aligned
    EXPECT_GE(c.hard_sides, 2u * 7u);
    EXPECT_GE(c.feature_sides, 2u * 12u);
    EXPECT_EQ(c.feature_off_grid, 0u);
    EXPECT_EQ(c.area, Q(6 * n * n));
  }
}

// a CAD part with cones inside its feature regions and soft features: the map is an integer-grid map
// by the independent checks, its area the quantization's quad count
TEST(IntegerGridMap, JointIsAnIntegerGridMap)
{
  const Mesh mesh = read_data_mesh("joint.off");
  Mesh refined;
  const auto seamless = PP::compute_feature_aligned_parameterization(mesh, refined);
  ASSERT_TRUE(seamless.has_map()) << seamless.message;
  Mesh igm;
  const PP::Integer_grid_map_result r = PP::compute_integer_grid_map(refined, igm);
  std::cout << "joint: " << PP::to_string(r.status) << " " << r.message << ", patches " << r.tmesh.patches << ", arcs "
            << r.tmesh.arcs << ", quads " << r.quads << ", zero arcs " << r.zero_arcs << ", start inverted "
            << r.start_inverted << ", optimized " << r.optimized << " " << r.optimization_rejected << ", p99 "
            << r.quality.symmetric_dirichlet_p99 << "\n";
  ASSERT_TRUE(r.ok()) << r.message;
  const Igm_check c = check_integer_grid_map(igm);
  EXPECT_EQ(c.not_positive, 0u);
  EXPECT_EQ(c.inexact_seams, 0u);
  EXPECT_EQ(c.non_integer_translations, 0u);
  EXPECT_EQ(c.hard_off_grid, 0u);
  EXPECT_EQ(c.cones_off_grid, 0u);
  EXPECT_GT(c.hard_sides, 0u);
  EXPECT_EQ(c.feature_off_grid, 0u);
  EXPECT_EQ(c.area, Q(double(r.quads)));
}

// validate_integer_grid_map() on two triangles of a unit square whose diagonal is a seam: the second
// triangle's chart turned by a quarter and moved by t. An integer t passes; half a unit is a
// non-integer translation; one end of the seam moved by 2^-40 is an inexact transition; with the
// square at u = 0.1 the second chart's v = 0.1 - 2 rounds while 1.1 - 2 does not, so the two ends'
// translations differ by a rounding that only the rationals see (the doubles' differences are not
// exact there)
TEST(IntegerGridMap, ValidationTellsIntegerInexactAndNonIntegerSeams)
{
  using H = Mesh::Halfedge_index;
  Mesh square;
  const auto v0 = square.add_vertex(K::Point_3(0, 0, 0)), v1 = square.add_vertex(K::Point_3(1, 0, 0)),
             v2 = square.add_vertex(K::Point_3(1, 1, 0)), v3 = square.add_vertex(K::Point_3(0, 1, 0));
  const auto f0 = square.add_face(v0, v1, v2), f1 = square.add_face(v0, v2, v3);
  ASSERT_TRUE(f0 != Mesh::null_face() && f1 != Mesh::null_face());
  auto uv = PP::halfedge_uv_map(square);
  const std::map<Mesh::Vertex_index, K::Point_2> plane{
    {v0, K::Point_2(0, 0)}, {v1, K::Point_2(1, 0)}, {v2, K::Point_2(1, 1)}, {v3, K::Point_2(0, 1)}};
  auto lay_out = [&](double tx, double ty, double moved, double shift = 0.) {
    auto at = [&](Mesh::Vertex_index v) { return K::Point_2(plane.at(v).x() + shift, plane.at(v).y()); };
    for (H h : CGAL::halfedges_around_face(square.halfedge(f0), square)) put(uv, h, at(square.target(h)));
    for (H h : CGAL::halfedges_around_face(square.halfedge(f1), square)) {
      const K::Point_2 p = at(square.target(h));
      // a quarter turn, then t; v2's corner moved by `moved`
      put(uv, h, K::Point_2(-p.y() + tx + (square.target(h) == v2 ? moved : 0.), p.x() + ty));
    }
  };
  auto no_wall = std::function<bool(Mesh::Edge_index)>([](Mesh::Edge_index) { return false; });
  lay_out(3, -2, 0);
  PP::Integer_grid_validation v = PP::validate_integer_grid_map(square, uv, no_wall);
  EXPECT_EQ(v.seam_edges, 1u);
  EXPECT_EQ(v.inexact_transitions, 0u);
  EXPECT_EQ(v.non_integer_translations, 0u);
  EXPECT_EQ(v.inverted + v.degenerate, 0u);
  lay_out(0.5, 0, 0);
  v = PP::validate_integer_grid_map(square, uv, no_wall);
  EXPECT_EQ(v.inexact_transitions, 0u);
  EXPECT_EQ(v.non_integer_translations, 1u);
  EXPECT_FALSE(v.is_valid());
  lay_out(3, -2, 0x1p-40);
  v = PP::validate_integer_grid_map(square, uv, no_wall);
  EXPECT_EQ(v.inexact_transitions, 1u);
  EXPECT_FALSE(v.is_valid());
  lay_out(3, -2, 0, 0.1);
  v = PP::validate_integer_grid_map(square, uv, no_wall);
  EXPECT_EQ(v.seam_edges, 1u);
  EXPECT_EQ(v.inexact_transitions, 1u);
  EXPECT_FALSE(v.is_valid());
}

// CGAL's octahedron: six cones, and T-mesh arcs of seamless length about 1e-13 that the quantization
// makes a unit long; the start map's boundary values along such an arc need its fraction exactly (in
// doubles the rounding of the coordinates is a thousandth of the arc, and the seams of the start map
// are then not integer)
TEST(IntegerGridMap, OctahedronArcsFarShorterThanTheirCoordinatesMap)
{
  const Mesh mesh = read_data_mesh("octahedron.off");
  Mesh refined;
  const auto seamless = PP::compute_feature_aligned_parameterization(mesh, refined);
  ASSERT_TRUE(seamless.has_map()) << seamless.message;
  Mesh igm;
  const PP::Integer_grid_map_result r = PP::compute_integer_grid_map(refined, igm);
  std::cout << "octahedron: " << PP::to_string(r.status) << " " << r.message << ", patches " << r.tmesh.patches << ", arcs "
            << r.tmesh.arcs << ", quads " << r.quads << "\n";
  ASSERT_TRUE(r.ok()) << r.message;
  const Igm_check c = check_integer_grid_map(igm);
  EXPECT_EQ(c.not_positive, 0u);
  EXPECT_EQ(c.inexact_seams, 0u);
  EXPECT_EQ(c.non_integer_translations, 0u);
  EXPECT_EQ(c.cones, 6u);
  EXPECT_EQ(c.cones_off_grid, 0u);
  EXPECT_EQ(c.area, Q(double(r.quads)));
}

// the start map's patches are glued by integer motions found across the arcs, so that the map is
// continuous across a spanning tree of the patches: on CGAL's sphere (18 patches) at least 17 arcs
// between two patches have the identity transition along all their edges (with every rectangle at
// the origin, as when the motions were read before the rectangles existed, only arcs between patches
// that happen to line up do), and every motion is an integer one
TEST(IntegerGridMap, StartMapPatchesAreGluedByIntegerMotions)
{
  const Mesh mesh = read_data_mesh("sphere.off");
  Mesh refined;
  const auto seamless = PP::compute_feature_aligned_parameterization(mesh, refined);
  ASSERT_TRUE(seamless.has_map()) << seamless.message;
  bool found = false;
  const auto uv = PP::internal::find_refined_mesh_property<Mesh::Halfedge_index, K::Point_2>(
    refined, PP::Refined_mesh_property_names::uv, found);
  ASSERT_TRUE(found);
  PP::Integer_grid_map_options<K::Point_3> options;
  options.optimize = false; // the start map itself
  Mesh igm;
  PP::internal::Integer_grid_layout<K::Point_3> layout;
  const PP::Integer_grid_map_result r = PP::compute_integer_grid_map(refined, uv, igm, options, &layout);
  ASSERT_TRUE(r.ok()) << r.message;
  const Igm_check c = check_integer_grid_map(igm);
  EXPECT_EQ(c.not_positive, 0u);
  EXPECT_EQ(c.inexact_seams, 0u);
  EXPECT_EQ(c.non_integer_translations, 0u);
  auto igm_uv = PP::halfedge_uv_map(igm);
  std::size_t glued = 0, between_patches = 0;
  for (const PP::Tmesh_arc& arc : layout.tmesh.arcs) {
    if (arc.patch[1] == PP::Tmesh_arc::none || arc.patch[0] == arc.patch[1]) continue;
    ++between_patches;
    bool identity = true;
    for (std::size_t hi : arc.halfedges) {
      const Mesh::Halfedge_index h(static_cast<Mesh::size_type>(hi)), o = igm.opposite(h);
      identity = identity && get(igm_uv, igm.prev(h)) == get(igm_uv, o) && get(igm_uv, h) == get(igm_uv, igm.prev(o));
    }
    glued += identity;
  }
  for (const auto& motion : layout.motion) {
    EXPECT_TRUE(motion.t.x.is_double() && is_integer(motion.t.x.to_double()));
    EXPECT_TRUE(motion.t.y.is_double() && is_integer(motion.t.y.to_double()));
  }
  std::cout << "sphere: " << r.tmesh.patches << " patches, " << between_patches << " arcs between two patches, " << glued
            << " of them without a seam in the start map\n";
  EXPECT_EQ(r.tmesh.patches, 18u);
  EXPECT_GE(glued + 1, r.tmesh.patches);
}

// a band of one triangle row around a cylinder, both boundary circles walls, no cone: every vertex is
// on a wall, so no trace starts and no vertex off the walls can seed one (CGAL's rotor has such bands
// between feature circles); a trace from a wall vertex across the band makes it one rectangle
TEST(IntegerGridMap, BandWithEveryVertexOnAWallBecomesARectangle)
{
  const int n = 12;
  Mesh band;
  std::vector<Mesh::Vertex_index> bottom, top;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * CGAL_PI * i / n;
    bottom.push_back(band.add_vertex(K::Point_3(std::cos(a), std::sin(a), 0.)));
    top.push_back(band.add_vertex(K::Point_3(std::cos(a), std::sin(a), 0.5)));
  }
  auto uv = PP::halfedge_uv_map(band);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    // u = i along the circle (the last column ends at u = n: a seam translated by n), v = 0 or 1
    const std::array<std::array<Mesh::Vertex_index, 3>, 2> faces{{{bottom[i], bottom[j], top[j]}, {bottom[i], top[j], top[i]}}};
    for (const auto& t : faces) {
      const Mesh::Face_index f = band.add_face(t[0], t[1], t[2]);
      ASSERT_NE(f, Mesh::null_face());
      for (auto h : CGAL::halfedges_around_face(band.halfedge(f), band)) {
        const auto v = band.target(h);
        const bool is_top = std::find(top.begin(), top.end(), v) == top.end() ? false : true;
        const int k = int(std::find(is_top ? top.begin() : bottom.begin(), is_top ? top.end() : bottom.end(), v) -
                          (is_top ? top.begin() : bottom.begin()));
        put(uv, h, K::Point_2(k == i ? i : i + 1, is_top ? 1. : 0.));
      }
    }
  }
  PP::Tmesh<K::Point_3> tmesh;
  const PP::Tmesh_report r = PP::compute_tmesh(band, uv, tmesh);
  std::cout << "band: " << (r.ok ? "ok" : r.message) << ", patches " << r.patches << ", arcs " << r.arcs << ", seeds " << r.seeds
            << ", retraces " << r.retraces << "\n";
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(tmesh.patches.size(), 1u);
  const PP::Tmesh_patch& patch = tmesh.patches.front();
  EXPECT_EQ(patch.width * patch.height, Exact(n));
  EXPECT_EQ(patch.faces.size(), tmesh.refined.mesh.number_of_faces());
}

// a flat torus has no cone: one seed, one patch, and the integer-grid map is the seamless map scaled
// to the quantized lengths and translated by an integer vector
TEST(IntegerGridMap, FlatTorusIsOneScaledGrid)
{
  Mesh torus = make_flat_torus(6, 4);
  for (bool optimize : {false, true}) {
    PP::Integer_grid_map_options<K::Point_3> options;
    options.target_quads = 24.; // uv area 6: scale 2, sides 6 and 4
    options.optimize = optimize;
    // the torus is one of revolution in 3D, the grid its map by hand, not its conformal one: against
    // the 3D triangles (the default) the optimization moves the inside towards those shapes, and only
    // against the seamless map's triangles is the grid already the optimum
    options.optimize_against_seamless_map = true;
    Mesh igm;
    const PP::Integer_grid_map_result r = PP::compute_integer_grid_map(torus, igm, options);
    std::cout << "flat torus, optimize " << optimize << ": " << PP::to_string(r.status) << " " << r.message << ", patches "
              << r.tmesh.patches << ", arcs " << r.tmesh.arcs << ", quads " << r.quads << "\n";
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.tmesh.patches, 1u);
    EXPECT_EQ(r.quads, 24u);
    EXPECT_EQ(r.zero_arcs, 0u);
    const Igm_check c = check_integer_grid_map(igm);
    EXPECT_EQ(c.not_positive, 0u);
    EXPECT_EQ(c.inexact_seams, 0u);
    EXPECT_EQ(c.non_integer_translations, 0u);
    EXPECT_EQ(c.cones, 0u);
    EXPECT_EQ(c.area, Q(24));
    // the torus's own vertices are at u = 3i/6 and v = 2j/4 (multiples of 1/2) in the seamless map:
    // at integer points once scaled by 2 and translated by the seed's integer point
    auto out = PP::halfedge_uv_map(igm);
    auto input_vertex = PP::vertex_input_vertex_map(igm);
    double worst = 0.;
    std::size_t non_integer = 0;
    for (auto h : igm.halfedges()) {
      if (igm.is_border(h) || get(input_vertex, igm.target(h)) == PP::Refined_mesh_property_names::no_index) continue;
      const K::Point_2 p = get(out, h);
      worst = (std::max)(worst, (std::max)(std::abs(p.x() - std::round(p.x())), std::abs(p.y() - std::round(p.y()))));
      non_integer += std::floor(p.x()) != p.x() || std::floor(p.y()) != p.y();
    }
    // (the inside of the patch comes from a linear solve in double precision: to its rounding)
    EXPECT_LT(worst, 1e-9) << non_integer << " not exactly at integers";
  }
}

// sanitization: the seam translation perturbed by 1e-12 on one side; afterwards every transition is
// exact (checked here in rationals on the doubles) and every triangle positive
TEST(IntegerGridMap, SanitizationMakesPerturbedSeamsExact)
{
  Mesh torus = make_flat_torus(6, 4, 1e-12);
  auto uv = PP::halfedge_uv_map(torus);
  auto seam_errors = [&]() {
    std::size_t inexact = 0;
    for (auto e : torus.edges()) {
      const auto h = torus.halfedge(e, 0), o = torus.opposite(h);
      const K::Point_2 a0 = get(uv, torus.prev(h)), b0 = get(uv, h), a1 = get(uv, o), b1 = get(uv, torus.prev(o));
      // no rotation on this torus: the translation read at both ends
      if (Q(a1.x()) - Q(a0.x()) != Q(b1.x()) - Q(b0.x()) || Q(a1.y()) - Q(a0.y()) != Q(b1.y()) - Q(b0.y())) ++inexact;
    }
    return inexact;
  };
  const std::size_t before = seam_errors();
  EXPECT_GT(before, 0u); // the perturbation broke some transitions
  const PP::Seam_sanitization_report r = PP::make_seams_exact(torus, uv);
  std::cout << "sanitization: " << (r.ok ? "ok" : r.message) << ", inexact before " << before << ", r_l " << r.r_length
            << ", r_alpha " << r.r_angle << ", moved " << r.moved_values << " by at most " << r.max_displacement << "\n";
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(seam_errors(), 0u);
  EXPECT_LE(r.max_displacement, 1e-11);
  std::size_t not_positive = 0;
  for (auto f : torus.faces()) {
    const auto h0 = torus.halfedge(f), h1 = torus.next(h0), h2 = torus.next(h1);
    not_positive += CGAL::orientation(get(uv, h0), get(uv, h1), get(uv, h2)) != CGAL::POSITIVE;
  }
  EXPECT_EQ(not_positive, 0u);
  EXPECT_GT(r.r_length, 10.);
}

// an L-shaped flat disk, [0,2]x[0,1] and [0,1]x[1,2] with uv = (x, y): its reflex boundary corner
// (1,1) sends one trace along y = 1 to the left, over mesh edges and through the mesh vertex (0.5,1),
// and one down x = 1 across triangles, through the mesh vertex (1,0.5), ending inside the boundary
// edge from (0.7,0) to (1.4,0). The T-mesh is then three unit squares, and its nodes, arcs and
// patches satisfy Euler's formula of the disk
TEST(IntegerGridMap, TracesThroughAVertexAndAlongAnEdgePartitionTheLShape)
{
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<K>;
  using P2 = K::Point_2;
  const std::vector<P2> boundary{{0, 0},   {0.7, 0}, {1.4, 0}, {2, 0},   {2, 0.5}, {2, 1},   {1.5, 1}, {1, 1},
                                 {1, 1.5}, {1, 2},   {0.5, 2}, {0, 2},   {0, 1.5}, {0, 1},   {0, 0.5}};
  const std::vector<P2> inside{{0.5, 1}, {1, 0.5}, {0.35, 0.45}, {1.6, 0.4}, {0.55, 1.45}, {0.3, 0.2}, {1.7, 0.75}};
  CDT cdt;
  for (std::size_t i = 0; i < boundary.size(); ++i) cdt.insert_constraint(boundary[i], boundary[(i + 1) % boundary.size()]);
  cdt.insert_constraint(P2(0, 1), P2(0.5, 1)); // the trace along y = 1 then runs over edges
  cdt.insert_constraint(P2(0.5, 1), P2(1, 1));
  for (const P2& p : inside) cdt.insert(p);
  Mesh disk;
  std::map<CDT::Vertex_handle, Mesh::Vertex_index> vertex;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    vertex[v] = disk.add_vertex(K::Point_3(v->point().x(), v->point().y(), 0.));
  auto uv = PP::halfedge_uv_map(disk);
  bool through_vertex_on_line = false;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    const P2 c = CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
    if (!((c.x() < 2 && c.y() < 1) || (c.x() < 1 && c.y() < 2))) continue;
    const Mesh::Face_index g = disk.add_face(vertex[f->vertex(0)], vertex[f->vertex(1)], vertex[f->vertex(2)]);
    ASSERT_NE(g, Mesh::null_face());
    for (auto h : CGAL::halfedges_around_face(disk.halfedge(g), disk)) {
      const K::Point_3& p = disk.point(disk.target(h));
      put(uv, h, P2(p.x(), p.y()));
    }
    // the line x = 1 crosses a triangle with (1,0.5) as a corner strictly between its other two
    for (int i = 0; i < 3; ++i)
      if (f->vertex(i)->point() == P2(1, 0.5)) {
        const P2 a = f->vertex((i + 1) % 3)->point(), b = f->vertex((i + 2) % 3)->point();
        through_vertex_on_line = through_vertex_on_line || (a.x() - 1) * (b.x() - 1) < 0;
      }
  }
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(disk));
  ASSERT_TRUE(through_vertex_on_line); // the mesh is the one the comment describes
  PP::Tmesh<K::Point_3> tmesh;
  const PP::Tmesh_report r = PP::compute_tmesh(disk, uv, tmesh);
  std::cout << "L shape: " << (r.ok ? "ok" : r.message) << ", traces " << r.traces << ", nodes " << r.nodes << ", arcs " << r.arcs
            << ", patches " << r.patches << ", seeds " << r.seeds << "\n";
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.seeds, 0u);
  EXPECT_EQ(tmesh.patches.size(), 3u);
  // nodes: the six corners of the L and the two ends of the traces on the boundary; arcs: eight on
  // the boundary and the two traces
  EXPECT_EQ(r.nodes, 8u);
  EXPECT_EQ(tmesh.arcs.size(), 10u);
  EXPECT_EQ(long(r.nodes) - long(tmesh.arcs.size()) + long(tmesh.patches.size()), 1L);
  std::size_t faces = 0;
  for (const PP::Tmesh_patch& patch : tmesh.patches) {
    EXPECT_EQ(patch.width, Exact(1));
    EXPECT_EQ(patch.height, Exact(1));
    faces += patch.faces.size();
  }
  EXPECT_EQ(faces, tmesh.refined.mesh.number_of_faces());
  // the trace down x = 1 is an arc of exact length 1 from the reflex corner (1,1) to (1,0)
  const auto& m = tmesh.refined.mesh;
  std::size_t unit_traces = 0;
  for (const PP::Tmesh_arc& arc : tmesh.arcs)
    if (!arc.wall) {
      ++unit_traces;
      EXPECT_EQ(arc.length, Exact(1));
      EXPECT_EQ(arc.patch[1] == PP::Tmesh_arc::none, false);
    }
  EXPECT_EQ(unit_traces, 2u);
  std::set<std::pair<Exact, Exact>> node_points; // in the exact uv of the refined mesh (one chart: no seam)
  for (auto h : m.halfedges())
    if (!m.is_border(h) && tmesh.is_node[std::size_t(m.target(h))])
      node_points.insert({tmesh.refined.uv[std::size_t(h)].x, tmesh.refined.uv[std::size_t(h)].y});
  EXPECT_EQ(node_points.size(), 8u);
  EXPECT_EQ(node_points.count({Exact(1), Exact(0)}), 1u);
  EXPECT_EQ(node_points.count({Exact(0), Exact(1)}), 1u);
}

// the named-parameter form reads the map from the property map given and the quad size from
// parameters::quad_size(): the same result as the options
TEST(IntegerGridMap, NamedParametersGiveTheOptionsResult)
{
  Mesh torus = make_flat_torus(6, 4);
  // the map in a property map of its own, not the pipeline's halfedge_uv_map
  auto own = torus.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:my_uv").first;
  auto uv = PP::halfedge_uv_map(torus);
  for (auto h : torus.halfedges()) put(own, h, get(uv, h));
  Mesh plain;
  {
    Mesh copy = torus;
    auto copy_uv = PP::halfedge_uv_map(copy);
    copy.remove_property_map(copy_uv);
    Mesh igm;
    const PP::Integer_grid_map_result missing = PP::compute_integer_grid_map(copy, igm);
    EXPECT_FALSE(missing.ok()); // without a map, a message, not a map of zeros
    EXPECT_NE(missing.message.find("no seamless map"), std::string::npos) << missing.message;
  }
  PP::Integer_grid_map_options<K::Point_3> options;
  options.quad_size = 0.5 * 2 * CGAL_PI * 2 / 3; // about 2 quads per unit of u
  options.optimize = false;
  Mesh by_options, by_np;
  const auto a = PP::compute_integer_grid_map(torus, by_options, options);
  const auto b = PP::compute_integer_grid_map(torus, own, by_np, PP::parameters::quad_size(options.quad_size, PP::parameters::optimize(false)));
  ASSERT_TRUE(a.ok()) << a.message;
  ASSERT_TRUE(b.ok()) << b.message;
  EXPECT_EQ(a.quads, b.quads);
  EXPECT_EQ(a.scale, b.scale);
  EXPECT_FALSE(b.optimized);
  const Igm_check c = check_integer_grid_map(by_np);
  EXPECT_EQ(c.not_positive, 0u);
  EXPECT_EQ(c.area, Q(double(b.quads)));
  // target_quads instead of a size
  Mesh by_count;
  const auto d = PP::compute_integer_grid_map(torus, own, by_count, PP::parameters::target_quads(96.));
  ASSERT_TRUE(d.ok()) << d.message;
  EXPECT_EQ(d.quads, 96u); // uv area 6, scale 4: sides 12 and 8
}

// per face of the integer-grid map, the two invariants of its linear map from the 3D triangle (in the
// plane of the original face it lies in) to uv: det J and |J|_F^2, unchanged by the charts' rotations
std::array<double, 2> jacobian_invariants(Mesh& igm, Mesh::Face_index f, const K::Vector_3& e1, const K::Vector_3& e2)
{
  auto uv = PP::halfedge_uv_map(igm);
  const auto h0 = igm.halfedge(f), h1 = igm.next(h0), h2 = igm.next(h1);
  const K::Point_3 &p0 = igm.point(igm.target(h0)), &p1 = igm.point(igm.target(h1)), &p2 = igm.point(igm.target(h2));
  const double q1[2] = {(p1 - p0) * e1, (p1 - p0) * e2}, q2[2] = {(p2 - p0) * e1, (p2 - p0) * e2};
  const K::Point_2 u0 = get(uv, h0), u1 = get(uv, h1), u2 = get(uv, h2);
  const double a[2][2] = {{u1.x() - u0.x(), u2.x() - u0.x()}, {u1.y() - u0.y(), u2.y() - u0.y()}};
  const double dq = q1[0] * q2[1] - q1[1] * q2[0];
  const double inv[2][2] = {{q2[1] / dq, -q2[0] / dq}, {-q1[1] / dq, q1[0] / dq}}; // [q1 q2]^-1
  double j[2][2];
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) j[r][c] = a[r][0] * inv[0][c] + a[r][1] * inv[1][c];
  return {j[0][0] * j[1][1] - j[0][1] * j[1][0], j[0][0] * j[0][0] + j[0][1] * j[0][1] + j[1][0] * j[1][0] + j[1][1] * j[1][1]};
}

// the largest relative spread of those invariants among the pieces of one original face (pieces of at
// least 1% of its area, whose 3D corners are interpolated in doubles)
double largest_spread_within_original_faces(const Mesh& refined, Mesh& igm)
{
  auto origin = PP::face_input_face_map(igm);
  std::vector<std::vector<Mesh::Face_index>> pieces(refined.num_faces());
  for (auto f : igm.faces()) pieces[get(origin, f)].push_back(f);
  double spread = 0.;
  for (auto f : refined.faces()) {
    const auto h0 = refined.halfedge(f), h1 = refined.next(h0), h2 = refined.next(h1);
    const K::Point_3 &p0 = refined.point(refined.target(h0)), &p1 = refined.point(refined.target(h1)),
                     &p2 = refined.point(refined.target(h2));
    const K::Vector_3 n = CGAL::cross_product(p1 - p0, p2 - p0);
    const double area = std::sqrt(n.squared_length()) / 2;
    const K::Vector_3 e1 = (p1 - p0) / std::sqrt((p1 - p0).squared_length());
    K::Vector_3 e2 = CGAL::cross_product(n, e1);
    e2 = e2 / std::sqrt(e2.squared_length());
    std::vector<std::array<double, 2>> values;
    for (auto g : pieces[std::size_t(f)]) {
      const auto k0 = igm.halfedge(g), k1 = igm.next(k0), k2 = igm.next(k1);
      const double piece = std::sqrt(CGAL::squared_area(igm.point(igm.target(k0)), igm.point(igm.target(k1)), igm.point(igm.target(k2))));
      if (piece >= 0.01 * area) values.push_back(jacobian_invariants(igm, g, e1, e2));
    }
    for (const auto& v : values)
      for (int i = 0; i < 2; ++i)
        spread = (std::max)(spread, std::abs(v[std::size_t(i)] - values.front()[std::size_t(i)]) /
                                      (std::abs(values.front()[std::size_t(i)]) + 1e-300));
  }
  return spread;
}

// the optimization on the seamless mesh's own triangles (the default): the map is an integer-grid map
// by the independent checks, affine on each original triangle (its pieces in M' share one linear map
// up to the charts' rotations); on the refined mesh (the other way, and the fallback) the pieces move
// apart. CGAL's eight: its start map read at the original vertices folds 4 triangles, which the
// untangling mends (manual, section PennerIntegerGridMap).
TEST(IntegerGridMap, OptimizedOnTheSeamlessMeshIsAffineOnEachOriginalTriangle)
{
  const Mesh mesh = read_data_mesh("eight.off");
  Mesh refined;
  const auto seamless = PP::compute_feature_aligned_parameterization(mesh, refined);
  ASSERT_TRUE(seamless.has_map()) << seamless.message;
  // the integer-grid map's faces then name the faces of `refined` itself
  auto input_face = refined.property_map<Mesh::Face_index, std::size_t>(PP::Refined_mesh_property_names::input_face).first;
  refined.remove_property_map(input_face);
  double spread[2] = {0., 0.};
  for (bool on_seamless_mesh : {true, false}) {
    PP::Integer_grid_map_options<K::Point_3> options;
    options.optimize_on_seamless_mesh = on_seamless_mesh;
    Mesh igm;
    const PP::Integer_grid_map_result r = PP::compute_integer_grid_map(refined, igm, options);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_TRUE(r.optimized) << r.optimization_rejected;
    EXPECT_EQ(r.optimized_on_seamless_mesh, on_seamless_mesh) << r.seamless_mesh_fallback;
    EXPECT_TRUE(r.seamless_mesh_fallback.empty()) << r.seamless_mesh_fallback;
    const Igm_check c = check_integer_grid_map(igm);
    EXPECT_EQ(c.not_positive, 0u);
    EXPECT_EQ(c.inexact_seams, 0u);
    EXPECT_EQ(c.non_integer_translations, 0u);
    EXPECT_EQ(c.cones_off_grid, 0u);
    EXPECT_EQ(c.area, Q(double(r.quads)));
    spread[on_seamless_mesh ? 0 : 1] = largest_spread_within_original_faces(refined, igm);
    std::cout << "eight, optimized on the " << (on_seamless_mesh ? "seamless" : "refined") << " mesh: p99 "
              << r.quality.symmetric_dirichlet_p99 << ", " << r.optimization.iterations_first_norm << " steps, spread of the "
              << "linear maps within an original triangle " << spread[on_seamless_mesh ? 0 : 1] << "\n";
  }
  EXPECT_LT(spread[0], 1e-6);
  EXPECT_GT(spread[1], 1e-3); // the check can tell
}

// a hexagonal fan whose center was moved out of its link (the restriction of a start map can fold
// so): the untangling puts it back inside, where all six triangles are positive; across a seam of the
// fan (half of it in a chart turned by a quarter and moved by (3, 1)) all its values move together; on
// a straight wall (two edges on the line v = 0) it slides along the line and stays exactly on it; a
// pinned center and one at a corner of the walls stay
TEST(IntegerGridMap, UntanglingMovesAFoldedVertexIntoItsLink)
{
  using H = Mesh::Halfedge_index;
  Mesh fan;
  std::vector<Mesh::Vertex_index> ring;
  const auto center = fan.add_vertex(K::Point_3(0, 0, 0));
  const double s = std::sqrt(3.) / 2;
  for (const auto& p : std::vector<std::array<double, 2>>{{1, 0}, {0.5, s}, {-0.5, s}, {-1, 0}, {-0.5, -s}, {0.5, -s}})
    ring.push_back(fan.add_vertex(K::Point_3(p[0], p[1], 0)));
  for (int i = 0; i < 6; ++i) fan.add_face(center, ring[std::size_t(i)], ring[std::size_t((i + 1) % 6)]);
  PP::internal::Grid_motion turn;
  turn.k = 1;
  turn.t[0] = 3.;
  turn.t[1] = 1.;
  enum Case { free_vertex, seam, wall_line, pinned, wall_corner };
  for (Case c : {free_vertex, seam, wall_line, pinned, wall_corner}) {
    std::vector<K::Point_2> coarse(fan.num_halfedges(), K::Point_2(0, 0));
    for (H h : fan.halfedges()) {
      if (fan.is_border(h)) continue;
      const auto v = fan.target(h);
      K::Point_2 p = v == center ? K::Point_2(1.5, c == wall_line || c == wall_corner ? 0. : 0.2)
                                 : K::Point_2(fan.point(v).x(), fan.point(v).y());
      // faces 0, 1, 2 in the first chart, 3, 4, 5 in the turned one
      if (c == seam && std::size_t(fan.face(h)) >= 3) p = turn.apply(p);
      coarse[std::size_t(h)] = p;
    }
    std::vector<char> walls(fan.num_edges(), 0), pins(fan.num_vertices(), 0);
    pins[std::size_t(center)] = c == pinned;
    if (c == wall_line || c == wall_corner) {
      walls[std::size_t(fan.edge(fan.halfedge(center, ring[0])))] = 1;
      walls[std::size_t(fan.edge(fan.halfedge(center, ring[c == wall_line ? 3 : 2])))] = 1;
    }
    const std::size_t left = PP::internal::untangle_seamless_mesh_map(fan, coarse, walls, pins, 10);
    if (c == pinned || c == wall_corner) {
      EXPECT_GT(left, 0u) << "case " << c;
      continue;
    }
    EXPECT_EQ(left, 0u) << "case " << c;
    std::vector<K::Point_2> at_center; // in the first chart
    for (H h : CGAL::halfedges_around_target(fan.halfedge(center), fan)) {
      K::Point_2 p = coarse[std::size_t(h)];
      if (c == seam && std::size_t(fan.face(h)) >= 3) p = turn.inverse().apply(p);
      at_center.push_back(p);
    }
    ASSERT_EQ(at_center.size(), 6u);
    for (const K::Point_2& p : at_center) {
      EXPECT_LT(std::hypot(p.x(), p.y()), 1.) << "case " << c;
      EXPECT_LT(std::hypot(p.x() - at_center[0].x(), p.y() - at_center[0].y()), 1e-12) << "case " << c;
      if (c == wall_line) {
        EXPECT_EQ(p.y(), 0.);
      }
    }
  }
}

} // namespace
