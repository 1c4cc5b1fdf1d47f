// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_VALIDATION_VALIDATE_PARAMETERIZATION_H
#define CGAL_PENNER_PARAMETERIZATION_VALIDATION_VALIDATE_PARAMETERIZATION_H

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/internal/compiled_library.h>
#include <CGAL/Penner_parameterization/layout/refined_mesh_property_maps.h>
#include <CGAL/Penner_parameterization/named_parameters.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationValidation
/// Options of `validate_parameterization()`. Every member is optional.
template <typename P>
struct Validation_options
{
  using Mesh = CGAL::Surface_mesh<P>;
  using Vertex_index = typename Mesh::Vertex_index;
  using Edge_index = typename Mesh::Edge_index;

  /// target angle sum of a vertex, in radians. When neither this nor `target_cone_angles` is set,
  /// the target is 2π at interior vertices and π at boundary vertices (a flat disk with a straight
  /// boundary; a corner of a square boundary therefore needs π/2 set explicitly).
  std::function<double(Vertex_index)> target_cone_angle;
  /// the same targets as a vector indexed by `std::size_t(v)`, of size `mesh.num_vertices()`.
  /// Set at most one of `target_cone_angle` and `target_cone_angles`.
  std::vector<double> target_cone_angles;
  /// edge -> `true` for the feature edges, whose uv image must be parallel to an axis. Empty: no
  /// feature edge. `feature_edge_predicate()` reads CGAL's `e:is_feature` property of a const mesh.
  std::function<bool(Edge_index)> is_feature_edge;
  /// edge -> `true` for the hard feature edges. When set (with `is_feature_edge`), the alignment is
  /// also measured per input edge: the refined edges of one input edge (the refined mesh's
  /// `e:penner_input_edge`) make one uv segment per side (its faces' `f:penner_input_face`), and its
  /// error is the larger angle of the two to the nearest axis. Hard edges must then meet the
  /// tolerance, soft ones are counted as met or misaligned (paper section 7.2).
  std::function<bool(Edge_index)> is_hard_edge;
  /// an error above this (radians for angles, uv units for lengths) counts as a violation
  double tolerance = 1e-10;
};

/// \ingroup PkgPennerParameterizationValidation
/// The result of `validate_parameterization()`: counts and maximum errors of the checks of a uv map.
/// Angles are in radians, lengths in uv units. Element indices are `std::size_t(descriptor)`, or
/// `no_element` when no element was checked.
struct Parameterization_validation
{
  static constexpr std::size_t no_element = std::size_t(-1);

  /// faces of the mesh (all triangles)
  std::size_t faces = 0;
  /// faces whose three uv points have orientation `CGAL::NEGATIVE` (exact predicate of `Epick`)
  std::size_t inverted = 0;
  /// faces whose three uv points are exactly collinear (`CGAL::ZERO`)
  std::size_t degenerate = 0;
  /// corners (halfedges of a face) whose uv has a non-finite coordinate. A face with such a corner
  /// is left out of every other check (orientation, angles, seams, cones, features).
  std::size_t non_finite_uv = 0;

  /// interior edges checked (both faces with finite uv); those that are not seams have error 0
  std::size_t interior_edges = 0;
  /// interior edges whose endpoints have different uv in their two faces
  std::size_t seam_edges = 0;
  /// max over interior edges of the distance of the rotation angle between the two uv images of
  /// the edge, `atan2(cross, dot)`, to the nearest multiple of π/2
  double max_seam_angle_error = 0.;
  /// max over interior edges of the difference of the lengths of the two uv images of the edge
  double max_seam_length_error = 0.;
  /// the edge of the largest angle error or, when that is 0, of the largest length error
  std::size_t max_seam_error_edge = no_element;
  /// seam edges whose angle error is above the tolerance
  std::size_t seam_rotation_violations = 0;
  /// seam edges whose length error is above the tolerance
  std::size_t seam_length_violations = 0;

