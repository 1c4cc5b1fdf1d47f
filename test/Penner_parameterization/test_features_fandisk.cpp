// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "features_test_support.h"

#include <CGAL/Penner_parameterization/features/detect_features.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <iostream>

namespace {

using namespace penner_features_test;
namespace PMP = CGAL::Polygon_mesh_processing;

void print(const PP::Feature_report& r)
{
  std::cout << "fandisk: detected " << r.detected << ", after_cleanup " << r.after_cleanup << ", feature_edges "
            << r.feature_edges << ", hard " << r.hard << ", soft " << r.soft << ", feature_components "
            << r.feature_components << ", cut_components " << r.cut_components << ", sectors " << r.sectors
            << ", vertices added " << r.refinement_vertices_added << " (corner " << r.corner_faces_split
            << ", interior " << r.interior_faces_split << ", loop " << r.loop_edges_split << ")" << std::endl;
}

TEST(FeaturesFandisk, StableCountsAndInvariants)
{
  Mesh mesh = load_data_mesh("meshes/fandisk.off");
  ASSERT_EQ(mesh.number_of_vertices(), 6475u);
  const double area = PMP::area(mesh), volume = PMP::volume(mesh);
  const PP::Feature_report report = PP::compute_feature_structure(mesh, PP::Feature_options());
  print(report);

  // Measured with the default 60 degree threshold (CGAL 5.5 data set).
  EXPECT_EQ(report.detected, 699u);
  EXPECT_EQ(report.after_cleanup, 699u);
  EXPECT_EQ(report.feature_edges, 699u);
  EXPECT_EQ(report.hard, 688u);
  EXPECT_EQ(report.soft, 11u);
  EXPECT_EQ(report.feature_components, 1u);
  EXPECT_EQ(report.cut_components, 12u);
  EXPECT_EQ(report.sectors, 1398u);
  EXPECT_EQ(report.corner_faces_split, 18u);
  EXPECT_EQ(report.interior_faces_split, 0u);
  EXPECT_EQ(report.loop_edges_split, 0u);
  // A forest has (feature vertices - components) edges; the soft edges are the independent cycles, and on
  // a sphere the feature graph cuts E - V + C + 1 regions (Euler's formula for a plane graph).
  const std::size_t feature_vertices = report.hard + report.feature_components;
  EXPECT_EQ(report.soft, report.feature_edges - feature_vertices + report.feature_components);
  EXPECT_EQ(report.cut_components, report.feature_edges - feature_vertices + report.feature_components + 1);
  // Every feature vertex is interior here, so it has as many sectors as feature edges.
  EXPECT_EQ(report.sectors, 2 * report.feature_edges);
  EXPECT_EQ(report.refinement_vertices_added,
            report.corner_faces_split + report.interior_faces_split + report.loop_edges_split);
  EXPECT_EQ(mesh.number_of_vertices(), 6475u + report.refinement_vertices_added);

  EXPECT_NEAR(PMP::area(mesh), area, 1e-12 * area);
  EXPECT_NEAR(PMP::volume(mesh), volume, 1e-12 * volume);
  EXPECT_TRUE(mesh.is_valid(false));
  expect_feature_structure_invariants(mesh, report);
}

TEST(FeaturesFandisk, CleanupLeavesNoFullyTaggedFaceNorSmallComponent)
{
  Mesh mesh = load_data_mesh("meshes/fandisk.off");
  const PP::Feature_detection_counts counts = PP::detect_features(mesh, 60.);
  EXPECT_GE(counts.detected, counts.after_cleanup);
  auto is_feature = PP::edge_is_feature_map(mesh);
  for (Mesh::Face_index f : mesh.faces()) {
    int n = 0;
    for (Mesh::Halfedge_index h : halfedges_around_face(mesh.halfedge(f), mesh)) n += get(is_feature, mesh.edge(h)) ? 1 : 0;
    EXPECT_LT(n, 3) << "face " << f;
  }
  const PP::internal::Feature_graph_components components = PP::internal::feature_graph_components(mesh, is_feature);
  for (std::size_t c = 0; c < components.number_of_components; ++c) EXPECT_GT(components.edges_per_component[c], 4u);
}

} // namespace
