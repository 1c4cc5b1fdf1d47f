// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_SOLVER_METRIC_TARGETS_H
#define CGAL_PENNER_PARAMETERIZATION_SOLVER_METRIC_TARGETS_H

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationSolver
/// The angle targets of the seamless metric problem F(lambda) = C alpha(Del(M0, lambda)) - Theta (paper
/// eq. 9) on a `Penner_triangulation`.
///
/// Vertex targets are given for every vertex of the triangulation; the solver keeps one row per
/// independent vertex (a vertex and its mirror once, Gauss-Bonnet drops one per component).
/// Loops are given on the *initial* connectivity of the triangulation (the one `reset()` returns to)
/// and must already be independent: the solver uses every one of them.
struct Metric_targets
{
  /// per vertex of the triangulation: the target angle sum in radians. On a double cover a
  /// symmetry-line vertex sums the corners of both sheets, so its target is twice the sector angle.
  std::vector<double> vertex_angles;
  /// per loop: its entry halfedges on the initial connectivity (see `Dual_loop_set`)
  std::vector<std::vector<int>> loops;
  /// per loop: the target holonomy kappa (paper eq. 2, 9)
  std::vector<double> loop_holonomies;

  /// diagnostics of the construction (`compute_metric_targets()`): the largest distance of a raw loop
  /// target (input holonomy minus field rotation) to its multiple of pi/2, which is round-off when
  /// the field and the loops agree
  double max_loop_rounding_error = 0.;
  /// loops left out because they lie on a cone-free torus (paper appendix C)
  std::size_t dropped_torus_loops = 0;
  /// the loops are the homology loops of the sheet (or of the closed surface) first, then the
  /// `component_loops` loops joining boundary loops of the cut mesh across the symmetry line (eq. 12)
  std::size_t component_loops = 0;
  /// per component loop (in loop order): the component angle kappa^fc of eq. (5), the angle between
  /// the two feature (or boundary) curves it joins; its loop target is twice that
  std::vector<double> component_angles;
};

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_SOLVER_METRIC_TARGETS_H
