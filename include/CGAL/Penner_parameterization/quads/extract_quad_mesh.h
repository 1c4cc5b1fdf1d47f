// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_QUADS_EXTRACT_QUAD_MESH_H
#define CGAL_PENNER_PARAMETERIZATION_QUADS_EXTRACT_QUAD_MESH_H

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/internal/compiled_library.h>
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
  /// per face: the face of the input mesh that holds the quad's center (`std::size_t`)
  static constexpr const char* quad_input_face = "f:penner_input_face";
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
  /// cones and dangling ends of the walls (features, boundaries) whose quad vertex is not at their
  /// 3D point (to 1e-9 of the bounding-box diagonal): a feature chain that stops short of its curve's end
  std::size_t pinned_nodes_moved = 0;
  /// the largest distance, in integer-grid units, between a located vertex's map image and its
  /// integer point: the location's own check
  double max_location_error = 0.;
  /// vertices placed at their integer point in the integer-grid map itself (found by a walk from
  /// their place in the start map), and those left at their place in the start map (walk failed)
  std::size_t located_in_map = 0, located_in_start_map = 0;
  /// corner angles in 3D, in degrees, and how many are below 1 or above 179 degrees
  double min_angle_degrees = 0., max_angle_degrees = 0.;
  std::size_t angles_below_1 = 0, angles_above_179 = 0;
  /// area-weighted 99th percentile of the quads' aspect ratio (longer over shorter midline), over
  /// every quad and over the quads none of whose corners is a cone of the map (the quads around a
  /// cone cannot all be square; those at a corner of the features, a cube's say, can)
  double aspect_ratio_p99 = 0., aspect_ratio_p99_away_from_cones = 0.;
  /// approximate Hausdorff distance from the quad mesh to the surface, over its bounding-box diagonal
  double hausdorff_over_diagonal = 0.;
  double seconds = 0.;
  bool is_valid() const
  {
    return ok && not_quads == 0 && valid_polygon_mesh && euler_input == euler_quads && components_input == components_quads &&
           boundary_loops_input == boundary_loops_quads && irregular_off_singularities == 0 && wrong_valence == 0 &&
           hard_edges_uncovered == 0 && pinned_nodes_moved == 0 && max_location_error <= 1e-6 && std::abs(integer_area - double(quads)) <= 1e-6 * (1. + integer_area);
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
      angle[std::size_t(mesh.target(h))] += unsigned_angle(a.x() - p.x(), a.y() - p.y(), b.x() - p.x(), b.y() - p.y());
    }
  std::vector<int> turns(mesh.num_vertices(), 0);
  for (auto v : mesh.vertices()) turns[std::size_t(v)] = int(std::lround(angle[std::size_t(v)] / (CGAL_PI / 2)));
  return turns;
}

// The vertices of the quad mesh of a quantized T-mesh (manual, section PennerQuadMesh): one per node,
// the integer points inside each arc (numbered from its first node), the integer points inside each
// patch; the grid point (i, j) of a patch's rectangle reads its vertex from the arc of its side there.
template <typename P>
class Quad_vertex_numbering
{
public:
  static constexpr std::size_t none = Tmesh_arc::none;
  /// a quad edge, told apart from every other one: (0, patch, 2 x + vertical, y) inside a patch,
  /// (1, arc, piece, 0) along an arc
  using Edge_identity = std::array<std::size_t, 4>;

