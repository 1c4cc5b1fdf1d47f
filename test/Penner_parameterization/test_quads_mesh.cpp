// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// extract_quad_mesh() and compute_quad_mesh(): the quad mesh of an integer-grid map (manual: section
// PennerQuadMesh). The checks here read the quad mesh as a user does, through its faces, its OBJ and
// its property maps, and compare it with what the integer-grid map says independently (its cones by
// their uv angles, its hard edges, its boundary).

#include <CGAL/Penner_parameterization/IO/write_parameterized_obj.h>
#include <CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h>
#include <CGAL/Penner_parameterization/quads/compute_integer_grid_map.h>
#include <CGAL/Penner_parameterization/quads/compute_quad_mesh.h>
#include <CGAL/Penner_parameterization/quads/extract_quad_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include "quads_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace penner_quad_mesh_test {

namespace PP = CGAL::Penner_parameterization;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using penner_quads_test::Integer_grid_setup;
using penner_quads_test::make_flat_torus;
using penner_quads_test::make_integer_grid_map;
using penner_quads_test::read_data_mesh;

// a polygon mesh as its OBJ says: vertices, faces, `l` segments (0-based)
struct Obj
{
  std::vector<K::Point_3> vertices;
  std::vector<std::vector<std::size_t>> faces;
  std::vector<std::pair<std::size_t, std::size_t>> lines;
};

Obj read_obj(const std::string& text)
{
  Obj obj;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v") {
      double x, y, z;
      words >> x >> y >> z;
      obj.vertices.emplace_back(x, y, z);
    } else if (tag == "f" || tag == "l") {
      std::vector<std::size_t> ids;
      std::string w;
      while (words >> w) ids.push_back(std::stoul(w.substr(0, w.find('/'))) - 1);
      if (tag == "f") obj.faces.push_back(ids);
      else
        for (std::size_t k = 0; k + 1 < ids.size(); ++k) obj.lines.push_back({ids[k], ids[k + 1]});
    }
  }
  return obj;
}

// what the faces of an OBJ say of its topology: every face a quad, every directed edge once (an
// oriented manifold), Euler's characteristic, valences, and which vertices are on the boundary
struct Topology
{
  std::size_t not_quads = 0, repeated_directed_edges = 0, edges = 0;
  long euler = 0;
  std::vector<int> valence;
  std::vector<char> border;
};

Topology topology(const Obj& obj)
{
  Topology t;
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  for (const auto& f : obj.faces) {
    t.not_quads += f.size() != 4;
    for (std::size_t k = 0; k < f.size(); ++k) ++directed[{f[k], f[(k + 1) % f.size()]}];
  }
  std::map<std::pair<std::size_t, std::size_t>, int> undirected;
  for (const auto& [e, n] : directed) {
    t.repeated_directed_edges += n > 1;
    ++undirected[{(std::min)(e.first, e.second), (std::max)(e.first, e.second)}];
  }
  t.edges = undirected.size();
  t.valence.assign(obj.vertices.size(), 0);
  t.border.assign(obj.vertices.size(), 0);
  for (const auto& [e, n] : undirected) {
    ++t.valence[e.first];
    ++t.valence[e.second];
    if (n == 1) t.border[e.first] = t.border[e.second] = 1;
  }
  t.euler = long(obj.vertices.size()) - long(t.edges) + long(obj.faces.size());
  return t;
}

std::string obj_text(const Mesh& quads)
{
  std::ostringstream out;
  const auto uv = quads.property_map<Mesh::Halfedge_index, CGAL::Epick::Point_2>(PP::Quad_mesh_property_names::uv);
  EXPECT_TRUE(uv.second);
  PP::IO::write_parameterized_obj(out, quads, uv.first);
  return out.str();
}

double distance_to_segment(const K::Point_3& p, const K::Point_3& a, const K::Point_3& b)
{
  return std::sqrt(CGAL::to_double(CGAL::squared_distance(p, K::Segment_3(a, b))));
}

