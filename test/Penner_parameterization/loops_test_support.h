// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Test-only helpers for the loop tests: mesh loading, an independent Z2 homology check, Euclidean
// intrinsic flips on edge lengths (the library's own metric code lives elsewhere), and a small
// double-cover builder.

#ifndef CGAL_PENNER_PARAMETERIZATION_TEST_LOOPS_TEST_SUPPORT_H
#define CGAL_PENNER_PARAMETERIZATION_TEST_LOOPS_TEST_SUPPORT_H

#include <CGAL/Penner_parameterization/intrinsic/Dual_loop_set.h>
#include <CGAL/Penner_parameterization/intrinsic/internal/Halfedge_connectivity.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/config.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace loops_test {

using Connectivity = CGAL::Penner_parameterization::internal::Halfedge_connectivity;
using CGAL::Penner_parameterization::Dual_loop_set;
using CGAL::Penner_parameterization::Dual_segment;

struct Triangle_soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int, 3>> faces;
};

// Reads a CGAL data mesh and drops unreferenced vertices so that Euler characteristics are exact.
inline Triangle_soup load_mesh(const std::string& name)
{
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  const std::string path = CGAL::data_file_path(name);
  if (!CGAL::IO::read_OFF(path, points, polygons)) throw std::runtime_error("cannot read " + path);
  std::vector<int> index(points.size(), -1);
  Triangle_soup soup;
  for (const auto& polygon : polygons) {
    if (polygon.size() != 3) throw std::runtime_error(path + " is not a triangle mesh");
    std::array<int, 3> face{};
    for (int j = 0; j < 3; ++j) {
      int& v = index[polygon[j]];
      if (v < 0) {
        v = static_cast<int>(soup.points.size());
        const Point& p = points[polygon[j]];
        soup.points.push_back({p.x(), p.y(), p.z()});
      }
      face[j] = v;
    }
    soup.faces.push_back(face);
  }
  return soup;
}

inline Connectivity connectivity_of(const Triangle_soup& soup)
{
  return Connectivity(soup.faces, static_cast<int>(soup.points.size()));
}

// Genus of a closed connected surface from its Euler characteristic.
inline int genus_of_connected(const Connectivity& c)
{
  const int chi = c.number_of_vertices() - c.number_of_edges() + c.number_of_faces();
  return (2 - chi) / 2;
}

// ---------------------------------------------------------------------------------------------------
// Independent Z2 homology check.
//
// A dual loop and a primal edge cycle are in general position (the loop crosses edges at interior
// points and avoids vertices), so their Z2 intersection number is the parity of the number of
// crossings of the loop with the cycle's edges. A primal cycle basis is built here by a different
// tree-cotree than the library's (BFS primal tree first, union-find dual cotree second): the edges in
// neither close 2g' cycles that form a basis of H1(S; Z2). The intersection pairing is
// non-degenerate, so a set of dual loops is independent in H1(S; Z2) exactly when its intersection
// matrix with that basis has full row rank; in particular every loop is then non-trivial.

// Z2 chains of a basis of primal cycles, one flag per edge each.
inline std::vector<std::vector<char>> primal_cycle_basis(const Connectivity& c)
{
  const int nv = c.number_of_vertices(), ne = c.number_of_edges(), nf = c.number_of_faces();
  std::vector<int> parent_edge(nv, -1), parent_vertex(nv, -1);
  std::vector<char> seen(nv, 0), in_tree(ne, 0);
  for (int root = 0; root < nv; ++root) {
    if (seen[root] || c.vertex_halfedge(root) < 0) continue;
    std::vector<int> queue{root};
    seen[root] = 1;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int v = queue[q];
      const int h0 = c.vertex_halfedge(v);
      int h = h0;
      do {
        const int w = c.target(h);
        if (!seen[w]) {
          seen[w] = 1;
          parent_edge[w] = Connectivity::edge(h);
          parent_vertex[w] = v;
          in_tree[Connectivity::edge(h)] = 1;
          queue.push_back(w);
        }
        h = c.next_around_source(h);
      } while (h != h0);
    }
  }
  std::vector<int> uf(nf);
  std::iota(uf.begin(), uf.end(), 0);
  auto find = [&](int x) {
    while (uf[x] != x) x = uf[x] = uf[uf[x]];
    return x;
  };
  std::vector<std::vector<char>> cycles;
  std::vector<int> leftover;
  for (int e = 0; e < ne; ++e) {
    if (in_tree[e]) continue;
    const int f = find(c.face(2 * e)), g = find(c.face(2 * e + 1));
    if (f != g) uf[f] = g; else leftover.push_back(e);
  }
  for (int e : leftover) {
    std::vector<char> chain(ne, 0);
    chain[e] ^= 1;
    for (int v : {c.source(2 * e), c.target(2 * e)})
      for (int x = v; parent_edge[x] >= 0; x = parent_vertex[x]) chain[parent_edge[x]] ^= 1;
    cycles.push_back(chain);
  }
  return cycles;
}

