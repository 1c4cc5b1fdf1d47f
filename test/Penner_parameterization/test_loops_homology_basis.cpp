// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Homology basis by tree-cotree on closed meshes: size 2g, valid closed dual paths, the handle
// structure, and Z2 independence against an independently built primal cycle basis.

#include "loops_test_support.h"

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

struct Mesh_case
{
  std::string file;
  int genus;
};

void PrintTo(const Mesh_case& m, std::ostream* os) { *os << m.file << " (genus " << m.genus << ")"; }

class Loops_homology_basis : public ::testing::TestWithParam<Mesh_case>
{};

std::vector<int> all_loops(const Dual_loop_set& loops)
{
  std::vector<int> which(loops.number_of_loops());
  for (int l = 0; l < loops.number_of_loops(); ++l) which[l] = l;
  return which;
}

TEST_P(Loops_homology_basis, SizeIsTwiceTheGenus)
{
  const Connectivity c = connectivity_of(load_mesh(GetParam().file));
  ASSERT_EQ(c.check_validity(), "");
  ASSERT_EQ(genus_of_connected(c), GetParam().genus);
  const PP::Homology_basis basis = PP::compute_homology_basis(c);
  EXPECT_EQ(basis.loops.size(), static_cast<std::size_t>(2 * GetParam().genus));
  EXPECT_EQ(basis.handle_halfedges.size(), basis.loops.size());
}

TEST_P(Loops_homology_basis, LoopsAreValidClosedDualPaths)
{
  const Connectivity c = connectivity_of(load_mesh(GetParam().file));
  const PP::Homology_basis basis = PP::compute_homology_basis(c);
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, basis.loops);
  EXPECT_EQ(loops.check_validity(c), "");
  for (int l = 0; l < loops.number_of_loops(); ++l) {
    EXPECT_GE(loops.size(l), 1);
    EXPECT_EQ(loops.entry_halfedges(l), basis.loops[l]);
  }
}

// Each loop crosses its own handle edge once and no other handle edge: the structure that makes the
// intersection matrix with the library's own cotree cycles the identity.
TEST_P(Loops_homology_basis, EachLoopCrossesOnlyItsOwnHandle)
{
  const Connectivity c = connectivity_of(load_mesh(GetParam().file));
  const PP::Homology_basis basis = PP::compute_homology_basis(c);
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, basis.loops);
  for (int i = 0; i < loops.number_of_loops(); ++i) {
    const std::vector<int> crossings = crossings_per_edge(c, loops, i);
    for (std::size_t j = 0; j < basis.handle_halfedges.size(); ++j)
      EXPECT_EQ(crossings[Connectivity::edge(basis.handle_halfedges[j])], i == static_cast<int>(j) ? 1 : 0)
        << "loop " << i << " handle " << j;
    EXPECT_EQ(loops.segment(loops.first_segment(i)).halfedge_in, basis.handle_halfedges[i]);
  }
}

// Independence over Z2 against a primal cycle basis built by a different tree-cotree (see
// loops_test_support.h): full rank 2g means the loops form a basis of H1(S; Z2).
TEST_P(Loops_homology_basis, LoopsAreIndependentInZ2Homology)
{
  const Connectivity c = connectivity_of(load_mesh(GetParam().file));
  const PP::Homology_basis basis = PP::compute_homology_basis(c);
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, basis.loops);
  int dimension = 0;
  EXPECT_EQ(z2_homology_rank(c, loops, all_loops(loops), &dimension), 2 * GetParam().genus);
  EXPECT_EQ(dimension, 2 * GetParam().genus);
}

TEST_P(Loops_homology_basis, WeightedShortestPathBasisIsABasis)
{
  const Triangle_soup soup = load_mesh(GetParam().file);
  const Connectivity c = connectivity_of(soup);
  std::vector<double> weights = edge_lengths(c, soup);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  for (double& w : weights) w *= u(rng);
  const PP::Homology_basis basis = PP::compute_homology_basis(c, weights);
  ASSERT_EQ(basis.loops.size(), static_cast<std::size_t>(2 * GetParam().genus));
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, basis.loops);
  EXPECT_EQ(loops.check_validity(c), "");
  EXPECT_EQ(z2_homology_rank(c, loops, all_loops(loops)), 2 * GetParam().genus);
}

// With the circumcentre dual lengths of the mesh metric (the weighting the package uses, manual section PennerDualLoops).
TEST_P(Loops_homology_basis, CircumcentreWeightedBasisIsABasis)
{
  const Triangle_soup soup = load_mesh(GetParam().file);
  const Connectivity c = connectivity_of(soup);
  const std::vector<double> lengths = edge_lengths(c, soup);
  const std::vector<double> weights = PP::dual_edge_lengths(c, lengths, corner_angles(c, lengths));
  for (double w : weights) ASSERT_TRUE(w >= 0. && std::isfinite(w));
  const PP::Homology_basis basis = PP::compute_homology_basis(c, weights);
  ASSERT_EQ(basis.loops.size(), static_cast<std::size_t>(2 * GetParam().genus));
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, basis.loops);
  EXPECT_EQ(loops.check_validity(c), "");
  EXPECT_EQ(z2_homology_rank(c, loops, all_loops(loops)), 2 * GetParam().genus);
}

INSTANTIATE_TEST_SUITE_P(Meshes, Loops_homology_basis,
                         ::testing::Values(Mesh_case{"meshes/pipe.off", 1}, Mesh_case{"meshes/mpi_triang.off", 1},
                                           Mesh_case{"meshes/eight.off", 2}, Mesh_case{"meshes/joint.off", 2},
                                           Mesh_case{"meshes/helmet.off", 3}),
                         [](const ::testing::TestParamInfo<Mesh_case>& info) {
                           std::string name = info.param.file.substr(7);
                           return name.substr(0, name.find('.'));
                         });

TEST(Loops_homology_basis_special, SphereHasNoLoops)
{
  const Connectivity c = connectivity_of(load_mesh("meshes/sphere.off"));
  EXPECT_TRUE(PP::compute_homology_basis(c).loops.empty());
}

// Two components in one connectivity (torus + double torus): 2 + 4 loops, one basis per component.
TEST(Loops_homology_basis_special, DisconnectedSurface)
{
  const Triangle_soup a = load_mesh("meshes/pipe.off"), b = load_mesh("meshes/eight.off");
  Triangle_soup both = a;
  const int offset = static_cast<int>(a.points.size());
  both.points.insert(both.points.end(), b.points.begin(), b.points.end());
  for (auto f : b.faces) both.faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  const Connectivity c = connectivity_of(both);
  const PP::Homology_basis basis = PP::compute_homology_basis(c);
  ASSERT_EQ(basis.loops.size(), 6u);
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, basis.loops);
  EXPECT_EQ(loops.check_validity(c), "");
  int dimension = 0;
  EXPECT_EQ(z2_homology_rank(c, loops, all_loops(loops), &dimension), 6);
  EXPECT_EQ(dimension, 6);
}

TEST(Loops_homology_basis_special, RejectsInvalidLoops)
{
  const Connectivity c = connectivity_of(load_mesh("meshes/pipe.off"));
  Dual_loop_set loops(c.number_of_halfedges());
  // two consecutive entries that are not adjacent: the segment would leave its face
  EXPECT_THROW(loops.add_loop(c, std::vector<int>{0, 0}), std::invalid_argument);
  EXPECT_THROW(loops.add_loop(c, std::vector<int>{}), std::invalid_argument);
  EXPECT_EQ(loops.number_of_loops(), 0);
}

} // namespace
