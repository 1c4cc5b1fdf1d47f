// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The feature-aligned systems F^a (eq. 17) and F^h (section 7.1), Algorithm 1 and its fallbacks
// (section 7.2, appendix C): exact on the cube's own metric, convergence of the jittered cube measured
// independently of the solver, the relaxation's row counts and ranks, Algorithm 1 without warm start
// on CAD meshes, and each fallback forced once.

#include "feature_solver_test_support.h"

#include <Eigen/Dense>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

namespace {

using namespace feature_solver_test;

const double quarter = CGAL_PI / 2;

double max_abs(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.; }

int dense_rank(const Eigen::SparseMatrix<double>& J)
{
  // rank of J^T by column-pivoting QR: the rows of J are its columns
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Eigen::MatrixXd(J).transpose());
  qr.setThreshold(1e-10);
  return int(qr.rank());
}

TEST(Feature_system, CubeMetricSatisfiesTheFullSystem)
{
  auto p = make_pipeline("cube.off");
  EXPECT_GT(p->constraints.relaxed_edges.size(), 0u);
  Eigen::VectorXd F;
  const PP::Metric_evaluation e = p->system->evaluate(p->t->initial_coordinates(), F);
  EXPECT_TRUE(e.delaunay_succeeded);
  EXPECT_LT(max_abs(F), 1e-12) << "F^a of the cube's own metric";
  EXPECT_LT(p->system->max_dropped_vertex_error(), 1e-12);
  Eigen::VectorXd Fh;
  p->system->values(Row_set::hard, Fh);
  EXPECT_LT(max_abs(Fh), 1e-12) << "F^h relaxes F^a";
}

// counts of section 7.1 on the cube (8 corners with 3 feature edges each, a spanning tree of 7 hard
// edges, 5 soft ones): four sector rows become three per soft edge; each corner touching a soft edge
// has one joined group (two or three sectors), so groups = corners touching a soft edge.
TEST(Feature_system, RelaxationRowCountsOnTheCube)
{
  auto p = make_pipeline("cube.off");
  const PP::Metric_constraint_system& s = *p->system;
  const std::size_t soft = p->constraints.relaxed_edges.size();
  ASSERT_EQ(p->features.soft, soft);
  EXPECT_EQ(soft, 5u);
  EXPECT_EQ(std::size_t(s.number_of_rows(Row_set::full) - s.number_of_rows(Row_set::hard)), soft);
  // corners of the cube: input vertices with three feature edges
  std::set<std::size_t> corners_with_soft;
  for (const PP::Relaxed_feature_edge& e : p->constraints.relaxed_edges) {
    const Mesh::Edge_index edge(e.input_edge);
    corners_with_soft.insert(std::size_t(p->mesh.vertex(edge, 0)));
    corners_with_soft.insert(std::size_t(p->mesh.vertex(edge, 1)));
  }
  EXPECT_EQ(p->constraints.joined_groups.size(), corners_with_soft.size());
  // full vertex rows: one per interior vertex, one per Sigma vertex (sector), minus one per component
  std::size_t interior = 0, sectors = 0;
  for (Mesh::Vertex_index v : p->cut->mesh.vertices()) (p->cut->mesh.is_border(v) ? sectors : interior) += 1;
  EXPECT_EQ(std::size_t(s.number_of_rows(Row_set::full)),
            interior + sectors - p->cut->number_of_components + p->targets.loops.size() + p->features.feature_edges);
  EXPECT_EQ(sectors, 24u); // three sectors per corner; the refinement adds vertices inside the faces only
  // every relaxed row sums sectors on one side of its edge: at least one at each end
  for (const PP::Relaxed_feature_edge& e : p->constraints.relaxed_edges) EXPECT_GE(e.vertices.size(), 2u);
}

// The rows are structurally independent: full rank at a generic metric (the jittered cube, joint's
// embedded metric). At particular metrics they are not: on the cube's own metric its rectangle faces
// make the length rows around each of the three belts dependent in F^a (w_top = w_bottom on every face).
TEST(Feature_system, HardSystemHasFullRankOnCubeAndJoint)
{
  for (const char* name : {"cube.off", "joint.off"}) {
    SCOPED_TRACE(name);
    auto p = make_pipeline(name, std::string(name) == "cube.off" ? 0.003 : 0.);
    p->system->use_rows(Row_set::hard);
    Eigen::VectorXd F;
    Eigen::SparseMatrix<double> J;
    p->system->evaluate(p->t->initial_coordinates(), F, &J);
    EXPECT_EQ(dense_rank(J), int(J.rows())) << J.rows() << " rows, " << J.cols() << " columns";
  }
  auto cube = make_pipeline("cube.off");
  Eigen::VectorXd F;
  Eigen::SparseMatrix<double> J;
  cube->system->evaluate(cube->t->initial_coordinates(), F, &J);
  EXPECT_EQ(dense_rank(J), int(J.rows()) - 3) << "F^a at the cube's own metric: one dependency per belt";
  auto jittered = make_pipeline("cube.off", 0.003);
  jittered->system->evaluate(jittered->t->initial_coordinates(), F, &J);
  EXPECT_EQ(dense_rank(J), int(J.rows())) << "F^a at a generic metric";
}

