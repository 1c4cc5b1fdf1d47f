// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FEATURES_FEATURE_CUT_MESH_H
#define CGAL_PENNER_PARAMETERIZATION_FEATURES_FEATURE_CUT_MESH_H

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/internal/features/feature_graph.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/assertions.h>

#include <boost/property_map/function_property_map.hpp>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationFeatures
/// A boundary loop of the feature-cut mesh.
struct Cut_boundary_loop
{
  /// border halfedges of the cut mesh, in `next()` order
  std::vector<SM_Halfedge_index> halfedges{};
  std::size_t component = 0;     ///< connected component of the cut mesh it bounds
  bool has_feature_edge = false; ///< some edge comes from a feature edge (else it is mesh boundary only)
  bool has_hard_edge = false;    ///< some edge comes from a hard feature edge
};

/// \ingroup PkgPennerParameterizationFeatures
/// Size and topology of one connected component of the feature-cut mesh.
struct Cut_component
{
  std::vector<SM_Face_index> faces{}; ///< faces of the cut mesh (same indices as in the input mesh)
  std::size_t number_of_vertices = 0;
  std::size_t number_of_edges = 0;
  std::size_t number_of_boundary_loops = 0;
  long euler_characteristic = 0; ///< V - E + F
  long genus = 0;                ///< (2 - chi - b) / 2, the surface being orientable
};

/// \ingroup PkgPennerParameterizationFeatures
/// The feature-cut mesh M^c of the paper's section 6: the input mesh separated along all feature edges.
/// Each feature edge becomes two boundary edges, each feature vertex one vertex per sector; faces keep
/// their order and index. The ancestor maps are `Surface_mesh` properties of `mesh`, reached through
/// the accessors (looked up by name, so a copy of the object stays consistent).
template <typename P>
struct Feature_cut_mesh
{
  using Mesh = CGAL::Surface_mesh<P>;
  using Vertex_ancestor_map = typename Mesh::template Property_map<SM_Vertex_index, SM_Vertex_index>;
  using Edge_ancestor_map = typename Mesh::template Property_map<SM_Edge_index, SM_Edge_index>;
  using Face_ancestor_map = typename Mesh::template Property_map<SM_Face_index, SM_Face_index>;
  using Face_component_map = typename Mesh::template Property_map<SM_Face_index, std::size_t>;

  static constexpr const char* vertex_ancestor_name = "v:penner_ancestor";
  static constexpr const char* edge_ancestor_name = "e:penner_ancestor";
  static constexpr const char* face_ancestor_name = "f:penner_ancestor";
  static constexpr const char* face_component_name = "f:penner_component";

  Mesh mesh{};
  std::size_t number_of_components = 0;
  std::vector<Cut_boundary_loop> boundary_loops{};
  std::vector<Cut_component> components{};

  /// cut-mesh vertex -> input vertex
  Vertex_ancestor_map vertex_ancestor_map() const
  {
    return mesh.template property_map<SM_Vertex_index, SM_Vertex_index>(vertex_ancestor_name).first;
  }
  /// cut-mesh edge -> input edge (two cut edges share a feature edge)
  Edge_ancestor_map edge_ancestor_map() const
  {
    return mesh.template property_map<SM_Edge_index, SM_Edge_index>(edge_ancestor_name).first;
  }
  /// cut-mesh face -> input face (the same index when the input has no garbage)
  Face_ancestor_map face_ancestor_map() const
  {
    return mesh.template property_map<SM_Face_index, SM_Face_index>(face_ancestor_name).first;
  }
  /// cut-mesh face -> index of its connected component
  Face_component_map face_component_map() const
  {
    return mesh.template property_map<SM_Face_index, std::size_t>(face_component_name).first;
  }
};

