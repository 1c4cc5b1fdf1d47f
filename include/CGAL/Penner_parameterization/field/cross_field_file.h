// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FIELD_CROSS_FIELD_FILE_H
#define CGAL_PENNER_PARAMETERIZATION_FIELD_CROSS_FIELD_FILE_H

#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/input/Input_error.h>

#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdio>
#include <istream>
#include <ostream>
#include <string>

namespace CGAL {
namespace Penner_parameterization {

// The field file stores what cannot be recomputed from the mesh: per face the position of the
// reference halfedge in the face (0: halfedge(f), 1: its next, 2: its previous) and θ, per edge the
// period jump. Transports, rotations and corner angles are recomputed on reading, so a field written
// and read back yields the same holonomy signature (θ is written with 17 significant digits).

/// \ingroup PkgPennerParameterizationField
/// writes `field` in the text format read by `read_cross_field()`.
template <class Point>
void write_cross_field(std::ostream& out, const CGAL::Surface_mesh<Point>& mesh, const Cross_field<Point>& field)
{
  out << "penner_cross_field 1\nfaces " << mesh.number_of_faces() << "\n";
  char buffer[64];
  for (auto f : mesh.faces()) {
    int corner = 0;
    for (auto h = mesh.halfedge(f); h != field.reference[std::size_t(f)]; h = mesh.next(h)) ++corner;
    std::snprintf(buffer, sizeof buffer, "%d %.17g\n", corner, field.theta[std::size_t(f)]);
    out << buffer;
  }
  out << "edges " << mesh.number_of_edges() << "\n";
  for (auto e : mesh.edges()) out << field.period_jump[std::size_t(e)] << "\n";
}

/// \ingroup PkgPennerParameterizationField
/// reads a field written by `write_cross_field()` for the same mesh and features; the reference of a
/// face next to a feature or boundary edge must be that edge.
/// \throws Input_error when the file does not match the mesh.
template <class Point, class EdgeIsFeatureMap>
Cross_field<Point> read_cross_field(std::istream& in, const CGAL::Surface_mesh<Point>& mesh, EdgeIsFeatureMap is_feature)
{
  std::string word;
  int version = 0;
  std::size_t count = 0;
  if (!(in >> word >> version) || word != "penner_cross_field" || version != 1)
    throw Input_error("field file: missing 'penner_cross_field 1' header");
  if (!(in >> word >> count) || word != "faces" || count != mesh.number_of_faces())
    throw Input_error("field file: expected 'faces " + std::to_string(mesh.number_of_faces()) + "'");

  // Start from the computed structure (frames, transports, corner angles) and overwrite the state.
  Cross_field<Point> field = compute_field_frames(mesh, is_feature);
  for (auto f : mesh.faces()) {
    int corner = -1;
    double theta = 0.;
    if (!(in >> corner >> theta) || corner < 0 || corner > 2 || !std::isfinite(theta))
      throw Input_error("field file: bad line for face " + std::to_string(std::size_t(f)));
    auto h = mesh.halfedge(f);
    for (int k = 0; k < corner; ++k) h = mesh.next(h);
    if (h != field.reference[std::size_t(f)])
      throw Input_error("field file: face " + std::to_string(std::size_t(f)) +
                        " has a reference that is not its feature or boundary edge, or the file is for another mesh");
    if (field.constrained[std::size_t(f)] && theta != 0.)
      throw Input_error("field file: face " + std::to_string(std::size_t(f)) + " is not aligned with its feature edge");
    field.theta[std::size_t(f)] = theta;
  }
  if (!(in >> word >> count) || word != "edges" || count != mesh.number_of_edges())
    throw Input_error("field file: expected 'edges " + std::to_string(mesh.number_of_edges()) + "'");
  for (auto e : mesh.edges()) {
    int jump = 0;
    if (!(in >> jump)) throw Input_error("field file: bad period jump for edge " + std::to_string(std::size_t(e)));
    const std::size_t i = std::size_t(e);
    field.period_jump[i] = jump;
    if (internal::is_cut_edge(mesh, is_feature, e)) {
      if (jump != 0) throw Input_error("field file: nonzero period jump on feature or boundary edge " + std::to_string(i));
      field.rotation[i] = 0.;
      continue;
    }
    const auto h = mesh.halfedge(e);
    const std::size_t f = std::size_t(mesh.face(h)), g = std::size_t(mesh.face(mesh.opposite(h)));
    field.rotation[i] = field.theta[g] - field.theta[f] - field.transport[i] + jump * (CGAL_PI / 2);
  }
  return field;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_FIELD_CROSS_FIELD_FILE_H
