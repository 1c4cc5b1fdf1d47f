// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Symmetric double cover of meshes with boundary (paper Section 6): structure, topology, symmetric
// Delaunay flips of random symmetric metrics, angle sums on Sigma, derivatives.

#include "intrinsic_test_utilities.h"

#include <CGAL/Penner_parameterization/features/Feature_cut_mesh.h>
#include <CGAL/Penner_parameterization/features/compute_feature_structure.h>

#include <algorithm>
#include <cstdio>

using namespace penner_test;
namespace PP = CGAL::Penner_parameterization;

namespace {

struct Case
{
  std::string label;
  Mesh mesh;
};

std::vector<Case> meshes_with_boundary()
{
  std::vector<Case> cases;
  cases.push_back({"mushroom", load_mesh("mushroom.off")});
  cases.push_back({"nefertiti", load_mesh("nefertiti.off")});
  cases.push_back({"cube cut into six squares", cut_along_sharp_edges(load_mesh("cube.off"), 60.)});
  cases.push_back({"fandisk-like cut of part.off", cut_along_sharp_edges(load_mesh("part.off"), 60.)});
  cases.push_back({"torus with two holes", with_holes(load_mesh("pipe.off"), {0, 150})});
  cases.push_back({"double torus with one hole", with_holes(load_mesh("eight.off"), {10})});
  {
    // The feature-cut fandisk of the features stage: 12 regions bounded by its sharp edges.
    Mesh fandisk = load_mesh("fandisk.off");
    PP::compute_feature_structure(fandisk, PP::Feature_options());
    cases.push_back({"cut fandisk", PP::build_feature_cut_mesh(fandisk).mesh});
  }
  return cases;
}

// max |lambda(R e) - lambda(e)| over all edges; 0 for an exactly symmetric metric
double symmetry_defect(const Triangulation& t)
{
  double defect = 0.;
  for (int e = 0; e < t.number_of_edges(); ++e)
    defect = std::max(defect, std::abs(t.lambda(e) - t.lambda(t.reflection(2 * e) / 2)));
  return defect;
}

// largest difference between the angle sums at Sigma vertices over the two sheets
double sigma_half_sum_defect(const Triangulation& t, std::size_t& sigma_vertices)
{
  std::vector<double> angle;
  t.corner_angles(angle);
  std::vector<double> first(t.number_of_vertices(), 0.), second(t.number_of_vertices(), 0.);
  for (int h = 0; h < t.number_of_halfedges(); ++h) {
    const int v = t.connectivity().target(t.connectivity().next(h));
    const int sheet = t.face_sheet(t.connectivity().face(h));
    if (sheet == 1) first[v] += angle[h];
    if (sheet == 2) second[v] += angle[h];
  }
  double defect = 0.;
  sigma_vertices = 0;
  for (int v = 0; v < t.number_of_vertices(); ++v) {
    if (!t.is_symmetry_line_vertex(v)) continue;
    ++sigma_vertices;
    defect = std::max(defect, std::abs(first[v] - second[v]));
  }
  return defect;
}

} // namespace

TEST(IntrinsicDoubleCover, StructureAndMapsOfTheInitialCover)
{
  for (const Case& c : meshes_with_boundary()) {
    SCOPED_TRACE(c.label);
    Triangulation t(c.mesh);
    ASSERT_TRUE(t.is_double_cover());
    EXPECT_EQ(t.check_reflection_structure(), "");
    EXPECT_EQ(t.number_of_faces(), 2 * static_cast<int>(num_faces(c.mesh)));
    EXPECT_EQ(t.number_of_coordinates(), static_cast<int>(num_edges(c.mesh)));
    std::size_t sigma_edges = 0, border_edges = 0;
    for (int e = 0; e < t.number_of_edges(); ++e) {
      if (!t.is_symmetry_line_edge(e)) continue;
      ++sigma_edges;
      EXPECT_EQ(t.reflection(2 * e), t.connectivity().opposite(2 * e));
      EXPECT_TRUE(c.mesh.is_border(Mesh::Edge_index(t.source_edge(e))));
    }
    for (auto e : edges(c.mesh))
      if (c.mesh.is_border(e)) ++border_edges;
    EXPECT_EQ(sigma_edges, border_edges);
    EXPECT_EQ(symmetry_defect(t), 0.);
    for (int v = 0; v < t.number_of_vertices(); ++v) {
      const int r = t.vertex_reflection(v);
      EXPECT_EQ(t.vertex_reflection(r), v);
      EXPECT_EQ(t.source_vertex(r), t.source_vertex(v));
      EXPECT_EQ(t.is_symmetry_line_vertex(v), c.mesh.is_border(Mesh::Vertex_index(t.source_vertex(v))));
    }
    // R reverses orientation: the mirror of h ends at the mirror of the source of h
    for (int h = 0; h < t.number_of_halfedges(); ++h)
      EXPECT_EQ(t.connectivity().target(t.reflection(h)), t.vertex_reflection(t.connectivity().source(h)));
    for (int f = 0; f < t.number_of_faces(); ++f)
      EXPECT_EQ(t.is_initial_first_sheet_face(f), f < static_cast<int>(num_faces(c.mesh)));
  }
}

