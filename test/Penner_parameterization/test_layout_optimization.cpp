// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The post-optimization of a uv map (paper appendix D): the face energy's derivatives against finite
// differences, the flip-free step, the exact constraint elimination (its rank against a QR), a
// flat grid back to isometry, and the pipeline's maps of the sphere, a cone-free torus and the cube
// with their seams, cones and features kept.

#include "intrinsic_test_utilities.h"
#include "sparse_test_matrices.h"

#include <CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h>
#include <CGAL/Penner_parameterization/compute_seamless_parameterization.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>
#include <CGAL/Penner_parameterization/input/refine_input_faces.h>
#include <CGAL/Penner_parameterization/layout/optimize_parameterization.h>
#include <CGAL/Penner_parameterization/layout/refine_distorted_faces.h>
#include <CGAL/Penner_parameterization/validation/measure_distortion.h>
#include <CGAL/Penner_parameterization/validation/validate_parameterization.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <Eigen/SparseQR>
#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <limits>
#include <random>

namespace {

namespace PP = CGAL::Penner_parameterization;
using penner_test::Mesh;
using penner_test::Point;
using Uv = CGAL::Epick::Point_2;

PP::internal::Uv_energy_face random_face(std::mt19937& rng)
{
  std::uniform_real_distribution<double> d(-1., 1.);
  PP::internal::Uv_energy_face face;
  const double p[3][3] = {{0., 0., 0.}, {1. + 0.3 * d(rng), 0.2 * d(rng), 0.1 * d(rng)}, {0.3 * d(rng), 1. + 0.3 * d(rng), 0.2 * d(rng)}};
  PP::internal::set_face_rest_shape(face, p, 1.);
  face.weight = 0.7;
  const double r = d(rng);
  face.target[0] = std::cos(r);
  face.target[1] = -std::sin(r);
  face.target[2] = std::sin(r);
  face.target[3] = std::cos(r);
  return face;
}

// The closed-form projection of the Hessian of e^p (an energy of |J|² and det J) is the
// eigen-decomposition's: negative eigenvalues clamped to 0, the rest kept
TEST(UvOptimization, ClosedFormHessianProjectionMatchesTheEigensolver)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-1., 1.);
  std::vector<Eigen::Vector4d> jacobians = {
    Eigen::Vector4d(1., 0., 0., 1.),                            // the isometry: j - g = 0
    Eigen::Vector4d(0.6, -0.8, 0.8, 0.6),                       // a rotation
    Eigen::Vector4d(2., 0., 0., 2.),                            // a similarity
    Eigen::Vector4d(3., 0.1, 0., 0.01),                         // nearly degenerate
    Eigen::Vector4d(0.2, 1.5, -0.3, 0.4)};                      // sheared
  for (int sample = 0; sample < 200; ++sample) {
    Eigen::Vector4d j(d(rng), d(rng), d(rng), d(rng));
    if (j[0] * j[3] - j[1] * j[2] <= 0.) std::swap(j[0], j[1]), std::swap(j[2], j[3]); // a positive det
    if (j[0] * j[3] - j[1] * j[2] > 1e-3) jacobians.push_back(j);
  }
  int indefinite = 0;
  for (int p : {1, 2, 6}) {
    for (const Eigen::Vector4d& j : jacobians) {
      Eigen::Vector4d ge;
      Eigen::Matrix4d he;
      const double e = PP::internal::symmetric_dirichlet(j, &ge, &he);
      ASSERT_TRUE(std::isfinite(e));
      Eigen::Matrix4d h = p * std::pow(e, p - 1) * he;
      if (p > 1) h += p * (p - 1) * std::pow(e, p - 2) * ge * ge.transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(h);
      if (eigen.eigenvalues().minCoeff() < 0.) ++indefinite;
      const Eigen::Matrix4d expected =
        eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.).asDiagonal() * eigen.eigenvectors().transpose();
      const Eigen::Matrix4d projected = PP::internal::project_symmetric_dirichlet_hessian(h, j, p * std::pow(e, p - 1));
      EXPECT_LE((projected - expected).norm(), 1e-10 * (1. + h.norm())) << "p = " << p << ", J = " << j.transpose();
    }
  }
  EXPECT_GT(indefinite, 10); // the test sees the clamping, not only positive definite blocks

  // the same for the conformal distortion c = |J|^2 / det J, which is never convex (one of the
  // complement's eigenvalues, 2 / det - |J|^2 / det^2, is <= 0): its value is s1 / s2 + s2 / s1
  int clamped = 0;
  for (const Eigen::Vector4d& j : jacobians) {
    Eigen::Vector4d gc;
    Eigen::Matrix4d hc;
    const double c = PP::internal::conformal_distortion(j, &gc, &hc);
    const Eigen::JacobiSVD<Eigen::Matrix2d> svd((Eigen::Matrix2d() << j[0], j[1], j[2], j[3]).finished());
    const Eigen::Vector2d s = svd.singularValues();
    EXPECT_NEAR(c, s[0] / s[1] + s[1] / s[0], 1e-9 * c);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(hc);
    if (eigen.eigenvalues().minCoeff() < -1e-12 * hc.norm()) ++clamped;
    const Eigen::Matrix4d expected =
      eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.).asDiagonal() * eigen.eigenvectors().transpose();
    const double det = j[0] * j[3] - j[1] * j[2];
    const double by_det = j.squaredNorm() / (det * det); // Ψ_|J|² = 1 / det, Ψ_det = -|J|² / det²
    const Eigen::Matrix4d projected = PP::internal::project_isotropic_hessian(hc, j, 2 / det - by_det, 2 / det + by_det);
    EXPECT_LE((projected - expected).norm(), 1e-10 * (1. + hc.norm())) << "J = " << j.transpose();
  }
  EXPECT_GT(clamped, 100);
}

TEST(UvOptimization, FaceEnergyDerivativesMatchFiniteDifferences)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1., 1.);
  for (int norm : {1, 2, 6}) {
   for (double conformal : {0., 0.7}) {
    for (int sample = 0; sample < 5; ++sample) {
      const PP::internal::Uv_energy_face face = random_face(rng);
      // a positive uv triangle near (0,0), (1,0), (0,1)
      double x[6] = {0.1 * d(rng), 1. + 0.2 * d(rng), 0.1 * d(rng), 0.1 * d(rng), 0.1 * d(rng), 1. + 0.2 * d(rng)};
      PP::internal::Uv_energy_weights w;
      w.norm = norm;
      w.conformal = conformal;
      Eigen::Matrix<double, 6, 1> g;
      Eigen::Matrix<double, 6, 6> h;
      const double e = PP::internal::face_energy(face, x, w, &g, &h, false);
      ASSERT_TRUE(std::isfinite(e));
      const double step = 1e-6;
      double worst_g = 0., worst_h = 0., scale_g = 0., scale_h = 0.;
      for (int a = 0; a < 6; ++a) {
        double xp[6], xm[6];
        std::copy(x, x + 6, xp);
        std::copy(x, x + 6, xm);
        xp[a] += step;
        xm[a] -= step;
        const double fd = (PP::internal::face_energy(face, xp, w) - PP::internal::face_energy(face, xm, w)) / (2 * step);
        worst_g = (std::max)(worst_g, std::abs(fd - g[a]));
        scale_g = (std::max)(scale_g, std::abs(g[a]));
        Eigen::Matrix<double, 6, 1> gp, gm;
        PP::internal::face_energy(face, xp, w, &gp);
        PP::internal::face_energy(face, xm, w, &gm);
        const Eigen::Matrix<double, 6, 1> column = (gp - gm) / (2 * step);
        for (int b = 0; b < 6; ++b) {
          worst_h = (std::max)(worst_h, std::abs(column[b] - h(b, a)));
          scale_h = (std::max)(scale_h, std::abs(h(b, a)));
        }
      }
      EXPECT_LE(worst_g, 1e-6 * (1 + scale_g)) << "p = " << norm << ", conformal weight " << conformal;
      EXPECT_LE(worst_h, 1e-5 * (1 + scale_h)) << "p = " << norm << ", conformal weight " << conformal;
      // the projected Hessian is positive semidefinite
      Eigen::Matrix<double, 6, 6> projected;
      PP::internal::face_energy(face, x, w, nullptr, &projected, true);
      const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(projected).eigenvalues().minCoeff();
      EXPECT_GE(smallest, -1e-9 * projected.norm());
    }
   }
  }
  // e = sigma1^2 + sigma2^2 + sigma1^-2 + sigma2^-2, as measure_distortion() computes it
  const double p[3][3] = {{0., 0., 0.}, {2., 0., 0.}, {0.5, 1.5, 0.}};
  const double u[3][2] = {{0., 0.}, {1., 0.3}, {0.2, 1.1}};
  PP::internal::Uv_energy_face face;
  PP::internal::set_face_rest_shape(face, p, 1.);
  const double x[6] = {u[0][0], u[1][0], u[2][0], u[0][1], u[1][1], u[2][1]};
  const std::pair<double, double> s = PP::internal::triangle_singular_values(p, u, 1.);
  EXPECT_NEAR(PP::internal::symmetric_dirichlet(PP::internal::face_jacobian(face, x)),
              s.first * s.first + s.second * s.second + 1 / (s.first * s.first) + 1 / (s.second * s.second), 1e-12);
}

