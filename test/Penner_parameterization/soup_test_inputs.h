// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Broken inputs of the kinds users bring (test_input.cpp repairs them, test_tool.cpp maps them).

#ifndef CGAL_PENNER_TEST_SOUP_TEST_INPUTS_H
#define CGAL_PENNER_TEST_SOUP_TEST_INPUTS_H

#include <cmath>
#include <sstream>
#include <string>

namespace penner_test_soups {

// A unit cube as some exporters write it: every face with its own three corners, each copy of a corner
// off by up to `noise` (relative to the size) in every coordinate, as after transforming each face on
// its own. Deterministic: the offsets follow the corner's position in the file.
inline std::string unwelded_cube_soup(double noise)
{
  const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int triangles[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                                {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::ostringstream off;
  off.precision(17);
  off << "OFF\n36 12 0\n";
  for (int t = 0; t < 12; ++t)
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) {
        const int i = (3 * t + k) * 3 + d;
        off << corner[triangles[t][k]][d] + noise * std::sin(1. + i) << (d == 2 ? "\n" : " ");
      }
  for (int t = 0; t < 12; ++t) off << "3 " << 3 * t << " " << 3 * t + 1 << " " << 3 * t + 2 << "\n";
  return off.str();
}

} // namespace penner_test_soups

#endif // CGAL_PENNER_TEST_SOUP_TEST_INPUTS_H
