// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTERNAL_FEATURES_FEATURE_GRAPH_H
#define CGAL_PENNER_PARAMETERIZATION_INTERNAL_FEATURES_FEATURE_GRAPH_H

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/pending/disjoint_sets.hpp>

#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

// Combinatorics of the feature graph and of the mesh cut along it, computed on the input mesh itself so
// that refinement and the hard forest can use them before the cut mesh exists. A "cut" edge is a feature
// edge or a mesh-boundary edge: both are boundary of the feature-cut mesh M^c.
// All functions assume a mesh without garbage, so that element indices are dense.

constexpr std::size_t no_label = (std::numeric_limits<std::size_t>::max)();

/// Disjoint sets over `0..n-1` (boost's, with its rank/parent storage owned here).
class Index_disjoint_sets
{
public:
  explicit Index_disjoint_sets(std::size_t n)
    : m_rank(n, 0), m_parent(n, 0), m_sets(m_rank.data(), m_parent.data())
  {
    for (std::size_t i = 0; i < n; ++i) m_sets.make_set(i);
  }
  Index_disjoint_sets(const Index_disjoint_sets&) = delete;
  Index_disjoint_sets& operator=(const Index_disjoint_sets&) = delete;

  void join(std::size_t a, std::size_t b) { m_sets.union_set(a, b); }
  std::size_t find(std::size_t a) { return m_sets.find_set(a); }

private:
  std::vector<std::size_t> m_rank;
  std::vector<std::size_t> m_parent;
  boost::disjoint_sets<std::size_t*, std::size_t*> m_sets;
};

template <typename P, typename FeatureMap>
bool is_cut_edge(const CGAL::Surface_mesh<P>& mesh, const FeatureMap& is_feature, SM_Edge_index e)
{
  return get(is_feature, e) || mesh.is_border(e);
}

/// returns how many edges of face `f` are features.
template <typename P, typename FeatureMap>
int number_of_feature_edges(const CGAL::Surface_mesh<P>& mesh, const FeatureMap& is_feature, SM_Face_index f)
{
  int n = 0;
  for (SM_Halfedge_index h : halfedges_around_face(mesh.halfedge(f), mesh)) n += get(is_feature, mesh.edge(h)) ? 1 : 0;
  return n;
}

/// is `true` if `v` touches a feature edge.
template <typename P, typename FeatureMap>
bool is_feature_vertex(const CGAL::Surface_mesh<P>& mesh, const FeatureMap& is_feature, SM_Vertex_index v)
{
  for (SM_Halfedge_index h : halfedges_around_target(v, mesh))
    if (get(is_feature, mesh.edge(h))) return true;
  return false;
}

/// is `true` if `v` is an interior vertex of M^c: on no feature edge and not on the mesh boundary.
template <typename P, typename FeatureMap>
bool is_cut_interior_vertex(const CGAL::Surface_mesh<P>& mesh, const FeatureMap& is_feature, SM_Vertex_index v)
{
  return !mesh.is_border(v) && !is_feature_vertex(mesh, is_feature, v);
}

/// For a cut halfedge `h` with a face, returns the next cut halfedge with a face on the same boundary
/// loop of M^c: it leaves `target(h)` and is found by turning clockwise around `target(h)` across
/// non-cut edges, i.e. inside the sector of `face(h)`.
template <typename P, typename FeatureMap>
SM_Halfedge_index next_cut_halfedge(const CGAL::Surface_mesh<P>& mesh, const FeatureMap& is_feature,
                                    SM_Halfedge_index h)
{
  SM_Halfedge_index g = mesh.next(h);
  while (!is_cut_edge(mesh, is_feature, mesh.edge(g))) g = mesh.next(mesh.opposite(g));
  return g;
}

/// Components of the feature graph (feature edges and their endpoints; vertices off the features are
/// not part of it).
struct Feature_graph_components
{
  std::vector<std::size_t> vertex_component; // per vertex index; `no_label` off the feature graph
  std::vector<std::size_t> edges_per_component;
  std::vector<std::size_t> vertices_per_component;
  std::size_t number_of_components = 0;
};

