// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_EXACT_CHARTS_H
#define CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_EXACT_CHARTS_H

#include <CGAL/Penner_parameterization/layout/internal/uv_constraint_elimination.h>
#include <CGAL/Penner_parameterization/quads/internal/exact_number.h>

#include <CGAL/Interval_nt.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

/// The exact number type of the quad stage: the uv of an exactly seamless map are doubles, and the
/// points where iso-lines cross its edges are rationals of them (manual, section PennerTmesh);
/// `Exact_number` computes on the doubles while the results are exact.
using Exact = Exact_number;

struct Exact_point
{
  Exact x, y;
  Exact& operator[](int i) { return i == 0 ? x : y; }
  const Exact& operator[](int i) const { return i == 0 ? x : y; }
  friend bool operator==(const Exact_point& a, const Exact_point& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const Exact_point& a, const Exact_point& b) { return !(a == b); }
  friend bool operator<(const Exact_point& a, const Exact_point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }
};

inline Exact_point operator-(const Exact_point& a, const Exact_point& b) { return {a.x - b.x, a.y - b.y}; }
inline Exact_point operator+(const Exact_point& a, const Exact_point& b) { return {a.x + b.x, a.y + b.y}; }

/// what `certain_sign_of_products()` returns when the intervals leave the sign open
constexpr int uncertain_sign = 2;
/// the sign of x1 y1 + x2 y2 (x1 y1 - x2 y2 with `subtract`) when the intervals of the terms make it
/// certain (the components of the directions along iso-lines are 0 or of one sign): 1, -1, or 0 when
/// both products are exactly 0; `uncertain_sign` otherwise
inline int certain_sign_of_products(const Exact& x1, const Exact& y1, const Exact& x2, const Exact& y2, bool subtract)
{
  CGAL::Protect_FPU_rounding<true> upward; // once for the three operations
  using I = CGAL::Interval_nt<false>;
  const I p = I(CGAL::to_interval(x1)) * I(CGAL::to_interval(y1)), q = I(CGAL::to_interval(x2)) * I(CGAL::to_interval(y2));
  const I d = subtract ? p - q : p + q;
  if (d.inf() > 0) return 1;
  if (d.sup() < 0) return -1;
  if (d.inf() == 0 && d.sup() == 0) return 0;
  return uncertain_sign;
}
/// sign of the cross product a x b: on the intervals when it is certain, on the rationals otherwise
inline int cross_sign(const Exact_point& a, const Exact_point& b)
{
  const int certain = certain_sign_of_products(a.x, b.y, a.y, b.x, true);
  return certain != uncertain_sign ? certain : CGAL::sign(a.x * b.y - a.y * b.x);
}
inline Exact dot(const Exact_point& a, const Exact_point& b) { return a.x * b.x + a.y * b.y; }
/// sign of the dot product, filtered as `cross_sign()`
inline int dot_sign(const Exact_point& a, const Exact_point& b)
{
  const int certain = certain_sign_of_products(a.x, b.x, a.y, b.y, false);
  return certain != uncertain_sign ? certain : CGAL::sign(dot(a, b));
}
inline int orientation_sign(const Exact_point& a, const Exact_point& b, const Exact_point& c) { return cross_sign(b - a, c - a); }

/// An exact point's interval hull (CGAL's `Interval_nt`): the orientation of three points is decided
/// on the intervals when their sign is certain, on the rationals only when it is not (the points
/// of the refinement along the traces are rationals with large terms, and a product of two
/// allocates; manual, section PennerTmesh)
struct Interval_point
{
  CGAL::Interval_nt<> x, y;
  Interval_point() = default;
  Interval_point(double u, double v) : x(u), y(v) {}
  explicit Interval_point(const Exact_point& p) : x(CGAL::to_interval(p.x)), y(CGAL::to_interval(p.y)) {}
};

/// the sign of (b - a) x (c - a) on the intervals: 1, -1, or 0 when it is not certain
inline int certain_orientation_sign(const Interval_point& a, const Interval_point& b, const Interval_point& c)
{
  // one change of the rounding mode for the five operations, instead of one per operation
  CGAL::Protect_FPU_rounding<true> upward;
  using I = CGAL::Interval_nt<false>;
  auto unprotected = [](const CGAL::Interval_nt<>& x) { return I(x.inf(), x.sup()); };
  const I d = (unprotected(b.x) - unprotected(a.x)) * (unprotected(c.y) - unprotected(a.y)) -
              (unprotected(b.y) - unprotected(a.y)) * (unprotected(c.x) - unprotected(a.x));
  return d.inf() > 0 ? 1 : d.sup() < 0 ? -1 : 0;
}

/// `orientation_sign(a, b, c)`, filtered by the intervals ia, ib, ic of the points
inline int orientation_sign(const Exact_point& a, const Exact_point& b, const Exact_point& c, const Interval_point& ia,
                            const Interval_point& ib, const Interval_point& ic)
{
  const int certain = certain_orientation_sign(ia, ib, ic);
  return certain != 0 ? certain : orientation_sign(a, b, c);
}

