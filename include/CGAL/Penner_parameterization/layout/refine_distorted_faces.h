// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_LAYOUT_REFINE_DISTORTED_FACES_H
#define CGAL_PENNER_PARAMETERIZATION_LAYOUT_REFINE_DISTORTED_FACES_H

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/layout/refined_mesh_property_maps.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationLayout
/// What `refine_distorted_faces()` did.
struct Face_refinement_report
{
  std::size_t selected_faces = 0;  ///< faces asked for
  std::size_t split_edges = 0;     ///< edges split at their midpoint (the selected faces' and the closure's)
  std::size_t faces_before = 0, faces_after = 0;
  /// per face of the result (by `std::size_t(f)`): the face of the mesh before that contains it
  std::vector<std::size_t> parent_face;
};

/// \ingroup PkgPennerParameterizationLayout
/// refines a parameterized triangle mesh where its map is too distorted, without changing the
/// surface or the map: every edge of the faces for which `selected(f)` holds is split at its
/// midpoint, in 3D and in uv (on both sides of a seam, each side's own midpoint), a face with two
/// split edges has its third split too, and each face is then cut into 4 (three split edges) or 2
/// (one). A piecewise-linear map stays the same map, and since an affine map keeps midpoints, seams
/// stay rotations by k π/2 with the same translation, every cone keeps its angle, the new vertices
/// are flat (2π inside, π on the boundary) and a feature edge's halves stay on its iso-line. What
/// it gives is freedom: a corner of a feature curve or a cone on a coarse mesh concentrates its
/// angle change in the few large faces around it, which no uv optimization can make isometric
/// (CGAL's hand: p99 26.8 however long `optimize_parameterization()` runs); after a refinement the
/// optimization spreads it over smaller faces (manual, section PennerOptimization).
///
/// The properties of the refined mesh (`Refined_mesh_property_names`, and the hard flags of
/// `edge_is_hard_map()`) are carried over: the halves of an edge keep its input edge, feature and
/// hard flags; an edge cut through a face lies inside the parent's input face (no input edge, not
/// a feature); every child keeps its parent's input face; a new vertex has no input vertex.
///
/// \param mesh a triangle mesh with the per-corner uv of `halfedge_uv_map()`
/// \param selected face -> bool
/// \throws std::invalid_argument when a face is not a triangle
template <typename P, typename Selected>
Face_refinement_report refine_distorted_faces(CGAL::Surface_mesh<P>& mesh, Selected selected)
{
  using Mesh = CGAL::Surface_mesh<P>;
  using Vertex_index = typename Mesh::Vertex_index;
  using Halfedge_index = typename Mesh::Halfedge_index;
  using Edge_index = typename Mesh::Edge_index;
  using Face_index = typename Mesh::Face_index;
  using Uv = CGAL::Epick::Point_2;
  Face_refinement_report report;
  report.faces_before = mesh.number_of_faces();
  for (Face_index f : mesh.faces())
    if (mesh.degree(f) != 3)
      throw std::invalid_argument("refine_distorted_faces: face " + std::to_string(std::size_t(f)) + " is not a triangle");

  // the edges to split, closed so that no face has exactly two
  std::vector<char> split(mesh.num_edges(), 0);
  for (Face_index f : mesh.faces()) {
    if (!selected(f)) continue;
    ++report.selected_faces;
    for (Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) split[std::size_t(mesh.edge(h))] = 1;
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (Face_index f : mesh.faces()) {
      int count = 0;
      for (Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) count += split[std::size_t(mesh.edge(h))];
      if (count != 2) continue;
      for (Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) split[std::size_t(mesh.edge(h))] = 1;
      changed = true;
    }
  }
  std::vector<Edge_index> to_split;
  for (Edge_index e : mesh.edges())
    if (split[std::size_t(e)]) to_split.push_back(e);
  report.split_edges = to_split.size();
  report.parent_face.resize(mesh.num_faces());
  for (Face_index f : mesh.faces()) report.parent_face[std::size_t(f)] = std::size_t(f);
  report.faces_after = report.faces_before;
  if (to_split.empty()) return report;

  auto uv = halfedge_uv_map(mesh);
  auto input_vertex = vertex_input_vertex_map(mesh);
  auto input_edge = edge_input_edge_map(mesh);
  auto input_face = face_input_face_map(mesh);
  bool has_feature = false;
  auto feature = internal::find_feature_property<Edge_index, bool>(mesh, Feature_property_names::feature, has_feature);
  bool has_hard = false;
  auto hard = internal::find_feature_property<Edge_index, bool>(mesh, Feature_property_names::hard, has_hard);

  // every parent face's corners (vertex, uv), for its children
  struct Corner { Vertex_index vertex; Uv uv; };
  std::vector<std::vector<Corner>> corners(mesh.num_faces());
  for (Face_index f : mesh.faces())
    for (Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) corners[std::size_t(f)].push_back({mesh.target(h), get(uv, h)});

  // the midpoints' uv on each side of each edge, from that side's ends, all read before the first
  // split (a split leaves a new halfedge, without uv, before the old one's target on one side)
  struct Side { Face_index face; Uv uv; };
  std::vector<std::vector<Side>> sides(to_split.size());
  for (std::size_t i = 0; i < to_split.size(); ++i) {
    const Halfedge_index h = mesh.halfedge(to_split[i]);
    for (Halfedge_index g : {h, mesh.opposite(h)}) {
      if (mesh.is_border(g)) continue;
      const Uv &p = get(uv, mesh.prev(g)), &q = get(uv, g);
      sides[i].push_back({mesh.face(g), Uv((p.x() + q.x()) / 2, (p.y() + q.y()) / 2)});
    }
  }
  std::vector<Vertex_index> midpoints;
  for (std::size_t i = 0; i < to_split.size(); ++i) {
    const Edge_index e = to_split[i];
    const Halfedge_index h = mesh.halfedge(e);
    const P a = mesh.point(mesh.source(h)), b = mesh.point(mesh.target(h));
    const Halfedge_index first = CGAL::Euler::split_edge(h, mesh); // source(h) -> m, then m -> target(h)
    const Vertex_index m = mesh.target(first);
    mesh.point(m) = CGAL::midpoint(a, b);
    put(input_vertex, m, Refined_mesh_property_names::no_index);
    const Edge_index half = mesh.edge(first);
    put(input_edge, half, get(input_edge, e));
    if (has_feature) put(feature, half, get(feature, e));
    if (has_hard) put(hard, half, get(hard, e));
    for (const Side& s : sides[i]) corners[std::size_t(s.face)].push_back({m, s.uv});
    midpoints.push_back(m);
  }
  std::vector<char> is_midpoint(mesh.num_vertices(), 0);
  for (Vertex_index m : midpoints) is_midpoint[std::size_t(m)] = 1;

  // cut each polygon: the corners of the parent off (4 children), or the one midpoint to the
  // opposite corner (2 children)
  std::vector<std::size_t> parent(mesh.num_faces(), std::size_t(-1));
  const std::vector<Face_index> parents(mesh.faces().begin(), mesh.faces().end());
  for (Face_index f : parents) parent[std::size_t(f)] = std::size_t(f);
  auto connect = [&](Face_index f, Vertex_index u, Vertex_index v) {
    Halfedge_index hu, hv;
    for (Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      if (mesh.target(h) == u) hu = h;
      if (mesh.target(h) == v) hv = h;
    }
    const Halfedge_index n = CGAL::Euler::split_face(hu, hv, mesh);
    const std::size_t p = parent[std::size_t(f)];
    parent.resize(mesh.num_faces(), std::size_t(-1));
    parent[std::size_t(mesh.face(n))] = p;
    parent[std::size_t(mesh.face(mesh.opposite(n)))] = p;
    const Edge_index cut = mesh.edge(n);
    put(input_edge, cut, Refined_mesh_property_names::no_index);
    if (has_feature) put(feature, cut, false);
    if (has_hard) put(hard, cut, false);
    return std::make_pair(mesh.face(n), mesh.face(mesh.opposite(n)));
  };
  for (Face_index f : parents) {
    const unsigned degree = mesh.degree(f);
    if (degree == 3) continue;
    std::vector<Vertex_index> ring; // the polygon, from a corner of the parent
    Halfedge_index start = mesh.halfedge(f);
    while (is_midpoint[std::size_t(mesh.target(start))]) start = mesh.next(start);
    for (Halfedge_index h : CGAL::halfedges_around_face(start, mesh)) ring.push_back(mesh.target(h));
    if (degree == 4) { // ring: corner, m, corner, corner or corner, corner, m, corner ...
      std::size_t i = 0;
      while (!is_midpoint[std::size_t(ring[i])]) ++i;
      connect(f, ring[i], ring[(i + 2) % 4]);
    } else { // degree 6: c0 m0 c1 m1 c2 m2
      Face_index rest = f;
      for (int corner = 0; corner < 2; ++corner) {
        const Vertex_index before = ring[std::size_t((2 * corner + 5) % 6)], after = ring[std::size_t(2 * corner + 1)];
        const auto pieces = connect(rest, before, after);
        rest = mesh.degree(pieces.first) > 3 ? pieces.first : pieces.second;
      }
      connect(rest, ring[3], ring[5]);
    }
  }

  // the children's corners and input faces from their parents
  report.parent_face.assign(mesh.num_faces(), std::size_t(-1));
  for (Face_index f : mesh.faces()) {
    const std::size_t p = parent[std::size_t(f)];
    report.parent_face[std::size_t(f)] = p;
    put(input_face, f, get(input_face, Face_index(static_cast<typename Mesh::size_type>(p))));
    for (Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      bool found = false;
      for (const Corner& c : corners[p])
        if (c.vertex == mesh.target(h)) {
          put(uv, h, c.uv);
          found = true;
          break;
        }
      if (!found) throw std::logic_error("refine_distorted_faces: a child corner has no parent corner");
    }
  }
  report.faces_after = mesh.number_of_faces();
  return report;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_LAYOUT_REFINE_DISTORTED_FACES_H
