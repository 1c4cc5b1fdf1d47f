// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FEATURES_COMPUTE_HARD_FEATURE_FOREST_H
#define CGAL_PENNER_PARAMETERIZATION_FEATURES_COMPUTE_HARD_FEATURE_FOREST_H

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/internal/features/feature_graph.h>
#include <CGAL/Penner_parameterization/internal/features/mesh_splits.h>
#include <CGAL/Penner_parameterization/internal/features/spanning_forest.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/assertions.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationFeatures
/// Outcome of `compute_hard_feature_forest()`.
struct Hard_forest_counts
{
  std::size_t forest_edges = 0; ///< edges of the maximum spanning forest, before loop repairs
  std::size_t loop_splits = 0;  ///< feature edges split so that a cut boundary loop gets a hard edge
  std::size_t hard_edges = 0;   ///< hard edges at the end (`forest_edges + loop_splits`)
};

/// \ingroup PkgPennerParameterizationFeatures
/// chooses the hard feature edges of `mesh` (paper, section 7.1 and appendix B) into
/// `edge_is_hard_map(mesh)`, whose previous content is discarded:
/// 1. a maximum spanning forest of the feature graph weighted by `edge_dihedral_defect_map(mesh)`, so
///    the sharpest edges are hard; every feature vertex then touches a hard edge;
/// 2. every boundary loop of the feature-cut mesh that holds feature edges but no hard edge gets one:
///    one of its feature edges is split at the midpoint (both halves stay features, the one or two
///    adjacent faces are split too) and the half at the edge's source becomes hard. That half also
///    serves the loop on the other side of the edge. The new vertex is a leaf of the forest, which
///    therefore stays a spanning forest. Loops made only of mesh-boundary edges are free: no requirement.
/// With `keep_given_hard_flags`, step 1 keeps the hard flags already in `edge_is_hard_map(mesh)` (on
/// feature edges only) instead of the forest: the caller chose the hard set; step 2 still applies.
/// \pre `mesh` has no garbage, every face has at most one feature edge (see `refine_feature_mesh()`), and
///      `edge_dihedral_defect_map(mesh)` is filled (see `compute_dihedral_defects()`).
template <typename P>
Hard_forest_counts compute_hard_feature_forest(CGAL::Surface_mesh<P>& mesh, bool keep_given_hard_flags = false)
{
  CGAL_precondition(!mesh.has_garbage());
  auto is_feature = edge_is_feature_map(mesh);
  auto is_hard = edge_is_hard_map(mesh);
  Hard_forest_counts counts;
  if (keep_given_hard_flags) {
    for (SM_Edge_index e : mesh.edges()) {
      put(is_hard, e, get(is_hard, e) && get(is_feature, e));
      counts.forest_edges += get(is_hard, e) ? 1 : 0;
    }
  } else {
    for (SM_Edge_index e : mesh.edges()) put(is_hard, e, false);
    for (SM_Edge_index e : internal::maximum_feature_spanning_forest(mesh, is_feature, edge_dihedral_defect_map(mesh))) {
      put(is_hard, e, true);
      ++counts.forest_edges;
    }
  }

  const internal::Cut_boundary_loops cut = internal::cut_boundary_loops(mesh, is_feature);
  std::vector<bool> satisfied(cut.loops.size(), true);
  std::vector<SM_Halfedge_index> to_split(cut.loops.size(), SM_Halfedge_index());
  for (std::size_t l = 0; l < cut.loops.size(); ++l) {
    bool has_hard = false;
    for (SM_Halfedge_index h : cut.loops[l]) {
      const SM_Edge_index e = mesh.edge(h);
      if (get(is_hard, e)) has_hard = true;
      if (get(is_feature, e) && to_split[l] == SM_Halfedge_index()) to_split[l] = h;
    }
    satisfied[l] = has_hard || to_split[l] == SM_Halfedge_index();
  }
  // Loops are taken in order; the split halfedges of earlier loops are never revisited, because the
  // loops that hold either side of a split edge are marked satisfied at once.
  for (std::size_t l = 0; l < cut.loops.size(); ++l) {
    if (satisfied[l]) continue;
    const SM_Halfedge_index h = to_split[l];
    satisfied[l] = true;
    satisfied[cut.halfedge_loop[mesh.opposite(h)]] = true;
    put(is_hard, mesh.edge(internal::split_edge_at_midpoint(mesh, h)), true);
    ++counts.loop_splits;
  }
  counts.hard_edges = counts.forest_edges + counts.loop_splits;
  return counts;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_FEATURES_COMPUTE_HARD_FEATURE_FOREST_H
