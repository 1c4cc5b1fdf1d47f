// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Derivatives of the corner angles of Del(M, lambda0) with respect to lambda0, chained through the
// flip Jacobian, against central finite differences through the same flip sequence.

#include "intrinsic_test_utilities.h"

#include <algorithm>
#include <cstdio>

using namespace penner_test;
namespace PP = CGAL::Penner_parameterization;

namespace {

Eigen::VectorXd as_vector(const std::vector<double>& x) { return Eigen::Map<const Eigen::VectorXd>(x.data(), x.size()); }

Eigen::VectorXd replayed_angles(Triangulation& t, const Eigen::VectorXd& x, const PP::Flip_sequence& s)
{
  t.reset(x);
  t.replay_flips(s);
  std::vector<double> angle;
  t.corner_angles(angle);
  return as_vector(angle);
}

void check_angle_jacobian(const Mesh& tm, double amplitude, unsigned seed, std::size_t minimum_flips)
{
  Triangulation t(tm), probe(tm);
  const Eigen::VectorXd x = perturbed(t, amplitude, seed);
  t.reset(x, true);
  PP::Delaunay_options options;
  options.need_jacobian = true;
  const PP::Delaunay_result r = t.make_delaunay(options);
  ASSERT_TRUE(r.success);
  EXPECT_GE(r.flips, minimum_flips);
  const Eigen::SparseMatrix<double> jacobian = t.corner_angle_jacobian();
  const Eigen::SparseMatrix<double> d = t.flip_jacobian();
  ASSERT_EQ(jacobian.rows(), t.number_of_halfedges());
  ASSERT_EQ(jacobian.cols(), t.number_of_coordinates());
  const PP::Flip_sequence sequence = t.flip_sequence();
  const Eigen::VectorXd lambda = as_vector(t.lambdas());

  std::mt19937 rng(seed + 1);
  std::normal_distribution<double> n(0., 1.);
  const double eps = 1e-5;
  for (int trial = 0; trial < 4; ++trial) {
    Eigen::VectorXd v(x.size());
    for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = n(rng);
    v.normalize();
    const Eigen::VectorXd fd =
        (replayed_angles(probe, x + eps * v, sequence) - replayed_angles(probe, x - eps * v, sequence)) / (2. * eps);
    const Eigen::VectorXd jv = jacobian * v;
    const double relative = (fd - jv).norm() / jv.norm();
    EXPECT_LE(relative, 1e-6) << "trial " << trial;
    std::printf("flips %zu, relative error of d alpha/d lambda0 v: %.3e\n", r.flips, relative);

    // the flip Jacobian alone: D v against differences of the coordinates
    probe.reset(x + eps * v);
    probe.replay_flips(sequence);
    const Eigen::VectorXd lp = as_vector(probe.lambdas());
    probe.reset(x - eps * v);
    probe.replay_flips(sequence);
    const Eigen::VectorXd lm = as_vector(probe.lambdas());
    const Eigen::VectorXd dfd = (lp - lm) / (2. * eps), dv = d * v;
    EXPECT_LE((dfd - dv).norm() / dv.norm(), 1e-6);
  }
  // D has no dense rows: its non-zeros stay a small multiple of the number of edges
  EXPECT_LT(static_cast<double>(d.nonZeros()), 50. * t.number_of_edges());

  // vertex angle sums are smooth in lambda0 across re-triangulations: re-running Weeks' algorithm
  // from scratch at the perturbed coordinates gives the same directional derivative
  Eigen::SparseMatrix<double> v_of_h(t.number_of_vertices(), t.number_of_halfedges());
  std::vector<Eigen::Triplet<double>> triplets;
  for (int h = 0; h < t.number_of_halfedges(); ++h)
    triplets.emplace_back(t.connectivity().target(t.connectivity().next(h)), h, 1.);
  v_of_h.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::VectorXd v(x.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = n(rng);
  v.normalize();
  auto sums = [&](const Eigen::VectorXd& y) {
    probe.reset(y);
    probe.make_delaunay();
    return as_vector(probe.vertex_angle_sums());
  };
  const Eigen::VectorXd fd = (sums(x + eps * v) - sums(x - eps * v)) / (2. * eps);
  const Eigen::VectorXd jv = v_of_h * (jacobian * v);
  EXPECT_LE((fd - jv).norm() / jv.norm(), 1e-6);
  std::printf("relative error of the vertex angle sums through re-flipping: %.3e\n", (fd - jv).norm() / jv.norm());
  (void)lambda;
}

} // namespace

TEST(IntrinsicAngleJacobian, FiniteDifferencesThroughManyFlipsOnSphere)
{
  check_angle_jacobian(load_mesh("sphere.off"), 1.5, 3, 100);
}

TEST(IntrinsicAngleJacobian, FiniteDifferencesThroughManyFlipsOnGenusTwo)
{
  check_angle_jacobian(load_mesh("eight.off"), 1.0, 17, 100);
}

TEST(IntrinsicAngleJacobian, CurrentJacobianMatchesCotangentFormula)
{
  // without flips the chained Jacobian is the current one restricted through the coordinate map
  const Mesh tm = load_mesh("icosahedron.off");
  Triangulation t(tm);
  t.reset(t.initial_coordinates(), true);
  const Eigen::SparseMatrix<double> a = t.corner_angle_jacobian(), b = t.corner_angle_jacobian_current();
  EXPECT_LE((Eigen::MatrixXd(a) - Eigen::MatrixXd(b)).cwiseAbs().maxCoeff(), 1e-14);
  // angles are invariant under a global scale: rows sum to zero
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(t.number_of_coordinates());
  EXPECT_LE((a * ones).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(IntrinsicAngleJacobian, NearDegenerateTrianglesAreStable)
{
  // needle and cap triangles: the half-angle formula keeps full relative accuracy of small angles
  const double l_needle[3] = {2. * std::log(1e-8), 0., 0.};
  double a[3], c[3];
  ASSERT_TRUE(CGAL::Penner_parameterization::internal::triangle_angles(l_needle, a, c));
  EXPECT_NEAR(a[0] / 1e-8, 1., 1e-7);
  EXPECT_NEAR(a[0] + a[1] + a[2], pi, 1e-15);
  const double l_cap[3] = {2. * std::log(2. - 1e-12), 0., 0.};
  ASSERT_TRUE(CGAL::Penner_parameterization::internal::triangle_angles(l_cap, a, c));
  EXPECT_NEAR(a[0] + a[1] + a[2], pi, 1e-14);
  EXPECT_GT(a[0], 3.);
  const double l_broken[3] = {2. * std::log(2.5), 0., 0.};
  EXPECT_FALSE(CGAL::Penner_parameterization::internal::triangle_angles(l_broken, a, c));
  EXPECT_EQ(a[0], pi);
  EXPECT_EQ(a[1], 0.);
  EXPECT_EQ(a[2], 0.);
}
