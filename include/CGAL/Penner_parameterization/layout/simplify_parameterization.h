// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_LAYOUT_SIMPLIFY_PARAMETERIZATION_H
#define CGAL_PENNER_PARAMETERIZATION_LAYOUT_SIMPLIFY_PARAMETERIZATION_H

#include <CGAL/Penner_parameterization/internal/compiled_library.h>
#include <CGAL/Penner_parameterization/layout/refined_mesh_property_maps.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationLayout
/// Options of `simplify_parameterization()`.
struct Simplification_options
{
  /// the most passes over the inserted vertices; a pass that removes nothing ends the loop earlier.
  std::size_t max_passes = 100;
  /// keep the inserted vertices that lie on input feature edges (`e:is_feature`).
  bool keep_feature_vertices = false;
  /// relative tolerance (to the largest uv edge length around the vertex) under which two corner uv
  /// values of a vertex in adjacent faces count as the same chart. Real seams differ by far more.
  double uv_tolerance = 1e-10;
  /// a vertex on a seam is removed only if the seam transitions of its two input-edge pieces agree
  /// to this tolerance (see the comment of `internal::Parameterization_simplifier::try_collapse`).
  double seam_tolerance = 1e-9;
  /// compact the mesh at the end (`Surface_mesh::collect_garbage()`), as the other stages expect.
  bool collect_garbage = true;
};

/// \ingroup PkgPennerParameterizationLayout
/// What `simplify_parameterization()` did.
struct Simplification_report
{
  /// inserted vertices (`v:penner_input_vertex == no_index`) before and after the simplification.
  std::size_t inserted_before = 0, removed = 0, inserted_after = 0;
  /// passes run; the last one removed nothing, unless `Simplification_options::max_passes` was reached.
  std::size_t passes = 0;
  /// `Simplification_options::max_passes` passes ran and the last one still removed vertices: more
  /// could go (the map is valid either way, every pass keeps it seamless and aligned)
  bool reached_pass_limit = false;
};

namespace internal {

// Why the result stays seamless and feature-aligned.
//
// A vertex is removed by collapsing it along its own input edge into one of its two neighbours on
// that edge, so every vertex that remains keeps its 3D position and, in every face, its uv in the
// chart of that face: the corners of the faces that lose v get the uv of the neighbour w *in the
// same chart* (taken from the face of the same half-fan that contains the edge (v,w)), every other
// corner value is copied unchanged. Hence:
//  - a seam edge that survives has the same uv on both sides as before, and so the same transition
//    (rotation by k·π/2 plus translation);
//  - the two pieces (w,v), (v,w') of a seam input edge merge into (w,w'); the merge is accepted only if
//    the transitions of the two pieces are the same map (checked below), so the merged edge has that
//    transition too. For a flat inserted vertex of a seamless map this always holds;
//  - the edges (x,v) and (x,w) of a removed triangle merge into the old (x,w), whose two sides keep
//    their uv (the side of v's fan is in the chart of the removed triangle, checked continuous);
//  - points of a feature edge stay on that input edge, so they stay collinear in 3D, and their uv,
//    which are unchanged, stay on the iso-line.
// Orientations are tested with exact predicates (Epick) on the double uv values that are written.
template <typename P>
class Parameterization_simplifier
{
public:
  using Mesh = CGAL::Surface_mesh<P>;
  using Vertex = typename Mesh::Vertex_index;
  using Halfedge = typename Mesh::Halfedge_index;
  using Edge = typename Mesh::Edge_index;
  using Face = typename Mesh::Face_index;
  using Uv = CGAL::Epick::Point_2;
  using Point_3 = CGAL::Epick::Point_3;

