// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_QUADS_COMPUTE_TMESH_H
#define CGAL_PENNER_PARAMETERIZATION_QUADS_COMPUTE_TMESH_H

#include <CGAL/Penner_parameterization/internal/compiled_library.h>
#include <CGAL/Penner_parameterization/quads/internal/exact_charts.h>
#include <CGAL/Penner_parameterization/quads/internal/refine_along_traces.h>
#include <CGAL/Penner_parameterization/quads/internal/trace_isolines.h>
#include <CGAL/Penner_parameterization/validation/validate_parameterization.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationQuads
/// An arc of a T-mesh: a chain of edges of the refined mesh between two nodes, on a traced iso-line
/// or a wall, with its exact parametric length and the patch sides it bounds.
struct Tmesh_arc
{
  static constexpr std::size_t none = std::size_t(-1);
  std::vector<std::size_t> halfedges; ///< halfedges of the refined mesh, in order, on the side of patch[0]
  internal::Exact length;             ///< exact length in the seamless map
  double length_double = 0.;
  bool wall = false;                  ///< on a feature or boundary edge
  std::size_t from = none, to = none; ///< the node vertices of the refined mesh
  std::array<std::size_t, 2> patch{{none, none}}; ///< the patches on its two sides (none: boundary)
  std::array<int, 2> side{{-1, -1}};              ///< which side (0 to 3) of each
};

/// \ingroup PkgPennerParameterizationQuads
/// A patch of a T-mesh: an axis-aligned rectangle of the seamless map without a cone inside, its
/// four sides counter-clockwise (side 0 opposite side 2) as lists of arcs.
struct Tmesh_patch
{
  std::array<std::vector<std::size_t>, 4> sides; ///< arcs in order along each side, counter-clockwise
  std::array<std::size_t, 4> corners{};          ///< the node at the start of each side
  std::vector<std::size_t> faces;                ///< faces of the refined mesh
  internal::Exact width, height;                 ///< length of sides 0 and 2, of sides 1 and 3
  /// per face of `faces`: the transition from the face's chart (the chart of its original face) to
  /// the patch's chart, in which the patch is [0, width] x [0, height] with side 0 at the bottom
  std::vector<internal::Chart_transition> chart;
};

/// \ingroup PkgPennerParameterizationQuads
/// What `compute_tmesh()` did.
struct Tmesh_report
{
  bool ok = false;
  std::string message;
  std::size_t cones = 0, wall_corners = 0, traces = 0, seeds = 0, steps = 0;
  std::size_t nodes = 0, arcs = 0, patches = 0, wall_arcs = 0;
  std::size_t refined_vertices = 0, refined_faces = 0;
  std::size_t retraces = 0; ///< rounds with new seeds in patches that were not rectangles
  std::size_t trace_stops[6] = {0, 0, 0, 0, 0, 0}; ///< per `internal::Trace_stop`
  double seconds_tracing = 0., seconds_refinement = 0., seconds_patches = 0., seconds = 0.;
};

/// \ingroup PkgPennerParameterizationQuads
/// The T-mesh of an exactly seamless map: the refined mesh M' in which every trace and wall is an
/// edge chain, and the partition of M' into rectangular patches.
template <typename P>
struct Tmesh
{
  internal::Trace_refined_mesh<P> refined;
  std::vector<std::size_t> nodes; ///< vertices of the refined mesh
  std::vector<Tmesh_arc> arcs;
  std::vector<Tmesh_patch> patches;
  std::vector<std::size_t> patch_of_face;  ///< per face of the refined mesh
  std::vector<std::size_t> arc_of_edge;    ///< per edge of the refined mesh: its arc, or none
  std::vector<char> is_node;               ///< per vertex of the refined mesh
  std::vector<char> is_cone;               ///< per vertex of the refined mesh: an interior vertex whose angle is not 2 pi
  /// per vertex of the refined mesh: an interior vertex with exactly one wall edge, where a feature
  /// curve ends (with the cones, the vertices the integer-grid map keeps at their integer point)
  std::vector<char> is_dangling_wall_end;
};

