// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Cost of one Newton-step evaluation of the intrinsic stage against one sparse factorization:
// Del(M, lambda) with its flip Jacobian under a random perturbation of the Penner coordinates of a
// ~100k-face mesh, then one Cholesky factorization of a cotangent-Laplacian-sized matrix of the same
// mesh. Prints one JSON line.
//
// usage: benchmark_intrinsic_delaunay [mesh.off] [perturbation amplitude] [seed]

#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <Eigen/Sparse>
#ifdef CGAL_PENNER_HAS_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double peak_rss_megabytes()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.;
}

} // namespace

int main(int argc, char** argv)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  namespace PP = CGAL::Penner_parameterization;

  const std::string name = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/refined_elephant.off");
  const double amplitude = argc > 2 ? std::atof(argv[2]) : 0.5;
  const unsigned seed = argc > 3 ? static_cast<unsigned>(std::atoi(argv[3])) : 1u;

  Mesh tm;
  if (!CGAL::IO::read_polygon_mesh(name, tm) || num_faces(tm) == 0) {
    std::fprintf(stderr, "cannot read %s\n", name.c_str());
    return EXIT_FAILURE;
  }

  auto start = Clock::now();
  PP::Penner_triangulation t(tm);
  const double construction_seconds = seconds_since(start);

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  Eigen::VectorXd x = t.initial_coordinates();
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += u(rng);

  // warm-up without the Jacobian, which also gives the flip-only cost
  t.reset(x);
  start = Clock::now();
  const PP::Delaunay_result plain = t.make_delaunay();
  const double plain_seconds = seconds_since(start);

  // the measured evaluation: reset to M0, flip to Del(M, lambda), accumulate D. A Newton loop runs
  // it once per step on the same object, so buffers are reused: the first run also pays the page
  // faults of fresh memory, the best of the repeats is the steady state.
  PP::Delaunay_options options;
  options.need_jacobian = true;
  PP::Delaunay_result r;
  double first_delaunay_seconds = 0., delaunay_seconds = 1e300;
  for (int repeat = 0; repeat < 3; ++repeat) {
    start = Clock::now();
    t.reset(x, true);
    r = t.make_delaunay(options);
    const double s = seconds_since(start);
    if (repeat == 0) first_delaunay_seconds = s;
    delaunay_seconds = std::min(delaunay_seconds, s);
  }
  if (!r.success) {
    std::fprintf(stderr, "Delaunay flips failed\n");
    return EXIT_FAILURE;
  }
  const std::size_t jacobian_nonzeros = t.flip_jacobian_rows().number_of_nonzeros();

  // d alpha / d lambda0 = (d alpha / d lambda~) D, refilled in place as in a Newton loop
  Eigen::SparseMatrix<double, Eigen::RowMajor> angle_jacobian;
  double first_angle_jacobian_seconds = 0., angle_jacobian_seconds = 1e300;
  for (int repeat = 0; repeat < 3; ++repeat) {
    start = Clock::now();
    t.corner_angle_jacobian(angle_jacobian);
    const double s = seconds_since(start);
    if (repeat == 0) first_angle_jacobian_seconds = s;
    angle_jacobian_seconds = std::min(angle_jacobian_seconds, s);
  }

  // cotangent Laplacian of the Delaunay metric (non-negative weights), plus a small diagonal shift
  std::vector<double> angle, cot;
  t.corner_angles(angle, &cot);
  const int nv = t.number_of_vertices();
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(4 * t.number_of_halfedges() + nv));
  double trace = 0.;
  for (int h = 0; h < t.number_of_halfedges(); ++h) {
    const int i = t.connectivity().source(h), j = t.connectivity().target(h);
    const double w = 0.5 * cot[h];
    triplets.emplace_back(i, j, -w);
    triplets.emplace_back(j, i, -w);
    triplets.emplace_back(i, i, w);
    triplets.emplace_back(j, j, w);
    trace += 2. * w;
  }
  const double shift = 1e-8 * trace / nv;
  for (int v = 0; v < nv; ++v) triplets.emplace_back(v, v, shift);
  Eigen::SparseMatrix<double> laplacian(nv, nv);
  laplacian.setFromTriplets(triplets.begin(), triplets.end());

  start = Clock::now();
#ifdef CGAL_PENNER_HAS_CHOLMOD
  const char* solver_name = "CholmodSupernodalLLT";
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> solver;
#else
  const char* solver_name = "SimplicialLDLT";
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
#endif
  solver.compute(laplacian);
  const double factorization_seconds = seconds_since(start);
  if (solver.info() != Eigen::Success) {
    std::fprintf(stderr, "factorization failed\n");
    return EXIT_FAILURE;
  }

  std::printf("{\"benchmark\":\"intrinsic_delaunay\",\"mesh\":\"%s\",\"vertices\":%d,\"faces\":%d,\"edges\":%d,"
              "\"perturbation\":%g,\"seed\":%u,\"construction_seconds\":%.6f,\"construction_flips\":%zu,"
              "\"flips\":%zu,\"delaunay_tests\":%zu,\"delaunay_with_jacobian_seconds\":%.6f,"
              "\"flips_per_second\":%.0f,\"first_delaunay_with_jacobian_seconds\":%.6f,\"delaunay_without_jacobian_seconds\":%.6f,"
              "\"flips_per_second_without_jacobian\":%.0f,\"flip_jacobian_nonzeros\":%zu,"
              "\"angle_jacobian_seconds\":%.6f,\"first_angle_jacobian_seconds\":%.6f,\"angle_jacobian_nonzeros\":%ld,\"factorization\":\"%s\","
              "\"factorization_matrix_size\":%d,\"factorization_seconds\":%.6f,"
              "\"ratio_delaunay_over_factorization\":%.4f,\"peak_rss_mb\":%.1f}\n",
              name.c_str(), nv, t.number_of_faces(), t.number_of_edges(), amplitude, seed, construction_seconds,
              t.construction_flips(), r.flips, r.delaunay_tests, delaunay_seconds,
              static_cast<double>(r.flips) / delaunay_seconds, first_delaunay_seconds, plain_seconds,
              static_cast<double>(plain.flips) / plain_seconds, jacobian_nonzeros, angle_jacobian_seconds, first_angle_jacobian_seconds,
              static_cast<long>(angle_jacobian.nonZeros()), solver_name, nv, factorization_seconds,
              delaunay_seconds / factorization_seconds, peak_rss_megabytes());
  return EXIT_SUCCESS;
}
