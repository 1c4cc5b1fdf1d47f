// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Holonomy of dual loops (paper eq. 2), its +-1 derivative and the constraint matrix C (eq. 3), and
// the main homotopy check of the flip update: under thousands of random Euclidean intrinsic flips of a
// generic flat metric with cones, every loop holonomy and every vertex angle sum stays fixed to 1e-10.
// All vertices are cones, so a loop update that slid over a vertex v would change the holonomy by
// +-Theta(v): the check sees any such error, not only a change of homology class.

#include "loops_test_support.h"

#include <CGAL/Penner_parameterization/intrinsic/holonomy.h>
#include <CGAL/Penner_parameterization/intrinsic/homology_basis.h>

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace loops_test;
namespace PP = CGAL::Penner_parameterization;

double vertex_angle_sum(const Connectivity& c, const std::vector<double>& angles, int v)
{
  double sum = 0.;
  for (int h = 0; h < c.number_of_halfedges(); ++h)
    if (c.target(c.next(h)) == v) sum += angles[h];
  return sum;
}

// The ccw loop around a vertex has holonomy equal to the vertex angle sum, and its derivative row is
// the vertex row of C: the sign convention of holonomy_term agrees with the vertex rows.
TEST(Loops_holonomy, VertexLoopHolonomyIsTheAngleSum)
{
  const Triangle_soup soup = load_mesh("meshes/eight.off");
  const Connectivity c = connectivity_of(soup);
  const std::vector<double> angles = corner_angles(c, edge_lengths(c, soup));
  Dual_loop_set loops(c.number_of_halfedges());
  for (int v = 0; v < c.number_of_vertices(); v += 17) {
    const int l = loops.add_loop(c, vertex_loop(c, v));
    EXPECT_NEAR(PP::loop_holonomy(c, loops, l, angles), vertex_angle_sum(c, angles, v), 1e-12);
  }
  const Eigen::SparseMatrix<double> C = PP::holonomy_constraint_matrix(c, loops);
  ASSERT_EQ(C.rows(), c.number_of_vertices() + loops.number_of_loops());
  ASSERT_EQ(C.cols(), c.number_of_halfedges());
  for (int l = 0, v = 0; l < loops.number_of_loops(); ++l, v += 17) {
    const Eigen::SparseVector<double> gradient = PP::loop_holonomy_gradient(c, loops, l);
    const Eigen::SparseVector<double> vertex = C.row(v).transpose();
    const Eigen::SparseVector<double> loop = C.row(c.number_of_vertices() + l).transpose();
    EXPECT_EQ((gradient - vertex).norm(), 0.) << "vertex " << v;
    EXPECT_EQ((gradient - loop).norm(), 0.) << "vertex " << v;
  }
}

// The clockwise loop (the same faces in reverse) has the opposite holonomy.
TEST(Loops_holonomy, ReversedLoopHasOppositeHolonomy)
{
  const Triangle_soup soup = load_mesh("meshes/pipe.off");
  const Connectivity c = connectivity_of(soup);
  const std::vector<double> angles = corner_angles(c, edge_lengths(c, soup));
  const PP::Homology_basis basis = PP::compute_homology_basis(c);
  Dual_loop_set loops(c.number_of_halfedges());
  for (const std::vector<int>& entries : basis.loops) {
    const int l = loops.add_loop(c, entries);
    // reversed: the same faces backwards, entering each through the original exit halfedge
    std::vector<int> reversed;
    for (auto it = entries.rbegin(); it != entries.rend(); ++it) reversed.push_back(Connectivity::opposite(*it));
    const int r = loops.add_loop(c, reversed);
    EXPECT_NEAR(PP::loop_holonomy(c, loops, r, angles), -PP::loop_holonomy(c, loops, l, angles), 1e-12);
  }
  EXPECT_EQ(loops.check_validity(c), "");
}