  explicit Quad_vertex_numbering(const Integer_grid_layout<P>& layout)
    : m_layout(layout), m_tmesh(layout.tmesh), m_node(layout.tmesh.refined.mesh.num_vertices(), none)
  {
    for (const Tmesh_arc& a : m_tmesh.arcs)
      for (std::size_t v : {a.from, a.to})
        if (m_node[v] == none) m_node[v] = m_count++;
    m_nodes = m_count;
    m_arc_first.resize(m_tmesh.arcs.size());
    for (std::size_t a = 0; a < m_tmesh.arcs.size(); ++a) {
      m_arc_first[a] = m_count;
      m_count += std::size_t((std::max)(0, layout.arc_length[a] - 1));
    }
    m_patch_first.resize(m_tmesh.patches.size());
    for (std::size_t p = 0; p < m_tmesh.patches.size(); ++p) {
      m_patch_first[p] = m_count;
      m_count += std::size_t((std::max)(0, layout.patch_size[p][0] - 1)) * std::size_t((std::max)(0, layout.patch_size[p][1] - 1));
    }
  }
  std::size_t size() const { return m_count; }
  bool is_node(std::size_t vertex) const { return vertex < m_nodes; }
  /// the vertex of a node (a vertex of the refined mesh), or none
  std::size_t node(std::size_t refined_vertex) const { return m_node[refined_vertex]; }
  /// the k-th point inside arc a (1 <= k < length), counted from arc.from
  std::size_t arc_point(std::size_t a, int k) const { return m_arc_first[a] + std::size_t(k - 1); }
  std::size_t patch_point(std::size_t p, int i, int j) const
  {
    return m_patch_first[p] + std::size_t(j - 1) * std::size_t(m_layout.patch_size[p][0] - 1) + std::size_t(i - 1);
  }
  /// the vertex of grid point (i, j) of patch p; none when the patch's sides are too short
  std::size_t grid_point(std::size_t p, int i, int j) const
  {
    const int W = m_layout.patch_size[p][0], Hh = m_layout.patch_size[p][1];
    if (j == 0) return on_side(p, 0, i);
    if (i == W) return on_side(p, 1, j);
    if (j == Hh) return on_side(p, 2, W - i);
    if (i == 0) return on_side(p, 3, Hh - j);
    return patch_point(p, i, j);
  }
  /// the quad edge of patch p between its grid points a and b (one unit apart)
  Edge_identity edge_identity(std::size_t p, const std::array<int, 2>& a, const std::array<int, 2>& b) const
  {
    const int W = m_layout.patch_size[p][0], Hh = m_layout.patch_size[p][1];
    int side = -1, lo = 0; // the side, and the edge's first unit along it
    if (a[1] == 0 && b[1] == 0) side = 0, lo = (std::min)(a[0], b[0]);
    else if (a[0] == W && b[0] == W) side = 1, lo = (std::min)(a[1], b[1]);
    else if (a[1] == Hh && b[1] == Hh) side = 2, lo = W - (std::max)(a[0], b[0]);
    else if (a[0] == 0 && b[0] == 0) side = 3, lo = Hh - (std::max)(a[1], b[1]);
    if (side < 0)
      return {{0, p, std::size_t((std::min)(a[0], b[0])) * 2 + (a[1] == b[1] ? 0 : 1), std::size_t((std::min)(a[1], b[1]))}};
    int before = 0;
    for (std::size_t arc : m_tmesh.patches[p].sides[std::size_t(side)]) {
      const int length = m_layout.arc_length[arc];
      if (lo < before + length) {
        const Tmesh_arc& t = m_tmesh.arcs[arc];
        const bool forward = t.patch[0] == p && t.side[0] == side;
        return {{1, arc, std::size_t(forward ? lo - before : before + length - lo - 1), 0}};
      }
      before += length;
    }
    return {{2, p, std::size_t(side), std::size_t(lo)}}; // past the side's end: grid_point() says so
  }

private:
  std::size_t on_side(std::size_t p, int s, int offset) const
  {
    int before = 0;
    for (std::size_t a : m_tmesh.patches[p].sides[std::size_t(s)]) {
      const int length = m_layout.arc_length[a];
      if (offset <= before + length) {
        const Tmesh_arc& arc = m_tmesh.arcs[a];
        const bool forward = arc.patch[0] == p && arc.side[0] == s;
        const int k = forward ? offset - before : before + length - offset; // from arc.from
        return k == 0 ? m_node[arc.from] : k == length ? m_node[arc.to] : arc_point(a, k);
      }
      before += length;
    }
    return none;
  }

  const Integer_grid_layout<P>& m_layout;
  const Tmesh<P>& m_tmesh;
  std::vector<std::size_t> m_node, m_arc_first, m_patch_first;
  std::size_t m_count = 0, m_nodes = 0;
};

// where a quad vertex is: a face of the refined mesh and barycentric coordinates there (of the
// targets of halfedge(face), next, prev), and its integer point in that face's chart
struct Quad_vertex_location
{
  std::size_t face = std::size_t(-1);
  std::array<double, 3> weight{{0., 0., 0.}};
  double score = -1e300; // the smallest barycentric coordinate: the best face has the largest
  std::array<double, 2> target{{0., 0.}};
};

