// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Test-only helpers for the solver tests: the field-to-targets pipeline of a mesh without features, and
// an independent measurement of the constraints of a final metric (own Delaunay run, own angle sums and
// loop holonomies), which does not use the solver's F.

#ifndef CGAL_PENNER_PARAMETERIZATION_TEST_SOLVER_TEST_SUPPORT_H
#define CGAL_PENNER_PARAMETERIZATION_TEST_SOLVER_TEST_SUPPORT_H

#include "intrinsic_test_utilities.h"

#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/field/correct_infeasible_signature.h>
#include <CGAL/Penner_parameterization/field/prescribed_cones.h>
#include <CGAL/Penner_parameterization/intrinsic/Dual_loop_set.h>
#include <CGAL/Penner_parameterization/solver/compute_metric_targets.h>
#include <CGAL/Penner_parameterization/solver/solve_seamless_metric.h>

#include <CGAL/boost/graph/property_maps.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace solver_test {

namespace PP = CGAL::Penner_parameterization;
using penner_test::Mesh;
using penner_test::Triangulation;
using No_features = CGAL::Static_boolean_property_map<Mesh::Edge_index, false>;

struct Field_targets
{
  PP::Cross_field<penner_test::Point> field;
  PP::Holonomy_signature signature;
  PP::Signature_corrections corrections;
  PP::Metric_targets targets;
};

// cross field -> signature -> appendix C corrections -> metric targets, with no feature edges
inline Field_targets field_targets(const Mesh& mesh, Triangulation& t)
{
  Field_targets r;
  No_features no_features;
  r.field = PP::compute_cross_field(mesh, no_features);
  r.signature = PP::compute_holonomy_signature(mesh, no_features, r.field);
  r.corrections = PP::correct_infeasible_signatures(mesh, no_features, r.field, r.signature);
  r.targets = PP::compute_metric_targets(t, mesh, r.signature, &r.field, &r.corrections);
  return r;
}

inline std::size_t number_of_cones(const PP::Holonomy_signature& s)
{
  std::size_t n = 0;
  for (const PP::Angle_target& a : s.targets) n += (a.is_sector ? a.quarter_turns != 2 : a.quarter_turns != 4);
  return n;
}

struct Measured_errors
{
  double max_vertex_error = 0.; // over every vertex, the dropped ones and the mirrors included
  double max_loop_error = 0.;
  bool delaunay = false;
};

// Makes Del(M0, lambda) from scratch, moves fresh copies of the loops along the flips, and compares the
// angle sums at every vertex and the holonomy of every loop with the targets, summing corner angles
// here rather than through the library's constraint matrix.
inline Measured_errors measure_constraints(Triangulation& t, const PP::Metric_targets& targets,
                                           const Eigen::VectorXd& lambda)
{
  using C = PP::internal::Halfedge_connectivity;
  t.reset(lambda);
  PP::Dual_loop_set loops(t.number_of_halfedges());
  for (const auto& loop : targets.loops) loops.add_loop(t.connectivity(), loop);
  t.set_flip_observer([&](int h, bool cw) { loops.update_before_flip(t.connectivity(), h, cw); });
  Measured_errors m;
  m.delaunay = t.make_delaunay().success;
  t.set_flip_observer(nullptr);
  const C& c = t.connectivity();
  std::vector<double> angle;
  t.corner_angles(angle);
  std::vector<double> sum(t.number_of_vertices(), 0.);
  for (int h = 0; h < t.number_of_halfedges(); ++h) sum[c.target(c.next(h))] += angle[h];
  for (int v = 0; v < t.number_of_vertices(); ++v) {
    // a vertex off the symmetry line of a double cover has the target of its source vertex
    m.max_vertex_error = std::max(m.max_vertex_error, std::abs(sum[v] - targets.vertex_angles[v]));
  }
  for (int l = 0; l < loops.number_of_loops(); ++l) {
    double holonomy = 0.;
    loops.for_each_segment(l, [&](const PP::Dual_segment& s) {
      if (c.next(s.halfedge_in) == s.halfedge_out) holonomy -= angle[c.next(s.halfedge_out)];
      else if (c.next(s.halfedge_out) == s.halfedge_in) holonomy += angle[c.next(s.halfedge_in)];
      else holonomy = 1e300;
    });
    m.max_loop_error = std::max(m.max_loop_error, std::abs(holonomy - targets.loop_holonomies[l]));
  }
  return m;
}

inline int numerical_rank(const Eigen::MatrixXd& m)
{
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
  qr.setThreshold(1e-10);
  return static_cast<int>(qr.rank());
}

inline Mesh tetrahedron()
{
  Mesh m;
  CGAL::make_tetrahedron(penner_test::Point(0, 0, 0), penner_test::Point(1.3, 0.1, 0), penner_test::Point(0.2, 1, 0.1),
                         penner_test::Point(0.3, 0.2, 0.9), m);
  return m;
}

} // namespace solver_test

#endif // CGAL_PENNER_PARAMETERIZATION_TEST_SOLVER_TEST_SUPPORT_H
