// The feature-aligned map of CGAL's CAD meshes, end to end (label `large`: Release suite only).
// The tool writes the OBJ; an independent reader here checks every uv triangle with the exact
// orientation predicate, every seam (rotation by k pi/2 and equal length) and every hard 'l' edge
// (parallel to an axis). The library call is checked for rotation invariance.

#include <CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h>

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "file_test_support.h"
#include "rigid_motion_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>
#include <sys/wait.h>

namespace {

namespace PP = CGAL::Penner_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

std::string temp_path(const std::string& name)
{
  return ::testing::TempDir() + "penner_large_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" + name;
}

using penner_test_files::read_all;

double json_number(const std::string& json, const std::string& section, const std::string& key)
{
  const std::size_t s = json.find("\"" + section + "\"");
  const std::size_t at = json.find("\"" + key + "\": ", s);
  if (s == std::string::npos || at == std::string::npos) return std::nan("");
  return std::stod(json.substr(at + key.size() + 4));
}

// What an OBJ reader that knows nothing of the package sees.
struct Obj_map
{
  std::vector<std::array<double, 2>> vt;
  std::vector<std::array<std::size_t, 3>> v, t; // per face: vertex and texture indices (0-based)
  std::vector<std::array<std::size_t, 2>> hard_lines;
};

Obj_map read_obj(const std::string& path)
{
  Obj_map m;
  std::ifstream in(path);
  std::string line;
  bool hard = false;
  while (std::getline(in, line)) {
    if (line == "# hard feature edges") hard = true;
    else if (line.rfind("# soft feature edges", 0) == 0) hard = false;
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "vt") {
      std::array<double, 2> p;
      s >> p[0] >> p[1];
      m.vt.push_back(p);
    } else if (tag == "f") {
      std::array<std::size_t, 3> v, t;
      for (int k = 0; k < 3; ++k) {
        std::string corner;
        s >> corner;
        const std::size_t slash = corner.find('/');
        v[k] = std::stoul(corner.substr(0, slash)) - 1;
        t[k] = std::stoul(corner.substr(slash + 1)) - 1;
      }
      m.v.push_back(v);
      m.t.push_back(t);
    } else if (tag == "l" && hard) {
      std::array<std::size_t, 2> e;
      s >> e[0] >> e[1];
      m.hard_lines.push_back({e[0] - 1, e[1] - 1});
    }
  }
  return m;
}

double distance_to_quarter_turn(double angle)
{
  const double q = CGAL_PI / 2;
  return std::abs(angle - q * std::round(angle / q));
}