// fandisk is too large for a dense QR in a test; the rank of J^h there is checked on the Gram matrix:
// a Cholesky factorization of J J^T without regularization succeeds only when the rows are independent.
TEST(Feature_system, HardSystemOfFandiskFactorizes)
{
  auto p = make_pipeline("fandisk.off");
  p->system->use_rows(Row_set::hard);
  Eigen::VectorXd F, d;
  Eigen::SparseMatrix<double, Eigen::RowMajor> J;
  p->system->evaluate(p->t->initial_coordinates(), F, nullptr, true);
  p->system->assemble_jacobian(J);
  PP::internal::Min_norm_step step;
  EXPECT_TRUE(step.compute(J, F, d));
  EXPECT_EQ(step.regularized_solves(), 0u);
  // and J d = -F (the linearized constraints are solved)
  EXPECT_LT(max_abs(J * d + F), 1e-8 * (1. + max_abs(F)));
}

// The jittered cube: Newton on F^a reaches 1e-10, and the result, measured by the law of cosines and by
// unfolding the Sigma strips (not by the solver's F), has right-angle corner sectors, straight edges
// and equal lengths on both sides of every feature edge.
TEST(Feature_system, JitteredCubeConvergesToTheCube)
{
  auto p = make_pipeline("cube.off", 0.003);
  Eigen::VectorXd F0;
  p->system->evaluate(p->t->initial_coordinates(), F0);
  EXPECT_GT(max_abs(F0), 1e-4) << "the jitter must move the metric off the constraints";
  const PP::Feature_metric_result r = PP::solve_feature_aligned_metric(*p->system);
  ASSERT_EQ(r.status, PP::Feature_metric_result::Status::all_constraints_met) << r.message;
  EXPECT_LE(r.max_full_error, 1e-10);
  Eigen::VectorXd F;
  p->system->evaluate(r.lambda, F);
  const std::vector<double> sums = law_of_cosines_angle_sums(*p->t);
  double worst_angle = 0.;
  for (int v = 0; v < p->t->number_of_vertices(); ++v) {
    const double target = p->targets.vertex_angles[std::size_t(v)];
    worst_angle = std::max(worst_angle, std::abs(sums[std::size_t(v)] - target));
    if (p->t->is_symmetry_line_vertex(v)) {
      // a sector: pi/2 at a cube corner, pi along an edge (doubled on the double cover)
      const double sector = sums[std::size_t(v)] / 2;
      EXPECT_TRUE(std::abs(sector - quarter) < 1e-9 || std::abs(sector - 2 * quarter) < 1e-9) << sector;
    }
  }
  EXPECT_LT(worst_angle, 1e-9);
  double worst_length = 0.;
  for (std::size_t k = 0; k < p->constraints.length_pairs.size(); ++k) {
    const double a = unfolded_segment_length(*p->t, p->system->paths()[2 * k]);
    const double b = unfolded_segment_length(*p->t, p->system->paths()[2 * k + 1]);
    worst_length = std::max(worst_length, std::abs(a - b) / std::max(a, b));
  }
  EXPECT_LT(worst_length, 1e-9);
  std::cout << "jittered cube: " << r.linear_solves() << " solves, angle error " << worst_angle << ", relative length error "
            << worst_length << "\n";
}

TEST(Feature_system, HardRowsVanishWhereTheFullSystemDoes)
{
  auto p = make_pipeline("joint.off");
  const PP::Feature_metric_result r = PP::solve_feature_aligned_metric(*p->system);
  ASSERT_EQ(r.status, PP::Feature_metric_result::Status::all_constraints_met) << r.message;
  Eigen::VectorXd Fa, Fh;
  p->system->values(Row_set::full, Fa);
  p->system->values(Row_set::hard, Fh);
  EXPECT_LE(max_abs(Fa), 1e-10);
  EXPECT_LE(max_abs(Fh), 2e-10); // a joined or relaxed row sums a few full rows
  EXPECT_EQ(Fa.size() - Fh.size(), Eigen::Index(p->constraints.relaxed_edges.size()));
}

