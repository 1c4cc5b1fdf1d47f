// Field stage, loop part: the cross field and the signature carried over to the feature-cut mesh, and
// the loop targets kappa and component angles kappa^fc on its double cover (paper eqs. 5, 11, 12).

#include <CGAL/Penner_parameterization/features/Feature_cut_mesh.h>
#include <CGAL/Penner_parameterization/features/compute_feature_structure.h>
#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/field/correct_infeasible_signature.h>
#include <CGAL/Penner_parameterization/field/salient_curvature_directions.h>
#include <CGAL/Penner_parameterization/field/transfer_to_cut_mesh.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>
#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>
#include <CGAL/Penner_parameterization/solver/compute_metric_targets.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/property_map.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace PP = CGAL::Penner_parameterization;
using Point = CGAL::Epick::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using No_features = CGAL::Static_boolean_property_map<Mesh::Edge_index, false>;

namespace {

const double quarter = CGAL_PI / 2;

// distance of x to the nearest multiple of `unit`
double off_grid(double x, double unit) { return std::abs(x - std::round(x / unit) * unit); }

struct Loop_run
{
  Mesh mesh;
  PP::Feature_report features;
  PP::Cross_field_options options;
  PP::Cross_field<Point> field;
  PP::Holonomy_signature signature;
  PP::Signature_corrections corrections;
  std::unique_ptr<PP::Feature_cut_mesh<Point>> cut;
  std::unique_ptr<PP::Penner_triangulation> triangulation;
  PP::Metric_targets targets;
  std::size_t expected_sheet_loops = 0, expected_component_loops = 0;
};

// The tool's pipeline up to the loop targets, with automatic features.
std::unique_ptr<Loop_run> run(const std::string& name)
{
  auto r = std::make_unique<Loop_run>();
  PP::read_triangle_mesh(CGAL::data_file_path(name), r->mesh);
  r->features = PP::compute_feature_structure(r->mesh, PP::Feature_options());
  const auto is_feature = PP::edge_is_feature_map(r->mesh);
  r->options.soft_directions = PP::salient_curvature_directions(r->mesh, is_feature);
  r->field = PP::compute_cross_field(r->mesh, is_feature, r->options);
  r->signature = PP::compute_holonomy_signature(r->mesh, is_feature, r->field);
  r->corrections = PP::correct_infeasible_signatures(r->mesh, is_feature, r->field, r->signature);
  r->cut = std::make_unique<PP::Feature_cut_mesh<Point>>(PP::build_feature_cut_mesh(r->mesh));
  r->triangulation = std::make_unique<PP::Penner_triangulation>(r->cut->mesh);
  r->targets = PP::compute_feature_metric_targets(*r->triangulation, *r->cut, r->mesh, r->signature, r->field,
                                                  &r->corrections);
  // 2g + N_b - 1 loops per region: the genus of the double of a region is 2g + N_b - 1, and half its
  // 4g + 2 N_b - 2 loops are mirrors (the holonomy along the boundary is fixed by the vertex angles)
  for (const PP::Cut_component& c : r->cut->components) {
    r->expected_sheet_loops += std::size_t(2 * c.genus);
    if (c.number_of_boundary_loops > 1) r->expected_component_loops += c.number_of_boundary_loops - 1;
  }
  return r;
}

void expect_valid_loop_targets(const Loop_run& r, const std::string& name)
{
  const PP::Metric_targets& t = r.targets;
  ASSERT_EQ(t.loops.size(), t.loop_holonomies.size()) << name;
  EXPECT_EQ(t.dropped_torus_loops, 0u) << name;
  EXPECT_EQ(t.component_loops, r.expected_component_loops) << name;
  EXPECT_EQ(t.loops.size() - t.component_loops, r.expected_sheet_loops) << name;
  ASSERT_EQ(t.component_angles.size(), t.component_loops) << name;
  EXPECT_LE(t.max_loop_rounding_error, 1e-12) << name;
  const std::size_t first_component = t.loops.size() - t.component_loops;
  for (std::size_t l = 0; l < t.loops.size(); ++l) {
    const double unit = l < first_component ? quarter : 2 * quarter;
    EXPECT_LT(off_grid(t.loop_holonomies[l], unit), 1e-15) << name << " loop " << l;
  }
  for (std::size_t k = 0; k < t.component_angles.size(); ++k) {
    EXPECT_LT(off_grid(t.component_angles[k], quarter), 1e-15) << name << " component loop " << k;
    EXPECT_DOUBLE_EQ(2 * t.component_angles[k], t.loop_holonomies[first_component + k]) << name;
  }
  // vertex targets: a sector is a symmetry-line vertex with twice its angle
  const PP::Penner_triangulation& tri = *r.triangulation;
  ASSERT_EQ(t.vertex_angles.size(), std::size_t(tri.number_of_vertices())) << name;
  std::size_t sigma = 0;
  for (int v = 0; v < tri.number_of_vertices(); ++v) sigma += tri.is_symmetry_line_vertex(v) ? 1 : 0;
  std::size_t sectors = 0;
  for (const PP::Angle_target& a : r.signature.targets) sectors += a.is_sector ? 1 : 0;
  EXPECT_EQ(sigma, sectors) << name;
  const PP::Gauss_bonnet_check gb = PP::check_gauss_bonnet(tri, t);
  EXPECT_EQ(gb.violations, 0u) << name << ": Gauss-Bonnet on the double cover, off by "
                               << gb.max_error_quarter_turns << " quarter turns";
  EXPECT_EQ(gb.components, r.cut->number_of_components) << name;
  std::map<long, int> histogram;
  for (double k : t.loop_holonomies) ++histogram[std::lround(k / quarter)];
  std::cout << name << ": " << r.cut->number_of_components << " regions, " << first_component << " loops, "
            << t.component_loops << " component loops, rounding error " << t.max_loop_rounding_error
            << ", targets (pi/2):";
  for (const auto& entry : histogram) std::cout << " " << entry.first << " x" << entry.second;
  std::cout << "\n";
}

bool has_face_with_two_cut_edges(Mesh& mesh)
{
  const auto is_feature = PP::edge_is_feature_map(mesh);
  for (auto f : mesh.faces()) {
    int n = 0;
    for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
      n += get(is_feature, mesh.edge(h)) || mesh.is_border(mesh.edge(h)) ? 1 : 0;
    if (n >= 2) return true;
  }
  return false;
}

} // namespace

