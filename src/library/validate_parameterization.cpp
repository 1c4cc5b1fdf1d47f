// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The validation of a map for CGAL::Surface_mesh<CGAL::Epick::Point_3>, compiled once in
// CGAL::Penner_parameterization_compiled (internal/compiled_library.h; manual, section PennerBuild)

#include <CGAL/Penner_parameterization/validation/validate_parameterization.h>

namespace CGAL {
namespace Penner_parameterization {

template Parameterization_validation validate_parameterization<internal::compiled::Point, internal::compiled::Uv_map>(
  const internal::compiled::Mesh&, internal::compiled::Uv_map, const Validation_options<internal::compiled::Point>&);

} // namespace Penner_parameterization
} // namespace CGAL
