// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Python module penner_parameterization (pybind11): the tool's whole run from numpy arrays, with
// the tool's validation, messages, report and OBJ (manual, section PennerPython).

#include <CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h>
#include <CGAL/Penner_parameterization/IO/write_file_atomically.h>
#include <CGAL/Penner_parameterization/IO/write_parameterized_obj.h>
#include <CGAL/Penner_parameterization/IO/write_report_json.h>
#include <CGAL/Penner_parameterization/features/read_feature_edges.h>
#include <CGAL/Penner_parameterization/field/prescribed_cones.h>
#include <CGAL/Penner_parameterization/input/Input_error.h>
#include <CGAL/Penner_parameterization/input/mesh_statistics.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>
#ifdef CGAL_PENNER_HAS_LEMON
#include <CGAL/Penner_parameterization/IO/write_quad_report_json.h>
#include <CGAL/Penner_parameterization/quads/compute_quad_mesh.h>
#endif

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/config.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace py = pybind11;
namespace PP = CGAL::Penner_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Json = PP::IO::Report_json;

namespace {

// A mesh as the arrays of its OBJ (IO::parameterized_mesh_arrays()) and the input face of each face.
struct Mesh_arrays
{
  PP::IO::Parameterized_mesh_arrays obj;
  std::vector<std::size_t> face_map;
};

// What parameterize() returns: the seamless map and, with quads=True, the quad mesh
struct Quad_result
{
  Mesh_arrays mesh;
};

struct Result
{
  Mesh_arrays mesh;
  std::string status;
  py::object report;
  py::object quads = py::none();
};

// The report as a Python dict, through its JSON text: the same values as the tool's file, including
// its null for a non-finite real
py::object to_python(const Json& report)
{
  std::ostringstream text;
  PP::IO::write_report_json(text, report);
  return py::module_::import("json").attr("loads")(text.str());
}

// fixed-width rows (points, uv, edges) as an (n, N) array
template <typename Out, typename T, std::size_t N>
py::array_t<Out> rows_array(const std::vector<std::array<T, N>>& rows)
{
  py::array_t<Out> a({py::ssize_t(rows.size()), py::ssize_t(N)});
  auto w = a.template mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < N; ++k) w(py::ssize_t(i), py::ssize_t(k)) = Out(rows[i][k]);
  return a;
}

py::array_t<double> points_array(const std::vector<std::array<double, 3>>& points) { return rows_array<double>(points); }

py::array_t<double> uv_array(const std::vector<std::array<double, 2>>& uv) { return rows_array<double>(uv); }

// faces of equal degree (triangles, or quads) as an (m, k) array
py::array_t<std::int64_t> index_array(const std::vector<std::vector<std::size_t>>& rows, py::ssize_t degree)
{
  py::array_t<std::int64_t> a({py::ssize_t(rows.size()), degree});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (py::ssize_t(rows[i].size()) != degree) throw std::logic_error("a face of another degree");
    for (py::ssize_t k = 0; k < degree; ++k) w(py::ssize_t(i), k) = std::int64_t(rows[i][std::size_t(k)]);
  }
  return a;
}

py::array_t<std::int64_t> edge_array(const std::vector<std::array<std::size_t, 2>>& edges)
{
  return rows_array<std::int64_t>(edges);
}

py::array_t<std::int64_t> vector_array(const std::vector<std::size_t>& values)
{
  py::array_t<std::int64_t> a(py::ssize_t(values.size()));
  auto w = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < values.size(); ++i) w(py::ssize_t(i)) = std::int64_t(values[i]);
  return a;
}

py::array_t<std::int64_t> edge_group(const Mesh_arrays& m, std::size_t group)
{
  return edge_array(group < m.obj.edge_groups.size() ? m.obj.edge_groups[group].edges : std::vector<std::array<std::size_t, 2>>());
}

// The arrays of a mesh the run wrote, with its faces' input faces (the refined mesh's or the quads')
template <typename UvMap>
Mesh_arrays mesh_arrays(const Mesh& mesh, UvMap uv, const PP::Parameterization_validation* alignment, const char* input_face)
{
  Mesh_arrays m;
  m.obj = PP::IO::parameterized_mesh_arrays(mesh, uv, alignment);
  const auto faces = mesh.property_map<Mesh::Face_index, std::size_t>(input_face);
  if (faces.second)
    for (Mesh::Face_index f : mesh.faces()) m.face_map.push_back(get(faces.first, f));
  return m;
}

