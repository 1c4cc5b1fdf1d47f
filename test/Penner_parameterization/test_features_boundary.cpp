// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Meshes with boundary, several components, and no features.

#include "features_test_support.h"

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <vector>

namespace {

using namespace penner_features_test;
namespace PMP = CGAL::Polygon_mesh_processing;

TEST(FeaturesBoundary, OpenCube)
{
  Mesh mesh = load_data_mesh("meshes/open_cube.off");
  const double area = PMP::area(mesh);
  const PP::Feature_report report = PP::compute_feature_structure(mesh, PP::Feature_options());
  EXPECT_EQ(report.detected, 8u);
  EXPECT_EQ(report.after_cleanup, 8u);
  EXPECT_EQ(report.feature_components, 1u);
  EXPECT_EQ(report.cut_components, 5u); // the five squares
  EXPECT_EQ(report.hard, 7u + report.loop_edges_split);
  EXPECT_EQ(report.feature_edges, 8u + report.loop_edges_split);
  EXPECT_NEAR(PMP::area(mesh), area, 1e-12 * area);
  expect_feature_structure_invariants(mesh, report);

  // The four side squares touch the mesh boundary: each is a disk whose single loop mixes feature
  // and boundary edges. No loop is made of boundary edges only.
  const PP::Feature_cut_mesh<Point> cut = PP::build_feature_cut_mesh(mesh);
  EXPECT_EQ(cut.boundary_loops.size(), 5u);
  for (const PP::Cut_component& c : cut.components) {
    EXPECT_EQ(c.euler_characteristic, 1);
    EXPECT_EQ(c.number_of_boundary_loops, 1u);
  }
  // Sectors at a rim vertex: the two squares there, each bounded by the mesh boundary on one side.
  auto is_start = PP::halfedge_is_sector_start_map(mesh);
  for (Mesh::Vertex_index v : mesh.vertices()) {
    if (!mesh.is_border(v) || static_cast<std::size_t>(v) >= 8) continue;
    std::size_t sectors = 0;
    for (Mesh::Halfedge_index h : halfedges_around_target(v, mesh)) sectors += get(is_start, h) ? 1 : 0;
    EXPECT_EQ(sectors, 2u) << "rim vertex " << v;
  }
}

TEST(FeaturesBoundary, OpenCubeWithIsolatedVertex)
{
  // cube-ouvert.off: a cube without one side, plus a vertex on no face.
  Mesh mesh = load_data_mesh("meshes/cube-ouvert.off");
  ASSERT_EQ(mesh.number_of_vertices(), 9u);
  const PP::Feature_report report = PP::compute_feature_structure(mesh, PP::Feature_options());
  EXPECT_EQ(report.detected, 8u);
  EXPECT_EQ(report.cut_components, 5u);
  EXPECT_EQ(report.hard, 7u + report.loop_edges_split);
  expect_feature_structure_invariants(mesh, report);
  const PP::Feature_cut_mesh<Point> cut = PP::build_feature_cut_mesh(mesh);
  for (Mesh::Vertex_index v : cut.mesh.vertices()) EXPECT_FALSE(cut.mesh.is_isolated(v));
}

TEST(FeaturesBoundary, FreeBoundaryLoopNeedsNoHardEdge)
{
  // An interior feature path in a flat grid: the outer loop is made of boundary edges only and gets
  // no hard edge; the slit loop around the path holds the forest.
  Mesh mesh = make_grid(6, 6, [](int, int) { return 0.; });
  const std::string path = ::testing::TempDir() + "penner_features_free_loop.txt";
  std::ofstream(path) << "8 9\n9 10\n10 11\n11 18\n18 25\n"; // (1,1)..(4,1), then up to (4,3)
  PP::Feature_options options;
  options.source = PP::Feature_source::file;
  options.feature_file = path;
  const PP::Feature_report report = PP::compute_feature_structure(mesh, options);
  EXPECT_EQ(report.loop_edges_split, 0u);
  EXPECT_EQ(report.hard, 5u);
  EXPECT_EQ(report.cut_components, 1u);
  expect_feature_structure_invariants(mesh, report);
  const PP::Feature_cut_mesh<Point> cut = PP::build_feature_cut_mesh(mesh);
  ASSERT_EQ(cut.boundary_loops.size(), 2u);
  std::size_t free_loops = 0;
  for (const PP::Cut_boundary_loop& loop : cut.boundary_loops) {
    free_loops += loop.has_feature_edge ? 0 : 1;
    EXPECT_EQ(loop.has_hard_edge, loop.has_feature_edge);
  }
  EXPECT_EQ(free_loops, 1u);
}

TEST(FeaturesBoundary, FoldReachingTheBoundary)
{
  // A grid folded along column 3 by atan(2) = 63.4 degrees: a feature line from boundary to boundary,
  // two cut components whose loops mix feature and boundary edges; sectors at the two boundary ends
  // start on a boundary edge.
  Mesh mesh = make_grid(6, 6, [](int i, int) { return i > 3 ? 2. * (i - 3) : 0.; });
  const PP::Feature_report report = PP::compute_feature_structure(mesh, PP::Feature_options());
  EXPECT_EQ(report.detected, 6u);
  EXPECT_EQ(report.feature_edges, 6u);
  EXPECT_EQ(report.hard, 6u);
  EXPECT_EQ(report.cut_components, 2u);
  EXPECT_EQ(report.sectors, 14u); // 5 inner line vertices with 2 sectors, 2 boundary ends with 2
  expect_feature_structure_invariants(mesh, report);
  auto is_start = PP::halfedge_is_sector_start_map(mesh);
  std::size_t starting_on_boundary = 0;
  for (Mesh::Halfedge_index h : mesh.halfedges()) starting_on_boundary += get(is_start, h) && mesh.is_border(mesh.edge(h)) ? 1 : 0;
  EXPECT_EQ(starting_on_boundary, 2u);
}

TEST(FeaturesBoundary, TwoComponents)
{
  Mesh cube = load_data_mesh("meshes/cube.off");
  Mesh open = load_data_mesh("meshes/open_cube.off");
  Mesh mesh = cube;
  append_translated(mesh, open, 300.);
  ASSERT_EQ(mesh.number_of_vertices(), 16u);
  const PP::Feature_report report = PP::compute_feature_structure(mesh, PP::Feature_options());
  EXPECT_EQ(report.detected, 20u);
  EXPECT_EQ(report.feature_components, 2u);
  EXPECT_EQ(report.cut_components, 11u);
  EXPECT_EQ(report.hard, 14u + report.loop_edges_split);
  expect_feature_structure_invariants(mesh, report);
}

// A flat annulus of 2n triangles, each with one edge on the boundary: no interior vertex, no face with
// two boundary edges.
Mesh make_band(int n)
{
  Mesh mesh;
  std::vector<Mesh::Vertex_index> inner, outer;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * CGAL_PI * i / n;
    inner.push_back(mesh.add_vertex(Point(std::cos(a), std::sin(a), 0.)));
    outer.push_back(mesh.add_vertex(Point(2 * std::cos(a), 2 * std::sin(a), 0.)));
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.add_face(inner[i], outer[i], outer[j]);
    mesh.add_face(inner[i], outer[j], inner[j]);
  }
  return mesh;
}

