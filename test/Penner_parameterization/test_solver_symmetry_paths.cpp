// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Symmetry-line paths and the length rows of eq. (16): the strips t0 q1 ... t1 that replace flipped
// Sigma edges, their lengths against an unfolding of the strip, their independence of the
// triangulation (Euclidean flips), and the gradient of appendix A against finite differences.

#include "feature_solver_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

namespace {

using namespace feature_solver_test;

std::string describe(const PP::Penner_triangulation& t, const PP::Symmetry_line_path& path)
{
  using C = PP::internal::Halfedge_connectivity;
  const C& c = t.connectivity();
  std::ostringstream s;
  s << path.number_of_segments() << " segments from " << path.start_vertex << " to " << path.end_vertex << ":";
  for (std::size_t m = 0; m < path.sides.size(); ++m) {
    const int h = path.sides[m];
    s << " [side " << c.source(h) << "->" << c.target(h) << " type " << int(t.halfedge_type(h)) << " l "
      << std::exp(0.5 * t.lambda(C::edge(h))) << " seg " << path.segment_lengths[m];
    if (m < path.transverse.size()) {
      const int p = path.transverse[m];
      s << " | transverse " << c.source(p) << "->" << c.target(p) << " type " << int(t.halfedge_type(p)) << " l "
        << std::exp(0.5 * t.lambda(C::edge(p)));
    }
    s << "]";
  }
  return s.str();
}

// every triangle strictly satisfies the triangle inequality, with finite positive lengths
bool all_triangles_proper(const PP::Penner_triangulation& t)
{
  using C = PP::internal::Halfedge_connectivity;
  const C& c = t.connectivity();
  for (int f = 0; f < t.number_of_faces(); ++f) {
    const int h = c.face_halfedge(f);
    const double a = std::exp(0.5 * t.lambda(C::edge(h))), b = std::exp(0.5 * t.lambda(C::edge(c.next(h)))),
                 d = std::exp(0.5 * t.lambda(C::edge(c.prev(h))));
    if (!(a > 0. && b > 0. && d > 0.) || !std::isfinite(a + b + d)) return false;
    const double s = a + b + d;
    if (!(b + d - a > 1e-6 * s && a + d - b > 1e-6 * s && a + b - d > 1e-6 * s)) return false;
  }
  return true;
}

// the solved metric of joint, where the Delaunay flips replaced Sigma edges by strips
struct Solved
{
  std::unique_ptr<Pipeline> p;
  Eigen::VectorXd lambda;
};

Solved solved(const std::string& name)
{
  Solved s;
  s.p = make_pipeline(name);
  PP::Feature_solve_options options;
  const PP::Feature_metric_result r = PP::solve_feature_aligned_metric(*s.p->system, options);
  EXPECT_TRUE(r.has_metric()) << PP::to_string(r.status) << " " << r.message;
  s.lambda = r.lambda;
  return s;
}

// In Del(M, lambda0) of the embedded metric every path is traced, single edges or strips, and the two
// sides of every feature edge have the same length.
TEST(Symmetry_paths, EmbeddedMetricHasEqualSides)
{
  auto p = make_pipeline("joint.off");
  Eigen::VectorXd F;
  const PP::Metric_evaluation e = p->system->evaluate(p->t->initial_coordinates(), F);
  ASSERT_EQ(p->system->paths().size(), 2 * p->constraints.length_pairs.size());
  EXPECT_EQ(e.degenerate_paths + e.broken_paths, 0u);
  for (const PP::Symmetry_line_path& path : p->system->paths()) {
    ASSERT_EQ(path.status, PP::Symmetry_line_path::Status::ok) << path.problem;
    if (path.is_edge()) EXPECT_EQ(path.number_of_segments(), 1u);
    else EXPECT_EQ(path.transverse.size() + 1, path.sides.size());
  }
  // the two sides of every feature edge have the same length in the embedded metric
  for (std::size_t r = 0; r < p->constraints.length_pairs.size(); ++r)
    EXPECT_NEAR(F[p->system->number_of_rows() - p->system->number_of_length_rows() + Eigen::Index(r)], 0., 1e-12);
}

TEST(Symmetry_paths, StripLengthsMatchAnUnfoldingOfTheStrip)
{
  const Solved s = solved("joint.off");
  Eigen::VectorXd F;
  const PP::Metric_evaluation e = s.p->system->evaluate(s.lambda, F);
  EXPECT_GT(e.multi_segment_paths, 0u);
  std::size_t strips = 0, trapezoids = 0;
  for (const PP::Symmetry_line_path& path : s.p->system->paths()) {
    ASSERT_EQ(path.status, PP::Symmetry_line_path::Status::ok) << path.problem;
    const double unfolded = unfolded_segment_length(*s.p->t, path);
    EXPECT_NEAR(path.length, unfolded, 1e-9 * unfolded) << describe(*s.p->t, path);
    if (!path.is_edge()) {
      ++strips;
      trapezoids += path.number_of_segments() - 2;
    }
  }
  EXPECT_GT(strips, 0u);
  std::cout << "joint: " << strips << " strips, " << trapezoids << " trapezoids\n";
}

// Euclidean symmetric flips keep the metric: every Sigma segment keeps its length while its strip
// changes (Sigma edges become crossings, edges at Sigma vertices become trapezoid diagonals).
TEST(Symmetry_paths, SegmentLengthsDoNotDependOnTheTriangulation)
{
  auto p = make_pipeline("joint.off");
  PP::Penner_triangulation& t = *p->t;
  // Penner coordinates are edge lengths on a Delaunay triangulation only: start from Del(M, lambda0)
  t.reset(t.initial_coordinates());
  ASSERT_TRUE(t.make_delaunay().success);
  std::vector<std::pair<int, int>> ends;
  for (const PP::Feature_length_pair& pair : p->constraints.length_pairs)
    for (int h : {pair.first_halfedge, pair.second_halfedge})
      ends.emplace_back(t.initial_connectivity().source(h), t.initial_connectivity().target(h));
  std::vector<double> before;
  for (const auto& e : ends) before.push_back(PP::trace_symmetry_line_path(t, e.first, e.second).length);

  using C = PP::internal::Halfedge_connectivity;
  std::mt19937 rng(3);
  std::size_t flips = 0;
  const std::vector<double> initial_sums = t.vertex_angle_sums();
  std::size_t refused = 0, broken = 0, changed = 0;
  std::vector<double> initial_angles;
  const std::size_t initial_broken = t.corner_angles(initial_angles);
  const C& c = t.connectivity();
  auto length = [&](int h) { return std::exp(0.5 * t.lambda(C::edge(h))); };
  for (int attempt = 0; attempt < 20000 && flips < 600; ++attempt) {
    // edges near the symmetry line: a Sigma vertex at one end
    const int e = std::uniform_int_distribution<int>(0, t.number_of_edges() - 1)(rng);
    const int h = 2 * e;
    if (!t.is_symmetry_line_vertex(c.target(h)) && !t.is_symmetry_line_vertex(c.source(h)) &&
        t.halfedge_type(h) != PP::crossing_symmetry)
      continue;
    if (t.halfedge_type(h) == PP::virtual_diagonal || t.halfedge_type(h) == PP::second_sheet) continue;
    // convex quad: the corners at both ends sum below pi, so the Euclidean flip stays inside
    const int a = c.next(h), b = c.next(a), o = C::opposite(h), d = c.next(o), f = c.next(d);
    if (c.face(h) == c.face(o)) continue;
    const double at_source = corner_angle(length(a), length(b), length(h)) + corner_angle(length(f), length(o), length(d));
    const double at_target = corner_angle(length(b), length(h), length(a)) + corner_angle(length(d), length(f), length(o));
    if (!(at_source < CGAL_PI - 0.05 && at_target < CGAL_PI - 0.05)) continue;
    // on a copy first: the follow-up flips of the symmetric table must keep the metric too (every
    // triangle valid, every vertex angle sum unchanged)
    PP::Penner_triangulation trial = t;
    if (!trial.flip_symmetric(e, PP::Flip_kind::euclidean)) { ++refused; continue; }
    std::vector<double> angles;
    if (trial.corner_angles(angles) > initial_broken || !all_triangles_proper(trial)) { ++broken; continue; }
    const std::vector<double> sums = trial.vertex_angle_sums();
    bool same = true;
    for (std::size_t v = 0; v < sums.size(); ++v) same = same && std::abs(sums[v] - initial_sums[v]) < 1e-9;
    if (!same) { ++changed; continue; }
    t = trial;
    ++flips;
    ASSERT_EQ(t.check_reflection_structure(), "");
  }
  std::cout << "initially " << initial_broken << " broken triangles; " << flips << " Euclidean flips kept; rejected: " << refused << " refused, " << broken
            << " with a broken triangle, " << changed << " changing an angle sum\n";
  ASSERT_GT(flips, 100u);
  std::size_t strips = 0;
  for (std::size_t k = 0; k < ends.size(); ++k) {
    const PP::Symmetry_line_path path = PP::trace_symmetry_line_path(t, ends[k].first, ends[k].second);
    ASSERT_EQ(path.status, PP::Symmetry_line_path::Status::ok) << path.problem;
    if (!path.is_edge()) ++strips;
    EXPECT_NEAR(path.length, before[k], 1e-12 * before[k]) << "path " << k << ": " << describe(t, path);
  }
  EXPECT_GT(strips, 10u);
}

// d(2 ln l)/d lambda0 (appendix A, chained through the flip Jacobian) against central differences,
// at a solved metric whose Delaunay triangulation has strips of several segments.
TEST(Symmetry_paths, LengthRowGradientMatchesFiniteDifferences)
{
  const Solved s = solved("joint.off");
  PP::Metric_constraint_system& system = *s.p->system;
  Eigen::VectorXd F, Fp, Fm;
  Eigen::SparseMatrix<double> J;
  const PP::Metric_evaluation e = system.evaluate(s.lambda, F, &J);
  ASSERT_GT(e.multi_segment_paths, 0u);
  const Eigen::Index first_length = system.number_of_rows() - system.number_of_length_rows();
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0., 1.);
  const double h = 1e-6;
  double worst = 0.;
  for (int k = 0; k < 4; ++k) {
    Eigen::VectorXd direction(s.lambda.size());
    for (Eigen::Index i = 0; i < direction.size(); ++i) direction[i] = n(rng);
    direction.normalize();
    system.evaluate(s.lambda + h * direction, Fp);
    system.evaluate(s.lambda - h * direction, Fm);
    const Eigen::VectorXd fd = (Fp - Fm) / (2. * h);
    const Eigen::VectorXd exact = J * direction;
    for (Eigen::Index r = first_length; r < F.size(); ++r) worst = std::max(worst, std::abs(fd[r] - exact[r]));
    // the angle rows too, for the same metric
    EXPECT_LT((fd - exact).head(first_length).cwiseAbs().maxCoeff(), 1e-6);
  }
  EXPECT_LT(worst, 1e-6);
  std::cout << "length rows: worst finite-difference error " << worst << "\n";
}

