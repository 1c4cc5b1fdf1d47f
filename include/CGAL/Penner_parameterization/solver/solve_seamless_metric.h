// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_SOLVER_SOLVE_SEAMLESS_METRIC_H
#define CGAL_PENNER_PARAMETERIZATION_SOLVER_SOLVE_SEAMLESS_METRIC_H

#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>
#include <CGAL/Penner_parameterization/solver/Metric_constraint_system.h>
#include <CGAL/Penner_parameterization/solver/Metric_targets.h>
#include <CGAL/Penner_parameterization/solver/internal/Min_norm_step.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationSolver
/// Options of `solve_seamless_metric()`; the defaults and the line search are described in the manual, section PennerNewtonDetails.
struct Newton_options
{
  /// stop when max |F| is at most this (radians)
  double error_tolerance = 1e-10;
  /// cap on Newton iterations (each is one linear solve)
  std::size_t max_iterations = 500;
  /// cap on the running time in seconds (checked before each iteration)
  double max_seconds = 1e9;
  /// a step is first shortened until step_size * (max d - min d) <= this, so that one step cannot
  /// change log lengths by more than this range (manual, section PennerNewtonDetails)
  double max_step_range = 2.5;
  /// below this step size the line search keeps only the descent-direction test (manual, section PennerNewtonDetails)
  double norm_test_threshold = 1e-8;
  /// a trial that lowers ||F||^2 to at most this share of the current value is accepted without the
  /// descent-direction test: near the solution a full step leaves a residual of second order, whose
  /// direction against J d says nothing (manual, section PennerNewtonDetails); 0 keeps the test always
  double strong_decrease = 0.25;
  /// the line search gives up below this step size
  double min_step_size = 1e-16;
  /// preprocessing of Capouellez and Zorin (2024): when the Delaunay mesh of the start has a face
  /// with circumradius / inradius above this, the coordinates are interpolated toward the regular
  /// (all zero) coordinates until it does not; 0 turns the preprocessing off
  double max_circumradius_ratio = 1e3;
  /// interpolation factor of one preprocessing step (lambda <- factor * lambda, then re-centred)
  double interpolation_factor = 0.9;
  /// cap on preprocessing steps
  std::size_t max_interpolation_steps = 200;
  /// when positive, stop (`Status::degenerate_metric`) once a Delaunay face of an accepted step has
  /// circumradius / inradius above this: the stop of appendix C,
  /// which correlates with infeasible targets but also ends some hard feasible runs, hence off by
  /// default
  double stop_circumradius_ratio = 0.;
  /// after convergence, up to this many more full Newton steps while the error of *every* vertex
  /// (the one dropped from F per component included) is above `polish_tolerance`, each kept only if it
  /// lowers that error. The dropped vertex's residual is minus the sum of all the others, so a metric
  /// with max |F| = 1e-13 on a large mesh can leave it, and the seams of the layout, above 1e-10.
  std::size_t polish_steps = 3;
  double polish_tolerance = 1e-12;
  /// then up to this many refinement steps on the residual computed in `long double`
  /// (`Metric_constraint_system::extended_precision_values()`; the angle rows in long double, length
  /// rows as they are), reusing the last factorization, in the feature-free solve and, on the rows its
  /// metric meets, at the end of `solve_feature_aligned_metric()`. They give
  /// `Metric_result::lambda_correction` (`Feature_metric_result::lambda_correction`), a shift of the
  /// final edge coordinates far below their double spacing, which the MPFR layout adds.
  /// Why: the seam and cone errors of the layout are bounded by the *sum* of the angle errors
  /// (`Metric_constraint_system::angle_error_sum()`), not by the largest. The unfolding closes each
  /// loop around a region with the rotation and translation the region's vertex errors add up to, and
  /// leaves that on one triangle. On CGAL's diplodocus (24,000 vertices), max |F| = 2e-14 but a sum
  /// of 5e-11 gave seam and cone errors of 3.9e-10. Double precision cannot do better: a corner angle
  /// carries a round-off of 1e-16 and a k pi/2 target one of its own. After the refinement the sum is
  /// about 1e-14, and the errors about 1e-13. 0 turns it off.
  std::size_t extended_precision_steps = 3;
  /// prints one line per iteration to `std::cerr`
  bool verbose = false;
};