// the cube (side 2) at quad size 2/n: n x n quads on each face, its 8 corners of valence 3, its 12
// edges chains of n feature quad edges, every quad a square of side 2/n
TEST(QuadMesh, CubeIsSixNByNGrids)
{
  const Mesh mesh = read_data_mesh("cube.off");
  for (int n : {1, 2, 3}) {
    Mesh quads;
    const auto r = PP::compute_quad_mesh(mesh, quads, PP::parameters::quad_size(2. / n));
    std::cout << "cube n=" << n << ": " << PP::to_string(r.status) << " " << r.message << ", " << r.quads.quads << " quads, " << r.quads.irregular
              << " irregular, " << r.quads.feature_edges << " feature edges\n";
    ASSERT_TRUE(r.ok()) << r.message;
    const Obj obj = read_obj(obj_text(quads));
    const Topology t = topology(obj);
    EXPECT_EQ(obj.faces.size(), std::size_t(6 * n * n));
    EXPECT_EQ(t.not_quads, 0u);
    EXPECT_EQ(t.repeated_directed_edges, 0u);
    EXPECT_EQ(t.euler, 2);
    EXPECT_EQ(std::count(t.valence.begin(), t.valence.end(), 3), 8);
    EXPECT_EQ(std::count(t.valence.begin(), t.valence.end(), 4), long(obj.vertices.size()) - 8);
    EXPECT_EQ(obj.lines.size(), std::size_t(12 * n));
    double worst = 0.;
    for (const auto& f : obj.faces)
      for (std::size_t k = 0; k < f.size(); ++k)
        worst = (std::max)(worst, std::abs(std::sqrt(CGAL::squared_distance(obj.vertices[f[k]], obj.vertices[f[(k + 1) % f.size()]])) - 2. / n));
    EXPECT_LT(worst, 1e-9);
    // squares, and no cone: the cube's corners are corners of the features, not cones, so the
    // aspect ratio away from the cones is over every quad
    EXPECT_NEAR(r.quads.aspect_ratio_p99, 1., 1e-9);
    EXPECT_EQ(r.quads.aspect_ratio_p99_away_from_cones, r.quads.aspect_ratio_p99);
    // every feature segment on a cube edge: two of its coordinates at +-1
    for (const auto& [a, b] : obj.lines) {
      const K::Point_3 m = CGAL::midpoint(obj.vertices[a], obj.vertices[b]);
      int on = 0;
      for (int c = 0; c < 3; ++c) on += std::abs(std::abs(m[c]) - 1.) < 1e-9;
      EXPECT_EQ(on, 2) << m;
    }
  }
}

// the visitor of compute_quad_mesh() hears of the integer-grid map and of the extraction after the
// seamless map's stages, and a visitor that stops there leaves no quads
TEST(QuadMesh, VisitorSeesAndCancelsTheQuadStages)
{
  const Mesh mesh = read_data_mesh("cube.off");
  PP::Parameterization_visitor visitor;
  std::vector<PP::Pipeline_stage> stages;
  visitor.stage_started = [&](PP::Pipeline_stage s) {
    stages.push_back(s);
    return true;
  };
  Mesh quads;
  const auto r = PP::compute_quad_mesh(mesh, quads, PP::parameters::quad_size(1., CGAL::parameters::visitor(visitor)));
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_GE(stages.size(), 3u);
  EXPECT_EQ(stages[stages.size() - 3], PP::Pipeline_stage::optimization);
  EXPECT_EQ(stages[stages.size() - 2], PP::Pipeline_stage::integer_grid_map);
  EXPECT_EQ(stages.back(), PP::Pipeline_stage::quad_extraction);
  EXPECT_EQ(quads.number_of_faces(), 24u);
  for (PP::Pipeline_stage stop : {PP::Pipeline_stage::integer_grid_map, PP::Pipeline_stage::quad_extraction}) {
    visitor.stage_started = [stop](PP::Pipeline_stage s) { return s != stop; };
    const auto cancelled = PP::compute_quad_mesh(mesh, quads, PP::parameters::quad_size(1., CGAL::parameters::visitor(visitor)));
    EXPECT_EQ(cancelled.status, PP::Quad_mesh_status::cancelled) << PP::to_string(stop);
    EXPECT_EQ(quads.number_of_faces(), 0u) << PP::to_string(stop);
    EXPECT_TRUE(cancelled.parameterization.has_map()) << "the seamless map is kept";
  }
}

