// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FEATURES_COMPUTE_FEATURE_STRUCTURE_H
#define CGAL_PENNER_PARAMETERIZATION_FEATURES_COMPUTE_FEATURE_STRUCTURE_H

#include <CGAL/Penner_parameterization/features/compute_hard_feature_forest.h>
#include <CGAL/Penner_parameterization/features/detect_features.h>
#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/features/mark_sector_starts.h>
#include <CGAL/Penner_parameterization/features/read_feature_edges.h>
#include <CGAL/Penner_parameterization/features/refine_feature_mesh.h>
#include <CGAL/Penner_parameterization/input/Input_error.h>
#include <CGAL/Penner_parameterization/internal/compiled_library.h>
#include <CGAL/Penner_parameterization/internal/features/feature_graph.h>
#include <CGAL/Penner_parameterization/named_parameters.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/assertions.h>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationFeatures
/// Where the feature edges come from.
enum class Feature_source
{
  automatic, ///< dihedral-angle detection and appendix-B clean-up (`detect_features()`)
  none,      ///< no features: a plain seamless parameterization
  file,      ///< an edge list read by `read_feature_edges()`, taken as given
  given      ///< the mesh's own `e:is_feature` flags (`edge_is_feature_map()`), taken as given
};

/// \ingroup PkgPennerParameterizationFeatures
/// Options of `compute_feature_structure()`.
struct Feature_options
{
  Feature_source source = Feature_source::automatic;
  /// `automatic` only: an edge is sharp when the angle between its face normals exceeds this, in degrees
  double angle_degrees = 60.;
  /// `automatic` only: the hysteresis band around `angle_degrees` (± this, in degrees) whose edges
  /// follow the feature curves they continue (`detect_features()`); 0: the plain threshold
  double threshold_band_degrees = 1e-4;
  /// `file` only: path of the feature-edge list
  std::string feature_file{};
  /// keep the hard flags already in `edge_is_hard_map(mesh)` instead of the maximum spanning forest
  /// (see `compute_hard_feature_forest()`)
  bool hard_edges_given = false;
};

/// \ingroup PkgPennerParameterizationFeatures
/// What `compute_feature_structure()` found and did. Edge counts are of the final, refined mesh
/// unless stated otherwise.
struct Feature_report
{
  std::size_t detected = 0;           ///< edges found by the detector or read from the file
  std::size_t after_cleanup = 0;      ///< edges left after clean-up (equal to `detected` for a file)
  std::size_t feature_edges = 0;      ///< feature edges after refinement (loop splits add edges)
  std::size_t hard = 0;               ///< hard feature edges
  std::size_t soft = 0;               ///< `feature_edges - hard`
  std::size_t feature_components = 0; ///< connected components of the feature graph
  std::size_t cut_components = 0;     ///< connected components of the feature-cut mesh
  std::size_t sectors = 0;            ///< sectors of feature vertices (marked sector starts)
  std::size_t refinement_vertices_added = 0; ///< all vertices added: the four counts below
  std::size_t corner_faces_split = 0;        ///< faces with two or three feature edges split 1->3
  /// faces with two or three cut edges, not all features (mesh boundary edges), split 1->3
  std::size_t boundary_corner_faces_split = 0;
  std::size_t interior_faces_split = 0;      ///< faces split to give a cut component an interior vertex
  std::size_t loop_edges_split = 0;          ///< feature edges split to give a cut boundary loop a hard edge
};

/// \ingroup PkgPennerParameterizationFeatures
/// runs the features stage on `mesh`, in place:
/// 1. dihedral defects into `edge_dihedral_defect_map(mesh)` (`compute_dihedral_defects()`);
/// 2. feature edges into `get(CGAL::edge_is_feature, mesh)` from `options.source`;
/// 3. refinement: at most one feature or boundary edge per face, an interior vertex per cut component
///    (`refine_feature_mesh()`);
/// 4. hard edges into `edge_is_hard_map(mesh)`: maximum spanning forest, and a hard edge on every cut
///    boundary loop that holds features (`compute_hard_feature_forest()`);
/// 5. sector starts into `halfedge_is_sector_start_map(mesh)` (`mark_sector_starts()`).
/// The surface does not move; vertices are only added. Build the cut mesh afterwards with
/// `build_feature_cut_mesh()`.
/// \pre `mesh` is a valid triangle mesh without garbage.
/// \throws Input_error for a bad angle, a missing or unreadable feature file, or a bad feature line;
///         the mesh is then unchanged apart from the dihedral-defect property.
template <typename P>
Feature_report compute_feature_structure(CGAL::Surface_mesh<P>& mesh, const Feature_options& options)
{
  CGAL_precondition(!mesh.has_garbage());
  const std::size_t vertices_before = mesh.number_of_vertices();
  Feature_report report;

  compute_dihedral_defects(mesh);
  auto is_feature = edge_is_feature_map(mesh);
  switch (options.source) {
  case Feature_source::automatic: {
    const Feature_detection_counts counts = detect_features(mesh, options.angle_degrees, options.threshold_band_degrees);
    report.detected = counts.detected;
    report.after_cleanup = counts.after_cleanup;
    break;
  }
  case Feature_source::none:
    for (SM_Edge_index e : mesh.edges()) put(is_feature, e, false);
    break;
  case Feature_source::file:
    if (options.feature_file.empty()) throw Input_error("feature source is a file, but no feature file was given");
    report.detected = report.after_cleanup = read_feature_edges(options.feature_file, mesh);
    break;
  case Feature_source::given:
    for (SM_Edge_index e : mesh.edges())
      if (get(is_feature, e)) ++report.detected;
    report.after_cleanup = report.detected;
    break;
  }

  const Feature_refinement_counts refinement = refine_feature_mesh(mesh);
  report.corner_faces_split = refinement.corner_faces_split;
  report.boundary_corner_faces_split = refinement.boundary_corner_faces_split;
  report.interior_faces_split = refinement.interior_faces_split;

  const Hard_forest_counts forest = compute_hard_feature_forest(mesh, options.hard_edges_given);
  report.loop_edges_split = forest.loop_splits;
  report.hard = forest.hard_edges;

  report.sectors = mark_sector_starts(mesh);

  for (SM_Edge_index e : mesh.edges())
    if (get(is_feature, e)) ++report.feature_edges;
  report.soft = report.feature_edges - report.hard;
  report.feature_components = internal::feature_graph_components(mesh, is_feature).number_of_components;
  report.cut_components = internal::cut_face_components(mesh, is_feature).number_of_components;
  report.refinement_vertices_added = mesh.number_of_vertices() - vertices_before;
  return report;
}

