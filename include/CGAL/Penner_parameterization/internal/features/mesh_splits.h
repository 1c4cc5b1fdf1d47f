// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTERNAL_FEATURES_MESH_SPLITS_H
#define CGAL_PENNER_PARAMETERIZATION_INTERNAL_FEATURES_MESH_SPLITS_H

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/assertions.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <initializer_list>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

// The two refinement moves of the features stage. Both keep the surface where it is (the new vertex lies
// in the old face or on the old edge) and keep the feature-stage edge properties right: edges that
// survive keep their flags, the two halves of a split edge inherit them, and new edges drawn inside an
// old face are non-feature, soft, with a zero dihedral defect (they lie in a plane).

template <typename P>
void reset_new_edge(CGAL::Surface_mesh<P>& mesh, SM_Edge_index e)
{
  put(edge_is_feature_map(mesh), e, false);
  put(edge_is_hard_map(mesh), e, false);
  put(edge_dihedral_defect_map(mesh), e, 0.);
}

/// the name of an optional face property (`std::size_t`) that the splits below carry from a face to
/// its parts, so that a caller can tell which face of its mesh a refined face comes from
constexpr const char* original_face_property_name = "f:penner_original_face";

/// gives the faces `parts` the original-face value of `value` when the mesh has that property
template <typename P>
void copy_original_face(CGAL::Surface_mesh<P>& mesh, std::size_t value, std::initializer_list<SM_Face_index> parts)
{
  auto found = mesh.template property_map<SM_Face_index, std::size_t>(original_face_property_name);
  if (!found.second) return;
  for (SM_Face_index f : parts)
    if (f != CGAL::Surface_mesh<P>::null_face()) put(found.first, f, value);
}

template <typename P>
std::size_t original_face(const CGAL::Surface_mesh<P>& mesh, SM_Face_index f)
{
  auto found = mesh.template property_map<SM_Face_index, std::size_t>(original_face_property_name);
  return found.second && f != CGAL::Surface_mesh<P>::null_face() ? get(found.first, f) : std::size_t(-1);
}

/// splits the triangle `f` 1->3 at its centroid; returns the new vertex.
template <typename P>
SM_Vertex_index split_face_at_centroid(CGAL::Surface_mesh<P>& mesh, SM_Face_index f)
{
  const std::size_t original = original_face(mesh, f);
  const SM_Halfedge_index h = mesh.halfedge(f);
  const P centroid = CGAL::centroid(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                                    mesh.point(mesh.target(mesh.next(h))));
  // Returns next(h), which points to the new vertex.
  const SM_Halfedge_index to_center = CGAL::Euler::add_center_vertex(h, mesh);
  const SM_Vertex_index center = mesh.target(to_center);
  mesh.point(center) = centroid;
  for (SM_Halfedge_index g : halfedges_around_target(center, mesh)) {
    reset_new_edge(mesh, mesh.edge(g));
    copy_original_face(mesh, original, {mesh.face(g)});
  }
  return center;
}

/// splits the edge of `h` at its midpoint and each of its (one or two) faces in two, joining the new
/// vertex to the opposite corner, so that the mesh stays triangulated. Returns the halfedge from
/// `source(h)` to the new vertex; `h` then runs from the new vertex to its old target. The two halves
/// keep the edge's flags and dihedral defect.
template <typename P>
SM_Halfedge_index split_edge_at_midpoint(CGAL::Surface_mesh<P>& mesh, SM_Halfedge_index h)
{
  CGAL_precondition(!mesh.is_border(h) || !mesh.is_border(mesh.opposite(h)));
  const SM_Edge_index old_edge = mesh.edge(h);
  const std::size_t original_h = original_face(mesh, mesh.face(h)),
                    original_o = original_face(mesh, mesh.face(mesh.opposite(h)));
  const P midpoint = CGAL::midpoint(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)));
  // next(first_half) == h, and on the other side next(opposite(h)) == opposite(first_half).
  const SM_Halfedge_index first_half = CGAL::Euler::split_edge(h, mesh);
  mesh.point(mesh.target(first_half)) = midpoint;
  const SM_Edge_index new_edge = mesh.edge(first_half);
  put(edge_is_feature_map(mesh), new_edge, get(edge_is_feature_map(mesh), old_edge));
  put(edge_is_hard_map(mesh), new_edge, get(edge_is_hard_map(mesh), old_edge));
  put(edge_dihedral_defect_map(mesh), new_edge, get(edge_dihedral_defect_map(mesh), old_edge));

  if (!mesh.is_border(h)) {
    const SM_Halfedge_index diagonal = CGAL::Euler::split_face(first_half, mesh.next(h), mesh);
    reset_new_edge(mesh, mesh.edge(diagonal));
    copy_original_face(mesh, original_h, {mesh.face(diagonal), mesh.face(mesh.opposite(diagonal))});
  }
  const SM_Halfedge_index o = mesh.opposite(h);
  if (!mesh.is_border(o)) {
    const SM_Halfedge_index diagonal = CGAL::Euler::split_face(o, mesh.next(mesh.opposite(first_half)), mesh);
    reset_new_edge(mesh, mesh.edge(diagonal));
    copy_original_face(mesh, original_o, {mesh.face(diagonal), mesh.face(mesh.opposite(diagonal))});
  }
  return first_half;
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTERNAL_FEATURES_MESH_SPLITS_H
