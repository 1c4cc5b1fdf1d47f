// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTRINSIC_INTERNAL_SOURCE_MESH_DATA_H
#define CGAL_PENNER_PARAMETERIZATION_INTRINSIC_INTERNAL_SOURCE_MESH_DATA_H

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

/// Raw arrays of an intrinsic triangulation built from a source mesh, before the Penner coordinates
/// are computed: either the closed mesh itself or the symmetric double cover of a mesh with boundary.
struct Source_mesh_data
{
  std::vector<int> next, target, face;   // per halfedge, opposite(h) == h ^ 1
  int number_of_faces = 0;
  int number_of_vertices = 0;
  bool is_double_cover = false;
  std::vector<char> type;                // per halfedge: 0 closed, 1 sheet one, 2 sheet two
  std::vector<int> reflection;           // per halfedge (double cover only)
  std::vector<int> vertex_to_source;     // per vertex: source mesh vertex index
  std::vector<int> vertex_reflection;    // per vertex (double cover only); Sigma vertices are fixed
  std::vector<int> face_to_source;       // per face: source face index
  std::vector<char> face_in_first_sheet; // per face
  std::vector<int> edge_to_source;       // per edge: source edge index
  std::vector<int> edge_coordinate;      // per edge: index of its reduced coordinate
  int number_of_coordinates = 0;
  std::vector<double> log_squared_length; // per edge: 2 log l of the source embedding
};

template <typename Point>
double source_log_squared_length(const CGAL::Surface_mesh<Point>& tm,
                                 typename CGAL::Surface_mesh<Point>::Halfedge_index h)
{
  const double d = CGAL::to_double(CGAL::squared_distance(tm.point(tm.source(h)), tm.point(tm.target(h))));
  if (!(d > 0.) || !std::isfinite(d))
    throw std::invalid_argument("Penner_triangulation: zero-length or non-finite edge");
  return std::log(d);
}

template <typename Point>
void check_source_mesh(const CGAL::Surface_mesh<Point>& tm)
{
  if (tm.has_garbage())
    throw std::invalid_argument("Penner_triangulation: the mesh has garbage; call collect_garbage() first");
  if (num_faces(tm) == 0 || !CGAL::is_triangle_mesh(tm))
    throw std::invalid_argument("Penner_triangulation: the mesh must be a non-empty triangle mesh");
}

/// arrays of a closed mesh. Surface_mesh already stores halfedges in opposite pairs (2e, 2e+1), so its
/// indices are kept: halfedge, edge, vertex and face ids equal the source ones.
template <typename Point>
Source_mesh_data closed_mesh_data(const CGAL::Surface_mesh<Point>& tm)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  check_source_mesh(tm);
  Source_mesh_data d;
  const int nh = static_cast<int>(num_halfedges(tm)), ne = nh / 2;
  d.number_of_faces = static_cast<int>(num_faces(tm));
  d.number_of_vertices = static_cast<int>(num_vertices(tm));
  d.next.assign(nh, -1);
  d.target.assign(nh, -1);
  d.face.assign(nh, -1);
  for (typename Mesh::Halfedge_index h : halfedges(tm)) {
    if (tm.is_border(h))
      throw std::invalid_argument("Penner_triangulation: closed construction called on a mesh with boundary");
    d.next[h.idx()] = static_cast<int>(tm.next(h).idx());
    d.target[h.idx()] = static_cast<int>(tm.target(h).idx());
    d.face[h.idx()] = static_cast<int>(tm.face(h).idx());
  }
  d.type.assign(nh, 0);
  d.vertex_to_source.resize(d.number_of_vertices);
  for (int v = 0; v < d.number_of_vertices; ++v) d.vertex_to_source[v] = v;
  d.face_to_source.resize(d.number_of_faces);
  for (int f = 0; f < d.number_of_faces; ++f) d.face_to_source[f] = f;
  d.face_in_first_sheet.assign(d.number_of_faces, 1);
  d.edge_to_source.resize(ne);
  d.edge_coordinate.resize(ne);
  d.log_squared_length.resize(ne);
  for (int e = 0; e < ne; ++e) {
    d.edge_to_source[e] = e;
    d.edge_coordinate[e] = e;
    d.log_squared_length[e] = source_log_squared_length(tm, typename Mesh::Halfedge_index(2 * e));
  }
  d.number_of_coordinates = ne;
  return d;
}

