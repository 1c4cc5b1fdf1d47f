// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FIELD_COMPUTE_CROSS_FIELD_H
#define CGAL_PENNER_PARAMETERIZATION_FIELD_COMPUTE_CROSS_FIELD_H

#include <CGAL/Penner_parameterization/internal/field/face_frames.h>
#include <CGAL/Penner_parameterization/named_parameters.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationField
/// A soft alignment target: the field in `face` should contain the direction at `angle` (radians,
/// counter-clockwise from the face's reference halfedge), with the given `weight`.
struct Soft_direction
{
  std::size_t face = 0;
  double angle = 0.;
  double weight = 0.;
};

/// \ingroup PkgPennerParameterizationField
/// Options of `compute_cross_field()`.
struct Cross_field_options
{
  /// directions the field should follow softly (e.g. salient principal curvature directions)
  std::vector<Soft_direction> soft_directions;
  /// inverse-iteration steps for components with neither a feature nor a soft direction
  int eigen_iterations = 30;
};

/// \ingroup PkgPennerParameterizationField
/// A cross field on a triangle mesh, one cross per face, with its integer period jumps.
///
/// A face's cross is the set of directions `theta[f] + k π/2`, measured counter-clockwise from the
/// face's reference halfedge in the input metric. The period jump of an interior edge `e` (with
/// `h = halfedge(e)`, from `face(h)` to `face(opposite(h))`) is the integer p for which the rotation
/// `rotation[e] = theta[g] − (theta[f] + transport[e]) + p π/2` is the smallest, where
/// `transport[e]` is the Levi-Civita transport of frame angles from f to g.
template <class Point>
struct Cross_field
{
  using Halfedge_index = typename CGAL::Surface_mesh<Point>::Halfedge_index;

  std::vector<Halfedge_index> reference;  ///< per face: the reference halfedge (in the face)
  std::vector<double> theta;              ///< per face: field angle from the reference
  std::vector<char> constrained;          ///< per face: aligned with a feature or boundary edge
  std::vector<double> transport;          ///< per edge: frame transport from face(h) to face(opp h)
  std::vector<int> period_jump;           ///< per edge; 0 on feature and boundary edges
  std::vector<double> rotation;           ///< per edge ω; 0 on feature and boundary edges
  std::vector<double> corner_angle;       ///< per halfedge: input corner angle at target(h) in face(h)
  std::size_t unanchored_components = 0;  ///< free-face components solved as an eigenproblem
  double smoothness_energy = 0.;          ///< Σ w_e |z_g − e^{4i transport} z_f|² of the result

  /// rotation of the field when crossing `edge(h)` from `face(h)` to `face(opposite(h))`
  double rotation_across(const CGAL::Surface_mesh<Point>& mesh, Halfedge_index h) const
  {
    const std::size_t e = std::size_t(mesh.edge(h));
    return internal::is_canonical_halfedge(mesh, h) ? rotation[e] : -rotation[e];
  }
};

namespace internal {

template <class Point, class EdgeIsFeatureMap>
bool is_cut_edge(const CGAL::Surface_mesh<Point>& mesh, EdgeIsFeatureMap is_feature,
                 typename CGAL::Surface_mesh<Point>::Edge_index e)
{
  return mesh.is_border(e) || get(is_feature, e);
}

/// the frame reference of face `f`: its feature or boundary edge if it has one, else `halfedge(f)`
template <class Point, class EdgeIsFeatureMap>
typename CGAL::Surface_mesh<Point>::Halfedge_index
face_reference_halfedge(const CGAL::Surface_mesh<Point>& mesh, EdgeIsFeatureMap is_feature,
                        typename CGAL::Surface_mesh<Point>::Face_index f)
{
  for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
    if (is_cut_edge(mesh, is_feature, mesh.edge(h))) return h;
  return mesh.halfedge(f);
}

} // namespace internal