// keeps face f of the start map for the point q of its patch's rectangle when q is deeper inside f
// (by its smallest barycentric coordinate) than in the face `l` holds
template <typename P>
void offer_start_map_face(const Integer_grid_layout<P>& layout, typename CGAL::Surface_mesh<P>::Face_index f,
                          const std::array<double, 2>& q, Quad_vertex_location& l)
{
  const CGAL::Surface_mesh<P>& m = layout.tmesh.refined.mesh;
  const auto h0 = m.halfedge(f), h1 = m.next(h0), h2 = m.next(h1);
  const auto &a = layout.rect[std::size_t(h0)], &b = layout.rect[std::size_t(h1)], &c = layout.rect[std::size_t(h2)];
  const double det = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  std::array<double, 3> w;
  w[1] = ((q[0] - a[0]) * (c[1] - a[1]) - (q[1] - a[1]) * (c[0] - a[0])) / det;
  w[2] = ((b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0])) / det;
  w[0] = 1. - w[1] - w[2];
  const double score = (std::min)({w[0], w[1], w[2]});
  if (!(score > l.score)) return;
  l.face = std::size_t(f);
  l.weight = w;
  l.score = score;
  l.target = q;
}

// calls visit(p, i, j) for the points (i + offset, j + offset) of the box of face f in the rectangle
// of its patch p, for first <= i < W and first <= j < H, W x H the patch's size
template <typename P, typename Visit>
void for_each_grid_point_in_face_box(const Integer_grid_layout<P>& layout, typename CGAL::Surface_mesh<P>::Face_index f,
                                     double offset, int first, Visit visit)
{
  const CGAL::Surface_mesh<P>& m = layout.tmesh.refined.mesh;
  const std::size_t p = layout.tmesh.patch_of_face[std::size_t(f)];
  const int W = layout.patch_size[p][0], Hh = layout.patch_size[p][1];
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (auto h : CGAL::halfedges_around_face(m.halfedge(f), m))
    for (int c = 0; c < 2; ++c) {
      lo[c] = (std::min)(lo[c], layout.rect[std::size_t(h)][std::size_t(c)]);
      hi[c] = (std::max)(hi[c], layout.rect[std::size_t(h)][std::size_t(c)]);
    }
  const int i0 = (std::max)(first, int(std::ceil(lo[0] - offset - 1e-9))), i1 = (std::min)(W - 1, int(std::floor(hi[0] - offset + 1e-9)));
  const int j0 = (std::max)(first, int(std::ceil(lo[1] - offset - 1e-9))), j1 = (std::min)(Hh - 1, int(std::floor(hi[1] - offset + 1e-9)));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) visit(p, i, j);
}

// every quad's center (i + 1/2, j + 1/2 in its patch's rectangle) in the start map, quads numbered
// patch by patch, row by row: the face of the quad mesh's face map
template <typename P>
std::vector<Quad_vertex_location> locate_quad_centers_in_start_map(const Integer_grid_layout<P>& layout)
{
  const Tmesh<P>& tmesh = layout.tmesh;
  std::vector<std::size_t> first(tmesh.patches.size() + 1, 0);
  for (std::size_t p = 0; p < tmesh.patches.size(); ++p)
    first[p + 1] = first[p] + std::size_t(layout.patch_size[p][0]) * std::size_t(layout.patch_size[p][1]);
  std::vector<Quad_vertex_location> location(first.back());
  for (auto f : tmesh.refined.mesh.faces())
    for_each_grid_point_in_face_box(layout, f, 0.5, 0, [&](std::size_t p, int i, int j) {
      offer_start_map_face(layout, f, {{i + 0.5, j + 0.5}},
                           location[first[p] + std::size_t(j) * std::size_t(layout.patch_size[p][0]) + std::size_t(i)]);
    });
  return location;
}

