// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The integer-grid map for CGAL::Surface_mesh<CGAL::Epick::Point_3>, compiled once in
// CGAL::Penner_parameterization_compiled (internal/compiled_library.h; manual, section PennerBuild)

#include <CGAL/Penner_parameterization/quads/compute_integer_grid_map.h>

namespace CGAL {
namespace Penner_parameterization {

template Integer_grid_map_result compute_integer_grid_map<internal::compiled::Point, internal::compiled::Uv_map>(
  const internal::compiled::Mesh&, internal::compiled::Uv_map, internal::compiled::Mesh&,
  const Integer_grid_map_options<internal::compiled::Point>&, internal::Integer_grid_layout<internal::compiled::Point>*);

} // namespace Penner_parameterization
} // namespace CGAL
