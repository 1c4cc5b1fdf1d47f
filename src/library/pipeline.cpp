// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The pipeline for CGAL::Surface_mesh<CGAL::Epick::Point_3>, compiled once in
// CGAL::Penner_parameterization_compiled (internal/compiled_library.h; manual, section PennerBuild)

#include <CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h>

namespace CGAL {
namespace Penner_parameterization {

template Feature_aligned_parameterization_result<internal::compiled::Point>
compute_feature_aligned_parameterization<internal::compiled::Point>(
  const internal::compiled::Mesh&, internal::compiled::Mesh&,
  const Feature_aligned_parameterization_options<internal::compiled::Point>&, const Parameterization_visitor&);

} // namespace Penner_parameterization
} // namespace CGAL
