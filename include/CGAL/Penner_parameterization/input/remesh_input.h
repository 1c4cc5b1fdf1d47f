// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INPUT_REMESH_INPUT_H
#define CGAL_PENNER_PARAMETERIZATION_INPUT_REMESH_INPUT_H

#include <CGAL/Polygon_mesh_processing/detect_features.h>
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
  std::size_t protected_edges_before = 0; ///< sharp and boundary edges kept (split, never moved off)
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

} // namespace internal

/// \ingroup PkgPennerParameterizationInput
/// remeshes `mesh` with CGAL's isotropic remeshing, for inputs whose triangles are too poor to map
/// well (the paper remeshes its whole data set first, section 8): the sharp edges (dihedral angle
/// defect above `feature_angle_degrees`, as the feature stage detects them) and the boundary edges
/// are split to the target length and then protected, so the features and the boundary keep their
/// place and shape. `target_edge_length` <= 0 takes the mean edge length of the input.
template <typename P>
Remeshing_report remesh_input(CGAL::Surface_mesh<P>& mesh, double target_edge_length, double feature_angle_degrees,
                              unsigned int iterations = 3)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Mesh = CGAL::Surface_mesh<P>;
  using Edge_index = typename Mesh::Edge_index;
  Remeshing_report report;
  report.faces_before = mesh.number_of_faces();
  report.min_angle_degrees_before = internal::smallest_triangle_angle_degrees(mesh);
  if (!(target_edge_length > 0.)) {
    double sum = 0.;
    for (auto e : mesh.edges()) sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1)))));
    target_edge_length = mesh.number_of_edges() > 0 ? sum / double(mesh.number_of_edges()) : 0.;
  }
  if (!(target_edge_length > 0.) || !std::isfinite(target_edge_length))
    throw std::invalid_argument("remesh: no positive target edge length");
  report.target_edge_length = target_edge_length;
  auto is_protected = mesh.template add_property_map<Edge_index, bool>("e:penner_remesh_protected", false).first;
  PMP::detect_sharp_edges(mesh, feature_angle_degrees, is_protected);
  for (auto e : mesh.edges())
    if (mesh.is_border(e)) put(is_protected, e, true);
  std::vector<Edge_index> protected_edges;
  for (auto e : mesh.edges())
    if (get(is_protected, e)) protected_edges.push_back(e);
  report.protected_edges_before = protected_edges.size();
  PMP::split_long_edges(protected_edges, target_edge_length, mesh, CGAL::parameters::edge_is_constrained_map(is_protected));
  PMP::isotropic_remeshing(faces(mesh), target_edge_length, mesh,
                           CGAL::parameters::number_of_iterations(iterations)
                             .edge_is_constrained_map(is_protected)
                             .protect_constraints(true));
  mesh.remove_property_map(is_protected);
  mesh.collect_garbage();
  report.faces_after = mesh.number_of_faces();
  report.min_angle_degrees_after = internal::smallest_triangle_angle_degrees(mesh);
  return report;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INPUT_REMESH_INPUT_H