// A Ptolemy flip of a Sigma edge i-j whose sheet-one triangle (i, j, k) has l(jk) >= l(ij) gives the
// crossing k-R(k) the length 2 l(ik) l(jk) / l(ij) >= 2 l(ik): the triangle t0 has a segment of length
// zero. The trace reports it (no division by zero, no NaN), and the gradient is never asked for it.
TEST(Symmetry_paths, ZeroLengthSegmentIsReported)
{
  auto p = make_pipeline("joint.off");
  PP::Penner_triangulation& t = *p->t;
  using C = PP::internal::Halfedge_connectivity;
  t.reset(t.initial_coordinates());
  const C& c = t.connectivity();
  auto length = [&](int h) { return std::exp(0.5 * t.lambda(C::edge(h))); };
  bool found = false;
  for (const PP::Feature_length_pair& pair : p->constraints.length_pairs) {
    const int h = pair.first_halfedge; // i -> j, its sheet-one face (i, j, k) on the left
    if (length(c.next(h)) < length(h)) continue;
    const int i = c.source(h), j = c.target(h);
    ASSERT_TRUE(t.flip_symmetric(C::edge(h)));
    const PP::Symmetry_line_path path = PP::trace_symmetry_line_path(t, i, j);
    EXPECT_EQ(path.status, PP::Symmetry_line_path::Status::degenerate_segment) << PP::to_string(path.status);
    EXPECT_EQ(path.number_of_segments(), 2u);
    EXPECT_EQ(path.segment_lengths.front(), 0.);
    EXPECT_TRUE(std::isfinite(path.length));
    EXPECT_FALSE(path.problem.empty());
    found = true;
    break;
  }
  EXPECT_TRUE(found) << "no Sigma edge of joint with l(jk) >= l(ij)";
}

