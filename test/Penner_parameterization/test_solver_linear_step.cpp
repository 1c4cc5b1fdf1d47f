// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The min-norm Newton step alone: it equals the dense pseudo-inverse step, reuses its symbolic analysis
// for contained patterns, and reports dependent rows.

#include "sparse_test_matrices.h"

#include <CGAL/Penner_parameterization/solver/internal/Min_norm_step.h>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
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

// the Jacobian of a side x side grid of rows, each on its own column and those of its right and
// lower neighbours: J J^T couples the rows of a 2D grid (at least Fill_reducing_ordering::min_rows
// rows for side >= 100, so that the fill-reducing ordering is CHOLMOD's)
Row_major grid_jacobian(int side, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1., 1.);
  std::vector<Eigen::Triplet<double>> triplets;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      const int r = i * side + j;
      triplets.emplace_back(r, r, 3. + u(rng));
      if (j + 1 < side) triplets.emplace_back(r, r + 1, u(rng));
      if (i + 1 < side) triplets.emplace_back(r, r + side, u(rng));
    }
  Row_major J(side * side, side * side);
  J.setFromTriplets(triplets.begin(), triplets.end());
  return J;
}

TEST(Solver_linear_step, KeepsTheOrderingWhileThePatternChangesALittle)
{
  // a new pattern is analyzed under the ordering of the first one, a new number of rows gets a new
  // ordering, and every step still solves the linearized constraints
  const Row_major J = grid_jacobian(100, 5);
  const Eigen::VectorXd F = Eigen::VectorXd::LinSpaced(J.rows(), -1., 1.);
  Step step;
  Eigen::VectorXd d;
  ASSERT_TRUE(step.compute(J, F, d));
  EXPECT_EQ(step.analyses(), 1u);
  EXPECT_EQ(step.orderings(), 1u);
  EXPECT_LT((J * d + F).norm(), 1e-10 * F.norm());
  Row_major more = J;
  more.coeffRef(5, 77) += 0.5;
  more.coeffRef(2000, 3) += 0.5;
  ASSERT_TRUE(step.compute(more, F, d));
  EXPECT_EQ(step.analyses(), 2u);
  EXPECT_EQ(step.orderings(), 1u);
  EXPECT_LT((more * d + F).norm(), 1e-10 * F.norm());
  // the reused factorization of the permuted matrix
  const Eigen::VectorXd G = Eigen::VectorXd::LinSpaced(J.rows(), 2., -3.);
  ASSERT_TRUE(step.resolve(more, G, d));
  EXPECT_LT((more * d + G).norm(), 1e-10 * G.norm());
  const Row_major larger = grid_jacobian(110, 6);
  const Eigen::VectorXd H = Eigen::VectorXd::Ones(larger.rows());
  ASSERT_TRUE(step.compute(larger, H, d));
  EXPECT_EQ(step.orderings(), 2u);
  EXPECT_LT((larger * d + H).norm(), 1e-10 * H.norm());
  // a small system after it: CHOLMOD's own ordering again
  const Row_major J_small = random_jacobian(30, 80, 1, 0.05);
  const Eigen::VectorXd F_small = Eigen::VectorXd::LinSpaced(30, -1., 2.);
  ASSERT_TRUE(step.compute(J_small, F_small, d));
  EXPECT_LT((Eigen::MatrixXd(J_small) * d + F_small).norm(), 1e-10);
}

