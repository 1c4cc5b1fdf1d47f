// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_IO_WRITE_REPORT_JSON_H
#define CGAL_PENNER_PARAMETERIZATION_IO_WRITE_REPORT_JSON_H

// The JSON report of a run (manual, section PennerReport): the sections the tool writes with
// --report, from the library's result structs, so that a program calling the library gets the same
// report. Needs nlohmann-json (Debian's nlohmann-json3-dev, header-only), as the tool does.

#include <CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h>
#include <CGAL/Penner_parameterization/IO/write_file_atomically.h>
#include <CGAL/Penner_parameterization/input/mesh_statistics.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>
#include <CGAL/Penner_parameterization/input/remesh_input.h>
#include <CGAL/Penner_parameterization/validation/measure_distortion.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/number_type_config.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>
#include <string>

namespace CGAL {
namespace Penner_parameterization {
namespace IO {

/// \ingroup PkgPennerParameterizationIO
/// A report: nlohmann-json's ordered_json keeps the members in the order they were set.
using Report_json = nlohmann::ordered_json;

/// \ingroup PkgPennerParameterizationIO
/// writes `j` as the tool's report: one member a line in objects, two spaces per level, arrays on
/// one line, reals with 17 significant digits and the non-finite ones as null (JSON has no inf or
/// nan). nlohmann's dump() puts every array element on its own line, which makes the per-component
/// lists and histograms of a report hard to read.
inline void write_report_json(std::ostream& out, const Report_json& j, int indent = 0)
{
  switch (j.type()) {
  case Report_json::value_t::object: {
    if (j.empty()) {
      out << "{}";
      return;
    }
    out << "{\n";
    std::size_t k = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++k) {
      out << std::string(static_cast<std::size_t>(indent + 2), ' ') << Report_json(it.key()).dump() << ": ";
      write_report_json(out, it.value(), indent + 2);
      out << (k + 1 < j.size() ? ",\n" : "\n");
    }
    out << std::string(static_cast<std::size_t>(indent), ' ') << "}";
    return;
  }
  case Report_json::value_t::array: {
    out << "[";
    for (std::size_t i = 0; i < j.size(); ++i) {
      out << (i ? ", " : "");
      write_report_json(out, j[i], indent + 2);
    }
    out << "]";
    return;
  }
  case Report_json::value_t::number_float: {
    const double x = j.get<double>();
    if (!std::isfinite(x)) {
      out << "null";
      return;
    }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", x);
    out << buffer;
    return;
  }
  default:
    out << j.dump(); // null, booleans, integers and strings (escaped) as nlohmann writes them
  }
}

/// \ingroup PkgPennerParameterizationIO
/// writes `report` to the file `path` as `write_report_json()` does, with a final newline; the file
/// appears whole or not at all (`write_file_atomically()`)
inline void write_report_json_file(const std::string& path, const Report_json& report)
{
  write_file_atomically(path, [&](std::ostream& out) {
    write_report_json(out, report);
    out << "\n";
  });
}

/// \ingroup PkgPennerParameterizationIO
/// The sections of a report, one per result struct (manual, section PennerReport lists their members).
inline Report_json repair_to_json(const Input_notices::Repair& repair)
{
  Report_json j = Report_json::object();
  j["welded_points"] = repair.welded_points;
  j["weld_distance"] = repair.weld_distance;
  j["merged_points"] = repair.merged_points;
  j["removed_polygons"] = repair.removed_polygons;
  j["removed_degenerate"] = repair.removed_degenerate;
  j["reoriented_faces"] = repair.reoriented_faces;
  j["duplicated_points"] = repair.duplicated_points;
  j["duplicated_vertices"] = repair.duplicated_vertices;
  j["removed_components"] = repair.removed_components;
  j["component_faces"] = repair.component_faces;
  return j;
}

inline Report_json remeshing_to_json(const Remeshing_report& r)
{
  Report_json j = Report_json::object();
  j["target_edge_length"] = r.target_edge_length;
  j["faces_before"] = r.faces_before;
  j["faces_after"] = r.faces_after;
  j["protected_edges"] = r.protected_edges_before;
  j["fixed_vertices"] = r.fixed_vertices;
  j["min_angle_degrees_before"] = r.min_angle_degrees_before;
  j["min_angle_degrees_after"] = r.min_angle_degrees_after;
  return j;
}

inline Report_json statistics_to_json(const Mesh_statistics& stats)
{
  Report_json j = Report_json::object();
  j["vertices"] = stats.vertices;
  j["faces"] = stats.faces;
  j["edges"] = stats.edges;
  j["components"] = stats.components.size();
  Report_json genus = Report_json::array();
  Report_json loops = Report_json::array();
  for (const Component_statistics& c : stats.components) {
    genus.push_back(c.genus);
    loops.push_back(c.boundary_loops);
  }
  j["genus"] = genus;
  j["boundary_loops"] = loops;
  return j;
}

// {"kpi/2": count} for a histogram of multiples of pi/2
inline Report_json quarter_turn_histogram(const std::map<int, std::size_t>& h)
{
  Report_json j = Report_json::object();
  for (const auto& entry : h) j[std::to_string(entry.first) + "pi/2"] = entry.second;
  return j;
}

inline Report_json features_to_json(const Feature_report& f)
{
  Report_json j = Report_json::object();
  j["detected"] = f.detected;
  j["after_cleanup"] = f.after_cleanup;
  j["feature_edges"] = f.feature_edges;
  j["hard"] = f.hard;
  j["soft"] = f.soft;
  j["feature_components"] = f.feature_components;
  j["cut_components"] = f.cut_components;
  j["sectors"] = f.sectors;
  j["refinement_vertices_added"] = f.refinement_vertices_added;
  return j;
}

template <typename P>
Report_json field_to_json(const Feature_aligned_parameterization_result<P>& result)
{
  const Holonomy_signature& signature = result.signature;
  const Signature_corrections& corrections = result.corrections;
  std::map<int, std::size_t> cones, sectors;
  for (const Angle_target& t : signature.targets) {
    if (t.is_sector) ++sectors[t.quarter_turns];
    else if (t.quarter_turns != 4) ++cones[t.quarter_turns];
  }
  std::size_t total_cones = 0, total_sectors = 0;
  for (const auto& entry : cones) total_cones += entry.second;
  for (const auto& entry : sectors) total_sectors += entry.second;
  Report_json j = Report_json::object();
  j["cones"] = total_cones;
  j["cone_angles"] = quarter_turn_histogram(cones);
  j["feature_sectors"] = total_sectors;
  j["sector_angles"] = quarter_turn_histogram(sectors);
  j["max_rounding_error"] = signature.max_rounding_error;
  Report_json list = Report_json::array();
  for (const std::string& m : signature.corrections) list.push_back(m);
  for (const std::string& m : corrections.messages) list.push_back(m);
  j["corrections"] = list;
  j["path_corrections"] = signature.path_corrections;
  // what became of the targets below their minimum (manual, section PennerUnresolvedTargets)
  j["below_minimum"] = result.targets_below_minimum;
  j["resolved_by_correction"] = result.targets_below_minimum - result.targets_left_by_corrections;
  j["resolved_by_dropping"] = result.targets_left_by_corrections - std::min(result.targets_left_by_corrections, signature.unresolved);
  j["unresolved"] = signature.unresolved;
  Report_json dropped = Report_json::array();
  for (const Dropped_feature_edge& d : result.dropped_feature_edges) {
    Report_json e = Report_json::object();
    e["edge"] = {d.source, d.target};
    e["vertex"] = d.vertex;
    e["quarter_turns"] = d.quarter_turns;
    e["minimum_quarter_turns"] = d.minimum_quarter_turns;
    e["hard"] = d.was_hard;
    e["reason"] = d.reason;
    dropped.push_back(e);
  }
  j["dropped_feature_edges"] = dropped;
  // per connected component, what became of its targets (manual, section PennerComponentDecisions)
  Report_json components = Report_json::array();
  for (const Component_target_decision& d : result.component_decisions) {
    Report_json c = Report_json::object();
    c["faces"] = d.faces;
    c["cones"] = d.cones;
    c["below_minimum"] = d.below_minimum;
    c["raised"] = d.raised;
    c["dropped_feature_edges"] = d.dropped_feature_edges;
    c["unresolved"] = d.unresolved;
    c["decision"] = d.decision;
    components.push_back(c);
  }
  j["components"] = components;
  return j;
}

template <typename P>
Report_json layout_to_json(const Feature_aligned_parameterization_result<P>& r, const Parameterization_validation& v)
{
  const Layout_report& l = r.layout;
  Report_json j = Report_json::object();
  j["vertices"] = v.vertices;
  j["faces"] = v.faces;
  j["crossings"] = l.crossings;
  j["flips"] = l.flips;
  j["cut_edges"] = l.cut_edges;
  j["inverted"] = v.inverted;
  j["degenerate"] = v.degenerate;
  j["max_seam_error"] = std::max(v.max_seam_angle_error, v.max_seam_length_error);
  j["max_seam_angle_error"] = v.max_seam_angle_error;
  j["max_seam_length_error"] = v.max_seam_length_error;
  j["seam_edges"] = v.seam_edges;
  j["max_cone_error"] = std::max(v.max_cone_error, r.max_sector_error);
  j["max_sector_error"] = r.max_sector_error;
  j["feature_edges"] = v.per_input_edge ? v.hard_feature_edges + v.soft_feature_edges : v.feature_edges;
  j["max_feature_alignment_error"] = v.max_feature_alignment_error;
  j["hard_edges"] = v.hard_feature_edges;
  j["hard_max_error"] = v.max_hard_alignment_error;
  j["soft_met"] = v.soft_met;
  j["soft_misaligned"] = v.soft_misaligned;
  j["soft_max_error"] = v.max_soft_alignment_error;
  j["stitched_edges"] = r.stitching.stitched_edges;
  j["stitch_insertions"] = r.stitching.insertions;
  j["stitch_merged_points"] = r.stitching.merged_points;
  j["charts_rotated"] = r.alignment.rotated;
  j["charts_rotated_by_boundary"] = r.alignment.rotated_by_boundary;
  j["snapped_lines"] = r.alignment.snapped_lines;
  j["unsnapped_lines"] = r.alignment.unsnapped_lines;
  j["nudged_vertices"] = r.alignment.nudged_vertices;
  j["min_uv_angle"] = v.min_uv_angle;
  j["overlay_vertices_inserted"] = l.inserted_before_simplification;
  j["removed_by_simplification"] = l.removed_by_simplification + r.simplification.removed;
  j["simplification_pass_limit"] = r.simplification.reached_pass_limit;
  j["used_high_precision"] = l.used_high_precision;
  if (l.used_high_precision) j["high_precision_reason"] = l.high_precision_reason;
  return j;
}

// The loops actually built on the surface of the solve (the mesh, or the double cover of the
// feature-cut mesh), with their targets: loops, component_loops, loop_rounding_error, loop_targets
// (by multiple of pi/2) and component_angles (kappa^fc, by multiple of pi/2).
inline void add_loops_to_json(Report_json& j, const Metric_targets& targets)
{
  const double quarter = CGAL_PI / 2;
  std::map<int, std::size_t> loop_targets, component_angles;
  for (double kappa : targets.loop_holonomies) ++loop_targets[int(std::lround(kappa / quarter))];
  for (double kappa : targets.component_angles) ++component_angles[int(std::lround(kappa / quarter))];
  j["loops"] = targets.loops.size() - targets.component_loops;
  j["component_loops"] = targets.component_loops;
  j["dropped_torus_loops"] = targets.dropped_torus_loops;
  j["loop_rounding_error"] = targets.max_loop_rounding_error;
  j["loop_targets"] = quarter_turn_histogram(loop_targets);
  j["component_angles"] = quarter_turn_histogram(component_angles);
}

inline Report_json quality_to_json(const Distortion_statistics& d, double min_uv_angle)
{
  Report_json j;
  j["symmetric_dirichlet_mean"] = d.symmetric_dirichlet_mean;
  j["symmetric_dirichlet_p99"] = d.symmetric_dirichlet_p99;
  j["symmetric_dirichlet_max"] = d.symmetric_dirichlet_max;
  j["conformal_above_2_share"] = d.conformal_above_2_share;
  j["conformal_max"] = d.conformal_max;
  j["min_uv_angle_degrees"] = min_uv_angle * 180 / CGAL_PI;
  j["uv_scale"] = d.uv_scale;
  return j;
}

template <typename P>
Report_json refinement_to_json(const Feature_aligned_parameterization_result<P>& r)
{
  const auto& refinement = r.refinement;
  Report_json j = Report_json::object();
  j["rounds"] = refinement.rounds;
  j["faces_before"] = refinement.faces_before;
  j["faces_after"] = refinement.faces_after;
  j["split_edges"] = refinement.split_edges;
  j["p99"] = refinement.p99;
  int factorizations = 0;
  double seconds = 0.;
  for (const Uv_optimization_report& pass : refinement.optimizations) {
    factorizations += pass.factorizations;
    seconds += pass.seconds;
  }
  j["newton_steps"] = refinement.newton_steps();
  j["factorizations"] = factorizations;
  j["optimization_seconds"] = seconds;
  if (!refinement.rejected.empty()) j["rejected"] = refinement.rejected;
  return j;
}

template <typename P>
Report_json input_refinement_to_json(const Feature_aligned_parameterization_result<P>& r)
{
  const auto& i = r.input_refinement;
  Report_json j = Report_json::object();
  j["kept"] = i.kept;
  j["target_edge_length"] = i.faces.target_edge_length;
  j["faces_before"] = i.faces.faces_before;
  j["faces_after"] = i.faces.faces_after;
  j["vertices_added"] = i.faces.vertices_added;
  j["edges_split"] = i.faces.edges_split;
  j["capped_faces"] = i.faces.capped_faces;
  j["min_angle_degrees_before"] = i.faces.min_angle_degrees_before;
  j["min_angle_degrees_after"] = i.faces.min_angle_degrees_after;
  j["p99_before"] = i.p99_before;
  j["p99_after"] = i.p99_after;
  j["first_rounds_deferred"] = i.first_rounds_deferred;
  j["seconds"] = i.seconds;
  if (!i.rejected.empty()) j["rejected"] = i.rejected;
  return j;
}

template <typename P>
Report_json optimization_to_json(const Feature_aligned_parameterization_result<P>& r)
{
  const Uv_optimization_report& o = r.optimization;
  Report_json j = Report_json::object();
  j["kept"] = r.optimized;
  if (!r.optimization_rejected.empty()) j["rejected"] = r.optimization_rejected;
  j["stop"] = to_string(o.stop);
  j["iterations_first_norm"] = o.iterations_first_norm;
  j["iterations_fallback_norm"] = o.iterations_fallback_norm;
  j["final_norm"] = o.final_norm;
  j["energy_start"] = o.energy_start;
  j["energy_start_final_norm"] = o.energy_start_final_norm;
  j["energy_end"] = o.energy_end;
  j["uv_values"] = o.uv_values;
  j["free_variables"] = o.free_variables;
  j["rank"] = o.rank;
  j["dependent_rows"] = o.dependent_rows;
  j["seam_rows"] = o.seam_rows;
  j["feature_rows"] = o.feature_rows;
  j["boundary_rows"] = o.boundary_rows;
  j["soft_rows"] = o.soft_rows;
  j["unaligned_boundary_edges"] = o.unaligned_boundary_edges;
  j["max_constraint_residual_before"] = o.max_constraint_residual_before;
  j["max_constraint_residual_after"] = o.max_constraint_residual_after;
  j["sanitized"] = o.sanitized;
  j["max_soft_residual_before"] = o.max_soft_residual_before;
  j["max_soft_residual_after"] = o.max_soft_residual_after;
  j["steps_limited_by_flips"] = o.steps_limited_by_flips;
  j["refused_trials"] = o.refused_trials;
  j["regularized_steps"] = o.regularized_steps;
  j["factorizations"] = o.factorizations;
  j["reused_factorizations"] = o.reused_factorizations;
  j["own_ordering_fallback"] = o.own_ordering_fallback;
  j["seconds_assembly"] = o.seconds_assembly;
  j["seconds_factorization"] = o.seconds_factorization;
  j["seconds_line_search"] = o.seconds_line_search;
  return j;
}

inline Report_json solve_to_json(const Metric_result& r)
{
  Report_json j = Report_json::object();
  j["status"] = to_string(r.status);
  j["newton_iterations"] = r.newton_iterations;
  j["linear_solves"] = r.linear_solves;
  j["constraints"] = r.number_of_constraints;
  j["loop_constraints"] = r.number_of_loop_constraints;
  j["max_error"] = r.max_error;
  j["max_vertex_error"] = r.max_vertex_error;
  j["angle_error_sum"] = r.angle_error_sum;
  j["extended_angle_error_sum"] = r.extended_angle_error_sum;
  j["extended_max_error"] = r.extended_max_error;
  j["min_angle"] = r.min_angle;
  j["flips"] = r.flips;
  j["seconds_per_solve"] = r.seconds_per_solve;
  j["linear_solver"] = r.linear_solver;
  return j;
}

template <typename P>
Report_json feature_solve_to_json(const Feature_aligned_metric<P>& m)
{
  const Feature_metric_result& r = m.solve;
  Report_json j = Report_json::object();
  const bool feature_free = m.path == Feature_solve_path::feature_free;
  j["status"] = !m.has_metric() ? std::string("failed")
                : feature_free ? std::string(to_string(m.feature_free.status))
                               : std::string(to_string(r.status));
  j["path"] = to_string(m.path);
  if (!feature_free && m.has_metric()) j["stop"] = to_string(r.stop);
  j["linear_solves"] = m.linear_solves;
  j["warm_start_solves"] = r.warm_start_solves;
  j["projection_solves"] = r.projection_solves;
  j["outer_solves"] = r.outer_solves;
  j["projections"] = r.projections;
  j["outer_iterations"] = r.outer_iterations;
  j["newton_iterations"] = feature_free ? m.feature_free.newton_iterations : r.newton_iterations;
  j["regularized_solves"] = r.regularized_solves;
  j["constraints_full"] = m.full_rows;
  j["constraints_hard"] = m.hard_rows;
  j["length_constraints"] = m.length_rows;
  j["max_hard_error"] = feature_free ? m.feature_free.max_vertex_error : r.max_hard_error;
  j["max_full_error"] = feature_free ? m.feature_free.max_vertex_error : r.max_full_error;
  j["soft_edges"] = m.soft.soft_edges;
  j["soft_edges_met"] = m.soft.met;
  Report_json worst = Report_json::object();
  worst["error"] = m.soft.worst_error;
  worst["input_edge"] = m.soft.worst_edge;
  worst["kind"] = to_string(m.soft.worst_kind);
  if (m.soft.soft_edges > 0) j["worst_soft_constraint"] = worst;
  if (!feature_free && r.worst_full_row >= 0) {
    const Constraint_source source = constraint_source(r.worst_full_constraint, m.constraints);
    Report_json w = Report_json::object();
    w["error"] = r.worst_full_row_error;
    w["kind"] = to_string(r.worst_full_constraint.kind);
    w[to_string(source.element)] = source.index;
    j["worst_full_constraint"] = w;
  }
  j["hard_edges_dropped"] = m.hard_edges_dropped;
  j["min_triangle_quality"] = r.max_circumradius_ratio > 0. ? 1. / r.max_circumradius_ratio : 0.;
  j["multi_segment_paths"] = r.multi_segment_paths;
  j["flips"] = feature_free ? m.feature_free.flips : r.flips;
  const std::size_t solves = m.linear_solves;
  const double solve_seconds = feature_free ? m.feature_free.seconds_per_solve * double(m.feature_free.linear_solves) : r.solve_seconds;
  j["seconds_per_solve"] = solves ? solve_seconds / double(solves) : 0.;
  j["linear_solver"] = internal::Min_norm_step::solver_name;
  Report_json messages = Report_json::array();
  for (const std::string& message : m.messages) messages.push_back(message);
  j["fallbacks"] = messages;
  return j;
}

/// \ingroup PkgPennerParameterizationIO
/// adds to `report` the sections of `compute_feature_aligned_parameterization()`'s `result`, as the
/// tool writes them: `features`, `field`, `solve`, and when the run made a layout, `layout`, `quality`
/// (of the final map, `quality` as `measure_distortion()` gives it on the refined mesh) and, when the
/// post-optimization ran, `optimization`, `quality.before_optimization`, `refinement` and
/// `input_refinement`. The tool adds `input_file`, `input`, its own `status`, `error` and `timings`.
template <typename P>
void add_parameterization_report(Report_json& report, const Feature_aligned_parameterization_result<P>& result,
                                 const Distortion_statistics& quality)
{
  report["features"] = features_to_json(result.features);
  report["field"] = field_to_json(result);
  if (!result.targets.vertex_angles.empty()) add_loops_to_json(report["field"], result.targets);
  report["solve"] = result.has_features ? feature_solve_to_json(result.metric) : solve_to_json(result.seamless_solve);
  if (!result.has_layout()) return;
  report["layout"] = layout_to_json(result, result.validation);
  report["quality"] = quality_to_json(quality, result.validation.min_uv_angle);
  if (!result.optimization_ran()) return;
  report["optimization"] = optimization_to_json(result);
  report["quality"]["before_optimization"] = quality_to_json(result.optimization.quality_before, result.unoptimized_validation.min_uv_angle);
  report["refinement"] = refinement_to_json(result);
  if (result.input_refinement.ran) report["input_refinement"] = input_refinement_to_json(result);
}

/// \ingroup PkgPennerParameterizationIO
/// adds to `timings` the seconds of the pipeline's stages that ran, as the tool's report has them:
/// `features`, `field`, `solve`, and when the solve found a metric `overlay`, `layout`, `stitching`,
/// `simplification`, `validation`, and `optimization` when the post-optimization ran.
template <typename P>
void add_pipeline_timings(Report_json& timings, const Feature_aligned_parameterization_result<P>& result)
{
  using Status = typename Feature_aligned_parameterization_result<P>::Status;
  timings["features"] = result.seconds.features;
  timings["field"] = result.seconds.field;
  timings["solve"] = result.seconds.solve;
  if (result.status == Status::solve_failed || result.status == Status::cancelled) return;
  timings["overlay"] = result.seconds.overlay;
  timings["layout"] = result.seconds.layout;
  timings["stitching"] = result.seconds.stitching;
  timings["simplification"] = result.seconds.simplification;
  timings["validation"] = result.seconds.validation;
  if (result.optimization_ran()) timings["optimization"] = result.seconds.optimization;
}

/// \ingroup PkgPennerParameterizationIO
/// `add_parameterization_report()` with the quality measured on `refined`, the mesh the run wrote
/// its map to (`halfedge_uv_map()`; none when it has no map)
template <typename P>
void add_parameterization_report(Report_json& report, const Feature_aligned_parameterization_result<P>& result,
                                 const CGAL::Surface_mesh<P>& refined)
{
  bool found = false;
  const auto uv = internal::find_refined_mesh_property<typename CGAL::Surface_mesh<P>::Halfedge_index, CGAL::Epick::Point_2>(
    refined, Refined_mesh_property_names::uv, found);
  add_parameterization_report(report, result, found ? measure_distortion(refined, uv) : Distortion_statistics());
}

} // namespace IO
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_IO_WRITE_REPORT_JSON_H
