// The command-line tool: bad input ends with exit status 2, a one-line message and no output file;
// a good run writes the refined mesh and a report whose counts agree with each other.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/config.h>

#include "file_test_support.h"
#include "soup_test_inputs.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <sys/wait.h>

namespace {

struct Tool_run
{
  int status = -1;
  std::string err;
  std::string out;
};

// ctest runs the tests of this file in parallel processes: every path carries the test's name.
std::string temp_path(const std::string& name)
{
  return ::testing::TempDir() + "penner_tool_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() +
         "_" + name;
}

using penner_test_files::read_all;

bool exists(const std::string& path) { return std::ifstream(path).good(); }

Tool_run run_tool(const std::string& arguments)
{
  const std::string out = temp_path("stdout.txt"), err = temp_path("stderr.txt");
  const std::string command = std::string(CGAL_PENNER_TEST_TOOL) + " " + arguments + " >" + out + " 2>" + err;
  const int raw = std::system(command.c_str());
  Tool_run run;
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  run.out = read_all(out);
  run.err = read_all(err);
  return run;
}

std::string write_temp(const std::string& name, const std::string& content)
{
  const std::string path = temp_path(name);
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

void expect_bad_input(const std::string& input, const std::string& expected)
{
  const std::string output = temp_path("must_not_exist.obj"), report = temp_path("failed_report.json");
  std::remove(output.c_str());
  std::remove(report.c_str());
  const Tool_run run = run_tool("'" + input + "' -o '" + output + "' --report '" + report + "'");
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find(expected), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << "one line expected: " << run.err;
  EXPECT_FALSE(exists(output)) << "a failed run left an output file";
  // The report of a failed run is complete and says why.
  const std::string json = read_all(report);
  EXPECT_NE(json.find("\"status\": \"failed\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"error\""), std::string::npos) << json;
}

} // namespace

TEST(Tool, Help)
{
  const Tool_run run = run_tool("--help");
  EXPECT_EQ(run.status, 0);
  for (const char* option : {"--output", "--features", "--feature-angle", "--report", "--quiet", "--no-input-refinement"})
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
}

TEST(Tool, UsageErrors)
{
  EXPECT_EQ(run_tool("--no-such-option").status, 1);
  EXPECT_EQ(run_tool("--feature-angle abc").status, 1);
  EXPECT_EQ(run_tool("-o").status, 1);
}

TEST(Tool, BadInputsExitWithStatus2)
{
  expect_bad_input(temp_path("missing.off"), "cannot open");
  expect_bad_input(write_temp("empty.off", ""), "is empty");
  expect_bad_input(write_temp("truncated.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"), "truncated");
  expect_bad_input(write_temp("nan.off", "OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n"), "non-finite");
  expect_bad_input(write_temp("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n"), "out of range");
  expect_bad_input(write_temp("degenerate.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n"), "degenerate");
  expect_bad_input(write_temp("nm_edge.off",
                              "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n"),
                   "non-manifold edge");
  expect_bad_input(write_temp("nm_vertex.off",
                              "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n"),
                   "non-manifold vertex");
}

// --repair: the soups the reader rejects become maps, each change a notice and in the report; without
// the option the error names it (test_input.cpp checks the counts of the repair itself).
TEST(Tool, RepairedSoupsParameterize)
{
  const std::string tetra = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n", faces = "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
  const std::pair<const char*, std::string> soups[] = {
    {"bowtie.off", "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0.3 0.3 1\n-1 0 0\n0 -1 0\n-0.3 -0.3 -1\n"
                   "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 5 4\n3 0 4 6\n3 4 5 6\n3 0 6 5\n"},
    {"fin.off", "OFF\n5 5 0\n" + tetra + "0.5 -1 0.2\n" + faces + "3 0 1 4\n"},
    {"duplicate.off", "OFF\n4 5 0\n" + tetra + faces + "3 1 2 3\n"},
    {"flipped.off", "OFF\n4 4 0\n" + tetra + "3 0 1 2\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"}};
  for (const auto& soup : soups) {
    SCOPED_TRACE(soup.first);
    const std::string input = write_temp(soup.first, soup.second);
    const std::string output = temp_path(std::string(soup.first) + ".obj"), report = temp_path(std::string(soup.first) + ".json");
    const Tool_run run = run_tool("'" + input + "' --repair -o '" + output + "' --report '" + report + "'");
    EXPECT_EQ(run.status, 0) << run.err;
    EXPECT_NE(run.out.find("notice: "), std::string::npos) << run.out;
    EXPECT_TRUE(exists(output));
    EXPECT_NE(read_all(report).find("\"repair\""), std::string::npos);
    if (std::string(soup.first) != "flipped.off") { // the plain reader reorients by itself
      const Tool_run plain = run_tool("'" + input + "' -o '" + output + ".plain'");
      EXPECT_EQ(plain.status, 2);
      EXPECT_NE(plain.err.find("--repair"), std::string::npos) << plain.err;
    }
  }
  EXPECT_EQ(run_tool("--min-component-faces 3").status, 1); // needs --repair
}

// An unwelded soup (each face its own corners, off by round-off): --repair welds it to the closed cube
// and maps it, with the welded count in the notice and the report; --weld-tolerance needs --repair.
TEST(Tool, RepairWeldsAndMapsAnUnweldedSoup)
{
  const std::string input = write_temp("unwelded_cube.off", penner_test_soups::unwelded_cube_soup(1e-12));
  const std::string output = temp_path("unwelded_cube.obj"), report = temp_path("unwelded_cube.json");
  std::remove(output.c_str());
  const Tool_run run = run_tool("'" + input + "' --repair -o '" + output + "' --report '" + report + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("notice: repair: 28 points welded onto a point within"), std::string::npos) << run.out;
  EXPECT_TRUE(exists(output));
  const std::string json = read_all(report);
  EXPECT_NE(json.find("\"welded_points\": 28"), std::string::npos) << json;
  EXPECT_NE(json.find("\"vertices\": 8"), std::string::npos) << json;
  EXPECT_EQ(run_tool("'" + input + "' --weld-tolerance 1e-9 -o '" + output + ".x'").status, 1); // needs --repair
  EXPECT_EQ(run_tool("'" + input + "' --repair --weld-tolerance -1 -o '" + output + ".x'").status, 1);
}

// A small part beside a large one (a low-poly model's loose pieces): CGAL's sphere and a needle-like
// tetrahedron whose tip has an angle sum of a few degrees, so the field's target there is below the
// minimum of pi. The whole mesh maps; the report's field.components gives each part's decision (manual,
// section PennerComponentDecisions): the sphere's targets as they are, the needle's raised by quarter
// turns moved from its other vertices, and the tool prints the needle's line.
TEST(Tool, ASmallPartGetsItsOwnDecisionAndTheMeshMaps)
{
  std::istringstream sphere(read_all(CGAL::data_file_path("meshes/sphere.off")));
  std::string header;
  std::size_t vertices = 0, faces = 0, edges = 0;
  sphere >> header >> vertices >> faces >> edges;
  ASSERT_EQ(header, "OFF");
  std::ostringstream points, polygons;
  points.precision(17);
  for (std::size_t i = 0; i < vertices; ++i) {
    double x, y, z;
    sphere >> x >> y >> z;
    points << x << " " << y << " " << z << "\n";
  }
  for (std::size_t i = 0; i < faces; ++i) {
    std::size_t n, a, b, c;
    sphere >> n >> a >> b >> c;
    ASSERT_EQ(n, 3u);
    polygons << "3 " << a << " " << b << " " << c << "\n";
  }
  points << "3 0 0\n3.02 0 0\n3 0.02 0\n3.01 0.01 2\n"; // the needle, its tip at (3.01, 0.01, 2)
  const std::size_t o = vertices;
  for (const std::array<std::size_t, 3>& t : {std::array<std::size_t, 3>{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}})
    polygons << "3 " << o + t[0] << " " << o + t[1] << " " << o + t[2] << "\n";
  const std::string input =
    write_temp("sphere_and_needle.off", "OFF\n" + std::to_string(vertices + 4) + " " + std::to_string(faces + 4) + " 0\n" +
                                          points.str() + polygons.str());
  const std::string output = temp_path("sphere_and_needle.obj"), report = temp_path("sphere_and_needle.json");
  std::remove(output.c_str());
  const Tool_run run = run_tool("'" + input + "' -o '" + output + "' --report '" + report + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(exists(output));
  const nlohmann::json j = nlohmann::json::parse(read_all(report));
  EXPECT_EQ(j["layout"]["inverted"], 0);
  EXPECT_LE(j["layout"]["max_cone_error"].get<double>(), 1e-10);
  const nlohmann::json& parts = j["field"]["components"];
  ASSERT_EQ(parts.size(), 2u) << parts.dump();
  // the map comes from the run on the refined input (the needle's slivers keep the first above p99 10),
  // whose faces are the input's cut into pieces
  EXPECT_GE(parts[0]["faces"].get<long>(), long(faces));
  EXPECT_GE(parts[1]["faces"].get<long>(), 4);
  EXPECT_EQ(parts[0]["cones"].get<long>() + parts[1]["cones"].get<long>(), j["field"]["cones"].get<long>());
  EXPECT_EQ(parts[0]["below_minimum"], 0);
  EXPECT_EQ(parts[0]["decision"], "the field's targets as they are");
  EXPECT_GE(parts[1]["below_minimum"].get<long>(), 1) << parts[1].dump();
  EXPECT_EQ(parts[1]["raised"], parts[1]["below_minimum"]);
  EXPECT_EQ(parts[1]["unresolved"], 0);
  EXPECT_NE(parts[1]["decision"].get<std::string>().find("raised by quarter turns moved from neighbouring targets"), std::string::npos);
  EXPECT_NE(run.out.find("  component 1 ("), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("  component 0 ("), std::string::npos) << "the sphere needed no decision: " << run.out;
}

TEST(Tool, TimeLimitStopsTheRun)
{
  const std::string output = temp_path("timed_out.obj"), report = temp_path("timed_out.json");
  std::remove(output.c_str());
  const Tool_run run = run_tool("--time-limit 0.001 -q -o '" + output + "' --report '" + report + "'");
  EXPECT_EQ(run.status, 3) << run.err;
  EXPECT_NE(run.err.find("time limit of 0.001 s reached in stage"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("; to try: a larger --time-limit"), std::string::npos) << run.err;
  EXPECT_FALSE(exists(output));
  EXPECT_NE(read_all(report).find("\"timed_out\": true"), std::string::npos);
  EXPECT_EQ(run_tool("--time-limit -1").status, 1);
  EXPECT_EQ(run_tool("--time-limit abc").status, 1);
}

TEST(Tool, ReportsInputCounts)
{
  const std::string report = temp_path("joint.json");
  std::remove(report.c_str());
  const Tool_run run = run_tool("'" + CGAL::data_file_path("meshes/joint.off") + "' -q --report '" + report + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(run.out.empty()) << "-q must silence progress: " << run.out;
  const std::string json = read_all(report);
  EXPECT_NE(json.find("\"faces\": 446"), std::string::npos) << json;
  EXPECT_NE(json.find("\"genus\": [2]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"total\""), std::string::npos) << json;
}

namespace {

// Reads a top-level number member of a section of the report, e.g. ("quality", "symmetric_dirichlet_p99");
// -1 when it is missing.
double json_number(const std::string& json, const std::string& section, const std::string& key)
{
  const std::size_t start = json.find("\"" + section + "\": {");
  if (start == std::string::npos) return -1;
  const std::size_t end = json.find("\n  }", start); // the section's closing brace (2-space indent)
  const std::size_t at = json.find("\"" + key + "\": ", start);
  if (at == std::string::npos || at > end) return -1;
  return std::stod(json.substr(at + key.size() + 4));
}

long json_integer(const std::string& json, const std::string& section, const std::string& key)
{
  return std::lround(json_number(json, section, key));
}

struct Obj_counts
{
  std::size_t vertices = 0, faces = 0, hard = 0, soft = 0;
};

Obj_counts count_obj(const std::string& path)
{
  std::ifstream in(path);
  Obj_counts counts;
  std::string line;
  bool in_soft = false;
  while (std::getline(in, line)) {
    if (line == "# hard feature edges") in_soft = false;
    if (line.rfind("# soft feature edges", 0) == 0) in_soft = true;
    if (line.rfind("v ", 0) == 0) ++counts.vertices;
    if (line.rfind("f ", 0) == 0) ++counts.faces;
    if (line.rfind("l ", 0) == 0) ++(in_soft ? counts.soft : counts.hard);
  }
  return counts;
}

} // namespace

TEST(Tool, WritesTheFeatureAlignedMapWithFeatureLinesAndConsistentReport)
{
  // the cube here; fandisk, joint, part and blade in test_large_feature_maps
  const std::string output = temp_path("cube.obj"), report = temp_path("cube.json"), misaligned = temp_path("cube.txt");
  const Tool_run run = run_tool("'" + CGAL::data_file_path("meshes/cube.off") + "' -q -o '" + output + "' --report '" +
                                report + "' --misaligned '" + misaligned + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string json = read_all(report);
  const Obj_counts obj = count_obj(output);
  const long hard = json_integer(json, "features", "hard"), soft = json_integer(json, "features", "soft");
  EXPECT_EQ(hard + soft, 12);
  EXPECT_NE(json.find("\"status\": \"parameterized\""), std::string::npos) << json;
  EXPECT_EQ(json_integer(json, "layout", "hard_edges"), hard);
  EXPECT_EQ(json_integer(json, "layout", "soft_met"), soft) << "the cube's own metric aligns every edge";
  EXPECT_EQ(json_integer(json, "layout", "soft_misaligned"), 0);
  EXPECT_EQ(json_integer(json, "layout", "stitched_edges"), 12);
  EXPECT_EQ(json_integer(json, "layout", "inverted"), 0);
  EXPECT_GE(long(obj.hard), hard) << "every hard edge is one l line or more";
  EXPECT_GE(long(obj.soft), soft);
  EXPECT_EQ(long(obj.faces), json_integer(json, "layout", "faces"));
  EXPECT_EQ(json_integer(json, "solve", "length_constraints"), 12);
  // the cube unfolds isometrically: every face has the symmetric Dirichlet energy 4
  EXPECT_NEAR(json_number(json, "quality", "symmetric_dirichlet_max"), 4., 1e-9) << json;
  EXPECT_NEAR(json_number(json, "quality", "symmetric_dirichlet_p99"), 4., 1e-9);
  EXPECT_EQ(json_number(json, "quality", "conformal_above_2_share"), 0.);
  EXPECT_NEAR(json_number(json, "quality", "min_uv_angle_degrees"), json_number(json, "layout", "min_uv_angle") * 180 / CGAL_PI, 1e-9);
  std::ifstream list(misaligned);
  ASSERT_TRUE(list.good());
  std::string line;
  std::size_t listed = 0;
  while (std::getline(list, line)) listed += (!line.empty() && line[0] != '#') ? 1 : 0;
  EXPECT_EQ(listed, 0u) << "no soft edge of the cube is misaligned";
}

TEST(Tool, CubeTargets)
{
  const std::string report = temp_path("cube.json");
  ASSERT_EQ(run_tool("'" + CGAL::data_file_path("meshes/cube.off") + "' -q --report '" + report + "'").status, 0);
  const std::string json = read_all(report);
  EXPECT_EQ(json_integer(json, "features", "feature_edges"), 12);
  EXPECT_EQ(json_integer(json, "field", "cones"), 0) << "the cube's corners are sectors, not interior cones";
  EXPECT_EQ(json_integer(json, "field", "feature_sectors"), 24);
  EXPECT_NE(json.find("\"1pi/2\": 24"), std::string::npos) << json; // every sector is π/2
}

TEST(Tool, FeatureFileErrorsExitWithStatus2)
{
  const std::string mesh = CGAL::data_file_path("meshes/cube.off");
  const std::string bad = write_temp("features.txt", "0 1\n0 x\n");
  const std::string output = temp_path("never.obj");
  std::remove(output.c_str());
  const Tool_run run = run_tool("'" + mesh + "' --features '" + bad + "' -o '" + output + "'");
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("line 2"), std::string::npos) << run.err;
  EXPECT_FALSE(exists(output));
}

TEST(Tool, FieldFileRepeatsTheRun)
{
  const std::string mesh = CGAL::data_file_path("meshes/joint.off");
  const std::string field = temp_path("joint.field"), first = temp_path("first.json"), second = temp_path("second.json");
  ASSERT_EQ(run_tool("'" + mesh + "' -q --write-field '" + field + "' --report '" + first + "'").status, 0);
  ASSERT_EQ(run_tool("'" + mesh + "' -q --read-field '" + field + "' --report '" + second + "'").status, 0);
  auto field_section = [](const std::string& json) {
    const std::size_t start = json.find("\"field\"");
    return json.substr(start, json.find('}', json.find("\"sector_angles\"", start) + 1) - start);
  };
  EXPECT_EQ(field_section(read_all(first)), field_section(read_all(second)));
  // A field written for another mesh is refused.
  const Tool_run run = run_tool("'" + CGAL::data_file_path("meshes/part.off") + "' -q --read-field '" + field + "'");
  EXPECT_EQ(run.status, 2) << run.err;
}

TEST(Tool, ConesFileNeedsNoFeatures)
{
  EXPECT_EQ(run_tool("--cones cones.txt").status, 1);
  const std::string cones = write_temp("cones.txt", "1.5707963267948966\n");
  const Tool_run run = run_tool("'" + CGAL::data_file_path("meshes/tetrahedron.off") + "' --features none --cones '" + cones + "'");
  EXPECT_EQ(run.status, 2) << "4 vertices, 1 angle";
  EXPECT_NE(run.err.find("1 angles for 4 vertices"), std::string::npos) << run.err;
}

TEST(Tool, SolvesTheSeamlessMetricWithoutFeatures)
{
  for (const char* name : {"sphere", "eight", "mushroom"}) {
    const std::string report = temp_path(std::string(name) + ".json");
    const Tool_run run = run_tool("'" + CGAL::data_file_path(std::string("meshes/") + name + ".off") +
                                  "' --features none --report '" + report + "'");
    ASSERT_EQ(run.status, 0) << name << ": " << run.err;
    EXPECT_NE(run.out.find("newton 1:"), std::string::npos) << "progress is printed: " << run.out;
    const std::string json = read_all(report);
    EXPECT_NE(json.find("\"status\": \"parameterized\""), std::string::npos) << json;
    EXPECT_EQ(json_integer(json, "layout", "inverted"), 0) << json;
    EXPECT_EQ(json_integer(json, "layout", "degenerate"), 0) << json;
    const std::size_t at = json.find("\"max_error\": ", json.find("\"solve\""));
    ASSERT_NE(at, std::string::npos) << json;
    EXPECT_LE(std::stod(json.substr(at + 13)), 1e-10) << json;
    EXPECT_GE(json_integer(json, "solve", "newton_iterations"), 1) << json;
  }
}

namespace {

struct Uv_obj
{
  std::size_t vertices = 0;
  std::vector<std::array<double, 2>> uv;
  std::vector<std::array<std::size_t, 6>> faces; // v0 vt0 v1 vt1 v2 vt2, 1-based
  bool well_formed = true;
};

Uv_obj read_uv_obj(const std::string& path)
{
  std::ifstream in(path);
  Uv_obj obj;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") ++obj.vertices;
    else if (tag == "vt") {
      std::array<double, 2> t{};
      ls >> t[0] >> t[1];
      obj.uv.push_back(t);
    } else if (tag == "f") {
      std::array<std::size_t, 6> f{};
      for (int c = 0; c < 3; ++c) {
        std::string corner;
        ls >> corner;
        const std::size_t slash = corner.find('/');
        if (slash == std::string::npos) {
          obj.well_formed = false;
          break;
        }
        f[2 * c] = std::stoul(corner.substr(0, slash));
        f[2 * c + 1] = std::stoul(corner.substr(slash + 1));
      }
      obj.faces.push_back(f);
    }
  }
  return obj;
}

} // namespace

// The OBJ is read back on its own: every uv triangle is positively oriented by an exact predicate,
// the face map has one input face per output face, and the counts agree with the report.
TEST(Tool, WritesAPositiveUvMapAndItsFaceMap)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  for (const char* name : {"mushroom", "pipe"}) {
    const std::string output = temp_path(std::string(name) + ".obj"), report = temp_path(std::string(name) + ".json"),
                      face_map = temp_path(std::string(name) + ".faces");
    const Tool_run run = run_tool("'" + CGAL::data_file_path(std::string("meshes/") + name + ".off") +
                                  "' -q --features none -o '" + output + "' --face-map '" + face_map + "' --report '" +
                                  report + "'");
    ASSERT_EQ(run.status, 0) << name << ": " << run.err;
    const Uv_obj obj = read_uv_obj(output);
    ASSERT_TRUE(obj.well_formed) << name;
    const std::string json = read_all(report);
    EXPECT_EQ(long(obj.faces.size()), json_integer(json, "layout", "faces")) << name;
    EXPECT_EQ(long(obj.vertices), json_integer(json, "layout", "vertices")) << name;
    std::size_t positive = 0;
    for (const auto& f : obj.faces) {
      for (int c = 0; c < 3; ++c) {
        ASSERT_GE(f[2 * c], 1u);
        ASSERT_LE(f[2 * c], obj.vertices);
        ASSERT_GE(f[2 * c + 1], 1u);
        ASSERT_LE(f[2 * c + 1], obj.uv.size());
      }
      const auto& a = obj.uv[f[1] - 1];
      const auto& b = obj.uv[f[3] - 1];
      const auto& c = obj.uv[f[5] - 1];
      positive += CGAL::orientation(K::Point_2(a[0], a[1]), K::Point_2(b[0], b[1]), K::Point_2(c[0], c[1])) ==
                  CGAL::POSITIVE;
    }
    EXPECT_EQ(positive, obj.faces.size()) << name;
    std::ifstream faces(face_map);
    std::size_t lines = 0, input_face = 0;
    const long input_faces = json_integer(json, "input", "faces");
    while (faces >> input_face) {
      ++lines;
      EXPECT_LT(long(input_face), input_faces);
    }
    EXPECT_EQ(lines, obj.faces.size()) << name;
  }
}

// --precision high runs the MPFR layout and says so in the report.
TEST(Tool, HighPrecisionLayoutIsReported)
{
  const std::string report = temp_path("eight.json");
  const Tool_run run = run_tool("'" + CGAL::data_file_path("meshes/eight.off") + "' -q --features none --precision high --report '" +
                                report + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string json = read_all(report);
  EXPECT_NE(json.find("\"used_high_precision\": true"), std::string::npos) << json;
  EXPECT_EQ(json_integer(json, "layout", "inverted"), 0) << json;
  EXPECT_EQ(run_tool("'" + CGAL::data_file_path("meshes/eight.off") + "' --precision fast").status, 1);
}

TEST(Tool, FeatureLoopsAreTheLoopsBuiltAndTheFeatureAlignedMetricIsSolved)
{
  // joint: 10 regions without handles, 6 loops between boundary loops (counted on the double cover of
  // the feature-cut mesh); elephant-with-holes: faces with two boundary edges are refined away, so the
  // signature is valid, and its 104 boundary loops in one region of genus 3 give 6 + 103 loops.
  const struct { const char* name; long loops, component_loops; } cases[] = {{"joint", 0, 6},
                                                                            {"elephant-with-holes", 6, 103}};
  for (const auto& c : cases) {
    const std::string report = temp_path(std::string(c.name) + "-loops.json");
    const Tool_run run = run_tool("'" + CGAL::data_file_path(std::string("meshes/") + c.name + ".off") +
                                  "' --report '" + report + "'");
    ASSERT_EQ(run.status, 0) << c.name << ": " << run.err;
    EXPECT_NE(run.out.find("solve: metric found (path "), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("  warm start 1: max error "), std::string::npos) << run.out;
    const std::string json = read_all(report);
    EXPECT_EQ(json_integer(json, "field", "loops"), c.loops) << json;
    EXPECT_EQ(json_integer(json, "field", "component_loops"), c.component_loops) << json;
    const std::size_t at = json.find("\"loop_rounding_error\": ", json.find("\"field\""));
    ASSERT_NE(at, std::string::npos) << json;
    EXPECT_LE(std::stod(json.substr(at + 23)), 1e-12) << json;
    EXPECT_NE(json.find("\"loop_targets\": {"), std::string::npos) << json;
    EXPECT_NE(json.find("\"status\": \"parameterized\""), std::string::npos) << json;
  }
}

// The report read back with nlohmann-json: valid JSON, the sections in their order, the numbers of a
// run where they belong.
TEST(Tool, ReportParsesAsJson)
{
  const std::string report = temp_path("joint.json"), output = temp_path("joint.obj");
  const Tool_run run = run_tool("'" + CGAL::data_file_path("meshes/joint.off") + "' -q -o '" + output + "' --report '" + report + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_all(report));
  std::vector<std::string> sections;
  for (auto it = j.begin(); it != j.end(); ++it) sections.push_back(it.key());
  EXPECT_EQ(sections, (std::vector<std::string>{"input_file", "input", "features", "field", "solve", "layout", "quality",
                                                "optimization", "refinement", "status", "timings", "peak_memory_mb"}));
  EXPECT_EQ(j["input"]["faces"].get<int>(), 446);
  EXPECT_EQ(j["input"]["genus"], nlohmann::ordered_json::array({2}));
  EXPECT_EQ(j["status"].get<std::string>(), "parameterized");
  EXPECT_EQ(j["layout"]["inverted"].get<int>(), 0);
  EXPECT_LE(j["layout"]["max_seam_error"].get<double>(), 1e-10);
  EXPECT_GE(j["quality"]["symmetric_dirichlet_p99"].get<double>(), 4.);
  EXPECT_GT(j["timings"]["total"].get<double>(), 0.);
  EXPECT_GE(j["timings"]["total"].get<double>(), j["timings"]["solve"].get<double>());
  // the running peak at the end of each stage, in the order the stages ran: it never falls, and the
  // total is the largest
  const nlohmann::ordered_json& memory = j["peak_memory_mb"];
  std::vector<std::string> stages;
  double last = 0.;
  for (auto it = memory.begin(); it != memory.end(); ++it) {
    stages.push_back(it.key());
    EXPECT_GE(it.value().get<double>(), last) << it.key();
    last = it.value().get<double>();
  }
  EXPECT_EQ(stages, (std::vector<std::string>{"input", "features", "field", "solve", "layout", "stitching", "simplification",
                                              "validation", "optimization", "total"}));
  EXPECT_GT(memory["input"].get<double>(), 1.);
  EXPECT_LT(memory["total"].get<double>(), 4096.);
}

// The post-optimization is on by default and reported; --no-optimize writes the layout's map.
TEST(Tool, OptimizationIsReportedAndNoOptimizeSkipsIt)
{
  const std::string input = "'" + CGAL::data_file_path("meshes/eight.off") + "'";
  const std::string report = temp_path("eight.json"), plain = temp_path("eight_plain.json");
  const Tool_run run = run_tool(input + " -o '" + temp_path("eight.obj") + "' --report '" + report + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("optimization: "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("quality before optimization: "), std::string::npos) << run.out;
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_all(report));
  ASSERT_TRUE(j.contains("optimization"));
  EXPECT_TRUE(j["optimization"]["kept"].get<bool>());
  const int steps = j["optimization"]["iterations_first_norm"].get<int>() + j["optimization"]["iterations_fallback_norm"].get<int>();
  EXPECT_GT(steps, 0);
  EXPECT_LE(steps, 12); // the pipeline's budget
  EXPECT_LE(j["optimization"]["max_constraint_residual_after"].get<double>(), 1e-10);
  EXPECT_LT(j["optimization"]["energy_end"].get<double>(), j["optimization"]["energy_start_final_norm"].get<double>());
  EXPECT_LT(j["quality"]["symmetric_dirichlet_p99"].get<double>(),
            j["quality"]["before_optimization"]["symmetric_dirichlet_p99"].get<double>());
  EXPECT_LE(j["quality"]["symmetric_dirichlet_p99"].get<double>(), 10.);
  EXPECT_LE(j["layout"]["max_seam_error"].get<double>(), 1e-10);
  EXPECT_LE(j["layout"]["max_cone_error"].get<double>(), 1e-10);
  EXPECT_EQ(j["layout"]["inverted"].get<int>() + j["layout"]["degenerate"].get<int>(), 0);
  EXPECT_GT(j["timings"]["optimization"].get<double>(), 0.);
  // below p99 10 after the optimization: no refinement
  ASSERT_TRUE(j.contains("refinement"));
  EXPECT_EQ(j["refinement"]["rounds"].get<int>(), 0);
  EXPECT_EQ(j["refinement"]["faces_after"].get<int>(), j["refinement"]["faces_before"].get<int>());
  // --optimization-steps sets the budget
  const Tool_run few = run_tool(input + " -q --optimization-steps 2 -o '" + temp_path("eight2.obj") + "' --report '" + report + "'");
  ASSERT_EQ(few.status, 0) << few.err;
  EXPECT_EQ(nlohmann::ordered_json::parse(read_all(report))["optimization"]["iterations_first_norm"].get<int>(), 2);
  // --no-optimize: the first map, with no optimization section
  const Tool_run none = run_tool(input + " -q --no-optimize -o '" + temp_path("eight_plain.obj") + "' --report '" + plain + "'");
  ASSERT_EQ(none.status, 0) << none.err;
  const nlohmann::ordered_json p = nlohmann::ordered_json::parse(read_all(plain));
  EXPECT_FALSE(p.contains("optimization"));
  EXPECT_FALSE(p["quality"].contains("before_optimization"));
  EXPECT_EQ(p["quality"]["symmetric_dirichlet_p99"].get<double>(),
            j["quality"]["before_optimization"]["symmetric_dirichlet_p99"].get<double>());
}

// CGAL's part stays above p99 10 after the optimization: the refinement rounds split its worst faces,
// the output has the refined faces, and --refinement-rounds 0 turns them off.
TEST(Tool, RefinementRoundsAreReportedAndCanBeTurnedOff)
{
  const std::string input = "'" + CGAL::data_file_path("meshes/part.off") + "'";
  const std::string report = temp_path("part.json"), plain = temp_path("part_plain.json"), obj = temp_path("part.obj");
  const Tool_run run = run_tool(input + " -o '" + obj + "' --report '" + report + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("refinement: "), std::string::npos) << run.out;
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_all(report));
  const int rounds = j["refinement"]["rounds"].get<int>();
  EXPECT_GE(rounds, 1);
  ASSERT_EQ(j["refinement"]["p99"].size(), std::size_t(rounds) + 1);
  EXPECT_GT(j["refinement"]["p99"][0].get<double>(), 10.);
  EXPECT_LT(j["refinement"]["p99"][std::size_t(rounds)].get<double>(), j["refinement"]["p99"][0].get<double>());
  EXPECT_DOUBLE_EQ(j["quality"]["symmetric_dirichlet_p99"].get<double>(), j["refinement"]["p99"][std::size_t(rounds)].get<double>());
  EXPECT_GT(j["refinement"]["faces_after"].get<int>(), j["refinement"]["faces_before"].get<int>());
  EXPECT_GT(j["refinement"]["newton_steps"].get<int>(), 0);
  EXPECT_EQ(j["layout"]["inverted"].get<int>() + j["layout"]["degenerate"].get<int>(), 0);
  EXPECT_LE(j["layout"]["max_seam_error"].get<double>(), 1e-10);
  EXPECT_LE(j["layout"]["max_cone_error"].get<double>(), 1e-10);
  // the OBJ holds the refined faces
  std::istringstream lines(read_all(obj));
  std::string line;
  int faces = 0;
  while (std::getline(lines, line)) faces += line.rfind("f ", 0) == 0;
  EXPECT_EQ(faces, j["refinement"]["faces_after"].get<int>());
  EXPECT_FALSE(j.contains("input_refinement")) << "the rounds bring part below 10";
  const Tool_run none = run_tool(input + " -q --refinement-rounds 0 --no-input-refinement -o '" + temp_path("part_plain.obj") +
                                 "' --report '" + plain + "'");
  ASSERT_EQ(none.status, 0) << none.err;
  const nlohmann::ordered_json p = nlohmann::ordered_json::parse(read_all(plain));
  EXPECT_EQ(p["refinement"]["rounds"].get<int>(), 0);
  EXPECT_FALSE(p.contains("input_refinement"));
  EXPECT_DOUBLE_EQ(p["quality"]["symmetric_dirichlet_p99"].get<double>(), j["refinement"]["p99"][0].get<double>());

  // Without rounds, the map of part's own faces stays above 10, so the run on the input with its
  // faces refined follows, and its map is kept: valid, better, with the input's faces in the face map
  const std::string refined_report = temp_path("part_input_refined.json"), face_map = temp_path("part_input_refined.faces");
  const Tool_run again = run_tool(input + " -q --refinement-rounds 0 -o '" + temp_path("part_input_refined.obj") + "' --report '" +
                                  refined_report + "' --face-map '" + face_map + "'");
  ASSERT_EQ(again.status, 0) << again.err;
  const nlohmann::ordered_json q = nlohmann::ordered_json::parse(read_all(refined_report));
  ASSERT_TRUE(q.contains("input_refinement"));
  const auto& i = q["input_refinement"];
  EXPECT_TRUE(i["kept"].get<bool>());
  EXPECT_DOUBLE_EQ(i["p99_before"].get<double>(), p["quality"]["symmetric_dirichlet_p99"].get<double>());
  EXPECT_DOUBLE_EQ(i["p99_after"].get<double>(), q["quality"]["symmetric_dirichlet_p99"].get<double>());
  EXPECT_LT(i["p99_after"].get<double>(), i["p99_before"].get<double>());
  EXPECT_EQ(i["faces_before"].get<int>(), 346);
  EXPECT_GT(i["faces_after"].get<int>(), 346);
  EXPECT_EQ(q["layout"]["inverted"].get<int>() + q["layout"]["degenerate"].get<int>(), 0);
  EXPECT_LE(q["layout"]["max_seam_error"].get<double>(), 1e-10);
  EXPECT_LE(q["layout"]["max_cone_error"].get<double>(), 1e-10);
  std::istringstream face_lines(read_all(face_map));
  std::size_t listed = 0, outside = 0;
  for (long f; face_lines >> f; ++listed) outside += (f < 0 || f >= 346) ? 1 : 0;
  EXPECT_EQ(outside, 0u) << "face map entries that are not faces of the input";
  EXPECT_EQ(listed, q["layout"]["faces"].get<std::size_t>());
}

// --remesh remeshes the input with its sharp edges kept, and says what it did.
TEST(Tool, RemeshKeepsTheFeaturesAndIsReported)
{
  const std::string input = "'" + CGAL::data_file_path("meshes/cube.off") + "'";
  const std::string report = temp_path("cube.json");
  const Tool_run run = run_tool(input + " -q --remesh 0.25 -o '" + temp_path("cube.obj") + "' --report '" + report + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_all(report));
  ASSERT_TRUE(j["input"].contains("remesh"));
  const auto& r = j["input"]["remesh"];
  EXPECT_EQ(r["faces_before"].get<int>(), 12);
  EXPECT_GT(r["faces_after"].get<int>(), 12);
  EXPECT_EQ(j["input"]["faces"].get<int>(), r["faces_after"].get<int>());
  EXPECT_EQ(r["protected_edges"].get<int>(), 12); // the cube's sharp edges
  EXPECT_EQ(r["fixed_vertices"].get<int>(), 8);    // and its corners
  EXPECT_DOUBLE_EQ(r["target_edge_length"].get<double>(), 0.25);
  EXPECT_GT(r["min_angle_degrees_after"].get<double>(), 15.);
  // the cube's 12 edges, split, are still its features, all aligned
  EXPECT_GT(j["layout"]["feature_edges"].get<int>(), 12);
  EXPECT_LE(j["layout"]["hard_max_error"].get<double>(), 1e-10);
  EXPECT_EQ(j["layout"]["soft_misaligned"].get<int>(), 0);
  // a usage error with options that name the input's vertices
  EXPECT_EQ(run_tool(input + " --remesh --features none --cones '" + temp_path("c.txt") + "'").status, 1);
  EXPECT_EQ(run_tool(input + " --remesh -1").status, 1);
}

// Without -o the map goes to <input stem>_uv.obj in the current folder, and the tool says so.
TEST(Tool, DefaultOutputIsTheInputStemInTheCurrentFolder)
{
  const std::string folder = temp_path("cwd");
  std::system(("mkdir -p '" + folder + "'").c_str());
  const std::string expected = folder + "/joint_uv.obj";
  std::remove(expected.c_str());
  const std::string out = temp_path("stdout.txt"), err = temp_path("stderr.txt");
  const int raw = std::system(("cd '" + folder + "' && " + std::string(CGAL_PENNER_TEST_TOOL) + " '" +
                               CGAL::data_file_path("meshes/joint.off") + "' >'" + out + "' 2>'" + err + "'").c_str());
  ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << read_all(err);
  EXPECT_TRUE(exists(expected));
  EXPECT_NE(read_all(out).find("written to joint_uv.obj (the default name"), std::string::npos) << read_all(out);
}

#ifdef CGAL_PENNER_HAS_LEMON
// --integer-grid writes the integer-grid map: on the cube (side 2) with quads of size 1, 4 per face;
// the OBJ is read back here, and its report has one section per stage (manual: PennerIntegerGridMap)
TEST(Tool, IntegerGridWritesTheIntegerGridMap)
{
  const std::string report = temp_path("cube.json"), output = temp_path("cube_igm.obj");
  const Tool_run run = run_tool("'" + CGAL::data_file_path("meshes/cube.off") + "' --integer-grid --quad-size 1 -o '" + output +
                                "' --report '" + report + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("integer-grid map: success"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("notice"), std::string::npos) << run.out; // unit squares: p99 4
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_all(report));
  for (const char* section : {"sanitization", "tmesh", "quantization", "integer_grid_map"})
    EXPECT_TRUE(j.contains(section)) << section;
  EXPECT_EQ(j["tmesh"]["patches"].get<int>(), 6);
  EXPECT_EQ(j["quantization"]["quads"].get<int>(), 24);
  EXPECT_TRUE(j["integer_grid_map"]["valid"].get<bool>());
  EXPECT_EQ(j["integer_grid_map"]["cones"].get<int>(), 8);
  std::istringstream obj(read_all(output));
  std::vector<std::array<double, 2>> vt;
  std::string line;
  double area = 0.;
  std::size_t faces = 0, not_positive = 0, integer_points = 0;
  while (std::getline(obj, line)) {
    std::istringstream in(line);
    std::string tag;
    in >> tag;
    if (tag == "vt") {
      std::array<double, 2> p{};
      in >> p[0] >> p[1];
      vt.push_back(p);
      integer_points += std::floor(p[0]) == p[0] && std::floor(p[1]) == p[1];
    } else if (tag == "f") {
      std::array<CGAL::Epick::Point_2, 3> q;
      std::string corner;
      for (auto& point : q) {
        in >> corner;
        const std::size_t t = std::stoul(corner.substr(corner.find('/') + 1)) - 1;
        ASSERT_LT(t, vt.size());
        point = CGAL::Epick::Point_2(vt[t][0], vt[t][1]);
      }
      ++faces;
      not_positive += CGAL::orientation(q[0], q[1], q[2]) != CGAL::POSITIVE;
      area += CGAL::area(q[0], q[1], q[2]);
    }
  }
  EXPECT_GT(faces, 0u);
  EXPECT_EQ(not_positive, 0u);
  EXPECT_NEAR(area, 24., 1e-9);
  EXPECT_GE(integer_points, 8u); // at least one uv point per cube corner
}

// A grid too coarse for the features says so: CGAL's pinion at the default quad size rounds most of
// its arcs up, its integer-grid p99 is above the quality target, and the notice names the count
// and half the quad size; at that size fewer arcs are rounded up and the p99 meets the target
TEST(Tool, CoarseIntegerGridSuggestsASmallerQuadSize)
{
  const std::string input = "'" + CGAL::data_file_path("meshes/pinion.off") + "'";
  const std::string report = temp_path("pinion.json"), finer = temp_path("pinion_half.json");
  const Tool_run run = run_tool(input + " --integer-grid -o '" + temp_path("pinion_igm.obj") + "' --report '" + report + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_all(report));
  const double p99 = j["integer_grid_map"]["symmetric_dirichlet_p99"].get<double>();
  const double quad_size = j["quantization"]["quad_size"].get<double>();
  const long below_half = j["quantization"]["arcs_below_half"].get<long>(), arcs = j["tmesh"]["arcs"].get<long>();
  ASSERT_GT(p99, 10.);
  EXPECT_GT(2 * below_half, arcs);
  const std::size_t notice = run.out.find("notice: the 99th percentile is above 10: " + std::to_string(below_half) + " of the " +
                                          std::to_string(arcs) + " T-mesh arcs");
  ASSERT_NE(notice, std::string::npos) << run.out;
  std::ostringstream half;
  half << quad_size / 2;
  EXPECT_NE(run.out.find("--quad-size (half: " + half.str() + ")", notice), std::string::npos) << run.out;

  const Tool_run again = run_tool(input + " -q --integer-grid --quad-size " + half.str() + " -o '" + temp_path("pinion_half.obj") +
                                  "' --report '" + finer + "'");
  ASSERT_EQ(again.status, 0) << again.err;
  const nlohmann::ordered_json k = nlohmann::ordered_json::parse(read_all(finer));
  EXPECT_LT(k["quantization"]["arcs_below_half"].get<long>(), below_half);
  // the suggestion meets the quality target there (pinion: 12.7 -> 7.5)
  EXPECT_LT(k["integer_grid_map"]["symmetric_dirichlet_p99"].get<double>(), 10.) << "p99 " << p99 << " at quad size " << quad_size;
}

// --quads writes the quad mesh: on the cube (side 2) with quads of size 1, 24 unit squares whose
// corners have integer-grid vt, 24 feature segments (the 12 edges, 2 quad edges each), the report's
// `quads` section valid (manual: PennerQuadMesh)
TEST(Tool, QuadsWritesTheQuadMesh)
{
  const std::string report = temp_path("cube_quads.json"), output = temp_path("cube_quads.obj"),
                    face_map = temp_path("cube_quads_faces.txt");
  const Tool_run run = run_tool("'" + CGAL::data_file_path("meshes/cube.off") + "' --quads --quad-size 1 -o '" + output +
                                "' --report '" + report + "' --face-map '" + face_map + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("quad mesh: valid"), std::string::npos) << run.out;
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_all(report));
  ASSERT_TRUE(j.contains("quads"));
  EXPECT_TRUE(j["quads"]["valid"].get<bool>());
  EXPECT_EQ(j["quads"]["quads"].get<int>(), 24);
  EXPECT_EQ(j["quads"]["irregular_by_valence"]["3"].get<int>(), 8);
  std::istringstream obj(read_all(output));
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<double, 2>> vt;
  std::string line;
  std::size_t faces = 0, lines = 0, off_grid = 0, not_unit = 0;
  while (std::getline(obj, line)) {
    std::istringstream in(line);
    std::string tag;
    in >> tag;
    if (tag == "v") {
      std::array<double, 3> p{};
      in >> p[0] >> p[1] >> p[2];
      v.push_back(p);
    } else if (tag == "vt") {
      std::array<double, 2> p{};
      in >> p[0] >> p[1];
      vt.push_back(p);
      off_grid += std::floor(p[0]) != p[0] || std::floor(p[1]) != p[1];
    } else if (tag == "f") {
      std::vector<std::size_t> corners;
      std::string corner;
      while (in >> corner) corners.push_back(std::stoul(corner.substr(0, corner.find('/'))) - 1);
      ASSERT_EQ(corners.size(), 4u) << line;
      for (std::size_t k = 0; k < 4; ++k) {
        const auto &a = v.at(corners[k]), &b = v.at(corners[(k + 1) % 4]);
        const double length = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
        not_unit += std::abs(length - 1.) > 1e-9;
      }
      ++faces;
    } else if (tag == "l") {
      ++lines;
    }
  }
  EXPECT_EQ(faces, 24u);
  EXPECT_EQ(v.size(), 26u); // V - E + F = 2 with E = 48
  EXPECT_EQ(lines, 24u);
  EXPECT_EQ(off_grid, 0u);
  EXPECT_EQ(not_unit, 0u);
  // the face map: one input triangle per quad, in the plane of the quad (the cube's faces are planes
  // x, y or z = +-1), read from the input OFF here
  std::istringstream off(read_all(CGAL::data_file_path("meshes/cube.off")));
  std::string header;
  std::size_t nv = 0, nf = 0, ne = 0;
  off >> header >> nv >> nf >> ne;
  std::vector<std::array<double, 3>> cube(nv);
  for (auto& p : cube) off >> p[0] >> p[1] >> p[2];
  std::vector<std::array<std::size_t, 3>> triangles(nf);
  for (auto& t : triangles) {
    std::size_t n = 0;
    off >> n >> t[0] >> t[1] >> t[2];
  }
  std::istringstream map(read_all(face_map));
  std::vector<std::size_t> quad_face;
  for (std::size_t f; map >> f;) quad_face.push_back(f);
  ASSERT_EQ(quad_face.size(), 24u);
  std::istringstream again(read_all(output));
  std::size_t quad = 0, off_plane = 0;
  while (std::getline(again, line)) {
    std::istringstream in(line);
    std::string tag;
    in >> tag;
    if (tag != "f") continue;
    std::array<double, 3> centroid{};
    std::string corner;
    while (in >> corner)
      for (int c = 0; c < 3; ++c) centroid[std::size_t(c)] += v.at(std::stoul(corner.substr(0, corner.find('/'))) - 1)[std::size_t(c)] / 4;
    ASSERT_LT(quad_face[quad], triangles.size());
    const auto& t = triangles[quad_face[quad++]];
    bool in_plane = false;
    for (int c = 0; c < 3; ++c) {
      const double x = cube[t[0]][std::size_t(c)];
      in_plane = in_plane || (cube[t[1]][std::size_t(c)] == x && cube[t[2]][std::size_t(c)] == x && std::abs(centroid[std::size_t(c)] - x) < 1e-9);
    }
    off_plane += !in_plane;
  }
  EXPECT_EQ(quad, 24u);
  EXPECT_EQ(off_plane, 0u);
}
#endif