/// \ingroup PkgPennerParameterizationSolver
/// The record of one Newton iteration, for the log and the visitor.
struct Newton_iteration_record
{
  std::size_t iteration = 0;  ///< 0 is the start point, k the point after the k-th step
  double max_error = 0.;      ///< max |F|
  double error_norm = 0.;     ///< ||F||_2
  double step_size = 0.;      ///< accepted step size of the line search (0 at the start)
  double step_norm = 0.;      ///< ||d||_2 of the Newton direction (before the step size)
  std::size_t flips = 0;      ///< atomic flips from the initial connectivity to Del(M0, lambda)
  std::size_t line_search_trials = 0; ///< evaluations of F in the line search
  double min_angle = 0.;      ///< smallest corner angle of Del(M0, lambda)
  double solve_seconds = 0.;  ///< seconds of the linear solve (J J^T, factorization, solves)
  double product_seconds = 0.;       ///< of which the product J J^T
  double factorization_seconds = 0.; ///< of which the numeric factorization
  double line_search_seconds = 0.;   ///< seconds of the line search (Delaunay flips, angles, F per trial)
  double assembly_seconds = 0.;      ///< seconds of assembling J at the accepted point
  double seconds = 0.;        ///< seconds of the whole iteration
};

/// \ingroup PkgPennerParameterizationSolver
/// The result of `solve_seamless_metric()`.
struct Metric_result
{
  enum class Status
  {
    converged,             ///< max |F| <= error_tolerance
    not_converged,         ///< an iteration or time cap was reached first
    line_search_failed,    ///< no step size above the minimum decreased the error
    stalled,               ///< the error did not change from one iteration to the next
    linear_solver_failed,  ///< the factorization of J J^T or its solve failed (dependent rows?)
    delaunay_failed,       ///< the Delaunay flips did not terminate
    degenerate_metric,     ///< a Delaunay triangle became too thin (`Newton_options::stop_circumradius_ratio`)
    aborted_by_visitor,    ///< the visitor asked to stop
    not_run                ///< not run yet
  };

  Status status = Status::not_run;
  std::size_t newton_iterations = 0;   ///< Newton steps taken
  std::size_t linear_solves = 0;       ///< factorizations of J J^T (one per Newton step, and one per rejected polishing step)
  std::size_t symbolic_analyses = 0;   ///< symbolic analyses (pattern changes)
  std::size_t interpolation_steps = 0; ///< preprocessing steps toward the regular coordinates
  std::size_t number_of_constraints = 0; ///< rows of F
  std::size_t number_of_vertex_constraints = 0;
  std::size_t number_of_loop_constraints = 0;
  std::size_t number_of_length_constraints = 0; ///< rows of eq. (16), with features
  double initial_max_error = 0.;       ///< max |F| at the start (after preprocessing)
  double max_error = 0.;               ///< max |F| of the final metric
  /// the row of that largest |F| (kind, and its triangulation vertex or loop; `element` -1 without rows)
  Constraint_row worst_row;
  /// largest angle-sum error over all vertices, the ones left out of F included (set on convergence)
  double max_vertex_error = 0.;
  /// the sum of the angle errors of every vertex and loop at the end, in double (see
  /// `Newton_options::extended_precision_steps`), a bound on the seam and cone errors of the layout
  double angle_error_sum = 0.;
  /// per edge of the final triangulation, the shift of its coordinate found by the extended-precision
  /// refinement (see `Newton_options::extended_precision_steps`; empty if it did not run)
  std::vector<double> lambda_correction;
  /// the sum of the angle errors and the largest one, in `long double`, with `lambda_correction`
  /// (-1 if the refinement did not run)
  double extended_angle_error_sum = -1., extended_max_error = -1.;
  double min_angle = 0.;               ///< smallest corner angle of the final Delaunay metric
  std::size_t flips = 0;               ///< atomic flips of the final Delaunay metric
  double seconds = 0.;                 ///< total time
  double seconds_per_solve = 0.;       ///< mean time of one linear solve
  const char* linear_solver = internal::Min_norm_step::solver_name;
  Eigen::VectorXd lambda;              ///< the final reduced coordinates
  std::vector<Newton_iteration_record> log; ///< one record per iteration, the start point first

