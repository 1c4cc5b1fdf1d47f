// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The reading, validation, repair and remeshing of the input for CGAL::Surface_mesh<CGAL::Epick::Point_3>,
// compiled once in CGAL::Penner_parameterization_compiled (internal/compiled_library.h; manual, section
// PennerBuild)

#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>
#include <CGAL/Penner_parameterization/input/remesh_input.h>

namespace CGAL {
namespace Penner_parameterization {

template Input_notices read_triangle_mesh<internal::compiled::Point>(const std::string&, internal::compiled::Mesh&,
                                                                     const Input_repair_options&);
template Input_notices make_triangle_mesh<internal::compiled::Point>(std::vector<internal::compiled::Point>,
                                                                     std::vector<std::vector<std::size_t>>, internal::compiled::Mesh&,
                                                                     const Input_repair_options&, const std::string&,
                                                                     std::vector<std::size_t>*);
template Remeshing_report remesh_input<internal::compiled::Point>(internal::compiled::Mesh&, double, double, unsigned int);

} // namespace Penner_parameterization
} // namespace CGAL