TEST(IntrinsicDoubleCover, GenusIsTwiceTheGenusPlusBoundaryLoopsMinusOne)
{
  for (const Case& c : meshes_with_boundary()) {
    SCOPED_TRACE(c.label);
    // per component of the source mesh
    Mesh labelled = c.mesh;
    auto fcc = labelled.add_property_map<Mesh::Face_index, std::size_t>("f:cc", 0).first;
    const std::size_t ncc = CGAL::Polygon_mesh_processing::connected_components(labelled, fcc);
    std::vector<int> expected_chi(ncc);
    for (std::size_t k = 0; k < ncc; ++k) {
      Mesh part;
      std::map<Mesh::Vertex_index, Mesh::Vertex_index> vmap;
      for (auto f : faces(c.mesh)) {
        if (fcc[f] != k) continue;
        std::vector<Mesh::Vertex_index> vs;
        for (auto v : CGAL::vertices_around_face(halfedge(f, c.mesh), c.mesh)) {
          auto it = vmap.find(v);
          if (it == vmap.end()) it = vmap.emplace(v, part.add_vertex(c.mesh.point(v))).first;
          vs.push_back(it->second);
        }
        part.add_face(vs);
      }
      int loops = 0, genus = 0;
      boundary_loops_and_genus(part, loops, genus);
      ASSERT_GT(loops, 0);
      const int double_genus = 2 * genus + loops - 1;
      expected_chi[k] = 2 - 2 * double_genus;
    }
    Triangulation t(c.mesh);
    int nc = 0;
    const std::vector<int> component = face_components(t, nc);
    ASSERT_EQ(nc, static_cast<int>(ncc));
    const std::vector<int> chi = euler_characteristics(t, component, nc);
    // label the double cover components by the source component of a sheet-one face
    for (int f = 0; f < static_cast<int>(num_faces(c.mesh)); ++f)
      EXPECT_EQ(chi[component[f]], expected_chi[fcc[Mesh::Face_index(t.source_face(f))]]);
  }
}

