// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_QUADS_COMPUTE_QUAD_MESH_H
#define CGAL_PENNER_PARAMETERIZATION_QUADS_COMPUTE_QUAD_MESH_H

#include <CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h>
#include <CGAL/Penner_parameterization/named_parameters.h>
#include <CGAL/Penner_parameterization/quads/compute_integer_grid_map.h>
#include <CGAL/Penner_parameterization/quads/extract_quad_mesh.h>

#include <CGAL/Surface_mesh.h>

#include <functional>
#include <string>

namespace CGAL {
namespace Penner_parameterization {

namespace internal {

// the integer-grid map of a seamless map and its quad mesh; while the extraction finds two quad
// edges between the same two vertices, the quad size is halved (at most 3 times): CGAL's
// corner_with_sharp_edge has a hole whose boundary is two arcs of length 1 at its default size
// (manual, section PennerQuadMesh)
// `stage_started`, when given, hears of each stage and may cancel (the result is then `cancelled`)
enum class Integer_grid_quad_outcome { extracted, integer_grid_map_failed, cancelled };

template <typename P, typename UvMap>
Integer_grid_quad_outcome integer_grid_quad_mesh(const CGAL::Surface_mesh<P>& refined, UvMap uv, const CGAL::Surface_mesh<P>* input,
                                                 Integer_grid_map_options<P> options, CGAL::Surface_mesh<P>& igm,
                                                 CGAL::Surface_mesh<P>& quads, Integer_grid_map_result& igm_result,
                                                 Quad_mesh_report& quad_report,
                                                 const std::function<bool(Pipeline_stage)>& stage_started = {})
{
  using Outcome = Integer_grid_quad_outcome;
  auto enter = [&](Pipeline_stage s) { return !stage_started || stage_started(s); };
  for (int halvings = 0;; ++halvings) {
    Integer_grid_layout<P> layout;
    igm.clear();
    quads.clear();
    if (!enter(Pipeline_stage::integer_grid_map)) return Outcome::cancelled;
    igm_result = compute_integer_grid_map(refined, uv, igm, options, &layout);
    if (!igm_result.ok()) return Outcome::integer_grid_map_failed;
    if (!enter(Pipeline_stage::quad_extraction)) return Outcome::cancelled;
    quad_report = extract_quad_mesh(igm, layout, quads, input);
    quad_report.quad_size = igm_result.quad_size;
    quad_report.halvings = halvings;
    if (quad_report.is_valid() || !quad_report.needs_finer_grid || halvings == 3) return Outcome::extracted;
    options.quad_size = igm_result.quad_size / 2;
  }
}

} // namespace internal

/// \ingroup PkgPennerParameterizationQuads
/// How `compute_quad_mesh()` ended: the stage that failed, if one did.
enum class Quad_mesh_status { success, parameterization_failed, integer_grid_map_failed, extraction_failed, cancelled };

inline const char* to_string(Quad_mesh_status s)
{
  switch (s) {
  case Quad_mesh_status::success: return "success";
  case Quad_mesh_status::parameterization_failed: return "parameterization_failed";
  case Quad_mesh_status::integer_grid_map_failed: return "integer_grid_map_failed";
  case Quad_mesh_status::extraction_failed: return "extraction_failed";
  case Quad_mesh_status::cancelled: return "cancelled";
  }
  return "unknown";
}

/// \ingroup PkgPennerParameterizationQuads
/// What `compute_quad_mesh()` did: the seamless map, the integer-grid map and the quad mesh.
template <typename P>
struct Quad_mesh_result
{
  using Status = Quad_mesh_status;
  Status status = Status::parameterization_failed;
  std::string message;
  bool ok() const { return status == Status::success; }
  Feature_aligned_parameterization_result<P> parameterization;
  Integer_grid_map_result integer_grid_map;
  Quad_mesh_report quads;
};

/// \ingroup PkgPennerParameterizationQuads
/// the whole chain from a triangle mesh to a quad mesh (manual, section PennerQuadMesh): the
/// feature-aligned seamless map of `compute_feature_aligned_parameterization()` (with its named
/// parameters), the integer-grid map of `compute_integer_grid_map()`, and the quads of
/// `extract_quad_mesh()`, checked (the quad size halved, at most three times, while two quad edges
/// would join the same two vertices). Besides the pipeline's named parameters:
/// - `Penner_parameterization::parameters::quad_size(L)`: the length of a quad edge, in the units of
///   the mesh (default 0: from `target_quads`);
/// - `Penner_parameterization::parameters::target_quads(n)`: the number of quads aimed at when no
///   quad size is given (default 0: half the faces of `mesh`);
/// - `CGAL::parameters::visitor(v)`: a `Parameterization_visitor`, whose `stage_started` also hears of
///   the stages `Pipeline_stage::integer_grid_map` and `Pipeline_stage::quad_extraction` and may
///   cancel there (status `cancelled`, no quads).
/// Example: `compute_quad_mesh(mesh, quads, parameters::quad_size(0.05))`.
/// \param quads gets the quad mesh (empty unless the result is `ok()` and its checks hold), with
///        the property maps of `extract_quad_mesh()`
template <typename P, typename NamedParameters = CGAL::parameters::Default_named_parameters>
Quad_mesh_result<P> compute_quad_mesh(const CGAL::Surface_mesh<P>& mesh, CGAL::Surface_mesh<P>& quads,
                                      const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  namespace own = Penner_parameterization::parameters::internal_np;
  using R = Quad_mesh_result<P>;
  R result;
  quads.clear();
  CGAL::Surface_mesh<P> refined, igm;
  result.parameterization = compute_feature_aligned_parameterization(mesh, refined, np);
  if (!result.parameterization.has_map()) {
    if (result.parameterization.status == Feature_aligned_parameterization_result<P>::Status::cancelled)
      result.status = R::Status::cancelled;
    result.message = "the seamless map: " + result.parameterization.message;
    return result;
  }
  Integer_grid_map_options<P> options;
  options.quad_size = choose_parameter(get_parameter(np, own::quad_size), 0.);
  options.target_quads = choose_parameter(get_parameter(np, own::target_quads), double(mesh.number_of_faces()) / 2.);
  const Parameterization_visitor visitor =
    choose_parameter(get_parameter(np, CGAL::internal_np::visitor), Parameterization_visitor());
  const internal::Integer_grid_quad_outcome outcome = internal::integer_grid_quad_mesh(
    refined, halfedge_uv_map(refined), &mesh, options, igm, quads, result.integer_grid_map, result.quads, visitor.stage_started);
  if (outcome == internal::Integer_grid_quad_outcome::cancelled) {
    result.status = R::Status::cancelled;
    result.message = "cancelled before the integer-grid map or the quad extraction";
    quads.clear();
    return result;
  }
  if (outcome == internal::Integer_grid_quad_outcome::integer_grid_map_failed) {
    result.status = R::Status::integer_grid_map_failed;
    result.message = "the integer-grid map: " + result.integer_grid_map.message;
    return result;
  }
  if (!result.quads.is_valid()) {
    result.status = R::Status::extraction_failed;
    result.message = result.quads.ok ? "the quad mesh fails its checks" : "the quad mesh: " + result.quads.message;
    quads.clear();
    return result;
  }
  result.status = R::Status::success;
  return result;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_QUADS_COMPUTE_QUAD_MESH_H
