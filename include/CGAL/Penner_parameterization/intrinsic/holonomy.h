// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTRINSIC_HOLONOMY_H
#define CGAL_PENNER_PARAMETERIZATION_INTRINSIC_HOLONOMY_H

#include <CGAL/Penner_parameterization/intrinsic/Dual_loop_set.h>
#include <CGAL/Penner_parameterization/intrinsic/internal/Halfedge_connectivity.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

// Holonomy angles of dual loops (paper eq. 2) and the linear angle-constraint matrix C (eq. 3) over the
// per-halfedge corner angles. Both are linear in the angles, so the derivative of a loop's holonomy is
// its row of +-1 entries; chained with d alpha / d lambda of the intrinsic triangulation it gives the
// loop rows of the Newton Jacobian. Everything here reads the *current* connectivity, so it is
// evaluated after the loops have followed the flips.

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationIntrinsic
/// is the contribution of one dual segment to the holonomy angle (paper eq. 2): `sign` times the corner
/// angle stored at `corner`. Per-halfedge angle arrays hold, at index `h`, the angle at the corner
/// opposite `h`, i.e. at `target(next(h))`.
struct Holonomy_term
{
  int corner = -1;
  int sign = 0;
};

/// \ingroup PkgPennerParameterizationIntrinsic
/// returns the holonomy term of `segment` in `c`. A segment with `halfedge_out == next(halfedge_in)`
/// turns clockwise around the head of `halfedge_in` and contributes `-alpha`; one with
/// `halfedge_in == next(halfedge_out)` turns counter-clockwise around the tail of `halfedge_in` and
/// contributes `+alpha`. In both cases the corner is the one shared by the two crossed edges. So a dual
/// loop circling a vertex counter-clockwise has holonomy equal to the vertex angle sum.
/// Throws `std::invalid_argument` for a segment that does not join two edges of one triangle.
inline Holonomy_term holonomy_term(const internal::Halfedge_connectivity& c, const Dual_segment& segment)
{
  const int in = segment.halfedge_in, out = segment.halfedge_out;
  if (c.next(in) == out) return Holonomy_term{c.next(out), -1};
  if (c.next(out) == in) return Holonomy_term{c.next(in), +1};
  throw std::invalid_argument("holonomy_term: degenerate dual segment");
}

/// \ingroup PkgPennerParameterizationIntrinsic
/// returns the holonomy angle (paper eq. 2) of `loop` for the per-halfedge corner angles
/// `corner_angles` (see `Holonomy_term`): the sum of the signed corner angles the loop turns around.
/// Under flips that keep the metric (Euclidean flips) and the loop's homotopy class in the punctured
/// surface, this value is exactly invariant, not only modulo 2 pi.
/// \pre `corner_angles.size() == c.number_of_halfedges()` and `loops` lives on `c`
inline double loop_holonomy(const internal::Halfedge_connectivity& c, const Dual_loop_set& loops, int loop,
                            const std::vector<double>& corner_angles)
{
  double sum = 0.;
  loops.for_each_segment(loop, [&](const Dual_segment& s) {
    const Holonomy_term t = holonomy_term(c, s);
    sum += t.sign * corner_angles[static_cast<std::size_t>(t.corner)];
  });
  return sum;
}

/// \ingroup PkgPennerParameterizationIntrinsic
/// returns the derivative of `loop_holonomy` with respect to the per-halfedge corner angles: a sparse
/// vector of size `c.number_of_halfedges()` whose entries are sums of the +-1 terms (a loop that passes
/// the same corner twice gets the sum, possibly 0 or +-2).
inline Eigen::SparseVector<double> loop_holonomy_gradient(const internal::Halfedge_connectivity& c,
                                                          const Dual_loop_set& loops, int loop)
{
  std::vector<std::pair<int, double>> terms;
  terms.reserve(static_cast<std::size_t>(loops.size(loop)));
  loops.for_each_segment(loop, [&](const Dual_segment& s) {
    const Holonomy_term t = holonomy_term(c, s);
    terms.emplace_back(t.corner, double(t.sign));
  });
  std::sort(terms.begin(), terms.end());
  Eigen::SparseVector<double> row(c.number_of_halfedges());
  row.reserve(static_cast<Eigen::Index>(terms.size()));
  for (std::size_t k = 0; k < terms.size();) {
    const int corner = terms[k].first;
    double value = 0.;
    for (; k < terms.size() && terms[k].first == corner; ++k) value += terms[k].second;
    if (value != 0.) row.insertBack(corner) = value;
  }
  return row;
}