// Runs the tool on the mesh file `input` with `arguments` and checks its OBJ as an outside reader
// would; returns the report. `name` names the outputs and the failures.
std::string expect_valid_feature_aligned_obj_of(const std::string& input, const std::string& name, const std::string& arguments)
{
  const std::string obj = temp_path(name + ".obj"), report = temp_path(name + ".json");
  const std::string command = std::string(CGAL_PENNER_TEST_TOOL) + " '" + input + "' -q " + arguments + " -o '" + obj +
                              "' --report '" + report + "'";
  const int raw = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << name;
  const std::string json = read_all(report);
  EXPECT_LE(json_number(json, "layout", "max_cone_error"), 1e-10) << name;
  EXPECT_LE(json_number(json, "layout", "hard_max_error"), 1e-10) << name;
  EXPECT_GT(json_number(json, "layout", "hard_edges"), 0.) << name;

  const Obj_map m = read_obj(obj);
  if (m.v.empty()) {
    ADD_FAILURE() << name << ": no faces in the OBJ";
    return json;
  }
  // exact orientation of every uv triangle
  std::size_t not_positive = 0;
  for (const auto& t : m.t) {
    const CGAL::Epick::Point_2 a(m.vt[t[0]][0], m.vt[t[0]][1]), b(m.vt[t[1]][0], m.vt[t[1]][1]), c(m.vt[t[2]][0], m.vt[t[2]][1]);
    not_positive += CGAL::orientation(a, b, c) == CGAL::POSITIVE ? 0 : 1;
  }
  EXPECT_EQ(not_positive, 0u) << name;
  // seams: the two uv images of every interior edge differ by a rotation by k pi/2, lengths agree
  std::map<std::pair<std::size_t, std::size_t>, std::array<double, 2>> image; // oriented edge -> uv vector
  for (std::size_t f = 0; f < m.v.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const auto& p = m.vt[m.t[f][k]];
      const auto& q = m.vt[m.t[f][(k + 1) % 3]];
      image[{m.v[f][k], m.v[f][(k + 1) % 3]}] = {q[0] - p[0], q[1] - p[1]};
    }
  double seam_angle = 0., seam_length = 0.;
  std::size_t interior = 0;
  for (const auto& e : image) {
    const auto other = image.find({e.first.second, e.first.first});
    if (other == image.end() || e.first.first > e.first.second) continue;
    ++interior;
    const double x0 = e.second[0], y0 = e.second[1], x1 = -other->second[0], y1 = -other->second[1];
    seam_angle = std::max(seam_angle, distance_to_quarter_turn(std::atan2(x0 * y1 - y0 * x1, x0 * x1 + y0 * y1)));
    seam_length = std::max(seam_length, std::abs(std::hypot(x0, y0) - std::hypot(x1, y1)));
  }
  EXPECT_GT(interior, m.v.size()) << name;
  EXPECT_LE(seam_angle, 1e-10) << name;
  EXPECT_LE(seam_length, 1e-10) << name;
  // hard feature lines: parallel to an axis in every face that has them
  EXPECT_FALSE(m.hard_lines.empty()) << name;
  double hard_error = 0.;
  for (const auto& l : m.hard_lines)
    for (const auto& key : {std::make_pair(l[0], l[1]), std::make_pair(l[1], l[0])}) {
      const auto it = image.find(key);
      if (it != image.end()) hard_error = std::max(hard_error, distance_to_quarter_turn(std::atan2(it->second[1], it->second[0])));
    }
  EXPECT_LE(hard_error, 1e-10) << name;
  return json;
}

// the same on CGAL's mesh `name`
std::string expect_valid_feature_aligned_obj(const std::string& name, const std::string& arguments = "")
{
  return expect_valid_feature_aligned_obj_of(CGAL::data_file_path("meshes/" + name + ".off"), name, arguments);
}

} // namespace

TEST(FeatureMapsLarge, CadMeshesGiveValidFeatureAlignedObjFiles)
{
  for (const char* name : {"fandisk", "joint", "part", "blade"}) expect_valid_feature_aligned_obj(name);
}

// CGAL's cheese (genus 133, 8,779 feature edges, nearly all hard): on its own triangles the hard
// features fix nearly every value, and the first map stays far above 10 (p99 4.5e3); by default the
// run on the refined input maps it below 10, valid and exact (manual, section PennerInputRefinement).
// The longest test of the suite (about two minutes).
TEST(FeatureMapsLarge, CheeseMapsBelowTenByDefault)
{
  const std::string json = expect_valid_feature_aligned_obj("cheese");
  EXPECT_LE(json_number(json, "quality", "symmetric_dirichlet_p99"), 10.);
  EXPECT_GT(json_number(json, "features", "hard"), 8000.);
}

