// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Loops on the package's Penner triangulation: the bases are built on its initial connectivity (closed
// mesh, and symmetric double cover of a mesh with boundary), the loops follow its recorded Delaunay
// flip sequence (Ptolemy flips, cw mirror flips and the symmetric follow-up flips) through
// `replay_flips`, and their holonomy for the Delaunay metric of the true Penner coordinates equals
// their holonomy for the embedded metric on the initial connectivity: both are the same metric.

#include "intrinsic_test_utilities.h"
#include "loops_test_support.h"

#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>
#include <CGAL/Penner_parameterization/intrinsic/holonomy.h>
#include <CGAL/Penner_parameterization/intrinsic/homology_basis.h>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

namespace {

namespace PP = CGAL::Penner_parameterization;
using loops_test::Connectivity;
using loops_test::Dual_loop_set;
using loops_test::Dual_segment;
using Mesh = penner_test::Mesh;

// Edge lengths of the embedded metric on the initial connectivity of `t`, through the source vertices
// (a vertex and its mirror have the same source vertex, hence the same position).
std::vector<double> embedded_lengths(const PP::Penner_triangulation& t, const Mesh& tm)
{
  const Connectivity& c = t.connectivity();
  std::vector<double> lengths(c.number_of_edges());
  for (int e = 0; e < c.number_of_edges(); ++e) {
    const auto& p = tm.point(Mesh::Vertex_index(t.source_vertex(c.source(2 * e))));
    const auto& q = tm.point(Mesh::Vertex_index(t.source_vertex(c.target(2 * e))));
    lengths[e] = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, q)));
  }
  return lengths;
}

bool same_connectivity(const Connectivity& a, const Connectivity& b)
{
  if (a.number_of_halfedges() != b.number_of_halfedges()) return false;
  for (int h = 0; h < a.number_of_halfedges(); ++h)
    if (a.next(h) != b.next(h) || a.target(h) != b.target(h) || a.face(h) != b.face(h)) return false;
  return true;
}

// Builds the loops on the initial connectivity, replays the Delaunay flips on a copy, and checks the
// holonomies (and vertex angle sums) against the embedded metric.
void check_holonomy_through_delaunay(PP::Penner_triangulation& t, const Mesh& tm,
                                     const std::vector<std::vector<int>>& loop_entries, int expected_flips_at_least,
                                     int expected_cw_flips_at_least = 0)
{
  Connectivity c = t.connectivity();
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, loop_entries);
  ASSERT_EQ(loops.check_validity(c), "");
  const Eigen::VectorXd embedded =
    PP::holonomy_constraint_values(c, loops, loops_test::corner_angles(c, embedded_lengths(t, tm)));

  t.reset();
  const auto result = t.make_delaunay();
  ASSERT_TRUE(result.success);
  const auto& flips = t.flip_sequence().flips;
  EXPECT_GE(static_cast<int>(flips.size()), expected_flips_at_least);
  int cw = 0;
  for (const auto& r : flips) cw += r.clockwise;
  EXPECT_GE(cw, expected_cw_flips_at_least);
  ASSERT_TRUE(loops.replay_flips(c, flips));
  ASSERT_TRUE(same_connectivity(c, t.connectivity()));
  ASSERT_EQ(loops.check_validity(c), "");

  std::vector<double> angles;
  EXPECT_EQ(t.corner_angles(angles), 0u);
  const Eigen::VectorXd delaunay = PP::holonomy_constraint_values(c, loops, angles);
  for (Eigen::Index r = 0; r < embedded.size(); ++r)
    EXPECT_NEAR(delaunay[r], embedded[r], 1e-9) << (r < c.number_of_vertices() ? "vertex " : "loop row ") << r;
  // the vertex rows agree with the triangulation's own angle sums
  const std::vector<double> sums = t.vertex_angle_sums();
  for (int v = 0; v < c.number_of_vertices(); ++v) EXPECT_NEAR(delaunay[v], sums[v], 1e-12);
}

