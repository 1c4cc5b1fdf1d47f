// Field stage: the cross field and the holonomy signature read from it.

#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/field/correct_infeasible_signature.h>
#include <CGAL/Penner_parameterization/field/salient_curvature_directions.h>
#include <CGAL/Penner_parameterization/features/compute_feature_structure.h>
#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/input/make_noisy_sphere.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/property_map.h>

#include <gtest/gtest.h>

#include "rigid_motion_test_support.h"

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace PP = CGAL::Penner_parameterization;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using No_features = CGAL::Static_boolean_property_map<Mesh::Edge_index, false>;

namespace {

Mesh load(const std::string& name)
{
  Mesh mesh;
  PP::read_triangle_mesh(CGAL::data_file_path(name), mesh);
  return mesh;
}

// Σ over targets of the discrete curvature: 2π − Θ̂ at interior vertices, π − Θ̂ per sector.
double total_curvature(const PP::Holonomy_signature& signature)
{
  double total = 0.;
  for (const PP::Angle_target& t : signature.targets)
    total += (t.is_sector ? CGAL_PI : 2 * CGAL_PI) - t.quarter_turns * CGAL_PI / 2;
  return total;
}

std::map<int, int> cone_histogram(const PP::Holonomy_signature& signature)
{
  std::map<int, int> histogram;
  for (const PP::Angle_target& t : signature.targets)
    if (!t.is_sector && t.quarter_turns != 4) ++histogram[t.quarter_turns];
  return histogram;
}

} // namespace

TEST(Field, SphereHasTotalCurvature4Pi)
{
  const Mesh mesh = load("meshes/sphere.off");
  PP::Cross_field<Mesh::Point> field = PP::compute_cross_field(mesh, No_features());
  const PP::Holonomy_signature signature = PP::compute_holonomy_signature(mesh, No_features(), field);
  EXPECT_LT(signature.max_rounding_error, 1e-9);
  EXPECT_NEAR(total_curvature(signature), 4 * CGAL_PI, 1e-12);
  EXPECT_EQ(field.unanchored_components, 1u);
  // The smoothest field on a round sphere has eight 3π/2 cones.
  const std::map<int, int> cones = cone_histogram(signature);
  std::cout << "sphere cones:";
  for (const auto& entry : cones) std::cout << " " << entry.second << " x " << entry.first << "pi/2";
  std::cout << "\n";
  EXPECT_EQ(cones.count(1), 0u);
  EXPECT_EQ(cones.count(2), 0u) << "a pi interior cone on a smooth sphere";
  EXPECT_EQ(cones.at(3), 8);
}

TEST(Field, SmoothTorusHasNoCones)
{
  const Mesh mesh = load("meshes/pipe.off"); // genus 1
  PP::Cross_field<Mesh::Point> field = PP::compute_cross_field(mesh, No_features());
  const PP::Holonomy_signature signature = PP::compute_holonomy_signature(mesh, No_features(), field);
  EXPECT_LT(signature.max_rounding_error, 1e-9);
  EXPECT_TRUE(cone_histogram(signature).empty());
  EXPECT_NEAR(total_curvature(signature), 0., 1e-12);
}

TEST(Field, GaussBonnetOnHigherGenus)
{
  for (const auto& [name, genus] : {std::pair<const char*, int>{"meshes/eight.off", 2}, {"meshes/elephant.off", 3}}) {
    const Mesh mesh = load(name);
    PP::Cross_field<Mesh::Point> field = PP::compute_cross_field(mesh, No_features());
    const PP::Holonomy_signature signature = PP::compute_holonomy_signature(mesh, No_features(), field);
    EXPECT_LT(signature.max_rounding_error, 1e-9) << name;
    EXPECT_NEAR(total_curvature(signature), 2 * CGAL_PI * (2 - 2 * genus), 1e-10) << name;
    EXPECT_EQ(cone_histogram(signature).count(2), 0u) << name;
    EXPECT_EQ(cone_histogram(signature).count(1), 0u) << name;
  }
}

