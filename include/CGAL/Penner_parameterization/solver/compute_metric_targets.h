// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_SOLVER_COMPUTE_METRIC_TARGETS_H
#define CGAL_PENNER_PARAMETERIZATION_SOLVER_COMPUTE_METRIC_TARGETS_H

#include <CGAL/Penner_parameterization/features/Feature_cut_mesh.h>
#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/field/correct_infeasible_signature.h>
#include <CGAL/Penner_parameterization/field/transfer_to_cut_mesh.h>
#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>
#include <CGAL/Penner_parameterization/intrinsic/homology_basis.h>
#include <CGAL/Penner_parameterization/solver/Metric_constraint_system.h>
#include <CGAL/Penner_parameterization/solver/Metric_targets.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

namespace internal {

/// the component of every face of `c`, faces joined across edges; returns the number of components
inline int face_components(const Halfedge_connectivity& c, std::vector<int>& component)
{
  component.assign(static_cast<std::size_t>(c.number_of_faces()), -1);
  int n = 0;
  for (int f0 = 0; f0 < c.number_of_faces(); ++f0) {
    if (component[f0] >= 0) continue;
    std::vector<int> stack{f0};
    component[f0] = n;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      const int h0 = c.face_halfedge(f);
      int h = h0;
      do {
        const int g = c.face(Halfedge_connectivity::opposite(h));
        if (component[g] < 0) {
          component[g] = n;
          stack.push_back(g);
        }
        h = c.next(h);
      } while (h != h0);
    }
    ++n;
  }
  return n;
}

// the source halfedge of a sheet-one (or closed) halfedge `h` of the initial connectivity: the one of
// its source edge that points to the same source vertex
template <class Point>
typename CGAL::Surface_mesh<Point>::Halfedge_index
source_halfedge(const Penner_triangulation& t, const CGAL::Surface_mesh<Point>& mesh, int h)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  const typename Mesh::Halfedge_index g = mesh.halfedge(typename Mesh::Edge_index(t.source_edge(h / 2)));
  const std::size_t v = std::size_t(t.source_vertex(t.connectivity().target(h)));
  return std::size_t(mesh.target(g)) == v ? g : mesh.opposite(g);
}

// the embedded edge lengths and corner angles of the source mesh on the initial connectivity, for the
// circumcentre dual lengths that make the homology basis short (manual, section PennerDualLoops)
template <class Point>
std::vector<double> source_dual_edge_lengths(const Penner_triangulation& t, const CGAL::Surface_mesh<Point>& mesh)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  const internal::Halfedge_connectivity& c = t.connectivity();
  std::vector<double> length(static_cast<std::size_t>(t.number_of_edges()));
  for (int e = 0; e < t.number_of_edges(); ++e) {
    const typename Mesh::Edge_index s(t.source_edge(e));
    length[e] = std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(mesh.vertex(s, 0)), mesh.point(mesh.vertex(s, 1)))));
  }
  std::vector<double> angle(static_cast<std::size_t>(t.number_of_halfedges()));
  for (int h = 0; h < t.number_of_halfedges(); ++h) {
    const double a = length[h / 2], b = length[c.next(h) / 2], d = length[c.prev(h) / 2];
    angle[h] = std::acos(std::max(-1., std::min(1., (b * b + d * d - a * a) / (2. * b * d))));
  }
  return dual_edge_lengths(c, length, angle);
}

} // namespace internal