// every quad vertex in the start map, where each patch is exactly its integer rectangle: a node at a
// corner of a face around it, an arc's point on the arc's edges (in patch[0]'s rectangle), a patch's
// point in the face of the patch that holds it best (each face offers the integer points of its box)
template <typename P>
std::vector<Quad_vertex_location> locate_in_start_map(const Integer_grid_layout<P>& layout, const Quad_vertex_numbering<P>& numbering)
{
  using Mesh = CGAL::Surface_mesh<P>;
  using H = typename Mesh::Halfedge_index;
  using F = typename Mesh::Face_index;
  using V = typename Mesh::Vertex_index;
  const Tmesh<P>& tmesh = layout.tmesh;
  const Mesh& m = tmesh.refined.mesh;
  std::vector<Quad_vertex_location> location(numbering.size());
  auto offer = [&](std::size_t vertex, F f, const std::array<double, 2>& q) { offer_start_map_face(layout, f, q, location[vertex]); };
  for (V v : m.vertices()) {
    if (numbering.node(std::size_t(v)) == Quad_vertex_numbering<P>::none) continue;
    for (H h : CGAL::halfedges_around_target(m.halfedge(v), m)) {
      if (m.is_border(h)) continue;
      offer(numbering.node(std::size_t(v)), m.face(h), layout.rect[std::size_t(h)]);
      break;
    }
  }
  for (std::size_t a = 0; a < tmesh.arcs.size(); ++a) {
    const Tmesh_arc& arc = tmesh.arcs[a];
    const int s = arc.side[0];
    const std::array<double, 2> d = s == 0 ? std::array<double, 2>{{1., 0.}}
                                  : s == 1 ? std::array<double, 2>{{0., 1.}}
                                  : s == 2 ? std::array<double, 2>{{-1., 0.}}
                                           : std::array<double, 2>{{0., -1.}};
    const H first(static_cast<typename Mesh::size_type>(arc.halfedges.front()));
    const auto& origin = layout.rect[std::size_t(m.prev(first))]; // arc.from, an integer point
    for (int k = 1; k < layout.arc_length[a]; ++k) {
      const std::array<double, 2> q{{std::round(origin[0] + k * d[0]), std::round(origin[1] + k * d[1])}};
      const double along = q[0] * d[0] + q[1] * d[1];
      for (std::size_t hi : arc.halfedges) {
        const H h(static_cast<typename Mesh::size_type>(hi));
        const auto &r0 = layout.rect[std::size_t(m.prev(h))], &r1 = layout.rect[std::size_t(h)];
        if (along < r0[0] * d[0] + r0[1] * d[1] - 1e-9 || along > r1[0] * d[0] + r1[1] * d[1] + 1e-9) continue;
        offer(numbering.arc_point(a, k), m.face(h), q);
        break;
      }
    }
  }
  for (F f : m.faces())
    for_each_grid_point_in_face_box(layout, f, 0., 1, [&](std::size_t p, int i, int j) {
      offer(numbering.patch_point(p, i, j), f, {{double(i), double(j)}});
    });
  return location;
}

// a visibility walk in the integer-grid map `uv` of `mesh` from face f towards the point g of f's
// chart: at each step it crosses an edge whose outer side holds g (one at random of at most two,
// from `state`, so that it cannot cycle), g mapped by the edge's exact integer transition; the
// orientations are exact (Epick on the map's doubles). True, with f, g and the barycentric
// coordinates of g in f, when a face holds g within the step cap.
template <typename Mesh, typename UvMap>
bool walk_to_point(const Mesh& mesh, UvMap uv, typename Mesh::Face_index& f, CGAL::Epick::Point_2& g, std::uint64_t& state,
                   std::array<double, 3>& weight)
{
  using H = typename Mesh::Halfedge_index;
  using Point_2 = CGAL::Epick::Point_2;
  for (int step = 0; step < 100000; ++step) {
    const H h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    const std::array<H, 3> hs{{h0, h1, h2}};
    std::array<int, 3> out{};
    int outs = 0;
    for (int k = 0; k < 3; ++k) // edge k runs from prev(hs[k]) to hs[k]
      if (CGAL::orientation(get(uv, mesh.prev(hs[std::size_t(k)])), get(uv, hs[std::size_t(k)]), g) == CGAL::RIGHT_TURN)
        out[std::size_t(outs++)] = k;
    if (outs == 0) {
      const Point_2 &a = get(uv, h0), &b = get(uv, h1), &c = get(uv, h2);
      const double det = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      weight[1] = ((g.x() - a.x()) * (c.y() - a.y()) - (g.y() - a.y()) * (c.x() - a.x())) / det;
      weight[2] = ((b.x() - a.x()) * (g.y() - a.y()) - (b.y() - a.y()) * (g.x() - a.x())) / det;
      weight[0] = 1. - weight[1] - weight[2];
      return true;
    }
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const H h = hs[std::size_t(out[std::size_t((state >> 33) % std::uint64_t(outs))])];
    const H o = mesh.opposite(h);
    if (mesh.is_border(o)) return false;
    // the transition from face(h)'s chart to face(o)'s, read from the edge's ends a = source(h), b = target(h)
    const Point_2 &a = get(uv, mesh.prev(h)), &b = get(uv, h), &a2 = get(uv, o), &b2 = get(uv, mesh.prev(o));
    const int r = quarter_turns_between(b.x() - a.x(), b.y() - a.y(), b2.x() - a2.x(), b2.y() - a2.y());
    const auto ra = rotate_quarter_turns(r, a.x(), a.y());
    const auto rg = rotate_quarter_turns(r, g.x(), g.y());
    g = Point_2(rg.first + (a2.x() - ra.first), rg.second + (a2.y() - ra.second));
    f = mesh.face(o);
  }
  return false;
}

