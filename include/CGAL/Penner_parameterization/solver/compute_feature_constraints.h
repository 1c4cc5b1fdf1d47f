// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_SOLVER_COMPUTE_FEATURE_CONSTRAINTS_H
#define CGAL_PENNER_PARAMETERIZATION_SOLVER_COMPUTE_FEATURE_CONSTRAINTS_H

#include <CGAL/Penner_parameterization/features/Feature_cut_mesh.h>
#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>
#include <CGAL/Penner_parameterization/solver/Feature_constraints.h>

#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationSolver
/// the hard flag of every edge of `mesh` (`edge_is_hard_map()`), `false` where the map is absent.
template <class Point>
std::vector<bool> hard_feature_flags(const CGAL::Surface_mesh<Point>& mesh)
{
  bool found = false;
  const auto is_hard = internal::find_feature_property<SM_Edge_index, bool>(mesh, Feature_property_names::hard, found);
  std::vector<bool> hard(mesh.number_of_edges(), false);
  if (found)
    for (SM_Edge_index e : mesh.edges()) hard[std::size_t(e)] = get(is_hard, e);
  return hard;
}

/// \ingroup PkgPennerParameterizationSolver
/// builds the feature rows of the constraint systems on `t`, the double cover of the feature-cut mesh
/// `cut` of `mesh` (paper eqs. 16, 17, section 7.1):
/// - one `Feature_length_pair` per feature edge of `mesh`: the Sigma halfedges of its two sides, the
///   first one on the side of `mesh.halfedge(e)`'s face;
/// - for the feature edges that are not `hard` (per input edge; feature edges only), the sectors of each
///   input vertex joined across them (`Joined_sector_group`, counter-clockwise from a hard or
///   mesh-boundary edge to the next) and one `Relaxed_feature_edge` each.
///
/// Around a sector (a boundary vertex w of the cut mesh) the faces run counter-clockwise from the edge
/// of its outgoing boundary halfedge to the edge of its incoming one; the sector after a feature edge
/// at an end vertex is the one that starts at it. For a soft edge i -> j (`mesh.halfedge(e)`), its
/// right side holds the sector before it at i and the sector after it at j: the relaxed row adds the
/// group at i from its start to that sector and the group at j from that sector to its end, the turn
/// of a path from the hard edge before i along the edge to the hard edge after j (Figure 7).
///
/// \pre `cut` is `build_feature_cut_mesh(mesh)` and `t` was built from `cut.mesh`.
/// \throws std::invalid_argument when `t` does not fit, or a feature vertex has every feature edge soft
///         (its sectors would join into a cycle; the hard forest never leaves one).
template <class Point>
Feature_constraints compute_feature_constraints(const Penner_triangulation& t, const Feature_cut_mesh<Point>& cut,
                                                const CGAL::Surface_mesh<Point>& mesh, const std::vector<bool>& hard)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  const Mesh& cm = cut.mesh;
  if (!t.is_double_cover() || std::size_t(t.number_of_faces()) != 2 * cm.num_faces() ||
      std::size_t(t.number_of_vertices()) < cm.num_vertices())
    throw std::invalid_argument("compute_feature_constraints: the triangulation is not the double cover of the cut mesh");
  if (hard.size() != mesh.number_of_edges())
    throw std::invalid_argument("compute_feature_constraints: one hard flag per input edge is needed");
  bool has_features = false;
  const auto is_feature_map = internal::find_feature_property<SM_Edge_index, bool>(mesh, Feature_property_names::feature, has_features);
  auto is_feature = [&](SM_Edge_index e) { return has_features && get(is_feature_map, e); };
  auto is_soft = [&](SM_Edge_index e) { return is_feature(e) && !hard[std::size_t(e)]; };
  const auto edge_ancestor = cut.edge_ancestor_map();
  const auto vertex_ancestor = cut.vertex_ancestor_map();

  Feature_constraints result;
  result.vertex_source.resize(std::size_t(t.number_of_vertices()));
  for (int v = 0; v < t.number_of_vertices(); ++v)
    result.vertex_source[std::size_t(v)] =
      std::size_t(get(vertex_ancestor, SM_Vertex_index(std::size_t(t.source_vertex(v)))));

  // boundary halfedges of the cut mesh on the face side, and the sectors they bound
  const std::size_t no = static_cast<std::size_t>(-1);
  std::vector<std::vector<SM_Halfedge_index>> sides(mesh.number_of_edges());
  std::vector<std::size_t> out_edge(cm.number_of_vertices(), no), in_edge(cm.number_of_vertices(), no);
  std::map<std::pair<std::size_t, std::size_t>, int> after, before; // (input edge, input vertex) -> sector
  for (SM_Edge_index c : cm.edges()) {
    if (!cm.is_border(c)) continue;
    SM_Halfedge_index b = cm.halfedge(c);
    if (cm.is_border(b)) b = cm.opposite(b);
    const SM_Edge_index e = get(edge_ancestor, c);
    const SM_Vertex_index w = cm.source(b), x = cm.target(b);
    out_edge[std::size_t(w)] = std::size_t(e);
    in_edge[std::size_t(x)] = std::size_t(e);
    after[{std::size_t(e), std::size_t(get(vertex_ancestor, w))}] = int(std::size_t(w));
    before[{std::size_t(e), std::size_t(get(vertex_ancestor, x))}] = int(std::size_t(x));
    if (is_feature(e)) sides[std::size_t(e)].push_back(b);
  }

  // length pairs
  for (SM_Edge_index e : mesh.edges()) {
    if (!is_feature(e)) continue;
    const std::vector<SM_Halfedge_index>& s = sides[std::size_t(e)];
    if (s.size() != 2)
      throw std::invalid_argument("compute_feature_constraints: feature edge " + std::to_string(std::size_t(e)) +
                                  " does not have two sides in the cut mesh");
    Feature_length_pair pair;
    pair.input_edge = std::size_t(e);
    pair.hard = hard[std::size_t(e)];
    const SM_Face_index face = mesh.face(mesh.halfedge(e));
    const int first = std::size_t(cm.face(s[0])) == std::size_t(face) ? 0 : 1;
    for (int k = 0; k < 2; ++k) {
      const SM_Halfedge_index b = s[std::size_t(k == 0 ? first : 1 - first)];
      const int h = 2 * int(std::size_t(cm.edge(b)));
      const internal::Halfedge_connectivity& initial = t.initial_connectivity();
      if (h + 1 >= initial.number_of_halfedges() || !t.is_initial_first_sheet_face(initial.face(h)) ||
          t.is_initial_first_sheet_face(initial.face(h + 1)) || initial.target(h) != int(std::size_t(cm.target(b))))
        throw std::invalid_argument("compute_feature_constraints: the triangulation is not the double cover of the cut mesh");
      (k == 0 ? pair.first_halfedge : pair.second_halfedge) = h;
    }
    result.length_pairs.push_back(pair);
  }

  // groups of sectors joined across soft edges, per input vertex
  std::vector<std::vector<int>> sectors_of(mesh.number_of_vertices());
  for (SM_Vertex_index w : cm.vertices())
    if (out_edge[std::size_t(w)] != no) sectors_of[std::size_t(get(vertex_ancestor, w))].push_back(int(std::size_t(w)));
  std::vector<int> group_of(cm.number_of_vertices(), -1), position(cm.number_of_vertices(), -1);
  bool any_soft = false;
  for (SM_Edge_index e : mesh.edges()) any_soft = any_soft || is_soft(e);
  if (!any_soft) return result;
  for (std::size_t v = 0; v < sectors_of.size(); ++v) {
    const std::vector<int>& sectors = sectors_of[v];
    bool touches_soft = false;
    for (int w : sectors) touches_soft = touches_soft || is_soft(SM_Edge_index(in_edge[std::size_t(w)]));
    if (!touches_soft) continue;
    std::size_t covered = 0;
    for (int start : sectors) {
      if (is_soft(SM_Edge_index(out_edge[std::size_t(start)]))) continue;
      Joined_sector_group group;
      group.input_vertex = v;
      int w = start;
      group.vertices.push_back(w);
      while (is_soft(SM_Edge_index(in_edge[std::size_t(w)]))) {
        const auto next = after.find({in_edge[std::size_t(w)], v});
        if (next == after.end() || group.vertices.size() > sectors.size())
          throw std::invalid_argument("compute_feature_constraints: the sectors of input vertex " + std::to_string(v) +
                                      " cannot be joined");
        w = next->second;
        group.vertices.push_back(w);
      }
      covered += group.vertices.size();
      if (group.vertices.size() < 2) continue;
      const int g = int(result.joined_groups.size());
      for (std::size_t k = 0; k < group.vertices.size(); ++k) {
        group_of[std::size_t(group.vertices[k])] = g;
        position[std::size_t(group.vertices[k])] = int(k);
      }
      result.joined_groups.push_back(std::move(group));
    }
    if (covered != sectors.size())
      throw std::invalid_argument("compute_feature_constraints: every feature edge at input vertex " + std::to_string(v) +
                                  " is soft; a feature vertex needs a hard edge (paper section 7.1)");
  }

  // one boundary-to-boundary row per soft edge
  for (SM_Edge_index e : mesh.edges()) {
    if (!is_soft(e)) continue;
    const SM_Halfedge_index h = mesh.halfedge(e);
    const std::size_t i = std::size_t(mesh.source(h)), j = std::size_t(mesh.target(h)), ei = std::size_t(e);
    Relaxed_feature_edge relaxed;
    relaxed.input_edge = ei;
    const auto find = [&](const std::map<std::pair<std::size_t, std::size_t>, int>& m, std::size_t v) {
      const auto it = m.find({ei, v});
      if (it == m.end())
        throw std::invalid_argument("compute_feature_constraints: soft edge " + std::to_string(ei) + " has no sector at vertex " +
                                    std::to_string(v));
      return it->second;
    };
    const int i_right = find(before, i), j_right = find(after, j);
    relaxed.sides[0] = find(after, i);
    relaxed.sides[1] = i_right;
    relaxed.sides[2] = find(before, j);
    relaxed.sides[3] = j_right;
    relaxed.tail_group = group_of[std::size_t(i_right)];
    relaxed.head_group = group_of[std::size_t(j_right)];
    if (relaxed.tail_group < 0 || relaxed.head_group < 0)
      throw std::invalid_argument("compute_feature_constraints: soft edge " + std::to_string(ei) + " does not join sectors");
    const std::vector<int>& tail = result.joined_groups[std::size_t(relaxed.tail_group)].vertices;
    const std::vector<int>& head = result.joined_groups[std::size_t(relaxed.head_group)].vertices;
    relaxed.vertices.assign(tail.begin(), tail.begin() + position[std::size_t(i_right)] + 1);
    relaxed.vertices.insert(relaxed.vertices.end(), head.begin() + position[std::size_t(j_right)], head.end());
    result.relaxed_edges.push_back(std::move(relaxed));
  }
  return result;
}

/// \ingroup PkgPennerParameterizationSolver
/// the same with the hard flags of `mesh` (`edge_is_hard_map()`).
template <class Point>
Feature_constraints compute_feature_constraints(const Penner_triangulation& t, const Feature_cut_mesh<Point>& cut,
                                                const CGAL::Surface_mesh<Point>& mesh)
{
  return compute_feature_constraints(t, cut, mesh, hard_feature_flags(mesh));
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_SOLVER_COMPUTE_FEATURE_CONSTRAINTS_H
