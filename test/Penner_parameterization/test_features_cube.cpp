// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "features_test_support.h"

#include <CGAL/Penner_parameterization/features/detect_features.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>

namespace {

using namespace penner_features_test;
namespace PMP = CGAL::Polygon_mesh_processing;

TEST(FeaturesCube, DetectsTwelveFeatureEdges)
{
  Mesh mesh = load_data_mesh("meshes/cube.off");
  const PP::Feature_detection_counts counts = PP::detect_features(mesh, 60.);
  EXPECT_EQ(counts.detected, 12u);
  EXPECT_EQ(counts.after_cleanup, 12u);
  EXPECT_EQ(count_features(mesh), 12u);
  // The cut mesh finds CGAL's feature map on a const mesh by this name.
  EXPECT_TRUE((mesh.property_map<Mesh::Edge_index, bool>(PP::Feature_property_names::feature).second));
  // The face diagonals are flat, the cube edges right angles.
  PP::compute_dihedral_defects(mesh);
  for (Mesh::Edge_index e : mesh.edges()) {
    const double expected = get(PP::edge_is_feature_map(mesh), e) ? CGAL_PI / 2 : 0.;
    EXPECT_NEAR(get(PP::edge_dihedral_defect_map(mesh), e), expected, 1e-12);
  }
}

TEST(FeaturesCube, RefinementKeepsSurfaceAndLeavesOneFeaturePerFace)
{
  Mesh mesh = load_data_mesh("meshes/cube.off");
  const double area = PMP::area(mesh), volume = PMP::volume(mesh);
  const PP::Feature_report report = PP::compute_feature_structure(mesh, PP::Feature_options());

  EXPECT_EQ(report.detected, 12u);
  EXPECT_EQ(report.after_cleanup, 12u);
  EXPECT_EQ(report.corner_faces_split, 12u); // every triangle holds two cube edges
  EXPECT_EQ(report.interior_faces_split, 0u);
  EXPECT_EQ(report.feature_edges, 12u + report.loop_edges_split);
  EXPECT_EQ(report.hard, 7u + report.loop_edges_split); // a spanning tree of the 8 cube corners
  EXPECT_EQ(report.feature_components, 1u);
  EXPECT_EQ(report.cut_components, 6u);
  EXPECT_EQ(report.refinement_vertices_added, mesh.number_of_vertices() - 8u);
  EXPECT_EQ(report.refinement_vertices_added, 12u + report.loop_edges_split);
  EXPECT_EQ(report.sectors, 8u * 3u + 2u * report.loop_edges_split);

  EXPECT_NEAR(PMP::area(mesh), area, 1e-12 * area);
  EXPECT_NEAR(PMP::volume(mesh), volume, 1e-12 * volume);
  EXPECT_TRUE(mesh.is_valid(false));
  EXPECT_TRUE(CGAL::is_triangle_mesh(mesh));
  expect_feature_structure_invariants(mesh, report);
}

TEST(FeaturesCube, CutMeshIsSixDisks)
{
  Mesh mesh = load_data_mesh("meshes/cube.off");
  const PP::Feature_report report = PP::compute_feature_structure(mesh, PP::Feature_options());
  const PP::Feature_cut_mesh<Point> cut = PP::build_feature_cut_mesh(mesh);
  ASSERT_EQ(cut.number_of_components, 6u);
  ASSERT_EQ(cut.boundary_loops.size(), 6u);
  for (const PP::Cut_component& c : cut.components) {
    EXPECT_EQ(c.euler_characteristic, 1);
    EXPECT_EQ(c.genus, 0);
    EXPECT_EQ(c.number_of_boundary_loops, 1u);
    EXPECT_EQ(c.faces.size(), mesh.number_of_faces() / 6);
  }
  auto vertex_ancestor = cut.vertex_ancestor_map();
  auto edge_ancestor = cut.edge_ancestor_map();
  for (Mesh::Vertex_index v : cut.mesh.vertices()) EXPECT_EQ(cut.mesh.point(v), mesh.point(get(vertex_ancestor, v)));
  for (Mesh::Edge_index e : cut.mesh.edges()) {
    const Mesh::Edge_index a = get(edge_ancestor, e);
    // Border edges of the cut mesh come from feature edges (the cube is closed), and conversely.
    EXPECT_EQ(cut.mesh.is_border(e), get(PP::edge_is_feature_map(mesh), a));
    const Mesh::Vertex_index s = get(vertex_ancestor, cut.mesh.vertex(e, 0)), t = get(vertex_ancestor, cut.mesh.vertex(e, 1));
    EXPECT_TRUE((s == mesh.vertex(a, 0) && t == mesh.vertex(a, 1)) || (s == mesh.vertex(a, 1) && t == mesh.vertex(a, 0)));
  }
  for (const PP::Cut_boundary_loop& loop : cut.boundary_loops) {
    EXPECT_TRUE(loop.has_feature_edge);
    EXPECT_TRUE(loop.has_hard_edge);
    EXPECT_GE(loop.halfedges.size(), 4u);
  }
  (void)report;
}

TEST(FeaturesCube, WorksForAnotherPointType)
{
  using Other_point = CGAL::Simple_cartesian<double>::Point_3;
  const Mesh input = load_data_mesh("meshes/cube.off");
  CGAL::Surface_mesh<Other_point> mesh;
  CGAL::copy_face_graph(input, mesh, CGAL::parameters::default_values(),
                        CGAL::parameters::vertex_point_map(get(CGAL::vertex_point, mesh)));
  const PP::Feature_report report = PP::compute_feature_structure(mesh, PP::Feature_options());
  EXPECT_EQ(report.detected, 12u);
  EXPECT_EQ(report.cut_components, 6u);
  EXPECT_EQ(PP::build_feature_cut_mesh(mesh).number_of_components, 6u);
}

} // namespace