  Parameterization_simplifier(Mesh& mesh, const Simplification_options& options)
    : m_mesh(mesh), m_options(options)
  {
    bool found = false;
    m_uv = require<Halfedge, Uv>(Refined_mesh_property_names::uv);
    m_input_vertex = require<Vertex, std::size_t>(Refined_mesh_property_names::input_vertex);
    m_input_edge = require<Edge, std::size_t>(Refined_mesh_property_names::input_edge);
    m_input_face = require<Face, std::size_t>(Refined_mesh_property_names::input_face);
    m_feature = internal::find_refined_mesh_property<Edge, bool>(mesh, Refined_mesh_property_names::feature, found);
    m_has_feature = found;
  }

  bool is_inserted(Vertex v) const { return m_input_vertex[v] == Refined_mesh_property_names::no_index; }

  /// removes the inserted vertex `v` if one of its two collapses along its input edge is valid.
  bool try_remove(Vertex v)
  {
    if (!is_inserted(v) || m_mesh.is_isolated(v)) return false;
    // The two outgoing halfedges along v's input edge.
    std::vector<Halfedge> along;
    for (Halfedge h : CGAL::halfedges_around_target(m_mesh.halfedge(v), m_mesh)) {
      const Halfedge out = m_mesh.opposite(h);
      if (m_input_edge[m_mesh.edge(out)] != Refined_mesh_property_names::no_index) along.push_back(out);
    }
    if (along.size() != 2) return false;
    const Edge e0 = m_mesh.edge(along[0]), e1 = m_mesh.edge(along[1]);
    if (m_input_edge[e0] != m_input_edge[e1]) return false;
    if (m_options.keep_feature_vertices && m_has_feature && (m_feature[e0] || m_feature[e1])) return false;
    return try_collapse(v, along[0], along[1]) || try_collapse(v, along[1], along[0]);
  }

private:
  struct Corner
  {
    Vertex vertex;
    Uv uv;
  };
  struct Face_record
  {
    std::size_t input_face;
    std::array<Corner, 3> corners; // counter-clockwise
  };
  using Face_key = std::array<std::size_t, 3>;
  struct Edge_record
  {
    std::size_t input_edge;
    bool feature;
  };

  template <typename Key, typename Value>
  typename Mesh::template Property_map<Key, Value> require(const char* name)
  {
    bool found = false;
    auto map = internal::find_refined_mesh_property<Key, Value>(m_mesh, name, found);
    if (!found)
      throw std::invalid_argument(std::string("simplify_parameterization: the refined mesh has no property '") +
                                  name + "'");
    return map;
  }

  static Point_3 to_epick(const P& p)
  {
    return Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }

  // The key of a face: its vertices in counter-clockwise order, rotated so that the smallest comes
  // first. It names the face independently of the halfedge and face ids, which the collapse reuses.
  static Face_key key_of(Vertex a, Vertex b, Vertex c)
  {
    Face_key k = {std::size_t(a), std::size_t(b), std::size_t(c)};
    std::rotate(k.begin(), std::min_element(k.begin(), k.end()), k.end());
    return k;
  }

  // The outgoing halfedges of v, counter-clockwise, from `start` (included) to `stop` (excluded),
  // that have a face. Returns false if the walk does not reach `stop` or meets the border other than
  // at `start`; a border `start` must be followed by `stop` directly (v on the mesh boundary, the
  // outer half-fan is empty).
  bool half_fan(Halfedge start, Halfedge stop, std::vector<Halfedge>& fan) const
  {
    fan.clear();
    Halfedge out = start;
    const std::size_t cap = m_mesh.degree(m_mesh.source(start)) + 1;
    for (std::size_t steps = 0; out != stop; ++steps) {
      if (steps > cap) return false;
      if (m_mesh.is_border(out)) {
        if (out != start) return false;
      } else
        fan.push_back(out);
      out = m_mesh.opposite(m_mesh.prev(out));
    }
    return !(m_mesh.is_border(start) && !fan.empty());
  }

