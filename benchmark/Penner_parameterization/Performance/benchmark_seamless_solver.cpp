// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Seamless metric solver over CGAL data meshes without features: cross field -> holonomy signature ->
// targets -> min-norm Newton to max |F| <= 1e-10. Per mesh one JSON line: faces, cones, constraints,
// iterations, linear solves, times, and the time of one Newton step over the time of one numeric
// factorization of the same J J^T (the solver's own linear solver: CHOLMOD when available; best of
// three), and over the mean time of the factorizations inside the Newton loop (same load conditions).
//
// usage: benchmark_seamless_solver [mesh ...]   (default: the CGAL data meshes of issue 5)
// exit status: 0 when every mesh converged, 1 when one did not, 2 when one could not be read.

#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/field/correct_infeasible_signature.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>
#include <CGAL/Penner_parameterization/solver/compute_metric_targets.h>
#include <CGAL/Penner_parameterization/solver/solve_seamless_metric.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/property_maps.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

enum Exit_code { all_converged = 0, not_all_converged = 1, invalid_input = 2 };

} // namespace

int main(int argc, char** argv)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = Kernel::Point_3;
  using Mesh = CGAL::Surface_mesh<Point>;
  namespace PP = CGAL::Penner_parameterization;

  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) paths.push_back(argv[i]);
  if (paths.empty())
    for (const char* name : {"elephant", "knot1", "eight", "camel", "cow", "bull", "dino", "femur", "homer",
                             "mushroom", "handle", "sphere", "bunny00"})
      paths.push_back(CGAL::data_file_path(std::string("meshes/") + name + ".off"));

  int exit_code = all_converged;
  for (const std::string& path : paths) {
    Mesh mesh;
    try {
      PP::read_triangle_mesh(path, mesh);
    } catch (const std::exception& e) {
      std::printf("{\"mesh\":\"%s\",\"error\":\"%s\"}\n", path.c_str(), e.what());
      std::fflush(stdout);
      exit_code = invalid_input;
      continue;
    }
    const std::string name = path.substr(path.find_last_of('/') + 1);

    auto start = Clock::now();
    PP::Penner_triangulation t(mesh);
    CGAL::Static_boolean_property_map<Mesh::Edge_index, false> no_features;
    PP::Cross_field<Point> field = PP::compute_cross_field(mesh, no_features);
    PP::Holonomy_signature signature = PP::compute_holonomy_signature(mesh, no_features, field);
    const PP::Signature_corrections corrections = PP::correct_infeasible_signatures(mesh, no_features, field, signature);
    const PP::Metric_targets targets = PP::compute_metric_targets(t, mesh, signature, &field, &corrections);
    const double setup_seconds = seconds_since(start);
    std::size_t cones = 0;
    for (const PP::Angle_target& a : signature.targets) cones += a.is_sector ? a.quarter_turns != 2 : a.quarter_turns != 4;

    const PP::Metric_result result = PP::solve_seamless_metric(t, targets);
    double solve_seconds = 0., step_seconds = 0., product_seconds = 0., newton_factorization_seconds = 0.,
           line_search_seconds = 0., assembly_seconds = 0.;
    std::size_t trials = 0;
    for (std::size_t i = 1; i < result.log.size(); ++i) {
      solve_seconds += result.log[i].solve_seconds;
      step_seconds += result.log[i].seconds;
      product_seconds += result.log[i].product_seconds;
      newton_factorization_seconds += result.log[i].factorization_seconds;
      line_search_seconds += result.log[i].line_search_seconds;
      assembly_seconds += result.log[i].assembly_seconds;
      trials += result.log[i].line_search_trials;
    }
    const double n = result.newton_iterations ? double(result.newton_iterations) : 1.;

    // one factorization of J J^T at the final metric, with the solver's own factorization class
    PP::Metric_constraint_system system(t, targets);
    // (the lower triangle of J J^T as the solver forms it; the factorization reads only that triangle)
    Eigen::VectorXd F, d;
    Eigen::SparseMatrix<double, Eigen::RowMajor> J;
    system.evaluate(result.lambda, F, nullptr, true);
    system.assemble_jacobian(J);
    PP::internal::Min_norm_step newton_step;
    newton_step.compute(J, F, d);
    const Eigen::SparseMatrix<double> normal = newton_step.normal_matrix();
    PP::internal::Min_norm_step::Solver solver;
    start = Clock::now();
    solver.analyzePattern(normal);
    const double analysis_seconds = seconds_since(start);
    // the machine may be shared: the best of three factorizations is the factorization's own cost
    double factorization_seconds = 1e300;
    bool factorized = true;
    for (int repeat = 0; repeat < 3; ++repeat) {
      start = Clock::now();
      solver.factorize(normal);
      factorization_seconds = (std::min)(factorization_seconds, seconds_since(start));
      factorized = factorized && solver.info() == Eigen::Success;
    }

    std::printf("{\"mesh\":\"%s\",\"faces\":%zu,\"double_cover\":%s,\"cones\":%zu,\"constraints\":%zu,"
                "\"loops\":%zu,\"status\":\"%s\",\"iterations\":%zu,\"linear_solves\":%zu,\"max_error\":%.3g,"
                "\"interpolation_steps\":%zu,\"symbolic_analyses\":%zu,\"flips\":%zu,\"min_angle\":%.3g,\"setup_seconds\":%.3f,"
                "\"solve_seconds\":%.3f,\"total_seconds\":%.3f,\"seconds_per_step\":%.4f,"
                "\"linear_solve_seconds_per_step\":%.4f,\"analysis_seconds\":%.4f,\"factorization_seconds\":%.4f,"
                "\"step_over_factorization\":%.2f,\"factorized\":%s,\"linear_solver\":\"%s\","
                "\"per_step\":{\"product\":%.4f,\"factorization\":%.4f,\"line_search\":%.4f,\"trials\":%.2f,"
                "\"assembly\":%.4f},\"step_over_newton_factorization\":%.2f}\n",
                name.c_str(), std::size_t(mesh.num_faces()), t.is_double_cover() ? "true" : "false", cones,
                result.number_of_constraints, result.number_of_loop_constraints, PP::to_string(result.status),
                result.newton_iterations, result.linear_solves, result.max_error, result.interpolation_steps,
                result.symbolic_analyses,
                result.flips, result.min_angle, setup_seconds, result.seconds, setup_seconds + result.seconds,
                step_seconds / n, solve_seconds / n, analysis_seconds, factorization_seconds,
                factorization_seconds > 0. ? step_seconds / n / factorization_seconds : 0.,
                factorized ? "true" : "false", result.linear_solver, product_seconds / n,
                newton_factorization_seconds / n, line_search_seconds / n, double(trials) / n, assembly_seconds / n,
                newton_factorization_seconds > 0. ? step_seconds / newton_factorization_seconds : 0.);
    std::fflush(stdout);
    if (!result.ok() && exit_code == all_converged) exit_code = not_all_converged;
  }
  return exit_code;
}