// Number of crossings of `loop` with each edge.
// Entry halfedges of the loop circling vertex v counter-clockwise: it enters the face of each outgoing
// halfedge through it and leaves through the previous halfedge, in the ccw order around v.
inline std::vector<int> vertex_loop(const Connectivity& c, int v)
{
  std::vector<int> entries;
  const int h0 = c.vertex_halfedge(v);
  int h = h0;
  do {
    entries.push_back(h);
    h = c.next_around_source(h);
  } while (h != h0);
  return entries;
}

inline std::vector<int> crossings_per_edge(const Connectivity& c, const Dual_loop_set& loops, int loop)
{
  std::vector<int> count(c.number_of_edges(), 0);
  loops.for_each_segment(loop, [&](const Dual_segment& s) { ++count[Connectivity::edge(s.halfedge_in)]; });
  return count;
}

inline int z2_rank(std::vector<std::vector<char>> rows)
{
  int rank = 0;
  const std::size_t columns = rows.empty() ? 0 : rows[0].size();
  for (std::size_t col = 0; col < columns && rank < static_cast<int>(rows.size()); ++col) {
    int pivot = -1;
    for (int r = rank; r < static_cast<int>(rows.size()); ++r)
      if (rows[r][col]) { pivot = r; break; }
    if (pivot < 0) continue;
    std::swap(rows[pivot], rows[rank]);
    for (int r = 0; r < static_cast<int>(rows.size()); ++r)
      if (r != rank && rows[r][col])
        for (std::size_t k = 0; k < columns; ++k) rows[r][k] ^= rows[rank][k];
    ++rank;
  }
  return rank;
}

// Z2 rank of the intersection matrix of the given loops of `loops` with a primal cycle basis.
inline int z2_homology_rank(const Connectivity& c, const Dual_loop_set& loops, const std::vector<int>& which,
                            int* dimension = nullptr)
{
  const std::vector<std::vector<char>> cycles = primal_cycle_basis(c);
  if (dimension) *dimension = static_cast<int>(cycles.size());
  std::vector<std::vector<char>> matrix;
  for (int l : which) {
    const std::vector<int> crossings = crossings_per_edge(c, loops, l);
    std::vector<char> row(cycles.size(), 0);
    for (std::size_t j = 0; j < cycles.size(); ++j) {
      int parity = 0;
      for (int e = 0; e < c.number_of_edges(); ++e)
        if (cycles[j][e]) parity ^= (crossings[e] & 1);
      row[j] = static_cast<char>(parity);
    }
    matrix.push_back(row);
  }
  return z2_rank(matrix);
}

// ---------------------------------------------------------------------------------------------------
// Euclidean intrinsic metric on edge lengths (test-only; one length per edge).

inline std::vector<double> edge_lengths(const Connectivity& c, const Triangle_soup& soup)
{
  std::vector<double> lengths(c.number_of_edges());
  for (int e = 0; e < c.number_of_edges(); ++e) {
    const auto& p = soup.points[c.source(2 * e)];
    const auto& q = soup.points[c.target(2 * e)];
    lengths[e] = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
  }
  return lengths;
}

// Angle opposite side a in a triangle with sides a, b, c (half-angle formula, stable for thin triangles).
inline double corner_angle(double a, double b, double c)
{
  const double s = 0.5 * (a + b + c);
  const double num = std::max(0., (s - b) * (s - c));
  const double den = std::max(0., s * (s - a));
  return 2. * std::atan2(std::sqrt(num), std::sqrt(den));
}

// Per-halfedge corner angles: index h holds the angle at target(next(h)), opposite h.
inline std::vector<double> corner_angles(const Connectivity& c, const std::vector<double>& lengths)
{
  std::vector<double> angles(c.number_of_halfedges());
  for (int h = 0; h < c.number_of_halfedges(); ++h) {
    const int a = c.next(h), b = c.next(a);
    angles[h] = corner_angle(lengths[Connectivity::edge(h)], lengths[Connectivity::edge(a)], lengths[Connectivity::edge(b)]);
  }
  return angles;
}

// Multiplies every length by a random factor in [1 - amplitude, 1 + amplitude], keeping a factor only
// if every triangle stays strictly valid; gives a generic flat metric with cones at all vertices.
inline void perturb_lengths(const Connectivity& c, std::vector<double>& lengths, double amplitude, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  auto valid_face = [&](int h) {
    const double a = lengths[Connectivity::edge(h)], b = lengths[Connectivity::edge(c.next(h))],
                 d = lengths[Connectivity::edge(c.prev(h))];
    return a < b + d - 1e-3 * (a + b + d) && b < a + d - 1e-3 * (a + b + d) && d < a + b - 1e-3 * (a + b + d);
  };
  for (int e = 0; e < c.number_of_edges(); ++e) {
    const double old = lengths[e];
    lengths[e] = old * (1. + u(rng));
    if (!valid_face(2 * e) || !valid_face(2 * e + 1)) lengths[e] = old;
  }
}