// CGAL's anchor, whose flat regions are long fans between the feature curves, keeps a 99th
// percentile of 38 after the optimization and the refinement rounds. The pipeline then runs again on
// the input with its faces refined inside themselves and keeps that map, below 10 (manual, section
// PennerRefinement); remeshed first (--remesh, features kept as polylines), it maps below 10 too
// (manual, section PennerTool).
TEST(FeatureMapsLarge, AnchorMapsBelowTenByDefaultAndRemeshed)
{
  for (const std::string arguments : {"", "--remesh"}) {
    const std::string json = expect_valid_feature_aligned_obj("anchor", arguments);
    EXPECT_LE(json_number(json, "quality", "symmetric_dirichlet_p99"), 10.) << arguments;
    EXPECT_TRUE(std::isfinite(json_number(json, "quality", "symmetric_dirichlet_max"))) << arguments;
    EXPECT_LE(json_number(json, "layout", "max_seam_error"), 1e-10) << arguments;
    EXPECT_EQ(json_number(json, "layout", "inverted"), 0.) << arguments;
    if (arguments.empty()) {
      EXPECT_GT(json_number(json, "input_refinement", "p99_before"), 10.);
      EXPECT_LE(json_number(json, "input_refinement", "p99_after"), 10.);
      EXPECT_GT(json_number(json, "input_refinement", "faces_after"), json_number(json, "input_refinement", "faces_before"));
      EXPECT_NE(json.find("\"kept\": true"), std::string::npos);
    } else {
      EXPECT_GT(json_number(json, "remesh", "faces_after"), json_number(json, "remesh", "faces_before"));
      EXPECT_EQ(json.find("input_refinement"), std::string::npos) << "the remeshed anchor maps below 10 on its own";
    }
  }
  // without the run on the refined input the tool says that the input may need --remesh
  const std::string out = temp_path("anchor_default.txt");
  const int raw = std::system((std::string(CGAL_PENNER_TEST_TOOL) + " '" + CGAL::data_file_path("meshes/anchor.off") + "' -o '" +
                               temp_path("anchor_default.obj") + "' --no-input-refinement > '" + out + "'").c_str());
  EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0);
  EXPECT_NE(read_all(out).find("notice: the 99th percentile is above 10 after the optimization"), std::string::npos) << read_all(out);
  EXPECT_EQ(read_all(out).find("input refinement: "), std::string::npos);
}

// The map of the refined input keeps the output's contract with the input itself: the input's
// vertices in place, every face of the map inside the input face that face_input_face_map() names.
TEST(FeatureMapsLarge, TheRefinedInputsMapRefersToTheInput)
{
  Mesh mesh, refined;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(CGAL::data_file_path("meshes/anchor.off"), mesh));
  const auto r = PP::compute_feature_aligned_parameterization(mesh, refined);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_TRUE(r.input_refinement.ran);
  ASSERT_TRUE(r.input_refinement.kept) << r.input_refinement.rejected;
  EXPECT_GT(r.input_refinement.p99_before, 10.);
  EXPECT_LE(r.input_refinement.p99_after, 10.);
  EXPECT_EQ(r.validation.inverted, 0u);
  const auto& feature_mesh = r.feature_mesh;
  ASSERT_GT(feature_mesh.number_of_vertices(), mesh.number_of_vertices());
  for (auto v : mesh.vertices()) EXPECT_EQ(feature_mesh.point(v), mesh.point(v)) << "input vertex " << v;
  const auto input_vertex = PP::vertex_input_vertex_map(refined);
  const auto input_face = PP::face_input_face_map(refined);
  std::size_t moved = 0, outside = 0;
  for (auto v : refined.vertices()) {
    const std::size_t w = get(input_vertex, v);
    if (w < feature_mesh.number_of_vertices()) moved += refined.point(v) == feature_mesh.point(Mesh::Vertex_index(Mesh::size_type(w))) ? 0 : 1;
  }
  for (auto f : refined.faces()) {
    const std::size_t g = get(input_face, f);
    ASSERT_LT(g, mesh.number_of_faces());
    const auto h = mesh.halfedge(Mesh::Face_index(Mesh::size_type(g)));
    const auto a = mesh.point(mesh.source(h)), b = mesh.point(mesh.target(h)), c = mesh.point(mesh.target(mesh.next(h)));
    const auto n = CGAL::cross_product(b - a, c - a);
    const double n2 = n.squared_length();
    const auto k = refined.halfedge(f);
    const auto p = CGAL::centroid(refined.point(refined.source(k)), refined.point(refined.target(k)), refined.point(refined.target(refined.next(k))));
    const double u = CGAL::cross_product(c - b, p - b) * n / n2, w = CGAL::cross_product(a - c, p - c) * n / n2;
    outside += (u < -1e-9 || w < -1e-9 || 1. - u - w < -1e-9 || std::abs((p - a) * n) / std::sqrt(n2) > 1e-9) ? 1 : 0;
  }
  EXPECT_EQ(moved, 0u) << "map vertices away from the feature-mesh vertex they name";
  EXPECT_EQ(outside, 0u) << "map faces outside the input face they name";
}

