// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "features_test_support.h"
#include "rigid_motion_test_support.h"

#include <CGAL/Penner_parameterization/features/detect_features.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <vector>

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

// The hysteresis band of detect_features(): the prism's sides, at the threshold exactly, continue its
// caps and are features under any rotation; without the band, round-off decides edge by edge (29 to
// 32 of the 36 over six motions when the band was added).
TEST(FeaturesPrism, EdgesAtTheThresholdFollowTheCurvesTheyContinueUnderRotations)
{
  namespace M = penner_test_motions;
  std::vector<CGAL::Aff_transformation_3<Kernel>> motions = {CGAL::Aff_transformation_3<Kernel>(CGAL::IDENTITY)};
  for (const auto& q : M::generic_quaternions()) motions.push_back(M::rotation_of_quaternion<Kernel>(q));
  std::size_t differ_without_band = 0;
  for (const auto& motion : motions) {
    Mesh prism = M::hexagonal_prism<Mesh>(4, motion);
    Mesh plain = prism;
    EXPECT_EQ(PP::detect_features(prism, 60.).detected, 36u) << "12 cap edges and 24 side edges";
    differ_without_band += PP::detect_features(plain, 60., 0.).detected != 36u ? 1 : 0;
  }
  EXPECT_GT(differ_without_band, 0u) << "the case no longer tests the band";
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

// The named-parameter overload is the options overload with the same values (CGAL's and the
// package's parameters chained), and each parameter reaches the stage.
TEST(FeaturesCube, NamedParametersSetTheOptions)
{
  auto same = [](const PP::Feature_report& a, const PP::Feature_report& b) {
    EXPECT_EQ(a.detected, b.detected);
    EXPECT_EQ(a.feature_edges, b.feature_edges);
    EXPECT_EQ(a.hard, b.hard);
    EXPECT_EQ(a.sectors, b.sectors);
    EXPECT_EQ(a.refinement_vertices_added, b.refinement_vertices_added);
  };
  Mesh defaults = load_data_mesh("meshes/cube.off"), with_options = defaults, named = defaults;
  same(PP::compute_feature_structure(defaults), PP::compute_feature_structure(with_options, PP::Feature_options()));

  // a sharpness angle above the cube's right angles finds nothing
  PP::Feature_options steep;
  steep.angle_degrees = 100.;
  Mesh a = load_data_mesh("meshes/cube.off"), b = a;
  const PP::Feature_report by_options = PP::compute_feature_structure(a, steep);
  const PP::Feature_report by_name = PP::compute_feature_structure(b, CGAL::parameters::sharpness_angle(100.));
  EXPECT_EQ(by_name.detected, 0u);
  same(by_options, by_name);

  Mesh none = load_data_mesh("meshes/cube.off");
  EXPECT_EQ(PP::compute_feature_structure(none, PP::parameters::feature_source(PP::Feature_source::none)).feature_edges, 0u);

  // given flags: the four edges of the cube around one axis' face ring, as a map of the mesh itself
  Mesh given = load_data_mesh("meshes/cube.off");
  PP::detect_features(given, 60.);
  auto detected = given.add_property_map<Mesh::Edge_index, bool>("e:test_detected", false).first;
  std::size_t kept = 0;
  for (Mesh::Edge_index e : given.edges()) {
    const bool keep = get(PP::edge_is_feature_map(given), e) && kept < 4;
    put(detected, e, keep);
    kept += keep;
  }
  ASSERT_EQ(kept, 4u);
  Mesh hard_given = given;
  const PP::Feature_report from_map =
    PP::compute_feature_structure(given, CGAL::parameters::edge_is_constrained_map(detected));
  EXPECT_EQ(from_map.detected, 4u);

  // a hard map chained after CGAL's parameters: every given feature edge is hard
  auto hard_detected = hard_given.property_map<Mesh::Edge_index, bool>("e:test_detected").first;
  const PP::Feature_report all_hard = PP::compute_feature_structure(
    hard_given, PP::parameters::hard_edge_map(hard_detected, CGAL::parameters::edge_is_constrained_map(hard_detected)));
  EXPECT_EQ(all_hard.detected, 4u);
  std::size_t hard_features = 0, features = 0;
  for (Mesh::Edge_index e : hard_given.edges()) {
    features += get(PP::edge_is_feature_map(hard_given), e);
    hard_features += get(PP::edge_is_feature_map(hard_given), e) && get(PP::edge_is_hard_map(hard_given), e);
  }
  EXPECT_EQ(all_hard.hard, hard_features);
  EXPECT_EQ(hard_features, features);
}

} // namespace