TEST(UvOptimization, LargestPositiveStepStopsAtTheFlip)
{
  // (0,0), (1,0), (0,1) with the third corner moving to (0,-1): zero area at half the step
  const double x[6] = {0., 1., 0., 0., 0., 1.};
  const double flip[6] = {0., 0., 0., 0., 0., -2.};
  EXPECT_NEAR(PP::internal::largest_positive_step(x, flip), 0.5, 1e-15);
  // a rotation of the triangle never flips it along the straight path? a scaling never does
  const double grow[6] = {0., 1., 0., 0., 0., 1.};
  EXPECT_TRUE(std::isinf(PP::internal::largest_positive_step(x, grow)));
  // a shear through a degenerate triangle and out again: the first root of the quadratic
  const double swap[6] = {0., -1., 1., 0., 1., -1.}; // corner 1 to (0,1), corner 2 to (1,0) at s = 1
  EXPECT_NEAR(PP::internal::largest_positive_step(x, swap), 0.5, 1e-15);
}

// a flat n x n grid of the unit square, the uv map stretched and bent; every boundary edge on an axis
Mesh flat_grid(int n, std::vector<Mesh::Vertex_index>& vertices)
{
  Mesh mesh;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) vertices.push_back(mesh.add_vertex(Point(double(i) / n, double(j) / n, 0.)));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto a = vertices[j * (n + 1) + i], b = vertices[j * (n + 1) + i + 1], c = vertices[(j + 1) * (n + 1) + i + 1],
                 d = vertices[(j + 1) * (n + 1) + i];
      mesh.add_face(a, b, c);
      mesh.add_face(a, c, d);
    }
  return mesh;
}

TEST(UvOptimization, FlatGridGoesBackToIsometry)
{
  std::vector<Mesh::Vertex_index> vertices;
  Mesh mesh = flat_grid(8, vertices);
  auto uv = PP::halfedge_uv_map(mesh);
  for (auto h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    const Point& p = mesh.point(mesh.target(h));
    // stretched by 2 in u and bent inside; the boundary stays on the lines of a rectangle
    const double bend = 0.15 * std::sin(CGAL_PI * p.x()) * std::sin(CGAL_PI * p.y());
    put(uv, h, Uv(2 * p.x() + bend, p.y() + 0.5 * bend));
  }
  PP::Uv_optimization_options<Point> options;
  options.decrement_tolerance = 1e-14;
  // a cross field along the axes of the square: the isometry is then field-aligned too
  options.face_directions.assign(mesh.number_of_faces(), CGAL::Epick::Vector_3(1., 0., 0.));
  const PP::Uv_optimization_report r = PP::optimize_parameterization(mesh, uv, options);
  std::cout << "grid: " << PP::to_string(r.stop) << " after " << r.iterations_first_norm << " + " << r.iterations_fallback_norm
            << " steps, energy " << r.energy_start << " -> " << r.energy_end << ", p99 " << r.quality_before.symmetric_dirichlet_p99
            << " -> " << r.quality_after.symmetric_dirichlet_p99 << ", max " << r.quality_after.symmetric_dirichlet_max << "\n";
  EXPECT_EQ(r.stop, PP::Uv_optimization_report::Stop::converged);
  EXPECT_TRUE(r.changed);
  EXPECT_GT(r.quality_before.symmetric_dirichlet_max, 4.5);
  // isometric: e = 4 on every triangle
  EXPECT_NEAR(r.quality_after.symmetric_dirichlet_max, 4., 1e-6);
  EXPECT_NEAR(r.quality_after.symmetric_dirichlet_mean, 4., 1e-6);
  EXPECT_EQ(r.boundary_rows, 32u); // every boundary side stays on its line
  EXPECT_LE(r.max_constraint_residual_after, 1e-15);
  // the energy never increases
  for (std::size_t i = 1; i < r.energy_history.size(); ++i) {
    if (r.norm_history[i] == r.norm_history[i - 1]) {
      EXPECT_LE(r.energy_history[i], r.energy_history[i - 1]);
    }
  }
  // the boundary is still a rectangle: every boundary edge on an axis
  const PP::Parameterization_validation v =
    PP::validate_parameterization(mesh, uv, PP::parameters::cone_angles(penner_test::embedded_angle_sums(mesh)));
  EXPECT_EQ(v.inverted + v.degenerate, 0u);
  EXPECT_LE(v.max_cone_error, 1e-10);
}

TEST(UvOptimization, ReusedFactorizationsStillConvergeToTheIsometry)
{
  // the stretched grid again, each factorization reused for two more full steps: the same
  // isometric end, fewer factorizations than steps, and the energy still never increases
  std::vector<Mesh::Vertex_index> vertices;
  Mesh mesh = flat_grid(8, vertices);
  auto uv = PP::halfedge_uv_map(mesh);
  for (auto h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    const Point& p = mesh.point(mesh.target(h));
    const double bend = 0.15 * std::sin(CGAL_PI * p.x()) * std::sin(CGAL_PI * p.y());
    put(uv, h, Uv(2 * p.x() + bend, p.y() + 0.5 * bend));
  }
  PP::Uv_optimization_options<Point> options;
  options.decrement_tolerance = 1e-14;
  options.first_norm = options.fallback_norm = 2;
  options.reuse_factorization = 2;
  options.face_directions.assign(mesh.number_of_faces(), CGAL::Epick::Vector_3(1., 0., 0.));
  const PP::Uv_optimization_report r = PP::optimize_parameterization(mesh, uv, options);
  const int steps = r.iterations_first_norm + r.iterations_fallback_norm;
  std::cout << "grid, reused factorizations: " << PP::to_string(r.stop) << " after " << steps << " steps, "
            << r.factorizations << " factorizations, " << r.reused_factorizations << " reused, max "
            << r.quality_after.symmetric_dirichlet_max << "\n";
  EXPECT_EQ(r.stop, PP::Uv_optimization_report::Stop::converged);
  EXPECT_NEAR(r.quality_after.symmetric_dirichlet_max, 4., 1e-6);
  EXPECT_GT(r.reused_factorizations, 0u);
  EXPECT_LT(r.factorizations, std::size_t(steps));
  EXPECT_GE(r.factorizations + r.reused_factorizations, std::size_t(steps)); // every step has a direction
  for (std::size_t i = 1; i < r.energy_history.size(); ++i) EXPECT_LE(r.energy_history[i], r.energy_history[i - 1]);
}

