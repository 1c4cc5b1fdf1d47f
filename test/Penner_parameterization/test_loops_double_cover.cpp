// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Loops on a symmetric double cover, built here from a closed mesh with a few faces removed (see
// loops_test_support.h): the sheet basis (2g loops of the cut component, none crossing the symmetry
// line), the feature-component loops (N_boundary - 1 per component, each crossing the symmetry line
// exactly twice at its handles, mapped to themselves reversed by R), handle choice avoiding relaxed
// halfedges, Z2 independence in the double, and holonomy invariance under flips of the double.

#include "loops_test_support.h"

#include <CGAL/Penner_parameterization/intrinsic/holonomy.h>
#include <CGAL/Penner_parameterization/intrinsic/homology_basis.h>

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace loops_test;
namespace PP = CGAL::Penner_parameterization;

// Removes `holes` faces with pairwise disjoint vertex sets (so the cut mesh stays manifold), chosen
// deterministically by a stride through the face list.
Triangle_soup with_holes(const Triangle_soup& soup, int holes)
{
  std::set<int> used;
  std::vector<char> removed(soup.faces.size(), 0);
  const std::size_t stride = soup.faces.size() / static_cast<std::size_t>(holes) + 1;
  int count = 0;
  for (std::size_t start = 0; count < holes && start < soup.faces.size(); start += stride) {
    for (std::size_t f = start; f < soup.faces.size(); ++f) {
      bool ok = true;
      for (int v : soup.faces[f]) ok = ok && !used.count(v);
      if (!ok) continue;
      for (int v : soup.faces[f]) used.insert(v);
      removed[f] = 1;
      ++count;
      break;
    }
  }
  Triangle_soup result;
  result.points = soup.points;
  for (std::size_t f = 0; f < soup.faces.size(); ++f)
    if (!removed[f]) result.faces.push_back(soup.faces[f]);
  return result;
}

Double_cover holed_double(const std::string& file, int holes)
{
  const Triangle_soup soup = with_holes(load_mesh(file), holes);
  return build_double_cover(soup.faces, soup.points);
}

int mirror_face(const Double_cover& d, int f)
{
  return d.connectivity.face(d.reflection[d.connectivity.face_halfedge(f)]);
}

std::vector<int> mirrored_entries(const Double_cover& d, const std::vector<int>& entries)
{
  std::vector<int> result;
  for (int h : entries) result.push_back(d.reflection[h]);
  return result;
}

int symmetry_line_crossings(const Double_cover& d, const std::vector<int>& entries)
{
  int count = 0;
  for (int h : entries) count += PP::is_symmetry_line_halfedge(d.reflection, h);
  return count;
}

TEST(Loops_double_cover, ConstructionIsADoubleCover)
{
  const Double_cover d = holed_double("meshes/pipe.off", 3);
  const Connectivity& c = d.connectivity;
  ASSERT_EQ(c.check_validity(), "");
  // genus of the double: 2g + N_boundary - 1 = 4
  EXPECT_EQ(genus_of_connected(c), 4);
  for (int h = 0; h < c.number_of_halfedges(); ++h) {
    ASSERT_EQ(d.reflection[d.reflection[h]], h);
    ASSERT_EQ(d.reflection[Connectivity::opposite(h)], Connectivity::opposite(d.reflection[h]));
    ASSERT_NE(d.face_sheet[c.face(h)], d.face_sheet[c.face(d.reflection[h])]);
  }
}

TEST(Loops_double_cover, SheetBasisHasTwoGLoopsInSheetZero)
{
  const Double_cover d = holed_double("meshes/pipe.off", 3);
  const Connectivity& c = d.connectivity;
  const PP::Homology_basis basis = PP::compute_sheet_homology_basis(c, d.reflection, d.face_sheet);
  ASSERT_EQ(basis.loops.size(), 2u);
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, basis.loops);
  EXPECT_EQ(loops.check_validity(c), "");
  for (int l = 0; l < loops.number_of_loops(); ++l) {
    for (int f : loops.faces(c, l)) EXPECT_EQ(d.face_sheet[f], 0);
    EXPECT_EQ(symmetry_line_crossings(d, basis.loops[l]), 0);
  }
}

