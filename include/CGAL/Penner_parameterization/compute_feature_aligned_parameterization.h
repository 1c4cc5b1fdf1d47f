// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_COMPUTE_FEATURE_ALIGNED_PARAMETERIZATION_H
#define CGAL_PENNER_PARAMETERIZATION_COMPUTE_FEATURE_ALIGNED_PARAMETERIZATION_H

#include <CGAL/Penner_parameterization/features/Feature_cut_mesh.h>
#include <CGAL/Penner_parameterization/features/compute_feature_structure.h>
#include <CGAL/Penner_parameterization/field/component_target_decisions.h>
#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/field/correct_infeasible_signature.h>
#include <CGAL/Penner_parameterization/field/drop_features_of_unresolved_targets.h>
#include <CGAL/Penner_parameterization/field/prescribed_cones.h>
#include <CGAL/Penner_parameterization/field/salient_curvature_directions.h>
#include <CGAL/Penner_parameterization/input/mesh_statistics.h>
#include <CGAL/Penner_parameterization/input/refine_input_faces.h>
#include <CGAL/Penner_parameterization/internal/compiled_library.h>
#include <CGAL/Penner_parameterization/internal/features/mesh_splits.h>
#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>
#include <CGAL/Penner_parameterization/layout/align_to_hard_features.h>
#include <CGAL/Penner_parameterization/layout/compute_seamless_layout.h>
#include <CGAL/Penner_parameterization/layout/optimize_parameterization.h>
#include <CGAL/Penner_parameterization/layout/refine_distorted_faces.h>
#include <CGAL/Penner_parameterization/layout/simplify_parameterization.h>
#include <CGAL/Penner_parameterization/layout/stitch_feature_edges.h>
#include <CGAL/Penner_parameterization/named_parameters.h>
#include <CGAL/Penner_parameterization/solver/compute_feature_aligned_metric.h>
#include <CGAL/Penner_parameterization/solver/compute_metric_targets.h>
#include <CGAL/Penner_parameterization/solver/solve_seamless_metric.h>
#include <CGAL/Penner_parameterization/validation/validate_parameterization.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationRef
/// The stages of `compute_feature_aligned_parameterization()`, in order.
enum class Pipeline_stage
{
  features,       ///< feature edges, their refinement, hard edges, sectors
  field,          ///< cross field and holonomy signature
  solve,          ///< the metric in Penner coordinates
  layout,         ///< overlay and layout of the metric (the feature-cut mesh's charts with features)
  stitching,      ///< the charts zipped across the feature edges
  simplification, ///< inserted vertices removed where no uv triangle inverts
  validation,     ///< exact orientation, seams, cones, feature alignment
  optimization,   ///< the shape of the valid map improved, its structure kept (appendix D), and checked again
  integer_grid_map, ///< `compute_quad_mesh()`: the integer-grid map of the seamless map (at each quad size tried)
  quad_extraction   ///< `compute_quad_mesh()`: its quad mesh, extracted and checked
};

inline const char* to_string(Pipeline_stage s)
{
  switch (s) {
  case Pipeline_stage::features: return "features";
  case Pipeline_stage::field: return "field";
  case Pipeline_stage::solve: return "solve";
  case Pipeline_stage::layout: return "layout";
  case Pipeline_stage::stitching: return "stitching";
  case Pipeline_stage::simplification: return "simplification";
  case Pipeline_stage::validation: return "validation";
  case Pipeline_stage::optimization: return "optimization";
  case Pipeline_stage::integer_grid_map: return "integer_grid_map";
  case Pipeline_stage::quad_extraction: return "quad_extraction";
  }
  return "unknown";
}

/// \ingroup PkgPennerParameterizationRef
/// Progress and cancellation of `compute_feature_aligned_parameterization()`: every callback may be
/// empty; one that returns `false` stops the run (status `cancelled`).
struct Parameterization_visitor
{
  std::function<bool(Pipeline_stage)> stage_started;
  Feature_solve_visitor feature_solve; ///< every step of the feature-aligned solve (Algorithm 1)
  Newton_visitor newton;               ///< every step of the feature-free solve
};

/// \ingroup PkgPennerParameterizationRef
/// Options of `compute_feature_aligned_parameterization()`; the named parameters set some of them.
template <typename P>
struct Feature_aligned_parameterization_options
{
  using Mesh = CGAL::Surface_mesh<P>;
  /// where the feature edges come from, the feature angle, whether the hard flags are given
  Feature_options features = Feature_options();
  /// align the cross field softly with salient principal curvature directions
  bool curvature_alignment = true;
  /// the cross field instead of computing one; called with the mesh refined for its features
  std::function<Cross_field<P>(const Mesh&)> cross_field;
  /// prescribed target angle per input vertex (radians) instead of a field; features must be off
  std::vector<double> cone_angles;
  /// the feature-aligned solve and its fallbacks; its `feature_free_solve` also serves a mesh without features
  Feature_aligned_metric_options solve = Feature_aligned_metric_options();
  /// precision and simplification of the layout (`simplify` applies to the stitched mesh too)
  Layout_options layout = Layout_options();
  Stitching_options stitching = Stitching_options();
  /// improve the valid map's shape afterwards (`optimize_parameterization()`, paper appendix D); the
  /// optimized map is validated again and kept only when it passes the checks the first one passed
  bool optimize = true;
  /// its options; when `face_directions` is empty and `optimization_follows_field` is set, the
  /// pipeline's cross field gives them. The
  /// pipeline's defaults differ from the function's (the paper's, p = 6 for up to 500 steps, then
  /// p = 2): a budget of `max_total_iterations` = 12 Newton steps with p = 2. The area-weighted 99th
  /// percentile of the distortion comes down within a few steps while the maximum keeps improving
  /// slowly, and each step costs a sparse factorization (manual, section PennerOptimization)
  Uv_optimization_options<P> optimization = internal::pipeline_optimization_options<P>();
  /// when `optimization.time_limit` is 0 and this is positive: the optimization also stops (with the
  /// valid map it reached) after this share of the time the run took until then, but not before
  /// `optimization_minimum_seconds`. Off by default: a time limit makes the result depend on the
  /// machine
  double optimization_time_share = 0.;
  double optimization_minimum_seconds = 0.25;
  /// the orientation term of the optimization follows the pipeline's cross field (true) or the
  /// rotation of the layout's map in each face (false, the default); ignored when
  /// `optimization.face_directions` is given. Measured over 20 CGAL meshes with the 12-step budget,
  /// the map's own rotations give the lower 99th percentile on 15 of them (manual, section
  /// PennerOptimization)
  bool optimization_follows_field = false;
  /// when the optimized map's area-weighted 99th percentile of the symmetric Dirichlet energy is above
  /// `quality_target`: up to this many rounds of `refine_distorted_faces()` (the faces above the
  /// target and the faces around their vertices) each followed by the optimization again. A coarse mesh concentrates the angle change
  /// of a cone or of a feature corner in a few large faces that no uv optimization makes isometric
  /// (CGAL's part: p99 82.2 after the optimization, 9.2 after two rounds; manual, section
  /// PennerRefinement). The surface and the map's structure are unchanged; the refined mesh
  /// gains vertices inside input faces. 0: no refinement
  int refinement_rounds = 3;
  double quality_target = 10.;
  /// no round starts once the refined mesh has more than this many times the faces of the map laid out
  double refinement_growth = 4.;
  /// the Newton-step budget (`max_total_iterations`) of each round's optimization; 0: that of
  /// `optimization`. Its stopping rule ends most rounds earlier; a budget of 6 would save a third of
  /// the rounds' time but leave the refined fans' worst triangles (CGAL's triceratops: maximum
  /// 5.7e3 against 307; manual, section PennerRefinement)
  int refinement_iterations = 0;
  /// the same budget for the rounds of the run on the refined input (`refine_input_where_distorted`),
  /// the last chance of a map that stays above `quality_target`; 0: `refinement_iterations`. Twice the
  /// first optimization's 12 lets those rounds finish where every step is cut short by a triangle
  /// about to flip (CGAL's boeing: p99 10.3 -> 8.4, mpi_triang 12.3 -> 9.9), while the rounds of
  /// the first run, whose map the refined input's then replaces, keep the smaller budget (a noisy
  /// sphere of 20,480 faces at 8% noise: 379 s with 24 steps there, 201 s with 12; manual, section
  /// PennerRefinement)
  int input_refinement_round_iterations = 24;
  /// when the run on the refined input applies (`refine_input_where_distorted`) and the first
  /// optimized map's p99 is above this, the first run's refinement rounds wait for that run, and run
  /// only if its map is not kept (the first run is then repeated with them). So far above the target
  /// the rounds seldom reach it and the refined input's map replaces theirs: a noisy sphere of 20,480
  /// faces at 4% noise spent 42 of 63 s in first-run rounds whose map was discarded (manual, section
  /// PennerInputRefinement). Every map of CGAL's data set that the first run's rounds bring to the
  /// target starts below 60
  double defer_rounds_above = 100.;
  /// when the map, optimized and refined, stays above `quality_target`: the whole run once more on
  /// the input with its faces refined by `refine_input_faces()` (every input vertex and edge kept,
  /// every new face inside an input face), and that map instead when it passes what the first one
  /// passed with a lower 99th percentile. Long, thin input triangles leave the cross field no
  /// interior vertex for its cones: on CGAL's anchor the field puts two cones and 31 feature sectors
  /// off their 3D angle, and the map stays at p99 38.5; on the refined input the field has 42 cones
  /// and all sectors but two at their 3D angle rounded, and the map is at 8.73 (manual, section
  /// PennerInputRefinement). Only for features found by `Feature_source::automatic` or none, without
  /// `cone_angles` or a `cross_field`, which refer to the input's own edges and vertices
  bool refine_input_where_distorted = true;
  /// the target edge length of that refinement; <= 0: `refine_input_faces()`'s default
  double input_refinement_edge_length = 0.;
  /// seams, cones and hard-feature alignment of the result (radians, uv units)
  double tolerance = 1e-10;
};

