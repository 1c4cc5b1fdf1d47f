// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_SOLVER_COMPUTE_FEATURE_ALIGNED_METRIC_H
#define CGAL_PENNER_PARAMETERIZATION_SOLVER_COMPUTE_FEATURE_ALIGNED_METRIC_H

#include <CGAL/Penner_parameterization/features/Feature_cut_mesh.h>
#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/field/correct_infeasible_signature.h>
#include <CGAL/Penner_parameterization/internal/compiled_library.h>
#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>
#include <CGAL/Penner_parameterization/solver/Feature_constraints.h>
#include <CGAL/Penner_parameterization/solver/Metric_constraint_system.h>
#include <CGAL/Penner_parameterization/solver/compute_feature_constraints.h>
#include <CGAL/Penner_parameterization/solver/compute_metric_targets.h>
#include <CGAL/Penner_parameterization/solver/solve_feature_aligned_metric.h>
#include <CGAL/Penner_parameterization/solver/solve_seamless_metric.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationSolver
/// which way `compute_feature_aligned_metric()` found its metric (paper section 7.2, appendix C).
enum class Feature_solve_path
{
  full,              ///< the warm start met every constraint
  algorithm_1,       ///< Algorithm 1 with the hard forest
  reduced_hard_set,  ///< Algorithm 1 with a greedily reduced hard set, projected from lambda = 0
  feature_free,      ///< the seamless metric of the mesh without feature alignment
  none               ///< no metric
};

/// \ingroup PkgPennerParameterizationSolver
inline const char* to_string(Feature_solve_path path)
{
  switch (path) {
  case Feature_solve_path::full: return "full";
  case Feature_solve_path::algorithm_1: return "algorithm_1";
  case Feature_solve_path::reduced_hard_set: return "reduced_hard_set";
  case Feature_solve_path::feature_free: return "feature_free";
  case Feature_solve_path::none: return "none";
  }
  return "unknown";
}

/// \ingroup PkgPennerParameterizationSolver
/// how well the soft (relaxed) feature edges are aligned by a metric: an edge is met when its length
/// row and the sector rows at both its ends (four sectors, doubled angles on the double cover) are
/// within the tolerance.
struct Soft_edge_report
{
  std::size_t soft_edges = 0;
  std::size_t met = 0;
  double worst_error = 0.;         ///< the largest of those errors over the soft edges
  std::size_t worst_edge = 0;      ///< its input edge
  Constraint_kind worst_kind = Constraint_kind::length; ///< length or sector
};

/// \ingroup PkgPennerParameterizationSolver
/// measures the soft edges of `constraints` at the last evaluation of `system`, with the vertex targets
/// `targets`.
inline Soft_edge_report soft_edge_report(const Metric_constraint_system& system, const Metric_targets& targets,
                                         const Feature_constraints& constraints, double tolerance)
{
  Soft_edge_report report;
  const std::vector<double>& sums = system.vertex_angle_sums();
  // the system's own length rows, one per pair (NaN for a broken path, which no tolerance meets)
  const std::vector<double>& length_values = system.length_row_values();
  std::vector<double> length_error(constraints.length_pairs.size(), 0.);
  for (std::size_t p = 0; p < constraints.length_pairs.size(); ++p)
    length_error[p] = std::isnan(length_values[p]) ? std::numeric_limits<double>::infinity() : std::abs(length_values[p]);
  std::vector<long> pair_index;
  std::size_t max_edge = 0;
  for (const Feature_length_pair& p : constraints.length_pairs) max_edge = (std::max)(max_edge, p.input_edge + 1);
  pair_index.assign(max_edge, -1);
  for (std::size_t p = 0; p < constraints.length_pairs.size(); ++p) pair_index[constraints.length_pairs[p].input_edge] = long(p);
  for (const Relaxed_feature_edge& e : constraints.relaxed_edges) {
    ++report.soft_edges;
    double worst = 0.;
    Constraint_kind kind = Constraint_kind::length;
    if (e.input_edge < pair_index.size() && pair_index[e.input_edge] >= 0) worst = length_error[std::size_t(pair_index[e.input_edge])];
    for (int v : e.sides) {
      if (v < 0 || std::size_t(v) >= sums.size()) continue;
      const double s = std::abs(sums[std::size_t(v)] - targets.vertex_angles[std::size_t(v)]);
      if (!(s <= worst)) { worst = s; kind = Constraint_kind::sector; }
    }
    if (worst <= tolerance) ++report.met;
    if (!(worst <= report.worst_error)) {
      report.worst_error = worst;
      report.worst_edge = e.input_edge;
      report.worst_kind = kind;
    }
  }
  return report;
}