// numpy input, checked as the tool checks a file: shape and dtype here, the rest in make_triangle_mesh()
std::vector<Kernel::Point_3> points_from(const py::array& V)
{
  if (V.ndim() != 2 || V.shape(1) != 3)
    throw PP::Input_error("V must be an (n, 3) array of vertex coordinates, got one of shape " +
                          std::string(py::str(V.attr("shape"))));
  const char kind = V.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw PP::Input_error("V must hold real numbers, got dtype " + std::string(py::str(V.dtype())));
  const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(V);
  const auto r = d.unchecked<2>();
  std::vector<Kernel::Point_3> points;
  points.reserve(std::size_t(r.shape(0)));
  for (py::ssize_t i = 0; i < r.shape(0); ++i) points.emplace_back(r(i, 0), r(i, 1), r(i, 2));
  return points;
}

std::vector<std::vector<std::int64_t>> index_rows(const py::array& a, const char* name, py::ssize_t min_columns, py::ssize_t columns)
{
  const std::string shape = py::str(a.attr("shape"));
  if (a.ndim() != 2 || a.shape(1) < min_columns || (columns > 0 && a.shape(1) != columns))
    throw PP::Input_error(std::string(name) + " must be an (m, " + (columns > 0 ? std::to_string(columns) : "3") +
                          ") array of vertex indices, got one of shape " + shape);
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u')
    throw PP::Input_error(std::string(name) + " must hold integers, got dtype " + std::string(py::str(a.dtype())));
  const auto d = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
  const auto r = d.unchecked<2>();
  std::vector<std::vector<std::int64_t>> rows(std::size_t(r.shape(0)));
  for (py::ssize_t i = 0; i < r.shape(0); ++i)
    for (py::ssize_t k = 0; k < r.shape(1); ++k) rows[std::size_t(i)].push_back(r(i, k));
  return rows;
}

std::vector<std::vector<std::size_t>> polygons_from(const py::array& F, std::size_t vertices)
{
  std::vector<std::vector<std::size_t>> polygons;
  const auto rows = index_rows(F, "F", 3, 0);
  for (std::size_t f = 0; f < rows.size(); ++f) {
    polygons.emplace_back();
    for (std::int64_t v : rows[f]) {
      if (v < 0 || std::uint64_t(v) >= vertices)
        throw PP::Input_error("face " + std::to_string(f) + " uses vertex index " + std::to_string(v) + " out of range [0, " +
                              std::to_string(vertices) + ")");
      polygons.back().push_back(std::size_t(v));
    }
  }
  return polygons;
}

// a vertex index of the caller's V as a vertex of the mesh built from it
std::size_t mesh_vertex(std::int64_t v, const std::vector<std::size_t>& vertex_index, const char* what)
{
  if (v < 0 || std::uint64_t(v) >= vertex_index.size())
    throw PP::Input_error(std::string(what) + ": vertex index " + std::to_string(v) + " out of range [0, " +
                          std::to_string(vertex_index.size()) + ")");
  const std::size_t m = vertex_index[std::size_t(v)];
  if (m == std::size_t(-1)) throw PP::Input_error(std::string(what) + ": vertex " + std::to_string(v) + " is in no face");
  return m;
}

struct Parameterization_failure : std::runtime_error
{
  Json report;
  Parameterization_failure(const std::string& message, Json r) : std::runtime_error(message), report(std::move(r)) {}
};

struct Run_options
{
  py::object features;
  double feature_angle = 60.;
  py::object cones;
  std::string precision = "auto";
  bool optimize = true, simplify = true, input_refinement = true, repair = false, quads = false;
  int optimization_steps = -1, refinement_rounds = -1;
  std::size_t min_component_faces = 0;
  double weld_tolerance = PP::Input_repair_options().weld_tolerance;
  double quad_size = 0.;
  py::object progress;
};

