// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The feature structure and the feature-aligned metric for CGAL::Surface_mesh<CGAL::Epick::Point_3>, compiled once in
// CGAL::Penner_parameterization_compiled (internal/compiled_library.h; manual, section PennerBuild)

#include <CGAL/Penner_parameterization/features/compute_feature_structure.h>
#include <CGAL/Penner_parameterization/solver/compute_feature_aligned_metric.h>

namespace CGAL {
namespace Penner_parameterization {

template Feature_aligned_metric<internal::compiled::Point> compute_feature_aligned_metric<internal::compiled::Point>(
  internal::compiled::Mesh&, const Cross_field<internal::compiled::Point>&, const Holonomy_signature&, const Signature_corrections*,
  const Feature_aligned_metric_options&, const Feature_solve_visitor&);
template Feature_report compute_feature_structure<internal::compiled::Point>(internal::compiled::Mesh&, const Feature_options&);

} // namespace Penner_parameterization
} // namespace CGAL