#ifdef CGAL_PENNER_HAS_CHOLMOD
TEST(UvOptimization, NewtonSolverFactorsLargeHessiansSupernodalAndFallsBackToLdlt)
{
  // Above Fill_reducing_ordering::supernodal_flops the Hessian is factored by CHOLMOD's supernodal
  // LL^T; with the threshold lowered, the 100 x 100 grid takes that path. A positive definite matrix
  // gives the LDL^T's direction up to rounding; an indefinite one has no LL^T, and the LDL^T under the
  // same ordering takes over.
  using Solver = CGAL::Penner_parameterization::internal::Uv_newton_solver;
  const int side = 100, n = side * side;
  const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(n, -1., 1.);
  const Eigen::SparseMatrix<double> definite = sparse_test::grid_laplacian_lower(side, 4.5);
  Solver simplicial, supernodal;
  supernodal.set_supernodal_flops(0.);
  Eigen::VectorXd x_simplicial, x_supernodal;
  ASSERT_TRUE(simplicial.factor(definite));
  ASSERT_TRUE(simplicial.solve(rhs, x_simplicial));
  EXPECT_FALSE(simplicial.supernodal_factored());
  ASSERT_TRUE(supernodal.factor(definite));
  EXPECT_TRUE(supernodal.supernodal_factored());
  EXPECT_FALSE(supernodal.holds_permuted_ldlt());
  ASSERT_TRUE(supernodal.solve(rhs, x_supernodal));
  const Eigen::SparseMatrix<double> full = definite.selfadjointView<Eigen::Lower>();
  EXPECT_LT((full * x_supernodal - rhs).norm(), 1e-12 * rhs.norm());
  EXPECT_LT((x_supernodal - x_simplicial).norm(), 1e-12 * x_simplicial.norm());
  // the same pattern, indefinite (eigenvalues 0.00097 (a^2 + b^2) - 0.011 as in the test below)
  const Eigen::SparseMatrix<double> indefinite = sparse_test::grid_laplacian_lower(side, 4. - 0.011);
  ASSERT_TRUE(supernodal.factor(indefinite));
  EXPECT_FALSE(supernodal.supernodal_factored()) << "an indefinite matrix has no Cholesky factor";
  EXPECT_TRUE(supernodal.holds_permuted_ldlt());
  ASSERT_TRUE(supernodal.solve(rhs, x_supernodal));
  const Eigen::SparseMatrix<double> full_indefinite = indefinite.selfadjointView<Eigen::Lower>();
  EXPECT_LT((full_indefinite * x_supernodal - rhs).norm(), 1e-10 * rhs.norm());
  // definite again: supernodal again, and the LDL^T released; after a second failure, LDL^T only
  ASSERT_TRUE(supernodal.factor(definite));
  EXPECT_TRUE(supernodal.supernodal_factored());
  EXPECT_FALSE(supernodal.holds_permuted_ldlt()) << "one factor at a time";
  ASSERT_TRUE(supernodal.solve(rhs, x_supernodal));
  EXPECT_LT((x_supernodal - x_simplicial).norm(), 1e-12 * x_simplicial.norm());
  ASSERT_TRUE(supernodal.factor(indefinite));
  EXPECT_FALSE(supernodal.supernodal_factored());
  ASSERT_TRUE(supernodal.factor(definite));
  EXPECT_FALSE(supernodal.supernodal_factored()) << "two failures: the LDL^T from then on";
  ASSERT_TRUE(supernodal.solve(rhs, x_supernodal));
  EXPECT_EQ((x_supernodal - x_simplicial).cwiseAbs().maxCoeff(), 0.) << "the simplicial factor itself";
}
#endif

TEST(UvOptimization, NewtonSolverSwitchesBetweenTheOrderings)
{
  // The solver of the reduced system on a 100 x 100 grid Laplacian (the size from which it factors
  // under the fill-reducing ordering), shifted so that it is indefinite: the direction under either
  // ordering solves the same system; after use_own_ordering() the factor is Eigen's AMD-ordered
  // LDL^T, and after use_fill_reducing_ordering() the first one again, both bit for bit.
  using Solver = CGAL::Penner_parameterization::internal::Uv_newton_solver;
  using Ordering = CGAL::Penner_parameterization::internal::Fill_reducing_ordering;
  const int side = 100, n = side * side;
  ASSERT_GE(n, Ordering::min_rows);
  // eigenvalues 0.00097 (a^2 + b^2) - 0.011 for small a, b >= 1: the nearest to 0 is 0.0013 away
  Eigen::SparseMatrix<double> lower = sparse_test::grid_laplacian_lower(side, 4. - 0.011);
  const Eigen::SparseMatrix<double> full = lower.selfadjointView<Eigen::Lower>();
  const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(n, -1., 1.);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> reference(lower);
  ASSERT_EQ(reference.info(), Eigen::Success);
  const Eigen::VectorXd x_reference = reference.solve(rhs);

  Solver solver;
  Eigen::VectorXd x;
  EXPECT_FALSE(solver.solve(rhs, x)) << "no factorization yet";
  EXPECT_FALSE(solver.use_own_ordering()) << "nothing to switch from before the first factorization";
  EXPECT_FALSE(solver.use_fill_reducing_ordering());
  ASSERT_TRUE(solver.factor(lower));
  Eigen::VectorXd x_permuted, x_own, x_back;
  ASSERT_TRUE(solver.solve(rhs, x_permuted));
  EXPECT_LT((full * x_permuted - rhs).norm(), 1e-10 * rhs.norm());
#ifdef CGAL_PENNER_HAS_CHOLMOD
  EXPECT_TRUE(solver.permuted());
  ASSERT_TRUE(solver.use_own_ordering());
  EXPECT_FALSE(solver.permuted());
  EXPECT_FALSE(solver.use_own_ordering()) << "a second switch to the same ordering";
  ASSERT_TRUE(solver.factor(lower));
  ASSERT_TRUE(solver.solve(rhs, x_own));
  EXPECT_EQ((x_own - x_reference).cwiseAbs().maxCoeff(), 0.);
  const double difference = (x_permuted - x_own).norm() / x_own.norm();
  std::cout << "grid " << side << " x " << side << ", indefinite: directions under the two orderings differ by "
            << difference << " (relative)\n";
  EXPECT_GT(difference, 0.) << "the two orderings round differently";
  EXPECT_LT(difference, 1e-8);
  ASSERT_TRUE(solver.use_fill_reducing_ordering());
  EXPECT_TRUE(solver.permuted());
  EXPECT_FALSE(solver.use_fill_reducing_ordering());
  ASSERT_TRUE(solver.factor(lower));
  ASSERT_TRUE(solver.solve(rhs, x_back));
  EXPECT_EQ((x_back - x_permuted).cwiseAbs().maxCoeff(), 0.);
  ASSERT_TRUE(solver.use_own_ordering());
#else
  EXPECT_FALSE(solver.permuted()) << "without CHOLMOD, no fill-reducing ordering";
  EXPECT_EQ((x_permuted - x_reference).cwiseAbs().maxCoeff(), 0.);
#endif
  // new values on the same pattern, under Eigen's ordering
  for (int c = 0; c < n; ++c) lower.coeffRef(c, c) += 1.;
  ASSERT_TRUE(solver.factor(lower));
  ASSERT_TRUE(solver.solve(rhs, x_own));
  reference.factorize(lower);
  EXPECT_EQ((x_own - reference.solve(rhs)).cwiseAbs().maxCoeff(), 0.);

  // below min_rows the solver has its own ordering from the start: nothing to switch
  Solver small;
  const Eigen::SparseMatrix<double> block = lower.topLeftCorner(900, 900);
  ASSERT_TRUE(small.factor(block));
  EXPECT_FALSE(small.permuted());
  EXPECT_FALSE(small.use_own_ordering());
  EXPECT_FALSE(small.use_fill_reducing_ordering());
}

TEST(UvOptimization, LineSearchRefusesAFlippingStep)
{
  // A hexagonal fan whose boundary is pinned in uv to a non-convex star (its edges are off the axes,
  // so their ends stay where they are). The inner vertex lies far out towards one spike in 3D; the
  // orientation energy, nearly quadratic with a small barrier weight, puts its minimum for the inner
  // vertex inside that thin spike, outside the star's kernel (about (0.54, 0.01), computed
  // separately): the full Newton step flips triangles, and the largest flip-free step has to cut it.
  Mesh mesh;
  std::vector<Mesh::Vertex_index> ring;
  for (int k = 0; k < 6; ++k)
    ring.push_back(mesh.add_vertex(Point(std::cos(k * CGAL_PI / 3), std::sin(k * CGAL_PI / 3), 0.)));
  const auto m = mesh.add_vertex(Point(0.7, 0., 0.));
  for (int k = 0; k < 6; ++k) mesh.add_face(ring[std::size_t(k)], ring[std::size_t((k + 1) % 6)], m);
  auto uv = PP::halfedge_uv_map(mesh);
  for (auto h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    const auto v = mesh.target(h);
    if (v == m) {
      put(uv, h, Uv(0., 0.));
      continue;
    }
    const int k = int(std::size_t(v));
    const double radius = k % 2 == 0 ? 1. : 0.3;
    put(uv, h, Uv(radius * std::cos(k * CGAL_PI / 3 + 0.1), radius * std::sin(k * CGAL_PI / 3 + 0.1)));
  }
  PP::Uv_optimization_options<Point> options;
  options.first_norm = options.fallback_norm = 2;
  options.symmetric_dirichlet_weight = 1e-6;
  options.face_directions.assign(mesh.number_of_faces(), CGAL::Epick::Vector_3(1., 0., 0.));
  const PP::Uv_optimization_report r = PP::optimize_parameterization(mesh, uv, options);
  std::cout << "fan: " << r.steps_limited_by_flips << " steps cut by the flip bound, " << r.refused_trials << " trials refused, "
            << r.iterations_first_norm << " steps, " << r.free_variables << " free variables, energy " << r.energy_start
            << " -> " << r.energy_end << "\n";
  EXPECT_EQ(r.free_variables, 2u); // the inner vertex only
  EXPECT_GT(r.steps_limited_by_flips, 0u);
  EXPECT_LT(r.energy_end, r.energy_start);
  const PP::Parameterization_validation v =
    PP::validate_parameterization(mesh, uv, PP::parameters::cone_angles(penner_test::embedded_angle_sums(mesh)));
  EXPECT_EQ(v.inverted + v.degenerate, 0u);
  // the inner vertex is still flat (the ring's uv angles are those of the star)
  double sum = 0.;
  for (auto h : CGAL::halfedges_around_target(mesh.halfedge(m), mesh)) {
    const Uv p = get(uv, h), q = get(uv, mesh.next(h)), s = get(uv, mesh.prev(h));
    sum += std::atan2((q.x() - p.x()) * (s.y() - p.y()) - (q.y() - p.y()) * (s.x() - p.x()),
                      (q.x() - p.x()) * (s.x() - p.x()) + (q.y() - p.y()) * (s.y() - p.y()));
  }
  EXPECT_NEAR(sum, 2 * CGAL_PI, 1e-12);
}

