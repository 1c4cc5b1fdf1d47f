// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The integer-grid map against the seamless map it starts from (issue acceptance: the IGM stages take
// less time than the seamless map): per mesh the pipeline's default map, then
// compute_integer_grid_map() with the tool's defaults (about half as many quads as input faces).
// One JSON line per mesh: the seconds of the seamless map and of each IGM stage, their ratio, the
// T-mesh and quantization counts, and the map's validity (exact) and p99 (manual, section
// PennerIntegerGridMap).
//
// usage: benchmark_integer_grid_map [--repeat N] [--optimize-on-refined-mesh] [mesh ...]
//          (default: the 12 meshes of the manual's table)
//   --repeat N: each mesh N times, the fastest run of each part reported (timings of small meshes vary)
//   --optimize-on-refined-mesh: the optimization on the mesh refined along the traces, not on the
//     seamless mesh's triangles (Integer_grid_map_options::optimize_on_seamless_mesh = false)
// exit status: 0 when every integer-grid map is valid, 1 otherwise, 2 on a failed run.

#include <CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef CGAL_PENNER_HAS_LEMON
#include <CGAL/Penner_parameterization/quads/compute_integer_grid_map.h>

int main(int argc, char** argv)
{
  using Point = CGAL::Epick::Point_3;
  using Mesh = CGAL::Surface_mesh<Point>;
  namespace PP = CGAL::Penner_parameterization;
  using Clock = std::chrono::steady_clock;

  int repeat = 1;
  bool on_seamless_mesh = true;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = (std::max)(1, std::atoi(argv[++i]));
    else if (a == "--optimize-on-refined-mesh") on_seamless_mesh = false;
    else paths.push_back(a);
  }
  if (paths.empty())
    for (const char* name : {"part", "joint", "sphere", "eight", "fandisk", "spool", "pinion", "anchor_dense", "elephant", "bunny00",
                             "fandisk_large", "rotor"})
      paths.push_back(CGAL::data_file_path(std::string("meshes/") + name + ".off"));

  int status = 0;
  for (const std::string& path : paths) {
    try {
      Mesh mesh;
      PP::read_triangle_mesh(path, mesh);
      double seamless = 1e300, igm = 1e300, sanitization = 1e300, tmesh = 1e300, quantization = 1e300, start = 1e300,
             optimization = 1e300, tracing = 1e300, refinement = 1e300, patches = 1e300;
      PP::Integer_grid_map_result last;
      for (int k = 0; k < repeat; ++k) {
        Mesh refined, grid;
        const auto t0 = Clock::now();
        const auto run = PP::compute_feature_aligned_parameterization(mesh, refined);
        seamless = (std::min)(seamless, std::chrono::duration<double>(Clock::now() - t0).count());
        if (!run.has_map()) throw std::runtime_error("no seamless map: " + run.message);
        PP::Integer_grid_map_options<Point> options;
        options.target_quads = double(mesh.number_of_faces()) / 2.; // the tool's default
        options.optimize_on_seamless_mesh = on_seamless_mesh;
        last = PP::compute_integer_grid_map(refined, grid, options);
        igm = (std::min)(igm, last.seconds);
        sanitization = (std::min)(sanitization, last.seconds_sanitization);
        tmesh = (std::min)(tmesh, last.seconds_tmesh);
        quantization = (std::min)(quantization, last.seconds_quantization);
        start = (std::min)(start, last.seconds_start);
        optimization = (std::min)(optimization, last.seconds_optimization);
        tracing = (std::min)(tracing, last.tmesh.seconds_tracing);
        refinement = (std::min)(refinement, last.tmesh.seconds_refinement);
        patches = (std::min)(patches, last.tmesh.seconds_patches);
      }
      const PP::Integer_grid_map_result& r = last;
      std::printf("{\"mesh\": \"%s\", \"faces\": %zu, \"status\": \"%s\", \"valid\": %s, \"seamless_seconds\": %.4f, "
                  "\"igm_seconds\": %.4f, \"igm_over_seamless\": %.3f, \"sanitization_seconds\": %.4f, \"tmesh_seconds\": %.4f, "
                  "\"tracing_seconds\": %.4f, \"refinement_seconds\": %.4f, \"patches_seconds\": %.4f, "
                  "\"quantization_seconds\": %.4f, \"start_seconds\": %.4f, \"optimization_seconds\": %.4f, \"r_length\": %.3g, "
                  "\"r_angle\": %.3g, \"patches\": %zu, \"arcs\": %zu, \"refined_faces\": %zu, \"quads\": %zu, \"zero_arcs\": %zu, "
                  "\"arcs_below_half\": %zu, \"quantization_cost\": %.6g, \"quantization_exact\": %s, \"branch_nodes\": %zu, "
                  "\"inverted\": %zu, \"degenerate\": %zu, \"p99\": %.6g, \"max\": %.6g, \"optimized_on_seamless_mesh\": %s, "
                  "\"seamless_mesh_fallback\": \"%s\"}\n",
                  path.c_str(), std::size_t(mesh.number_of_faces()), PP::to_string(r.status), r.validation.is_valid() ? "true" : "false",
                  seamless, igm, igm / seamless, sanitization, tmesh, tracing, refinement, patches, quantization, start, optimization, r.sanitization.r_length,
                  r.sanitization.r_angle, r.tmesh.patches, r.tmesh.arcs, r.tmesh.refined_faces, r.quads, r.zero_arcs,
                  r.arcs_below_half, r.quantization_cost, r.quantization_exact ? "true" : "false", r.quantization_branch_nodes,
                  r.validation.inverted, r.validation.degenerate, r.quality.symmetric_dirichlet_p99, r.quality.symmetric_dirichlet_max,
                  r.optimized_on_seamless_mesh ? "true" : "false", r.seamless_mesh_fallback.c_str());
      std::fflush(stdout);
      if (!r.ok() || !r.validation.is_valid()) status = (std::max)(status, 1);
    } catch (const std::exception& e) {
      std::printf("{\"mesh\": \"%s\", \"error\": \"%s\"}\n", path.c_str(), e.what());
      status = 2;
    }
  }
  return status;
}
#else
int main()
{
  std::fprintf(stderr, "benchmark_integer_grid_map: built without the quad stage (CGAL_PENNER_WITH_QUADS)\n");
  return 2;
}
#endif
