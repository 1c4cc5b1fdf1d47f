// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FEATURES_FEATURE_PROPERTY_MAPS_H
#define CGAL_PENNER_PARAMETERIZATION_FEATURES_FEATURE_PROPERTY_MAPS_H

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/properties_Surface_mesh_features.h>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationFeatures
/// Names of the `Surface_mesh` properties written by the features stage. Later stages should go
/// through the accessors below rather than spell the names, so that a rename stays in one place.
/// The feature flag itself is CGAL's internal property `get(CGAL::edge_is_feature, mesh)`.
struct Feature_property_names
{
  /// edge -> `bool`: the feature flag, under the name CGAL's `get(CGAL::edge_is_feature, mesh)` uses
  /// (needed to look the map up on a const mesh, where CGAL's accessor cannot create it).
  static constexpr const char* feature = "e:is_feature";
  /// edge -> `bool`: the feature edge is a hard constraint (an edge of the spanning forest).
  static constexpr const char* hard = "e:penner_hard";
  /// edge -> `double`: angle between the two face normals, in radians; 0 on boundary edges.
  static constexpr const char* dihedral_defect = "e:penner_dihedral_defect";
  /// halfedge -> `bool`: first corner of a sector at a feature vertex (see `halfedge_is_sector_start_map()`).
  static constexpr const char* sector_start = "h:penner_sector_start";
};

/// \ingroup PkgPennerParameterizationFeatures
/// Property-map types of the features stage on `CGAL::Surface_mesh<P>`.
template <typename P>
struct Feature_maps
{
  using Mesh = CGAL::Surface_mesh<P>;
  using Edge_bool_map = typename Mesh::template Property_map<typename Mesh::Edge_index, bool>;
  using Edge_double_map = typename Mesh::template Property_map<typename Mesh::Edge_index, double>;
  using Halfedge_bool_map = typename Mesh::template Property_map<typename Mesh::Halfedge_index, bool>;
};

/// returns the feature flag of the edges (CGAL's `edge_is_feature` property), creating it (all `false`)
/// when absent.
template <typename P>
typename Feature_maps<P>::Edge_bool_map edge_is_feature_map(CGAL::Surface_mesh<P>& mesh)
{
  return get(CGAL::edge_is_feature, mesh);
}

/// returns the hard-constraint flag of the edges, creating it (all `false`) when absent.
template <typename P>
typename Feature_maps<P>::Edge_bool_map edge_is_hard_map(CGAL::Surface_mesh<P>& mesh)
{
  return mesh.template add_property_map<typename CGAL::Surface_mesh<P>::Edge_index, bool>(
             Feature_property_names::hard, false).first;
}

/// returns the dihedral angle defect of the edges in radians, creating it (all `0`) when absent.
template <typename P>
typename Feature_maps<P>::Edge_double_map edge_dihedral_defect_map(CGAL::Surface_mesh<P>& mesh)
{
  return mesh.template add_property_map<typename CGAL::Surface_mesh<P>::Edge_index, double>(
             Feature_property_names::dihedral_defect, 0.).first;
}

/// returns the sector-start flag of the halfedges, creating it (all `false`) when absent.
/// At a feature vertex `v` the corners are split into sectors by consecutive feature edges and by the
/// mesh boundary. A sector is marked on the single halfedge `h` with `target(h) == v`, `face(h)` in
/// the sector and `edge(h)` on the sector's counter-clockwise side: a feature edge, or a mesh-boundary
/// edge when the sector ends at the mesh boundary there. The sector's other corners are reached by
/// `h = opposite(next(h))` (clockwise) until the next feature or boundary edge.
template <typename P>
typename Feature_maps<P>::Halfedge_bool_map halfedge_is_sector_start_map(CGAL::Surface_mesh<P>& mesh)
{
  return mesh.template add_property_map<typename CGAL::Surface_mesh<P>::Halfedge_index, bool>(
             Feature_property_names::sector_start, false).first;
}

namespace internal {

/// returns the map `name` of a const mesh; `found` tells whether it exists (the map is invalid if not).
template <typename Key, typename Value, typename P>
typename CGAL::Surface_mesh<P>::template Property_map<Key, Value>
find_feature_property(const CGAL::Surface_mesh<P>& mesh, const char* name, bool& found)
{
  auto map_and_found = mesh.template property_map<Key, Value>(name);
  found = map_and_found.second;
  return map_and_found.first;
}

} // namespace internal

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_FEATURES_FEATURE_PROPERTY_MAPS_H
