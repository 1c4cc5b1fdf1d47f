// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// internal::Exact_number, the exact rational of the quad stage that computes on doubles while the
// results are exact: every operation and comparison against CGAL::Gmpq on the same values, the
// canonical form (a value a double holds is held as that double), and the filtered predicates of the
// T-mesh (manual, section PennerTmesh).

#include <CGAL/Penner_parameterization/quads/internal/exact_charts.h>
#include <CGAL/Penner_parameterization/quads/internal/exact_number.h>

#include <CGAL/Gmpq.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace exact_number_test {

using CGAL::Penner_parameterization::internal::Exact_number;
using Q = CGAL::Gmpq;

// the value of x as a GMP rational, and whether x holds it in the canonical form
void expect_equal(const Exact_number& x, const Q& q, const char* what)
{
  EXPECT_TRUE(x.rational() == q) << what << ": " << x.to_double() << " against " << CGAL::to_double(q);
  const Exact_number canonical(q);
  EXPECT_EQ(x.is_double(), canonical.is_double()) << what << ": not in the canonical form";
  EXPECT_EQ(CGAL::to_double(x), CGAL::to_double(q)) << what;
  // the interval: the double itself, or a hull of the rational
  const std::pair<double, double> hull = CGAL::to_interval(x);
  if (x.is_double()) {
    EXPECT_EQ(hull, std::make_pair(x.to_double(), x.to_double())) << what;
  }
  EXPECT_TRUE(Q(hull.first) <= q && q <= Q(hull.second)) << what;
  EXPECT_LE(hull.second - hull.first, 0x1p-45 * std::abs(hull.first)) << what;
  EXPECT_EQ(int(CGAL::sign(x)), int(CGAL::sign(q))) << what;
}

// values of the kinds the quad stage meets: dyadic uv on a grid of 2^-40 with up to 52 bits, small
// integers, and true rationals (crossings of iso-lines with edges), of both signs
std::vector<Exact_number> sample_values(std::mt19937_64& random)
{
  std::vector<Exact_number> values{Exact_number(0.), Exact_number(1.), Exact_number(-1.), Exact_number(0.5), Exact_number(3)};
  std::uniform_int_distribution<long long> grid(-(1ll << 52), 1ll << 52), small(-20, 20), bits(1, 52);
  for (int i = 0; i < 40; ++i) values.push_back(Exact_number(std::ldexp(double(grid(random) >> (52 - bits(random))), -40)));
  for (int i = 0; i < 10; ++i) values.push_back(Exact_number(double(small(random))));
  for (int i = 0; i < 20; ++i) {
    const Exact_number a(std::ldexp(double(grid(random)), -40)), b(std::ldexp(double(grid(random) | 1), -40));
    values.push_back(a / b);
  }
  return values;
}

TEST(ExactNumber, EveryOperationEqualsGmpOnTheSameValues)
{
  std::mt19937_64 random(7);
  const std::vector<Exact_number> values = sample_values(random);
  std::size_t exact_on_doubles = 0, rational = 0;
  for (const Exact_number& a : values)
    for (const Exact_number& b : values) {
      const Q qa = a.rational(), qb = b.rational();
      expect_equal(a + b, qa + qb, "sum");
      expect_equal(a - b, qa - qb, "difference");
      expect_equal(a * b, qa * qb, "product");
      if (CGAL::sign(qb) != CGAL::ZERO) expect_equal(a / b, qa / qb, "quotient");
      expect_equal(-a, -qa, "negation");
      EXPECT_EQ(a == b, qa == qb);
      EXPECT_EQ(a != b, qa != qb);
      EXPECT_EQ(a < b, qa < qb);
      EXPECT_EQ(a <= b, qa <= qb);
      EXPECT_EQ(a > b, qa > qb);
      EXPECT_EQ(a >= b, qa >= qb);
      EXPECT_EQ(int(CGAL::compare(a, b)), int(CGAL::compare(qa, qb)));
      const Exact_number s = a + b;
      (s.is_double() ? exact_on_doubles : rational) += 1;
    }
  // both paths were taken
  EXPECT_GT(exact_on_doubles, 0u);
  EXPECT_GT(rational, 0u);
}