TEST(FeatureMapsLarge, ARotatedInputGivesTheSameAlignment)
{
  Mesh mesh;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(CGAL::data_file_path("meshes/joint.off"), mesh));
  // A rotation that is exact in floating point (a quarter turn about z after a cyclic permutation of
  // the axes), so that feature detection, whose threshold a generic rotation's round-off can cross,
  // sees the same edges; the field, the solve and the layout still see other coordinates.
  Mesh rotated = mesh;
  const CGAL::Aff_transformation_3<Kernel> rotation(0, -1, 0, 0, 0, 1, 1, 0, 0);
  for (auto v : rotated.vertices()) rotated.point(v) = rotation.transform(rotated.point(v));
  Mesh refined, refined_rotated;
  const auto r = PP::compute_feature_aligned_parameterization(mesh, refined);
  const auto q = PP::compute_feature_aligned_parameterization(rotated, refined_rotated);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_TRUE(q.ok()) << q.message;
  EXPECT_EQ(r.validation.hard_feature_edges, q.validation.hard_feature_edges);
  EXPECT_EQ(r.validation.soft_met, q.validation.soft_met);
  EXPECT_EQ(r.validation.soft_misaligned, q.validation.soft_misaligned);
  ASSERT_EQ(r.validation.feature_edge_alignments.size(), q.validation.feature_edge_alignments.size());
  for (std::size_t i = 0; i < r.validation.feature_edge_alignments.size(); ++i) {
    const auto& a = r.validation.feature_edge_alignments[i];
    const auto& b = q.validation.feature_edge_alignments[i];
    EXPECT_EQ(a.input_edge, b.input_edge);
    EXPECT_EQ(a.hard, b.hard);
    // the same classification, and errors that differ by round-off only
    EXPECT_EQ(a.error <= 1e-10, b.error <= 1e-10) << "edge " << a.input_edge;
    EXPECT_NEAR(a.error, b.error, 1e-9) << "edge " << a.input_edge;
  }
}

