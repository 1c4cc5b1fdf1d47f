// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The overlay of the input edges with Del(M, lambda) and the seamless layout: the data structure after
// random flips, end-to-end maps on closed meshes and on a mesh with boundary, checked with exact
// predicates, and the MPFR path.

#include "solver_test_support.h"

#include <CGAL/Penner_parameterization/layout/compute_seamless_layout.h>
#include <CGAL/Penner_parameterization/validation/validate_parameterization.h>

#include <random>

namespace {

namespace PP = CGAL::Penner_parameterization;
using penner_test::Mesh;
using penner_test::Triangulation;
using penner_test::pi;

struct Seamless_run
{
  PP::Metric_targets targets;
  PP::Metric_result solve;
};

Seamless_run solve_mesh(const Mesh& mesh, Triangulation& t, const PP::Newton_options& newton = PP::Newton_options())
{
  Seamless_run r;
  solver_test::Field_targets ft = solver_test::field_targets(mesh, t);
  r.targets = ft.targets;
  r.solve = PP::solve_seamless_metric(t, r.targets, newton);
  return r;
}

// one-sided cone targets of the input vertices (a symmetry-line vertex of a double cover sums both
// sheets), 2 pi at inserted vertices and pi at inserted vertices on the boundary
std::vector<double> refined_targets(Mesh& refined, const PP::Metric_targets& targets, const Triangulation& t)
{
  const auto input_vertex = PP::vertex_input_vertex_map(refined);
  std::vector<double> out(num_vertices(refined));
  for (auto v : vertices(refined)) {
    const std::size_t s = get(input_vertex, v);
    const bool border = refined.is_border(v, true);
    if (s == PP::Refined_mesh_property_names::no_index) out[v.idx()] = border ? pi : 2 * pi;
    else out[v.idx()] = t.is_symmetry_line_vertex(static_cast<int>(s)) ? targets.vertex_angles[s] / 2
                                                                          : targets.vertex_angles[s];
  }
  return out;
}

PP::Parameterization_validation layout_and_validate(const std::string& name, PP::Layout_options options,
                                                    PP::Layout_report* report_out = nullptr,
                                                    Mesh* refined_out = nullptr,
                                                    const PP::Newton_options& newton = PP::Newton_options())
{
  const Mesh mesh = penner_test::load_mesh(name);
  Triangulation t(mesh);
  const Seamless_run run = solve_mesh(mesh, t, newton);
  EXPECT_TRUE(run.solve.ok()) << name << ": " << PP::to_string(run.solve.status);
  Mesh refined;
  const PP::Layout_report report = PP::compute_seamless_layout(mesh, t, run.solve.lambda, refined, options);
  PP::Validation_options<penner_test::Point> vo;
  vo.target_cone_angles = refined_targets(refined, run.targets, t);
  const PP::Parameterization_validation v = PP::validate_parameterization(refined, PP::halfedge_uv_map(refined), vo);
  std::cout << name << ": " << report.flips << " flips, " << report.crossings << " crossings, " << v.faces
            << " faces, inverted " << v.inverted << ", degenerate " << v.degenerate << ", seam angle "
            << v.max_seam_angle_error << ", seam length " << v.max_seam_length_error << ", cone "
            << v.max_cone_error << ", min angle " << v.min_uv_angle << ", high precision "
            << report.used_high_precision << " (" << report.high_precision_reason << "), "
            << report.seconds_overlay << " s overlay, " << report.seconds_layout << " s layout\n";
  if (report_out) *report_out = report;
  if (refined_out) *refined_out = refined;
  return v;
}

void expect_valid_map(const PP::Parameterization_validation& v)
{
  EXPECT_EQ(v.inverted, 0u);
  EXPECT_EQ(v.degenerate, 0u);
  EXPECT_EQ(v.non_finite_uv, 0u);
  EXPECT_LE(v.max_seam_angle_error, 1e-10);
  EXPECT_LE(v.max_seam_length_error, 1e-10);
  EXPECT_LE(v.max_cone_error, 1e-10);
}

} // namespace