TEST(Loops_penner_triangulation, ClosedMeshLoopsFollowTheDelaunayFlips)
{
  for (const char* name : {"pipe.off", "eight.off", "helmet.off"}) {
    SCOPED_TRACE(name);
    const Mesh tm = penner_test::load_mesh(name);
    PP::Penner_triangulation t(tm);
    ASSERT_FALSE(t.is_double_cover());
    const PP::Homology_basis basis = PP::compute_homology_basis(t.connectivity());
    ASSERT_EQ(basis.loops.size() % 2, 0u);
    ASSERT_GE(basis.loops.size(), 2u);
    check_holonomy_through_delaunay(t, tm, basis.loops, 1);
  }
}

// Faces of `tm` with pairwise disjoint vertex sets, by a stride through the face list.
std::vector<int> separated_faces(const Mesh& tm, int count)
{
  std::set<int> used;
  std::vector<int> chosen;
  const int nf = static_cast<int>(num_faces(tm));
  for (int start = 0; static_cast<int>(chosen.size()) < count && start < nf; start += nf / count + 1) {
    for (int f = start; f < nf; ++f) {
      bool ok = true;
      std::vector<int> vs;
      for (auto v : CGAL::vertices_around_face(tm.halfedge(Mesh::Face_index(f)), tm)) {
        vs.push_back(static_cast<int>(v));
        ok = ok && !used.count(static_cast<int>(v));
      }
      if (!ok) continue;
      used.insert(vs.begin(), vs.end());
      chosen.push_back(f);
      break;
    }
  }
  return chosen;
}

TEST(Loops_penner_triangulation, DoubleCoverLoopsFollowTheSymmetricDelaunayFlips)
{
  const Mesh torus = penner_test::load_mesh("pipe.off");
  const Mesh tm = penner_test::with_holes(torus, separated_faces(torus, 3));
  PP::Penner_triangulation t(tm);
  ASSERT_TRUE(t.is_double_cover());
  const Connectivity& c0 = t.connectivity();
  const std::vector<int> reflection = t.reflection_map();
  std::vector<int> sheet(c0.number_of_faces());
  for (int f = 0; f < c0.number_of_faces(); ++f) sheet[f] = t.is_initial_first_sheet_face(f) ? 0 : 1;
  for (int e = 0; e < c0.number_of_edges(); ++e)
    ASSERT_EQ(PP::is_symmetry_line_halfedge(reflection, 2 * e), t.is_symmetry_line_edge(e));

  const PP::Homology_basis basis = PP::compute_sheet_homology_basis(c0, reflection, sheet);
  ASSERT_EQ(basis.loops.size(), 2u);
  const PP::Feature_component_loops features = PP::compute_feature_component_loops(c0, reflection, sheet);
  ASSERT_EQ(features.status, PP::Feature_component_loops::Status::success);
  ASSERT_EQ(features.loops.size(), 2u);
  std::vector<std::vector<int>> all = basis.loops;
  for (const auto& loop : basis.loops) {
    std::vector<int> mirrored;
    for (int h : loop) mirrored.push_back(reflection[h]);
    all.push_back(mirrored);
  }
  all.insert(all.end(), features.loops.begin(), features.loops.end());
  check_holonomy_through_delaunay(t, tm, all, 1, 1);
}

// With perturbed Penner coordinates the Delaunay connectivity is far from the initial one (crossing
// edges and virtual diagonals of the symmetric flip table appear); the replayed loops stay valid and,
// since the flips come in mirror pairs, each feature-component loop stays R-symmetric.
TEST(Loops_penner_triangulation, DoubleCoverLoopsStaySymmetricForPerturbedCoordinates)
{
  const Mesh torus = penner_test::load_mesh("pipe.off");
  const Mesh tm = penner_test::with_holes(torus, separated_faces(torus, 3));
  PP::Penner_triangulation t(tm);
  const Connectivity initial = t.connectivity();
  const std::vector<int> reflection = t.reflection_map();
  std::vector<int> sheet(initial.number_of_faces());
  for (int f = 0; f < initial.number_of_faces(); ++f) sheet[f] = t.is_initial_first_sheet_face(f) ? 0 : 1;
  const PP::Feature_component_loops features = PP::compute_feature_component_loops(initial, reflection, sheet);
  ASSERT_EQ(features.loops.size(), 2u);
  for (unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    t.reset(penner_test::perturbed(t, 0.5, seed));
    ASSERT_TRUE(t.make_delaunay().success);
    Connectivity c = initial;
    Dual_loop_set loops(c.number_of_halfedges());
    PP::add_loops(loops, c, features.loops);
    ASSERT_TRUE(loops.replay_flips(c, t.flip_sequence().flips));
    ASSERT_TRUE(same_connectivity(c, t.connectivity()));
    ASSERT_EQ(loops.check_validity(c), "");
    const std::vector<int>& r = t.reflection_map();
    int virtual_crossings = 0;
    for (int l = 0; l < loops.number_of_loops(); ++l) {
      // The edges the loop crosses, in order, and the mirror images of that sequence reversed, both
      // without the virtual diagonals: a symmetric trapezoid is symmetric as a quad, but its diagonal is
      // not (R maps it to the other diagonal), so only the crossings of its sides can be compared.
      std::vector<int> crossed, mirrored;
      for (int h : loops.entry_halfedges(l)) {
        if (t.halfedge_type(h) == 4) { ++virtual_crossings; continue; }
        crossed.push_back(Connectivity::edge(h));
        mirrored.push_back(Connectivity::edge(r[h]));
      }
      std::reverse(mirrored.begin(), mirrored.end());
      const std::size_t n = crossed.size();
      bool symmetric = false;
      for (std::size_t shift = 0; shift < n && !symmetric; ++shift) {
        symmetric = true;
        for (std::size_t i = 0; i < n && symmetric; ++i) symmetric = crossed[(i + shift) % n] == mirrored[i];
      }
      EXPECT_TRUE(symmetric) << "loop " << l << " with " << n << " side crossings";
    }
    RecordProperty("virtual_diagonal_crossings_" + std::to_string(seed), virtual_crossings);
  }
}

// The loops can follow the flips live through the triangulation's flip observer (called before every
// atomic flip on the unflipped connectivity), with the same result as replaying the sequence.
TEST(Loops_penner_triangulation, FlipObserverKeepsLoopsInStep)
{
  const Mesh torus = penner_test::load_mesh("pipe.off");
  const Mesh tm = penner_test::with_holes(torus, separated_faces(torus, 3));
  PP::Penner_triangulation t(tm);
  const Connectivity initial = t.connectivity();
  std::vector<int> sheet(initial.number_of_faces());
  for (int f = 0; f < initial.number_of_faces(); ++f) sheet[f] = t.is_initial_first_sheet_face(f) ? 0 : 1;
  const PP::Feature_component_loops features = PP::compute_feature_component_loops(initial, t.reflection_map(), sheet);
  const PP::Homology_basis basis = PP::compute_sheet_homology_basis(initial, t.reflection_map(), sheet);

  for (unsigned seed : {4u, 5u}) {
    SCOPED_TRACE(seed);
    t.reset(penner_test::perturbed(t, 0.5, seed));
    Dual_loop_set live(initial.number_of_halfedges());
    PP::add_loops(live, t.connectivity(), basis.loops);
    PP::add_loops(live, t.connectivity(), features.loops);
    t.set_flip_observer([&](int h, bool clockwise) { live.update_before_flip(t.connectivity(), h, clockwise); });
    ASSERT_TRUE(t.make_delaunay().success);
    t.set_flip_observer(nullptr);
    ASSERT_EQ(live.check_validity(t.connectivity()), "");

    Connectivity c = initial;
    Dual_loop_set replayed(c.number_of_halfedges());
    PP::add_loops(replayed, c, basis.loops);
    PP::add_loops(replayed, c, features.loops);
    ASSERT_TRUE(replayed.replay_flips(c, t.flip_sequence().flips));
    for (int l = 0; l < live.number_of_loops(); ++l) EXPECT_EQ(live.segments(l), replayed.segments(l));

    // and the constraint matrix of the Delaunay connectivity evaluates the loops' holonomy
    std::vector<double> angles;
    t.corner_angles(angles);
    const Eigen::SparseMatrix<double> C = PP::holonomy_constraint_matrix(t.connectivity(), live);
    const Eigen::Map<const Eigen::VectorXd> alpha(angles.data(), static_cast<Eigen::Index>(angles.size()));
    EXPECT_LT((C * alpha - PP::holonomy_constraint_values(t.connectivity(), live, angles)).norm(), 1e-10);
  }
}