// a flat torus without cones: one patch of 6 x 4 quads, every vertex of valence 4
TEST(QuadMesh, FlatTorusIsARegularGrid)
{
  Mesh torus = make_flat_torus(6, 4);
  PP::Integer_grid_map_options<K::Point_3> options;
  options.target_quads = 24.;
  Mesh igm, quads;
  PP::internal::Integer_grid_layout<K::Point_3> layout;
  const PP::Integer_grid_map_result r = PP::compute_integer_grid_map(torus, PP::halfedge_uv_map(torus), igm, options, &layout);
  ASSERT_TRUE(r.ok()) << r.message;
  const PP::Quad_mesh_report q = PP::extract_quad_mesh(igm, layout, quads);
  ASSERT_TRUE(q.is_valid()) << q.message;
  const Topology t = topology(read_obj(obj_text(quads)));
  EXPECT_EQ(quads.number_of_faces(), 24u);
  EXPECT_EQ(quads.number_of_vertices(), 24u);
  EXPECT_EQ(t.euler, 0);
  EXPECT_EQ(t.repeated_directed_edges, 0u);
  EXPECT_EQ(std::count(t.valence.begin(), t.valence.end(), 4), 24);
  EXPECT_EQ(q.irregular, 0u);
}

// The integer-grid map's optimization against the 3D triangles with its conformal term makes
// squarer quads than eq. 18's energy against the seamless map (the former defaults): quads are
// judged by their shape, and the symmetric Dirichlet energy trades area distortion for anisotropy
TEST(QuadMesh, ConformalTermAgainstThe3DTrianglesGivesSquarerQuads)
{
  for (const std::string name : {"sphere", "mushroom"}) {
    SCOPED_TRACE(name);
    const Mesh mesh = read_data_mesh(name + ".off");
    Mesh refined;
    const auto seamless = PP::compute_feature_aligned_parameterization(mesh, refined);
    ASSERT_TRUE(seamless.has_map()) << seamless.message;
    double aspect[2] = {0., 0.};
    for (int now = 0; now < 2; ++now) {
      PP::Integer_grid_map_options<K::Point_3> options;
      options.target_quads = double(mesh.number_of_faces()) / 2.;
      if (now == 0) {
        options.optimize_against_seamless_map = true;
        options.optimization.conformal_weight = 0.;
      }
      Mesh igm, quads;
      PP::internal::Integer_grid_layout<K::Point_3> layout;
      const auto r = PP::compute_integer_grid_map(refined, PP::halfedge_uv_map(refined), igm, options, &layout);
      ASSERT_TRUE(r.ok()) << r.message;
      ASSERT_TRUE(r.optimized) << r.optimization_rejected;
      const PP::Quad_mesh_report q = PP::extract_quad_mesh(igm, layout, quads, &mesh);
      ASSERT_TRUE(q.is_valid()) << q.message;
      aspect[now] = q.aspect_ratio_p99;
    }
    std::cout << name << ": aspect-ratio p99 " << aspect[0] << " (eq. 18 against the seamless map), " << aspect[1]
              << " (with the conformal term, against 3D)\n";
    EXPECT_LT(aspect[1], aspect[0] - 0.03);
  }
}

