// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_IO_WRITE_PARAMETERIZED_OBJ_H
#define CGAL_PENNER_PARAMETERIZATION_IO_WRITE_PARAMETERIZED_OBJ_H

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/layout/refined_mesh_property_maps.h>
#include <CGAL/Penner_parameterization/validation/validate_parameterization.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace IO {

/// \ingroup PkgPennerParameterizationIO
/// A mesh with a per-corner uv map as the arrays of its OBJ file, 0-based: what
/// `write_parameterized_obj()` writes, and what the Python module returns as `V`, `F`, `UV`, `FUV`
/// and the feature edges (manual, section PennerPython).
struct Parameterized_mesh_arrays
{
  std::vector<std::array<double, 3>> vertices;        ///< `v`, in vertex order
  std::vector<std::array<double, 2>> uv;              ///< `vt`: one per distinct (vertex, uv) pair
  std::vector<std::vector<std::size_t>> faces;        ///< `f`: vertex indices, in face order
  std::vector<std::vector<std::size_t>> face_uv;      ///< `f`: the `uv` index of each corner
  /// the `l` lines in groups, each after its comment: the hard feature edges, then the met soft
  /// ones, when the alignment is known; else one group of every feature edge
  struct Edge_group
  {
    std::string comment;
    std::vector<std::array<std::size_t, 2>> edges;
  };
  std::vector<Edge_group> edge_groups;
  bool aligned_groups = false; ///< the groups are {hard, met soft}
};

/// \ingroup PkgPennerParameterizationIO
/// the arrays of `write_parameterized_obj()` (same arguments): one uv per distinct (vertex, uv) pair,
/// so that corners on one side of a seam share it; the feature edges (CGAL's `e:is_feature`, when
/// present) with `alignment` measured per input edge (`Parameterization_validation::per_input_edge`)
/// the aligned ones only, the hard edges and then the met soft edges (the misaligned soft edges are
/// left out).
template <typename P, typename UVMap>
Parameterized_mesh_arrays parameterized_mesh_arrays(const CGAL::Surface_mesh<P>& mesh, UVMap uv,
                                                    const Parameterization_validation* alignment = nullptr)
{
  using Mesh = CGAL::Surface_mesh<P>;
  Parameterized_mesh_arrays a;
  std::vector<std::size_t> index(mesh.num_vertices(), 0);
  for (typename Mesh::Vertex_index v : mesh.vertices()) {
    index[v.idx()] = a.vertices.size();
    const P& p = mesh.point(v);
    a.vertices.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  }
  std::vector<std::size_t> texture(mesh.num_halfedges(), 0);
  for (typename Mesh::Vertex_index v : mesh.vertices()) {
    std::map<std::pair<double, double>, std::size_t> seen;
    for (typename Mesh::Halfedge_index h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      if (mesh.is_border(h)) continue;
      const auto q = get(uv, h);
      const std::pair<double, double> key(CGAL::to_double(q.x()), CGAL::to_double(q.y()));
      auto it = seen.find(key);
      if (it == seen.end()) {
        it = seen.emplace(key, a.uv.size()).first;
        a.uv.push_back({key.first, key.second});
      }
      texture[h.idx()] = it->second;
    }
  }
  for (typename Mesh::Face_index f : mesh.faces()) {
    a.faces.emplace_back();
    a.face_uv.emplace_back();
    for (typename Mesh::Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      a.faces.back().push_back(index[mesh.target(h).idx()]);
      a.face_uv.back().push_back(texture[h.idx()]);
    }
  }
  const auto feature = mesh.template property_map<typename Mesh::Edge_index, bool>(Feature_property_names::feature);
  const auto input_edge = mesh.template property_map<typename Mesh::Edge_index, std::size_t>(Refined_mesh_property_names::input_edge);
  auto edge_of = [&](typename Mesh::Edge_index e) {
    return std::array<std::size_t, 2>{index[mesh.vertex(e, 0).idx()], index[mesh.vertex(e, 1).idx()]};
  };
  if (feature.second && alignment && alignment->per_input_edge && input_edge.second) {
    a.aligned_groups = true;
    std::map<std::size_t, const Parameterization_validation::Feature_edge_alignment*> by_edge;
    for (const auto& e : alignment->feature_edge_alignments) by_edge[e.input_edge] = &e;
    for (const bool hard : {true, false}) {
      a.edge_groups.push_back({hard ? "hard feature edges" : "soft feature edges aligned to the tolerance", {}});
      for (typename Mesh::Edge_index e : mesh.edges()) {
        if (!get(feature.first, e)) continue;
        const auto it = by_edge.find(get(input_edge.first, e));
        if (it == by_edge.end() || it->second->hard != hard || (!hard && !(it->second->error <= alignment->tolerance))) continue;
        a.edge_groups.back().edges.push_back(edge_of(e));
      }
    }
  } else if (feature.second) {
    a.edge_groups.push_back({"feature edges", {}});
    for (typename Mesh::Edge_index e : mesh.edges())
      if (get(feature.first, e)) a.edge_groups.back().edges.push_back(edge_of(e));
  }
  return a;
}

/// \ingroup PkgPennerParameterizationIO
/// writes the arrays of a parameterized mesh as OBJ: `v` lines, `vt` lines, `f v/vt` lines, then each
/// group of feature edges after its comment line as `l` lines. Indices are 1-based; coordinates have
/// 17 significant digits.
inline void write_parameterized_obj(std::ostream& out, const Parameterized_mesh_arrays& a)
{
  out.precision(17);
  out << "# seamless parameterization written by CGAL Penner_parameterization\n";
  for (const auto& p : a.vertices) out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const auto& t : a.uv) out << "vt " << t[0] << " " << t[1] << "\n";
  for (std::size_t f = 0; f < a.faces.size(); ++f) {
    out << "f";
    for (std::size_t k = 0; k < a.faces[f].size(); ++k) out << " " << a.faces[f][k] + 1 << "/" << a.face_uv[f][k] + 1;
    out << "\n";
  }
  for (const auto& group : a.edge_groups) {
    out << "# " << group.comment << "\n";
    for (const auto& e : group.edges) out << "l " << e[0] + 1 << " " << e[1] + 1 << "\n";
  }
}

/// \ingroup PkgPennerParameterizationIO
/// writes a triangle mesh with a per-corner uv map (the uv of `target(h)` in `face(h)`) as OBJ, the
/// arrays of `parameterized_mesh_arrays()`: `v` lines, one `vt` per distinct (vertex, uv) pair, `f
/// v/vt` lines, then the feature edges as `l` lines (with `alignment`, the hard edges, then the met
/// soft edges, each group after a comment line).
template <typename P, typename UVMap>
void write_parameterized_obj(std::ostream& out, const CGAL::Surface_mesh<P>& mesh, UVMap uv,
                             const Parameterization_validation* alignment = nullptr)
{
  write_parameterized_obj(out, parameterized_mesh_arrays(mesh, uv, alignment));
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