/// \ingroup PkgPennerParameterizationQuads
/// Options of `compute_tmesh()`.
template <typename P>
struct Tmesh_options
{
  using Edge_index = typename CGAL::Surface_mesh<P>::Edge_index;
  /// edge -> `true` for the walls: feature edges whose uv is on an iso-line (exactly, after
  /// `make_seams_exact()`); the boundary is always a wall. Empty: CGAL's `e:is_feature` property,
  /// the sides of each feature edge checked for their alignment
  std::function<bool(Edge_index)> is_feature_edge;
  /// trace steps (faces crossed) in all, per face of the mesh
  double steps_per_face = 200.;
  /// rounds of new seeds in patches that are not rectangles
  int max_retraces = 8;
};

namespace internal {

template <typename P>
struct Vertex_sectors
{
  std::vector<char> stop;           // per vertex: 0, 1 on a wall, 2 a node
  std::vector<char> cone;           // per vertex
  std::vector<char> dangling_end;   // per vertex: interior, exactly one wall edge
  std::vector<Trace_start> starts;
  std::size_t cones = 0, wall_corners = 0;
};

// the nodes and the traces that leave them (manual, section PennerTmesh): an interior cone of k
// quarter turns sends k traces, a sector of k >= 3 quarter turns between walls sends its k - 1
// interior directions, the end of a dangling wall at a flat vertex sends its continuation
template <typename P>
Vertex_sectors<P> classify_vertices(const Exact_charts<P>& charts, const std::vector<char>& wall)
{
  using Mesh = CGAL::Surface_mesh<P>;
  using H = typename Mesh::Halfedge_index;
  const Mesh& mesh = charts.mesh();
  Vertex_sectors<P> out;
  out.stop.assign(mesh.num_vertices(), 0);
  out.cone.assign(mesh.num_vertices(), 0);
  out.dangling_end.assign(mesh.num_vertices(), 0);
  auto is_wall = [&](H h) { return mesh.is_border(mesh.edge(h)) || wall[std::size_t(mesh.edge(h))]; };
  auto corner_angle = [&](H h) {
    const auto &w = charts.uv_double(h), &a = charts.uv_double(mesh.next(h)), &b = charts.uv_double(mesh.prev(h));
    return unsigned_angle(a[0] - w[0], a[1] - w[1], b[0] - w[0], b[1] - w[1]);
  };
  for (auto v : mesh.vertices()) {
    if (mesh.halfedge(v) == Mesh::null_halfedge()) continue;
    // corners clockwise (halfedges_around_target), starting after a wall when there is one
    std::vector<H> corners;
    H first = mesh.halfedge(v);
    std::size_t walls = 0;
    for (H h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      if (is_wall(h)) {
        ++walls;
        first = h; // the corner of h has the wall as its e2
      }
    }
    for (H h : CGAL::halfedges_around_target(first, mesh)) corners.push_back(h);
    if (walls > 0) out.stop[std::size_t(v)] = 1;
    out.dangling_end[std::size_t(v)] = walls == 1 && !mesh.is_border(v);
    // the sectors: runs of corners between walls (a border halfedge ends one too)
    std::vector<std::vector<H>> sectors(1);
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const H h = corners[i];
      if (mesh.is_border(h)) {
        if (!sectors.back().empty()) sectors.emplace_back();
        continue;
      }
      sectors.back().push_back(h);
      if (is_wall(mesh.next(h)) && i + 1 < corners.size()) sectors.emplace_back();
    }
    if (sectors.back().empty()) sectors.pop_back();
    // every axis direction of a sector, clockwise: (corner, direction, along next(corner))
    struct Direction
    {
      H corner;
      Exact_point d;
      bool along;
    };
    for (const std::vector<H>& sector : sectors) {
      double angle = 0.;
      std::vector<Direction> directions;
      for (std::size_t i = 0; i < sector.size(); ++i) {
        const H h = sector[i];
        angle += corner_angle(h);
        const Exact_point &w = charts.uv(h), &a1 = charts.uv(mesh.next(h)), &a2 = charts.uv(mesh.prev(h));
        // the sign of (a - w) x (s e_m), by comparisons: no rational is made (a vertex has many corners)
        auto cross_with_axis = [&w](const Exact_point& a, int m, int s) {
          return m == 0 ? -s * CGAL::compare(a.y, w.y) : s * CGAL::compare(a.x, w.x);
        };
        std::vector<Exact_point> inside;
        for (int m = 0; m < 2; ++m)
          for (int s : {1, -1})
            if (cross_with_axis(a1, m, s) > 0 && cross_with_axis(a2, m, s) < 0) inside.push_back(axis_direction(m, s));
        std::sort(inside.begin(), inside.end(), [](const Exact_point& a, const Exact_point& b) { return cross_sign(a, b) < 0; });
        for (const Exact_point& d : inside) directions.push_back({h, d, false});
        // along e1: the edge shared with the next corner, when it is not a wall (the last one of a
        // sector bounded by walls is one)
        if (!is_wall(mesh.next(h)))
          for (int m = 0; m < 2; ++m)
            for (int s : {1, -1})
              if (cross_with_axis(a1, m, s) == 0 && s * CGAL::compare(a1[m], w[m]) > 0) directions.push_back({h, axis_direction(m, s), true});
      }
      const int k = int(std::lround(angle / (CGAL_PI / 2)));
      std::vector<Direction> chosen;
      if (walls == 0) {
        if (k != 4) {
          chosen = directions;
          out.cone[std::size_t(v)] = 1;
          ++out.cones;
        }
      } else if (out.dangling_end[std::size_t(v)]) {
        // a dangling wall: its end sends the continuation (the direction opposite the wall), or
        // every direction at a cone
        if (k == 4) {
          // the directions clockwise from the wall: the one at pi is the second
          if (directions.size() >= 2) chosen.push_back(directions[1]);
        } else {
          chosen = directions;
          out.cone[std::size_t(v)] = 1;
          ++out.cones;
        }
        out.stop[std::size_t(v)] = 2;
        ++out.wall_corners;
      } else if (k >= 3) {
        chosen = directions;
      }
      if (walls > 0 && k != 2) {
        if (out.stop[std::size_t(v)] != 2) ++out.wall_corners;
        out.stop[std::size_t(v)] = 2;
      }
      for (const Direction& d : chosen) {
        Trace_start s;
        s.vertex = std::size_t(v);
        s.face = std::size_t(mesh.face(d.corner));
        std::tie(s.moving, s.sign) = axis_of(d.d);
        if (d.along) s.along = std::size_t(mesh.next(d.corner));
        out.starts.push_back(s);
      }
    }
    if (walls > 2 && out.stop[std::size_t(v)] != 2) {
      out.stop[std::size_t(v)] = 2; // a junction of walls
      ++out.wall_corners;
    }
    if (out.cone[std::size_t(v)]) out.stop[std::size_t(v)] = 2;
  }
  return out;
}

