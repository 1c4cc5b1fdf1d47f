// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INPUT_REFINE_INPUT_FACES_H
#define CGAL_PENNER_PARAMETERIZATION_INPUT_REFINE_INPUT_FACES_H

#include <CGAL/Penner_parameterization/input/remesh_input.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_no_edge_refinement_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationInput
/// What `refine_input_faces()` did.
struct Input_face_refinement_report
{
  double target_edge_length = 0.;
  std::size_t faces_before = 0, faces_after = 0;
  std::size_t vertices_added = 0;
  std::size_t edges_split = 0;    ///< input edges longer than the target, cut into equal pieces
  std::size_t capped_faces = 0;   ///< faces whose refinement stopped at its point budget
  double min_angle_degrees_before = 0., min_angle_degrees_after = 0.;
  /// per face of the refined mesh: the input face it lies in
  std::vector<std::size_t> parent_face;
};

/// \ingroup PkgPennerParameterizationInput
/// refines every face of `mesh` into `refined` without moving the surface or the input's edges,
/// for inputs whose long, thin triangles leave the cross field no room for its cones (CGAL's anchor,
/// manual, section PennerInputRefinement):
/// - every input edge longer than `target_edge_length` is cut into equal pieces no longer than it,
///   the same pieces for both of its faces;
/// - every face is then triangulated in its own plane by CGAL's 2D constrained Delaunay mesher
///   without edge refinement (`Delaunay_mesher_no_edge_refinement_2`, shape bound 0.125, size
///   `target_edge_length`), whose new vertices lie inside the face.
///
/// So the first `num_vertices(mesh)` vertices of `refined` are those of `mesh`, in their order and at
/// their place; every input edge is a chain of refined edges; every refined face lies inside the
/// input face `parent_face` names, and the faces of an input face cover it. What the refinement cannot
/// change is an input angle: a sliver's tip stays a sliver. `target_edge_length` <= 0 takes 0.7 times
/// the edge length of equilateral triangles that cover the input's area with its number of faces
/// (the `remesh_input()` default): on anchor the pipeline's map is then at p99 8.73 after two
/// refinement rounds, against 9.37 after two with 1.0 and 9.74 after three with 0.5 (manual, section
/// PennerInputRefinement).
/// \pre `mesh` is a triangle mesh without garbage and without degenerate faces.
template <typename P>
Input_face_refinement_report refine_input_faces(const CGAL::Surface_mesh<P>& mesh, CGAL::Surface_mesh<P>& refined,
                                                double target_edge_length = 0.)
{
  using K = CGAL::Epick;
  using Mesh = CGAL::Surface_mesh<P>;
  // a vertex's index in `points`; the mesher's new vertices start without one
  struct Point_index
  {
    std::size_t value = std::size_t(-1);
  };
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<Point_index, K, CGAL::Delaunay_mesh_vertex_base_2<K>>;
  using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb, Fb>,
                                                         CGAL::Exact_predicates_tag>;
  using Mesher = CGAL::Delaunay_mesher_no_edge_refinement_2<CDT, CGAL::Delaunay_mesh_size_criteria_2<CDT>>;
  using Vector_3 = K::Vector_3;
  using Point_3 = K::Point_3;

  Input_face_refinement_report report;
  report.faces_before = mesh.number_of_faces();
  report.min_angle_degrees_before = internal::smallest_triangle_angle_degrees(mesh);
  if (!(target_edge_length > 0.)) target_edge_length = 0.7 * internal::equilateral_edge_length(mesh);
  if (!(target_edge_length > 0.) || !std::isfinite(target_edge_length))
    throw std::invalid_argument("refine_input_faces: no positive target edge length");
  report.target_edge_length = target_edge_length;

  auto point3 = [&](typename Mesh::Vertex_index v) {
    const P& p = mesh.point(v);
    return Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  std::vector<Point_3> points;
  points.reserve(mesh.number_of_vertices());
  for (auto v : mesh.vertices()) points.push_back(point3(v));
  // the vertices along each edge, from vertex(e, 0) to vertex(e, 1)
  std::vector<std::vector<std::size_t>> edge_chain(mesh.number_of_edges());
  for (auto e : mesh.edges()) {
    const auto a = mesh.vertex(e, 0), b = mesh.vertex(e, 1);
    const Point_3 pa = point3(a), pb = point3(b);
    const int pieces = (std::max)(1, int(std::ceil(std::sqrt(CGAL::squared_distance(pa, pb)) / target_edge_length)));
    std::vector<std::size_t>& chain = edge_chain[std::size_t(e)];
    chain.push_back(std::size_t(a));
    for (int k = 1; k < pieces; ++k) {
      points.push_back(pa + (pb - pa) * (double(k) / double(pieces)));
      chain.push_back(points.size() - 1);
    }
    chain.push_back(std::size_t(b));
    report.edges_split += pieces > 1 ? 1 : 0;
  }

  std::vector<std::array<std::size_t, 3>> triangles;
  const double face_area_of_target = std::sqrt(3.) / 4. * target_edge_length * target_edge_length;
  for (auto f : mesh.faces()) {
    // the face's own plane: origin at the source of its halfedge, x along that halfedge
    const auto h0 = mesh.halfedge(f);
    const Point_3 origin = point3(mesh.source(h0)), p1 = point3(mesh.target(h0)), p2 = point3(mesh.target(mesh.next(h0)));
    const Vector_3 normal = CGAL::cross_product(p1 - origin, p2 - origin);
    const double area = std::sqrt(normal.squared_length()) / 2.;
    Vector_3 ex = p1 - origin;
    ex = ex / std::sqrt(ex.squared_length());
    Vector_3 ey = CGAL::cross_product(normal, ex);
    ey = ey / std::sqrt(ey.squared_length());
    auto to_plane = [&](const Point_3& p) { return K::Point_2((p - origin) * ex, (p - origin) * ey); };

    std::vector<std::size_t> ring; // the face's boundary, counterclockwise
    for (auto h : CGAL::halfedges_around_face(h0, mesh)) {
      const std::vector<std::size_t>& chain = edge_chain[std::size_t(mesh.edge(h))];
      if (mesh.source(h) == mesh.vertex(mesh.edge(h), 0)) ring.insert(ring.end(), chain.begin(), chain.end() - 1);
      else ring.insert(ring.end(), chain.rbegin(), chain.rend() - 1);
    }
    CDT cdt;
    std::vector<typename CDT::Vertex_handle> handles;
    for (std::size_t i : ring) {
      handles.push_back(cdt.insert(to_plane(points[i])));
      handles.back()->info().value = i;
    }
    if (cdt.number_of_vertices() != ring.size())
      throw std::invalid_argument("refine_input_faces: face " + std::to_string(std::size_t(f)) + " is too thin to refine");
    for (std::size_t i = 0; i < handles.size(); ++i) cdt.insert_constraint(handles[i], handles[(i + 1) % handles.size()]);
    // Without edge refinement a tiny input angle can keep a bad triangle bad whatever is inserted;
    // the budget ends such a face instead of filling its tip.
    const std::size_t budget = 64 + std::size_t(8. * area / face_area_of_target);
    Mesher mesher(cdt, CGAL::Delaunay_mesh_size_criteria_2<CDT>(0.125, target_edge_length));
    mesher.clear_seeds(); // CGAL 5.5's constructor leaves the seeds' mark unset, and init() reads it
    mesher.init();
    std::size_t inserted = 0;
    while (!mesher.is_refinement_done() && inserted < budget)
      if (mesher.step_by_step_refine_mesh()) ++inserted;
    if (!mesher.is_refinement_done()) ++report.capped_faces;
    for (typename CDT::Vertex_handle v : cdt.finite_vertex_handles()) {
      if (v->info().value != std::size_t(-1)) continue; // a boundary vertex
      const K::Point_2 q = v->point();
      points.push_back(origin + ex * q.x() + ey * q.y());
      v->info().value = points.size() - 1;
    }
    for (auto face : cdt.finite_face_handles()) {
      if (!face->is_in_domain()) continue;
      triangles.push_back({face->vertex(0)->info().value, face->vertex(1)->info().value, face->vertex(2)->info().value});
      report.parent_face.push_back(std::size_t(f));
    }
  }

  refined.clear();
  std::vector<typename Mesh::Vertex_index> vertices;
  vertices.reserve(points.size());
  for (const Point_3& p : points) vertices.push_back(refined.add_vertex(P(p.x(), p.y(), p.z())));
  for (const auto& t : triangles)
    if (refined.add_face(vertices[t[0]], vertices[t[1]], vertices[t[2]]) == Mesh::null_face())
      throw std::runtime_error("refine_input_faces: the refined faces do not form a manifold mesh");
  report.faces_after = refined.number_of_faces();
  report.vertices_added = refined.number_of_vertices() - mesh.number_of_vertices();
  report.min_angle_degrees_after = internal::smallest_triangle_angle_degrees(refined);
  return report;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INPUT_REFINE_INPUT_FACES_H