// C * alpha (assembled) equals the direct evaluation, rows are vertices then loops, and the optional
// vertex row map merges and drops vertices.
TEST(Loops_holonomy, ConstraintMatrixMatchesDirectEvaluation)
{
  const Triangle_soup soup = load_mesh("meshes/helmet.off");
  const Connectivity c = connectivity_of(soup);
  const std::vector<double> angles = corner_angles(c, edge_lengths(c, soup));
  const PP::Homology_basis basis = PP::compute_homology_basis(c);
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, basis.loops);
  const Eigen::SparseMatrix<double> C = PP::holonomy_constraint_matrix(c, loops);
  const Eigen::Map<const Eigen::VectorXd> alpha(angles.data(), static_cast<Eigen::Index>(angles.size()));
  const Eigen::VectorXd direct = PP::holonomy_constraint_values(c, loops, angles);
  ASSERT_EQ(C.rows(), c.number_of_vertices() + 6);
  EXPECT_LT((C * alpha - direct).norm(), 1e-10);
  // Gauss-Bonnet: sum of angle sums = 2 pi (V - 2 + 2g)
  EXPECT_NEAR(direct.head(c.number_of_vertices()).sum(), 2. * M_PI * (c.number_of_vertices() - 2 + 6), 1e-8);
  // the derivative row applied to the angles gives the holonomy (the holonomy is linear in them)
  for (int l = 0; l < loops.number_of_loops(); ++l)
    EXPECT_NEAR(PP::loop_holonomy_gradient(c, loops, l).dot(Eigen::SparseVector<double>(alpha.sparseView())),
                direct[c.number_of_vertices() + l], 1e-10);

  // merge vertices 0 and 1 into row 0, drop vertex 2, shift the rest by one
  std::vector<int> rows(c.number_of_vertices());
  rows[0] = 0; rows[1] = 0; rows[2] = -1;
  for (int v = 3; v < c.number_of_vertices(); ++v) rows[v] = v - 2;
  const int n_rows = c.number_of_vertices() - 2;
  const Eigen::SparseMatrix<double> Cr = PP::holonomy_constraint_matrix(c, loops, rows, n_rows);
  const Eigen::VectorXd values = PP::holonomy_constraint_values(c, loops, angles, rows, n_rows);
  ASSERT_EQ(Cr.rows(), n_rows + loops.number_of_loops());
  EXPECT_LT((Cr * alpha - values).norm(), 1e-10);
  EXPECT_NEAR(values[0], direct[0] + direct[1], 1e-12);
  EXPECT_NEAR(values[1], direct[3], 1e-12);
  EXPECT_NEAR(values[n_rows], direct[c.number_of_vertices()], 1e-12);
}

struct Metric_case
{
  std::string file;
  int genus;
  int attempts;
};

void PrintTo(const Metric_case& m, std::ostream* os) { *os << m.file << " (" << m.attempts << " attempts)"; }

class Loops_holonomy_under_flips : public ::testing::TestWithParam<Metric_case>
{};

TEST_P(Loops_holonomy_under_flips, HolonomyAndAngleSumsAreInvariant)
{
  const Triangle_soup soup = load_mesh(GetParam().file);
  Connectivity c = connectivity_of(soup);
  std::vector<double> lengths = edge_lengths(c, soup);
  std::mt19937 rng(31415);
  perturb_lengths(c, lengths, 0.05, rng);

  const PP::Homology_basis basis = PP::compute_homology_basis(c);
  ASSERT_EQ(basis.loops.size(), static_cast<std::size_t>(2 * GetParam().genus));
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, basis.loops);
  for (int v = 0; v < c.number_of_vertices(); v += 23) loops.add_loop(c, vertex_loop(c, v));
  const Eigen::VectorXd initial = PP::holonomy_constraint_values(c, loops, corner_angles(c, lengths));

  std::uniform_int_distribution<int> pick(0, c.number_of_halfedges() - 1);
  int flips = 0;
  for (int k = 0; k < GetParam().attempts; ++k)
    if (euclidean_flip(c, lengths, &loops, pick(rng))) ++flips;
  EXPECT_GE(flips, 1000);
  ASSERT_EQ(c.check_validity(), "");
  ASSERT_EQ(loops.check_validity(c), "");

  const std::vector<double> angles = corner_angles(c, lengths);
  const Eigen::VectorXd final_values = PP::holonomy_constraint_values(c, loops, angles);
  for (Eigen::Index r = 0; r < initial.size(); ++r)
    EXPECT_NEAR(final_values[r], initial[r], 1e-10) << (r < c.number_of_vertices() ? "vertex " : "loop row ") << r;
  // the matrix rebuilt on the flipped connectivity gives the same values
  const Eigen::SparseMatrix<double> C = PP::holonomy_constraint_matrix(c, loops);
  const Eigen::Map<const Eigen::VectorXd> alpha(angles.data(), static_cast<Eigen::Index>(angles.size()));
  EXPECT_LT((C * alpha - initial).lpNorm<Eigen::Infinity>(), 1e-10);
  // and the basis loops still span H1(S; Z2)
  std::vector<int> which(basis.loops.size());
  for (std::size_t l = 0; l < which.size(); ++l) which[l] = static_cast<int>(l);
  EXPECT_EQ(z2_homology_rank(c, loops, which), 2 * GetParam().genus);
}

INSTANTIATE_TEST_SUITE_P(Meshes, Loops_holonomy_under_flips,
                         ::testing::Values(Metric_case{"meshes/pipe.off", 1, 6000},
                                           Metric_case{"meshes/mpi_triang.off", 1, 6000},
                                           Metric_case{"meshes/eight.off", 2, 6000},
                                           Metric_case{"meshes/helmet.off", 3, 6000}),
                         [](const ::testing::TestParamInfo<Metric_case>& info) {
                           std::string name = info.param.file.substr(7);
                           return name.substr(0, name.find('.'));
                         });

} // namespace
