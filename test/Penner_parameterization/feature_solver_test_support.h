// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The tool's pipeline up to the feature-aligned constraint system, for the feature solver tests, and
// independent measures of a metric (corner angles by the law of cosines, Sigma segments by unfolding).

#ifndef CGAL_PENNER_TEST_FEATURE_SOLVER_TEST_SUPPORT_H
#define CGAL_PENNER_TEST_FEATURE_SOLVER_TEST_SUPPORT_H

#include <CGAL/Penner_parameterization/features/Feature_cut_mesh.h>
#include <CGAL/Penner_parameterization/features/compute_feature_structure.h>
#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/field/correct_infeasible_signature.h>
#include <CGAL/Penner_parameterization/field/salient_curvature_directions.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>
#include <CGAL/Penner_parameterization/solver/compute_feature_aligned_metric.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace feature_solver_test {

namespace PP = CGAL::Penner_parameterization;
using Point = CGAL::Epick::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Row_set = PP::Metric_constraint_system::Row_set;

struct Pipeline
{
  Mesh mesh;
  PP::Feature_report features;
  PP::Cross_field<Point> field;
  PP::Holonomy_signature signature;
  PP::Signature_corrections corrections;
  std::unique_ptr<PP::Feature_cut_mesh<Point>> cut;
  std::unique_ptr<PP::Penner_triangulation> t;
  PP::Metric_targets targets;
  PP::Feature_constraints constraints;
  std::unique_ptr<PP::Metric_constraint_system> system;
};

/// the mesh of CGAL's data set, its automatic features, field and signature; `jitter` moves every
/// vertex of the refined mesh by up to that fraction of the bounding box diagonal (same seed).
inline std::unique_ptr<Pipeline> make_pipeline(const std::string& name, double jitter = 0.)
{
  auto p = std::make_unique<Pipeline>();
  PP::read_triangle_mesh(CGAL::data_file_path("meshes/" + name), p->mesh);
  PP::Feature_options options;
  options.source = PP::Feature_source::automatic;
  p->features = PP::compute_feature_structure(p->mesh, options);
  if (jitter > 0.) {
    const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(p->mesh);
    const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                      CGAL::square(box.zmax() - box.zmin()));
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-jitter * diagonal, jitter * diagonal);
    for (Mesh::Vertex_index v : p->mesh.vertices()) {
      const Point& q = p->mesh.point(v);
      p->mesh.point(v) = Point(q.x() + u(rng), q.y() + u(rng), q.z() + u(rng));
    }
  }
  const auto is_feature = PP::edge_is_feature_map(p->mesh);
  PP::Cross_field_options field_options;
  field_options.soft_directions = PP::salient_curvature_directions(p->mesh, is_feature);
  p->field = PP::compute_cross_field(p->mesh, is_feature, field_options);
  p->signature = PP::compute_holonomy_signature(p->mesh, is_feature, p->field);
  p->corrections = PP::correct_infeasible_signatures(p->mesh, is_feature, p->field, p->signature);
  p->cut = std::make_unique<PP::Feature_cut_mesh<Point>>(PP::build_feature_cut_mesh(p->mesh));
  p->t = std::make_unique<PP::Penner_triangulation>(p->cut->mesh);
  p->targets = PP::compute_feature_metric_targets(*p->t, *p->cut, p->mesh, p->signature, p->field, &p->corrections);
  p->constraints = PP::compute_feature_constraints(*p->t, *p->cut, p->mesh);
  p->system = std::make_unique<PP::Metric_constraint_system>(*p->t, p->targets, &p->constraints);
  return p;
}

/// angle of a triangle at the corner opposite side `a`, by the law of cosines
inline double corner_angle(double a, double b, double c)
{
  const double x = (b * b + c * c - a * a) / (2. * b * c);
  return std::acos(std::max(-1., std::min(1., x)));
}

/// the angle sum of every vertex of the current connectivity of `t`, from its coordinates alone
inline std::vector<double> law_of_cosines_angle_sums(const PP::Penner_triangulation& t)
{
  using C = PP::internal::Halfedge_connectivity;
  const C& c = t.connectivity();
  std::vector<double> sums(std::size_t(t.number_of_vertices()), 0.);
  auto length = [&](int h) { return std::exp(0.5 * t.lambda(C::edge(h))); };
  for (int h = 0; h < t.number_of_halfedges(); ++h) {
    // the corner opposite h is at target(next(h))
    const int n = c.next(h), p = c.next(n);
    sums[std::size_t(c.target(n))] += corner_angle(length(h), length(n), length(p));
  }
  return sums;
}

/// the length of the Sigma segment of `path` measured by unfolding its strip of faces into the plane
/// from the edge lengths (each face placed across an edge shared with a placed one) and taking the
/// distance between the start and the end vertex: the segment is straight, by symmetry.
inline double unfolded_segment_length(const PP::Penner_triangulation& t, const PP::Symmetry_line_path& path)
{
  using C = PP::internal::Halfedge_connectivity;
  const C& c = t.connectivity();
  auto length = [&](int h) { return std::exp(0.5 * t.lambda(C::edge(h))); };
  if (path.is_edge()) return length(path.sigma_halfedge);
  std::set<int> faces;
  for (int s : path.sides) faces.insert(c.face(s));
  for (int p : path.transverse) {
    faces.insert(c.face(p));
    faces.insert(c.face(C::opposite(p)));
  }
  // positions of the halfedge targets, per face
  std::map<int, std::array<double, 2>> position; // halfedge -> position of its target
  auto place_face = [&](int h, const std::array<double, 2>& from, const std::array<double, 2>& to) {
    // h runs from `from` to `to`; the third vertex lies to the left
    const int n = c.next(h), p = c.next(n);
    const double a = length(h), b = length(n), d = length(p);
    const double x = (a * a + d * d - b * b) / (2. * a), y = std::sqrt(std::max(0., d * d - x * x));
    const double ux = (to[0] - from[0]) / a, uy = (to[1] - from[1]) / a;
    position[h] = to;
    position[n] = {from[0] + x * ux - y * uy, from[1] + x * uy + y * ux};
    position[p] = from;
  };
  const int first = path.sides.front();
  place_face(first, {0., 0.}, {length(first), 0.});
  std::set<int> placed{c.face(first)};
  std::vector<int> stack{first};
  while (!stack.empty()) {
    const int h0 = stack.back();
    stack.pop_back();
    int h = h0;
    do {
      const int o = C::opposite(h);
      const int g = c.face(o);
      // only across the edges crossing Sigma and the trapezoid diagonals: a side can be glued to
      // itself (a strip of loops from the vertices of another Sigma curve)
      const bool inside = t.halfedge_type(h) == PP::crossing_symmetry || t.halfedge_type(h) == PP::virtual_diagonal;
      if (inside && faces.count(g) && !placed.count(g)) {
        // o runs from target(h) to source(h)
        place_face(o, position[h], position[c.prev(h)]);
        placed.insert(g);
        stack.push_back(o);
      }
      h = c.next(h);
    } while (h != h0);
  }
  // the start vertex is the source of the first side; the end vertex the Sigma apex of the last face
  const std::array<double, 2> start = position[c.prev(first)];
  const int last = path.sides.back();
  const std::array<double, 2> end = position[last];
  return std::hypot(end[0] - start[0], end[1] - start[1]);
}

} // namespace feature_solver_test

#endif // CGAL_PENNER_TEST_FEATURE_SOLVER_TEST_SUPPORT_H
