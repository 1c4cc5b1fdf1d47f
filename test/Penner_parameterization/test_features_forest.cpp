// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The hard forest is a maximum-weight spanning forest: compared with brute force over all edge subsets.

#include "features_test_support.h"

#include <CGAL/Penner_parameterization/features/compute_hard_feature_forest.h>
#include <CGAL/Penner_parameterization/features/detect_features.h>
#include <CGAL/Penner_parameterization/features/mark_sector_starts.h>
#include <CGAL/Penner_parameterization/features/read_feature_edges.h>
#include <CGAL/Penner_parameterization/features/refine_feature_mesh.h>
#include <CGAL/Penner_parameterization/internal/features/spanning_forest.h>

#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>

namespace {

using namespace penner_features_test;

/// maximum total defect over the edge subsets of the feature graph that are spanning forests
/// (acyclic with V - C edges), by enumeration.
double brute_force_maximum_forest_weight(Mesh& mesh)
{
  auto is_feature = PP::edge_is_feature_map(mesh);
  auto defect = PP::edge_dihedral_defect_map(mesh);
  std::vector<Mesh::Edge_index> edges;
  for (Mesh::Edge_index e : mesh.edges())
    if (get(is_feature, e)) edges.push_back(e);
  EXPECT_LE(edges.size(), 20u) << "too many feature edges to enumerate";
  const PP::internal::Feature_graph_components components = PP::internal::feature_graph_components(mesh, is_feature);
  std::size_t forest_size = 0;
  for (std::size_t c = 0; c < components.number_of_components; ++c) forest_size += components.vertices_per_component[c] - 1;

  double best = -1.;
  const std::uint32_t subsets = std::uint32_t(1) << edges.size();
  for (std::uint32_t mask = 0; mask < subsets; ++mask) {
    std::size_t size = 0;
    for (std::uint32_t m = mask; m != 0; m &= m - 1) ++size;
    if (size != forest_size) continue;
    PP::internal::Index_disjoint_sets sets(mesh.number_of_vertices());
    bool acyclic = true;
    double weight = 0.;
    for (std::size_t i = 0; i < edges.size() && acyclic; ++i) {
      if (!(mask & (std::uint32_t(1) << i))) continue;
      const std::size_t a = mesh.vertex(edges[i], 0), b = mesh.vertex(edges[i], 1);
      acyclic = sets.find(a) != sets.find(b);
      sets.join(a, b);
      weight += get(defect, edges[i]);
    }
    if (acyclic && weight > best) best = weight;
  }
  return best;
}

double hard_weight(Mesh& mesh)
{
  double weight = 0.;
  for (Mesh::Edge_index e : mesh.edges())
    if (get(PP::edge_is_hard_map(mesh), e)) weight += get(PP::edge_dihedral_defect_map(mesh), e);
  return weight;
}

Mesh perturbed_cube()
{
  Mesh mesh = load_data_mesh("meshes/cube.off");
  std::mt19937 random(42);
  std::uniform_real_distribution<double> offset(-0.08, 0.08);
  for (Mesh::Vertex_index v : mesh.vertices())
    mesh.point(v) = mesh.point(v) + Kernel::Vector_3(offset(random), offset(random), offset(random));
  return mesh;
}

TEST(FeaturesForest, PerturbedCubeForestIsMaximum)
{
  Mesh mesh = perturbed_cube();
  PP::compute_dihedral_defects(mesh);
  ASSERT_EQ(PP::detect_features(mesh, 60.).after_cleanup, 12u);
  const double brute = brute_force_maximum_forest_weight(mesh);
  const std::vector<Mesh::Edge_index> forest = PP::internal::maximum_feature_spanning_forest(
      mesh, PP::edge_is_feature_map(mesh), PP::edge_dihedral_defect_map(mesh));
  EXPECT_EQ(forest.size(), 7u);
  double weight = 0.;
  for (Mesh::Edge_index e : forest) weight += get(PP::edge_dihedral_defect_map(mesh), e);
  EXPECT_NEAR(weight, brute, 1e-12);

  // The stage itself, before any loop repair, picks the same forest weight on the refined mesh.
  PP::refine_feature_mesh(mesh);
  EXPECT_NEAR(brute_force_maximum_forest_weight(mesh), brute, 1e-12);
  const PP::Hard_forest_counts counts = PP::compute_hard_feature_forest(mesh);
  EXPECT_EQ(counts.forest_edges, 7u);
  EXPECT_EQ(counts.hard_edges, counts.forest_edges + counts.loop_splits);
  if (counts.loop_splits == 0) {
    EXPECT_NEAR(hard_weight(mesh), brute, 1e-12);
  }
}

/// a bumpy 7x7 grid with a theta-shaped feature graph (a ring with a chord, 15 edges) and a separate
/// 2-edge path: 17 feature edges, two components, read from a file.
struct Bumpy_grid_with_feature_file
{
  Mesh mesh;
  std::string file;

