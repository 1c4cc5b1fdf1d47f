// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTERNAL_COMPILED_LIBRARY_H
#define CGAL_PENNER_PARAMETERIZATION_INTERNAL_COMPILED_LIBRARY_H

// The common case that the library CGAL::Penner_parameterization_compiled holds compiled: the
// package's entry points for CGAL::Surface_mesh<CGAL::Epick::Point_3> with the uv of
// `halfedge_uv_map()` (manual, section PennerBuild). A program that links that library gets
// CGAL_PENNER_PARAMETERIZATION_COMPILED, and the headers then declare those instantiations `extern
// template`, so that they are compiled once, in the library, and not again in every program; without
// the macro the headers stay header-only, for any kernel and uv map.

#include <CGAL/Penner_parameterization/layout/refined_mesh_property_maps.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {
namespace compiled {

using Point = CGAL::Epick::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Uv_map = Refined_mesh_maps<Point>::Halfedge_uv_map; // what halfedge_uv_map() gives

} // namespace compiled
} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTERNAL_COMPILED_LIBRARY_H
