// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_SOLVER_SOLVE_FEATURE_ALIGNED_METRIC_H
#define CGAL_PENNER_PARAMETERIZATION_SOLVER_SOLVE_FEATURE_ALIGNED_METRIC_H

#include <CGAL/Penner_parameterization/solver/Feature_constraints.h>
#include <CGAL/Penner_parameterization/solver/Metric_constraint_system.h>
#include <CGAL/Penner_parameterization/solver/internal/Min_norm_step.h>
#include <CGAL/Penner_parameterization/solver/solve_seamless_metric.h>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationSolver
/// Options of `solve_feature_aligned_metric()`: the thresholds of Algorithm 1 and of the paper's
/// appendix C. The defaults are the paper's.
struct Feature_solve_options
{
  /// the full constraints (and so the relaxed ones) count as met at this max |F^a| (radians, and log
  /// lengths for the length rows)
  double error_tolerance = 1e-10;
  /// a projection onto the hard constraints succeeds at this max |F^h|
  double hard_tolerance = 1e-12;
  /// Newton iterations of the full-constraint warm start (appendix C); 0 skips it
  std::size_t warm_start_iterations = 50;
  /// Newton iterations of one projection onto the hard constraints (PROJECTTOHARDCONSTRAINT)
  std::size_t projection_iterations = 200;
  /// stop once the linear solves of Algorithm 1 (projections and outer steps, the warm start not
  /// included) reach this
  std::size_t max_linear_solves = 100;
  /// stop once a Delaunay face of the current metric has circumradius / inradius above this (the
  /// paper's inradius / circumradius below 1e-3)
  double max_circumradius_ratio = 1e3;
  /// stop once the outer step (after the first) has max |d| below this
  double min_step_norm = 1e-10;
  /// the projected line search gives up below this step size
  double min_step_size = 1e-16;
  /// largest regularization of the steps on F^a, relative to the largest diagonal entry of J J^T (see
  /// `internal::Min_norm_step::compute()`); 0 makes a singular J^a J^a^T fail
  double full_system_regularization = 1e-4;
  /// the same for the steps on F^h (the projections)
  double hard_system_regularization = 1e-4;
  /// the other settings of every Newton solve (step range, line search, polishing, time cap)
  Newton_options newton = Newton_options();
};

/// \ingroup PkgPennerParameterizationSolver
/// One step of Algorithm 1 (warm start, projection or outer step), for the log and the visitor.
struct Feature_iteration_record
{
  enum class Phase { warm_start, projection, outer_step };
  Phase phase = Phase::warm_start;
  std::size_t iteration = 0;          ///< within its phase: Newton iteration, or outer iteration
  double max_full_error = 0.;         ///< max |F^a| (outer steps only; warm start: its own max |F|)
  double max_hard_error = 0.;         ///< max |F^h| (projection and outer steps)
  double step_size = 0.;              ///< accepted step size
  std::size_t linear_solves = 0;      ///< of Algorithm 1 so far (warm start excluded)
  std::size_t flips = 0;
  double seconds = 0.;
};

/// \ingroup PkgPennerParameterizationSolver
/// returns the phase's name as the progress lines and the report write it.
inline const char* to_string(Feature_iteration_record::Phase phase)
{
  switch (phase) {
  case Feature_iteration_record::Phase::warm_start: return "warm start";
  case Feature_iteration_record::Phase::projection: return "projection";
  case Feature_iteration_record::Phase::outer_step: return "outer step";
  }
  return "unknown";
}

/// \ingroup PkgPennerParameterizationSolver
/// called after every step of Algorithm 1; returning false stops it.
using Feature_solve_visitor = std::function<bool(const Feature_iteration_record&)>;

/// \ingroup PkgPennerParameterizationSolver
/// The result of `solve_feature_aligned_metric()`.
struct Feature_metric_result
{
  enum class Status
  {
    all_constraints_met,   ///< max |F^a| <= error tolerance: every feature edge aligned
    hard_constraints_met,  ///< F^h holds to the hard tolerance; some relaxed constraints are not met
    projection_failed,     ///< the initial projection onto F^h did not converge (fallbacks apply)
    failed,                ///< a linear solve, the Delaunay flips or a path failed at the start
    aborted_by_visitor,
    not_run
  };
  /// why Algorithm 1 stopped (Status::hard_constraints_met): appendix C's stops
  enum class Stop
  {
    none,
    relaxed_constraints_met,
    triangle_quality,      ///< a Delaunay face below the quality threshold
    linear_solve_limit,
    step_too_small,        ///< max |d| below its threshold
    line_search_failed,    ///< no projected trial lowered ||F^a|| above the minimum step size
    linear_solver_failed,  ///< J^a J^a^T could not be factorized: dependent full rows
    time_limit             ///< `Newton_options::max_seconds` of `Feature_solve_options::newton`
  };

