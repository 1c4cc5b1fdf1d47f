// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_LAYOUT_REFINED_MESH_PROPERTY_MAPS_H
#define CGAL_PENNER_PARAMETERIZATION_LAYOUT_REFINED_MESH_PROPERTY_MAPS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/properties_Surface_mesh_features.h>

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>

#include <cstddef>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationLayout
/// Names of the `Surface_mesh` properties of the *refined mesh* written by the layout stage: the
/// input mesh with extra vertices inserted on its edges (and inside its faces where
/// `refine_distorted_faces()` ran, as the pipeline's refinement rounds do), triangulated, with
/// a piecewise-linear uv map. Later stages should go through the accessors below rather than spell
/// the names, so that a rename stays in one place.
///
/// The uv map is stored per corner, on the halfedges (CGAL's convention): the value of `h` is the uv
/// of `target(h)` in `face(h)`. It is discontinuous across the seams (the cut edges), where the two
/// sides differ by a rotation by a multiple of π/2 plus a translation. Feature edges keep CGAL's
/// `e:is_feature` flag (see `Feature_property_names::feature`), set on every refined edge that lies
/// on an input feature edge.
struct Refined_mesh_property_names
{
  /// the value of the index properties for "no input element": an inserted vertex has no input
  /// vertex, an edge running inside an input face has no input edge.
  static constexpr std::size_t no_index = std::size_t(-1);
  /// halfedge -> `CGAL::Epick::Point_2`: the uv of `target(h)` in `face(h)`; unused on border halfedges.
  static constexpr const char* uv = "h:penner_uv";
  /// vertex -> `std::size_t`: index of the input vertex, or `no_index` for an inserted vertex.
  static constexpr const char* input_vertex = "v:penner_input_vertex";
  /// edge -> `std::size_t`: index of the input edge the refined edge lies on, or `no_index` when the
  /// refined edge runs inside an input face.
  static constexpr const char* input_edge = "e:penner_input_edge";
  /// face -> `std::size_t`: index of the input face that contains the refined face.
  static constexpr const char* input_face = "f:penner_input_face";
  /// edge -> `bool`: the refined edge lies on an input feature edge (CGAL's own feature flag).
  static constexpr const char* feature = Feature_property_names::feature;
};

/// \ingroup PkgPennerParameterizationLayout
/// Property-map types of the refined mesh on `CGAL::Surface_mesh<P>`.
template <typename P>
struct Refined_mesh_maps
{
  using Mesh = CGAL::Surface_mesh<P>;
  using Uv = CGAL::Epick::Point_2;
  using Halfedge_uv_map = typename Mesh::template Property_map<typename Mesh::Halfedge_index, Uv>;
  using Vertex_index_map = typename Mesh::template Property_map<typename Mesh::Vertex_index, std::size_t>;
  using Edge_index_map = typename Mesh::template Property_map<typename Mesh::Edge_index, std::size_t>;
  using Face_index_map = typename Mesh::template Property_map<typename Mesh::Face_index, std::size_t>;
  using Edge_bool_map = typename Mesh::template Property_map<typename Mesh::Edge_index, bool>;
};

/// returns the per-corner uv map of the refined mesh (the uv of `target(h)` in `face(h)`), creating
/// it (all `(0,0)`) when absent.
template <typename P>
typename Refined_mesh_maps<P>::Halfedge_uv_map halfedge_uv_map(CGAL::Surface_mesh<P>& mesh)
{
  return mesh.template add_property_map<typename CGAL::Surface_mesh<P>::Halfedge_index, CGAL::Epick::Point_2>(
             Refined_mesh_property_names::uv, CGAL::Epick::Point_2(0, 0)).first;
}

/// returns the input-vertex index of the refined vertices, creating it (all
/// `Refined_mesh_property_names::no_index`) when absent.
template <typename P>
typename Refined_mesh_maps<P>::Vertex_index_map vertex_input_vertex_map(CGAL::Surface_mesh<P>& mesh)
{
  return mesh.template add_property_map<typename CGAL::Surface_mesh<P>::Vertex_index, std::size_t>(
             Refined_mesh_property_names::input_vertex, Refined_mesh_property_names::no_index).first;
}

/// returns the input-edge index of the refined edges, creating it (all
/// `Refined_mesh_property_names::no_index`) when absent.
template <typename P>
typename Refined_mesh_maps<P>::Edge_index_map edge_input_edge_map(CGAL::Surface_mesh<P>& mesh)
{
  return mesh.template add_property_map<typename CGAL::Surface_mesh<P>::Edge_index, std::size_t>(
             Refined_mesh_property_names::input_edge, Refined_mesh_property_names::no_index).first;
}

/// returns the input-face index of the refined faces, creating it (all
/// `Refined_mesh_property_names::no_index`) when absent.
template <typename P>
typename Refined_mesh_maps<P>::Face_index_map face_input_face_map(CGAL::Surface_mesh<P>& mesh)
{
  return mesh.template add_property_map<typename CGAL::Surface_mesh<P>::Face_index, std::size_t>(
             Refined_mesh_property_names::input_face, Refined_mesh_property_names::no_index).first;
}

namespace internal {

/// returns the refined-mesh map `name` of a const mesh; `found` tells whether it exists (the map is
/// invalid if not).
template <typename Key, typename Value, typename P>
typename CGAL::Surface_mesh<P>::template Property_map<Key, Value>
find_refined_mesh_property(const CGAL::Surface_mesh<P>& mesh, const char* name, bool& found)
{
  return find_feature_property<Key, Value>(mesh, name, found); // one lookup for every stage's maps
}

} // namespace internal

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_LAYOUT_REFINED_MESH_PROPERTY_MAPS_H