// the four axis directions from an interior vertex (a seed); from a vertex on walls (`wall` given),
// the directions that do not run along a wall: across a band between walls that no trace crosses
template <typename P>
std::vector<Trace_start> seed_starts(const Exact_charts<P>& charts, typename CGAL::Surface_mesh<P>::Vertex_index v,
                                     const std::vector<char>* wall = nullptr)
{
  using H = typename CGAL::Surface_mesh<P>::Halfedge_index;
  const auto& mesh = charts.mesh();
  std::vector<Trace_start> starts;
  for (H h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
    if (mesh.is_border(h)) continue;
    const Exact_point& w = charts.uv(h);
    const Exact_point e1 = charts.uv(mesh.next(h)) - w, e2 = charts.uv(mesh.prev(h)) - w;
    for (int m = 0; m < 2; ++m)
      for (int s : {1, -1}) {
        const Exact_point d = axis_direction(m, s);
        const bool inside = cross_sign(e1, d) > 0 && cross_sign(d, e2) > 0;
        bool along = cross_sign(e1, d) == 0 && dot_sign(e1, d) > 0;
        if (along && wall && (mesh.is_border(mesh.edge(mesh.next(h))) || (*wall)[std::size_t(mesh.edge(mesh.next(h)))]))
          along = false;
        if (!inside && !along) continue;
        Trace_start t;
        t.vertex = std::size_t(v);
        t.face = std::size_t(mesh.face(h));
        t.moving = m;
        t.sign = s;
        if (along) t.along = std::size_t(mesh.next(h));
        starts.push_back(t);
      }
  }
  return starts;
}

} // namespace internal