  Status status = Status::not_run;
  Stop stop = Stop::none;
  bool warm_start_converged = false;
  std::size_t warm_start_iterations = 0;
  std::size_t warm_start_solves = 0;
  std::size_t projection_solves = 0;    ///< linear solves inside projections
  std::size_t outer_solves = 0;         ///< min-norm steps on F^a
  std::size_t projections = 0;          ///< calls of PROJECTTOHARDCONSTRAINT
  std::size_t outer_iterations = 0;     ///< accepted outer steps
  std::size_t newton_iterations = 0;    ///< Newton steps of every phase
  std::size_t regularized_solves = 0;   ///< steps (on F^a or F^h) that needed a regularization
  double max_full_error = 0.;           ///< max |F^a| at the result
  double max_hard_error = 0.;           ///< max |F^h| at the result, the dropped vertices included
  /// the extended-precision refinement of the result (`Newton_options::extended_precision_steps`): per
  /// edge of the final triangulation the shift the MPFR layout adds (empty if it did not run), and the
  /// sum of the angle errors with it, in long double (-1 if it did not run)
  std::vector<double> lambda_correction;
  double extended_angle_error_sum = -1.;
  /// the row of F^a with the largest error at the result (its index in `Metric_constraint_system::rows()`
  /// of the full set, kind, target and element), and that error; -1 when F^a is empty
  int worst_full_row = -1;
  Constraint_row worst_full_constraint = Constraint_row();
  double worst_full_row_error = 0.;
  /// when the projection onto the hard constraints fails (`projection_failed`): its hard row with the
  /// largest error (`element` -1 otherwise); the error is `max_hard_error`
  Constraint_row worst_hard_constraint = Constraint_row();
  double max_circumradius_ratio = 0.;   ///< worst Delaunay face of the result
  double min_angle = 0.;
  std::size_t flips = 0;
  std::size_t multi_segment_paths = 0;  ///< Sigma paths of the result made of several segments
  double seconds = 0.;
  double solve_seconds = 0.;            ///< of which in linear solves (J J^T, factorization, solves)
  double evaluation_seconds = 0.;       ///< in evaluations: Delaunay flips, angles, paths, F
  double assembly_seconds = 0.;         ///< in assembling Jacobians
  double projection_seconds = 0.;       ///< in PROJECTTOHARDCONSTRAINT calls (their solves included)
  std::string message;                  ///< what failed, in words
  Eigen::VectorXd lambda;               ///< the final reduced coordinates
  std::vector<Feature_iteration_record> log;

  std::size_t linear_solves() const { return warm_start_solves + projection_solves + outer_solves; }
  bool has_metric() const { return status == Status::all_constraints_met || status == Status::hard_constraints_met; }
};

/// \ingroup PkgPennerParameterizationSolver
/// returns a short description of `status`.
inline const char* to_string(Feature_metric_result::Status status)
{
  switch (status) {
  case Feature_metric_result::Status::all_constraints_met: return "all_constraints_met";
  case Feature_metric_result::Status::hard_constraints_met: return "hard_constraints_met";
  case Feature_metric_result::Status::projection_failed: return "projection_failed";
  case Feature_metric_result::Status::failed: return "failed";
  case Feature_metric_result::Status::aborted_by_visitor: return "aborted_by_visitor";
  case Feature_metric_result::Status::not_run: return "not_run";
  }
  return "unknown";
}

/// \ingroup PkgPennerParameterizationSolver
/// returns a short description of `stop`.
inline const char* to_string(Feature_metric_result::Stop stop)
{
  switch (stop) {
  case Feature_metric_result::Stop::none: return "none";
  case Feature_metric_result::Stop::relaxed_constraints_met: return "relaxed_constraints_met";
  case Feature_metric_result::Stop::triangle_quality: return "triangle_quality";
  case Feature_metric_result::Stop::linear_solve_limit: return "linear_solve_limit";
  case Feature_metric_result::Stop::step_too_small: return "step_too_small";
  case Feature_metric_result::Stop::line_search_failed: return "line_search_failed";
  case Feature_metric_result::Stop::linear_solver_failed: return "linear_solver_failed";
  case Feature_metric_result::Stop::time_limit: return "time_limit";
  }
  return "unknown";
}