TEST(FieldLoops, FandiskLoopTargetsAreRightAngles)
{
  const auto r = run("meshes/fandisk.off");
  expect_valid_loop_targets(*r, "fandisk");
  // 12 regions, each a disk (genus 0, one boundary loop): no loop at all on the cut double cover
  EXPECT_EQ(r->cut->number_of_components, 12u);
  for (const PP::Cut_component& c : r->cut->components) {
    EXPECT_EQ(c.genus, 0);
    EXPECT_EQ(c.number_of_boundary_loops, 1u);
  }
  EXPECT_TRUE(r->targets.loops.empty());
  EXPECT_EQ(r->targets.component_loops, 0u);
}

TEST(FieldLoops, CubeHasNoLoops)
{
  // six disks: no handle, one boundary loop each, so no loop at all; the vertex targets carry everything
  const auto r = run("meshes/cube.off");
  expect_valid_loop_targets(*r, "cube");
  EXPECT_EQ(r->cut->number_of_components, 6u);
  EXPECT_TRUE(r->targets.loops.empty());
  std::size_t right_angle_sectors = 0;
  for (int v = 0; v < r->triangulation->number_of_vertices(); ++v)
    if (r->triangulation->is_symmetry_line_vertex(v) && std::lround(r->targets.vertex_angles[v] / quarter) == 2)
      ++right_angle_sectors;
  EXPECT_EQ(right_angle_sectors, 24u); // the 24 sectors of the corners, pi/2 each, doubled
}

TEST(FieldLoops, CadMeshesWithHandlesAndSeveralCurves)
{
  // anchor: 15 regions, 15 component loops; joint: 10 regions, 6 component loops; no handles
  for (const char* name : {"meshes/anchor.off", "meshes/joint.off"}) {
    const auto r = run(name);
    expect_valid_loop_targets(*r, name);
    EXPECT_EQ(r->targets.loops.size(), r->targets.component_loops) << name;
    EXPECT_EQ(r->targets.component_loops, std::string(name) == "meshes/anchor.off" ? 15u : 6u) << name;
  }
}

