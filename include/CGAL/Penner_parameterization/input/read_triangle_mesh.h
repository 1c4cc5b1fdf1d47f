// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INPUT_READ_TRIANGLE_MESH_H
#define CGAL_PENNER_PARAMETERIZATION_INPUT_READ_TRIANGLE_MESH_H

#include <CGAL/Penner_parameterization/input/Input_error.h>
#include <CGAL/Penner_parameterization/input/mesh_statistics.h>
#include <CGAL/Penner_parameterization/internal/compiled_library.h>
#include <CGAL/Penner_parameterization/internal/input/diagnose_text_mesh.h>
#include <CGAL/Penner_parameterization/internal/input/read_text_off.h>
#include <CGAL/Penner_parameterization/internal/input/weld_close_points.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Kernel_traits.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <functional>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationInput
/// What `read_triangle_mesh()` did to the file's content besides reading it.
struct Input_notices
{
  /// polygonal faces (more than three vertices) that were triangulated
  std::size_t triangulated_polygons = 0;
  /// vertices referenced by no face, dropped
  std::size_t isolated_vertices_removed = 0;
  /// faces whose orientation was flipped to make the surface consistently oriented
  bool reoriented = false;
  /// what the repair of `Input_repair_options` changed (all 0 without it)
  struct Repair
  {
    bool ran = false;
    std::size_t welded_points = 0;        ///< points within `Input_repair_options::weld_tolerance` of an earlier one, moved onto it
    double weld_distance = 0.;            ///< that tolerance times the bounding-box diagonal
    std::size_t merged_points = 0;        ///< duplicate and isolated points removed (`repair_polygon_soup()`, after the weld)
    std::size_t removed_polygons = 0;     ///< invalid and duplicate polygons removed (`repair_polygon_soup()`)
    std::size_t removed_degenerate = 0;   ///< zero-area triangles removed (exact predicate)
    std::size_t reoriented_faces = 0;     ///< faces turned round to orient the surface (`orient_polygon_soup()`)
    std::size_t duplicated_points = 0;    ///< points duplicated to make edges and vertices manifold (`orient_polygon_soup()`)
    std::size_t duplicated_vertices = 0;  ///< further non-manifold vertices split (`duplicate_non_manifold_vertices()`)
    std::size_t removed_components = 0;   ///< components below `Input_repair_options::min_component_faces`
    /// face counts of the components kept, largest first (after the repair; only when there are several)
    std::vector<std::size_t> component_faces;
  } repair;
  /// one human-readable line per notice
  std::vector<std::string> messages;
};

/// \ingroup PkgPennerParameterizationInput
/// Opt-in repair of a polygon soup before validation, as the paper's data pipeline does with its
/// inputs (section 8): points closer than `weld_tolerance` welded, CGAL's `repair_polygon_soup()`
/// (duplicate points merged, invalid and duplicate polygons removed), zero-area triangles removed, `orient_polygon_soup()` (orientation made
/// consistent, points duplicated where an edge has more than two faces or a vertex several fans),
/// `duplicate_non_manifold_vertices()` on the mesh, and optionally the removal of small components.
/// Every change is counted in `Input_notices::repair` and given a notice line.
struct Input_repair_options
{
  bool repair = false;
  /// with `repair`, points closer than this fraction of the bounding-box diagonal are welded before the
  /// soup is repaired (0: only equal points merge). The default, 2^-36 (about 1.5e-11), is 2^16 times
  /// the spacing of doubles at the size of the model: it welds the copies of a corner that an exporter
  /// wrote apart after transforming each face on its own, and no two vertices of a real mesh.
  double weld_tolerance = 1. / 68719476736.; // 2^-36
  /// with `repair`, connected components with fewer faces than this are dropped (0: none)
  std::size_t min_component_faces = 0;
};

