// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTRINSIC_INTERNAL_DUAL_SPANNING_FOREST_H
#define CGAL_PENNER_PARAMETERIZATION_INTRINSIC_INTERNAL_DUAL_SPANNING_FOREST_H

#include <CGAL/Penner_parameterization/intrinsic/internal/Halfedge_connectivity.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/kruskal_min_spanning_tree.hpp>
#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

// Tree-cotree machinery on a Halfedge_connectivity, with Boost.Graph doing the graph work. The dual
// graph has one vertex per face and one edge per mesh edge; it is a multigraph (two faces may share
// several edges), so trees are recorded by *edge* (edge_index property), never by predecessor vertex.

using Weighted_index_graph =
  boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                        boost::property<boost::edge_weight_t, double, boost::property<boost::edge_index_t, int>>>;

/// A shortest-path forest of the dual graph restricted to some faces and edges.
struct Dual_spanning_forest
{
  std::vector<int> component;        // per face: component id, -1 for faces left out
  std::vector<int> roots;            // per component: root face
  std::vector<int> parent_halfedge;  // per face: its halfedge crossing into the parent face, -1 at roots
  std::vector<int> depth;            // per face: number of tree edges to the root, -1 for faces left out
  std::vector<double> distance;      // per face: weighted distance to the root
  std::vector<char> is_tree_edge;    // per edge
};

inline double dual_weight(const std::vector<double>& weights, int e)
{
  return weights.empty() ? 1. : weights[static_cast<std::size_t>(e)];
}

/// labels the connected components of the dual graph on the faces with `face_included[f]`, joined
/// across the edges with `edge_allowed[e]`; returns the label per face (-1 for left-out faces) and the
/// number of components, numbered by increasing smallest face.
inline std::pair<std::vector<int>, int> dual_components(const Halfedge_connectivity& c,
                                                        const std::vector<char>& face_included,
                                                        const std::vector<char>& edge_allowed)
{
  const int nf = c.number_of_faces();
  boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> graph(static_cast<std::size_t>(nf));
  for (int e = 0; e < c.number_of_edges(); ++e) {
    const int f = c.face(Halfedge_connectivity::halfedge(e, 0)), g = c.face(Halfedge_connectivity::halfedge(e, 1));
    if (edge_allowed[e] && face_included[f] && face_included[g] && f != g) boost::add_edge(f, g, graph);
  }
  std::vector<int> label(static_cast<std::size_t>(nf), -1);
  boost::connected_components(graph, label.data());
  // Boost numbers every vertex, left-out faces included; renumber the included ones in face order.
  std::vector<int> renumber(static_cast<std::size_t>(nf), -1);
  int count = 0;
  for (int f = 0; f < nf; ++f) {
    if (!face_included[f]) { label[f] = -1; continue; }
    int& r = renumber[static_cast<std::size_t>(label[f])];
    if (r < 0) r = count++;
    label[f] = r;
  }
  return {label, count};
}

/// builds a shortest-path forest (Dijkstra, Boost.Graph) of the dual graph restricted as in
/// `dual_components`, one tree per component rooted at `roots[component]`. `weights` holds a
/// non-negative length per edge, or is empty for unit lengths (a BFS forest).
inline Dual_spanning_forest build_dual_forest(const Halfedge_connectivity& c, const std::vector<char>& face_included,
                                              const std::vector<char>& edge_allowed, const std::vector<double>& weights,
                                              const std::vector<int>& component, const std::vector<int>& roots)
{
  const int nf = c.number_of_faces();
  Dual_spanning_forest forest;
  forest.component = component;
  forest.roots = roots;
  forest.parent_halfedge.assign(static_cast<std::size_t>(nf), -1);
  forest.depth.assign(static_cast<std::size_t>(nf), -1);
  forest.distance.assign(static_cast<std::size_t>(nf), std::numeric_limits<double>::infinity());
  forest.is_tree_edge.assign(static_cast<std::size_t>(c.number_of_edges()), 0);

  // A super root (vertex nf) tied to every component root makes one Dijkstra run span all components.
  Weighted_index_graph graph(static_cast<std::size_t>(nf) + 1);
  for (int e = 0; e < c.number_of_edges(); ++e) {
    const int f = c.face(Halfedge_connectivity::halfedge(e, 0)), g = c.face(Halfedge_connectivity::halfedge(e, 1));
    if (!edge_allowed[e] || !face_included[f] || !face_included[g] || f == g) continue;
    const double w = dual_weight(weights, e);
    if (!(w >= 0.)) throw std::invalid_argument("build_dual_forest: negative or NaN dual edge weight");
    boost::add_edge(f, g, Weighted_index_graph::edge_property_type(w, e), graph);
  }
  for (int root : roots) {
    if (root < 0 || root >= nf || !face_included[root]) throw std::invalid_argument("build_dual_forest: bad root face");
    boost::add_edge(nf, root, Weighted_index_graph::edge_property_type(0., -1), graph);
  }

  using Edge = boost::graph_traits<Weighted_index_graph>::edge_descriptor;
  std::vector<Edge> predecessor(static_cast<std::size_t>(nf) + 1);
  std::vector<double> distance(static_cast<std::size_t>(nf) + 1);
  const auto vertex_index = boost::get(boost::vertex_index, graph);
  boost::dijkstra_shortest_paths(
    graph, static_cast<std::size_t>(nf),
    boost::distance_map(boost::make_iterator_property_map(distance.begin(), vertex_index))
      .visitor(boost::make_dijkstra_visitor(boost::record_edge_predecessors(
        boost::make_iterator_property_map(predecessor.begin(), vertex_index), boost::on_edge_relaxed()))));

  const auto edge_index = boost::get(boost::edge_index, graph);
  for (int f = 0; f < nf; ++f) {
    if (!face_included[f]) continue;
    forest.distance[f] = distance[static_cast<std::size_t>(f)];
    if (forest.distance[f] == std::numeric_limits<double>::infinity())
      throw std::invalid_argument("build_dual_forest: a component has no root");
    const int e = boost::get(edge_index, predecessor[static_cast<std::size_t>(f)]);
    if (e < 0) continue;  // a root, reached from the super root
    const int h = Halfedge_connectivity::halfedge(e, 0);
    forest.parent_halfedge[f] = (c.face(h) == f) ? h : Halfedge_connectivity::opposite(h);
    forest.is_tree_edge[e] = 1;
  }

  // Depths by walking up to the first face of known depth; each face is assigned once.
  std::vector<int> stack;
  for (int f = 0; f < nf; ++f) {
    if (!face_included[f] || forest.depth[f] >= 0) continue;
    int x = f;
    while (forest.depth[x] < 0 && forest.parent_halfedge[x] >= 0) {
      stack.push_back(x);
      x = c.face(Halfedge_connectivity::opposite(forest.parent_halfedge[x]));
    }
    if (forest.depth[x] < 0) forest.depth[x] = 0;  // a root
    int d = forest.depth[x];
    while (!stack.empty()) {
      forest.depth[stack.back()] = ++d;
      stack.pop_back();
    }
  }
  return forest;
}