template <typename P, typename FeatureMap>
Feature_graph_components feature_graph_components(const CGAL::Surface_mesh<P>& mesh, const FeatureMap& is_feature)
{
  const std::size_t nv = mesh.number_of_vertices();
  Index_disjoint_sets sets(nv);
  std::vector<bool> on_graph(nv, false);
  for (SM_Edge_index e : mesh.edges()) {
    if (!get(is_feature, e)) continue;
    const std::size_t a = mesh.vertex(e, 0), b = mesh.vertex(e, 1);
    on_graph[a] = on_graph[b] = true;
    sets.join(a, b);
  }
  Feature_graph_components result;
  result.vertex_component.assign(nv, no_label);
  std::vector<std::size_t> root_label(nv, no_label);
  for (std::size_t v = 0; v < nv; ++v) {
    if (!on_graph[v]) continue;
    std::size_t& label = root_label[sets.find(v)];
    if (label == no_label) {
      label = result.number_of_components++;
      result.edges_per_component.push_back(0);
      result.vertices_per_component.push_back(0);
    }
    result.vertex_component[v] = label;
    ++result.vertices_per_component[label];
  }
  for (SM_Edge_index e : mesh.edges())
    if (get(is_feature, e)) ++result.edges_per_component[result.vertex_component[mesh.vertex(e, 0)]];
  return result;
}

/// Face regions bounded by cut edges (the components of M^c), by flood fill across non-cut edges.
struct Cut_face_components
{
  std::vector<std::size_t> face_component; // per face index
  std::size_t number_of_components = 0;
};

template <typename P, typename FeatureMap>
Cut_face_components cut_face_components(const CGAL::Surface_mesh<P>& mesh, const FeatureMap& is_feature)
{
  Cut_face_components result;
  result.face_component.assign(mesh.number_of_faces(), no_label);
  std::vector<SM_Face_index> stack;
  for (SM_Face_index seed : mesh.faces()) {
    if (result.face_component[seed] != no_label) continue;
    const std::size_t label = result.number_of_components++;
    result.face_component[seed] = label;
    stack.push_back(seed);
    while (!stack.empty()) {
      const SM_Face_index f = stack.back();
      stack.pop_back();
      for (SM_Halfedge_index h : halfedges_around_face(mesh.halfedge(f), mesh)) {
        if (is_cut_edge(mesh, is_feature, mesh.edge(h))) continue;
        const SM_Face_index g = mesh.face(mesh.opposite(h));
        if (result.face_component[g] != no_label) continue;
        result.face_component[g] = label;
        stack.push_back(g);
      }
    }
  }
  return result;
}

/// Boundary loops of M^c, each as the cycle of cut halfedges with a face, in `next_cut_halfedge()`
/// order (faces on the left). A feature edge contributes its two halfedges (to one loop or two), a
/// mesh-boundary edge its one halfedge with a face.
struct Cut_boundary_loops
{
  std::vector<std::vector<SM_Halfedge_index>> loops;
  std::vector<std::size_t> halfedge_loop; // per halfedge index; `no_label` if not on a loop
};

template <typename P, typename FeatureMap>
Cut_boundary_loops cut_boundary_loops(const CGAL::Surface_mesh<P>& mesh, const FeatureMap& is_feature)
{
  Cut_boundary_loops result;
  result.halfedge_loop.assign(mesh.number_of_halfedges(), no_label);
  for (SM_Halfedge_index start : mesh.halfedges()) {
    if (mesh.is_border(start) || result.halfedge_loop[start] != no_label ||
        !is_cut_edge(mesh, is_feature, mesh.edge(start)))
      continue;
    const std::size_t label = result.loops.size();
    result.loops.emplace_back();
    SM_Halfedge_index h = start;
    do {
      result.halfedge_loop[h] = label;
      result.loops.back().push_back(h);
      h = next_cut_halfedge(mesh, is_feature, h);
    } while (h != start);
  }
  return result;
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTERNAL_FEATURES_FEATURE_GRAPH_H