namespace internal {

// The targets of `compute_metric_targets()` and `compute_feature_metric_targets()`. `avoided` flags the
// halfedges the component loops must not cross the symmetry line at (see
// `compute_feature_component_loops()`); with `component_angles_in_right_angles`, a component loop's
// component angle kappa^fc (half its raw value, eq. 12) is rounded to its multiple of pi/2, else the
// loop value itself is (the behaviour without features).
template <class Point>
Metric_targets metric_targets_on_triangulation(Penner_triangulation& t, const CGAL::Surface_mesh<Point>& mesh,
                                               const Holonomy_signature& signature, const Cross_field<Point>* field,
                                               const Signature_corrections* corrections,
                                               const std::vector<bool>& avoided,
                                               bool component_angles_in_right_angles)
{
  using C = internal::Halfedge_connectivity;
  const double quarter = CGAL_PI / 2;
  t.reset(t.initial_coordinates());
  const C initial = t.connectivity();

  Metric_targets targets;
  // vertex targets
  std::vector<int> target_of_vertex(mesh.num_vertices(), -1);
  for (std::size_t i = 0; i < signature.targets.size(); ++i) {
    int& slot = target_of_vertex.at(signature.targets[i].vertex);
    if (slot >= 0)
      throw std::invalid_argument("compute_metric_targets: vertex " + std::to_string(signature.targets[i].vertex) +
                                  " has several sectors; with feature lines use compute_feature_metric_targets()");
    slot = static_cast<int>(i);
  }
  targets.vertex_angles.resize(static_cast<std::size_t>(t.number_of_vertices()));
  for (int v = 0; v < t.number_of_vertices(); ++v) {
    const int k = target_of_vertex.at(static_cast<std::size_t>(t.source_vertex(v)));
    if (k < 0) throw std::invalid_argument("compute_metric_targets: vertex without a target in the signature");
    const double angle = signature.targets[k].quarter_turns * quarter;
    targets.vertex_angles[v] = t.is_symmetry_line_vertex(v) ? 2. * angle : angle;
  }

  // loops, and whether each joins boundary loops (they come last)
  const std::vector<double> weights = internal::source_dual_edge_lengths(t, mesh);
  std::vector<std::vector<int>> loops;
  std::vector<char> is_component;
  if (!t.is_double_cover()) {
    loops = compute_homology_basis(initial, weights).loops;
  } else {
    std::vector<int> sheet(static_cast<std::size_t>(t.number_of_faces()));
    for (int f = 0; f < t.number_of_faces(); ++f) sheet[f] = t.is_initial_first_sheet_face(f) ? 0 : 1;
    loops = compute_sheet_homology_basis(initial, t.reflection_map(), sheet, weights).loops;
    is_component.assign(loops.size(), 0);
    const Feature_component_loops features =
      compute_feature_component_loops(initial, t.reflection_map(), sheet, avoided, weights);
    if (features.status != Feature_component_loops::Status::success)
      throw std::invalid_argument(std::string("compute_metric_targets: ") + to_string(features.status));
    loops.insert(loops.end(), features.loops.begin(), features.loops.end());
    is_component.resize(loops.size(), 1);
  }

  // loops on cone-free tori are dropped: their holonomy rows are not independent of the flat
  // vertex rows in a way Newton could use (appendix C), and the torus stays flat without them
  is_component.resize(loops.size(), 0);
  if (corrections && !corrections->cone_free_torus_faces.empty()) {
    std::vector<int> component;
    const int n = face_components(initial, component);
    std::vector<char> torus(static_cast<std::size_t>(n), 0);
    // face f of the source is face f of the triangulation (sheet one on a double cover)
    for (std::size_t f : corrections->cone_free_torus_faces) torus[component.at(f)] = 1;
    std::vector<std::vector<int>> kept;
    std::vector<char> kept_is_component;
    for (std::size_t l = 0; l < loops.size(); ++l) {
      if (torus[component[initial.face(loops[l].front())]]) {
        ++targets.dropped_torus_loops;
      } else {
        kept.push_back(std::move(loops[l]));
        kept_is_component.push_back(is_component[l]);
      }
    }
    loops.swap(kept);
    is_component.swap(kept_is_component);
  }
  for (char c : is_component) targets.component_loops += c ? 1 : 0;
  targets.loops = loops;

  // input holonomy: the loops evaluated in Del(M0, lambda_input), which is the embedded metric
  Metric_targets probe;
  probe.vertex_angles.assign(static_cast<std::size_t>(t.number_of_vertices()), 0.);
  probe.loops = loops;
  probe.loop_holonomies.assign(loops.size(), 0.);
  Metric_constraint_system system(t, probe);
  Eigen::VectorXd values;
  system.evaluate(t.initial_coordinates(), values);
  t.reset(t.initial_coordinates());

  targets.loop_holonomies.resize(loops.size());
  for (std::size_t l = 0; l < loops.size(); ++l) {
    double raw = values[system.number_of_vertex_rows() + static_cast<Eigen::Index>(l)];
    if (field) {
      // the field's rotation when the loop enters face(h) from face(opposite(h))
      for (int h : loops[l]) {
        if (t.is_double_cover() && t.is_symmetry_line_edge(h / 2)) continue; // aligned on both sides
        if (!t.is_double_cover() || t.halfedge_type(h) == 1) {
          raw -= field->rotation_across(mesh, mesh.opposite(internal::source_halfedge(t, mesh, h)));
        } else {
          // the mirror sheet carries the mirrored field: orientation reversal negates rotations
          const int y = t.reflection(h);
          raw += field->rotation_across(mesh, mesh.opposite(internal::source_halfedge(t, mesh, y)));
        }
      }
    }
    // A component loop runs along a path of M^c and back along its mirror: its value is twice the
    // component angle, the angle between two curves the field is aligned with, a multiple of pi/2.
    const bool halve = component_angles_in_right_angles && is_component[l];
    const double rounded = halve ? 2 * (std::round(raw / 2 / quarter) * quarter) : std::round(raw / quarter) * quarter;
    if (field) targets.max_loop_rounding_error = (std::max)(targets.max_loop_rounding_error, std::abs(raw - rounded));
    targets.loop_holonomies[l] = rounded;
    if (is_component[l]) targets.component_angles.push_back(rounded / 2);
  }
  return targets;
}

} // namespace internal


