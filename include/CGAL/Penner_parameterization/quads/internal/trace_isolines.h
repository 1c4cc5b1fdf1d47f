// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_TRACE_ISOLINES_H
#define CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_TRACE_ISOLINES_H

#include <CGAL/Penner_parameterization/quads/internal/exact_charts.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

/// A piece of an iso-line inside one face (or along one of its edges), in the face's chart: the
/// points with x[fixed] == c and x[1 - fixed] in [lo, hi].
struct Trace_segment
{
  std::size_t trace = 0;
  int fixed = 0;
  Exact c, lo, hi;
  int sign = 1;                            ///< the trace moves from lo to hi (+1) or back (-1)
  std::size_t along = std::size_t(-1);     ///< the halfedge of the face it runs along; none inside
  double start_distance = 0., end_distance = 0.;
  /// per end (lo, hi): the halfedge of the face on whose edge the end lies inside, where the trace
  /// crossed that edge (none otherwise: a vertex, a point inside the face, or not known), and the
  /// end's parameter along halfedge(edge, 0), so that the refinement need not find them again
  std::array<std::size_t, 2> end_halfedge{{std::size_t(-1), std::size_t(-1)}};
  std::array<Exact, 2> end_parameter{{Exact(0), Exact(0)}};
};

/// why a trace stopped
enum class Trace_stop
{
  node,      ///< at a cone, a corner of the walls or a seed
  wall,      ///< on a feature or boundary edge, or at a vertex of one
  trace,     ///< on another trace (a T-junction)
  head_on,   ///< against another trace on the same line, coming the other way
  vertex,    ///< at a vertex another trace passed through
  limit      ///< the step limit
};

/// A start of a trace: a vertex, the face whose chart the direction is given in, the direction
/// (an axis and a sign), and the halfedge of that face it runs along when it leaves along an edge
struct Trace_start
{
  std::size_t vertex = 0, face = 0;
  int moving = 0, sign = 1;
  std::size_t along = std::size_t(-1);
};

struct Trace_result
{
  std::vector<std::vector<Trace_segment>> segments; ///< per face
  std::vector<Trace_start> starts;                  ///< one per trace
  std::vector<Trace_stop> stops;                    ///< one per trace
  std::vector<double> lengths;                      ///< parametric length of each trace
  std::size_t steps = 0;
};

/// The iso-lines through the singular points of an exactly seamless map (Campen, Bommes and Kobbelt
/// 2015; Myles, Pietroni and Zorin 2014), traced in exact arithmetic: every side-of-line, crossing
/// and through-vertex decision is made on the exact uv (doubles) and the rational points derived
/// from them, so the traces partition the surface (manual, section PennerTmesh).
///
/// The traces advance together, ordered by their parametric length (a motorcycle graph: the one that
/// gets to a crossing first goes on), one face at a time, and stop at a node, a wall (a feature or
/// boundary edge, or a vertex on one), another trace, or a vertex another trace went through.
template <typename P>
class Isoline_tracer
{
public:
  using Mesh = CGAL::Surface_mesh<P>;
  using H = typename Mesh::Halfedge_index;
  using F = typename Mesh::Face_index;
  using V = typename Mesh::Vertex_index;
  using E = typename Mesh::Edge_index;

  /// `wall[e]`: edge e stops the traces (features on iso-lines, boundary); `stop_vertex[v]`: 2 when
  /// v is a node (a cone, a corner of the walls, a seed), 1 when it is on a wall, 0 otherwise
  Isoline_tracer(const Exact_charts<P>& charts, std::vector<char> wall, std::vector<char> stop_vertex)
      : m_charts(charts), m_mesh(charts.mesh()), m_wall(std::move(wall)), m_stop(std::move(stop_vertex))
  {
  }

