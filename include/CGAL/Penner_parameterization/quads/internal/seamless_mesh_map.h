// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_SEAMLESS_MESH_MAP_H
#define CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_SEAMLESS_MESH_MAP_H

#include <CGAL/Penner_parameterization/layout/internal/uv_constraint_elimination.h>
#include <CGAL/Penner_parameterization/quads/internal/refine_along_traces.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cmath>
#include <queue>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

// The integer-grid map is optimized on the seamless mesh's own triangles, not on the mesh M' refined
// along the traces (2 to 4 times as many faces): the T-mesh's arcs need to be edges only for the
// start map, where every patch is its rectangle, and the optimization moves them anyway (manual,
// section PennerIntegerGridMap). Both directions are exact in structure: an integer-grid map of M'
// read at the original vertices is one of the seamless mesh (its cones and the dangling ends of its
// walls are original vertices, its walls run along original edges, and its charts differ by integer
// motions), and a map of the seamless mesh, affine on each of
// its triangles, is one of M' (each face of M' lies in one original triangle).

// a rigid motion x -> R^k x + t of the integer grid, on doubles (t integer)
struct Grid_motion
{
  int k = 0;
  double t[2] = {0., 0.};
  CGAL::Epick::Point_2 apply(const CGAL::Epick::Point_2& p) const
  {
    const auto [x, y] = rotate_quarter_turns(k, p.x(), p.y());
    return CGAL::Epick::Point_2(x + t[0], y + t[1]);
  }
  Grid_motion inverse() const
  {
    Grid_motion i;
    i.k = (4 - k) & 3;
    const auto [x, y] = rotate_quarter_turns(i.k, -t[0], -t[1]);
    i.t[0] = x;
    i.t[1] = y;
    return i;
  }
  /// this after `first`: x -> this(first(x))
  Grid_motion after(const Grid_motion& first) const
  {
    Grid_motion c;
    c.k = (k + first.k) & 3;
    const auto [x, y] = rotate_quarter_turns(k, first.t[0], first.t[1]);
    c.t[0] = x + t[0];
    c.t[1] = y + t[1];
    return c;
  }
};

// the integer motion x -> R^k x + t that takes the ends (a_from, b_from) of an edge in one chart to
// its ends (a_to, b_to) in another, read from the edge's direction and checked at both ends (to 1e-6
// of the values' size: the charts differ by integer motions up to rounding); false when they do not
// fit one or the edge has no direction (its ends at one point, as in a folded triangle of the
// restricted start map; edges of 2e-14 are real, where a trace passes that near a vertex: CGAL's cross)
inline bool read_grid_motion(const CGAL::Epick::Point_2& a_from, const CGAL::Epick::Point_2& b_from,
                             const CGAL::Epick::Point_2& a_to, const CGAL::Epick::Point_2& b_to, Grid_motion& motion)
{
  motion.k = quarter_turns_between(b_from.x() - a_from.x(), b_from.y() - a_from.y(), b_to.x() - a_to.x(), b_to.y() - a_to.y());
  const auto [x, y] = rotate_quarter_turns(motion.k, a_from.x(), a_from.y());
  motion.t[0] = std::round(a_to.x() - x);
  motion.t[1] = std::round(a_to.y() - y);
  const double size = 1. + (std::max)({std::abs(a_to.x()), std::abs(a_to.y()), std::abs(b_to.x()), std::abs(b_to.y())});
  const CGAL::Epick::Point_2 a = motion.apply(a_from), b = motion.apply(b_from);
  const double length = std::abs(b_to.x() - a_to.x()) + std::abs(b_to.y() - a_to.y());
  return length > 0. && std::abs(a.x() - a_to.x()) <= 1e-6 * size && std::abs(a.y() - a_to.y()) <= 1e-6 * size &&
         std::abs(b.x() - b_to.x()) <= 1e-6 * size && std::abs(b.y() - b_to.y()) <= 1e-6 * size;
}

