// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FEATURES_DETECT_FEATURES_H
#define CGAL_PENNER_PARAMETERIZATION_FEATURES_DETECT_FEATURES_H

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/input/Input_error.h>
#include <CGAL/Penner_parameterization/internal/features/dihedral_defect.h>
#include <CGAL/Penner_parameterization/internal/features/feature_graph.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationFeatures
/// Edge counts of automatic feature detection.
struct Feature_detection_counts
{
  std::size_t detected = 0;      ///< sharp edges found by the dihedral test
  std::size_t after_cleanup = 0; ///< feature edges left after the appendix-B clean-up
};

/// \ingroup PkgPennerParameterizationFeatures
/// writes the dihedral angle defect (radians, in [0, pi]) of every edge into `edge_dihedral_defect_map(mesh)`;
/// boundary edges get 0.
template <typename P>
void compute_dihedral_defects(CGAL::Surface_mesh<P>& mesh)
{
  auto defect = edge_dihedral_defect_map(mesh);
  for (SM_Edge_index e : mesh.edges()) put(defect, e, internal::dihedral_angle_defect(mesh, e));
}

/// \ingroup PkgPennerParameterizationFeatures
/// applies the feature clean-up of the paper's appendix B to `get(CGAL::edge_is_feature, mesh)`:
/// 1. every face whose three edges are all tagged gets its three edges untagged. The faces are chosen
///    from the tags as they are on entry and then untagged together, so the result does not depend on
///    the face order (two adjacent fully tagged faces both lose all their tags). One pass is enough:
///    removing tags never makes another face fully tagged.
/// 2. every feature-graph component with at most `max_small_component_edges` (4) edges is untagged.
///    Removing a whole component cannot create a fully tagged face, so step 1 need not be repeated.
/// \returns the number of feature edges left.
template <typename P>
std::size_t clean_up_features(CGAL::Surface_mesh<P>& mesh, std::size_t max_small_component_edges = 4)
{
  auto is_feature = edge_is_feature_map(mesh);
  std::vector<SM_Face_index> fully_tagged;
  for (SM_Face_index f : mesh.faces())
    if (internal::number_of_feature_edges(mesh, is_feature, f) == 3) fully_tagged.push_back(f);
  for (SM_Face_index f : fully_tagged)
    for (SM_Halfedge_index h : halfedges_around_face(mesh.halfedge(f), mesh)) put(is_feature, mesh.edge(h), false);

  const internal::Feature_graph_components components = internal::feature_graph_components(mesh, is_feature);
  std::size_t left = 0;
  for (SM_Edge_index e : mesh.edges()) {
    if (!get(is_feature, e)) continue;
    const std::size_t c = components.vertex_component[mesh.vertex(e, 0)];
    if (components.edges_per_component[c] <= max_small_component_edges)
      put(is_feature, e, false);
    else
      ++left;
  }
  return left;
}