TEST(Field, PeriodJumpsAroundAVertexGiveItsConeIndex)
{
  // Independent of θ and ω: Θ̂ = Σα + Σκ − (π/2) Σp around the vertex, where Σα + Σκ is 2π up to a
  // whole number of turns of the face frames.
  const Mesh mesh = load("meshes/elephant.off");
  PP::Cross_field<Mesh::Point> field = PP::compute_cross_field(mesh, No_features());
  const PP::Holonomy_signature signature = PP::compute_holonomy_signature(mesh, No_features(), field);
  std::size_t checked = 0;
  for (const PP::Angle_target& t : signature.targets) {
    double alpha = 0., kappa = 0.;
    int jumps = 0;
    for (auto h : CGAL::halfedges_around_target(Mesh::Vertex_index(Mesh::size_type(t.vertex)), mesh)) {
      const bool canonical = PP::internal::is_canonical_halfedge(mesh, h);
      alpha += field.corner_angle[std::size_t(h)];
      kappa += (canonical ? 1 : -1) * field.transport[std::size_t(mesh.edge(h))];
      jumps += (canonical ? 1 : -1) * field.period_jump[std::size_t(mesh.edge(h))];
    }
    const double frame_turns = (alpha + kappa - 2 * CGAL_PI) / (2 * CGAL_PI);
    ASSERT_NEAR(frame_turns, std::round(frame_turns), 1e-9);
    const int expected = 4 * (1 + int(std::lround(frame_turns))) - jumps;
    EXPECT_EQ(t.quarter_turns, expected) << "vertex " << t.vertex;
    ++checked;
  }
  EXPECT_EQ(checked, mesh.number_of_vertices());
}

TEST(Field, IsDeterministic)
{
  const Mesh mesh = load("meshes/eight.off");
  const PP::Cross_field<Mesh::Point> a = PP::compute_cross_field(mesh, No_features());
  const PP::Cross_field<Mesh::Point> b = PP::compute_cross_field(mesh, No_features());
  EXPECT_EQ(a.theta, b.theta);
  EXPECT_EQ(a.period_jump, b.period_jump);
}

TEST(Field, AdjacentThreeFiveTorusPairIsRemoved)
{
  const Mesh mesh = load("meshes/pipe.off");
  PP::Cross_field<Mesh::Point> field = PP::compute_cross_field(mesh, No_features());
  PP::Holonomy_signature signature = PP::compute_holonomy_signature(mesh, No_features(), field);
  ASSERT_TRUE(cone_histogram(signature).empty());
  // Make a 3-5 pair across one edge, then let the correction undo it.
  PP::move_quarter_turn(mesh, field, signature, *mesh.halfedges().begin());
  ASSERT_EQ(cone_histogram(signature), (std::map<int, int>{{3, 1}, {5, 1}}));
  const PP::Signature_corrections corrections =
    PP::correct_infeasible_signatures(mesh, No_features(), field, signature);
  EXPECT_EQ(corrections.tori, 1u);
  EXPECT_EQ(corrections.cone_pairs_removed, 1u);
  EXPECT_TRUE(cone_histogram(signature).empty());
  // The corrected field and signature agree: reading the signature again from the field gives it.
  EXPECT_TRUE(cone_histogram(PP::compute_holonomy_signature(mesh, No_features(), field)).empty());
}

TEST(Field, DistantThreeFiveTorusPairGetsTwoMorePairs)
{
  const Mesh mesh = load("meshes/pipe.off");
  PP::Cross_field<Mesh::Point> field = PP::compute_cross_field(mesh, No_features());
  PP::Holonomy_signature signature = PP::compute_holonomy_signature(mesh, No_features(), field);
  // Two moves along a path a -> b -> c leave a 5π/2 cone at c... and 3π/2 at a, not adjacent.
  const Mesh::Halfedge_index h = *mesh.halfedges().begin();
  PP::move_quarter_turn(mesh, field, signature, h);                         // source -> target
  Mesh::Halfedge_index next;
  for (auto g : CGAL::halfedges_around_source(mesh.target(h), mesh))
    if (mesh.target(g) != mesh.source(h)) {
      bool adjacent = false;
      for (auto k : CGAL::halfedges_around_target(mesh.target(g), mesh)) adjacent |= mesh.source(k) == mesh.source(h);
      if (!adjacent) { next = g; break; }
    }
  ASSERT_NE(next, Mesh::Halfedge_index());
  PP::move_quarter_turn(mesh, field, signature, next);
  ASSERT_EQ(cone_histogram(signature), (std::map<int, int>{{3, 1}, {5, 1}}));
  const PP::Signature_corrections corrections =
    PP::correct_infeasible_signatures(mesh, No_features(), field, signature);
  EXPECT_EQ(corrections.cone_pairs_added, 1u);
  EXPECT_EQ(cone_histogram(signature), (std::map<int, int>{{3, 3}, {5, 3}}));
  EXPECT_NEAR(total_curvature(signature), 0., 1e-12);
  EXPECT_EQ(cone_histogram(PP::compute_holonomy_signature(mesh, No_features(), field)), cone_histogram(signature));
}