TEST(Feature_system, RowsKnowTheirKindAndSource)
{
  auto p = make_pipeline("joint.off");
  const PP::Metric_constraint_system& s = *p->system;
  std::map<PP::Constraint_kind, std::size_t> full, hard;
  for (const PP::Constraint_row& r : s.rows(Row_set::full)) ++full[r.kind];
  for (const PP::Constraint_row& r : s.rows(Row_set::hard)) ++hard[r.kind];
  EXPECT_EQ(full[PP::Constraint_kind::length], p->features.feature_edges);
  EXPECT_EQ(full[PP::Constraint_kind::component_loop], p->targets.component_loops);
  EXPECT_EQ(full[PP::Constraint_kind::relaxed_edge], 0u);
  EXPECT_EQ(hard[PP::Constraint_kind::relaxed_edge], p->features.soft);
  EXPECT_EQ(hard[PP::Constraint_kind::joined_sectors], p->constraints.joined_groups.size());
  for (const PP::Constraint_row& r : s.rows(Row_set::hard)) {
    if (r.kind == PP::Constraint_kind::relaxed_edge) {
      ASSERT_LT(std::size_t(r.element), p->constraints.relaxed_edges.size());
      EXPECT_FALSE(p->constraints.length_pairs.empty());
    }
    if (r.kind == PP::Constraint_kind::sector) {
      EXPECT_TRUE(p->t->is_symmetry_line_vertex(r.element));
    }
    if (r.kind == PP::Constraint_kind::vertex) {
      EXPECT_FALSE(p->t->is_symmetry_line_vertex(r.element));
    }
  }
}

// Algorithm 1 from a partial warm start (5 Newton steps on F^a instead of 50, which would converge):
// the projection, then outer steps, on CAD meshes
// one test per mesh, so that ctest runs them side by side (each takes minutes under the sanitizers)
void expect_algorithm_one_meets_the_hard_constraints(const char* name)
{
  {
    SCOPED_TRACE(name);
    auto p = make_pipeline(name);
    PP::Feature_solve_options options;
    options.warm_start_iterations = 5;
    std::size_t outer = 0, projections = 0;
    const PP::Feature_solve_visitor visitor = [&](const PP::Feature_iteration_record& r) {
      outer += r.phase == PP::Feature_iteration_record::Phase::outer_step ? 1 : 0;
      projections += r.phase == PP::Feature_iteration_record::Phase::projection ? 1 : 0;
      return true;
    };
    const PP::Feature_metric_result r = PP::solve_feature_aligned_metric(*p->system, options, visitor);
    ASSERT_TRUE(r.has_metric()) << PP::to_string(r.status) << " " << r.message;
    EXPECT_LE(r.max_hard_error, 1e-10);
    EXPECT_GT(r.projections, 0u);
    EXPECT_GT(projections, 0u);
    EXPECT_EQ(outer, r.outer_iterations);
    EXPECT_LE(r.projection_solves + r.outer_solves, options.max_linear_solves + options.projection_iterations);
    EXPECT_FALSE(r.warm_start_converged);
    EXPECT_EQ(r.warm_start_iterations, 5u);
    // the hard system measured afresh at the result
    Eigen::VectorXd Fh;
    p->system->use_rows(Row_set::hard);
    p->system->evaluate(r.lambda, Fh);
    EXPECT_LE(max_abs(Fh), 1e-10);
    std::cout << name << ": " << PP::to_string(r.status) << " (" << PP::to_string(r.stop) << "), " << r.linear_solves()
              << " solves, max hard " << r.max_hard_error << ", max full " << r.max_full_error << "\n";
  }
}

TEST(Feature_solver, AlgorithmOneMeetsTheHardConstraintsOnJoint) { expect_algorithm_one_meets_the_hard_constraints("joint.off"); }
TEST(Feature_solver, AlgorithmOneMeetsTheHardConstraintsOnPart) { expect_algorithm_one_meets_the_hard_constraints("part.off"); }
TEST(Feature_solver, AlgorithmOneMeetsTheHardConstraintsOnFandisk) { expect_algorithm_one_meets_the_hard_constraints("fandisk.off"); }