TEST(UvOptimization, EliminationIsExactAndRevealsTheRankOfTheSeamRows)
{
  // the constraint rows of eight's map: the elimination's rank against a sparse QR of the same rows
  Mesh mesh = penner_test::load_mesh("eight.off");
  Mesh refined;
  const auto r = PP::compute_feature_aligned_parameterization(mesh, refined, PP::parameters::optimize(false));
  ASSERT_TRUE(r.ok()) << r.message;
  auto uv = PP::halfedge_uv_map(refined);
  auto corner = [&](Mesh::Halfedge_index h) { return get(uv, h); };
  const PP::internal::Uv_values values = PP::internal::group_uv_values(refined, corner);
  const auto rows = PP::internal::uv_constraint_rows(refined, corner, values, [](Mesh::Edge_index) { return false; }, 1e-9);
  const PP::internal::Constraint_elimination elimination = PP::internal::eliminate_constraints(2 * values.count, rows.kept);
  std::vector<Eigen::Triplet<double>> triplets;
  for (std::size_t i = 0; i < rows.kept.size(); ++i)
    for (const auto& entry : rows.kept[i]) triplets.emplace_back(int(i), int(entry.first), entry.second);
  Eigen::SparseMatrix<double> c(Eigen::Index(rows.kept.size()), Eigen::Index(2 * values.count));
  c.setFromTriplets(triplets.begin(), triplets.end());
  c.makeCompressed();
  Eigen::SparseQR<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> qr;
  qr.setPivotThreshold(1e-10);
  qr.compute(c);
  ASSERT_EQ(qr.info(), Eigen::Success);
  std::cout << "eight: " << rows.kept.size() << " rows (" << rows.seam << " seam edges), rank " << elimination.rank
            << ", QR rank " << qr.rank() << ", " << elimination.dependent_rows << " dependent\n";
  EXPECT_GT(rows.seam, 0u);
  EXPECT_EQ(elimination.rank, std::size_t(qr.rank()));
  EXPECT_EQ(elimination.rank + elimination.dependent_rows, rows.kept.size());
  // C N = 0 exactly: the rows hold for every z
  const Eigen::SparseMatrix<double> product = c * elimination.basis;
  double largest = 0.;
  for (Eigen::Index k = 0; k < product.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(product, k); it; ++it) largest = (std::max)(largest, std::abs(it.value()));
  EXPECT_EQ(largest, 0.);
}

TEST(UvOptimization, ReducedSystemAssemblyMatchesTheDenseProductWithFixedElements)
{
  // N^T H N and N^T g assembled element by element against the dense products, for an element
  // whose variables are all fixed (empty rows of N: no free column, so its block adds nothing), one
  // whose rows of N are the identity and one with a general T. The fixed element comes first: an
  // assembly that took its empty T for the identity added its block to the next element's entries
  // (and out of bounds under the sanitizers), which is how CGAL's fold and boeing crashed.
  const int n = 12, m = 6;
  std::vector<Eigen::Triplet<double>> triplets;
  // variables 0..2 fixed; 3..8 are z_0..z_5; 9..11 combinations
  for (int i = 3; i < 9; ++i) triplets.emplace_back(i, i - 3, 1.);
  triplets.emplace_back(9, 0, 1.);
  triplets.emplace_back(9, 4, -1.);
  triplets.emplace_back(10, 2, 1.);
  triplets.emplace_back(11, 5, -1.);
  triplets.emplace_back(11, 1, 1.);
  Eigen::SparseMatrix<double> basis(n, m);
  basis.setFromTriplets(triplets.begin(), triplets.end());
  const std::vector<std::vector<std::size_t>> elements = {{0, 1, 2}, {3, 4, 5, 6}, {7, 9, 10, 11, 0}};
  PP::internal::Reduced_system_assembly assembly(elements, basis);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-1., 1.);
  Eigen::MatrixXd dense_h = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd dense_g = Eigen::VectorXd::Zero(n), gz;
  assembly.clear(gz);
  for (std::size_t k = 0; k < elements.size(); ++k) {
    const std::size_t c = elements[k].size();
    Eigen::MatrixXd a = Eigen::MatrixXd::NullaryExpr(Eigen::Index(c), Eigen::Index(c), [&]() { return d(rng); });
    const Eigen::MatrixXd h = a * a.transpose(); // symmetric: its column-major data is the row-major add() reads
    const Eigen::VectorXd g = Eigen::VectorXd::NullaryExpr(Eigen::Index(c), [&]() { return d(rng); });
    for (std::size_t i = 0; i < c; ++i) {
      dense_g[Eigen::Index(elements[k][i])] += g[Eigen::Index(i)];
      for (std::size_t j = 0; j < c; ++j)
        dense_h(Eigen::Index(elements[k][i]), Eigen::Index(elements[k][j])) += h(Eigen::Index(i), Eigen::Index(j));
    }
    assembly.add(k, g.data(), h.data(), gz);
  }
  const Eigen::MatrixXd dn = Eigen::MatrixXd(basis);
  const Eigen::MatrixXd expected = dn.transpose() * dense_h * dn;
  const Eigen::VectorXd expected_g = dn.transpose() * dense_g;
  const Eigen::MatrixXd lower = Eigen::MatrixXd(assembly.lower());
  double error = 0.;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j <= i; ++j) error = (std::max)(error, std::abs(lower(i, j) - expected(i, j)));
  std::cout << "reduced system: largest entry error " << error << ", gradient error " << (gz - expected_g).lpNorm<Eigen::Infinity>() << "\n";
  EXPECT_LE(error, 1e-12);
  EXPECT_LE((gz - expected_g).lpNorm<Eigen::Infinity>(), 1e-12);
  // the gradient alone, as the steps that reuse a factorization assemble it
  Eigen::VectorXd gz2 = Eigen::VectorXd::Zero(m);
  std::mt19937 again(3);
  for (std::size_t k = 0; k < elements.size(); ++k) {
    const std::size_t c = elements[k].size();
    for (std::size_t i = 0; i < c * c; ++i) d(again); // the same draws as above
    Eigen::VectorXd g(static_cast<Eigen::Index>(c));
    for (std::size_t i = 0; i < c; ++i) g[Eigen::Index(i)] = d(again);
    assembly.add_gradient(k, g.data(), gz2);
  }
  EXPECT_LE((gz2 - expected_g).lpNorm<Eigen::Infinity>(), 1e-12);
}

// faces of a map whose six uv variables the constraint rows all fix (no free variable left)
std::size_t faces_without_free_variables(Mesh& refined)
{
  auto uv = PP::halfedge_uv_map(refined);
  auto corner = [&](Mesh::Halfedge_index h) { return get(uv, h); };
  const PP::internal::Uv_values values = PP::internal::group_uv_values(refined, corner);
  std::function<bool(Mesh::Edge_index)> feature = PP::feature_edge_predicate(refined);
  if (!feature) feature = [](Mesh::Edge_index) { return false; };
  const auto rows = PP::internal::uv_constraint_rows(refined, corner, values, feature, 1e-9);
  const PP::internal::Constraint_elimination elimination = PP::internal::eliminate_constraints(2 * values.count, rows.kept);
  const Eigen::SparseMatrix<double, Eigen::RowMajor> by_row = elimination.basis;
  std::size_t count = 0;
  for (Mesh::Face_index f : refined.faces()) {
    bool fixed = true;
    for (Mesh::Halfedge_index h : CGAL::halfedges_around_face(refined.halfedge(f), refined))
      for (int c = 0; c < 2; ++c)
        if (by_row.row(Eigen::Index(2 * values.of_corner[std::size_t(h)] + std::size_t(c))).nonZeros() > 0) fixed = false;
    count += fixed;
  }
  return count;
}