TEST(Field, ConeFreeTorusIsReported)
{
  const Mesh mesh = load("meshes/pipe.off");
  PP::Cross_field<Mesh::Point> field = PP::compute_cross_field(mesh, No_features());
  PP::Holonomy_signature signature = PP::compute_holonomy_signature(mesh, No_features(), field);
  const PP::Signature_corrections corrections =
    PP::correct_infeasible_signatures(mesh, No_features(), field, signature);
  EXPECT_EQ(corrections.cone_free_torus_faces.size(), 1u);
  EXPECT_EQ(corrections.cone_pairs_added + corrections.cone_pairs_removed, 0u);
}

TEST(Field, SalientCurvatureDirectionsOnAnisotropicSurface)
{
  // A long thin cylinder-like shape: pipe.off is a torus whose tube curvature dominates; salient faces
  // must exist and the field there must follow the maximal direction within the soft weight.
  const Mesh mesh = load("meshes/pipe.off");
  const std::vector<PP::Soft_direction> soft = PP::salient_curvature_directions(mesh, No_features());
  ASSERT_FALSE(soft.empty());
  PP::Cross_field_options options;
  options.soft_directions = soft;
  const PP::Cross_field<Mesh::Point> field = PP::compute_cross_field(mesh, No_features(), options);
  double worst = 0.;
  for (const PP::Soft_direction& s : soft) {
    // Distance between the cross and the direction, modulo π/2.
    const double d = std::remainder(field.theta[s.face] - s.angle, CGAL_PI / 2);
    worst = std::max(worst, std::abs(d));
  }
  std::cout << soft.size() << " salient faces, worst deviation " << worst << " rad\n";
  EXPECT_LT(worst, 0.2);
}

// Turning the mesh in space turns the principal directions with it and changes nothing else: the same
// salient faces with the same angles in their face frames. The jet fit orients its normal after the
// principal axes of each neighbourhood, so a rule that took the "maximal" direction (the one of the
// larger signed curvature) picked the other direction wherever the rotation turned that normal round;
// couplingdown then had 196, 202 and 203 salient faces under these three rotations, and its cone
// count went from 46 to 50 (manual, section PennerHardForest).
TEST(Field, SalientCurvatureDirectionsDoNotDependOnTheRotation)
{
  Mesh mesh = load("meshes/couplingdown.off");
  PP::compute_feature_structure(mesh, PP::Feature_options());
  const auto is_feature = PP::edge_is_feature_map(mesh);
  const std::vector<PP::Soft_direction> expected = PP::salient_curvature_directions(mesh, is_feature);
  ASSERT_GT(expected.size(), 100u);
  for (const std::array<double, 4>& q : penner_test_motions::generic_quaternions()) {
    const CGAL::Aff_transformation_3<CGAL::Epick> rotation = penner_test_motions::rotation_of_quaternion<CGAL::Epick>(q);
    Mesh rotated = mesh; // the feature maps come along, so both see the same feature edges
    for (auto v : rotated.vertices()) rotated.point(v) = rotation.transform(rotated.point(v));
    const std::vector<PP::Soft_direction> turned = PP::salient_curvature_directions(rotated, PP::edge_is_feature_map(rotated));
    ASSERT_EQ(turned.size(), expected.size()) << "salient faces under the quaternion (" << q[0] << ", " << q[1] << ", " << q[2] << ", " << q[3] << ")";
    double worst = 0.;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      ASSERT_EQ(turned[i].face, expected[i].face);
      worst = (std::max)(worst, std::abs(std::remainder(turned[i].angle - expected[i].angle, CGAL_PI / 2)));
    }
    EXPECT_LT(worst, 1e-9) << "largest change of a salient direction, in radians";
  }
}