// Generic rotations, whose round-off changes every coordinate: the same feature edges, the same hard
// edges (the spanning forest's weights tie exactly where edges are equally sharp), the same cones.
// Before the tie rule, joint turned by the fifth of these had one hard edge and one vertex more.
TEST(FeatureMapsLarge, GenericRotationsGiveTheSameFeaturesAndCones)
{
  for (const char* name : {"joint", "fandisk", "couplingdown"}) {
    Mesh mesh;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(CGAL::data_file_path(std::string("meshes/") + name + ".off"), mesh));
    PP::Feature_aligned_parameterization_options<Kernel::Point_3> options;
    options.optimize = false;
    auto summary = [&](const Mesh& input) {
      Mesh refined;
      auto r = PP::compute_feature_aligned_parameterization(input, refined, options, PP::Parameterization_visitor());
      EXPECT_TRUE(r.ok()) << name << ": " << r.message;
      std::ostringstream out;
      out << "features " << r.features.detected << " " << r.features.after_cleanup << " " << r.features.feature_edges << " hard "
          << r.features.hard << " vertices added " << r.features.refinement_vertices_added << "; hard edges";
      const auto hard = PP::edge_is_hard_map(r.feature_mesh);
      for (auto e : r.feature_mesh.edges())
        if (get(hard, e)) out << " " << std::size_t(e);
      std::map<int, int> cones;
      for (const auto& t : r.signature.targets)
        if (!t.is_sector && t.quarter_turns != 4) ++cones[t.quarter_turns];
      out << "; cones";
      for (const auto& [turns, count] : cones) out << " " << count << "x" << turns;
      return out.str();
    };
    const std::string expected = summary(mesh);
    for (const std::array<double, 4>& q : penner_test_motions::generic_quaternions()) {
      const CGAL::Aff_transformation_3<Kernel> rotation = penner_test_motions::rotation_of_quaternion<Kernel>(q);
      Mesh rotated = mesh;
      for (auto v : rotated.vertices()) rotated.point(v) = rotation.transform(rotated.point(v));
      EXPECT_EQ(summary(rotated), expected) << name << " turned by the quaternion (" << q[0] << ", " << q[1] << ", " << q[2] << ", " << q[3] << ")";
    }
  }
}

#include <CGAL/Penner_parameterization/input/make_noisy_sphere.h>

#include "features_test_support.h"

// Dense random sharp features, the paper's Fig. 19 case (manual, section PennerNoisySpheres): a sphere
// of 5,120 faces, every vertex moved radially by 4% of the radius (normal deviates), about 1,400
// feature edges and 350 cones; three draws, each a valid map read back from the OBJ.
TEST(FeatureMapsLarge, NoisySpheresGiveValidFeatureAlignedObjFiles)
{
  for (unsigned seed : {1u, 2u, 3u}) {
    Mesh sphere;
    PP::make_noisy_sphere(4, 0.04, seed, sphere);
    const std::string name = "noisy_sphere_seed" + std::to_string(seed), input = temp_path(name + ".off");
    ASSERT_TRUE(CGAL::IO::write_polygon_mesh(input, sphere, CGAL::parameters::stream_precision(17)));
    const std::string json = expect_valid_feature_aligned_obj_of(input, name, "");
    EXPECT_GT(json_number(json, "features", "feature_edges"), 1000.) << name << ": the features are no longer dense";
    EXPECT_EQ(json_number(json, "field", "unresolved"), 0.) << name;
    std::cout << name << ": " << json_number(json, "features", "feature_edges") << " feature edges, "
              << json_number(json, "field", "cones") << " cones, p99 " << json_number(json, "quality", "symmetric_dirichlet_p99")
              << "\n";
  }
}

// A fan of three feature curves with a sector of 4 degrees, read by the field as 0 quarter turns: the
// tool maps it, and the report's field section says how the sector was resolved.
TEST(FeatureMapsLarge, AThinSectorIsResolvedAndReported)
{
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  const Mesh fan = penner_features_test::make_fan_with_thin_sector(4., edges);
  const std::string input = temp_path("fan.off"), features = temp_path("fan_features.txt");
  ASSERT_TRUE(CGAL::IO::write_polygon_mesh(input, fan, CGAL::parameters::stream_precision(17)));
  {
    std::ofstream out(features);
    for (const auto& [a, b] : edges) out << a << " " << b << "\n";
  }
  const std::string json = expect_valid_feature_aligned_obj_of(input, "fan", "--features '" + features + "'");
  EXPECT_GE(json_number(json, "field", "below_minimum"), 1.);
  EXPECT_EQ(json_number(json, "field", "unresolved"), 0.);
  EXPECT_EQ(json_number(json, "field", "below_minimum"),
            json_number(json, "field", "resolved_by_correction") + json_number(json, "field", "resolved_by_dropping"));
  // the thin sector at the center, vertex 0, got its quarter turn from a neighbour: a sentence names it
  EXPECT_NE(json.find("to vertex 0 "), std::string::npos) << json.substr(json.find("\"field\""), 2000);
  EXPECT_EQ(json_number(json, "field", "resolved_by_dropping"), 0.) << "a correction exists: no feature edge is dropped";
  EXPECT_GE(json_number(json, "features", "feature_edges"), double(edges.size()));
}

