// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_TEST_INTRINSIC_TEST_UTILITIES_H
#define CGAL_PENNER_PARAMETERIZATION_TEST_INTRINSIC_TEST_UTILITIES_H

#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace penner_test {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Triangulation = CGAL::Penner_parameterization::Penner_triangulation;
constexpr double pi = 3.14159265358979323846;

inline Mesh load_mesh(const std::string& name)
{
  Mesh tm;
  const std::string path = CGAL::data_file_path("meshes/" + name);
  if (!CGAL::IO::read_polygon_mesh(path, tm) || num_faces(tm) == 0)
    throw std::runtime_error("cannot read " + path);
  return tm;
}

/// initial coordinates plus a uniform perturbation in [-amplitude, amplitude], fixed seed
inline Eigen::VectorXd perturbed(const Triangulation& t, double amplitude, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  Eigen::VectorXd x = t.initial_coordinates();
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += u(rng);
  return x;
}

/// face component labels of the intrinsic connectivity (union-find over edges)
inline std::vector<int> face_components(const Triangulation& t, int& number_of_components)
{
  const auto& c = t.connectivity();
  std::vector<int> parent(t.number_of_faces());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int h = 0; h < t.number_of_halfedges(); ++h) parent[find(c.face(h))] = find(c.face(h ^ 1));
  std::map<int, int> label;
  std::vector<int> result(t.number_of_faces());
  for (int f = 0; f < t.number_of_faces(); ++f) {
    const int r = find(f);
    auto it = label.emplace(r, static_cast<int>(label.size())).first;
    result[f] = it->second;
  }
  number_of_components = static_cast<int>(label.size());
  return result;
}

/// Euler characteristic V - E + F of each component of the intrinsic triangulation
inline std::vector<int> euler_characteristics(const Triangulation& t, const std::vector<int>& component,
                                              int number_of_components)
{
  const auto& c = t.connectivity();
  std::vector<int> chi(number_of_components, 0);
  for (int f = 0; f < t.number_of_faces(); ++f) chi[component[f]] += 1;
  for (int e = 0; e < t.number_of_edges(); ++e) chi[component[c.face(2 * e)]] -= 1;
  for (int v = 0; v < t.number_of_vertices(); ++v) chi[component[c.face(c.vertex_halfedge(v))]] += 1;
  return chi;
}

/// Euclidean angle sum at every source vertex from the 3D embedding
inline std::vector<double> embedded_angle_sums(const Mesh& tm)
{
  std::vector<double> sums(num_vertices(tm), 0.);
  for (auto f : faces(tm)) {
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const Point& p = tm.point(target(h, tm));
      const Point& a = tm.point(source(h, tm));
      const Point& b = tm.point(target(next(h, tm), tm));
      const Kernel::Vector_3 u = a - p, w = b - p;
      const double s = std::sqrt(CGAL::to_double(CGAL::cross_product(u, w).squared_length()));
      sums[target(h, tm).idx()] += std::atan2(s, CGAL::to_double(u * w));
    }
  }
  return sums;
}

/// the mesh cut along its edges of dihedral angle above `degrees` (each face component gets its own
/// copies of its vertices): a mesh with boundary, e.g. a cube cut into six squares
inline Mesh cut_along_sharp_edges(const Mesh& tm, double degrees)
{
  auto is_sharp = [&](Mesh::Edge_index e) {
    if (tm.is_border(e)) return true;
    const auto h = tm.halfedge(e);
    const auto n0 = CGAL::Polygon_mesh_processing::compute_face_normal(tm.face(h), tm);
    const auto n1 = CGAL::Polygon_mesh_processing::compute_face_normal(tm.face(tm.opposite(h)), tm);
    return std::acos(std::max(-1., std::min(1., CGAL::to_double(n0 * n1)))) > degrees * pi / 180.;
  };
  Mesh copy = tm;
  auto sharp = copy.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  for (auto e : edges(copy)) sharp[e] = is_sharp(e);
  auto component = copy.add_property_map<Mesh::Face_index, std::size_t>("f:cc", 0).first;
  CGAL::Polygon_mesh_processing::connected_components(
      copy, component, CGAL::parameters::edge_is_constrained_map(sharp));
  Mesh cut;
  std::map<std::pair<std::size_t, Mesh::Vertex_index>, Mesh::Vertex_index> copies;
  for (auto f : faces(copy)) {
    std::vector<Mesh::Vertex_index> vs;
    for (auto v : CGAL::vertices_around_face(halfedge(f, copy), copy)) {
      auto key = std::make_pair(component[f], v);
      auto it = copies.find(key);
      if (it == copies.end()) it = copies.emplace(key, cut.add_vertex(copy.point(v))).first;
      vs.push_back(it->second);
    }
    cut.add_face(vs);
  }
  return cut;
}

/// `tm` with the faces `removed` deleted: a mesh with one hole per removed (non-adjacent) face
inline Mesh with_holes(Mesh tm, const std::vector<int>& removed)
{
  for (int f : removed) CGAL::Euler::remove_face(tm.halfedge(Mesh::Face_index(f)), tm);
  tm.collect_garbage();
  return tm;
}

/// number of boundary loops and genus of a connected mesh with boundary
inline void boundary_loops_and_genus(const Mesh& tm, int& loops, int& genus)
{
  std::vector<bool> seen(num_halfedges(tm), false);
  loops = 0;
  for (auto h : halfedges(tm)) {
    if (!tm.is_border(h) || seen[h.idx()]) continue;
    ++loops;
    for (auto g : CGAL::halfedges_around_face(h, tm)) seen[g.idx()] = true;
  }
  const int chi = static_cast<int>(num_vertices(tm)) - static_cast<int>(num_edges(tm)) + static_cast<int>(num_faces(tm));
  genus = (2 - chi - loops) / 2;
}

} // namespace penner_test

#endif // CGAL_PENNER_PARAMETERIZATION_TEST_INTRINSIC_TEST_UTILITIES_H