// The tracker's data structure stays consistent through thousands of random Ptolemy flips and
// returns to the input edges when the flips are undone in reverse order.
TEST(LayoutOverlay, TrackerSurvivesRandomFlipsAndUndo)
{
  const Mesh mesh = penner_test::load_mesh("sphere.off");
  Triangulation t(mesh);
  t.reset(penner_test::perturbed(t, 0.3, 7));
  PP::internal::Overlay_tracker<double> tracker(t.connectivity(), t.lambdas());
  std::mt19937 rng(3);
  std::vector<std::pair<int, bool>> done;
  for (int k = 0; k < 600; ++k) {
    const int h = static_cast<int>(rng() % static_cast<unsigned>(t.number_of_halfedges()));
    const auto& c = tracker.connectivity();
    if (c.face(h) == c.face(h ^ 1)) continue;
    tracker.flip(h, false);
    done.emplace_back(h, false);
    if (k % 50 == 0) {
      ASSERT_EQ(tracker.check(), "") << "after " << k << " flips, " << tracker.order_violations() << " order violations";
    }
  }
  ASSERT_EQ(tracker.check(), "");
  std::cout << tracker.number_of_nodes() << " crossings after " << done.size() << " random flips, "
            << tracker.order_violations() << " order violations\n";
  EXPECT_GT(tracker.number_of_nodes(), 100u);
  EXPECT_EQ(tracker.order_violations(), 0u);
  for (auto it = done.rbegin(); it != done.rend(); ++it) tracker.flip(it->first, true);
  ASSERT_EQ(tracker.check(), "");
  EXPECT_EQ(tracker.number_of_nodes(), 0u);
  for (int e = 0; e < t.number_of_edges(); ++e) {
    EXPECT_EQ(tracker.coincident_halfedge(e), 2 * e);
    EXPECT_NEAR(tracker.lambda(e), t.lambdas()[e], 1e-9);
  }
}

// Replaying the triangulation's own Delaunay flips in the tracker gives the same coordinates.
TEST(LayoutOverlay, ReplayMatchesTheTriangulation)
{
  const Mesh mesh = penner_test::load_mesh("eight.off");
  Triangulation t(mesh);
  t.reset(penner_test::perturbed(t, 1.0, 11));
  PP::internal::Overlay_tracker<double> tracker(t.connectivity(), t.lambdas());
  ASSERT_TRUE(t.make_delaunay().success);
  tracker.replay(t.flip_sequence());
  ASSERT_EQ(tracker.check(), "");
  double diff = 0.;
  for (int e = 0; e < t.number_of_edges(); ++e) diff = std::max(diff, std::abs(tracker.lambda(e) - t.lambdas()[e]));
  std::cout << t.flip_sequence().flips.size() << " flips, " << tracker.number_of_nodes() << " crossings, max lambda difference "
            << diff << "\n";
  EXPECT_LE(diff, 1e-10);
  EXPECT_GT(tracker.number_of_nodes(), 0u);
}

TEST(LayoutOverlay, SphereMapIsSeamlessAndPositive)
{
  expect_valid_map(layout_and_validate("sphere.off", PP::Layout_options()));
}

// The named-parameter overloads of the layout and of the validation give what their options give.
TEST(LayoutOverlay, NamedParametersSetTheOptions)
{
  const Mesh mesh = penner_test::load_mesh("eight.off"); // a metric whose Delaunay edges cross the input's
  Triangulation t(mesh);
  const Seamless_run run = solve_mesh(mesh, t);
  ASSERT_TRUE(run.solve.ok());
  PP::Layout_options options;
  options.simplify = false;
  options.precision = PP::Layout_options::Precision::double_only;
  Mesh by_options, by_name, simplified;
  const PP::Layout_report a = PP::compute_seamless_layout(mesh, t, run.solve.lambda, by_options, options);
  const PP::Layout_report b = PP::compute_seamless_layout(
    mesh, t, run.solve.lambda, by_name,
    PP::parameters::layout_precision(PP::Layout_options::Precision::double_only, CGAL::parameters::do_collapse(false)));
  const PP::Layout_report c = PP::compute_seamless_layout(mesh, t, run.solve.lambda, simplified);
  EXPECT_EQ(a.faces, b.faces);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(b.removed_by_simplification, 0u);
  EXPECT_GT(c.removed_by_simplification, 0u);
  EXPECT_LT(c.faces, b.faces);

  PP::Validation_options<penner_test::Point> vo;
  vo.target_cone_angles = refined_targets(by_name, run.targets, t);
  const auto uv = PP::halfedge_uv_map(by_name);
  const PP::Parameterization_validation va = PP::validate_parameterization(by_name, uv, vo);
  const PP::Parameterization_validation vb =
    PP::validate_parameterization(by_name, uv, PP::parameters::cone_angles(vo.target_cone_angles));
  EXPECT_TRUE(va.valid);
  EXPECT_TRUE(vb.valid);
  EXPECT_EQ(va.max_cone_error, vb.max_cone_error);
  EXPECT_EQ(va.max_seam_angle_error, vb.max_seam_angle_error);
  // a tolerance below the round-off of the map: the same errors are now violations
  const PP::Parameterization_validation strict =
    PP::validate_parameterization(by_name, uv, PP::parameters::cone_angles(vo.target_cone_angles).accuracy(1e-300));
  EXPECT_EQ(strict.max_seam_angle_error, va.max_seam_angle_error);
  EXPECT_GT(strict.cone_violations + strict.seam_rotation_violations, 0u);
  EXPECT_FALSE(strict.valid);
  // without the targets every vertex should be flat, and the cones are not
  const PP::Parameterization_validation flat = PP::validate_parameterization(by_name, uv);
  EXPECT_GT(flat.cone_violations, 0u);
  EXPECT_GT(flat.max_cone_error, CGAL_PI / 2 - 1e-9);
  EXPECT_FALSE(flat.valid);
}