namespace internal {

// `target` := `source` on every edge; all values are read before any is written, since `source` may be
// a view of `target` itself
template <typename P, typename SourceMap, typename TargetMap>
void copy_edge_flags(const CGAL::Surface_mesh<P>& mesh, const SourceMap& source, TargetMap target)
{
  std::vector<char> given(mesh.num_edges(), 0);
  for (auto e : mesh.edges()) given[std::size_t(e)] = bool(get(source, e));
  for (auto e : mesh.edges()) put(target, e, given[std::size_t(e)] != 0);
}

// whether `np` gives feature or hard flags, which go into the mesh's own property maps
template <typename NamedParameters>
constexpr bool has_feature_flag_parameters()
{
  namespace own = Penner_parameterization::parameters::internal_np;
  return !CGAL::parameters::is_default_parameter<NamedParameters, CGAL::internal_np::edge_is_constrained_t>::value ||
         !CGAL::parameters::is_default_parameter<NamedParameters, own::hard_edge_map_t>::value;
}

// the feature named parameters of compute_feature_structure() and of the whole pipeline, applied to
// `options`; given feature and hard flags are copied into the property maps of `*mesh`, which may be
// null when `has_feature_flag_parameters<NamedParameters>()` is false
template <typename P, typename NamedParameters>
void apply_feature_parameters(CGAL::Surface_mesh<P>* mesh, const NamedParameters& np, Feature_options& options)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  namespace own = Penner_parameterization::parameters::internal_np;
  if constexpr (!is_default_parameter<NamedParameters, own::feature_file_t>::value) {
    options.feature_file = get_parameter(np, own::feature_file);
    options.source = Feature_source::file;
  }
  if constexpr (!is_default_parameter<NamedParameters, CGAL::internal_np::edge_is_constrained_t>::value) {
    CGAL_precondition(mesh != nullptr);
    copy_edge_flags(*mesh, get_parameter(np, CGAL::internal_np::edge_is_constrained), edge_is_feature_map(*mesh));
    options.source = Feature_source::given;
  }
  if constexpr (!is_default_parameter<NamedParameters, own::hard_edge_map_t>::value) {
    CGAL_precondition(mesh != nullptr);
    copy_edge_flags(*mesh, get_parameter(np, own::hard_edge_map), edge_is_hard_map(*mesh));
    options.hard_edges_given = true;
  }
  options.source = choose_parameter(get_parameter(np, own::feature_source), options.source);
  options.angle_degrees = choose_parameter(get_parameter(np, CGAL::internal_np::sharpness_angle), options.angle_degrees);
}

} // namespace internal

/// \ingroup PkgPennerParameterizationFeatures
/// `compute_feature_structure()` with named parameters, all optional:
/// - `CGAL::parameters::sharpness_angle(degrees)`: an edge is sharp when the angle between its face
///   normals exceeds this (default 60);
/// - `Penner_parameterization::parameters::feature_file(path)`: read the feature edges from this
///   list (`read_feature_edges()`) instead of detecting them (default: detect);
/// - `CGAL::parameters::edge_is_constrained_map(m)`: edge -> bool of `mesh`, the feature edges, taken
///   as given (default: detect);
/// - `Penner_parameterization::parameters::hard_edge_map(m)`: edge -> bool of `mesh`, the hard
///   feature edges (default: the maximum spanning forest of `compute_hard_feature_forest()`);
/// - `Penner_parameterization::parameters::feature_source(s)`: a `Feature_source`, which overrides the
///   two above (default `automatic`, or what `feature_file` or `edge_is_constrained_map` chose);
/// - `Penner_parameterization::parameters::options(o)`: a `Feature_options` the others change.
///
/// Example: `compute_feature_structure(mesh, CGAL::parameters::sharpness_angle(45.))`.
template <typename P, typename NamedParameters = CGAL::parameters::Default_named_parameters,
          internal::enable_if_named_parameters<NamedParameters> = 0>
Feature_report compute_feature_structure(CGAL::Surface_mesh<P>& mesh,
                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  namespace own = Penner_parameterization::parameters::internal_np;
  Feature_options options = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, own::options), Feature_options());
  internal::apply_feature_parameters(&mesh, np, options);
  return compute_feature_structure(mesh, options);
}

#ifdef CGAL_PENNER_PARAMETERIZATION_COMPILED
// compiled in CGAL::Penner_parameterization_compiled (internal/compiled_library.h)
extern template Feature_report compute_feature_structure<internal::compiled::Point>(internal::compiled::Mesh&, const Feature_options&);
#endif

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_FEATURES_COMPUTE_FEATURE_STRUCTURE_H
