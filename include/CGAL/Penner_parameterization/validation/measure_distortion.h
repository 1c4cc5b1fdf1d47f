// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_VALIDATION_MEASURE_DISTORTION_H
#define CGAL_PENNER_PARAMETERIZATION_VALIDATION_MEASURE_DISTORTION_H

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationValidation
/// The distortion of a uv map, area-weighted over the faces of the mesh (the measures of the paper's
/// section 8 and appendix D). The uv map is first scaled so that its total area is that of the
/// surface: the scale of a seamless map is free, and the symmetric Dirichlet energy is not
/// scale-invariant.
struct Distortion_statistics
{
  std::size_t faces = 0;
  /// the factor applied to the uv coordinates before measuring (sqrt(3D area / uv area))
  double uv_scale = 1.;
  /// symmetric Dirichlet energy per face, sigma1^2 + sigma2^2 + sigma1^-2 + sigma2^-2 (4 for an
  /// isometry; infinite for a degenerate or inverted uv triangle): area-weighted mean, 99th percentile
  /// and maximum
  double symmetric_dirichlet_mean = 0., symmetric_dirichlet_p99 = 0., symmetric_dirichlet_max = 0.;
  /// share of the surface area whose conformal distortion sigma1 / sigma2 is above 2
  double conformal_above_2_share = 0.;
  /// the largest conformal distortion sigma1 / sigma2
  double conformal_max = 1.;
  /// faces whose 3D triangle has zero area (left out of the measures)
  std::size_t degenerate_3d_faces = 0;
};

namespace internal {

/// singular values (largest first) of the Jacobian of the affine map that takes the 3D triangle
/// (p0, p1, p2) to the uv triangle (u0, u1, u2), or (inf, 0) when the uv triangle is degenerate or
/// inverted
inline std::pair<double, double> triangle_singular_values(const double p[3][3], const double u[3][2], double uv_scale)
{
  const double e1[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
  const double e2[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
  const double l1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  const double cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2], cz = e1[0] * e2[1] - e1[1] * e2[0];
  const double twice_area = std::sqrt(cx * cx + cy * cy + cz * cz);
  // the 3D triangle in a frame of its plane: q0 = 0, q1 = (l1, 0), q2 = (a, b)
  const double a = (e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2]) / l1, b = twice_area / l1;
  const double x1 = uv_scale * (u[1][0] - u[0][0]), y1 = uv_scale * (u[1][1] - u[0][1]);
  const double x2 = uv_scale * (u[2][0] - u[0][0]), y2 = uv_scale * (u[2][1] - u[0][1]);
  // J [q1 q2] = [w1 w2], [q1 q2]^-1 = [[1/l1, -a/(l1 b)], [0, 1/b]]
  const double j00 = x1 / l1, j10 = y1 / l1;
  const double j01 = (x2 - a * j00) / b, j11 = (y2 - a * j10) / b;
  const double det = j00 * j11 - j01 * j10;
  if (!(det > 0.)) return {std::numeric_limits<double>::infinity(), 0.};
  const double frobenius = j00 * j00 + j01 * j01 + j10 * j10 + j11 * j11;
  // sigma1^2 + sigma2^2 = frobenius, sigma1 sigma2 = det
  const double root = std::sqrt((std::max)(0., frobenius * frobenius / 4 - det * det));
  const double s1 = std::sqrt(frobenius / 2 + root);
  return {s1, det / s1};
}

} // namespace internal