TEST(IntrinsicDoubleCover, SymmetricDelaunayOfRandomSymmetricMetrics)
{
  std::size_t crossing = 0, virtual_diagonals = 0;
  for (const Case& c : meshes_with_boundary()) {
    SCOPED_TRACE(c.label);
    Triangulation t(c.mesh);
    for (unsigned seed : {1u, 2u, 3u}) {
      t.reset(perturbed(t, 1.5, seed));
      PP::Delaunay_options options;
      options.check_reflection_after_each_flip = true; // throws on a broken reflection structure
      PP::Delaunay_result r;
      ASSERT_NO_THROW(r = t.make_delaunay(options));
      EXPECT_TRUE(r.success);
      EXPECT_EQ(r.unexpected_configurations, 0u);
      EXPECT_GT(r.flips, 0u);
      EXPECT_EQ(t.check_reflection_structure(), "");
      EXPECT_EQ(t.connectivity().check_validity(), "");
      EXPECT_EQ(symmetry_defect(t), 0.);
      int failures = 0;
      for (int e = 0; e < t.number_of_edges(); ++e)
        if (!t.is_delaunay(e)) ++failures;
      EXPECT_EQ(failures, 0);
      std::vector<double> angle;
      EXPECT_EQ(t.corner_angles(angle), 0u);
      for (int h = 0; h < t.number_of_halfedges(); ++h) EXPECT_NEAR(angle[h], angle[t.reflection(h)], 1e-12);
      std::size_t sigma_vertices = 0;
      EXPECT_LE(sigma_half_sum_defect(t, sigma_vertices), 1e-12);
      EXPECT_GT(sigma_vertices, 0u);
      // Gauss-Bonnet on every component of M^d
      {
        int nc = 0;
        const std::vector<int> component = face_components(t, nc);
        const std::vector<int> chi = euler_characteristics(t, component, nc);
        const std::vector<double> sums = t.vertex_angle_sums();
        std::vector<double> curvature(nc, 0.);
        for (int v = 0; v < t.number_of_vertices(); ++v)
          curvature[component[t.connectivity().face(t.connectivity().vertex_halfedge(v))]] += 2. * pi - sums[v];
        for (int k = 0; k < nc; ++k) EXPECT_NEAR(curvature[k], 2. * pi * chi[k], 1e-8);
      }
      for (int h = 0; h < t.number_of_halfedges(); ++h) {
        if (t.halfedge_type(h) == PP::crossing_symmetry) ++crossing;
        if (t.halfedge_type(h) == PP::virtual_diagonal) ++virtual_diagonals;
      }
      // undoing the flips restores the initial cover
      Triangulation initial(c.mesh);
      initial.reset(perturbed(initial, 1.5, seed));
      const std::vector<double> lambda0 = initial.lambdas();
      t.undo_flips();
      EXPECT_EQ(t.check_reflection_structure(), "");
      double err = 0.;
      for (int e = 0; e < t.number_of_edges(); ++e) err = std::max(err, std::abs(t.lambda(e) - lambda0[e]));
      EXPECT_LE(err, 1e-12);
      for (int h = 0; h < t.number_of_halfedges(); ++h) {
        EXPECT_EQ(t.reflection(h), initial.reflection(h));
        EXPECT_EQ(t.halfedge_type(h), initial.halfedge_type(h));
        EXPECT_EQ(t.connectivity().next(h), initial.connectivity().next(h));
      }
    }
  }
  // the special cases of the symmetric flip table were exercised
  EXPECT_GT(crossing, 0u);
  EXPECT_GT(virtual_diagonals, 0u);
  std::printf("crossing halfedges %zu, virtual diagonal halfedges %zu\n", crossing, virtual_diagonals);
}

TEST(IntrinsicDoubleCover, InputMetricKeepsItsAngleSumsOnBothSheets)
{
  for (const Case& c : meshes_with_boundary()) {
    SCOPED_TRACE(c.label);
    Triangulation t(c.mesh);
    const std::vector<double> embedded = embedded_angle_sums(c.mesh);
    t.reset();
    const PP::Delaunay_result r = t.make_delaunay();
    ASSERT_TRUE(r.success);
    const std::vector<double> sums = t.vertex_angle_sums();
    double err = 0.;
    for (int v = 0; v < t.number_of_vertices(); ++v) {
      const double expected = (t.is_symmetry_line_vertex(v) ? 2. : 1.) * embedded[t.source_vertex(v)];
      err = std::max(err, std::abs(sums[v] - expected));
    }
    EXPECT_LE(err, 1e-10);
    std::size_t sigma_vertices = 0;
    EXPECT_LE(sigma_half_sum_defect(t, sigma_vertices), 1e-12);
  }
}

TEST(IntrinsicDoubleCover, AngleJacobianInReducedCoordinates)
{
  const Mesh tm = load_mesh("nefertiti.off");
  Triangulation t(tm), probe(tm);
  const Eigen::VectorXd x = perturbed(t, 1.5, 9);
  t.reset(x, true);
  PP::Delaunay_options options;
  options.need_jacobian = true;
  const PP::Delaunay_result r = t.make_delaunay(options);
  ASSERT_TRUE(r.success);
  EXPECT_GE(r.flips, 100u);
  const Eigen::SparseMatrix<double> jacobian = t.corner_angle_jacobian();
  const PP::Flip_sequence sequence = t.flip_sequence();
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0., 1.);
  const double eps = 1e-5;
  auto angles = [&](const Eigen::VectorXd& y) {
    probe.reset(y);
    probe.replay_flips(sequence);
    EXPECT_EQ(probe.check_reflection_structure(), "");
    std::vector<double> a;
    probe.corner_angles(a);
    return Eigen::VectorXd(Eigen::Map<Eigen::VectorXd>(a.data(), a.size()));
  };
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd v(x.size());
    for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = n(rng);
    v.normalize();
    const Eigen::VectorXd fd = (angles(x + eps * v) - angles(x - eps * v)) / (2. * eps);
    const Eigen::VectorXd jv = jacobian * v;
    EXPECT_LE((fd - jv).norm() / jv.norm(), 1e-6);
    std::printf("double cover: flips %zu, relative error %.3e\n", r.flips, (fd - jv).norm() / jv.norm());
  }
}