/// builds the primal cotree: a spanning forest (Kruskal, Boost.Graph) of the vertices over the edges with
/// `edge_in_region[e]` that are not dual-tree edges. Edges with `edge_first[e]` are taken before all
/// others; the rest by decreasing `distance(f) + distance(g) + w_e`, the length of the loop the edge would
/// close, so that the edges left over close the shortest loops (Erickson-Whittlesey greedy system).
/// Returns a flag per edge.
inline std::vector<char> build_primal_cotree(const Halfedge_connectivity& c, const Dual_spanning_forest& forest,
                                             const std::vector<char>& edge_in_region,
                                             const std::vector<char>& edge_first,
                                             const std::vector<double>& weights)
{
  Weighted_index_graph graph(static_cast<std::size_t>(c.number_of_vertices()));
  for (int e = 0; e < c.number_of_edges(); ++e) {
    if (!edge_in_region[e] || forest.is_tree_edge[e]) continue;
    const int h = Halfedge_connectivity::halfedge(e, 0);
    double w;
    if (!edge_first.empty() && edge_first[e]) {
      w = std::numeric_limits<double>::lowest();
    } else {
      const int f = c.face(h), g = c.face(Halfedge_connectivity::opposite(h));
      const double df = forest.component[f] >= 0 ? forest.distance[f] : 0.;
      const double dg = forest.component[g] >= 0 ? forest.distance[g] : 0.;
      w = -(df + dg + dual_weight(weights, e));
    }
    boost::add_edge(c.source(h), c.target(h), Weighted_index_graph::edge_property_type(w, e), graph);
  }
  using Edge = boost::graph_traits<Weighted_index_graph>::edge_descriptor;
  std::vector<Edge> tree;
  boost::kruskal_minimum_spanning_tree(graph, std::back_inserter(tree));
  std::vector<char> is_cotree(static_cast<std::size_t>(c.number_of_edges()), 0);
  const auto edge_index = boost::get(boost::edge_index, graph);
  for (const Edge& edge : tree) is_cotree[static_cast<std::size_t>(boost::get(edge_index, edge))] = 1;
  return is_cotree;
}

/// appends to `entries` the entry halfedges of the dual-tree path from face `f` up to its ancestor
/// `ancestor`.
inline void append_path_up(const Halfedge_connectivity& c, const Dual_spanning_forest& forest, int f, int ancestor,
                           std::vector<int>& entries)
{
  while (f != ancestor) {
    const int entry = Halfedge_connectivity::opposite(forest.parent_halfedge[f]);
    entries.push_back(entry);
    f = c.face(entry);
  }
}

/// returns the entry halfedges of the loop closed by the non-tree halfedge `h`: it enters `face(h)`
/// through `h`, follows the tree up to the common ancestor of the two faces of `h` and down to
/// `face(opposite(h))`. It crosses `edge(h)` once and otherwise only tree edges.
inline std::vector<int> tree_loop_through(const Halfedge_connectivity& c, const Dual_spanning_forest& forest, int h)
{
  int x = c.face(h), y = c.face(Halfedge_connectivity::opposite(h));
  std::vector<int> entries{h};
  std::vector<int> down;  // entries from y upwards, reversed at the end
  auto parent = [&](int f) { return c.face(Halfedge_connectivity::opposite(forest.parent_halfedge[f])); };
  while (forest.depth[x] > forest.depth[y]) {
    entries.push_back(Halfedge_connectivity::opposite(forest.parent_halfedge[x]));
    x = parent(x);
  }
  while (forest.depth[y] > forest.depth[x]) {
    down.push_back(forest.parent_halfedge[y]);
    y = parent(y);
  }
  while (x != y) {
    entries.push_back(Halfedge_connectivity::opposite(forest.parent_halfedge[x]));
    x = parent(x);
    down.push_back(forest.parent_halfedge[y]);
    y = parent(y);
  }
  entries.insert(entries.end(), down.rbegin(), down.rend());
  return entries;
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTRINSIC_INTERNAL_DUAL_SPANNING_FOREST_H