/// \ingroup PkgPennerParameterizationSolver
/// solves the feature-aligned metric problem on `system` (built with `Feature_constraints`) by the
/// paper's Algorithm 1 (section 7.2, appendix C): approximately min ||F^a(lambda)||^2 subject to
/// F^h(lambda) = 0.
/// 1. Warm start: Newton on the full system F^a (at most `warm_start_iterations`); if it meets the
///    error tolerance, that is the result.
/// 2. PROJECTTOHARDCONSTRAINT: Newton on F^h from the warm start, to `hard_tolerance`; if it fails the
///    result says so (`Status::projection_failed`), and the caller's fallbacks apply.
/// 3. Outer loop: at the current metric the min-norm Newton direction d of F^a; the projected line
///    search takes lambda_trial = Project(lambda + beta d), each projection afresh, halving beta until
///    ||F^a(lambda_trial)||^2 does not grow and the projection met the hard tolerance; beta starts at
///    min(2 beta_previous, 1). It stops when the relaxed constraints are met, a Delaunay face is too
///    thin, the linear solves reach their cap, the step is too small or the line search fails.
/// Every accepted metric satisfies F^h to the hard tolerance. `start` is the start (empty: the
/// triangulation's initial coordinates). On return the system's last evaluation is at the result.
inline Feature_metric_result solve_feature_aligned_metric(Metric_constraint_system& system,
                                                          const Feature_solve_options& options = Feature_solve_options(),
                                                          const Feature_solve_visitor& visitor = Feature_solve_visitor(),
                                                          const Eigen::VectorXd& start = Eigen::VectorXd())
{
  using Clock = std::chrono::steady_clock;
  using Row_set = Metric_constraint_system::Row_set;
  using Status = Feature_metric_result::Status;
  using Stop = Feature_metric_result::Stop;
  using Phase = Feature_iteration_record::Phase;
  const auto t0 = Clock::now();
  auto seconds_since = [](Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); };
  auto max_abs = [](const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.; };

  internal::check_newton_options(options.newton, "solve_feature_aligned_metric");
  if (!(options.min_step_size > 0.) || !std::isfinite(options.min_step_size))
    throw std::invalid_argument("solve_feature_aligned_metric: Feature_solve_options::min_step_size must be positive and finite");
  Feature_metric_result result;
  Penner_triangulation& t = system.triangulation();
  bool aborted = false;
  // The rows of F^a and F^h are structurally independent (the tests check the rank at generic
  // metrics), but they can become dependent at particular metrics, solutions among them: a component
  // loop across a flat band with straight boundaries is implied there, and on a box the rectangle
  // faces make the length rows around each belt dependent (3 rows of F^a, 1 of F^h on the cube).
  // There the step is regularized (counted and reported); a system that stays singular fails.
  internal::Min_norm_step full_step, hard_step;
  full_step.set_max_relative_shift(options.full_system_regularization);
  hard_step.set_max_relative_shift(options.hard_system_regularization);

  auto newton_visitor = [&](Phase phase) {
    return [&, phase](const Newton_iteration_record& r) {
      if (r.iteration == 0) return true;
      Feature_iteration_record record;
      record.phase = phase;
      record.iteration = r.iteration;
      if (phase == Phase::warm_start) record.max_full_error = r.max_error;
      else record.max_hard_error = r.max_error;
      record.step_size = r.step_size;
      record.linear_solves = result.projection_solves + result.outer_solves;
      record.flips = r.flips;
      record.seconds = r.seconds;
      result.evaluation_seconds += r.line_search_seconds;
      result.assembly_seconds += r.assembly_seconds;
      result.log.push_back(record);
      if (visitor && !visitor(record)) { aborted = true; return false; }
      return true;
    };
  };
  Eigen::VectorXd Fa, Fh;
  // fills the measures of the metric of the system's last evaluation (`lambda`)
  auto measure = [&](const Eigen::VectorXd& lambda, const Metric_evaluation& e) {
    system.values(Row_set::full, Fa);
    system.values(Row_set::hard, Fh);
    result.lambda = lambda;
    result.max_full_error = (std::max)(max_abs(Fa), system.max_dropped_vertex_error());
    result.worst_full_row = -1;
    result.worst_full_row_error = 0.;
    for (Eigen::Index i = 0; i < Fa.size(); ++i)
      if (!(std::abs(Fa[i]) <= result.worst_full_row_error)) {
        result.worst_full_row = static_cast<int>(i);
        result.worst_full_row_error = std::abs(Fa[i]);
      }
    if (result.worst_full_row >= 0)
      result.worst_full_constraint = system.rows(Row_set::full)[static_cast<std::size_t>(result.worst_full_row)];
    result.max_hard_error = (std::max)(max_abs(Fh), system.max_dropped_vertex_error());
    result.max_circumradius_ratio = e.max_circumradius_ratio;
    result.min_angle = e.min_angle;
    result.flips = e.flips;
    result.multi_segment_paths = e.multi_segment_paths;
  };
  auto finish = [&](Status status, Stop stop = Stop::none) {
    // the seams of the charts are bounded by the sum of the angle errors (see
    // Newton_options::extended_precision_steps): refine on the rows the metric meets
    if (!aborted && options.newton.extended_precision_steps > 0 &&
        (status == Status::all_constraints_met || status == Status::hard_constraints_met) && result.lambda.size() > 0) {
      system.use_rows(status == Status::all_constraints_met ? Row_set::full : Row_set::hard);
      internal::Min_norm_step& step = status == Status::all_constraints_met ? full_step : hard_step;
      Eigen::SparseMatrix<double, Eigen::RowMajor> J;
      Metric_result refinement;
      internal::refine_in_extended_precision(system, options.newton, result.lambda, J, step, refinement);
      result.lambda_correction = std::move(refinement.lambda_correction);
      result.extended_angle_error_sum = refinement.extended_angle_error_sum;
      (status == Status::all_constraints_met ? result.outer_solves : result.projection_solves) += refinement.linear_solves;
    }
    result.regularized_solves = full_step.regularized_solves() + hard_step.regularized_solves();
    result.status = aborted ? Status::aborted_by_visitor : status;
    result.stop = stop;
    result.seconds = seconds_since(t0);
    return result;
  };

  Eigen::VectorXd lambda = start.size() == 0 ? Eigen::VectorXd(t.initial_coordinates()) : start;

  // 1. full-constraint warm start (appendix C)
  if (options.warm_start_iterations > 0) {
    system.use_rows(Row_set::full);
    Newton_options warm = options.newton;
    warm.error_tolerance = options.error_tolerance;
    warm.max_iterations = options.warm_start_iterations;
    const Metric_result w = internal::newton_solve(system, warm, newton_visitor(Phase::warm_start), lambda, &full_step);
    result.warm_start_iterations = w.newton_iterations;
    result.warm_start_solves = w.linear_solves;
    result.newton_iterations += w.newton_iterations;
    result.solve_seconds += w.seconds_per_solve * double(w.linear_solves);
    if (aborted) return finish(Status::aborted_by_visitor);
    if (w.lambda.allFinite()) lambda = w.lambda;
    if (w.status == Metric_result::Status::converged) {
      Eigen::VectorXd F;
      const Metric_evaluation e = system.evaluate(lambda, F);
      measure(lambda, e);
      // F^a leaves one vertex per component out (Gauss-Bonnet); its error, minus the sum of all the
      // others, can stay above the tolerance when polishing cannot lower it (CGAL's mpi: 5.5e-10).
      // Algorithm 1 then goes on from this start, whose projections meet 1e-12.
      if (result.max_full_error <= options.error_tolerance) {
        result.warm_start_converged = true;
        return finish(Status::all_constraints_met, Stop::relaxed_constraints_met);
      }
    }
  }

  // PROJECTTOHARDCONSTRAINT: plain Newton on F^h; the interpolation toward the regular metric is a
  // preprocessing of the start only, not of a projection
  Newton_options projection_options = options.newton;
  projection_options.error_tolerance = options.hard_tolerance;
  projection_options.max_iterations = options.projection_iterations;
  projection_options.max_circumradius_ratio = 0.;
  // one projection from `from` with the Newton options `o`, counted in the result
  auto project = [&](const Eigen::VectorXd& from, const Newton_options& o) {
    const auto projection_start = Clock::now();
    system.use_rows(Row_set::hard);
    Metric_result p = internal::newton_solve(system, o, newton_visitor(Phase::projection), from, &hard_step);
    result.projection_seconds += seconds_since(projection_start);
    ++result.projections;
    result.projection_solves += p.linear_solves;
    result.newton_iterations += p.newton_iterations;
    result.solve_seconds += p.seconds_per_solve * double(p.linear_solves);
    return p;
  };
  auto meets_hard_constraints = [&](const Metric_result& p) {
    return p.status == Metric_result::Status::converged && p.max_error <= options.hard_tolerance;
  };

  // 2. initial projection, from the warm start
  {
    Newton_options first = projection_options;
    first.max_circumradius_ratio = options.newton.max_circumradius_ratio; // the start may be regularized
    const Metric_result p = project(lambda, first);
    if (aborted) return finish(Status::aborted_by_visitor);
    if (!meets_hard_constraints(p)) {
      result.lambda = p.lambda;
      result.max_hard_error = p.max_error;
      result.worst_hard_constraint = p.worst_row;
      result.message = std::string("the projection onto the hard constraints ended ") + to_string(p.status) +
                       " with max |F^h| " + std::to_string(p.max_error) + " after " +
                       std::to_string(p.newton_iterations) + " Newton steps";
      return finish(Status::projection_failed);
    }
    lambda = p.lambda;
  }

  // 3. outer iteration
  Eigen::VectorXd F, d, lambda_trial;
  Eigen::SparseMatrix<double, Eigen::RowMajor> J;
  double beta_previous = 1.;
  for (std::size_t iteration = 0;; ++iteration) {
    const auto iteration_start = Clock::now();
    system.use_rows(Row_set::full);
    const auto evaluation_start = Clock::now();
    const Metric_evaluation e = system.evaluate(lambda, F, nullptr, true);
    result.evaluation_seconds += seconds_since(evaluation_start);
    measure(lambda, e);
    if (!F.allFinite()) {
      result.message = "a Sigma path is degenerate at an accepted metric";
      return finish(Status::hard_constraints_met, Stop::line_search_failed);
    }
    if (result.max_full_error <= options.error_tolerance) return finish(Status::all_constraints_met, Stop::relaxed_constraints_met);
    if (result.projection_solves + result.outer_solves >= options.max_linear_solves)
      return finish(Status::hard_constraints_met, Stop::linear_solve_limit);
    if (options.max_circumradius_ratio > 0. && e.max_circumradius_ratio > options.max_circumradius_ratio)
      return finish(Status::hard_constraints_met, Stop::triangle_quality);
    if (options.newton.max_seconds < seconds_since(t0)) return finish(Status::hard_constraints_met, Stop::time_limit);

    const auto assembly_start = Clock::now();
    system.assemble_jacobian(J);
    result.assembly_seconds += seconds_since(assembly_start);
    ++result.outer_solves;
    const bool solved = full_step.compute(J, F, d);
    result.solve_seconds += full_step.last_seconds();
    if (!solved) {
      result.message = "the min-norm step of the full system failed (dependent rows of F^a)";
      return finish(Status::hard_constraints_met, Stop::linear_solver_failed);
    }
    const double step_norm = d.size() ? d.cwiseAbs().maxCoeff() : 0.;
    if (iteration > 0 && step_norm < options.min_step_norm) return finish(Status::hard_constraints_met, Stop::step_too_small);

    double beta = (std::min)(2. * beta_previous, 1.);
    const double range = d.size() ? d.maxCoeff() - d.minCoeff() : 0.;
    while (beta * range > options.newton.max_step_range) beta *= 0.5;
    const double norm_squared = F.squaredNorm();
    bool accepted = false;
    Metric_result p;
    while (beta >= options.min_step_size) {
      lambda_trial = lambda + beta * d;
      p = project(lambda_trial, projection_options);
      if (meets_hard_constraints(p)) {
        system.values(Row_set::full, Fa);
        if (Fa.allFinite() && Fa.squaredNorm() <= norm_squared) { accepted = true; break; }
      }
      if (aborted) return finish(Status::aborted_by_visitor);
      beta *= 0.5;
      if (result.projection_solves + result.outer_solves >= options.max_linear_solves) break;
    }
    if (!accepted) {
      // the current metric satisfies F^h; the triangulation returns to it
      const Metric_evaluation back = system.evaluate(lambda, F);
      measure(lambda, back);
      return finish(Status::hard_constraints_met, result.projection_solves + result.outer_solves >= options.max_linear_solves
                                                    ? Stop::linear_solve_limit
                                                    : Stop::line_search_failed);
    }
    lambda = p.lambda;
    beta_previous = beta;
    ++result.outer_iterations;
    Feature_iteration_record record;
    record.phase = Phase::outer_step;
    record.iteration = result.outer_iterations;
    record.max_full_error = max_abs(Fa);
    record.max_hard_error = p.max_error;
    record.step_size = beta;
    record.linear_solves = result.projection_solves + result.outer_solves;
    record.flips = p.flips;
    record.seconds = seconds_since(iteration_start);
    result.log.push_back(record);
    if (visitor && !visitor(record)) { aborted = true; return finish(Status::aborted_by_visitor); }
  }
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_SOLVER_SOLVE_FEATURE_ALIGNED_METRIC_H
