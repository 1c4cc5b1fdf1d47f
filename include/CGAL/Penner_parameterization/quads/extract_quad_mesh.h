// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_QUADS_EXTRACT_QUAD_MESH_H
#define CGAL_PENNER_PARAMETERIZATION_QUADS_EXTRACT_QUAD_MESH_H

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/layout/internal/uv_constraint_elimination.h>
#include <CGAL/Penner_parameterization/layout/refined_mesh_property_maps.h>
#include <CGAL/Penner_parameterization/quads/compute_integer_grid_map.h>
#include <CGAL/Penner_parameterization/validation/validate_integer_grid_map.h>

#include <CGAL/Kernel/global_functions.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationQuads
/// Names of the property maps of the quad mesh of `extract_quad_mesh()`.
struct Quad_mesh_property_names
{
  /// per vertex: the face of the input mesh it lies in (`std::size_t`), and its barycentric
  /// coordinates there (`std::array<double, 3>`, in the order of the face's vertices from
  /// `halfedge(face)`'s target on)
  static constexpr const char* input_face = "v:penner_input_face";
  static constexpr const char* input_barycentric = "v:penner_input_barycentric";
  /// per halfedge: the integer-grid coordinates of its target in its face (`CGAL::Epick::Point_2`)
  static constexpr const char* uv = "h:penner_quad_uv";
  /// per vertex: its valence is not 4 (3 on the boundary), a cone or a corner of the boundary or of
  /// the features (`bool`)
  static constexpr const char* irregular = "v:penner_irregular";
};

/// \ingroup PkgPennerParameterizationQuads
/// What `extract_quad_mesh()` built and what its checks found (manual, section PennerQuadMesh).
struct Quad_mesh_report
{
  bool ok = false;
  std::string message;
  std::size_t quads = 0, vertices = 0, edges = 0;
  std::size_t feature_edges = 0, hard_edges = 0;
  /// vertices whose valence is not the regular one (4 inside, 3 on the boundary), by valence
  std::vector<std::size_t> irregular_by_valence;
  std::size_t irregular = 0;
  /// irregular vertices that are not at a cone or a boundary or feature corner of the map, and
  /// vertices at those whose valence is not their angle in quarter turns (plus one on the boundary)
  std::size_t irregular_off_singularities = 0, wrong_valence = 0;
  std::size_t not_quads = 0; ///< faces with other than 4 sides
  /// the extraction failed because two quad edges would join the same two vertices: the same map at
  /// a smaller quad size has none (`compute_quad_mesh()` halves it)
  bool needs_finer_grid = false;
  /// `compute_quad_mesh()`: the quad size of the map extracted, and how often it was halved for that
  double quad_size = 0.;
  int halvings = 0;
  /// the integer-grid map's uv area, exactly the number of its unit squares: the quads' count
  double integer_area = 0.;
  bool valid_polygon_mesh = false;
  long euler_input = 0, euler_quads = 0;
  std::size_t components_input = 0, components_quads = 0, boundary_loops_input = 0, boundary_loops_quads = 0;
  /// hard feature edges of the integer-grid map's mesh that no quad edge covers
  std::size_t hard_edges_uncovered = 0;
  /// the largest distance, in integer-grid units, between a located vertex's map image and its
  /// integer point: the location's own check
  double max_location_error = 0.;
  /// vertices placed at their integer point in the integer-grid map itself (found by a walk from
  /// their place in the start map), and those left at their place in the start map (walk failed)
  std::size_t located_in_map = 0, located_in_start_map = 0;
  /// corner angles in 3D, in degrees, and how many are below 1 or above 179 degrees
  double min_angle_degrees = 0., max_angle_degrees = 0.;
  std::size_t angles_below_1 = 0, angles_above_179 = 0;
  /// area-weighted 99th percentile of the quads' aspect ratio (longer over shorter midline)
  double aspect_ratio_p99 = 0.;
  /// approximate Hausdorff distance from the quad mesh to the surface, over its bounding-box diagonal
  double hausdorff_over_diagonal = 0.;
  double seconds = 0.;
  bool is_valid() const
  {
    return ok && not_quads == 0 && valid_polygon_mesh && euler_input == euler_quads && components_input == components_quads &&
           boundary_loops_input == boundary_loops_quads && irregular_off_singularities == 0 && wrong_valence == 0 &&
           hard_edges_uncovered == 0 && max_location_error <= 1e-6 && std::abs(integer_area - double(quads)) <= 1e-6 * (1. + integer_area);
  }
};

namespace internal {

template <typename Mesh>
std::size_t count_boundary_loops(const Mesh& mesh)
{
  std::vector<char> seen(mesh.num_halfedges(), 0);
  std::size_t loops = 0;
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_border(h) || seen[std::size_t(h)]) continue;
    ++loops;
    for (auto g : CGAL::halfedges_around_face(h, mesh)) seen[std::size_t(g)] = 1;
  }
  return loops;
}

