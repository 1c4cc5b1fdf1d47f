// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Weeks' flip algorithm on closed meshes: Ptolemy flips, Delaunay, flip-order independence,
// invariance of the angle sums of a fixed metric, Gauss-Bonnet.

#include "intrinsic_test_utilities.h"

#include <algorithm>

using namespace penner_test;
namespace PP = CGAL::Penner_parameterization;

namespace {

void expect_all_delaunay(const Triangulation& t)
{
  int failures = 0;
  for (int e = 0; e < t.number_of_edges(); ++e)
    if (!t.is_delaunay(e)) ++failures;
  EXPECT_EQ(failures, 0);
}

void expect_gauss_bonnet(const Triangulation& t, double tolerance)
{
  int nc = 0;
  const std::vector<int> component = face_components(t, nc);
  const std::vector<int> chi = euler_characteristics(t, component, nc);
  const std::vector<double> sums = t.vertex_angle_sums();
  std::vector<double> curvature(nc, 0.);
  for (int v = 0; v < t.number_of_vertices(); ++v)
    curvature[component[t.connectivity().face(t.connectivity().vertex_halfedge(v))]] += 2. * pi - sums[v];
  for (int c = 0; c < nc; ++c) EXPECT_NEAR(curvature[c], 2. * pi * chi[c], tolerance) << "component " << c;
}

} // namespace

TEST(IntrinsicDelaunay, PtolemyFlipFollowedByItsReverseRestoresLambda)
{
  const Mesh tm = load_mesh("sphere.off");
  Triangulation t(tm);
  t.reset(perturbed(t, 1.0, 7));
  const std::vector<double> before = t.lambdas();
  const auto connectivity_before = t.connectivity();
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const int h = std::uniform_int_distribution<int>(0, t.number_of_halfedges() - 1)(rng);
    const double l = t.lambda(h / 2);
    ASSERT_TRUE(t.flip_ccw(h));
    EXPECT_NE(t.lambda(h / 2), l);
    ASSERT_TRUE(t.flip_cw(h));
    EXPECT_NEAR(t.lambda(h / 2), l, 1e-12 * std::max(1., std::abs(l)));
  }
  for (int h = 0; h < t.number_of_halfedges(); ++h) {
    EXPECT_EQ(t.connectivity().next(h), connectivity_before.next(h));
    EXPECT_EQ(t.connectivity().target(h), connectivity_before.target(h));
  }
  // a whole Delaunay flip sequence undone in reverse restores every coordinate
  const PP::Delaunay_result r = t.make_delaunay();
  EXPECT_TRUE(r.success);
  EXPECT_GT(r.flips, 0u);
  t.undo_flips();
  double err = 0.;
  for (int e = 0; e < t.number_of_edges(); ++e) err = std::max(err, std::abs(t.lambda(e) - before[e]));
  EXPECT_LE(err, 1e-12);
  EXPECT_TRUE(t.flip_sequence().flips.empty());
}

TEST(IntrinsicDelaunay, ThreeCcwFlipsAreOneCwFlip)
{
  const Mesh tm = load_mesh("icosahedron.off");
  Triangulation a(tm), b(tm);
  ASSERT_TRUE(a.flip_ccw(4) && a.flip_ccw(4) && a.flip_ccw(4));
  ASSERT_TRUE(b.flip_cw(4));
  EXPECT_NEAR(a.lambda(2), b.lambda(2), 1e-13);
  for (int h = 0; h < a.number_of_halfedges(); ++h) EXPECT_EQ(a.connectivity().next(h), b.connectivity().next(h));
}

TEST(IntrinsicDelaunay, DelaunayHoldsOnEveryEdge)
{
  for (const char* name : {"sphere.off", "eight.off", "helmet.off"}) {
    SCOPED_TRACE(name);
    const Mesh tm = load_mesh(name);
    Triangulation t(tm);
    t.reset(perturbed(t, 1.5, 3));
    const PP::Delaunay_result r = t.make_delaunay();
    EXPECT_TRUE(r.success);
    EXPECT_GT(r.flips, 100u);
    expect_all_delaunay(t);
    double worst = 0.;
    for (int e = 0; e < t.number_of_edges(); ++e) worst = std::min(worst, t.delaunay_value(e));
    EXPECT_GE(worst, -1e-10);
    // Delaunay Penner coordinates satisfy the triangle inequality (no broken triangle)
    std::vector<double> angle;
    EXPECT_EQ(t.corner_angles(angle), 0u);
    expect_gauss_bonnet(t, 1e-8);
  }
}

TEST(IntrinsicDelaunay, IterationCapIsReported)
{
  const Mesh tm = load_mesh("sphere.off");
  Triangulation t(tm);
  t.reset(perturbed(t, 1.5, 3));
  PP::Delaunay_options options;
  options.max_flips = 5;
  const PP::Delaunay_result r = t.make_delaunay(options);
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.reached_flip_limit);
  EXPECT_EQ(r.flips, 5u);
}