namespace internal {

/// The area-weighted percentile of (value, area) pairs: the smallest value below which `share` of
/// their total area lies (the largest value when the rounding of the sum leaves it short); 0 when
/// there is none. The total is summed in the order given, the covered area in the order of the values.
inline double area_weighted_percentile(std::vector<std::pair<double, double>> values, double share = 0.99)
{
  if (values.empty()) return 0.;
  double total = 0.;
  for (const auto& value_area : values) total += value_area.second;
  std::sort(values.begin(), values.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  double covered = 0.;
  for (const auto& [value, area] : values)
    if ((covered += area) >= share * total) return value;
  return values.back().first;
}

/// `measure_distortion()` that also gives the symmetric Dirichlet energy of every face, indexed by
/// `std::size_t(f)` (infinite for a degenerate or inverted uv triangle, NaN for a face of zero 3D
/// area), for the refinement of `refine_distorted_faces()`.
template <typename P, typename UVMap>
Distortion_statistics measure_distortion(const CGAL::Surface_mesh<P>& mesh, UVMap uv, std::vector<double>& face_energy)
{
  using Mesh = CGAL::Surface_mesh<P>;
  Distortion_statistics result;
  struct Face_measure { double area, energy, conformal; };
  struct Face_shape { typename Mesh::Face_index face; double p[3][3], u[3][2], area; };
  std::vector<Face_shape> shapes;
  shapes.reserve(mesh.number_of_faces());
  double area_3d = 0., area_uv = 0.;
  for (typename Mesh::Face_index f : mesh.faces()) {
    ++result.faces;
    Face_shape s{}; // value-initialized: a face of fewer than three corners stays zero
    s.face = f;
    int k = 0;
    for (typename Mesh::Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      if (k == 3) break;
      const P& q = mesh.point(mesh.target(h));
      s.p[k][0] = CGAL::to_double(q.x());
      s.p[k][1] = CGAL::to_double(q.y());
      s.p[k][2] = CGAL::to_double(q.z());
      const auto w = get(uv, h);
      s.u[k][0] = CGAL::to_double(w.x());
      s.u[k][1] = CGAL::to_double(w.y());
      ++k;
    }
    const double e1[3] = {s.p[1][0] - s.p[0][0], s.p[1][1] - s.p[0][1], s.p[1][2] - s.p[0][2]};
    const double e2[3] = {s.p[2][0] - s.p[0][0], s.p[2][1] - s.p[0][1], s.p[2][2] - s.p[0][2]};
    const double cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2], cz = e1[0] * e2[1] - e1[1] * e2[0];
    s.area = std::sqrt(cx * cx + cy * cy + cz * cz) / 2;
    area_3d += s.area;
    area_uv += ((s.u[1][0] - s.u[0][0]) * (s.u[2][1] - s.u[0][1]) - (s.u[2][0] - s.u[0][0]) * (s.u[1][1] - s.u[0][1])) / 2;
    shapes.push_back(s);
  }
  result.uv_scale = area_uv > 0. && area_3d > 0. ? std::sqrt(area_3d / area_uv) : 1.;

  face_energy.assign(mesh.num_faces(), std::numeric_limits<double>::quiet_NaN());
  std::vector<Face_measure> measures;
  measures.reserve(shapes.size());
  double total = 0.;
  for (const Face_shape& s : shapes) {
    if (!(s.area > 0.)) {
      ++result.degenerate_3d_faces;
      continue;
    }
    const std::pair<double, double> sv = triangle_singular_values(s.p, s.u, result.uv_scale);
    const bool finite = sv.second > 0. && std::isfinite(sv.first);
    const double energy = finite ? sv.first * sv.first + sv.second * sv.second + 1 / (sv.first * sv.first) + 1 / (sv.second * sv.second)
                                 : std::numeric_limits<double>::infinity();
    const double conformal = finite ? sv.first / sv.second : std::numeric_limits<double>::infinity();
    measures.push_back({s.area, energy, conformal});
    face_energy[std::size_t(s.face)] = energy;
    total += s.area;
  }
  if (measures.empty() || !(total > 0.)) return result;

  double mean = 0., above = 0.;
  for (const Face_measure& m : measures) {
    mean += m.area * m.energy;
    if (m.conformal > 2.) above += m.area;
    result.symmetric_dirichlet_max = (std::max)(result.symmetric_dirichlet_max, m.energy);
    result.conformal_max = (std::max)(result.conformal_max, m.conformal);
  }
  result.symmetric_dirichlet_mean = mean / total;
  result.conformal_above_2_share = above / total;
  std::vector<std::pair<double, double>> energies;
  energies.reserve(measures.size());
  for (const Face_measure& m : measures) energies.push_back({m.energy, m.area});
  result.symmetric_dirichlet_p99 = area_weighted_percentile(std::move(energies));
  return result;
}

} // namespace internal

/// \ingroup PkgPennerParameterizationValidation
/// measures the distortion of the uv map `uv` (the uv of `target(h)` in `face(h)`, as
/// `halfedge_uv_map()` holds it) of a triangle mesh; see `Distortion_statistics`.
template <typename P, typename UVMap>
Distortion_statistics measure_distortion(const CGAL::Surface_mesh<P>& mesh, UVMap uv)
{
  std::vector<double> face_energy;
  return internal::measure_distortion(mesh, uv, face_energy);
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_VALIDATION_MEASURE_DISTORTION_H