  bool ok() const { return status == Status::converged; }
};

/// \ingroup PkgPennerParameterizationSolver
/// returns a short description of `status`.
inline const char* to_string(Metric_result::Status status)
{
  switch (status) {
  case Metric_result::Status::converged: return "converged";
  case Metric_result::Status::not_converged: return "not_converged";
  case Metric_result::Status::line_search_failed: return "line_search_failed";
  case Metric_result::Status::stalled: return "stalled";
  case Metric_result::Status::linear_solver_failed: return "linear_solver_failed";
  case Metric_result::Status::delaunay_failed: return "delaunay_failed";
  case Metric_result::Status::degenerate_metric: return "degenerate_metric";
  case Metric_result::Status::aborted_by_visitor: return "aborted_by_visitor";
  case Metric_result::Status::not_run: return "not_run";
  }
  return "unknown status";
}

/// \ingroup PkgPennerParameterizationSolver
/// called after every iteration with its record; returning false stops the solver
/// (`Status::aborted_by_visitor`).
using Newton_visitor = std::function<bool(const Newton_iteration_record&)>;

namespace internal {

/// throws std::invalid_argument for settings under which a loop of the solver would not end: the
/// line search halves its step until `min_step_size`, the step range until `max_step_range`
inline void check_newton_options(const Newton_options& options, const char* caller)
{
  auto fail = [caller](const std::string& what) {
    throw std::invalid_argument(std::string(caller) + ": Newton_options::" + what);
  };
  if (!(options.min_step_size > 0.) || !std::isfinite(options.min_step_size))
    fail("min_step_size must be positive and finite");
  if (!(options.max_step_range > 0.)) fail("max_step_range must be positive");
  if (!(options.interpolation_factor > 0.) || !(options.interpolation_factor < 1.))
    fail("interpolation_factor must lie in (0, 1)");
  if (std::isnan(options.max_seconds)) fail("max_seconds must be a number");
  if (!(options.strong_decrease >= 0.) || !(options.strong_decrease < 1.)) fail("strong_decrease must lie in [0, 1)");
}

/// the preprocessing of Capouellez and Zorin (2024): while the Delaunay mesh of
/// lambda has a face with R/r above the threshold, pull lambda toward 0 (the regular metric, all
/// triangles equilateral in every Delaunay triangulation) by a factor, then add back the lost mean. The
/// constant shift is a global scale, so it changes no angle and keeps the size of the input.
inline std::size_t interpolate_toward_regular(Metric_constraint_system& system, Eigen::VectorXd& lambda,
                                              const Newton_options& options)
{
  if (!(options.max_circumradius_ratio > 0.) || lambda.size() == 0) return 0;
  const double mean = lambda.mean();
  Eigen::VectorXd F;
  std::size_t steps = 0;
  while (steps < options.max_interpolation_steps) {
    const Metric_evaluation e = system.evaluate(lambda, F);
    if (e.max_circumradius_ratio <= options.max_circumradius_ratio) break;
    lambda *= options.interpolation_factor;
    lambda.array() += mean - lambda.mean();
    ++steps;
  }
  return steps;
}

/// the extended-precision refinement of a converged metric (`Newton_options::extended_precision_steps`):
/// min-norm steps on the residual computed in `long double`, with the factorization of one J J^T,
/// mapped to the final edges by the flip Jacobian D and accumulated in `result.lambda_correction`. A
/// step is kept while it lowers the sum of the angle errors.
inline void refine_in_extended_precision(Metric_constraint_system& system, const Newton_options& options,
                                         const Eigen::VectorXd& lambda, Eigen::SparseMatrix<double, Eigen::RowMajor>& J,
                                         Min_norm_step& step, Metric_result& result)
{
  Eigen::VectorXd F;
  const Metric_evaluation evaluation = system.evaluate(lambda, F, nullptr, true); // the flip Jacobian at lambda
  if (!evaluation.delaunay_succeeded) return;
  system.assemble_jacobian(J);
  const Penner_triangulation& t = system.triangulation();
  const Eigen::SparseMatrix<double> D = t.flip_jacobian();
  std::vector<double> correction(static_cast<std::size_t>(t.number_of_edges()), 0.), trial_correction;
  Eigen::VectorXd Fx, Fx_trial, d;
  auto measure = [&](const std::vector<double>& c, Eigen::VectorXd& values, double& largest) {
    const auto dropped = system.extended_precision_values(c, values);
    largest = (std::max)(dropped.max, values.size() ? values.cwiseAbs().maxCoeff() : 0.);
    return system.angle_row_error_sum(values) + dropped.sum;
  };
  double largest = 0., sum = measure(correction, Fx, largest);
  // Near a solution J J^T can be ill-conditioned enough (CGAL's blade: a loop row nearly dependent on
  // the vertex rows) that the normal equations are solved to 1e-3 only; such a step still lowers the
  // residual, which is all that is asked of it here, as every step is kept only if it does.
  const double tolerance = step.residual_tolerance();
  step.set_residual_tolerance(1e-1);
  bool factored = false;
  for (std::size_t k = 0; k < options.extended_precision_steps && sum > 0.; ++k) {
    bool solved;
    if (!factored) {
      ++result.linear_solves;
      solved = step.compute(J, Fx, d);
      factored = solved;
    } else {
      solved = step.resolve(J, Fx, d);
    }
    if (!solved) break;
    const Eigen::VectorXd shift = D * d;
    trial_correction = correction;
    for (std::size_t e = 0; e < trial_correction.size(); ++e) trial_correction[e] += shift[static_cast<Eigen::Index>(e)];
    double trial_largest = 0.;
    const double trial_sum = measure(trial_correction, Fx_trial, trial_largest);
    if (!(trial_sum < sum)) break;
    correction.swap(trial_correction);
    Fx.swap(Fx_trial);
    sum = trial_sum;
    largest = trial_largest;
  }
  step.set_residual_tolerance(tolerance);
  result.lambda_correction = std::move(correction);
  result.extended_angle_error_sum = sum;
  result.extended_max_error = largest;
}

/// the Newton iteration of `solve_seamless_metric()` on the active rows of `system`, from `start` (empty:
/// the initial coordinates of the triangulation). On return the system's last evaluation is at
/// `Metric_result::lambda` (except after a failed Delaunay), so that `system.values()` reads F there.
/// `shared_step`, when given, is the linear solver to use (its symbolic analysis carries over between
/// calls on systems of the same pattern, such as the projections of Algorithm 1).
inline Metric_result newton_solve(Metric_constraint_system& system, const Newton_options& options,
                                  const Newton_visitor& visitor, const Eigen::VectorXd& start,
                                  Min_norm_step* shared_step = nullptr)
{
  using Clock = std::chrono::steady_clock;
  using Status = Metric_result::Status;
  const auto t0 = Clock::now();
  auto seconds_since = [](Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); };

