// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INPUT_MESH_STATISTICS_H
#define CGAL_PENNER_PARAMETERIZATION_INPUT_MESH_STATISTICS_H

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationInput
/// Topology of one connected component of a surface mesh.
struct Component_statistics
{
  std::size_t vertices = 0;
  std::size_t edges = 0;
  std::size_t faces = 0;
  std::size_t boundary_loops = 0;
  /// V - E + F
  long euler_characteristic = 0;
  /// (2 - euler_characteristic - boundary_loops) / 2
  long genus = 0;
};

/// \ingroup PkgPennerParameterizationInput
/// Counts and per-component topology of a surface mesh.
struct Mesh_statistics
{
  std::size_t vertices = 0;
  std::size_t edges = 0;
  std::size_t faces = 0;
  std::size_t boundary_edges = 0;
  std::vector<Component_statistics> components;

  std::size_t number_of_boundary_loops() const
  {
    std::size_t n = 0;
    for (const Component_statistics& c : components) n += c.boundary_loops;
    return n;
  }
};

/// \ingroup PkgPennerParameterizationInput
/// computes the counts, connected components, Euler characteristic, genus and boundary loops of a
/// valid triangle mesh. Isolated vertices, if any, are not counted in any component.
template <class Point>
Mesh_statistics compute_mesh_statistics(const CGAL::Surface_mesh<Point>& mesh)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  using face_descriptor = typename Mesh::Face_index;
  using halfedge_descriptor = typename Mesh::Halfedge_index;

  Mesh_statistics stats;
  stats.vertices = mesh.number_of_vertices();
  stats.edges = mesh.number_of_edges();
  stats.faces = mesh.number_of_faces();

  auto component_of = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
  const std::size_t n = CGAL::Polygon_mesh_processing::connected_components(mesh, component_of);
  stats.components.assign(n, Component_statistics());

  for (face_descriptor f : faces(mesh)) ++stats.components[get(component_of, f)].faces;
  auto component_of_halfedge = [&](halfedge_descriptor h) {
    const face_descriptor f = is_border(h, mesh) ? face(opposite(h, mesh), mesh) : face(h, mesh);
    return get(component_of, f);
  };
  for (auto e : edges(mesh)) {
    const halfedge_descriptor h = halfedge(e, mesh);
    ++stats.components[component_of_halfedge(h)].edges;
    if (is_border_edge(h, mesh)) ++stats.boundary_edges;
  }
  for (auto v : vertices(mesh)) {
    const halfedge_descriptor h = halfedge(v, mesh);
    if (h == Mesh::null_halfedge()) continue;
    ++stats.components[component_of_halfedge(h)].vertices;
  }
  // Each boundary loop is a cycle of border halfedges; count each cycle once.
  std::vector<bool> visited(mesh.num_halfedges(), false);
  for (halfedge_descriptor h : halfedges(mesh)) {
    if (!is_border(h, mesh) || visited[std::size_t(h)]) continue;
    ++stats.components[component_of_halfedge(h)].boundary_loops;
    for (halfedge_descriptor g : CGAL::halfedges_around_face(h, mesh)) visited[std::size_t(g)] = true;
  }
  for (Component_statistics& c : stats.components) {
    c.euler_characteristic = long(c.vertices) - long(c.edges) + long(c.faces);
    c.genus = (2 - c.euler_characteristic - long(c.boundary_loops)) / 2;
  }
  return stats;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INPUT_MESH_STATISTICS_H
