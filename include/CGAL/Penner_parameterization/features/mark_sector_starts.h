// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FEATURES_MARK_SECTOR_STARTS_H
#define CGAL_PENNER_PARAMETERIZATION_FEATURES_MARK_SECTOR_STARTS_H

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/internal/features/feature_graph.h>

#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationFeatures
/// marks in `halfedge_is_sector_start_map(mesh)` (previous content discarded) the first corner of every
/// sector of every feature vertex, with the convention documented at `halfedge_is_sector_start_map()`:
/// these are exactly the halfedges `h` with a face, with `edge(h)` a feature or mesh-boundary edge and
/// with `target(h)` on a feature edge. Each sector is one vertex of the feature-cut mesh.
/// \returns the number of sectors marked.
template <typename P>
std::size_t mark_sector_starts(CGAL::Surface_mesh<P>& mesh)
{
  auto is_feature = edge_is_feature_map(mesh);
  auto is_start = halfedge_is_sector_start_map(mesh);
  std::vector<bool> feature_vertex(mesh.number_of_vertices(), false);
  for (SM_Edge_index e : mesh.edges())
    if (get(is_feature, e)) feature_vertex[mesh.vertex(e, 0)] = feature_vertex[mesh.vertex(e, 1)] = true;
  std::size_t sectors = 0;
  for (SM_Halfedge_index h : mesh.halfedges()) {
    const bool start = !mesh.is_border(h) && feature_vertex[mesh.target(h)] &&
                       internal::is_cut_edge(mesh, is_feature, mesh.edge(h));
    put(is_start, h, start);
    if (start) ++sectors;
  }
  return sectors;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_FEATURES_MARK_SECTOR_STARTS_H
