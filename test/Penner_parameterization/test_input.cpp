// Input stage: every class of bad input gets an Input_error naming the problem; valid inputs with
// polygons, isolated vertices, several components and boundaries are read and described.

#include <CGAL/Penner_parameterization/input/mesh_statistics.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>
#include <CGAL/Penner_parameterization/input/refine_input_faces.h>
#include <CGAL/Penner_parameterization/input/remesh_input.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include "soup_test_inputs.h"

#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <fstream>
#include <string>

namespace PP = CGAL::Penner_parameterization;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

namespace {

std::string write_temp(const std::string& name, const std::string& content)
{
  const std::string path = ::testing::TempDir() + "penner_input_" + name;
  std::ofstream out(path, std::ios::binary);
  out << content;
  return path;
}

// Expects read_triangle_mesh to throw an Input_error whose message contains `expected`.
void expect_input_error(const std::string& path, const std::string& expected)
{
  Mesh mesh;
  try {
    PP::read_triangle_mesh(path, mesh);
    FAIL() << "no error for " << path;
  } catch (const PP::Input_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(expected), std::string::npos) << "message: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "the message must be one line: " << message;
    EXPECT_EQ(mesh.number_of_faces(), 0u);
  }
}

const std::string tetrahedron_vertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
const std::string tetrahedron_faces = "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";

// How many of the segments (a, b) are not a chain of edges of `mesh` on the segment: from a, step
// to the neighbour on the segment nearest ahead until b. `chained_edges` counts the steps.
std::size_t segments_not_chained(const Mesh& mesh, const std::vector<std::pair<CGAL::Epick::Point_3, CGAL::Epick::Point_3>>& segments,
                                 std::size_t& chained_edges)
{
  std::map<CGAL::Epick::Point_3, Mesh::Vertex_index> vertex_at;
  for (auto v : mesh.vertices()) vertex_at.emplace(mesh.point(v), v);
  std::size_t broken = 0;
  chained_edges = 0;
  for (const auto& s : segments) {
    if (!vertex_at.count(s.first) || !vertex_at.count(s.second)) {
      ++broken;
      continue;
    }
    const auto ab = s.second - s.first;
    const double length2 = ab.squared_length();
    Mesh::Vertex_index v = vertex_at[s.first];
    double t = 0.;
    while (v != vertex_at[s.second]) {
      Mesh::Vertex_index next = Mesh::null_vertex();
      double next_t = 2.;
      for (auto h : CGAL::halfedges_around_target(v, mesh)) {
        const auto ap = mesh.point(mesh.source(h)) - s.first;
        const double tw = (ap * ab) / length2;
        const double off = std::sqrt((ap - tw * ab).squared_length() / length2);
        if (off <= 1e-12 && tw > t + 1e-12 && tw <= 1. + 1e-12 && tw < next_t) {
          next = mesh.source(h);
          next_t = tw;
        }
      }
      if (next == Mesh::null_vertex()) break;
      v = next;
      t = next_t;
      ++chained_edges;
    }
    broken += v == vertex_at[s.second] ? 0 : 1;
  }
  return broken;
}

} // namespace

TEST(Input, MissingFile) { expect_input_error(::testing::TempDir() + "no_such_mesh.off", "cannot open"); }

TEST(Input, EmptyFile) { expect_input_error(write_temp("empty.off", ""), "is empty"); }

TEST(Input, UnsupportedExtension) { expect_input_error(write_temp("mesh.xyz", "1 2 3\n"), "unsupported file extension"); }

TEST(Input, TruncatedFile)
{
  expect_input_error(write_temp("truncated.off", "OFF\n4 4 0\n" + tetrahedron_vertices + "3 0 2 1\n3 0 1 3\n"),
                     "truncated");
}

TEST(Input, NotANumber)
{
  expect_input_error(write_temp("nan.off", "OFF\n4 4 0\n0 0 0\n1 nan 0\n0 1 0\n0 0 1\n" + tetrahedron_faces),
                     "vertex 1");
}