namespace internal {

inline std::string lower_extension(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return std::string();
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

inline std::string edge_name(std::size_t a, std::size_t b)
{
  return "(" + std::to_string(std::min(a, b)) + ", " + std::to_string(std::max(a, b)) + ")";
}

// Checks that a triangle soup is an oriented 2-manifold (possibly with boundary) and fixes the
// orientation when a consistent one exists. Throws Input_error naming the first offending element.
template <class Point>
void check_manifold_soup(std::vector<Point>& points, std::vector<std::vector<std::size_t>>& triangles,
                         Input_notices& notices)
{
  // Sorted (min, max, face, direction) records group the faces of each undirected edge.
  struct Edge_use { std::size_t a, b, face; bool forward; };
  std::vector<Edge_use> uses;
  uses.reserve(3 * triangles.size());
  for (std::size_t f = 0; f < triangles.size(); ++f)
    for (int j = 0; j < 3; ++j) {
      const std::size_t a = triangles[f][j], b = triangles[f][(j + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), f, a < b});
    }
  std::sort(uses.begin(), uses.end(), [](const Edge_use& x, const Edge_use& y) {
    return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.face < y.face);
  });
  bool consistent = true;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b) ++j;
    if (j - i > 2)
      throw Input_error("non-manifold edge " + edge_name(uses[i].a, uses[i].b) + " shared by " +
                        std::to_string(j - i) + " faces (first: face " + std::to_string(uses[i].face) + ")");
    if (j - i == 2 && uses[i].forward == uses[i + 1].forward) consistent = false;
    i = j;
  }

  // A vertex is manifold when its incident faces form a single fan, i.e. they are connected through
  // the edges at the vertex. Valences are small, so a local union-find over the fan suffices.
  std::vector<std::vector<std::size_t>> vertex_faces(points.size());
  for (std::size_t f = 0; f < triangles.size(); ++f)
    for (std::size_t v : triangles[f]) vertex_faces[v].push_back(f);
  std::vector<std::size_t> parent;
  for (std::size_t v = 0; v < points.size(); ++v) {
    const std::vector<std::size_t>& faces = vertex_faces[v];
    if (faces.size() < 2) continue;
    parent.resize(faces.size());
    for (std::size_t i = 0; i < faces.size(); ++i) parent[i] = i;
    auto find = [&parent](std::size_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    auto shares_edge_at_v = [&](std::size_t f, std::size_t g) {
      for (std::size_t w : triangles[f])
        if (w != v && std::find(triangles[g].begin(), triangles[g].end(), w) != triangles[g].end()) return true;
      return false;
    };
    std::size_t fans = faces.size();
    for (std::size_t i = 0; i < faces.size(); ++i)
      for (std::size_t k = i + 1; k < faces.size(); ++k)
        if (shares_edge_at_v(faces[i], faces[k])) {
          const std::size_t ri = find(i), rk = find(k);
          if (ri != rk) { parent[ri] = rk; --fans; }
        }
    if (fans > 1)
      throw Input_error("non-manifold vertex " + std::to_string(v) + " (its faces form " + std::to_string(fans) +
                        " separate fans)");
  }

  if (!consistent) {
    const std::size_t before = points.size();
    const bool oriented = CGAL::Polygon_mesh_processing::orient_polygon_soup(points, triangles);
    if (!oriented || points.size() != before)
      throw Input_error("the surface is not orientable (no consistent face orientation exists)");
    notices.reoriented = true;
    notices.messages.push_back("some faces were reoriented to make the surface consistently oriented");
  }
}

} // namespace internal

/// \ingroup PkgPennerParameterizationInput
/// builds `mesh` from a polygon soup (`points`, and `polygons` as indices into it) with the checks and
/// the optional repair of `read_triangle_mesh()`, which reads a file and calls it; a program that has
/// its mesh as arrays (the Python module, say) gets the same validation and the same messages.
/// `source` names the input in the messages (`read_triangle_mesh()` gives the file name in quotes).
/// Without the repair, `vertex_index`, when given, gets for each point its vertex in `mesh` (isolated
/// points are dropped: `std::size_t(-1)`); with it, the repair merges and duplicates points and
/// `vertex_index` is left empty.
///
/// \throws Input_error with a one-line message naming the problem and the first offending element.
/// On error `mesh` is left empty.
template <class Point>
Input_notices make_triangle_mesh(std::vector<Point> points, std::vector<std::vector<std::size_t>> polygons,
                                 CGAL::Surface_mesh<Point>& mesh, const Input_repair_options& options = Input_repair_options(),
                                 const std::string& source = "the mesh", std::vector<std::size_t>* vertex_index = nullptr)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Kernel = typename CGAL::Kernel_traits<Point>::Kernel;
  mesh.clear();
  if (vertex_index) vertex_index->clear();
  Input_notices notices;
  if (polygons.empty()) throw Input_error(source + " contains no faces");
  for (std::size_t v = 0; v < points.size(); ++v)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(CGAL::to_double(points[v][k])))
        throw Input_error("vertex " + std::to_string(v) + " has a non-finite coordinate");
  for (std::size_t f = 0; f < polygons.size(); ++f)
    for (std::size_t v : polygons[f])
      if (v >= points.size())
        throw Input_error("face " + std::to_string(f) + " uses vertex index " + std::to_string(v) +
                          " out of range [0, " + std::to_string(points.size()) + ")");
  if (options.repair) {
    notices.repair.ran = true;
    const internal::Weld_report weld = internal::weld_close_points(points, polygons, options.weld_tolerance);
    notices.repair.welded_points = weld.welded_points;
    notices.repair.weld_distance = weld.distance;
    const std::size_t points_before = points.size(), polygons_before = polygons.size();
    PMP::repair_polygon_soup(points, polygons);
    // (the count includes isolated points, which repair_polygon_soup drops too)
    notices.repair.merged_points = points_before - points.size();
    notices.repair.removed_polygons = polygons_before - polygons.size();
    if (polygons.empty()) throw Input_error(source + " has no valid face left after the repair");
  }
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    if (polygons[f].size() < 3)
      throw Input_error("face " + std::to_string(f) + " has fewer than 3 vertices");
    std::vector<std::size_t> sorted = polygons[f];
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      throw Input_error("face " + std::to_string(f) + " is degenerate (it repeats a vertex)");
  }

  // Triangulate polygonal faces one by one, so that each triangle knows the face it came from.
  std::vector<std::vector<std::size_t>> triangles;
  std::vector<std::size_t> source_face;
  triangles.reserve(polygons.size());
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const std::vector<std::size_t>& polygon = polygons[f];
    if (polygon.size() == 3) {
      triangles.push_back(polygon);
      source_face.push_back(f);
      continue;
    }
    std::vector<Point> polyline;
    for (std::size_t v : polygon) polyline.push_back(points[v]);
    std::vector<CGAL::Triple<int, int, int>> patch;
    CGAL::Polygon_mesh_processing::triangulate_hole_polyline(polyline, std::back_inserter(patch));
    if (patch.size() != polygon.size() - 2)
      throw Input_error("face " + std::to_string(f) + " (a polygon with " + std::to_string(polygon.size()) +
                        " vertices) could not be triangulated");
    for (const auto& t : patch) {
      triangles.push_back({polygon[t.first], polygon[t.second], polygon[t.third]});
      source_face.push_back(f);
    }
    ++notices.triangulated_polygons;
  }
  if (notices.triangulated_polygons > 0)
    notices.messages.push_back(std::to_string(notices.triangulated_polygons) +
                               " polygonal faces were triangulated");

  // Zero area means the three corners are collinear (or coincide); decided with exact predicates.
  typename Kernel::Collinear_3 collinear = Kernel().collinear_3_object();
  std::size_t kept = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (collinear(points[triangles[t][0]], points[triangles[t][1]], points[triangles[t][2]])) {
      const std::size_t f = source_face[t];
      if (options.repair) {
        ++notices.repair.removed_degenerate;
        continue;
      }
      throw Input_error("face " + std::to_string(f) + (polygons[f].size() > 3 ? " (after triangulation)" : "") +
                        " is degenerate (zero area)");
    }
    triangles[kept] = triangles[t];
    source_face[kept++] = source_face[t];
  }
  triangles.resize(kept);
  source_face.resize(kept);
  if (triangles.empty()) throw Input_error(source + " has no valid face left after the repair");

  if (options.repair) {
    const std::size_t before = points.size();
    const std::vector<std::vector<std::size_t>> unoriented = triangles;
    PMP::orient_polygon_soup(points, triangles);
    notices.repair.duplicated_points = points.size() - before;
    // a face turned round has its vertices in the other cyclic order (duplicated points aside)
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const auto& a = unoriented[t];
      const auto& b = triangles[t];
      bool same = false;
      for (int r = 0; r < 3 && !same; ++r) same = a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3];
      bool reversed = false;
      for (int r = 0; r < 3 && !reversed; ++r) reversed = a[0] == b[r] && a[1] == b[(r + 2) % 3] && a[2] == b[(r + 1) % 3];
      if (reversed && !same) ++notices.repair.reoriented_faces;
    }
    notices.reoriented = notices.repair.reoriented_faces > 0;
  } else {
    internal::check_manifold_soup(points, triangles, notices);
  }

  // Drop isolated vertices, keeping the order of the others.
  std::vector<std::size_t> new_index(points.size(), std::size_t(-1));
  for (const auto& t : triangles)
    for (std::size_t v : t) new_index[v] = 0;
  std::vector<Point> used_points;
  for (std::size_t v = 0; v < points.size(); ++v)
    if (new_index[v] == 0) {
      new_index[v] = used_points.size();
      used_points.push_back(points[v]);
    }
  if (vertex_index) *vertex_index = options.repair ? std::vector<std::size_t>() : new_index;
  notices.isolated_vertices_removed = points.size() - used_points.size();
  if (notices.isolated_vertices_removed > 0) {
    for (auto& t : triangles)
      for (std::size_t& v : t) v = new_index[v];
    notices.messages.push_back(std::to_string(notices.isolated_vertices_removed) +
                               " isolated vertices were dropped");
  }

  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(used_points, triangles, mesh);
  if (mesh.number_of_faces() != triangles.size() || !CGAL::is_valid_polygon_mesh(mesh)) {
    mesh.clear();
    throw Input_error(source + " could not be turned into a valid halfedge mesh");
  }
  if (options.repair) {
    notices.repair.duplicated_vertices = PMP::duplicate_non_manifold_vertices(mesh);
    if (options.min_component_faces > 0) {
      notices.repair.removed_components = PMP::keep_large_connected_components(mesh, options.min_component_faces);
      mesh.collect_garbage();
      if (mesh.is_empty()) throw Input_error(source + ": every component has fewer than " +
                                             std::to_string(options.min_component_faces) + " faces");
    }
    const Mesh_statistics components = compute_mesh_statistics(mesh);
    if (components.components.size() > 1) {
      for (const Component_statistics& c : components.components) notices.repair.component_faces.push_back(c.faces);
      std::sort(notices.repair.component_faces.begin(), notices.repair.component_faces.end(), std::greater<std::size_t>());
    }
    const Input_notices::Repair& r = notices.repair;
    auto note = [&](std::size_t n, const char* what) {
      if (n > 0) notices.messages.push_back("repair: " + std::to_string(n) + " " + what);
    };
    if (r.welded_points > 0) {
      std::ostringstream line;
      line.precision(3);
      line << "repair: " << r.welded_points << " points welded onto a point within " << r.weld_distance << " ("
           << options.weld_tolerance << " of the bounding-box diagonal)";
      notices.messages.push_back(line.str());
    }
    note(r.merged_points, "duplicate or isolated points removed");
    note(r.removed_polygons, "invalid or duplicate faces removed");
    note(r.removed_degenerate, "zero-area faces removed");
    note(r.reoriented_faces, "faces reoriented");
    note(r.duplicated_points, "points duplicated to split non-manifold edges and vertices or to orient the surface");
    note(r.duplicated_vertices, "non-manifold vertices split");
    note(r.removed_components, "small components removed");
    if (!r.component_faces.empty()) {
      // a small part (an eye, a screw) is mapped on its own and may need its own cones; say what the
      // mesh holds so that the user can drop it (manual, section PennerFailures)
      std::ostringstream line;
      line << "repair: " << r.component_faces.size() << " components kept, with";
      const std::size_t shown = (std::min)(r.component_faces.size(), std::size_t(8));
      for (std::size_t i = 0; i < shown; ++i) line << (i ? ", " : " ") << r.component_faces[i];
      if (shown < r.component_faces.size())
        line << ", ... and " << r.component_faces.back() << " (smallest)";
      line << " faces";
      if (r.component_faces.back() < r.component_faces.front())
        line << " (--min-component-faces N drops those below N faces)";
      notices.messages.push_back(line.str());
    }
    if (notices.messages.empty() || notices.messages.back().rfind("repair:", 0) != 0)
      notices.messages.push_back("repair: nothing to repair");
  }
  return notices;
}

/// \ingroup PkgPennerParameterizationInput
/// reads a mesh file (OFF, OBJ, PLY or STL, through `CGAL::IO`) into `mesh` and validates it for the
/// parameterization: finite coordinates, face indices in range, a 2-manifold oriented surface, no
/// degenerate (zero-area, tested with exact predicates) face. Polygonal faces are triangulated and
/// isolated vertices are dropped; both are reported in the returned notices. Several connected
/// components and boundaries are accepted.
///
/// \throws Input_error with a one-line message naming the problem and the first offending element.
/// On error `mesh` is left empty.
/// With `options.repair`, the soup is repaired first (see `Input_repair_options`): non-manifold edges
/// and vertices, inconsistent orientation, duplicate points and faces and zero-area faces no longer
/// fail but are mended and reported.
template <class Point>
Input_notices read_triangle_mesh(const std::string& path, CGAL::Surface_mesh<Point>& mesh,
                                 const Input_repair_options& options = Input_repair_options())
{
  mesh.clear();
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw Input_error("cannot open '" + path + "' (missing or unreadable file)");
    if (probe.peek() == std::ifstream::traits_type::eof()) throw Input_error("'" + path + "' is empty");
  }
  const std::string ext = internal::lower_extension(path);
  if (ext != "off" && ext != "obj" && ext != "ply" && ext != "stl")
    throw Input_error("'" + path + "': unsupported file extension '" + ext + "' (expected .off, .obj, .ply or .stl)");

  // what CGAL's readers would meet with undefined behaviour is rejected before they run
  if (ext == "ply") {
    const std::string problem = internal::describe_ply_header_problem(path);
    if (!problem.empty()) throw Input_error("cannot read '" + path + "': " + problem);
  }
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  internal::Text_off_result off = internal::Text_off_result::not_text_off;
  if (ext == "off") {
    std::string problem;
    off = internal::read_text_off(path, points, polygons, problem);
    if (off == internal::Text_off_result::failed) throw Input_error("cannot read '" + path + "': " + problem);
  }
  if (off == internal::Text_off_result::not_text_off) {
    bool read_ok = false;
    {
      // CGAL's readers print their own diagnostics to std::cerr; keep them out of our one-line error.
      std::ostringstream silenced;
      std::streambuf* saved = std::cerr.rdbuf(silenced.rdbuf());
      read_ok = CGAL::IO::read_polygon_soup(path, points, polygons);
      std::cerr.rdbuf(saved);
    }
    if (!read_ok)
      throw Input_error("cannot read '" + path + "': " +
                        (ext == "obj" ? internal::describe_obj_problem(path) : std::string("malformed or truncated file")));
  }

  return make_triangle_mesh(std::move(points), std::move(polygons), mesh, options, "'" + path + "'");
}

#ifdef CGAL_PENNER_PARAMETERIZATION_COMPILED
// compiled in CGAL::Penner_parameterization_compiled (internal/compiled_library.h)
extern template Input_notices read_triangle_mesh<internal::compiled::Point>(const std::string&, internal::compiled::Mesh&,
                                                                     const Input_repair_options&);
extern template Input_notices make_triangle_mesh<internal::compiled::Point>(std::vector<internal::compiled::Point>,
                                                                     std::vector<std::vector<std::size_t>>, internal::compiled::Mesh&,
                                                                     const Input_repair_options&, const std::string&,
                                                                     std::vector<std::size_t>*);
#endif

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INPUT_READ_TRIANGLE_MESH_H
