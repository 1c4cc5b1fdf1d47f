// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTERNAL_FIELD_FACE_FRAMES_H
#define CGAL_PENNER_PARAMETERIZATION_INTERNAL_FIELD_FACE_FRAMES_H

#include <CGAL/Surface_mesh.h>
#include <CGAL/Kernel_traits.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

// Intrinsic face frames: a direction in face f is an angle measured counter-clockwise from the
// frame's reference halfedge. Everything is computed from corner angles only, so the frames are
// those of the input metric and the transport is the discrete Levi-Civita connection (unfolding).

/// corner angle at target(h) in face(h), for every halfedge of a face (index: halfedge index)
template <class Point>
std::vector<double> corner_angles_at_target(const CGAL::Surface_mesh<Point>& mesh)
{
  using Vector = typename CGAL::Kernel_traits<Point>::Kernel::Vector_3;
  std::vector<double> angle(mesh.num_halfedges(), 0.);
  for (auto h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    const Point& p = mesh.point(mesh.target(h));
    const Vector a = mesh.point(mesh.source(h)) - p;
    const Vector b = mesh.point(mesh.target(mesh.next(h))) - p;
    // atan2(|a x b|, a.b) is accurate for small and for nearly flat angles, unlike acos.
    const Vector c = CGAL::cross_product(a, b);
    angle[std::size_t(h)] = std::atan2(std::sqrt(CGAL::to_double(c.squared_length())), CGAL::to_double(a * b));
  }
  return angle;
}

/// angle, counter-clockwise in face(h), from the direction of `reference` to the direction of `h`;
/// both halfedges lie in the same face. The turn from a halfedge to the next one is the exterior
/// angle π − α at their common vertex.
template <class Point>
double direction_in_face(const CGAL::Surface_mesh<Point>& mesh, const std::vector<double>& angle_at_target,
                         typename CGAL::Surface_mesh<Point>::Halfedge_index reference,
                         typename CGAL::Surface_mesh<Point>::Halfedge_index h)
{
  double turn = 0.;
  for (auto g = reference; g != h; g = mesh.next(g)) turn += CGAL_PI - angle_at_target[std::size_t(g)];
  return turn;
}

/// true when `h` is the halfedge `halfedge(e)` of its edge, the one per-edge quantities are oriented by.
/// Beware: `Surface_mesh::edge(h)` keeps `h` inside the edge index, so `halfedge(edge(h)) == h` holds
/// for both halfedges; only an edge index built from its number yields the canonical halfedge.
template <class Point>
bool is_canonical_halfedge(const CGAL::Surface_mesh<Point>& mesh, typename CGAL::Surface_mesh<Point>::Halfedge_index h)
{
  using Edge_index = typename CGAL::Surface_mesh<Point>::Edge_index;
  return mesh.halfedge(Edge_index(std::size_t(mesh.edge(h)))) == h;
}

/// wraps an angle to (−π, π]
inline double wrap_angle(double a)
{
  a = std::fmod(a + CGAL_PI, 2 * CGAL_PI);
  if (a <= 0.) a += 2 * CGAL_PI;
  return a - CGAL_PI;
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTERNAL_FIELD_FACE_FRAMES_H