#ifdef CGAL_PENNER_HAS_CHOLMOD
TEST(Solver_linear_step, SupernodalFactorizationGivesTheSimplicialStep)
{
  // Above Fill_reducing_ordering::supernodal_flops the normal matrix is factored supernodal (maps of
  // more than about 100,000 faces); with the threshold lowered, the 10,000-row grid takes that path,
  // and its step is the simplicial one up to rounding.
  const Row_major J = grid_jacobian(100, 5);
  const Eigen::VectorXd F = Eigen::VectorXd::LinSpaced(J.rows(), -1., 1.);
  Step simplicial, supernodal;
  supernodal.set_supernodal_flops(0.);
  Eigen::VectorXd d_simplicial, d_supernodal;
  ASSERT_TRUE(simplicial.compute(J, F, d_simplicial));
  ASSERT_TRUE(supernodal.compute(J, F, d_supernodal));
  EXPECT_FALSE(simplicial.supernodal()) << "a grid of 10,000 rows is far below the default threshold";
  EXPECT_TRUE(supernodal.supernodal());
  EXPECT_LT((J * d_supernodal + F).norm(), 1e-10 * F.norm());
  const double difference = (d_supernodal - d_simplicial).norm() / d_simplicial.norm();
  std::cout << "grid step, supernodal against simplicial: " << difference << " (relative)\n";
  EXPECT_LT(difference, 1e-12);
  // the reused factorization solves as well
  const Eigen::VectorXd G = Eigen::VectorXd::LinSpaced(J.rows(), 2., -3.);
  ASSERT_TRUE(supernodal.resolve(J, G, d_supernodal));
  EXPECT_LT((J * d_supernodal + G).norm(), 1e-10 * G.norm());
}
#endif

TEST(Solver_linear_step, OrderingPermutesSymmetricallyAndKeepsExplicitZeros)
{
  // the 2D grid Laplacian of 100 x 100 vertices, with an explicit zero on its pattern
  using Ordering = CGAL::Penner_parameterization::internal::Fill_reducing_ordering;
  const int side = 100, n = side * side;
  ASSERT_GE(n, Ordering::min_rows);
  Eigen::SparseMatrix<double> lower = sparse_test::grid_laplacian_lower(side, 4.5);
  for (int j = 0; j < n; ++j) // distinct values, so that a misplaced entry shows
    for (Eigen::SparseMatrix<double>::InnerIterator it(lower, j); it; ++it)
      it.valueRef() += it.row() == j ? 0.001 * j : -0.0001 * j;
  lower.coeffRef(8, 7) = 0.;
  Ordering ordering;
  ASSERT_TRUE(ordering.compute(lower));
  ASSERT_EQ(ordering.size(), n);
  Eigen::SparseMatrix<double> permuted;
  ordering.permute(lower, permuted);
  EXPECT_EQ(permuted.nonZeros(), lower.nonZeros()) << "the explicit zero is kept";
  // entry (i, j) of A is entry (P(i), P(j)) of P A P^T, in its lower triangle
  const auto& p = ordering.permutation().indices();
  for (int j = 0; j < n; ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(lower, j); it; ++it) {
      const int a = p[it.row()], b = p[j];
      ASSERT_EQ(permuted.coeff((std::max)(a, b), (std::min)(a, b)), it.value());
    }
  for (int j = 0; j < n; ++j) // sorted rows in every column, as CHOLMOD's view declares
    for (int k = permuted.outerIndexPtr()[j] + 1; k < permuted.outerIndexPtr()[j + 1]; ++k)
      ASSERT_LT(permuted.innerIndexPtr()[k - 1], permuted.innerIndexPtr()[k]);
#ifdef CGAL_PENNER_HAS_CHOLMOD
  // a fill-reducing ordering: the factor of the natural (banded) ordering has about side^3 entries
  EXPECT_TRUE(ordering.active());
  EXPECT_GT(ordering.fill(), 0.);
  EXPECT_LT(ordering.fill(), 0.5 * double(side) * double(n));
  std::cout << "grid " << side << " x " << side << ": factor entries " << ordering.fill() << " against about "
            << double(side) * n << " in the natural ordering\n";
#endif
  // below min_rows: the identity
  Ordering small;
  Eigen::SparseMatrix<double> block = lower.topLeftCorner(900, 900), block_permuted;
  ASSERT_TRUE(small.compute(block));
  EXPECT_FALSE(small.active());
  small.permute(block, block_permuted);
  EXPECT_EQ((Eigen::MatrixXd(block_permuted) - Eigen::MatrixXd(block)).norm(), 0.);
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