template <typename Mesh>
long euler_characteristic(const Mesh& mesh)
{
  return long(mesh.number_of_vertices()) - long(mesh.number_of_edges()) + long(mesh.number_of_faces());
}

// the corner angles of the integer-grid map around every vertex, in quarter turns (rounded)
template <typename Mesh, typename UvMap>
std::vector<int> quarter_turns_at_vertices(const Mesh& mesh, UvMap uv)
{
  std::vector<double> angle(mesh.num_vertices(), 0.);
  for (auto f : mesh.faces())
    for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const auto &p = get(uv, h), &a = get(uv, mesh.next(h)), &b = get(uv, mesh.prev(h));
      const double ax = a.x() - p.x(), ay = a.y() - p.y(), bx = b.x() - p.x(), by = b.y() - p.y();
      angle[std::size_t(mesh.target(h))] += std::atan2(std::abs(ax * by - ay * bx), ax * bx + ay * by);
    }
  std::vector<int> turns(mesh.num_vertices(), 0);
  for (auto v : mesh.vertices()) turns[std::size_t(v)] = int(std::lround(angle[std::size_t(v)] / (CGAL_PI / 2)));
  return turns;
}

} // namespace internal

/// \ingroup PkgPennerParameterizationQuads
/// extracts the quad mesh of an integer-grid map from its T-mesh (manual, section PennerQuadMesh):
/// every patch of the T-mesh, of integer size W x H, is a grid of W H quads; the quad vertices are
/// the T-mesh's nodes, the integer points inside its arcs and inside its patches, so that two
/// patches share the vertices of the arcs between them and the mesh is conforming by construction.
/// Each vertex is located in the start map of `compute_integer_grid_map()`, where every patch is
/// exactly its integer rectangle (exact on its sides), and placed at the 3D point of that location.
/// The checks: `igm` an integer-grid map (`validate_integer_grid_map()`), every face a quad, as many
/// quads as the map's uv area, a valid polygon mesh, the Euler characteristic, the components and
/// the boundary loops of `igm`, irregular vertices only at the map's cones and corners with their
/// quarter turns as valence, every hard feature edge of `igm` on quad edges, and each location's map
/// image at its integer point.
///
/// \param igm the mesh of the integer-grid map, with `halfedge_uv_map(igm)`, its feature and hard
///        flags and `face_input_face_map(igm)` (the output of `compute_integer_grid_map()`)
/// \param layout what `compute_integer_grid_map()` left of its T-mesh and start map
/// \param quads gets the quad mesh, with CGAL's `e:is_feature`, `edge_is_hard_map(quads)` and the
///        maps of `Quad_mesh_property_names`
/// \param input the input mesh, or null: the surface for the Hausdorff distance and the faces of
///        `v:penner_input_face` (else those of `igm`)
template <typename P>
Quad_mesh_report extract_quad_mesh(CGAL::Surface_mesh<P>& igm, const internal::Integer_grid_layout<P>& layout,
                                   CGAL::Surface_mesh<P>& quads, const CGAL::Surface_mesh<P>* input = nullptr)
{
  using Mesh = CGAL::Surface_mesh<P>;
  using H = typename Mesh::Halfedge_index;
  using F = typename Mesh::Face_index;
  using E = typename Mesh::Edge_index;
  using V = typename Mesh::Vertex_index;
  using Point_2 = CGAL::Epick::Point_2;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  Quad_mesh_report report;
  const std::size_t none = Tmesh_arc::none;
  const Tmesh<P>& tmesh = layout.tmesh;
  const Mesh& m = tmesh.refined.mesh;
  auto fail = [&](const std::string& message) {
    report.ok = false;
    report.message = message;
    quads.clear();
    report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return report;
  };
  if (m.num_faces() != igm.num_faces() || m.num_vertices() != igm.num_vertices() || layout.rect.size() != m.num_halfedges() ||
      layout.arc_length.size() != tmesh.arcs.size() || layout.patch_size.size() != tmesh.patches.size() ||
      layout.motion.size() != tmesh.patches.size())
    return fail("the layout does not belong to this integer-grid map");
  // the map must be an integer-grid map, exactly: the walk below relies on integer transitions
  {
    const std::vector<char>& wall = tmesh.refined.wall;
    const Integer_grid_validation check =
      validate_integer_grid_map(igm, halfedge_uv_map(igm), std::function<bool(E)>([&](E e) { return bool(wall[std::size_t(e)]); }));
    report.integer_area = check.integer_area;
    if (!check.is_valid())
      return fail("not an integer-grid map: " + std::to_string(check.inverted) + " inverted, " + std::to_string(check.degenerate) +
                  " degenerate, " + std::to_string(check.inexact_transitions) + " inexact and " +
                  std::to_string(check.non_integer_translations) + " non-integer transitions, " +
                  std::to_string(check.cones_off_grid) + " cone corners and " + std::to_string(check.wall_sides_off_grid) +
                  " wall sides off the grid");
  }
  for (std::size_t a = 0; a < tmesh.arcs.size(); ++a)
    if (layout.arc_length[a] < 1)
      return fail("arc " + std::to_string(a) + " of the T-mesh has integer length " + std::to_string(layout.arc_length[a]) +
                  " (collapsed arcs are not extracted)");

  // the vertices: one per node, the points inside each arc, the points inside each patch
  std::vector<std::size_t> node_vertex(m.num_vertices(), none);
  std::size_t count = 0;
  for (const Tmesh_arc& a : tmesh.arcs)
    for (std::size_t v : {a.from, a.to})
      if (node_vertex[v] == none) node_vertex[v] = count++;
  std::vector<std::size_t> arc_first(tmesh.arcs.size());
  for (std::size_t a = 0; a < tmesh.arcs.size(); ++a) {
    arc_first[a] = count;
    count += std::size_t(layout.arc_length[a] - 1);
  }
  const std::size_t nodes_and_arcs = count;
  std::vector<std::size_t> patch_first(tmesh.patches.size());
  for (std::size_t p = 0; p < tmesh.patches.size(); ++p) {
    const auto& size = layout.patch_size[p];
    if (size[0] < 1 || size[1] < 1) return fail("patch " + std::to_string(p) + " of the T-mesh is collapsed");
    patch_first[p] = count;
    count += std::size_t(size[0] - 1) * std::size_t(size[1] - 1);
  }

  // the point (i, j) of patch p's rectangle: its vertex, and the arc it is inside of (or none)
  struct Grid_point
  {
    std::size_t vertex = std::size_t(-1), arc = std::size_t(-1);
  };
  auto on_side = [&](std::size_t p, int s, int offset, Grid_point& out) -> bool {
    const Tmesh_patch& patch = tmesh.patches[p];
    int before = 0;
    for (std::size_t a : patch.sides[std::size_t(s)]) {
      const int length = layout.arc_length[a];
      if (offset <= before + length) {
        const Tmesh_arc& arc = tmesh.arcs[a];
        const bool forward = arc.patch[0] == p && arc.side[0] == s;
        const int k = forward ? offset - before : before + length - offset; // from arc.from
        if (k == 0) out.vertex = node_vertex[arc.from];
        else if (k == length) out.vertex = node_vertex[arc.to];
        else {
          out.vertex = arc_first[a] + std::size_t(k - 1);
          out.arc = a;
        }
        return true;
      }
      before += length;
    }
    return false;
  };
  auto grid_point = [&](std::size_t p, int i, int j, Grid_point& out) -> bool {
    const int W = layout.patch_size[p][0], Hh = layout.patch_size[p][1];
    if (j == 0) return on_side(p, 0, i, out);
    if (i == W) return on_side(p, 1, j, out);
    if (j == Hh) return on_side(p, 2, W - i, out);
    if (i == 0) return on_side(p, 3, Hh - j, out);
    out.vertex = patch_first[p] + std::size_t(j - 1) * std::size_t(W - 1) + std::size_t(i - 1);
    return true;
  };

  // the locations: per vertex a face of the refined mesh and barycentric coordinates there (of the
  // targets of halfedge(face), next, prev), and the integer point it stands for in that face's patch
  struct Location
  {
    std::size_t face = std::size_t(-1);
    std::array<double, 3> weight{{0., 0., 0.}};
    double score = -1e300; // the smallest barycentric coordinate
    std::array<double, 2> target{{0., 0.}};
  };
  std::vector<Location> location(count);
  auto barycentric = [&](F f, const std::array<double, 2>& q, std::array<double, 3>& w) {
    const H h0 = m.halfedge(f), h1 = m.next(h0), h2 = m.next(h1);
    const auto &a = layout.rect[std::size_t(h0)], &b = layout.rect[std::size_t(h1)], &c = layout.rect[std::size_t(h2)];
    const double det = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    w[1] = ((q[0] - a[0]) * (c[1] - a[1]) - (q[1] - a[1]) * (c[0] - a[0])) / det;
    w[2] = ((b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0])) / det;
    w[0] = 1. - w[1] - w[2];
    return (std::min)({w[0], w[1], w[2]});
  };
  auto offer = [&](std::size_t vertex, F f, const std::array<double, 2>& q) {
    std::array<double, 3> w;
    const double score = barycentric(f, q, w);
    Location& l = location[vertex];
    if (!(score > l.score)) return;
    l.face = std::size_t(f);
    l.weight = w;
    l.score = score;
    l.target = q;
  };
  // nodes: at the corner of any face around them
  for (V v : m.vertices()) {
    if (node_vertex[std::size_t(v)] == none) continue;
    for (H h : CGAL::halfedges_around_target(m.halfedge(v), m)) {
      if (m.is_border(h)) continue;
      offer(node_vertex[std::size_t(v)], m.face(h), layout.rect[std::size_t(h)]);
      break;
    }
  }
  // points inside arcs: on the arc's edges, in patch[0]'s rectangle
  for (std::size_t a = 0; a < tmesh.arcs.size(); ++a) {
    const Tmesh_arc& arc = tmesh.arcs[a];
    if (layout.arc_length[a] < 2) continue;
    const int s = arc.side[0];
    const std::array<double, 2> d = s == 0 ? std::array<double, 2>{1., 0.}
                                  : s == 1 ? std::array<double, 2>{0., 1.}
                                  : s == 2 ? std::array<double, 2>{-1., 0.}
                                           : std::array<double, 2>{0., -1.};
    const H first(static_cast<typename Mesh::size_type>(arc.halfedges.front()));
    const auto& origin = layout.rect[std::size_t(m.prev(first))];
    for (int k = 1; k < layout.arc_length[a]; ++k) {
      const std::array<double, 2> q{{std::round(origin[0] + k * d[0]), std::round(origin[1] + k * d[1])}};
      const double along = q[0] * d[0] + q[1] * d[1];
      for (std::size_t hi : arc.halfedges) {
        const H h(static_cast<typename Mesh::size_type>(hi));
        const auto &r0 = layout.rect[std::size_t(m.prev(h))], &r1 = layout.rect[std::size_t(h)];
        const double a0 = r0[0] * d[0] + r0[1] * d[1], a1 = r1[0] * d[0] + r1[1] * d[1];
        if (along < a0 - 1e-9 || along > a1 + 1e-9) continue;
        offer(arc_first[a] + std::size_t(k - 1), m.face(h), q);
        break;
      }
    }
  }
  // points inside patches: every face offers the integer points of its bounding box
  for (F f : m.faces()) {
    const std::size_t p = tmesh.patch_of_face[std::size_t(f)];
    const int W = layout.patch_size[p][0], Hh = layout.patch_size[p][1];
    if (W < 2 || Hh < 2) continue;
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (H h : CGAL::halfedges_around_face(m.halfedge(f), m))
      for (int c = 0; c < 2; ++c) {
        lo[c] = (std::min)(lo[c], layout.rect[std::size_t(h)][std::size_t(c)]);
        hi[c] = (std::max)(hi[c], layout.rect[std::size_t(h)][std::size_t(c)]);
      }
    const int i0 = (std::max)(1, int(std::ceil(lo[0] - 1e-9))), i1 = (std::min)(W - 1, int(std::floor(hi[0] + 1e-9)));
    const int j0 = (std::max)(1, int(std::ceil(lo[1] - 1e-9))), j1 = (std::min)(Hh - 1, int(std::floor(hi[1] + 1e-9)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) offer(patch_first[p] + std::size_t(j - 1) * std::size_t(W - 1) + std::size_t(i - 1), f, {{double(i), double(j)}});
  }
  for (std::size_t v = 0; v < count; ++v) {
    const Location& l = location[v];
    if (l.face == none || l.score < -1e-6)
      return fail(std::string("quad vertex ") + std::to_string(v) + (v < nodes_and_arcs ? " (on an arc)" : " (inside a patch)") +
                  " is in no triangle of its patch (best barycentric coordinate " + std::to_string(l.score) + ")");
    // the location's own check: the map image of its barycentric point
    const F f(static_cast<typename Mesh::size_type>(l.face));
    const H h0 = m.halfedge(f), h1 = m.next(h0), h2 = m.next(h1);
    double x = 0., y = 0.;
    int k = 0;
    for (H h : {h0, h1, h2}) {
      x += l.weight[std::size_t(k)] * layout.rect[std::size_t(h)][0];
      y += l.weight[std::size_t(k)] * layout.rect[std::size_t(h)][1];
      ++k;
    }
    report.max_location_error = (std::max)(report.max_location_error, std::hypot(x - l.target[0], y - l.target[1]));
  }

  // the integer points in the integer-grid map itself: the map moves the start map's inside
  // points (only the cones, walls and integer transitions stay), so each vertex is found by a
  // visibility walk from its face in the start map towards its integer point, across edges with
  // their exact integer transitions; the orientations are exact (Epick on doubles)
  {
    const auto uv = halfedge_uv_map(igm);
    using K = CGAL::Epick;
    auto uv_point = [&](H h) { return get(uv, h); };
    std::uint64_t state = 0x9E3779B97F4A7C15ull; // a fixed sequence: the walk is reproducible
    for (std::size_t v = 0; v < count; ++v) {
      Location& l = location[v];
      F f(static_cast<typename Mesh::size_type>(l.face));
      const internal::Chart_transition& motion = layout.motion[tmesh.patch_of_face[l.face]];
      const internal::Exact_point image = motion.apply(internal::Exact_point{internal::Exact(l.target[0]), internal::Exact(l.target[1])});
      K::Point_2 g(CGAL::to_double(image.x), CGAL::to_double(image.y));
      bool found = false;
      for (int step = 0; step < 100000; ++step) {
        const H h0 = igm.halfedge(f), h1 = igm.next(h0), h2 = igm.next(h1);
        const std::array<H, 3> hs{{h0, h1, h2}};
        // the edges whose outer side holds g: edge k runs from prev(hs[k]) to hs[k]
        std::array<int, 3> out{};
        int outs = 0;
        for (int k = 0; k < 3; ++k)
          if (CGAL::orientation(uv_point(igm.prev(hs[std::size_t(k)])), uv_point(hs[std::size_t(k)]), g) == CGAL::RIGHT_TURN)
            out[std::size_t(outs++)] = k;
        if (outs == 0) {
          found = true;
          break;
        }
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        const H h = hs[std::size_t(out[std::size_t((state >> 33) % std::uint64_t(outs))])];
        const H o = igm.opposite(h);
        if (igm.is_border(o)) break;
        // the transition from face(h)'s chart to face(o)'s: a = source(h), b = target(h)
        const auto &a = uv_point(igm.prev(h)), &b = uv_point(h), &a2 = uv_point(o), &b2 = uv_point(igm.prev(o));
        const int r = internal::quarter_turns_between(b.x() - a.x(), b.y() - a.y(), b2.x() - a2.x(), b2.y() - a2.y());
        const auto ra = internal::rotate_quarter_turns(r, a.x(), a.y());
        const auto rg = internal::rotate_quarter_turns(r, g.x(), g.y());
        g = K::Point_2(rg.first + (a2.x() - ra.first), rg.second + (a2.y() - ra.second));
        f = igm.face(o);
      }
      if (!found) {
        ++report.located_in_start_map;
        continue;
      }
      const H h0 = igm.halfedge(f), h1 = igm.next(h0), h2 = igm.next(h1);
      const auto &a = uv_point(h0), &b = uv_point(h1), &c = uv_point(h2);
      const double det = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      const double wb = ((g.x() - a.x()) * (c.y() - a.y()) - (g.y() - a.y()) * (c.x() - a.x())) / det;
      const double wc = ((b.x() - a.x()) * (g.y() - a.y()) - (b.y() - a.y()) * (g.x() - a.x())) / det;
      l.face = std::size_t(f);
      l.weight = {{1. - wb - wc, wb, wc}};
      ++report.located_in_map;
      const double x = l.weight[0] * a.x() + wb * b.x() + wc * c.x(), y = l.weight[0] * a.y() + wb * b.y() + wc * c.y();
      report.max_location_error = (std::max)(report.max_location_error, std::hypot(x - g.x(), y - g.y()));
    }
  }

  // the quad mesh
  quads.clear();
  std::vector<V> quad_vertex(count);
  for (std::size_t v = 0; v < count; ++v) {
    const Location& l = location[v];
    const F f(static_cast<typename Mesh::size_type>(l.face));
    const H h0 = m.halfedge(f), h1 = m.next(h0), h2 = m.next(h1);
    const P &a = m.point(m.target(h0)), &b = m.point(m.target(h1)), &c = m.point(m.target(h2));
    const auto& w = l.weight;
    quad_vertex[v] = quads.add_vertex(P(w[0] * a.x() + w[1] * b.x() + w[2] * c.x(), w[0] * a.y() + w[1] * b.y() + w[2] * c.y(),
                                        w[0] * a.z() + w[1] * b.z() + w[2] * c.z()));
  }
  // per quad face: its patch and its lower-left integer point, for the uv and the features
  struct Quad_origin
  {
    std::size_t patch;
    int i, j;
  };
  std::vector<Quad_origin> origin_of_face;
  // which quad edge joins two vertices: a piece of an arc (its arc and place along it) or an edge
  // inside a patch; two different ones between the same two vertices (two arcs of length 1 between
  // the same nodes, a hole whose boundary is two such arcs) would be one edge of the quad mesh
  using Edge_identity = std::array<std::size_t, 4>;
  std::map<std::pair<std::size_t, std::size_t>, Edge_identity> edge_identity;
  auto identity_of = [&](std::size_t p, const std::array<int, 2>& a, const std::array<int, 2>& b) -> Edge_identity {
    const int W = layout.patch_size[p][0], Hh = layout.patch_size[p][1];
    int side = -1, lo = 0;
    if (a[1] == 0 && b[1] == 0) side = 0, lo = (std::min)(a[0], b[0]);
    else if (a[0] == W && b[0] == W) side = 1, lo = (std::min)(a[1], b[1]);
    else if (a[1] == Hh && b[1] == Hh) side = 2, lo = W - (std::max)(a[0], b[0]);
    else if (a[0] == 0 && b[0] == 0) side = 3, lo = Hh - (std::max)(a[1], b[1]);
    if (side < 0) // inside the patch: horizontal or vertical, at its lower-left end
      return {{0, p, std::size_t((std::min)(a[0], b[0])) * 2 + (a[1] == b[1] ? 0 : 1), std::size_t((std::min)(a[1], b[1]))}};
    int before = 0;
    for (std::size_t arc : tmesh.patches[p].sides[std::size_t(side)]) {
      const int length = layout.arc_length[arc];
      if (lo < before + length) {
        const Tmesh_arc& t = tmesh.arcs[arc];
        const bool forward = t.patch[0] == p && t.side[0] == side;
        return {{1, arc, std::size_t(forward ? lo - before : before + length - lo - 1), 0}};
      }
      before += length;
    }
    return {{2, p, std::size_t(side), std::size_t(lo)}};
  };
  for (std::size_t p = 0; p < tmesh.patches.size(); ++p) {
    const int W = layout.patch_size[p][0], Hh = layout.patch_size[p][1];
    for (int j = 0; j < Hh; ++j)
      for (int i = 0; i < W; ++i) {
        std::array<Grid_point, 4> g;
        if (!grid_point(p, i, j, g[0]) || !grid_point(p, i + 1, j, g[1]) || !grid_point(p, i + 1, j + 1, g[2]) ||
            !grid_point(p, i, j + 1, g[3]))
          return fail("the sides of patch " + std::to_string(p) + " are shorter than its integer size");
        const std::array<std::array<int, 2>, 4> at{{{{i, j}}, {{i + 1, j}}, {{i + 1, j + 1}}, {{i, j + 1}}}};
        for (int k = 0; k < 4; ++k) {
          const std::size_t u = g[std::size_t(k)].vertex, w = g[std::size_t((k + 1) % 4)].vertex;
          const Edge_identity id = identity_of(p, at[std::size_t(k)], at[std::size_t((k + 1) % 4)]);
          const auto key = std::make_pair((std::min)(u, w), (std::max)(u, w));
          const auto seen = edge_identity.emplace(key, id);
          if (!seen.second && seen.first->second != id) {
            report.needs_finer_grid = true;
            return fail("two different quad edges of the T-mesh join the same two vertices (patch " + std::to_string(p) +
                        "): the integer lengths leave a hole or a band one quad wide; a smaller quad size splits them");
          }
        }
        const F q = quads.add_face(quad_vertex[g[0].vertex], quad_vertex[g[1].vertex], quad_vertex[g[2].vertex], quad_vertex[g[3].vertex]);
        if (q == Mesh::null_face())
          return fail("quad (" + std::to_string(i) + ", " + std::to_string(j) + ") of patch " + std::to_string(p) +
                      " cannot be glued to the others (a non-manifold or repeated face)");
        origin_of_face.push_back({p, i, j});
      }
  }

  // properties: integer-grid uv per corner, features along the wall arcs, input locations
  auto quad_uv = quads.template add_property_map<H, Point_2>(Quad_mesh_property_names::uv, Point_2(0., 0.)).first;
  auto feature = get(CGAL::edge_is_feature, quads);
  auto hard = edge_is_hard_map(quads);
  auto igm_feature = get(CGAL::edge_is_feature, igm);
  bool igm_has_hard = false;
  const auto igm_hard = internal::find_feature_property<E, bool>(igm, Feature_property_names::hard, igm_has_hard);
  std::vector<char> arc_is_feature(tmesh.arcs.size(), 0), arc_is_hard(tmesh.arcs.size(), 0);
  for (std::size_t a = 0; a < tmesh.arcs.size(); ++a)
    for (std::size_t hi : tmesh.arcs[a].halfedges) {
      const E e = m.edge(H(static_cast<typename Mesh::size_type>(hi)));
      arc_is_feature[a] = arc_is_feature[a] || get(igm_feature, e);
      arc_is_hard[a] = arc_is_hard[a] || (igm_has_hard && get(igm_hard, e));
    }
  for (F q : quads.faces()) {
    const Quad_origin& o = origin_of_face[std::size_t(q)];
    const internal::Chart_transition& motion = layout.motion[o.patch];
    // halfedge(q) ends at the corner (i + 1, j): add_face links the halfedges in the order given
    const std::array<std::array<int, 2>, 4> corner{{{{o.i, o.j}}, {{o.i + 1, o.j}}, {{o.i + 1, o.j + 1}}, {{o.i, o.j + 1}}}};
    for (H h : CGAL::halfedges_around_face(quads.halfedge(q), quads)) {
      const V t = quads.target(h);
      for (int k = 0; k < 4; ++k) {
        Grid_point g;
        grid_point(o.patch, corner[std::size_t(k)][0], corner[std::size_t(k)][1], g);
        if (quad_vertex[g.vertex] != t) continue;
        const internal::Exact_point image = motion.apply(internal::Exact_point{internal::Exact(corner[std::size_t(k)][0]), internal::Exact(corner[std::size_t(k)][1])});
        put(quad_uv, h, Point_2(CGAL::to_double(image.x), CGAL::to_double(image.y)));
        // the quad edge from the previous corner to this one lies on an arc when both ends are on
        // one side of the patch
        const auto& from = corner[std::size_t((k + 3) % 4)];
        const auto& to = corner[std::size_t(k)];
        const int W = layout.patch_size[o.patch][0], Hh = layout.patch_size[o.patch][1];
        int side = -1;
        if (from[1] == 0 && to[1] == 0) side = 0;
        else if (from[0] == W && to[0] == W) side = 1;
        else if (from[1] == Hh && to[1] == Hh) side = 2;
        else if (from[0] == 0 && to[0] == 0) side = 3;
        if (side < 0) continue;
        // the arc: the one inside which the edge's midpoint lies, found at the integer point of
        // the end that is farther along the side
        const int offset = side == 0 ? (std::max)(from[0], to[0]) : side == 1 ? (std::max)(from[1], to[1])
                         : side == 2 ? W - (std::min)(from[0], to[0]) : Hh - (std::min)(from[1], to[1]);
        int before = 0;
        for (std::size_t a : tmesh.patches[o.patch].sides[std::size_t(side)]) {
          if (offset <= before + layout.arc_length[a]) {
            if (arc_is_feature[a] && !quads.is_border(quads.edge(h))) put(feature, quads.edge(h), true);
            if (arc_is_hard[a] && !quads.is_border(quads.edge(h))) put(hard, quads.edge(h), true);
            break;
          }
          before += layout.arc_length[a];
        }
      }
    }
  }
  {
    auto input_face = quads.template add_property_map<V, std::size_t>(Quad_mesh_property_names::input_face, none).first;
    auto input_weight = quads.template add_property_map<V, std::array<double, 3>>(Quad_mesh_property_names::input_barycentric).first;
    bool has_face_map = false;
    const auto igm_input_face = internal::find_refined_mesh_property<F, std::size_t>(igm, Refined_mesh_property_names::input_face, has_face_map);
    const Mesh& surface = input ? *input : igm;
    for (std::size_t v = 0; v < count; ++v) {
      const F f(static_cast<typename Mesh::size_type>(location[v].face));
      const std::size_t face = input && has_face_map ? get(igm_input_face, f) : std::size_t(f);
      if (face >= surface.num_faces()) continue;
      // barycentric coordinates of the 3D point in its face's plane (least squares)
      const F g(static_cast<typename Mesh::size_type>(face));
      const H h0 = surface.halfedge(g), h1 = surface.next(h0), h2 = surface.next(h1);
      const P &a = surface.point(surface.target(h0)), &b = surface.point(surface.target(h1)), &c = surface.point(surface.target(h2));
      const auto u = b - a, w = c - a, d = quads.point(quad_vertex[v]) - a;
      const double uu = u * u, uw = u * w, ww = w * w, du = d * u, dw = d * w, det = uu * ww - uw * uw;
      const double lb = (ww * du - uw * dw) / det, lc = (uu * dw - uw * du) / det;
      put(input_face, quad_vertex[v], face);
      put(input_weight, quad_vertex[v], std::array<double, 3>{{1. - lb - lc, lb, lc}});
    }
  }

  // checks
  report.quads = quads.number_of_faces();
  report.vertices = quads.number_of_vertices();
  report.edges = quads.number_of_edges();
  for (F q : quads.faces()) report.not_quads += CGAL::halfedges_around_face(quads.halfedge(q), quads).size() != 4;
  report.valid_polygon_mesh = CGAL::is_valid_polygon_mesh(quads);
  report.euler_input = internal::euler_characteristic(igm);
  report.euler_quads = internal::euler_characteristic(quads);
  {
    auto igm_component = igm.template add_property_map<F, std::size_t>("f:penner_quad_check_component", 0).first;
    report.components_input = CGAL::Polygon_mesh_processing::connected_components(igm, igm_component);
    igm.remove_property_map(igm_component);
    auto quad_component = quads.template add_property_map<F, std::size_t>("f:penner_quad_check_component", 0).first;
    report.components_quads = CGAL::Polygon_mesh_processing::connected_components(quads, quad_component);
    quads.remove_property_map(quad_component);
  }
  report.boundary_loops_input = internal::count_boundary_loops(igm);
  report.boundary_loops_quads = internal::count_boundary_loops(quads);
  for (E e : quads.edges()) {
    report.feature_edges += get(feature, e);
    report.hard_edges += get(hard, e);
  }
  if (igm_has_hard)
    for (E e : m.edges())
      if (get(igm_hard, e) && tmesh.arc_of_edge[std::size_t(e)] == none) ++report.hard_edges_uncovered;
  // valences against the map's angles at the nodes: a node of k quarter turns has valence k
  // inside, k + 1 on the boundary; every other vertex is regular
  const std::vector<int> turns = internal::quarter_turns_at_vertices(igm, halfedge_uv_map(igm));
  std::vector<int> expected(count, -1); // nodes only
  for (V v : m.vertices())
    if (node_vertex[std::size_t(v)] != none) expected[node_vertex[std::size_t(v)]] = turns[std::size_t(v)] + (m.is_border(v) ? 1 : 0);
  auto irregular = quads.template add_property_map<V, bool>(Quad_mesh_property_names::irregular, false).first;
  for (std::size_t v = 0; v < count; ++v) {
    const V q = quad_vertex[v];
    const int valence = int(CGAL::halfedges_around_target(quads.halfedge(q), quads).size());
    const bool border = quads.is_border(q);
    const int regular = border ? 3 : 4;
    if (valence != regular) {
      put(irregular, q, true);
      ++report.irregular;
      if (report.irregular_by_valence.size() <= std::size_t(valence)) report.irregular_by_valence.resize(std::size_t(valence) + 1, 0);
      ++report.irregular_by_valence[std::size_t(valence)];
    }
    // a node's valence is its quarter turns (plus one on the boundary): T-junctions and the nodes
    // on straight walls are regular that way, cones and corners are not; every other vertex is regular
    if (expected[v] >= 0) {
      if (valence != expected[v]) ++report.wrong_valence;
    } else if (valence != regular) {
      ++report.irregular_off_singularities;
    }
  }
  // corner angles and aspect ratios in 3D
  report.min_angle_degrees = 180.;
  std::vector<std::pair<double, double>> aspect; // (ratio, area)
  double total_area = 0.;
  for (F q : quads.faces()) {
    std::array<P, 4> c;
    int k = 0;
    for (H h : CGAL::halfedges_around_face(quads.halfedge(q), quads)) {
      if (k < 4) c[std::size_t(k)] = quads.point(quads.target(h));
      ++k;
    }
    if (k != 4) continue;
    for (int i = 0; i < 4; ++i) {
      const auto a = c[std::size_t((i + 3) % 4)] - c[std::size_t(i)], b = c[std::size_t((i + 1) % 4)] - c[std::size_t(i)];
      const double angle = std::atan2(std::sqrt(CGAL::cross_product(a, b).squared_length()), a * b) * 180. / CGAL_PI;
      report.min_angle_degrees = (std::min)(report.min_angle_degrees, angle);
      report.max_angle_degrees = (std::max)(report.max_angle_degrees, angle);
      report.angles_below_1 += angle < 1.;
      report.angles_above_179 += angle > 179.;
    }
    const auto mid_u = (c[1] - CGAL::ORIGIN) + (c[2] - CGAL::ORIGIN) - (c[0] - CGAL::ORIGIN) - (c[3] - CGAL::ORIGIN);
    const auto mid_v = (c[2] - CGAL::ORIGIN) + (c[3] - CGAL::ORIGIN) - (c[0] - CGAL::ORIGIN) - (c[1] - CGAL::ORIGIN);
    const double lu = std::sqrt(mid_u.squared_length()), lv = std::sqrt(mid_v.squared_length());
    const double area = 0.5 * std::sqrt(CGAL::cross_product(c[2] - c[0], c[3] - c[1]).squared_length());
    aspect.push_back({(std::max)(lu, lv) / (std::max)((std::min)(lu, lv), 1e-300), area});
    total_area += area;
  }
  std::sort(aspect.begin(), aspect.end());
  double accumulated = 0.;
  for (const auto& [ratio, area] : aspect) {
    accumulated += area;
    report.aspect_ratio_p99 = ratio;
    if (accumulated >= 0.99 * total_area) break;
  }
  // the Hausdorff distance from the quads (triangulated) to the surface
  if (!quads.is_empty()) {
    Mesh triangles = quads;
    CGAL::Polygon_mesh_processing::triangulate_faces(triangles);
    const Mesh& surface = input ? *input : igm;
    const auto box = CGAL::Polygon_mesh_processing::bbox(surface);
    const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                      CGAL::square(box.zmax() - box.zmin()));
    const double distance = CGAL::Polygon_mesh_processing::approximate_Hausdorff_distance<CGAL::Sequential_tag>(
      triangles, surface, CGAL::parameters::number_of_points_on_faces(std::size_t(4000)).do_sample_edges(false),
      CGAL::parameters::default_values());
    report.hausdorff_over_diagonal = diagonal > 0. ? distance / diagonal : 0.;
  }
  report.ok = true;
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_QUADS_EXTRACT_QUAD_MESH_H