/// \ingroup PkgPennerParameterizationSolver
/// builds the angle targets of the seamless metric problem on `t` (built from `mesh`) for the
/// holonomy signature `signature` of a mesh without features:
/// - vertex targets from the signature (an interior vertex's cone angle; on a double cover a boundary
///   vertex, whose single sector is bounded by the boundary, gets twice its sector angle because its
///   row sums both sheets);
/// - loops: a homology basis (2g loops per closed component), or on a double cover the 2g sheet loops
///   of each component and the loops joining its boundary loops (paper eq. 12), built on the initial
///   connectivity with the circumcentre dual lengths of the input;
/// - loop targets kappa = holonomy of the input metric - rotation of `field` along the loop (section 6),
///   rounded to their multiple of pi/2 (the rounding error is reported); without a field (prescribed
///   cones), the multiple of pi/2 nearest to the input holonomy;
/// - the loops of every cone-free torus of `corrections` are dropped (paper appendix C).
///
/// A symmetry-line crossing adds no field rotation: the field is aligned with the boundary edge on
/// both sides. Where it is not (a face with two boundary edges, against the precondition of
/// `compute_cross_field()`), the raw loop targets are off their multiples of pi/2, which
/// `Metric_targets::max_loop_rounding_error` shows.
///
/// \pre every vertex of `mesh` has exactly one target in `signature` (no features).
/// \throws std::invalid_argument when the signature does not fit the mesh, or the loops cannot be built.
template <class Point>
Metric_targets compute_metric_targets(Penner_triangulation& t, const CGAL::Surface_mesh<Point>& mesh,
                                      const Holonomy_signature& signature,
                                      const Cross_field<Point>* field = nullptr,
                                      const Signature_corrections* corrections = nullptr)
{
  return internal::metric_targets_on_triangulation(t, mesh, signature, field, corrections, std::vector<bool>(), false);
}

