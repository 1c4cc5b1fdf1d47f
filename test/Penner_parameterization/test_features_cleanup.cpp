// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "features_test_support.h"

#include <CGAL/Penner_parameterization/features/detect_features.h>

namespace {

using namespace penner_features_test;

void tag(Mesh& mesh, int nx, int i0, int j0, int i1, int j1)
{
  const auto at = [&](int i, int j) { return Mesh::Vertex_index(static_cast<Mesh::size_type>(j * (nx + 1) + i)); };
  const auto h = halfedge(at(i0, j0), at(i1, j1), mesh);
  ASSERT_TRUE(h.second);
  put(PP::edge_is_feature_map(mesh), mesh.edge(h.first), true);
}

bool is_tagged(Mesh& mesh, int nx, int i0, int j0, int i1, int j1)
{
  const auto at = [&](int i, int j) { return Mesh::Vertex_index(static_cast<Mesh::size_type>(j * (nx + 1) + i)); };
  return get(PP::edge_is_feature_map(mesh), mesh.edge(halfedge(at(i0, j0), at(i1, j1), mesh).first));
}

TEST(FeaturesCleanup, FullyTaggedFaceIsUntagged)
{
  Mesh mesh = load_data_mesh("meshes/cube.off");
  PP::detect_features(mesh, 60.);
  // Tag one diagonal too: its two triangles now have all three edges tagged.
  Mesh::Edge_index diagonal;
  for (Mesh::Edge_index e : mesh.edges())
    if (!get(PP::edge_is_feature_map(mesh), e)) diagonal = e;
  put(PP::edge_is_feature_map(mesh), diagonal, true);
  ASSERT_EQ(count_features(mesh), 13u);

  EXPECT_EQ(PP::clean_up_features(mesh), 8u); // the diagonal and the four cube edges of its square go
  EXPECT_FALSE(get(PP::edge_is_feature_map(mesh), diagonal));
  for (Mesh::Halfedge_index h : {mesh.halfedge(diagonal), mesh.opposite(mesh.halfedge(diagonal))})
    for (Mesh::Halfedge_index g : halfedges_around_face(h, mesh)) EXPECT_FALSE(get(PP::edge_is_feature_map(mesh), mesh.edge(g)));
}

TEST(FeaturesCleanup, AdjacentFullyTaggedFacesAreBothUntagged)
{
  const int n = 10;
  Mesh mesh = make_grid(n, n, [](int, int) { return 0.; });
  // The square (3,3)-(4,4) with its diagonal: two fully tagged triangles sharing the diagonal,
  // attached to a long path so that their component is not dropped as small.
  tag(mesh, n, 3, 3, 4, 3);
  tag(mesh, n, 4, 3, 4, 4);
  tag(mesh, n, 3, 3, 4, 4);
  tag(mesh, n, 3, 3, 3, 4);
  tag(mesh, n, 3, 4, 4, 4);
  for (int i = 4; i < 9; ++i) tag(mesh, n, i, 4, i + 1, 4);
  ASSERT_EQ(count_features(mesh), 10u);
  // Deciding from the tags on entry removes all five; face-by-face untagging would keep two of them.
  EXPECT_EQ(PP::clean_up_features(mesh), 5u);
  EXPECT_FALSE(is_tagged(mesh, n, 3, 3, 4, 3));
  EXPECT_FALSE(is_tagged(mesh, n, 4, 3, 4, 4));
  EXPECT_FALSE(is_tagged(mesh, n, 3, 3, 4, 4));
  EXPECT_FALSE(is_tagged(mesh, n, 3, 3, 3, 4));
  EXPECT_FALSE(is_tagged(mesh, n, 3, 4, 4, 4));
  for (int i = 4; i < 9; ++i) EXPECT_TRUE(is_tagged(mesh, n, i, 4, i + 1, 4));
}

TEST(FeaturesCleanup, SmallFeatureComponentsAreDropped)
{
  const int n = 10;
  Mesh mesh = make_grid(n, n, [](int, int) { return 0.; });
  for (int i = 1; i < 5; ++i) tag(mesh, n, i, 2, i + 1, 2); // 4 edges: dropped
  for (int i = 1; i < 6; ++i) tag(mesh, n, i, 6, i + 1, 6); // 5 edges: kept
  tag(mesh, n, 8, 8, 8, 9);                                 // 1 edge: dropped
  ASSERT_EQ(count_features(mesh), 10u);
  EXPECT_EQ(PP::clean_up_features(mesh), 5u);
  for (int i = 1; i < 5; ++i) EXPECT_FALSE(is_tagged(mesh, n, i, 2, i + 1, 2));
  for (int i = 1; i < 6; ++i) EXPECT_TRUE(is_tagged(mesh, n, i, 6, i + 1, 6));
  EXPECT_FALSE(is_tagged(mesh, n, 8, 8, 8, 9));
}

TEST(FeaturesCleanup, DetectionRejectsBadAngleAndNeverTagsBoundary)
{
  Mesh mesh = load_data_mesh("meshes/open_cube.off");
  EXPECT_THROW(PP::detect_features(mesh, 0.), PP::Input_error);
  EXPECT_THROW(PP::detect_features(mesh, -5.), PP::Input_error);
  EXPECT_THROW(PP::detect_features(mesh, 200.), PP::Input_error);
  const PP::Feature_detection_counts counts = PP::detect_features(mesh, 60.);
  EXPECT_EQ(counts.detected, 8u); // the 12 cube edges minus the 4 of the open side
  EXPECT_EQ(counts.after_cleanup, 8u);
  for (Mesh::Edge_index e : mesh.edges()) EXPECT_FALSE(mesh.is_border(e) && get(PP::edge_is_feature_map(mesh), e));
}

} // namespace