  /// vertices checked (those with at least one face, all of whose faces have finite uv)
  std::size_t vertices = 0;
  /// max over vertices of |uv angle sum - target|; the uv angle sum adds the signed uv corner angles
  /// of the vertex's faces (one-sided at boundary vertices). A corner angle is in [0, π], negated
  /// in an inverted face (the sign is that of the exact orientation).
  double max_cone_error = 0.;
  /// the vertex where `max_cone_error` occurs
  std::size_t max_cone_error_vertex = no_element;
  /// vertices whose cone error is above the tolerance
  std::size_t cone_violations = 0;

  /// feature edges (as told by `Validation_options::is_feature_edge`)
  std::size_t feature_edges = 0;
  /// max over feature edges and their faces of the angle of the uv image of the edge to the nearest
  /// axis direction, in [0, π/4]
  double max_feature_alignment_error = 0.;
  /// the feature edge where `max_feature_alignment_error` occurs
  std::size_t max_feature_alignment_error_edge = no_element;
  /// feature edges whose alignment error is above the tolerance
  std::size_t misaligned_feature_edges = 0;

  /// per input feature edge (when `Validation_options::is_hard_edge` is set): its alignment error
  struct Feature_edge_alignment
  {
    std::size_t input_edge = no_element;
    bool hard = false;
    double error = 0.; ///< radians, in [0, pi/4]
  };
  std::vector<Feature_edge_alignment> feature_edge_alignments;
  /// whether the alignment was measured per input edge (then `is_valid()` asks it of the hard edges only)
  bool per_input_edge = false;
  std::size_t hard_feature_edges = 0;    ///< input hard feature edges
  double max_hard_alignment_error = 0.;  ///< max over them of the alignment error
  std::size_t soft_feature_edges = 0;    ///< input soft feature edges
  std::size_t soft_met = 0;              ///< soft edges aligned to the tolerance
  std::size_t soft_misaligned = 0;       ///< soft edges that are not
  double max_soft_alignment_error = 0.;  ///< max over the soft edges of the alignment error

  /// smallest signed uv corner angle: negative at the corners of an inverted face, 0 at a degenerate
  /// one; +infinity when no face was checked
  double min_uv_angle = std::numeric_limits<double>::infinity();

  /// the tolerance the violation counts were taken with
  double tolerance = 0.;
  /// `is_valid(tolerance)`
  bool valid = false;

  /// returns whether no face is inverted or degenerate, every uv is finite and the seam angle and
  /// length errors, the cone errors and the feature alignment errors are at most `tol`
  bool is_valid(double tol) const
  {
    return inverted == 0 && degenerate == 0 && non_finite_uv == 0 && max_seam_angle_error <= tol &&
           max_seam_length_error <= tol && max_cone_error <= tol &&
           (per_input_edge ? max_hard_alignment_error <= tol : max_feature_alignment_error <= tol);
  }
};

/// \ingroup PkgPennerParameterizationValidation
/// returns the feature flags of CGAL's `e:is_feature` edge property of `mesh` (the one
/// `get(CGAL::edge_is_feature, mesh)` creates), as a predicate for
/// `Validation_options::is_feature_edge`; an empty function when the mesh has no such property.
/// The predicate refers to the mesh's property, which must outlive it.
template <typename P>
std::function<bool(typename CGAL::Surface_mesh<P>::Edge_index)>
feature_edge_predicate(const CGAL::Surface_mesh<P>& mesh)
{
  using Edge_index = typename CGAL::Surface_mesh<P>::Edge_index;
  bool found = false;
  const auto map = internal::find_feature_property<Edge_index, bool>(mesh, Feature_property_names::feature, found);
  if (!found) return {};
  return [map](Edge_index e) { return bool(get(map, e)); };
}

