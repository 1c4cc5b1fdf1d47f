// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FIELD_DROP_FEATURES_OF_UNRESOLVED_TARGETS_H
#define CGAL_PENNER_PARAMETERIZATION_FIELD_DROP_FEATURES_OF_UNRESOLVED_TARGETS_H

#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>

#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationField
/// A feature edge taken out of the feature set because a target next to it stays below its minimum
/// angle after every correction of `compute_holonomy_signature()` (the manual's section
/// PennerUnresolvedTargets).
struct Dropped_feature_edge
{
  /// the edge's vertices in the feature mesh (the input's vertices keep their indices there)
  std::size_t source = 0;
  std::size_t target = 0;
  /// the vertex of the unresolved target
  std::size_t vertex = 0;
  /// the target's angle, in units of π/2, and its minimum
  int quarter_turns = 0;
  int minimum_quarter_turns = 0;
  bool was_hard = false;
  /// a sentence: which target, and why this edge
  std::string reason;
};

/// \ingroup PkgPennerParameterizationField
/// For every target of `signature` below its minimum angle, takes one feature edge out of
/// `is_feature` (and `is_hard`) so that the target merges with a neighbouring one: a sector loses one
/// of its two bounding feature edges (a soft one first, then the one across which the neighbouring
/// sector is the larger), a dangling end its edge; an interior vertex, or a sector bounded by the mesh
/// boundary alone, the first feature edge met by a breadth-first search over the non-cut edges of its
/// region, which joins the region to its neighbour. Making the edge soft would not do: a soft edge
/// still bounds its sectors and regions (paper §6), only its alignment is relaxed. At most one edge
/// is taken per target, and none for a target whose edge an earlier one of this call took; the
/// feature structure and the field are then to be computed again (the pipeline repeats both until
/// no target is left below its minimum).
template <class Point, class EdgeIsFeatureMap, class EdgeIsHardMap>
std::vector<Dropped_feature_edge> drop_features_of_unresolved_targets(const CGAL::Surface_mesh<Point>& mesh,
                                                                      EdgeIsFeatureMap is_feature, EdgeIsHardMap is_hard,
                                                                      const Holonomy_signature& signature)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  using Halfedge_index = typename Mesh::Halfedge_index;
  using Edge_index = typename Mesh::Edge_index;
  using Vertex_index = typename Mesh::Vertex_index;
  auto cut = [&](Halfedge_index h) { return internal::is_cut_edge(mesh, is_feature, mesh.edge(h)); };
  std::vector<Dropped_feature_edge> dropped;
  std::vector<char> touched(mesh.num_edges(), 0); // dropped, or bounding a target whose edge was dropped
  for (const Angle_target& t : signature.targets) {
    const int minimum = Holonomy_signature::minimum_quarter_turns(t);
    if (t.quarter_turns >= minimum) continue;
    // candidates with the target on the other side of the edge at t's vertex (-1: none)
    std::vector<std::pair<Edge_index, int>> candidates;
    if (t.is_sector) {
      const Halfedge_index first(static_cast<typename Halfedge_index::size_type>(t.first_halfedge));
      const Halfedge_index last = internal::for_each_sector_corner(mesh, cut, first, [](Halfedge_index) {});
      const Halfedge_index before = mesh.prev(mesh.opposite(first)), after = mesh.opposite(mesh.next(last));
      const auto across = [&](Halfedge_index h) { return mesh.is_border(h) ? -1 : signature.target_of_corner[std::size_t(h)]; };
      if (get(is_feature, mesh.edge(first))) candidates.emplace_back(mesh.edge(first), across(before));
      if (mesh.edge(mesh.next(last)) != mesh.edge(first) && get(is_feature, mesh.edge(mesh.next(last))))
        candidates.emplace_back(mesh.edge(mesh.next(last)), across(after));
    }
    std::string why;
    if (candidates.empty()) {
      // the region of the target holds no quarter turn to spare: join it to a neighbouring region
      std::vector<char> seen(mesh.num_vertices(), 0);
      std::vector<Vertex_index> queue{Vertex_index(static_cast<typename Vertex_index::size_type>(t.vertex))};
      seen[t.vertex] = 1;
      for (std::size_t head = 0; head < queue.size() && candidates.empty(); ++head)
        for (Halfedge_index h : CGAL::halfedges_around_target(queue[head], mesh)) {
          if (get(is_feature, mesh.edge(h))) {
            if (!touched[std::size_t(mesh.edge(h))]) candidates.emplace_back(mesh.edge(h), -1);
            break;
          }
          if (cut(h) || seen[std::size_t(mesh.source(h))]) continue;
          seen[std::size_t(mesh.source(h))] = 1;
          queue.push_back(mesh.source(h));
        }
      why = "the nearest feature edge of its region, which has no quarter turn to spare";
    }
    bool blocked = false;
    for (const auto& c : candidates) blocked = blocked || touched[std::size_t(c.first)];
    if (candidates.empty() || blocked) continue;
    const auto score = [&](const std::pair<Edge_index, int>& c) {
      const int other = c.second < 0 ? -1 : signature.targets[std::size_t(c.second)].quarter_turns;
      return std::make_pair(get(is_hard, c.first) ? 0 : 1, other);
    };
    std::pair<Edge_index, int> best = candidates.front();
    for (const auto& c : candidates)
      if (score(best) < score(c)) best = c;
    for (const auto& c : candidates) touched[std::size_t(c.first)] = 1;
    const Edge_index e = best.first;
    if (why.empty())
      why = t.is_dangling_end ? "the dangling feature curve ends there"
                              : std::string(candidates.size() > 1 ? "the " : "the only ") +
                                  (get(is_hard, e) ? "hard" : "soft") + " feature edge bounding the sector" +
                                  (candidates.size() > 1 ? " beside the larger neighbouring sector" : "");
    Dropped_feature_edge d;
    d.source = std::size_t(mesh.source(mesh.halfedge(e)));
    d.target = std::size_t(mesh.target(mesh.halfedge(e)));
    d.vertex = t.vertex;
    d.quarter_turns = t.quarter_turns;
    d.minimum_quarter_turns = minimum;
    d.was_hard = get(is_hard, e);
    d.reason = "dropped feature edge (" + std::to_string(d.source) + ", " + std::to_string(d.target) + ") at the " +
               (t.is_dangling_end ? "dangling end" : t.is_sector ? "sector" : "vertex") + " of vertex " +
               std::to_string(t.vertex) + ", at " + std::to_string(t.quarter_turns) + " pi/2 below its minimum " +
               std::to_string(minimum) + " pi/2 after every correction: " + why;
    put(is_feature, e, false);
    put(is_hard, e, false);
    dropped.push_back(d);
  }
  return dropped;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif
