// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Inputs turned in space: generic rotations, whose round-off changes every coordinate, and a shape
// whose dihedral angles sit at the feature threshold exactly (manual, section PennerHardForest).

#ifndef CGAL_PENNER_TEST_RIGID_MOTION_TEST_SUPPORT_H
#define CGAL_PENNER_TEST_RIGID_MOTION_TEST_SUPPORT_H

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/number_type_config.h>

#include <array>
#include <cmath>
#include <vector>

namespace penner_test_motions {

// the rotation of the quaternion (a, b, c, d), normalized first
template <typename Kernel>
CGAL::Aff_transformation_3<Kernel> rotation_of_quaternion(std::array<double, 4> q)
{
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& x : q) x /= n;
  const auto [a, b, c, d] = q;
  return CGAL::Aff_transformation_3<Kernel>(a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c),
                                            2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b),
                                            2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d);
}

// generic axes and angles (the last turned CGAL's joint into one hard edge more before the forest's tie rule)
inline const std::array<std::array<double, 4>, 3>& generic_quaternions()
{
  static const std::array<std::array<double, 4>, 3> q = {
    {{0.3, -0.7, 0.2, 0.6}, {0.9, 0.1, -0.4, 0.2}, {-0.49397787494037915, -0.81578551696213575, -0.15298707898943131, 0.25898803649298102}}};
  return q;
}

// a closed hexagonal prism of radius 1 and height 1, its side split into `rings` rows of quads (two
// triangles each), with `motion` applied: the edges between side faces have a dihedral defect of
// exactly 60 degrees, the cap edges 90
template <typename Mesh, typename Motion>
Mesh hexagonal_prism(int rings, const Motion& motion)
{
  using Point = typename Mesh::Point;
  Mesh mesh;
  std::vector<typename Mesh::Vertex_index> v;
  for (int r = 0; r <= rings; ++r)
    for (int k = 0; k < 6; ++k)
      v.push_back(mesh.add_vertex(motion.transform(Point(std::cos(k * CGAL_PI / 3), std::sin(k * CGAL_PI / 3), double(r) / rings))));
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < 6; ++k) {
      const auto a = v[6 * r + k], b = v[6 * r + (k + 1) % 6], c = v[6 * (r + 1) + k], d = v[6 * (r + 1) + (k + 1) % 6];
      mesh.add_face(a, b, d);
      mesh.add_face(a, d, c);
    }
  const auto bottom = mesh.add_vertex(motion.transform(Point(0, 0, 0))), top = mesh.add_vertex(motion.transform(Point(0, 0, 1)));
  for (int k = 0; k < 6; ++k) {
    mesh.add_face(bottom, v[(k + 1) % 6], v[k]);
    mesh.add_face(top, v[6 * rings + k], v[6 * rings + (k + 1) % 6]);
  }
  return mesh;
}

} // namespace penner_test_motions

#endif // CGAL_PENNER_TEST_RIGID_MOTION_TEST_SUPPORT_H