// a CAD part with cones and hard features, read back from its OBJ: all quads, an oriented manifold
// with the input's Euler characteristic, the irregular vertices exactly at the integer-grid map's
// cones (found here by their uv angle sums) with valence = quarter turns, every hard edge of the
// map's mesh on `l` segments of the quad mesh
void check_cad_quad_mesh(const std::string& name, bool dangling_end)
{
  SCOPED_TRACE(name);
  const Mesh mesh = read_data_mesh(name + ".off");
  Integer_grid_setup setup;
  ASSERT_TRUE(make_integer_grid_map(mesh, 0., setup));
  Mesh& igm = setup.igm;
  const auto& layout = setup.layout;
  Mesh quads;
  const PP::Quad_mesh_report q = PP::extract_quad_mesh(igm, layout, quads, &mesh);
  std::cout << name << ": " << q.quads << " quads, " << q.irregular << " irregular, " << q.feature_edges << " feature edges, "
            << q.located_in_map << " vertices in the map, " << q.located_in_start_map << " in the start map, aspect p99 "
            << q.aspect_ratio_p99 << " (" << q.aspect_ratio_p99_away_from_cones << " away from the cones), Hausdorff "
            << q.hausdorff_over_diagonal << "\n";
  ASSERT_TRUE(q.is_valid()) << q.message;
  const Obj obj = read_obj(obj_text(quads));
  const Topology t = topology(obj);
  EXPECT_EQ(t.not_quads, 0u);
  EXPECT_EQ(t.repeated_directed_edges, 0u);
  EXPECT_EQ(t.euler, long(mesh.number_of_vertices()) - long(mesh.number_of_edges()) + long(mesh.number_of_faces()));
  // the cones of the integer-grid map: interior vertices whose uv angles do not sum to 2 pi
  const auto uv = PP::halfedge_uv_map(igm);
  std::vector<double> angle(igm.num_vertices(), 0.);
  for (auto h : igm.halfedges()) {
    if (igm.is_border(h)) continue;
    const auto &p = get(uv, h), &a = get(uv, igm.next(h)), &b = get(uv, igm.prev(h));
    angle[std::size_t(igm.target(h))] += std::atan2(std::abs(CGAL::to_double((a - p).x() * (b - p).y() - (a - p).y() * (b - p).x())),
                                                    CGAL::to_double((a - p) * (b - p)));
  }
  std::vector<std::pair<K::Point_3, int>> cones;
  for (auto v : igm.vertices()) {
    const int k = int(std::lround(angle[std::size_t(v)] / (CGAL_PI / 2)));
    if (!igm.is_border(v) && k != 4) cones.push_back({igm.point(v), k});
  }
  ASSERT_FALSE(cones.empty());
  std::size_t irregular = 0;
  for (std::size_t v = 0; v < obj.vertices.size(); ++v) {
    if (t.valence[v] == (t.border[v] ? 3 : 4)) continue;
    ++irregular;
    const auto it = std::find_if(cones.begin(), cones.end(), [&](const auto& c) { return CGAL::squared_distance(c.first, obj.vertices[v]) < 1e-18; });
    ASSERT_NE(it, cones.end()) << "irregular vertex " << v << " (valence " << t.valence[v] << ") at " << obj.vertices[v] << " is no cone";
    EXPECT_EQ(t.valence[v], it->second) << obj.vertices[v];
  }
  EXPECT_EQ(irregular, cones.size());
  // the feature edges of the map's mesh and the quad mesh's feature segments: every segment end on a
  // feature edge (to 1e-9); every end or junction of a feature curve with a hard edge (a vertex with
  // other than two feature edges) a segment end; every hard edge near the segments (a curved feature is a chain of chords: within a quarter of
  // the mean quad edge)
  bool found = false;
  const auto hard = PP::internal::find_feature_property<Mesh::Edge_index, bool>(igm, PP::Feature_property_names::hard, found);
  ASSERT_TRUE(found);
  std::vector<std::pair<K::Point_3, K::Point_3>> hard_segments;
  std::vector<int> hard_degree(igm.num_vertices(), 0);
  const auto is_feature = get(CGAL::edge_is_feature, igm);
  std::vector<int> feature_degree(igm.num_vertices(), 0);
  std::vector<std::pair<K::Point_3, K::Point_3>> feature_segments;
  for (auto e : igm.edges())
    if (get(is_feature, e)) {
      feature_segments.push_back({igm.point(igm.vertex(e, 0)), igm.point(igm.vertex(e, 1))});
      ++feature_degree[std::size_t(igm.vertex(e, 0))];
      ++feature_degree[std::size_t(igm.vertex(e, 1))];
    }
  for (auto e : igm.edges())
    if (get(hard, e)) {
      hard_segments.push_back({igm.point(igm.vertex(e, 0)), igm.point(igm.vertex(e, 1))});
      ++hard_degree[std::size_t(igm.vertex(e, 0))];
      ++hard_degree[std::size_t(igm.vertex(e, 1))];
    }
  ASSERT_FALSE(hard_segments.empty());
  double mean_edge = 0.;
  std::size_t edge_count = 0;
  for (const auto& f : obj.faces)
    for (std::size_t k = 0; k < f.size(); ++k, ++edge_count)
      mean_edge += std::sqrt(CGAL::squared_distance(obj.vertices[f[k]], obj.vertices[f[(k + 1) % f.size()]]));
  mean_edge /= double(edge_count);
  std::size_t ends_off = 0, curve_ends_missed = 0, far_edges = 0;
  for (const auto& [a, b] : obj.lines)
    for (std::size_t v : {a, b}) {
      double best = 1e300;
      for (const auto& [s, w] : feature_segments) best = (std::min)(best, distance_to_segment(obj.vertices[v], s, w));
      ends_off += best > 1e-9;
    }
  for (auto v : igm.vertices()) {
    if (hard_degree[std::size_t(v)] == 0 || feature_degree[std::size_t(v)] == 2) continue;
    const bool end = std::any_of(obj.lines.begin(), obj.lines.end(), [&](const auto& l) {
      return CGAL::squared_distance(obj.vertices[l.first], igm.point(v)) < 1e-18 || CGAL::squared_distance(obj.vertices[l.second], igm.point(v)) < 1e-18;
    });
    curve_ends_missed += !end;
  }
  for (const auto& [s, w] : hard_segments) {
    double best = 1e300;
    for (const auto& [a, b] : obj.lines) best = (std::min)(best, distance_to_segment(CGAL::midpoint(s, w), obj.vertices[a], obj.vertices[b]));
    far_edges += best > 0.25 * mean_edge;
  }
  std::cout << name << ": " << hard_segments.size() << " hard edges, " << obj.lines.size() << " feature segments, " << ends_off << " segment ends off, " << curve_ends_missed << " curve ends missed, " << far_edges << " far edges\n";
  EXPECT_EQ(ends_off, 0u);
  EXPECT_EQ(curve_ends_missed, 0u);
  EXPECT_EQ(far_edges, 0u);
  // the face map: every quad's input face holds a point near the quad (the quad's centroid within one
  // mean quad edge of that face), as the OBJ's face map file writes it
  std::ostringstream face_map;
  PP::IO::write_face_map(face_map, quads);
  std::istringstream lines(face_map.str());
  std::size_t quad = 0, far_faces = 0;
  for (std::size_t face; lines >> face; ++quad) {
    ASSERT_LT(face, mesh.number_of_faces()) << "quad " << quad;
    const auto h = mesh.halfedge(Mesh::Face_index(static_cast<Mesh::size_type>(face)));
    const K::Triangle_3 triangle(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)), mesh.point(mesh.target(mesh.next(h))));
    const auto& f = obj.faces[quad];
    const K::Point_3 centroid = CGAL::centroid(obj.vertices[f[0]], obj.vertices[f[1]], obj.vertices[f[2]], obj.vertices[f[3]]);
    far_faces += std::sqrt(CGAL::to_double(CGAL::squared_distance(centroid, triangle))) > mean_edge;
  }
  EXPECT_EQ(quad, obj.faces.size());
  EXPECT_EQ(far_faces, 0u);
  // the aspect ratios, recomputed from the OBJ: the area-weighted p99 of longer over shorter
  // midline, over all quads and over those with no corner at a cone (an irregular point of the map
  // off the features; the corners of the features do not count)
  std::vector<K::Point_3> true_cones;
  for (const auto& c : cones)
    if (std::none_of(igm.vertices().begin(), igm.vertices().end(), [&](auto v) {
          return feature_degree[std::size_t(v)] > 0 && CGAL::squared_distance(igm.point(v), c.first) < 1e-18;
        }))
      true_cones.push_back(c.first);
  std::vector<std::pair<double, double>> all_ratios, away_ratios;
  for (const auto& f : obj.faces) {
    const K::Vector_3 mu = (obj.vertices[f[1]] - obj.vertices[f[0]]) + (obj.vertices[f[2]] - obj.vertices[f[3]]);
    const K::Vector_3 mv = (obj.vertices[f[2]] - obj.vertices[f[1]]) + (obj.vertices[f[3]] - obj.vertices[f[0]]);
    const double lu = std::sqrt(mu.squared_length()), lv = std::sqrt(mv.squared_length());
    const double area = 0.5 * std::sqrt(CGAL::cross_product(obj.vertices[f[2]] - obj.vertices[f[0]], obj.vertices[f[3]] - obj.vertices[f[1]]).squared_length());
    all_ratios.push_back({(std::max)(lu, lv) / (std::min)(lu, lv), area});
    const bool at_cone = std::any_of(f.begin(), f.end(), [&](std::size_t v) {
      return std::any_of(true_cones.begin(), true_cones.end(), [&](const K::Point_3& c) { return CGAL::squared_distance(c, obj.vertices[v]) < 1e-18; });
    });
    if (!at_cone) away_ratios.push_back(all_ratios.back());
  }
  auto p99 = [](std::vector<std::pair<double, double>> ratios) {
    std::sort(ratios.begin(), ratios.end());
    double total = 0., sum = 0.;
    for (const auto& r : ratios) total += r.second;
    for (const auto& [ratio, area] : ratios)
      if ((sum += area) >= 0.99 * total) return ratio;
    return ratios.empty() ? 0. : ratios.back().first;
  };
  std::cout << name << ": " << true_cones.size() << " cones off the features, " << all_ratios.size() - away_ratios.size()
            << " quads at them\n";
  EXPECT_NEAR(q.aspect_ratio_p99, p99(all_ratios), 1e-9 * q.aspect_ratio_p99);
  EXPECT_NEAR(q.aspect_ratio_p99_away_from_cones, p99(away_ratios), 1e-9 * q.aspect_ratio_p99);
  // an end of a dangling hard curve moved along its line by 1/128 of a quad: still an
  // integer-grid map, but the curve's chain of quad edges would stop short of it; the checks say so
  if (!dangling_end) return;
  Mesh::Vertex_index end;
  for (auto v : igm.vertices())
    if (!igm.is_border(v) && hard_degree[std::size_t(v)] == 1 && feature_degree[std::size_t(v)] == 1) end = v;
  ASSERT_NE(end, Mesh::null_vertex()) << "no dangling end of a hard curve";
  // the move in every corner's chart: along the curve in the face that holds it, then rotated across
  // each edge around the vertex by that edge's transition (a seam may pass through the end)
  Mesh::Halfedge_index g;
  for (auto h : CGAL::halfedges_around_target(igm.halfedge(end), igm))
    if (get(hard, igm.edge(h)) && !igm.is_border(h)) g = h;
  ASSERT_NE(g, Mesh::null_halfedge());
  K::Vector_2 along = get(uv, igm.prev(g)) - get(uv, g);
  // the curve is on an iso-line, so this is an axis times 1/128: each corner's sum is exact, the
  // transitions stay exact
  along = along / std::sqrt(CGAL::to_double(along.squared_length())) / 128.;
  for (std::size_t corners = CGAL::halfedges_around_target(g, igm).size(); corners > 0; --corners) {
    put(uv, g, get(uv, g) + along);
    const auto next = igm.opposite(igm.next(g));
    if (igm.is_border(next)) break;
    const K::Vector_2 a = get(uv, igm.next(g)) - get(uv, g), b = get(uv, igm.prev(next)) - get(uv, next);
    const int r = PP::internal::quarter_turns_between(a.x(), a.y(), b.x(), b.y());
    const auto rotated = PP::internal::rotate_quarter_turns(r, along.x(), along.y());
    along = K::Vector_2(rotated.first, rotated.second);
    g = next;
  }
  Mesh moved;
  const PP::Quad_mesh_report m = PP::extract_quad_mesh(igm, layout, moved, &mesh);
  EXPECT_TRUE(m.ok) << m.message;
  EXPECT_EQ(m.pinned_nodes_moved, 1u);
  EXPECT_FALSE(m.is_valid());
}

