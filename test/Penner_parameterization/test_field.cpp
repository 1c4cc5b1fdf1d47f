// Field stage: the cross field and the holonomy signature read from it.

#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/field/correct_infeasible_signature.h>
#include <CGAL/Penner_parameterization/field/salient_curvature_directions.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/property_map.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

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
  EXPECT_TRUE(std::all_of(field.period_jump.begin(), field.period_jump.end(), [](int p) { return p == p; }));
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
