// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_EXACT_NUMBER_H
#define CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_EXACT_NUMBER_H

#include <CGAL/Penner_parameterization/internal/exact_double_sum.h>

#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Real_embeddable_traits.h>

#include <cmath>
#include <optional>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

/// An exact rational that is a double while it can be (manual, section PennerTmesh).
///
/// The numbers of the quad stage are mostly doubles, and exactly so: the uv of an exactly seamless
/// map, the translations between its charts, the iso-lines through its cones, the corners of the
/// T-mesh's patches, and every sum or difference of two of them (`make_seams_exact()` puts them on
/// one grid of dyadic numbers). Only a point where an iso-line crosses a mesh edge has a coordinate
/// that is a true rational. GMP's rationals allocate for every result, even of two such doubles,
/// and that made the T-mesh the slowest stage of the integer-grid map. This type keeps a value as a
/// double when it is exactly one, computes on the doubles when the result is provably exact (an
/// error-free transformation of the sum, the fused multiply-add for products and quotients), and
/// falls back to `CGAL::Gmpq` otherwise. The representation is canonical: a value that a double
/// holds exactly is always stored as the double, so that comparisons of two doubles never touch GMP.
class Exact_number
{
public:
  Exact_number() = default;
  /// a finite double, exactly
  Exact_number(double d) : m_double(d) {} // NOLINT: implicit, as the rationals it replaces
  template <typename I, typename std::enable_if<std::is_integral<I>::value, int>::type = 0>
  Exact_number(I i) // NOLINT
  {
    if (std::abs(static_cast<double>(i)) < 0x1p53)
      m_double = static_cast<double>(i);
    else if (std::is_signed<I>::value)
      assign(CGAL::Gmpq(static_cast<long>(i)));
    else
      assign(CGAL::Gmpq(static_cast<unsigned long>(i)));
  }
  explicit Exact_number(const CGAL::Gmpq& q) { assign(q); }

  /// whether the value is held as a double
  bool is_double() const { return !m_rational.has_value(); }
  /// whether the value is 0 (held as the double 0, as every 0 is)
  bool is_zero() const { return !m_rational && m_double == 0.; }
  /// the value as a GMP rational (made on the fly for a double)
  CGAL::Gmpq rational() const { return m_rational ? *m_rational : CGAL::Gmpq(m_double); }

  double to_double() const { return m_rational ? CGAL::to_double(*m_rational) : m_double; }
  /// an interval that holds the value: the double itself, or for a rational a hull about 2^-47 of
  /// its size wide (enough for the filters; `CGAL::to_interval()` of the `rational()` is tight)
  std::pair<double, double> to_interval() const
  {
    return m_rational ? std::make_pair(m_double, m_hi) : std::make_pair(m_double, m_double);
  }
  int sign() const
  {
    if (!m_rational) return m_double > 0. ? 1 : m_double < 0. ? -1 : 0;
    return int(CGAL::sign(*m_rational));
  }

  Exact_number operator-() const
  {
    if (!m_rational) return Exact_number(-m_double);
    Exact_number r;
    r.m_rational = -*m_rational;
    r.m_double = -m_hi;
    r.m_hi = -m_double;
    return r;
  }