// joint and fandisk, read back from their OBJ: all quads, an oriented manifold with the input's Euler
// characteristic, irregular vertices exactly at the cones with their valences, every hard feature
// edge on quad edges
TEST(QuadMesh, JointHasItsConesAndHardEdges) { check_cad_quad_mesh("joint", false); }
// fandisk's two dangling hard curves end at quad vertices (their ends keep their integer points)
TEST(QuadMesh, FandiskHasItsConesAndHardEdges) { check_cad_quad_mesh("fandisk", true); }

// a planar square with boundary and no feature: an n x n grid whose four corners have valence 2 and
// whose boundary quad edges run along the square's sides
TEST(QuadMesh, SquareIsAGridWithItsBoundary)
{
  const int n = 6;
  Mesh square;
  std::vector<Mesh::Vertex_index> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.push_back(square.add_vertex(K::Point_3(double(i) / n, double(j) / n, 0.)));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto a = v[std::size_t(j * (n + 1) + i)], b = v[std::size_t(j * (n + 1) + i + 1)], c = v[std::size_t((j + 1) * (n + 1) + i + 1)],
                 d = v[std::size_t((j + 1) * (n + 1) + i)];
      square.add_face(a, b, c);
      square.add_face(a, c, d);
    }
  Mesh quads;
  const auto r = PP::compute_quad_mesh(square, quads, PP::parameters::quad_size(0.25));
  ASSERT_TRUE(r.ok()) << r.message;
  const Obj obj = read_obj(obj_text(quads));
  const Topology t = topology(obj);
  EXPECT_EQ(obj.faces.size(), 16u);
  EXPECT_EQ(t.euler, 1);
  EXPECT_EQ(std::count(t.valence.begin(), t.valence.end(), 2), 4);
  EXPECT_EQ(r.quads.boundary_loops_quads, 1u);
  std::size_t border_vertices = 0;
  for (std::size_t k = 0; k < obj.vertices.size(); ++k) {
    if (!t.border[k]) continue;
    ++border_vertices;
    const K::Point_3& p = obj.vertices[k];
    EXPECT_TRUE(std::abs(p.x()) < 1e-12 || std::abs(p.x() - 1) < 1e-12 || std::abs(p.y()) < 1e-12 || std::abs(p.y() - 1) < 1e-12) << p;
  }
  EXPECT_EQ(border_vertices, 16u);
}

