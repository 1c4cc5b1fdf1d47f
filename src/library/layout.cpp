// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The layout stages for CGAL::Surface_mesh<CGAL::Epick::Point_3>, compiled once in
// CGAL::Penner_parameterization_compiled (internal/compiled_library.h; manual, section PennerBuild)

#include <CGAL/Penner_parameterization/layout/align_to_hard_features.h>
#include <CGAL/Penner_parameterization/layout/compute_seamless_layout.h>
#include <CGAL/Penner_parameterization/layout/simplify_parameterization.h>
#include <CGAL/Penner_parameterization/layout/stitch_feature_edges.h>

namespace CGAL {
namespace Penner_parameterization {

template Layout_report compute_seamless_layout<internal::compiled::Point>(const internal::compiled::Mesh&, Penner_triangulation&, const Eigen::VectorXd&,
                                                                  internal::compiled::Mesh&, const Layout_options&, const std::vector<double>&);
template Simplification_report simplify_parameterization<internal::compiled::Point>(internal::compiled::Mesh&, const Simplification_options&);
template Stitching_report stitch_feature_edges<internal::compiled::Point>(const internal::compiled::Mesh&, const Feature_cut_mesh<internal::compiled::Point>&,
                                                                 const internal::compiled::Mesh&, internal::compiled::Mesh&, const Stitching_options&);
template Chart_alignment_report align_to_hard_features<internal::compiled::Point>(const internal::compiled::Mesh&, const Feature_cut_mesh<internal::compiled::Point>&,
                                                                           internal::compiled::Mesh&, double);

} // namespace Penner_parameterization
} // namespace CGAL
