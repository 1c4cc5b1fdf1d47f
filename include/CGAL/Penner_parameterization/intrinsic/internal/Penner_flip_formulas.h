// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTRINSIC_INTERNAL_PENNER_FLIP_FORMULAS_H
#define CGAL_PENNER_PARAMETERIZATION_INTRINSIC_INTERNAL_PENNER_FLIP_FORMULAS_H

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

constexpr double penner_pi = 3.14159265358979323846;

// All formulas take log Penner coordinates lambda = 2 log(l) (paper, end of Section 5).

/// log(exp(x) + exp(y)) without overflow. It is written symmetrically in x and y (max/min), so that
/// mirrored flips on the double cover, whose inputs are the same numbers in another order, give
/// bit-identical results; the reflection symmetry lambda(R e) == lambda(e) then holds exactly.
inline double log_sum_exp(double x, double y)
{
  const double hi = (std::max)(x, y), lo = (std::min)(x, y);
  return hi + std::log1p(std::exp(lo - hi));
}

/// Ptolemy flip, eq. (8), l_e' = (l_a l_c + l_b l_d) / l_e, in log coordinates:
/// lambda_e' = 2 log(exp((la + lc)/2) + exp((lb + ld)/2)) - lambda_e.
/// `a`, `c` and `b`, `d` are the two pairs of opposite sides of the quad.
inline double ptolemy_flip_lambda(double le, double la, double lb, double lc, double ld)
{
  return 2. * log_sum_exp(0.5 * (la + lc), 0.5 * (lb + ld)) - le;
}

/// Weight of the pair (a, c) in the derivative of the Ptolemy flip (manual, section PennerFlipJacobian):
/// d lambda_e' = -d lambda_e + w (d lambda_a + d lambda_c) + (1 - w)(d lambda_b + d lambda_d),
/// w = l_a l_c / (l_a l_c + l_b l_d), written as a logistic function of the log ratio so that it
/// neither overflows nor loses the smaller weight.
inline double ptolemy_pair_weight(double la, double lb, double lc, double ld)
{
  const double t = 0.5 * ((la + lc) - (lb + ld));
  if (t >= 0.) {
    const double z = std::exp(-t);
    return 1. / (1. + z);
  }
  const double z = std::exp(t);
  return z / (1. + z);
}

/// Half of eq. (7) for one triangle: 2 cos(angle opposite e) = l_a/l_b + l_b/l_a - l_e^2/(l_a l_b),
/// the form of the Delaunay test that is defined for any positive numbers, triangle inequality or not
/// (manual, section PennerDelaunayTest). Ratios are formed in log space, so no length is ever exponentiated alone.
inline double two_cos_opposite(double le, double la, double lb)
{
  const double half_diff = 0.5 * (la - lb);
  return std::exp(half_diff) + std::exp(-half_diff) - std::exp(le - 0.5 * (la + lb));
}

/// Eq. (7) for an edge e between triangles (e, a, b) and (e, c, d): the sum of the two doubled
/// cosines of the angles opposite e; the edge is Delaunay when the sum is >= 0.
inline double delaunay_value(double le, double la, double lb, double lc, double ld)
{
  return two_cos_opposite(le, la, lb) + two_cos_opposite(le, lc, ld);
}

/// Kahan's slacks of a triangle with side lengths (any order): `slack[i]` = sum of the two other sides
/// minus side i, computed after sorting so that the subtraction of close numbers is exact
/// (Sterbenz), together with the perimeter. Returns false for a broken triangle (some slack <= 0).
template <typename T>
inline bool triangle_slacks(const T l[3], T slack[3], T& perimeter)
{
  int order[3] = {0, 1, 2}; // order[0] longest
  if (l[order[0]] < l[order[1]]) std::swap(order[0], order[1]);
  if (l[order[1]] < l[order[2]]) std::swap(order[1], order[2]);
  if (l[order[0]] < l[order[1]]) std::swap(order[0], order[1]);
  const T a = l[order[0]], b = l[order[1]], c = l[order[2]];
  slack[order[0]] = c - (a - b);
  slack[order[1]] = c + (a - b);
  slack[order[2]] = a + (b - c);
  perimeter = a + (b + c);
  return slack[order[0]] > 0. && slack[order[1]] > 0. && slack[order[2]] > 0.;
}