// CGAL's corner_with_sharp_edge at its default quad size: its hole is bounded by two arcs of length 1
// between the same two nodes, which would be one quad edge (the hole closed, Euler 2 instead of 1); the
// extraction says so, and compute_quad_mesh() halves the quad size once, keeping the hole
TEST(QuadMesh, HoleOfTwoUnitArcsGetsAFinerGrid)
{
  Mesh mesh = read_data_mesh("corner_with_sharp_edge.off");
  CGAL::Polygon_mesh_processing::triangulate_faces(mesh); // its faces are quads, as the tool's reader does
  Integer_grid_setup setup;
  ASSERT_TRUE(make_integer_grid_map(mesh, 0., setup));
  Mesh quads;
  const PP::Quad_mesh_report coarse = PP::extract_quad_mesh(setup.igm, setup.layout, quads);
  std::cout << "corner_with_sharp_edge, " << setup.result.quads << " quads: " << coarse.message << "\n";
  EXPECT_FALSE(coarse.ok);
  EXPECT_TRUE(coarse.needs_finer_grid);
  EXPECT_TRUE(quads.is_empty());
  const auto fine = PP::compute_quad_mesh(mesh, quads);
  ASSERT_TRUE(fine.ok()) << fine.message;
  EXPECT_EQ(fine.quads.halvings, 1);
  const Topology t = topology(read_obj(obj_text(quads)));
  EXPECT_EQ(t.euler, long(mesh.number_of_vertices()) - long(mesh.number_of_edges()) + long(mesh.number_of_faces()));
  EXPECT_EQ(fine.quads.boundary_loops_quads, 1u);
  EXPECT_EQ(t.repeated_directed_edges, 0u);
}

