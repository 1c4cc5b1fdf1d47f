// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The constraint system of the seamless metric solver: exactly the independent rows (rank of J equals
// its row count), J matches finite differences of F, several components in one call, and failures are
// reported.

#include "solver_test_support.h"

#include <CGAL/boost/graph/copy_face_graph.h>

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>

namespace {

using namespace solver_test;

Mesh torus_with_holes()
{
  // pipe.off with three separated faces removed: genus 1, three boundary loops
  const Mesh torus = penner_test::load_mesh("pipe.off");
  return penner_test::with_holes(torus, {0, 100, 200});
}

Mesh disjoint_union(const std::vector<Mesh>& parts)
{
  Mesh all;
  for (const Mesh& part : parts) CGAL::copy_face_graph(part, all);
  return all;
}

// expected rows: per closed component V - 1 + 2g; per component with boundary (through the double cover)
// V_interior + V_boundary - 1 + 2g + (N_b - 1)
struct Rank_case
{
  std::string name;
  Mesh mesh;
};

std::vector<Rank_case> rank_cases()
{
  return {{"tetrahedron", tetrahedron()},
          {"sphere", penner_test::load_mesh("sphere.off")},
          {"eight", penner_test::load_mesh("eight.off")},
          {"nefertiti", penner_test::load_mesh("nefertiti.off")},
          {"torus_with_holes", torus_with_holes()},
          {"tetrahedron_and_eight", disjoint_union({tetrahedron(), penner_test::load_mesh("eight.off")})}};
}

TEST(Solver_system, ConstraintCountIsTheRankOfTheJacobian)
{
  for (const Rank_case& c : rank_cases()) {
    SCOPED_TRACE(c.name);
    Triangulation t(c.mesh);
    const Field_targets ft = field_targets(c.mesh, t);
    PP::Metric_constraint_system system(t, ft.targets);
    Eigen::VectorXd F;
    Eigen::SparseMatrix<double> J;
    // at the input and at a perturbed point (other Delaunay connectivity)
    for (unsigned seed : {0u, 7u}) {
      const Eigen::VectorXd lambda = seed ? penner_test::perturbed(t, 0.3, seed) : Eigen::VectorXd(t.initial_coordinates());
      ASSERT_TRUE(system.evaluate(lambda, F, &J).delaunay_succeeded);
      ASSERT_EQ(J.rows(), system.number_of_rows());
      EXPECT_EQ(numerical_rank(Eigen::MatrixXd(J)), system.number_of_rows());
    }
    // the count itself: vertex representatives less one per component, plus the loops
    int representatives = 0;
    for (int v = 0; v < t.number_of_vertices(); ++v) representatives += t.vertex_reflection(v) >= v;
    EXPECT_EQ(system.number_of_vertex_rows(), representatives - static_cast<int>(system.dropped_vertices().size()));
    for (int v : system.dropped_vertices()) EXPECT_FALSE(t.is_symmetry_line_vertex(v));
    RecordProperty(c.name + "_rows", system.number_of_rows());
  }
}

TEST(Solver_system, LoopCountsPerTopology)
{
  {
    const Mesh mesh = penner_test::load_mesh("eight.off");
    Triangulation t(mesh);
    EXPECT_EQ(field_targets(mesh, t).targets.loops.size(), 4u); // 2g, g = 2
  }
  {
    const Mesh mesh = torus_with_holes();
    Triangulation t(mesh);
    EXPECT_EQ(field_targets(mesh, t).targets.loops.size(), 4u); // 2g sheet loops + (3 - 1) boundary loops
  }
  {
    const Mesh mesh = disjoint_union({tetrahedron(), penner_test::load_mesh("eight.off"), penner_test::load_mesh("sphere.off")});
    Triangulation t(mesh);
    const Field_targets ft = field_targets(mesh, t);
    EXPECT_EQ(ft.targets.loops.size(), 4u);
    PP::Metric_constraint_system system(t, ft.targets);
    EXPECT_EQ(system.number_of_components(), 3);
    EXPECT_EQ(system.dropped_vertices().size(), 3u);
    EXPECT_EQ(system.number_of_rows(), t.number_of_vertices() - 3 + 4);
  }
}

// The Jacobian against central differences of F along random directions, at perturbed coordinates
// where the Delaunay connectivity differs from the input's (so that the flip Jacobian matters).
TEST(Solver_system, JacobianMatchesFiniteDifferences)
{
  std::size_t flipped_cases = 0;
  for (const Rank_case& c : rank_cases()) {
    SCOPED_TRACE(c.name);
    Triangulation t(c.mesh);
    const Field_targets ft = field_targets(c.mesh, t);
    PP::Metric_constraint_system system(t, ft.targets);
    const Eigen::VectorXd lambda = penner_test::perturbed(t, 0.6, 3);
    Eigen::VectorXd F, Fp, Fm;
    Eigen::SparseMatrix<double> J;
    const PP::Metric_evaluation e = system.evaluate(lambda, F, &J);
    ASSERT_TRUE(e.delaunay_succeeded);
    flipped_cases += e.flips > 0;
    std::mt19937 rng(11);
    std::normal_distribution<double> normal;
    for (int k = 0; k < 3; ++k) {
      Eigen::VectorXd direction(lambda.size());
      for (Eigen::Index i = 0; i < direction.size(); ++i) direction[i] = normal(rng);
      direction.normalize();
      const double h = 1e-6;
      system.evaluate(lambda + h * direction, Fp);
      system.evaluate(lambda - h * direction, Fm);
      const Eigen::VectorXd fd = (Fp - Fm) / (2 * h);
      const Eigen::VectorXd analytic = J * direction;
      EXPECT_LT((fd - analytic).cwiseAbs().maxCoeff(), 1e-6 * (1. + analytic.cwiseAbs().maxCoeff()));
    }
  }
  // the flip Jacobian is exercised on most meshes (a tetrahedron has little room for flips)
  EXPECT_GE(flipped_cases, 4u);
}

// The long double residual of Metric_constraint_system::extended_precision_values(): with no correction it
// is the double F to round-off; a correction c of the current edge coordinates moves it by
// (dF/dlambda~) c to first order (the Jacobian of the current edges, not chained through the flips);
// and the angle error sum, the seam bound of Newton_options::polish_sum_tolerance, sums |F|.
TEST(Solver_system, ExtendedPrecisionResidual)
{
  for (const char* name : {"sphere.off", "eight.off"}) {
    SCOPED_TRACE(name);
    const Mesh mesh = penner_test::load_mesh(name);
    Triangulation t(mesh);
    const Field_targets ft = field_targets(mesh, t);
    PP::Metric_constraint_system system(t, ft.targets);
    Eigen::VectorXd F, Fx, Fc;
    ASSERT_TRUE(system.evaluate(penner_test::perturbed(t, 0.2, 3), F).delaunay_succeeded);
    const auto dropped = system.extended_precision_values({}, Fx);
    ASSERT_EQ(Fx.size(), F.size());
    EXPECT_LT((Fx - F).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_NEAR(dropped.max, system.max_dropped_vertex_error(), 1e-13);
    const double row_sum = F.head(system.number_of_vertex_rows() + system.number_of_loop_rows()).cwiseAbs().sum();
    EXPECT_NEAR(system.angle_row_error_sum(F), row_sum, 1e-14);
    // the sum over the dropped vertices (one per component) in long double and in double
    EXPECT_NEAR(system.angle_error_sum(F), row_sum + dropped.sum, 1e-12);
    EXPECT_GE(dropped.sum, dropped.max);

    // first order in a correction of the current edge coordinates
    std::mt19937 random(11);
    std::uniform_real_distribution<double> uniform(-1., 1.);
    const double size = 1e-7;
    std::vector<double> correction(static_cast<std::size_t>(t.number_of_edges()));
    Eigen::VectorXd c(t.number_of_edges());
    for (int e = 0; e < t.number_of_edges(); ++e) c[e] = correction[static_cast<std::size_t>(e)] = size * uniform(random);
    system.extended_precision_values(correction, Fc);
    // dF/dlambda~ of the angle rows: the corner-angle Jacobian of the current edges summed per row
    const Eigen::SparseMatrix<double> dangle = t.corner_angle_jacobian_current();
    const Eigen::VectorXd dcorner = dangle * c;
    std::vector<double> dsum(static_cast<std::size_t>(t.number_of_vertices()), 0.);
    for (int h = 0; h < t.number_of_halfedges(); ++h)
      dsum[static_cast<std::size_t>(t.connectivity().target(t.connectivity().next(h)))] += dcorner[h];
    // each vertex row against its prediction: first order, the rest is second order in c (1e-14)
    double largest_predicted = 0., largest_mismatch = 0.;
    for (int v = 0; v < t.number_of_vertices(); ++v) {
      const int r = system.vertex_rows()[static_cast<std::size_t>(v)];
      if (r < 0) continue; // dropped
      largest_predicted = (std::max)(largest_predicted, std::abs(dsum[static_cast<std::size_t>(v)]));
      largest_mismatch = (std::max)(largest_mismatch, std::abs(Fc[r] - Fx[r] - dsum[static_cast<std::size_t>(v)]));
    }
    EXPECT_GT(largest_predicted, 1e-8); // the test moves the rows
    EXPECT_LT(largest_mismatch, 1e-13);
  }
}

TEST(Solver_system, SeveralComponentsInOneCall)
{
  const Mesh mesh = disjoint_union({tetrahedron(), penner_test::load_mesh("eight.off"), penner_test::load_mesh("nefertiti.off")});
  Triangulation t(mesh);
  ASSERT_TRUE(t.is_double_cover()); // one component has a boundary, so the whole mesh is doubled
  const Field_targets ft = field_targets(mesh, t);
  const PP::Metric_result result = PP::solve_seamless_metric(t, ft.targets);
  EXPECT_EQ(result.status, PP::Metric_result::Status::converged) << PP::to_string(result.status);
  EXPECT_LE(result.max_error, 1e-10);
  const Measured_errors m = measure_constraints(t, ft.targets, result.lambda);
  EXPECT_LT(m.max_vertex_error, 1e-9);
  EXPECT_LT(m.max_loop_error, 1e-9);
}

TEST(Solver_system, SeveralClosedComponentsInOneCall)
{
  const Mesh mesh = disjoint_union({tetrahedron(), penner_test::load_mesh("eight.off"), penner_test::load_mesh("pipe.off")});
  Triangulation t(mesh);
  ASSERT_FALSE(t.is_double_cover());
  const Field_targets ft = field_targets(mesh, t);
  EXPECT_EQ(ft.targets.dropped_torus_loops, 2u); // the cone-free torus
  const PP::Metric_result result = PP::solve_seamless_metric(t, ft.targets);
  EXPECT_EQ(result.status, PP::Metric_result::Status::converged) << PP::to_string(result.status);
  EXPECT_EQ(result.number_of_vertex_constraints, std::size_t(t.number_of_vertices() - 3));
  EXPECT_EQ(result.number_of_loop_constraints, 4u);
  const Measured_errors m = measure_constraints(t, ft.targets, result.lambda);
  EXPECT_LT(m.max_vertex_error, 1e-9);
  EXPECT_LT(m.max_loop_error, 1e-9);
}

TEST(Solver_system, TorusWithHolesConverges)
{
  const Mesh mesh = torus_with_holes();
  Triangulation t(mesh);
  const Field_targets ft = field_targets(mesh, t);
  EXPECT_LT(ft.targets.max_loop_rounding_error, 1e-6);
  const PP::Metric_result result = PP::solve_seamless_metric(t, ft.targets);
  EXPECT_EQ(result.status, PP::Metric_result::Status::converged) << PP::to_string(result.status);
  const Measured_errors m = measure_constraints(t, ft.targets, result.lambda);
  EXPECT_LT(m.max_vertex_error, 1e-9);
  EXPECT_LT(m.max_loop_error, 1e-9);
}

// A loop given twice with contradicting targets makes J J^T singular and the linearized system
// inconsistent: the solver must say so instead of stepping with garbage.
TEST(Solver_system, DependentRowsAreReported)
{
  const Mesh mesh = penner_test::load_mesh("eight.off");
  Triangulation t(mesh);
  Field_targets ft = field_targets(mesh, t);
  ft.targets.loops.push_back(ft.targets.loops.front());
  ft.targets.loop_holonomies.push_back(ft.targets.loop_holonomies.front() + penner_test::pi / 2);
  const PP::Metric_result result = PP::solve_seamless_metric(t, ft.targets);
  EXPECT_EQ(result.status, PP::Metric_result::Status::linear_solver_failed) << PP::to_string(result.status);
}

TEST(Solver_system, IterationLogAndVisitor)
{
  const Mesh mesh = penner_test::load_mesh("sphere.off");
  Triangulation t(mesh);
  const Field_targets ft = field_targets(mesh, t);
  std::size_t calls = 0;
  const PP::Metric_result result = PP::solve_seamless_metric(t, ft.targets, PP::Newton_options(),
                                                             [&](const PP::Newton_iteration_record& r) {
                                                               EXPECT_EQ(r.iteration, calls);
                                                               return ++calls < 3;
                                                             });
  EXPECT_EQ(result.status, PP::Metric_result::Status::aborted_by_visitor);
  EXPECT_EQ(calls, 3u);
  ASSERT_EQ(result.log.size(), 3u);
  for (std::size_t i = 1; i < result.log.size(); ++i) {
    EXPECT_LE(result.log[i].error_norm, result.log[i - 1].error_norm);
    EXPECT_GT(result.log[i].step_size, 0.);
    EXPECT_GT(result.log[i].min_angle, 0.);
  }
  // an iteration cap
  PP::Newton_options options;
  options.max_iterations = 1;
  const PP::Metric_result capped = PP::solve_seamless_metric(t, ft.targets, options);
  EXPECT_EQ(capped.status, PP::Metric_result::Status::not_converged);
  EXPECT_EQ(capped.newton_iterations, 1u);
  // a time cap
  options = PP::Newton_options();
  options.max_seconds = 0.;
  const PP::Metric_result timed_out = PP::solve_seamless_metric(t, ft.targets, options);
  EXPECT_EQ(timed_out.status, PP::Metric_result::Status::not_converged);
  EXPECT_EQ(timed_out.newton_iterations, 0u);
  EXPECT_EQ(timed_out.lambda.size(), t.number_of_coordinates());
}

TEST(Solver_system, TargetsThatDoNotFitAreRejected)
{
  const Mesh mesh = penner_test::load_mesh("eight.off");
  Triangulation t(mesh);
  Field_targets ft = field_targets(mesh, t);
  PP::Metric_targets wrong_size = ft.targets;
  wrong_size.vertex_angles.pop_back();
  EXPECT_THROW(PP::Metric_constraint_system(t, wrong_size), std::invalid_argument);
  PP::Metric_targets no_holonomy = ft.targets;
  no_holonomy.loop_holonomies.pop_back();
  EXPECT_THROW(PP::Metric_constraint_system(t, no_holonomy), std::invalid_argument);
  PP::Metric_targets broken_loop = ft.targets;
  broken_loop.loops.front().pop_back();
  EXPECT_THROW(PP::Metric_constraint_system(t, broken_loop), std::invalid_argument);
}

// The preprocessing of Capouellez and Zorin: a start with a very bad Delaunay triangle is pulled toward
// the regular coordinates until the circumradius/inradius ratio is below the threshold.
TEST(Solver_system, InterpolationTowardRegularCoordinates)
{
  const Mesh mesh = penner_test::load_mesh("sphere.off");
  Triangulation t(mesh);
  const Field_targets ft = field_targets(mesh, t);
  Eigen::VectorXd start = t.initial_coordinates();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-15., 15.);
  for (Eigen::Index i = 0; i < start.size(); ++i) start[i] += u(rng);
  PP::Metric_constraint_system system(t, ft.targets);
  Eigen::VectorXd F;
  ASSERT_GT(system.evaluate(start, F).max_circumradius_ratio, 1e3);
  const PP::Metric_result result = PP::solve_seamless_metric(t, ft.targets, PP::Newton_options(), {}, start);
  EXPECT_GT(result.interpolation_steps, 0u);
  EXPECT_EQ(result.status, PP::Metric_result::Status::converged) << PP::to_string(result.status);
}

// A target far below what the neighbourhood allows squeezes triangles: the optional quality stop ends
// the run with its own status instead of iterating toward a degenerate metric.
TEST(Solver_system, QualityStopOnDegeneratingMetric)
{
  const Mesh mesh = penner_test::load_mesh("sphere.off");
  Triangulation t(mesh);
  Field_targets ft = field_targets(mesh, t);
  PP::Metric_constraint_system system(t, ft.targets);
  // a vertex with a row gets a hopeless target
  const int v = system.dropped_vertices().front() == 0 ? 1 : 0;
  ft.targets.vertex_angles[v] = 0.; // corner angles are positive: unreachable
  PP::Newton_options options;
  options.stop_circumradius_ratio = 1e3;
  options.max_iterations = 200;
  const PP::Metric_result result = PP::solve_seamless_metric(t, ft.targets, options);
  EXPECT_EQ(result.status, PP::Metric_result::Status::degenerate_metric) << PP::to_string(result.status);
  EXPECT_GT(result.max_error, 1e-10);
}

TEST(Solver_system, StatusNamesAreDistinct)
{
  using S = PP::Metric_result::Status;
  std::set<std::string> names;
  for (S s : {S::converged, S::not_converged, S::line_search_failed, S::stalled, S::linear_solver_failed,
              S::delaunay_failed, S::degenerate_metric, S::aborted_by_visitor, S::not_run}) {
    ASSERT_NE(PP::to_string(s), nullptr);
    names.insert(PP::to_string(s));
  }
  EXPECT_EQ(names.size(), 9u);
}

} // namespace