TEST(UvOptimization, MapsWithFacesWithoutFreeVariablesAreOptimized)
{
  // CGAL's fold and boeing (122 components with boundary). The post-optimization crashed on them
  // (SIGSEGV) when their boundary was off the axes: the pins of the unaligned boundary edges then fix
  // every uv value of some faces. The pipeline now puts the boundary on the axes, so their maps are
  // turned off them here, and optimized by the stage itself; then the whole pipeline runs on them.
  for (const std::string name : {"fold.off", "boeing.off"}) {
    Mesh mesh = penner_test::load_mesh(name);
    PP::Feature_aligned_parameterization_options<Point> options;
    options.refinement_rounds = 0; // the crash was in the first optimization; the rounds and the
    options.refine_input_where_distorted = false; // refined input only repeat it (and cost the time)
    Mesh plain;
    auto without = options;
    without.optimize = false;
    const auto p = PP::compute_feature_aligned_parameterization(mesh, plain, without);
    ASSERT_TRUE(p.ok()) << name << ": " << p.message;
    auto uv = PP::halfedge_uv_map(plain);
    const double c = std::cos(0.3), s = std::sin(0.3);
    for (Mesh::Halfedge_index h : plain.halfedges())
      if (!plain.is_border(h)) put(uv, h, Uv(c * get(uv, h).x() - s * get(uv, h).y(), s * get(uv, h).x() + c * get(uv, h).y()));
    const std::size_t fixed = faces_without_free_variables(plain);
    const PP::Uv_optimization_report o = PP::optimize_parameterization(plain, uv, options.optimization);
    const PP::Parameterization_validation v = PP::validate_parameterization(plain, uv, CGAL::parameters::default_values());
    std::cout << name << ": " << fixed << " faces without a free variable, " << o.unaligned_boundary_edges
              << " unaligned boundary edges, " << PP::to_string(o.stop) << " after " << o.iterations_first_norm << " + "
              << o.iterations_fallback_norm << " steps, p99 " << o.quality_before.symmetric_dirichlet_p99 << " -> "
              << o.quality_after.symmetric_dirichlet_p99 << "\n";
    EXPECT_GT(fixed, 0u) << name; // the case the test is about
    EXPECT_NE(o.stop, PP::Uv_optimization_report::Stop::not_run) << name << ": " << o.message;
    EXPECT_GT(o.iterations_first_norm + o.iterations_fallback_norm, 0) << name;
    EXPECT_LT(o.energy_end, o.energy_start_final_norm) << name;
    EXPECT_EQ(v.inverted + v.degenerate, 0u) << name;
    EXPECT_LE(v.max_seam_angle_error, 1e-10) << name;

    Mesh refined;
    const auto r = PP::compute_feature_aligned_parameterization(mesh, refined, options);
    ASSERT_TRUE(r.ok()) << name << ": " << r.message;
    EXPECT_NE(r.optimization.stop, PP::Uv_optimization_report::Stop::not_run) << name << ": " << r.optimization.message;
    EXPECT_EQ(r.validation.inverted + r.validation.degenerate, 0u) << name;
    EXPECT_LE(r.validation.max_seam_angle_error, 1e-10) << name;
    EXPECT_LE(r.validation.max_cone_error, 1e-10) << name;
  }
}

// the largest angle of a boundary edge's uv image to the nearest axis
double largest_boundary_axis_error(Mesh& mesh)
{
  auto uv = PP::halfedge_uv_map(mesh);
  double largest = 0.;
  for (Mesh::Halfedge_index h : mesh.halfedges()) {
    if (mesh.is_border(h) || !mesh.is_border(mesh.opposite(h))) continue;
    const Uv a = get(uv, mesh.prev(h)), b = get(uv, h);
    const double angle = std::atan2(b.y() - a.y(), b.x() - a.x());
    largest = (std::max)(largest, std::abs(std::remainder(angle, CGAL_PI / 2)));
  }
  return largest;
}

TEST(UvOptimization, BoundaryRotatedOntoTheAxesSlidesAlongThem)
{
  // A flat grid whose uv map is the grid turned by 0.3 rad: one rotation puts every boundary edge on
  // an axis, keeps every uv angle, and the post-optimization then keeps the boundary on its lines
  // instead of pinning it
  std::vector<Mesh::Vertex_index> vertices;
  Mesh mesh = flat_grid(4, vertices);
  auto uv = PP::halfedge_uv_map(mesh);
  const double c = std::cos(0.3), s = std::sin(0.3);
  for (Mesh::Halfedge_index h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    const Point& p = mesh.point(mesh.target(h));
    put(uv, h, Uv(2 + c * p.x() - s * p.y(), -1 + s * p.x() + c * p.y()));
  }
  EXPECT_NEAR(largest_boundary_axis_error(mesh), 0.3, 1e-12);
  const PP::Parameterization_validation before = PP::validate_parameterization(mesh, uv, CGAL::parameters::default_values());
  EXPECT_EQ(PP::align_boundary_to_axes(mesh), 1u);
  EXPECT_LE(largest_boundary_axis_error(mesh), 1e-14);
  const PP::Parameterization_validation after = PP::validate_parameterization(mesh, uv, CGAL::parameters::default_values());
  EXPECT_EQ(after.inverted + after.degenerate, 0u);
  EXPECT_NEAR(after.min_uv_angle, before.min_uv_angle, 1e-12);

  // CGAL's pig (7 boundary loops), a double torus with 3 holes and nefertiti, without features: the
  // pipeline's map has its boundary on iso-lines, so the optimization pins no boundary edge
  for (const std::string name : {"pig.off", "double-torus-3-holes.off", "nefertiti.off"}) {
    Mesh input, refined;
    PP::read_triangle_mesh(CGAL::data_file_path("meshes/" + name), input); // the double torus has quads
    PP::Feature_aligned_parameterization_options<Point> options;
    options.features.source = PP::Feature_source::none;
    options.refinement_rounds = 0;
    options.refine_input_where_distorted = false;
    const auto r = PP::compute_feature_aligned_parameterization(input, refined, options);
    ASSERT_TRUE(r.ok()) << name << ": " << r.message;
    const double error = largest_boundary_axis_error(refined);
    std::cout << name << ": " << r.alignment.rotated_by_boundary << " components rotated, boundary axis error " << error
              << ", " << r.optimization.boundary_rows << " boundary rows, " << r.optimization.unaligned_boundary_edges
              << " unaligned boundary edges, p99 " << r.optimization.quality_before.symmetric_dirichlet_p99 << " -> "
              << r.optimization.quality_after.symmetric_dirichlet_p99 << "\n";
    EXPECT_GE(r.alignment.rotated_by_boundary, 1u) << name;
    EXPECT_LE(error, 1e-9) << name;
    EXPECT_GT(r.optimization.boundary_rows, 0u) << name;
    EXPECT_EQ(r.optimization.unaligned_boundary_edges, 0u) << name;
    EXPECT_EQ(r.validation.inverted + r.validation.degenerate, 0u) << name;
  }
}

TEST(UvOptimization, AnOptimizationThatRaisesTheP99AboveTheTargetIsNotKept)
{
  // CGAL's mpi with features, on its input refined as the pipeline's second run refines it: the first
  // map is below 10, and eq. 18 with p = 2 lowers the largest face energies and raises the p99 far
  // above 10; the pipeline keeps the first map
  Mesh input, mesh;
  PP::read_triangle_mesh(CGAL::data_file_path("meshes/mpi.off"), input); // quads
  PP::refine_input_faces(input, mesh);
  PP::Feature_aligned_parameterization_options<Point> options;
  options.refine_input_where_distorted = false;
  Mesh refined;
  const auto r = PP::compute_feature_aligned_parameterization(mesh, refined, options);
  ASSERT_TRUE(r.ok()) << r.message;
  const PP::Uv_optimization_report& o = r.optimization;
  const double p99 = PP::measure_distortion(refined, PP::halfedge_uv_map(refined)).symmetric_dirichlet_p99;
  std::cout << "mpi: p99 " << o.quality_before.symmetric_dirichlet_p99 << " -> " << o.quality_after.symmetric_dirichlet_p99
            << " optimized, " << p99 << " kept; " << r.optimization_rejected << "\n";
  EXPECT_TRUE(o.changed);
  EXPECT_LE(o.quality_before.symmetric_dirichlet_p99, options.quality_target);
  EXPECT_GT(o.quality_after.symmetric_dirichlet_p99, options.quality_target);
  EXPECT_FALSE(r.optimized);
  EXPECT_NE(r.optimization_rejected.find("p99"), std::string::npos) << r.optimization_rejected;
  EXPECT_NEAR(p99, o.quality_before.symmetric_dirichlet_p99, 1e-9 * p99);
  EXPECT_EQ(r.refinement.rounds, 0); // the rounds refine an optimized map only
}