/// \ingroup PkgPennerParameterizationSolver
/// the greedy reduction of the hard set (paper section 7.2, appendix C): removes hard feature edges,
/// least sharp first (by `edge_dihedral_defect_map()` when present), as long as every feature vertex
/// keeps a hard edge and every boundary loop of the cut mesh with a hard edge keeps one. Returns the
/// new flags (per input edge).
template <class Point>
std::vector<bool> reduce_hard_feature_set(const CGAL::Surface_mesh<Point>& mesh, const Feature_cut_mesh<Point>& cut,
                                          const std::vector<bool>& hard)
{
  std::vector<bool> reduced = hard;
  std::vector<int> at_vertex(mesh.number_of_vertices(), 0);
  for (SM_Edge_index e : mesh.edges())
    if (hard[std::size_t(e)]) {
      ++at_vertex[std::size_t(mesh.vertex(e, 0))];
      ++at_vertex[std::size_t(mesh.vertex(e, 1))];
    }
  // boundary loops of the cut mesh holding each side of each input edge, and their hard counts
  const auto edge_ancestor = cut.edge_ancestor_map();
  std::vector<std::vector<std::size_t>> loops_of(mesh.number_of_edges());
  std::vector<int> loop_hard(cut.boundary_loops.size(), 0);
  for (std::size_t l = 0; l < cut.boundary_loops.size(); ++l)
    for (SM_Halfedge_index b : cut.boundary_loops[l].halfedges) {
      const std::size_t e = std::size_t(get(edge_ancestor, cut.mesh.edge(b)));
      loops_of[e].push_back(l);
      if (hard[e]) ++loop_hard[l];
    }
  bool has_defect = false;
  const auto defect = internal::find_feature_property<SM_Edge_index, double>(mesh, Feature_property_names::dihedral_defect, has_defect);
  std::vector<std::size_t> order;
  for (SM_Edge_index e : mesh.edges())
    if (hard[std::size_t(e)]) order.push_back(std::size_t(e));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return has_defect && get(defect, SM_Edge_index(a)) < get(defect, SM_Edge_index(b));
  });
  for (std::size_t e : order) {
    const SM_Edge_index edge(e);
    const std::size_t i = std::size_t(mesh.vertex(edge, 0)), j = std::size_t(mesh.vertex(edge, 1));
    if (at_vertex[i] < 2 || at_vertex[j] < 2) continue;
    bool keeps_loops = true;
    for (std::size_t l : loops_of[e]) {
      const long sides = std::count(loops_of[e].begin(), loops_of[e].end(), l);
      if (loop_hard[l] - sides < 1) keeps_loops = false;
    }
    if (!keeps_loops) continue;
    reduced[e] = false;
    --at_vertex[i];
    --at_vertex[j];
    for (std::size_t l : loops_of[e]) --loop_hard[l];
  }
  return reduced;
}