TEST(LayoutOverlay, CubeMapIsSeamlessAndPositive)
{
  expect_valid_map(layout_and_validate("cube.off", PP::Layout_options()));
}

TEST(LayoutOverlay, TorusMapIsSeamlessAndPositive)
{
  expect_valid_map(layout_and_validate("pipe.off", PP::Layout_options()));
}

TEST(LayoutOverlay, MeshWithBoundaryMapIsSeamlessAndPositive)
{
  expect_valid_map(layout_and_validate("mushroom.off", PP::Layout_options()));
}

// The output is the input refined: every input vertex once, the refined faces cover the input faces.
TEST(LayoutOverlay, RefinedMeshKeepsTheInput)
{
  const Mesh mesh = penner_test::load_mesh("mushroom.off");
  Mesh refined;
  PP::Layout_report report;
  layout_and_validate("mushroom.off", PP::Layout_options(), &report, &refined);
  const auto input_vertex = PP::vertex_input_vertex_map(refined);
  const auto input_face = PP::face_input_face_map(refined);
  std::vector<int> seen(num_vertices(mesh), 0);
  for (auto v : vertices(refined)) {
    const std::size_t s = get(input_vertex, v);
    if (s == PP::Refined_mesh_property_names::no_index) continue;
    ASSERT_LT(s, num_vertices(mesh));
    ++seen[s];
    EXPECT_EQ(refined.point(v), mesh.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(s))));
  }
  for (int c : seen) EXPECT_EQ(c, 1);
  EXPECT_LE(num_vertices(refined) - num_vertices(mesh), report.crossings);
  // the refined faces of every input face have the input face's area
  std::vector<double> area(num_faces(mesh), 0.);
  for (auto f : faces(refined)) {
    auto h = refined.halfedge(f);
    area[get(input_face, f)] += std::sqrt(CGAL::squared_area(refined.point(refined.source(h)), refined.point(refined.target(h)),
                                                             refined.point(refined.target(refined.next(h)))));
  }
  for (auto f : faces(mesh)) {
    auto h = mesh.halfedge(f);
    const double a = std::sqrt(CGAL::squared_area(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                                                  mesh.point(mesh.target(mesh.next(h)))));
    EXPECT_NEAR(area[f.idx()], a, 1e-9 * a + 1e-15);
  }
}

