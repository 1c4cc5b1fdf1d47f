// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_COMPUTE_SEAMLESS_PARAMETERIZATION_H
#define CGAL_PENNER_PARAMETERIZATION_COMPUTE_SEAMLESS_PARAMETERIZATION_H

#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/field/correct_infeasible_signature.h>
#include <CGAL/Penner_parameterization/field/salient_curvature_directions.h>
#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>
#include <CGAL/Penner_parameterization/layout/compute_seamless_layout.h>
#include <CGAL/Penner_parameterization/solver/compute_metric_targets.h>
#include <CGAL/Penner_parameterization/solver/solve_seamless_metric.h>
#include <CGAL/Penner_parameterization/validation/validate_parameterization.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/property_maps.h>

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationRef
/// options of `compute_seamless_parameterization()`.
struct Seamless_parameterization_options
{
  /// align the cross field softly with salient principal curvature directions
  bool curvature_alignment = true;
  Newton_options newton;
  Layout_options layout;
  /// the seam, cone and orientation checks of the result
  double tolerance = 1e-10;
};

/// \ingroup PkgPennerParameterizationRef
/// what `compute_seamless_parameterization()` did, stage by stage.
struct Seamless_parameterization_result
{
  enum class Status
  {
    success,       ///< the map passed every check
    solve_failed,  ///< the metric solve did not converge (see `solve`)
    invalid_map    ///< the map failed a check (see `validation`)
  };
  Status status = Status::solve_failed;
  std::size_t cones = 0;             ///< interior vertices with a target other than 2 pi
  Metric_result solve;
  Layout_report layout;
  Parameterization_validation validation;
  bool ok() const { return status == Status::success; }
};

/// \ingroup PkgPennerParameterizationRef
/// Computes a seamless parameterization of a triangle mesh without feature constraints (closed or
/// with boundary, one or several components): a smooth cross field gives the cones and loop
/// holonomies, Newton's method in Penner coordinates finds a metric with exactly those, and the
/// metric is overlaid with `mesh` and laid out in the plane.
///
/// On return `refined` is `mesh` refined by the crossings of its edges with the final intrinsic
/// Delaunay edges, with the uv of every corner in `halfedge_uv_map(refined)` (CGAL's convention: the
/// uv of `target(h)` in `face(h)`) and the maps to the input in `vertex_input_vertex_map()`,
/// `edge_input_edge_map()` and `face_input_face_map()`. Every uv triangle is positively oriented,
/// checked with exact predicates, when `ok()`.
/// \throws std::invalid_argument if `mesh` is not a valid triangle mesh (see `read_triangle_mesh()`).
template <typename P>
Seamless_parameterization_result
compute_seamless_parameterization(const CGAL::Surface_mesh<P>& mesh, CGAL::Surface_mesh<P>& refined,
                                  const Seamless_parameterization_options& options = Seamless_parameterization_options())
{
  using Mesh = CGAL::Surface_mesh<P>;
  Seamless_parameterization_result result;
  const CGAL::Static_boolean_property_map<typename Mesh::Edge_index, false> no_features;
  Cross_field_options field_options;
  if (options.curvature_alignment) field_options.soft_directions = salient_curvature_directions(mesh, no_features);
  Cross_field<P> field = compute_cross_field(mesh, no_features, field_options);
  Holonomy_signature signature = compute_holonomy_signature(mesh, no_features, field);
  const Signature_corrections corrections = correct_infeasible_signatures(mesh, no_features, field, signature);
  for (const Angle_target& a : signature.targets) result.cones += (!a.is_sector && a.quarter_turns != 4);

  Penner_triangulation triangulation(mesh);
  const Metric_targets targets = compute_metric_targets(triangulation, mesh, signature, &field, &corrections);
  result.solve = solve_seamless_metric(triangulation, targets, options.newton);
  if (!result.solve.ok()) return result;

  result.layout = compute_seamless_layout(mesh, triangulation, result.solve.lambda, refined, options.layout);
  Validation_options<P> validation_options;
  validation_options.target_cone_angles = refined_cone_targets(refined, triangulation, targets.vertex_angles);
  validation_options.tolerance = options.tolerance;
  result.validation = validate_parameterization(refined, halfedge_uv_map(refined), validation_options);
  result.status = result.validation.is_valid(options.tolerance) ? Seamless_parameterization_result::Status::success
                                                                 : Seamless_parameterization_result::Status::invalid_map;
  return result;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_COMPUTE_SEAMLESS_PARAMETERIZATION_H
