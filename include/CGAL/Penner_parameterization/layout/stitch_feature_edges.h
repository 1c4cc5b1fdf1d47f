// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_LAYOUT_STITCH_FEATURE_EDGES_H
#define CGAL_PENNER_PARAMETERIZATION_LAYOUT_STITCH_FEATURE_EDGES_H

#include <CGAL/Penner_parameterization/features/Feature_cut_mesh.h>
#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/internal/compiled_library.h>
#include <CGAL/Penner_parameterization/layout/refined_mesh_property_maps.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationLayout
/// A feature edge whose two sides could not be zipped; the stitched mesh is left empty.
struct Stitching_error : std::runtime_error
{
  Stitching_error(std::size_t edge, const std::string& what)
    : std::runtime_error("stitching: input edge " + std::to_string(edge) + ": " + what), input_edge(edge)
  {}
  std::size_t input_edge; ///< the feature edge of the input mesh
};

/// \ingroup PkgPennerParameterizationLayout
/// Options of `stitch_feature_edges()`.
struct Stitching_options
{
  /// two points of the two sides of a feature edge whose parameters differ by at most this are one
  /// point (the parameter runs from 0 to 1 along the edge)
  double merge_tolerance = 1e-12;
};

/// \ingroup PkgPennerParameterizationLayout
/// What `stitch_feature_edges()` did.
struct Stitching_report
{
  std::size_t stitched_edges = 0; ///< feature edges whose two sides were zipped
  std::size_t insertions = 0;     ///< points of one side inserted on the other side
  std::size_t merged_points = 0;  ///< points of both sides with equal parameters, made one vertex
  /// largest | |uv side 1| - |uv side 2| | over the stitched edges (the metric's length rows)
  double max_length_mismatch = 0.;
  double seconds = 0.;
};

namespace internal {

// One side of a feature edge in the refined cut mesh: its chain of refined edges, oriented from the
// input edge's vertex 0 to its vertex 1.
struct Stitch_side
{
  std::vector<SM_Halfedge_index> segments; // interior halfedges along the border, chain order
  std::vector<SM_Vertex_index> points;     // segments.size() + 1 chain points
  std::vector<double> t;                   // parameter of each point from vertex 0 of the input edge
  double length = 0.;
};

} // namespace internal