/// \ingroup PkgPennerParameterizationSolver
/// builds the angle targets of the feature-aligned problem (paper eqs. 11, 12) on `t`, the symmetric
/// double cover of the feature-cut mesh `cut` of `mesh` (`Penner_triangulation(cut.mesh)`), from the
/// cross field `field` and the holonomy signature `signature` of `mesh` (with features):
/// - the field and the signature are carried over to the cut mesh
///   (`transfer_cross_field_to_cut_mesh()`, `transfer_holonomy_signature_to_cut_mesh()`): every sector
///   is a boundary vertex of the cut mesh, a symmetry-line vertex of `t` whose target is twice the
///   sector angle; interior vertices keep their cone angles;
/// - loops: the 2g homology loops of every component of the cut mesh (on its sheet), then the
///   N_b - 1 loops joining its N_b boundary loops, which cross the symmetry line at a hard feature edge
///   or a mesh boundary edge (soft feature edges are avoided: manual, section PennerDualLoops);
/// - a homology loop's target kappa is the input holonomy minus the field rotation along it, rounded
///   to its multiple of pi/2; a component loop runs along a path of the cut mesh and back along its
///   mirror, so its value is twice the component angle kappa^fc of eq. (5), which is rounded to its
///   multiple of pi/2 (`Metric_targets::component_angles`), and its target is 2 kappa^fc;
/// - the loops of every cone-free torus of `corrections` are dropped (paper appendix C).
///
/// The raw loop values are multiples of pi/2 (pi for component loops) up to round-off when the field is
/// aligned with every cut edge, which the refinement of the features stage ensures (one cut edge per
/// face). `Metric_targets::max_loop_rounding_error` is the largest distance of a raw value to its
/// target; above `max_loop_rounding_error` the construction fails.
///
/// \pre `cut` is `build_feature_cut_mesh(mesh)` and `t` was built from `cut.mesh`.
/// \throws std::invalid_argument when the field, the signature or `t` do not fit, or the loops cannot
///         be built; std::runtime_error when a loop value is farther than `max_loop_rounding_error`
///         from its multiple of pi/2.
template <class Point>
Metric_targets compute_feature_metric_targets(Penner_triangulation& t, const Feature_cut_mesh<Point>& cut,
                                              const CGAL::Surface_mesh<Point>& mesh,
                                              const Holonomy_signature& signature, const Cross_field<Point>& field,
                                              const Signature_corrections* corrections = nullptr,
                                              double max_loop_rounding_error = 1e-8)
{
  const std::size_t cover_faces = t.is_double_cover() ? 2 * cut.mesh.num_faces() : cut.mesh.num_faces();
  if (std::size_t(t.number_of_faces()) != cover_faces || std::size_t(t.number_of_vertices()) < cut.mesh.num_vertices())
    throw std::invalid_argument("compute_feature_metric_targets: the triangulation is not built from the cut mesh");
  const Cross_field<Point> cut_field = transfer_cross_field_to_cut_mesh(mesh, field, cut);
  const Holonomy_signature cut_signature = transfer_holonomy_signature_to_cut_mesh(mesh, signature, cut);

  // Soft feature edges are avoided as crossings of the component loops: their alignment is relaxed.
  std::vector<bool> avoided;
  bool has_features = false, has_hard = false;
  const auto is_feature = internal::find_feature_property<SM_Edge_index, bool>(mesh, Feature_property_names::feature, has_features);
  const auto is_hard = internal::find_feature_property<SM_Edge_index, bool>(mesh, Feature_property_names::hard, has_hard);
  if (t.is_double_cover() && has_features) {
    const auto edge_ancestor = cut.edge_ancestor_map();
    avoided.assign(std::size_t(t.number_of_halfedges()), false);
    for (int h = 0; h < t.number_of_halfedges(); ++h) {
      if (!t.is_symmetry_line_edge(h / 2)) continue;
      const SM_Edge_index e = get(edge_ancestor, SM_Edge_index(std::size_t(t.source_edge(h / 2))));
      avoided[std::size_t(h)] = get(is_feature, e) && !(has_hard && get(is_hard, e));
    }
  }
  Metric_targets targets =
    internal::metric_targets_on_triangulation(t, cut.mesh, cut_signature, &cut_field, corrections, avoided, true);
  if (!(targets.max_loop_rounding_error <= max_loop_rounding_error))
    throw std::runtime_error("compute_feature_metric_targets: a loop value is " +
                             std::to_string(targets.max_loop_rounding_error) +
                             " away from its multiple of pi/2 (the field is not aligned with every cut edge)");
  return targets;
}

/// \ingroup PkgPennerParameterizationSolver
/// checks Gauss-Bonnet for the vertex targets of `targets` on `t`, per connected component of its
/// initial connectivity: sum over the vertices of (2 pi - target) = 2 pi chi, with chi = V - E + F of
/// the component (on a double cover, the double of the cut mesh). Exact, in quarter turns; a target
/// that is not a multiple of pi/2 (to 1e-9) counts as a violation.
inline Gauss_bonnet_check check_gauss_bonnet(const Penner_triangulation& t, const Metric_targets& targets)
{
  using C = internal::Halfedge_connectivity;
  Gauss_bonnet_check check;
  if (targets.vertex_angles.size() != std::size_t(t.number_of_vertices())) {
    check.violations = 1;
    return check;
  }
  const C& c = t.initial_connectivity();
  const int nf = c.number_of_faces();
  std::vector<int> component;
  const int n = internal::face_components(c, component);
  // 4 chi - sum (4 - q) per component, in quarter turns
  std::vector<long> balance(std::size_t(n), 0);
  std::vector<int> vertex_component(std::size_t(t.number_of_vertices()), -1);
  bool off_grid = false;
  for (int f = 0; f < nf; ++f) balance[component[f]] += 4;
  for (int h = 0; h < c.number_of_halfedges(); ++h) {
    if (h % 2 == 0) balance[component[c.face(h)]] -= 4;
    vertex_component[c.target(h)] = component[c.face(h)];
  }
  for (int v = 0; v < t.number_of_vertices(); ++v) {
    if (vertex_component[v] < 0) continue;
    const double q = targets.vertex_angles[v] / (CGAL_PI / 2);
    const long k = std::lround(q);
    if (std::abs(q - double(k)) > 1e-9) off_grid = true;
    balance[vertex_component[v]] += k; // 4 chi - sum (4 - q) = 4 F - 4 E + sum q
  }
  check.components = std::size_t(n);
  for (long b : balance) {
    if (b != 0) ++check.violations;
    check.max_error_quarter_turns = (std::max)(check.max_error_quarter_turns, std::abs(b));
  }
  if (off_grid && check.violations == 0) check.violations = 1;
  return check;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_SOLVER_COMPUTE_METRIC_TARGETS_H
