// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_IO_WRITE_QUAD_REPORT_JSON_H
#define CGAL_PENNER_PARAMETERIZATION_IO_WRITE_QUAD_REPORT_JSON_H

// The report's sections of the quad stage (manual, sections PennerIntegerGridMap and PennerQuadMesh),
// as the tool writes them with --integer-grid and --quads.

#include <CGAL/Penner_parameterization/IO/write_report_json.h>
#include <CGAL/Penner_parameterization/quads/compute_integer_grid_map.h>
#include <CGAL/Penner_parameterization/quads/compute_quad_mesh.h>
#include <CGAL/Penner_parameterization/quads/extract_quad_mesh.h>

#include <CGAL/Surface_mesh.h>

#include <functional>
#include <string>

namespace CGAL {
namespace Penner_parameterization {
namespace IO {

/// \ingroup PkgPennerParameterizationIO
/// adds to `report` the sections `sanitization`, `tmesh`, `quantization` and `integer_grid_map` of
/// `compute_integer_grid_map()`'s result, one per stage (manual, section PennerIntegerGridMap)
inline void add_integer_grid_map_report(Report_json& report, const Integer_grid_map_result& r)
{
  const Seam_sanitization_report& s = r.sanitization;
  Report_json& sanitization = report["sanitization"];
  sanitization["ok"] = s.ok;
  sanitization["r_length"] = s.r_length;
  sanitization["r_angle"] = s.r_angle;
  sanitization["max_length_error"] = s.max_length_error;
  sanitization["max_angle_error"] = s.max_angle_error;
  sanitization["grid_exponent"] = s.grid_exponent;
  sanitization["max_displacement"] = s.max_displacement;
  sanitization["moved_values"] = s.moved_values;
  sanitization["seconds"] = r.seconds_sanitization;
  const Tmesh_report& t = r.tmesh;
  Report_json& tmesh = report["tmesh"];
  tmesh["ok"] = t.ok;
  tmesh["cones"] = t.cones;
  tmesh["wall_corners"] = t.wall_corners;
  tmesh["traces"] = t.traces;
  tmesh["retraces"] = t.retraces;
  tmesh["nodes"] = t.nodes;
  tmesh["arcs"] = t.arcs;
  tmesh["wall_arcs"] = t.wall_arcs;
  tmesh["patches"] = t.patches;
  tmesh["refined_vertices"] = t.refined_vertices;
  tmesh["refined_faces"] = t.refined_faces;
  tmesh["seconds"] = r.seconds_tmesh;
  Report_json& quantization = report["quantization"];
  quantization["scale"] = r.scale;
  quantization["quad_size"] = r.quad_size;
  quantization["quads"] = r.quads;
  quantization["cost"] = r.quantization_cost;
  quantization["total_deviation"] = r.total_deviation;
  quantization["zero_arcs"] = r.zero_arcs;
  quantization["arcs_below_half"] = r.arcs_below_half;
  quantization["exact"] = r.quantization_exact;
  quantization["orientable"] = r.quantization_orientable;
  quantization["lower_bound"] = r.quantization_lower_bound;
  quantization["branch_nodes"] = r.quantization_branch_nodes;
  quantization["seconds"] = r.seconds_quantization;
  Report_json& map = report["integer_grid_map"];
  map["status"] = to_string(r.status);
  if (!r.message.empty()) map["error"] = r.message;
  map["start_inverted"] = r.start_inverted;
  map["uniform_weights"] = r.uniform_weights;
  map["optimized"] = r.optimized;
  if (!r.optimization_rejected.empty()) map["optimization_rejected"] = r.optimization_rejected;
  map["optimized_on_seamless_mesh"] = r.optimized_on_seamless_mesh;
  if (!r.seamless_mesh_fallback.empty()) map["seamless_mesh_fallback"] = r.seamless_mesh_fallback;
  const Integer_grid_validation& v = r.validation;
  map["valid"] = v.is_valid();
  map["faces"] = v.faces;
  map["inverted"] = v.inverted;
  map["degenerate"] = v.degenerate;
  map["inexact_transitions"] = v.inexact_transitions;
  map["non_integer_translations"] = v.non_integer_translations;
  map["cones"] = v.cones;
  map["cones_off_grid"] = v.cones_off_grid;
  map["misaligned_walls"] = v.misaligned_walls;
  map["wall_sides_off_grid"] = v.wall_sides_off_grid;
  map["symmetric_dirichlet_p99"] = r.quality.symmetric_dirichlet_p99;
  map["symmetric_dirichlet_max"] = r.quality.symmetric_dirichlet_max;
  map["seconds_start"] = r.seconds_start;
  map["seconds_optimization"] = r.seconds_optimization;
  map["optimization_stop"] = to_string(r.optimization.stop);
  map["optimization_iterations"] = r.optimization.iterations_first_norm + r.optimization.iterations_fallback_norm;
  map["optimization_factorizations"] = r.optimization.factorizations;
  map["seconds"] = r.seconds;
}

/// \ingroup PkgPennerParameterizationIO
/// adds to `report` the section `quads` of `extract_quad_mesh()`'s report (manual, section PennerQuadMesh)
inline void add_quad_mesh_report(Report_json& report, const Quad_mesh_report& q)
{
  Report_json& quads = report["quads"];
  quads["ok"] = q.ok;
  quads["valid"] = q.is_valid();
  if (!q.message.empty()) quads["error"] = q.message;
  quads["quads"] = q.quads;
  quads["vertices"] = q.vertices;
  quads["edges"] = q.edges;
  quads["feature_edges"] = q.feature_edges;
  quads["hard_edges"] = q.hard_edges;
  quads["irregular"] = q.irregular;
  Report_json& by_valence = quads["irregular_by_valence"];
  by_valence = Report_json::object();
  for (std::size_t k = 0; k < q.irregular_by_valence.size(); ++k)
    if (q.irregular_by_valence[k] > 0) by_valence[std::to_string(k)] = q.irregular_by_valence[k];
  quads["irregular_off_singularities"] = q.irregular_off_singularities;
  quads["wrong_valence"] = q.wrong_valence;
  quads["not_quads"] = q.not_quads;
  quads["integer_area"] = q.integer_area;
  quads["valid_polygon_mesh"] = q.valid_polygon_mesh;
  quads["euler_input"] = q.euler_input;
  quads["euler_quads"] = q.euler_quads;
  quads["components_input"] = q.components_input;
  quads["components_quads"] = q.components_quads;
  quads["boundary_loops_input"] = q.boundary_loops_input;
  quads["boundary_loops_quads"] = q.boundary_loops_quads;
  quads["hard_edges_uncovered"] = q.hard_edges_uncovered;
  quads["pinned_nodes_moved"] = q.pinned_nodes_moved;
  quads["max_location_error"] = q.max_location_error;
  quads["located_in_map"] = q.located_in_map;
  quads["located_in_start_map"] = q.located_in_start_map;
  quads["min_angle_degrees"] = q.min_angle_degrees;
  quads["max_angle_degrees"] = q.max_angle_degrees;
  quads["angles_below_1"] = q.angles_below_1;
  quads["angles_above_179"] = q.angles_above_179;
  quads["aspect_ratio_p99"] = q.aspect_ratio_p99;
  quads["aspect_ratio_p99_away_from_cones"] = q.aspect_ratio_p99_away_from_cones;
  quads["hausdorff_over_diagonal"] = q.hausdorff_over_diagonal;
  quads["quad_size"] = q.quad_size;
  quads["halvings"] = q.halvings;
  quads["seconds"] = q.seconds;
}

/// \ingroup PkgPennerParameterizationIO
/// How `run_integer_grid_stages()` ended: stopped by `stage_started`, or the failure's message
/// (empty when the map, and the quads when asked, passed their checks).
struct Integer_grid_stages_outcome
{
  bool cancelled = false;
  std::string failure;
};

/// \ingroup PkgPennerParameterizationIO
/// The tool's `--integer-grid` and `--quads` after the pipeline, shared with the Python module: the
/// integer-grid map of the map in `halfedge_uv_map(refined)` into `igm` (edge length `quad_size`; 0:
/// about half as many quads as `input` has faces) and, with `with_quads`, its quad mesh into `quads`
/// (`internal::integer_grid_quad_mesh()`: the size halved where the extraction needs it); their
/// sections added to `report` and their seconds to `timings`. `stage_started`, when given, hears of
/// each stage and may stop the run.
template <typename P>
Integer_grid_stages_outcome run_integer_grid_stages(const CGAL::Surface_mesh<P>& input, const CGAL::Surface_mesh<P>& refined,
                                                    double quad_size, bool with_quads,
                                                    const std::function<bool(Pipeline_stage)>& stage_started,
                                                    CGAL::Surface_mesh<P>& igm, CGAL::Surface_mesh<P>& quads,
                                                    Integer_grid_map_result& igm_result, Quad_mesh_report& quad_report,
                                                    Report_json& report, Report_json& timings)
{
  Integer_grid_stages_outcome outcome;
  bool found = false;
  const auto uv = internal::find_refined_mesh_property<typename CGAL::Surface_mesh<P>::Halfedge_index, CGAL::Epick::Point_2>(
    refined, Refined_mesh_property_names::uv, found);
  if (!found) {
    outcome.failure = "the integer-grid map: the mesh has no seamless map (no halfedge_uv_map)";
    return outcome;
  }
  Integer_grid_map_options<P> options;
  options.quad_size = quad_size;
  options.target_quads = double(input.number_of_faces()) / 2.;
  if (with_quads) {
    outcome.cancelled = internal::integer_grid_quad_mesh(refined, uv, &input, options, igm, quads, igm_result,
                                                         quad_report, stage_started) == internal::Integer_grid_quad_outcome::cancelled;
  } else {
    outcome.cancelled = stage_started && !stage_started(Pipeline_stage::integer_grid_map);
    if (!outcome.cancelled) igm_result = compute_integer_grid_map(refined, uv, igm, options);
  }
  if (outcome.cancelled) return outcome;
  timings["integer_grid_map"] = igm_result.seconds;
  add_integer_grid_map_report(report, igm_result);
  if (!igm_result.ok()) {
    outcome.failure = "integer_grid_map: " + igm_result.message +
                      "; to try: another --quad-size (quad_size); if no size helps, report this mesh";
    return outcome;
  }
  if (!with_quads) return outcome;
  timings["quads"] = quad_report.seconds;
  add_quad_mesh_report(report, quad_report);
  if (!quad_report.is_valid())
    outcome.failure = (quad_report.ok ? std::string("quad_extraction: the quad mesh fails its checks")
                                      : "quad_extraction: " + quad_report.message) +
                      "; to try: another --quad-size (quad_size); if no size helps, report this mesh";
  return outcome;
}

} // namespace IO
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_IO_WRITE_QUAD_REPORT_JSON_H