// The integer-grid map `corner` of M' (per halfedge of r.mesh) at the corners of the seamless mesh
// `mesh` (the mesh M' refines): each original face in the chart of one of its pieces, the others
// brought there by the integer motions read across the edges of M' inside the face. Also the walls
// and the pinned vertices (cones, dangling wall ends) of `mesh`, and per face of M' the motion from its
// chart to that of its original face (the integer point of a quad vertex is read in the start map's
// charts, manual section PennerQuadMesh, so the map goes back to them on M'). False with `problem`
// set when an original face has no piece, a piece is not reached by integer motions from the others,
// or an original corner is not a vertex of M'.
template <typename P>
bool restrict_to_seamless_mesh(const CGAL::Surface_mesh<P>& mesh, const Trace_refined_mesh<P>& r,
                               const std::vector<CGAL::Epick::Point_2>& corner, const std::vector<char>& wall,
                               const std::vector<char>& pinned, std::vector<CGAL::Epick::Point_2>& coarse,
                               std::vector<char>& coarse_wall, std::vector<char>& coarse_pinned,
                               std::vector<Grid_motion>& piece_to_face, std::string& problem)
{
  using Mesh = CGAL::Surface_mesh<P>;
  using H = typename Mesh::Halfedge_index;
  using F = typename Mesh::Face_index;
  using Point_2 = CGAL::Epick::Point_2;
  const Mesh& m = r.mesh;
  const std::size_t none = Trace_refined_mesh<P>::none;
  coarse.assign(mesh.num_halfedges(), Point_2(0., 0.));
  coarse_wall.assign(mesh.num_edges(), 0);
  coarse_pinned.assign(mesh.num_vertices(), 0);
  for (auto e : m.edges())
    if (r.edge_origin[std::size_t(e)] != none && wall[std::size_t(e)]) coarse_wall[r.edge_origin[std::size_t(e)]] = 1;
  for (auto v : m.vertices())
    if (r.vertex_origin[std::size_t(v)] != none && pinned[std::size_t(v)]) coarse_pinned[r.vertex_origin[std::size_t(v)]] = 1;

  std::vector<std::size_t> first_piece(mesh.num_faces(), none);
  for (F g : m.faces()) {
    std::size_t& first = first_piece[r.face_origin[std::size_t(g)]];
    if (first == none) first = std::size_t(g);
  }
  std::vector<Grid_motion> frame(m.num_faces());
  std::vector<char> reached(m.num_faces(), 0);
  std::vector<char> found(mesh.num_halfedges(), 0);
  for (F f : mesh.faces()) {
    const std::size_t root = first_piece[std::size_t(f)];
    if (root == none) {
      problem = "original face " + std::to_string(std::size_t(f)) + " has no piece in the refined mesh";
      return false;
    }
    std::queue<std::size_t> queue;
    queue.push(root);
    reached[root] = 1;
    while (!queue.empty()) {
      const F s(static_cast<typename Mesh::size_type>(queue.front()));
      queue.pop();
      for (H h : CGAL::halfedges_around_face(m.halfedge(s), m)) {
        const std::size_t v = r.vertex_origin[std::size_t(m.target(h))];
        if (v != none)
          for (H hc : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
            if (std::size_t(mesh.target(hc)) == v) {
              coarse[std::size_t(hc)] = frame[std::size_t(s)].apply(corner[std::size_t(h)]);
              found[std::size_t(hc)] = 1;
            }
        const H o = m.opposite(h);
        if (m.is_border(o)) continue;
        const F n = m.face(o);
        if (reached[std::size_t(n)] || r.face_origin[std::size_t(n)] != std::size_t(f)) continue;
        // the motion from n's chart to s's, from the edge's two ends on both sides
        Grid_motion to_s;
        if (!read_grid_motion(corner[std::size_t(o)], corner[std::size_t(m.prev(o))], corner[std::size_t(m.prev(h))],
                              corner[std::size_t(h)], to_s))
          continue; // reached across another edge
        frame[std::size_t(n)] = frame[std::size_t(s)].after(to_s);
        reached[std::size_t(n)] = 1;
        queue.push(std::size_t(n));
      }
    }
  }
  for (F g : m.faces())
    if (!reached[std::size_t(g)]) {
      problem = "a piece of original face " + std::to_string(r.face_origin[std::size_t(g)]) +
                " is not reached by integer motions from the others";
      return false;
    }
  for (H h : mesh.halfedges())
    if (!mesh.is_border(h) && !found[std::size_t(h)]) {
      problem = "a corner of original face " + std::to_string(std::size_t(mesh.face(h))) + " is not a vertex of the refined mesh";
      return false;
    }
  // the faces into as few charts as the map allows: each in the chart of the face it is reached from,
  // so that the seams are a cut graph and the vertices off it have one value
  std::vector<char> placed(mesh.num_faces(), 0);
  std::vector<Grid_motion> reframed(mesh.num_faces());
  for (F root : mesh.faces()) {
    if (placed[std::size_t(root)]) continue;
    placed[std::size_t(root)] = 1;
    std::queue<F> queue;
    queue.push(root);
    while (!queue.empty()) {
      const F g = queue.front();
      queue.pop();
      for (H hg : CGAL::halfedges_around_face(mesh.halfedge(g), mesh)) {
        const H ho = mesh.opposite(hg);
        if (mesh.is_border(ho) || placed[std::size_t(mesh.face(ho))]) continue;
        const F f = mesh.face(ho);
        const Point_2 &a_g = coarse[std::size_t(mesh.prev(hg))], &b_g = coarse[std::size_t(hg)];
        Grid_motion to_g;
        if (!read_grid_motion(coarse[std::size_t(ho)], coarse[std::size_t(mesh.prev(ho))], a_g, b_g, to_g))
          continue; // f keeps its chart or is reached across another edge
        for (H h : CGAL::halfedges_around_face(ho, mesh)) coarse[std::size_t(h)] = to_g.apply(coarse[std::size_t(h)]);
        // the shared ends exactly as in g (they differ by rounding at most)
        coarse[std::size_t(ho)] = a_g;
        coarse[std::size_t(mesh.prev(ho))] = b_g;
        reframed[std::size_t(f)] = to_g;
        placed[std::size_t(f)] = 1;
        queue.push(f);
      }
    }
  }
  piece_to_face.resize(m.num_faces());
  for (F g : m.faces()) piece_to_face[std::size_t(g)] = reframed[r.face_origin[std::size_t(g)]].after(frame[std::size_t(g)]);
  return true;
}

// Moves the vertices near the triangles of `coarse` that are not positive (not pinned; on a seam, all
// its corners by their integer motions), each to the centroid of its link's kernel, where every
// triangle around it is positive, or on a wall or the border to the middle of the kernel's chord
// along their integer iso-line, when that leaves fewer of them not positive: the restriction of the start map folds a few triangles that traces cross where the
// patches' scales differ (CGAL's eight: 4 of 634, elephant 9 of 5558; a uniform average of the
// neighbours mended none of them). At most `sweeps` rounds; returns the triangles still not positive.
template <typename P>
std::size_t untangle_seamless_mesh_map(const CGAL::Surface_mesh<P>& mesh, std::vector<CGAL::Epick::Point_2>& coarse,
                                       const std::vector<char>& wall, const std::vector<char>& pinned, int sweeps)
{
  using Mesh = CGAL::Surface_mesh<P>;
  using H = typename Mesh::Halfedge_index;
  using V = typename Mesh::Vertex_index;
  using Point_2 = CGAL::Epick::Point_2;
  auto positive = [&](H h) {
    return CGAL::orientation(coarse[std::size_t(mesh.prev(h))], coarse[std::size_t(h)], coarse[std::size_t(mesh.next(h))]) ==
           CGAL::POSITIVE;
  };
  auto bad_faces = [&]() {
    std::vector<typename Mesh::Face_index> bad;
    for (auto f : mesh.faces())
      if (!positive(mesh.halfedge(f))) bad.push_back(f);
    return bad;
  };
  std::vector<typename Mesh::Face_index> bad = bad_faces();
  for (int sweep = 0; sweep < sweeps && !bad.empty(); ++sweep) {
    // the vertices of the bad faces and their neighbours
    std::vector<V> near;
    std::vector<char> listed(mesh.num_vertices(), 0);
    for (auto f : bad)
      for (V v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        for (V w : CGAL::vertices_around_target(mesh.halfedge(v), mesh))
          for (V u : {v, w})
            if (!listed[std::size_t(u)]) {
              listed[std::size_t(u)] = 1;
              near.push_back(u);
            }
    for (V v : near) {
      if (pinned[std::size_t(v)]) continue;
      // the corners of v, each with the motion from the first one's chart to its own, read across
      // the edges around v (the identity off the seams); on the border, from the border on
      H first = mesh.halfedge(v);
      for (H h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh))
        if (mesh.is_border(h)) first = h;
      std::vector<H> around;
      std::vector<Grid_motion> motion;
      bool movable = true;
      for (H h : CGAL::halfedges_around_target(first, mesh)) {
        if (mesh.is_border(h)) continue;
        if (!around.empty()) {
          const H g = around.back(); // h == opposite(next(g)): the edge v -> target(next(g)) between them
          Grid_motion step;
          if (!read_grid_motion(coarse[std::size_t(g)], coarse[std::size_t(mesh.next(g))], coarse[std::size_t(h)],
                                coarse[std::size_t(mesh.prev(h))], step))
            movable = false;
          motion.push_back(step.after(motion.back()));
        } else {
          motion.push_back(Grid_motion());
        }
        around.push_back(h);
      }
      if (!movable || around.empty()) continue;
      // a vertex on walls (the border is one) slides along their iso-line: the axis held and its
      // value in the first corner's chart, read where the wall edge's ends agree exactly; at a
      // corner of the walls it stays
      int held = -1;
      for (std::size_t i = 0; i < around.size(); ++i)
        for (H side : {around[i], mesh.next(around[i])}) {
          if (!wall[std::size_t(mesh.edge(side))]) continue;
          const Point_2& at = coarse[std::size_t(around[i])];
          const Point_2& other = coarse[std::size_t(side == around[i] ? mesh.prev(around[i]) : mesh.next(around[i]))];
          const int axis = other.x() == at.x() ? 0 : other.y() == at.y() ? 1 : -1;
          const int axis_first = axis < 0 ? -1 : (motion[i].k & 1) ? 1 - axis : axis; // R^k swaps the axes when k is odd
          if (axis_first < 0 || (held >= 0 && held != axis_first)) movable = false;
          held = axis_first;
        }
      if (!movable) continue;
      std::size_t folded = 0;
      // the kernel of v's link, in the first corner's chart: left of every link edge next -> prev
      std::vector<std::array<double, 2>> kernel;
      {
        double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
        std::vector<std::array<double, 4>> sides;
        for (std::size_t i = 0; i < around.size(); ++i) {
          folded += !positive(around[i]);
          const Grid_motion& mi = motion[i];
          auto back = [&](const Point_2& w) {
            const auto [x, y] = rotate_quarter_turns((4 - mi.k) & 3, w.x() - mi.t[0], w.y() - mi.t[1]);
            return std::array<double, 2>{x, y};
          };
          const auto a = back(coarse[std::size_t(mesh.next(around[i]))]), b = back(coarse[std::size_t(mesh.prev(around[i]))]);
          sides.push_back({a[0], a[1], b[0], b[1]});
          for (int d = 0; d < 2; ++d) {
            lo[d] = (std::min)({lo[d], a[std::size_t(d)], b[std::size_t(d)]});
            hi[d] = (std::max)({hi[d], a[std::size_t(d)], b[std::size_t(d)]});
          }
        }
        kernel = {{lo[0], lo[1]}, {hi[0], lo[1]}, {hi[0], hi[1]}, {lo[0], hi[1]}};
        for (const auto& sd : sides) { // Sutherland-Hodgman against the half-plane left of a -> b
          auto side = [&](const std::array<double, 2>& p) {
            return (sd[2] - sd[0]) * (p[1] - sd[1]) - (sd[3] - sd[1]) * (p[0] - sd[0]);
          };
          std::vector<std::array<double, 2>> clipped;
          for (std::size_t j = 0; j < kernel.size(); ++j) {
            const auto &p = kernel[j], &q = kernel[(j + 1) % kernel.size()];
            const double sp = side(p), sq = side(q);
            if (sp > 0.) clipped.push_back(p);
            if ((sp > 0.) != (sq > 0.) && sp != sq) {
              const double t = sp / (sp - sq);
              clipped.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
            }
          }
          kernel.swap(clipped);
          if (kernel.empty()) break;
        }
      }
      double sx = 0., sy = 0.;
      for (const auto& k : kernel) {
        sx += k[0];
        sy += k[1];
      }
      if (kernel.size() < 3 || folded == 0) continue;
      Point_2 moved(sx / double(kernel.size()), sy / double(kernel.size()));
      if (held >= 0) { // the kernel's chord on the held line, and its middle
        const double c = held == 0 ? coarse[std::size_t(around[0])].x() : coarse[std::size_t(around[0])].y();
        double lo = 1e300, hi = -1e300;
        for (std::size_t j = 0; j < kernel.size(); ++j) {
          const auto &p = kernel[j], &q = kernel[(j + 1) % kernel.size()];
          const double dp = p[std::size_t(held)] - c, dq = q[std::size_t(held)] - c;
          if ((dp > 0.) == (dq > 0.) && dp != 0. && dq != 0.) continue;
          const double t = dp == dq ? 0. : dp / (dp - dq);
          const double free = p[std::size_t(1 - held)] + t * (q[std::size_t(1 - held)] - p[std::size_t(1 - held)]);
          lo = (std::min)(lo, free);
          hi = (std::max)(hi, free);
        }
        if (!(lo < hi)) continue;
        moved = held == 0 ? Point_2(c, (lo + hi) / 2) : Point_2((lo + hi) / 2, c);
      }
      std::vector<Point_2> old;
      for (H h : around) old.push_back(coarse[std::size_t(h)]);
      for (std::size_t i = 0; i < around.size(); ++i) coarse[std::size_t(around[i])] = motion[i].apply(moved);
      std::size_t after = 0;
      for (H h : around) after += !positive(h);
      if (after >= folded)
        for (std::size_t i = 0; i < around.size(); ++i) coarse[std::size_t(around[i])] = old[i];
    }
    bad = bad_faces();
  }
  return bad.size();
}

// The map `coarse` of the seamless mesh `mesh` at the corners of M': each corner by its barycentric
// coordinates in its original face, read in the seamless chart `seamless` of that face (the chart in
// which the refinement put it, r.uv); the original vertices take their values as they are, and a
// vertex on an original edge is interpolated between the edge's ends alone, so that it stays on the
// edge's iso-line when the edge is a wall; then each piece back in its own chart (`piece_to_face` of
// restrict_to_seamless_mesh()).
template <typename P>
void interpolate_on_refined_mesh(const CGAL::Surface_mesh<P>& mesh, const std::vector<CGAL::Epick::Point_2>& seamless,
                                 const Trace_refined_mesh<P>& r, const std::vector<CGAL::Epick::Point_2>& coarse,
                                 const std::vector<Grid_motion>& piece_to_face, std::vector<CGAL::Epick::Point_2>& corner)
{
  using Mesh = CGAL::Surface_mesh<P>;
  using H = typename Mesh::Halfedge_index;
  using F = typename Mesh::Face_index;
  using Point_2 = CGAL::Epick::Point_2;
  const Mesh& m = r.mesh;
  const std::size_t none = Trace_refined_mesh<P>::none;
  std::vector<std::size_t> on_edge(m.num_vertices(), none);
  for (auto e : m.edges()) {
    const std::size_t o = r.edge_origin[std::size_t(e)];
    if (o == none) continue;
    for (int i = 0; i < 2; ++i) on_edge[std::size_t(m.vertex(e, i))] = o;
  }
  auto along = [](const Point_2& A, const Point_2& B, double t) {
    return Point_2(A.x() + t * (B.x() - A.x()), A.y() + t * (B.y() - A.y()));
  };
  corner.assign(m.num_halfedges(), Point_2(0., 0.));
  for (F g : m.faces()) {
    const F f(static_cast<typename Mesh::size_type>(r.face_origin[std::size_t(g)]));
    const H h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    const std::array<H, 3> hs{h0, h1, h2};
    const Point_2 &a = seamless[std::size_t(h0)], &b = seamless[std::size_t(h1)], &c = seamless[std::size_t(h2)];
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    for (H h : CGAL::halfedges_around_face(m.halfedge(g), m)) {
      const std::size_t v = r.vertex_origin[std::size_t(m.target(h))];
      const double px = CGAL::to_double(r.uv[std::size_t(h)].x), py = CGAL::to_double(r.uv[std::size_t(h)].y);
      bool done = false;
      for (H hc : hs) {
        if (v != none && std::size_t(mesh.target(hc)) == v) {
          corner[std::size_t(h)] = coarse[std::size_t(hc)];
          done = true;
        } else if (v == none && on_edge[std::size_t(m.target(h))] == std::size_t(mesh.edge(hc))) {
          const Point_2 &s = seamless[std::size_t(mesh.prev(hc))], &e = seamless[std::size_t(hc)];
          const double dx = e.x() - s.x(), dy = e.y() - s.y();
          const double t = ((px - s.x()) * dx + (py - s.y()) * dy) / (dx * dx + dy * dy);
          corner[std::size_t(h)] = along(coarse[std::size_t(mesh.prev(hc))], coarse[std::size_t(hc)], t);
          done = true;
        }
        if (done) break;
      }
      if (done) continue;
      const double lb = ((px - a.x()) * (c.y() - a.y()) - (py - a.y()) * (c.x() - a.x())) / det;
      const double lc = ((b.x() - a.x()) * (py - a.y()) - (b.y() - a.y()) * (px - a.x())) / det;
      const Point_2 &A = coarse[std::size_t(h0)], &B = coarse[std::size_t(h1)], &C = coarse[std::size_t(h2)];
      corner[std::size_t(h)] =
        Point_2(A.x() + lb * (B.x() - A.x()) + lc * (C.x() - A.x()), A.y() + lb * (B.y() - A.y()) + lc * (C.y() - A.y()));
    }
    const Grid_motion back = piece_to_face[std::size_t(g)].inverse();
    for (H h : CGAL::halfedges_around_face(m.halfedge(g), m)) corner[std::size_t(h)] = back.apply(corner[std::size_t(h)]);
  }
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_SEAMLESS_MESH_MAP_H
