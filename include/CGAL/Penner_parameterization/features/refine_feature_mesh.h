// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FEATURES_REFINE_FEATURE_MESH_H
#define CGAL_PENNER_PARAMETERIZATION_FEATURES_REFINE_FEATURE_MESH_H

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/internal/features/feature_graph.h>
#include <CGAL/Penner_parameterization/internal/features/mesh_splits.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/assertions.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationFeatures
/// Face splits done by `refine_feature_mesh()`; each adds one vertex.
struct Feature_refinement_counts
{
  std::size_t corner_faces_split = 0;   ///< faces with two or three feature edges
  /// faces with fewer than two feature edges but two or three cut edges (feature or mesh boundary)
  std::size_t boundary_corner_faces_split = 0;
  std::size_t interior_faces_split = 0; ///< one face per feature-cut component without an interior vertex
  std::size_t vertices_added() const { return corner_faces_split + boundary_corner_faces_split + interior_faces_split; }
};

/// \ingroup PkgPennerParameterizationFeatures
/// refines `mesh` in place, without moving the surface, so that
/// - every face has at most one cut edge (feature or mesh boundary edge): each face with two or three
///   is split 1->3 at its centroid (the cut edges stay, now in three different faces). This is the
///   precondition of `compute_cross_field()`, which aligns a face with one edge only: a face with two
///   boundary edges (an ear of the border) would leave the other edge unaligned, and its corner
///   between them would be a sector of a single face with nothing to take a quarter turn from; and
/// - every connected component of the feature-cut mesh has an interior vertex (on no feature edge and
///   not on the mesh boundary), which the constraint system needs as the vertex whose redundant angle
///   constraint is dropped. A component without one gets its first face split at the centroid.
/// Feature, hard and dihedral-defect edge properties are kept (new edges are non-feature).
/// \pre `mesh` is a triangle mesh without garbage.
template <typename P>
Feature_refinement_counts refine_feature_mesh(CGAL::Surface_mesh<P>& mesh)
{
  CGAL_precondition(!mesh.has_garbage());
  Feature_refinement_counts counts;
  auto is_feature = edge_is_feature_map(mesh);

  std::vector<SM_Face_index> corner_faces;
  for (SM_Face_index f : mesh.faces()) {
    int cut_edges = 0;
    for (SM_Halfedge_index h : halfedges_around_face(mesh.halfedge(f), mesh))
      cut_edges += internal::is_cut_edge(mesh, is_feature, mesh.edge(h)) ? 1 : 0;
    if (cut_edges < 2) continue;
    corner_faces.push_back(f);
    if (internal::number_of_feature_edges(mesh, is_feature, f) >= 2) ++counts.corner_faces_split;
    else ++counts.boundary_corner_faces_split;
  }
  for (SM_Face_index f : corner_faces) internal::split_face_at_centroid(mesh, f);

  const internal::Cut_face_components components = internal::cut_face_components(mesh, is_feature);
  std::vector<bool> has_interior(components.number_of_components, false);
  std::vector<SM_Face_index> first_face(components.number_of_components, SM_Face_index());
  for (SM_Face_index f : mesh.faces()) {
    const std::size_t c = components.face_component[f];
    if (first_face[c] == SM_Face_index()) first_face[c] = f;
    if (has_interior[c]) continue;
    for (SM_Vertex_index v : vertices_around_face(mesh.halfedge(f), mesh))
      if (internal::is_cut_interior_vertex(mesh, is_feature, v)) has_interior[c] = true;
  }
  for (std::size_t c = 0; c < components.number_of_components; ++c) {
    if (has_interior[c]) continue;
    internal::split_face_at_centroid(mesh, first_face[c]);
    ++counts.interior_faces_split;
  }
  return counts;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_FEATURES_REFINE_FEATURE_MESH_H
