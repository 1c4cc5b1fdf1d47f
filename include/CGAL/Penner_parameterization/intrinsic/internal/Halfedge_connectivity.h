// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTRINSIC_INTERNAL_HALFEDGE_CONNECTIVITY_H
#define CGAL_PENNER_PARAMETERIZATION_INTRINSIC_INTERNAL_HALFEDGE_CONNECTIVITY_H

#include <array>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

/// Compact halfedge connectivity of a closed triangulated surface, the common base of the intrinsic
/// triangulation (Penner coordinates, symmetric double cover) and of the dual loops.
///
/// Conventions, which every intrinsic-stage algorithm relies on:
/// - halfedges come in pairs: `opposite(h) == h ^ 1`, so `edge(h) == h / 2` and the halfedges of edge
///   `e` are `2e` and `2e+1`; ids never change under flips;
/// - `next` runs counter-clockwise inside a face; `target(h)` is the head of `h`;
/// - `flip_ccw(h)` rotates the edge of `h` counter-clockwise inside its quad and keeps both halfedge ids:
///   with face `(h, a, b)`, `a = next(h)`, `b = next(a)`, and face `(o, c, d)`, `o = opposite(h)`,
///   `c = next(o)`, `d = next(c)`, the faces become `(h, b, c)` and `(o, d, a)`, `h` then runs from
///   `target(c)` to `target(a)`; the face ids of `h` and `o` are kept.
///   Three ccw flips of the same halfedge give the clockwise flip (the same new edge, labels rotated back).
class Halfedge_connectivity
{
public:
  using Index = int;
  static constexpr Index null = -1;

  Halfedge_connectivity() = default;

  /// builds the connectivity of a closed, oriented, manifold triangle mesh given as a face list;
  /// halfedge `next` orbits follow the face orientation. Throws `std::invalid_argument` on a boundary
  /// or non-manifold edge.
  explicit Halfedge_connectivity(const std::vector<std::array<Index, 3>>& faces, Index number_of_vertices)
  {
    const std::size_t nf = faces.size();
    m_face_halfedge.assign(nf, null);
    m_vertex_halfedge.assign(static_cast<std::size_t>(number_of_vertices), null);

    // Directed edge (from, to) -> halfedge id; an edge gets ids 2e, 2e+1 when first seen.
    std::map<std::pair<Index, Index>, Index> directed;
    Index next_edge = 0;
    std::vector<std::array<Index, 3>> face_halfedges(nf);
    for (std::size_t f = 0; f < nf; ++f) {
      for (int j = 0; j < 3; ++j) {
        const Index from = faces[f][j], to = faces[f][(j + 1) % 3];
        if (from < 0 || to < 0 || from >= number_of_vertices || to >= number_of_vertices || from == to)
          throw std::invalid_argument("Halfedge_connectivity: invalid face " + std::to_string(f));
        if (directed.count({from, to}))
          throw std::invalid_argument("Halfedge_connectivity: non-manifold or inconsistently oriented edge (" +
                                      std::to_string(from) + ", " + std::to_string(to) + ")");
        auto twin = directed.find({to, from});
        Index h;
        if (twin != directed.end()) {
          h = twin->second ^ 1;
        } else {
          h = 2 * next_edge++;
        }
        directed[{from, to}] = h;
        face_halfedges[f][j] = h;
      }
    }
    const std::size_t nh = 2 * static_cast<std::size_t>(next_edge);
    if (nh != 3 * nf)
      throw std::invalid_argument("Halfedge_connectivity: the mesh is not closed");
    for (const auto& entry : directed)
      if (!directed.count({entry.first.second, entry.first.first}))
        throw std::invalid_argument("Halfedge_connectivity: boundary edge (" + std::to_string(entry.first.first) +
                                    ", " + std::to_string(entry.first.second) + ")");
    m_next.assign(nh, null);
    m_target.assign(nh, null);
    m_face.assign(nh, null);
    for (std::size_t f = 0; f < nf; ++f) {
      for (int j = 0; j < 3; ++j) {
        const Index h = face_halfedges[f][j];
        m_next[h] = face_halfedges[f][(j + 1) % 3];
        m_target[h] = faces[f][(j + 1) % 3];
        m_face[h] = static_cast<Index>(f);
        m_vertex_halfedge[faces[f][j]] = h;
      }
      m_face_halfedge[f] = face_halfedges[f][0];
    }
  }

