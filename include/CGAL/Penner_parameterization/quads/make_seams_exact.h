// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_QUADS_MAKE_SEAMS_EXACT_H
#define CGAL_PENNER_PARAMETERIZATION_QUADS_MAKE_SEAMS_EXACT_H

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/internal/compiled_library.h>
#include <CGAL/Penner_parameterization/layout/internal/uv_constraint_elimination.h>
#include <CGAL/Penner_parameterization/layout/optimize_parameterization.h>
#include <CGAL/Penner_parameterization/quads/internal/exact_grid.h>
#include <CGAL/Penner_parameterization/validation/validate_parameterization.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationQuads
/// Options of `make_seams_exact()`.
template <typename P>
struct Seam_sanitization_options
{
  using Edge_index = typename CGAL::Surface_mesh<P>::Edge_index;
  /// edge -> `true` for the feature edges; empty: CGAL's `e:is_feature` property when present
  std::function<bool(Edge_index)> is_feature_edge;
  /// a feature or boundary side within this angle (radians) of an axis is made exactly axis-parallel
  double alignment_tolerance = 1e-9;
  /// passes of the repair of inverted triangles (free vertices moved into their one-ring)
  int repair_passes = 10;
};

/// \ingroup PkgPennerParameterizationQuads
/// What `make_seams_exact()` did, with the paper's sensitivity measures (section 8, Fig. 18).
struct Seam_sanitization_report
{
  bool ok = false;     ///< every transition exact, every aligned side exact, no triangle inverted or degenerate
  std::string message; ///< why not
  std::size_t uv_values = 0, seam_edges = 0, rows = 0, rank = 0, dependent_rows = 0;
  std::size_t feature_rows = 0, boundary_rows = 0;
  /// the largest seam length error | |e_f| - |e_g| | (uv units) and angle error (radians, to the
  /// nearest multiple of pi/2) of the map before; after, they are 0 by construction
  double max_length_error = 0., max_angle_error = 0.;
  /// the smallest triangle height (uv units) and the smallest angle or exterior angle
  /// min(angle, pi - largest angle) (radians) of the map before
  double min_height = 0., min_angle = 0.;
  /// r_l = min_height / max_length_error, r_alpha = min_angle / max_angle_error (infinite when the
  /// error is 0): a triangle thinner than the perturbation can invert (paper Fig. 18: all but 2 of its
  /// meshes above 10)
  double r_length = 0., r_angle = 0.;
  /// the values after are multiples of 2^-grid_exponent below 2^(52 - grid_exponent) in magnitude,
  /// so every transition evaluates exactly in double precision
  int grid_exponent = 0;
  double max_displacement = 0.; ///< largest move of a uv coordinate
  std::size_t moved_values = 0; ///< uv values that moved
  /// triangles not positive by the exact predicate after the snap, before and after the repair,
  /// and the vertices the repair moved
  std::size_t inverted_before_repair = 0, inverted = 0, repaired_vertices = 0;
  std::vector<std::size_t> inverted_faces; ///< the faces left not positive (at most 20)
  double seconds = 0.;
};

/// \ingroup PkgPennerParameterizationQuads
/// What `check_exact_seams()` found: every count 0 means the map is exactly seamless.
struct Exact_seam_check
{
  std::size_t seam_edges = 0;
  std::size_t inexact_transitions = 0; ///< seam edges whose two ends give different translations
  std::size_t inexact_sides = 0;       ///< aligned feature or boundary sides whose ends differ in the constant coordinate
  std::size_t not_positive = 0;        ///< triangles not positive by the exact predicate
};