/// R^k p, k quarter turns counter-clockwise
inline Exact_point rotate(int k, const Exact_point& p)
{
  switch (k & 3) {
  case 1: return {-p.y, p.x};
  case 2: return {-p.x, -p.y};
  case 3: return {p.y, -p.x};
  default: return p;
  }
}

/// x -> R^r x + t, the transition of a seamless map between two charts
struct Chart_transition
{
  int r = 0;
  Exact_point t{Exact(0), Exact(0)};
  Exact_point apply(const Exact_point& p) const { return rotate(r, p) + t; }
  Exact_point apply_to_vector(const Exact_point& v) const { return rotate(r, v); }
  Chart_transition inverse() const
  {
    Chart_transition i;
    i.r = (4 - r) & 3;
    const Exact_point minus_t{-t.x, -t.y};
    i.t = rotate(i.r, minus_t);
    return i;
  }
  /// this after `first`: x -> this(first(x))
  Chart_transition after(const Chart_transition& first) const
  {
    Chart_transition c;
    c.r = (r + first.r) & 3;
    c.t = rotate(r, first.t) + t;
    return c;
  }
  friend bool operator==(const Chart_transition& a, const Chart_transition& b) { return a.r == b.r && a.t == b.t; }
};

/// unit vector along axis `moving` (0: u, 1: v) with sign `sign`
inline Exact_point axis_direction(int moving, int sign)
{
  Exact_point d{Exact(0), Exact(0)};
  d[moving] = Exact(sign);
  return d;
}

/// which axis direction d is: (moving coordinate, sign); d must be an axis vector
inline std::pair<int, int> axis_of(const Exact_point& d)
{
  if (d.x != 0) return {0, CGAL::sign(d.x)};
  return {1, CGAL::sign(d.y)};
}

/// The per-corner uv of an exactly seamless map of a triangle mesh as exact points, with the
/// transition across every interior edge read from the two faces' corners (exact when the map is:
/// `make_seams_exact()`), and each face's chart.
template <typename P>
class Exact_charts
{
public:
  using Mesh = CGAL::Surface_mesh<P>;
  using H = typename Mesh::Halfedge_index;
  using F = typename Mesh::Face_index;
  using V = typename Mesh::Vertex_index;

  /// `uv(h)`: the double uv of target(h) in face(h)
  template <typename Corner_uv>
  Exact_charts(const Mesh& mesh, const Corner_uv& uv) : m_mesh(mesh), m_uv(mesh.num_halfedges()), m_transition(mesh.num_halfedges())
  {
    m_double.resize(mesh.num_halfedges(), {0., 0.});
    for (H h : mesh.halfedges()) {
      if (mesh.is_border(h)) continue;
      const auto p = uv(h);
      m_double[std::size_t(h)] = {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
      m_uv[std::size_t(h)] = {Exact(m_double[std::size_t(h)][0]), Exact(m_double[std::size_t(h)][1])};
    }
    for (H h : mesh.halfedges()) {
      const H o = mesh.opposite(h);
      if (mesh.is_border(h) || mesh.is_border(o)) continue;
      // in face(h) the edge runs from uv(prev(h)) to uv(h); in face(o) from uv(o) to uv(prev(o))
      const auto& a0 = m_double[std::size_t(mesh.prev(h))];
      const auto& b0 = m_double[std::size_t(h)];
      const auto& a1 = m_double[std::size_t(o)];
      const auto& b1 = m_double[std::size_t(mesh.prev(o))];
      const double x0 = b0[0] - a0[0], y0 = b0[1] - a0[1], x1 = b1[0] - a1[0], y1 = b1[1] - a1[1];
      Chart_transition& t = m_transition[std::size_t(h)];
      t.r = quarter_turns_between(x0, y0, x1, y1);
      t.t = m_uv[std::size_t(o)] - rotate(t.r, m_uv[std::size_t(mesh.prev(h))]);
      if (t.apply(m_uv[std::size_t(h)]) != m_uv[std::size_t(mesh.prev(o))])
        throw std::invalid_argument("the transition across edge " + std::to_string(std::size_t(mesh.edge(h))) +
                                    " is not exact: make the seams exact first (make_seams_exact())");
    }
  }

  const Mesh& mesh() const { return m_mesh; }
  /// the exact uv of target(h) in face(h)
  const Exact_point& uv(H h) const { return m_uv[std::size_t(h)]; }
  const std::array<double, 2>& uv_double(H h) const { return m_double[std::size_t(h)]; }
  /// from the chart of face(h) to that of face(opposite(h)); h on an interior edge
  const Chart_transition& across(H h) const { return m_transition[std::size_t(h)]; }
  /// the corner of face f at vertex v
  H corner(F f, V v) const
  {
    for (H h : CGAL::halfedges_around_face(m_mesh.halfedge(f), m_mesh))
      if (m_mesh.target(h) == v) return h;
    throw std::logic_error("Exact_charts: vertex not in face");
  }

private:
  const Mesh& m_mesh;
  std::vector<Exact_point> m_uv;
  std::vector<std::array<double, 2>> m_double;
  std::vector<Chart_transition> m_transition;
};

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_EXACT_CHARTS_H