// The named parameters reach the field: the same soft directions give the same field as the options
// object, and they change it against the default.
TEST(Field, NamedParametersSetTheOptions)
{
  const Mesh mesh = load("meshes/pipe.off");
  PP::Cross_field_options options;
  options.soft_directions = PP::salient_curvature_directions(mesh, No_features());
  options.eigen_iterations = 12;
  ASSERT_FALSE(options.soft_directions.empty());
  const PP::Cross_field<Mesh::Point> by_options = PP::compute_cross_field(mesh, No_features(), options);
  const PP::Cross_field<Mesh::Point> by_name = PP::compute_cross_field(
    mesh, No_features(), PP::parameters::soft_directions(options.soft_directions, CGAL::parameters::number_of_iterations(12)));
  const PP::Cross_field<Mesh::Point> plain = PP::compute_cross_field(mesh, No_features());
  ASSERT_EQ(by_name.theta.size(), by_options.theta.size());
  double difference = 0., to_plain = 0.;
  for (std::size_t f = 0; f < by_name.theta.size(); ++f) {
    difference = std::max(difference, std::abs(by_name.theta[f] - by_options.theta[f]));
    to_plain = std::max(to_plain, std::abs(std::remainder(by_name.theta[f] - plain.theta[f], CGAL_PI / 2)));
  }
  EXPECT_EQ(difference, 0.);
  EXPECT_GT(to_plain, 1e-3);
  EXPECT_EQ(by_name.period_jump, by_options.period_jump);
}

#include <CGAL/Penner_parameterization/field/cross_field_file.h>
#include <CGAL/Penner_parameterization/field/prescribed_cones.h>

#include <fstream>
#include <sstream>

TEST(Field, WrittenAndReadFieldGivesTheSameSignature)
{
  const Mesh mesh = load("meshes/elephant.off");
  PP::Cross_field<Mesh::Point> field = PP::compute_cross_field(mesh, No_features());
  const PP::Holonomy_signature signature = PP::compute_holonomy_signature(mesh, No_features(), field);
  std::stringstream file;
  PP::write_cross_field(file, mesh, field);
  PP::Cross_field<Mesh::Point> read = PP::read_cross_field(file, mesh, No_features());
  EXPECT_EQ(read.period_jump, field.period_jump);
  EXPECT_EQ(read.theta, field.theta);
  const PP::Holonomy_signature again = PP::compute_holonomy_signature(mesh, No_features(), read);
  ASSERT_EQ(again.targets.size(), signature.targets.size());
  for (std::size_t i = 0; i < again.targets.size(); ++i)
    EXPECT_EQ(again.targets[i].quarter_turns, signature.targets[i].quarter_turns) << i;
  EXPECT_LT(again.max_rounding_error, 1e-9);
}

TEST(Field, FieldFileForAnotherMeshIsRejected)
{
  const Mesh elephant = load("meshes/elephant.off"), sphere = load("meshes/sphere.off");
  std::stringstream file;
  PP::write_cross_field(file, sphere, PP::compute_cross_field(sphere, No_features()));
  EXPECT_THROW(PP::read_cross_field(file, elephant, No_features()), PP::Input_error);
  std::stringstream garbage("not a field");
  EXPECT_THROW(PP::read_cross_field(garbage, elephant, No_features()), PP::Input_error);
}

namespace {
std::string write_cones(const std::string& name, const std::vector<double>& angles)
{
  const std::string path = ::testing::TempDir() + "penner_cones_" + name;
  std::ofstream out(path);
  out << "# target angles\n";
  out.precision(17);
  for (double a : angles) out << a << "\n";
  return path;
}
} // namespace