// Euclidean flip of edge(h) if the quad is convex with margin and the new triangles are not too thin:
// the new diagonal length follows from the law of cosines at the vertex i = source(h). Updates the
// loops first (before the connectivity), as the library requires. Returns whether it flipped.
inline bool euclidean_flip(Connectivity& c, std::vector<double>& lengths, Dual_loop_set* loops, int h,
                           double min_angle = 1e-2)
{
  const int o = Connectivity::opposite(h);
  if (c.face(h) == c.face(o)) return false;
  const int a = c.next(h), b = c.next(a), cc = c.next(o), d = c.next(cc);
  auto len = [&](int x) { return lengths[Connectivity::edge(x)]; };
  // quad angle at i (source of h): corners opposite a (in face of h) and opposite d (in face of o)
  const double angle_i = corner_angle(len(a), len(b), len(h)) + corner_angle(len(d), len(o), len(cc));
  const double angle_j = corner_angle(len(b), len(h), len(a)) + corner_angle(len(cc), len(d), len(o));
  if (angle_i > M_PI - min_angle || angle_j > M_PI - min_angle) return false;
  const double lb = len(b), lc = len(cc);
  const double diagonal = std::sqrt(std::max(0., lb * lb + lc * lc - 2. * lb * lc * std::cos(angle_i)));
  // new faces (h, b, cc) and (o, d, a)
  for (const std::array<double, 3>& t : {std::array<double, 3>{diagonal, lb, lc}, std::array<double, 3>{diagonal, len(d), len(a)}})
    for (int k = 0; k < 3; ++k)
      if (corner_angle(t[k], t[(k + 1) % 3], t[(k + 2) % 3]) < min_angle) return false;
  if (loops) loops->update_before_flip_ccw(c, h);
  c.flip_ccw(h);
  lengths[Connectivity::edge(h)] = diagonal;
  return true;
}

// ---------------------------------------------------------------------------------------------------
// Double cover of a mesh with boundary, built here because the library's construction belongs to
// another part of the package: the original faces form sheet 0, their reversed copies sheet 1, interior
// vertices are duplicated and boundary vertices shared, and R maps a halfedge u->v of a sheet-0 face to
// the halfedge R(v)->R(u) of its mirror face.
struct Double_cover
{
  Connectivity connectivity;
  std::vector<int> reflection;  // per halfedge
  std::vector<int> face_sheet;  // per face
  std::vector<std::array<double, 3>> points;  // per vertex of the double
};

inline Double_cover build_double_cover(const std::vector<std::array<int, 3>>& faces,
                                       const std::vector<std::array<double, 3>>& points)
{
  const int nv = static_cast<int>(points.size());
  // boundary vertices: endpoints of directed edges without twin
  std::map<std::pair<int, int>, int> directed;
  for (const auto& f : faces)
    for (int j = 0; j < 3; ++j) directed[{f[j], f[(j + 1) % 3]}] = 1;
  std::vector<char> on_boundary(nv, 0);
  for (const auto& entry : directed)
    if (!directed.count({entry.first.second, entry.first.first})) on_boundary[entry.first.first] = on_boundary[entry.first.second] = 1;
  std::vector<int> mirror(nv);
  int next_vertex = nv;
  for (int v = 0; v < nv; ++v) mirror[v] = on_boundary[v] ? v : next_vertex++;
  std::vector<std::array<int, 3>> all = faces;
  for (const auto& f : faces) all.push_back({mirror[f[0]], mirror[f[2]], mirror[f[1]]});
  Double_cover cover;
  cover.connectivity = Connectivity(all, next_vertex);
  cover.points.resize(next_vertex);
  for (int v = 0; v < nv; ++v) cover.points[v] = cover.points[mirror[v]] = points[v];
  const int nf = static_cast<int>(faces.size());
  cover.face_sheet.assign(2 * nf, 0);
  for (int f = nf; f < 2 * nf; ++f) cover.face_sheet[f] = 1;
  const Connectivity& c = cover.connectivity;
  cover.reflection.assign(c.number_of_halfedges(), -1);
  for (int f = 0; f < nf; ++f) {
    const int h0 = c.face_halfedge(f), m0 = c.face_halfedge(f + nf);
    for (int h = h0, k = 0; k < 3; h = c.next(h), ++k)
      for (int m = m0, l = 0; l < 3; m = c.next(m), ++l)
        if (c.source(m) == mirror[c.target(h)] && c.target(m) == mirror[c.source(h)]) {
          cover.reflection[h] = m;
          cover.reflection[m] = h;
        }
  }
  return cover;
}

} // namespace loops_test

#endif // CGAL_PENNER_PARAMETERIZATION_TEST_LOOPS_TEST_SUPPORT_H