#ifdef CGAL_PENNER_HAS_MPFR
// The MPFR layout, forced, gives the same map as the double one.
TEST(LayoutOverlay, HighPrecisionGivesTheSameMap)
{
  PP::Layout_options double_only;
  double_only.precision = PP::Layout_options::Precision::double_only;
  PP::Layout_options high;
  high.precision = PP::Layout_options::Precision::high;
  Mesh a, b;
  PP::Layout_report ra, rb;
  layout_and_validate("eight.off", double_only, &ra, &a);
  expect_valid_map(layout_and_validate("eight.off", high, &rb, &b));
  EXPECT_GT(rb.crossings, 100u);
  EXPECT_TRUE(rb.used_high_precision);
  EXPECT_FALSE(ra.used_high_precision);
  ASSERT_EQ(num_faces(a), num_faces(b));
  ASSERT_EQ(num_vertices(a), num_vertices(b));
  const auto ua = PP::halfedge_uv_map(a), ub = PP::halfedge_uv_map(b);
  double diff = 0.;
  for (auto h : halfedges(a)) {
    if (a.is_border(h)) continue;
    diff = std::max(diff, std::sqrt(CGAL::squared_distance(ua[h], ub[Mesh::Halfedge_index(h.idx())])));
  }
  for (auto v : vertices(a)) diff = std::max(diff, std::sqrt(CGAL::squared_distance(a.point(v), b.point(v))));
  std::cout << "double vs MPFR: max difference " << diff << "\n";
  EXPECT_LE(diff, 1e-10);
}
#endif

#ifdef CGAL_PENNER_HAS_MPFR
// A case that needs it: on the camel, with the metric Newton returns without polishing and with the
// descent test on every trial (its last steps halved, manual, section PennerNewtonDetails), the double
// layout misses the 1e-10 seam accuracy, so the automatic mode reruns in MPFR and the map then passes
// every check.
TEST(LayoutOverlay, AutomaticPrecisionRepairsTheCamel)
{
  PP::Newton_options unpolished;
  unpolished.polish_steps = 0;
  unpolished.strong_decrease = 0.;
  PP::Layout_options double_only;
  double_only.precision = PP::Layout_options::Precision::double_only;
  PP::Layout_report rd, ra;
  const PP::Parameterization_validation vd = layout_and_validate("camel.off", double_only, &rd, nullptr, unpolished);
  EXPECT_FALSE(rd.used_high_precision);
  EXPECT_GT(std::max(vd.max_seam_angle_error, vd.max_seam_length_error), 1e-10)
    << "the double layout is accurate enough here: this test no longer exercises the MPFR rerun";
  const PP::Parameterization_validation va =
    layout_and_validate("camel.off", PP::Layout_options(), &ra, nullptr, unpolished);
  EXPECT_TRUE(ra.used_high_precision);
  EXPECT_EQ(ra.high_precision_reason, "seam error above tolerance");
  expect_valid_map(va);
}
#endif

// Feature flags of the input edges carry over to the refined edges that lie on them: the flagged
// refined edges cover the flagged input edges exactly (same total 3D length).
TEST(LayoutOverlay, FeatureFlagsFollowTheInputEdges)
{
  Mesh mesh = penner_test::load_mesh("eight.off");
  auto is_feature = get(CGAL::edge_is_feature, mesh);
  double input_length = 0.;
  std::size_t flagged = 0;
  for (auto e : edges(mesh)) {
    if (e.idx() % 7 != 0) continue;
    put(is_feature, e, true);
    ++flagged;
    input_length += std::sqrt(CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1))));
  }
  Triangulation t(mesh);
  const Seamless_run run = solve_mesh(mesh, t);
  ASSERT_TRUE(run.solve.ok());
  for (const bool simplify : {false, true}) {
    PP::Layout_options options;
    options.simplify = simplify;
    Mesh refined;
    PP::compute_seamless_layout(mesh, t, run.solve.lambda, refined, options);
    auto refined_feature = get(CGAL::edge_is_feature, refined);
    const auto input_edge = PP::edge_input_edge_map(refined);
    double refined_length = 0.;
    std::size_t refined_flagged = 0;
    for (auto e : edges(refined)) {
      if (!get(refined_feature, e)) continue;
      ++refined_flagged;
      const std::size_t ie = get(input_edge, e);
      ASSERT_NE(ie, PP::Refined_mesh_property_names::no_index);
      EXPECT_TRUE(get(is_feature, Mesh::Edge_index(static_cast<Mesh::size_type>(ie))));
      refined_length +=
        std::sqrt(CGAL::squared_distance(refined.point(refined.vertex(e, 0)), refined.point(refined.vertex(e, 1))));
    }
    std::cout << (simplify ? "simplified: " : "overlay: ") << refined_flagged << " flagged refined edges on " << flagged
              << " flagged input edges\n";
    EXPECT_GE(refined_flagged, flagged);
    EXPECT_NEAR(refined_length, input_length, 1e-9 * input_length);
  }
}