  // Within one half-fan the uv must be one chart: across each edge (v,u) between consecutive faces,
  // both v and u have the same uv on the two sides.
  bool is_one_chart(const std::vector<Halfedge>& fan, double tolerance) const
  {
    for (std::size_t i = 0; i + 1 < fan.size(); ++i) {
      const Halfedge a = fan[i], b = fan[i + 1];
      // a: v->u_i, next(a): u_i->u_{i+1}, prev(a): u_{i+1}->v; b: v->u_{i+1}.
      if (!close(m_uv[m_mesh.prev(a)], m_uv[m_mesh.prev(b)], tolerance)) return false;
      if (!close(m_uv[m_mesh.next(a)], m_uv[b], tolerance)) return false;
    }
    return true;
  }

  static bool close(const Uv& a, const Uv& b, double tolerance)
  {
    return std::abs(a.x() - b.x()) <= tolerance && std::abs(a.y() - b.y()) <= tolerance;
  }

  static std::complex<double> to_complex(const Uv& a, const Uv& b) { return {b.x() - a.x(), b.y() - a.y()}; }

  // Tests that every face of `fan` except the one at `skip` (the removed triangle) stays positive in
  // uv and non-degenerate in 3D when v's corner moves to w with uv `uv_w`; records the new faces.
  bool check_and_record(const std::vector<Halfedge>& fan, std::size_t skip, Vertex w, const Uv& uv_w,
                        std::map<Face_key, Face_record>& records) const
  {
    const Point_3 pw = to_epick(m_mesh.point(w));
    for (std::size_t i = 0; i < fan.size(); ++i) {
      if (i == skip) continue;
      const Halfedge out = fan[i], nxt = m_mesh.next(out);
      const Vertex a = m_mesh.target(out), b = m_mesh.target(nxt);
      if (a == w || b == w) return false;
      const Uv& uv_a = m_uv[out];
      const Uv& uv_b = m_uv[nxt];
      if (CGAL::orientation(uv_w, uv_a, uv_b) != CGAL::POSITIVE) return false;
      if (CGAL::collinear(pw, to_epick(m_mesh.point(a)), to_epick(m_mesh.point(b)))) return false;
      Face_record record{m_input_face[m_mesh.face(out)], {Corner{w, uv_w}, Corner{a, uv_a}, Corner{b, uv_b}}};
      if (!records.emplace(key_of(w, a, b), record).second) return false;
    }
    return true;
  }