// A run that ends without a map says where, at what and what to try (manual, section PennerFailures):
// the stage first, the element the message names, and the next step. The solves are starved of
// iterations here so that they fail.
TEST(FeatureMapsLarge, FailureMessagesNameTheStageTheElementAndWhatToTry)
{
  {
    Mesh sphere;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(CGAL::data_file_path("meshes/sphere.off"), sphere));
    PP::Feature_aligned_parameterization_options<Kernel::Point_3> options;
    options.features.source = PP::Feature_source::none;
    options.solve.feature_free_solve.max_iterations = 1;
    Mesh refined;
    const auto r = PP::compute_feature_aligned_parameterization(sphere, refined, options, PP::Parameterization_visitor());
    ASSERT_FALSE(r.has_map());
    const std::string m = r.failure_message();
    std::cout << m << "\n";
    EXPECT_EQ(r.failed_stage, PP::Pipeline_stage::solve);
    EXPECT_EQ(m.rfind("solve: the seamless metric solve did not converge", 0), 0u) << m;
    EXPECT_NE(m.find(" at input vertex "), std::string::npos) << m;
    EXPECT_NE(m.find("; to try: --repair"), std::string::npos) << m;
  }
  {
    Mesh joint;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(CGAL::data_file_path("meshes/joint.off"), joint));
    PP::Feature_aligned_parameterization_options<Kernel::Point_3> options;
    options.solve.solve.warm_start_iterations = 1;
    options.solve.solve.projection_iterations = 1;
    options.solve.solve.max_linear_solves = 2;
    options.solve.reduced_hard_set_fallback = false;
    options.solve.feature_free_fallback = false;
    Mesh refined;
    const auto r = PP::compute_feature_aligned_parameterization(joint, refined, options, PP::Parameterization_visitor());
    ASSERT_FALSE(r.has_map());
    const std::string m = r.failure_message();
    std::cout << m << "\n";
    EXPECT_EQ(m.rfind("solve: no metric: the feature-aligned solve and its fallbacks failed", 0), 0u) << m;
    EXPECT_NE(m.find("furthest from its target: the "), std::string::npos) << m;
    EXPECT_TRUE(m.find(" at input vertex ") != std::string::npos || m.find(" of edge ") != std::string::npos) << m;
    EXPECT_NE(m.find("; to try: --remesh"), std::string::npos) << m;
  }
}

#include "soup_test_inputs.h"

namespace {

// An OFF text of `mesh` with the faces `f` for which flip(f) holds turned round, and `extra` polygon
// soups appended (each with its own points: the small separate components of a low-poly model).
std::string off_text(const Mesh& mesh, const std::function<bool(std::size_t)>& flip,
                     const std::vector<std::pair<std::vector<std::array<double, 3>>, std::vector<std::vector<std::size_t>>>>& extra = {})
{
  std::size_t points = mesh.number_of_vertices(), faces = mesh.number_of_faces();
  for (const auto& e : extra) points += e.first.size(), faces += e.second.size();
  std::ostringstream off;
  off.precision(17);
  off << "OFF\n" << points << " " << faces << " 0\n";
  for (auto v : mesh.vertices()) off << mesh.point(v) << "\n";
  for (const auto& e : extra)
    for (const auto& p : e.first) off << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (auto f : mesh.faces()) {
    std::vector<std::size_t> corners;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) corners.push_back(std::size_t(v));
    if (flip(std::size_t(f))) std::reverse(corners.begin(), corners.end());
    off << corners.size();
    for (std::size_t c : corners) off << " " << c;
    off << "\n";
  }
  std::size_t base = mesh.number_of_vertices();
  for (const auto& e : extra) {
    for (const auto& polygon : e.second) {
      off << polygon.size();
      for (std::size_t c : polygon) off << " " << base + c;
      off << "\n";
    }
    base += e.first.size();
  }
  return off.str();
}