/// \ingroup PkgPennerParameterizationField
/// sets up the frames of a cross field without solving for it: reference halfedges (a face's feature
/// or boundary edge if it has one), constrained flags, corner angles and the Levi-Civita transport of
/// frame angles across every interior edge; θ, period jumps and rotations are zero.
template <class Point, class EdgeIsFeatureMap>
Cross_field<Point> compute_field_frames(const CGAL::Surface_mesh<Point>& mesh, EdgeIsFeatureMap is_feature)
{
  using Halfedge_index = typename CGAL::Surface_mesh<Point>::Halfedge_index;
  Cross_field<Point> field;
  const std::size_t nf = mesh.num_faces(), ne = mesh.num_edges();
  field.corner_angle = internal::corner_angles_at_target(mesh);
  field.reference.assign(nf, Halfedge_index());
  field.theta.assign(nf, 0.);
  field.constrained.assign(nf, 0);
  field.transport.assign(ne, 0.);
  field.period_jump.assign(ne, 0);
  field.rotation.assign(ne, 0.);
  for (auto f : mesh.faces()) {
    const Halfedge_index reference = internal::face_reference_halfedge(mesh, is_feature, f);
    field.reference[std::size_t(f)] = reference;
    field.constrained[std::size_t(f)] = internal::is_cut_edge(mesh, is_feature, mesh.edge(reference));
  }
  // Transport across each interior edge: the shared edge has angle a_f in f's frame (direction of h)
  // and a_g + π in g's frame (opp h points the other way); a vector keeps its angle to the edge.
  for (auto e : mesh.edges()) {
    if (mesh.is_border(e)) continue;
    const Halfedge_index h = mesh.halfedge(e), o = mesh.opposite(h);
    const double a_f = internal::direction_in_face(mesh, field.corner_angle, field.reference[std::size_t(mesh.face(h))], h);
    const double a_g = internal::direction_in_face(mesh, field.corner_angle, field.reference[std::size_t(mesh.face(o))], o) + CGAL_PI;
    field.transport[std::size_t(e)] = internal::wrap_angle(a_g - a_f);
  }
  return field;
}

