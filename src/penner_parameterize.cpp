// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// penner_parameterize: command-line front end of the Penner_parameterization package.

#include <CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h>
#include <CGAL/Penner_parameterization/IO/write_file_atomically.h>
#include <CGAL/Penner_parameterization/IO/write_parameterized_obj.h>
#include <CGAL/Penner_parameterization/IO/write_report_json.h>
#include <CGAL/Penner_parameterization/field/cross_field_file.h>
#include <CGAL/Penner_parameterization/field/prescribed_cones.h>
#include <CGAL/Penner_parameterization/input/Input_error.h>
#include <CGAL/Penner_parameterization/input/mesh_statistics.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>
#include <CGAL/Penner_parameterization/input/remesh_input.h>
#ifdef CGAL_PENNER_HAS_LEMON
#include <CGAL/Penner_parameterization/quads/compute_integer_grid_map.h>
#include <CGAL/Penner_parameterization/IO/write_quad_report_json.h>
#include <CGAL/Penner_parameterization/quads/compute_quad_mesh.h>
#endif
#include <CGAL/Penner_parameterization/validation/measure_distortion.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/config.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#endif

namespace PP = CGAL::Penner_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Json = PP::IO::Report_json;

namespace {

enum Exit_status { exit_ok = 0, exit_usage = 1, exit_bad_input = 2, exit_failure = 3, exit_above_tolerance = 4 };

const char* const description =
  "Computes a feature-aligned seamless parameterization in Penner coordinates.\n"
  "It reads and validates the mesh, detects and cleans the feature edges, refines the mesh so every\n"
  "face touches at most one feature or boundary edge, chooses the hard feature edges, computes a\n"
  "feature-aligned cross field, reads the target cone and sector angles from it and builds the\n"
  "holonomy loops and their targets (on the double cover of the mesh cut along its features). When\n"
  "the mesh has no feature edges (or with --features none) it solves for the seamless metric in\n"
  "Penner coordinates, overlays it with the input mesh, lays it out in the plane and checks the map\n"
  "with exact predicates. With features it solves for the feature-aligned metric on that double\n"
  "cover (paper Algorithm 1 with its fallbacks), lays out one chart per region between features,\n"
  "rotates each so its hard features are axis-aligned and stitches the charts across the features.\n";

const char* const exit_status_text =
  "Exit status: 0 success, 1 usage error, 2 invalid input, 3 other failure (nothing written),\n"
  "4 map written, above tolerance: every uv triangle is positive (exact predicates) but a seam,\n"
  "cone or hard-feature error exceeds 1e-10; the report and the message give the errors.";

struct Options
{
  std::string input;
  std::string output;
  std::string features = "auto";
  double feature_angle = 60.;
  std::string report;
  std::string cones;
  std::string write_field;
  std::string read_field;
  std::string face_map;
  std::string misaligned;
  PP::Layout_options::Precision precision = PP::Layout_options::Precision::automatic;
  bool simplify = true;
  bool optimize = true;
  double optimization_share = 0.; // of the run's time before the optimization; 0: no time limit
  int optimization_iterations = -1; // Newton steps of the post-optimization; -1: the pipeline's default, 0: no cap
  int refinement_rounds = -1;       // refinement rounds after the optimization; -1: the pipeline's default
  bool input_refinement = true;     // the run on the refined input where the map stays distorted
  bool remesh = false;
  double remesh_length = 0.; // 0: remesh_input()'s default, about as many faces as the input
  bool quiet = false;
  double time_limit = 0.; // seconds, 0: none
  PP::Input_repair_options repair;
  bool output_by_default = false; // no -o: <input stem>_uv.obj in the current folder
  bool integer_grid = false;      // write the integer-grid map instead of the seamless map
  bool quads = false;             // go on to the quad mesh and write that
  double quad_size = 0.;          // its quad edge length; 0: about half as many quads as input faces
};

struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// The command line, with CLI11: every option once, its help text and its check together. A value
// check returns the message of a usage error (exit status 1), or an empty string.
Options parse_arguments(int argc, char** argv, bool& help)
{
  Options options;
  help = false;
  CLI::App app(description, "penner_parameterize");
  app.footer(exit_status_text);
  app.set_help_flag("-h,--help", "show this help");
  // CLI11 2.1 does not wrap the help column (it indents the lines of a text that has several): the
  // texts are wrapped here
  app.get_formatter()->column_width(28);
  auto wrap = [](const std::string& text) {
    std::string out, line, word;
    std::istringstream words(text);
    while (words >> word) {
      if (!line.empty() && line.size() + 1 + word.size() > 70) {
        out += line + "\n";
        line.clear();
      }
      line += (line.empty() ? "" : " ") + word;
    }
    return out + line;
  };
  auto number_check = [](const char* expected, bool (*ok)(double)) {
    return [expected, ok](const std::string& value) -> std::string {
      char* end = nullptr;
      const double x = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || *end != '\0' || !ok(x)) return std::string("expects ") + expected + ", got '" + value + "'";
      return std::string();
    };
  };
  std::string precision = "auto";
  bool no_simplify = false, no_optimize = false, no_input_refinement = false;
  app.add_option("INPUT", options.input, wrap("mesh file (.off, .obj, .ply, .stl); default: CGAL's meshes/fandisk.off"))
    ->type_name("");
  app.add_option("-o,--output", options.output,
                 wrap("write the parameterized mesh (v, vt, f v/vt, then the aligned feature edges as 'l' lines: hard ones, "
                 "then the met soft ones); default: <input stem>_uv.obj in the current folder"))
    ->type_name("FILE.obj");
  app.add_option("--face-map", options.face_map, wrap("write the input face of every output face, one a line (with --quads: the input face of each "
                                                       "quad's center)"))->type_name("FILE");
  app.add_option("--misaligned", options.misaligned, wrap("list the soft feature edges the map could not align, with their errors"))
    ->type_name("FILE");
  app.add_option("--precision", precision,
                 wrap("auto (default): double, MPFR if the double layout fails its checks; double: never MPFR; high: MPFR layout directly"))
    ->type_name("MODE")
    ->check([](const std::string& value) -> std::string {
      return value == "auto" || value == "double" || value == "high" ? std::string()
                                                                     : "expects auto, double or high, got '" + value + "'";
    });
  app.add_flag("--no-simplify", no_simplify, wrap("keep every vertex the overlay inserted on the input edges"));
  app.add_flag("--no-optimize", no_optimize,
               wrap("write the map of the layout as it is, without the post-optimization of its shape (symmetric Dirichlet "
                    "and cross-field orientation, seams, cones and aligned features kept exactly)"));
  app.add_option("--optimization-share", options.optimization_share,
                 wrap("also stop the post-optimization after this share of the time the run took before it (default 0: "
                      "no time limit, the result then does not depend on the machine)"))
    ->type_name("X")
    ->check(CLI::NonNegativeNumber);
  app.add_option("--optimization-steps", options.optimization_iterations,
                 wrap("Newton steps of the post-optimization (default 12, fewer once a step would decrease the energy by less "
                      "than 0.1% and the worst triangle by less than 10%; 0: until then, at most 500 per norm)"))
    ->type_name("N")
    ->check(CLI::NonNegativeNumber);
  app.add_option("--refinement-rounds", options.refinement_rounds,
                 wrap("when the optimized map's p99 symmetric Dirichlet energy is above 10: rounds of midpoint refinement of "
                      "the faces above it and the faces around their vertices, each optimized again and checked (default 3, "
                      "while the mesh has at most 4 times its faces; 0: none); the round with the lowest p99 is kept. The surface, seams, cones and features stay as "
                      "they are; the output gains vertices inside input faces"))
    ->type_name("N")
    ->check(CLI::NonNegativeNumber);
  app.add_flag("--no-input-refinement", no_input_refinement,
               wrap("when the map stays above p99 10 after the refinement rounds (or the optimization could not take a step; above p99 100 "
                    "the rounds wait for this run, and run only if its map is not kept): do not run again on the input with its faces "
                    "refined (every input edge cut into pieces of at most 0.7 times the edge length of equilateral triangles of the input's area, "
                    "every face Delaunay-refined inside itself; the better valid map is written)"));
  app.add_flag("--repair", options.repair.repair,
               wrap("mend the input first: weld points closer than --weld-tolerance, merge duplicate points, drop duplicate and "
               "zero-area faces, split non-manifold edges and vertices, orient it (CGAL's polygon-soup repair); every change is a "
               "notice and in the report, and so are the face counts of the components when there are several"));
  bool weld_tolerance_given = false;
  app.add_option_function<double>(
       "--weld-tolerance",
       [&](double t) {
         options.repair.weld_tolerance = t;
         weld_tolerance_given = true;
       },
       wrap("with --repair, weld points closer than T times the bounding-box diagonal (default 2^-36, about 1.5e-11: 2^16 times "
            "the spacing of doubles at the size of the model; 0: merge only equal points)"))
    ->type_name("T")
    ->check(CLI::Range(0., 1e-2));
  app.add_option("--min-component-faces", options.repair.min_component_faces,
                 wrap("with --repair, drop components with fewer than N faces"))
    ->type_name("N")
    ->check([](const std::string& value) -> std::string {
      char* end = nullptr;
      const long n = std::strtol(value.c_str(), &end, 10);
      return end == value.c_str() || *end != '\0' || n < 0
               ? "expects a count of faces, got '" + value + "'"
               : std::string();
    });
  app.add_option("--time-limit", options.time_limit,
                 wrap("stop after S seconds (checked at every stage and solver step; a stage in progress, such as a layout, "
                 "finishes first): exit 3, nothing written"))
    ->type_name("S")
    ->check(number_check("a positive number of seconds", [](double x) { return x > 0. && std::isfinite(x); }));
  app.add_option("--features", options.features,
                 wrap("auto (default): sharp edges, cleaned up; none: no features; FILE: one edge a line as two 0-based vertex indices"))
    ->type_name("MODE");
  app.add_option("--feature-angle", options.feature_angle, wrap("dihedral angle defect above which an edge is sharp (default 60)"))
    ->type_name("DEG")
    ->check(number_check("a number of degrees in [0, 180]", [](double x) { return x >= 0. && x <= 180.; }));
  app.add_option("--cones", options.cones,
                 wrap("target angle per input vertex (radians, one a line) instead of a field; needs --features none"))
    ->type_name("FILE");
  app.add_option("--write-field", options.write_field, wrap("write the cross field, to repeat a run with --read-field"))->type_name("FILE");
  app.add_option("--read-field", options.read_field, wrap("read the cross field instead of computing it (same mesh and features)"))
    ->type_name("FILE");
  app.add_option("--report", options.report, wrap("write a JSON report (counts, timings, status)"))->type_name("FILE.json");
  std::string remesh_value;
  CLI::Option* remesh = app.add_option("--remesh", remesh_value,
                                       wrap("remesh the input first (CGAL's isotropic remeshing, sharp and boundary edges "
                                            "and their vertices kept), for inputs whose triangles are too poor to map well; "
                                            "EDGE_LENGTH defaults to that of equilateral triangles with the input's area "
                                            "and number of faces"))
                          ->type_name("[EDGE_LENGTH]")
                          ->expected(0, 1);
#ifdef CGAL_PENNER_HAS_LEMON
  app.add_flag("--integer-grid", options.integer_grid,
               wrap("take the seamless map on to an integer-grid map (exact seams, T-mesh, quantization; manual, "
                    "section PennerIntegerGridMap) and write that instead: integer seam translations, cones at "
                    "integer points, hard features on integer iso-lines"));
  app.add_flag("--quads", options.quads,
               wrap("go on from the integer-grid map to its quad mesh (manual, section PennerQuadMesh) and write that: "
                    "quads as 'f' lines with their integer-grid 'vt', the feature edges as 'l' lines"));
  app.add_option("--quad-size", options.quad_size,
                 wrap("with --integer-grid or --quads: the length of a quad edge in the mesh's units (default: about half as many "
                      "quads as input faces)"))
    ->type_name("L")
    ->check([](const std::string& v) {
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      return (end != v.c_str() && *end == '\0' && x > 0. && std::isfinite(x)) ? std::string()
                                                                            : "expects a positive length, got '" + v + "'";
    });
#endif
  app.add_flag("-q,--quiet", options.quiet, wrap("print errors only"));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    help = true;
    std::cout << app.help();
    return options;
  } catch (const CLI::ParseError& e) {
    throw Usage_error(e.what());
  }
  if (options.quads) options.integer_grid = true;
  options.simplify = !no_simplify;
  options.input_refinement = !no_input_refinement;
  options.optimize = !no_optimize;
  options.remesh = remesh->count() > 0;
  if (options.remesh && !remesh_value.empty()) {
    char* end = nullptr;
    options.remesh_length = std::strtod(remesh_value.c_str(), &end);
    if (end == remesh_value.c_str() || *end != '\0' || !(options.remesh_length > 0.) || !std::isfinite(options.remesh_length))
      throw Usage_error("--remesh: expects a positive edge length, got '" + remesh_value + "'");
  }
  options.precision = precision == "double" ? PP::Layout_options::Precision::double_only
                      : precision == "high" ? PP::Layout_options::Precision::high
                                            : PP::Layout_options::Precision::automatic;
  if (options.input.empty()) options.input = CGAL::data_file_path("meshes/fandisk.off");
  if (options.repair.min_component_faces > 0 && !options.repair.repair)
    throw Usage_error("--min-component-faces is part of the repair: add --repair");
  if (weld_tolerance_given && !options.repair.repair) throw Usage_error("--weld-tolerance is part of the repair: add --repair");
  if (!options.cones.empty() && options.features != "none")
    throw Usage_error("--cones prescribes the angles of a mesh without features: add --features none");
  if (!options.cones.empty() && !options.read_field.empty())
    throw Usage_error("--cones and --read-field both set the targets: give one of them");
  if (options.remesh && (!options.cones.empty() || !options.read_field.empty() ||
                         (options.features != "auto" && options.features != "none")))
    throw Usage_error("--remesh gives the mesh new vertices and faces: --features FILE, --cones and --read-field refer to "
                      "the input's and cannot follow it");
  if (options.output.empty()) {
    // the input's stem, in the current folder
    const std::string stem = std::filesystem::path(options.input).stem().string();
    options.output = stem + "_uv.obj";
    options.output_by_default = true;
  }
  return options;
}

