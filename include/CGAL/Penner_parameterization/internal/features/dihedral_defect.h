// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTERNAL_FEATURES_DIHEDRAL_DEFECT_H
#define CGAL_PENNER_PARAMETERIZATION_INTERNAL_FEATURES_DIHEDRAL_DEFECT_H

#include <CGAL/Surface_mesh.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

// The defect is a weight and a report value, never a predicate, so it is computed in double whatever
// the kernel (exact kernels have no sqrt or atan2).
using Double_vector_3 = std::array<double, 3>;

template <typename P>
Double_vector_3 to_double_vector(const P& p, const P& q)
{
  return {{CGAL::to_double(q.x()) - CGAL::to_double(p.x()), CGAL::to_double(q.y()) - CGAL::to_double(p.y()),
           CGAL::to_double(q.z()) - CGAL::to_double(p.z())}};
}

inline Double_vector_3 cross_product(const Double_vector_3& a, const Double_vector_3& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

inline double dot_product(const Double_vector_3& a, const Double_vector_3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// returns the angle in radians, in [0, pi], between the normals of the two faces of `e`; 0 on a
/// boundary edge and for a degenerate face. atan2(|n1 x n2|, n1 . n2) keeps full accuracy near 0 and pi
/// where acos of a normalized dot product does not.
template <typename P>
double dihedral_angle_defect(const CGAL::Surface_mesh<P>& mesh, SM_Edge_index e)
{
  if (mesh.is_border(e)) return 0.;
  const SM_Halfedge_index h = mesh.halfedge(e), o = mesh.opposite(h);
  const P& s = mesh.point(mesh.source(h));
  const P& t = mesh.point(mesh.target(h));
  const P& x = mesh.point(mesh.target(mesh.next(h)));
  const P& y = mesh.point(mesh.target(mesh.next(o)));
  const Double_vector_3 st = to_double_vector(s, t);
  // Face (s, t, x) and face (t, s, y), both counter-clockwise.
  const Double_vector_3 n1 = cross_product(st, to_double_vector(s, x));
  const Double_vector_3 n2 = cross_product(to_double_vector(s, y), st);
  const Double_vector_3 c = cross_product(n1, n2);
  return std::atan2(std::sqrt(dot_product(c, c)), dot_product(n1, n2));
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTERNAL_FEATURES_DIHEDRAL_DEFECT_H
