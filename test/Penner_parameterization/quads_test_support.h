// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Shared fixtures of the quad-stage tests (not a test itself: the CMake glob only picks up
// test_*.cpp).

#ifndef CGAL_PENNER_PARAMETERIZATION_TEST_QUADS_TEST_SUPPORT_H
#define CGAL_PENNER_PARAMETERIZATION_TEST_QUADS_TEST_SUPPORT_H

#include <CGAL/Penner_parameterization/layout/refined_mesh_property_maps.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/config.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace penner_quads_test {

namespace PP = CGAL::Penner_parameterization;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

inline Mesh read_data_mesh(const std::string& name)
{
  Mesh mesh;
  EXPECT_TRUE(CGAL::IO::read_polygon_mesh(CGAL::data_file_path("meshes/" + name), mesh)) << name;
  return mesh;
}

// a torus of nu x nv grid cells with the flat seamless map [0, 3] x [0, 2] (seams translated by 3 and
// 2), embedded in 3D as a ring torus; `shift` moves every other uv value on the seam u = 3 by that
// much, so the translation read at the two ends of a seam edge differs
inline Mesh make_flat_torus(int nu, int nv, double shift = 0.)
{
  Mesh torus;
  std::vector<Mesh::Vertex_index> vertex(std::size_t(nu * nv));
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double a = 2 * CGAL_PI * i / nu, b = 2 * CGAL_PI * j / nv;
      vertex[std::size_t(j * nu + i)] =
        torus.add_vertex(K::Point_3((2 + std::cos(b)) * std::cos(a), (2 + std::cos(b)) * std::sin(a), std::sin(b)));
    }
  auto uv = PP::halfedge_uv_map(torus);
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      // the cell's corners, unwrapped: (i + di, j + dj)
      const std::array<std::array<int, 2>, 6> corners{{{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}}};
      for (int t = 0; t < 2; ++t) {
        std::array<Mesh::Vertex_index, 3> v;
        std::array<K::Point_2, 3> q;
        for (int c = 0; c < 3; ++c) {
          const auto& d = corners[std::size_t(3 * t + c)];
          const int ci = i + d[0], cj = j + d[1];
          v[std::size_t(c)] = vertex[std::size_t((cj % nv) * nu + ci % nu)];
          const double u = 3. * ci / nu;
          q[std::size_t(c)] = K::Point_2(u + (ci == nu ? shift * (cj % 2) : 0.), 2. * cj / nv);
        }
        const Mesh::Face_index f = torus.add_face(v[0], v[1], v[2]);
        for (auto h : CGAL::halfedges_around_face(torus.halfedge(f), torus))
          for (int c = 0; c < 3; ++c)
            if (torus.target(h) == v[std::size_t(c)]) put(uv, h, q[std::size_t(c)]);
      }
    }
  return torus;
}

} // namespace penner_quads_test

#endif // CGAL_PENNER_PARAMETERIZATION_TEST_QUADS_TEST_SUPPORT_H
