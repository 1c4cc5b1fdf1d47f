// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FIELD_TRANSFER_TO_CUT_MESH_H
#define CGAL_PENNER_PARAMETERIZATION_FIELD_TRANSFER_TO_CUT_MESH_H

#include <CGAL/Penner_parameterization/features/Feature_cut_mesh.h>
#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

// The cross field and the holonomy signature of a mesh with features, carried over to its feature-cut
// mesh M^c (paper section 6), where the feature edges are boundary edges and every sector is a vertex.
// The cut mesh has the same faces, in the same order, with their halfedges in the same order, so the
// transfer is exact: nothing is recomputed but the frames, which the cut mesh defines the same way
// (a face's reference is its first cut edge, and the cut edges are the same).

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationField
/// returns, for every halfedge of `cut.mesh`, the halfedge of `mesh` it comes from: the one in the
/// same face at the same place; border halfedges of the cut mesh get the null halfedge (a feature
/// edge has a border halfedge on each side in the cut mesh).
/// \pre `cut` was built from `mesh` by `build_feature_cut_mesh()`, and `mesh` has not changed since.
/// \throws std::invalid_argument when the two meshes do not match face by face.
template <class Point>
std::vector<typename CGAL::Surface_mesh<Point>::Halfedge_index> cut_mesh_halfedge_ancestors(const CGAL::Surface_mesh<Point>& mesh, const Feature_cut_mesh<Point>& cut)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  const Mesh& c = cut.mesh;
  if (c.num_faces() != mesh.num_faces())
    throw std::invalid_argument("cut mesh: it has " + std::to_string(c.num_faces()) + " faces, the mesh " +
                                std::to_string(mesh.num_faces()));
  const auto face_ancestor = cut.face_ancestor_map();
  const auto vertex_ancestor = cut.vertex_ancestor_map();
  std::vector<typename Mesh::Halfedge_index> ancestor(c.num_halfedges(), Mesh::null_halfedge());
  for (auto f : c.faces()) {
    const auto g = get(face_ancestor, f);
    auto h = c.halfedge(f);
    auto a = mesh.halfedge(g);
    for (int i = 0; i < 3; ++i, h = c.next(h), a = mesh.next(a)) {
      if (get(vertex_ancestor, c.target(h)) != mesh.target(a))
        throw std::invalid_argument("cut mesh: face " + std::to_string(std::size_t(f)) + " does not match its ancestor");
      ancestor[std::size_t(h)] = a;
    }
    if (h != c.halfedge(f) || a != mesh.halfedge(g))
      throw std::invalid_argument("cut mesh: face " + std::to_string(std::size_t(f)) + " is not a triangle");
  }
  return ancestor;
}

/// \ingroup PkgPennerParameterizationField
/// carries the cross field `field` of `mesh` (with features) over to its feature-cut mesh `cut`:
/// the same angle θ per face, the same period jump and rotation across every edge that is not cut,
/// expressed in the frames of the cut mesh, which are recomputed there with `compute_field_frames()`
/// (no features: the cut edges are the border). The frames agree with those of `mesh` because a face's
/// reference is its first cut edge in both meshes, and the corner angles and the transport across an
/// uncut edge are those of the same two triangles; this is checked.
/// Feature edges and mesh boundary edges carry no rotation in either field.
/// \throws std::invalid_argument when `cut` does not come from `mesh`, the field does not fit `mesh`,
///         or a reference or a transport does not match.
template <class Point>
Cross_field<Point> transfer_cross_field_to_cut_mesh(const CGAL::Surface_mesh<Point>& mesh,
                                                    const Cross_field<Point>& field,
                                                    const Feature_cut_mesh<Point>& cut)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  using Halfedge_index = typename Mesh::Halfedge_index;
  const Mesh& c = cut.mesh;
  if (field.theta.size() != mesh.num_faces() || field.rotation.size() != mesh.num_edges())
    throw std::invalid_argument("cut mesh field: the field does not fit the mesh");
  const std::vector<typename CGAL::Surface_mesh<Point>::Halfedge_index> ancestor = cut_mesh_halfedge_ancestors(mesh, cut);
  Cross_field<Point> result =
    compute_field_frames(c, CGAL::Static_boolean_property_map<typename Mesh::Edge_index, false>());
  result.unanchored_components = field.unanchored_components;
  result.smoothness_energy = field.smoothness_energy;
  for (auto f : c.faces()) {
    const std::size_t g = std::size_t(get(cut.face_ancestor_map(), f));
    const Halfedge_index r = result.reference[std::size_t(f)];
    if (ancestor[std::size_t(r)] != field.reference[g])
      throw std::invalid_argument("cut mesh field: face " + std::to_string(std::size_t(f)) +
                                  " has another reference halfedge than its ancestor");
    if (result.constrained[std::size_t(f)] != field.constrained[g])
      throw std::invalid_argument("cut mesh field: face " + std::to_string(std::size_t(f)) +
                                  " is constrained in one mesh only");
    result.theta[std::size_t(f)] = field.theta[g];
  }
  for (auto e : c.edges()) {
    if (c.is_border(e)) continue;
    // the canonical halfedge of the cut edge and its ancestor, crossing between the same two faces
    const Halfedge_index h = c.halfedge(typename Mesh::Edge_index(std::size_t(e)));
    const Halfedge_index a = ancestor[std::size_t(h)];
    const std::size_t ae = std::size_t(mesh.edge(a));
    const bool same = internal::is_canonical_halfedge(mesh, a);
    const double transport = same ? field.transport[ae] : -field.transport[ae];
    if (std::abs(internal::wrap_angle(transport - result.transport[std::size_t(e)])) > 1e-9)
      throw std::invalid_argument("cut mesh field: the transport across edge " + std::to_string(std::size_t(e)) +
                                  " differs from its ancestor's");
    result.rotation[std::size_t(e)] = field.rotation_across(mesh, a);
    result.period_jump[std::size_t(e)] = same ? field.period_jump[ae] : -field.period_jump[ae];
  }
  return result;
}

