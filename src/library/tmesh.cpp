// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The exact seams and the T-mesh for CGAL::Surface_mesh<CGAL::Epick::Point_3>, compiled once in
// CGAL::Penner_parameterization_compiled (internal/compiled_library.h; manual, section PennerBuild)

#include <CGAL/Penner_parameterization/quads/compute_tmesh.h>
#include <CGAL/Penner_parameterization/quads/make_seams_exact.h>

namespace CGAL {
namespace Penner_parameterization {

template Seam_sanitization_report make_seams_exact<internal::compiled::Point, internal::compiled::Uv_map>(const internal::compiled::Mesh&, internal::compiled::Uv_map,
                                                                                   const Seam_sanitization_options<internal::compiled::Point>&);
template Tmesh_report compute_tmesh<internal::compiled::Point, internal::compiled::Uv_map>(const internal::compiled::Mesh&, internal::compiled::Uv_map, Tmesh<internal::compiled::Point>&,
                                                                   const Tmesh_options<internal::compiled::Point>&);

} // namespace Penner_parameterization
} // namespace CGAL