// the pipeline's map with and without the optimization: the same checks pass, the energy decreases
void expect_optimization_keeps_the_structure(const std::string& name, const Mesh& mesh,
                                             const PP::Feature_aligned_parameterization_options<Point>& options)
{
  Mesh refined;
  auto with = options;
  with.optimization.max_total_iterations = 0; // until it converges
  const auto r = PP::compute_feature_aligned_parameterization(mesh, refined, with);
  ASSERT_TRUE(r.ok()) << name << ": " << r.message;
  const PP::Uv_optimization_report& o = r.optimization;
  const PP::Parameterization_validation& v = r.validation;
  std::cout << name << ": " << PP::to_string(o.stop) << " after " << o.iterations_first_norm << " + " << o.iterations_fallback_norm
            << " steps, p99 " << o.quality_before.symmetric_dirichlet_p99 << " -> " << o.quality_after.symmetric_dirichlet_p99
            << ", max " << o.quality_before.symmetric_dirichlet_max << " -> " << o.quality_after.symmetric_dirichlet_max
            << ", seam " << v.max_seam_angle_error << " / " << v.max_seam_length_error << ", cone " << v.max_cone_error
            << ", hard " << v.max_hard_alignment_error << ", rows " << o.seam_rows << " seam, " << o.feature_rows << " feature, "
            << o.dependent_rows << " dependent, residual " << o.max_constraint_residual_before << " -> "
            << o.max_constraint_residual_after << "\n";
  // kept, unless the first map was already optimal (the cube's squares: not a single step)
  EXPECT_TRUE(r.optimized || (o.stop == PP::Uv_optimization_report::Stop::converged && o.energy_history.empty()))
    << name << ": " << r.optimization_rejected;
  EXPECT_EQ(v.inverted + v.degenerate, 0u) << name;
  EXPECT_LE(v.max_seam_angle_error, 1e-10) << name;
  EXPECT_LE(v.max_seam_length_error, 1e-10) << name;
  EXPECT_LE(v.max_cone_error, 1e-10) << name;
  EXPECT_LE(v.max_hard_alignment_error, 1e-10) << name;
  EXPECT_EQ(v.soft_met, r.unoptimized_validation.soft_met) << name;
  EXPECT_TRUE(o.sanitized) << name;
  EXPECT_LE(o.max_constraint_residual_after, 1e-13) << name; // the rows hold exactly after the sanitization
  EXPECT_LE(o.energy_end, o.energy_start_final_norm) << name;
  for (std::size_t i = 1; i < o.energy_history.size(); ++i) {
    if (o.norm_history[i] == o.norm_history[i - 1]) {
      EXPECT_LE(o.energy_history[i], o.energy_history[i - 1]) << name;
    }
  }
  // eq. 18 weighs the cross field's orientation above the distortion (w_orient = 1, w_symDir = 1e-3),
  // so an isometric map whose faces the field crosses at a small angle may lose a little isometry
  EXPECT_LE(o.quality_after.symmetric_dirichlet_p99, (std::max)(10., o.quality_before.symmetric_dirichlet_p99)) << name;
}

TEST(UvOptimization, SphereAndCubeMapsKeepSeamsConesAndFeatures)
{
  for (bool follow : {true, false}) {
    PP::Feature_aligned_parameterization_options<Point> options;
    options.optimization_follows_field = follow;
    const std::string how = follow ? " (field)" : " (map's rotations)";
    expect_optimization_keeps_the_structure("sphere" + how, penner_test::load_mesh("sphere.off"), options);
    expect_optimization_keeps_the_structure("cube" + how, penner_test::load_mesh("cube.off"), options);
    expect_optimization_keeps_the_structure("pipe" + how, penner_test::load_mesh("pipe.off"), options);
  }
}

TEST(UvOptimization, ConeFreeTorusStaysFlat)
{
  // A torus of revolution (radii 2 and 0.7), n x n quads split in two, with the seamless cone-free
  // map of its grid: (i, j) -> (i, j), the cut along i = 0 and j = 0 a translation. The surface is
  // curved, so the grid map is distorted; the optimization may only move the values along the
  // translations, and every vertex keeps a uv angle sum of exactly 2 pi.
  const int n = 12;
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double a = 2 * CGAL_PI * i / n, b = 2 * CGAL_PI * j / n;
      v.push_back(mesh.add_vertex(Point((2 + 0.7 * std::cos(b)) * std::cos(a), (2 + 0.7 * std::cos(b)) * std::sin(a), 0.7 * std::sin(b))));
    }
  auto at = [&](int i, int j) { return v[std::size_t((i % n) * n + j % n)]; };
  std::vector<std::array<std::pair<int, int>, 3>> corners;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      corners.push_back({{{i, j}, {i + 1, j}, {i + 1, j + 1}}});
      corners.push_back({{{i, j}, {i + 1, j + 1}, {i, j + 1}}});
    }
  auto uv = PP::halfedge_uv_map(mesh);
  for (const auto& c : corners) {
    const auto f = mesh.add_face(at(c[0].first, c[0].second), at(c[1].first, c[1].second), at(c[2].first, c[2].second));
    ASSERT_NE(f, Mesh::null_face());
    for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
      for (const auto& k : c)
        if (mesh.target(h) == at(k.first, k.second)) put(uv, h, Uv(0.5 * k.first, 0.2 * k.second));
  }
  ASSERT_TRUE(CGAL::is_closed(mesh));
  const PP::Uv_optimization_report r = PP::optimize_parameterization(mesh, uv, CGAL::parameters::default_values());
  std::cout << "torus: " << PP::to_string(r.stop) << " after " << r.iterations_first_norm << " + " << r.iterations_fallback_norm
            << " steps, p99 " << r.quality_before.symmetric_dirichlet_p99 << " -> " << r.quality_after.symmetric_dirichlet_p99
            << ", " << r.seam_rows << " seam rows, " << r.free_variables << " free variables\n";
  EXPECT_TRUE(r.changed);
  EXPECT_GT(r.seam_rows, 0u);
  EXPECT_LT(r.energy_end, r.energy_start_final_norm);
  const PP::Parameterization_validation check = PP::validate_parameterization(mesh, uv, CGAL::parameters::default_values());
  EXPECT_EQ(check.inverted + check.degenerate, 0u);
  EXPECT_LE(check.max_seam_angle_error, 1e-10);
  EXPECT_LE(check.max_seam_length_error, 1e-10);
  EXPECT_LE(check.max_cone_error, 1e-10); // 2 pi at every vertex: still flat
}

TEST(UvOptimization, NamedParametersAndTheNoOptimizeSwitch)
{
  Mesh mesh = penner_test::load_mesh("eight.off");
  Mesh plain, optimized;
  const auto p = PP::compute_feature_aligned_parameterization(mesh, plain, PP::parameters::optimize(false));
  ASSERT_TRUE(p.ok()) << p.message;
  EXPECT_FALSE(p.optimized);
  EXPECT_EQ(p.optimization.stop, PP::Uv_optimization_report::Stop::not_run);
  const auto q = PP::compute_feature_aligned_parameterization(mesh, optimized);
  ASSERT_TRUE(q.ok()) << q.message;
  EXPECT_TRUE(q.optimized);
  EXPECT_LT(PP::measure_distortion(optimized, PP::halfedge_uv_map(optimized)).symmetric_dirichlet_p99,
            PP::measure_distortion(plain, PP::halfedge_uv_map(plain)).symmetric_dirichlet_p99);
  // the stage function on the plain map, with a step cap
  auto uv = PP::halfedge_uv_map(plain);
  const PP::Uv_optimization_report r = PP::optimize_parameterization(plain, uv, CGAL::parameters::number_of_iterations(3));
  EXPECT_EQ(r.iterations_first_norm, 3);
  EXPECT_EQ(r.iterations_fallback_norm, 3);
  EXPECT_EQ(r.stop, PP::Uv_optimization_report::Stop::iteration_limit);
  EXPECT_LT(r.energy_end, r.energy_start_final_norm);
}

