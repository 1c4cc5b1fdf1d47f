// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The quad extraction for CGAL::Surface_mesh<CGAL::Epick::Point_3>, compiled once in
// CGAL::Penner_parameterization_compiled (internal/compiled_library.h; manual, section PennerBuild)

#include <CGAL/Penner_parameterization/quads/extract_quad_mesh.h>

namespace CGAL {
namespace Penner_parameterization {

template Quad_mesh_report extract_quad_mesh<internal::compiled::Point>(
  internal::compiled::Mesh&, const internal::Integer_grid_layout<internal::compiled::Point>&, internal::compiled::Mesh&,
  const internal::compiled::Mesh*);

} // namespace Penner_parameterization
} // namespace CGAL