  internal::check_newton_options(options, "newton_solve");
  Metric_result result;
  Penner_triangulation& t = system.triangulation();
  result.number_of_constraints = static_cast<std::size_t>(system.number_of_rows());
  result.number_of_vertex_constraints = static_cast<std::size_t>(system.number_of_vertex_rows());
  result.number_of_loop_constraints = static_cast<std::size_t>(system.number_of_loop_rows());
  result.number_of_length_constraints = static_cast<std::size_t>(system.number_of_length_rows());

  Eigen::VectorXd lambda = start.size() == 0 ? Eigen::VectorXd(t.initial_coordinates()) : start;
  CGAL_precondition(lambda.size() == t.number_of_coordinates());
  result.interpolation_steps = internal::interpolate_toward_regular(system, lambda, options);

  Eigen::VectorXd F, F_trial, d, Jd, lambda_trial;
  Eigen::SparseMatrix<double, Eigen::RowMajor> J;
  Min_norm_step own_step;
  Min_norm_step& step = shared_step ? *shared_step : own_step;
  const std::size_t analyses_before = step.analyses();
  double solve_seconds = 0.;

  auto iteration_start = Clock::now();
  Metric_evaluation evaluation = system.evaluate(lambda, F, nullptr, true);
  system.assemble_jacobian(J);
  auto finish = [&](Status status) {
    result.status = status;
    result.lambda = lambda;
    result.max_error = 0.;
    if (F.size() > 0) {
      Eigen::Index worst = 0;
      result.max_error = F.cwiseAbs().maxCoeff(&worst);
      if (std::size_t(worst) < system.rows().size()) result.worst_row = system.rows()[std::size_t(worst)];
    }
    result.min_angle = evaluation.min_angle;
    result.flips = evaluation.flips;
    result.symbolic_analyses = step.analyses() - analyses_before;
    result.seconds_per_solve = result.linear_solves ? solve_seconds / double(result.linear_solves) : 0.;
    result.seconds = seconds_since(t0);
    if (options.verbose)
      std::cerr << "solve_seamless_metric: " << to_string(status) << " after " << result.newton_iterations
                << " iterations, max error " << result.max_error << ", " << result.seconds << " s\n";
    return result;
  };
  auto max_abs = [](const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.; };