// The tool's run (src/penner_parameterize.cpp) from arrays: the same options, report sections and
// failures, with the computation outside the GIL
Result parameterize(const py::array& V, const py::array& F, const Run_options& o)
{
  const auto start = std::chrono::steady_clock::now();
  Json report = Json::object();
  Json timings = Json::object();
  PP::Feature_aligned_parameterization_options<Mesh::Point> pipeline;
  pipeline.features.angle_degrees = o.feature_angle;
  if (!(o.feature_angle >= 0. && o.feature_angle <= 180.))
    throw PP::Input_error("feature_angle must be a number of degrees in [0, 180], got " + std::to_string(o.feature_angle));
  if (o.precision == "auto") pipeline.layout.precision = PP::Layout_options::Precision::automatic;
  else if (o.precision == "double") pipeline.layout.precision = PP::Layout_options::Precision::double_only;
  else if (o.precision == "high") pipeline.layout.precision = PP::Layout_options::Precision::high;
  else throw PP::Input_error("precision must be 'auto', 'double' or 'high', got '" + o.precision + "'");
  if (o.min_component_faces > 0 && !o.repair) throw PP::Input_error("min_component_faces is part of the repair: add repair=True");
  if (!(o.weld_tolerance >= 0. && o.weld_tolerance <= 1e-2))
    throw PP::Input_error("weld_tolerance must be in [0, 0.01] (a fraction of the bounding-box diagonal), got " + std::to_string(o.weld_tolerance));
  if (!(o.quad_size >= 0.) || !std::isfinite(o.quad_size)) throw PP::Input_error("quad_size must be a positive length, or 0 for the default");

  // the input, validated as read_triangle_mesh() validates a file
  auto stage_start = std::chrono::steady_clock::now();
  Mesh mesh;
  std::vector<Kernel::Point_3> points = points_from(V);
  std::vector<std::vector<std::size_t>> polygons = polygons_from(F, points.size());
  std::vector<std::size_t> vertex_index;
  PP::Input_repair_options repair;
  repair.repair = o.repair;
  repair.min_component_faces = o.min_component_faces;
  repair.weld_tolerance = o.weld_tolerance;
  const PP::Input_notices notices = PP::make_triangle_mesh(std::move(points), std::move(polygons), mesh, repair, "the mesh", &vertex_index);
  const PP::Mesh_statistics stats = PP::compute_mesh_statistics(mesh);
  timings["input"] = PP::internal::seconds_since(stage_start);
  report["input"] = PP::IO::statistics_to_json(stats);
  if (notices.repair.ran) report["input"]["repair"] = PP::IO::repair_to_json(notices.repair);

  // features: "auto", None / "none", or a (k, 2) array of the caller's vertex indices
  if (o.features.is_none()) {
    pipeline.features.source = PP::Feature_source::none;
  } else if (py::isinstance<py::str>(o.features)) {
    const std::string mode = o.features.cast<std::string>();
    if (mode == "auto") pipeline.features.source = PP::Feature_source::automatic;
    else if (mode == "none") pipeline.features.source = PP::Feature_source::none;
    else throw PP::Input_error("features must be 'auto', 'none', None or a (k, 2) array of vertex indices, got '" + mode + "'");
  } else {
    if (o.repair) throw PP::Input_error("features given as vertex indices refer to V, which the repair renumbers: not with repair=True");
    const auto rows = index_rows(py::array::ensure(o.features), "features", 2, 2);
    std::ostringstream lines; // parse_feature_edges() checks each pair is an interior edge
    for (const auto& row : rows)
      lines << mesh_vertex(row[0], vertex_index, "features") << " " << mesh_vertex(row[1], vertex_index, "features") << "\n";
    std::istringstream in(lines.str());
    const std::vector<Mesh::Edge_index> edges = PP::parse_feature_edges(in, mesh, "features");
    auto is_feature = PP::edge_is_feature_map(mesh);
    for (Mesh::Edge_index e : mesh.edges()) put(is_feature, e, false);
    for (Mesh::Edge_index e : edges) put(is_feature, e, true);
    pipeline.features.source = PP::Feature_source::given;
  }
  if (!o.cones.is_none()) {
    if (pipeline.features.source != PP::Feature_source::none)
      throw PP::Input_error("cones prescribes the angles of a mesh without features: add features=None");
    if (o.repair) throw PP::Input_error("cones are given per vertex of V, which the repair renumbers: not with repair=True");
    const auto angles = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(o.cones);
    if (!angles || angles.ndim() != 1 || std::size_t(angles.shape(0)) != vertex_index.size())
      throw PP::Input_error("cones must be a 1-D array of one angle per vertex of V (" + std::to_string(vertex_index.size()) + ")");
    // in the mesh's vertex order, checked as a cone file is
    std::vector<double> by_vertex(mesh.number_of_vertices(), 0.);
    const auto a = angles.unchecked<1>();
    for (std::size_t v = 0; v < vertex_index.size(); ++v)
      if (vertex_index[v] != std::size_t(-1)) by_vertex[vertex_index[v]] = a(py::ssize_t(v));
    std::ostringstream lines;
    lines.precision(17);
    for (double x : by_vertex) lines << x << "\n";
    std::istringstream in(lines.str());
    pipeline.cone_angles = PP::parse_cone_angles(in, "cones", mesh.number_of_vertices());
  }
  pipeline.layout.simplify = o.simplify;
  pipeline.optimize = o.optimize;
  if (o.optimization_steps >= 0) pipeline.optimization.max_total_iterations = o.optimization_steps;
  if (o.refinement_rounds >= 0) pipeline.refinement_rounds = o.refinement_rounds;
  pipeline.refine_input_where_distorted = o.input_refinement;
#ifndef CGAL_PENNER_HAS_LEMON
  if (o.quads) throw PP::Input_error("quads=True needs the quad stage, which this build left out (no LEMON)");
#endif

  // progress(stage, step): at every stage and solver step, under the GIL; False stops the run, and so
  // does an exception, which is raised again once the run is back
  std::string cancelled_in;
  py::object callback_error = py::none();
  auto call = [&](const std::string& stage, int step) { // step -1: a stage starts
    if (o.progress.is_none()) return true;
    if (!cancelled_in.empty()) return false;
    py::gil_scoped_acquire gil;
    try {
      const py::object answer = step < 0 ? o.progress(stage, py::none()) : o.progress(stage, step);
      if (!answer.is_none() && !answer.cast<bool>()) cancelled_in = stage;
    } catch (py::error_already_set& e) {
      cancelled_in = stage;
      callback_error = e.value();
    }
    return cancelled_in.empty();
  };
  PP::Parameterization_visitor visitor;
  visitor.stage_started = [&](PP::Pipeline_stage s) { return call(PP::to_string(s), -1); };
  visitor.feature_solve = [&](const PP::Feature_iteration_record& r) { return call("solve", int(r.iteration)); };
  visitor.newton = [&](const PP::Newton_iteration_record& r) { return call("solve", int(r.iteration)); };

  Result out;
  Mesh refined;
  std::string failure;
  bool bad_input = false; // the pipeline's own Input_error (cones against Gauss-Bonnet, say): ValueError
  {
    py::gil_scoped_release released;
    try {
      const PP::Feature_aligned_parameterization_result<Mesh::Point> result =
        PP::compute_feature_aligned_parameterization(mesh, refined, pipeline, visitor);
      PP::IO::add_parameterization_report(report, result, refined);
      PP::IO::add_pipeline_timings(timings, result);
      if (!cancelled_in.empty()) throw std::runtime_error("cancelled by the progress callback in stage " + cancelled_in);
      if (!result.has_map()) throw std::runtime_error(result.failure_message());
      if (!result.ok()) report["error"] = result.message;
      out.mesh = mesh_arrays(refined, PP::halfedge_uv_map(refined), &result.validation, PP::Refined_mesh_property_names::input_face);
      out.status = result.ok() ? "parameterized" : "above_tolerance";
#ifdef CGAL_PENNER_HAS_LEMON
      if (o.quads) {
        Mesh igm, quads;
        PP::Integer_grid_map_result igm_result;
        PP::Quad_mesh_report quad_report;
        const PP::IO::Integer_grid_stages_outcome outcome = PP::IO::run_integer_grid_stages(
          mesh, refined, o.quad_size, true, visitor.stage_started, igm, quads, igm_result, quad_report, report, timings);
        if (outcome.cancelled) throw std::runtime_error("cancelled by the progress callback in stage " + cancelled_in);
        if (!outcome.failure.empty()) throw std::runtime_error(outcome.failure);
        const auto quad_uv = quads.property_map<Mesh::Halfedge_index, CGAL::Epick::Point_2>(PP::Quad_mesh_property_names::uv).first;
        Quad_result q;
        q.mesh = mesh_arrays(quads, quad_uv, nullptr, PP::Quad_mesh_property_names::quad_input_face);
        py::gil_scoped_acquire gil;
        out.quads = py::cast(std::move(q));
      }
#endif
      report["status"] = out.status;
    } catch (const std::exception& e) {
      bad_input = dynamic_cast<const PP::Input_error*>(&e) != nullptr;
      failure = e.what();
      report["status"] = "failed";
      report["error"] = failure;
    }
  }
  timings["total"] = PP::internal::seconds_since(start);
  report["timings"] = timings;
  if (!callback_error.is_none()) {
    PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(callback_error.ptr())), callback_error.ptr());
    throw py::error_already_set();
  }
  if (bad_input) throw PP::Input_error(failure);
  if (!failure.empty()) throw Parameterization_failure(failure, report);
  out.report = to_python(report);
  return out;
}