/// \ingroup PkgPennerParameterizationFeatures
/// tags as features (in `get(CGAL::edge_is_feature, mesh)`, whose previous content is discarded) the
/// edges whose dihedral angle defect, the angle between the two face normals, exceeds `angle_degrees`
/// (CGAL's test, `CGAL::Polygon_mesh_processing::detect_sharp_edges`, counts an exact tie as sharp),
/// with a hysteresis band of ±`band_degrees` around it: an edge within the band follows the feature
/// curves it continues (the default band catches edges at the threshold up to round-off, not edges
/// merely near it; manual, section PennerHardForest). Edges above the band are features; the edges within it form chains (edges
/// joined at their vertices), and a chain that touches an edge above the band is a feature whole,
/// while one that touches none is a feature when at least half its edges pass the plain test. So an
/// edge near the threshold, whose test round-off decides and a rotation of the input changes, takes
/// the decision of its neighbours (a hexagonal prism's sides, at exactly 60°, are features with its
/// caps under any rotation; manual, section PennerHardForest). Boundary edges are never features. Then
/// runs `clean_up_features()`.
/// \throws Input_error if `angle_degrees` is not in (0, 180].
template <typename P>
Feature_detection_counts detect_features(CGAL::Surface_mesh<P>& mesh, double angle_degrees = 60., double band_degrees = 1e-4)
{
  if (!(angle_degrees > 0. && angle_degrees <= 180.)) {
    std::ostringstream message;
    message << "feature angle must be in (0, 180] degrees, got " << angle_degrees;
    throw Input_error(message.str());
  }
  using FT = typename CGAL::Kernel_traits<P>::Kernel::FT;
  auto is_feature = edge_is_feature_map(mesh);
  // detect_sharp_edges only sets tags, and sets them on boundary edges too; it runs at the threshold
  // and at both ends of the band, on scratch maps for the ends
  auto sharp_at = [&](double degrees) {
    std::vector<char> sharp(mesh.num_edges(), 0);
    auto scratch = mesh.template add_property_map<SM_Edge_index, bool>("e:penner_sharp_scratch", false).first;
    for (SM_Edge_index e : mesh.edges()) put(scratch, e, false);
    CGAL::Polygon_mesh_processing::detect_sharp_edges(mesh, FT(degrees), scratch);
    for (SM_Edge_index e : mesh.edges()) sharp[std::size_t(e)] = get(scratch, e) && !mesh.is_border(e);
    mesh.remove_property_map(scratch);
    return sharp;
  };
  const std::vector<char> plain = sharp_at(angle_degrees);
  std::vector<char> feature = plain;
  if (band_degrees > 0.) {
    const std::vector<char> strong = sharp_at((std::min)(angle_degrees + band_degrees, 180.));
    const std::vector<char> candidate = angle_degrees - band_degrees > 0. ? sharp_at(angle_degrees - band_degrees)
                                                                          : std::vector<char>(mesh.num_edges(), 1);
    // chains of edges within the band, joined at their vertices (disjoint sets of the vertices)
    internal::Index_disjoint_sets chains(mesh.num_vertices());
    auto find = [&](std::size_t v) { return chains.find(v); };
    auto within = [&](SM_Edge_index e) { return candidate[std::size_t(e)] && !strong[std::size_t(e)] && !mesh.is_border(e); };
    for (SM_Edge_index e : mesh.edges())
      if (within(e)) chains.join(std::size_t(mesh.vertex(e, 0)), std::size_t(mesh.vertex(e, 1)));
    std::vector<char> touches_strong(mesh.num_vertices(), 0);
    std::vector<std::size_t> edges(mesh.num_vertices(), 0), passing(mesh.num_vertices(), 0);
    for (SM_Edge_index e : mesh.edges()) {
      if (strong[std::size_t(e)]) {
        touches_strong[find(std::size_t(mesh.vertex(e, 0)))] = 1;
        touches_strong[find(std::size_t(mesh.vertex(e, 1)))] = 1;
      }
      if (within(e)) {
        const std::size_t chain = find(std::size_t(mesh.vertex(e, 0)));
        ++edges[chain];
        passing[chain] += plain[std::size_t(e)] ? 1 : 0;
      }
    }
    for (SM_Edge_index e : mesh.edges()) {
      if (!within(e)) continue;
      const std::size_t chain = find(std::size_t(mesh.vertex(e, 0)));
      feature[std::size_t(e)] = touches_strong[chain] || 2 * passing[chain] >= edges[chain];
    }
  }
  Feature_detection_counts counts;
  for (SM_Edge_index e : mesh.edges()) put(is_feature, e, feature[std::size_t(e)] != 0);
  for (SM_Edge_index e : mesh.edges()) {
    if (mesh.is_border(e)) put(is_feature, e, false);
    else if (get(is_feature, e)) ++counts.detected;
  }
  counts.after_cleanup = clean_up_features(mesh);
  return counts;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_FEATURES_DETECT_FEATURES_H