// cheese (genus 133, many thin walls): in Del(M, lambda0) some Sigma vertices have valence one inside
// a self-folded t0 whose side is the previous Sigma edge and whose base is a loop from the previous
// Sigma vertex; and loops from one Sigma curve cross another. Every path is traced all the same.
TEST(Symmetry_paths, EveryPathIsTracedOnCheese)
{
  auto p = make_pipeline("cheese.off");
  Eigen::VectorXd F;
  const PP::Metric_evaluation e = p->system->evaluate(p->t->initial_coordinates(), F);
  EXPECT_EQ(e.broken_paths, 0u);
  EXPECT_EQ(e.degenerate_paths, 0u);
  EXPECT_TRUE(F.allFinite());
  std::size_t self_folded = 0;
  for (const PP::Symmetry_line_path& path : p->system->paths()) {
    ASSERT_EQ(path.status, PP::Symmetry_line_path::Status::ok) << path.problem;
    if (!path.is_edge() && p->t->halfedge_type(PP::internal::Halfedge_connectivity::opposite(path.sides.front())) ==
                             PP::first_sheet)
      ++self_folded;
  }
  EXPECT_GT(self_folded, 0u);
  std::cout << "cheese: " << e.multi_segment_paths << " strips, " << self_folded << " beginning with a self-folded t0\n";
}

} // namespace