  Trace_result trace(const std::vector<Trace_start>& starts, std::size_t max_steps)
  {
    Trace_result result;
    result.segments.assign(m_mesh.num_faces(), {});
    result.starts = starts;
    result.stops.assign(starts.size(), Trace_stop::limit);
    result.lengths.assign(starts.size(), 0.);
    m_visited_by.assign(m_mesh.num_vertices(), std::size_t(-1));
    m_states.clear();
    std::priority_queue<std::pair<double, std::size_t>, std::vector<std::pair<double, std::size_t>>, std::greater<>> queue;
    for (std::size_t i = 0; i < starts.size(); ++i) {
      const Trace_start& s = starts[i];
      State state;
      state.face = F(static_cast<typename Mesh::size_type>(s.face));
      state.vertex = V(static_cast<typename Mesh::size_type>(s.vertex));
      state.p = m_charts.uv(m_charts.corner(state.face, state.vertex));
      state.moving = s.moving;
      state.sign = s.sign;
      state.kind = s.along == std::size_t(-1) ? Kind::from_vertex : Kind::along_edge;
      state.along = H(static_cast<typename Mesh::size_type>(s.along));
      m_states.push_back(state);
      queue.push({0., i});
    }
    while (!queue.empty()) {
      const std::size_t id = queue.top().second;
      queue.pop();
      State& s = m_states[id];
      if (!s.active) continue;
      if (result.steps >= max_steps) {
        s.active = false;
        result.stops[id] = Trace_stop::limit;
        continue;
      }
      ++result.steps;
      step(id, result);
      result.lengths[id] = m_states[id].distance;
      if (m_states[id].active) queue.push({m_states[id].distance, id});
    }
    return result;
  }

private:
  enum class Kind { from_vertex, on_edge, along_edge };
  struct State
  {
    F face;
    Exact_point p;
    int moving = 0, sign = 1;
    Kind kind = Kind::from_vertex;
    V vertex; // kind from_vertex
    H along;  // kind along_edge: the halfedge of `face` it runs along
    H entry;  // kind on_edge: the halfedge of `face` whose edge p is on, and p's parameter along halfedge(edge, 0)
    Exact entry_parameter;
    double distance = 0.;
    bool active = true;
  };

  // the first hit of the segment of trace `id` on x[fixed] == c from m0 to m1 by the segments
  // recorded in face f: its moving coordinate and the segment hit (face, index), if any
  struct Hit
  {
    bool found = false;
    Exact at;
    std::size_t index = 0;
    bool collinear = false;
  };
  Hit first_hit(const Trace_result& result, F f, std::size_t id, int fixed, const Exact& c, const Exact& m0,
                const Exact& m1, int sign, bool starts_at_vertex, double start_distance) const
  {
    Hit best;
    const Exact lo = sign > 0 ? m0 : m1, hi = sign > 0 ? m1 : m0;
    const std::vector<Trace_segment>& recorded = result.segments[std::size_t(f)];
    for (std::size_t k = 0; k < recorded.size(); ++k) {
      const Trace_segment& r = recorded[k];
      if (r.trace == id && r.end_distance == start_distance) continue; // the piece before this one
      Exact at;
      bool collinear = false;
      if (r.fixed != fixed) {
        // r lies on x[1 - fixed] == r.c: it crosses this line at moving coordinate r.c
        if (r.c < lo || r.c > hi || c < r.lo || c > r.hi) continue;
        at = r.c;
      } else {
        if (r.c != c || r.hi < lo || r.lo > hi) continue;
        at = sign > 0 ? (r.lo > m0 ? r.lo : m0) : (r.hi < m0 ? r.hi : m0);
        collinear = true;
      }
      // the traces leaving the same vertex touch at their start; a trace that went through the vertex
      // before has already stopped this one there (`arrive_at_vertex()`)
      if (starts_at_vertex && at == m0) continue;
      const Exact progress = sign > 0 ? at - m0 : m0 - at;
      if (!best.found || progress < (sign > 0 ? best.at - m0 : m0 - best.at)) {
        best.found = true;
        best.at = at;
        best.index = k;
        best.collinear = collinear;
      }
    }
    return best;
  }

  void record(Trace_result& result, F f, std::size_t id, int fixed, const Exact& c, const Exact& m0, const Exact& m1,
              int sign, std::size_t along, double d0, double d1)
  {
    Trace_segment s;
    s.trace = id;
    s.fixed = fixed;
    s.c = c;
    s.lo = sign > 0 ? m0 : m1;
    s.hi = sign > 0 ? m1 : m0;
    s.sign = sign;
    s.along = along;
    s.start_distance = d0;
    s.end_distance = d1;
    result.segments[std::size_t(f)].push_back(s);
  }

  // stops trace id; when it ran into the front of an active trace coming the other way on the
  // same line, that one stops too (they meet)
  void stop_at_hit(Trace_result& result, F f, std::size_t id, const Hit& hit, int sign)
  {
    const Trace_segment& r = result.segments[std::size_t(f)][hit.index];
    Trace_stop why = Trace_stop::trace;
    // r is the front of its trace when it is that trace's last piece
    if (hit.collinear && r.sign != sign && m_states[r.trace].active && r.end_distance == m_states[r.trace].distance) {
      why = Trace_stop::head_on;
      m_states[r.trace].active = false;
      result.stops[r.trace] = Trace_stop::head_on;
    }
    m_states[id].active = false;
    result.stops[id] = why;
  }

