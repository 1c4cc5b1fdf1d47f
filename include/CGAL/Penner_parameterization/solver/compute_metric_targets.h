// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_SOLVER_COMPUTE_METRIC_TARGETS_H
#define CGAL_PENNER_PARAMETERIZATION_SOLVER_COMPUTE_METRIC_TARGETS_H

#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/field/correct_infeasible_signature.h>
#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>
#include <CGAL/Penner_parameterization/intrinsic/homology_basis.h>
#include <CGAL/Penner_parameterization/solver/Metric_constraint_system.h>
#include <CGAL/Penner_parameterization/solver/Metric_targets.h>

#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

namespace internal {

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
// circumcentre dual lengths that make the homology basis short (notes 4)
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

/// \ingroup PkgPennerParameterizationSolver
/// builds the angle targets of the seamless metric problem on `t` (built from `mesh`) for the
/// holonomy signature `signature` of a mesh without features:
/// - vertex targets from the signature (an interior vertex's cone angle; on a double cover a boundary
///   vertex, whose single sector is bounded by the boundary, gets twice its sector angle because its
///   row sums both sheets);
/// - loops: a homology basis (2g loops per closed component), or on a double cover the 2g sheet loops
///   of each component and the loops joining its boundary loops (paper eq. 12), built on the initial
///   connectivity with the circumcentre dual lengths of the input;
/// - loop targets kappa = holonomy of the input metric - rotation of `field` along the loop (notes 4),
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
                                  " has several sectors; feature lines are not supported by this solver");
    slot = static_cast<int>(i);
  }
  targets.vertex_angles.resize(static_cast<std::size_t>(t.number_of_vertices()));
  for (int v = 0; v < t.number_of_vertices(); ++v) {
    const int k = target_of_vertex.at(static_cast<std::size_t>(t.source_vertex(v)));
    if (k < 0) throw std::invalid_argument("compute_metric_targets: vertex without a target in the signature");
    const double angle = signature.targets[k].quarter_turns * quarter;
    targets.vertex_angles[v] = t.is_symmetry_line_vertex(v) ? 2. * angle : angle;
  }

  // loops
  const std::vector<double> weights = internal::source_dual_edge_lengths(t, mesh);
  std::vector<std::vector<int>> loops;
  if (!t.is_double_cover()) {
    loops = compute_homology_basis(initial, weights).loops;
  } else {
    std::vector<int> sheet(static_cast<std::size_t>(t.number_of_faces()));
    for (int f = 0; f < t.number_of_faces(); ++f) sheet[f] = t.is_initial_first_sheet_face(f) ? 0 : 1;
    loops = compute_sheet_homology_basis(initial, t.reflection_map(), sheet, weights).loops;
    const Feature_component_loops features =
      compute_feature_component_loops(initial, t.reflection_map(), sheet, std::vector<bool>(), weights);
    if (features.status != Feature_component_loops::Status::success)
      throw std::invalid_argument(std::string("compute_metric_targets: ") + to_string(features.status));
    loops.insert(loops.end(), features.loops.begin(), features.loops.end());
  }

  // loops on cone-free tori are dropped: their holonomy rows are not independent of the flat
  // vertex rows in a way Newton could use (appendix C), and the torus stays flat without them
  if (corrections && !corrections->cone_free_torus_faces.empty()) {
    std::vector<int> component(static_cast<std::size_t>(t.number_of_faces()), -1);
    int n = 0;
    for (int f0 = 0; f0 < t.number_of_faces(); ++f0) {
      if (component[f0] >= 0) continue;
      std::vector<int> stack{f0};
      component[f0] = n;
      while (!stack.empty()) {
        const int f = stack.back();
        stack.pop_back();
        const int h0 = initial.face_halfedge(f);
        int h = h0;
        do {
          const int g = initial.face(C::opposite(h));
          if (component[g] < 0) { component[g] = n; stack.push_back(g); }
          h = initial.next(h);
        } while (h != h0);
      }
      ++n;
    }
    std::vector<char> torus(static_cast<std::size_t>(n), 0);
    // face f of the source is face f of the triangulation (sheet one on a double cover)
    for (std::size_t f : corrections->cone_free_torus_faces) torus[component.at(f)] = 1;
    std::vector<std::vector<int>> kept;
    for (std::vector<int>& loop : loops) {
      if (torus[component[initial.face(loop.front())]]) ++targets.dropped_torus_loops;
      else kept.push_back(std::move(loop));
    }
    loops.swap(kept);
  }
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
    const double rounded = std::round(raw / quarter) * quarter;
    if (field) targets.max_loop_rounding_error = (std::max)(targets.max_loop_rounding_error, std::abs(raw - rounded));
    targets.loop_holonomies[l] = rounded;
  }
  return targets;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_SOLVER_COMPUTE_METRIC_TARGETS_H