// The process's peak resident memory so far in MB, 0 where the platform does not say; the report's
// peak_memory_mb holds it at the end of each stage (manual, section PennerScale). On Linux it is
// /proc/self/status's VmHWM, the peak of this program alone: getrusage's ru_maxrss keeps the peak of
// the process before its exec, so a run started from a large parent (a Python test) would report
// the parent's size at every stage.
double peak_resident_mb()
{
#if defined(__linux__)
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.; // in kB
#endif
#if defined(__unix__) || defined(__APPLE__)
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0.;
#if defined(__APPLE__)
  return double(usage.ru_maxrss) / (1024. * 1024.); // bytes there
#else
  return double(usage.ru_maxrss) / 1024.; // KiB on Linux and the BSDs
#endif
#else
  return 0.;
#endif
}

void print_signature(const PP::Holonomy_signature& signature, const PP::Signature_corrections& corrections)
{
  std::map<int, std::size_t> cones;
  std::size_t sectors = 0;
  for (const PP::Angle_target& t : signature.targets) {
    if (t.is_sector) ++sectors;
    else if (t.quarter_turns != 4) ++cones[t.quarter_turns];
  }
  std::cout << "field: cones";
  if (cones.empty()) std::cout << " none";
  for (const auto& entry : cones) std::cout << " " << entry.second << " x " << entry.first << "pi/2";
  std::cout << "; " << sectors << " feature sectors; " << signature.corrections.size() + corrections.messages.size()
            << " correction(s)\n";
}

} // namespace