  // one face (or one edge) of trace id
  void step(std::size_t id, Trace_result& result)
  {
    State& s = m_states[id];
    const int fixed = 1 - s.moving;
    const Exact c = s.p[fixed];
    const Exact m0 = s.p[s.moving];
    const double d0 = s.distance;
    if (s.kind == Kind::along_edge) {
      const H a = s.along;
      const Exact_point& q = m_charts.uv(a); // target(a) in face(a)
      const Exact m1 = q[s.moving];
      // the edge is in two faces: the first hit in either
      Hit hit = first_hit(result, s.face, id, fixed, c, m0, m1, s.sign, true, d0);
      F hit_face = s.face;
      const H o = m_mesh.opposite(a);
      Exact_point po, qo;
      int moving_o = s.moving, sign_o = s.sign;
      if (!m_mesh.is_border(o)) {
        const Chart_transition& t = m_charts.across(a);
        po = t.apply(s.p);
        qo = t.apply(q);
        const auto axis = axis_of(t.apply_to_vector(axis_direction(s.moving, s.sign)));
        moving_o = axis.first;
        sign_o = axis.second;
        const Hit other = first_hit(result, m_mesh.face(o), id, 1 - moving_o, po[1 - moving_o], po[moving_o], qo[moving_o], sign_o,
                                    true, d0);
        if (other.found) {
          const Exact progress_other = sign_o > 0 ? other.at - po[moving_o] : po[moving_o] - other.at;
          const Exact progress = hit.found ? (s.sign > 0 ? hit.at - m0 : m0 - hit.at) : Exact(0);
          if (!hit.found || progress_other < progress) {
            // the same point in face(a)'s chart
            Exact_point at_o = po;
            at_o[moving_o] = other.at;
            const Exact_point back = t.inverse().apply(at_o);
            hit = other;
            hit.at = back[s.moving];
            hit_face = m_mesh.face(o);
          }
        }
      }
      const Exact end = hit.found ? hit.at : m1;
      const double d1 = d0 + std::abs(CGAL::to_double(end - m0));
      record(result, s.face, id, fixed, c, m0, end, s.sign, std::size_t(a), d0, d1);
      if (!m_mesh.is_border(o)) {
        Exact_point end_point = s.p;
        end_point[s.moving] = end;
        const Exact_point end_o = m_charts.across(a).apply(end_point);
        record(result, m_mesh.face(o), id, 1 - moving_o, po[1 - moving_o], po[moving_o], end_o[moving_o], sign_o, std::size_t(o),
               d0, d1);
      }
      s.distance = d1;
      if (hit.found) {
        // the hit segment is in hit_face; the index refers to that face's list before this record
        stop_at_hit(result, hit_face, id, hit, hit_face == s.face ? s.sign : sign_o);
        return;
      }
      arrive_at_vertex(id, result, s.face, m_mesh.target(a));
      return;
    }

    // inside face s.face: the exit of the line in the direction of motion
    const F f = s.face;
    const H h0 = m_mesh.halfedge(f);
    const H corners[3] = {h0, m_mesh.next(h0), m_mesh.next(m_mesh.next(h0))};
    bool found = false;
    Exact best;
    int exit_vertex = -1; // index of the corner, or -1
    H exit_edge;          // the halfedge whose edge is crossed
    for (int i = 0; i < 3; ++i) {
      const Exact_point& a = m_charts.uv(corners[i]);
      const Exact_point& b = m_charts.uv(corners[(i + 1) % 3]);
      const int sa = CGAL::sign(a[fixed] - c), sb = CGAL::sign(b[fixed] - c);
      if (sa == 0) {
        const Exact m = a[s.moving];
        if ((s.sign > 0 ? m > m0 : m < m0) && (!found || (s.sign > 0 ? m > best : m < best))) {
          found = true;
          best = m;
          exit_vertex = i;
        }
      }
      if (sa * sb < 0) {
        const Exact m = a[s.moving] + (c - a[fixed]) * (b[s.moving] - a[s.moving]) / (b[fixed] - a[fixed]);
        if ((s.sign > 0 ? m > m0 : m < m0) && (!found || (s.sign > 0 ? m > best : m < best))) {
          found = true;
          best = m;
          exit_vertex = -1;
          exit_edge = corners[(i + 1) % 3]; // the halfedge from corner i to corner i + 1
        }
      }
    }
    if (!found)
      throw std::logic_error("iso-line tracing: trace " + std::to_string(id) + " does not cross face " +
                             std::to_string(std::size_t(f)) + " in its direction");
    const Hit hit = first_hit(result, f, id, fixed, c, m0, best, s.sign, s.kind == Kind::from_vertex, d0);
    const Exact end = hit.found ? hit.at : best;
    const double d1 = d0 + std::abs(CGAL::to_double(end - m0));
    record(result, f, id, fixed, c, m0, end, s.sign, std::size_t(-1), d0, d1);
    Exact exit_parameter(0);
    {
      Trace_segment& recorded = result.segments[std::size_t(f)].back();
      const int start_end = s.sign > 0 ? 0 : 1; // m0 is lo when the trace moves up
      if (s.kind == Kind::on_edge) {
        recorded.end_halfedge[std::size_t(start_end)] = std::size_t(s.entry);
        recorded.end_parameter[std::size_t(start_end)] = s.entry_parameter;
      }
      if (!hit.found && exit_vertex < 0) {
        // from the end of halfedge(edge, 0) it starts at, on the fixed coordinate: a quotient of
        // two differences of doubles
        const bool canonical = exit_edge == m_mesh.halfedge(m_mesh.edge(exit_edge), 0);
        const Exact_point& a = m_charts.uv(canonical ? m_mesh.prev(exit_edge) : exit_edge);
        const Exact_point& b = m_charts.uv(canonical ? exit_edge : m_mesh.prev(exit_edge));
        exit_parameter = (c - a[fixed]) / (b[fixed] - a[fixed]);
        recorded.end_halfedge[std::size_t(1 - start_end)] = std::size_t(exit_edge);
        recorded.end_parameter[std::size_t(1 - start_end)] = exit_parameter;
      }
    }
    s.distance = d1;
    if (hit.found) {
      stop_at_hit(result, f, id, hit, s.sign);
      return;
    }
    Exact_point exit_point = s.p;
    exit_point[s.moving] = best;
    if (exit_vertex >= 0) {
      arrive_at_vertex(id, result, f, m_mesh.target(corners[exit_vertex]));
      return;
    }
    const E e = m_mesh.edge(exit_edge);
    if (m_mesh.is_border(e) || m_wall[std::size_t(e)]) {
      s.active = false;
      result.stops[id] = Trace_stop::wall;
      return;
    }
    const Chart_transition& t = m_charts.across(exit_edge);
    s.face = m_mesh.face(m_mesh.opposite(exit_edge));
    s.p = t.apply(exit_point);
    s.entry = m_mesh.opposite(exit_edge);
    s.entry_parameter = exit_parameter;
    const auto axis = axis_of(t.apply_to_vector(axis_direction(s.moving, s.sign)));
    s.moving = axis.first;
    s.sign = axis.second;
    s.kind = Kind::on_edge;
  }