/// \ingroup PkgPennerParameterizationFeatures
/// builds the feature-cut mesh of `mesh` from its feature flags (`get(CGAL::edge_is_feature, mesh)`; no
/// features if absent) and hard flags (`edge_is_hard_map()`; none if absent), with its connected
/// components, boundary loops and per-component topology.
/// The cut mesh is assembled halfedge by halfedge rather than with `add_face()`, which would glue the
/// two sides of a feature edge back together when both endpoints have a single sector (an isolated
/// feature edge is a slit with two edges between the same two vertices).
template <typename P>
Feature_cut_mesh<P> build_feature_cut_mesh(const CGAL::Surface_mesh<P>& mesh)
{
  CGAL_precondition(!mesh.has_garbage());
  using Mesh = CGAL::Surface_mesh<P>;
  bool has_features = false, has_hard = false;
  const auto feature_map = internal::find_feature_property<SM_Edge_index, bool>(mesh, Feature_property_names::feature, has_features);
  const auto hard_map = internal::find_feature_property<SM_Edge_index, bool>(mesh, Feature_property_names::hard, has_hard);
  const auto is_feature = [&](SM_Edge_index e) { return has_features && get(feature_map, e); };
  const auto is_hard = [&](SM_Edge_index e) { return has_hard && get(hard_map, e); };
  const auto feature_lookup = boost::make_function_property_map<SM_Edge_index, bool>(is_feature);
  const auto is_cut = [&](SM_Edge_index e) { return internal::is_cut_edge(mesh, feature_lookup, e); };

  Feature_cut_mesh<P> result;
  Mesh& cut = result.mesh;
  auto vertex_ancestor = cut.template add_property_map<SM_Vertex_index, SM_Vertex_index>(
                             Feature_cut_mesh<P>::vertex_ancestor_name).first;
  auto edge_ancestor = cut.template add_property_map<SM_Edge_index, SM_Edge_index>(
                           Feature_cut_mesh<P>::edge_ancestor_name).first;
  auto face_ancestor = cut.template add_property_map<SM_Face_index, SM_Face_index>(
                           Feature_cut_mesh<P>::face_ancestor_name).first;
  auto face_component = cut.template add_property_map<SM_Face_index, std::size_t>(
                            Feature_cut_mesh<P>::face_component_name, 0).first;

  // Cut vertices: corners (halfedges with a face, keyed by their target) joined across non-cut edges.
  const std::size_t nh = mesh.number_of_halfedges();
  internal::Index_disjoint_sets corners(nh);
  for (SM_Halfedge_index h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    const SM_Halfedge_index g = mesh.next(h);
    if (!is_cut(mesh.edge(g))) corners.join(h, mesh.opposite(g));
  }
  std::vector<SM_Vertex_index> corner_vertex(nh, SM_Vertex_index());
  std::vector<SM_Vertex_index> root_vertex(nh, SM_Vertex_index());
  for (SM_Halfedge_index h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    SM_Vertex_index& v = root_vertex[corners.find(h)];
    if (v == SM_Vertex_index()) {
      v = cut.add_vertex(mesh.point(mesh.target(h)));
      put(vertex_ancestor, v, mesh.target(h));
    }
    corner_vertex[h] = v;
  }

  std::vector<SM_Face_index> face_copy(mesh.number_of_faces(), SM_Face_index());
  for (SM_Face_index f : mesh.faces()) {
    face_copy[f] = cut.add_face();
    put(face_ancestor, face_copy[f], f);
  }

  // One cut halfedge per input halfedge with a face; a cut edge gets a border twin of its own.
  std::vector<SM_Halfedge_index> copy(nh, SM_Halfedge_index());
  for (SM_Edge_index e : mesh.edges()) {
    const SM_Halfedge_index h = mesh.halfedge(e), o = mesh.opposite(h);
    if (!is_cut(e)) {
      copy[h] = cut.add_edge();
      copy[o] = cut.opposite(copy[h]);
      put(edge_ancestor, cut.edge(copy[h]), e);
      continue;
    }
    for (SM_Halfedge_index side : {h, o}) {
      if (mesh.is_border(side)) continue;
      copy[side] = cut.add_edge();
      put(edge_ancestor, cut.edge(copy[side]), e);
    }
  }
  for (SM_Halfedge_index h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    const SM_Halfedge_index c = copy[h];
    cut.set_target(c, corner_vertex[h]);
    cut.set_face(c, face_copy[mesh.face(h)]);
    cut.set_next(c, copy[mesh.next(h)]);
    cut.set_halfedge(corner_vertex[h], c);
    if (!is_cut(mesh.edge(h))) continue;
    // The border twin runs from target(h) back to source(h), whose corner in face(h) is prev(h); it
    // follows the twin of the next loop halfedge after h.
    const SM_Halfedge_index border = cut.opposite(c);
    cut.set_target(border, corner_vertex[mesh.prev(h)]);
    cut.set_face(border, Mesh::null_face());
    cut.set_next(cut.opposite(copy[internal::next_cut_halfedge(mesh, feature_lookup, h)]), border);
  }
  for (SM_Face_index f : mesh.faces()) cut.set_halfedge(face_copy[f], copy[mesh.halfedge(f)]);
  // Surface_mesh expects a border vertex to store an incoming border halfedge.
  for (SM_Halfedge_index b : cut.halfedges())
    if (cut.is_border(b)) cut.set_halfedge(cut.target(b), b);

  result.number_of_components = CGAL::Polygon_mesh_processing::connected_components(cut, face_component);
  result.components.resize(result.number_of_components);
  for (SM_Face_index f : cut.faces()) result.components[get(face_component, f)].faces.push_back(f);
  const auto component_of = [&](SM_Halfedge_index h) {
    return get(face_component, cut.face(cut.is_border(h) ? cut.opposite(h) : h));
  };
  for (SM_Vertex_index v : cut.vertices()) ++result.components[component_of(cut.halfedge(v))].number_of_vertices;
  for (SM_Edge_index e : cut.edges()) ++result.components[component_of(cut.halfedge(e))].number_of_edges;

  std::vector<bool> visited(cut.number_of_halfedges(), false);
  for (SM_Halfedge_index start : cut.halfedges()) {
    if (!cut.is_border(start) || visited[start]) continue;
    Cut_boundary_loop loop;
    loop.component = component_of(start);
    SM_Halfedge_index b = start;
    do {
      visited[b] = true;
      loop.halfedges.push_back(b);
      const SM_Edge_index ancestor = get(edge_ancestor, cut.edge(b));
      loop.has_feature_edge = loop.has_feature_edge || is_feature(ancestor);
      loop.has_hard_edge = loop.has_hard_edge || is_hard(ancestor);
      b = cut.next(b);
    } while (b != start);
    ++result.components[loop.component].number_of_boundary_loops;
    result.boundary_loops.push_back(std::move(loop));
  }
  for (Cut_component& c : result.components) {
    c.euler_characteristic = static_cast<long>(c.number_of_vertices) - static_cast<long>(c.number_of_edges) +
                             static_cast<long>(c.faces.size());
    c.genus = (2 - c.euler_characteristic - static_cast<long>(c.number_of_boundary_loops)) / 2;
  }
  return result;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_FEATURES_FEATURE_CUT_MESH_H