#ifdef CGAL_PENNER_HAS_LEMON
void print_quad_mesh(std::ostream& out, const PP::Quad_mesh_report& q)
{
  out << "quad mesh: " << (q.is_valid() ? "valid" : "INVALID") << (q.message.empty() ? "" : " (" + q.message + ")") << ", " << q.quads
      << " quads, " << q.irregular << " irregular vertices (";
  bool first = true;
  for (std::size_t k = 0; k < q.irregular_by_valence.size(); ++k)
    if (q.irregular_by_valence[k] > 0) {
      out << (first ? "" : ", ") << q.irregular_by_valence[k] << " of valence " << k;
      first = false;
    }
  out << "), " << q.feature_edges << " feature edges (" << q.hard_edges << " hard), corner angles " << q.min_angle_degrees << " to "
      << q.max_angle_degrees << " degrees, aspect ratio p99 " << q.aspect_ratio_p99 << " ("
      << q.aspect_ratio_p99_away_from_cones << " away from the cones), Hausdorff " << q.hausdorff_over_diagonal
      << " of the diagonal, " << q.seconds << " s"
      << (q.halvings > 0 ? " (quad size halved " + std::to_string(q.halvings) + " time(s), to " + std::to_string(q.quad_size) + ")" : "")
      << "\n";
  if (!q.is_valid() && q.ok)
    out << "  checks: " << q.not_quads << " not quads, integer area " << q.integer_area << ", valid polygon mesh " << q.valid_polygon_mesh << ", Euler " << q.euler_quads << " / "
        << q.euler_input << ", components " << q.components_quads << " / " << q.components_input << ", boundary loops "
        << q.boundary_loops_quads << " / " << q.boundary_loops_input << ", " << q.irregular_off_singularities
        << " irregular off the singularities, " << q.wrong_valence << " singularities of the wrong valence, " << q.hard_edges_uncovered
        << " hard edges uncovered, " << q.pinned_nodes_moved << " cones or wall ends moved, location error " << q.max_location_error << "\n";
}