  // trace id arrives at vertex v, in the chart of face f: it stops there, or goes on into the face
  // (or along the edge) of v that holds its direction
  void arrive_at_vertex(std::size_t id, Trace_result& result, F f, V v)
  {
    State& s = m_states[id];
    if (m_stop[std::size_t(v)] || m_mesh.is_border(v)) {
      s.active = false;
      result.stops[id] = m_stop[std::size_t(v)] == 2 ? Trace_stop::node : Trace_stop::wall;
      return;
    }
    if (m_visited_by[std::size_t(v)] != std::size_t(-1)) {
      s.active = false;
      result.stops[id] = Trace_stop::vertex;
      return;
    }
    m_visited_by[std::size_t(v)] = id;
    const H start = m_charts.corner(f, v);
    Exact_point d = axis_direction(s.moving, s.sign);
    H h = start;
    do {
      const Exact_point& w = m_charts.uv(h);
      const Exact_point e1 = m_charts.uv(m_mesh.next(h)) - w, e2 = m_charts.uv(m_mesh.prev(h)) - w;
      const int c1 = cross_sign(e1, d), c2 = cross_sign(d, e2);
      if (c1 > 0 && c2 > 0) {
        s.face = m_mesh.face(h);
        s.p = w;
        s.vertex = v;
        std::tie(s.moving, s.sign) = axis_of(d);
        s.kind = Kind::from_vertex;
        return;
      }
      if (c1 == 0 && dot_sign(e1, d) > 0) {
        s.face = m_mesh.face(h);
        s.p = w;
        s.along = m_mesh.next(h);
        std::tie(s.moving, s.sign) = axis_of(d);
        s.kind = Kind::along_edge;
        return;
      }
      // to the next corner around v, across the edge next(h)
      d = m_charts.across(m_mesh.next(h)).apply_to_vector(d);
      h = m_mesh.opposite(m_mesh.next(h));
    } while (h != start);
    throw std::logic_error("iso-line tracing: no face of vertex " + std::to_string(std::size_t(v)) +
                           " holds the direction of trace " + std::to_string(id));
  }

  const Exact_charts<P>& m_charts;
  const Mesh& m_mesh;
  std::vector<char> m_wall, m_stop;
  std::vector<std::size_t> m_visited_by;
  std::vector<State> m_states;
};

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_TRACE_ISOLINES_H