  friend Exact_number operator+(const Exact_number& a, const Exact_number& b)
  {
    double s = 0.;
    if (!a.m_rational && !b.m_rational && exact_double_sum(a.m_double, b.m_double, s)) return Exact_number(s);
    if (b.is_zero()) return a; // a rational and a zero: no GMP arithmetic (the same for - * / below)
    if (a.is_zero()) return b;
    return Exact_number(a.rational() + b.rational());
  }
  friend Exact_number operator-(const Exact_number& a, const Exact_number& b)
  {
    double s = 0.; // x - y is x + (-y) in IEEE arithmetic, rounding included
    if (!a.m_rational && !b.m_rational && exact_double_sum(a.m_double, -b.m_double, s)) return Exact_number(s);
    if (b.is_zero()) return a;
    if (a.is_zero()) return -b;
    return Exact_number(a.rational() - b.rational());
  }
  friend Exact_number operator*(const Exact_number& a, const Exact_number& b)
  {
    if (!a.m_rational && !b.m_rational) {
      const double p = a.m_double * b.m_double;
      if (p == 0. && (a.m_double == 0. || b.m_double == 0.)) return Exact_number(0.);
      // the fused multiply-add gives a b - p exactly, away from underflow
      if (in_safe_range(p) && std::fma(a.m_double, b.m_double, -p) == 0.) return Exact_number(p);
    }
    if (a.is_zero() || b.is_zero()) return Exact_number(0.);
    if (b.is_double() && (b.m_double == 1. || b.m_double == -1.)) return b.m_double > 0. ? a : -a;
    if (a.is_double() && (a.m_double == 1. || a.m_double == -1.)) return a.m_double > 0. ? b : -b;
    return Exact_number(a.rational() * b.rational());
  }
  friend Exact_number operator/(const Exact_number& a, const Exact_number& b)
  {
    if (!a.m_rational && !b.m_rational && b.m_double != 0.) {
      if (a.m_double == 0.) return Exact_number(0.);
      const double q = a.m_double / b.m_double;
      // q is a / b exactly if q b - a is 0 exactly
      if (in_safe_range(q) && in_safe_range(a.m_double) && std::fma(q, b.m_double, -a.m_double) == 0.) return Exact_number(q);
    }
    if (a.is_zero() && !b.is_zero()) return Exact_number(0.);
    if (b.is_double() && (b.m_double == 1. || b.m_double == -1.)) return b.m_double > 0. ? a : -a;
    return Exact_number(a.rational() / b.rational());
  }
  Exact_number& operator+=(const Exact_number& b) { return *this = *this + b; }
  Exact_number& operator-=(const Exact_number& b) { return *this = *this - b; }
  Exact_number& operator*=(const Exact_number& b) { return *this = *this * b; }
  Exact_number& operator/=(const Exact_number& b) { return *this = *this / b; }

