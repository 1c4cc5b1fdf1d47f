// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTERNAL_FEATURES_SPANNING_FOREST_H
#define CGAL_PENNER_PARAMETERIZATION_INTERNAL_FEATURES_SPANNING_FOREST_H

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Surface_mesh.h>
#include <CGAL/boost/graph/properties_Surface_mesh.h>

#include <boost/graph/filtered_graph.hpp>
#include <boost/graph/kruskal_min_spanning_tree.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

/// Edge predicate of the feature graph seen as a `boost::filtered_graph` of the mesh.
template <typename EdgeBoolMap>
struct Is_feature_edge_predicate
{
  EdgeBoolMap is_feature{};
  bool operator()(SM_Edge_index e) const { return get(is_feature, e); }
};

/// Negated edge weights, so that Kruskal's minimum spanning forest is the maximum-weight one, rounded
/// to 1e-9: edges of the same sharpness (the right angles of a box, whose defects differ by rounding
/// only) then tie exactly and go by edge order, so that the forest, and with it the hard edges and the
/// loop splits, do not depend on the rigid motion of the input (CGAL's joint turned by a generic
/// rotation had one hard edge more; manual, section PennerHardForest)
template <typename EdgeDoubleMap>
struct Negated_weight_map
{
  using key_type = SM_Edge_index;
  using value_type = double;
  using reference = double;
  using category = boost::readable_property_map_tag;

  EdgeDoubleMap weight{};
  friend double get(const Negated_weight_map& map, SM_Edge_index e) { return -std::round(get(map.weight, e) * 1e9); }
};

/// returns the edges of a maximum-weight spanning forest of the feature graph of `mesh` (the feature
/// edges and their endpoints), one tree per feature-graph component.
template <typename P, typename EdgeBoolMap, typename EdgeDoubleMap>
std::vector<SM_Edge_index> maximum_feature_spanning_forest(const CGAL::Surface_mesh<P>& mesh,
                                                           EdgeBoolMap is_feature, EdgeDoubleMap weight)
{
  using Feature_graph = boost::filtered_graph<CGAL::Surface_mesh<P>, Is_feature_edge_predicate<EdgeBoolMap>>;
  const Feature_graph graph(mesh, Is_feature_edge_predicate<EdgeBoolMap>{is_feature});
  // filtered_graph does not forward the mesh's vertex index map, so it is passed explicitly.
  std::vector<SM_Edge_index> forest;
  boost::kruskal_minimum_spanning_tree(graph, std::back_inserter(forest),
                                       boost::weight_map(Negated_weight_map<EdgeDoubleMap>{weight})
                                           .vertex_index_map(get(boost::vertex_index, mesh)));
  return forest;
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTERNAL_FEATURES_SPANNING_FOREST_H
