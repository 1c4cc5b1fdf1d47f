// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The seamless metric solver converges to 1e-10 on small closed meshes and a mesh with boundary, and
// the final metric satisfies every vertex and loop constraint when measured independently.

#include "solver_test_support.h"

#include <gtest/gtest.h>

namespace {

using namespace solver_test;

struct Solver_run
{
  PP::Metric_result result;
  Measured_errors measured;
  Field_targets field;
};

Solver_run solve_with_field(const Mesh& mesh, Triangulation& t)
{
  Solver_run run;
  run.field = field_targets(mesh, t);
  EXPECT_LT(run.field.targets.max_loop_rounding_error, 1e-6);
  run.result = PP::solve_seamless_metric(t, run.field.targets);
  EXPECT_EQ(run.result.status, PP::Metric_result::Status::converged) << PP::to_string(run.result.status);
  EXPECT_LE(run.result.max_error, 1e-10);
  EXPECT_EQ(run.result.log.size(), run.result.newton_iterations + 1);
  // one factorization per Newton step, at most one more for a rejected polishing step and one for the
  // extended-precision refinement
  EXPECT_GE(run.result.linear_solves, run.result.newton_iterations);
  EXPECT_LE(run.result.linear_solves, run.result.newton_iterations + 2);
  // the refinement (Newton_options::extended_precision_steps) brings the sum of the angle errors, the
  // bound on the layout's seam and cone errors, to the round-off of long double sums
  EXPECT_GE(run.result.extended_angle_error_sum, 0.);
  EXPECT_LE(run.result.extended_angle_error_sum, (std::max)(1e-14, run.result.angle_error_sum));
  EXPECT_LT(run.result.extended_max_error, 1e-14);
  EXPECT_EQ(run.result.lambda_correction.size(), static_cast<std::size_t>(t.number_of_edges()));
  for (const double c : run.result.lambda_correction) EXPECT_LT(std::abs(c), 1e-11);
  run.measured = measure_constraints(t, run.field.targets, run.result.lambda);
  EXPECT_TRUE(run.measured.delaunay);
  // every vertex, the one dropped per component included, meets 1e-10 once the solution is polished
  EXPECT_LT(run.measured.max_vertex_error, 1e-10);
  EXPECT_LT(run.measured.max_loop_error, 1e-10);
  ::testing::Test::RecordProperty("newton_iterations", static_cast<int>(run.result.newton_iterations));
  ::testing::Test::RecordProperty("cones", static_cast<int>(number_of_cones(run.field.signature)));
  return run;
}

TEST(Solver_convergence, Tetrahedron)
{
  const Mesh mesh = tetrahedron();
  Triangulation t(mesh);
  const Solver_run run = solve_with_field(mesh, t);
  EXPECT_EQ(run.result.number_of_constraints, 3u); // four vertices, one dropped, genus 0
}

TEST(Solver_convergence, CubeWithFieldTargets)
{
  const Mesh mesh = penner_test::load_mesh("cube.off");
  Triangulation t(mesh);
  const Solver_run run = solve_with_field(mesh, t);
  EXPECT_EQ(run.result.number_of_loop_constraints, 0u);
  EXPECT_EQ(number_of_cones(run.field.signature), 8u);
  // the embedded cube already has its eight 3pi/2 corners: no step is needed from the input
  EXPECT_EQ(run.result.newton_iterations, 0u);

  // from perturbed coordinates Newton has to work for it
  const Eigen::VectorXd start = penner_test::perturbed(t, 0.5, 9);
  const PP::Metric_result perturbed = PP::solve_seamless_metric(t, run.field.targets, PP::Newton_options(), {}, start);
  EXPECT_EQ(perturbed.status, PP::Metric_result::Status::converged) << PP::to_string(perturbed.status);
  EXPECT_GT(perturbed.newton_iterations, 0u);
  const Measured_errors m = measure_constraints(t, run.field.targets, perturbed.lambda);
  EXPECT_LT(m.max_vertex_error, 1e-9);
}

TEST(Solver_convergence, Sphere)
{
  const Mesh mesh = penner_test::load_mesh("sphere.off");
  Triangulation t(mesh);
  const Solver_run run = solve_with_field(mesh, t);
  EXPECT_EQ(run.result.number_of_constraints, std::size_t(t.number_of_vertices() - 1));
  // the input is Delaunay and stays so: one pattern, one symbolic analysis for all the factorizations
  EXPECT_EQ(run.result.flips, 0u);
  EXPECT_EQ(run.result.symbolic_analyses, 1u);
  EXPECT_GT(run.result.linear_solves, 1u);
}

// A torus without cones: the loop rows are dropped (appendix C), every vertex is flat, and the metric
// found is a flat one close to the input's.
TEST(Solver_convergence, ConeFreeTorusStaysFlatAndClose)
{
  const Mesh mesh = penner_test::load_mesh("pipe.off");
  Triangulation t(mesh);
  const Solver_run run = solve_with_field(mesh, t);
  EXPECT_EQ(number_of_cones(run.field.signature), 0u);
  EXPECT_EQ(run.field.corrections.cone_free_torus_faces.size(), 1u);
  EXPECT_EQ(run.field.targets.dropped_torus_loops, 2u);
  EXPECT_EQ(run.result.number_of_loop_constraints, 0u);
  for (double a : run.field.targets.vertex_angles) EXPECT_NEAR(a, 2 * penner_test::pi, 1e-15);
  const double change = (run.result.lambda - t.initial_coordinates()).norm();
  const double relative = change / t.initial_coordinates().norm();
  ::testing::Test::RecordProperty("lambda_change", std::to_string(change));
  ::testing::Test::RecordProperty("lambda_relative_change", std::to_string(relative));
  std::cout << "pipe.off: ||lambda - lambda0|| = " << change << " (relative " << relative << ")\n";
  // the min-norm steps stay near the start: a flat metric exists within a small change of coordinates
  EXPECT_LT(relative, 0.5);
}

TEST(Solver_convergence, DoubleTorus)
{
  const Mesh mesh = penner_test::load_mesh("eight.off");
  Triangulation t(mesh);
  const Solver_run run = solve_with_field(mesh, t);
  EXPECT_EQ(run.result.number_of_loop_constraints, 4u);
}

TEST(Solver_convergence, MeshWithBoundary)
{
  const Mesh mesh = penner_test::load_mesh("nefertiti.off");
  Triangulation t(mesh);
  ASSERT_TRUE(t.is_double_cover());
  const Solver_run run = solve_with_field(mesh, t);
  EXPECT_EQ(run.result.number_of_loop_constraints, 0u); // a disk: no sheet loops, one boundary loop
}

} // namespace

