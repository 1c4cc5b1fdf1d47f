// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FIELD_COMPONENT_TARGET_DECISIONS_H
#define CGAL_PENNER_PARAMETERIZATION_FIELD_COMPONENT_TARGET_DECISIONS_H

#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/field/drop_features_of_unresolved_targets.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationField
/// What the field stage decided for one connected component of the mesh (manual, section
/// PennerComponentDecisions). A target below its minimum (a vertex whose angle sum rounds below π, a
/// sector below π/4: the tips and slivers of small and low-poly parts) is either raised by a quarter
/// turn moved from a neighbouring target (cones moved), or merged with its neighbour by taking a
/// feature edge out of the feature set (the part mapped without that edge's alignment); only a target
/// that neither reaches stops the run, and the message then names the component.
struct Component_target_decision
{
  std::size_t faces = 0;                 ///< faces of the feature mesh in the component
  std::size_t cones = 0;                 ///< interior vertices with a target other than 2π
  std::size_t below_minimum = 0;         ///< targets below their minimum as the field gave them
  std::size_t raised = 0;                ///< of these, raised to their minimum by moved quarter turns
  std::size_t unresolved = 0;            ///< targets left below their minimum
  std::size_t first_unresolved = std::size_t(-1); ///< the first of them, an index in the signature's targets
  std::size_t dropped_feature_edges = 0; ///< feature edges taken out of the feature set in the component
  std::string decision;                  ///< the above as a sentence
};

/// \ingroup PkgPennerParameterizationField
/// the decision of the field stage per connected component of `feature_mesh` (in the order of
/// `CGAL::Polygon_mesh_processing::connected_components()`, which is the input's: the feature mesh
/// keeps the input's faces first), from the final `signature` and the `dropped` feature edges.
template <typename P>
std::vector<Component_target_decision> component_target_decisions(const CGAL::Surface_mesh<P>& feature_mesh,
                                                                   const Holonomy_signature& signature,
                                                                   const std::vector<Dropped_feature_edge>& dropped)
{
  using Mesh = CGAL::Surface_mesh<P>;
  auto component_of = get(CGAL::dynamic_face_property_t<std::size_t>(), feature_mesh);
  const std::size_t n = CGAL::Polygon_mesh_processing::connected_components(feature_mesh, component_of);
  std::vector<Component_target_decision> decisions(n);
  for (auto f : feature_mesh.faces()) ++decisions[get(component_of, f)].faces;
  // n for a vertex without a face (none has a target)
  auto component_of_vertex = [&](std::size_t index) {
    const typename Mesh::Vertex_index v(static_cast<typename Mesh::size_type>(index));
    const auto h = feature_mesh.halfedge(v);
    if (h == Mesh::null_halfedge()) return n;
    return get(component_of, feature_mesh.face(feature_mesh.is_border(h) ? feature_mesh.opposite(h) : h));
  };
  for (std::size_t i = 0; i < signature.targets.size(); ++i) {
    const Angle_target& t = signature.targets[i];
    const std::size_t c = component_of_vertex(t.vertex);
    if (c == n) continue;
    Component_target_decision& d = decisions[c];
    const int minimum = Holonomy_signature::minimum_quarter_turns(t);
    const bool below = t.field_quarter_turns < minimum;
    d.cones += !t.is_sector && t.quarter_turns != 4;
    d.below_minimum += below;
    d.raised += below && t.quarter_turns >= minimum;
    if (t.quarter_turns < minimum && d.unresolved++ == 0) d.first_unresolved = i;
  }
  for (const Dropped_feature_edge& e : dropped)
    if (component_of_vertex(e.vertex) < n) ++decisions[component_of_vertex(e.vertex)].dropped_feature_edges;
  for (Component_target_decision& d : decisions) {
    auto append = [&](const std::string& part) { d.decision += (d.decision.empty() ? "" : "; ") + part; };
    if (d.raised > 0)
      append(std::to_string(d.raised) + " target(s) below their minimum raised by quarter turns moved from neighbouring targets");
    if (d.dropped_feature_edges > 0)
      append(std::to_string(d.dropped_feature_edges) + " feature edge(s) dropped, mapped without their alignment");
    if (d.unresolved > 0) append("refused: " + std::to_string(d.unresolved) + " target(s) stay below their minimum");
    if (d.decision.empty()) append("the field's targets as they are");
  }
  return decisions;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_FIELD_COMPONENT_TARGET_DECISIONS_H
