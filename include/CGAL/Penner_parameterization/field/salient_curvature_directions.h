// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FIELD_SALIENT_CURVATURE_DIRECTIONS_H
#define CGAL_PENNER_PARAMETERIZATION_FIELD_SALIENT_CURVATURE_DIRECTIONS_H

#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/internal/field/face_frames.h>

#include <CGAL/Min_sphere_of_spheres_d.h>
#include <CGAL/Min_sphere_of_spheres_d_traits_3.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <complex>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationField
/// Options of `salient_curvature_directions()`.
struct Salient_curvature_options
{
  /// a face is salient when its mean |curvature| exceeds this fraction of 1 / the diameter of the
  /// smallest ball enclosing the mesh (a length that does not depend on how the mesh is turned in
  /// space, unlike an axis-aligned bounding box's diagonal; the manual's section PennerHardForest)
  double min_relative_mean_curvature = 0.2;
  /// ... and its anisotropy ||k1| − |k2|| / max(|k1|, |k2|) exceeds this
  double min_anisotropy = 0.9;
  /// weight of each soft direction in the field energy (a smoothness edge weight is about 1)
  double weight = 1.;
  /// rings of the neighbourhood used for the jet fit; neighbourhoods never cross a cut edge
  int rings = 2;
};

/// \ingroup PkgPennerParameterizationField
/// estimates principal curvature directions by jet fitting (CGAL::Monge_via_jet_fitting) on
/// neighbourhoods of the feature-cut mesh (they never cross a feature or boundary edge), and returns
/// the maximal direction of every salient, strongly anisotropic face as a soft direction for
/// `compute_cross_field()`, expressed in the face frames that function uses (the face's cut edge if
/// it has one, else `halfedge(f)`).
template <class Point, class EdgeIsFeatureMap>
std::vector<Soft_direction> salient_curvature_directions(const CGAL::Surface_mesh<Point>& mesh,
                                                         EdgeIsFeatureMap is_feature,
                                                         const Salient_curvature_options& options = Salient_curvature_options())
{
  using Mesh = CGAL::Surface_mesh<Point>;
  using Kernel = typename CGAL::Kernel_traits<Point>::Kernel;
  using Vector = typename Kernel::Vector_3;
  using Halfedge_index = typename Mesh::Halfedge_index;
  using Monge_fitting = CGAL::Monge_via_jet_fitting<Kernel>;

  std::vector<Soft_direction> result;
  if (mesh.is_empty()) return result;
  using Ball_kernel = CGAL::Simple_cartesian<double>;
  using Ball_traits = CGAL::Min_sphere_of_spheres_d_traits_3<Ball_kernel, double>;
  std::vector<typename Ball_traits::Sphere> points_as_balls;
  points_as_balls.reserve(mesh.num_vertices());
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    points_as_balls.emplace_back(Ball_kernel::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())), 0.);
  }
  CGAL::Min_sphere_of_spheres_d<Ball_traits> ball(points_as_balls.begin(), points_as_balls.end());
  const double diameter = 2. * CGAL::to_double(ball.radius());
  const double min_mean = options.min_relative_mean_curvature / diameter;

  // Per vertex: the fitted maximal direction and the two curvatures (NaN when the fit is not possible).
  const std::size_t nv = mesh.num_vertices();
  std::vector<Vector> max_direction(nv, Vector(0, 0, 0));
  std::vector<double> k1(nv, std::nan("")), k2(nv, std::nan(""));
  std::vector<int> visited(nv, -1);
  std::vector<typename Mesh::Vertex_index> ring, next_ring;
  std::vector<Point> points;
  for (auto v : mesh.vertices()) {
    // Rings around v through non-cut edges only, so that a fit never straddles a feature.
    points.assign(1, mesh.point(v));
    visited[std::size_t(v)] = int(v);
    ring.assign(1, v);
    for (int r = 0; r < options.rings; ++r) {
      next_ring.clear();
      for (auto u : ring)
        for (Halfedge_index h : CGAL::halfedges_around_target(mesh.halfedge(u), mesh)) {
          if (internal::is_cut_edge(mesh, is_feature, mesh.edge(h))) continue;
          const auto w = mesh.source(h);
          if (visited[std::size_t(w)] == int(v)) continue;
          visited[std::size_t(w)] = int(v);
          next_ring.push_back(w);
          points.push_back(mesh.point(w));
        }
      ring.swap(next_ring);
    }
    if (points.size() < 10) continue; // a degree-2 jet needs 6 points; keep a margin for stability
    Monge_fitting fitting;
    const typename Monge_fitting::Monge_form form = fitting(points.begin(), points.end(), 2, 2);
    if (!std::isfinite(CGAL::to_double(fitting.condition_number()))) continue;
    // The fit orients its normal arbitrarily (it follows the principal axes of the points, so it
    // changes with the rotation of the input), and turning the normal round swaps which principal
    // direction is "maximal". Take the direction of the largest |curvature|, which does not depend
    // on the normal: the other one is perpendicular to it only in the vertex's tangent plane, not
    // once projected on a face below, so the two do not give the same cross there.
    const double c0 = CGAL::to_double(form.principal_curvatures(0)), c1 = CGAL::to_double(form.principal_curvatures(1));
    max_direction[std::size_t(v)] = std::abs(c0) >= std::abs(c1) ? form.maximal_principal_direction() : form.minimal_principal_direction();
    k1[std::size_t(v)] = c0;
    k2[std::size_t(v)] = c1;
  }

  for (auto f : mesh.faces()) {
    const Halfedge_index reference = internal::face_reference_halfedge(mesh, is_feature, f);
    // Average the vertex directions as crosses (angles times four) in the face's frame: the jet fit's
    // normal orientation is arbitrary, so its "maximal" direction may be the minimal one of a
    // neighbour, which is the same cross.
    const Halfedge_index r = reference;
    const Point& p0 = mesh.point(mesh.source(r));
    const Vector x = mesh.point(mesh.target(r)) - p0;
    const Vector normal = CGAL::cross_product(x, mesh.point(mesh.target(mesh.next(r))) - p0);
    const Vector y = CGAL::cross_product(normal, x);
    const double xl = std::sqrt(CGAL::to_double(x.squared_length())), yl = std::sqrt(CGAL::to_double(y.squared_length()));
    std::complex<double> line(0., 0.); // sum of the vertex crosses
    double mean = 0., anisotropy = 0.;
    bool valid = true;
    for (Halfedge_index h : CGAL::halfedges_around_face(r, mesh)) {
      const std::size_t v = std::size_t(mesh.target(h));
      if (!std::isfinite(k1[v])) { valid = false; break; }
      const Vector& d = max_direction[v];
      const double a = std::atan2(CGAL::to_double(d * y) / yl, CGAL::to_double(d * x) / xl);
      line += std::polar(1., 4 * a);
      const double a1 = std::abs(k1[v]), a2 = std::abs(k2[v]);
      mean += (a1 + a2) / 6.;
      anisotropy += (std::max(a1, a2) > 0. ? std::abs(a1 - a2) / std::max(a1, a2) : 0.) / 3.;
    }
    // Vertices that disagree on the direction give a short average: not a salient direction.
    if (!valid || std::abs(line) < 1.5 || mean < min_mean || anisotropy < options.min_anisotropy) continue;
    result.push_back({std::size_t(f), std::arg(line) / 4, options.weight});
  }
  return result;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_FIELD_SALIENT_CURVATURE_DIRECTIONS_H