/// \ingroup PkgPennerParameterizationSolver
/// Options of `compute_feature_aligned_metric()`.
struct Feature_aligned_metric_options
{
  /// Algorithm 1 with the hard forest
  Feature_solve_options solve = Feature_solve_options();
  /// Algorithm 1 with the reduced hard set (its warm start is never run: it projects from lambda = 0)
  Feature_solve_options fallback_solve = Feature_solve_options();
  /// the feature-free seamless solve
  Newton_options feature_free_solve = Newton_options();
  /// take the paper's fallbacks: the reduced hard set, then the feature-free metric
  bool reduced_hard_set_fallback = true;
  bool feature_free_fallback = true;
};

/// \ingroup PkgPennerParameterizationSolver
/// The metric of `compute_feature_aligned_metric()` and what it took.
template <class Point>
struct Feature_aligned_metric
{
  Feature_solve_path path = Feature_solve_path::none;
  /// the Algorithm 1 run of the path taken (of the last feature-aligned attempt on `feature_free`)
  Feature_metric_result solve;
  /// the first attempt (with the hard forest) when a fallback was taken
  Feature_metric_result first_attempt;
  bool fallback_taken = false;
  /// the feature-free solve (path `feature_free`)
  Metric_result feature_free;
  /// the feature-cut mesh (null when the mesh has no feature edge) and the triangulation the metric
  /// lives on: the double cover of the cut mesh, or (path `feature_free`) the triangulation of the mesh itself
  std::shared_ptr<Feature_cut_mesh<Point>> cut;
  std::shared_ptr<Penner_triangulation> triangulation;
  /// when the feature-aligned attempts fail: the row of the last one furthest from its target, its
  /// kind, input element and error (`element` none when no row was evaluated), for the failure message
  struct Failed_row
  {
    Constraint_kind kind = Constraint_kind::vertex;
    Constraint_source source;
    double error = 0.;
  } failed_row;
  Metric_targets targets;
  Feature_constraints constraints;
  /// the hard flags per input edge of the path taken
  std::vector<bool> hard;
  std::size_t hard_edges_dropped = 0; ///< by the reduction
  std::size_t full_rows = 0, hard_rows = 0, length_rows = 0;
  Soft_edge_report soft;
  Eigen::VectorXd lambda;
  /// linear solves of every attempt
  std::size_t linear_solves = 0;
  double seconds = 0.;
  std::vector<std::string> messages;

  bool has_metric() const { return path != Feature_solve_path::none; }
};