/// Corner angles and cotangents of a triangle from its log coordinates (manual, section PennerCornerAngles).
/// `lambda[i]` is the coordinate of the side opposite corner i. The angle uses the half-angle formula
/// alpha_i = 2 atan2(s_j s_k, sqrt(P s_i s_j s_k)) with s the doubled Kahan slacks and P the perimeter,
/// accurate for needle and cap triangles alike. A broken triangle (triangle inequality violated or
/// degenerate) gets pi at the corner opposite its longest side and 0 elsewhere; its cotangents are
/// +-`cot_infinity`. Returns false for a broken triangle. T is `double`, or `long double` for the
/// extended-precision residual of `Metric_constraint_system::extended_precision_values()`.
template <typename T>
inline bool triangle_angles(const T lambda[3], T angle[3], T cotangent[3], T cot_infinity = T(1e10))
{
  using std::atan2;
  using std::exp;
  using std::sqrt;
  // Angles are scale invariant: normalize by the largest side so exp cannot overflow.
  const T lmax = (std::max)(lambda[0], (std::max)(lambda[1], lambda[2]));
  T l[3];
  for (int i = 0; i < 3; ++i) l[i] = exp(T(0.5) * (lambda[i] - lmax));
  T s[3], perimeter = 0.;
  const bool valid = triangle_slacks(l, s, perimeter);
  if (!valid) {
    int longest = 0;
    for (int i = 1; i < 3; ++i)
      if (l[i] > l[longest]) longest = i;
    for (int i = 0; i < 3; ++i) {
      angle[i] = (i == longest) ? T(penner_pi) : T(0);
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      const T numerator = l[j] * l[j] + l[k] * l[k] - l[i] * l[i];
      cotangent[i] = numerator < T(0) ? -cot_infinity : cot_infinity;
    }
    return false;
  }
  // 4 * area = sqrt(P s0 s1 s2) (Heron with doubled slacks)
  const T four_area = sqrt(perimeter * s[0] * s[1] * s[2]);
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    angle[i] = T(2) * atan2(s[j] * s[k], sqrt(perimeter * s[i] * s[j] * s[k]));
    // cot alpha_i = (l_j^2 + l_k^2 - l_i^2) / (4 A); with doubled slacks the numerator is
    // (P s_i - s_j s_k) / 2, which has no cancellation beyond that already in the slacks.
    cotangent[i] = four_area > T(0) ? T(0.5) * (perimeter * s[i] - s[j] * s[k]) / four_area
                   : perimeter * s[i] - s[j] * s[k] < T(0) ? -cot_infinity : cot_infinity;
  }
  return true;
}

/// Euclidean flip of edge e = (i, j) in a quad, for the construction of the initial Penner
/// coordinates (manual, section PennerInitialCoordinates). The triangles are (e, a, b), with a = (j, k) and b = (k, i), and
/// (e, c, d), with c = (i, m) and d = (m, j). The new diagonal (k, m) is the third side of the triangle
/// with sides b, c and the angle theta at i, the sum of the angles at i of both triangles:
/// l'^2 = (l_b - l_c)^2 + 4 l_b l_c sin^2(theta / 2), a cancellation-free law of cosines.
inline double euclidean_flip_lambda(double le, double la, double lb, double lc, double ld)
{
  double angle[3], cot[3];
  // triangle (e, a, b): corner at i is opposite a.
  const double t0[3] = {la, lb, le};
  triangle_angles(t0, angle, cot);
  const double theta0 = angle[0];
  // triangle (e, c, d): corner at i is opposite d.
  const double t1[3] = {ld, lc, le};
  triangle_angles(t1, angle, cot);
  const double theta = theta0 + angle[0];
  const double scale = (std::max)(lb, lc);
  const double b = std::exp(0.5 * (lb - scale)), c = std::exp(0.5 * (lc - scale));
  const double half_sin = std::sin(0.5 * theta);
  const double squared = (b - c) * (b - c) + 4. * b * c * half_sin * half_sin;
  return std::log(squared) + scale;
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTRINSIC_INTERNAL_PENNER_FLIP_FORMULAS_H