TEST(Field, PrescribedConesFollowGaussBonnet)
{
  const Mesh mesh = load("meshes/sphere.off"); // 162 vertices
  std::vector<double> angles(mesh.number_of_vertices(), 2 * CGAL_PI);
  for (int i = 0; i < 8; ++i) angles[std::size_t(i) * 20] = 3 * CGAL_PI / 2;
  const std::vector<double> read = PP::read_cone_angles(write_cones("good.txt", angles), mesh.number_of_vertices());
  const PP::Holonomy_signature signature = PP::prescribed_signature(mesh, read);
  EXPECT_EQ(cone_histogram(signature), (std::map<int, int>{{3, 8}}));
  EXPECT_NEAR(total_curvature(signature), 4 * CGAL_PI, 1e-12);

  angles[1] = 3 * CGAL_PI / 2; // a ninth cone breaks Gauss–Bonnet
  try {
    PP::prescribed_signature(mesh, PP::read_cone_angles(write_cones("bad.txt", angles), mesh.number_of_vertices()));
    FAIL() << "a Gauss-Bonnet violation was accepted";
  } catch (const PP::Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("Gauss-Bonnet"), std::string::npos) << e.what();
  }
}

TEST(Field, BadConeFilesAreRejected)
{
  const std::size_t n = 4;
  EXPECT_THROW(PP::read_cone_angles(write_cones("short.txt", {CGAL_PI, CGAL_PI}), n), PP::Input_error);
  EXPECT_THROW(PP::read_cone_angles(write_cones("notquarter.txt", {1., CGAL_PI, CGAL_PI, CGAL_PI}), n), PP::Input_error);
  EXPECT_THROW(PP::read_cone_angles(write_cones("zero.txt", {0., CGAL_PI, CGAL_PI, CGAL_PI}), n), PP::Input_error);
  const std::string path = ::testing::TempDir() + "penner_cones_text.txt";
  std::ofstream(path) << "3.14159265358979\nabc\n";
  try {
    PP::read_cone_angles(path, 2);
    FAIL();
  } catch (const PP::Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(PP::read_cone_angles(::testing::TempDir() + "no_such_cones.txt", n), PP::Input_error);
}

namespace {
struct Cad_result
{
  PP::Holonomy_signature signature;
  PP::Gauss_bonnet_check gauss_bonnet;
  std::size_t cut_components = 0;
  double max_alignment_error = 0.;
};

Cad_result cad_signature_of(Mesh mesh)
{
  const PP::Feature_report features = PP::compute_feature_structure(mesh, PP::Feature_options());
  const auto is_feature = PP::edge_is_feature_map(mesh);
  PP::Cross_field_options options;
  options.soft_directions = PP::salient_curvature_directions(mesh, is_feature);
  PP::Cross_field<Mesh::Point> field = PP::compute_cross_field(mesh, is_feature, options);
  Cad_result result;
  result.signature = PP::compute_holonomy_signature(mesh, is_feature, field);
  result.gauss_bonnet = PP::check_gauss_bonnet(mesh, is_feature, result.signature);
  result.cut_components = features.cut_components;
  // Alignment measured in 3D, independently of the frames: the cross of a face next to a feature edge
  // contains the edge's direction.
  for (auto f : mesh.faces()) {
    if (!field.constrained[std::size_t(f)]) continue;
    for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      if (!get(is_feature, mesh.edge(h)) && !mesh.is_border(mesh.edge(h))) continue;
      const auto r = field.reference[std::size_t(f)];
      const auto p0 = mesh.point(mesh.source(r));
      const auto x = mesh.point(mesh.target(r)) - p0;
      const auto n = CGAL::cross_product(x, mesh.point(mesh.target(mesh.next(r))) - p0);
      const auto y = CGAL::cross_product(n, x);
      const double t = field.theta[std::size_t(f)];
      const auto d = x / std::sqrt(x.squared_length()) * std::cos(t) + y / std::sqrt(y.squared_length()) * std::sin(t);
      const auto edge = mesh.point(mesh.target(h)) - mesh.point(mesh.source(h));
      // |sin| and |cos| of the angle between d and the edge; the smaller is the distance to the cross.
      const double c = std::abs(d * edge) / std::sqrt(edge.squared_length());
      const double s = std::sqrt(CGAL::cross_product(d, edge).squared_length() / edge.squared_length());
      result.max_alignment_error = std::max(result.max_alignment_error, std::min(c, s));
    }
  }
  return result;
}

Cad_result cad_signature(const std::string& name) { return cad_signature_of(load(name)); }

// the paper's Fig. 19 case of dense random sharp features, small (5,120 faces)
Mesh noisy_sphere(int subdivisions, double noise, unsigned seed)
{
  Mesh mesh;
  PP::make_noisy_sphere(subdivisions, noise, seed, mesh);
  return mesh;
}
} // namespace

