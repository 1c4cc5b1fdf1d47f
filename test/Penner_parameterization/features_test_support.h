// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Shared fixtures and property checks of the features-stage tests (not a test itself: the CMake glob
// only picks up test_*.cpp).

#ifndef CGAL_PENNER_PARAMETERIZATION_TEST_FEATURES_TEST_SUPPORT_H
#define CGAL_PENNER_PARAMETERIZATION_TEST_FEATURES_TEST_SUPPORT_H

#include <CGAL/Penner_parameterization/features/Feature_cut_mesh.h>
#include <CGAL/Penner_parameterization/features/compute_feature_structure.h>
#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/internal/features/feature_graph.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/config.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace penner_features_test {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PP = CGAL::Penner_parameterization;

inline Mesh load_data_mesh(const std::string& name)
{
  Mesh mesh;
  const std::string path = CGAL::data_file_path(name);
  EXPECT_TRUE(CGAL::IO::read_polygon_mesh(path, mesh)) << "cannot read " << path;
  EXPECT_FALSE(mesh.is_empty()) << path;
  return mesh;
}

/// an (nx+1) x (ny+1) vertex grid on [0,nx] x [0,ny], z = height(x, y), each square cut by the same diagonal.
inline Mesh make_grid(int nx, int ny, const std::function<double(int, int)>& height)
{
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) v.push_back(mesh.add_vertex(Point(i, j, height(i, j))));
  const auto at = [&](int i, int j) { return v[static_cast<std::size_t>(j * (nx + 1) + i)]; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return mesh;
}

/// A flat disk (a center, rings at radius 1/2 and 1) with three straight feature curves from the
/// center to the boundary at 0, `thin_degrees` and 180 degrees: the sector between the first two is
/// thin, and the field reads it as 0 quarter turns (paper §6 needs at least 1). Vertex 0 is the
/// center; `features` receives the feature edges as vertex pairs, the thin sector's two first.
inline Mesh make_fan_with_thin_sector(double thin_degrees, std::vector<std::pair<std::size_t, std::size_t>>& features)
{
  std::vector<double> angles = {0., thin_degrees};
  for (int a = 15; a < 360; a += 15) angles.push_back(a);
  const std::size_t n = angles.size(), spoke_at_180 = 2 + 11; // 15 * (11 + 1) = 180
  Mesh mesh;
  const Mesh::Vertex_index center = mesh.add_vertex(Point(0, 0, 0));
  std::vector<Mesh::Vertex_index> inner, outer;
  for (double a : angles) {
    const double r = a * CGAL_PI / 180.;
    inner.push_back(mesh.add_vertex(Point(0.5 * std::cos(r), 0.5 * std::sin(r), 0)));
  }
  for (double a : angles) {
    const double r = a * CGAL_PI / 180.;
    outer.push_back(mesh.add_vertex(Point(std::cos(r), std::sin(r), 0)));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    mesh.add_face(center, inner[i], inner[j]);
    mesh.add_face(inner[i], outer[i], outer[j]);
    mesh.add_face(inner[i], outer[j], inner[j]);
  }
  features.clear();
  for (std::size_t k : {std::size_t(0), std::size_t(1), spoke_at_180}) features.emplace_back(std::size_t(center), std::size_t(inner[k]));
  for (std::size_t k : {std::size_t(0), std::size_t(1), spoke_at_180}) features.emplace_back(std::size_t(inner[k]), std::size_t(outer[k]));
  return mesh;
}

/// appends a copy of `part` to `mesh`, moved by (dx, 0, 0).
inline void append_translated(Mesh& mesh, const Mesh& part, double dx)
{
  const std::size_t first = mesh.number_of_vertices();
  CGAL::copy_face_graph(part, mesh);
  for (Mesh::Vertex_index v : mesh.vertices())
    if (static_cast<std::size_t>(v) >= first) mesh.point(v) = mesh.point(v) + Kernel::Vector_3(dx, 0, 0);
}

inline std::size_t count_features(Mesh& mesh)
{
  std::size_t n = 0;
  for (Mesh::Edge_index e : mesh.edges()) n += get(PP::edge_is_feature_map(mesh), e) ? 1 : 0;
  return n;
}