// an integer-grid map with one uv value moved off its integer transition is refused, with no output
TEST(QuadMesh, CorruptedIntegerGridMapIsRefused)
{
  const Mesh mesh = read_data_mesh("cube.off");
  Integer_grid_setup setup;
  ASSERT_TRUE(make_integer_grid_map(mesh, 1., setup));
  Mesh& igm = setup.igm;
  const auto& layout = setup.layout;
  {
    Mesh quads;
    ASSERT_TRUE(PP::extract_quad_mesh(igm, layout, quads).is_valid());
  }
  // a corner on a seam: its face and the opposite one disagree on the edge's uv
  auto uv = PP::halfedge_uv_map(igm);
  bool moved = false;
  for (auto h : igm.halfedges()) {
    if (igm.is_border(h) || igm.is_border(igm.opposite(h))) continue;
    if (get(uv, h) == get(uv, igm.prev(igm.opposite(h)))) continue;
    put(uv, h, get(uv, h) + CGAL::Epick::Vector_2(0.5, 0.));
    moved = true;
    break;
  }
  ASSERT_TRUE(moved);
  Mesh quads;
  const PP::Quad_mesh_report q = PP::extract_quad_mesh(igm, layout, quads);
  std::cout << "corrupted: " << q.message << "\n";
  EXPECT_FALSE(q.ok);
  EXPECT_NE(q.message.find("not an integer-grid map"), std::string::npos) << q.message;
  EXPECT_TRUE(quads.is_empty());
}

} // namespace penner_quad_mesh_test
