// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Feature-aligned metric solve over CGAL data meshes with automatic features: features -> cross
// field -> signature -> feature-aligned metric (warm start, Algorithm 1, fallbacks). Per mesh one JSON
// line: faces, feature edges (hard, soft), rows of F^a and F^h, path taken, linear solves of each kind,
// errors, soft edges met, and where the time goes: linear solves (J J^T, factorization, solves) against
// evaluations (Delaunay flips, angles, Sigma paths, F), Jacobian assembly and projections.
//
// usage: benchmark_feature_solver [--no-warm-start] [mesh ...]   (default: the CAD meshes of issue 10)
// --no-warm-start runs Algorithm 1 from the embedded metric, to measure projections and outer steps.
// exit status: 0 when every mesh got a metric meeting its hard constraints, 1 otherwise, 2 when a mesh
// could not be read.

#include <CGAL/Penner_parameterization/features/compute_feature_structure.h>
#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/field/correct_infeasible_signature.h>
#include <CGAL/Penner_parameterization/field/salient_curvature_directions.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>
#include <CGAL/Penner_parameterization/solver/compute_feature_aligned_metric.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }
double share(double part, double whole) { return whole > 0. ? part / whole : 0.; }

enum Exit_code { all_solved = 0, not_all_solved = 1, invalid_input = 2 };

} // namespace

int main(int argc, char** argv)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  namespace PP = CGAL::Penner_parameterization;

  bool warm_start = true;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--no-warm-start") warm_start = false;
    else paths.push_back(arg);
  }
  if (paths.empty())
    for (const char* name : {"cube", "fandisk", "anchor", "rotor", "pinion", "joint", "part", "spool", "couplingdown",
                             "turbine", "blade", "fandisk_large", "anchor_dense", "cheese"})
      paths.push_back(CGAL::data_file_path(std::string("meshes/") + name + ".off"));

  int exit_code = all_solved;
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
    const auto start = Clock::now();
    PP::Feature_options feature_options;
    feature_options.source = PP::Feature_source::automatic;
    const PP::Feature_report features = PP::compute_feature_structure(mesh, feature_options);
    const auto is_feature = PP::edge_is_feature_map(mesh);
    PP::Cross_field_options field_options;
    field_options.soft_directions = PP::salient_curvature_directions(mesh, is_feature);
    PP::Cross_field<Kernel::Point_3> field = PP::compute_cross_field(mesh, is_feature, field_options);
    PP::Holonomy_signature signature = PP::compute_holonomy_signature(mesh, is_feature, field);
    const PP::Signature_corrections corrections = PP::correct_infeasible_signatures(mesh, is_feature, field, signature);
    const double setup_seconds = seconds_since(start);

    PP::Feature_aligned_metric_options options;
    if (!warm_start) options.solve.warm_start_iterations = 0;
    const auto solve_start = Clock::now();
    const PP::Feature_aligned_metric<Kernel::Point_3> m =
      PP::compute_feature_aligned_metric(mesh, field, signature, &corrections, options);
    const double solve_seconds = seconds_since(solve_start);
    const PP::Feature_metric_result& r = m.solve;
    const bool ok = m.has_metric() && (m.path == PP::Feature_solve_path::feature_free || r.max_hard_error <= 1e-10);
    if (!ok) exit_code = exit_code == invalid_input ? invalid_input : not_all_solved;
    const double in_algorithm = r.seconds;
    std::printf("{\"mesh\":\"%s\",\"faces\":%zu,\"feature_edges\":%zu,\"hard\":%zu,\"soft\":%zu,"
                "\"rows_full\":%zu,\"rows_hard\":%zu,\"length_rows\":%zu,\"path\":\"%s\",\"status\":\"%s\",\"stop\":\"%s\","
                "\"linear_solves\":%zu,\"warm_start_solves\":%zu,\"projection_solves\":%zu,\"outer_solves\":%zu,"
                "\"regularized_solves\":%zu,\"max_hard_error\":%.3g,\"max_full_error\":%.3g,\"soft_edges_met\":%zu,"
                "\"multi_segment_paths\":%zu,\"setup_seconds\":%.3f,\"solve_seconds\":%.3f,\"seconds_per_solve\":%.4g,"
                "\"share_linear_solves\":%.3f,\"share_evaluations\":%.3f,\"share_assembly\":%.3f,"
                "\"share_projections\":%.3f}\n",
                path.c_str(), std::size_t(mesh.number_of_faces()), features.feature_edges, features.hard, features.soft,
                m.full_rows, m.hard_rows, m.length_rows, PP::to_string(m.path), PP::to_string(r.status),
                PP::to_string(r.stop), m.linear_solves, r.warm_start_solves, r.projection_solves, r.outer_solves,
                r.regularized_solves, r.max_hard_error, r.max_full_error, m.soft.met, r.multi_segment_paths, setup_seconds,
                solve_seconds, r.linear_solves() ? r.solve_seconds / double(r.linear_solves()) : 0.,
                share(r.solve_seconds, in_algorithm), share(r.evaluation_seconds, in_algorithm),
                share(r.assembly_seconds, in_algorithm), share(r.projection_seconds, in_algorithm));
    std::fflush(stdout);
  }
  return exit_code;
}
