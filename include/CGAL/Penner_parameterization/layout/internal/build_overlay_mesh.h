// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_LAYOUT_INTERNAL_BUILD_OVERLAY_MESH_H
#define CGAL_PENNER_PARAMETERIZATION_LAYOUT_INTERNAL_BUILD_OVERLAY_MESH_H

#include <CGAL/Penner_parameterization/layout/internal/Overlay_tracker.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

constexpr std::size_t overlay_no_index = static_cast<std::size_t>(-1);

/// conversion of the layout number types to double (CGAL's `to_double` does not know MPFR numbers)
template <typename FT>
double layout_to_double(const FT& x)
{
  return static_cast<double>(x);
}

/// The common refinement of the input faces and the final Delaunay triangles, triangulated, as a
/// polygon soup: every triangle lies in one input face and in one final triangle, and carries the uv
/// of its corners in a chart of that final triangle (its shape, not yet its place in the plane).
template <typename FT>
struct Overlay_soup
{
  std::vector<std::array<double, 3>> points;       ///< 3D positions
  std::vector<std::size_t> vertex_input_vertex;    ///< input vertex, or overlay_no_index if inserted
  std::vector<std::size_t> vertex_input_edge;      ///< input edge of an inserted vertex
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::array<std::array<FT, 2>, 3>> local_uv; ///< per triangle corner
  std::vector<std::size_t> triangle_input_face;
  std::vector<std::array<std::size_t, 3>> triangle_edge_input_edge; ///< edge (c, c+1): input edge or no index
  std::size_t regions = 0;
};

/// the corner positions of final triangle `f` in a chart: source(h0) at the origin, target(h0) on the
/// positive x axis, h0 = face_halfedge(f); `uv[r]` is the position of target(h_r)
template <typename FT>
void final_triangle_chart(const Halfedge_connectivity& conn, const std::vector<FT>& lambda, int f,
                          int halfedge_out[3], std::array<FT, 2> uv[3])
{
  using std::exp;
  using std::sqrt;
  const int h0 = conn.face_halfedge(f), h1 = conn.next(h0), h2 = conn.next(h1);
  halfedge_out[0] = h0;
  halfedge_out[1] = h1;
  halfedge_out[2] = h2;
  const FT a = exp(lambda[Halfedge_connectivity::edge(h0)] / FT(2));
  const FT b = exp(lambda[Halfedge_connectivity::edge(h1)] / FT(2));
  const FT c = exp(lambda[Halfedge_connectivity::edge(h2)] / FT(2));
  // third corner target(h1): distance c from the origin, b from (a, 0); Kahan's area formula keeps
  // thin triangles accurate
  FT s[3] = {a, b, c};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2 - i; ++j)
      if (s[j] < s[j + 1]) std::swap(s[j], s[j + 1]);
  const FT p = (s[0] + (s[1] + s[2])) * (s[2] - (s[0] - s[1])) * (s[2] + (s[0] - s[1])) * (s[0] + (s[1] - s[2]));
  const FT area4 = p > FT(0) ? sqrt(p) : FT(0); // 4 * area
  const FT x = (a * a + c * c - b * b) / (FT(2) * a);
  const FT y = area4 / (FT(2) * a);
  uv[0] = {a, FT(0)};
  uv[1] = {x, y};
  uv[2] = {FT(0), FT(0)};
}