// Rows of the angle system of one symmetric double cover: one per independent vertex (a vertex and its
// mirror share a row), less the dropped vertex, then the loops. Returns the vertex row map.
std::vector<int> independent_vertex_rows(const PP::Penner_triangulation& t, int& number_of_rows)
{
  const int nv = t.number_of_vertices();
  std::vector<int> rows(nv, -1);
  number_of_rows = 0;
  int dropped = -1;
  for (int v = 0; v < nv; ++v) {
    const int rep = std::min(v, t.vertex_reflection(v));
    if (rep != v) continue;
    // drop the first vertex off the symmetry line (Gauss-Bonnet makes one row redundant)
    if (dropped < 0 && !t.is_symmetry_line_vertex(v)) { dropped = v; continue; }
    rows[v] = number_of_rows++;
  }
  for (int v = 0; v < nv; ++v) rows[v] = rows[std::min(v, t.vertex_reflection(v))];
  return rows;
}

// A dual loop in sheet 0 parallel to a boundary loop (given by its boundary halfedges in order): around
// each boundary vertex it crosses the interior edges between the two boundary edges, turning clockwise
// inside sheet 0 as the boundary walk does.
std::vector<int> boundary_parallel_loop(const Connectivity& c, const std::vector<int>& boundary)
{
  std::vector<int> entries;
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    const int next_boundary = boundary[(i + 1) % boundary.size()];
    for (int h = c.next(boundary[i]); h != next_boundary; h = c.next(Connectivity::opposite(h)))
      entries.push_back(Connectivity::opposite(h));
  }
  return entries;
}

int numerical_rank(const Eigen::MatrixXd& m)
{
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
  qr.setThreshold(1e-9);
  return static_cast<int>(qr.rank());
}

