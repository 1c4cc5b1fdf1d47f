// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The min-norm Newton step alone: it equals the dense pseudo-inverse step, reuses its symbolic analysis
// for contained patterns, and reports dependent rows.

#include <CGAL/Penner_parameterization/solver/internal/Min_norm_step.h>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace {

using Step = CGAL::Penner_parameterization::internal::Min_norm_step;
using Row_major = Step::Row_major_matrix;

Row_major random_jacobian(int rows, int columns, unsigned seed, double density)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1., 1.), p(0., 1.);
  std::vector<Eigen::Triplet<double>> triplets;
  for (int r = 0; r < rows; ++r) {
    triplets.emplace_back(r, r, 2. + u(rng)); // independent rows
    for (int c = 0; c < columns; ++c)
      if (c != r && p(rng) < density) triplets.emplace_back(r, c, u(rng));
  }
  Row_major J(rows, columns);
  J.setFromTriplets(triplets.begin(), triplets.end());
  return J;
}

TEST(Solver_linear_step, EqualsTheDensePseudoInverseStep)
{
  const Row_major J = random_jacobian(30, 80, 1, 0.05);
  const Eigen::VectorXd F = Eigen::VectorXd::LinSpaced(30, -1., 2.);
  Step step;
  Eigen::VectorXd d;
  ASSERT_TRUE(step.compute(J, F, d));
  const Eigen::MatrixXd Jd(J);
  const Eigen::VectorXd expected = -Jd.completeOrthogonalDecomposition().pseudoInverse() * F;
  EXPECT_LT((d - expected).norm(), 1e-10 * expected.norm());
  EXPECT_LT((Jd * d + F).norm(), 1e-10); // it solves the linearized constraints
}

TEST(Solver_linear_step, ReusesTheAnalysisForContainedPatterns)
{
  Row_major J = random_jacobian(40, 100, 2, 0.05);
  const Eigen::VectorXd F = Eigen::VectorXd::Ones(40);
  Step step;
  Eigen::VectorXd d;
  ASSERT_TRUE(step.compute(J, F, d));
  EXPECT_EQ(step.analyses(), 1u);
  // same pattern, other values
  Row_major scaled = J * 1.5;
  ASSERT_TRUE(step.compute(scaled, F, d));
  EXPECT_EQ(step.analyses(), 1u);
  // one entry fewer: contained, reused with an explicit zero
  Row_major fewer = J;
  fewer.coeffRef(3, 60) = 0.;
  fewer.prune(0.);
  ASSERT_TRUE(step.compute(fewer, F, d));
  EXPECT_EQ(step.analyses(), 1u);
  EXPECT_LT((Eigen::MatrixXd(fewer) * d + F).norm(), 1e-10);
  // one entry more: a new analysis, of the union
  Row_major more = J;
  more.coeffRef(5, 77) += 0.5;
  ASSERT_TRUE(step.compute(more, F, d));
  EXPECT_EQ(step.analyses(), 2u);
  // and the original is contained in the union
  ASSERT_TRUE(step.compute(J, F, d));
  EXPECT_EQ(step.analyses(), 2u);
  EXPECT_LT((Eigen::MatrixXd(J) * d + F).norm(), 1e-10);
  // a very different pattern is analyzed alone
  const Row_major other = random_jacobian(40, 100, 3, 0.2);
  ASSERT_TRUE(step.compute(other, F, d));
  EXPECT_EQ(step.analyses(), 3u);
  EXPECT_LT((Eigen::MatrixXd(other) * d + F).norm(), 1e-10);
}

TEST(Solver_linear_step, DependentRowsFail)
{
  Row_major J = random_jacobian(10, 30, 4, 0.1);
  Eigen::MatrixXd dense(J);
  dense.row(9) = dense.row(2);
  const Row_major dependent = dense.sparseView();
  Eigen::VectorXd F = Eigen::VectorXd::Ones(10);
  F[9] = 3.; // inconsistent with row 2
  Step step;
  Eigen::VectorXd d;
  EXPECT_FALSE(step.compute(dependent, F, d));
}

} // namespace