// Dense random sharp features (paper Fig. 19): on a noisy sphere some sector has no neighbour that can
// spare a quarter turn; the guard moves one along a path, and every target reaches its minimum
TEST(Field, NoisySphereTargetsReachTheirMinimumAlongPaths)
{
  std::size_t paths = 0;
  for (unsigned seed : {1u, 2u, 3u}) {
    const Cad_result r = cad_signature_of(noisy_sphere(4, 0.08, seed));
    EXPECT_EQ(r.signature.unresolved, 0u) << "seed " << seed;
    EXPECT_EQ(r.gauss_bonnet.violations, 0u) << "seed " << seed;
    for (const PP::Angle_target& t : r.signature.targets)
      EXPECT_GE(t.quarter_turns, PP::Holonomy_signature::minimum_quarter_turns(t)) << "seed " << seed << " vertex " << t.vertex;
    std::cout << "noisy sphere, seed " << seed << ": " << r.signature.targets.size() << " targets, "
              << r.signature.corrections.size() << " corrections, " << r.signature.path_corrections << " along paths\n";
    paths += r.signature.path_corrections;
  }
  EXPECT_GT(paths, 0u) << "no draw needed a path: the test no longer sees the case";
}

TEST(Field, CubeCornersAreThreeQuarterSectors)
{
  const Cad_result cube = cad_signature("meshes/cube.off");
  std::size_t sectors = 0;
  for (const PP::Angle_target& t : cube.signature.targets) {
    if (!t.is_sector) {
      EXPECT_EQ(t.quarter_turns, 4) << "interior vertex " << t.vertex << " of the cube is a cone";
      continue;
    }
    ++sectors;
    EXPECT_EQ(t.quarter_turns, 1) << "sector at vertex " << t.vertex;
  }
  EXPECT_EQ(sectors, 24u); // 8 corners x 3 sectors, each π/2: a cube corner is a 3π/2 cone
  EXPECT_EQ(cube.gauss_bonnet.violations, 0u);
  EXPECT_EQ(cube.gauss_bonnet.components, 6u);
  EXPECT_LT(cube.max_alignment_error, 1e-12);
}

TEST(Field, CadMeshesHaveValidSignatures)
{
  for (const char* name : {"meshes/fandisk.off", "meshes/anchor.off", "meshes/rotor.off", "meshes/joint.off",
                           "meshes/blade.off"}) {
    const Cad_result r = cad_signature(name);
    EXPECT_LT(r.signature.max_rounding_error, 1e-9) << name;
    EXPECT_EQ(r.signature.unresolved, 0u) << name;
    EXPECT_EQ(r.gauss_bonnet.violations, 0u) << name;
    EXPECT_EQ(r.gauss_bonnet.components, r.cut_components) << name;
    EXPECT_LT(r.max_alignment_error, 1e-12) << name;
    std::size_t cones = 0;
    for (const PP::Angle_target& t : r.signature.targets) {
      EXPECT_GE(t.quarter_turns, PP::Holonomy_signature::minimum_quarter_turns(t)) << name << " vertex " << t.vertex;
      if (t.is_sector) EXPECT_GE(t.quarter_turns, 1) << name << ": zero sector at vertex " << t.vertex;
      else EXPECT_NE(t.quarter_turns, 1) << name << ": pi/2 cone at vertex " << t.vertex;
      cones += !t.is_sector && t.quarter_turns != 4;
    }
    std::cout << name << ": " << cones << " cones, " << r.signature.corrections.size() << " guard corrections\n";
  }
}

#include <CGAL/Penner_parameterization/field/component_target_decisions.h>
#include <CGAL/Penner_parameterization/field/drop_features_of_unresolved_targets.h>

