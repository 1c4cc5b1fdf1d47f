// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_NAMED_PARAMETERS_H
#define CGAL_PENNER_PARAMETERIZATION_NAMED_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <type_traits>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationRef
/// The package's own named parameters, next to CGAL's (`CGAL::parameters::sharpness_angle()`,
/// `accuracy()`, `do_collapse()`, `edge_is_constrained_map()`, `number_of_iterations()`,
/// `visitor()`). Each function's documentation lists the parameters it reads and their defaults;
/// the manual's section PennerNamedParameters lists them all.
///
/// CGAL 5.5 chains its own parameters only: a package parameter starts a chain that CGAL's parameters
/// continue, `parameters::feature_file("f.txt").sharpness_angle(45.)`, or takes a chain as its last
/// argument, `parameters::feature_file("f.txt", CGAL::parameters::sharpness_angle(45.))`.
namespace parameters {
namespace internal_np {
enum options_t { options };
enum hard_edge_map_t { hard_edge_map };
enum cone_angles_t { cone_angles };
enum layout_precision_t { layout_precision };
enum feature_source_t { feature_source };
enum feature_file_t { feature_file };
enum soft_directions_t { soft_directions };
enum lambda_correction_t { lambda_correction };
enum optimize_t { optimize };
enum face_directions_t { face_directions };
enum quad_size_t { quad_size };
enum target_quads_t { target_quads };
} // namespace internal_np

#define CGAL_PENNER_NAMED_PARAMETER(NAME)                                                                          \
  template <typename K>                                                                                           \
  CGAL::Named_function_parameters<K, internal_np::NAME##_t> NAME(const K& k)                                      \
  {                                                                                                               \
    return CGAL::Named_function_parameters<K, internal_np::NAME##_t>(k);                                          \
  }                                                                                                               \
  template <typename K, typename T, typename Tag, typename Base>                                                  \
  CGAL::Named_function_parameters<K, internal_np::NAME##_t, CGAL::Named_function_parameters<T, Tag, Base>> NAME(  \
    const K& k, const CGAL::Named_function_parameters<T, Tag, Base>& base)                                        \
  {                                                                                                               \
    return CGAL::Named_function_parameters<K, internal_np::NAME##_t, CGAL::Named_function_parameters<T, Tag, Base>>( \
      k, base);                                                                                                   \
  }

/// the whole options object of the function called (`Feature_options`, `Cross_field_options`,
/// `Layout_options`, `Validation_options`, `Feature_aligned_parameterization_options`): the base that
/// the other named parameters change
CGAL_PENNER_NAMED_PARAMETER(options)
/// edge -> bool property map of the mesh: the hard feature edges (a subset of the features), instead
/// of the maximum spanning forest
CGAL_PENNER_NAMED_PARAMETER(hard_edge_map)
/// `std::vector<double>`, one value per vertex: prescribed target angles (radians)
CGAL_PENNER_NAMED_PARAMETER(cone_angles)
/// `Layout_options::Precision`: double, MPFR, or double with an MPFR rerun
CGAL_PENNER_NAMED_PARAMETER(layout_precision)
/// `Feature_source`: detect the feature edges, read them from a file, take the mesh's flags, or none
CGAL_PENNER_NAMED_PARAMETER(feature_source)
/// `std::string`: the path of a feature-edge list (`read_feature_edges()`)
CGAL_PENNER_NAMED_PARAMETER(feature_file)
/// `std::vector<Soft_direction>`: directions the cross field follows softly
CGAL_PENNER_NAMED_PARAMETER(soft_directions)
/// `std::vector<double>`, one value per edge of the final triangulation: the solver's
/// extended-precision correction (`Metric_result::lambda_correction`) for the MPFR layout
CGAL_PENNER_NAMED_PARAMETER(lambda_correction)
/// `bool`: run the post-optimization of the pipeline's map (`optimize_parameterization()`)
CGAL_PENNER_NAMED_PARAMETER(optimize)
/// `std::vector<Epick::Vector_3>`, one per face: cross-field directions for the orientation term of
/// `optimize_parameterization()`
CGAL_PENNER_NAMED_PARAMETER(face_directions)
/// `double`: the length of a quad edge of `compute_integer_grid_map()`, in the units of the mesh
CGAL_PENNER_NAMED_PARAMETER(quad_size)
/// `double`: the number of quads `compute_integer_grid_map()` aims at when no quad size is given
CGAL_PENNER_NAMED_PARAMETER(target_quads)
#undef CGAL_PENNER_NAMED_PARAMETER
} // namespace parameters

namespace internal {

// whether T is a chain of named parameters; it keeps the named-parameter overloads of the stage
// functions apart from their overloads that take an options object
template <typename T>
struct is_named_parameters : std::false_type
{};
template <typename T, typename Tag, typename Base>
struct is_named_parameters<CGAL::Named_function_parameters<T, Tag, Base>> : std::true_type
{};
template <typename T>
using enable_if_named_parameters = std::enable_if_t<is_named_parameters<T>::value, int>;

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_NAMED_PARAMETERS_H
