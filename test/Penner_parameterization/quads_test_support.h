// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Shared fixtures of the quad-stage tests (not a test itself: the CMake glob only picks up
// test_*.cpp).

#ifndef CGAL_PENNER_PARAMETERIZATION_TEST_QUADS_TEST_SUPPORT_H
#define CGAL_PENNER_PARAMETERIZATION_TEST_QUADS_TEST_SUPPORT_H

#include <CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h>
#include <CGAL/Penner_parameterization/layout/refined_mesh_property_maps.h>
#include <CGAL/Penner_parameterization/quads/compute_integer_grid_map.h>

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

// the pipeline's seamless map of `mesh` and its integer-grid map, with what the extraction needs of
// its T-mesh and start map: the setup of the quad tests that look inside the extraction
struct Integer_grid_setup
{
  Mesh refined, igm;
  PP::Feature_aligned_parameterization_result<K::Point_3> seamless;
  PP::Integer_grid_map_result result;
  PP::internal::Integer_grid_layout<K::Point_3> layout;
};

// the quad size, or 0 for half as many quads as `mesh` has faces; false (with a test failure) when
// either map fails
inline bool make_integer_grid_map(const Mesh& mesh, double quad_size, Integer_grid_setup& setup)
{
  setup.seamless = PP::compute_feature_aligned_parameterization(mesh, setup.refined);
  EXPECT_TRUE(setup.seamless.has_map()) << setup.seamless.message;
  if (!setup.seamless.has_map()) return false;
  PP::Integer_grid_map_options<K::Point_3> options;
  options.quad_size = quad_size;
  options.target_quads = double(mesh.number_of_faces()) / 2.;
  setup.result = PP::compute_integer_grid_map(setup.refined, PP::halfedge_uv_map(setup.refined), setup.igm, options, &setup.layout);
  EXPECT_TRUE(setup.result.ok()) << setup.result.message;
  return setup.result.ok();
}

} // namespace penner_quads_test

#endif // CGAL_PENNER_PARAMETERIZATION_TEST_QUADS_TEST_SUPPORT_H