// the uv angle sum at every vertex (the corners of its faces)
std::vector<double> uv_angle_sums(const Mesh& mesh)
{
  bool found = false;
  const auto uv = PP::internal::find_refined_mesh_property<Mesh::Halfedge_index, Uv>(mesh, PP::Refined_mesh_property_names::uv, found);
  std::vector<double> sum(mesh.num_vertices(), 0.);
  for (Mesh::Halfedge_index h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    const Uv &a = get(uv, mesh.prev(h)), &b = get(uv, h), &c = get(uv, mesh.next(h));
    const double ux = a.x() - b.x(), uy = a.y() - b.y(), vx = c.x() - b.x(), vy = c.y() - b.y();
    sum[std::size_t(mesh.target(h))] += std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
  }
  return sum;
}

double total_area(const Mesh& mesh)
{
  double area = 0.;
  for (Mesh::Face_index f : mesh.faces()) area += CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, mesh));
  return area;
}

TEST(UvRefinement, MidpointRefinementKeepsTheSurfaceTheSeamsAndTheCones)
{
  // the cube's stitched map (seams, cones, features, no boundary) and the open pipe's, every third
  // face selected: the refined map has the same area in 3D and in uv, every triangle positive, the
  // same angle at every old vertex, flat new vertices, and its seams and features as exact as before
  for (const char* name : {"cube.off", "pipe.off"}) {
    Mesh mesh = penner_test::load_mesh(name);
    Mesh refined;
    const auto r = PP::compute_feature_aligned_parameterization(mesh, refined, PP::parameters::optimize(false));
    ASSERT_TRUE(r.ok()) << name << ": " << r.message;
    const std::vector<double> angle_before = uv_angle_sums(refined);
    const std::size_t old_vertices = refined.num_vertices(), faces = refined.number_of_faces();
    const double area_3d = total_area(refined);
    const double area_uv = PP::measure_distortion(refined, PP::halfedge_uv_map(refined)).uv_scale;
    std::size_t feature_edges = 0;
    const auto feature = PP::feature_edge_predicate(refined);
    for (auto e : refined.edges()) feature_edges += feature && feature(e);

    const PP::Face_refinement_report split = PP::refine_distorted_faces(refined, [](Mesh::Face_index f) { return std::size_t(f) % 3 == 0; });
    std::cout << name << ": " << split.selected_faces << " selected, " << split.split_edges << " edges split, " << split.faces_before
              << " -> " << split.faces_after << " faces\n";
    EXPECT_EQ(split.faces_before, faces);
    EXPECT_EQ(split.faces_after, refined.number_of_faces());
    EXPECT_EQ(split.selected_faces, (faces + 2) / 3);
    // every parent has 1, 2 or 4 children, and the selected ones 4
    std::vector<int> children(faces, 0);
    for (auto f : refined.faces()) ++children[split.parent_face[std::size_t(f)]];
    std::size_t total = 0;
    for (std::size_t f = 0; f < faces; ++f) {
      EXPECT_TRUE(children[f] == 1 || children[f] == 2 || children[f] == 4) << name << " face " << f;
      if (f % 3 == 0) {
        EXPECT_EQ(children[f], 4) << name << " face " << f;
      }
      total += std::size_t(children[f]);
    }
    EXPECT_EQ(total, refined.number_of_faces());
    EXPECT_NEAR(total_area(refined), area_3d, 1e-12 * area_3d) << name;
    // the uv scale sqrt(3D area / uv area) is unchanged: so is the uv area
    EXPECT_NEAR(PP::measure_distortion(refined, PP::halfedge_uv_map(refined)).uv_scale, area_uv, 1e-12 * area_uv) << name;
    std::size_t feature_after = 0;
    const auto feature_refined = PP::feature_edge_predicate(refined);
    for (auto e : refined.edges()) feature_after += feature_refined && feature_refined(e);
    EXPECT_GT(feature_after, feature_edges) << name; // split feature edges stay features, the cuts are not

    PP::Validation_options<Point> check;
    check.target_cone_angle = [&](Mesh::Vertex_index v) {
      if (std::size_t(v) < old_vertices) return angle_before[std::size_t(v)];
      return refined.is_border(v, true) ? CGAL_PI : 2 * CGAL_PI;
    };
    check.is_feature_edge = feature_refined;
    const auto hard = PP::edge_is_hard_map(refined);
    check.is_hard_edge = [hard](Mesh::Edge_index e) { return bool(get(hard, e)); };
    const PP::Parameterization_validation v = PP::validate_parameterization(refined, PP::halfedge_uv_map(refined), check);
    std::cout << name << ": inverted " << v.inverted << ", degenerate " << v.degenerate << ", seam " << v.max_seam_angle_error
              << " / " << v.max_seam_length_error << ", cone " << v.max_cone_error << ", hard " << v.max_hard_alignment_error << "\n";
    EXPECT_EQ(v.inverted + v.degenerate, 0u) << name;
    EXPECT_LE(v.max_seam_angle_error, 1e-10) << name;
    EXPECT_LE(v.max_seam_length_error, 1e-10) << name;
    EXPECT_LE(v.max_cone_error, 1e-10) << name;
    EXPECT_LE(v.max_hard_alignment_error, 1e-10) << name;
    // the new vertices lie on no input vertex, the new faces in their parent's input face
    const auto input_vertex = PP::vertex_input_vertex_map(refined);
    for (auto w : refined.vertices())
      if (std::size_t(w) >= old_vertices) {
        EXPECT_EQ(get(input_vertex, w), PP::Refined_mesh_property_names::no_index);
      }
  }
}

TEST(UvRefinement, PipelineRefinesWhereTheOptimizedMapStaysDistorted)
{
  // CGAL's part (CAD, 508 faces after the layout): the optimized map's p99 is far above 10; the
  // refinement rounds bring it under 10 with every check as exact as before
  Mesh mesh = penner_test::load_mesh("part.off");
  Mesh plain, refined;
  PP::Feature_aligned_parameterization_options<Point> no_refinement;
  no_refinement.refinement_rounds = 0;
  no_refinement.refine_input_where_distorted = false; // the map of part's own faces
  const auto p = PP::compute_feature_aligned_parameterization(mesh, plain, no_refinement);
  ASSERT_TRUE(p.ok()) << p.message;
  EXPECT_EQ(p.refinement.rounds, 0);
  const double p99_plain = PP::measure_distortion(plain, PP::halfedge_uv_map(plain)).symmetric_dirichlet_p99;
  const auto r = PP::compute_feature_aligned_parameterization(mesh, refined, PP::Feature_aligned_parameterization_options<Point>());
  ASSERT_TRUE(r.ok()) << r.message;
  const double p99 = PP::measure_distortion(refined, PP::halfedge_uv_map(refined)).symmetric_dirichlet_p99;
  std::cout << "part: p99 " << p99_plain << " without refinement; " << r.refinement.rounds << " rounds, " << r.refinement.faces_before
            << " -> " << r.refinement.faces_after << " faces, p99";
  for (double q : r.refinement.p99) std::cout << " " << q;
  std::cout << "\n";
  EXPECT_GT(p99_plain, 10.);
  EXPECT_GE(r.refinement.rounds, 1);
  EXPECT_TRUE(r.refinement.rejected.empty()) << r.refinement.rejected;
  EXPECT_EQ(r.refinement.faces_after, refined.number_of_faces());
  EXPECT_GT(r.refinement.faces_after, r.refinement.faces_before);
  ASSERT_GE(r.refinement.p99.size(), std::size_t(r.refinement.rounds) + 1);
  EXPECT_NEAR(r.refinement.p99.front(), p99_plain, 1e-9 * p99_plain);
  // the map kept is the round with the lowest p99
  EXPECT_NEAR(r.refinement.p99[std::size_t(r.refinement.rounds)], p99, 1e-9 * p99);
  EXPECT_EQ(*std::min_element(r.refinement.p99.begin(), r.refinement.p99.end()), r.refinement.p99[std::size_t(r.refinement.rounds)]);
  EXPECT_LE(p99, 10.);
  // each round's optimization keeps to the rounds' budget, and improves its start
  const PP::Feature_aligned_parameterization_options<Point> defaults;
  const int first_run_budget =
    defaults.refinement_iterations > 0 ? defaults.refinement_iterations : defaults.optimization.max_total_iterations;
  // the rounds of a kept run on the refined input have their own budget
  const int budget = r.input_refinement.kept && defaults.input_refinement_round_iterations > 0
                       ? defaults.input_refinement_round_iterations
                       : first_run_budget;
  ASSERT_GE(r.refinement.optimizations.size(), std::size_t(r.refinement.rounds));
  for (const PP::Uv_optimization_report& round : r.refinement.optimizations) {
    EXPECT_LE(round.iterations_first_norm + round.iterations_fallback_norm, budget);
    EXPECT_LT(round.energy_end, round.energy_start_final_norm);
  }
  // a budget of 2 steps per round is kept to
  PP::Feature_aligned_parameterization_options<Point> short_rounds;
  short_rounds.refinement_iterations = 2;
  short_rounds.refine_input_where_distorted = false; // the rounds alone
  Mesh short_refined;
  const auto s = PP::compute_feature_aligned_parameterization(mesh, short_refined, short_rounds);
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_GE(s.refinement.rounds, 1);
  for (const PP::Uv_optimization_report& round : s.refinement.optimizations)
    EXPECT_LE(round.iterations_first_norm + round.iterations_fallback_norm, 2);
  const PP::Parameterization_validation& v = r.validation;
  EXPECT_EQ(v.inverted + v.degenerate, 0u);
  EXPECT_LE(v.max_seam_angle_error, 1e-10);
  EXPECT_LE(v.max_cone_error, 1e-10);
  EXPECT_LE(v.max_hard_alignment_error, 1e-10);
  EXPECT_EQ(v.soft_misaligned, p.validation.soft_misaligned);
  const auto input_face = PP::face_input_face_map(refined);
  for (auto f : refined.faces()) EXPECT_LT(get(input_face, f), mesh.number_of_faces());
}