// read_mesh(path): the tool's reader and checks, as arrays
py::tuple read_mesh(const std::string& path, bool repair, std::size_t min_component_faces, double weld_tolerance)
{
  Mesh mesh;
  PP::Input_repair_options options;
  options.repair = repair;
  options.min_component_faces = min_component_faces;
  if (!(weld_tolerance >= 0. && weld_tolerance <= 1e-2))
    throw PP::Input_error("weld_tolerance must be in [0, 0.01] (a fraction of the bounding-box diagonal), got " + std::to_string(weld_tolerance));
  options.weld_tolerance = weld_tolerance;
  PP::read_triangle_mesh(path, mesh, options);
  std::vector<std::array<double, 3>> points;
  for (Mesh::Vertex_index v : mesh.vertices()) points.push_back({mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()});
  std::vector<std::vector<std::size_t>> faces;
  for (Mesh::Face_index f : mesh.faces()) {
    faces.emplace_back();
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) faces.back().push_back(std::size_t(v));
  }
  return py::make_tuple(points_array(points), index_array(faces, 3));
}

void write_obj(const std::string& path, const Mesh_arrays& m)
{
  PP::IO::write_file_atomically(path, [&](std::ostream& out) { PP::IO::write_parameterized_obj(out, m.obj); });
}

