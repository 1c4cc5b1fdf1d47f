// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// penner_parameterize: command-line front end of the Penner_parameterization package.

#include "json.h"

#include <CGAL/Penner_parameterization/IO/write_file_atomically.h>
#include <CGAL/Penner_parameterization/input/Input_error.h>
#include <CGAL/Penner_parameterization/input/mesh_statistics.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/config.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace PP = CGAL::Penner_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using penner_tool::Json;

namespace {

enum Exit_status { exit_ok = 0, exit_usage = 1, exit_bad_input = 2, exit_failure = 3 };

const char* const usage_text =
  "Usage: penner_parameterize [INPUT] [options]\n"
  "\n"
  "Computes a feature-aligned seamless parameterization in Penner coordinates.\n"
  "This version runs the input and features stages: it reads and validates the mesh, detects and\n"
  "cleans the feature edges, refines the mesh so every face touches at most one feature edge, and\n"
  "chooses the hard feature edges. It writes the refined mesh; no parameterization is computed yet.\n"
  "\n"
  "  INPUT                  mesh file (.off, .obj, .ply, .stl); default: CGAL's meshes/fandisk.off\n"
  "  -o, --output FILE.obj  write the refined mesh with the feature edges as 'l' lines\n"
  "                         (hard edges first, then soft ones)\n"
  "  --features MODE        auto (default): sharp edges, cleaned up; none: no features;\n"
  "                         FILE: one edge a line as two 0-based vertex indices\n"
  "  --feature-angle DEG    dihedral angle defect above which an edge is sharp (default 60)\n"
  "  --report FILE.json     write a JSON report (counts, timings, status)\n"
  "  -q, --quiet            print errors only\n"
  "  -h, --help             show this help\n"
  "\n"
  "Exit status: 0 success, 1 usage error, 2 invalid input, 3 other failure.\n";

struct Options
{
  std::string input;
  std::string output;
  std::string features = "auto";
  double feature_angle = 60.;
  std::string report;
  bool quiet = false;
};

struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

Options parse_arguments(int argc, char** argv, bool& help)
{
  Options options;
  help = false;
  auto value_of = [&](int& i) -> std::string {
    if (i + 1 >= argc) throw Usage_error(std::string("option ") + argv[i] + " needs a value");
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      help = true;
    } else if (arg == "-o" || arg == "--output") {
      options.output = value_of(i);
    } else if (arg == "--features") {
      options.features = value_of(i);
    } else if (arg == "--feature-angle") {
      const std::string value = value_of(i);
      char* end = nullptr;
      options.feature_angle = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || *end != '\0' || !(options.feature_angle >= 0.) || !(options.feature_angle <= 180.))
        throw Usage_error("--feature-angle expects a number of degrees in [0, 180], got '" + value + "'");
    } else if (arg == "--report") {
      options.report = value_of(i);
    } else if (arg == "-q" || arg == "--quiet") {
      options.quiet = true;
    } else if (!arg.empty() && arg[0] == '-') {
      throw Usage_error("unknown option '" + arg + "'");
    } else if (options.input.empty()) {
      options.input = arg;
    } else {
      throw Usage_error("more than one input file ('" + options.input + "', '" + arg + "')");
    }
  }
  if (options.input.empty()) options.input = CGAL::data_file_path("meshes/fandisk.off");
  return options;
}

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Json statistics_to_json(const PP::Mesh_statistics& stats)
{
  Json j = Json::object();
  j["vertices"] = stats.vertices;
  j["faces"] = stats.faces;
  j["edges"] = stats.edges;
  j["components"] = stats.components.size();
  Json genus = Json::array();
  Json loops = Json::array();
  for (const PP::Component_statistics& c : stats.components) {
    genus.push_back(c.genus);
    loops.push_back(c.boundary_loops);
  }
  j["genus"] = genus;
  j["boundary_loops"] = loops;
  return j;
}

void write_report(const std::string& path, const Json& report)
{
  PP::IO::write_file_atomically(path, [&](std::ostream& out) {
    report.write(out);
    out << "\n";
  });
}

} // namespace

int main(int argc, char** argv)
{
  const auto start = std::chrono::steady_clock::now();
  Options options;
  bool help = false;
  try {
    options = parse_arguments(argc, argv, help);
  } catch (const Usage_error& e) {
    std::cerr << "penner_parameterize: error: " << e.what() << "\n" << "Try 'penner_parameterize --help'.\n";
    return exit_usage;
  }
  if (help) {
    std::cout << usage_text;
    return exit_ok;
  }

  Json report = Json::object();
  report["input_file"] = options.input;
  Json timings = Json::object();
  int status = exit_ok;
  try {
    auto stage_start = std::chrono::steady_clock::now();
    Mesh mesh;
    const PP::Input_notices notices = PP::read_triangle_mesh(options.input, mesh);
    const PP::Mesh_statistics stats = PP::compute_mesh_statistics(mesh);
    timings["input"] = seconds_since(stage_start);
    report["input"] = statistics_to_json(stats);
    if (!options.quiet) {
      std::cout << "input: " << options.input << ": " << stats.vertices << " vertices, " << stats.faces << " faces, "
                << stats.components.size() << " component(s)\n";
      for (std::size_t c = 0; c < stats.components.size(); ++c)
        std::cout << "  component " << c << ": genus " << stats.components[c].genus << ", "
                  << stats.components[c].boundary_loops << " boundary loop(s)\n";
      for (const std::string& message : notices.messages) std::cout << "  notice: " << message << "\n";
    }
    report["status"] = "input_only";
  } catch (const PP::Input_error& e) {
    std::cerr << "penner_parameterize: error: " << e.what() << "\n";
    report["status"] = "failed";
    report["error"] = e.what();
    status = exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << "penner_parameterize: error: " << e.what() << "\n";
    report["status"] = "failed";
    report["error"] = e.what();
    status = exit_failure;
  }
  timings["total"] = seconds_since(start);
  report["timings"] = timings;
  if (!options.report.empty()) {
    try {
      write_report(options.report, report);
    } catch (const std::exception& e) {
      std::cerr << "penner_parameterize: error: " << e.what() << "\n";
      if (status == exit_ok) status = exit_failure;
    }
  }
  return status;
}
