// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTRINSIC_SYMMETRY_LINE_PATHS_H
#define CGAL_PENNER_PARAMETERIZATION_INTRINSIC_SYMMETRY_LINE_PATHS_H

#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationIntrinsic
/// The segment of the symmetry line Sigma between two consecutive Sigma vertices of a double cover,
/// in the current (flipped) connectivity of a `Penner_triangulation` (paper section 6, "boundary length
/// constraints", Figure 6): either the Sigma edge itself, or the strip t0, q1, ..., q(n-1), t1 of faces
/// crossing Sigma between the two vertices, triangles at both ends and symmetric isosceles trapezoids
/// in between.
///
/// Sides are the halfedges along the strip on the second sheet (the first-sheet sides are their
/// mirrors, of the same length); transverse edges are the edges crossing Sigma, between two
/// consecutive segments. Segment 0 is t0 (side 0, transverse 0), segment m in 1..n-1 the trapezoid
/// (side m, transverses m-1 and m), segment n the triangle t1 (side n, transverse n-1).
struct Symmetry_line_path
{
  enum class Status
  {
    ok,                 ///< traced, every segment of positive length
    degenerate_segment, ///< a segment has length zero (eq. 13 or 14 gives a non-positive square)
    broken              ///< the strip could not be traced (wrong types, wrong end vertex, too long)
  };
  Status status = Status::broken;
  int start_vertex = -1;
  int end_vertex = -1;
  /// the Sigma halfedge from the start to the end vertex when the edge still exists (then `sides`
  /// holds it alone and `transverse` is empty)
  int sigma_halfedge = -1;
  std::vector<int> sides;          ///< halfedges, one per segment
  std::vector<int> transverse;     ///< halfedges of the crossing edges, one fewer than the sides
  std::vector<double> segment_lengths;
  double length = 0.;              ///< eq. (15)
  std::string problem;             ///< what went wrong when the status is not ok

  bool is_edge() const { return sigma_halfedge >= 0; }
  std::size_t number_of_segments() const { return sides.size(); }
};

/// \ingroup PkgPennerParameterizationIntrinsic
/// returns a short description of `status`.
inline const char* to_string(Symmetry_line_path::Status status)
{
  switch (status) {
  case Symmetry_line_path::Status::ok: return "ok";
  case Symmetry_line_path::Status::degenerate_segment: return "degenerate_segment";
  case Symmetry_line_path::Status::broken: return "broken";
  }
  return "unknown";
}