  Newton_iteration_record record;
  record.max_error = max_abs(F);
  record.error_norm = F.norm();
  record.flips = evaluation.flips;
  record.min_angle = evaluation.min_angle;
  record.seconds = seconds_since(iteration_start);
  result.initial_max_error = record.max_error;
  result.log.push_back(record);
  if (!evaluation.delaunay_succeeded) return finish(Status::delaunay_failed);
  if (visitor && !visitor(record)) return finish(Status::aborted_by_visitor);
  if (options.verbose)
    std::cerr << "newton 0: max error " << record.max_error << ", flips " << record.flips << "\n";

  double previous_max_error = std::numeric_limits<double>::quiet_NaN();
  for (;;) {
    const double max_error = max_abs(F);
    if (max_error <= options.error_tolerance) {
      // polishing (see `Newton_options::polish_steps`): full steps, kept only when they help
      // the rows and the vertices Gauss-Bonnet left out (mirrors have the same sums by symmetry)
      auto full_error = [&](const Eigen::VectorXd& residual) {
        return (std::max)(max_abs(residual), system.max_dropped_vertex_error());
      };
      double current = full_error(F);
      for (std::size_t k = 0; k < options.polish_steps; ++k) {
        if (!(current > options.polish_tolerance) || result.newton_iterations >= options.max_iterations) break;
        iteration_start = Clock::now();
        ++result.linear_solves;
        const bool solved = step.compute(J, F, d);
        solve_seconds += step.last_seconds();
        if (!solved) break;
        lambda_trial = lambda + d;
        Metric_evaluation trial = system.evaluate(lambda_trial, F_trial, nullptr, true);
        const double trial_error = trial.delaunay_succeeded && F_trial.allFinite() ? full_error(F_trial)
                                                                                   : std::numeric_limits<double>::infinity();
        if (!(trial_error < current) || !(max_abs(F_trial) <= options.error_tolerance)) {
          evaluation = system.evaluate(lambda, F, nullptr, true); // back to the converged point
          break;
        }
        current = trial_error;
        evaluation = trial;
        lambda.swap(lambda_trial);
        F.swap(F_trial);
        system.assemble_jacobian(J);
        ++result.newton_iterations;
        record = Newton_iteration_record();
        record.iteration = result.newton_iterations;
        record.max_error = max_abs(F);
        record.error_norm = F.norm();
        record.step_size = 1.;
        record.step_norm = d.norm();
        record.flips = evaluation.flips;
        record.line_search_trials = 1;
        record.min_angle = evaluation.min_angle;
        record.solve_seconds = step.last_seconds();
        record.seconds = seconds_since(iteration_start);
        result.log.push_back(record);
        if (visitor && !visitor(record)) return finish(Status::aborted_by_visitor);
      }
      result.max_vertex_error = current;
      result.angle_error_sum = system.angle_error_sum(F);
      if (options.extended_precision_steps > 0 && system.number_of_length_rows() == 0)
        internal::refine_in_extended_precision(system, options, lambda, J, step, result);
      return finish(Status::converged);
    }
    if (max_error == previous_max_error) return finish(Status::stalled);
    if (result.newton_iterations >= options.max_iterations || seconds_since(t0) >= options.max_seconds)
      return finish(Status::not_converged);
    previous_max_error = max_error;
    iteration_start = Clock::now();

    ++result.linear_solves;
    const bool solved = step.compute(J, F, d);
    solve_seconds += step.last_seconds();
    if (!solved) return finish(Status::linear_solver_failed);
    Jd = J * d;

    // backtracking on ||F|| (manual, section PennerNewtonDetails): accept when the squared norm does not grow and the new residual
    // still points against the linearized change; once the step is tiny only the second test remains
    const auto line_search_start = Clock::now();
    double beta = 1.;
    const double range = d.size() ? d.maxCoeff() - d.minCoeff() : 0.;
    while (beta * range > options.max_step_range) beta *= 0.5;
    const double norm_squared = F.squaredNorm();
    std::size_t trials = 0;
    bool accepted = false;
    while (beta >= options.min_step_size) {
      lambda_trial = lambda + beta * d;
      ++trials;
      evaluation = system.evaluate(lambda_trial, F_trial, nullptr, true);
      if (!evaluation.delaunay_succeeded) return finish(Status::delaunay_failed);
      const bool descent = F_trial.dot(Jd) <= 0.;
      const double trial_squared = F_trial.squaredNorm();
      const bool decrease = beta <= options.norm_test_threshold || trial_squared <= norm_squared;
      const bool strong = trial_squared <= options.strong_decrease * norm_squared;
      if (F_trial.allFinite() && (descent || strong) && decrease) { accepted = true; break; }
      beta *= 0.5;
    }
    if (!accepted) {
      // restore the triangulation to the current point
      evaluation = system.evaluate(lambda, F);
      return finish(Status::line_search_failed);
    }
    const double line_search_seconds = seconds_since(line_search_start);
    lambda.swap(lambda_trial);
    F.swap(F_trial);
    const auto assembly_start = Clock::now();
    system.assemble_jacobian(J);
    const double assembly_seconds = seconds_since(assembly_start);
    ++result.newton_iterations;

    record = Newton_iteration_record();
    record.iteration = result.newton_iterations;
    record.max_error = max_abs(F);
    record.error_norm = F.norm();
    record.step_size = beta;
    record.step_norm = d.norm();
    record.flips = evaluation.flips;
    record.line_search_trials = trials;
    record.min_angle = evaluation.min_angle;
    record.solve_seconds = step.last_seconds();
    record.product_seconds = step.last_product_seconds();
    record.factorization_seconds = step.last_factorization_seconds();
    record.line_search_seconds = line_search_seconds;
    record.assembly_seconds = assembly_seconds;
    record.seconds = seconds_since(iteration_start);
    result.log.push_back(record);
    if (options.verbose)
      std::cerr << "newton " << record.iteration << ": max error " << record.max_error << ", step " << beta
                << ", flips " << record.flips << ", min angle " << record.min_angle << ", " << record.seconds
                << " s\n";
    if (visitor && !visitor(record)) return finish(Status::aborted_by_visitor);
    if (options.stop_circumradius_ratio > 0. && record.max_error > options.error_tolerance &&
        evaluation.max_circumradius_ratio > options.stop_circumradius_ratio)
      return finish(Status::degenerate_metric);
  }
}

} // namespace internal

/// \ingroup PkgPennerParameterizationSolver
/// computes Penner coordinates of a metric satisfying the angle constraints `targets` (paper eq. 9,
/// Capouellez and Zorin 2024): min-norm Newton steps d = -J^T (J J^T)^{-1} F from the current initial
/// coordinates of `t`, with a backtracking line search on ||F||.
///
/// `start` gives the start coordinates (empty: `t.initial_coordinates()`). The triangulation is left in
/// Del(M0, lambda) of the final coordinates, which `Metric_result::lambda` holds.
/// Nothing is printed unless `options.verbose`.
inline Metric_result solve_seamless_metric(Penner_triangulation& t, const Metric_targets& targets,
                                           const Newton_options& options = Newton_options(),
                                           const Newton_visitor& visitor = Newton_visitor(),
                                           const Eigen::VectorXd& start = Eigen::VectorXd())
{
  Metric_constraint_system system(t, targets);
  return internal::newton_solve(system, options, visitor, start);
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_SOLVER_SOLVE_SEAMLESS_METRIC_H