  // Collapses v into w = target(h_vw) along v's input edge, whose other piece is h_vw2 = v -> w2.
  //
  // The two pieces split the fan of v into the half-fan A (counter-clockwise from (v,w) to (v,w2))
  // and B (from (v,w2) to (v,w)); on the mesh boundary one of them is empty. Each half-fan lies in one
  // input face and must be one chart. In A, w's uv is its corner in the first face of A, which holds
  // the edge (v,w); in B it is its corner in the last face of B. These two faces are removed.
  //
  // Seam: let c1 and c2 be the complex ratios (B-side vector / A-side vector) of the pieces (v,w) and
  // (v,w2). If c1 == c2 the transition A -> B is the same similarity p -> uv_B(v) + c (p - uv_A(v))
  // for both pieces, so the merged edge (w,w2) has it too: uv_B(w2) - uv_B(w) = c (uv_A(w2) - uv_A(w)).
  // Off a seam c1 = c2 = 1.
  bool try_collapse(Vertex v, Halfedge h_vw, Halfedge h_vw2)
  {
    const Vertex w = m_mesh.target(h_vw), w2 = m_mesh.target(h_vw2);
    if (w == w2) return false;
    std::vector<Halfedge> fan_a, fan_b;
    if (!half_fan(h_vw, h_vw2, fan_a) || !half_fan(h_vw2, h_vw, fan_b)) return false;
    if (fan_a.empty() && fan_b.empty()) return false;
    // A half-fan of one face would be the triangle (v,w,w2), degenerate in 3D.
    if (fan_a.size() == 1 || fan_b.size() == 1) return false;

    double scale = 0.;
    for (const std::vector<Halfedge>* fan : {&fan_a, &fan_b})
      for (Halfedge out : *fan)
        for (Halfedge h : CGAL::halfedges_around_face(out, m_mesh))
          scale = (std::max)(scale, std::abs(to_complex(m_uv[m_mesh.prev(h)], m_uv[h])));
    if (!(scale > 0.) || !std::isfinite(scale)) return false;
    const double tolerance = m_options.uv_tolerance * scale;
    if (!is_one_chart(fan_a, tolerance) || !is_one_chart(fan_b, tolerance)) return false;

    Uv uv_a_w(0, 0), uv_b_w(0, 0);
    if (!fan_a.empty()) uv_a_w = m_uv[h_vw];
    if (!fan_b.empty()) uv_b_w = m_uv[m_mesh.next(fan_b.back())];

    if (!fan_a.empty() && !fan_b.empty()) {
      const Uv& uv_a_v = m_uv[m_mesh.prev(fan_a.front())];
      const Uv& uv_a_w2 = m_uv[m_mesh.next(fan_a.back())];
      const Uv& uv_b_v = m_uv[m_mesh.prev(fan_b.front())];
      const Uv& uv_b_w2 = m_uv[fan_b.front()];
      const std::complex<double> a1 = to_complex(uv_a_v, uv_a_w), b1 = to_complex(uv_b_v, uv_b_w);
      const std::complex<double> a2 = to_complex(uv_a_v, uv_a_w2), b2 = to_complex(uv_b_v, uv_b_w2);
      if (a1 == 0. || a2 == 0.) return false;
      if (std::abs(b1 / a1 - b2 / a2) > m_options.seam_tolerance) return false;
    }

    // A new edge (w,u) whose ends both lie on one input edge would run along it: the faces on it are
    // slivers, degenerate in exact arithmetic although the rounded points need not be collinear.
    const std::vector<std::size_t> on_w = touched_input_edges(w);
    for (const std::vector<Halfedge>* fan : {&fan_a, &fan_b})
      for (Halfedge out : *fan) {
        const Vertex u = m_mesh.target(out);
        if (u == w || u == w2 || CGAL::halfedge(w, u, m_mesh).second) continue;
        for (std::size_t e : touched_input_edges(u))
          if (std::find(on_w.begin(), on_w.end(), e) != on_w.end()) return false;
      }

    // The new faces around w: v's surviving faces with v's corner moved to w, then w's own faces.
    std::map<Face_key, Face_record> records;
    if (!check_and_record(fan_a, 0, w, uv_a_w, records)) return false;
    if (!check_and_record(fan_b, fan_b.size() - 1, w, uv_b_w, records)) return false;
    if (!CGAL::Euler::does_satisfy_link_condition(m_mesh.edge(h_vw), m_mesh)) return false;

    const Face removed_a = m_mesh.face(h_vw), removed_b = m_mesh.face(m_mesh.opposite(h_vw));
    for (Halfedge h : CGAL::halfedges_around_target(m_mesh.halfedge(w), m_mesh)) {
      const Face f = m_mesh.face(h);
      if (f == Mesh::null_face() || f == removed_a || f == removed_b) continue;
      const Halfedge h1 = m_mesh.next(h), h2 = m_mesh.next(h1);
      Face_record record{m_input_face[f], {Corner{w, m_uv[h]}, Corner{m_mesh.target(h1), m_uv[h1]},
                                           Corner{m_mesh.target(h2), m_uv[h2]}}};
      if (!records.emplace(key_of(w, m_mesh.target(h1), m_mesh.target(h2)), record).second) return false;
    }

    // The new edges around w, by their other end: v's edges become w's edges, except that (v,x) and
    // (w,x) of a removed triangle merge into the old (w,x), whose properties win.
    std::map<std::size_t, Edge_record> edges;
    for (Halfedge h : CGAL::halfedges_around_target(m_mesh.halfedge(v), m_mesh)) {
      const Vertex u = m_mesh.source(h);
      if (u != w) edges[std::size_t(u)] = edge_record(m_mesh.edge(h));
    }
    for (Halfedge h : CGAL::halfedges_around_target(m_mesh.halfedge(w), m_mesh)) {
      const Vertex u = m_mesh.source(h);
      if (u != v) edges[std::size_t(u)] = edge_record(m_mesh.edge(h));
    }

    // Euler::collapse_edge keeps target(halfedge(e)). A Surface_mesh edge made by edge(h) remembers h,
    // so that is w here; should it be v, exchange the connectivity of v and w first, so that the
    // vertex w (its point and all its properties) is the one that remains.
    const Edge e = m_mesh.edge(h_vw);
    if (m_mesh.target(m_mesh.halfedge(e)) != w) exchange_connectivity(v, w);
    const Vertex kept = CGAL::Euler::collapse_edge(e, m_mesh);
    CGAL_assertion(kept == w);
    CGAL_USE(kept);

    // Rewrite every corner, face and edge property around w from the records: the collapse reuses
    // halfedge ids, so values stored on halfedges cannot be trusted to follow their corner.
    for (Halfedge h : CGAL::halfedges_around_target(m_mesh.halfedge(w), m_mesh)) {
      const auto edge_it = edges.find(std::size_t(m_mesh.source(h)));
      CGAL_assertion(edge_it != edges.end());
      if (edge_it != edges.end()) {
        m_input_edge[m_mesh.edge(h)] = edge_it->second.input_edge;
        if (m_has_feature) m_feature[m_mesh.edge(h)] = edge_it->second.feature;
      }
      const Face f = m_mesh.face(h);
      if (f == Mesh::null_face()) continue;
      const Halfedge h1 = m_mesh.next(h), h2 = m_mesh.next(h1);
      const auto face_it = records.find(key_of(w, m_mesh.target(h1), m_mesh.target(h2)));
      CGAL_assertion(face_it != records.end());
      if (face_it == records.end()) continue;
      const Face_record& record = face_it->second;
      m_input_face[f] = record.input_face;
      for (Halfedge g : {h, h1, h2})
        for (const Corner& corner : record.corners)
          if (corner.vertex == m_mesh.target(g)) m_uv[g] = corner.uv;
    }
    return true;
  }