namespace internal {

/// distance of an angle to the nearest multiple of π/2, in [0, π/4]
inline double distance_to_quarter_turn(double angle)
{
  const double quarter = CGAL_PI / 2;
  return std::abs(angle - quarter * std::round(angle / quarter));
}

/// signed angle from (ax, ay) to (bx, by) in [-π, π]; linear in the error near any angle (unlike
/// 1 - |cos|, which is quadratic near parallel vectors)
inline double signed_angle(double ax, double ay, double bx, double by)
{
  return std::atan2(ax * by - ay * bx, ax * bx + ay * by);
}

/// angle in [0, π] between (ax, ay) and (bx, by)
inline double unsigned_angle(double ax, double ay, double bx, double by)
{
  return std::atan2(std::abs(ax * by - ay * bx), ax * bx + ay * by);
}

/// the uv angle at corner `apex` of a face whose other corners are `to_next` and `to_prev`, with the
/// sign of the exact orientation `o` of the face: a rounded cross product could give -π instead of π
/// at the flat corner of a (nearly) degenerate face, a 2π error in a cone sum
template <class Point_2>
double signed_corner_angle(const Point_2& apex, const Point_2& to_next, const Point_2& to_prev, CGAL::Orientation o)
{
  const double angle = unsigned_angle(to_next.x() - apex.x(), to_next.y() - apex.y(), to_prev.x() - apex.x(),
                                      to_prev.y() - apex.y());
  return o == CGAL::NEGATIVE ? -angle : angle;
}

} // namespace internal

