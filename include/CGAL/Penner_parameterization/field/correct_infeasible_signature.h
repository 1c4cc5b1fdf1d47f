// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FIELD_CORRECT_INFEASIBLE_SIGNATURE_H
#define CGAL_PENNER_PARAMETERIZATION_FIELD_CORRECT_INFEASIBLE_SIGNATURE_H

#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>

#include <CGAL/Surface_mesh.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationField
/// What `correct_infeasible_signatures()` found and did.
struct Signature_corrections
{
  /// closed feature-free genus-1 components examined
  std::size_t tori = 0;
  /// 3-5 tori whose adjacent cone pair was removed
  std::size_t cone_pairs_removed = 0;
  /// 3-5 tori that received two more 3-5 pairs
  std::size_t cone_pairs_added = 0;
  /// a face of each cone-free torus: its loop holonomy constraints must be dropped (appendix C)
  std::vector<std::size_t> cone_free_torus_faces;
  /// one line per correction
  std::vector<std::string> messages;
};

/// \ingroup PkgPennerParameterizationField
/// fixes the two holonomy signatures known to be infeasible for seamless parameterization
/// (Shen et al. 2022; paper appendix C) on closed components without features:
/// - a torus with exactly two cones, 3π/2 and 5π/2: when the cones are adjacent, the pair is removed
///   by moving π/2 across their edge; otherwise two more 3-5 pairs are added, at vertices about a
///   third and two thirds through the component's vertex list (deterministic);
/// - a torus without cones: it is reported in `cone_free_torus_faces`, so that its loop holonomy
///   constraints are dropped when the loops are built.
/// The changes go through `move_quarter_turn()`, so `field` and `signature` stay consistent.
template <class Point, class EdgeIsFeatureMap>
Signature_corrections correct_infeasible_signatures(const CGAL::Surface_mesh<Point>& mesh, EdgeIsFeatureMap is_feature,
                                                    Cross_field<Point>& field, Holonomy_signature& signature)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  using Halfedge_index = typename Mesh::Halfedge_index;
  Signature_corrections result;

  // Connected components of faces, with their vertex lists in discovery order.
  std::vector<int> component(mesh.num_faces(), -1);
  std::vector<int> vertex_seen(mesh.num_vertices(), 0);
  for (auto seed : mesh.faces()) {
    if (component[std::size_t(seed)] >= 0) continue;
    const int c = int(seed);
    std::vector<typename Mesh::Face_index> stack(1, seed);
    std::vector<typename Mesh::Vertex_index> vertices;
    component[std::size_t(seed)] = c;
    long faces = 0, edges2 = 0;
    bool has_cut = false;
    while (!stack.empty()) {
      const auto f = stack.back();
      stack.pop_back();
      ++faces;
      for (Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
        ++edges2;
        if (internal::is_cut_edge(mesh, is_feature, mesh.edge(h))) has_cut = true;
        if (!vertex_seen[std::size_t(mesh.target(h))]) {
          vertex_seen[std::size_t(mesh.target(h))] = 1;
          vertices.push_back(mesh.target(h));
        }
        if (mesh.is_border(mesh.opposite(h))) continue;
        const auto g = mesh.face(mesh.opposite(h));
        if (component[std::size_t(g)] < 0) {
          component[std::size_t(g)] = c;
          stack.push_back(g);
        }
      }
    }
    const long euler = long(vertices.size()) - edges2 / 2 + faces;
    if (has_cut || euler != 0) continue;
    ++result.tori;

    auto target_of = [&](typename Mesh::Vertex_index v) {
      return signature.target_of_corner[std::size_t(mesh.halfedge(v))];
    };
    std::vector<typename Mesh::Vertex_index> cones;
    for (auto v : vertices)
      if (signature.targets[target_of(v)].quarter_turns != 4) cones.push_back(v);

    if (cones.empty()) {
      result.cone_free_torus_faces.push_back(std::size_t(seed));
      result.messages.push_back("cone-free torus (face " + std::to_string(std::size_t(seed)) +
                                "): its loop holonomy constraints are dropped");
      continue;
    }
    if (cones.size() != 2) continue;
    const int k0 = signature.targets[target_of(cones[0])].quarter_turns;
    const int k1 = signature.targets[target_of(cones[1])].quarter_turns;
    if (k0 + k1 != 8 || (k0 != 3 && k0 != 5)) continue;
    const auto low = k0 == 3 ? cones[0] : cones[1], high = k0 == 3 ? cones[1] : cones[0];

    Halfedge_index shared;
    for (Halfedge_index h : CGAL::halfedges_around_target(mesh.halfedge(low), mesh))
      if (mesh.source(h) == high) shared = h;
    if (shared != Halfedge_index()) {
      move_quarter_turn(mesh, field, signature, shared);
      ++result.cone_pairs_removed;
      result.messages.push_back("3-5 torus: removed the adjacent cone pair at vertices " +
                                std::to_string(std::size_t(low)) + " and " + std::to_string(std::size_t(high)));
      continue;
    }
    // Two more pairs: a flat vertex becomes 5π/2 and a flat neighbour 3π/2.
    std::size_t added = 0;
    for (std::size_t start : {vertices.size() / 3, 2 * vertices.size() / 3}) {
      for (std::size_t i = 0; i < vertices.size() && added < 2; ++i) {
        const auto v = vertices[(start + i) % vertices.size()];
        if (signature.targets[target_of(v)].quarter_turns != 4) continue;
        Halfedge_index chosen;
        for (Halfedge_index h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh))
          if (signature.targets[target_of(mesh.source(h))].quarter_turns == 4) { chosen = h; break; }
        if (chosen == Halfedge_index()) continue;
        move_quarter_turn(mesh, field, signature, chosen);
        result.messages.push_back("3-5 torus: added a cone pair at vertices " + std::to_string(std::size_t(v)) +
                                  " (5pi/2) and " + std::to_string(std::size_t(mesh.source(chosen))) + " (3pi/2)");
        ++added;
        break;
      }
    }
    if (added == 2) ++result.cone_pairs_added;
  }
  return result;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_FIELD_CORRECT_INFEASIBLE_SIGNATURE_H
