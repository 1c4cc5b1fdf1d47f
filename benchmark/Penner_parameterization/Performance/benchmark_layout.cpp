// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// From the solved metric to the map, over CGAL data meshes without features: the overlay of the input
// edges with Del(M, lambda), the layout to the plane, the simplification and the validation, each
// timed, in double and (with --high) in MPFR. Per mesh one JSON line: faces, flips, crossings, output
// size, errors, and the times of each stage next to the time of the solve that precedes them.
//
// usage: benchmark_layout [--high] [mesh ...]   (default: the CGAL data meshes of the solver issue)
// exit status: 0 when every map is valid, 1 when one is not, 2 when a mesh could not be read.

#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/field/correct_infeasible_signature.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>
#include <CGAL/Penner_parameterization/layout/compute_seamless_layout.h>
#include <CGAL/Penner_parameterization/solver/compute_metric_targets.h>
#include <CGAL/Penner_parameterization/solver/solve_seamless_metric.h>
#include <CGAL/Penner_parameterization/validation/validate_parameterization.h>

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

} // namespace

int main(int argc, char** argv)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = Kernel::Point_3;
  using Mesh = CGAL::Surface_mesh<Point>;
  namespace PP = CGAL::Penner_parameterization;

  bool high = false;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--high") high = true;
    else paths.push_back(argv[i]);
  }
  if (paths.empty())
    for (const char* name : {"elephant", "knot1", "eight", "camel", "cow", "bull", "dino", "femur", "homer",
                             "mushroom", "handle", "sphere", "bunny00"})
      paths.push_back(CGAL::data_file_path(std::string("meshes/") + name + ".off"));

  int exit_code = 0;
  for (const std::string& path : paths) {
    Mesh mesh;
    try {
      PP::read_triangle_mesh(path, mesh);
    } catch (const std::exception& e) {
      std::printf("{\"mesh\":\"%s\",\"error\":\"%s\"}\n", path.c_str(), e.what());
      exit_code = 2;
      continue;
    }
    const CGAL::Static_boolean_property_map<Mesh::Edge_index, false> no_features;
    PP::Cross_field<Point> field = PP::compute_cross_field(mesh, no_features);
    PP::Holonomy_signature signature = PP::compute_holonomy_signature(mesh, no_features, field);
    const PP::Signature_corrections corrections = PP::correct_infeasible_signatures(mesh, no_features, field, signature);
    PP::Penner_triangulation t(mesh);
    const PP::Metric_targets targets = PP::compute_metric_targets(t, mesh, signature, &field, &corrections);
    auto start = Clock::now();
    const PP::Metric_result solve = PP::solve_seamless_metric(t, targets);
    const double solve_seconds = seconds_since(start);
    if (!solve.ok()) {
      std::printf("{\"mesh\":\"%s\",\"error\":\"solve %s\"}\n", path.c_str(), PP::to_string(solve.status));
      exit_code = 1;
      continue;
    }
    PP::Layout_options options;
    if (high) options.precision = PP::Layout_options::Precision::high;
    Mesh refined;
    start = Clock::now();
    const PP::Layout_report layout = PP::compute_seamless_layout(mesh, t, solve.lambda, refined, options);
    const double layout_total = seconds_since(start);
    start = Clock::now();
    PP::Validation_options<Point> vo;
    vo.target_cone_angles = PP::refined_cone_targets(refined, t, targets.vertex_angles);
    const PP::Parameterization_validation v = PP::validate_parameterization(refined, PP::halfedge_uv_map(refined), vo);
    const double validation_seconds = seconds_since(start);
    if (!v.valid) exit_code = std::max(exit_code, 1);
    std::printf("{\"mesh\":\"%s\",\"faces\":%zu,\"precision\":\"%s\",\"flips\":%zu,\"crossings\":%zu,"
                "\"output_faces\":%zu,\"output_vertices\":%zu,\"removed_by_simplification\":%zu,\"inverted\":%zu,"
                "\"degenerate\":%zu,\"high_precision_reason\":\"%s\",\"max_seam_error\":%.3g,\"max_cone_error\":%.3g,\"valid\":%s,"
                "\"solve_seconds\":%.4f,\"overlay_seconds\":%.4f,\"layout_seconds\":%.4f,"
                "\"simplification_seconds\":%.4f,\"validation_seconds\":%.4f,\"layout_total_seconds\":%.4f,"
                "\"layout_over_solve\":%.4f}\n",
                path.c_str(), static_cast<std::size_t>(num_faces(mesh)), layout.used_high_precision ? "mpfr" : "double",
                layout.flips, layout.crossings, v.faces, v.vertices, layout.removed_by_simplification, v.inverted,
                v.degenerate, layout.high_precision_reason.c_str(), std::max(v.max_seam_angle_error, v.max_seam_length_error), v.max_cone_error,
                v.valid ? "true" : "false", solve_seconds, layout.seconds_overlay, layout.seconds_layout,
                layout.seconds_simplification, validation_seconds, layout_total, layout_total / solve_seconds);
    std::fflush(stdout);
  }
  return exit_code;
}