#include "features_test_support.h"

// The rule of last resort (manual, section PennerUnresolvedTargets), with the guards switched off so
// that the thin sector of a fan stays at 0: one of its two bounding feature edges is dropped, the soft
// one when there is one, and the sectors computed again all reach their minimum.
TEST(Field, DroppingAFeatureEdgeMergesAnUnresolvedSector)
{
  for (bool first_soft : {false, true}) {
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    Mesh mesh = penner_features_test::make_fan_with_thin_sector(4., edges);
    const auto is_feature = PP::edge_is_feature_map(mesh);
    const auto is_hard = PP::edge_is_hard_map(mesh);
    auto edge_of = [&](std::size_t a, std::size_t b) {
      return mesh.edge(mesh.halfedge(Mesh::Vertex_index(Mesh::size_type(a)), Mesh::Vertex_index(Mesh::size_type(b))));
    };
    for (const auto& [a, b] : edges) put(is_feature, edge_of(a, b), true);
    PP::Feature_options given;
    given.source = PP::Feature_source::given;
    PP::compute_feature_structure(mesh, given);
    if (first_soft) put(is_hard, edge_of(edges[0].first, edges[0].second), false);
    PP::Cross_field<Mesh::Point> field = PP::compute_cross_field(mesh, is_feature);
    const PP::Holonomy_signature unguarded = PP::compute_holonomy_signature(mesh, is_feature, field, 0);
    ASSERT_GE(unguarded.unresolved, 1u) << "the thin sector is no longer read as 0";
    std::size_t thin = 0;
    for (const PP::Angle_target& t : unguarded.targets) thin += t.vertex == 0 && t.is_sector && t.quarter_turns == 0;
    ASSERT_EQ(thin, 1u);

    const std::vector<PP::Dropped_feature_edge> dropped = PP::drop_features_of_unresolved_targets(mesh, is_feature, is_hard, unguarded);
    std::size_t at_center = 0;
    for (const PP::Dropped_feature_edge& d : dropped) {
      EXPECT_FALSE(get(is_feature, edge_of(d.source, d.target))) << d.reason;
      EXPECT_NE(d.reason.find("vertex " + std::to_string(d.vertex)), std::string::npos) << d.reason;
      if (d.vertex != 0) continue;
      ++at_center;
      const auto e = std::make_pair((std::min)(d.source, d.target), (std::max)(d.source, d.target));
      EXPECT_TRUE(e == edges[0] || e == edges[1]) << "dropped (" << d.source << ", " << d.target << "), not an edge of the thin sector";
      EXPECT_EQ(d.quarter_turns, 0);
      EXPECT_EQ(d.minimum_quarter_turns, 1);
      if (first_soft) {
        EXPECT_EQ(e, edges[0]) << "the soft bounding edge goes first";
        EXPECT_FALSE(d.was_hard);
      }
      std::cout << d.reason << "\n";
    }
    EXPECT_EQ(at_center, 1u);

    PP::compute_feature_structure(mesh, given);
    field = PP::compute_cross_field(mesh, is_feature);
    const PP::Holonomy_signature merged = PP::compute_holonomy_signature(mesh, is_feature, field);
    EXPECT_EQ(merged.unresolved, 0u);
    std::size_t center_sectors = 0;
    for (const PP::Angle_target& t : merged.targets)
      if (t.vertex == 0) {
        EXPECT_TRUE(t.is_sector);
        EXPECT_GE(t.quarter_turns, 1);
        ++center_sectors;
      }
    EXPECT_EQ(center_sectors, 2u);
  }
}