/// \ingroup PkgPennerParameterizationIntrinsic
/// returns the matrix `C` of paper eq. (3) over the per-halfedge corner angles of the current
/// connectivity `c`: first the vertex angle-sum rows, then one holonomy row per loop of `loops`.
///
/// `vertex_rows` maps each vertex to its row, or to -1 to drop its constraint; several vertices may share
/// a row (the symmetric double cover sums a vertex and its mirror into one row). When it is empty, vertex
/// `v` gets row `v`. `number_of_vertex_rows` is then ignored; otherwise it is the number of vertex rows.
/// Loop `i` is row `number_of_vertex_rows + i`. Rebuild the matrix after flips: its pattern changes.
///
/// The targets of the constraints (Theta-hat and kappa-hat) and the dropped vertex per component are
/// the caller's; with `vertex_rows` the same function assembles the full double-cover system, where a
/// vertex and its mirror share one row and symmetry-line vertices count their doubled angle.
inline Eigen::SparseMatrix<double> holonomy_constraint_matrix(const internal::Halfedge_connectivity& c,
                                                              const Dual_loop_set& loops,
                                                              const std::vector<int>& vertex_rows = {},
                                                              int number_of_vertex_rows = 0)
{
  const int nh = c.number_of_halfedges();
  const int nv_rows = vertex_rows.empty() ? c.number_of_vertices() : number_of_vertex_rows;
  std::vector<Eigen::Triplet<double>> triplets;
  std::size_t loop_segments = 0;
  for (int l = 0; l < loops.number_of_loops(); ++l) loop_segments += static_cast<std::size_t>(loops.size(l));
  triplets.reserve(static_cast<std::size_t>(nh) + loop_segments);
  for (int h = 0; h < nh; ++h) {
    const int v = c.target(c.next(h));
    const int row = vertex_rows.empty() ? v : vertex_rows[static_cast<std::size_t>(v)];
    if (row >= 0) triplets.emplace_back(row, h, 1.);
  }
  for (int l = 0; l < loops.number_of_loops(); ++l)
    loops.for_each_segment(l, [&](const Dual_segment& s) {
      const Holonomy_term t = holonomy_term(c, s);
      triplets.emplace_back(nv_rows + l, t.corner, double(t.sign));
    });
  // setFromTriplets sums duplicates, which is the right thing for a loop passing a corner twice.
  Eigen::SparseMatrix<double> matrix(nv_rows + loops.number_of_loops(), nh);
  matrix.setFromTriplets(triplets.begin(), triplets.end());
  matrix.prune(0.);
  return matrix;
}

/// \ingroup PkgPennerParameterizationIntrinsic
/// returns `C * corner_angles` for the matrix of `holonomy_constraint_matrix` with the same arguments,
/// without assembling it: the vertex angle sums followed by the loop holonomies.
inline Eigen::VectorXd holonomy_constraint_values(const internal::Halfedge_connectivity& c,
                                                  const Dual_loop_set& loops,
                                                  const std::vector<double>& corner_angles,
                                                  const std::vector<int>& vertex_rows = {},
                                                  int number_of_vertex_rows = 0)
{
  const int nh = c.number_of_halfedges();
  const int nv_rows = vertex_rows.empty() ? c.number_of_vertices() : number_of_vertex_rows;
  Eigen::VectorXd values = Eigen::VectorXd::Zero(nv_rows + loops.number_of_loops());
  for (int h = 0; h < nh; ++h) {
    const int v = c.target(c.next(h));
    const int row = vertex_rows.empty() ? v : vertex_rows[static_cast<std::size_t>(v)];
    if (row >= 0) values[row] += corner_angles[static_cast<std::size_t>(h)];
  }
  for (int l = 0; l < loops.number_of_loops(); ++l)
    values[nv_rows + l] = loop_holonomy(c, loops, l, corner_angles);
  return values;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTRINSIC_HOLONOMY_H