  Bumpy_grid_with_feature_file()
  {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> height(0., 0.6);
    std::vector<double> heights(64);
    for (double& h : heights) h = height(random);
    mesh = make_grid(7, 7, [&](int i, int j) { return heights[static_cast<std::size_t>(8 * j + i)]; });
    const auto id = [](int i, int j) { return 8 * j + i; };
    std::ostringstream lines;
    lines << "# theta graph\n";
    for (int k = 1; k < 4; ++k) {
      lines << id(k, 1) << ' ' << id(k + 1, 1) << '\n' << id(k, 4) << ' ' << id(k + 1, 4) << '\n';
      lines << id(1, k) << ' ' << id(1, k + 1) << '\n' << id(4, k) << ' ' << id(4, k + 1) << '\n';
      lines << id(2, k) << ' ' << id(2, k + 1) << "  # chord\n";
    }
    lines << "\n" << id(6, 1) << ' ' << id(6, 2) << '\n' << id(6, 2) << ' ' << id(6, 3) << '\n';
    // ctest runs the tests that share this fixture in parallel processes: one file per test.
    file = ::testing::TempDir() + "penner_features_forest_grid_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt";
    std::ofstream(file) << lines.str();
  }
};

TEST(FeaturesForest, FileFeatureGraphForestIsMaximum)
{
  Bumpy_grid_with_feature_file grid;
  PP::compute_dihedral_defects(grid.mesh);
  ASSERT_EQ(PP::read_feature_edges(grid.file, grid.mesh), 17u);
  const double brute = brute_force_maximum_forest_weight(grid.mesh);
  const std::vector<Mesh::Edge_index> forest = PP::internal::maximum_feature_spanning_forest(
      grid.mesh, PP::edge_is_feature_map(grid.mesh), PP::edge_dihedral_defect_map(grid.mesh));
  // The theta graph has 14 vertices, the path 3: 13 + 2 forest edges.
  EXPECT_EQ(forest.size(), 15u);
  double weight = 0.;
  for (Mesh::Edge_index e : forest) weight += get(PP::edge_dihedral_defect_map(grid.mesh), e);
  EXPECT_NEAR(weight, brute, 1e-12);
}

TEST(FeaturesForest, FileFeatureStructureInvariants)
{
  Bumpy_grid_with_feature_file grid;
  PP::Feature_options options;
  options.source = PP::Feature_source::file;
  options.feature_file = grid.file;
  const PP::Feature_report report = PP::compute_feature_structure(grid.mesh, options);
  EXPECT_EQ(report.detected, 17u);
  EXPECT_EQ(report.after_cleanup, 17u); // a file is not cleaned: the 2-edge path stays
  EXPECT_EQ(report.feature_components, 2u);
  // Regions: outside the ring, the two halves of the theta.
  EXPECT_EQ(report.cut_components, 3u);
  EXPECT_EQ(report.feature_edges, 17u + report.loop_edges_split);
  EXPECT_EQ(report.hard, 15u + report.loop_edges_split);
  expect_feature_structure_invariants(grid.mesh, report);
}

TEST(FeaturesForest, LoopWithoutForestEdgeGetsASplitHardEdge)
{
  // Flat 8x8 grid (vertex (i, j) is 9j + i). A ring of sharp edges (weight 3), four spokes (weight 2)
  // from the ring to a one-cell square (weight 1). The maximum forest takes the ring but one edge and all
  // spokes, and none of the square's edges, so the loop inside the square has no hard edge.
  const int n = 8;
  Mesh mesh = make_grid(n, n, [](int, int) { return 0.; });
  auto is_feature = PP::edge_is_feature_map(mesh);
  auto defect = PP::edge_dihedral_defect_map(mesh);
  const auto mark = [&](int i0, int j0, int i1, int j1, double weight) {
    const auto h = halfedge(Mesh::Vertex_index(static_cast<Mesh::size_type>(9 * j0 + i0)),
                            Mesh::Vertex_index(static_cast<Mesh::size_type>(9 * j1 + i1)), mesh);
    ASSERT_TRUE(h.second);
    put(is_feature, mesh.edge(h.first), true);
    put(defect, mesh.edge(h.first), weight);
  };
  for (int k = 1; k < 7; ++k) {
    mark(k, 1, k + 1, 1, 3.);
    mark(k, 7, k + 1, 7, 3.);
    mark(1, k, 1, k + 1, 3.);
    mark(7, k, 7, k + 1, 3.);
  }
  mark(3, 3, 4, 3, 1.);
  mark(4, 3, 4, 4, 1.);
  mark(3, 4, 4, 4, 1.);
  mark(3, 3, 3, 4, 1.);
  mark(1, 1, 2, 2, 2.);
  mark(2, 2, 3, 3, 2.);
  for (int k = 4; k < 7; ++k) {
    mark(k, k, k + 1, k + 1, 2.);
    mark(k, 3, k + 1, 3, 2.);
  }
  mark(3, 4, 2, 4, 2.);
  mark(2, 4, 1, 4, 2.);
  ASSERT_EQ(count_features(mesh), 38u);

  PP::refine_feature_mesh(mesh);
  const PP::Hard_forest_counts counts = PP::compute_hard_feature_forest(mesh);
  PP::mark_sector_starts(mesh);
  EXPECT_EQ(counts.forest_edges, 33u);
  EXPECT_EQ(counts.loop_splits, 1u);
  EXPECT_EQ(counts.hard_edges, 34u);
  const PP::Feature_report report = measure_feature_report(mesh);
  EXPECT_EQ(report.feature_edges, 39u);
  EXPECT_EQ(report.hard, 34u);
  // The split half is the only hard edge of weight 1.
  std::size_t light_hard = 0;
  for (Mesh::Edge_index e : mesh.edges()) light_hard += get(PP::edge_is_hard_map(mesh), e) && get(defect, e) == 1. ? 1 : 0;
  EXPECT_EQ(light_hard, 1u);
  expect_feature_structure_invariants(mesh, report);
}

} // namespace