TEST(UvRefinement, FirstRunDefersItsRoundsToTheRefinedInput)
{
  // CGAL's part with defer_rounds_above below its first optimized p99 (about 56): the first run's
  // rounds wait for the run on the refined input. Where that run cannot replace the map (here its
  // refinement throws on an infinite edge length), the first run is repeated with its rounds, and the
  // result is the map of the default run, exactly
  Mesh mesh = penner_test::load_mesh("part.off");
  Mesh plain, repeated, deferred;
  const auto p = PP::compute_feature_aligned_parameterization(mesh, plain, PP::Feature_aligned_parameterization_options<Point>());
  ASSERT_TRUE(p.ok()) << p.message;
  ASSERT_GE(p.refinement.rounds, 1);
  ASSERT_FALSE(p.input_refinement.ran) << "the rounds bring part below the target";
  PP::Feature_aligned_parameterization_options<Point> options;
  options.defer_rounds_above = 20.;
  options.input_refinement_edge_length = std::numeric_limits<double>::infinity();
  const auto r = PP::compute_feature_aligned_parameterization(mesh, repeated, options);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.input_refinement.ran);
  EXPECT_TRUE(r.input_refinement.first_rounds_deferred);
  EXPECT_FALSE(r.input_refinement.kept);
  EXPECT_NE(r.input_refinement.rejected.find("threw"), std::string::npos) << r.input_refinement.rejected;
  EXPECT_FALSE(r.refinement.deferred);
  EXPECT_EQ(r.refinement.rounds, p.refinement.rounds);
  EXPECT_EQ(r.refinement.p99, p.refinement.p99);
  ASSERT_EQ(repeated.number_of_faces(), plain.number_of_faces());
  const auto uv = PP::halfedge_uv_map(repeated), plain_uv = PP::halfedge_uv_map(plain);
  for (auto h : repeated.halfedges()) ASSERT_EQ(get(uv, h), get(plain_uv, h));
  // with the default edge length the refined input's run follows the deferred rounds; whichever map
  // is kept passes every check, and the record says the rounds were deferred
  options.input_refinement_edge_length = 0.;
  const auto d = PP::compute_feature_aligned_parameterization(mesh, deferred, options);
  ASSERT_TRUE(d.ok()) << d.message;
  EXPECT_TRUE(d.input_refinement.ran);
  EXPECT_TRUE(d.input_refinement.first_rounds_deferred);
  EXPECT_GT(d.input_refinement.p99_before, 20.) << "the p99 of the first map, before any round";
  std::cout << "part, rounds deferred: p99 " << d.input_refinement.p99_before << " -> " << d.input_refinement.p99_after
            << (d.input_refinement.kept ? ", refined input kept" : ", not kept: " + d.input_refinement.rejected) << "\n";
  const PP::Parameterization_validation& v = d.validation;
  EXPECT_EQ(v.inverted + v.degenerate, 0u);
  EXPECT_LE(v.max_seam_angle_error, 1e-10);
  EXPECT_LE(v.max_cone_error, 1e-10);
  EXPECT_LE(v.max_hard_alignment_error, 1e-10);
}

TEST(UvOptimization, PipelineStopsOnceTheDecrementIsSmall)
{
  // The pipeline's stopping rule (a decrement below 1e-3 of the energy, and the worst face's energy
  // no longer falling by 10% a step) stops eight's optimization before its 12-step budget, and the
  // steps it leaves out would barely move the 99th percentile or the maximum (with the decrement
  // alone it stopped a step earlier, at a maximum 11% above)
  Mesh mesh = penner_test::load_mesh("eight.off");
  Mesh early, full;
  PP::Feature_aligned_parameterization_options<Point> options;
  options.refinement_rounds = 0;
  const auto e = PP::compute_feature_aligned_parameterization(mesh, early, options);
  options.optimization.decrement_tolerance = 1e-12;
  const auto f = PP::compute_feature_aligned_parameterization(mesh, full, options);
  ASSERT_TRUE(e.ok() && f.ok()) << e.message << f.message;
  ASSERT_TRUE(e.optimized && f.optimized);
  const int early_steps = e.optimization.iterations_first_norm + e.optimization.iterations_fallback_norm;
  const int full_steps = f.optimization.iterations_first_norm + f.optimization.iterations_fallback_norm;
  const double p99_early = e.optimization.quality_after.symmetric_dirichlet_p99;
  const double p99_full = f.optimization.quality_after.symmetric_dirichlet_p99;
  std::cout << "eight: " << early_steps << " steps (" << PP::to_string(e.optimization.stop) << "), p99 " << p99_early << "; "
            << full_steps << " steps, p99 " << p99_full << "\n";
  EXPECT_EQ(e.optimization.stop, PP::Uv_optimization_report::Stop::converged);
  EXPECT_LT(early_steps, full_steps);
  EXPECT_LE(full_steps, options.optimization.max_total_iterations);
  EXPECT_LE(std::abs(p99_early - p99_full), 0.02 * p99_full);
  const double max_early = e.optimization.quality_after.symmetric_dirichlet_max;
  const double max_full = f.optimization.quality_after.symmetric_dirichlet_max;
  std::cout << "eight: maximum " << max_early << " against " << max_full << "\n";
  EXPECT_LE(max_early, 1.05 * max_full);
  // the step it stopped at decreased the energy by less than the tolerance's share
  ASSERT_GE(e.optimization.energy_history.size(), 2u);
  const std::vector<double>& h = f.optimization.energy_history;
  ASSERT_GT(h.size(), std::size_t(early_steps));
  EXPECT_LT(h[early_steps - 1] - h[early_steps], 1e-3 * h[early_steps - 1]);
}

TEST(UvRefinement, SeamlessParameterizationPassesTheRoundsThrough)
{
  // no feature-free map of CGAL's meshes stays above p99 10 after the optimization (the sweep of the
  // manual), so eight's map is refined towards a target of 5 instead: the wrapper passes the target
  // and the rounds through and says how many rounds its map kept
  Mesh mesh = penner_test::load_mesh("eight.off");
  Mesh refined, plain;
  PP::Seamless_parameterization_options strict;
  strict.quality_target = 5.;
  strict.refine_input_where_distorted = false; // the rounds alone
  const PP::Seamless_parameterization_result r = PP::compute_seamless_parameterization(mesh, refined, strict);
  ASSERT_TRUE(r.ok());
  strict.refinement_rounds = 0;
  const PP::Seamless_parameterization_result p = PP::compute_seamless_parameterization(mesh, plain, strict);
  ASSERT_TRUE(p.ok());
  const double p99 = PP::measure_distortion(refined, PP::halfedge_uv_map(refined)).symmetric_dirichlet_p99;
  const double p99_plain = PP::measure_distortion(plain, PP::halfedge_uv_map(plain)).symmetric_dirichlet_p99;
  std::cout << "eight, target 5: " << r.refinement_rounds << " rounds, " << plain.number_of_faces() << " -> "
            << refined.number_of_faces() << " faces, p99 " << p99_plain << " -> " << p99 << "\n";
  EXPECT_EQ(p.refinement_rounds, 0);
  EXPECT_GT(p99_plain, 5.);
  EXPECT_GE(r.refinement_rounds, 1);
  EXPECT_GT(refined.number_of_faces(), plain.number_of_faces());
  EXPECT_LT(p99, p99_plain);
  EXPECT_EQ(r.validation.inverted + r.validation.degenerate, 0u);
  EXPECT_LE(r.validation.max_seam_angle_error, 1e-10);
  EXPECT_LE(r.validation.max_cone_error, 1e-10);
}

} // namespace
