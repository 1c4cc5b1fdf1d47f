// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INPUT_REMESH_INPUT_H
#define CGAL_PENNER_PARAMETERIZATION_INPUT_REMESH_INPUT_H

#include <CGAL/Penner_parameterization/internal/compiled_library.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationInput
/// What `remesh_input()` did.
struct Remeshing_report
{
  double target_edge_length = 0.;
  std::size_t faces_before = 0, faces_after = 0;
  std::size_t protected_edges_before = 0; ///< sharp and boundary edges of the input, kept as polylines
  std::size_t fixed_vertices = 0;         ///< their end vertices, which the remeshing leaves in place
  double min_angle_degrees_before = 0., min_angle_degrees_after = 0.; ///< smallest triangle angle
};

namespace internal {

template <typename P>
double smallest_triangle_angle_degrees(const CGAL::Surface_mesh<P>& mesh)
{
  double smallest = 180.;
  for (auto h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    const P &a = mesh.point(mesh.source(h)), &b = mesh.point(mesh.target(h)), &c = mesh.point(mesh.target(mesh.next(h)));
    const auto u = a - b, v = c - b;
    const double cross = std::sqrt(CGAL::to_double(CGAL::cross_product(u, v).squared_length()));
    smallest = (std::min)(smallest, std::atan2(cross, CGAL::to_double(u * v)) * 180. / CGAL_PI);
  }
  return smallest;
}

/// the edge length of equilateral triangles that cover the area of `mesh` with its number of faces
/// (an equilateral triangle of side l has area sqrt(3) / 4 l^2); 0 for an empty mesh
template <typename P>
double equilateral_edge_length(const CGAL::Surface_mesh<P>& mesh)
{
  if (mesh.number_of_faces() == 0) return 0.;
  const double area = CGAL::to_double(CGAL::Polygon_mesh_processing::area(mesh));
  return std::sqrt(4. * area / (std::sqrt(3.) * double(mesh.number_of_faces())));
}

} // namespace internal

/// \ingroup PkgPennerParameterizationInput
/// remeshes `mesh` with CGAL's isotropic remeshing, for inputs whose triangles are too poor to map
/// well (the paper remeshes its whole data set first, section 8). The sharp edges (dihedral angle
/// defect above `feature_angle_degrees`, as the feature stage detects them) and the boundary edges
/// are constrained and their vertices fixed: a constrained edge may be split, and a vertex added on
/// it collapsed again, but every feature and boundary polyline keeps its vertices and its segments,
/// so the features and the boundary keep their place and shape exactly. Letting the remeshing split
/// and collapse along the polylines (rather than protecting the split edges) lets it even out the
/// lengths next to the features: on CGAL's anchor at edge length 0.07 the smallest angle became 2.7
/// degrees instead of 1.3 and the map's 99th percentile 8.7 instead of 11.1 (manual, section
/// PennerTool). `target_edge_length` <= 0 takes the edge length of equilateral triangles that cover
/// the input's area with its number of faces, which keeps about as many faces; the mean edge length,
/// the default before, is set by the long edges of fans (anchor: 0.140 against 0.078).
template <typename P>
Remeshing_report remesh_input(CGAL::Surface_mesh<P>& mesh, double target_edge_length, double feature_angle_degrees,
                              unsigned int iterations = 3)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Mesh = CGAL::Surface_mesh<P>;
  using Edge_index = typename Mesh::Edge_index;
  using Vertex_index = typename Mesh::Vertex_index;
  Remeshing_report report;
  report.faces_before = mesh.number_of_faces();
  report.min_angle_degrees_before = internal::smallest_triangle_angle_degrees(mesh);
  if (!(target_edge_length > 0.)) target_edge_length = internal::equilateral_edge_length(mesh);
  if (!(target_edge_length > 0.) || !std::isfinite(target_edge_length))
    throw std::invalid_argument("remesh: no positive target edge length");
  report.target_edge_length = target_edge_length;
  auto is_constrained = mesh.template add_property_map<Edge_index, bool>("e:penner_remesh_constrained", false).first;
  auto is_fixed = mesh.template add_property_map<Vertex_index, bool>("v:penner_remesh_fixed", false).first;
  PMP::detect_sharp_edges(mesh, feature_angle_degrees, is_constrained);
  std::vector<Edge_index> constrained_edges;
  for (auto e : mesh.edges()) {
    if (mesh.is_border(e)) put(is_constrained, e, true);
    if (!get(is_constrained, e)) continue;
    constrained_edges.push_back(e);
    put(is_fixed, mesh.vertex(e, 0), true);
    put(is_fixed, mesh.vertex(e, 1), true);
  }
  report.protected_edges_before = constrained_edges.size();
  for (auto v : mesh.vertices()) report.fixed_vertices += get(is_fixed, v) ? 1 : 0;
  // the long constrained edges split first, as CGAL's manual advises (anchor at the default length:
  // smallest angle 1.6 degrees instead of 1.1)
  PMP::split_long_edges(constrained_edges, target_edge_length, mesh, CGAL::parameters::edge_is_constrained_map(is_constrained));
  PMP::isotropic_remeshing(faces(mesh), target_edge_length, mesh,
                           CGAL::parameters::number_of_iterations(iterations)
                             .edge_is_constrained_map(is_constrained)
                             .vertex_is_constrained_map(is_fixed)
                             .protect_constraints(false));
  mesh.remove_property_map(is_constrained);
  mesh.remove_property_map(is_fixed);
  mesh.collect_garbage();
  report.faces_after = mesh.number_of_faces();
  report.min_angle_degrees_after = internal::smallest_triangle_angle_degrees(mesh);
  return report;
}

#ifdef CGAL_PENNER_PARAMETERIZATION_COMPILED
// compiled in CGAL::Penner_parameterization_compiled (internal/compiled_library.h)
extern template Remeshing_report remesh_input<internal::compiled::Point>(internal::compiled::Mesh&, double, double, unsigned int);
#endif

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INPUT_REMESH_INPUT_H
