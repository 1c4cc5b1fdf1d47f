// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_IO_WRITE_PARAMETERIZED_OBJ_H
#define CGAL_PENNER_PARAMETERIZATION_IO_WRITE_PARAMETERIZED_OBJ_H

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/layout/refined_mesh_property_maps.h>
#include <CGAL/Penner_parameterization/validation/validate_parameterization.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <map>
#include <ostream>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace IO {

/// \ingroup PkgPennerParameterizationIO
/// writes a triangle mesh with a per-corner uv map (the uv of `target(h)` in `face(h)`) as OBJ:
/// `v` lines, one `vt` per distinct (vertex, uv) pair so that corners on one side of a seam share
/// their texture vertex, `f v/vt` lines, then the feature edges (CGAL's `e:is_feature`, when present)
/// as `l` lines. Indices are 1-based; coordinates have 17 significant digits.
/// With `alignment` measured per input edge (`Parameterization_validation::per_input_edge`), the
/// `l` lines are the aligned features only: the hard edges, then the met soft edges, each group after
/// a comment line; the misaligned soft edges are left out.
template <typename P, typename UVMap>
void write_parameterized_obj(std::ostream& out, const CGAL::Surface_mesh<P>& mesh, UVMap uv,
                             const Parameterization_validation* alignment = nullptr)
{
  using Mesh = CGAL::Surface_mesh<P>;
  out.precision(17);
  out << "# seamless parameterization written by CGAL Penner_parameterization\n";
  std::vector<std::size_t> index(mesh.num_vertices(), 0);
  std::size_t next = 1;
  for (typename Mesh::Vertex_index v : mesh.vertices()) {
    index[v.idx()] = next++;
    const P& p = mesh.point(v);
    out << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  }
  std::vector<std::size_t> texture(mesh.num_halfedges(), 0);
  std::size_t next_texture = 1;
  for (typename Mesh::Vertex_index v : mesh.vertices()) {
    std::map<std::pair<double, double>, std::size_t> seen;
    for (typename Mesh::Halfedge_index h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      if (mesh.is_border(h)) continue;
      const auto q = get(uv, h);
      const std::pair<double, double> key(CGAL::to_double(q.x()), CGAL::to_double(q.y()));
      auto it = seen.find(key);
      if (it == seen.end()) {
        it = seen.emplace(key, next_texture++).first;
        out << "vt " << key.first << " " << key.second << "\n";
      }
      texture[h.idx()] = it->second;
    }
  }
  for (typename Mesh::Face_index f : mesh.faces()) {
    out << "f";
    for (typename Mesh::Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
      out << " " << index[mesh.target(h).idx()] << "/" << texture[h.idx()];
    out << "\n";
  }
  const auto feature = mesh.template property_map<typename Mesh::Edge_index, bool>(Feature_property_names::feature);
  const auto input_edge = mesh.template property_map<typename Mesh::Edge_index, std::size_t>(Refined_mesh_property_names::input_edge);
  if (feature.second && alignment && alignment->per_input_edge && input_edge.second) {
    std::map<std::size_t, const Parameterization_validation::Feature_edge_alignment*> by_edge;
    for (const auto& a : alignment->feature_edge_alignments) by_edge[a.input_edge] = &a;
    for (const bool hard : {true, false}) {
      out << (hard ? "# hard feature edges\n" : "# soft feature edges aligned to the tolerance\n");
      for (typename Mesh::Edge_index e : mesh.edges()) {
        if (!get(feature.first, e)) continue;
        const auto it = by_edge.find(get(input_edge.first, e));
        if (it == by_edge.end() || it->second->hard != hard || (!hard && !(it->second->error <= alignment->tolerance))) continue;
        out << "l " << index[mesh.vertex(e, 0).idx()] << " " << index[mesh.vertex(e, 1).idx()] << "\n";
      }
    }
  } else if (feature.second) {
    out << "# feature edges\n";
    for (typename Mesh::Edge_index e : mesh.edges())
      if (get(feature.first, e))
        out << "l " << index[mesh.vertex(e, 0).idx()] << " " << index[mesh.vertex(e, 1).idx()] << "\n";
  }
}

/// \ingroup PkgPennerParameterizationIO
/// writes, one a line, the input face of every face of a refined mesh (its `f:penner_input_face`
/// property), in face order: the map from the output faces to the input faces.
template <typename P>
void write_face_map(std::ostream& out, const CGAL::Surface_mesh<P>& mesh)
{
  using Mesh = CGAL::Surface_mesh<P>;
  bool found = false;
  const auto input_face = internal::find_refined_mesh_property<typename Mesh::Face_index, std::size_t>(
    mesh, Refined_mesh_property_names::input_face, found);
  if (!found) throw std::invalid_argument("write_face_map: the mesh has no input-face property");
  for (typename Mesh::Face_index f : mesh.faces()) out << get(input_face, f) << "\n";
}

} // namespace IO
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_IO_WRITE_PARAMETERIZED_OBJ_H