  // The input edges that the vertex lies on (inside or at an end): those of its incident edges.
  std::vector<std::size_t> touched_input_edges(Vertex u) const
  {
    std::vector<std::size_t> result;
    for (Halfedge h : CGAL::halfedges_around_target(m_mesh.halfedge(u), m_mesh)) {
      const std::size_t e = m_input_edge[m_mesh.edge(h)];
      if (e != Refined_mesh_property_names::no_index) result.push_back(e);
    }
    return result;
  }

  Edge_record edge_record(Edge e) const { return Edge_record{m_input_edge[e], m_has_feature && m_feature[e]}; }

  // Exchanges which vertex index sits at which place of the connectivity; points and vertex
  // properties stay with their index.
  void exchange_connectivity(Vertex v, Vertex w)
  {
    const Halfedge hv = m_mesh.halfedge(v), hw = m_mesh.halfedge(w);
    std::vector<Halfedge> into_v, into_w;
    for (Halfedge h : CGAL::halfedges_around_target(hv, m_mesh)) into_v.push_back(h);
    for (Halfedge h : CGAL::halfedges_around_target(hw, m_mesh)) into_w.push_back(h);
    for (Halfedge h : into_v) m_mesh.set_target(h, w);
    for (Halfedge h : into_w) m_mesh.set_target(h, v);
    m_mesh.set_halfedge(v, hw);
    m_mesh.set_halfedge(w, hv);
  }

  Mesh& m_mesh;
  const Simplification_options& m_options;
  typename Refined_mesh_maps<P>::Halfedge_uv_map m_uv;
  typename Refined_mesh_maps<P>::Vertex_index_map m_input_vertex;
  typename Refined_mesh_maps<P>::Edge_index_map m_input_edge;
  typename Refined_mesh_maps<P>::Face_index_map m_input_face;
  typename Refined_mesh_maps<P>::Edge_bool_map m_feature;
  bool m_has_feature = false;
};

} // namespace internal