/// \ingroup PkgPennerParameterizationRef
/// What `compute_feature_aligned_parameterization()` did, stage by stage.
template <typename P>
struct Feature_aligned_parameterization_result
{
  enum class Status
  {
    success,       ///< the map passed every check
    solve_failed,  ///< no metric (see `message`, `metric`, `seamless_solve`)
    layout_failed, ///< the layout or the stitching threw (see `message`)
    invalid_map,   ///< a uv triangle is inverted or degenerate, or a uv is not finite (see `validation`)
    /// the map is valid (every uv triangle positive by exact predicates, every uv finite) but a seam,
    /// cone, sector or hard-feature error is above the tolerance (see `validation`, `message`)
    above_tolerance,
    cancelled      ///< the visitor stopped the run
  };
  Status status = Status::solve_failed;
  std::string message;
  /// for a run without a map: the stage where it ended, and what to try next (an option of the tool,
  /// or "report this mesh"; manual, section PennerFailures)
  Pipeline_stage failed_stage = Pipeline_stage::features;
  std::string next_step;
  /// the input mesh refined for its features (faces with at most one feature edge), with its
  /// feature and hard flags: the vertices and edges the refined mesh's index properties refer to.
  /// Its first `num_vertices(mesh)` vertices are those of the input.
  CGAL::Surface_mesh<P> feature_mesh;
  bool has_features = false;
  Feature_report features;
  Cross_field<P> field;
  Holonomy_signature signature;
  Signature_corrections corrections;
  /// targets below their minimum angle as the first field gave them, before any correction
  std::size_t targets_below_minimum = 0;
  /// of these, the targets the corrections of the first signature left below their minimum (then
  /// resolved by `dropped_feature_edges`, unless `signature.unresolved` says otherwise)
  std::size_t targets_left_by_corrections = 0;
  /// the feature edges dropped because a target next to them stayed below its minimum after every
  /// correction (`drop_features_of_unresolved_targets()`), in the order they were dropped; the
  /// feature structure, field and signature are those computed after the last drop
  std::vector<Dropped_feature_edge> dropped_feature_edges;
  /// per connected component of `feature_mesh`: its cones, its targets below their minimum and what
  /// became of them (manual, section PennerComponentDecisions)
  std::vector<Component_target_decision> component_decisions;
  /// the targets the metric met (loops, cone and sector angles)
  Metric_targets targets;
  std::size_t cones = 0; ///< interior vertices with a target other than 2 pi
  /// with features: the feature-aligned metric and the path of its fallbacks
  Feature_aligned_metric<P> metric;
  /// without features: the seamless solve
  Metric_result seamless_solve;
  Layout_report layout;
  Chart_alignment_report alignment;
  Stitching_report stitching;
  Simplification_report simplification; ///< of the stitched mesh
  Parameterization_validation validation;
  /// the post-optimization (`optimize` on and a valid map): what it did, its quality before and after
  Uv_optimization_report optimization;
  bool optimized = false; ///< the optimized map was kept
  /// the validation of the map before the optimization (that of the result when it did not run)
  Parameterization_validation unoptimized_validation;
  /// why the optimized map was not kept (empty when it was, or when the optimization did not run)
  std::string optimization_rejected;
  /// the refinement rounds after the optimization (`refinement_rounds`): their count, the faces
  /// before and after, the edges split, the optimization of each round and the p99 symmetric
  /// Dirichlet energy before the first round and after each
  struct Refinement
  {
    int rounds = 0;
    std::size_t faces_before = 0, faces_after = 0, split_edges = 0;
    std::vector<Uv_optimization_report> optimizations;
    std::vector<double> p99;
    /// why the last round's map was not kept: it failed a check (the map of the round before then
    /// was), or a round before it had a lower p99 (its map was). `rounds` counts the rounds up to
    /// the map kept, `p99` has the p99 before the first round and after every round that passed its
    /// checks, `optimizations` every round that ran
    std::string rejected;
    /// the rounds did not run: the optimized map's p99 was above `defer_rounds_above` and the run
    /// on the refined input was to follow (in the first run's result only)
    bool deferred = false;
    /// the Newton steps of every round's optimization
    int newton_steps() const
    {
      int steps = 0;
      for (const Uv_optimization_report& pass : optimizations) steps += pass.iterations_first_norm + pass.iterations_fallback_norm;
      return steps;
    }
  } refinement;
  /// the run on the refined input (`refine_input_where_distorted`): whether it ran and its map was
  /// kept, what the refinement did (without its `parent_face`), the p99 of the first map and of the
  /// second, the seconds it took, and why the second map was not kept. When it was, every other member
  /// describes the second run (its `feature_mesh` refines the refined input, whose first vertices are
  /// still the input's), and `face_input_face_map()` still gives faces of the input itself
  struct Input_refinement
  {
    bool ran = false, kept = false;
    /// the first run deferred its refinement rounds (`defer_rounds_above`); when the second map is
    /// not kept, the first run was repeated with them
    bool first_rounds_deferred = false;
    Input_face_refinement_report faces;
    double p99_before = 0., p99_after = 0.;
    double seconds = 0.;
    std::string rejected;
  } input_refinement;
  /// max sector-angle error of the feature-cut charts before stitching (0 without features)
  double max_sector_error = 0.;
  struct Seconds
  {
    double features = 0., field = 0., solve = 0., overlay = 0., layout = 0., stitching = 0., simplification = 0.,
           validation = 0., optimization = 0., total = 0.;
  } seconds;
  bool ok() const { return status == Status::success; }
  /// whether `refined` holds a valid map: `ok()`, or valid with errors above the tolerance
  bool has_map() const { return status == Status::success || status == Status::above_tolerance; }
  /// whether `refined` holds a layout, valid or not: the run got past the solve and the layout
  bool has_layout() const { return status != Status::solve_failed && status != Status::cancelled && status != Status::layout_failed; }
  /// why a run has no map, as the tool says it: the stage, `message` (which names the element where it
  /// can) and `next_step`, as in "field: 2 cone or sector targets stay below ...; to try: ...";
  /// `message` alone when the visitor cancelled the run; empty when it has a map
  std::string failure_message() const
  {
    if (has_map()) return std::string();
    if (status == Status::cancelled) return message;
    return std::string(to_string(failed_stage)) + ": " + message + (next_step.empty() ? std::string() : "; to try: " + next_step);
  }
  /// whether the post-optimization ran, its map kept or rejected
  bool optimization_ran() const
  {
    return optimization.stop != Uv_optimization_report::Stop::not_run || !optimization_rejected.empty();
  }
};

