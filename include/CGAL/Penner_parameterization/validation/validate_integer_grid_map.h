// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_VALIDATION_VALIDATE_INTEGER_GRID_MAP_H
#define CGAL_PENNER_PARAMETERIZATION_VALIDATION_VALIDATE_INTEGER_GRID_MAP_H

#include <CGAL/Penner_parameterization/internal/exact_double_sum.h>
#include <CGAL/Penner_parameterization/layout/internal/uv_constraint_elimination.h>
#include <CGAL/Penner_parameterization/validation/validate_parameterization.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <functional>
#include <string>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationValidation
/// What `validate_integer_grid_map()` found. Every count is exact: the uv are read as the doubles they
/// are and compared in exact rational arithmetic.
struct Integer_grid_validation
{
  std::size_t faces = 0, inverted = 0, degenerate = 0; ///< exact orientation of every uv triangle
  std::size_t seam_edges = 0;
  std::size_t inexact_transitions = 0;     ///< seam edges whose ends give different translations
  std::size_t non_integer_translations = 0; ///< seam edges whose translation is not an integer vector
  std::size_t cones = 0;                   ///< interior vertices whose uv angle sum is not 2 pi
  std::size_t cones_off_grid = 0;          ///< corners of a cone not at an integer point
  std::size_t wall_sides = 0;              ///< sides of wall edges (features, boundary)
  std::size_t wall_sides_off_grid = 0;     ///< wall sides not on an integer iso-line
  std::size_t misaligned_walls = 0;        ///< wall sides not parallel to an axis at all
  double integer_area = 0.;                ///< the uv area: the number of unit squares (quads) of the map
  bool is_valid() const
  {
    return inverted == 0 && degenerate == 0 && inexact_transitions == 0 && non_integer_translations == 0 &&
           cones_off_grid == 0 && wall_sides_off_grid == 0 && misaligned_walls == 0;
  }
};

/// \ingroup PkgPennerParameterizationValidation
/// checks an integer-grid map (Bommes et al. 2013; paper section 8): every uv triangle positive by the
/// exact predicate; every seam transition x -> R^k x + t exact (the same t at both ends of the edge)
/// with t an integer vector; every cone (an interior vertex whose uv angle sum is not 2 pi) at an
/// integer point in each of its corners; every side of a wall (the edges `is_wall` names, and the
/// boundary) on an integer iso-line: both ends with the same integer value of one coordinate.
template <typename P, typename UVMap>
Integer_grid_validation validate_integer_grid_map(const CGAL::Surface_mesh<P>& mesh, UVMap uv,
                                                  const std::function<bool(typename CGAL::Surface_mesh<P>::Edge_index)>& is_wall)
{
  using Mesh = CGAL::Surface_mesh<P>;
  using H = typename Mesh::Halfedge_index;
  using Q = CGAL::Exact_rational;
  using Point_2 = CGAL::Epick::Point_2;
  Integer_grid_validation v;
  auto at = [&](H h) {
    const auto& p = get(uv, h);
    return Point_2(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
  };
  auto integer = [](double x) { return std::isfinite(x) && x == std::floor(x); };
  // d = x - y, and whether it is exact and finite
  auto exact_difference = [](double x, double y, double& d) { return internal::exact_double_sum(x, -y, d); };
  for (auto f : mesh.faces()) {
    ++v.faces;
    const H h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    const CGAL::Orientation o = CGAL::orientation(at(h0), at(h1), at(h2));
    if (o == CGAL::NEGATIVE) ++v.inverted;
    else if (o == CGAL::ZERO) ++v.degenerate;
    const Point_2 a = at(h0), b = at(h1), c = at(h2);
    v.integer_area += ((b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y())) / 2;
  }
  for (auto e : mesh.edges()) {
    const H h = mesh.halfedge(e, 0), o = mesh.opposite(h);
    const bool wall = mesh.is_border(e) || (is_wall && is_wall(e));
    if (wall)
      for (H s : {h, o}) {
        if (mesh.is_border(s)) continue;
        ++v.wall_sides;
        const Point_2 a = at(mesh.prev(s)), b = at(s);
        if (a.x() == b.x()) {
          if (!integer(a.x())) ++v.wall_sides_off_grid;
        } else if (a.y() == b.y()) {
          if (!integer(a.y())) ++v.wall_sides_off_grid;
        } else {
          ++v.misaligned_walls;
        }
      }
    if (mesh.is_border(e)) continue;
    const Point_2 a0 = at(mesh.prev(h)), b0 = at(h), a1 = at(o), b1 = at(mesh.prev(o));
    if (a0 == a1 && b0 == b1) continue;
    ++v.seam_edges;
    const double x0 = b0.x() - a0.x(), y0 = b0.y() - a0.y(), x1 = b1.x() - a1.x(), y1 = b1.y() - a1.y();
    const int k = internal::quarter_turns_between(x0, y0, x1, y1);
    // on the doubles when the four differences are exact in double precision (Knuth's two-sum):
    // the common case, since the translations of an integer-grid map are small integers
    {
      const auto ra = internal::rotate_quarter_turns(k, a0.x(), a0.y()), rb = internal::rotate_quarter_turns(k, b0.x(), b0.y());
      double t[4] = {0., 0., 0., 0.};
      const bool exact = exact_difference(a1.x(), ra.first, t[0]) && exact_difference(a1.y(), ra.second, t[1]) &&
                         exact_difference(b1.x(), rb.first, t[2]) && exact_difference(b1.y(), rb.second, t[3]);
      if (exact) {
        if (t[0] != t[2] || t[1] != t[3]) ++v.inexact_transitions;
        else if (!integer(t[0]) || !integer(t[1])) ++v.non_integer_translations;
        continue;
      }
    }
    auto rotated = [&](const Point_2& p) { return internal::rotate_quarter_turns(k, Q(p.x()), Q(p.y())); };
    const auto ra = rotated(a0), rb = rotated(b0);
    const Q tax = Q(a1.x()) - ra.first, tay = Q(a1.y()) - ra.second;
    const Q tbx = Q(b1.x()) - rb.first, tby = Q(b1.y()) - rb.second;
    if (tax != tbx || tay != tby) ++v.inexact_transitions;
    else {
      const auto integral = [](const Q& q) {
        const double d = CGAL::to_double(q);
        return Q(d) == q && d == std::floor(d);
      };
      if (!integral(tax) || !integral(tay)) ++v.non_integer_translations;
    }
  }
  // cones: interior vertices whose angle sum is not 2 pi
  for (auto w : mesh.vertices()) {
    if (mesh.halfedge(w) == Mesh::null_halfedge() || mesh.is_border(w)) continue;
    double sum = 0.;
    for (H h : CGAL::halfedges_around_target(mesh.halfedge(w), mesh)) {
      const Point_2 p = at(h), q = at(mesh.next(h)), r = at(mesh.prev(h));
      sum += internal::unsigned_angle(q.x() - p.x(), q.y() - p.y(), r.x() - p.x(), r.y() - p.y());
    }
    if (std::lround(sum / (CGAL_PI / 2)) == 4) continue;
    ++v.cones;
    for (H h : CGAL::halfedges_around_target(mesh.halfedge(w), mesh))
      if (!integer(at(h).x()) || !integer(at(h).y())) ++v.cones_off_grid;
  }
  return v;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_VALIDATION_VALIDATE_INTEGER_GRID_MAP_H