namespace {

// The cones-file path: vertex targets from prescribed cone angles, loop targets the multiples of pi/2
// nearest to the input holonomy (no field).
TEST(Solver_convergence, PrescribedConesWithoutField)
{
  const Mesh mesh = penner_test::load_mesh("eight.off");
  Triangulation t(mesh);
  const Field_targets ft = field_targets(mesh, t);
  std::vector<double> cones(mesh.num_vertices(), 2 * penner_test::pi);
  for (const PP::Angle_target& a : ft.signature.targets) cones[a.vertex] = a.quarter_turns * penner_test::pi / 2;
  const PP::Holonomy_signature prescribed = PP::prescribed_signature(mesh, cones);
  const PP::Metric_targets targets = PP::compute_metric_targets(t, mesh, prescribed);
  ASSERT_EQ(targets.loops.size(), 4u);
  for (double k : targets.loop_holonomies) {
    const double quarters = k / (penner_test::pi / 2);
    EXPECT_NEAR(quarters, std::round(quarters), 1e-12);
  }
  const PP::Metric_result result = PP::solve_seamless_metric(t, targets);
  EXPECT_EQ(result.status, PP::Metric_result::Status::converged) << PP::to_string(result.status);
  const Measured_errors m = measure_constraints(t, targets, result.lambda);
  EXPECT_LT(m.max_vertex_error, 1e-9);
  EXPECT_LT(m.max_loop_error, 1e-9);
}

} // namespace