/// \ingroup PkgPennerParameterizationQuads
/// checks, in exact rational arithmetic on the double values of `uv`, that every seam transition of
/// the map is exact (the translation read at the two ends of each seam edge is the same), that every
/// feature or boundary side within `alignment_tolerance` of an axis has exactly one constant
/// coordinate, and that every uv triangle is positive (exact predicate).
template <typename P, typename UVMap>
Exact_seam_check check_exact_seams(const CGAL::Surface_mesh<P>& mesh, UVMap uv,
                                   const std::function<bool(typename CGAL::Surface_mesh<P>::Edge_index)>& is_feature,
                                   double alignment_tolerance = 1e-9)
{
  using Q = CGAL::Exact_rational;
  using Halfedge_index = typename CGAL::Surface_mesh<P>::Halfedge_index;
  Exact_seam_check check;
  auto at = [&](Halfedge_index h) {
    const auto& p = get(uv, h);
    return std::make_pair(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
  };
  for (auto e : mesh.edges()) {
    const Halfedge_index h = mesh.halfedge(e), o = mesh.opposite(h);
    for (Halfedge_index s : {h, o}) {
      if (mesh.is_border(s) || !(mesh.is_border(e) || (is_feature && is_feature(e)))) continue;
      const auto a = at(mesh.prev(s)), b = at(s);
      const double angle = std::atan2(b.second - a.second, b.first - a.first);
      if (!(internal::distance_to_quarter_turn(angle) <= alignment_tolerance)) continue;
      const bool horizontal = std::abs(b.first - a.first) >= std::abs(b.second - a.second);
      if (horizontal ? a.second != b.second : a.first != b.first) ++check.inexact_sides;
    }
    if (mesh.is_border(e)) continue;
    const auto a0 = at(mesh.prev(h)), b0 = at(h), a1 = at(o), b1 = at(mesh.prev(o));
    if (a0 == a1 && b0 == b1) continue;
    ++check.seam_edges;
    const int k = internal::quarter_turns_between(b0.first - a0.first, b0.second - a0.second, b1.first - a1.first,
                                                  b1.second - a1.second);
    const auto ra = internal::rotate_quarter_turns(k, Q(a0.first), Q(a0.second));
    const auto rb = internal::rotate_quarter_turns(k, Q(b0.first), Q(b0.second));
    if (Q(a1.first) - ra.first != Q(b1.first) - rb.first || Q(a1.second) - ra.second != Q(b1.second) - rb.second)
      ++check.inexact_transitions;
  }
  for (auto f : mesh.faces()) {
    const Halfedge_index h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    auto point = [&](Halfedge_index h) { return CGAL::Epick::Point_2(at(h).first, at(h).second); };
    if (CGAL::orientation(point(h0), point(h1), point(h2)) != CGAL::POSITIVE) ++check.not_positive;
  }
  return check;
}

/// \ingroup PkgPennerParameterizationQuads
/// makes a seamless uv map exactly seamless in double precision (Mandad and Campen 2019; the paper's
/// section 8 calls it sanitization), so that the tracing of iso-lines and the extraction of quads
/// decide every question the same way on both sides of a seam:
///
/// - the rows of the map's structure are read from the map itself, as the post-optimization reads
///   them (`optimize_parameterization()`): across each seam edge the image in one face is the image
///   in the other rotated by k pi/2, and each feature or boundary side within
///   `alignment_tolerance` of an axis keeps one constant coordinate. Their entries are 0 and ±1;
/// - they are eliminated exactly with unit pivots (`internal::eliminate_constraints()`), so the
///   null-space basis N of x = N w has integer entries;
/// - the free values w are rounded to the multiples of 2^-m, m the largest exponent for which every
///   |x_i| stays below 2^52 times 2^-m, and x = N w is evaluated in 128-bit integers: every value is
///   then a double on that grid, every row holds exactly, and every transition x -> R^k x + t, t read
///   at either end of the edge, evaluates exactly in double precision;
/// - triangles that the perturbation (about the seam errors of the map) makes non-positive are
///   repaired where a vertex of a single uv value, on no seam or aligned side, can be moved to the
///   mean of its one-ring into its kernel (exact predicate); those left are reported.
///
/// Cones need no row: the seam rows make each cone the fixed point of its holonomy.
///
/// \param mesh a triangle mesh with a valid uv map (every triangle positive)
/// \param uv a read-write halfedge -> `Epick::Point_2` map (`halfedge_uv_map()`), changed in place
///        when the result is `ok` or only some triangles are left non-positive
template <typename P, typename UVMap>
Seam_sanitization_report make_seams_exact(const CGAL::Surface_mesh<P>& mesh, UVMap uv,
                                          const Seam_sanitization_options<P>& options = Seam_sanitization_options<P>())
{
  using Mesh = CGAL::Surface_mesh<P>;
  using Halfedge_index = typename Mesh::Halfedge_index;
  using Point_2 = CGAL::Epick::Point_2;
  const auto start = std::chrono::steady_clock::now();
  Seam_sanitization_report report;
  auto finish = [&](std::string message) {
    report.message = std::move(message);
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
  };

  std::vector<Point_2> corner(mesh.num_halfedges(), Point_2(0., 0.));
  for (auto f : mesh.faces()) {
    if (mesh.degree(f) != 3) return finish("face " + std::to_string(std::size_t(f)) + " is not a triangle");
    for (Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const auto& w = get(uv, h);
      corner[std::size_t(h)] = Point_2(CGAL::to_double(w.x()), CGAL::to_double(w.y()));
      if (!std::isfinite(corner[std::size_t(h)].x()) || !std::isfinite(corner[std::size_t(h)].y()))
        return finish("face " + std::to_string(std::size_t(f)) + " has a non-finite uv");
    }
    const Halfedge_index h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    if (CGAL::orientation(corner[std::size_t(h0)], corner[std::size_t(h1)], corner[std::size_t(h2)]) != CGAL::POSITIVE)
      return finish("uv triangle " + std::to_string(std::size_t(f)) + " is not positive: the map must be valid");
  }
  auto corner_uv = [&](Halfedge_index h) -> const Point_2& { return corner[std::size_t(h)]; };

  // the sensitivity of the map to a perturbation of the size of its seam errors (Fig. 18)
  report.min_height = report.min_angle = std::numeric_limits<double>::infinity();
  for (auto f : mesh.faces()) {
    const Halfedge_index h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    const Point_2 &a = corner_uv(h0), &b = corner_uv(h1), &c = corner_uv(h2);
    const double twice_area = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    const double longest = (std::max)({std::hypot(b.x() - a.x(), b.y() - a.y()), std::hypot(c.x() - b.x(), c.y() - b.y()),
                                       std::hypot(a.x() - c.x(), a.y() - c.y())});
    report.min_height = (std::min)(report.min_height, twice_area / longest);
    double smallest = CGAL_PI, largest = 0.;
    for (Halfedge_index h : {h0, h1, h2}) {
      const Point_2 &p = corner_uv(h), &q = corner_uv(mesh.next(h)), &r = corner_uv(mesh.prev(h));
      const double angle = internal::unsigned_angle(q.x() - p.x(), q.y() - p.y(), r.x() - p.x(), r.y() - p.y());
      smallest = (std::min)(smallest, angle);
      largest = (std::max)(largest, angle);
    }
    report.min_angle = (std::min)(report.min_angle, (std::min)(smallest, CGAL_PI - largest));
  }
  for (auto e : mesh.edges()) {
    if (mesh.is_border(e)) continue;
    const Halfedge_index h = mesh.halfedge(e), o = mesh.opposite(h);
    const Point_2 &a0 = corner_uv(mesh.prev(h)), &b0 = corner_uv(h), &a1 = corner_uv(o), &b1 = corner_uv(mesh.prev(o));
    if (a0 == a1 && b0 == b1) continue;
    ++report.seam_edges;
    const double x0 = b0.x() - a0.x(), y0 = b0.y() - a0.y(), x1 = b1.x() - a1.x(), y1 = b1.y() - a1.y();
    report.max_angle_error =
      (std::max)(report.max_angle_error, internal::distance_to_quarter_turn(internal::signed_angle(x0, y0, x1, y1)));
    report.max_length_error = (std::max)(report.max_length_error, std::abs(std::hypot(x0, y0) - std::hypot(x1, y1)));
  }
  const double infinity = std::numeric_limits<double>::infinity();
  report.r_length = report.max_length_error > 0. ? report.min_height / report.max_length_error : infinity;
  report.r_angle = report.max_angle_error > 0. ? report.min_angle / report.max_angle_error : infinity;

  // the structure rows, without the pins the optimization adds
  const internal::Uv_values values = internal::group_uv_values(mesh, corner_uv);
  std::function<bool(typename Mesh::Edge_index)> is_feature = options.is_feature_edge;
  if (!is_feature) is_feature = feature_edge_predicate(mesh);
  if (!is_feature) is_feature = [](typename Mesh::Edge_index) { return false; };
  const internal::Uv_constraint_rows rows =
    internal::uv_constraint_rows(mesh, corner_uv, values, is_feature, options.alignment_tolerance);
  std::vector<internal::Sparse_row> structure;
  for (const internal::Sparse_row& row : rows.kept)
    if (row.size() > 1) structure.push_back(row);
  const std::size_t n = 2 * values.count;
  std::vector<double> x0(n, 0.);
  for (auto h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    const std::size_t i = values.of_corner[std::size_t(h)];
    x0[2 * i] = corner_uv(h).x();
    x0[2 * i + 1] = corner_uv(h).y();
  }
  const internal::Exact_grid_solution grid = internal::solve_on_exact_grid(structure, x0);
  report.uv_values = values.count;
  report.rows = structure.size();
  report.rank = grid.rank;
  report.dependent_rows = grid.dependent_rows;
  report.feature_rows = rows.feature;
  report.boundary_rows = rows.boundary;
  if (!grid.ok) return finish(grid.message);
  report.grid_exponent = grid.exponent;
  report.max_displacement = grid.max_displacement;
  std::vector<double> x = grid.x;
  const int exponent = grid.exponent;
  for (std::size_t v = 0; v < values.count; ++v) report.moved_values += (x[2 * v] != x0[2 * v] || x[2 * v + 1] != x0[2 * v + 1]);

  auto point = [&](Halfedge_index h) {
    const std::size_t i = values.of_corner[std::size_t(h)];
    return Point_2(x[2 * i], x[2 * i + 1]);
  };
  auto positive = [&](typename Mesh::Face_index f) {
    const Halfedge_index h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    return CGAL::orientation(point(h0), point(h1), point(h2)) == CGAL::POSITIVE;
  };
  std::vector<typename Mesh::Face_index> bad;
  for (auto f : mesh.faces())
    if (!positive(f)) bad.push_back(f);
  report.inverted_before_repair = bad.size();

  // Repair: a vertex with a single uv value whose variables are both free and in no row moves to the
  // mean of its neighbours' values, rounded to the grid, when that makes its faces positive.
  if (!bad.empty()) {
    std::vector<char> in_row(n, 0);
    for (const internal::Sparse_row& row : structure)
      for (const auto& entry : row) in_row[entry.first] = 1;
    for (int pass = 0; pass < options.repair_passes && !bad.empty(); ++pass) {
      for (auto f : bad) {
        for (Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
          const std::size_t i = values.of_corner[std::size_t(h)];
          if (in_row[2 * i] || in_row[2 * i + 1] || mesh.is_border(mesh.target(h))) continue;
          bool single = true;
          double sx = 0., sy = 0.;
          int count = 0;
          for (Halfedge_index k : CGAL::halfedges_around_target(h, mesh)) {
            if (values.of_corner[std::size_t(k)] != i) single = false;
            const Point_2 q = point(mesh.prev(k));
            sx += q.x();
            sy += q.y();
            ++count;
          }
          if (!single || count == 0) continue;
          const double old_x = x[2 * i], old_y = x[2 * i + 1];
          x[2 * i] = std::ldexp(std::round(std::ldexp(sx / count, exponent)), -exponent);
          x[2 * i + 1] = std::ldexp(std::round(std::ldexp(sy / count, exponent)), -exponent);
          bool all = true;
          for (Halfedge_index k : CGAL::halfedges_around_target(h, mesh)) all = all && positive(mesh.face(k));
          if (all) {
            ++report.repaired_vertices;
            report.max_displacement = (std::max)(report.max_displacement, (std::max)(std::abs(x[2 * i] - x0[2 * i]),
                                                                                     std::abs(x[2 * i + 1] - x0[2 * i + 1])));
            break;
          }
          x[2 * i] = old_x;
          x[2 * i + 1] = old_y;
        }
      }
      std::vector<typename Mesh::Face_index> left;
      for (auto f : bad)
        if (!positive(f)) left.push_back(f);
      if (left.size() == bad.size()) break;
      bad.swap(left);
    }
  }
  report.inverted = bad.size();
  for (std::size_t k = 0; k < bad.size() && k < 20; ++k) report.inverted_faces.push_back(std::size_t(bad[k]));

  for (auto h : mesh.halfedges())
    if (!mesh.is_border(h)) put(uv, h, point(h));
  const Exact_seam_check check = check_exact_seams(mesh, uv, is_feature, options.alignment_tolerance);
  if (check.inexact_transitions + check.inexact_sides > 0)
    return finish(std::to_string(check.inexact_transitions) + " seam transitions and " + std::to_string(check.inexact_sides) +
                  " aligned sides are not exact after the sanitization (a bug)");
  if (report.inverted > 0) {
    std::string faces;
    for (std::size_t f : report.inverted_faces) faces += (faces.empty() ? "" : ", ") + std::to_string(f);
    return finish(std::to_string(report.inverted) + " uv triangles are not positive after the exact seams (faces " + faces +
                  (report.inverted > report.inverted_faces.size() ? ", ..." : "") +
                  "): thinner than the perturbation (r_l " + std::to_string(report.r_length) + ", r_alpha " +
                  std::to_string(report.r_angle) + ")");
  }
  report.ok = true;
  return finish("");
}

#ifdef CGAL_PENNER_PARAMETERIZATION_COMPILED
// compiled in CGAL::Penner_parameterization_compiled (internal/compiled_library.h)
extern template Seam_sanitization_report make_seams_exact<internal::compiled::Point, internal::compiled::Uv_map>(const internal::compiled::Mesh&, internal::compiled::Uv_map,
                                                                                   const Seam_sanitization_options<internal::compiled::Point>&);
#endif

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_QUADS_MAKE_SEAMS_EXACT_H