/// Builds the overlay of the input faces listed by `output_face` (faces of the initial connectivity)
/// with the final triangulation of `tracker`. `source_vertex`, `source_edge`, `source_face` map ids of
/// the initial connectivity to the input mesh, `points` are the input positions. The final triangles
/// are drawn with `chart_lambda` when given (the coordinates the solver measured its angles on, so
/// that the uv angle sums are the solver's), else with the tracker's own.
template <typename FT>
Overlay_soup<FT> build_overlay_soup(const Halfedge_connectivity& initial, const Overlay_tracker<FT>& tracker,
                                    const std::vector<int>& output_face, const std::vector<int>& source_vertex,
                                    const std::vector<int>& source_edge, const std::vector<int>& source_face,
                                    const std::vector<std::array<double, 3>>& points,
                                    const std::vector<FT>* chart_lambda = nullptr)
{
  using Conn = Halfedge_connectivity;
  const Conn& fin = tracker.connectivity();
  const std::vector<FT>& lambda = chart_lambda ? *chart_lambda : tracker.lambdas();
  Overlay_soup<FT> soup;

  // output vertices: input vertices first (only those used), then the crossings on output curves
  std::vector<std::size_t> vertex_of_source(points.size(), overlay_no_index);
  std::vector<std::size_t> vertex_of_node;
  auto source_vertex_id = [&](int v) {
    const int s = source_vertex[v];
    if (vertex_of_source[s] == overlay_no_index) {
      vertex_of_source[s] = soup.points.size();
      soup.points.push_back(points[s]);
      soup.vertex_input_vertex.push_back(static_cast<std::size_t>(s));
      soup.vertex_input_edge.push_back(overlay_no_index);
    }
    return vertex_of_source[s];
  };
  // index of every node on its edge, and the per-face position scratch
  std::size_t max_node = 0;
  for (int x = 0; x < fin.number_of_edges(); ++x)
    for (const int n : tracker.edge_nodes(x)) max_node = (std::max)(max_node, static_cast<std::size_t>(n) + 1);
  std::vector<int> index_on_edge(max_node, -1), position(max_node, -1), position_stamp(max_node, -1);
  vertex_of_node.assign(max_node, overlay_no_index);
  for (int x = 0; x < fin.number_of_edges(); ++x) {
    const auto& nodes = tracker.edge_nodes(x);
    for (std::size_t r = 0; r < nodes.size(); ++r) index_on_edge[nodes[r]] = static_cast<int>(r);
  }
  auto node_vertex_id = [&](int n) {
    if (vertex_of_node[n] == overlay_no_index) {
      const auto& node = tracker.node(n);
      const int c = node.curve;
      const std::array<double, 3>& p0 = points[source_vertex[tracker.curve_start(c)]];
      const std::array<double, 3>& p1 = points[source_vertex[tracker.curve_end(c)]];
      const double s = layout_to_double(tracker.curve_parameter(n));
      vertex_of_node[n] = soup.points.size();
      soup.points.push_back({(1. - s) * p0[0] + s * p1[0], (1. - s) * p0[1] + s * p1[1], (1. - s) * p0[2] + s * p1[2]});
      soup.vertex_input_vertex.push_back(overlay_no_index);
      soup.vertex_input_edge.push_back(static_cast<std::size_t>(source_edge[c]));
    }
    return vertex_of_node[n];
  };

  struct Point_ref
  {
    int node = -1;   // node id, or -1 for a corner
    int vertex = -1; // initial vertex of a corner
    int side = -1;   // 0..2: side of the face the point lies on (a corner: the side it starts)
  };
  struct Chord
  {
    int to = -1;
    int halfedge = -1; // final halfedge along the chord, in the direction from this point
  };
  struct Step
  {
    bool chord = false;
    int side = -1;     // arc: side of the face
    int halfedge = -1; // chord: final halfedge in the traversal direction
  };

  for (std::size_t fi = 0; fi < output_face.size(); ++fi) {
    const int F = output_face[fi];
    const int hq[3] = {initial.face_halfedge(F), initial.next(initial.face_halfedge(F)),
                       initial.next(initial.next(initial.face_halfedge(F)))};
    const int corner_vertex[3] = {initial.source(hq[0]), initial.source(hq[1]), initial.source(hq[2])};
    if (corner_vertex[0] == corner_vertex[1] || corner_vertex[1] == corner_vertex[2] || corner_vertex[0] == corner_vertex[2])
      throw std::invalid_argument("overlay: an input face with a repeated vertex");
    std::vector<Point_ref> pts;
    int corner_position[3];
    for (int q = 0; q < 3; ++q) {
      corner_position[q] = static_cast<int>(pts.size());
      pts.push_back(Point_ref{-1, corner_vertex[q], q});
      const int c = Conn::edge(hq[q]);
      std::vector<int> along;
      for (int n = tracker.first_node(c); n >= 0; n = tracker.node(n).next) along.push_back(n);
      if (hq[q] & 1) std::reverse(along.begin(), along.end());
      for (const int n : along) {
        position[n] = static_cast<int>(pts.size());
        position_stamp[n] = F;
        pts.push_back(Point_ref{n, -1, q});
      }
    }
    const int m = static_cast<int>(pts.size());
    auto corner_of_vertex = [&](int v) {
      for (int q = 0; q < 3; ++q)
        if (corner_vertex[q] == v) return corner_position[q];
      throw std::logic_error("overlay: a final edge leaves an input face at a vertex not of the face");
    };

    // chords: the final edge through each crossing, followed into the face
    std::vector<std::vector<Chord>> chords(m);
    for (int p = 0; p < m; ++p) {
      if (pts[p].node < 0) continue;
      const auto& node = tracker.node(pts[p].node);
      const int x = node.edge;
      const bool aligned = (hq[pts[p].side] & 1) == 0;
      const bool enters_even = node.enters == 2 * x;
      const bool increasing = aligned ? !enters_even : enters_even;
      const int r = index_on_edge[pts[p].node] + (increasing ? 1 : -1);
      const auto& nodes = tracker.edge_nodes(x);
      int w;
      if (r >= 0 && r < static_cast<int>(nodes.size())) {
        if (position_stamp[nodes[r]] != F)
          throw std::logic_error("overlay: a final edge leaves an input face through another face's curve");
        w = position[nodes[r]];
      } else {
        w = corner_of_vertex(increasing ? fin.target(2 * x) : fin.source(2 * x));
      }
      const int g = increasing ? 2 * x : 2 * x + 1;
      chords[p].push_back(Chord{w, g});
      if (pts[w].node < 0) chords[w].push_back(Chord{p, g ^ 1});
    }
    for (int p = 0; p < m; ++p) {
      if (pts[p].node >= 0 && chords[p].size() != 1) throw std::logic_error("overlay: crossing without a chord");
      for (const Chord& ch : chords[p]) {
        const int offset = ((ch.to - p) % m + m) % m;
        if (offset < 2 || offset > m - 2) throw std::logic_error("overlay: a chord between neighbouring points");
      }
    }

    // regions: walk each unused boundary arc, turning at every point to the next edge clockwise
    std::vector<char> used_arc(m, 0);
    for (int start = 0; start < m; ++start) {
      if (used_arc[start]) continue;
      std::vector<int> region;
      std::vector<Step> steps; // steps[r]: from region[r] to region[r + 1]
      // the region starts with the arc start -> start + 1
      region.push_back(start);
      used_arc[start] = 1;
      {
        Step st;
        st.side = pts[start].side;
        steps.push_back(st);
      }
      int cur = (start + 1) % m, came = m - 1;
      for (int guard = 0; cur != start; ++guard) {
        if (guard > m) throw std::logic_error("overlay: a region walk does not close");
        region.push_back(cur);
        int best = came > 1 ? 1 : -1, best_chord = -1;
        for (std::size_t k = 0; k < chords[cur].size(); ++k) {
          const int off = ((chords[cur][k].to - cur) % m + m) % m;
          if (off < came && off > best) {
            best = off;
            best_chord = static_cast<int>(k);
          }
        }
        if (best < 0) throw std::logic_error("overlay: region walk found no way on");
        Step st;
        if (best_chord < 0) {
          if (used_arc[cur]) throw std::logic_error("overlay: boundary arc used twice");
          used_arc[cur] = 1;
          st.side = pts[cur].side;
          steps.push_back(st);
          cur = (cur + 1) % m;
          came = m - 1;
        } else {
          st.chord = true;
          st.halfedge = chords[cur][best_chord].halfedge;
          steps.push_back(st);
          const int w = chords[cur][best_chord].to;
          came = ((cur - w) % m + m) % m;
          cur = w;
        }
      }
      if (cur != start || region.size() < 3) throw std::logic_error("overlay: a region does not close");
      ++soup.regions;
      const int k = static_cast<int>(region.size());

      // the final halfedge of T (the final triangle holding the region) seen at each crossing
      auto node_side_halfedge = [&](int r) {
        const auto& node = tracker.node(pts[region[r]].node);
        const Step& leave = steps[r];
        const Step& enter = steps[(r + k - 1) % k];
        const int q = pts[region[r]].side;
        const bool aligned = (hq[q] & 1) == 0;
        if (!leave.chord) return aligned ? node.enters : node.enters ^ 1;  // forward along side q
        if (!enter.chord) return aligned ? node.enters ^ 1 : node.enters;  // backward along side q
        throw std::logic_error("overlay: a crossing between two chords");
      };
      // T from the first step
      int T = -1;
      {
        const Step& s0 = steps[0];
        if (s0.chord) T = fin.face(s0.halfedge);
        else if (pts[region[0]].node >= 0) T = fin.face(node_side_halfedge(0));
        else if (pts[region[1]].node >= 0) T = fin.face(node_side_halfedge(1));
        else {
          const int q = pts[region[0]].side;
          const int ch = tracker.coincident_halfedge(Conn::edge(hq[q]));
          if (ch < 0) throw std::logic_error("overlay: an arc without crossings is not an edge");
          T = fin.face((hq[q] & 1) ? ch ^ 1 : ch);
        }
      }
      int th[3];
      std::array<FT, 2> tuv[3];
      final_triangle_chart(fin, lambda, T, th, tuv);
      auto corner_uv_of = [&](int g) -> const std::array<FT, 2>& { // uv of target(g), g in T
        for (int r = 0; r < 3; ++r)
          if (th[r] == g) return tuv[r];
        throw std::logic_error("overlay: region and final triangle disagree");
      };
      std::vector<std::array<FT, 2>> ruv(k);
      std::vector<std::size_t> rid(k);
      for (int r = 0; r < k; ++r) {
        const Point_ref& pr = pts[region[r]];
        if (pr.node >= 0) {
          const int g = node_side_halfedge(r);
          const auto& node = tracker.node(pr.node);
          const FT tau = (g & 1) ? FT(1) - node.t : node.t;
          const std::array<FT, 2>& u0 = corner_uv_of(fin.prev(g));
          const std::array<FT, 2>& u1 = corner_uv_of(g);
          ruv[r] = {(FT(1) - tau) * u0[0] + tau * u1[0], (FT(1) - tau) * u0[1] + tau * u1[1]};
          rid[r] = node_vertex_id(pr.node);
        } else {
          const Step& leave = steps[r];
          const Step& enter = steps[(r + k - 1) % k];
          int g = -1; // a halfedge of T whose target is this corner
          if (leave.chord) g = fin.prev(leave.halfedge);
          else if (enter.chord) g = enter.halfedge;
          else if (pts[region[(r + 1) % k]].node >= 0) g = fin.next(node_side_halfedge((r + 1) % k));
          else if (pts[region[(r + k - 1) % k]].node >= 0) g = fin.next(node_side_halfedge((r + k - 1) % k));
          else {
            const int q = leave.side;
            const int ch = tracker.coincident_halfedge(Conn::edge(hq[q]));
            if (ch < 0) throw std::logic_error("overlay: an arc without crossings is not an edge");
            g = fin.prev((hq[q] & 1) ? ch ^ 1 : ch);
          }
          if (fin.face(g) != T || fin.target(g) != pr.vertex)
            throw std::logic_error("overlay: corner outside its final triangle");
          ruv[r] = corner_uv_of(g);
          rid[r] = source_vertex_id(pr.vertex);
        }
      }
      // input edge of each region edge (arcs lie on input edges, chords inside the face)
      std::vector<std::size_t> redge(k);
      for (int r = 0; r < k; ++r)
        redge[r] = steps[r].chord ? overlay_no_index
                                  : static_cast<std::size_t>(source_edge[Conn::edge(hq[steps[r].side])]);

      // fan triangulation from the apex that maximizes the smallest doubled area
      auto cross = [&](int i, int j, int l) {
        return (ruv[j][0] - ruv[i][0]) * (ruv[l][1] - ruv[i][1]) - (ruv[j][1] - ruv[i][1]) * (ruv[l][0] - ruv[i][0]);
      };
      // (the choice tolerates round-off, so that the double and the MPFR runs triangulate alike)
      int apex = 0;
      if (k > 3) {
        std::vector<double> smallest(k);
        double best = -std::numeric_limits<double>::infinity();
        for (int a0 = 0; a0 < k; ++a0) {
          FT mn = cross(a0, (a0 + 1) % k, (a0 + 2) % k);
          for (int j = 2; j + 1 < k; ++j) {
            const FT v = cross(a0, (a0 + j) % k, (a0 + j + 1) % k);
            if (v < mn) mn = v;
          }
          smallest[a0] = layout_to_double(mn);
          best = (std::max)(best, smallest[a0]);
        }
        const double slack = 1e-9 * std::abs(best);
        while (smallest[apex] < best - slack) ++apex;
      }
      for (int j = 1; j + 1 < k; ++j) {
        const int r0 = apex, r1 = (apex + j) % k, r2 = (apex + j + 1) % k;
        soup.triangles.push_back({rid[r0], rid[r1], rid[r2]});
        soup.local_uv.push_back({ruv[r0], ruv[r1], ruv[r2]});
        soup.triangle_input_face.push_back(static_cast<std::size_t>(source_face[F]));
        soup.triangle_edge_input_edge.push_back({j == 1 ? redge[r0] : overlay_no_index, redge[r1],
                                                 j + 2 == k ? redge[r2] : overlay_no_index});
      }
    }
  }
  return soup;
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_LAYOUT_INTERNAL_BUILD_OVERLAY_MESH_H