/// \ingroup PkgPennerParameterizationField
/// carries the holonomy signature `signature` of `mesh` (with features) over to its feature-cut mesh
/// `cut`: one target per cut-mesh vertex, a cone angle at an interior vertex and a sector angle at a
/// boundary vertex (each sector of a feature vertex is one vertex of the cut mesh). The corner map is
/// that of the cut mesh; the guard corrections, rounding error and unresolved count are kept.
/// \throws std::invalid_argument when `cut` does not come from `mesh`, or when the corners of a cut
///         vertex belong to different targets, or a target to several cut vertices.
template <class Point>
Holonomy_signature transfer_holonomy_signature_to_cut_mesh(const CGAL::Surface_mesh<Point>& mesh,
                                                           const Holonomy_signature& signature,
                                                           const Feature_cut_mesh<Point>& cut)
{
  const auto& c = cut.mesh;
  if (signature.target_of_corner.size() != mesh.num_halfedges())
    throw std::invalid_argument("cut mesh signature: the signature does not fit the mesh");
  const std::vector<typename CGAL::Surface_mesh<Point>::Halfedge_index> ancestor = cut_mesh_halfedge_ancestors(mesh, cut);
  std::vector<int> vertex_of_target(signature.targets.size(), -1);
  Holonomy_signature result;
  result.target_of_corner.assign(c.num_halfedges(), -1);
  result.max_rounding_error = signature.max_rounding_error;
  result.corrections = signature.corrections;
  result.unresolved = signature.unresolved;
  result.targets.resize(c.num_vertices());
  for (auto v : c.vertices()) {
    int source = -1;
    for (auto h : CGAL::halfedges_around_target(c.halfedge(v), c)) {
      if (c.is_border(h)) continue;
      const int k = signature.target_of_corner.at(std::size_t(ancestor[std::size_t(h)]));
      if (source >= 0 && k != source)
        throw std::invalid_argument("cut mesh signature: the corners of vertex " + std::to_string(std::size_t(v)) +
                                    " belong to several targets");
      source = k;
      result.target_of_corner[std::size_t(h)] = int(std::size_t(v));
    }
    if (source < 0 || vertex_of_target[source] >= 0)
      throw std::invalid_argument("cut mesh signature: vertex " + std::to_string(std::size_t(v)) +
                                  " has no target of its own");
    vertex_of_target[source] = int(std::size_t(v));
    const Angle_target& t = signature.targets[source];
    if (t.is_sector != c.is_border(v))
      throw std::invalid_argument("cut mesh signature: vertex " + std::to_string(std::size_t(v)) +
                                  (t.is_sector ? " is a sector but not on the cut boundary" : " is on the boundary but not a sector"));
    Angle_target& u = result.targets[std::size_t(v)];
    u = t;
    u.vertex = std::size_t(v);
    u.first_halfedge = std::size_t(c.halfedge(v));
    for (auto h : CGAL::halfedges_around_target(c.halfedge(v), c))
      if (!c.is_border(h) && std::size_t(ancestor[std::size_t(h)]) == t.first_halfedge) u.first_halfedge = std::size_t(h);
  }
  for (std::size_t k = 0; k < vertex_of_target.size(); ++k)
    if (vertex_of_target[k] < 0)
      throw std::invalid_argument("cut mesh signature: target " + std::to_string(k) + " has no cut-mesh vertex");
  return result;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_FIELD_TRANSFER_TO_CUT_MESH_H
