// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTERNAL_EXACT_DOUBLE_SUM_H
#define CGAL_PENNER_PARAMETERIZATION_INTERNAL_EXACT_DOUBLE_SUM_H

#include <cmath>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

/// s = fl(x + y), and whether it is the exact sum: Knuth's two-sum, true when the rounding error
/// (x + y) - s is 0 and s is finite. The quad stage computes on doubles while its results are exact
/// and reads a seam's translation in doubles when the differences are (manual, section PennerTmesh).
inline bool exact_double_sum(double x, double y, double& s)
{
  s = x + y;
  const double yy = s - x;
  return (x - (s - yy)) + (y - yy) == 0. && std::isfinite(s);
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTERNAL_EXACT_DOUBLE_SUM_H