/// the report fields that describe the final mesh, counted from its property maps, for tests that run
/// the stage's steps one by one.
inline PP::Feature_report measure_feature_report(Mesh& mesh)
{
  PP::Feature_report report;
  auto is_feature = PP::edge_is_feature_map(mesh);
  for (Mesh::Edge_index e : mesh.edges()) {
    report.feature_edges += get(is_feature, e) ? 1 : 0;
    report.hard += get(PP::edge_is_hard_map(mesh), e) ? 1 : 0;
  }
  report.soft = report.feature_edges - report.hard;
  report.feature_components = PP::internal::feature_graph_components(mesh, is_feature).number_of_components;
  report.cut_components = PP::internal::cut_face_components(mesh, is_feature).number_of_components;
  for (Mesh::Halfedge_index h : mesh.halfedges()) report.sectors += get(PP::halfedge_is_sector_start_map(mesh), h) ? 1 : 0;
  return report;
}

/// Everything the later stages rely on after `compute_feature_structure()`, checked from scratch.
inline void expect_feature_structure_invariants(Mesh& mesh, const PP::Feature_report& report)
{
  auto is_feature = PP::edge_is_feature_map(mesh);
  auto is_hard = PP::edge_is_hard_map(mesh);
  auto is_start = PP::halfedge_is_sector_start_map(mesh);

  std::size_t features = 0, hard = 0;
  for (Mesh::Edge_index e : mesh.edges()) {
    features += get(is_feature, e) ? 1 : 0;
    hard += get(is_hard, e) ? 1 : 0;
    EXPECT_FALSE(get(is_hard, e) && !get(is_feature, e)) << "hard edge " << e << " is not a feature";
    EXPECT_FALSE(mesh.is_border(e) && get(is_feature, e)) << "boundary edge " << e << " is a feature";
  }
  EXPECT_EQ(features, report.feature_edges);
  EXPECT_EQ(hard, report.hard);
  EXPECT_EQ(report.hard + report.soft, report.feature_edges);

  for (Mesh::Face_index f : mesh.faces()) {
    int n = 0;
    // at most one cut edge: feature or mesh boundary (the cross field's precondition)
    for (Mesh::Halfedge_index h : halfedges_around_face(mesh.halfedge(f), mesh))
      n += get(is_feature, mesh.edge(h)) || mesh.is_border(mesh.edge(h)) ? 1 : 0;
    EXPECT_LE(n, 1) << "face " << f;
  }

  // Forest: acyclic, one tree per feature component (so hard == sum of (V_c - 1)), touching every feature vertex.
  PP::internal::Index_disjoint_sets sets(mesh.number_of_vertices());
  for (Mesh::Edge_index e : mesh.edges()) {
    if (!get(is_hard, e)) continue;
    const std::size_t a = mesh.vertex(e, 0), b = mesh.vertex(e, 1);
    EXPECT_NE(sets.find(a), sets.find(b)) << "hard edges form a cycle through edge " << e;
    sets.join(a, b);
  }
  const PP::internal::Feature_graph_components components = PP::internal::feature_graph_components(mesh, is_feature);
  EXPECT_EQ(components.number_of_components, report.feature_components);
  std::size_t forest_size = 0;
  for (std::size_t c = 0; c < components.number_of_components; ++c) forest_size += components.vertices_per_component[c] - 1;
  EXPECT_EQ(hard, forest_size);
  for (Mesh::Vertex_index v : mesh.vertices()) {
    if (components.vertex_component[v] == PP::internal::no_label) continue;
    bool touches = false;
    for (Mesh::Halfedge_index h : halfedges_around_target(v, mesh)) touches = touches || get(is_hard, mesh.edge(h));
    EXPECT_TRUE(touches) << "feature vertex " << v << " touches no hard edge";
  }

  // Interior vertex in every cut component.
  const PP::internal::Cut_face_components regions = PP::internal::cut_face_components(mesh, is_feature);
  EXPECT_EQ(regions.number_of_components, report.cut_components);
  std::vector<bool> has_interior(regions.number_of_components, false);
  for (Mesh::Face_index f : mesh.faces())
    for (Mesh::Vertex_index v : vertices_around_face(mesh.halfedge(f), mesh))
      if (PP::internal::is_cut_interior_vertex(mesh, is_feature, v)) has_interior[regions.face_component[f]] = true;
  for (std::size_t c = 0; c < regions.number_of_components; ++c) EXPECT_TRUE(has_interior[c]) << "cut component " << c;

  // Cut mesh: components equal the flood-fill regions, loops with features hold a hard edge,
  // and the Euler characteristic changes by exactly the duplicated vertices and edges.
  const PP::Feature_cut_mesh<Point> cut = PP::build_feature_cut_mesh(mesh);
  EXPECT_TRUE(cut.mesh.is_valid(false));
  EXPECT_EQ(cut.number_of_components, regions.number_of_components);
  auto face_ancestor = cut.face_ancestor_map();
  auto face_component = cut.face_component_map();
  std::vector<std::size_t> region_to_component(regions.number_of_components, PP::internal::no_label);
  for (Mesh::Face_index f : cut.mesh.faces()) {
    EXPECT_EQ(get(face_ancestor, f), f);
    std::size_t& image = region_to_component[regions.face_component[f]];
    if (image == PP::internal::no_label) image = get(face_component, f);
    EXPECT_EQ(image, get(face_component, f)) << "face " << f << " (regions and cut components disagree)";
  }
  for (const PP::Cut_boundary_loop& loop : cut.boundary_loops) EXPECT_TRUE(loop.has_hard_edge || !loop.has_feature_edge);

  // Walking clockwise from each sector start, as documented, covers every corner of every feature
  // vertex exactly once and stops at a feature or boundary edge.
  std::vector<int> corner_visits(mesh.number_of_halfedges(), 0);
  for (Mesh::Halfedge_index h : mesh.halfedges()) {
    if (!get(is_start, h)) continue;
    EXPECT_FALSE(mesh.is_border(h));
    EXPECT_TRUE(get(is_feature, mesh.edge(h)) || mesh.is_border(mesh.edge(h)));
    Mesh::Halfedge_index c = h;
    for (std::size_t steps = 0;; ++steps) {
      ++corner_visits[c];
      const Mesh::Edge_index side = mesh.edge(mesh.next(c));
      if (get(is_feature, side) || mesh.is_border(side) || steps > mesh.number_of_halfedges()) break;
      c = mesh.opposite(mesh.next(c));
    }
  }
  for (Mesh::Halfedge_index h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    const bool at_feature_vertex = components.vertex_component[mesh.target(h)] != PP::internal::no_label;
    EXPECT_EQ(corner_visits[h], at_feature_vertex ? 1 : 0) << "corner " << h;
  }

  std::size_t sectors = 0, sector_vertices = 0;
  for (Mesh::Halfedge_index h : mesh.halfedges()) sectors += get(is_start, h) ? 1 : 0;
  for (Mesh::Vertex_index v : mesh.vertices()) sector_vertices += components.vertex_component[v] != PP::internal::no_label ? 1 : 0;
  EXPECT_EQ(sectors, report.sectors);
  // Each sector is one cut vertex; every other vertex on a face is copied once (isolated vertices are not).
  std::size_t isolated = 0;
  for (Mesh::Vertex_index v : mesh.vertices()) isolated += mesh.is_isolated(v) ? 1 : 0;
  EXPECT_EQ(cut.mesh.number_of_vertices(), mesh.number_of_vertices() - isolated - sector_vertices + sectors);
  EXPECT_EQ(cut.mesh.number_of_edges(), mesh.number_of_edges() + features);
  EXPECT_EQ(cut.mesh.number_of_faces(), mesh.number_of_faces());
  const long chi = static_cast<long>(mesh.number_of_vertices() - isolated) - static_cast<long>(mesh.number_of_edges()) +
                   static_cast<long>(mesh.number_of_faces());
  long chi_cut = 0;
  std::size_t loops = 0;
  for (const PP::Cut_component& c : cut.components) {
    chi_cut += c.euler_characteristic;
    loops += c.number_of_boundary_loops;
    EXPECT_GE(c.genus, 0);
    EXPECT_EQ(2 - 2 * c.genus - static_cast<long>(c.number_of_boundary_loops), c.euler_characteristic);
  }
  EXPECT_EQ(loops, cut.boundary_loops.size());
  EXPECT_EQ(chi_cut, chi + static_cast<long>(sectors - sector_vertices) - static_cast<long>(features));
  // The loops of the cut mesh are the loops found on the input mesh.
  EXPECT_EQ(cut.boundary_loops.size(), PP::internal::cut_boundary_loops(mesh, is_feature).loops.size());
}

} // namespace penner_features_test

#endif // CGAL_PENNER_PARAMETERIZATION_TEST_FEATURES_TEST_SUPPORT_H