TEST(Loops_double_cover, FeatureComponentLoopsCrossTheSymmetryLineTwice)
{
  const Double_cover d = holed_double("meshes/pipe.off", 3);
  const Connectivity& c = d.connectivity;
  const PP::Feature_component_loops result = PP::compute_feature_component_loops(c, d.reflection, d.face_sheet);
  ASSERT_EQ(result.status, PP::Feature_component_loops::Status::success);
  ASSERT_EQ(result.boundary_loops.size(), 3u);
  for (const auto& boundary : result.boundary_loops) EXPECT_EQ(boundary.size(), 3u);
  ASSERT_EQ(result.loops.size(), 2u);
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, result.loops);
  ASSERT_EQ(loops.check_validity(c), "");
  const int root = result.root_boundary_loops[0];
  EXPECT_EQ(root, 2);
  for (std::size_t l = 0; l < result.loops.size(); ++l) {
    const std::vector<int>& entries = result.loops[l];
    EXPECT_EQ(symmetry_line_crossings(d, entries), 2);
    // the two crossings are the two handles
    const int b = result.loop_boundary_loops[l];
    EXPECT_NE(b, root);
    EXPECT_EQ(entries[0], result.handle_halfedges[b]);
    int across_root = 0;
    for (int h : entries) across_root += (h == Connectivity::opposite(result.handle_halfedges[root]));
    EXPECT_EQ(across_root, 1);
    // R maps the face sequence to itself reversed (as a cyclic sequence)
    const std::vector<int> faces = loops.faces(c, static_cast<int>(l));
    const std::size_t n = faces.size();
    bool symmetric = false;
    for (std::size_t shift = 0; shift < n && !symmetric; ++shift) {
      symmetric = true;
      for (std::size_t i = 0; i < n && symmetric; ++i)
        symmetric = mirror_face(d, faces[i]) == faces[(shift + n - i) % n];
    }
    EXPECT_TRUE(symmetric) << "loop " << l;
    // half of the faces in each sheet
    int sheet0 = 0;
    for (int f : faces) sheet0 += (d.face_sheet[f] == 0);
    EXPECT_EQ(2 * sheet0, static_cast<int>(n));
  }
}

// In H1(double; Z2), of dimension 2 (2g + N_b - 1) = 8, the sheet loops, their mirrors and the feature
// loops are independent: rank 2g + 2g + (N_b - 1) = 6 (the missing two are boundary-parallel loops,
// whose holonomy the symmetry-line vertex angles already fix).
TEST(Loops_double_cover, LoopsAreIndependentInTheDouble)
{
  const Double_cover d = holed_double("meshes/pipe.off", 3);
  const Connectivity& c = d.connectivity;
  const PP::Homology_basis basis = PP::compute_sheet_homology_basis(c, d.reflection, d.face_sheet);
  const PP::Feature_component_loops features = PP::compute_feature_component_loops(c, d.reflection, d.face_sheet);
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, basis.loops);
  for (const auto& loop : basis.loops) loops.add_loop(c, mirrored_entries(d, loop));
  PP::add_loops(loops, c, features.loops);
  ASSERT_EQ(loops.number_of_loops(), 6);
  ASSERT_EQ(loops.check_validity(c), "");
  std::vector<int> which{0, 1, 2, 3, 4, 5};
  int dimension = 0;
  EXPECT_EQ(z2_homology_rank(c, loops, which, &dimension), 6);
  EXPECT_EQ(dimension, 8);
}

// Genus 0 with four holes: no sheet loops, three feature loops, independent.
TEST(Loops_double_cover, SphereWithFourHoles)
{
  const Double_cover d = holed_double("meshes/sphere.off", 4);
  const Connectivity& c = d.connectivity;
  EXPECT_TRUE(PP::compute_sheet_homology_basis(c, d.reflection, d.face_sheet).loops.empty());
  const PP::Feature_component_loops features = PP::compute_feature_component_loops(c, d.reflection, d.face_sheet);
  ASSERT_EQ(features.loops.size(), 3u);
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, features.loops);
  ASSERT_EQ(loops.check_validity(c), "");
  int dimension = 0;
  EXPECT_EQ(z2_homology_rank(c, loops, {0, 1, 2}, &dimension), 3);
  EXPECT_EQ(dimension, 6);
}

// Two components (a holed torus and a holed sphere) in one double cover: loops per component.
TEST(Loops_double_cover, LoopsPerComponent)
{
  const Triangle_soup a = with_holes(load_mesh("meshes/pipe.off"), 3);
  const Triangle_soup b = with_holes(load_mesh("meshes/sphere.off"), 2);
  Triangle_soup both = a;
  const int offset = static_cast<int>(a.points.size());
  both.points.insert(both.points.end(), b.points.begin(), b.points.end());
  for (auto f : b.faces) both.faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  const Double_cover d = build_double_cover(both.faces, both.points);
  const Connectivity& c = d.connectivity;
  const PP::Homology_basis basis = PP::compute_sheet_homology_basis(c, d.reflection, d.face_sheet);
  EXPECT_EQ(basis.loops.size(), 2u);
  const PP::Feature_component_loops features = PP::compute_feature_component_loops(c, d.reflection, d.face_sheet);
  ASSERT_EQ(features.status, PP::Feature_component_loops::Status::success);
  EXPECT_EQ(features.boundary_loops.size(), 5u);
  ASSERT_EQ(features.loops.size(), 3u);
  ASSERT_EQ(features.root_boundary_loops.size(), 2u);
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, features.loops);
  ASSERT_EQ(loops.check_validity(c), "");
  // each loop stays in the component of its boundary loop
  const int first_sphere_face = static_cast<int>(a.faces.size());
  for (int l = 0; l < loops.number_of_loops(); ++l) {
    const int component = features.boundary_loop_component[features.loop_boundary_loops[l]];
    for (int f : loops.faces(c, l)) {
      const int original = d.face_sheet[f] == 0 ? f : mirror_face(d, f);
      EXPECT_EQ(original >= first_sphere_face, component == 1);  // components are numbered by smallest face
    }
  }
}