/// arrays of the symmetric double cover M^d of a mesh with boundary (paper Section 6; manual,
/// section PennerHalfedgeTypes). Sheet one is the mesh itself, sheet two a mirrored copy with reversed faces, glued along the
/// boundary, which becomes the symmetry line Sigma.
/// - edges: first the sheet-one interior edges and the Sigma edges in source edge order, then the
///   sheet-two copies of the interior edges; a Sigma edge has its sheet-one halfedge 2E and its mirror
///   2E+1, so `opposite(h) == R(h)` on Sigma;
/// - faces: f in sheet one, number_of_faces + f its mirror;
/// - vertices: the source vertices, then one copy per interior vertex; boundary vertices are shared;
/// - the halfedge u -> v of face f has the mirror R(v) -> R(u) in face R(f), so R reverses the
///   orientation and `next(R h) == R(prev h)`;
/// - one reduced coordinate per sheet-one interior edge and per Sigma edge, shared by the mirror.
template <typename Point>
Source_mesh_data double_cover_data(const CGAL::Surface_mesh<Point>& tm)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  using H = typename Mesh::Halfedge_index;
  check_source_mesh(tm);
  const int nv = static_cast<int>(num_vertices(tm)), nf = static_cast<int>(num_faces(tm));
  const int nes = static_cast<int>(num_edges(tm));

  // double edge ids of each source edge: first (sheet one or Sigma) and second (sheet two or -1)
  std::vector<int> first(nes, -1), second(nes, -1);
  int next_edge = 0;
  for (int e = 0; e < nes; ++e) first[e] = next_edge++;
  const int number_of_coordinates = next_edge;
  for (int e = 0; e < nes; ++e)
    if (!tm.is_border(typename Mesh::Edge_index(e))) second[e] = next_edge++;
  const int ne = next_edge, nh = 2 * ne;

  std::vector<int> vertex_copy(nv, -1);
  int number_of_vertices = nv;
  for (typename Mesh::Vertex_index v : vertices(tm)) {
    if (tm.is_isolated(v)) throw std::invalid_argument("Penner_triangulation: isolated vertex");
    vertex_copy[v.idx()] = tm.is_border(v, true) ? static_cast<int>(v.idx()) : number_of_vertices++;
  }

  auto first_halfedge = [&](H h) {
    const int e = static_cast<int>(h.idx() / 2);
    if (tm.is_border(tm.edge(h))) return 2 * first[e]; // only called with the face side
    return 2 * first[e] + static_cast<int>(h.idx() & 1);
  };
  auto second_halfedge = [&](H h) {
    const int e = static_cast<int>(h.idx() / 2);
    if (tm.is_border(tm.edge(h))) return 2 * first[e] + 1;
    return 2 * second[e] + static_cast<int>(h.idx() & 1);
  };

  Source_mesh_data d;
  d.is_double_cover = true;
  d.number_of_faces = 2 * nf;
  d.number_of_vertices = number_of_vertices;
  d.next.assign(nh, -1);
  d.target.assign(nh, -1);
  d.face.assign(nh, -1);
  d.type.assign(nh, 0);
  d.reflection.assign(nh, -1);
  for (typename Mesh::Face_index f : faces(tm)) {
    for (H h : CGAL::halfedges_around_face(tm.halfedge(f), tm)) {
      const int h1 = first_halfedge(h), h2 = second_halfedge(h);
      d.next[h1] = first_halfedge(tm.next(h));
      d.next[h2] = second_halfedge(tm.prev(h));
      d.target[h1] = static_cast<int>(tm.target(h).idx());
      d.target[h2] = vertex_copy[tm.source(h).idx()];
      d.face[h1] = static_cast<int>(f.idx());
      d.face[h2] = nf + static_cast<int>(f.idx());
      d.type[h1] = 1;
      d.type[h2] = 2;
      d.reflection[h1] = h2;
      d.reflection[h2] = h1;
    }
  }
  d.vertex_to_source.resize(number_of_vertices);
  d.vertex_reflection.resize(number_of_vertices);
  for (int v = 0; v < nv; ++v) {
    d.vertex_to_source[v] = v;
    d.vertex_reflection[v] = vertex_copy[v];
    if (vertex_copy[v] != v) {
      d.vertex_to_source[vertex_copy[v]] = v;
      d.vertex_reflection[vertex_copy[v]] = v;
    }
  }
  d.face_to_source.resize(2 * nf);
  d.face_in_first_sheet.assign(2 * nf, 0);
  for (int f = 0; f < nf; ++f) {
    d.face_to_source[f] = d.face_to_source[nf + f] = f;
    d.face_in_first_sheet[f] = 1;
  }
  d.edge_to_source.assign(ne, -1);
  d.edge_coordinate.assign(ne, -1);
  d.log_squared_length.assign(ne, 0.);
  for (int e = 0; e < nes; ++e) {
    const double lambda = source_log_squared_length(tm, H(2 * e));
    d.edge_to_source[first[e]] = e;
    d.edge_coordinate[first[e]] = first[e];
    d.log_squared_length[first[e]] = lambda;
    if (second[e] >= 0) {
      d.edge_to_source[second[e]] = e;
      d.edge_coordinate[second[e]] = first[e];
      d.log_squared_length[second[e]] = lambda;
    }
  }
  d.number_of_coordinates = number_of_coordinates;
  return d;
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTRINSIC_INTERNAL_SOURCE_MESH_DATA_H
