// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_REFINE_ALONG_TRACES_H
#define CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_REFINE_ALONG_TRACES_H

#include <CGAL/Penner_parameterization/quads/internal/exact_charts.h>
#include <CGAL/Penner_parameterization/quads/internal/trace_isolines.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <deque>
#include <map>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

/// The mesh refined along the traced iso-lines (M' of the manual, section PennerTmesh): every trace
/// and every wall is a chain of its edges. Its uv are exact points in the charts of the original
/// faces; the transition across an edge is the original one on an original edge and the identity
/// inside an original face.
template <typename P>
struct Trace_refined_mesh
{
  using Mesh = CGAL::Surface_mesh<P>;
  static constexpr std::size_t none = std::size_t(-1);
  Mesh mesh;
  std::vector<Exact_point> uv;                ///< per halfedge: uv of target(h) in face(h)
  std::vector<Chart_transition> across;       ///< per halfedge of an interior edge: face(h) -> face(opposite(h))
  std::vector<std::size_t> face_origin;       ///< per face: the original face
  std::vector<std::size_t> edge_origin;       ///< per edge: the original edge it lies on, or `none`
  std::vector<std::size_t> vertex_origin;     ///< per vertex: the original vertex, or `none`
  std::vector<char> arc;                      ///< per edge: on a trace or a wall
  std::vector<char> wall;                     ///< per edge: on a wall
};

namespace refinement_detail {

// ear clipping of a convex polygon whose corners may include flat (collinear) points: an ear is
// clipped at a strictly convex corner only when the rest keeps a positive area, so no triangle is
// degenerate (exact arithmetic)
inline std::vector<std::array<std::size_t, 3>> triangulate_convex(std::vector<std::size_t> polygon,
                                                                  const std::vector<Exact_point>& at,
                                                                  const std::vector<Interval_point>& near)
{
  std::vector<std::array<std::size_t, 3>> triangles;
  // the rest of the polygon without the ear b (between a and c) has a positive area; on the
  // intervals first
  auto rest_is_positive = [&](const std::vector<std::size_t>& p, std::size_t a, std::size_t b, std::size_t c) {
    CGAL::Interval_nt<> near_rest(0.);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Interval_point &u = near[p[i]], &v = near[p[(i + 1) % p.size()]];
      near_rest += u.x * v.y - u.y * v.x;
    }
    near_rest -= (near[b].x - near[a].x) * (near[c].y - near[a].y) - (near[b].y - near[a].y) * (near[c].x - near[a].x);
    if (near_rest.inf() > 0) return true;
    if (near_rest.sup() < 0) return false;
    Exact rest(0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Exact_point &u = at[p[i]], &v = at[p[(i + 1) % p.size()]];
      rest += u.x * v.y - u.y * v.x;
    }
    rest -= (at[b] - at[a]).x * (at[c] - at[a]).y - (at[b] - at[a]).y * (at[c] - at[a]).x;
    return rest > 0;
  };
  while (polygon.size() > 3) {
    const std::size_t n = polygon.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const std::size_t a = polygon[(i + n - 1) % n], b = polygon[i], c = polygon[(i + 1) % n];
      if (orientation_sign(at[a], at[b], at[c], near[a], near[b], near[c]) <= 0) continue;
      if (!rest_is_positive(polygon, a, b, c)) continue;
      triangles.push_back({a, b, c});
      polygon.erase(polygon.begin() + std::ptrdiff_t(i));
      clipped = true;
    }
    if (!clipped) throw std::logic_error("refinement along the traces: a piece of a face cannot be triangulated");
  }
  if (orientation_sign(at[polygon[0]], at[polygon[1]], at[polygon[2]], near[polygon[0]], near[polygon[1]], near[polygon[2]]) <= 0)
    throw std::logic_error("refinement along the traces: a degenerate piece of a face");
  triangles.push_back({polygon[0], polygon[1], polygon[2]});
  return triangles;
}

} // namespace refinement_detail