/// \ingroup PkgPennerParameterizationSolver
/// computes the feature-aligned metric of `mesh` (refined, with its feature and hard flags, see
/// `compute_feature_structure()`) for the cross field `field` and its holonomy signature `signature`
/// (paper sections 6 and 7, appendix C):
/// 1. the double cover of the feature-cut mesh, its targets (`compute_feature_metric_targets()`) and
///    feature rows (`compute_feature_constraints()`), then Algorithm 1 (`solve_feature_aligned_metric()`);
/// 2. if its projection onto the hard constraints fails: the hard set reduced greedily
///    (`reduce_hard_feature_set()`, written to `edge_is_hard_map(mesh)`), the targets and rows built
///    again, and Algorithm 1 from lambda = 0 (the regular metric) without warm start;
/// 3. if that fails too: the seamless metric of the mesh without feature alignment
///    (`solve_seamless_metric()` on the mesh's own triangulation, cones from the same field).
/// The result says which path gave the metric; `Feature_solve_path::none` only when even the
/// feature-free solve fails. The visitor sees every step.
template <class Point>
Feature_aligned_metric<Point> compute_feature_aligned_metric(CGAL::Surface_mesh<Point>& mesh, const Cross_field<Point>& field,
                                                             const Holonomy_signature& signature,
                                                             const Signature_corrections* corrections = nullptr,
                                                             const Feature_aligned_metric_options& options = Feature_aligned_metric_options(),
                                                             const Feature_solve_visitor& visitor = Feature_solve_visitor())
{
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  Feature_aligned_metric<Point> result;
  bool has_features = false;
  {
    bool found = false;
    const auto is_feature = internal::find_feature_property<SM_Edge_index, bool>(mesh, Feature_property_names::feature, found);
    if (found)
      for (SM_Edge_index e : mesh.edges()) has_features = has_features || get(is_feature, e);
  }
  // the feature-cut mesh and its double cover, only for a mesh with features: without, the
  // feature-free fallback below builds the mesh's own triangulation
  std::shared_ptr<Penner_triangulation> triangulation;
  if (has_features) {
    result.cut = std::make_shared<Feature_cut_mesh<Point>>(build_feature_cut_mesh(mesh));
    triangulation = std::make_shared<Penner_triangulation>(result.cut->mesh);
  }
  const std::vector<bool> forest = hard_feature_flags(mesh);

  // one feature-aligned attempt with the hard flags `hard`
  auto attempt = [&](const std::vector<bool>& hard, const Eigen::VectorXd& start, const Feature_solve_options& solve,
                     bool warm_start, Metric_targets& targets, Feature_constraints& constraints) {
    auto is_hard = edge_is_hard_map(mesh);
    for (SM_Edge_index e : mesh.edges()) put(is_hard, e, bool(hard[std::size_t(e)]));
    targets = compute_feature_metric_targets(*triangulation, *result.cut, mesh, signature, field, corrections);
    constraints = compute_feature_constraints(*triangulation, *result.cut, mesh, hard);
    Metric_constraint_system system(*triangulation, targets, &constraints);
    result.full_rows = std::size_t(system.number_of_rows(Metric_constraint_system::Row_set::full));
    result.hard_rows = std::size_t(system.number_of_rows(Metric_constraint_system::Row_set::hard));
    result.length_rows = std::size_t(system.number_of_length_rows());
    Feature_solve_options solve_options = solve;
    if (!warm_start) solve_options.warm_start_iterations = 0;
    Feature_metric_result r = solve_feature_aligned_metric(system, solve_options, visitor, start);
    if (r.has_metric()) result.soft = soft_edge_report(system, targets, constraints, solve.error_tolerance);
    return r;
  };

  Metric_targets targets;
  Feature_constraints constraints;
  // an attempt that throws is a failed one, with the exception's message
  auto attempt_or_failure = [&](const std::vector<bool>& hard, const Eigen::VectorXd& start, const Feature_solve_options& solve,
                                bool warm_start) {
    try {
      return attempt(hard, start, solve, warm_start, targets, constraints);
    } catch (const std::exception& e) {
      Feature_metric_result failed;
      failed.status = Feature_metric_result::Status::failed;
      failed.message = e.what();
      return failed;
    }
  };
  Feature_metric_result r;
  if (!has_features) {
    r.status = Feature_metric_result::Status::failed;
    r.message = "the mesh has no feature edges";
  } else {
    r = attempt_or_failure(forest, Eigen::VectorXd(), options.solve, true);
  }
  result.linear_solves += r.linear_solves();
  if (r.has_metric()) {
    result.path = r.warm_start_converged ? Feature_solve_path::full : Feature_solve_path::algorithm_1;
    result.hard = forest;
  } else if (r.status != Feature_metric_result::Status::aborted_by_visitor) {
    result.first_attempt = r;
    result.fallback_taken = true;
    result.messages.push_back(std::string("Algorithm 1 with the hard forest: ") + to_string(r.status) +
                              (r.message.empty() ? std::string() : ": " + r.message));
    if (options.reduced_hard_set_fallback && has_features) {
      const std::vector<bool> reduced = reduce_hard_feature_set(mesh, *result.cut, forest);
      std::size_t dropped = 0;
      for (std::size_t e = 0; e < reduced.size(); ++e) dropped += (forest[e] && !reduced[e]) ? 1 : 0;
      result.hard_edges_dropped = dropped;
      r = attempt_or_failure(reduced, Eigen::VectorXd::Zero(triangulation->number_of_coordinates()), options.fallback_solve, false);
      result.linear_solves += r.linear_solves();
      if (r.has_metric()) {
        result.path = Feature_solve_path::reduced_hard_set;
        result.hard = reduced;
      } else {
        result.messages.push_back(std::string("Algorithm 1 with ") + std::to_string(dropped) + " hard edges fewer: " +
                                  to_string(r.status) + (r.message.empty() ? std::string() : ": " + r.message));
      }
    }
  }
  result.solve = r;
  if (!result.has_metric() && has_features) {
    if (r.status == Feature_metric_result::Status::projection_failed && r.worst_hard_constraint.element >= 0) {
      result.failed_row.kind = r.worst_hard_constraint.kind;
      result.failed_row.source = constraint_source(r.worst_hard_constraint, constraints);
      result.failed_row.error = r.max_hard_error;
    } else if (r.worst_full_row >= 0) {
      result.failed_row.kind = r.worst_full_constraint.kind;
      result.failed_row.source = constraint_source(r.worst_full_constraint, constraints);
      result.failed_row.error = r.worst_full_row_error;
    }
  }
  if (result.has_metric()) {
    result.triangulation = triangulation;
    result.targets = std::move(targets);
    result.constraints = std::move(constraints);
    result.lambda = r.lambda;
  } else {
    // the hard flags of the mesh go back to the forest
    auto is_hard = edge_is_hard_map(mesh);
    for (SM_Edge_index e : mesh.edges()) put(is_hard, e, bool(forest[std::size_t(e)]));
    if (options.feature_free_fallback && r.status != Feature_metric_result::Status::aborted_by_visitor) {
      // the same field without features: its cones are the sums of the sectors
      Cross_field<Point> free_field = field;
      const CGAL::Static_boolean_property_map<SM_Edge_index, false> no_features;
      Holonomy_signature free_signature = compute_holonomy_signature(mesh, no_features, free_field);
      const Signature_corrections free_corrections =
        correct_infeasible_signatures(mesh, no_features, free_field, free_signature);
      auto free_triangulation = std::make_shared<Penner_triangulation>(mesh);
      Metric_targets free_targets =
        compute_metric_targets(*free_triangulation, mesh, free_signature, &free_field, &free_corrections);
      const Newton_visitor progress = [&](const Newton_iteration_record& n) {
        if (!visitor || n.iteration == 0) return true;
        Feature_iteration_record record;
        record.phase = Feature_iteration_record::Phase::warm_start;
        record.iteration = n.iteration;
        record.max_full_error = n.max_error;
        record.step_size = n.step_size;
        record.flips = n.flips;
        record.seconds = n.seconds;
        return visitor(record);
      };
      result.feature_free = solve_seamless_metric(*free_triangulation, free_targets, options.feature_free_solve, progress);
      result.linear_solves += result.feature_free.linear_solves;
      if (result.feature_free.ok()) {
        result.path = Feature_solve_path::feature_free;
        result.triangulation = free_triangulation;
        result.targets = std::move(free_targets);
        result.constraints = Feature_constraints();
        result.lambda = result.feature_free.lambda;
        result.hard.assign(mesh.number_of_edges(), false);
      } else {
        result.messages.push_back(std::string("the feature-free solve: ") + to_string(result.feature_free.status));
      }
    }
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

#ifdef CGAL_PENNER_PARAMETERIZATION_COMPILED
// compiled in CGAL::Penner_parameterization_compiled (internal/compiled_library.h)
extern template Feature_aligned_metric<internal::compiled::Point> compute_feature_aligned_metric<internal::compiled::Point>(
  internal::compiled::Mesh&, const Cross_field<internal::compiled::Point>&, const Holonomy_signature&, const Signature_corrections*,
  const Feature_aligned_metric_options&, const Feature_solve_visitor&);
#endif

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_SOLVER_COMPUTE_FEATURE_ALIGNED_METRIC_H