TEST(Input, InfiniteCoordinate)
{
  expect_input_error(write_temp("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 1e999 0\nf 1 2 3\n"), "non-finite");
}

TEST(Input, FaceIndexOutOfRange)
{
  expect_input_error(write_temp("index.off", "OFF\n4 4 0\n" + tetrahedron_vertices + "3 0 2 1\n3 0 1 3\n3 1 2 9\n3 0 3 2\n"),
                     "out of range");
  expect_input_error(write_temp("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), "out of range");
}

TEST(Input, NoFaces) { expect_input_error(write_temp("nofaces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "no faces"); }

TEST(Input, DegenerateFace)
{
  // The third face has collinear corners: zero area, decided exactly.
  expect_input_error(write_temp("degenerate.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n2 0 0\n3 0 0\n3 0 1 2\n3 1 3 4\n"),
                     "face 1 is degenerate");
  expect_input_error(write_temp("repeated.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n"), "repeats a vertex");
}

TEST(Input, NonManifoldEdge)
{
  // Three triangles share the edge (0, 1).
  expect_input_error(write_temp("nm_edge.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n"),
                     "non-manifold edge (0, 1)");
}

TEST(Input, NonManifoldVertex)
{
  // Two triangles touching only at vertex 0 (a bow tie).
  expect_input_error(write_temp("nm_vertex.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n"),
                     "non-manifold vertex 0");
}

TEST(Input, NonOrientable)
{
  // A Moebius strip: bottom vertices 0-2, top vertices 3-5, the last quad glued with a half twist.
  const std::string off =
    "OFF\n6 6 0\n"
    "0 0 0\n1 0 0\n2 0 0.5\n0 1 0\n1 1 0.2\n2 1 0.8\n"
    "3 0 1 4\n3 0 4 3\n3 1 2 5\n3 1 5 4\n3 2 3 0\n3 2 0 5\n";
  expect_input_error(write_temp("moebius.off", off), "not orientable");
}

TEST(Input, InconsistentOrientationIsFixed)
{
  // The tetrahedron with one face listed the wrong way round.
  Mesh mesh;
  const PP::Input_notices notices =
    PP::read_triangle_mesh(write_temp("flipped.off", "OFF\n4 4 0\n" + tetrahedron_vertices +
                                                       "3 0 1 2\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"), mesh);
  EXPECT_TRUE(notices.reoriented);
  EXPECT_EQ(mesh.number_of_faces(), 4u);
  EXPECT_TRUE(CGAL::is_closed(mesh));
}

TEST(Input, PolygonsAreTriangulatedAndIsolatedVerticesDropped)
{
  // A cube with quad faces plus one unused vertex.
  const std::string off =
    "OFF\n9 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n5 5 5\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  Mesh mesh;
  const PP::Input_notices notices = PP::read_triangle_mesh(write_temp("quads.off", off), mesh);
  EXPECT_EQ(notices.triangulated_polygons, 6u);
  EXPECT_EQ(notices.isolated_vertices_removed, 1u);
  EXPECT_EQ(mesh.number_of_vertices(), 8u);
  EXPECT_EQ(mesh.number_of_faces(), 12u);
  EXPECT_TRUE(CGAL::is_triangle_mesh(mesh));
  EXPECT_TRUE(CGAL::is_closed(mesh));
}

TEST(Input, ComponentsGenusAndBoundaries)
{
  // A closed tetrahedron, plus a separate open square made of two triangles.
  const std::string off = "OFF\n8 6 0\n" + tetrahedron_vertices + "5 0 0\n6 0 0\n6 1 0\n5 1 0\n" + tetrahedron_faces +
                          "3 4 5 6\n3 4 6 7\n";
  Mesh mesh;
  PP::read_triangle_mesh(write_temp("two_components.off", off), mesh);
  const PP::Mesh_statistics stats = PP::compute_mesh_statistics(mesh);
  ASSERT_EQ(stats.components.size(), 2u);
  std::size_t closed = 0, open = 0;
  for (const PP::Component_statistics& c : stats.components) {
    EXPECT_EQ(c.genus, 0);
    if (c.boundary_loops == 0) {
      ++closed;
      EXPECT_EQ(c.euler_characteristic, 2);
    } else {
      ++open;
      EXPECT_EQ(c.boundary_loops, 1u);
      EXPECT_EQ(c.euler_characteristic, 1);
    }
  }
  EXPECT_EQ(closed, 1u);
  EXPECT_EQ(open, 1u);
  EXPECT_EQ(stats.boundary_edges, 4u);
}

TEST(Input, ReadsObjPlyAndStl)
{
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n" +
                          tetrahedron_vertices + tetrahedron_faces;
  std::string stl = "solid t\n";
  const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  for (const auto& t : f) {
    stl += "facet normal 0 0 0\nouter loop\n";
    for (int k : t)
      stl += "vertex " + std::to_string(p[k][0]) + " " + std::to_string(p[k][1]) + " " + std::to_string(p[k][2]) + "\n";
    stl += "endloop\nendfacet\n";
  }
  stl += "endsolid t\n";
  for (const auto& file : {write_temp("t.obj", obj), write_temp("t.ply", ply), write_temp("t.stl", stl)}) {
    Mesh mesh;
    PP::read_triangle_mesh(file, mesh);
    EXPECT_EQ(mesh.number_of_vertices(), 4u) << file;
    EXPECT_EQ(mesh.number_of_faces(), 4u) << file;
    EXPECT_TRUE(CGAL::is_closed(mesh)) << file;
  }
}

TEST(Input, CgalDataMeshes)
{
  // Genus and boundary counts of a few of CGAL's data meshes (from the Euler characteristic of each).
  struct Expected { const char* name; std::size_t faces; long genus; std::size_t boundary_loops; };
  for (const Expected& e : {Expected{"meshes/fandisk.off", 12946, 0, 0}, Expected{"meshes/elephant.off", 5558, 3, 0},
                            Expected{"meshes/joint.off", 446, 2, 0}, Expected{"meshes/mushroom.off", 4608, 0, 1}}) {
    Mesh mesh;
    PP::read_triangle_mesh(CGAL::data_file_path(e.name), mesh);
    const PP::Mesh_statistics stats = PP::compute_mesh_statistics(mesh);
    EXPECT_EQ(stats.faces, e.faces) << e.name;
    ASSERT_EQ(stats.components.size(), 1u) << e.name;
    EXPECT_EQ(stats.components[0].genus, e.genus) << e.name;
    EXPECT_EQ(stats.components[0].boundary_loops, e.boundary_loops) << e.name;
  }
}

// --repair (Input_repair_options): the soups the plain reader rejects become manifold meshes, each
// change counted. The tool test Tool.RepairedSoupsParameterize runs the whole chain on the same soups.
namespace {

const std::string two_tetrahedra_at_a_vertex = // a bow tie of two closed surfaces at vertex 0
  "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0.3 0.3 1\n-1 0 0\n0 -1 0\n-0.3 -0.3 -1\n"
  "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 5 4\n3 0 4 6\n3 4 5 6\n3 0 6 5\n";
const std::string tetrahedron_with_a_fin = // edge (0, 1) has three faces
  "OFF\n5 5 0\n" + tetrahedron_vertices + "0.5 -1 0.2\n" + tetrahedron_faces + "3 0 1 4\n";
const std::string tetrahedron_with_a_duplicate_face = "OFF\n4 5 0\n" + tetrahedron_vertices + tetrahedron_faces + "3 1 2 3\n";
const std::string tetrahedron_with_a_flipped_face = "OFF\n4 4 0\n" + tetrahedron_vertices + "3 0 1 2\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";

PP::Input_notices read_repaired(const std::string& name, const std::string& off, Mesh& mesh, std::size_t min_faces = 0)
{
  PP::Input_repair_options options;
  options.repair = true;
  options.min_component_faces = min_faces;
  const PP::Input_notices notices = PP::read_triangle_mesh(write_temp(name, off), mesh, options);
  EXPECT_TRUE(notices.repair.ran);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
  // the mesh passes the plain reader's checks: write it and read it back without repair
  std::ostringstream out;
  out.precision(17);
  CGAL::IO::write_OFF(out, mesh);
  Mesh again;
  EXPECT_NO_THROW(PP::read_triangle_mesh(write_temp(name + ".again.off", out.str()), again));
  EXPECT_EQ(again.number_of_faces(), mesh.number_of_faces());
  return notices;
}

bool has_message(const PP::Input_notices& notices, const std::string& part)
{
  for (const std::string& m : notices.messages)
    if (m.find(part) != std::string::npos) return true;
  return false;
}

} // namespace

TEST(Input_repair, BowTieVertexIsSplit)
{
  expect_input_error(write_temp("bowtie_plain.off", two_tetrahedra_at_a_vertex), "non-manifold vertex 0");
  Mesh mesh;
  const PP::Input_notices n = read_repaired("bowtie.off", two_tetrahedra_at_a_vertex, mesh);
  EXPECT_EQ(mesh.number_of_faces(), 8u);
  EXPECT_EQ(mesh.number_of_vertices(), 8u); // vertex 0 split in two
  EXPECT_EQ(n.repair.duplicated_points + n.repair.duplicated_vertices, 1u);
  EXPECT_TRUE(CGAL::is_closed(mesh));
  EXPECT_TRUE(has_message(n, "repair:"));
}

TEST(Input_repair, EdgeWithThreeFacesIsSplit)
{
  expect_input_error(write_temp("fin_plain.off", tetrahedron_with_a_fin), "non-manifold edge (0, 1)");
  Mesh mesh;
  const PP::Input_notices n = read_repaired("fin.off", tetrahedron_with_a_fin, mesh);
  EXPECT_EQ(mesh.number_of_faces(), 5u);
  EXPECT_EQ(n.repair.duplicated_points, 2u); // the fin gets its own copies of 0 and 1
  EXPECT_TRUE(has_message(n, "non-manifold"));
  // and the fin, a component of one face, can be dropped
  Mesh large;
  const PP::Input_notices m = read_repaired("fin_dropped.off", tetrahedron_with_a_fin, large, 2);
  EXPECT_EQ(m.repair.removed_components, 1u);
  EXPECT_EQ(large.number_of_faces(), 4u);
  EXPECT_TRUE(CGAL::is_closed(large));
}

TEST(Input_repair, DuplicateFaceIsRemoved)
{
  expect_input_error(write_temp("duplicate_plain.off", tetrahedron_with_a_duplicate_face), "non-manifold");
  Mesh mesh;
  const PP::Input_notices n = read_repaired("duplicate.off", tetrahedron_with_a_duplicate_face, mesh);
  EXPECT_EQ(n.repair.removed_polygons, 1u);
  EXPECT_EQ(mesh.number_of_faces(), 4u);
  EXPECT_TRUE(CGAL::is_closed(mesh));
  EXPECT_TRUE(has_message(n, "duplicate faces removed"));
}

TEST(Input_repair, InconsistentOrientationAndDegenerateFace)
{
  Mesh mesh;
  const PP::Input_notices n = read_repaired("flipped_repair.off", tetrahedron_with_a_flipped_face, mesh);
  // one face, or the three others: either way the orientation is consistent
  EXPECT_TRUE(n.repair.reoriented_faces == 1u || n.repair.reoriented_faces == 3u) << n.repair.reoriented_faces;
  EXPECT_TRUE(n.reoriented);
  EXPECT_TRUE(CGAL::is_closed(mesh));
  // a zero-area face is removed instead of rejected
  Mesh open;
  const PP::Input_notices d = read_repaired(
    "degenerate_repair.off", "OFF\n6 3 0\n0 0 0\n1 0 0\n0 1 0\n2 0 0\n3 0 0\n1 1 0\n3 0 1 2\n3 1 3 4\n3 1 5 2\n", open);
  EXPECT_EQ(d.repair.removed_degenerate, 1u);
  EXPECT_EQ(open.number_of_faces(), 2u);
}


// Unwelded soups: coincident corners that differ by round-off are welded before CGAL's
// repair merges equal points; the cube comes back with its 8 vertices, closed, one component.
TEST(Input_repair, CloseCornersOfAnUnweldedSoupAreWelded)
{
  const std::string soup = penner_test_soups::unwelded_cube_soup(1e-12);
  Mesh plain; // without the repair: twelve separate triangles, a valid but useless input
  PP::read_triangle_mesh(write_temp("unwelded_plain.off", soup), plain);
  EXPECT_EQ(plain.number_of_vertices(), 36u);
  Mesh mesh;
  const PP::Input_notices n = read_repaired("unwelded.off", soup, mesh);
  EXPECT_EQ(mesh.number_of_vertices(), 8u);
  EXPECT_EQ(mesh.number_of_faces(), 12u);
  EXPECT_TRUE(CGAL::is_closed(mesh));
  EXPECT_EQ(n.repair.welded_points, 28u); // 36 copies of 8 corners, each copy off by round-off
  EXPECT_NEAR(n.repair.weld_distance, std::sqrt(3.) * PP::Input_repair_options().weld_tolerance, 1e-20);
  EXPECT_TRUE(n.repair.component_faces.empty()) << "one component: no list of component sizes";
  EXPECT_TRUE(has_message(n, "28 points welded")) << n.messages.front();

  // without the weld, equal points only merge: the 12 triangles stay apart, and the repair says so
  // with the sizes of the components
  PP::Input_repair_options exact;
  exact.repair = true;
  exact.weld_tolerance = 0.;
  Mesh apart;
  const PP::Input_notices m = PP::read_triangle_mesh(write_temp("unwelded_exact.off", soup), apart, exact);
  EXPECT_EQ(m.repair.welded_points, 0u);
  EXPECT_EQ(apart.number_of_vertices(), 36u);
  EXPECT_EQ(m.repair.component_faces, std::vector<std::size_t>(12, 1u));
  EXPECT_TRUE(has_message(m, "12 components kept, with 1, 1, 1, 1, 1, 1, 1, 1, ... and 1 (smallest) faces"));

  // corners farther apart than the tolerance are not welded (1e-9 of the size > 1.5e-11 of the diagonal)
  Mesh far;
  const PP::Input_notices f = read_repaired("unwelded_far.off", penner_test_soups::unwelded_cube_soup(1e-9), far);
  EXPECT_EQ(f.repair.welded_points, 0u);
  EXPECT_EQ(far.number_of_vertices(), 36u);
}

// Found by fuzzing (test/fuzz): CGAL 5.5's PLY reader calls back() on an empty vector when a property
// comes before any element; the header is checked first. And a header claiming more elements than
// the file can hold is not handed to the reader, which would reserve them.
TEST(Input, InputsCgalReadersMishandleAreRejectedFirst)
{
  expect_input_error(write_temp("property_first.ply", "ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nend_header\n0\n"),
                     "a property before any element");
  expect_input_error(write_temp("huge_count.ply", "ply\nformat ascii 1.0\nelement vertex 100000000000\nproperty float x\nend_header\n"),
                     "cannot fit");
  expect_input_error(write_temp("no_end.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"), "no 'end_header'");
  // a coordinate CGAL's reader would read through a failed cast
  expect_input_error(write_temp("int_coordinate.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                                      "property int32 y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n"),
                     "vertex coordinate 'y' of type 'int32'");
  expect_input_error(write_temp("list_coordinate.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar int x\n"
                                                       "end_header\n1 0\n"),
                     "vertex coordinate 'x' of type 'list'");
  expect_input_error(write_temp("halfedge.ply", "ply\nformat ascii 1.0\nelement halfedge 1\nproperty float source\n"
                                                "end_header\n0\n"),
                     "halfedge property 'source'");
}

// Text OFF is read by the package (internal/input/read_text_off.h), since CGAL 5.5's scanner converts
// negative or huge face sizes and indices from doubles (undefined behaviour, found by fuzzing); the
// regressions of test/fuzz/corpus/mesh_reader hold the fuzzed files. Each message names the line.
TEST(Input, TextOffProblemsAreNamed)
{
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";
  expect_input_error(write_temp("negative.off", "OFF\n3 1 0\n" + vertices + "3 0 -1 2\n"),
                     "face 0 (line 6) uses vertex index -1 out of range [0, 3)");
  expect_input_error(write_temp("huge_index.off", "OFF\n3 1 0\n" + vertices + "3 0 1 44444444444444444444444\n"),
                     "uses vertex index 44444444444444444444444 out of range");
  expect_input_error(write_temp("negative_size.off", "OFF\n3 1 0\n" + vertices + "-3 0 1 2\n"), "bad vertex count '-3'");
  expect_input_error(write_temp("huge_size.off", "OFF\n3 1 0\n" + vertices + "1e30 0 1 2\n"), "bad vertex count");
  expect_input_error(write_temp("short_face.off", "OFF\n3 1 0\n" + vertices + "4 0 1 2\n"), "lists 3 vertex indices, 4 declared");
  expect_input_error(write_temp("fraction.off", "OFF\n3 1 0\n" + vertices + "3 0 1.5 2\n"), "unreadable vertex index '1.5'");
  expect_input_error(write_temp("huge_count.off", "OFF\n100000000000 1 0\n" + vertices), "malformed OFF header counts (line 2)");
  expect_input_error(write_temp("no_header.off", "3 1 0\n" + vertices + "3 0 1 2\n"), "missing OFF header");
  expect_input_error(write_temp("two_coordinates.off", "OFF\n3 1 0\n0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                     "vertex 0 (line 3) has fewer than 3 coordinates");

  // what the reader accepts: counts on the header line, comments, colours, integral decimals, COFF
  Mesh mesh;
  PP::read_triangle_mesh(write_temp("variants.off", "OFF 3 1 0 # counts here\n# a comment\n0 0 0\n1 0 0 # x\n\n0 1 0\n"
                                                    "3.0 0 1 2 255 0 0\n"),
                         mesh);
  EXPECT_EQ(mesh.number_of_faces(), 1u);
  PP::read_triangle_mesh(write_temp("colored.off", "COFF\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n3 0 1 2\n"), mesh);
  EXPECT_EQ(mesh.number_of_vertices(), 3u);
}

// remesh_input(): the sharp and boundary polylines keep every vertex and every segment (a
// segment of the input becomes a chain of edges on it), while their neighbourhood is remeshed.
// CGAL's anchor: its feature curves run between long fans, 1050 faces, smallest angle 0.017 degrees.
TEST(Input_remesh, FeaturePolylinesKeepTheirVerticesAndSegments)
{
  using Point = CGAL::Epick::Point_3;
  Mesh mesh;
  PP::read_triangle_mesh(CGAL::data_file_path("meshes/anchor.off"), mesh);
  const std::size_t faces_before = mesh.number_of_faces();
  auto sharp = mesh.add_property_map<Mesh::Edge_index, bool>("e:test_sharp", false).first;
  CGAL::Polygon_mesh_processing::detect_sharp_edges(mesh, 60., sharp);
  std::vector<std::pair<Point, Point>> segments;
  std::set<Point> fixed;
  double area = 0.;
  for (auto e : mesh.edges())
    if (get(sharp, e) || mesh.is_border(e)) {
      segments.emplace_back(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1)));
      fixed.insert(segments.back().first);
      fixed.insert(segments.back().second);
    }
  for (auto f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    area += std::sqrt(CGAL::squared_area(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)), mesh.point(mesh.target(mesh.next(h)))));
  }
  mesh.remove_property_map(sharp);
  ASSERT_GT(segments.size(), 400u);

  const PP::Remeshing_report report = PP::remesh_input(mesh, 0., 60.);
  EXPECT_EQ(report.protected_edges_before, segments.size());
  EXPECT_EQ(report.fixed_vertices, fixed.size());
  // the default length: equilateral triangles with the input's area and number of faces
  EXPECT_NEAR(report.target_edge_length, std::sqrt(4. * area / (std::sqrt(3.) * double(faces_before))), 1e-12);
  EXPECT_EQ(report.faces_after, mesh.number_of_faces());
  EXPECT_GT(mesh.number_of_faces(), faces_before / 2);
  EXPECT_LT(mesh.number_of_faces(), 4 * faces_before);
  EXPECT_GT(report.min_angle_degrees_after, 50. * report.min_angle_degrees_before);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(mesh));

  std::map<Point, Mesh::Vertex_index> vertex_at;
  for (auto v : mesh.vertices()) vertex_at.emplace(mesh.point(v), v);
  for (const Point& p : fixed) EXPECT_EQ(vertex_at.count(p), 1u) << "feature vertex " << p << " moved or removed";
  std::size_t chained_edges = 0;
  EXPECT_EQ(segments_not_chained(mesh, segments, chained_edges), 0u)
    << "input feature segments that are no longer a chain of edges on the segment";
  EXPECT_GE(chained_edges, segments.size());
}

// refine_input_faces(): the input's vertices first and in place, every input edge a chain of refined
// edges no longer than the target, every refined face inside the input face it names, and the faces
// of an input face covering it. CGAL's anchor: long fans, smallest angle 0.017 degrees.
TEST(Input_refine_faces, InputVerticesEdgesAndFacesKept)
{
  using Point = CGAL::Epick::Point_3;
  Mesh mesh;
  PP::read_triangle_mesh(CGAL::data_file_path("meshes/anchor.off"), mesh);
  Mesh refined;
  const PP::Input_face_refinement_report report = PP::refine_input_faces(mesh, refined);
  EXPECT_NEAR(report.target_edge_length, 0.7 * PP::internal::equilateral_edge_length(mesh), 1e-15);
  EXPECT_EQ(report.faces_before, mesh.number_of_faces());
  EXPECT_EQ(report.faces_after, refined.number_of_faces());
  EXPECT_GT(refined.number_of_faces(), 4 * mesh.number_of_faces());
  EXPECT_EQ(report.vertices_added, refined.number_of_vertices() - mesh.number_of_vertices());
  EXPECT_EQ(report.capped_faces, 0u);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(refined));
  EXPECT_TRUE(CGAL::is_closed(refined)); // anchor is closed
  for (auto v : mesh.vertices()) EXPECT_EQ(refined.point(v), mesh.point(v)) << "input vertex " << v;

  std::vector<std::pair<Point, Point>> segments;
  for (auto e : mesh.edges()) segments.emplace_back(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1)));
  std::size_t chained_edges = 0;
  EXPECT_EQ(segments_not_chained(refined, segments, chained_edges), 0u) << "input edges that are no longer a chain of edges";
  // each input edge in equal pieces no longer than the target: ceil(length / target) of them
  std::size_t pieces = 0, split = 0;
  for (const auto& s : segments) {
    const std::size_t n = std::max<std::size_t>(1, std::size_t(std::ceil(std::sqrt(CGAL::squared_distance(s.first, s.second)) / report.target_edge_length)));
    pieces += n;
    split += n > 1 ? 1 : 0;
  }
  EXPECT_EQ(chained_edges, pieces);
  EXPECT_EQ(report.edges_split, split);
  EXPECT_GT(split, segments.size() / 2);

  ASSERT_EQ(report.parent_face.size(), refined.number_of_faces());
  std::vector<double> covered(mesh.number_of_faces(), 0.);
  std::size_t outside = 0;
  for (auto f : refined.faces()) {
    const auto parent = Mesh::Face_index(static_cast<Mesh::size_type>(report.parent_face[std::size_t(f)]));
    ASSERT_LT(std::size_t(parent), mesh.number_of_faces());
    const auto g = mesh.halfedge(parent);
    const Point a = mesh.point(mesh.source(g)), b = mesh.point(mesh.target(g)), c = mesh.point(mesh.target(mesh.next(g)));
    const auto n = CGAL::cross_product(b - a, c - a);
    const double twice_area = std::sqrt(n.squared_length());
    for (auto v : CGAL::vertices_around_face(refined.halfedge(f), refined)) {
      const Point& p = refined.point(v);
      // barycentric coordinates of p in (a, b, c), and its distance to their plane
      const double u = CGAL::cross_product(c - b, p - b) * n / (twice_area * twice_area),
                   w = CGAL::cross_product(a - c, p - c) * n / (twice_area * twice_area);
      const double plane = std::abs((p - a) * n) / twice_area;
      outside += (u < -1e-9 || w < -1e-9 || 1. - u - w < -1e-9 || plane > 1e-12) ? 1 : 0;
    }
    const auto h = refined.halfedge(f);
    const Point p = refined.point(refined.source(h)), q = refined.point(refined.target(h)), r = refined.point(refined.target(refined.next(h)));
    const auto m = CGAL::cross_product(q - p, r - p);
    EXPECT_GT(m * n, 0.) << "refined face " << f << " turned against its input face";
    covered[std::size_t(parent)] += std::sqrt(m.squared_length()) / twice_area;
  }
  EXPECT_EQ(outside, 0u) << "refined vertices off their input face";
  for (std::size_t f = 0; f < covered.size(); ++f) EXPECT_NEAR(covered[f], 1., 1e-9) << "input face " << f;
}