TEST(FeaturesBoundary, NoFeaturesStillGetsInteriorVertices)
{
  // A band has only boundary vertices: one face is split to make an interior one.
  Mesh mesh = make_band(8);
  ASSERT_TRUE(mesh.is_valid());
  PP::Feature_options options;
  options.source = PP::Feature_source::none;
  const PP::Feature_report report = PP::compute_feature_structure(mesh, options);
  EXPECT_EQ(report.feature_edges, 0u);
  EXPECT_EQ(report.hard, 0u);
  EXPECT_EQ(report.sectors, 0u);
  EXPECT_EQ(report.cut_components, 1u);
  EXPECT_EQ(report.boundary_corner_faces_split, 0u);
  EXPECT_EQ(report.interior_faces_split, 1u);
  EXPECT_EQ(report.refinement_vertices_added, 1u);
  expect_feature_structure_invariants(mesh, report);

  // Two such bands: one split each.
  Mesh band = make_band(8);
  Mesh two = band;
  append_translated(two, band, 5.);
  EXPECT_EQ(PP::compute_feature_structure(two, options).interior_faces_split, 2u);
}

TEST(FeaturesBoundary, FacesWithTwoBoundaryEdgesAreSplit)
{
  // A strip of two triangles: each has two boundary edges, so both are split at their centroid (the
  // field could align with only one of them), which also gives the strip its interior vertices.
  Mesh mesh = make_grid(1, 1, [](int, int) { return 0.; });
  PP::Feature_options options;
  options.source = PP::Feature_source::none;
  const PP::Feature_report report = PP::compute_feature_structure(mesh, options);
  EXPECT_EQ(report.corner_faces_split, 0u);
  EXPECT_EQ(report.boundary_corner_faces_split, 2u);
  EXPECT_EQ(report.interior_faces_split, 0u);
  EXPECT_EQ(report.refinement_vertices_added, 2u);
  EXPECT_EQ(mesh.number_of_faces(), 6u);
  expect_feature_structure_invariants(mesh, report);

  // A grid: only the two corner faces cut off by the diagonal direction have two boundary edges.
  Mesh grid = make_grid(4, 3, [](int, int) { return 0.; });
  const PP::Feature_report grid_report = PP::compute_feature_structure(grid, options);
  EXPECT_EQ(grid_report.boundary_corner_faces_split, 2u);
  EXPECT_EQ(grid_report.interior_faces_split, 0u);
  expect_feature_structure_invariants(grid, grid_report);
}