/// \ingroup PkgPennerParameterizationValidation
/// checks the uv map `uv` of a triangle mesh and returns the counts and the largest errors.
///
/// - **Orientation**: each face's uv triangle is classified with the exact `CGAL::orientation` of
///   `CGAL::Exact_predicates_inexact_constructions_kernel` as inverted (`NEGATIVE`) or degenerate
///   (`ZERO`).
/// - **Seams**: at each interior edge the uv image of the edge in one face must be that in the other
///   face rotated by a multiple of π/2 (a translation is free): the angle error is the distance of
///   `atan2(cross, dot)` of the two edge vectors to the nearest multiple of π/2, the length error the
///   difference of their lengths. An edge whose uv agrees on both sides has errors 0.
/// - **Cones**: at each vertex the sum of the signed uv corner angles of its faces is compared with
///   the target of `options` (2π inside and π on the boundary by default).
/// - **Features**: the uv image of each feature edge, in each of its faces, must be parallel to the
///   u or v axis.
/// - **Angles**: the smallest signed uv corner angle.
///
/// Angles are computed in double precision as `atan2(cross, dot)`. Boundary edges have no seam
/// check. Non-finite uv values are counted in `non_finite_uv`, not thrown: the faces that hold them
/// are left out of the other checks, and the result is not valid.
///
/// \tparam P the point type of the mesh
/// \tparam UVMap a model of `ReadablePropertyMap` with key `Surface_mesh<P>::Halfedge_index` and a
///         value with `x()` and `y()` convertible by `CGAL::to_double()` (typically `Epick::Point_2`);
///         the value of `h` is the uv of `target(h)` in `face(h)` (CGAL's convention for seam meshes)
/// \param mesh a triangle mesh, closed or with boundary
/// \param uv the uv coordinates of the corners; read on the halfedges of faces only
/// \param options targets, feature edges and tolerance
/// \throws std::invalid_argument when a face is not a triangle, or when `options` sets both kinds of
///         targets or a target vector of the wrong size
template <typename P, typename UVMap>
Parameterization_validation validate_parameterization(const CGAL::Surface_mesh<P>& mesh, UVMap uv,
                                                      const Validation_options<P>& options)
{
  using Mesh = CGAL::Surface_mesh<P>;
  using Halfedge_index = typename Mesh::Halfedge_index;
  using Point_2 = CGAL::Epick::Point_2;

  if (options.target_cone_angle && !options.target_cone_angles.empty())
    throw std::invalid_argument("validate_parameterization: set target_cone_angle or target_cone_angles, not both");
  if (!options.target_cone_angles.empty() && options.target_cone_angles.size() != mesh.num_vertices())
    throw std::invalid_argument("validate_parameterization: target_cone_angles has " +
                                std::to_string(options.target_cone_angles.size()) + " values for " +
                                std::to_string(mesh.num_vertices()) + " vertex indices");
  for (auto f : mesh.faces()) {
    const std::size_t degree = mesh.degree(f);
    if (degree != 3)
      throw std::invalid_argument("validate_parameterization: face " + std::to_string(std::size_t(f)) +
                                  " has " + std::to_string(degree) + " vertices, not 3");
  }

  Parameterization_validation result;
  result.tolerance = options.tolerance;
  const double tol = options.tolerance;

  // The uv of each corner, and whether each face has three finite corners.
  std::vector<Point_2> corner_uv(mesh.num_halfedges(), Point_2(0., 0.));
  std::vector<bool> face_ok(mesh.num_faces(), false);
  for (auto f : mesh.faces()) {
    bool finite = true;
    for (Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const auto& value = get(uv, h);
      const double x = CGAL::to_double(value.x()), y = CGAL::to_double(value.y());
      if (!std::isfinite(x) || !std::isfinite(y)) {
        ++result.non_finite_uv;
        finite = false;
      } else {
        corner_uv[std::size_t(h)] = Point_2(x, y);
      }
    }
    face_ok[std::size_t(f)] = finite;
  }
  auto uv_of = [&](Halfedge_index h) -> const Point_2& { return corner_uv[std::size_t(h)]; };

  // Orientation and signed corner angles; the angle of h is that at target(h) in face(h).
  std::vector<double> corner_angle(mesh.num_halfedges(), 0.);
  for (auto f : mesh.faces()) {
    ++result.faces;
    if (!face_ok[std::size_t(f)]) continue;
    const Halfedge_index h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    const CGAL::Orientation o = CGAL::orientation(uv_of(h0), uv_of(h1), uv_of(h2));
    if (o == CGAL::NEGATIVE) ++result.inverted;
    else if (o == CGAL::ZERO) ++result.degenerate;
    for (Halfedge_index h : {h0, h1, h2}) {
      const double angle = internal::signed_corner_angle(uv_of(h), uv_of(mesh.next(h)), uv_of(mesh.prev(h)), o);
      corner_angle[std::size_t(h)] = angle;
      result.min_uv_angle = (std::min)(result.min_uv_angle, angle);
    }
  }

  // Seams. In face(h) the edge runs from uv(prev(h)) to uv(h); in the opposite face, the same
  // oriented edge (source(h) -> target(h)) runs from uv(opposite) to uv(prev(opposite)).
  for (auto e : mesh.edges()) {
    if (mesh.is_border(e)) continue;
    const Halfedge_index h = mesh.halfedge(e), o = mesh.opposite(h);
    if (!face_ok[std::size_t(mesh.face(h))] || !face_ok[std::size_t(mesh.face(o))]) continue;
    ++result.interior_edges;
    const Point_2 &a0 = uv_of(mesh.prev(h)), &b0 = uv_of(h);
    const Point_2 &a1 = uv_of(o), &b1 = uv_of(mesh.prev(o));
    if (a0 == a1 && b0 == b1) continue; // not a seam: both errors are 0
    ++result.seam_edges;
    const double x0 = b0.x() - a0.x(), y0 = b0.y() - a0.y();
    const double x1 = b1.x() - a1.x(), y1 = b1.y() - a1.y();
    const double angle_error = internal::distance_to_quarter_turn(internal::signed_angle(x0, y0, x1, y1));
    const double length_error = std::abs(std::hypot(x0, y0) - std::hypot(x1, y1));
    if (angle_error > tol) ++result.seam_rotation_violations;
    if (length_error > tol) ++result.seam_length_violations;
    if (angle_error > result.max_seam_angle_error ||
        (result.max_seam_angle_error == 0. && length_error > result.max_seam_length_error))
      result.max_seam_error_edge = std::size_t(e);
    result.max_seam_angle_error = (std::max)(result.max_seam_angle_error, angle_error);
    result.max_seam_length_error = (std::max)(result.max_seam_length_error, length_error);
  }

  // Cones: the one-sided sum at boundary vertices, as the border halfedges have no face.
  for (auto v : mesh.vertices()) {
    if (mesh.halfedge(v) == Mesh::null_halfedge()) continue;
    double sum = 0.;
    bool ok = true;
    for (Halfedge_index h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      if (mesh.is_border(h)) continue;
      if (!face_ok[std::size_t(mesh.face(h))]) {
        ok = false;
        break;
      }
      sum += corner_angle[std::size_t(h)];
    }
    if (!ok) continue;
    ++result.vertices;
    double target;
    if (options.target_cone_angle) target = options.target_cone_angle(v);
    else if (!options.target_cone_angles.empty()) target = options.target_cone_angles[std::size_t(v)];
    else target = mesh.is_border(v) ? CGAL_PI : 2 * CGAL_PI;
    const double error = std::abs(sum - target);
    if (error > tol) ++result.cone_violations;
    if (error > result.max_cone_error || result.max_cone_error_vertex == Parameterization_validation::no_element) {
      result.max_cone_error = (std::max)(result.max_cone_error, error);
      result.max_cone_error_vertex = std::size_t(v);
    }
  }

  // Features: the direction of the edge's uv image in each of its faces.
  if (options.is_feature_edge) {
    for (auto e : mesh.edges()) {
      if (!options.is_feature_edge(e)) continue;
      ++result.feature_edges;
      double error = 0.;
      for (Halfedge_index h : {mesh.halfedge(e), mesh.opposite(mesh.halfedge(e))}) {
        if (mesh.is_border(h) || !face_ok[std::size_t(mesh.face(h))]) continue;
        const Point_2 &a = uv_of(mesh.prev(h)), &b = uv_of(h);
        error = (std::max)(error, internal::distance_to_quarter_turn(std::atan2(b.y() - a.y(), b.x() - a.x())));
      }
      if (error > tol) ++result.misaligned_feature_edges;
      if (error > result.max_feature_alignment_error ||
          result.max_feature_alignment_error_edge == Parameterization_validation::no_element) {
        result.max_feature_alignment_error = (std::max)(result.max_feature_alignment_error, error);
        result.max_feature_alignment_error_edge = std::size_t(e);
      }
    }
  }

  // Features per input edge: the end-to-end uv vector of each side, summed over its refined edges.
  bool found_edge = false, found_face = false;
  const auto input_edge = internal::find_refined_mesh_property<typename Mesh::Edge_index, std::size_t>(
    mesh, Refined_mesh_property_names::input_edge, found_edge);
  const auto input_face = internal::find_refined_mesh_property<typename Mesh::Face_index, std::size_t>(
    mesh, Refined_mesh_property_names::input_face, found_face);
  if (options.is_feature_edge && options.is_hard_edge && found_edge && found_face) {
    result.per_input_edge = true;
    struct Side_sum
    {
      double x = 0., y = 0.;
      bool hard = false;
      bool finite = true;
    };
    std::map<std::pair<std::size_t, std::size_t>, Side_sum> sides; // (input edge, input face)
    for (auto e : mesh.edges()) {
      if (!options.is_feature_edge(e)) continue;
      const std::size_t ie = get(input_edge, e);
      if (ie == Refined_mesh_property_names::no_index) continue;
      for (Halfedge_index h : {mesh.halfedge(e), mesh.opposite(mesh.halfedge(e))}) {
        if (mesh.is_border(h)) continue;
        Side_sum& side = sides[{ie, get(input_face, mesh.face(h))}];
        side.hard = options.is_hard_edge(e);
        if (!face_ok[std::size_t(mesh.face(h))]) side.finite = false;
        const Point_2 &a = uv_of(mesh.prev(h)), &b = uv_of(h);
        side.x += b.x() - a.x();
        side.y += b.y() - a.y();
      }
    }
    for (auto it = sides.begin(); it != sides.end();) {
      Parameterization_validation::Feature_edge_alignment edge;
      edge.input_edge = it->first.first;
      edge.hard = it->second.hard;
      for (; it != sides.end() && it->first.first == edge.input_edge; ++it)
        edge.error = (std::max)(edge.error, it->second.finite ? internal::distance_to_quarter_turn(std::atan2(it->second.y, it->second.x))
                                                              : std::numeric_limits<double>::infinity());
      if (edge.hard) {
        ++result.hard_feature_edges;
        result.max_hard_alignment_error = (std::max)(result.max_hard_alignment_error, edge.error);
      } else {
        ++result.soft_feature_edges;
        ++(edge.error <= tol ? result.soft_met : result.soft_misaligned);
        result.max_soft_alignment_error = (std::max)(result.max_soft_alignment_error, edge.error);
      }
      result.feature_edge_alignments.push_back(edge);
    }
  }

  result.valid = result.is_valid(tol);
  return result;
}