/// \ingroup PkgPennerParameterizationField
/// computes a smooth cross field on `mesh` that is aligned with every feature edge and every
/// boundary edge on the faces next to them (those faces take that edge as reference and θ = 0),
/// and that softly follows `options.soft_directions` elsewhere.
///
/// The smoothness energy is the Bommes et al. (2009) energy Σ_e w_e (θ_g − θ_f − κ_e − p_e π/2)²,
/// minimized in the representation z = e^{4iθ} (Knöppel et al. 2013) where the integer period jumps
/// disappear: one sparse Hermitian solve gives the field, and the period jumps are then found by
/// rounding. Components of free faces with no alignment at all get the smoothest unit field
/// (inverse iteration). Weights: w_e = |e|² / (A_f + A_g), the cotangent-free dual/primal ratio.
///
/// \pre every face has at most one feature or boundary edge (see the features stage refinement);
/// otherwise the first such edge is the face's reference.
template <class Point, class EdgeIsFeatureMap>
Cross_field<Point> compute_cross_field(const CGAL::Surface_mesh<Point>& mesh, EdgeIsFeatureMap is_feature,
                                       const Cross_field_options& options)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  using Halfedge_index = typename Mesh::Halfedge_index;
  using Complex = std::complex<double>;

  Cross_field<Point> field = compute_field_frames(mesh, is_feature);
  const std::size_t nf = mesh.num_faces(), ne = mesh.num_edges();
  std::vector<double> weight(ne, 0.);
  auto area = [&](typename Mesh::Face_index f) {
    const Halfedge_index h = mesh.halfedge(f);
    const auto& p = mesh.point(mesh.source(h));
    return std::sqrt(CGAL::to_double(
             CGAL::cross_product(mesh.point(mesh.target(h)) - p, mesh.point(mesh.target(mesh.next(h))) - p)
               .squared_length())) / 2;
  };
  for (auto e : mesh.edges()) {
    if (mesh.is_border(e)) continue;
    const Halfedge_index h = mesh.halfedge(e);
    const double length2 = CGAL::to_double(CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h))));
    weight[std::size_t(e)] = length2 / (area(mesh.face(h)) + area(mesh.face(mesh.opposite(h))));
  }

  // Unknowns: free faces. Fixed faces have z = 1 (θ = 0 along their reference edge).
  std::vector<int> unknown(nf, -1);
  int n = 0;
  for (auto f : mesh.faces())
    if (!field.constrained[std::size_t(f)]) unknown[std::size_t(f)] = n++;
  std::vector<Complex> z(nf, Complex(1., 0.));

  if (n > 0) {
    std::vector<Eigen::Triplet<Complex>> triplets;
    Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(n);
    std::vector<char> anchored_unknown(n, 0);
    for (auto e : mesh.edges()) {
      if (internal::is_cut_edge(mesh, is_feature, e)) continue;
      const Halfedge_index h = mesh.halfedge(e);
      const std::size_t f = std::size_t(mesh.face(h)), g = std::size_t(mesh.face(mesh.opposite(h)));
      const double w = weight[std::size_t(e)];
      const Complex r = std::polar(1., 4 * field.transport[std::size_t(e)]);
      // |z_g − r z_f|²: rows g: z_g − r z_f, rows f: z_f − conj(r) z_g.
      const int uf = unknown[f], ug = unknown[g];
      if (uf >= 0) triplets.emplace_back(uf, uf, w);
      if (ug >= 0) triplets.emplace_back(ug, ug, w);
      if (uf >= 0 && ug >= 0) {
        triplets.emplace_back(ug, uf, -w * r);
        triplets.emplace_back(uf, ug, -w * std::conj(r));
      } else if (uf >= 0) {
        rhs[uf] += w * std::conj(r) * z[g];
        anchored_unknown[uf] = 1;
      } else if (ug >= 0) {
        rhs[ug] += w * r * z[f];
        anchored_unknown[ug] = 1;
      }
    }
    for (const Soft_direction& s : options.soft_directions) {
      const int u = unknown[s.face];
      if (u < 0 || !(s.weight > 0.)) continue;
      triplets.emplace_back(u, u, s.weight);
      rhs[u] += s.weight * std::polar(1., 4 * s.angle);
      anchored_unknown[u] = 1;
    }
    Eigen::SparseMatrix<Complex> A(n, n);
    A.setFromTriplets(triplets.begin(), triplets.end());

    // Components of free faces: anchored ones (touching a fixed face or a soft direction) have a
    // unique minimizer; the others need the smoothest unit field, an eigenvector.
    std::vector<int> component(n, -1);
    std::vector<char> component_anchored;
    int components = 0;
    {
      std::vector<int> stack;
      for (int s = 0; s < n; ++s) {
        if (component[s] >= 0) continue;
        component[s] = components;
        component_anchored.push_back(0);
        stack.assign(1, s);
        while (!stack.empty()) {
          const int u = stack.back();
          stack.pop_back();
          if (anchored_unknown[u]) component_anchored[components] = 1;
          for (Eigen::SparseMatrix<Complex>::InnerIterator it(A, u); it; ++it)
            if (component[it.row()] < 0) {
              component[it.row()] = components;
              stack.push_back(int(it.row()));
            }
        }
        ++components;
      }
    }
    // A tiny diagonal shift keeps the unanchored blocks factorizable (their matrix is only PSD);
    // it is scaled to the matrix so it does not change anchored solutions beyond round-off.
    double trace = 0.;
    for (int u = 0; u < n; ++u) trace += std::real(A.coeff(u, u));
    const double shift = 1e-10 * trace / n;
    Eigen::SparseMatrix<Complex> shifted = A;
    for (int u = 0; u < n; ++u)
      if (!component_anchored[component[u]]) shifted.coeffRef(u, u) += shift;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<Complex>> solver(shifted);
    if (solver.info() != Eigen::Success)
      throw std::runtime_error("cross field: the sparse factorization failed");
    Eigen::VectorXcd x = solver.solve(rhs);

    bool any_unanchored = false;
    for (int c = 0; c < components; ++c)
      if (!component_anchored[c]) { any_unanchored = true; ++field.unanchored_components; }
    if (any_unanchored) {
      // Inverse iteration, normalized block by block so every component finds its own smallest mode.
      Eigen::VectorXcd y = Eigen::VectorXcd::Zero(n);
      for (int u = 0; u < n; ++u)
        if (!component_anchored[component[u]]) y[u] = std::polar(1., 0.7 * u); // deterministic start
      for (int it = 0; it < options.eigen_iterations; ++it) {
        Eigen::VectorXcd next = solver.solve(y);
        std::vector<double> norm(components, 0.);
        for (int u = 0; u < n; ++u)
          if (!component_anchored[component[u]]) norm[component[u]] += std::norm(next[u]);
        for (int u = 0; u < n; ++u)
          y[u] = component_anchored[component[u]] ? Complex(0.) : next[u] / std::sqrt(norm[component[u]]);
      }
      for (int u = 0; u < n; ++u)
        if (!component_anchored[component[u]]) x[u] = y[u];
    }
    for (auto f : mesh.faces()) {
      const int u = unknown[std::size_t(f)];
      if (u >= 0) z[std::size_t(f)] = x[u];
    }
  }

  for (auto f : mesh.faces()) field.theta[std::size_t(f)] = field.constrained[std::size_t(f)] ? 0. : std::arg(z[std::size_t(f)]) / 4;

  // Period jumps by rounding: the jump that makes the field rotate the least across each edge.
  const double quarter = CGAL_PI / 2;
  for (auto e : mesh.edges()) {
    if (internal::is_cut_edge(mesh, is_feature, e)) continue;
    const Halfedge_index h = mesh.halfedge(e);
    const std::size_t f = std::size_t(mesh.face(h)), g = std::size_t(mesh.face(mesh.opposite(h)));
    const double drift = field.theta[g] - field.theta[f] - field.transport[std::size_t(e)];
    const int p = int(std::lround(-drift / quarter));
    field.period_jump[std::size_t(e)] = p;
    field.rotation[std::size_t(e)] = drift + p * quarter;
    const Complex r = std::polar(1., 4 * field.transport[std::size_t(e)]);
    field.smoothness_energy += weight[std::size_t(e)] * std::norm(std::polar(1., 4 * field.theta[g]) - r * std::polar(1., 4 * field.theta[f]));
  }
  return field;
}

