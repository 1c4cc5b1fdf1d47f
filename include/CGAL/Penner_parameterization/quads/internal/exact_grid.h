// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_EXACT_GRID_H
#define CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_EXACT_GRID_H

#include <CGAL/Penner_parameterization/layout/internal/uv_constraint_elimination.h>

#include <boost/multiprecision/cpp_int.hpp>

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

struct Exact_grid_solution
{
  bool ok = false;
  std::string message;
  std::vector<double> x;      ///< the values, on the grid
  int exponent = 0;           ///< every value is a multiple of 2^-exponent, below 2^(52 - exponent) in magnitude
  std::size_t rank = 0, dependent_rows = 0;
  double max_displacement = 0.;
};

/// The values nearest to `x0` that satisfy the integer `rows` exactly in double precision (Mandad and
/// Campen 2019; the consistent truncation of Ebke et al. 2013 for integer rows): the rows are
/// eliminated with unit pivots, so that x = N w with an integer N; the free values w are rounded to
/// the multiples of 2^-m, m the largest exponent for which every |x_i| and every partial sum of
/// N w stays below 2^52 times 2^-m; x = N w is evaluated in 128-bit integers. Every value is then a
/// double of that grid, and every row, and every sum or difference of two values, evaluates exactly.
///
/// `rows` are on the `x0.size()` variables; when `one` is set, it is the index of a variable whose
/// value is 1 and stays 1 (the constant of inhomogeneous rows, as the integer translations of an
/// integer-grid map): its grid value is 2^m exactly.
inline Exact_grid_solution solve_on_exact_grid(const std::vector<Sparse_row>& rows, const std::vector<double>& x0,
                                               std::size_t one = std::size_t(-1))
{
  Exact_grid_solution out;
  const std::size_t n = x0.size();
  const Constraint_elimination elimination = eliminate_constraints(n, rows, true, one);
  out.rank = elimination.rank;
  out.dependent_rows = elimination.dependent_rows;
  if (elimination.inconsistent_rows > 0) {
    out.message = std::to_string(elimination.inconsistent_rows) + " rows contradict the others (a constant left alone)";
    return out;
  }
  const Eigen::SparseMatrix<double, Eigen::RowMajor> basis = elimination.basis;
  const Eigen::Index m = basis.cols();
  std::vector<double> w(static_cast<std::size_t>(m), 0.);
  for (std::size_t i = 0; i < n; ++i)
    if (elimination.free_index[i] != Constraint_elimination::none) w[elimination.free_index[i]] = x0[i];
  double bound = 1.;
  for (Eigen::Index i = 0; i < basis.rows(); ++i) {
    double s = 0.;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(basis, i); it; ++it) {
      if (it.value() != std::round(it.value()) || std::abs(it.value()) > 1e6) {
        out.message = "the elimination has a non-integer entry (" + std::to_string(it.value()) + ")";
        return out;
      }
      s += std::abs(it.value()) * (std::abs(w[std::size_t(it.col())]) + 1.);
    }
    bound = (std::max)(bound, s);
  }
  // bound * 2^exponent <= 2^52: one bit left for the sums of two values (R^k a + t)
  int e = 0;
  std::frexp(bound, &e); // bound < 2^e
  const int exponent = 52 - e;
  out.exponent = exponent;
  std::vector<std::int64_t> scaled(static_cast<std::size_t>(m));
  for (std::size_t j = 0; j < w.size(); ++j) scaled[j] = static_cast<std::int64_t>(std::llround(std::ldexp(w[j], exponent)));
  if (one != std::size_t(-1)) {
    if (one >= n || elimination.free_index[one] == Constraint_elimination::none || x0[one] != 1.) {
      out.message = "the constant variable is not free or not 1";
      return out;
    }
    scaled[elimination.free_index[one]] = static_cast<std::int64_t>(std::ldexp(1., exponent));
  }
  out.x.assign(n, 0.);
  for (Eigen::Index i = 0; i < basis.rows(); ++i) {
    // the integer combination in 128 bits (checked: an overflow throws), then exact in a double
    // only below 2^53
    boost::multiprecision::checked_int128_t sum = 0;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(basis, i); it; ++it)
      sum += boost::multiprecision::checked_int128_t(static_cast<std::int64_t>(it.value())) * scaled[std::size_t(it.col())];
    if (boost::multiprecision::abs(sum) > (boost::multiprecision::checked_int128_t(1) << 53)) {
      out.message = "a value of the exact grid needs more than 53 bits";
      return out;
    }
    out.x[std::size_t(i)] = std::ldexp(static_cast<double>(static_cast<std::int64_t>(sum)), -exponent);
  }
  for (std::size_t i = 0; i < n; ++i) out.max_displacement = (std::max)(out.max_displacement, std::abs(out.x[i] - x0[i]));
  out.ok = true;
  return out;
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_EXACT_GRID_H
