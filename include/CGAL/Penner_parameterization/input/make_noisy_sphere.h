// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INPUT_MAKE_NOISY_SPHERE_H
#define CGAL_PENNER_PARAMETERIZATION_INPUT_MAKE_NOISY_SPHERE_H

#include <CGAL/Surface_mesh.h>
#include <CGAL/number_type_config.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationInput
/// Makes in `mesh` (cleared first) the unit icosahedron subdivided `subdivisions` times at its edge
/// midpoints, projected to the sphere (20·4^subdivisions faces), then moves every vertex radially by a
/// normal deviate of `noise` times the radius. This is the input class of the paper's Fig. 19, dense
/// random sharp features: at 4% noise and the default feature angle about half of the edges are sharp.
/// The deviates come from Box–Muller on the raw output of `std::mt19937(seed)`, which the standard
/// fixes, so a seed gives the same mesh on every platform (the manual's section PennerNoisySpheres).
template <class Point>
void make_noisy_sphere(int subdivisions, double noise, unsigned seed, CGAL::Surface_mesh<Point>& mesh)
{
  using Vector = typename CGAL::Kernel_traits<Point>::Kernel::Vector_3;
  const double t = (1. + std::sqrt(5.)) / 2.;
  std::vector<Vector> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::size_t, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                               {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                               {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                               {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (Vector& p : v) p = p / std::sqrt(p.squared_length());
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> middle;
    auto mid = [&](std::size_t a, std::size_t b) {
      const auto key = std::make_pair((std::min)(a, b), (std::max)(a, b));
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      const Vector m = v[a] + v[b];
      v.push_back(m / std::sqrt(m.squared_length()));
      return middle[key] = v.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> finer;
    finer.reserve(4 * f.size());
    for (const auto& [a, b, c] : f) {
      const std::size_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      finer.push_back({a, ab, ca});
      finer.push_back({b, bc, ab});
      finer.push_back({c, ca, bc});
      finer.push_back({ab, bc, ca});
    }
    f = std::move(finer);
  }
  std::mt19937 random(seed);
  auto uniform = [&]() { return (double(random()) + 1.) / 4294967297.; }; // in (0, 1), never 0 for the log
  mesh.clear();
  std::vector<typename CGAL::Surface_mesh<Point>::Vertex_index> vertex;
  vertex.reserve(v.size());
  for (const Vector& p : v) {
    const double u1 = uniform(), u2 = uniform(); // in this order: the operands of * are unsequenced
    const double normal = std::sqrt(-2. * std::log(u1)) * std::cos(2. * CGAL_PI * u2);
    vertex.push_back(mesh.add_vertex(CGAL::ORIGIN + p * (1. + noise * normal)));
  }
  for (const auto& [a, b, c] : f) mesh.add_face(vertex[a], vertex[b], vertex[c]);
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif
