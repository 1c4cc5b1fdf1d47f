// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FIELD_PRESCRIBED_CONES_H
#define CGAL_PENNER_PARAMETERIZATION_FIELD_PRESCRIBED_CONES_H

#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/input/Input_error.h>
#include <CGAL/Penner_parameterization/internal/field/face_frames.h>
#include <CGAL/Penner_parameterization/internal/input/diagnose_text_mesh.h>

#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationField
/// reads target cone angles from `in`, one per vertex in the vertex order of the input (radians; blank
/// lines and `#` comments are skipped); `source_name` names the input in the messages. Vertices past
/// the end (added by refinement) are flat: 2π inside, π on the boundary.
/// \throws Input_error on an unreadable line, a value that is not a positive multiple of π/2 (to 1e-6),
/// more values than vertices, fewer values than `number_of_input_vertices`.
inline std::vector<double> parse_cone_angles(std::istream& in, const std::string& source_name,
                                             std::size_t number_of_input_vertices)
{
  std::vector<double> angles;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string token, extra;
    if (!(words >> token)) continue;
    double value = 0.;
    if (!internal::parse_finite_double(token, value) || (words >> extra))
      throw Input_error(source_name + ", line " + std::to_string(line_number) + ": expected one angle, got '" + line + "'");
    const double quarters = value / (CGAL_PI / 2);
    if (std::abs(quarters - std::round(quarters)) > 1e-6 || std::round(quarters) < 1)
      throw Input_error(source_name + ", line " + std::to_string(line_number) + ": " + token + " is not a positive multiple of pi/2");
    angles.push_back(value);
  }
  if (angles.size() != number_of_input_vertices)
    throw Input_error(source_name + " has " + std::to_string(angles.size()) + " angles for " +
                      std::to_string(number_of_input_vertices) + " vertices");
  return angles;
}

/// \ingroup PkgPennerParameterizationField
/// `parse_cone_angles()` of the file `path`.
/// \throws Input_error when the file cannot be opened, and as `parse_cone_angles()`.
inline std::vector<double> read_cone_angles(const std::string& path, std::size_t number_of_input_vertices)
{
  std::ifstream in(path);
  if (!in) throw Input_error("cannot open cone file '" + path + "'");
  return parse_cone_angles(in, "cone file '" + path + "'", number_of_input_vertices);
}

/// \ingroup PkgPennerParameterizationField
/// builds the angle part of a holonomy signature from prescribed vertex angles on a mesh without
/// features (boundary vertices hold one sector, bounded by the boundary), and checks Gauss–Bonnet on
/// every connected component: Σ(2π − Θ̂) over interior vertices + Σ(π − Θ̂) over boundary vertices
/// = 2π χ. Missing entries (refinement vertices) are flat.
/// \throws Input_error naming the first component that violates Gauss–Bonnet.
template <class Point>
Holonomy_signature prescribed_signature(const CGAL::Surface_mesh<Point>& mesh, const std::vector<double>& cone_angles)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  Holonomy_signature signature;
  signature.target_of_corner.assign(mesh.num_halfedges(), -1);
  const std::vector<double> angle = internal::corner_angles_at_target(mesh);
  for (auto v : mesh.vertices()) {
    Angle_target t;
    t.vertex = std::size_t(v);
    t.is_sector = mesh.is_border(v);
    typename Mesh::Halfedge_index first = mesh.halfedge(v);
    if (t.is_sector) // start at the boundary edge whose face is the sector's first face
      for (auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh))
        if (!mesh.is_border(h) && mesh.is_border(mesh.edge(h))) first = h;
    t.first_halfedge = std::size_t(first);
    for (auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      if (mesh.is_border(h)) continue;
      t.input_angle += angle[std::size_t(h)];
      signature.target_of_corner[std::size_t(h)] = int(signature.targets.size());
    }
    const double target = std::size_t(v) < cone_angles.size() ? cone_angles[std::size_t(v)] : (t.is_sector ? CGAL_PI : 2 * CGAL_PI);
    t.quarter_turns = t.field_quarter_turns = int(std::lround(target / (CGAL_PI / 2)));
    t.raw_angle = target;
    signature.targets.push_back(t);
  }

  // Gauss–Bonnet per component, in quarter turns to stay exact: Σ(4 − k) inside + Σ(2 − k) on the
  // boundary = 4 χ.
  std::vector<int> component(mesh.num_vertices(), -1);
  int components = 0;
  for (auto seed : mesh.vertices()) {
    if (component[std::size_t(seed)] >= 0) continue;
    std::vector<typename Mesh::Vertex_index> stack(1, seed);
    component[std::size_t(seed)] = components;
    long vertices = 0, half_edges = 0, faces3 = 0, curvature = 0;
    while (!stack.empty()) {
      const auto v = stack.back();
      stack.pop_back();
      ++vertices;
      const Angle_target& t = signature.targets[std::size_t(v)];
      curvature += (t.is_sector ? 2 : 4) - t.quarter_turns;
      for (auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
        ++half_edges;
        if (!mesh.is_border(h)) ++faces3;
        const auto w = mesh.source(h);
        if (component[std::size_t(w)] < 0) {
          component[std::size_t(w)] = components;
          stack.push_back(w);
        }
      }
    }
    const long euler = vertices - half_edges / 2 + faces3 / 3;
    if (curvature != 4 * euler)
      throw Input_error("the prescribed cone angles violate Gauss-Bonnet on the component of vertex " +
                        std::to_string(std::size_t(seed)) + ": total curvature " + std::to_string(curvature) +
                        " pi/2 instead of 2 pi x " + std::to_string(euler) + " = " + std::to_string(4 * euler) + " pi/2");
    ++components;
  }
  return signature;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_FIELD_PRESCRIBED_CONES_H