/// builds M' from the traced segments (`Isoline_tracer`): the points where the segments end or
/// meet become vertices (on original edges at their rational parameter, inside faces at their
/// rational uv), every face is cut by its segments into convex pieces, which are triangulated
/// without a degenerate triangle; 3D positions are interpolated in double precision.
template <typename P>
Trace_refined_mesh<P> refine_along_traces(const Exact_charts<P>& charts, const Trace_result& traces, const std::vector<char>& wall)
{
  using Mesh = CGAL::Surface_mesh<P>;
  using H = typename Mesh::Halfedge_index;
  using F = typename Mesh::Face_index;
  using E = typename Mesh::Edge_index;
  using V = typename Mesh::Vertex_index;
  const Mesh& mesh = charts.mesh();
  Trace_refined_mesh<P> out;
  const std::size_t none = Trace_refined_mesh<P>::none;

  // the parameter of point p (on the line of halfedge h in face(h)'s chart) along mesh.halfedge(edge(h))
  auto parameter = [&](H h, const Exact_point& p) {
    const Exact_point& a = charts.uv(mesh.prev(h));
    const Exact_point& b = charts.uv(h);
    // the same t from either coordinate where both vary; a coordinate of p that is a double (the
    // iso-value of its trace) makes it a quotient of two doubles, one GMP operation instead of two
    const int j = (b.x == a.x) ? 1 : (b.y == a.y) ? 0 : (p.x.is_double() || !p.y.is_double()) ? 0 : 1;
    const Exact t = (p[j] - a[j]) / (b[j] - a[j]);
    // halfedge(e, 0): CGAL's Edge_index keeps the halfedge it was made from, so halfedge(edge(h)) is h
    return h == mesh.halfedge(mesh.edge(h), 0) ? t : Exact(1) - t;
  };
  // where a point of face f's chart is: (0, corner) | (1, halfedge of the edge, param) | (2)
  struct Place
  {
    int kind = 2;
    H h;
    Exact t;
  };
  auto place = [&](F f, const Exact_point& p) {
    Place result;
    for (H h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      if (charts.uv(h) == p) {
        result.kind = 0;
        result.h = h;
        return result;
      }
    }
    const Interval_point near(p);
    for (H h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const Exact_point& a = charts.uv(mesh.prev(h));
      const Exact_point& b = charts.uv(h);
      const auto &da = charts.uv_double(mesh.prev(h)), &db = charts.uv_double(h); // the uv are doubles
      if (certain_orientation_sign(Interval_point(da[0], da[1]), Interval_point(db[0], db[1]), near) != 0) continue;
      if (orientation_sign(a, b, p) == 0) {
        result.kind = 1;
        result.h = h;
        result.t = parameter(h, p);
        return result;
      }
    }
    return result;
  };
  auto point_of = [](const Trace_segment& s, const Exact& m) {
    Exact_point p;
    p[s.fixed] = s.c;
    p[1 - s.fixed] = m;
    return p;
  };

  // the points on every original edge: canonical parameters in (0, 1), each with its uv in the chart
  // of the edge's home face (the face of halfedge(e, 0), or of halfedge(e, 1) on the border), read
  // from the trace that ends there (so that the point's uv is never computed again from t)
  auto home = [&](E e) { return mesh.is_border(mesh.halfedge(e, 0)) ? mesh.halfedge(e, 1) : mesh.halfedge(e, 0); };
  struct Edge_point
  {
    Exact_point uv; // in the home face's chart
    V vertex;       // of M', made below
  };
  std::vector<std::map<Exact, Edge_point>> edge_points(mesh.num_edges());
  // along-edge coverage: per original edge, the covered parameter intervals
  std::vector<std::vector<std::pair<Exact, Exact>>> covered(mesh.num_edges());
  for (F f : mesh.faces()) {
    for (const Trace_segment& s : traces.segments[std::size_t(f)]) {
      for (int k = 0; k < 2; ++k) {
        const Exact_point p = point_of(s, k == 0 ? s.lo : s.hi);
        // where the tracer crossed an edge it says which and where; otherwise find out
        Place pl;
        if (s.end_halfedge[std::size_t(k)] != std::size_t(-1)) {
          pl.kind = 1;
          pl.h = H(static_cast<typename Mesh::size_type>(s.end_halfedge[std::size_t(k)]));
          pl.t = s.end_parameter[std::size_t(k)];
        } else {
          pl = place(f, p);
        }
        if (pl.kind != 1) continue;
        const E e = mesh.edge(pl.h);
        auto& points = edge_points[std::size_t(e)];
        const auto at = points.lower_bound(pl.t);
        if (at != points.end() && !(pl.t < at->first)) continue; // found from the other face already
        // from face(pl.h)'s chart to the home face's, where they differ
        points.emplace_hint(at, pl.t, Edge_point{pl.h == home(e) ? p : charts.across(pl.h).apply(p), V()});
      }
      if (s.along != std::size_t(-1)) {
        const H h(static_cast<typename Mesh::size_type>(s.along));
        Exact t0 = parameter(h, point_of(s, s.lo)), t1 = parameter(h, point_of(s, s.hi));
        if (t1 < t0) std::swap(t0, t1);
        covered[std::size_t(mesh.edge(h))].push_back({t0, t1});
      }
    }
  }
  // a segment end inside a face that lies on another segment of a neighbouring face is impossible;
  // the points inside faces and the crossings are gathered per face below

  // M' vertices: the original ones first, then the edge points
  for (V v : mesh.vertices()) {
    out.mesh.add_vertex(mesh.point(v));
    out.vertex_origin.push_back(std::size_t(v));
  }
  for (E e : mesh.edges()) {
    const H h = mesh.halfedge(e, 0);
    const P& a = mesh.point(mesh.source(h));
    const P& b = mesh.point(mesh.target(h));
    for (auto& [t, point] : edge_points[std::size_t(e)]) {
      const double s = CGAL::to_double(t);
      point.vertex = out.mesh.add_vertex(P(a.x() + s * (b.x() - a.x()), a.y() + s * (b.y() - a.y()), a.z() + s * (b.z() - a.z())));
      out.vertex_origin.push_back(none);
    }
  }

  // M' edges of interest, found after the faces are added: pairs of M' vertices
  // (hash maps: a CAD mesh has 10^5 of them, and the order is never read)
  struct Pair_hash
  {
    std::size_t operator()(const std::pair<std::size_t, std::size_t>& k) const { return k.first * 0x9E3779B97F4A7C15ull ^ k.second; }
  };
  std::unordered_map<std::pair<std::size_t, std::size_t>, std::size_t, Pair_hash> sub_edge_origin; // -> original edge
  std::unordered_set<std::pair<std::size_t, std::size_t>, Pair_hash> arc_pairs;
  sub_edge_origin.reserve(2 * mesh.num_edges());
  auto key = [](V a, V b) { return std::make_pair((std::min)(std::size_t(a), std::size_t(b)), (std::max)(std::size_t(a), std::size_t(b))); };
  // the corners of every piece; a deque, since GMP's rationals are copied, not moved, when a vector
  // grows (their move constructor is not noexcept)
  std::deque<std::pair<std::array<V, 3>, std::array<Exact_point, 3>>> triangles_of_face;
  // per original face: cut by no trace (its M' face keeps the original corners and transitions)
  std::vector<char> face_is_plain(mesh.num_faces(), 0);

  for (F f : mesh.faces()) {
    // most faces meet no trace: they are faces of M' as they are
    bool plain = true;
    for (H h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) plain = plain && edge_points[std::size_t(mesh.edge(h))].empty();
    for (const Trace_segment& s : traces.segments[std::size_t(f)]) plain = plain && !(s.along == std::size_t(-1) && s.lo != s.hi);
    if (plain) {
      face_is_plain[std::size_t(f)] = 1;
      std::array<V, 3> vs;
      std::array<Exact_point, 3> ps;
      int k = 0;
      // from the source of halfedge(f), as the pieces of the other faces start
      for (H h : CGAL::halfedges_around_face(mesh.prev(mesh.halfedge(f)), mesh)) {
        vs[std::size_t(k)] = V(static_cast<typename Mesh::size_type>(std::size_t(mesh.target(h))));
        ps[std::size_t(k)] = charts.uv(h);
        ++k;
        const E e = mesh.edge(h);
        const auto pair = key(V(static_cast<typename Mesh::size_type>(std::size_t(mesh.source(h)))),
                              V(static_cast<typename Mesh::size_type>(std::size_t(mesh.target(h)))));
        sub_edge_origin[pair] = std::size_t(e);
        bool arc = wall[std::size_t(e)] || mesh.is_border(e);
        for (const auto& iv : covered[std::size_t(e)]) arc = arc || (iv.first <= 0 && 1 <= iv.second);
        if (arc) arc_pairs.insert(pair);
      }
      triangles_of_face.emplace_back(vs, std::move(ps));
      out.face_origin.push_back(std::size_t(f));
      continue;
    }
    // the nodes of the face's planar graph
    std::vector<Exact_point> at;
    std::vector<Interval_point> near; // their intervals, for the filtered predicates
    std::vector<V> vertex_of; // the M' vertex, or null for a point inside the face (made below)
    std::map<Exact_point, std::size_t> node_of;
    auto node = [&](const Exact_point& p, V v) {
      const auto it = node_of.find(p);
      if (it != node_of.end()) return it->second;
      node_of.emplace(p, at.size());
      at.push_back(p);
      near.emplace_back(p);
      vertex_of.push_back(v);
      return at.size() - 1;
    };
    // the boundary, counter-clockwise: for each halfedge h of f, its source's corner then the
    // points on its edge in order from source(h) to target(h)
    std::vector<std::pair<std::size_t, std::size_t>> boundary_edges; // node pairs with their original halfedge
    std::vector<H> boundary_halfedge;
    std::vector<std::pair<Exact, Exact>> boundary_parameters; // of their ends, along halfedge(e, 0)
    for (H h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const E e = mesh.edge(h);
      const bool canonical = h == mesh.halfedge(e, 0);
      const H home_h = home(e);
      // the points in the order from source(h) to target(h): increasing canonical parameter when h
      // is halfedge(e, 0), decreasing otherwise; their uv in face(h)'s chart
      std::vector<const std::pair<const Exact, Edge_point>*> points;
      for (const auto& entry : edge_points[std::size_t(e)]) points.push_back(&entry);
      if (!canonical) std::reverse(points.begin(), points.end());
      // the source corner is the original vertex source(h), which is M' vertex source(h) too
      std::size_t previous = node(charts.uv(mesh.prev(h)), V(static_cast<typename Mesh::size_type>(std::size_t(mesh.source(h)))));
      Exact previous_t(canonical ? 0 : 1);
      for (const auto* q : points) {
        const Exact_point& p_home = q->second.uv;
        const std::size_t n = node(h == home_h ? p_home : charts.across(home_h).apply(p_home), q->second.vertex);
        boundary_edges.push_back({previous, n});
        boundary_halfedge.push_back(h);
        boundary_parameters.push_back({previous_t, q->first});
        previous = n;
        previous_t = q->first;
      }
      const std::size_t end = node(charts.uv(h), V(static_cast<typename Mesh::size_type>(std::size_t(mesh.target(h)))));
      boundary_edges.push_back({previous, end});
      boundary_halfedge.push_back(h);
      boundary_parameters.push_back({previous_t, Exact(canonical ? 1 : 0)});
    }
    // the interior segments, grouped by line; the points on each line
    std::map<std::pair<int, Exact>, std::vector<std::pair<Exact, Exact>>> lines; // (fixed, c) -> intervals
    for (const Trace_segment& s : traces.segments[std::size_t(f)])
      if (s.along == std::size_t(-1) && s.lo != s.hi) lines[{s.fixed, s.c}].push_back({s.lo, s.hi});
    // every end of a segment and every crossing of two lines is a node
    std::vector<Exact_point> extra;
    for (const auto& line : lines)
      for (const auto& iv : line.second)
        for (const Exact& m : {iv.first, iv.second}) {
          Exact_point p;
          p[line.first.first] = line.first.second;
          p[1 - line.first.first] = m;
          extra.push_back(p);
        }
    for (const auto& a : lines)
      for (const auto& b : lines) {
        if (a.first.first != 0 || b.first.first != 1) continue;
        // a: x = ca, b: y = cb; they cross at (ca, cb) if it is in both
        Exact_point p{a.first.second, b.first.second};
        bool in_a = false, in_b = false;
        for (const auto& iv : a.second) in_a = in_a || (iv.first <= p.y && p.y <= iv.second);
        for (const auto& iv : b.second) in_b = in_b || (iv.first <= p.x && p.x <= iv.second);
        if (in_a && in_b) extra.push_back(p);
      }
    for (const Exact_point& p : extra)
      if (!node_of.count(p)) {
        const Place pl = place(f, p);
        if (pl.kind == 2) node(p, V());
        else if (pl.kind == 1)
          throw std::logic_error("refinement along the traces: a point on edge " + std::to_string(std::size_t(mesh.edge(pl.h))) +
                                 " is missing from its points");
      }
    // the graph: boundary sub-edges and the pieces of the lines between their nodes
    std::vector<std::pair<std::size_t, std::size_t>> edges = boundary_edges;
    std::vector<char> edge_is_arc(boundary_edges.size(), 0);
    for (std::size_t i = 0; i < boundary_edges.size(); ++i) {
      const H h = boundary_halfedge[i];
      const E e = mesh.edge(h);
      if (wall[std::size_t(e)] || mesh.is_border(e)) edge_is_arc[i] = 1;
      else {
        Exact t0 = boundary_parameters[i].first, t1 = boundary_parameters[i].second;
        if (t1 < t0) std::swap(t0, t1);
        for (const auto& iv : covered[std::size_t(e)])
          if (iv.first <= t0 && t1 <= iv.second) edge_is_arc[i] = 1;
      }
    }
    for (const auto& line : lines) {
      const int fixed = line.first.first;
      std::vector<std::pair<Exact, std::size_t>> on_line;
      for (std::size_t n = 0; n < at.size(); ++n) {
        if (at[n][fixed] != line.first.second) continue;
        const Exact& m = at[n][1 - fixed];
        for (const auto& iv : line.second)
          if (iv.first <= m && m <= iv.second) {
            on_line.push_back({m, n});
            break;
          }
      }
      std::sort(on_line.begin(), on_line.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      for (std::size_t k = 0; k + 1 < on_line.size(); ++k) {
        // the piece between two neighbours on the line lies on a segment when one segment holds both
        // ends (every segment end is a node on the line: no end falls strictly between them)
        bool inside = false;
        for (const auto& iv : line.second) inside = inside || (iv.first <= on_line[k].first && on_line[k + 1].first <= iv.second);
        if (!inside) continue;
        edges.push_back({on_line[k].second, on_line[k + 1].second});
        edge_is_arc.push_back(1);
      }
    }
    // a piece of a line on the boundary is a boundary sub-edge already: drop the duplicates
    {
      std::map<std::pair<std::size_t, std::size_t>, std::size_t> seen;
      std::vector<std::pair<std::size_t, std::size_t>> kept;
      std::vector<char> kept_arc;
      for (std::size_t i = 0; i < edges.size(); ++i) {
        const auto k = std::make_pair((std::min)(edges[i].first, edges[i].second), (std::max)(edges[i].first, edges[i].second));
        const auto it = seen.find(k);
        if (it != seen.end()) {
          kept_arc[it->second] = kept_arc[it->second] || edge_is_arc[i];
          continue;
        }
        seen.emplace(k, kept.size());
        kept.push_back(edges[i]);
        kept_arc.push_back(edge_is_arc[i]);
      }
      edges.swap(kept);
      edge_is_arc.swap(kept_arc);
    }
    // the faces of the planar graph: at each node the outgoing halfedges in angle order; the face
    // to the left of u -> v continues with the outgoing halfedge of v before v -> u in that order
    const std::size_t nodes = at.size();
    std::vector<std::vector<std::size_t>> out_of(nodes); // halfedge ids: 2 i (first -> second), 2 i + 1 back
    auto from = [&](std::size_t g) { return (g & 1) ? edges[g / 2].second : edges[g / 2].first; };
    auto to = [&](std::size_t g) { return (g & 1) ? edges[g / 2].first : edges[g / 2].second; };
    for (std::size_t g = 0; g < 2 * edges.size(); ++g) out_of[from(g)].push_back(g);
    for (std::size_t n = 0; n < nodes; ++n) {
      // the angle order of the directions from n: the upper half-plane (y > 0, or y = 0 and x > 0)
      // first, then counter-clockwise; by comparisons and the filtered orientation
      auto upper = [&](std::size_t g) {
        const Exact_point& p = at[to(g)];
        return p.y > at[n].y || (p.y == at[n].y && p.x > at[n].x);
      };
      std::sort(out_of[n].begin(), out_of[n].end(), [&](std::size_t x, std::size_t y) {
        const bool ux = upper(x), uy = upper(y);
        if (ux != uy) return ux;
        return orientation_sign(at[n], at[to(x)], at[to(y)], near[n], near[to(x)], near[to(y)]) > 0;
      });
    }
    std::vector<std::size_t> position(2 * edges.size());
    for (std::size_t n = 0; n < nodes; ++n)
      for (std::size_t k = 0; k < out_of[n].size(); ++k) position[out_of[n][k]] = k;
    std::vector<char> used(2 * edges.size(), 0);
    for (std::size_t g0 = 0; g0 < 2 * edges.size(); ++g0) {
      if (used[g0]) continue;
      std::vector<std::size_t> cycle;
      std::size_t g = g0;
      while (!used[g]) {
        used[g] = 1;
        cycle.push_back(from(g));
        const std::size_t v = to(g), back = g ^ 1;
        const std::vector<std::size_t>& around = out_of[v];
        g = around[(position[back] + around.size() - 1) % around.size()];
      }
      if (g != g0) throw std::logic_error("refinement along the traces: the pieces of face " + std::to_string(std::size_t(f)) + " do not close");
      // the outer cycle has no positive area; on the intervals first
      CGAL::Interval_nt<> near_area(0.);
      for (std::size_t i = 0; i < cycle.size(); ++i) {
        const Interval_point &u = near[cycle[i]], &w = near[cycle[(i + 1) % cycle.size()]];
        near_area += u.x * w.y - u.y * w.x;
      }
      bool positive = near_area.inf() > 0;
      if (!positive && near_area.sup() > 0) {
        Exact area(0);
        for (std::size_t i = 0; i < cycle.size(); ++i) {
          const Exact_point &u = at[cycle[i]], &w = at[cycle[(i + 1) % cycle.size()]];
          area += u.x * w.y - u.y * w.x;
        }
        positive = area > 0;
      }
      if (!positive) continue; // the outer cycle
      for (std::size_t i = 0; i < cycle.size(); ++i) {
        const std::size_t a = cycle[(i + cycle.size() - 1) % cycle.size()], b = cycle[i], c = cycle[(i + 1) % cycle.size()];
        if (orientation_sign(at[a], at[b], at[c], near[a], near[b], near[c]) < 0)
          throw std::logic_error("refinement along the traces: a piece of face " + std::to_string(std::size_t(f)) + " is not convex");
      }
      for (const auto& t : refinement_detail::triangulate_convex(cycle, at, near)) {
        std::array<V, 3> vs;
        std::array<Exact_point, 3> ps;
        for (int k = 0; k < 3; ++k) {
          if (vertex_of[t[k]] == V()) {
            // a point inside the face: its 3D position from its barycentric coordinates
            const H h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
            const Exact_point &a = charts.uv(h0), &b = charts.uv(h1), &c = charts.uv(h2), &p = at[t[k]];
            const Exact det = (b - a).x * (c - a).y - (b - a).y * (c - a).x;
            const Exact lb = ((p - a).x * (c - a).y - (p - a).y * (c - a).x) / det;
            const Exact lc = ((b - a).x * (p - a).y - (b - a).y * (p - a).x) / det;
            const double wb = CGAL::to_double(lb), wc = CGAL::to_double(lc), wa = 1. - wb - wc;
            const P &pa = mesh.point(mesh.target(h0)), &pb = mesh.point(mesh.target(h1)), &pc = mesh.point(mesh.target(h2));
            vertex_of[t[k]] = out.mesh.add_vertex(P(wa * pa.x() + wb * pb.x() + wc * pc.x(), wa * pa.y() + wb * pb.y() + wc * pc.y(),
                                                    wa * pa.z() + wb * pb.z() + wc * pc.z()));
            out.vertex_origin.push_back(none);
          }
          vs[k] = vertex_of[t[k]];
          ps[k] = at[t[k]];
        }
        triangles_of_face.emplace_back(vs, std::move(ps));
        out.face_origin.push_back(std::size_t(f));
      }
    }
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const V a = vertex_of[edges[i].first], b = vertex_of[edges[i].second];
      if (a == V() || b == V()) continue;
      if (edge_is_arc[i]) arc_pairs.insert(key(a, b));
    }
    for (std::size_t i = 0; i < boundary_edges.size(); ++i)
      sub_edge_origin[key(vertex_of[boundary_edges[i].first], vertex_of[boundary_edges[i].second])] =
        std::size_t(mesh.edge(boundary_halfedge[i]));
  }

  // the faces of M', with the exact uv of their corners
  std::vector<std::size_t> origin = out.face_origin;
  out.face_origin.clear();
  for (std::size_t i = 0; i < triangles_of_face.size(); ++i) {
    const auto& t = triangles_of_face[i];
    const F g = out.mesh.add_face(t.first[0], t.first[1], t.first[2]);
    if (g == Mesh::null_face())
      throw std::logic_error("refinement along the traces: a piece of original face " + std::to_string(origin[i]) +
                             " cannot be added (non-manifold)");
    out.face_origin.push_back(origin[i]);
  }
  out.uv.clear();
  out.uv.resize(out.mesh.num_halfedges()); // zeros (GMP allocates no limb for them)
  for (F g : out.mesh.faces()) {
    auto& t = triangles_of_face[std::size_t(g)];
    for (H h : CGAL::halfedges_around_face(out.mesh.halfedge(g), out.mesh))
      for (int k = 0; k < 3; ++k)
        if (out.mesh.target(h) == t.first[std::size_t(k)]) out.uv[std::size_t(h)] = std::move(t.second[std::size_t(k)]);
  }
  triangles_of_face.clear();
  out.edge_origin.assign(out.mesh.num_edges(), none);
  out.arc.assign(out.mesh.num_edges(), 0);
  out.wall.assign(out.mesh.num_edges(), 0);
  for (E e : out.mesh.edges()) {
    const H h = out.mesh.halfedge(e);
    const auto k = key(out.mesh.source(h), out.mesh.target(h));
    const auto it = sub_edge_origin.find(k);
    if (it != sub_edge_origin.end()) {
      out.edge_origin[std::size_t(e)] = it->second;
      const E oe(static_cast<typename Mesh::size_type>(it->second));
      out.wall[std::size_t(e)] = wall[it->second] || mesh.is_border(oe);
    }
    out.arc[std::size_t(e)] = out.wall[std::size_t(e)] || arc_pairs.count(k) > 0;
  }
  // transitions: the original one across a piece of an original edge, the identity inside a face
  out.across.clear();
  out.across.resize(out.mesh.num_halfedges());
  for (H h : out.mesh.halfedges()) {
    const H o = out.mesh.opposite(h);
    if (out.mesh.is_border(h) || out.mesh.is_border(o)) continue;
    const std::size_t oe = out.edge_origin[std::size_t(out.mesh.edge(h))];
    if (oe == none) continue;
    // the original halfedge of face_origin(face(h)) on that edge
    const F f(static_cast<typename Mesh::size_type>(out.face_origin[std::size_t(out.mesh.face(h))]));
    const E e(static_cast<typename Mesh::size_type>(oe));
    const H g = mesh.face(mesh.halfedge(e)) == f ? mesh.halfedge(e) : mesh.opposite(mesh.halfedge(e));
    out.across[std::size_t(h)] = charts.across(g);
    // between two uncut faces the transition is the original one, checked by Exact_charts
    if (face_is_plain[std::size_t(f)] && face_is_plain[std::size_t(mesh.face(mesh.opposite(g)))]) continue;
    if (out.across[std::size_t(h)].apply(out.uv[std::size_t(h)]) != out.uv[std::size_t(out.mesh.prev(o))])
      throw std::logic_error("refinement along the traces: the transition across a piece of edge " + std::to_string(oe) +
                             " is not exact");
  }
  return out;
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_REFINE_ALONG_TRACES_H
