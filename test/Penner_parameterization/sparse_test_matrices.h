// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Test-only sparse matrices for the linear solvers: the 2D grid Laplacian, large enough
// (side >= 100) to be factored under the fill-reducing ordering.

#ifndef CGAL_PENNER_PARAMETERIZATION_TEST_SPARSE_TEST_MATRICES_H
#define CGAL_PENNER_PARAMETERIZATION_TEST_SPARSE_TEST_MATRICES_H

#include <Eigen/Sparse>

#include <vector>

namespace sparse_test {

/// the lower triangle of the side x side grid Laplacian with `diagonal` on its diagonal and -1 for
/// each pair of neighbours (vertex i * side + j); its eigenvalues are
/// diagonal - 2 cos(a pi / (side + 1)) - 2 cos(b pi / (side + 1)), a, b = 1..side
inline Eigen::SparseMatrix<double> grid_laplacian_lower(int side, double diagonal)
{
  const int n = side * side;
  std::vector<Eigen::Triplet<double>> triplets;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      const int v = i * side + j;
      triplets.emplace_back(v, v, diagonal);
      if (i + 1 < side) triplets.emplace_back(v + side, v, -1.);
      if (j + 1 < side) triplets.emplace_back(v + 1, v, -1.);
    }
  Eigen::SparseMatrix<double> lower(n, n);
  lower.setFromTriplets(triplets.begin(), triplets.end());
  return lower;
}

} // namespace sparse_test

#endif // CGAL_PENNER_PARAMETERIZATION_TEST_SPARSE_TEST_MATRICES_H