TEST(IntrinsicDelaunay, FlipOrderDoesNotChangeTheDelaunayMetric)
{
  const Mesh tm = load_mesh("helmet.off");
  Triangulation a(tm), b(tm);
  const Eigen::VectorXd x = perturbed(a, 2.0, 5);
  a.reset(x);
  b.reset(x);
  PP::Delaunay_options oa, ob;
  ob.shuffle_seed = 12345;
  const PP::Delaunay_result ra = a.make_delaunay(oa), rb = b.make_delaunay(ob);
  ASSERT_TRUE(ra.success && rb.success);
  // different orders really were taken
  bool same_sequence = a.flip_sequence().flips.size() == b.flip_sequence().flips.size();
  for (std::size_t i = 0; same_sequence && i < a.flip_sequence().flips.size(); ++i)
    same_sequence = a.flip_sequence().flips[i].halfedge == b.flip_sequence().flips[i].halfedge;
  EXPECT_FALSE(same_sequence);
  std::vector<double> la = a.lambdas(), lb = b.lambdas();
  std::sort(la.begin(), la.end());
  std::sort(lb.begin(), lb.end());
  double err = 0.;
  for (std::size_t i = 0; i < la.size(); ++i) err = std::max(err, std::abs(la[i] - lb[i]));
  EXPECT_LE(err, 1e-10);
  const std::vector<double> sa = a.vertex_angle_sums(), sb = b.vertex_angle_sums();
  for (std::size_t v = 0; v < sa.size(); ++v) EXPECT_NEAR(sa[v], sb[v], 1e-10);
}

TEST(IntrinsicDelaunay, PennerCoordinatesOfTheInputKeepItsAngleSums)
{
  // torus, double torus, genus 3
  for (const char* name : {"pipe.off", "eight.off", "joint.off", "helmet.off", "elephant.off"}) {
    SCOPED_TRACE(name);
    const Mesh tm = load_mesh(name);
    Triangulation t(tm);
    const std::vector<double> embedded = embedded_angle_sums(tm);
    const std::vector<double> before = t.vertex_angle_sums();
    t.reset();
    const PP::Delaunay_result r = t.make_delaunay();
    ASSERT_TRUE(r.success);
    const std::vector<double> after = t.vertex_angle_sums();
    double err = 0.;
    for (std::size_t v = 0; v < after.size(); ++v) err = std::max(err, std::abs(after[v] - embedded[v]));
    EXPECT_LE(err, 1e-10);
    expect_all_delaunay(t);
    expect_gauss_bonnet(t, 1e-8);
    if (std::string(name) == "helmet.off") {
      // on a non-Delaunay input the Penner coordinates are not the log lengths (manual, section PennerInitialCoordinates),
      // and the angle sums on the input connectivity are not those of the metric
      double diff = 0.;
      for (std::size_t v = 0; v < before.size(); ++v) diff = std::max(diff, std::abs(before[v] - embedded[v]));
      EXPECT_GT(diff, 1e-2);
    }
    EXPECT_GT(t.construction_flips(), 0u);
  }
}

TEST(IntrinsicDelaunay, RecordedSequenceReplaysOnTheSameCoordinates)
{
  const Mesh tm = load_mesh("eight.off");
  Triangulation t(tm), u(tm);
  const Eigen::VectorXd x = perturbed(t, 1.0, 21);
  t.reset(x);
  t.make_delaunay();
  const PP::Flip_sequence sequence = t.flip_sequence();
  u.reset(x);
  u.replay_flips(sequence);
  for (int e = 0; e < t.number_of_edges(); ++e) EXPECT_EQ(t.lambda(e), u.lambda(e));
  for (int h = 0; h < t.number_of_halfedges(); ++h) EXPECT_EQ(t.connectivity().next(h), u.connectivity().next(h));
}

TEST(IntrinsicDelaunay, FlipObserverSeesEveryFlipBeforeIt)
{
  const Mesh tm = load_mesh("sphere.off");
  Triangulation t(tm);
  t.reset(perturbed(t, 1.0, 2));
  std::size_t calls = 0;
  bool before_flip = true;
  t.set_flip_observer([&](int h, bool clockwise) {
    ++calls;
    // called before the flip is applied and recorded
    before_flip = before_flip && !clockwise && t.flip_sequence().flips.size() + 1 == calls && h >= 0;
  });
  const PP::Delaunay_result r = t.make_delaunay();
  EXPECT_EQ(calls, r.flips);
  EXPECT_TRUE(before_flip);
  t.set_flip_observer(nullptr);
}