std::string write_input(const std::string& name, const std::string& text)
{
  const std::string path = temp_path(name + ".off");
  std::ofstream(path) << text;
  return path;
}

} // namespace

// The broken inputs users bring, rebuilt (manual, section PennerToolOptions, --repair): an unwelded soup, a soup with
// many flipped faces, a low-poly quad model with small separate parts and a non-manifold vertex, and
// edges at the dihedral threshold exactly under a generic rotation. Each maps, checked from the OBJ.
TEST(FeatureMapsLarge, BrokenInputsOfFourKindsMap)
{
  const std::string soup = write_input("unwelded_cube", penner_test_soups::unwelded_cube_soup(1e-12));
  const std::string json = expect_valid_feature_aligned_obj_of(soup, "unwelded_cube", "--repair");
  EXPECT_EQ(json_number(json, "input", "vertices"), 8.);

  Mesh joint;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(CGAL::data_file_path("meshes/joint.off"), joint));
  const std::string flipped = write_input("joint_flipped", off_text(joint, [](std::size_t f) { return f % 3 == 0; }));
  EXPECT_GT(json_number(expect_valid_feature_aligned_obj_of(flipped, "joint_flipped", "--repair"), "repair", "reoriented_faces"), 100.);

  Mesh cube;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(CGAL::data_file_path("meshes/cube_quad.off"), cube)); // 6 quads
  const std::vector<std::array<double, 3>> tetrahedron = {{{3, 0, 0}, {3.2, 0, 0}, {3, 0.2, 0}, {3, 0, 0.2}}};
  const std::vector<std::vector<std::size_t>> tetrahedron_faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  std::vector<std::array<double, 3>> bowtie = tetrahedron; // a second tetrahedron through vertex 0
  for (const auto& p : {std::array<double, 3>{2.8, 0, 0}, {3, -0.2, 0}, {3, 0, -0.2}}) bowtie.push_back(p);
  std::vector<std::vector<std::size_t>> bowtie_faces = tetrahedron_faces;
  for (auto f : std::vector<std::vector<std::size_t>>{{0, 4, 5}, {0, 6, 4}, {0, 5, 6}, {4, 6, 5}}) bowtie_faces.push_back(f);
  for (auto& p : bowtie) p[1] += 1.;
  const std::vector<std::array<double, 3>> octahedron = {{{3.2, -1, 0}, {2.8, -1, 0}, {3, -0.8, 0}, {3, -1.2, 0}, {3, -1, 0.2}, {3, -1, -0.2}}};
  const std::vector<std::vector<std::size_t>> octahedron_faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                                                  {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  const std::string low_poly = write_input(
    "low_poly", off_text(cube, [](std::size_t) { return false; },
                         {{tetrahedron, tetrahedron_faces}, {bowtie, bowtie_faces}, {octahedron, octahedron_faces}}));
  const std::string low = expect_valid_feature_aligned_obj_of(low_poly, "low_poly", "--repair");
  EXPECT_NE(low.find("\"component_faces\""), std::string::npos) << "the repair lists the parts";

  // a hexagonal prism, whose side edges have a dihedral defect of 60 degrees exactly, turned
  const Mesh prism = penner_test_motions::hexagonal_prism<Mesh>(4, penner_test_motions::rotation_of_quaternion<Kernel>({0.3, -0.7, 0.2, 0.6}));
  const std::string turned = write_input("turned_prism", off_text(prism, [](std::size_t) { return false; }));
  EXPECT_EQ(json_number(expect_valid_feature_aligned_obj_of(turned, "turned_prism", ""), "features", "detected"), 36.);
}