TEST(FeaturesBoundary, IsolatedFeatureEdgeIsASlit)
{
  // One feature edge from a file, inside a flat grid: the cut mesh has a slit (two edges, same ends).
  Mesh mesh = make_grid(4, 4, [](int, int) { return 0.; });
  const std::string path = ::testing::TempDir() + "penner_features_slit.txt";
  std::ofstream(path) << "6 7\n"; // (1,1)-(2,1)
  PP::Feature_options options;
  options.source = PP::Feature_source::file;
  options.feature_file = path;
  const PP::Feature_report report = PP::compute_feature_structure(mesh, options);
  EXPECT_EQ(report.feature_edges, 1u);
  EXPECT_EQ(report.hard, 1u);
  EXPECT_EQ(report.cut_components, 1u);
  EXPECT_EQ(report.sectors, 2u);
  expect_feature_structure_invariants(mesh, report);
  const PP::Feature_cut_mesh<Point> cut = PP::build_feature_cut_mesh(mesh);
  ASSERT_EQ(cut.components.size(), 1u);
  EXPECT_EQ(cut.components[0].number_of_boundary_loops, 2u); // the outer boundary and the slit
  EXPECT_EQ(cut.components[0].genus, 0);
}

} // namespace

namespace {

using namespace penner_features_test;

// Real data with many components. Counts measured with the default options (CGAL 5.5 data set).
TEST(FeaturesBoundary, BonesManyClosedComponents)
{
  Mesh mesh = load_data_mesh("meshes/bones.off");
  const PP::Feature_report report = PP::compute_feature_structure(mesh, PP::Feature_options());
  EXPECT_EQ(report.detected, 699u);
  EXPECT_EQ(report.after_cleanup, 538u);
  EXPECT_EQ(report.feature_edges, 538u);
  EXPECT_EQ(report.hard, 512u);
  EXPECT_EQ(report.feature_components, 43u);
  EXPECT_EQ(report.cut_components, 52u);
  EXPECT_EQ(report.corner_faces_split, 141u);
  EXPECT_EQ(report.interior_faces_split, 0u);
  EXPECT_EQ(report.loop_edges_split, 0u);
  expect_feature_structure_invariants(mesh, report);
}

TEST(FeaturesBoundary, B9ManyComponentsWithBoundaryNeedsALoopSplit)
{
  Mesh mesh = load_data_mesh("meshes/b9_mesh.off");
  const PP::Feature_report report = PP::compute_feature_structure(mesh, PP::Feature_options());
  EXPECT_EQ(report.detected, 2307u);
  EXPECT_EQ(report.after_cleanup, 1136u);
  EXPECT_EQ(report.feature_edges, 1137u);
  EXPECT_EQ(report.hard, 1084u);
  EXPECT_EQ(report.feature_components, 120u);
  EXPECT_EQ(report.cut_components, 262u);
  EXPECT_EQ(report.corner_faces_split, 548u);
  // faces with two boundary edges (or a boundary and a feature edge) are split too; their centroids
  // are the interior vertices the 44 components without one used to get from a separate split
  EXPECT_EQ(report.boundary_corner_faces_split, 243u);
  EXPECT_EQ(report.interior_faces_split, 0u);
  EXPECT_EQ(report.loop_edges_split, 1u);
  EXPECT_EQ(report.refinement_vertices_added, 548u + 243u + 0u + 1u);
  expect_feature_structure_invariants(mesh, report);
}

} // namespace
