// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_COMPUTE_SEAMLESS_PARAMETERIZATION_H
#define CGAL_PENNER_PARAMETERIZATION_COMPUTE_SEAMLESS_PARAMETERIZATION_H

#include <CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h>
#include <CGAL/Penner_parameterization/layout/compute_seamless_layout.h>
#include <CGAL/Penner_parameterization/solver/solve_seamless_metric.h>
#include <CGAL/Penner_parameterization/validation/validate_parameterization.h>

#include <CGAL/Surface_mesh.h>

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
  /// the post-optimization of the map (`optimize_parameterization()` with the pipeline's budget)
  bool optimize = true;
  /// rounds of refinement where the optimized map stays above `quality_target`
  /// (`Feature_aligned_parameterization_options::refinement_rounds`); 0: none
  int refinement_rounds = 3;
  /// the p99 above which they run (`Feature_aligned_parameterization_options::quality_target`)
  double quality_target = 10.;
  /// where the map stays above it after the rounds: the run on the input with its faces refined
  /// (`Feature_aligned_parameterization_options::refine_input_where_distorted`)
  bool refine_input_where_distorted = true;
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
    invalid_map,   ///< a uv triangle is inverted or degenerate, or a uv is not finite (see `validation`)
    /// the map is valid but a seam or cone error is above the tolerance (see `validation`)
    above_tolerance
  };
  Status status = Status::solve_failed;
  std::size_t cones = 0;             ///< interior vertices with a target other than 2 pi
  Metric_result solve;
  Layout_report layout;
  Parameterization_validation validation;
  Uv_optimization_report optimization; ///< of the post-optimization, when it ran
  bool optimized = false;               ///< the optimized map was kept
  int refinement_rounds = 0;            ///< refinement rounds kept (their map passed the checks)
  bool input_refined = false;           ///< the map is that of the input with its faces refined
  bool ok() const { return status == Status::success; }
  /// whether `refined` holds a valid map: `ok()`, or valid with errors above the tolerance
  bool has_map() const { return status == Status::success || status == Status::above_tolerance; }
};

/// \ingroup PkgPennerParameterizationRef
/// Computes a seamless parameterization of a triangle mesh without feature constraints (closed or
/// with boundary, one or several components): `compute_feature_aligned_parameterization()` with the
/// features off. A smooth cross field gives the cones and loop holonomies, Newton's method in Penner
/// coordinates finds a metric with exactly those, and the metric is overlaid with `mesh` and laid out
/// in the plane.
///
/// On return `refined` is `mesh` refined by the crossings of its edges with the final intrinsic
/// Delaunay edges, with the uv of every corner in `halfedge_uv_map(refined)` (CGAL's convention: the
/// uv of `target(h)` in `face(h)`) and the maps to the input in `vertex_input_vertex_map()`,
/// `edge_input_edge_map()` and `face_input_face_map()` (a boundary face with two boundary edges is
/// split in three first, whose new vertex has an index past the input's). Where the optimized map
/// stays too distorted, the refinement rounds split faces further, with vertices inside input faces
/// (`refine_distorted_faces()`; `refinement_rounds`), and where it stays so after them, the map may
/// be that of the input with its faces refined inside themselves (`refine_input_where_distorted`).
/// Every uv triangle is
/// positively oriented, checked with exact predicates, when `ok()`.
/// \throws std::invalid_argument if `mesh` is not a triangle mesh.
template <typename P>
Seamless_parameterization_result
compute_seamless_parameterization(const CGAL::Surface_mesh<P>& mesh, CGAL::Surface_mesh<P>& refined,
                                  const Seamless_parameterization_options& options = Seamless_parameterization_options())
{
  Feature_aligned_parameterization_options<P> pipeline;
  pipeline.features.source = Feature_source::none;
  pipeline.curvature_alignment = options.curvature_alignment;
  pipeline.solve.feature_free_solve = options.newton;
  pipeline.layout = options.layout;
  pipeline.tolerance = options.tolerance;
  pipeline.optimize = options.optimize;
  pipeline.refinement_rounds = options.refinement_rounds;
  pipeline.quality_target = options.quality_target;
  pipeline.refine_input_where_distorted = options.refine_input_where_distorted;
  const Feature_aligned_parameterization_result<P> r = compute_feature_aligned_parameterization(mesh, refined, pipeline);
  using Status = typename Feature_aligned_parameterization_result<P>::Status;
  Seamless_parameterization_result result;
  result.cones = r.cones;
  result.solve = r.seamless_solve;
  result.layout = r.layout;
  result.validation = r.validation;
  result.optimization = r.optimization;
  result.optimized = r.optimized;
  result.refinement_rounds = r.refinement.rounds;
  result.input_refined = r.input_refinement.kept;
  result.status = r.status == Status::success      ? Seamless_parameterization_result::Status::success
                  : r.status == Status::invalid_map ? Seamless_parameterization_result::Status::invalid_map
                  : r.status == Status::above_tolerance ? Seamless_parameterization_result::Status::above_tolerance
                                                    : Seamless_parameterization_result::Status::solve_failed;
  if (r.status == Status::layout_failed) throw std::runtime_error("layout: " + r.message);
  return result;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_COMPUTE_SEAMLESS_PARAMETERIZATION_H