void print_integer_grid_map(std::ostream& out, const PP::Integer_grid_map_result& r, double quality_target)
{
  out << "sanitization: r_l " << r.sanitization.r_length << ", r_alpha " << r.sanitization.r_angle << ", "
      << r.sanitization.moved_values << " uv values moved (at most " << r.sanitization.max_displacement << ")\n";
  out << "T-mesh: " << r.tmesh.patches << " patches, " << r.tmesh.arcs << " arcs, " << r.tmesh.traces << " traced lines, "
      << r.tmesh.refined_faces << " faces after the refinement along them, " << r.seconds_tmesh << " s\n";
  out << "quantization: " << r.quads << " quads of size " << r.quad_size << ", total deviation " << r.total_deviation << ", "
      << r.zero_arcs << " zero arcs, " << r.seconds_quantization << " s\n";
  out << "integer-grid map: " << PP::to_string(r.status) << (r.message.empty() ? "" : " (" + r.message + ")") << ", "
      << r.validation.inverted << " inverted, " << r.validation.degenerate << " degenerate, symmetric Dirichlet p99 "
      << r.quality.symmetric_dirichlet_p99 << (r.optimized ? " optimized" : "")
      << (r.optimized && !r.optimized_on_seamless_mesh ? " on the refined mesh" : "")
      << (r.seamless_mesh_fallback.empty() ? "" : " (not on the seamless mesh: " + r.seamless_mesh_fallback + ")")
      << (r.optimization_rejected.empty() ? "" : " (" + r.optimization_rejected + ")") << ", " << r.seconds << " s in all\n";
  // the grid is too coarse for the features where it must round many arcs up (CGAL's pinion: 342
  // of 585 arcs below half a quad, p99 12.7; 7.5 at half the quad size, 4.8 at a quarter; manual,
  // section PennerIntegerGridMap)
  if (r.ok() && r.quality.symmetric_dirichlet_p99 > quality_target)
    out << "  notice: the 99th percentile is above " << quality_target << ": " << r.arcs_below_half << " of the "
        << r.tmesh.arcs << " T-mesh arcs are shorter than half a quad and were rounded up; a smaller --quad-size (half: "
        << r.quad_size / 2 << ") follows the features more closely (manual, section PennerIntegerGridMap)\n";
}
#endif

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
  if (help) return exit_ok;

  Json report = Json::object();
  report["input_file"] = options.input;
  Json timings = Json::object();
  // the peak so far when a stage ends, under the stage's name; the peak never falls, so a stage that
  // runs again (on the refined input) keeps its later, larger value
  Json peak_memory = Json::object();
  auto peak_mb = []() { return std::round(10. * peak_resident_mb()) / 10.; };
  auto record_peak_memory = [&](const std::string& stage) {
    const double mb = peak_mb();
    if (mb > 0.) peak_memory[stage] = mb;
  };
  std::string stage_name = "input";
  int status = exit_ok;
  try {
    auto stage_start = std::chrono::steady_clock::now();
    Mesh mesh;
    const PP::Input_notices notices = PP::read_triangle_mesh(options.input, mesh, options.repair);
    Json remesh_json;
    if (options.remesh) {
      const PP::Remeshing_report r = PP::remesh_input(mesh, options.remesh_length, options.feature_angle);
      remesh_json = PP::IO::remeshing_to_json(r);
      if (!options.quiet)
        std::cout << "remesh: edge length " << r.target_edge_length << ", " << r.faces_before << " -> " << r.faces_after
                  << " faces, smallest angle " << r.min_angle_degrees_before << " -> " << r.min_angle_degrees_after
                  << " degrees, " << r.protected_edges_before << " sharp and boundary edges kept as polylines ("
                  << r.fixed_vertices << " vertices fixed)\n";
    }
    const PP::Mesh_statistics stats = PP::compute_mesh_statistics(mesh);
    timings["input"] = PP::internal::seconds_since(stage_start);
    report["input"] = PP::IO::statistics_to_json(stats);
    if (notices.repair.ran) report["input"]["repair"] = PP::IO::repair_to_json(notices.repair);
    if (options.remesh) report["input"]["remesh"] = remesh_json;
    if (!options.quiet) {
      std::cout << "input: " << options.input << ": " << stats.vertices << " vertices, " << stats.faces << " faces, "
                << stats.components.size() << " component(s)\n";
      for (std::size_t c = 0; c < stats.components.size(); ++c)
        std::cout << "  component " << c << ": genus " << stats.components[c].genus << ", "
                  << stats.components[c].boundary_loops << " boundary loop(s)\n";
      for (const std::string& message : notices.messages) std::cout << "  notice: " << message << "\n";
    }

    // The whole chain is one library call; the tool only sets its options, prints and writes.
    PP::Feature_aligned_parameterization_options<Mesh::Point> pipeline;
    pipeline.features.angle_degrees = options.feature_angle;
    if (options.features == "auto") {
      pipeline.features.source = PP::Feature_source::automatic;
    } else if (options.features == "none") {
      pipeline.features.source = PP::Feature_source::none;
    } else {
      pipeline.features.source = PP::Feature_source::file;
      pipeline.features.feature_file = options.features;
    }
    if (!options.cones.empty()) pipeline.cone_angles = PP::read_cone_angles(options.cones, stats.vertices);
    if (!options.read_field.empty()) {
      const std::string path = options.read_field;
      pipeline.cross_field = [path](const Mesh& m) {
        std::ifstream in(path);
        if (!in) throw PP::Input_error("cannot open field file '" + path + "'");
        bool found = false;
        const auto is_feature = PP::internal::find_feature_property<Mesh::Edge_index, bool>(m, PP::Feature_property_names::feature, found);
        if (!found) throw std::logic_error("the mesh has no feature flags");
        return PP::read_cross_field(in, m, is_feature);
      };
    }
    pipeline.layout.precision = options.precision;
    pipeline.layout.simplify = options.simplify;
    pipeline.optimize = options.optimize;
    pipeline.optimization_time_share = options.optimization_share;
    if (options.optimization_iterations >= 0) pipeline.optimization.max_total_iterations = options.optimization_iterations;
    if (options.refinement_rounds >= 0) pipeline.refinement_rounds = options.refinement_rounds;
    pipeline.refine_input_where_distorted = options.input_refinement;

    PP::Parameterization_visitor visitor;
    // --time-limit: every callback of the pipeline may stop it
    bool timed_out = false;
    auto within_time = [&]() {
      if (options.time_limit > 0. && PP::internal::seconds_since(start) > options.time_limit) timed_out = true;
      return !timed_out;
    };
    visitor.stage_started = [&](PP::Pipeline_stage s) {
      record_peak_memory(stage_name);
      stage_name = PP::to_string(s);
      if (!within_time()) return false;
      if (!options.quiet) std::cout << "[" << PP::to_string(s) << "]\n";
      return true;
    };
    visitor.feature_solve = [&](const PP::Feature_iteration_record& r) {
      if (!within_time()) return false;
      if (options.quiet) return true;
      using Phase = PP::Feature_iteration_record::Phase;
      std::cout << "  " << PP::to_string(r.phase) << " " << r.iteration << ": ";
      if (r.phase == Phase::warm_start) std::cout << "max error " << r.max_full_error;
      else if (r.phase == Phase::projection) std::cout << "max hard error " << r.max_hard_error;
      else std::cout << "max full error " << r.max_full_error << ", max hard error " << r.max_hard_error;
      std::cout << ", step " << r.step_size << ", flips " << r.flips;
      if (r.phase != Phase::warm_start) std::cout << ", linear solves " << r.linear_solves;
      std::cout << "\n";
      return true;
    };
    visitor.newton = [&](const PP::Newton_iteration_record& r) {
      if (!within_time()) return false;
      if (!options.quiet)
        std::cout << "  newton " << r.iteration << ": max error " << r.max_error << ", step " << r.step_size
                  << ", flips " << r.flips << "\n";
      return true;
    };
    Mesh refined;
    const PP::Feature_aligned_parameterization_result<Mesh::Point> result =
      PP::compute_feature_aligned_parameterization(mesh, refined, pipeline, visitor);
    const bool has_layout = result.has_layout();
    const PP::Distortion_statistics quality = has_layout ? PP::measure_distortion(refined, PP::halfedge_uv_map(refined)) : PP::Distortion_statistics();
    PP::IO::add_parameterization_report(report, result, quality);
    PP::IO::add_pipeline_timings(timings, result);

    if (!options.quiet)
      std::cout << "features: " << result.features.feature_edges << " feature edges (" << result.features.hard << " hard, "
                << result.features.soft << " soft) in " << result.features.feature_components << " curve component(s); "
                << result.features.cut_components << " region(s); " << result.features.refinement_vertices_added
                << " vertices added by refinement\n";
    if (!options.quiet) {
      print_signature(result.signature, result.corrections);
      for (const PP::Dropped_feature_edge& d : result.dropped_feature_edges) std::cout << "  " << d.reason << "\n";
      // the parts whose targets needed a decision, when there are several (small parts of a low-poly model)
      const auto& parts = result.component_decisions;
      for (std::size_t c = 0; parts.size() > 1 && c < parts.size(); ++c)
        if (parts[c].below_minimum + parts[c].dropped_feature_edges + parts[c].unresolved > 0)
          std::cout << "  component " << c << " (" << parts[c].faces << " faces, " << parts[c].cones << " cones): " << parts[c].decision << "\n";
    }
    if (!options.write_field.empty() && options.cones.empty())
      PP::IO::write_file_atomically(options.write_field,
                                    [&](std::ostream& out) { PP::write_cross_field(out, result.feature_mesh, result.field); });
    if (result.has_features) {
      const PP::Feature_aligned_metric<Mesh::Point>& metric = result.metric;
      if (!options.quiet) {
        for (const std::string& message : metric.messages) std::cout << "  fallback: " << message << "\n";
        std::cout << "solve: " << (metric.has_metric() ? "metric found" : "failed") << " (path "
                  << PP::to_string(metric.path) << ") after " << metric.linear_solves << " linear solves";
        if (metric.has_metric() && metric.path != PP::Feature_solve_path::feature_free)
          std::cout << ", max hard error " << metric.solve.max_hard_error << ", max full error "
                    << metric.solve.max_full_error << ", soft edges met " << metric.soft.met << " of "
                    << metric.soft.soft_edges << " (" << PP::to_string(metric.solve.stop) << ")";
        std::cout << "\n";
      }
    } else {
      const PP::Metric_result& solve = result.seamless_solve;
      if (!options.quiet && solve.newton_iterations + solve.linear_solves > 0)
        std::cout << "solve: " << PP::to_string(solve.status) << " after " << solve.newton_iterations
                  << " Newton steps, max error " << solve.max_error << ", " << solve.number_of_constraints
                  << " constraints (" << solve.number_of_loop_constraints << " loops)\n";
    }
    auto throw_time_limit = [&]() {
      std::ostringstream m;
      m << "time limit of " << options.time_limit << " s reached in stage " << stage_name << " after "
        << PP::internal::seconds_since(start) << " s; to try: a larger --time-limit";
      report["timed_out"] = true;
      throw std::runtime_error(m.str());
    };
    if (timed_out) throw_time_limit();
    if (!result.has_layout()) throw std::runtime_error(result.failure_message());
    const PP::Parameterization_validation& check = result.validation;
    const bool optimization_ran = result.optimization_ran();
    if (!options.quiet) {
      std::cout << "layout: " << check.faces << " faces, " << num_vertices(refined) << " vertices ("
                << result.layout.crossings << " crossings, " << result.layout.removed_by_simplification + result.simplification.removed
                << " inserted vertices removed by simplification), inverted " << check.inverted << ", degenerate "
                << check.degenerate << ", max seam error " << std::max(check.max_seam_angle_error, check.max_seam_length_error)
                << ", max cone error " << std::max(check.max_cone_error, result.max_sector_error)
                << (result.layout.used_high_precision ? ", MPFR (" + result.layout.high_precision_reason + ")" : std::string()) << "\n";
      if (optimization_ran) {
        const PP::Uv_optimization_report& o = result.optimization;
        std::cout << "optimization: " << PP::to_string(o.stop) << " after " << o.iterations_first_norm
                  << " Newton steps with p = " << pipeline.optimization.first_norm;
        if (o.fell_back) std::cout << " and " << o.iterations_fallback_norm << " with p = " << pipeline.optimization.fallback_norm;
        std::cout << ", " << result.seconds.optimization << " s; "
                  << (result.optimized ? "kept" : "not kept: " + result.optimization_rejected) << "\n";
        const auto& r = result.refinement;
        if (r.rounds > 0 || !r.rejected.empty()) {
          std::cout << "refinement: " << r.rounds << " round(s), " << r.faces_before << " -> " << r.faces_after << " faces ("
                    << r.split_edges << " edges split), " << r.newton_steps() << " more Newton steps, p99";
          for (double p : r.p99) std::cout << " " << p;
          std::cout << (r.rejected.empty() ? std::string() : "; " + r.rejected) << "\n";
        }
        const auto& i = result.input_refinement;
        if (i.ran)
          std::cout << "input refinement: the map stayed at p99 " << i.p99_before << "; the input's faces refined, "
                    << i.faces.faces_before << " -> " << i.faces.faces_after << " faces (edge length " << i.faces.target_edge_length
                    << "), mapped again at p99 " << i.p99_after << " in " << i.seconds << " s"
                    << (i.first_rounds_deferred ? " (the first run's refinement rounds deferred to it)" : "") << "; "
                    << (i.kept ? "kept (the lines above are of that run)" : "not kept: " + i.rejected) << "\n";
        const PP::Distortion_statistics& b = o.quality_before;
        std::cout << "quality before optimization: symmetric Dirichlet mean " << b.symmetric_dirichlet_mean << ", p99 "
                  << b.symmetric_dirichlet_p99 << ", max " << b.symmetric_dirichlet_max << "\n";
      }
      std::cout << "quality: symmetric Dirichlet mean " << quality.symmetric_dirichlet_mean << ", p99 "
                << quality.symmetric_dirichlet_p99 << ", max " << quality.symmetric_dirichlet_max << " (4: isometric); "
                << 100 * quality.conformal_above_2_share << "% of the area with conformal distortion above 2, smallest uv angle "
                << check.min_uv_angle * 180 / CGAL_PI << " degrees\n";
      if (result.optimized && !options.remesh && quality.symmetric_dirichlet_p99 > pipeline.quality_target)
        std::cout << "  notice: the 99th percentile is above " << pipeline.quality_target
                  << " after the optimization; an input whose triangles are too poor (smallest angle here "
                  << PP::internal::smallest_triangle_angle_degrees(mesh)
                  << " degrees) maps better remeshed first: --remesh (manual, section PennerTool)\n";
      if (result.has_features)
        std::cout << "features in uv: " << check.hard_feature_edges << " hard edges aligned to " << check.max_hard_alignment_error
                  << " rad; soft edges " << check.soft_met << " met, " << check.soft_misaligned << " misaligned; "
                  << result.stitching.stitched_edges << " edges stitched (" << result.stitching.insertions << " points inserted)\n";
    }
    if (!result.has_map()) throw std::runtime_error(result.failure_message());
    if (!result.ok()) {
      std::cerr << "penner_parameterize: warning: map written, above tolerance: " << result.message << "\n";
      report["error"] = result.message;
      status = exit_above_tolerance;
    }
#ifdef CGAL_PENNER_HAS_LEMON
    if (options.integer_grid) {
      Mesh igm, quads;
      PP::Integer_grid_map_result igm_result;
      PP::Quad_mesh_report quad_report;
      const PP::IO::Integer_grid_stages_outcome outcome = PP::IO::run_integer_grid_stages(
        mesh, refined, options.quad_size, options.quads, visitor.stage_started, igm, quads, igm_result, quad_report, report, timings);
      if (outcome.cancelled) throw_time_limit();
      if (!options.quiet) print_integer_grid_map(std::cout, igm_result, pipeline.quality_target);
      if (options.quads && igm_result.ok() && !options.quiet) print_quad_mesh(std::cout, quad_report);
      if (!outcome.failure.empty()) throw std::runtime_error(outcome.failure);
      if (options.quads) {
        const auto quad_uv = quads.property_map<Mesh::Halfedge_index, CGAL::Epick::Point_2>(PP::Quad_mesh_property_names::uv).first;
        PP::IO::write_file_atomically(options.output, [&](std::ostream& out) { PP::IO::write_parameterized_obj(out, quads, quad_uv); });
        if (!options.face_map.empty())
          PP::IO::write_file_atomically(options.face_map, [&](std::ostream& out) { PP::IO::write_face_map(out, quads); });
        if (!options.quiet)
          std::cout << "output: quad mesh written to " << options.output
                    << (options.output_by_default ? " (the default name; -o FILE chooses another)" : "") << "\n";
      } else {
        PP::IO::write_file_atomically(options.output, [&](std::ostream& out) {
          PP::IO::write_parameterized_obj(out, igm, PP::halfedge_uv_map(igm));
        });
        if (!options.face_map.empty())
          PP::IO::write_file_atomically(options.face_map, [&](std::ostream& out) { PP::IO::write_face_map(out, igm); });
        if (!options.quiet)
          std::cout << "output: integer-grid map written to " << options.output
                    << (options.output_by_default ? " (the default name; -o FILE chooses another)" : "") << "\n";
      }
    } else
#endif
    {
      // options.output is never empty here: without -o it is the input's stem with _uv.obj
      PP::IO::write_file_atomically(options.output, [&](std::ostream& out) {
        PP::IO::write_parameterized_obj(out, refined, PP::halfedge_uv_map(refined), &check);
      });
    }
    if (!options.quiet && !options.integer_grid)
      std::cout << "output: parameterized mesh written to " << options.output
                << (options.output_by_default ? " (the default name; -o FILE chooses another)" : "") << "\n";
    if (!options.face_map.empty() && !options.integer_grid)
      PP::IO::write_file_atomically(options.face_map, [&](std::ostream& out) { PP::IO::write_face_map(out, refined); });
    if (!options.misaligned.empty())
      PP::IO::write_file_atomically(options.misaligned, [&](std::ostream& out) {
        out << "# misaligned soft feature edges: edge of the feature-refined mesh, its two vertices (0-based;\n"
               "# the input's own vertices come first), alignment error in radians\n";
        out.precision(17);
        for (const auto& a : check.feature_edge_alignments)
          if (!a.hard && !(a.error <= check.tolerance)) {
            const Mesh::Edge_index e(static_cast<Mesh::size_type>(a.input_edge));
            out << a.input_edge << " " << std::size_t(result.feature_mesh.vertex(e, 0)) << " "
                << std::size_t(result.feature_mesh.vertex(e, 1)) << " " << a.error << "\n";
          }
      });
    report["status"] = result.ok() ? "parameterized" : "above_tolerance";
  } catch (const PP::Input_error& e) {
    // what the repair mends says so
    const std::string what = e.what();
    const bool repairable = !options.repair.repair &&
                            (what.find("non-manifold") != std::string::npos || what.find("not orientable") != std::string::npos ||
                             what.find("degenerate") != std::string::npos);
    std::cerr << "penner_parameterize: error: " << what << (repairable ? " (--repair mends this)" : "") << "\n";
    report["status"] = "failed";
    report["error"] = e.what();
    status = exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << "penner_parameterize: error: " << e.what() << "\n";
    report["status"] = "failed";
    report["error"] = e.what();
    status = exit_failure;
  }
  timings["total"] = PP::internal::seconds_since(start);
  report["timings"] = timings;
  record_peak_memory(stage_name); // the last stage ends with the files written
  if (!peak_memory.empty()) {
    peak_memory["total"] = peak_mb();
    report["peak_memory_mb"] = peak_memory;
  }
  if (!options.report.empty()) {
    try {
      PP::IO::write_report_json_file(options.report, report);
    } catch (const std::exception& e) {
      std::cerr << "penner_parameterize: error: " << e.what() << "\n";
      if (status == exit_ok) status = exit_failure;
    }
  }
  return status;
}