TEST(Loops_double_cover, HandlesAvoidRelaxedHalfedges)
{
  const Double_cover d = holed_double("meshes/pipe.off", 3);
  const Connectivity& c = d.connectivity;
  const PP::Feature_component_loops plain = PP::compute_feature_component_loops(c, d.reflection, d.face_sheet);
  ASSERT_EQ(plain.status, PP::Feature_component_loops::Status::success);
  // relax the default handle of every boundary loop, marking the sheet-1 side to check both sides count
  std::vector<bool> avoided(c.number_of_halfedges(), false);
  for (int h : plain.handle_halfedges) avoided[Connectivity::opposite(h)] = true;
  const PP::Feature_component_loops moved = PP::compute_feature_component_loops(c, d.reflection, d.face_sheet, avoided);
  ASSERT_EQ(moved.status, PP::Feature_component_loops::Status::success);
  ASSERT_EQ(moved.loops.size(), 2u);
  for (std::size_t b = 0; b < moved.handle_halfedges.size(); ++b) {
    const int h = moved.handle_halfedges[b];
    EXPECT_NE(h, plain.handle_halfedges[b]);
    EXPECT_FALSE(avoided[h] || avoided[Connectivity::opposite(h)]);
  }
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, moved.loops);
  EXPECT_EQ(loops.check_validity(c), "");
  for (const auto& loop : moved.loops) {
    EXPECT_EQ(symmetry_line_crossings(d, loop), 2);
    for (int h : loop) {
      if (PP::is_symmetry_line_halfedge(d.reflection, h)) {
        EXPECT_FALSE(avoided[h] || avoided[Connectivity::opposite(h)]);
      }
    }
  }

  // relax a whole boundary loop: a clear failure naming it
  std::vector<bool> all_of_one(c.number_of_halfedges(), false);
  for (int h : plain.boundary_loops[1]) all_of_one[h] = true;
  const PP::Feature_component_loops failed = PP::compute_feature_component_loops(c, d.reflection, d.face_sheet, all_of_one);
  EXPECT_EQ(failed.status, PP::Feature_component_loops::Status::no_admissible_handle);
  EXPECT_EQ(failed.failed_boundary_loop, 1);
  EXPECT_TRUE(failed.loops.empty());
  EXPECT_GT(std::strlen(PP::to_string(failed.status)), 0u);
  EXPECT_STRNE(PP::to_string(failed.status), PP::to_string(PP::Feature_component_loops::Status::success));
}

// Random Euclidean flips of the double (with the mirrored 3D metric, so the symmetry-line vertices are
// cones too): all loops stay valid and keep their holonomy.
TEST(Loops_double_cover, HolonomyInvariantUnderFlips)
{
  Double_cover d = holed_double("meshes/pipe.off", 3);
  Connectivity& c = d.connectivity;
  Triangle_soup geometry;
  geometry.points = d.points;
  std::vector<double> lengths = edge_lengths(c, geometry);
  const PP::Homology_basis basis = PP::compute_sheet_homology_basis(c, d.reflection, d.face_sheet);
  const PP::Feature_component_loops features = PP::compute_feature_component_loops(c, d.reflection, d.face_sheet);
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, basis.loops);
  for (const auto& loop : basis.loops) loops.add_loop(c, mirrored_entries(d, loop));
  PP::add_loops(loops, c, features.loops);
  const Eigen::VectorXd initial = PP::holonomy_constraint_values(c, loops, corner_angles(c, lengths));
  // the mirrored loop runs through mirrored corners in the opposite sense
  for (int l = 0; l < 2; ++l)
    EXPECT_NEAR(initial[c.number_of_vertices() + 2 + l], -initial[c.number_of_vertices() + l], 1e-12);

  std::mt19937 rng(2718);
  std::uniform_int_distribution<int> pick(0, c.number_of_halfedges() - 1);
  int flips = 0;
  for (int k = 0; k < 6000; ++k)
    if (euclidean_flip(c, lengths, &loops, pick(rng))) ++flips;
  EXPECT_GE(flips, 1000);
  ASSERT_EQ(loops.check_validity(c), "");
  const Eigen::VectorXd final_values = PP::holonomy_constraint_values(c, loops, corner_angles(c, lengths));
  EXPECT_LT((final_values - initial).lpNorm<Eigen::Infinity>(), 1e-10);
}

TEST(Loops_double_cover, RejectsBadReflection)
{
  const Double_cover d = holed_double("meshes/pipe.off", 3);
  std::vector<int> bad = d.reflection;
  std::swap(bad[0], bad[1]);
  EXPECT_THROW(PP::compute_sheet_homology_basis(d.connectivity, bad, d.face_sheet), std::invalid_argument);
  EXPECT_THROW(PP::compute_feature_component_loops(d.connectivity, d.reflection, std::vector<int>(3, 0)),
               std::invalid_argument);
}

} // namespace