py::ssize_t face_degree(const Mesh_arrays& m, py::ssize_t otherwise)
{
  return m.obj.faces.empty() ? otherwise : py::ssize_t(m.obj.faces.front().size());
}

} // namespace

PYBIND11_MODULE(penner_parameterization, m)
{
  m.doc() = "Feature-aligned seamless parameterization in Penner coordinates (CGAL Penner_parameterization; manual, "
            "section PennerPython)";
  static py::exception<Parameterization_failure> failure_type(m, "ParameterizationError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const PP::Input_error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Parameterization_failure& e) {
      // the exception carries the run's report as its `report` attribute
      py::object error = py::handle(failure_type.ptr())(e.what());
      error.attr("report") = to_python(e.report);
      PyErr_SetObject(failure_type.ptr(), error.ptr());
    }
  });

  py::class_<Quad_result>(m, "QuadMesh", "The quad mesh of a run with quads=True (manual, section PennerQuadMesh)")
    .def_property_readonly("V", [](const Quad_result& q) { return points_array(q.mesh.obj.vertices); }, "(n, 3) vertex positions")
    .def_property_readonly("F", [](const Quad_result& q) { return index_array(q.mesh.obj.faces, face_degree(q.mesh, 4)); },
                           "(m, 4) quads, counter-clockwise")
    .def_property_readonly("UV", [](const Quad_result& q) { return uv_array(q.mesh.obj.uv); }, "integer-grid coordinates")
    .def_property_readonly("FUV", [](const Quad_result& q) { return index_array(q.mesh.obj.face_uv, face_degree(q.mesh, 4)); },
                           "(m, 4) rows of UV for the corners of each quad")
    .def_property_readonly("feature_edges", [](const Quad_result& q) { return edge_group(q.mesh, 0); }, "(k, 2) quad edges on features")
    .def_property_readonly("face_map", [](const Quad_result& q) { return vector_array(q.mesh.face_map); },
                           "the input face that holds each quad's center");

  py::class_<Result>(m, "Parameterization", "What parameterize() returns")
    .def_property_readonly("V", [](const Result& r) { return points_array(r.mesh.obj.vertices); }, "(n, 3) vertex positions of the output mesh")
    .def_property_readonly("F", [](const Result& r) { return index_array(r.mesh.obj.faces, 3); }, "(m, 3) triangles of the output mesh")
    .def_property_readonly("UV", [](const Result& r) { return uv_array(r.mesh.obj.uv); },
                           "(k, 2) uv values, one per distinct (vertex, uv) pair")
    .def_property_readonly("FUV", [](const Result& r) { return index_array(r.mesh.obj.face_uv, 3); },
                           "(m, 3) rows of UV for the corners of each face (libigl's convention)")
    .def_property_readonly("face_map", [](const Result& r) { return vector_array(r.mesh.face_map); }, "the input face of each output face")
    .def_property_readonly("hard_edges", [](const Result& r) { return edge_group(r.mesh, 0); },
                           "(k, 2) vertex pairs of the hard feature edges, each on an iso-line")
    .def_property_readonly("soft_edges", [](const Result& r) { return edge_group(r.mesh, 1); },
                           "(k, 2) vertex pairs of the soft feature edges the map aligned")
    .def_readonly("status", &Result::status, "'parameterized', or 'above_tolerance' (valid, an error above 1e-10)")
    .def_readonly("report", &Result::report, "the tool's JSON report as a dict")
    .def_readonly("quads", &Result::quads, "the QuadMesh with quads=True, else None");

  m.def(
    "parameterize",
    [](const py::array& V, const py::array& F, py::object features, double feature_angle, py::object cones,
       const std::string& precision, bool optimize, bool simplify, int optimization_steps, int refinement_rounds,
       bool input_refinement, bool repair, std::size_t min_component_faces, bool quads, double quad_size, py::object progress,
       double weld_tolerance) {
      Run_options o;
      o.features = std::move(features);
      o.feature_angle = feature_angle;
      o.cones = std::move(cones);
      o.precision = precision;
      o.optimize = optimize;
      o.simplify = simplify;
      o.optimization_steps = optimization_steps;
      o.refinement_rounds = refinement_rounds;
      o.input_refinement = input_refinement;
      o.repair = repair;
      o.min_component_faces = min_component_faces;
      o.weld_tolerance = weld_tolerance;
      o.quads = quads;
      o.quad_size = quad_size;
      o.progress = std::move(progress);
      return parameterize(V, F, o);
    },
    py::arg("V"), py::arg("F"), py::arg("features") = "auto", py::arg("feature_angle") = 60., py::arg("cones") = py::none(),
    py::arg("precision") = "auto", py::arg("optimize") = true, py::arg("simplify") = true, py::arg("optimization_steps") = -1,
    py::arg("refinement_rounds") = -1, py::arg("input_refinement") = true, py::arg("repair") = false,
    py::arg("min_component_faces") = 0, py::arg("quads") = false, py::arg("quad_size") = 0., py::arg("progress") = py::none(),
    py::arg("weld_tolerance") = PP::Input_repair_options().weld_tolerance,
    "The feature-aligned seamless parameterization of the triangle mesh (V, F), as penner_parameterize computes it: "
    "features 'auto' (sharp edges at feature_angle degrees, cleaned), None or 'none', or a (k, 2) array of vertex "
    "pairs; cones: one target angle per vertex (radians, positive multiples of pi/2) with features=None; precision "
    "'auto', 'double' or 'high'; optimization_steps and refinement_rounds -1 for the defaults; quads=True goes on to "
    "the quad mesh (quad_size 0: about half as many quads as faces); progress(stage, step), called at every stage "
    "(step None) and solver step, stops the run by returning False; with repair=True, points closer than weld_tolerance "
    "times the bounding-box diagonal are welded first. Raises ValueError on invalid input and "
    "ParameterizationError, with the run's report as its `report`, when no map is found.");
  m.def("read_mesh", &read_mesh, py::arg("path"), py::arg("repair") = false, py::arg("min_component_faces") = 0,
        py::arg("weld_tolerance") = PP::Input_repair_options().weld_tolerance,
        "(V, F) of a mesh file (.off, .obj, .ply, .stl), read and validated as penner_parameterize reads its input; "
        "raises ValueError naming the problem");
  m.def(
    "data_file_path", [](const std::string& name) { return CGAL::data_file_path(name); }, py::arg("name"),
    "the path of a file of CGAL's data set, as CGAL::data_file_path() gives it: under $CGAL_DATA_DIR when set, "
    "else where the package's build found the data set");
  m.def(
    "write_obj", [](const std::string& path, const Result& r) { write_obj(path, r.mesh); }, py::arg("path"), py::arg("result"),
    "writes the map as penner_parameterize writes it: v, vt, f v/vt, and the hard then the aligned soft feature edges as l lines");
  m.def(
    "write_obj", [](const std::string& path, const Quad_result& q) { write_obj(path, q.mesh); }, py::arg("path"), py::arg("quads"),
    "writes the quad mesh as penner_parameterize --quads writes it");
}