// The Jacobian of the angle system in Penner coordinates, J = C * d alpha / d lambda0, has full row rank
// with the loops of this package (V - 1 vertex rows, 2g sheet loops, N_b - 1 feature-component loops),
// which Newton's (J J^T) solve needs (manual, section PennerDualLoops); adding the mirrored sheet loops (the "4g
// instead of 2g" mistake) or boundary-following loops makes it rank deficient.
TEST(Loops_penner_triangulation, ConstraintJacobianHasFullRowRank)
{
  const Mesh torus = penner_test::load_mesh("pipe.off");
  const Mesh tm = penner_test::with_holes(torus, separated_faces(torus, 3));
  PP::Penner_triangulation t(tm);
  const Connectivity initial = t.connectivity();
  const std::vector<int> reflection = t.reflection_map();
  std::vector<int> sheet(initial.number_of_faces());
  for (int f = 0; f < initial.number_of_faces(); ++f) sheet[f] = t.is_initial_first_sheet_face(f) ? 0 : 1;
  const PP::Homology_basis basis = PP::compute_sheet_homology_basis(initial, reflection, sheet);
  const PP::Feature_component_loops features = PP::compute_feature_component_loops(initial, reflection, sheet);
  Dual_loop_set loops(initial.number_of_halfedges());
  PP::add_loops(loops, initial, basis.loops);
  PP::add_loops(loops, initial, features.loops);
  for (const auto& loop : basis.loops) {
    std::vector<int> mirrored;
    for (int h : loop) mirrored.push_back(reflection[h]);
    loops.add_loop(initial, mirrored);
  }
  ASSERT_EQ(loops.number_of_loops(), 6);
  for (const auto& boundary : features.boundary_loops) loops.add_loop(initial, boundary_parallel_loop(initial, boundary));
  ASSERT_EQ(loops.number_of_loops(), 9);

  t.reset(t.initial_coordinates(), true);
  t.set_flip_observer([&](int h, bool clockwise) { loops.update_before_flip(t.connectivity(), h, clockwise); });
  PP::Delaunay_options options;
  options.need_jacobian = true;
  ASSERT_TRUE(t.make_delaunay(options).success);
  t.set_flip_observer(nullptr);
  ASSERT_EQ(loops.check_validity(t.connectivity()), "");

  int n_rows = 0;
  const std::vector<int> rows = independent_vertex_rows(t, n_rows);
  const Eigen::SparseMatrix<double> C = PP::holonomy_constraint_matrix(t.connectivity(), loops, rows, n_rows);
  const Eigen::MatrixXd J = Eigen::MatrixXd(C * t.corner_angle_jacobian());
  ASSERT_EQ(J.rows(), n_rows + 9);
  const int basis_rows = n_rows + 4;
  EXPECT_EQ(numerical_rank(J.topRows(basis_rows)), basis_rows);
  // the mirrored sheet loops and the boundary-parallel loops (whose holonomy the symmetry-line vertex
  // angles fix) add nothing
  EXPECT_EQ(numerical_rank(J.topRows(n_rows + 6)), basis_rows);
  EXPECT_EQ(numerical_rank(J), basis_rows);
  // while each boundary-parallel loop alone is a genuine (non-zero) row
  for (int l = 6; l < 9; ++l) EXPECT_GT(J.row(n_rows + l).norm(), 1e-6);
}

TEST(Loops_penner_triangulation, ClosedConstraintJacobianHasFullRowRank)
{
  const Mesh tm = penner_test::load_mesh("eight.off");
  PP::Penner_triangulation t(tm);
  Dual_loop_set loops(t.number_of_halfedges());
  PP::add_loops(loops, t.connectivity(), PP::compute_homology_basis(t.connectivity()).loops);
  ASSERT_EQ(loops.number_of_loops(), 4);
  t.reset(t.initial_coordinates(), true);
  t.set_flip_observer([&](int h, bool clockwise) { loops.update_before_flip(t.connectivity(), h, clockwise); });
  PP::Delaunay_options options;
  options.need_jacobian = true;
  ASSERT_TRUE(t.make_delaunay(options).success);
  t.set_flip_observer(nullptr);
  // all vertices but the last, then the loops
  std::vector<int> rows(t.number_of_vertices());
  for (int v = 0; v < t.number_of_vertices(); ++v) rows[v] = v + 1 < t.number_of_vertices() ? v : -1;
  const int n_rows = t.number_of_vertices() - 1;
  const Eigen::SparseMatrix<double> C = PP::holonomy_constraint_matrix(t.connectivity(), loops, rows, n_rows);
  const Eigen::MatrixXd J = Eigen::MatrixXd(C * t.corner_angle_jacobian());
  EXPECT_EQ(numerical_rank(J), n_rows + 4);
  // with the dropped vertex back, one row is redundant (Gauss-Bonnet)
  const Eigen::MatrixXd Jall = Eigen::MatrixXd(PP::holonomy_constraint_matrix(t.connectivity(), loops) * t.corner_angle_jacobian());
  EXPECT_EQ(numerical_rank(Jall), n_rows + 4);
}

} // namespace