// The decision per component (manual, section PennerComponentDecisions) on the fan with a 4-degree
// sector beside a closed part without features (an octahedron): with the guards off the thin
// sector is unresolved and its component alone is refused, naming it; the edges
// drop_features_of_unresolved_targets() takes out are counted in that component; with the guards on the
// thin sector is raised by quarter turns from its neighbours, and the octahedron keeps the field's targets.
TEST(Field, EachComponentGetsItsOwnDecision)
{
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  Mesh mesh = penner_features_test::make_fan_with_thin_sector(4., edges);
  const std::size_t fan_faces = mesh.number_of_faces();
  std::vector<Mesh::Vertex_index> o;
  for (const std::array<double, 3>& p : {std::array<double, 3>{5, 0, 0}, {3, 0, 0}, {4, 1, 0}, {4, -1, 0}, {4, 0, 1}, {4, 0, -1}})
    o.push_back(mesh.add_vertex(Mesh::Point(p[0], p[1], p[2])));
  for (const std::array<int, 3>& f : {std::array<int, 3>{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}})
    ASSERT_NE(mesh.add_face(o[f[0]], o[f[1]], o[f[2]]), Mesh::null_face());
  const auto is_feature = PP::edge_is_feature_map(mesh);
  for (const auto& [a, b] : edges)
    put(is_feature, mesh.edge(mesh.halfedge(Mesh::Vertex_index(Mesh::size_type(a)), Mesh::Vertex_index(Mesh::size_type(b)))), true);
  PP::Feature_options given;
  given.source = PP::Feature_source::given;
  PP::compute_feature_structure(mesh, given);
  PP::Cross_field<Mesh::Point> field = PP::compute_cross_field(mesh, is_feature);

  const PP::Holonomy_signature unguarded = PP::compute_holonomy_signature(mesh, is_feature, field, 0);
  ASSERT_GE(unguarded.unresolved, 1u);
  std::vector<PP::Component_target_decision> parts = PP::component_target_decisions(mesh, unguarded, {});
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_GE(parts[0].faces, fan_faces); // the feature refinement may split faces
  EXPECT_EQ(parts[1].faces, 8u);
  EXPECT_EQ(parts[0].unresolved, unguarded.unresolved);
  EXPECT_EQ(parts[0].below_minimum, unguarded.below_minimum);
  EXPECT_EQ(parts[0].raised, 0u);
  ASSERT_LT(parts[0].first_unresolved, unguarded.targets.size());
  const PP::Angle_target& first = unguarded.targets[parts[0].first_unresolved];
  EXPECT_LT(first.quarter_turns, PP::Holonomy_signature::minimum_quarter_turns(first));
  EXPECT_NE(parts[0].decision.find("refused: "), std::string::npos) << parts[0].decision;
  EXPECT_EQ(parts[1].unresolved, 0u);
  EXPECT_EQ(parts[1].decision, "the field's targets as they are");

  Mesh dropped_mesh = mesh;
  const std::vector<PP::Dropped_feature_edge> dropped = PP::drop_features_of_unresolved_targets(
    dropped_mesh, PP::edge_is_feature_map(dropped_mesh), PP::edge_is_hard_map(dropped_mesh), unguarded);
  ASSERT_FALSE(dropped.empty());
  parts = PP::component_target_decisions(mesh, unguarded, dropped);
  EXPECT_EQ(parts[0].dropped_feature_edges, dropped.size());
  EXPECT_EQ(parts[1].dropped_feature_edges, 0u);
  EXPECT_NE(parts[0].decision.find("feature edge(s) dropped, mapped without their alignment"), std::string::npos) << parts[0].decision;

  const PP::Holonomy_signature guarded = PP::compute_holonomy_signature(mesh, is_feature, field);
  ASSERT_EQ(guarded.unresolved, 0u);
  parts = PP::component_target_decisions(mesh, guarded, {});
  EXPECT_EQ(parts[0].below_minimum, guarded.below_minimum);
  EXPECT_GE(parts[0].raised, 1u);
  EXPECT_EQ(parts[0].raised, parts[0].below_minimum);
  EXPECT_EQ(parts[0].unresolved, 0u);
  EXPECT_EQ(parts[0].decision.find("refused"), std::string::npos) << parts[0].decision;
  EXPECT_EQ(parts[1].below_minimum, 0u);
  std::size_t cones = 0;
  for (const PP::Angle_target& t : guarded.targets) cones += !t.is_sector && t.quarter_turns != 4;
  EXPECT_EQ(parts[0].cones + parts[1].cones, cones);
  EXPECT_EQ(parts[1].cones, 6u) << "the octahedron's six vertices (angle sum 4 pi/3 each) are all cones";
}