/// \ingroup PkgPennerParameterizationValidation
/// `validate_parameterization()` with named parameters, all optional:
/// - `Penner_parameterization::parameters::cone_angles(v)`: a `std::vector<double>` indexed by
///   `std::size_t(v)`, the target angle sum of every vertex (default: 2π inside, π on the boundary);
/// - `CGAL::parameters::edge_is_constrained_map(m)`: edge -> bool, the feature edges, whose uv images
///   must be parallel to an axis (default: none);
/// - `Penner_parameterization::parameters::hard_edge_map(m)`: edge -> bool, the hard feature edges,
///   which must meet the tolerance while soft ones are counted as met or misaligned (default: none;
///   needs `edge_is_constrained_map`);
/// - `CGAL::parameters::accuracy(tol)`: an error above this counts as a violation (default 1e-10);
/// - `Penner_parameterization::parameters::options(o)`: a `Validation_options<P>` the others change.
///
/// Example: `validate_parameterization(refined, halfedge_uv_map(refined), parameters::cone_angles(targets))`.
template <typename P, typename UVMap, typename NamedParameters = CGAL::parameters::Default_named_parameters,
          internal::enable_if_named_parameters<NamedParameters> = 0>
Parameterization_validation validate_parameterization(const CGAL::Surface_mesh<P>& mesh, UVMap uv,
                                                      const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  using Edge_index = typename CGAL::Surface_mesh<P>::Edge_index;
  namespace own = Penner_parameterization::parameters::internal_np;
  Validation_options<P> options = choose_parameter(get_parameter(np, own::options), Validation_options<P>());
  options.target_cone_angles = choose_parameter(get_parameter(np, own::cone_angles), options.target_cone_angles);
  if constexpr (!is_default_parameter<NamedParameters, CGAL::internal_np::edge_is_constrained_t>::value) {
    const auto features = get_parameter(np, CGAL::internal_np::edge_is_constrained);
    options.is_feature_edge = [features](Edge_index e) { return bool(get(features, e)); };
  }
  if constexpr (!is_default_parameter<NamedParameters, own::hard_edge_map_t>::value) {
    const auto hard = get_parameter(np, own::hard_edge_map);
    options.is_hard_edge = [hard](Edge_index e) { return bool(get(hard, e)); };
  }
  options.tolerance = choose_parameter(get_parameter(np, CGAL::internal_np::accuracy), options.tolerance);
  return validate_parameterization(mesh, uv, options);
}

#ifdef CGAL_PENNER_PARAMETERIZATION_COMPILED
// compiled in CGAL::Penner_parameterization_compiled (internal/compiled_library.h)
extern template Parameterization_validation validate_parameterization<internal::compiled::Point, internal::compiled::Uv_map>(
  const internal::compiled::Mesh&, internal::compiled::Uv_map, const Validation_options<internal::compiled::Point>&);
#endif

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_VALIDATION_VALIDATE_PARAMETERIZATION_H