  /// builds from raw arrays (used by the double cover construction); `next`, `target`, `face` are per
  /// halfedge with the pairing `opposite(h) == h ^ 1`.
  Halfedge_connectivity(std::vector<Index> next, std::vector<Index> target, std::vector<Index> face,
                        Index number_of_faces, Index number_of_vertices)
    : m_next(std::move(next)), m_target(std::move(target)), m_face(std::move(face))
  {
    m_face_halfedge.assign(static_cast<std::size_t>(number_of_faces), null);
    m_vertex_halfedge.assign(static_cast<std::size_t>(number_of_vertices), null);
    for (Index h = 0; h < number_of_halfedges(); ++h) {
      m_face_halfedge[m_face[h]] = h;
      m_vertex_halfedge[source(h)] = h;
    }
  }

  Index number_of_halfedges() const { return static_cast<Index>(m_next.size()); }
  Index number_of_edges() const { return number_of_halfedges() / 2; }
  Index number_of_faces() const { return static_cast<Index>(m_face_halfedge.size()); }
  Index number_of_vertices() const { return static_cast<Index>(m_vertex_halfedge.size()); }

  static Index opposite(Index h) { return h ^ 1; }
  static Index edge(Index h) { return h >> 1; }
  static Index halfedge(Index e, int side = 0) { return 2 * e + side; }
  Index next(Index h) const { return m_next[h]; }
  Index prev(Index h) const { return m_next[m_next[h]]; }
  Index target(Index h) const { return m_target[h]; }
  Index source(Index h) const { return m_target[opposite(h)]; }
  Index face(Index h) const { return m_face[h]; }
  /// a halfedge of face `f`
  Index face_halfedge(Index f) const { return m_face_halfedge[f]; }
  /// a halfedge whose source is `v`
  Index vertex_halfedge(Index v) const { return m_vertex_halfedge[v]; }
  /// next outgoing halfedge counter-clockwise around `source(h)`
  Index next_around_source(Index h) const { return opposite(prev(h)); }

  /// counter-clockwise flip of `edge(h)`, keeping halfedge and face ids (see the class comment).
  /// Returns false, and changes nothing, when both faces of the edge are the same face.
  bool flip_ccw(Index h)
  {
    const Index o = opposite(h);
    const Index a = m_next[h], b = m_next[a];
    const Index c = m_next[o], d = m_next[c];
    const Index f0 = m_face[h], f1 = m_face[o];
    if (f0 == f1) return false;
    const Index i = m_target[o], j = m_target[h];
    // new faces (h, b, c) and (o, d, a)
    m_next[h] = b; m_next[b] = c; m_next[c] = h;
    m_next[o] = d; m_next[d] = a; m_next[a] = o;
    m_face[b] = f0; m_face[c] = f0;
    m_face[d] = f1; m_face[a] = f1;
    m_target[h] = m_target[a];
    m_target[o] = m_target[c];
    m_face_halfedge[f0] = h;
    m_face_halfedge[f1] = o;
    // Before the flip h ran i -> j; i still leaves through c (i -> m) and j through a (j -> k).
    if (m_vertex_halfedge[i] == h) m_vertex_halfedge[i] = c;
    if (m_vertex_halfedge[j] == o) m_vertex_halfedge[j] = a;
    return true;
  }

  /// clockwise flip: the inverse of `flip_ccw(h)`.
  bool flip_cw(Index h)
  {
    return flip_ccw(h) && flip_ccw(h) && flip_ccw(h);
  }

  /// checks every structural invariant (self-loops and multi-edges are legal in intrinsic triangulations); returns an empty string when valid, else the first problem.
  std::string check_validity() const
  {
    const Index nh = number_of_halfedges();
    if (nh % 2 != 0) return "odd number of halfedges";
    for (Index h = 0; h < nh; ++h) {
      if (m_next[h] < 0 || m_next[h] >= nh) return "next out of range at " + std::to_string(h);
      if (m_next[m_next[m_next[h]]] != h) return "face of halfedge " + std::to_string(h) + " is not a triangle";
      if (m_face[m_next[h]] != m_face[h]) return "next leaves the face at " + std::to_string(h);
      if (source(m_next[h]) != m_target[h]) return "next does not start at target at " + std::to_string(h);
    }
    for (Index f = 0; f < number_of_faces(); ++f)
      if (m_face[m_face_halfedge[f]] != f) return "stale face halfedge at face " + std::to_string(f);
    for (Index v = 0; v < number_of_vertices(); ++v)
      if (m_vertex_halfedge[v] != null && source(m_vertex_halfedge[v]) != v)
        return "stale vertex halfedge at vertex " + std::to_string(v);
    return std::string();
  }

private:
  std::vector<Index> m_next, m_target, m_face, m_face_halfedge, m_vertex_halfedge;
};

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTRINSIC_INTERNAL_HALFEDGE_CONNECTIVITY_H