TEST(Feature_solver, FallbacksAreTakenInOrder)
{
  // the hard forest's projection limited to one Newton step fails; the reduced set then succeeds
  {
    auto p = make_pipeline("joint.off");
    PP::Feature_aligned_metric_options options;
    options.solve.warm_start_iterations = 0;
    options.solve.projection_iterations = 1;
    const std::vector<bool> forest = PP::hard_feature_flags(p->mesh);
    const PP::Feature_aligned_metric<Point> m = PP::compute_feature_aligned_metric(p->mesh, p->field, p->signature,
                                                                                    &p->corrections, options);
    ASSERT_EQ(m.path, PP::Feature_solve_path::reduced_hard_set) << (m.messages.empty() ? "" : m.messages.back());
    EXPECT_TRUE(m.fallback_taken);
    EXPECT_EQ(m.first_attempt.status, PP::Feature_metric_result::Status::projection_failed);
    EXPECT_GT(m.hard_edges_dropped, 0u);
    EXPECT_LE(m.solve.max_hard_error, 1e-10);
    // the mesh carries the reduced set; every feature vertex keeps a hard edge
    const std::vector<bool> now = PP::hard_feature_flags(p->mesh);
    EXPECT_EQ(now, m.hard);
    std::vector<int> hard_at(p->mesh.number_of_vertices(), 0), feature_at(p->mesh.number_of_vertices(), 0);
    const auto is_feature = PP::edge_is_feature_map(p->mesh);
    std::size_t dropped = 0;
    for (Mesh::Edge_index e : p->mesh.edges()) {
      if (!get(is_feature, e)) continue;
      for (int k = 0; k < 2; ++k) {
        ++feature_at[std::size_t(p->mesh.vertex(e, k))];
        if (now[std::size_t(e)]) ++hard_at[std::size_t(p->mesh.vertex(e, k))];
      }
      dropped += forest[std::size_t(e)] && !now[std::size_t(e)] ? 1 : 0;
    }
    EXPECT_EQ(dropped, m.hard_edges_dropped);
    for (std::size_t v = 0; v < hard_at.size(); ++v)
      if (feature_at[v] > 0) {
        EXPECT_GT(hard_at[v], 0) << "feature vertex " << v << " lost its hard edges";
      }
  }
  // both projections limited: the feature-free metric
  {
    auto p = make_pipeline("joint.off");
    PP::Feature_aligned_metric_options options;
    options.solve.warm_start_iterations = 0;
    options.solve.projection_iterations = 1;
    options.fallback_solve.projection_iterations = 1;
    const std::vector<bool> forest = PP::hard_feature_flags(p->mesh);
    const PP::Feature_aligned_metric<Point> m = PP::compute_feature_aligned_metric(p->mesh, p->field, p->signature,
                                                                                    &p->corrections, options);
    ASSERT_EQ(m.path, PP::Feature_solve_path::feature_free);
    EXPECT_TRUE(m.feature_free.ok());
    EXPECT_LE(m.feature_free.max_vertex_error, 1e-10);
    EXPECT_EQ(m.messages.size(), 2u);
    EXPECT_FALSE(m.triangulation->is_double_cover()); // joint is closed: the mesh's own triangulation
    EXPECT_EQ(PP::hard_feature_flags(p->mesh), forest) << "the hard flags go back to the forest";
  }
  // without fallbacks, a failed projection leaves no metric, and says so
  {
    auto p = make_pipeline("joint.off");
    PP::Feature_aligned_metric_options options;
    options.solve.warm_start_iterations = 0;
    options.solve.projection_iterations = 1;
    options.reduced_hard_set_fallback = false;
    options.feature_free_fallback = false;
    const PP::Feature_aligned_metric<Point> m = PP::compute_feature_aligned_metric(p->mesh, p->field, p->signature,
                                                                                    &p->corrections, options);
    EXPECT_FALSE(m.has_metric());
    EXPECT_EQ(m.path, PP::Feature_solve_path::none);
    ASSERT_EQ(m.messages.size(), 1u);
    EXPECT_NE(m.messages.front().find("projection_failed"), std::string::npos) << m.messages.front();
  }
}

TEST(Feature_solver, StopsOfAppendixCAreReported)
{
  auto p = make_pipeline("joint.off");
  PP::Feature_solve_options options;
  options.warm_start_iterations = 0;
  options.max_linear_solves = 1; // the initial projection uses more: the cap stops the outer loop
  const PP::Feature_metric_result r = PP::solve_feature_aligned_metric(*p->system, options);
  ASSERT_TRUE(r.has_metric()) << r.message;
  EXPECT_EQ(r.stop, PP::Feature_metric_result::Stop::linear_solve_limit) << PP::to_string(r.stop);
  EXPECT_LE(r.max_hard_error, 1e-12);
  // a tiny quality threshold ends it at once as well
  auto q = make_pipeline("joint.off");
  options.max_linear_solves = 100;
  options.max_circumradius_ratio = 1.5; // every triangle has R/r >= 2
  const PP::Feature_metric_result t = PP::solve_feature_aligned_metric(*q->system, options);
  EXPECT_EQ(t.stop, PP::Feature_metric_result::Stop::triangle_quality) << PP::to_string(t.stop);
  EXPECT_EQ(t.outer_solves, 0u);
}

} // namespace
