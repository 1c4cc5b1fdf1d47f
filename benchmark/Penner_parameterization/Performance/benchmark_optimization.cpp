// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The post-optimization (paper appendix D) over CGAL data meshes: the pipeline's map without it, then
// optimize_parameterization() with the pipeline's budget (12 Newton steps, p = 2) and with the
// paper's schedule (p = 6 for up to 500 steps, then p = 2), the orientation term following the map's
// rotations as in the pipeline. Per mesh and schedule one JSON line: the
// seconds of the run without the optimization and of the optimization, split into assembly,
// factorizations and line searches, per Newton step, and the distortion before and after.
//
// usage: benchmark_optimization [--no-paper] [mesh ...]   (default: fandisk, bull, camel, elephant)
// exit status: 0 when every optimized map has no inverted triangle, 1 otherwise, 2 on a failed run.

#include <CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>
#include <CGAL/Penner_parameterization/layout/optimize_parameterization.h>
#include <CGAL/Penner_parameterization/validation/validate_parameterization.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
  using Point = CGAL::Epick::Point_3;
  using Mesh = CGAL::Surface_mesh<Point>;
  namespace PP = CGAL::Penner_parameterization;
  using Clock = std::chrono::steady_clock;

  bool paper = true;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-paper") paper = false;
    else paths.push_back(a);
  }
  if (paths.empty())
    for (const char* name : {"fandisk", "bull", "camel", "elephant"}) paths.push_back(CGAL::data_file_path(std::string("meshes/") + name + ".off"));

  int status = 0;
  for (const std::string& path : paths) {
    try {
      Mesh mesh;
      PP::read_triangle_mesh(path, mesh);
      Mesh refined;
      const auto start = Clock::now();
      const auto run = PP::compute_feature_aligned_parameterization(mesh, refined, PP::parameters::optimize(false));
      const double run_seconds = std::chrono::duration<double>(Clock::now() - start).count();
      if (!run.has_map()) {
        std::printf("{\"mesh\": \"%s\", \"error\": \"no map\"}\n", path.c_str());
        status = 2;
        continue;
      }
      std::vector<std::pair<std::string, PP::Uv_optimization_options<Point>>> schedules;
      schedules.emplace_back("pipeline", PP::internal::pipeline_optimization_options<Point>());
      if (paper) schedules.emplace_back("paper", PP::Uv_optimization_options<Point>());
      for (auto& [name, options] : schedules) {
        Mesh copy = refined;
        auto uv = PP::halfedge_uv_map(copy);
        const PP::Uv_optimization_report r = PP::optimize_parameterization(copy, uv, options);
        const PP::Parameterization_validation v = PP::validate_parameterization(copy, uv, PP::Validation_options<Point>());
        const int steps = r.iterations_first_norm + r.iterations_fallback_norm;
        std::printf("{\"mesh\": \"%s\", \"schedule\": \"%s\", \"faces\": %zu, \"free_variables\": %zu, \"run_seconds\": %.4f, "
                    "\"optimization_seconds\": %.4f, \"assembly_seconds\": %.4f, \"factorization_seconds\": %.4f, "
                    "\"line_search_seconds\": %.4f, \"steps\": %d, \"seconds_per_step\": %.5f, \"factorizations\": %zu, "
                    "\"stop\": \"%s\", \"p99_before\": %.6g, \"p99_after\": %.6g, \"max_before\": %.6g, \"max_after\": %.6g, "
                    "\"inverted\": %zu, \"max_constraint_residual_after\": %.3g}\n",
                    path.c_str(), name.c_str(), std::size_t(copy.number_of_faces()), r.free_variables, run_seconds, r.seconds,
                    r.seconds_assembly, r.seconds_factorization, r.seconds_line_search, steps,
                    steps > 0 ? r.seconds / steps : 0., r.factorizations, PP::to_string(r.stop),
                    r.quality_before.symmetric_dirichlet_p99, r.quality_after.symmetric_dirichlet_p99,
                    r.quality_before.symmetric_dirichlet_max, r.quality_after.symmetric_dirichlet_max,
                    v.inverted + v.degenerate, r.max_constraint_residual_after);
        std::fflush(stdout);
        if (v.inverted + v.degenerate > 0) status = (std::max)(status, 1);
      }
    } catch (const std::exception& e) {
      std::printf("{\"mesh\": \"%s\", \"error\": \"%s\"}\n", path.c_str(), e.what());
      status = 2;
    }
  }
  return status;
}