namespace internal {

inline double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// the cross field's direction in every face of the refined mesh, as a 3D vector: a refined face lies
// in the plane of its face of `feature_mesh` (vertices are inserted on edges only), where the field
// is the angle theta from the face's reference halfedge
template <typename P>
std::vector<CGAL::Epick::Vector_3> refined_face_field_directions(const CGAL::Surface_mesh<P>& refined,
                                                                 const CGAL::Surface_mesh<P>& feature_mesh,
                                                                 const Cross_field<P>& field)
{
  using Vector = CGAL::Epick::Vector_3;
  std::vector<Vector> directions;
  bool found = false;
  const auto input_face = internal::find_refined_mesh_property<typename CGAL::Surface_mesh<P>::Face_index, std::size_t>(
    refined, Refined_mesh_property_names::input_face, found);
  if (!found || field.theta.size() != feature_mesh.num_faces()) return directions;
  auto point = [&](typename CGAL::Surface_mesh<P>::Vertex_index v) {
    const P& p = feature_mesh.point(v);
    return Vector(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  directions.assign(refined.num_faces(), Vector(0., 0., 0.));
  for (auto f : refined.faces()) {
    const std::size_t g = get(input_face, f);
    if (g >= field.theta.size()) continue;
    const auto h = field.reference[g];
    const Vector a = point(feature_mesh.source(h)), b = point(feature_mesh.target(h)),
                 c = point(feature_mesh.target(feature_mesh.next(h)));
    const Vector e = b - a, n = CGAL::cross_product(e, c - a);
    const double le = std::sqrt(e.squared_length()), ln = std::sqrt(n.squared_length());
    if (!(le > 0.) || !(ln > 0.)) continue;
    const Vector x = e / le, y = CGAL::cross_product(n / ln, x);
    directions[std::size_t(f)] = std::cos(field.theta[g]) * x + std::sin(field.theta[g]) * y;
  }
  return directions;
}

// the cone targets of the stitched mesh: at an input vertex the sum of the targets of its sectors
// (cut-mesh vertices, halved on the symmetry line where the double cover counts both sheets), at an
// inserted vertex those of refined_cone_targets()
template <typename P>
std::vector<double> stitched_cone_targets(const CGAL::Surface_mesh<P>& stitched, const CGAL::Surface_mesh<P>& feature_mesh,
                                          const Feature_cut_mesh<P>& cut, const Penner_triangulation& tri,
                                          const std::vector<double>& vertex_angles)
{
  std::vector<double> per_input(feature_mesh.num_vertices(), 0.);
  const auto ancestor = cut.vertex_ancestor_map();
  for (auto c : cut.mesh.vertices()) {
    const int t = static_cast<int>(std::size_t(c));
    per_input[std::size_t(get(ancestor, c))] += one_sheet_target(tri, vertex_angles, t);
  }
  return targets_by_source_vertex(stitched, per_input, "stitched_cone_targets");
}

// The largest sector-angle error of the laid-out feature-cut charts against the rows the metric was
// solved for (section 7.1): a sector alone where F^h has it alone, and the sum over each group of
// sectors joined by soft edges (Feature_constraints::joined_groups), whose sectors the relaxed system
// does not fix one by one: at a misaligned soft edge, the sectors on its two sides trade angle. A
// chart vertex is a vertex of the triangulation (first sheet); a symmetry-line vertex sums both
// sheets of the double cover, so one chart holds half of its target.
template <typename P>
double chart_sector_error(CGAL::Surface_mesh<P>& charts, const Penner_triangulation& tri,
                          const std::vector<double>& vertex_angles, const Feature_constraints& constraints)
{
  using Mesh = CGAL::Surface_mesh<P>;
  bool found = false;
  const auto input_vertex = internal::find_refined_mesh_property<typename Mesh::Vertex_index, std::size_t>(
    charts, Refined_mesh_property_names::input_vertex, found);
  if (!found) throw std::invalid_argument("chart_sector_error: the charts have no input-vertex property");
  const auto uv = halfedge_uv_map(charts);
  std::vector<double> sum(vertex_angles.size(), 0.);
  std::vector<char> seen(vertex_angles.size(), 0);
  for (auto f : charts.faces()) {
    const auto h0 = charts.halfedge(f), h1 = charts.next(h0), h2 = charts.next(h1);
    const typename Mesh::Halfedge_index hs[3] = {h0, h1, h2};
    const CGAL::Orientation o = CGAL::orientation(get(uv, h0), get(uv, h1), get(uv, h2));
    for (int i = 0; i < 3; ++i) {
      const std::size_t s = get(input_vertex, charts.target(hs[i]));
      if (s == Refined_mesh_property_names::no_index || s >= sum.size()) continue;
      sum[s] += internal::signed_corner_angle(get(uv, hs[i]), get(uv, hs[(i + 1) % 3]), get(uv, hs[(i + 2) % 3]), o);
      seen[s] = 1;
    }
  }
  auto target = [&](int t) { return one_sheet_target(tri, vertex_angles, t); };
  std::vector<char> joined(vertex_angles.size(), 0);
  double error = 0.;
  for (const Joined_sector_group& group : constraints.joined_groups) {
    double angle = 0., goal = 0.;
    bool complete = true;
    for (const int t : group.vertices) {
      if (t < 0 || std::size_t(t) >= sum.size()) continue;
      joined[std::size_t(t)] = 1;
      complete = complete && seen[std::size_t(t)];
      angle += sum[std::size_t(t)];
      goal += target(t);
    }
    if (complete) error = (std::max)(error, std::abs(angle - goal));
  }
  for (std::size_t t = 0; t < sum.size(); ++t)
    if (seen[t] && !joined[t]) error = (std::max)(error, std::abs(sum[t] - target(static_cast<int>(t))));
  return error;
}

} // namespace internal

/// \ingroup PkgPennerParameterizationRef
/// Computes a feature-aligned seamless parameterization of a triangle mesh (the whole chain of the
/// paper): feature edges (detected, read, or given), their refinement and hard edges; a
/// feature-aligned cross field and its holonomy signature; the metric in Penner coordinates on the
/// double cover of the feature-cut mesh (Algorithm 1 with its fallbacks); the overlay and layout of
/// one uv chart per region between features, each rotated so its hard features are axis-aligned; the
/// charts stitched across the feature edges (appendix E); simplification; validation with exact
/// predicates; the post-optimization of the map's shape (appendix D) and, where it stays too
/// distorted, refinement rounds. Without feature edges it is the seamless parameterization of the mesh.
///
/// On return `refined` is the mesh refined by the overlay (and the stitching, and the refinement
/// rounds, which add vertices inside input faces: `refinement_rounds`, and the refinement of the
/// input's faces when the run on it is kept: `refine_input_where_distorted`), with the uv of every
/// corner in `halfedge_uv_map(refined)`, CGAL's `e:is_feature` flag and `edge_is_hard_map()` on its
/// edges, and `vertex_input_vertex_map()`, `edge_input_edge_map()` into `result.feature_mesh` and
/// `face_input_face_map()` into `mesh` itself. When `ok()`, every uv triangle is positively oriented
/// (exact predicates), the seams are rotations by multiples of pi/2 and the cones are exact, every
/// hard feature edge is parallel to an axis, all to `options.tolerance`; `validation` lists the
/// alignment of every feature edge.
/// \throws std::invalid_argument if `mesh` is not a triangle mesh, or cone angles come with features
/// \throws Input_error for a bad feature file or angle
template <typename P>
Feature_aligned_parameterization_result<P>
compute_feature_aligned_parameterization(const CGAL::Surface_mesh<P>& mesh, CGAL::Surface_mesh<P>& refined,
                                         const Feature_aligned_parameterization_options<P>& options,
                                         const Parameterization_visitor& visitor = Parameterization_visitor());

namespace internal {

// the share of the soft feature edges a map aligns (1 without soft edges)
inline double soft_share_met(const Parameterization_validation& v)
{
  const std::size_t soft = v.soft_met + v.soft_misaligned;
  return soft == 0 ? 1. : double(v.soft_met) / double(soft);
}

// the rule for replacing a map: the later one must pass every check the first one passed
template <typename P>
bool passes_what_the_first_map_passed(bool first_ok, const Feature_aligned_parameterization_result<P>& later)
{
  return first_ok ? later.ok() : later.has_map();
}

// One run of the pipeline on `mesh`, without the run on the refined input, as a sequence of named
// stages (manual, section PennerPipeline): features, field, metric, map (layout, alignment,
// stitching, simplification, validation, the MPFR reruns), optimization with its refinement rounds;
// each stage reads what the ones before it left in `result` (and in `triangulation`, `lambda` and
// `stitch`), and returns false when the run ends there.
template <typename P>
class Pipeline_run
{
public:
  using Mesh = CGAL::Surface_mesh<P>;
  using Result = Feature_aligned_parameterization_result<P>;
  using Clock = std::chrono::steady_clock;
  using Uv_map = typename Refined_mesh_maps<P>::Halfedge_uv_map;

  Pipeline_run(const Mesh& mesh, Mesh& refined, const Feature_aligned_parameterization_options<P>& options,
               const Parameterization_visitor& visitor, double defer_rounds_above)
    : mesh(mesh), refined(refined), options(options), visitor(visitor), defer_rounds_above(defer_rounds_above)
  {
  }
  Pipeline_run(const Pipeline_run&) = delete;
  Pipeline_run& operator=(const Pipeline_run&) = delete;

  Result run()
  {
    check_input();
    if (compute_features() && compute_field() && compute_metric() && make_first_map() && optimize_map()) map_faces_to_input();
    result.seconds.total = internal::seconds_since(start);
    return std::move(result);
  }

private:
  void check_input()
  {
    refined.clear();
    for (auto f : mesh.faces())
      if (mesh.degree(f) != 3)
        throw std::invalid_argument("compute_feature_aligned_parameterization: face " + std::to_string(std::size_t(f)) +
                                    " is not a triangle");
    if (mesh.has_garbage())
      throw std::invalid_argument("compute_feature_aligned_parameterization: the mesh has garbage (call collect_garbage())");
    if (!options.cone_angles.empty() && options.features.source != Feature_source::none)
      throw std::invalid_argument("compute_feature_aligned_parameterization: prescribed cone angles need features off");
  }

  // a run that ends without a map: its stage, what went wrong and what to try (manual, section
  // PennerFailures, which lists every such message)
  void fail(Pipeline_stage s, std::string message, std::string next_step)
  {
    const std::string prefix = std::string(to_string(s)) + ": "; // as the layout's own exceptions begin
    if (message.compare(0, prefix.size(), prefix) == 0) message.erase(0, prefix.size());
    result.failed_stage = s;
    result.message = std::move(message);
    result.next_step = std::move(next_step);
  }

  // a vertex of the working mesh as a user finds it: the input's vertices come first
  std::string vertex_name(std::size_t v) const
  {
    return v < mesh.number_of_vertices() ? "input vertex " + std::to_string(v)
                                         : "vertex " + std::to_string(v) + " (added by the feature refinement)";
  }

  std::string row_name(Constraint_kind kind, const Constraint_source& source) const
  {
    std::string where;
    switch (source.element) {
    case Constraint_source::Element::input_vertex: where = " at " + vertex_name(source.index); break;
    case Constraint_source::Element::input_edge: where = " of edge " + std::to_string(source.index) + " of the feature-refined mesh"; break;
    case Constraint_source::Element::loop: where = " " + std::to_string(source.index); break;
    case Constraint_source::Element::none: break;
    }
    return std::string(to_string(kind)) + " row" + where;
  }

  bool enter(Pipeline_stage s)
  {
    if (visitor.stage_started && !visitor.stage_started(s)) {
      result.status = Result::Status::cancelled;
      result.message = std::string("cancelled before stage ") + to_string(s);
      return false;
    }
    return true;
  }

  bool compute_features()
  {
    // Features: the working mesh carries the feature structure in its property maps.
    if (!enter(Pipeline_stage::features)) return false;
    stage = Clock::now();
    work = mesh;
    {
      auto original = work.template add_property_map<SM_Face_index, std::size_t>(internal::original_face_property_name).first;
      for (auto f : work.faces()) put(original, f, std::size_t(f));
    }
    result.features = compute_feature_structure(work, options.features);
    result.has_features = result.features.feature_edges > 0;
    result.seconds.features = internal::seconds_since(stage);
    return true;
  }

  bool compute_field()
  {
    // Field and signature.
    if (!enter(Pipeline_stage::field)) return false;
    stage = Clock::now();
    const auto is_feature = edge_is_feature_map(work);
    auto compute_field_and_signature = [&]() {
      if (options.cross_field) {
        result.field = options.cross_field(work);
      } else {
        Cross_field_options field_options;
        if (options.curvature_alignment) field_options.soft_directions = salient_curvature_directions(work, is_feature);
        result.field = compute_cross_field(work, is_feature, field_options);
      }
      result.signature = compute_holonomy_signature(work, is_feature, result.field);
      result.corrections = correct_infeasible_signatures(work, is_feature, result.field, result.signature);
    };
    if (!options.cone_angles.empty()) result.signature = prescribed_signature(work, options.cone_angles);
    else compute_field_and_signature();
    result.targets_below_minimum = result.signature.below_minimum;
    result.targets_left_by_corrections = result.signature.unresolved;
    // A target no correction can lift to its minimum merges with its neighbour: one of its feature
    // edges leaves the feature set, and the features, field and signature are computed again (the
    // manual's section PennerUnresolvedTargets); each round drops at least one edge.
    for (int round = 0; result.signature.unresolved > 0 && options.cone_angles.empty() && round < 64; ++round) {
      const std::vector<Dropped_feature_edge> dropped =
        drop_features_of_unresolved_targets(work, is_feature, edge_is_hard_map(work), result.signature);
      if (dropped.empty()) break;
      result.dropped_feature_edges.insert(result.dropped_feature_edges.end(), dropped.begin(), dropped.end());
      Feature_options again = options.features;
      again.source = Feature_source::given;
      again.hard_edges_given = options.features.hard_edges_given; // else the forest is chosen again
      const Feature_report first = result.features;
      result.features = compute_feature_structure(work, again);
      result.features.detected = first.detected;
      result.features.after_cleanup = first.after_cleanup;
      result.features.refinement_vertices_added = work.number_of_vertices() - mesh.number_of_vertices();
      result.has_features = result.features.feature_edges > 0;
      compute_field_and_signature();
    }
    for (const Angle_target& a : result.signature.targets) result.cones += (!a.is_sector && a.quarter_turns != 4);
    result.component_decisions = component_target_decisions(work, result.signature, result.dropped_feature_edges);
    result.seconds.field = internal::seconds_since(stage);
    if (result.signature.unresolved > 0) {
      std::ostringstream m;
      m << result.signature.unresolved << " cone or sector targets stay below their minimum angle";
      if (!result.dropped_feature_edges.empty()) m << " after dropping " << result.dropped_feature_edges.size() << " feature edges";
      const std::vector<Component_target_decision>& parts = result.component_decisions;
      for (std::size_t c = 0; c < parts.size(); ++c) {
        if (parts[c].unresolved == 0) continue;
        const Angle_target& t = result.signature.targets[parts[c].first_unresolved];
        m << " (the first: ";
        // the part it is on, when there are several (a small part of a low-poly model)
        if (parts.size() > 1) m << "in component " << c << " of " << parts.size() << ", " << parts[c].faces << " faces: ";
        m << (t.is_sector ? "a sector of " : "a vertex of angle ") << t.input_angle * 180 / CGAL_PI << " degrees at "
          << vertex_name(t.vertex) << ", target " << t.quarter_turns << " quarter turns)";
        break;
      }
      fail(Pipeline_stage::field, m.str(),
           "a larger --feature-angle (fewer, sharper feature edges) or --features none; if neither helps, report this mesh");
      return false;
    }
    return true;
  }

  bool compute_metric()
  {
    // The metric.
    if (!enter(Pipeline_stage::solve)) return false;
    stage = Clock::now();
    if (result.has_features) {
      result.metric = compute_feature_aligned_metric(work, result.field, result.signature, &result.corrections,
                                                     options.solve, visitor.feature_solve);
      result.seconds.solve = internal::seconds_since(stage);
      if (!result.metric.has_metric()) {
        result.status = result.metric.solve.status == Feature_metric_result::Status::aborted_by_visitor
                          ? Result::Status::cancelled : Result::Status::solve_failed;
        std::ostringstream m;
        m << "no metric: the feature-aligned solve and its fallbacks failed";
        if (!result.metric.messages.empty()) m << " (" << result.metric.messages.back() << ")";
        if (result.metric.failed_row.source.element != Constraint_source::Element::none)
          m << "; furthest from its target: the " << row_name(result.metric.failed_row.kind, result.metric.failed_row.source)
            << ", error " << result.metric.failed_row.error;
        fail(Pipeline_stage::solve, m.str(),
             "--remesh (better-shaped triangles), or --features none for a map without feature alignment; if neither "
             "helps, report this mesh");
        return false;
      }
      if (result.metric.path != Feature_solve_path::feature_free && !(result.metric.solve.max_hard_error <= options.tolerance)) {
        std::ostringstream m;
        m << "the feature-aligned metric misses its hard constraints: max |F^h| " << result.metric.solve.max_hard_error
          << " (tolerance " << options.tolerance << ")";
        const Feature_metric_result& solve = result.metric.solve;
        if (solve.worst_full_row >= 0)
          m << "; furthest from its target: the "
            << row_name(solve.worst_full_constraint.kind, constraint_source(solve.worst_full_constraint, result.metric.constraints))
            << ", error " << solve.worst_full_row_error;
        fail(Pipeline_stage::solve, m.str(), "--remesh (better-shaped triangles); if it does not help, report this mesh");
        return false;
      }
      triangulation = result.metric.triangulation;
      lambda = result.metric.lambda;
      result.targets = result.metric.targets;
      stitch = result.metric.path != Feature_solve_path::feature_free;
    } else {
      triangulation = std::make_shared<Penner_triangulation>(work);
      result.targets = compute_metric_targets(*triangulation, work, result.signature,
                                              options.cone_angles.empty() ? &result.field : nullptr, &result.corrections);
      result.seamless_solve = solve_seamless_metric(*triangulation, result.targets, options.solve.feature_free_solve, visitor.newton);
      result.seconds.solve = internal::seconds_since(stage);
      if (!result.seamless_solve.ok()) {
        result.status = result.seamless_solve.status == Metric_result::Status::aborted_by_visitor ? Result::Status::cancelled
                                                                                                   : Result::Status::solve_failed;
        std::ostringstream m;
        m << "the seamless metric solve did not converge (" << to_string(result.seamless_solve.status)
          << "): max error " << result.seamless_solve.max_error;
        const Constraint_row& worst = result.seamless_solve.worst_row;
        if (worst.element >= 0) {
          if (worst.kind == Constraint_kind::vertex && worst.element < triangulation->number_of_vertices())
            m << " at " << vertex_name(std::size_t(triangulation->source_vertex(worst.element)));
          else
            m << " in the " << to_string(worst.kind) << " row " << worst.element;
        }
        fail(Pipeline_stage::solve, m.str(),
             "--repair if the input has flipped or non-manifold faces, --remesh if it has slivers; if neither helps, "
             "report this mesh");
        return false;
      }
      lambda = result.seamless_solve.lambda;
    }
    return true;
  }

  // the solver's extended-precision correction of the metric's edge coordinates
  const std::vector<double>& solver_correction() const
  {
    return stitch ? result.metric.solve.lambda_correction
                  : result.has_features ? result.metric.feature_free.lambda_correction : result.seamless_solve.lambda_correction;
  }

  // validation of the map in `refined`: sets result.validation, status and message
  void validate()
  {
    Validation_options<P> check;
    check.tolerance = options.tolerance;
    check.target_cone_angles =
      stitch ? internal::stitched_cone_targets(refined, work, *result.metric.cut, *triangulation, result.targets.vertex_angles)
             : refined_cone_targets(refined, *triangulation, result.targets.vertex_angles);
    check.is_feature_edge = feature_edge_predicate(refined);
    if (check.is_feature_edge) {
      const auto hard = edge_is_hard_map(refined);
      check.is_hard_edge = [hard](typename Mesh::Edge_index e) { return bool(get(hard, e)); };
    }
    result.validation = validate_parameterization(refined, halfedge_uv_map(refined), check);
    const bool sectors_ok = !(result.max_sector_error > options.tolerance);
    const Parameterization_validation& v = result.validation;
    result.status = v.is_valid(options.tolerance) && sectors_ok                   ? Result::Status::success
                    : v.inverted == 0 && v.degenerate == 0 && v.non_finite_uv == 0 ? Result::Status::above_tolerance
                                                                                    : Result::Status::invalid_map;
    result.message.clear();
    result.next_step.clear();
    if (!result.ok()) {
      result.failed_stage = Pipeline_stage::validation;
      result.next_step = "--precision high (the layout in MPFR), or --remesh; if neither helps, report this mesh";
      std::ostringstream m;
      m << "the map failed its checks: " << result.validation.inverted << " inverted, " << result.validation.degenerate
        << " degenerate, seam error " << (std::max)(result.validation.max_seam_angle_error, result.validation.max_seam_length_error)
        << ", cone error " << (std::max)(result.validation.max_cone_error, result.max_sector_error)
        << ", hard alignment error " << result.validation.max_hard_alignment_error << " (tolerance " << options.tolerance << ")";
      result.message = m.str();
    }
  }

  // the map of the metric with `layout_options` and the solver's `correction`, validated; false when
  // the layout failed (status layout_failed) or the visitor cancelled
  bool make_map(const Layout_options& layout_options, const std::vector<double>& correction)
  {
    Mesh charts; // the laid-out feature-cut mesh (with features)
    Pipeline_stage at = Pipeline_stage::layout; // for the message, when a stage throws
    try {
      if (stitch) {
        const Feature_cut_mesh<P>& cut = *result.metric.cut;
        result.layout = compute_seamless_layout(cut.mesh, *triangulation, lambda, charts, layout_options, correction);
        result.alignment = align_to_hard_features(work, cut, charts, options.tolerance);
        result.max_sector_error =
          internal::chart_sector_error(charts, *triangulation, result.targets.vertex_angles, result.metric.constraints);
        if (!enter(Pipeline_stage::stitching)) return false;
        stage = Clock::now();
        at = Pipeline_stage::stitching;
        result.stitching = stitch_feature_edges(work, cut, charts, refined, options.stitching);
        result.seconds.stitching = internal::seconds_since(stage);
        if (layout_options.simplify) {
          if (!enter(Pipeline_stage::simplification)) return false;
          stage = Clock::now();
          at = Pipeline_stage::simplification;
          result.simplification = simplify_parameterization(refined);
          result.seconds.simplification = result.layout.seconds_simplification + internal::seconds_since(stage);
        }
      } else {
        result.layout = compute_seamless_layout(work, *triangulation, lambda, refined, layout_options, correction);
        // the boundary on iso-lines, as the charts of a map with features have it
        result.alignment = Chart_alignment_report();
        result.alignment.rotated = result.alignment.rotated_by_boundary =
          align_boundary_to_axes(refined, &result.alignment.nudged_vertices);
        result.seconds.simplification = result.layout.seconds_simplification;
        auto hard = edge_is_hard_map(refined); // the feature-free map has no hard feature
        for (auto e : refined.edges()) put(hard, e, false);
      }
    } catch (const std::exception& e) {
      refined.clear();
      result.status = Result::Status::layout_failed;
      fail(at, e.what(), "--precision high (the layout in MPFR), or --no-simplify; if neither helps, report this mesh");
      return false;
    }
    result.seconds.overlay = result.layout.seconds_overlay;
    result.seconds.layout = result.layout.seconds_layout;

    if (!enter(Pipeline_stage::validation)) return false;
    stage = Clock::now();
    validate();
    result.seconds.validation = internal::seconds_since(stage);
    return true;
  }

  bool make_first_map()
  {
    // Layout, alignment, stitching, simplification, validation. With `Precision::automatic` a map that
    // fails its checks in double is made again with MPFR: the layout's own rerun test sees the charts
    // only, whose sector angles and hard alignment it does not know (CGAL's blade needs it).
    if (!enter(Pipeline_stage::layout)) return false;
    const std::vector<double> no_correction;
    const std::vector<double>& correction = solver_correction();
    if (!make_map(options.layout, correction)) return false;
    Layout_options high = options.layout;
    high.precision = Layout_options::Precision::high;
    if (!result.ok() && options.layout.precision == Layout_options::Precision::automatic && !result.layout.used_high_precision) {
      const std::string reason = result.message;
      if (!make_map(high, correction)) return false;
      result.layout.high_precision_reason = "the double map: " + reason;
    }
    // The solver's extended-precision correction moves the final edge coordinates by about 1e-12 at
    // most; where a chart has a triangle that thin (CGAL's cheese), that can flip it, and the MPFR map
    // of the uncorrected metric is the other candidate.
    if (!result.ok() && !correction.empty() && result.layout.used_high_precision &&
        options.layout.precision != Layout_options::Precision::double_only) {
      const std::string reason = result.message, first = result.layout.high_precision_reason;
      if (!make_map(high, no_correction)) return false;
      result.layout.high_precision_reason = first + "; the MPFR map of the extended-precision metric: " + reason +
                                            "; laid out without its correction";
    }
    return true;
  }

  // what the validation found, for a map that is not kept
  std::string failed_checks() const
  {
    std::ostringstream m;
    m << result.validation.inverted << " inverted, " << result.validation.degenerate << " degenerate, seam error "
      << (std::max)(result.validation.max_seam_angle_error, result.validation.max_seam_length_error) << ", cone error "
      << result.validation.max_cone_error << ", hard alignment error " << result.validation.max_hard_alignment_error;
    return m.str();
  }

  // Refinement rounds where the optimized (and checked) map stays too distorted. Every round's map
  // is checked again: halving edges makes uv edges short, and a seam's angle error is its rounding
  // (about 1e-16 times the uv coordinates) over the edge's length (CGAL's anchor after an earlier
  // remeshing to 0.07: 1.1e-9 after its first round). A round that fails a check, or whose
  // optimization throws, is undone, so the mesh always holds a map that passed.
  void refine_where_distorted(const Uv_optimization_options<P>& first_optimization, Uv_map& uv, bool first_ok)
  {
    Uv_optimization_options<P> round_optimization = first_optimization;
    if (options.refinement_iterations > 0) round_optimization.max_total_iterations = options.refinement_iterations;
    std::vector<double> energy;
    double p99 = internal::measure_distortion(refined, uv, energy).symmetric_dirichlet_p99;
    result.refinement.faces_before = result.refinement.faces_after = refined.number_of_faces();
    result.refinement.p99.push_back(p99);
    // The rounds are for the p99, and a round can raise it (its optimization spends the steps on
    // the largest energies; CGAL's mpi: 139, 58, then 202) while a later one lowers it again (eight
    // towards a target of 5): every round runs, and the map of the round with the lowest p99 is kept.
    Mesh best; // the map of round best_round, copied once a round has run
    double best_p99 = p99;
    int ran = 0, best_round = 0;
    std::size_t split_edges = 0, best_split_edges = 0;
    while (ran < options.refinement_rounds && p99 > options.quality_target &&
           double(refined.number_of_faces()) <= options.refinement_growth * double(result.refinement.faces_before) &&
           !(round_optimization.time_limit > 0. && internal::seconds_since(stage) > round_optimization.time_limit)) {
      // the faces above the target and those around their vertices: a corner or a cone needs its
      // whole fan refined (CGAL's hand: p99 12.7 after three rounds on the faces above the target
      // alone, 9.4 with their vertices' fans)
      std::vector<char> distorted_vertex(refined.num_vertices(), 0), selected(refined.num_faces(), 0);
      for (auto f : refined.faces())
        if (energy[std::size_t(f)] > options.quality_target)
          for (auto v : CGAL::vertices_around_face(refined.halfedge(f), refined)) distorted_vertex[std::size_t(v)] = 1;
      for (auto f : refined.faces())
        for (auto v : CGAL::vertices_around_face(refined.halfedge(f), refined))
          if (distorted_vertex[std::size_t(v)]) selected[std::size_t(f)] = 1;
      Mesh previous = refined;
      if (ran == 0) best = previous;
      const Face_refinement_report split =
        refine_distorted_faces(refined, [&](typename Mesh::Face_index f) { return bool(selected[std::size_t(f)]); });
      if (split.split_edges == 0) break;
      if (!round_optimization.face_directions.empty()) {
        std::vector<typename Uv_optimization_options<P>::Vector_3> directions(split.parent_face.size());
        for (std::size_t f = 0; f < directions.size(); ++f)
          if (split.parent_face[f] < round_optimization.face_directions.size())
            directions[f] = round_optimization.face_directions[split.parent_face[f]];
        round_optimization.face_directions.swap(directions);
      }
      uv = halfedge_uv_map(refined);
      std::string failure;
      try {
        result.refinement.optimizations.push_back(optimize_parameterization(refined, uv, round_optimization));
        validate();
        if (!passes_what_the_first_map_passed(first_ok, result)) failure = "failed a check the first map passed: " + failed_checks();
      } catch (const std::exception& e) {
        result.refinement.optimizations.emplace_back();
        result.refinement.optimizations.back().message = e.what();
        failure = std::string("threw: ") + e.what();
      }
      ++ran;
      if (!failure.empty()) {
        result.refinement.rejected = "round " + std::to_string(ran) + " " + failure + "; the map of the round before is kept";
        refined = previous;
        uv = halfedge_uv_map(refined);
        validate();
        break;
      }
      split_edges += split.split_edges;
      p99 = internal::measure_distortion(refined, uv, energy).symmetric_dirichlet_p99;
      result.refinement.p99.push_back(p99);
      if (p99 < best_p99) {
        best = refined;
        best_p99 = p99;
        best_round = ran;
        best_split_edges = split_edges;
      }
    }
    if (int(result.refinement.p99.size()) - 1 > best_round) {
      // the last map is not the best one
      std::ostringstream m;
      m << "round" << (int(result.refinement.p99.size()) - 1 > best_round + 1 ? "s " : " ") << best_round + 1;
      if (int(result.refinement.p99.size()) - 1 > best_round + 1) m << " to " << result.refinement.p99.size() - 1;
      m << " did not lower the p99 below " << best_p99 << "; the map of ";
      if (best_round == 0) m << "the optimization before the rounds is kept";
      else m << "round " << best_round << " is kept";
      if (!result.refinement.rejected.empty()) m << " (" << result.refinement.rejected << ")";
      result.refinement.rejected = m.str();
      refined = best;
      uv = halfedge_uv_map(refined);
      validate();
    }
    result.refinement.rounds = best_round;
    result.refinement.split_edges = best_split_edges;
    result.refinement.faces_after = refined.number_of_faces();
  }

  bool optimize_map()
  {
    // The post-optimization (appendix D) of a valid map. Its constraints keep seams, cones and aligned
    // features to rounding, and its line search every triangle positive; the optimized map is checked
    // again all the same, and the first one is kept unless the second passes what the first passed.
    result.unoptimized_validation = result.validation;
    if (!options.optimize || !result.has_map()) return true;
    if (!enter(Pipeline_stage::optimization)) return false;
    stage = Clock::now();
    auto uv = halfedge_uv_map(refined);
    std::vector<CGAL::Epick::Point_2> first_uv(refined.num_halfedges());
    for (auto h : refined.halfedges()) first_uv[std::size_t(h)] = get(uv, h);
    const Parameterization_validation first_validation = result.validation;
    const typename Result::Status first_status = result.status;
    const std::string first_message = result.message;
    const bool first_ok = result.ok();
    Uv_optimization_options<P> optimization = options.optimization;
    if (optimization.face_directions.empty() && options.optimization_follows_field)
      optimization.face_directions = internal::refined_face_field_directions(refined, work, result.field);
    if (optimization.time_limit == 0. && options.optimization_time_share > 0.)
      optimization.time_limit =
        (std::max)(options.optimization_time_share * internal::seconds_since(start), options.optimization_minimum_seconds);
    try {
      result.optimization = optimize_parameterization(refined, uv, optimization);
    } catch (const std::exception& e) {
      result.optimization.message = e.what();
    }
    if (result.optimization.changed) {
      validate();
      // Eq. 18 with p = 2 spends the steps on the largest face energies, which can raise the p99 of
      // a map whose worst triangles are far worse than the rest (CGAL's mpi on its refined input: 7.4
      // before, 38.9 after): the optimization must not take a map that meets the quality target above it.
      const double p99_before = result.optimization.quality_before.symmetric_dirichlet_p99;
      const double p99_after = result.optimization.quality_after.symmetric_dirichlet_p99;
      std::ostringstream rejection;
      if (!passes_what_the_first_map_passed(first_ok, result))
        rejection << "the optimized map failed a check the first one passed: " << failed_checks();
      else if (p99_before <= options.quality_target && p99_after > options.quality_target)
        rejection << "the optimization raised the symmetric Dirichlet p99 above the quality target (" << p99_before
                  << " -> " << p99_after << ")";
      if (!rejection.str().empty()) {
        result.optimization_rejected = rejection.str();
        for (auto h : refined.halfedges()) put(uv, h, first_uv[std::size_t(h)]);
        result.validation = first_validation;
        result.status = first_status;
        result.message = first_message;
      } else {
        result.optimized = true;
        if (options.refinement_rounds > 0 && p99_after > options.quality_target && p99_after > defer_rounds_above)
          result.refinement.deferred = true;
        else if (options.refinement_rounds > 0)
          refine_where_distorted(optimization, uv, first_ok);
      }
    } else if (!result.optimization.message.empty()) {
      result.optimization_rejected = "the optimization did not run: " + result.optimization.message;
    }
    result.seconds.optimization = internal::seconds_since(stage);
    return true;
  }

  void map_faces_to_input()
  {
    // faces of the input mesh itself, through the feature refinement
    auto input_face = face_input_face_map(refined);
    const auto original = work.template property_map<SM_Face_index, std::size_t>(internal::original_face_property_name).first;
    for (auto f : refined.faces())
      put(input_face, f, get(original, SM_Face_index(static_cast<typename Mesh::size_type>(get(input_face, f)))));
  }

  const Mesh& mesh;
  Mesh& refined;
  const Feature_aligned_parameterization_options<P>& options;
  const Parameterization_visitor& visitor;
  const double defer_rounds_above;
  const Clock::time_point start = Clock::now();
  Clock::time_point stage = start;
  Result result;
  Mesh& work = result.feature_mesh; // the working mesh: the input with its feature structure
  std::shared_ptr<Penner_triangulation> triangulation;
  Eigen::VectorXd lambda;
  bool stitch = false; // the map is made of feature-cut charts and stitched
};

// one run of the pipeline on `mesh`, without the run on the refined input
template <typename P>
Feature_aligned_parameterization_result<P>
compute_feature_aligned_parameterization_once(const CGAL::Surface_mesh<P>& mesh, CGAL::Surface_mesh<P>& refined,
                                              const Feature_aligned_parameterization_options<P>& options,
                                              const Parameterization_visitor& visitor,
                                              double defer_rounds_above = std::numeric_limits<double>::infinity())
{
  return Pipeline_run<P>(mesh, refined, options, visitor, defer_rounds_above).run();
}

} // namespace internal

template <typename P>
Feature_aligned_parameterization_result<P>
compute_feature_aligned_parameterization(const CGAL::Surface_mesh<P>& mesh, CGAL::Surface_mesh<P>& refined,
                                         const Feature_aligned_parameterization_options<P>& options,
                                         const Parameterization_visitor& visitor)
{
  using Mesh = CGAL::Surface_mesh<P>;
  const auto start = std::chrono::steady_clock::now();
  // when the optimization ran: a map it could not improve at all (CGAL's cheese, whose hard features
  // fix nearly every value: p99 9451, 6.74 on the refined input) is the one that most needs other triangles
  const bool may_apply = options.refine_input_where_distorted && options.optimize && options.cone_angles.empty() &&
                         !options.cross_field && !options.features.hard_edges_given &&
                         (options.features.source == Feature_source::automatic || options.features.source == Feature_source::none);
  auto result = internal::compute_feature_aligned_parameterization_once(
    mesh, refined, options, visitor, may_apply ? options.defer_rounds_above : std::numeric_limits<double>::infinity());
  if (!may_apply || !result.has_map()) return result;
  std::vector<double> energy;
  const double p99 = internal::measure_distortion(refined, halfedge_uv_map(refined), energy).symmetric_dirichlet_p99;
  if (!(p99 > options.quality_target)) return result;

  const auto second_start = std::chrono::steady_clock::now();
  typename Feature_aligned_parameterization_result<P>::Input_refinement record;
  record.ran = true;
  record.p99_before = p99;
  record.first_rounds_deferred = result.refinement.deferred;
  Mesh refined_input;
  try {
    record.faces = refine_input_faces(mesh, refined_input, options.input_refinement_edge_length);
  } catch (const std::exception& e) {
    record.rejected = std::string("the refinement threw: ") + e.what();
  }
  if (record.rejected.empty()) {
    const std::vector<std::size_t> parent = std::move(record.faces.parent_face);
    record.faces.parent_face.clear();
    Feature_aligned_parameterization_options<P> second_options = options;
    second_options.refine_input_where_distorted = false;
    if (options.input_refinement_round_iterations > 0)
      second_options.refinement_iterations = options.input_refinement_round_iterations;
    Mesh second_refined;
    auto second = internal::compute_feature_aligned_parameterization_once(refined_input, second_refined, second_options, visitor);
    if (second.has_map())
      record.p99_after =
        internal::measure_distortion(second_refined, halfedge_uv_map(second_refined), energy).symmetric_dirichlet_p99;
    // the second map replaces the first only if it passes every check the first one passed, and is better
    if (!internal::passes_what_the_first_map_passed(result.ok(), second))
      record.rejected = "the map of the refined input failed a check the first one passed" +
                        (second.message.empty() ? std::string() : ": " + second.message);
    else if (!(record.p99_after < p99))
      record.rejected = "the map of the refined input is not better";
    else if (internal::soft_share_met(second.validation) < internal::soft_share_met(result.validation)) {
      // the paper's point is the features: a lower p99 does not pay for soft features lost (CGAL's
      // b9_mesh: 53 of 53 met on its own faces, 3 of 198 on the refined input's)
      std::ostringstream m;
      m << "the map of the refined input aligns a smaller share of the soft feature edges (" << second.validation.soft_met << " of "
        << second.validation.soft_met + second.validation.soft_misaligned << " against " << result.validation.soft_met << " of "
        << result.validation.soft_met + result.validation.soft_misaligned << ")";
      record.rejected = m.str();
    }
    if (record.rejected.empty()) {
      auto input_face = face_input_face_map(second_refined);
      for (auto f : second_refined.faces()) put(input_face, f, parent[get(input_face, f)]);
      refined = std::move(second_refined);
      record.kept = true;
      record.seconds = internal::seconds_since(second_start);
      second.input_refinement = std::move(record);
      second.seconds.total = internal::seconds_since(start);
      return second;
    }
  }
  if (result.refinement.deferred) {
    // the refined input's map is not kept: the first run again, with the rounds it deferred (the same
    // map before them, the run being deterministic)
    refined.clear();
    result = internal::compute_feature_aligned_parameterization_once(mesh, refined, options, visitor);
  }
  record.seconds = internal::seconds_since(second_start);
  result.input_refinement = std::move(record);
  result.seconds.total = internal::seconds_since(start);
  return result;
}

/// \ingroup PkgPennerParameterizationRef
/// `compute_feature_aligned_parameterization()` with CGAL named parameters, all optional:
/// - `CGAL::parameters::edge_is_constrained_map(m)`: the feature edges (edge -> bool of `mesh`),
///   taken as given instead of detected;
/// - `CGAL::parameters::sharpness_angle(degrees)`: the dihedral angle above which an edge is sharp (60);
/// - `Penner_parameterization::parameters::feature_source(s)`, `feature_file(path)`: where the
///   features come from (`Feature_source::automatic`; a file sets `file`);
/// - `Penner_parameterization::parameters::hard_edge_map(m)`: the hard feature edges;
/// - `Penner_parameterization::parameters::cone_angles(v)`: prescribed cones, without features;
/// - `Penner_parameterization::parameters::layout_precision(p)`: `Layout_options::Precision`;
/// - `CGAL::parameters::do_collapse(bool)`: simplify the refined mesh (`true`);
/// - `CGAL::parameters::accuracy(tol)`: the tolerance of seams, cones and hard alignment (1e-10);
/// - `Penner_parameterization::parameters::optimize(bool)`: the post-optimization of the map (`true`);
/// - `CGAL::parameters::visitor(v)`: a `Parameterization_visitor`;
/// - `Penner_parameterization::parameters::options(o)`: every other option.
/// Example: `compute_feature_aligned_parameterization(mesh, refined, CGAL::parameters::sharpness_angle(45.).do_collapse(false))`.
template <typename P, typename NamedParameters = CGAL::parameters::Default_named_parameters>
Feature_aligned_parameterization_result<P>
compute_feature_aligned_parameterization(const CGAL::Surface_mesh<P>& mesh, CGAL::Surface_mesh<P>& refined,
                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  using Mesh = CGAL::Surface_mesh<P>;
  namespace own = Penner_parameterization::parameters::internal_np;
  Feature_aligned_parameterization_options<P> options =
    choose_parameter(get_parameter(np, own::options), Feature_aligned_parameterization_options<P>());
  // given feature or hard flags go on a copy, so that `mesh` stays as it is; without them the
  // pipeline's own working copy is the only one
  std::optional<Mesh> flagged;
  if constexpr (internal::has_feature_flag_parameters<NamedParameters>()) flagged.emplace(mesh);
  internal::apply_feature_parameters(flagged ? &*flagged : static_cast<Mesh*>(nullptr), np, options.features);
  options.cone_angles = choose_parameter(get_parameter(np, own::cone_angles), options.cone_angles);
  if constexpr (!is_default_parameter<NamedParameters, own::cone_angles_t>::value &&
                is_default_parameter<NamedParameters, CGAL::internal_np::edge_is_constrained_t>::value)
    options.features.source = Feature_source::none; // prescribed cones are for a mesh without features
  options.layout.precision = choose_parameter(get_parameter(np, own::layout_precision), options.layout.precision);
  options.layout.simplify = choose_parameter(get_parameter(np, CGAL::internal_np::do_collapse), options.layout.simplify);
  options.tolerance = choose_parameter(get_parameter(np, CGAL::internal_np::accuracy), options.tolerance);
  options.optimize = choose_parameter(get_parameter(np, own::optimize), options.optimize);
  const Parameterization_visitor visitor =
    choose_parameter(get_parameter(np, CGAL::internal_np::visitor), Parameterization_visitor());
  return compute_feature_aligned_parameterization(flagged ? *flagged : mesh, refined, options, visitor);
}

#ifdef CGAL_PENNER_PARAMETERIZATION_COMPILED
// compiled in CGAL::Penner_parameterization_compiled (internal/compiled_library.h)
extern template Feature_aligned_parameterization_result<internal::compiled::Point>
compute_feature_aligned_parameterization<internal::compiled::Point>(
  const internal::compiled::Mesh&, internal::compiled::Mesh&,
  const Feature_aligned_parameterization_options<internal::compiled::Point>&, const Parameterization_visitor&);
#endif

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_COMPUTE_FEATURE_ALIGNED_PARAMETERIZATION_H