// the checks and measures of a quad mesh against the integer-grid map's mesh it came from
// (`Quad_mesh_report`): counts, topology, valences at the nodes, features, 3D shape, Hausdorff
template <typename P>
void check_quad_mesh(CGAL::Surface_mesh<P>& igm, const Integer_grid_layout<P>& layout, const Quad_vertex_numbering<P>& numbering,
                     const std::vector<typename CGAL::Surface_mesh<P>::Vertex_index>& quad_vertex, CGAL::Surface_mesh<P>& quads,
                     const CGAL::Surface_mesh<P>* input, Quad_mesh_report& report)
{
  using Mesh = CGAL::Surface_mesh<P>;
  using H = typename Mesh::Halfedge_index;
  using F = typename Mesh::Face_index;
  using E = typename Mesh::Edge_index;
  using V = typename Mesh::Vertex_index;
  const Mesh& m = layout.tmesh.refined.mesh;
  report.quads = quads.number_of_faces();
  report.vertices = quads.number_of_vertices();
  report.edges = quads.number_of_edges();
  for (F q : quads.faces()) report.not_quads += CGAL::halfedges_around_face(quads.halfedge(q), quads).size() != 4;
  report.valid_polygon_mesh = CGAL::is_valid_polygon_mesh(quads);
  report.euler_input = euler_characteristic(igm);
  report.euler_quads = euler_characteristic(quads);
  {
    auto igm_component = igm.template add_property_map<F, std::size_t>("f:penner_quad_check_component", 0).first;
    report.components_input = CGAL::Polygon_mesh_processing::connected_components(igm, igm_component);
    igm.remove_property_map(igm_component);
    auto quad_component = quads.template add_property_map<F, std::size_t>("f:penner_quad_check_component", 0).first;
    report.components_quads = CGAL::Polygon_mesh_processing::connected_components(quads, quad_component);
    quads.remove_property_map(quad_component);
  }
  report.boundary_loops_input = count_boundary_loops(igm);
  report.boundary_loops_quads = count_boundary_loops(quads);
  const auto feature = get(CGAL::edge_is_feature, quads);
  const auto hard = edge_is_hard_map(quads);
  for (E e : quads.edges()) {
    report.feature_edges += get(feature, e);
    report.hard_edges += get(hard, e);
  }
  bool igm_has_hard = false;
  const auto igm_hard = find_feature_property<E, bool>(igm, Feature_property_names::hard, igm_has_hard);
  if (igm_has_hard)
    for (E e : m.edges())
      if (get(igm_hard, e) && layout.tmesh.arc_of_edge[std::size_t(e)] == Tmesh_arc::none) ++report.hard_edges_uncovered;
  // the cones and the dangling wall ends keep their integer point in the map, so their quad vertex
  // is the vertex itself
  {
    const auto box = CGAL::Polygon_mesh_processing::bbox(m);
    const double tolerance = 1e-9 * std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                              CGAL::square(box.zmax() - box.zmin()));
    for (V v : m.vertices()) {
      const std::size_t node = numbering.node(std::size_t(v));
      if (node == Quad_vertex_numbering<P>::none || m.is_border(v)) continue;
      if (!layout.tmesh.is_cone[std::size_t(v)] && !layout.tmesh.is_dangling_wall_end[std::size_t(v)]) continue;
      report.pinned_nodes_moved += std::sqrt(CGAL::to_double(CGAL::squared_distance(quads.point(quad_vertex[node]), m.point(v)))) > tolerance;
    }
  }
  // a node's valence is its quarter turns in the map (one more on the boundary): T-junctions and the
  // nodes on straight walls are regular that way, cones and corners are not; every other vertex is
  // regular
  const std::vector<int> turns = quarter_turns_at_vertices(igm, halfedge_uv_map(igm));
  std::vector<int> expected(numbering.size(), -1);
  for (V v : m.vertices())
    if (numbering.node(std::size_t(v)) != Quad_vertex_numbering<P>::none)
      expected[numbering.node(std::size_t(v))] = turns[std::size_t(v)] + (m.is_border(v) ? 1 : 0);
  auto irregular = quads.template add_property_map<V, bool>(Quad_mesh_property_names::irregular, false).first;
  for (std::size_t v = 0; v < numbering.size(); ++v) {
    const V q = quad_vertex[v];
    const int valence = int(CGAL::halfedges_around_target(quads.halfedge(q), quads).size());
    const int regular = quads.is_border(q) ? 3 : 4;
    if (valence != regular) {
      put(irregular, q, true);
      ++report.irregular;
      if (report.irregular_by_valence.size() <= std::size_t(valence)) report.irregular_by_valence.resize(std::size_t(valence) + 1, 0);
      ++report.irregular_by_valence[std::size_t(valence)];
    }
    if (expected[v] >= 0) report.wrong_valence += valence != expected[v];
    else report.irregular_off_singularities += valence != regular;
  }
  // corner angles and aspect ratios (longer over shorter midline) in 3D
  report.min_angle_degrees = 180.;
  std::vector<std::pair<double, double>> aspect, aspect_away; // (ratio, area)
  std::vector<bool> at_cone(quads.num_vertices(), false);
  for (V v : m.vertices()) {
    const std::size_t node = numbering.node(std::size_t(v));
    if (node != Quad_vertex_numbering<P>::none && layout.tmesh.is_cone[std::size_t(v)]) at_cone[std::size_t(quad_vertex[node])] = true;
  }
  for (F q : quads.faces()) {
    std::array<P, 4> c;
    int k = 0;
    bool touches_cone = false;
    for (H h : CGAL::halfedges_around_face(quads.halfedge(q), quads)) {
      if (k < 4) c[std::size_t(k)] = quads.point(quads.target(h));
      touches_cone = touches_cone || at_cone[std::size_t(quads.target(h))];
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
    if (!touches_cone) aspect_away.push_back(aspect.back());
  }
  report.aspect_ratio_p99 = area_weighted_percentile(std::move(aspect));
  report.aspect_ratio_p99_away_from_cones = area_weighted_percentile(std::move(aspect_away));
  // the Hausdorff distance from the quads (triangulated) to the surface, measured at the vertices,
  // the edge midpoints and the centroids of their triangles: the same points from run to run (CGAL's
  // random sampling of approximate_Hausdorff_distance() is not, even with a seed), and where a chord
  // is farthest from a smooth surface
  if (!quads.is_empty()) {
    Mesh triangles = quads;
    CGAL::Polygon_mesh_processing::triangulate_faces(triangles);
    std::vector<P> samples;
    for (V v : triangles.vertices()) samples.push_back(triangles.point(v));
    for (E e : triangles.edges()) samples.push_back(CGAL::midpoint(triangles.point(triangles.vertex(e, 0)), triangles.point(triangles.vertex(e, 1))));
    for (F f : triangles.faces()) {
      const H h = triangles.halfedge(f);
      samples.push_back(CGAL::centroid(triangles.point(triangles.target(h)), triangles.point(triangles.target(triangles.next(h))),
                                       triangles.point(triangles.source(h))));
    }
    const Mesh& surface = input ? *input : igm;
    const auto box = CGAL::Polygon_mesh_processing::bbox(surface);
    const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                      CGAL::square(box.zmax() - box.zmin()));
    const double distance = CGAL::Polygon_mesh_processing::max_distance_to_triangle_mesh<CGAL::Sequential_tag>(samples, surface);
    report.hausdorff_over_diagonal = diagonal > 0. ? distance / diagonal : 0.;
  }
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
  using Numbering = internal::Quad_vertex_numbering<P>;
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
  for (std::size_t p = 0; p < tmesh.patches.size(); ++p)
    if (layout.patch_size[p][0] < 1 || layout.patch_size[p][1] < 1) return fail("patch " + std::to_string(p) + " of the T-mesh is collapsed");
  const Numbering numbering(layout);

  // every vertex in the start map, then at its integer point in the integer-grid map itself: the
  // map moves the start map's inside points (only the cones, walls and integer transitions stay), so
  // the walk starts from the start map's face
  std::vector<internal::Quad_vertex_location> location = internal::locate_in_start_map(layout, numbering);
  for (std::size_t v = 0; v < location.size(); ++v) {
    const internal::Quad_vertex_location& l = location[v];
    if (l.face == none || l.score < -1e-6)
      return fail("quad vertex " + std::to_string(v) + (numbering.is_node(v) ? " (a node)" : "") +
                  " is in no triangle of its patch (best barycentric coordinate " + std::to_string(l.score) + ")");
  }
  const auto uv = halfedge_uv_map(igm);
  std::uint64_t state = 0x9E3779B97F4A7C15ull; // a fixed sequence: the walk is reproducible
  // each location moved from the start map to the integer-grid map, where a walk finds it; with
  // `counted` into the report's counts and location error
  auto locate_in_map = [&](std::vector<internal::Quad_vertex_location>& locations, bool counted) {
    for (internal::Quad_vertex_location& l : locations) {
      if (l.face == none) continue;
      F f(static_cast<typename Mesh::size_type>(l.face));
      const internal::Chart_transition& motion = layout.motion[tmesh.patch_of_face[l.face]];
      const internal::Exact_point image = motion.apply(internal::Exact_point{internal::Exact(l.target[0]), internal::Exact(l.target[1])});
      Point_2 g(CGAL::to_double(image.x), CGAL::to_double(image.y));
      std::array<double, 3> weight;
      if (!internal::walk_to_point(igm, uv, f, g, state, weight)) {
        if (counted) ++report.located_in_start_map;
        continue;
      }
      l.face = std::size_t(f);
      l.weight = weight;
      if (!counted) continue;
      ++report.located_in_map;
      // the location's own check: the map image of its barycentric point
      const H h0 = igm.halfedge(f), h1 = igm.next(h0), h2 = igm.next(h1);
      const double x = weight[0] * get(uv, h0).x() + weight[1] * get(uv, h1).x() + weight[2] * get(uv, h2).x();
      const double y = weight[0] * get(uv, h0).y() + weight[1] * get(uv, h1).y() + weight[2] * get(uv, h2).y();
      report.max_location_error = (std::max)(report.max_location_error, std::hypot(x - g.x(), y - g.y()));
    }
  };
  locate_in_map(location, true);
  std::vector<internal::Quad_vertex_location> center = internal::locate_quad_centers_in_start_map(layout);
  locate_in_map(center, false);

  // the quad mesh: its vertices at their 3D points, its faces patch by patch; two different quad
  // edges between the same two vertices (two arcs of length 1 between the same nodes, a hole whose
  // boundary is two such arcs) would be one edge of the mesh, so they are refused
  quads.clear();
  std::vector<V> quad_vertex(numbering.size());
  for (std::size_t v = 0; v < numbering.size(); ++v) {
    const internal::Quad_vertex_location& l = location[v];
    const F f(static_cast<typename Mesh::size_type>(l.face));
    const H h0 = m.halfedge(f), h1 = m.next(h0), h2 = m.next(h1);
    const P &a = m.point(m.target(h0)), &b = m.point(m.target(h1)), &c = m.point(m.target(h2));
    const auto& w = l.weight;
    quad_vertex[v] = quads.add_vertex(P(w[0] * a.x() + w[1] * b.x() + w[2] * c.x(), w[0] * a.y() + w[1] * b.y() + w[2] * c.y(),
                                        w[0] * a.z() + w[1] * b.z() + w[2] * c.z()));
  }
  std::vector<char> arc_is_feature(tmesh.arcs.size(), 0), arc_is_hard(tmesh.arcs.size(), 0);
  {
    const auto igm_feature = get(CGAL::edge_is_feature, igm);
    bool igm_has_hard = false;
    const auto igm_hard = internal::find_feature_property<E, bool>(igm, Feature_property_names::hard, igm_has_hard);
    for (std::size_t a = 0; a < tmesh.arcs.size(); ++a)
      for (std::size_t hi : tmesh.arcs[a].halfedges) {
        const E e = m.edge(H(static_cast<typename Mesh::size_type>(hi)));
        arc_is_feature[a] = arc_is_feature[a] || get(igm_feature, e);
        arc_is_hard[a] = arc_is_hard[a] || (igm_has_hard && get(igm_hard, e));
      }
  }
  auto quad_uv = quads.template add_property_map<H, Point_2>(Quad_mesh_property_names::uv, Point_2(0., 0.)).first;
  auto feature = get(CGAL::edge_is_feature, quads);
  auto hard = edge_is_hard_map(quads);
  std::map<std::pair<std::size_t, std::size_t>, typename Numbering::Edge_identity> edge_identity;
  for (std::size_t p = 0; p < tmesh.patches.size(); ++p) {
    const int W = layout.patch_size[p][0], Hh = layout.patch_size[p][1];
    for (int j = 0; j < Hh; ++j)
      for (int i = 0; i < W; ++i) {
        const std::array<std::array<int, 2>, 4> at{{{{i, j}}, {{i + 1, j}}, {{i + 1, j + 1}}, {{i, j + 1}}}};
        std::array<std::size_t, 4> g;
        for (int k = 0; k < 4; ++k) {
          g[std::size_t(k)] = numbering.grid_point(p, at[std::size_t(k)][0], at[std::size_t(k)][1]);
          if (g[std::size_t(k)] == none) return fail("the sides of patch " + std::to_string(p) + " are shorter than its integer size");
        }
        std::array<typename Numbering::Edge_identity, 4> id; // edge k: from corner k to corner k + 1
        for (int k = 0; k < 4; ++k) {
          const std::size_t u = g[std::size_t(k)], w = g[std::size_t((k + 1) % 4)];
          id[std::size_t(k)] = numbering.edge_identity(p, at[std::size_t(k)], at[std::size_t((k + 1) % 4)]);
          const auto seen = edge_identity.emplace(std::make_pair((std::min)(u, w), (std::max)(u, w)), id[std::size_t(k)]);
          if (!seen.second && seen.first->second != id[std::size_t(k)]) {
            report.needs_finer_grid = true;
            return fail("two different quad edges of the T-mesh join the same two vertices (patch " + std::to_string(p) +
                        "): the integer lengths leave a hole or a band one quad wide; a smaller quad size splits them");
          }
        }
        const F q = quads.add_face(quad_vertex[g[0]], quad_vertex[g[1]], quad_vertex[g[2]], quad_vertex[g[3]]);
        if (q == Mesh::null_face())
          return fail("quad (" + std::to_string(i) + ", " + std::to_string(j) + ") of patch " + std::to_string(p) +
                      " cannot be glued to the others (a non-manifold or repeated face)");
        // per corner its integer-grid uv; per edge on a wall arc its feature flags
        const internal::Chart_transition& motion = layout.motion[p];
        for (H h : CGAL::halfedges_around_face(quads.halfedge(q), quads)) {
          int c = 0;
          while (c < 3 && quad_vertex[g[std::size_t(c)]] != quads.target(h)) ++c;
          const internal::Exact_point image =
            motion.apply(internal::Exact_point{internal::Exact(at[std::size_t(c)][0]), internal::Exact(at[std::size_t(c)][1])});
          put(quad_uv, h, Point_2(CGAL::to_double(image.x), CGAL::to_double(image.y)));
          const auto& e = id[std::size_t((c + 3) % 4)]; // the edge that ends at corner c
          if (e[0] == 1 && !quads.is_border(quads.edge(h))) {
            if (arc_is_feature[e[1]]) put(feature, quads.edge(h), true);
            if (arc_is_hard[e[1]]) put(hard, quads.edge(h), true);
          }
        }
      }
  }
  // per vertex its input face and barycentric coordinates there (least squares in the face's plane),
  // per quad the input face of its center
  {
    auto input_face = quads.template add_property_map<V, std::size_t>(Quad_mesh_property_names::input_face, none).first;
    auto input_weight = quads.template add_property_map<V, std::array<double, 3>>(Quad_mesh_property_names::input_barycentric).first;
    bool has_face_map = false;
    const auto igm_input_face = internal::find_refined_mesh_property<F, std::size_t>(igm, Refined_mesh_property_names::input_face, has_face_map);
    const Mesh& surface = input ? *input : igm;
    auto quad_input_face = quads.template add_property_map<F, std::size_t>(Quad_mesh_property_names::quad_input_face, none).first;
    std::size_t k = 0; // the quads were added in the order of their centers
    for (F q : quads.faces()) {
      const std::size_t f = k < center.size() ? center[k++].face : none;
      if (f == none) continue;
      put(quad_input_face, q, input && has_face_map ? get(igm_input_face, F(static_cast<typename Mesh::size_type>(f))) : f);
    }
    for (std::size_t v = 0; v < numbering.size(); ++v) {
      const F f(static_cast<typename Mesh::size_type>(location[v].face));
      const std::size_t face = input && has_face_map ? get(igm_input_face, f) : std::size_t(f);
      if (face >= surface.num_faces()) continue;
      const F s(static_cast<typename Mesh::size_type>(face));
      const H h0 = surface.halfedge(s), h1 = surface.next(h0), h2 = surface.next(h1);
      const P &a = surface.point(surface.target(h0)), &b = surface.point(surface.target(h1)), &c = surface.point(surface.target(h2));
      const auto u = b - a, w = c - a, d = quads.point(quad_vertex[v]) - a;
      const double uu = u * u, uw = u * w, ww = w * w, du = d * u, dw = d * w, det = uu * ww - uw * uw;
      const double lb = (ww * du - uw * dw) / det, lc = (uu * dw - uw * du) / det;
      put(input_face, quad_vertex[v], face);
      put(input_weight, quad_vertex[v], std::array<double, 3>{{1. - lb - lc, lb, lc}});
    }
  }
  internal::check_quad_mesh(igm, layout, numbering, quad_vertex, quads, input, report);
  report.ok = true;
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

#ifdef CGAL_PENNER_PARAMETERIZATION_COMPILED
// compiled in CGAL::Penner_parameterization_compiled (internal/compiled_library.h)
extern template Quad_mesh_report extract_quad_mesh<internal::compiled::Point>(
  internal::compiled::Mesh&, const internal::Integer_grid_layout<internal::compiled::Point>&, internal::compiled::Mesh&,
  const internal::compiled::Mesh*);
#endif

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_QUADS_EXTRACT_QUAD_MESH_H