/// \ingroup PkgPennerParameterizationQuads
/// traces the T-mesh of an exactly seamless map (Campen, Bommes and Kobbelt 2015; paper section 8):
/// iso-lines from every cone, corner of the walls and end of a dangling wall, through the triangles
/// and across seams with their transitions, until each meets another trace, a wall or a node; then
/// the mesh refined along the traces (M') and its partition into rectangular patches, the arcs with
/// their exact lengths and the patch sides they bound. Every decision is made in exact arithmetic on
/// the uv (`make_seams_exact()` first), and the opposite sides of every patch are checked equal
/// exactly. A patch that is not a rectangle (an annulus between traces that close on themselves, or a
/// component without a node) gets a seed, a vertex inside it that sends four traces, and the tracing
/// runs again. Failures say which patch or trace and why, and leave `tmesh` partial.
template <typename P, typename UVMap>
Tmesh_report compute_tmesh(const CGAL::Surface_mesh<P>& mesh, UVMap uv, Tmesh<P>& tmesh,
                           const Tmesh_options<P>& options = Tmesh_options<P>())
{
  using Mesh = CGAL::Surface_mesh<P>;
  using H = typename Mesh::Halfedge_index;
  using F = typename Mesh::Face_index;
  using E = typename Mesh::Edge_index;
  using V = typename Mesh::Vertex_index;
  using internal::Exact;
  using internal::Exact_point;
  using internal::Chart_transition;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto seconds_since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  Tmesh_report report;
  auto fail = [&](const std::string& message) {
    report.ok = false;
    report.message = message;
    report.seconds = seconds_since(start);
    return report;
  };
  const std::size_t none = Tmesh_arc::none;

  std::unique_ptr<internal::Exact_charts<P>> charts;
  try {
    charts = std::make_unique<internal::Exact_charts<P>>(mesh, [&](H h) { return get(uv, h); });
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  // the walls: boundary edges, and feature edges whose sides are both on iso-lines
  std::function<bool(E)> is_feature = options.is_feature_edge;
  if (!is_feature) is_feature = feature_edge_predicate(mesh);
  std::vector<char> wall(mesh.num_edges(), 0);
  for (E e : mesh.edges()) {
    if (mesh.is_border(e)) {
      wall[std::size_t(e)] = 1;
      continue;
    }
    if (!is_feature || !is_feature(e)) continue;
    bool aligned = true;
    for (H h : {mesh.halfedge(e), mesh.opposite(mesh.halfedge(e))}) {
      const Exact_point &a = charts->uv(mesh.prev(h)), &b = charts->uv(h);
      aligned = aligned && (a.x == b.x || a.y == b.y);
    }
    wall[std::size_t(e)] = aligned;
  }
  for (E e : mesh.edges()) {
    if (!mesh.is_border(e)) continue;
    for (H h : {mesh.halfedge(e), mesh.opposite(mesh.halfedge(e))}) {
      if (mesh.is_border(h)) continue;
      const Exact_point &a = charts->uv(mesh.prev(h)), &b = charts->uv(h);
      if (a.x != b.x && a.y != b.y)
        return fail("boundary edge " + std::to_string(std::size_t(e)) +
                    " is not on an iso-line: a quad mesh needs the boundary on iso-lines (make_seams_exact() aligns the sides within its tolerance)");
    }
  }
  internal::Vertex_sectors<P> sectors = internal::classify_vertices(*charts, wall);
  report.cones = sectors.cones;
  report.wall_corners = sectors.wall_corners;

  // seeds: a component of the mesh without a node gets one at an interior vertex off the walls
  std::vector<internal::Trace_start> starts = sectors.starts;
  {
    std::vector<std::size_t> component(mesh.num_vertices(), none);
    std::size_t count = 0;
    for (V v : mesh.vertices()) {
      if (component[std::size_t(v)] != none) continue;
      std::vector<V> stack{v}, members;
      component[std::size_t(v)] = count;
      bool has_node = false;
      while (!stack.empty()) {
        const V u = stack.back();
        stack.pop_back();
        members.push_back(u);
        has_node = has_node || sectors.stop[std::size_t(u)] == 2;
        for (H h : CGAL::halfedges_around_target(mesh.halfedge(u), mesh)) {
          const V w = mesh.source(h);
          if (component[std::size_t(w)] == none) {
            component[std::size_t(w)] = count;
            stack.push_back(w);
          }
        }
      }
      ++count;
      if (has_node) continue;
      for (V u : members)
        if (!sectors.stop[std::size_t(u)] && !mesh.is_border(u)) {
          const auto seeds = internal::seed_starts(*charts, u);
          starts.insert(starts.end(), seeds.begin(), seeds.end());
          sectors.stop[std::size_t(u)] = 2;
          ++report.seeds;
          break;
        }
    }
  }

  const std::size_t max_steps = std::size_t(options.steps_per_face * double(mesh.number_of_faces())) + 1000;
  for (int round = 0;; ++round) {
    // trace
    auto clock = Clock::now();
    internal::Trace_result traces;
    try {
      internal::Isoline_tracer<P> tracer(*charts, wall, sectors.stop);
      traces = tracer.trace(starts, max_steps);
    } catch (const std::exception& e) {
      return fail(e.what());
    }
    report.seconds_tracing += seconds_since(clock);
    report.traces = starts.size();
    report.steps = traces.steps;
    for (auto& count : report.trace_stops) count = 0;
    for (internal::Trace_stop s : traces.stops) ++report.trace_stops[int(s)];
    if (report.trace_stops[int(internal::Trace_stop::limit)] > 0)
      return fail(std::to_string(report.trace_stops[int(internal::Trace_stop::limit)]) + " traces did not end within " +
                  std::to_string(max_steps) + " steps");
    // refine
    clock = Clock::now();
    try {
      tmesh.refined = internal::refine_along_traces(*charts, traces, wall);
    } catch (const std::exception& e) {
      return fail(e.what());
    }
    report.seconds_refinement += seconds_since(clock);
    clock = Clock::now();
    const internal::Trace_refined_mesh<P>& r = tmesh.refined;
    const Mesh& m = r.mesh;
    report.refined_vertices = m.number_of_vertices();
    report.refined_faces = m.number_of_faces();

    // nodes: vertices of the arc graph of degree other than 2, cones and the vertices of the
    // original nodes (corners, seeds); a degree-2 vertex where the arcs turn is a corner of its
    // patches and becomes a node below
    tmesh.is_node.assign(m.num_vertices(), 0);
    tmesh.is_cone.assign(m.num_vertices(), 0);
    tmesh.is_dangling_wall_end.assign(m.num_vertices(), 0);
    for (V v : m.vertices()) {
      std::size_t degree = 0;
      for (H h : CGAL::halfedges_around_target(m.halfedge(v), m)) degree += r.arc[std::size_t(m.edge(h))];
      const std::size_t o = r.vertex_origin[std::size_t(v)];
      if (o != none && sectors.cone[o]) tmesh.is_cone[std::size_t(v)] = 1;
      if (o != none && sectors.dangling_end[o]) tmesh.is_dangling_wall_end[std::size_t(v)] = 1;
      if ((degree != 0 && degree != 2) || (o != none && sectors.stop[o] == 2)) tmesh.is_node[std::size_t(v)] = 1;
    }

    // patches: faces joined across edges that are not arcs, laid out in one chart each
    tmesh.patch_of_face.assign(m.num_faces(), none);
    tmesh.patches.clear();
    std::vector<Chart_transition> face_chart(m.num_faces());
    std::vector<std::size_t> bad_patches;
    std::vector<std::string> bad_reason;
    for (F f : m.faces()) {
      if (tmesh.patch_of_face[std::size_t(f)] != none) continue;
      const std::size_t id = tmesh.patches.size();
      tmesh.patches.emplace_back();
      Tmesh_patch& patch = tmesh.patches.back();
      std::vector<F> stack{f};
      tmesh.patch_of_face[std::size_t(f)] = id;
      face_chart[std::size_t(f)] = Chart_transition();
      bool consistent = true;
      while (!stack.empty()) {
        const F g = stack.back();
        stack.pop_back();
        patch.faces.push_back(std::size_t(g));
        for (H h : CGAL::halfedges_around_face(m.halfedge(g), m)) {
          const H o = m.opposite(h);
          if (m.is_border(o) || r.arc[std::size_t(m.edge(h))]) continue;
          const F n = m.face(o);
          // x in n's chart -> face(h)'s chart -> the patch's
          const Chart_transition t = face_chart[std::size_t(g)].after(r.across[std::size_t(h)].inverse());
          if (tmesh.patch_of_face[std::size_t(n)] == none) {
            tmesh.patch_of_face[std::size_t(n)] = id;
            face_chart[std::size_t(n)] = t;
            stack.push_back(n);
          } else if (!(face_chart[std::size_t(n)] == t)) {
            consistent = false;
          }
        }
      }
      if (!consistent) {
        bad_patches.push_back(id);
        bad_reason.push_back("it is not a disk (its charts disagree around a loop)");
      }
    }
    auto in_patch = [&](H h) {
      const F g = m.face(h);
      return face_chart[std::size_t(g)].apply(r.uv[std::size_t(h)]);
    };
    // the boundary of every patch: its halfedges on arcs (or the border), and the next one around
    // the target inside the patch
    auto next_boundary = [&](H h) {
      H k = m.next(h);
      while (!r.arc[std::size_t(m.edge(k))] && !m.is_border(m.opposite(k))) k = m.next(m.opposite(k));
      return k;
    };
    std::vector<char> on_boundary_loop(m.num_halfedges(), 0);
    std::vector<std::vector<std::vector<H>>> loops(tmesh.patches.size());
    for (H h : m.halfedges()) {
      if (m.is_border(h) || on_boundary_loop[std::size_t(h)]) continue;
      if (!r.arc[std::size_t(m.edge(h))] && !m.is_border(m.opposite(h))) continue;
      std::vector<H> loop;
      H k = h;
      do {
        on_boundary_loop[std::size_t(k)] = 1;
        loop.push_back(k);
        k = next_boundary(k);
      } while (k != h && loop.size() <= m.num_halfedges());
      loops[tmesh.patch_of_face[std::size_t(m.face(h))]].push_back(loop);
    }
    // corners: left turns of the boundary in the patch's chart
    tmesh.arcs.clear();
    tmesh.arc_of_edge.assign(m.num_edges(), none);
    std::vector<std::vector<H>> corner_halfedges(tmesh.patches.size()); // the first halfedge of each side
    for (std::size_t id = 0; id < tmesh.patches.size(); ++id) {
      if (std::find(bad_patches.begin(), bad_patches.end(), id) != bad_patches.end()) continue;
      if (loops[id].size() != 1) {
        bad_patches.push_back(id);
        bad_reason.push_back("it has " + std::to_string(loops[id].size()) + " boundary loops");
        continue;
      }
      const std::vector<H>& loop = loops[id].front();
      std::vector<H> corners;
      bool reflex = false;
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const H a = loop[(i + loop.size() - 1) % loop.size()], b = loop[i];
        // direction of a and of b in the patch chart: each in its own face's chart, rotated (the
        // translations cancel)
        auto direction = [&](H g) {
          return internal::rotate(face_chart[std::size_t(m.face(g))].r, r.uv[std::size_t(g)] - r.uv[std::size_t(m.prev(g))]);
        };
        const Exact_point da = direction(a), db = direction(b);
        const int turn = internal::cross_sign(da, db);
        if (turn > 0) corners.push_back(b);
        else if (turn < 0 || internal::dot_sign(da, db) < 0) reflex = true;
      }
      if (reflex || corners.size() != 4) {
        bad_patches.push_back(id);
        bad_reason.push_back(reflex ? "its boundary turns right" : "it has " + std::to_string(corners.size()) + " corners");
        continue;
      }
      corner_halfedges[id] = corners;
      for (H c : corners) tmesh.is_node[std::size_t(m.source(c))] = 1;
    }
    if (!bad_patches.empty()) {
      // a seed inside each: an original vertex of the patch off every arc; where there is none, a
      // band between walls (a cylinder of the rotor between two feature circles, one triangle
      // across) that no trace crosses, a trace from a wall vertex of it across the band cuts it
      // into a disk
      std::size_t added = 0;
      auto seed_patch = [&](std::size_t b, auto&& eligible, const std::vector<char>* walls) {
        for (std::size_t fi : tmesh.patches[b].faces)
          for (H h : CGAL::halfedges_around_face(m.halfedge(F(static_cast<typename Mesh::size_type>(fi))), m)) {
            const V v = m.target(h);
            const std::size_t o = r.vertex_origin[std::size_t(v)];
            if (o == none || !eligible(v, o)) continue;
            const auto seeds = internal::seed_starts(*charts, V(static_cast<typename Mesh::size_type>(o)), walls);
            if (seeds.empty()) continue;
            starts.insert(starts.end(), seeds.begin(), seeds.end());
            sectors.stop[o] = 2;
            ++report.seeds;
            ++added;
            return true;
          }
        return false;
      };
      auto off_the_arcs = [&](V v, std::size_t o) {
        if (sectors.stop[o] || m.is_border(v)) return false;
        for (H k : CGAL::halfedges_around_target(m.halfedge(v), m))
          if (r.arc[std::size_t(m.edge(k))]) return false;
        return true;
      };
      auto on_a_wall = [&](V, std::size_t o) { return sectors.stop[o] == 1; };
      for (std::size_t b : bad_patches)
        if (!seed_patch(b, off_the_arcs, nullptr)) seed_patch(b, on_a_wall, &wall);
      if (added == 0 || round >= options.max_retraces)
        return fail("patch " + std::to_string(bad_patches.front()) + " of the T-mesh is not a rectangle: " + bad_reason.front() +
                    (added == 0 ? " and has no vertex for a seed" : " after " + std::to_string(round) + " rounds of seeds"));
      ++report.retraces;
      continue;
    }

    // arcs: chains of arc edges between nodes, walked along each patch side from its corner 0; an
    // arc met a second time is the other side of one made from another patch (or another side of
    // this one)
    for (std::size_t id = 0; id < tmesh.patches.size(); ++id) {
      Tmesh_patch& patch = tmesh.patches[id];
      const std::vector<H>& loop = loops[id].front();
      const std::size_t at = std::size_t(std::find(loop.begin(), loop.end(), corner_halfedges[id][0]) - loop.begin());
      int side = -1;
      std::size_t current = none; // the arc this walk is making
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const H h = loop[(at + i) % loop.size()];
        const V s = m.source(h);
        if (std::find(corner_halfedges[id].begin(), corner_halfedges[id].end(), h) != corner_halfedges[id].end()) {
          ++side;
          patch.corners[std::size_t(side)] = std::size_t(s);
          current = none;
        }
        if (tmesh.is_node[std::size_t(s)]) current = none;
        const std::size_t e = std::size_t(m.edge(h));
        std::vector<std::size_t>& list = patch.sides[std::size_t(side)];
        const std::size_t existing = tmesh.arc_of_edge[e];
        if (existing != none) {
          current = none;
          if (!list.empty() && list.back() == existing) continue;
          Tmesh_arc& a = tmesh.arcs[existing];
          if (a.patch[0] == id && a.side[0] == side) continue;
          if (a.patch[1] != none)
            return fail("arc " + std::to_string(existing) + " of the T-mesh borders more than two patch sides");
          a.patch[1] = id;
          a.side[1] = side;
          list.push_back(existing);
          continue;
        }
        if (current == none) {
          current = tmesh.arcs.size();
          tmesh.arcs.emplace_back();
          tmesh.arcs.back().from = std::size_t(s);
          tmesh.arcs.back().patch[0] = id;
          tmesh.arcs.back().side[0] = side;
          list.push_back(current);
        }
        Tmesh_arc& a = tmesh.arcs[current];
        a.halfedges.push_back(std::size_t(h));
        a.to = std::size_t(m.target(h));
        a.wall = a.wall || r.wall[e];
        tmesh.arc_of_edge[e] = current;
      }
      // the chart: the patch's corner 0 at the origin, side 0 along +u
      const H c0 = corner_halfedges[id][0];
      const Exact_point origin = face_chart[std::size_t(m.face(c0))].apply(r.uv[std::size_t(m.prev(c0))]);
      const Exact_point direction = in_patch(c0) - origin;
      const int quarter = internal::axis_of(direction).first == 0 ? (internal::axis_of(direction).second > 0 ? 0 : 2)
                                                                  : (internal::axis_of(direction).second > 0 ? 3 : 1);
      Chart_transition normalize;
      normalize.r = quarter;
      normalize.t = internal::rotate(quarter, Exact_point{-origin.x, -origin.y});
      patch.chart.clear();
      for (std::size_t fi : patch.faces) patch.chart.push_back(normalize.after(face_chart[fi]));
    }
    // lengths, and the check that the sides are straight and opposite sides equal
    // an arc's halfedges all go one way along one axis of the patch chart (decided on the
    // intervals: the coordinates along an iso-line are rationals, and a difference of two allocates),
    // so its length is the distance of its ends, nodes whose coordinates are doubles; otherwise the
    // sum of its pieces
    using Interval = CGAL::Interval_nt<>;
    auto one_way = [&](const Tmesh_arc& a, int& axis, int& sign) {
      axis = -1;
      for (std::size_t hi : a.halfedges) {
        const H h(static_cast<typename Mesh::size_type>(hi));
        const Exact_point &p = r.uv[std::size_t(m.prev(h))], &q = r.uv[std::size_t(h)];
        int fixed = -1;
        if (p.x == q.x) fixed = 0;
        else if (p.y == q.y) fixed = 1;
        else return false;
        const Interval d = Interval(CGAL::to_interval(q[1 - fixed])) - Interval(CGAL::to_interval(p[1 - fixed]));
        if (!(d.inf() > 0) && !(d.sup() < 0)) return false;
        // that direction in the patch chart
        Exact_point v{Exact(0), Exact(0)};
        v[1 - fixed] = Exact(d.inf() > 0 ? 1. : -1.);
        const Exact_point w = internal::rotate(face_chart[std::size_t(m.face(h))].r, v);
        const int w_axis = w.x != 0 ? 0 : 1, w_sign = CGAL::sign(w[w_axis]);
        if (axis == -1) {
          axis = w_axis;
          sign = w_sign;
        } else if (axis != w_axis || sign != w_sign) {
          return false;
        }
      }
      return axis != -1;
    };
    for (Tmesh_arc& a : tmesh.arcs) {
      a.length = Exact(0);
      int axis = -1, sign = 0;
      if (one_way(a, axis, sign)) {
        const H first(static_cast<typename Mesh::size_type>(a.halfedges.front()));
        const H last(static_cast<typename Mesh::size_type>(a.halfedges.back()));
        const Exact_point start = face_chart[std::size_t(m.face(first))].apply(r.uv[std::size_t(m.prev(first))]);
        const Exact_point d = in_patch(last) - start;
        a.length = sign > 0 ? d[axis] : -d[axis];
      } else {
        for (std::size_t hi : a.halfedges) {
          const H h(static_cast<typename Mesh::size_type>(hi));
          const Exact_point d = r.uv[std::size_t(h)] - r.uv[std::size_t(m.prev(h))];
          a.length += CGAL::abs(d.x) + CGAL::abs(d.y);
        }
      }
      a.length_double = CGAL::to_double(a.length);
    }
    for (std::size_t id = 0; id < tmesh.patches.size(); ++id) {
      Tmesh_patch& patch = tmesh.patches[id];
      std::array<Exact, 4> sum{Exact(0), Exact(0), Exact(0), Exact(0)};
      for (int s = 0; s < 4; ++s)
        for (std::size_t a : patch.sides[std::size_t(s)]) sum[std::size_t(s)] += tmesh.arcs[a].length;
      if (sum[0] != sum[2] || sum[1] != sum[3])
        return fail("patch " + std::to_string(id) + " of the T-mesh has opposite sides of different lengths (" +
                    std::to_string(CGAL::to_double(sum[0])) + ", " + std::to_string(CGAL::to_double(sum[2])) + "; " +
                    std::to_string(CGAL::to_double(sum[1])) + ", " + std::to_string(CGAL::to_double(sum[3])) +
                    "): the map is not exactly seamless");
      patch.width = sum[0];
      patch.height = sum[1];
    }
    tmesh.nodes.clear();
    for (V v : m.vertices())
      if (tmesh.is_node[std::size_t(v)]) tmesh.nodes.push_back(std::size_t(v));
    report.nodes = tmesh.nodes.size();
    report.arcs = tmesh.arcs.size();
    report.patches = tmesh.patches.size();
    for (const Tmesh_arc& a : tmesh.arcs) report.wall_arcs += a.wall;
    report.seconds_patches += seconds_since(clock);
    break;
  }
  report.ok = true;
  report.seconds = seconds_since(start);
  return report;
}

#ifdef CGAL_PENNER_PARAMETERIZATION_COMPILED
// compiled in CGAL::Penner_parameterization_compiled (internal/compiled_library.h)
extern template Tmesh_report compute_tmesh<internal::compiled::Point, internal::compiled::Uv_map>(const internal::compiled::Mesh&, internal::compiled::Uv_map, Tmesh<internal::compiled::Point>&,
                                                                   const Tmesh_options<internal::compiled::Point>&);
#endif

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_QUADS_COMPUTE_TMESH_H