/// \ingroup PkgPennerParameterizationIntrinsic
/// traces, in the current connectivity of the double cover `t`, the Sigma segment leaving the Sigma
/// vertex `start` in the direction of the Sigma halfedge `start -> end` of the *initial* connectivity
/// (the cut-mesh boundary edge whose sheet-one face lies on its left), and computes its length by
/// eqs. (13)-(15) from the current coordinates. The path is traced afresh every time: Sigma vertices
/// never move under symmetric flips, so the start vertex and the direction determine it.
///
/// The path begins with the Sigma edge from `start` to `end`, or with a triangle t0 entered by its side
/// (a second-sheet halfedge leaving `start`) whose next halfedge crosses Sigma; every such candidate
/// strip is walked and the one ending at `end` is kept. An edge crossing Sigma joins a vertex to its
/// mirror, which is the vertex itself when it lies on Sigma: a loop across a thin region from another
/// Sigma curve (trapezoid sides are then that curve's Sigma edges), or from the previous Sigma vertex of
/// this curve, around a start vertex of valence one (t0 is then self-folded, its side the previous
/// Sigma edge). The length formulas hold as they are in all these cases.
inline Symmetry_line_path trace_symmetry_line_path(const Penner_triangulation& t, int start, int end)
{
  using C = internal::Halfedge_connectivity;
  const C& c = t.connectivity();
  Symmetry_line_path path;
  path.start_vertex = start;
  path.end_vertex = end;
  auto fail = [&](const std::string& why) {
    path.status = Symmetry_line_path::Status::broken;
    path.problem = why;
    return path;
  };
  auto type = [&](int h) { return t.halfedge_type(h); };
  auto length = [&](int h) { return std::exp(0.5 * t.lambda(C::edge(h))); };
  if (!t.is_symmetry_line_vertex(start) || !t.is_symmetry_line_vertex(end))
    return fail("the path ends are not symmetry-line vertices");

  // The outgoing halfedges of `start` that can begin the path: the Sigma edge to `end`, or the side
  // of a triangle t0 whose next halfedge crosses Sigma. The side is usually an edge of the second
  // sheet, but it is the Sigma edge from the previous Sigma vertex when that vertex is the apex of a
  // loop crossing Sigma (a start vertex of valence one inside a self-folded t0); and a crossing loop
  // from this Sigma curve across another one also follows such a Sigma halfedge. So every candidate
  // strip is walked, and the one that ends at `end` is the path.
  const int first = c.vertex_halfedge(start);
  std::vector<int> candidates;
  int h = first;
  std::size_t guard = 0;
  const std::size_t max_valence = static_cast<std::size_t>(c.number_of_halfedges());
  do {
    if (type(h) == first_sheet && type(C::opposite(h)) == second_sheet && c.target(h) == end) {
      path.sigma_halfedge = h;
      path.sides.push_back(h);
      path.segment_lengths.push_back(length(h));
      path.length = path.segment_lengths.back();
      path.status = Symmetry_line_path::Status::ok;
      return path;
    }
    if (type(h) == second_sheet && type(c.next(h)) == crossing_symmetry) candidates.push_back(h);
    h = c.next_around_source(h);
    if (++guard > max_valence) return fail("the star of the start vertex is not closed");
  } while (h != first);
  if (candidates.empty()) return fail("no symmetry-line crossing at the start vertex");

  const std::size_t max_segments = static_cast<std::size_t>(t.number_of_faces()) + 2;
  std::string problem;
  bool found = false;
  for (const int begin : candidates) {
    path.sides.assign(1, begin);
    path.transverse.assign(1, c.next(begin));
    problem.clear();
    // strip walk: across each transverse edge a trapezoid or the final triangle
    for (;;) {
      if (path.sides.size() > max_segments) { problem = "the strip does not end"; break; }
      const int entry = C::opposite(path.transverse.back());
      const int a = c.next(entry), b = c.next(a);
      const int diagonal = type(a) == virtual_diagonal ? a : type(b) == virtual_diagonal ? b : -1;
      if (diagonal < 0) {
        // the triangle t1: its apex is the end vertex, its side the second-sheet halfedge
        const int apex = c.target(a);
        if (apex != end) {
          problem = "the strip ends at vertex " + std::to_string(apex) + " instead of " + std::to_string(end);
          break;
        }
        const int side = type(a) == second_sheet ? a : type(b) == second_sheet ? b : -1;
        if (side < 0) { problem = "the last triangle has no second-sheet side"; break; }
        path.sides.push_back(side);
        break;
      }
      // a trapezoid: this face and the one across the virtual diagonal
      const int o = C::opposite(diagonal);
      const int others[3] = {c.next(entry) == diagonal ? c.prev(entry) : c.next(entry), c.next(o), c.prev(o)};
      int exit = -1, side = -1;
      for (const int g : others) {
        if (type(g) == crossing_symmetry && C::edge(g) != C::edge(entry)) exit = g;
        else if (type(g) == second_sheet) side = g;
      }
      if (exit < 0 || side < 0) { problem = "a face across Sigma is neither a triangle t nor a trapezoid"; break; }
      path.sides.push_back(side);
      path.transverse.push_back(exit);
    }
    if (problem.empty()) { found = true; break; }
  }
  if (!found) {
    path.sides.clear();
    path.transverse.clear();
    return fail(problem);
  }

  // eqs. (13) and (14)
  const std::size_t n = path.sides.size() - 1;
  path.segment_lengths.resize(n + 1);
  path.status = Symmetry_line_path::Status::ok;
  for (std::size_t m = 0; m <= n; ++m) {
    const double s = length(path.sides[m]);
    double half_difference;
    if (m == 0) half_difference = 0.5 * length(path.transverse[0]);
    else if (m == n) half_difference = 0.5 * length(path.transverse[n - 1]);
    else half_difference = 0.5 * (length(path.transverse[m]) - length(path.transverse[m - 1]));
    const double square = s * s - half_difference * half_difference;
    if (!(square > 0.)) {
      path.status = Symmetry_line_path::Status::degenerate_segment;
      path.problem = "segment " + std::to_string(m) + " of the Sigma path has length zero";
      path.segment_lengths[m] = 0.;
      continue;
    }
    path.segment_lengths[m] = std::sqrt(square);
  }
  path.length = 0.;
  for (double l : path.segment_lengths) path.length += l;
  return path;
}

/// \ingroup PkgPennerParameterizationIntrinsic
/// the gradient of 2 ln l(path) with respect to the *current* edge coordinates (paper appendix A), as
/// (edge, derivative) terms; an edge may appear more than once, the terms then add up. With
/// dl/dlambda = l/2 for every edge length l:
/// - the Sigma edge itself: 1 on its edge;
/// - a triangle segment l_t = sqrt(s^2 - p^2/4): s^2/(2 l_t) on the side, -p^2/(8 l_t) on the transverse;
/// - a trapezoid l_q = sqrt(s^2 - (p_m - p_{m-1})^2/4): s^2/(2 l_q) on the side,
///   -p_a (p_a - p_b)/(8 l_q) on each transverse a (b the other);
/// - everything times 2 / l(path).
/// \pre `path.status == Symmetry_line_path::Status::ok`
inline void symmetry_line_path_gradient(const Penner_triangulation& t, const Symmetry_line_path& path,
                                        std::vector<std::pair<int, double>>& terms)
{
  using C = internal::Halfedge_connectivity;
  CGAL_precondition(path.status == Symmetry_line_path::Status::ok);
  terms.clear();
  if (path.is_edge()) {
    terms.emplace_back(C::edge(path.sigma_halfedge), 1.);
    return;
  }
  auto length = [&](int h) { return std::exp(0.5 * t.lambda(C::edge(h))); };
  const std::size_t n = path.sides.size() - 1;
  const double factor = 2. / path.length;
  for (std::size_t m = 0; m <= n; ++m) {
    const double l = path.segment_lengths[m];
    const double s = length(path.sides[m]);
    terms.emplace_back(C::edge(path.sides[m]), factor * s * s / (2. * l));
    if (m == 0 || m == n) {
      const int p = path.transverse[m == 0 ? 0 : n - 1];
      const double lp = length(p);
      terms.emplace_back(C::edge(p), -factor * lp * lp / (8. * l));
    } else {
      const int pa = path.transverse[m - 1], pb = path.transverse[m];
      const double la = length(pa), lb = length(pb);
      terms.emplace_back(C::edge(pa), -factor * la * (la - lb) / (8. * l));
      terms.emplace_back(C::edge(pb), -factor * lb * (lb - la) / (8. * l));
    }
  }
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTRINSIC_SYMMETRY_LINE_PATHS_H