  /// -1, 0, 1 as a < b, a == b, a > b
  friend int compare(const Exact_number& a, const Exact_number& b)
  {
    if (!a.m_rational && !b.m_rational) return a.m_double < b.m_double ? -1 : b.m_double < a.m_double ? 1 : 0;
    // the intervals first (a rational is never equal to a double: canonical form), then GMP
    const std::pair<double, double> ia = a.to_interval(), ib = b.to_interval();
    if (ia.second < ib.first) return -1;
    if (ib.second < ia.first) return 1;
    if (a.m_rational && b.m_rational) return int(CGAL::compare(*a.m_rational, *b.m_rational));
    return int(CGAL::compare(a.rational(), b.rational()));
  }
  friend bool operator==(const Exact_number& a, const Exact_number& b)
  {
    if (!a.m_rational && !b.m_rational) return a.m_double == b.m_double;
    if (!a.m_rational || !b.m_rational) return false;
    return *a.m_rational == *b.m_rational;
  }
  friend bool operator!=(const Exact_number& a, const Exact_number& b) { return !(a == b); }
  // against a double (and an integer literal): a rational never equals one (canonical form)
  friend bool operator==(const Exact_number& a, double d) { return !a.m_rational && a.m_double == d; }
  friend bool operator!=(const Exact_number& a, double d) { return !(a == d); }
  friend bool operator==(double d, const Exact_number& a) { return a == d; }
  friend bool operator!=(double d, const Exact_number& a) { return !(a == d); }
  template <typename I, typename std::enable_if<std::is_integral<I>::value, int>::type = 0>
  friend bool operator==(const Exact_number& a, I i)
  {
    // a double below 2^53, as the constructor decides
    if (std::abs(static_cast<double>(i)) < 0x1p53) return !a.m_rational && a.m_double == static_cast<double>(i);
    return a == Exact_number(i);
  }
  template <typename I, typename std::enable_if<std::is_integral<I>::value, int>::type = 0>
  friend bool operator!=(const Exact_number& a, I i)
  {
    return !(a == i);
  }
  friend bool operator<(const Exact_number& a, const Exact_number& b) { return compare(a, b) < 0; }
  friend bool operator>(const Exact_number& a, const Exact_number& b) { return compare(a, b) > 0; }
  friend bool operator<=(const Exact_number& a, const Exact_number& b) { return compare(a, b) <= 0; }
  friend bool operator>=(const Exact_number& a, const Exact_number& b) { return compare(a, b) >= 0; }

private:
  // normal doubles of moderate exponent, where the exactness tests above cannot be fooled by
  // underflow (the uv of a map are far inside)
  static bool in_safe_range(double x)
  {
    const double m = std::abs(x);
    return m >= 0x1p-900 && m <= 0x1p900;
  }
  // stores q, as a double when one holds it exactly (the canonical form)
  void assign(const CGAL::Gmpq& q)
  {
    mpq_srcptr v = q.mpq();
    mpz_srcptr num = mpq_numref(v), den = mpq_denref(v);
    if (mpz_sgn(num) == 0) {
      m_double = 0.;
      m_rational.reset();
      return;
    }
    const std::size_t den_bits = mpz_sizeinbase(den, 2), num_bits = mpz_sizeinbase(num, 2);
    // a power of two over which at most 53 significant bits, at a moderate exponent
    const bool dyadic = mpz_scan1(den, 0) + 1 == den_bits && num_bits - mpz_scan1(num, 0) <= 53;
    const long exponent = long(num_bits) - long(den_bits);
    if (dyadic && exponent > -900 && exponent < 900) {
      m_double = mpq_get_d(v); // exact: the value has at most 53 significant bits
      m_rational.reset();
      return;
    }
    m_rational = q;
    set_hull();
  }
  // [m_double, m_hi] around the rational: numerator and denominator to 53 bits (truncated, relative
  // error below 2^-52 each), their quotient (rounded, 2^-53), widened by 2^-48 of its size; CGAL's
  // tight hull (MPFR) only where the exponent leaves the range of normal doubles
  void set_hull()
  {
    mpq_srcptr v = m_rational->mpq();
    long en = 0, ed = 0;
    const double n = mpz_get_d_2exp(&en, mpq_numref(v)), d = mpz_get_d_2exp(&ed, mpq_denref(v));
    const long exponent = en - ed;
    if (exponent > -900 && exponent < 900) {
      const double r = std::ldexp(n / d, int(exponent)), margin = std::abs(r) * 0x1p-48;
      m_double = r - margin;
      m_hi = r + margin;
      return;
    }
    const std::pair<double, double> hull = CGAL::to_interval(*m_rational);
    m_double = hull.first;
    m_hi = hull.second;
  }

  double m_double = 0.; // the value, or for a rational the lower end of its hull
  double m_hi = 0.;     // for a rational: the upper end of its hull
  std::optional<CGAL::Gmpq> m_rational; // set only when no double is the value
};

} // namespace internal
} // namespace Penner_parameterization

template <>
class Real_embeddable_traits<Penner_parameterization::internal::Exact_number>
  : public INTERN_RET::Real_embeddable_traits_base<Penner_parameterization::internal::Exact_number, CGAL::Tag_true>
{
  using Type = Penner_parameterization::internal::Exact_number;

public:
  struct Sgn
  {
    using result_type = CGAL::Sign;
    CGAL::Sign operator()(const Type& x) const { return CGAL::Sign(x.sign()); }
  };
  struct Compare
  {
    using result_type = CGAL::Comparison_result;
    CGAL::Comparison_result operator()(const Type& a, const Type& b) const { return CGAL::Comparison_result(compare(a, b)); }
  };
  struct To_double
  {
    using result_type = double;
    double operator()(const Type& x) const { return x.to_double(); }
  };
  struct To_interval
  {
    using result_type = std::pair<double, double>;
    std::pair<double, double> operator()(const Type& x) const { return x.to_interval(); }
  };
};

} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_EXACT_NUMBER_H