TEST(ExactNumber, KeepsTheCanonicalForm)
{
  // inexact in double precision: a rational
  const Exact_number third = Exact_number(1.) / Exact_number(3.);
  EXPECT_FALSE(third.is_double());
  EXPECT_TRUE(third.rational() == Q(1, 3));
  // back to a double as soon as the value is one
  const Exact_number one = third * Exact_number(3.);
  EXPECT_TRUE(one.is_double());
  EXPECT_EQ(one.to_double(), 1.);
  EXPECT_TRUE(one == Exact_number(1));
  // a sum that rounds in double precision, and one that does not
  const Exact_number rounded = Exact_number(1.) + Exact_number(0x1p-60);
  EXPECT_FALSE(rounded.is_double());
  EXPECT_TRUE(rounded.rational() == Q(1.) + Q(0x1p-60));
  EXPECT_TRUE((rounded - Exact_number(0x1p-60)).is_double());
  // a product below the range where the fused multiply-add decides: still exact, as a rational
  const Exact_number tiny = Exact_number(0x1p-600) * Exact_number(0x1p-500);
  EXPECT_TRUE(tiny.rational() == Q(0x1p-600) * Q(0x1p-500));
  // a rational next to its nearest double: ordered against it, never equal
  const Exact_number near_third(0.3333333333333333);
  EXPECT_TRUE(near_third < third);
  EXPECT_TRUE(third > near_third);
  EXPECT_FALSE(near_third == third);
  const std::pair<double, double> hull = CGAL::to_interval(third);
  EXPECT_TRUE(Exact_number(hull.first) < third);
  EXPECT_TRUE(Exact_number(hull.second) > third);
  // integers beyond 2^53 are rationals of their exact value, also in comparisons
  const Exact_number big(9007199254740993ll);
  EXPECT_TRUE(big.rational() == Q(9007199254740993l));
  EXPECT_TRUE(big == 9007199254740993ll);
  EXPECT_TRUE(Exact_number(18446744073709551615ull).rational() == Q(18446744073709551615ul));
  EXPECT_TRUE(Exact_number(-9223372036854775807ll).rational() == Q(-9223372036854775807l));
  EXPECT_TRUE(big != 9007199254740992ll);
  EXPECT_TRUE(Exact_number(9007199254740992.) != 9007199254740993ll);
  EXPECT_TRUE(Exact_number(3) == 3 && Exact_number(3) != 0 && third != 0 && Exact_number(0.) == 0);
}

TEST(ExactNumber, FilteredOrientationAgreesWithTheExactOne)
{
  namespace PI = CGAL::Penner_parameterization::internal;
  std::mt19937_64 random(11);
  const std::vector<Exact_number> values = sample_values(random);
  std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
  std::size_t decided = 0, collinear = 0;
  for (int i = 0; i < 4000; ++i) {
    PI::Exact_point a{values[pick(random)], values[pick(random)]}, b{values[pick(random)], values[pick(random)]};
    // every fourth point on the line through a and b, so that the filter must defer
    PI::Exact_point c{values[pick(random)], values[pick(random)]};
    if (i % 4 == 0) {
      const Exact_number t = values[pick(random)];
      c = PI::Exact_point{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    }
    const int exact = PI::orientation_sign(a, b, c);
    const int certain = PI::certain_orientation_sign(PI::Interval_point(a), PI::Interval_point(b), PI::Interval_point(c));
    if (certain != 0) {
      ++decided;
      EXPECT_EQ(certain, exact);
    }
    collinear += exact == 0;
    EXPECT_EQ(PI::orientation_sign(a, b, c, PI::Interval_point(a), PI::Interval_point(b), PI::Interval_point(c)), exact);
  }
  EXPECT_GT(decided, 2000u);
  EXPECT_GT(collinear, 500u);
}

} // namespace exact_number_test