// make_triangle_mesh(), the checks of a file on arrays (the Python module's input): the same
// messages, and the vertex of each point with the isolated ones dropped
TEST(Input, ArraysAreCheckedAsAFileIs)
{
  using Point = CGAL::Epick::Point_3;
  const std::vector<Point> points = {Point(0, 0, 0), Point(9, 9, 9), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)};
  const std::vector<std::vector<std::size_t>> tetrahedron = {{0, 3, 2}, {0, 2, 4}, {0, 4, 3}, {2, 3, 4}};
  Mesh mesh;
  std::vector<std::size_t> vertex_index;
  const PP::Input_notices notices = PP::make_triangle_mesh(points, tetrahedron, mesh, PP::Input_repair_options(), "the arrays", &vertex_index);
  EXPECT_EQ(mesh.number_of_vertices(), 4u);
  EXPECT_EQ(mesh.number_of_faces(), 4u);
  EXPECT_EQ(notices.isolated_vertices_removed, 1u);
  ASSERT_EQ(vertex_index.size(), points.size());
  EXPECT_EQ(vertex_index[1], std::size_t(-1)); // the isolated point
  for (std::size_t p : {0u, 2u, 3u, 4u}) {
    ASSERT_LT(vertex_index[p], mesh.number_of_vertices());
    EXPECT_EQ(mesh.point(Mesh::Vertex_index(Mesh::size_type(vertex_index[p]))), points[p]) << "point " << p;
  }
  auto message = [&](std::vector<Point> p, std::vector<std::vector<std::size_t>> f) {
    Mesh m;
    try {
      PP::make_triangle_mesh(std::move(p), std::move(f), m, PP::Input_repair_options(), "the arrays");
    } catch (const PP::Input_error& e) {
      EXPECT_TRUE(m.is_empty());
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(points, {}), "the arrays contains no faces");
  EXPECT_EQ(message(points, {{0, 3, 7}}), "face 0 uses vertex index 7 out of range [0, 5)");
  std::vector<Point> nan_points = points;
  nan_points[4] = Point(0, std::nan(""), 1);
  EXPECT_EQ(message(nan_points, tetrahedron), "vertex 4 has a non-finite coordinate");
  EXPECT_EQ(message(points, {{0, 3, 2}, {0, 2, 4}, {0, 4, 3}, {2, 3, 4}, {0, 3, 4}}).rfind("non-manifold edge", 0), 0u);
  // a file's messages name the file the same way
  expect_input_error(write_temp("nofaces_named.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "nofaces_named.off' contains no faces");
}