/// \ingroup PkgPennerParameterizationLayout
/// removes the inserted vertices of a refined mesh wherever that keeps the parameterization valid.
///
/// An inserted vertex `v` (`v:penner_input_vertex == no_index`) lies inside one input edge, and
/// exactly two of its refined edges lie on that edge. It is removed by collapsing it along that edge
/// into one of the two neighbours `w` there (both are tried), with `CGAL::Euler::collapse_edge()`
/// after `CGAL::Euler::does_satisfy_link_condition()`. The collapse is done only if every face that
/// survives with `v` replaced by `w` is positively oriented in uv (exact `CGAL::orientation` of
/// `CGAL::Epick` on the stored uv), non-degenerate in 3D (exact `CGAL::collinear`), and, when the input
/// edge is a seam, if the transitions of its two pieces at `v` agree. The uv of `w` in each surviving
/// face is its uv *in that face's chart*. Passes over the inserted vertices repeat until one removes
/// nothing, or `options.max_passes` passes ran.
///
/// The vertices that remain keep their 3D position and their uv per corner, so the seam transitions
/// (rotations by multiples of π/2 plus translations) of the surviving cut edges are unchanged, and
/// the points of a feature edge stay on it (collinear in 3D, on the same iso-line in uv). The
/// properties `h:penner_uv`, `v:penner_input_vertex`, `e:penner_input_edge`, `f:penner_input_face` and
/// `e:is_feature` (see `Refined_mesh_property_names`) are kept consistent; other properties of the
/// merged elements are not rewritten.
///
/// \tparam P the point type of the mesh (a 3D point of a CGAL kernel).
/// \param refined the refined mesh, changed in place; compacted at the end unless
///        `options.collect_garbage` is `false`.
/// \param options see `Simplification_options`.
/// \returns the counts of inserted vertices before and after, and the number of passes.
/// \pre `refined` is a triangle mesh; the four index and uv properties exist (otherwise
///      `std::invalid_argument` is thrown).
/// \note Only the local validity of the map is guaranteed (positive triangles around each moved
///       corner); global overlaps in uv, which a local collapse does not create around interior
///       vertices, are not tested.
template <typename P>
Simplification_report simplify_parameterization(CGAL::Surface_mesh<P>& refined,
                                                const Simplification_options& options = {})
{
  using Mesh = CGAL::Surface_mesh<P>;
  internal::Parameterization_simplifier<P> simplifier(refined, options);
  Simplification_report report;
  for (typename Mesh::Vertex_index v : refined.vertices())
    if (simplifier.is_inserted(v)) ++report.inserted_before;

  std::size_t removed_last = report.inserted_before; // before any pass: all of them may go
  while (report.passes < options.max_passes) {
    ++report.passes;
    const std::vector<typename Mesh::Vertex_index> vertices(refined.vertices().begin(), refined.vertices().end());
    std::size_t removed = 0;
    for (typename Mesh::Vertex_index v : vertices)
      if (!refined.is_removed(v) && simplifier.try_remove(v)) ++removed;
    report.removed += removed;
    removed_last = removed;
    if (removed == 0) break;
  }
  report.reached_pass_limit = removed_last > 0 && report.passes == options.max_passes;

  report.inserted_after = report.inserted_before - report.removed;
  if (options.collect_garbage) refined.collect_garbage();
  return report;
}

#ifdef CGAL_PENNER_PARAMETERIZATION_COMPILED
// compiled in CGAL::Penner_parameterization_compiled (internal/compiled_library.h)
extern template Simplification_report simplify_parameterization<internal::compiled::Point>(internal::compiled::Mesh&, const Simplification_options&);
#endif

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_LAYOUT_SIMPLIFY_PARAMETERIZATION_H