TEST(IntrinsicDoubleCover, RestrictionToTheSourceMesh)
{
  const Mesh tm = load_mesh("nefertiti.off");
  Triangulation t(tm);
  const Eigen::VectorXd x = perturbed(t, 0.5, 2);
  const std::vector<double> per_source_edge = t.source_edge_coordinates(x);
  ASSERT_EQ(per_source_edge.size(), num_edges(tm));
  t.reset(x);
  for (int e = 0; e < t.number_of_edges(); ++e) EXPECT_EQ(t.lambda(e), per_source_edge[t.source_edge(e)]);
}

TEST(IntrinsicDoubleCover, FlipOrderDoesNotChangeTheSymmetricDelaunayMetric)
{
  const Mesh tm = load_mesh("mushroom.off");
  Triangulation a(tm), b(tm);
  const Eigen::VectorXd x = perturbed(a, 1.5, 8);
  a.reset(x);
  b.reset(x);
  PP::Delaunay_options ob;
  ob.shuffle_seed = 99;
  ASSERT_TRUE(a.make_delaunay().success);
  ASSERT_TRUE(b.make_delaunay(ob).success);
  std::vector<double> la = a.lambdas(), lb = b.lambdas();
  std::sort(la.begin(), la.end());
  std::sort(lb.begin(), lb.end());
  double err = 0.;
  for (std::size_t i = 0; i < la.size(); ++i) err = std::max(err, std::abs(la[i] - lb[i]));
  EXPECT_LE(err, 1e-10);
  const std::vector<double> sa = a.vertex_angle_sums(), sb = b.vertex_angle_sums();
  for (std::size_t v = 0; v < sa.size(); ++v) EXPECT_NEAR(sa[v], sb[v], 1e-10);
}

TEST(IntrinsicDoubleCover, FlippingASymmetryLineEdgeCreatesACrossingEdge)
{
  const Mesh tm = load_mesh("nefertiti.off");
  Triangulation t(tm);
  int sigma = -1;
  for (int e = 0; e < t.number_of_edges() && sigma < 0; ++e)
    if (t.is_symmetry_line_edge(e)) sigma = e;
  ASSERT_GE(sigma, 0);
  const std::vector<double> before = t.lambdas();
  ASSERT_TRUE(t.flip_symmetric(sigma));
  EXPECT_EQ(t.check_reflection_structure(), "");
  EXPECT_EQ(t.halfedge_type(2 * sigma), PP::crossing_symmetry);
  EXPECT_EQ(t.reflection(2 * sigma), 2 * sigma);
  // the crossing edge joins a vertex to its mirror
  const auto& c = t.connectivity();
  EXPECT_EQ(c.target(2 * sigma), t.vertex_reflection(c.source(2 * sigma)));
  // flipping it back makes it a Sigma edge again
  ASSERT_TRUE(t.flip_symmetric(sigma));
  EXPECT_EQ(t.check_reflection_structure(), "");
  EXPECT_TRUE(t.is_symmetry_line_edge(sigma));
  EXPECT_NEAR(t.lambda(sigma), before[sigma], 1e-12);
  // a sheet-one edge is flipped together with its mirror
  int interior = -1;
  for (int e = 0; e < t.number_of_edges() && interior < 0; ++e)
    if (t.halfedge_type(2 * e) == PP::first_sheet && t.halfedge_type(2 * e + 1) == PP::first_sheet) {
      const int a = c.target(2 * e), b = c.source(2 * e);
      if (!t.is_symmetry_line_vertex(a) && !t.is_symmetry_line_vertex(b) &&
          !t.is_symmetry_line_vertex(c.target(c.next(2 * e))) && !t.is_symmetry_line_vertex(c.target(c.next(2 * e + 1))))
        interior = e;
    }
  ASSERT_GE(interior, 0);
  const std::size_t flips_before = t.flip_sequence().flips.size();
  ASSERT_TRUE(t.flip_symmetric(interior));
  EXPECT_EQ(t.flip_sequence().flips.size(), flips_before + 2);
  EXPECT_EQ(t.check_reflection_structure(), "");
  EXPECT_EQ(t.lambda(interior), t.lambda(t.reflection(2 * interior) / 2));
  t.undo_flips();
  for (int e = 0; e < t.number_of_edges(); ++e) EXPECT_NEAR(t.lambda(e), before[e], 1e-12);
  EXPECT_EQ(t.check_reflection_structure(), "");
}