/// \ingroup PkgPennerParameterizationField
/// `compute_cross_field()` with named parameters, all optional:
/// - `Penner_parameterization::parameters::soft_directions(v)`: a `std::vector<Soft_direction>`,
///   directions the field follows softly (default: none);
/// - `CGAL::parameters::number_of_iterations(n)`: inverse-iteration steps for the components with
///   neither a feature nor a soft direction (default 30);
/// - `Penner_parameterization::parameters::options(o)`: a `Cross_field_options` the others change.
///
/// Example: `compute_cross_field(mesh, edge_is_feature_map(mesh), parameters::soft_directions(dirs))`.
template <class Point, class EdgeIsFeatureMap, typename NamedParameters = CGAL::parameters::Default_named_parameters,
          internal::enable_if_named_parameters<NamedParameters> = 0>
Cross_field<Point> compute_cross_field(const CGAL::Surface_mesh<Point>& mesh, EdgeIsFeatureMap is_feature,
                                       const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  namespace own = Penner_parameterization::parameters::internal_np;
  Cross_field_options options = choose_parameter(get_parameter(np, own::options), Cross_field_options());
  options.soft_directions = choose_parameter(get_parameter(np, own::soft_directions), options.soft_directions);
  options.eigen_iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), options.eigen_iterations);
  return compute_cross_field(mesh, is_feature, options);
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_FIELD_COMPUTE_CROSS_FIELD_H