TEST(FieldLoops, CutMeshFieldIsTheFieldFaceByFace)
{
  const auto r = run("meshes/fandisk.off");
  const Mesh& mesh = r->mesh;
  const PP::Feature_cut_mesh<Point>& cut = *r->cut;
  const Mesh& c = cut.mesh;
  const std::vector<Mesh::Halfedge_index> ancestor = PP::cut_mesh_halfedge_ancestors(mesh, cut);
  // the transferred field, signature corrections included
  const PP::Cross_field<Point> moved = PP::transfer_cross_field_to_cut_mesh(mesh, r->field, cut);
  std::size_t interior = 0;
  for (auto f : c.faces()) {
    EXPECT_EQ(moved.theta[std::size_t(f)], r->field.theta[std::size_t(f)]);
    EXPECT_EQ(moved.constrained[std::size_t(f)], r->field.constrained[std::size_t(f)]);
    for (auto h : CGAL::halfedges_around_face(c.halfedge(f), c)) {
      const Mesh::Halfedge_index a = ancestor[std::size_t(h)];
      EXPECT_EQ(mesh.face(a), f);
      if (c.is_border(c.edge(h))) {
        EXPECT_EQ(r->field.rotation_across(mesh, a), 0.);
        continue;
      }
      ++interior;
      EXPECT_EQ(moved.rotation_across(c, h), r->field.rotation_across(mesh, a));
    }
  }
  EXPECT_GT(interior, 0u);

  // recomputed on the cut mesh without features (its boundary is the features): the same field up to
  // round-off, before the guard corrections, since the constrained faces and the system are the same
  const auto is_feature = PP::edge_is_feature_map(r->mesh);
  const PP::Cross_field<Point> field = PP::compute_cross_field(mesh, is_feature, r->options);
  const PP::Cross_field<Point> recomputed = PP::compute_cross_field(c, No_features(), r->options);
  double max_theta = 0., max_rotation = 0.;
  for (auto f : c.faces()) {
    max_theta = std::max(max_theta, off_grid(recomputed.theta[std::size_t(f)] - field.theta[std::size_t(f)], quarter));
    for (auto h : CGAL::halfedges_around_face(c.halfedge(f), c)) {
      if (c.is_border(c.edge(h))) continue;
      const Mesh::Halfedge_index a = ancestor[std::size_t(h)];
      max_rotation = std::max(max_rotation, std::abs(recomputed.rotation_across(c, h) - field.rotation_across(mesh, a)));
    }
  }
  EXPECT_LT(max_theta, 1e-9);
  EXPECT_LT(max_rotation, 1e-9);
  std::cout << "fandisk cut-mesh field: max theta difference " << max_theta << ", max rotation difference "
            << max_rotation << "\n";
}

TEST(FieldLoops, BorderEarsAreRefinedAndTheSignatureIsValid)
{
  for (const char* name : {"meshes/elephant-with-holes.off", "meshes/blobby_3cc.off"}) {
    const auto r = run(name);
    EXPECT_FALSE(has_face_with_two_cut_edges(r->mesh)) << name;
    EXPECT_EQ(r->signature.unresolved, 0u) << name;
    for (const PP::Angle_target& t : r->signature.targets)
      EXPECT_GE(t.quarter_turns, PP::Holonomy_signature::minimum_quarter_turns(t)) << name << " vertex " << t.vertex;
    const PP::Gauss_bonnet_check gb =
      PP::check_gauss_bonnet(r->mesh, PP::edge_is_feature_map(r->mesh), r->signature);
    EXPECT_EQ(gb.violations, 0u) << name;
    expect_valid_loop_targets(*r, name);
    std::cout << name << ": " << r->features.boundary_corner_faces_split << " border faces split\n";
  }
}

TEST(FieldLoops, UnalignedFieldFailsLoudly)
{
  // A field that turns by 0.01 more across one edge of a component loop is no longer aligned at both
  // ends of the loop's path: its value is 0.02 off a multiple of pi, and the construction refuses it.
  const auto r = run("meshes/anchor.off");
  ASSERT_GT(r->targets.component_loops, 0u);
  const std::vector<int>& loop = r->targets.loops[r->targets.loops.size() - r->targets.component_loops];
  const PP::Penner_triangulation& t = *r->triangulation;
  int crossing = -1;
  for (int h : loop)
    if (!t.is_symmetry_line_edge(h / 2) && t.halfedge_type(h) == 1) { crossing = h; break; }
  ASSERT_GE(crossing, 0);
  const Mesh::Edge_index cut_edge(Mesh::size_type(t.source_edge(crossing / 2)));
  const Mesh::Edge_index edge = get(r->cut->edge_ancestor_map(), cut_edge);
  PP::Cross_field<Point> field = r->field;
  field.rotation[std::size_t(edge)] += 0.01;
  PP::Penner_triangulation fresh(r->cut->mesh);
  EXPECT_THROW(PP::compute_feature_metric_targets(fresh, *r->cut, r->mesh, r->signature, field, &r->corrections),
               std::runtime_error);
  // and a zero tolerance refuses the round-off of the true field
  EXPECT_GT(r->targets.max_loop_rounding_error, 0.);
  EXPECT_THROW(PP::compute_feature_metric_targets(fresh, *r->cut, r->mesh, r->signature, r->field, &r->corrections, 0.),
               std::runtime_error);
}