/// \ingroup PkgPennerParameterizationLayout
/// Zips the feature edges of a laid-out feature-cut mesh back together (paper appendix E).
///
/// `refined_cut` is the refined mesh of the feature-cut mesh `cut` of `input` with its uv (the output
/// of `compute_seamless_layout()` on `cut.mesh`): each feature edge of `input` is two border chains of
/// it, straight in uv and of equal uv length. Along each side a point has the parameter t in [0, 1] of
/// its position on the straight uv edge, from the edge's vertex 0. The two sorted parameter lists
/// are merged: equal parameters (within `Stitching_options::merge_tolerance`) become one vertex, and
/// every other point is inserted on the opposite side at the same t, splitting the face there from
/// its opposite corner, with its uv at t on that side's straight uv edge. Every point of a stitched
/// feature edge has its 3D position snapped to (1 - t) P0 + t P1 on the 3D edge (the paper's "snap s
/// to t"), so the faces of each input face still tile it.
///
/// On return `stitched` is one mesh of `input` refined, with the properties of
/// `refined_mesh_property_maps.h` indexed by the elements of `input` (vertex, edge, face), the uv of
/// every corner, and the feature (`e:is_feature`) and hard flags of the input edges on its refined
/// edges.
/// \throws Stitching_error naming the feature edge whose sides do not form two chains between its
///         endpoints, or a face that would need points on two of its edges; `stitched` is then empty.
/// \throws std::runtime_error when the stitched faces do not form a manifold mesh.
template <typename P>
Stitching_report stitch_feature_edges(const CGAL::Surface_mesh<P>& input, const Feature_cut_mesh<P>& cut,
                                      const CGAL::Surface_mesh<P>& refined_cut, CGAL::Surface_mesh<P>& stitched,
                                      const Stitching_options& options = Stitching_options())
{
  using Mesh = CGAL::Surface_mesh<P>;
  using V = typename Mesh::Vertex_index;
  using E = typename Mesh::Edge_index;
  using H = typename Mesh::Halfedge_index;
  using Uv = CGAL::Epick::Point_2;
  const std::size_t no_index = Refined_mesh_property_names::no_index;
  const auto start = std::chrono::steady_clock::now();
  stitched.clear();
  Stitching_report report;

  bool found_v = false, found_e = false, found_f = false, found_uv = false;
  const auto rc_vertex = internal::find_refined_mesh_property<V, std::size_t>(refined_cut, Refined_mesh_property_names::input_vertex, found_v);
  const auto rc_edge = internal::find_refined_mesh_property<E, std::size_t>(refined_cut, Refined_mesh_property_names::input_edge, found_e);
  const auto rc_face = internal::find_refined_mesh_property<typename Mesh::Face_index, std::size_t>(
    refined_cut, Refined_mesh_property_names::input_face, found_f);
  const auto rc_uv = internal::find_refined_mesh_property<H, Uv>(refined_cut, Refined_mesh_property_names::uv, found_uv);
  if (!found_v || !found_e || !found_f || !found_uv)
    throw std::invalid_argument("stitch_feature_edges: the cut mesh has no refined-mesh properties (run the layout first)");
  const auto vertex_ancestor = cut.vertex_ancestor_map();
  const auto edge_ancestor = cut.edge_ancestor_map();
  const auto face_ancestor = cut.face_ancestor_map();
  auto input_vertex_of = [&](V v) -> std::size_t {
    const std::size_t c = get(rc_vertex, v);
    return c == no_index ? no_index : std::size_t(get(vertex_ancestor, V(static_cast<typename Mesh::size_type>(c))));
  };
  auto input_edge_of = [&](H h) -> std::size_t {
    const std::size_t c = get(rc_edge, refined_cut.edge(h));
    return c == no_index ? no_index : std::size_t(get(edge_ancestor, E(static_cast<typename Mesh::size_type>(c))));
  };
  auto uv_source = [&](H g) { return get(rc_uv, refined_cut.prev(g)); };
  auto uv_target = [&](H g) { return get(rc_uv, g); };

  // The two sides of every feature edge: the border chains of the refined cut mesh, keyed by cut edge.
  std::map<std::size_t, std::map<std::size_t, std::vector<H>>> sides_of; // input edge -> cut edge -> segments
  for (H b : refined_cut.halfedges()) {
    if (!refined_cut.is_border(b)) continue;
    const std::size_t c = get(rc_edge, refined_cut.edge(b));
    if (c == no_index) throw std::logic_error("stitch_feature_edges: a border edge of the refined cut mesh is on no cut edge");
    const std::size_t e = std::size_t(get(edge_ancestor, E(static_cast<typename Mesh::size_type>(c))));
    if (input.is_border(E(static_cast<typename Mesh::size_type>(e)))) continue; // the mesh boundary stays open
    sides_of[e][c].push_back(refined_cut.opposite(b));
  }

  std::vector<std::size_t> out_vertex(refined_cut.num_vertices(), no_index);
  std::vector<std::size_t> input_vertex_id(input.num_vertices(), no_index);
  std::vector<P> out_points;
  std::vector<std::size_t> out_input_vertex;
  auto new_vertex = [&](const P& p, std::size_t iv) {
    out_points.push_back(p);
    out_input_vertex.push_back(iv);
    return out_points.size() - 1;
  };
  // points inserted on a segment (interior halfedge of the refined cut mesh), from its source to its target
  std::map<std::size_t, std::vector<std::pair<std::size_t, Uv>>> inserted_on;

  for (const auto& entry : sides_of) {
    const std::size_t e = entry.first;
    const E input_edge(static_cast<typename Mesh::size_type>(e));
    if (entry.second.size() != 2)
      throw Stitching_error(e, "has " + std::to_string(entry.second.size()) + " border side(s) in the cut mesh, not 2");
    const std::size_t a0 = std::size_t(input.vertex(input_edge, 0)), a1 = std::size_t(input.vertex(input_edge, 1));
    std::array<internal::Stitch_side, 2> side;
    int s = 0;
    for (const auto& chain : entry.second) {
      internal::Stitch_side& sd = side[s++];
      std::map<std::size_t, H> from; // chain point -> segment leaving it
      std::map<std::size_t, int> incoming;
      for (H g : chain.second) {
        if (!from.emplace(std::size_t(refined_cut.source(g)), g).second)
          throw Stitching_error(e, "a side is not a simple chain");
        ++incoming[std::size_t(refined_cut.target(g))];
      }
      H g = chain.second.front();
      for (const auto& f : from)
        if (!incoming.count(f.first)) g = f.second;
      sd.points.push_back(refined_cut.source(g));
      while (true) {
        sd.segments.push_back(g);
        sd.points.push_back(refined_cut.target(g));
        const auto next = from.find(std::size_t(refined_cut.target(g)));
        if (next == from.end() || sd.segments.size() > chain.second.size()) break;
        g = next->second;
      }
      if (sd.segments.size() != chain.second.size()) throw Stitching_error(e, "a side is not one chain between its endpoints");
      const std::size_t first = input_vertex_of(sd.points.front()), last = input_vertex_of(sd.points.back());
      if (!((first == a0 && last == a1) || (first == a1 && last == a0)))
        throw Stitching_error(e, "a side does not run between the edge's endpoints");
      for (std::size_t k = 1; k + 1 < sd.points.size(); ++k)
        if (get(rc_vertex, sd.points[k]) != no_index) throw Stitching_error(e, "a side passes through an input vertex");
      // parameters from the straight uv edge: cumulative lengths, monotone even under round-off
      std::vector<double> cumulative(1, 0.);
      for (H h : sd.segments) {
        const Uv a = uv_source(h), b = uv_target(h);
        cumulative.push_back(cumulative.back() + std::hypot(b.x() - a.x(), b.y() - a.y()));
      }
      sd.length = cumulative.back();
      if (!(sd.length > 0.) || !std::isfinite(sd.length)) throw Stitching_error(e, "a side has no uv length");
      const bool forward = first == a0;
      for (double c : cumulative) sd.t.push_back(forward ? c / sd.length : 1. - c / sd.length);
      sd.t.front() = forward ? 0. : 1.;
      sd.t.back() = forward ? 1. : 0.;
    }
    report.max_length_mismatch = (std::max)(report.max_length_mismatch, std::abs(side[0].length - side[1].length));

    // interior points of each side by increasing t: (t, side, chain index)
    std::array<std::vector<std::pair<double, std::size_t>>, 2> interior;
    for (int k = 0; k < 2; ++k) {
      for (std::size_t i = 1; i + 1 < side[k].points.size(); ++i) interior[k].push_back({side[k].t[i], i});
      std::sort(interior[k].begin(), interior[k].end());
    }
    const P& p0 = input.point(V(static_cast<typename Mesh::size_type>(a0)));
    const P& p1 = input.point(V(static_cast<typename Mesh::size_type>(a1)));
    auto snapped = [&](double t) {
      return P(p0.x() + t * (p1.x() - p0.x()), p0.y() + t * (p1.y() - p0.y()), p0.z() + t * (p1.z() - p0.z()));
    };
    // the point at t inserted on side k: find its segment and interpolate on the straight uv edge
    auto insert_on = [&](int k, double t, std::size_t id) {
      const internal::Stitch_side& sd = side[k];
      for (std::size_t i = 0; i < sd.segments.size(); ++i) {
        const double ta = sd.t[i], tb = sd.t[i + 1];
        if (!((t - ta) * (t - tb) < 0.)) continue;
        const double w = (t - ta) / (tb - ta);
        const Uv a = uv_source(sd.segments[i]), b = uv_target(sd.segments[i]);
        inserted_on[std::size_t(sd.segments[i])].push_back(
          {id, Uv(a.x() + w * (b.x() - a.x()), a.y() + w * (b.y() - a.y()))});
        ++report.insertions;
        return;
      }
      throw Stitching_error(e, "a point of one side falls on no segment of the other");
    };
    std::size_t i0 = 0, i1 = 0;
    while (i0 < interior[0].size() || i1 < interior[1].size()) {
      const double t0 = i0 < interior[0].size() ? interior[0][i0].first : 2.;
      const double t1 = i1 < interior[1].size() ? interior[1][i1].first : 2.;
      if (std::abs(t0 - t1) <= options.merge_tolerance) {
        const std::size_t id = new_vertex(snapped((t0 + t1) / 2), no_index);
        out_vertex[std::size_t(side[0].points[interior[0][i0].second])] = id;
        out_vertex[std::size_t(side[1].points[interior[1][i1].second])] = id;
        ++report.merged_points;
        ++i0;
        ++i1;
      } else if (t0 < t1) {
        const std::size_t id = new_vertex(snapped(t0), no_index);
        out_vertex[std::size_t(side[0].points[interior[0][i0].second])] = id;
        insert_on(1, t0, id);
        ++i0;
      } else {
        const std::size_t id = new_vertex(snapped(t1), no_index);
        out_vertex[std::size_t(side[1].points[interior[1][i1].second])] = id;
        insert_on(0, t1, id);
        ++i1;
      }
    }
    ++report.stitched_edges;
  }
  for (auto& entry : inserted_on) {
    // order along the segment from its source: by distance to the source's uv
    const H g(static_cast<typename Mesh::size_type>(entry.first));
    const Uv a = uv_source(g);
    std::sort(entry.second.begin(), entry.second.end(), [&](const auto& x, const auto& y) {
      return CGAL::squared_distance(a, x.second) < CGAL::squared_distance(a, y.second);
    });
  }

  // every other vertex: input vertices once, inserted vertices of the refined cut mesh as they are
  for (V v : refined_cut.vertices()) {
    if (out_vertex[std::size_t(v)] != no_index) continue;
    const std::size_t iv = input_vertex_of(v);
    if (iv == no_index) {
      out_vertex[std::size_t(v)] = new_vertex(refined_cut.point(v), no_index);
    } else {
      if (input_vertex_id[iv] == no_index)
        input_vertex_id[iv] = new_vertex(input.point(V(static_cast<typename Mesh::size_type>(iv))), iv);
      out_vertex[std::size_t(v)] = input_vertex_id[iv];
    }
  }

  // Triangles: a face with points inserted on one edge becomes a fan from its opposite corner.
  struct Triangle
  {
    std::array<std::size_t, 3> v;
    std::array<Uv, 3> uv;
    std::array<std::size_t, 3> edge; // input edge of the edge from corner r to corner r + 1
    std::size_t face;
  };
  std::vector<Triangle> triangles;
  triangles.reserve(refined_cut.num_faces() + report.insertions);
  for (auto f : refined_cut.faces()) {
    const std::size_t face = std::size_t(get(face_ancestor, typename Mesh::Face_index(static_cast<typename Mesh::size_type>(get(rc_face, f)))));
    H split = Mesh::null_halfedge();
    for (H h : CGAL::halfedges_around_face(refined_cut.halfedge(f), refined_cut)) {
      if (!inserted_on.count(std::size_t(h))) continue;
      if (split != Mesh::null_halfedge())
        throw Stitching_error(input_edge_of(h), "a face of the refined cut mesh needs points on two of its edges");
      split = h;
    }
    const H h0 = split == Mesh::null_halfedge() ? refined_cut.halfedge(f) : split;
    const H h1 = refined_cut.next(h0), h2 = refined_cut.next(h1);
    const std::size_t x = out_vertex[std::size_t(refined_cut.source(h0))], y = out_vertex[std::size_t(refined_cut.target(h0))],
                      q = out_vertex[std::size_t(refined_cut.target(h1))];
    if (split == Mesh::null_halfedge()) {
      triangles.push_back({{x, y, q}, {get(rc_uv, h2), get(rc_uv, h0), get(rc_uv, h1)},
                           {input_edge_of(h0), input_edge_of(h1), input_edge_of(h2)}, face});
      continue;
    }
    const std::size_t feature = input_edge_of(h0);
    const auto& points = inserted_on[std::size_t(h0)];
    std::size_t previous = x;
    Uv previous_uv = get(rc_uv, h2);
    for (std::size_t i = 0; i <= points.size(); ++i) {
      const std::size_t next = i < points.size() ? points[i].first : y;
      const Uv next_uv = i < points.size() ? points[i].second : get(rc_uv, h0);
      triangles.push_back({{previous, next, q},
                           {previous_uv, next_uv, get(rc_uv, h1)},
                           {feature, i == points.size() ? input_edge_of(h1) : no_index, i == 0 ? input_edge_of(h2) : no_index},
                           face});
      previous = next;
      previous_uv = next_uv;
    }
  }

  // The stitched mesh and its properties.
  std::vector<V> vid(out_points.size());
  for (std::size_t v = 0; v < out_points.size(); ++v) vid[v] = stitched.add_vertex(out_points[v]);
  auto uv_map = halfedge_uv_map(stitched);
  auto input_vertex_map = vertex_input_vertex_map(stitched);
  auto input_edge_map = edge_input_edge_map(stitched);
  auto input_face_map = face_input_face_map(stitched);
  auto is_feature = edge_is_feature_map(stitched);
  auto is_hard = edge_is_hard_map(stitched);
  bool found_feature = false, found_hard = false;
  const auto input_feature = internal::find_feature_property<E, bool>(input, Feature_property_names::feature, found_feature);
  const auto input_hard = internal::find_feature_property<E, bool>(input, Feature_property_names::hard, found_hard);
  for (std::size_t v = 0; v < out_points.size(); ++v) put(input_vertex_map, vid[v], out_input_vertex[v]);
  for (const Triangle& t : triangles) {
    const auto f = stitched.add_face(vid[t.v[0]], vid[t.v[1]], vid[t.v[2]]);
    if (f == Mesh::null_face()) {
      stitched.clear();
      throw std::runtime_error("stitching: the stitched faces of input face " + std::to_string(t.face) +
                               " do not form a manifold mesh");
    }
    put(input_face_map, f, t.face);
    for (H h : CGAL::halfedges_around_face(stitched.halfedge(f), stitched)) {
      for (int r = 0; r < 3; ++r) {
        if (stitched.target(h) == vid[t.v[r]]) put(uv_map, h, t.uv[r]);
        if (stitched.source(h) == vid[t.v[r]] && stitched.target(h) == vid[t.v[(r + 1) % 3]] && t.edge[r] != no_index) {
          const E e = stitched.edge(h);
          put(input_edge_map, e, t.edge[r]);
          const E ie(static_cast<typename Mesh::size_type>(t.edge[r]));
          put(is_feature, e, found_feature && get(input_feature, ie));
          put(is_hard, e, found_hard && get(input_hard, ie));
        }
      }
    }
  }
  // every stitched feature edge is interior now
  for (E e : stitched.edges()) {
    const std::size_t ie = get(input_edge_map, e);
    if (ie != no_index && stitched.is_border(e) && sides_of.count(ie)) {
      stitched.clear();
      throw Stitching_error(ie, "a piece of the edge stays open after stitching");
    }
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

#ifdef CGAL_PENNER_PARAMETERIZATION_COMPILED
// compiled in CGAL::Penner_parameterization_compiled (internal/compiled_library.h)
extern template Stitching_report stitch_feature_edges<internal::compiled::Point>(const internal::compiled::Mesh&, const Feature_cut_mesh<internal::compiled::Point>&,
                                                                 const internal::compiled::Mesh&, internal::compiled::Mesh&, const Stitching_options&);
#endif

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_LAYOUT_STITCH_FEATURE_EDGES_H
