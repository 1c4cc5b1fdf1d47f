// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_QUADS_COMPUTE_INTEGER_GRID_MAP_H
#define CGAL_PENNER_PARAMETERIZATION_QUADS_COMPUTE_INTEGER_GRID_MAP_H

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/internal/compiled_library.h>
#include <CGAL/Penner_parameterization/layout/optimize_parameterization.h>
#include <CGAL/Penner_parameterization/layout/refined_mesh_property_maps.h>
#include <CGAL/Penner_parameterization/named_parameters.h>
#include <CGAL/Penner_parameterization/quads/compute_tmesh.h>
#include <CGAL/Penner_parameterization/quads/internal/exact_grid.h>
#include <CGAL/Penner_parameterization/quads/internal/quantize_tmesh.h>
#include <CGAL/Penner_parameterization/quads/internal/seamless_mesh_map.h>
#include <CGAL/Penner_parameterization/quads/make_seams_exact.h>
#include <CGAL/Penner_parameterization/validation/measure_distortion.h>
#include <CGAL/Penner_parameterization/validation/validate_integer_grid_map.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <queue>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

namespace internal {

// The pipeline's post-optimization budget, with every other Newton step on the last factorization:
// the factorizations are most of the step (measured on the mesh refined along the traces, 2 to 4
// times the seamless mesh's faces, where the optimization ran before it ran on the seamless mesh:
// CGAL's bunny00 4.8 s -> 3.2 s, fandisk_large 2.4 s -> 2.1 s, p99 unchanged to 0.01 on both); and
// a conformal term beside eq. 18's, since a quad is judged by its shape, not its size: the symmetric Dirichlet energy trades the area distortion around the
// cones for anisotropy (fandisk's quads, area-weighted aspect-ratio p99: 2.18 -> 2.05; manual,
// section PennerIntegerGridMap)
template <typename P>
Uv_optimization_options<P> integer_grid_optimization_options()
{
  Uv_optimization_options<P> options = pipeline_optimization_options<P>();
  options.reuse_factorization = 1;
  options.conformal_weight = 0.3;
  return options;
}

// At most 20 relaxations for the branch and bound of a non-orientable T-mesh: it proves the local
// search's optimum, or nearly (CGAL's elephant: 55 nodes and 0.27 s to close at cost 723.6; with 20,
// 0.13 s at cost 728.2, 0.6% above; the other meshes of the manual's table close within 10); fewer
// on a large T-mesh (`Integer_grid_map_options::branch_and_bound_arcs`)
inline Tmesh_quantization_options integer_grid_quantization_options()
{
  Tmesh_quantization_options options;
  options.max_branch_nodes = 20;
  return options;
}

// What the quad extraction reads of an integer-grid map besides the map itself: the T-mesh, its
// integer lengths, and the start map, in which every patch is exactly its integer rectangle
// (manual, section PennerQuadMesh)
template <typename P>
struct Integer_grid_layout
{
  Tmesh<P> tmesh;
  std::vector<int> arc_length;                 // per arc
  std::vector<std::array<int, 2>> patch_size;  // per patch: (width, height)
  std::vector<std::array<double, 2>> rect;     // per halfedge of tmesh.refined.mesh: uv of its target in its patch's rectangle
  std::vector<Chart_transition> motion;        // per patch: its rectangle -> the chart of the integer-grid map
};

} // namespace internal

/// \ingroup PkgPennerParameterizationQuads
/// Options of `compute_integer_grid_map()`.
template <typename P>
struct Integer_grid_map_options
{
  /// the length of a quad edge, in the units of the mesh; 0: from `target_quads`
  double quad_size = 0.;
  /// the number of quads aimed at when `quad_size` is 0; 0: half the faces of the mesh given
  double target_quads = 0.;
  /// improve the integer-grid map with the post-optimization (the integer structure kept by
  /// elimination; its energy: `integer_grid_optimization_options()`, manual section
  /// PennerIntegerGridMap)
  bool optimize = true;
  /// the rest shapes of that optimization: the 3D triangles (false, the default: the quads are
  /// measured in 3D, and the seamless map's own anisotropy would otherwise be kept) or the seamless
  /// map's triangles (true: the integer-grid map stays as near to the seamless map as it can)
  bool optimize_against_seamless_map = false;
  /// optimize on the seamless mesh's own triangles (true, the default), each face of the refined
  /// mesh then affine in its original triangle, or on the mesh refined along the traces, 2 to 4 times
  /// as large (false; also the fallback when the first way fails, `Integer_grid_map_result::
  /// seamless_mesh_fallback`)
  bool optimize_on_seamless_mesh = true;
  Uv_optimization_options<P> optimization = internal::integer_grid_optimization_options<P>();
  Seam_sanitization_options<P> sanitization;
  Tmesh_options<P> tmesh;
  internal::Tmesh_quantization_options quantization = internal::integer_grid_quantization_options();
  /// the branch and bound of the quantization solves at most this many arcs' relaxations in all:
  /// `quantization.max_branch_nodes` is lowered to this over the number of arcs (each relaxation is
  /// a network over every arc: CGAL's femur, 5805 arcs, took 1.5 s for 20 of them, 0.07 s each,
  /// without closing the gap); 0: no such cap
  double branch_and_bound_arcs = 2e4;
};

/// \ingroup PkgPennerParameterizationQuads
/// What `compute_integer_grid_map()` did, stage by stage.
struct Integer_grid_map_result
{
  enum class Status { success, sanitization_failed, tmesh_failed, quantization_failed, map_failed };
  Status status = Status::map_failed;
  std::string message;
  bool ok() const { return status == Status::success; }

  Seam_sanitization_report sanitization;
  Tmesh_report tmesh;
  /// the quantization: scale (integer units per uv unit of the seamless map), the quad size it
  /// stands for, its cost, the sum of |l - tau| over the arcs, and the solver's own report
  double scale = 0., quad_size = 0., quantization_cost = 0., total_deviation = 0.;
  std::size_t quads = 0, zero_arcs = 0, arcs_below_half = 0;
  bool quantization_exact = false, quantization_orientable = false;
  /// a proven lower bound on the quantization cost (the cost itself when exact), and the
  /// relaxations its branch and bound solved (non-orientable T-meshes only)
  double quantization_lower_bound = 0.;
  std::size_t quantization_branch_nodes = 0;
  double seconds_quantization = 0.;
  /// the start map, patch by patch: inverted triangles with mean-value weights, and whether Tutte's
  /// uniform weights were needed
  std::size_t start_inverted = 0;
  bool uniform_weights = false;
  Uv_optimization_report optimization;
  bool optimized = false;
  std::string optimization_rejected;
  /// whether the optimization ran on the seamless mesh's triangles, and why not when it was asked to
  bool optimized_on_seamless_mesh = false;
  std::string seamless_mesh_fallback;
  Integer_grid_validation validation;
  Distortion_statistics quality; ///< of the integer-grid map against the 3D surface
  double seconds_sanitization = 0., seconds_tmesh = 0., seconds_start = 0., seconds_optimization = 0., seconds = 0.;
};

inline const char* to_string(Integer_grid_map_result::Status s)
{
  switch (s) {
  case Integer_grid_map_result::Status::success: return "success";
  case Integer_grid_map_result::Status::sanitization_failed: return "sanitization_failed";
  case Integer_grid_map_result::Status::tmesh_failed: return "tmesh_failed";
  case Integer_grid_map_result::Status::quantization_failed: return "quantization_failed";
  case Integer_grid_map_result::Status::map_failed: return "map_failed";
  }
  return "unknown";
}

namespace internal {

// the rows that make a map an integer-grid map, read from the map `x` on the uv values: every seam
// keeps its rotation and its (integer) translation at both ends, every cone value is an integer
// point, every wall side keeps its integer constant coordinate; `one` is the constant's variable
template <typename P>
std::vector<Sparse_row> integer_grid_rows(const CGAL::Surface_mesh<P>& mesh, const Uv_values& values, const std::vector<double>& x,
                                          const std::vector<char>& wall, const std::vector<char>& cone, std::size_t one,
                                          std::string& problem)
{
  using H = typename CGAL::Surface_mesh<P>::Halfedge_index;
  std::vector<Sparse_row> rows;
  auto var = [&](H h, int c) { return 2 * values.of_corner[std::size_t(h)] + std::size_t(c); };
  auto value = [&](H h, int c) { return x[var(h, c)]; };
  auto pin = [&](std::size_t v, double target) {
    const double k = std::round(target);
    if (std::abs(k - target) > 1e-6 && problem.empty()) problem = "a value meant to be an integer is " + std::to_string(target);
    Sparse_row row{{v, 1.}};
    if (k != 0.) row.push_back({one, -k});
    rows.push_back(row);
  };
  for (auto e : mesh.edges()) {
    const H h = mesh.halfedge(e, 0), o = mesh.opposite(h);
    if (mesh.is_border(e) || wall[std::size_t(e)])
      for (H s : {h, o}) {
        if (mesh.is_border(s)) continue;
        const H a = mesh.prev(s), b = s;
        const int c = value(a, 0) == value(b, 0) ? 0 : 1;
        pin(var(a, c), value(a, c));
        pin(var(b, c), value(b, c));
      }
    if (mesh.is_border(e)) continue;
    const H a0 = mesh.prev(h), b0 = h, a1 = o, b1 = mesh.prev(o);
    if (values.of_corner[std::size_t(a0)] == values.of_corner[std::size_t(a1)] &&
        values.of_corner[std::size_t(b0)] == values.of_corner[std::size_t(b1)])
      continue;
    const double x0 = value(b0, 0) - value(a0, 0), y0 = value(b0, 1) - value(a0, 1);
    const double x1 = value(b1, 0) - value(a1, 0), y1 = value(b1, 1) - value(a1, 1);
    const int k = quarter_turns_between(x0, y0, x1, y1);
    for (const auto& ends : {std::make_pair(b1, b0), std::make_pair(a1, a0)}) {
      // first = R_k second + t, t an integer vector
      const auto [ru, rv] = rotate_quarter_turns(k, value(ends.second, 0), value(ends.second, 1));
      const double t[2] = {value(ends.first, 0) - ru, value(ends.first, 1) - rv};
      std::array<Sparse_row, 2> end_rows = seam_end_rows(var(ends.first, 0), var(ends.second, 0), k);
      for (int d = 0; d < 2; ++d) {
        const double integer = std::round(t[d]);
        if (std::abs(integer - t[d]) > 1e-6 && problem.empty())
          problem = "a seam translation is not an integer (" + std::to_string(t[d]) + ")";
        if (integer != 0.) end_rows[std::size_t(d)].push_back({one, -integer});
        normalize_row(end_rows[std::size_t(d)]);
        rows.push_back(end_rows[std::size_t(d)]);
      }
    }
  }
  for (auto h : mesh.halfedges()) {
    if (mesh.is_border(h) || !cone[std::size_t(mesh.target(h))]) continue;
    pin(var(h, 0), value(h, 0));
    pin(var(h, 1), value(h, 1));
  }
  return rows;
}

// snaps the per-corner map `corner` to the nearest exact integer-grid map (the consistent truncation
// of Ebke et al. 2013): returns the number of triangles not positive afterwards, or -1 on failure
template <typename P>
long snap_integer_grid_map(const CGAL::Surface_mesh<P>& mesh, std::vector<CGAL::Epick::Point_2>& corner, const std::vector<char>& wall,
                           const std::vector<char>& cone, std::string& problem)
{
  using H = typename CGAL::Surface_mesh<P>::Halfedge_index;
  using Point_2 = CGAL::Epick::Point_2;
  auto corner_uv = [&](H h) -> const Point_2& { return corner[std::size_t(h)]; };
  const Uv_values values = group_uv_values(mesh, corner_uv);
  std::vector<double> x(2 * values.count + 1, 0.);
  for (H h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    x[2 * values.of_corner[std::size_t(h)]] = corner_uv(h).x();
    x[2 * values.of_corner[std::size_t(h)] + 1] = corner_uv(h).y();
  }
  const std::size_t one = 2 * values.count;
  x[one] = 1.;
  const std::vector<Sparse_row> rows = integer_grid_rows(mesh, values, x, wall, cone, one, problem);
  if (!problem.empty()) return -1;
  const Exact_grid_solution grid = solve_on_exact_grid(rows, x, one);
  if (!grid.ok) {
    problem = grid.message;
    return -1;
  }
  for (H h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    const std::size_t i = values.of_corner[std::size_t(h)];
    corner[std::size_t(h)] = Point_2(grid.x[2 * i], grid.x[2 * i + 1]);
  }
  long bad = 0;
  for (auto f : mesh.faces()) {
    const H h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    bad += CGAL::orientation(corner_uv(h0), corner_uv(h1), corner_uv(h2)) != CGAL::POSITIVE;
  }
  return bad;
}

} // namespace internal

/// \ingroup PkgPennerParameterizationQuads
/// takes a seamless map on to an integer-grid map (paper section 8; Campen, Bommes and Kobbelt 2015):
///
/// 1. `make_seams_exact()` makes its seam transitions exact in double precision;
/// 2. `compute_tmesh()` traces the iso-lines through its cones and wall corners in exact arithmetic
///    and partitions the surface into rectangular patches;
/// 3. the arcs get integer lengths, opposite sides of every patch equal, as near as possible to their
///    scaled lengths (`internal::quantize_tmesh()`, a min-cost flow on LEMON);
/// 4. every patch is mapped onto its integer rectangle: its boundary piecewise linearly along each arc,
///    its inside by Floater's mean-value embedding (Tutte's uniform weights where that inverts a
///    triangle); the patches are glued by integer motions, and the map is snapped exactly
///    (`internal::snap_integer_grid_map()`): integer seam translations, cones at integer points,
///    walls on integer iso-lines;
/// 5. the map is improved by `optimize_parameterization()` with that structure kept
///    (`keep_translations`, `pin_aligned_lines`, the cones pinned), against the 3D triangles with a
///    conformal term beside eq. 18's (`integer_grid_optimization_options()`), on the seamless mesh's
///    own triangles (`internal/seamless_mesh_map.h`; on the refined mesh where the start map read
///    there keeps a fold), and snapped again; it is kept when it stays valid;
/// 6. `validate_integer_grid_map()` checks the result exactly.
///
/// \param refined a triangle mesh with a seamless map (the pipeline's output), its feature flags in
///        CGAL's `e:is_feature` property
/// \param uv the seamless map: halfedge -> 2D point of `refined`, the uv of `target(h)` in `face(h)`
///        (the pipeline's `halfedge_uv_map(refined)`)
/// \param igm gets the mesh refined along the traces with the integer-grid map in
///        `halfedge_uv_map(igm)`, its feature and hard flags, and `face_input_face_map(igm)`,
///        `vertex_input_vertex_map(igm)` and `edge_input_edge_map(igm)` chained through those of `refined`
template <typename P, typename UvMap>
Integer_grid_map_result compute_integer_grid_map(const CGAL::Surface_mesh<P>& refined, UvMap uv_of_refined, CGAL::Surface_mesh<P>& igm,
                                                 const Integer_grid_map_options<P>& options,
                                                 internal::Integer_grid_layout<P>* layout = nullptr)
{
  using Mesh = CGAL::Surface_mesh<P>;
  using H = typename Mesh::Halfedge_index;
  using F = typename Mesh::Face_index;
  using E = typename Mesh::Edge_index;
  using V = typename Mesh::Vertex_index;
  using Point_2 = CGAL::Epick::Point_2;
  using internal::Chart_transition;
  using internal::Exact;
  using internal::Exact_point;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto seconds_since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  Integer_grid_map_result result;
  auto finish = [&](Integer_grid_map_result::Status status, const std::string& message) {
    result.status = status;
    result.message = message;
    result.seconds = seconds_since(start);
    return result;
  };
  const std::size_t none = Tmesh_arc::none;

  // 1. exact seams, on a copy
  auto clock = Clock::now();
  Mesh seamless = refined;
  auto seamless_uv = halfedge_uv_map(seamless);
  for (H h : refined.halfedges()) {
    if (refined.is_border(h)) continue;
    const auto& p = get(uv_of_refined, h);
    put(seamless_uv, h, Point_2(CGAL::to_double(p.x()), CGAL::to_double(p.y())));
  }
  result.sanitization = make_seams_exact(seamless, seamless_uv, options.sanitization);
  result.seconds_sanitization = seconds_since(clock);
  if (!result.sanitization.ok) return finish(Integer_grid_map_result::Status::sanitization_failed, result.sanitization.message);

  // 2. the T-mesh
  clock = Clock::now();
  Tmesh<P> tmesh;
  result.tmesh = compute_tmesh(seamless, seamless_uv, tmesh, options.tmesh);
  result.seconds_tmesh = seconds_since(clock);
  if (!result.tmesh.ok) return finish(Integer_grid_map_result::Status::tmesh_failed, result.tmesh.message);
  const internal::Trace_refined_mesh<P>& r = tmesh.refined;
  const Mesh& m = r.mesh;

  // 3. quantization: the scale from the uv and 3D areas
  clock = Clock::now();
  double area_uv = 0., area_3d = 0.;
  for (F f : m.faces()) {
    const H h0 = m.halfedge(f), h1 = m.next(h0), h2 = m.next(h1);
    // in doubles: the area only sets the scale of the targets
    const auto uv_of = [&](H h) { return std::array<double, 2>{CGAL::to_double(r.uv[std::size_t(h)].x), CGAL::to_double(r.uv[std::size_t(h)].y)}; };
    const auto p0 = uv_of(h0), p1 = uv_of(h1), p2 = uv_of(h2);
    area_uv += ((p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0])) / 2;
    area_3d += std::sqrt(CGAL::to_double(CGAL::squared_area(m.point(m.target(h0)), m.point(m.target(h1)), m.point(m.target(h2)))));
  }
  if (!(area_uv > 0.) || !(area_3d > 0.)) return finish(Integer_grid_map_result::Status::quantization_failed, "the map has no area");
  const double uv_per_length = std::sqrt(area_uv / area_3d);
  if (options.quad_size > 0.) {
    result.scale = 1. / (options.quad_size * uv_per_length);
  } else {
    const double quads = options.target_quads > 0. ? options.target_quads : (std::max)(1., double(refined.number_of_faces()) / 2.);
    result.scale = std::sqrt(quads / area_uv);
  }
  result.quad_size = 1. / (result.scale * uv_per_length);
  internal::Tmesh_quantization_problem problem;
  for (const Tmesh_arc& a : tmesh.arcs) problem.target.push_back(a.length_double * result.scale);
  for (const Tmesh_patch& p : tmesh.patches) problem.patch_sides.push_back(p.sides);
  internal::Tmesh_quantization_options quantization = options.quantization;
  if (options.branch_and_bound_arcs > 0. && !tmesh.arcs.empty())
    quantization.max_branch_nodes =
      (std::min)(quantization.max_branch_nodes, int((std::min)(1e6, options.branch_and_bound_arcs / double(tmesh.arcs.size()))));
  const internal::Tmesh_quantization_result q = internal::quantize_tmesh(problem, quantization);
  result.seconds_quantization = seconds_since(clock);
  if (!q.ok) return finish(Integer_grid_map_result::Status::quantization_failed, "quantization: " + q.message);
  result.quantization_cost = q.cost;
  result.quantization_exact = q.exact;
  result.quantization_orientable = q.orientable;
  result.quantization_lower_bound = q.lower_bound;
  result.quantization_branch_nodes = q.branch_nodes;
  result.zero_arcs = q.zero_arcs;
  result.arcs_below_half = q.arcs_below_half;
  for (std::size_t a = 0; a < tmesh.arcs.size(); ++a) result.total_deviation += std::abs(double(q.length[a]) - problem.target[a]);
  for (const auto& s : q.patch_size) result.quads += std::size_t(s[0]) * std::size_t(s[1]);

  // 4. the start map, patch by patch. Where a corner lies (a side of its patch, a break between two
  // arcs of a side) is decided exactly, on the intervals first; the rectangle coordinates are
  // doubles, exact where they are integers (the patch corners and the arcs' ends), the rest a
  // piecewise linear map of the seamless offset along the side
  clock = Clock::now();
  const std::size_t patches = tmesh.patches.size();
  // per patch face corner: its rectangle coordinates (on the boundary from the sides, solved inside)
  std::vector<std::array<double, 2>> rect_double(m.num_halfedges(), {0., 0.});
  std::vector<char> on_boundary(m.num_halfedges(), 0);
  // per corner: its seamless position in its patch's chart, rounded, and its interior unknown
  std::vector<std::array<double, 2>> seamless_double(m.num_halfedges(), {0., 0.});
  std::vector<std::size_t> interior_of(m.num_halfedges(), none);
  std::vector<Chart_transition> chart_of_face(m.num_faces());
  for (std::size_t pi = 0; pi < patches; ++pi) {
    const Tmesh_patch& patch = tmesh.patches[pi];
    for (std::size_t k = 0; k < patch.faces.size(); ++k) chart_of_face[patch.faces[k]] = patch.chart[k];
  }
  auto seamless_position = [&](H h) { return chart_of_face[std::size_t(m.face(h))].apply(r.uv[std::size_t(h)]); };
  using Interval = CGAL::Interval_nt<>;
  auto interval = [](const Exact& x) { return Interval(CGAL::to_interval(x)); };
  auto solve_patches = [&](bool uniform) -> bool {
    // the interior unknowns of all patches in one sparse system (block diagonal: one factorization
    // instead of one per patch)
    std::size_t unknowns = 0;
    std::vector<Eigen::Triplet<double>> triplets;
    std::vector<double> bu, bv, diagonal;
    for (std::size_t pi = 0; pi < patches; ++pi) {
      const Tmesh_patch& patch = tmesh.patches[pi];
      const double W = double(q.patch_size[pi][0]), Hh = double(q.patch_size[pi][1]);
      // per side, per arc: (seamless offset, integer offset) at its start, (seamless length,
      // integer length)
      std::array<std::vector<std::pair<Exact, double>>, 4> breaks;
      std::array<std::vector<std::pair<Exact, double>>, 4> slope;
      for (int s = 0; s < 4; ++s) {
        Exact so(0);
        double io = 0.;
        for (std::size_t a : patch.sides[std::size_t(s)]) {
          breaks[std::size_t(s)].push_back({so, io});
          slope[std::size_t(s)].push_back({tmesh.arcs[a].length, double(q.length[a])});
          so += tmesh.arcs[a].length;
          io += double(q.length[a]);
        }
      }
      // the integer offset of a point at seamless offset `offset` along side s (near: its interval,
      // exact(): the offset itself, computed only when the intervals cannot decide)
      auto map_side = [&](int s, const Interval& near, const auto& exact, double rounded) -> double {
        const auto& b = breaks[std::size_t(s)];
        const auto& sl = slope[std::size_t(s)];
        auto compare_to = [&](const Exact& x) { // sign of offset - x
          const Interval ix = interval(x);
          if (near.inf() > ix.sup()) return 1;
          if (near.sup() < ix.inf()) return -1;
          return CGAL::compare(exact(), x) == CGAL::LARGER ? 1 : CGAL::compare(exact(), x) == CGAL::SMALLER ? -1 : 0;
        };
        std::size_t k = 0;
        while (k + 1 < b.size() && compare_to(b[k + 1].first) >= 0) ++k;
        if (compare_to(b[k].first) == 0) return b[k].second;
        if (compare_to(b[k].first + sl[k].first) == 0) return b[k].second + sl[k].second;
        // the fraction of the arc: from the doubles unless the arc is so short against the
        // coordinates that their rounding (a few units in the last place) would be more than 1e-12
        // of it (an arc of seamless length 1e-13 that the quantization gave a length of 1: the
        // octahedron's)
        const double start = CGAL::to_double(b[k].first), length = CGAL::to_double(sl[k].first);
        const double scale = (std::max)({std::abs(rounded), std::abs(start), 1.});
        const double t = scale * 0x1p-50 > 1e-12 * length ? CGAL::to_double((exact() - b[k].first) / sl[k].first)
                                                           : (rounded - start) / length;
        return b[k].second + (std::min)(1., (std::max)(0., t)) * sl[k].second;
      };
      // the boundary corners
      const Exact zero(0.);
      std::map<Exact_point, std::size_t> interior_index;
      for (std::size_t fi : patch.faces) {
        const F f(static_cast<typename Mesh::size_type>(fi));
        const Chart_transition& chart = chart_of_face[fi];
        for (H h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
          const Exact_point& u = r.uv[std::size_t(h)];
          const auto [rx, ry] = internal::rotate_quarter_turns(chart.r, interval(u.x), interval(u.y));
          const Interval near[2] = {rx + interval(chart.t.x), ry + interval(chart.t.y)};
          const auto [dx, dy] = internal::rotate_quarter_turns(chart.r, CGAL::to_double(u.x), CGAL::to_double(u.y));
          const double rounded[2] = {dx + CGAL::to_double(chart.t.x), dy + CGAL::to_double(chart.t.y)};
          Exact_point exact{Exact(0), Exact(0)};
          bool computed = false;
          auto p = [&]() -> const Exact_point& {
            if (!computed) exact = chart.apply(u);
            computed = true;
            return exact;
          };
          auto is_at = [&](int c, const Exact& value) {
            const Interval iv = interval(value);
            if (near[c].sup() < iv.inf() || near[c].inf() > iv.sup()) return false;
            return p()[c] == value;
          };
          std::array<double, 2> t{0., 0.};
          bool boundary = true;
          if (is_at(1, zero))
            t = {map_side(0, near[0], [&]() { return p().x; }, rounded[0]), 0.};
          else if (is_at(0, patch.width))
            t = {W, map_side(1, near[1], [&]() { return p().y; }, rounded[1])};
          else if (is_at(1, patch.height))
            t = {W - map_side(2, interval(patch.width) - near[0], [&]() { return patch.width - p().x; },
                              CGAL::to_double(patch.width) - rounded[0]),
                 Hh};
          else if (is_at(0, zero))
            t = {0., Hh - map_side(3, interval(patch.height) - near[1], [&]() { return patch.height - p().y; },
                                   CGAL::to_double(patch.height) - rounded[1])};
          else
            boundary = false;
          on_boundary[std::size_t(h)] = boundary;
          if (boundary) {
            rect_double[std::size_t(h)] = t;
          } else {
            const auto it = interior_index.emplace(p(), unknowns + interior_index.size()).first;
            interior_of[std::size_t(h)] = it->second;
          }
          seamless_double[std::size_t(h)] = {rounded[0], rounded[1]};
        }
      }
      if (interior_index.empty()) continue;
      // Floater's mean-value weights in the seamless chart (or uniform ones): sum_j w_ij (x_i - x_j) = 0
      unknowns += interior_index.size();
      bu.resize(unknowns, 0.);
      bv.resize(unknowns, 0.);
      diagonal.resize(unknowns, 0.);
      for (std::size_t fi : patch.faces) {
        const F f(static_cast<typename Mesh::size_type>(fi));
        for (H h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
          if (on_boundary[std::size_t(h)]) continue;
          const std::size_t i = interior_of[std::size_t(h)];
          const H hj = m.next(h), hk = m.prev(h);
          const auto &pi_ = seamless_double[std::size_t(h)], &pj = seamless_double[std::size_t(hj)], &pk = seamless_double[std::size_t(hk)];
          // edge vectors from doubles: the weights need no exactness, only positivity (checked)
          double jx = pj[0] - pi_[0], jy = pj[1] - pi_[1], kx = pk[0] - pi_[0], ky = pk[1] - pi_[1];
          if ((jx == 0. && jy == 0.) || (kx == 0. && ky == 0.)) { // closer than rounding: exactly
            const Exact_point p0 = seamless_position(h), ej = seamless_position(hj) - p0, ek = seamless_position(hk) - p0;
            jx = CGAL::to_double(ej.x), jy = CGAL::to_double(ej.y), kx = CGAL::to_double(ek.x), ky = CGAL::to_double(ek.y);
          }
          const double lj = std::hypot(jx, jy), lk = std::hypot(kx, ky);
          const double angle = internal::unsigned_angle(jx, jy, kx, ky);
          const double t = std::tan(angle / 2);
          for (const auto& [hn, length] : {std::make_pair(hj, lj), std::make_pair(hk, lk)}) {
            const double w = uniform ? 0.5 : t / length;
            if (!(w > 0.) || !std::isfinite(w)) return false;
            diagonal[i] += w;
            if (on_boundary[std::size_t(hn)]) {
              bu[i] += w * rect_double[std::size_t(hn)][0];
              bv[i] += w * rect_double[std::size_t(hn)][1];
            } else {
              triplets.emplace_back(int(i), int(interior_of[std::size_t(hn)]), -w);
            }
          }
        }
      }
    }
    if (unknowns == 0) return true;
    for (std::size_t i = 0; i < unknowns; ++i) triplets.emplace_back(int(i), int(i), diagonal[i]);
    const Eigen::Index size = Eigen::Index(unknowns);
    Eigen::SparseMatrix<double> A(size, size);
    A.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    if (lu.info() != Eigen::Success) return false;
    const Eigen::VectorXd xu = lu.solve(Eigen::Map<const Eigen::VectorXd>(bu.data(), size)),
                          xv = lu.solve(Eigen::Map<const Eigen::VectorXd>(bv.data(), size));
    if (!xu.allFinite() || !xv.allFinite()) return false;
    for (F f : m.faces())
      for (H h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
        if (on_boundary[std::size_t(h)]) continue;
        const std::size_t i = interior_of[std::size_t(h)];
        rect_double[std::size_t(h)] = {xu[Eigen::Index(i)], xv[Eigen::Index(i)]};
      }
    return true;
  };

  // the motions that glue the patches: BFS across the arcs; rectangle x of patch Q -> R^r x + t of
  // its parent's, both integer. They need the rectangles' boundaries (solve_patches()), and the
  // arcs' ends there are integers, exactly in doubles
  std::vector<Chart_transition> motion(patches);
  auto glue_patches = [&]() -> std::string {
    auto at = [&](H h) { return Exact_point{Exact(rect_double[std::size_t(h)][0]), Exact(rect_double[std::size_t(h)][1])}; };
    std::vector<char> placed(patches, 0);
    for (std::size_t root = 0; root < patches; ++root) {
      if (placed[root]) continue;
      placed[root] = 1;
      std::queue<std::size_t> queue;
      queue.push(root);
      while (!queue.empty()) {
        const std::size_t pi = queue.front();
        queue.pop();
        for (int s = 0; s < 4; ++s)
          for (std::size_t a : tmesh.patches[pi].sides[std::size_t(s)]) {
            const Tmesh_arc& arc = tmesh.arcs[a];
            if (arc.patch[1] == none) continue;
            const std::size_t other = arc.patch[0] == pi ? arc.patch[1] : arc.patch[0];
            if (placed[other]) continue;
            // the arc's first and last halfedges, on patch[0]'s side, and their opposites on patch[1]'s
            const H first(static_cast<typename Mesh::size_type>(arc.halfedges.front()));
            const H last(static_cast<typename Mesh::size_type>(arc.halfedges.back()));
            const bool forward = arc.patch[0] == pi;
            const H in_pi = forward ? first : m.opposite(first), in_other = forward ? m.opposite(first) : first;
            // the seamless rotation from other's chart to pi's
            const Chart_transition to_pi = chart_of_face[std::size_t(m.face(in_pi))].after(
              r.across[std::size_t(in_other)].after(chart_of_face[std::size_t(m.face(in_other))].inverse()));
            // the arc's two ends (integer points) in both rectangles: on patch[0]'s side the source
            // of the first halfedge and the target of the last, on patch[1]'s the target of the
            // first's opposite and the source of the last's
            const Exact_point start0 = at(m.prev(first)), end0 = at(last);
            const Exact_point start1 = at(m.opposite(first)), end1 = at(m.prev(m.opposite(last)));
            const Exact_point &start_pi = forward ? start0 : start1, &end_pi = forward ? end0 : end1;
            const Exact_point &start_other = forward ? start1 : start0, &end_other = forward ? end1 : end0;
            Chart_transition t;
            t.r = to_pi.r;
            t.t = start_pi - internal::rotate(t.r, start_other);
            if (t.apply(end_other) != end_pi) return "the integer lengths of arc " + std::to_string(a) + " disagree between its patches";
            motion[other] = motion[pi].after(t);
            placed[other] = 1;
            queue.push(other);
          }
      }
    }
    return "";
  };

  // the walls of the refined mesh, and the vertices that keep their integer point: the cones and the
  // dangling ends of the walls (a node of the T-mesh, where a feature's chain of quad edges ends; on
  // its integer line alone the optimization would slide it along the line, fandisk's two dangling
  // hard curves by up to a quarter of a quad)
  std::vector<char> wall(m.num_edges(), 0), cone(m.num_vertices(), 0);
  for (E e : m.edges()) wall[std::size_t(e)] = r.wall[std::size_t(e)];
  for (V v : m.vertices()) cone[std::size_t(v)] = tmesh.is_cone[std::size_t(v)] || tmesh.is_dangling_wall_end[std::size_t(v)];
  std::vector<Point_2> corner(m.num_halfedges(), Point_2(0., 0.));
  auto assemble = [&]() {
    for (F f : m.faces()) {
      const Chart_transition& mo = motion[tmesh.patch_of_face[std::size_t(f)]];
      const double tx = CGAL::to_double(mo.t.x), ty = CGAL::to_double(mo.t.y); // integers
      for (H h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
        const auto [x, y] = internal::rotate_quarter_turns(mo.r, rect_double[std::size_t(h)][0], rect_double[std::size_t(h)][1]);
        corner[std::size_t(h)] = Point_2(x + tx, y + ty);
      }
    }
  };
  std::string snap_problem;
  long bad = -1;
  bool glued = false;
  for (bool uniform : {false, true}) {
    if (!solve_patches(uniform)) continue;
    if (!glued) {
      const std::string glue_problem = glue_patches();
      if (!glue_problem.empty()) return finish(Integer_grid_map_result::Status::map_failed, glue_problem);
      glued = true;
    }
    assemble();
    snap_problem.clear();
    bad = internal::snap_integer_grid_map(m, corner, wall, cone, snap_problem);
    if (!uniform) result.start_inverted = bad < 0 ? 0 : std::size_t(bad);
    result.uniform_weights = uniform;
    if (bad == 0) break;
  }
  result.seconds_start = seconds_since(clock);
  if (bad != 0)
    return finish(Integer_grid_map_result::Status::map_failed,
                  bad < 0 ? "the start of the integer-grid map: " + snap_problem
                          : "the start of the integer-grid map has " + std::to_string(bad) + " triangles not positive");

  // the output mesh and its properties
  igm = m;
  auto uv = halfedge_uv_map(igm);
  for (H h : igm.halfedges())
    if (!igm.is_border(h)) put(uv, h, corner[std::size_t(h)]);
  {
    const Mesh& source = refined;
    bool found = false;
    const auto refined_face = internal::find_refined_mesh_property<F, std::size_t>(source, Refined_mesh_property_names::input_face, found);
    const bool has_face = found;
    const auto refined_vertex = internal::find_refined_mesh_property<V, std::size_t>(source, Refined_mesh_property_names::input_vertex, found);
    const bool has_vertex = found;
    const auto refined_edge = internal::find_refined_mesh_property<E, std::size_t>(source, Refined_mesh_property_names::input_edge, found);
    const bool has_edge = found;
    const auto is_feature = feature_edge_predicate(refined);
    bool found_hard = false;
    const auto hard = internal::find_feature_property<E, bool>(refined, Feature_property_names::hard, found_hard);
    auto face_map = face_input_face_map(igm);
    auto vertex_map = vertex_input_vertex_map(igm);
    auto edge_map = edge_input_edge_map(igm);
    auto feature = get(CGAL::edge_is_feature, igm);
    auto igm_hard = edge_is_hard_map(igm);
    for (F f : igm.faces()) {
      const F o(static_cast<typename Mesh::size_type>(r.face_origin[std::size_t(f)]));
      put(face_map, f, has_face ? get(refined_face, o) : std::size_t(o));
    }
    for (V v : igm.vertices()) {
      const std::size_t o = r.vertex_origin[std::size_t(v)];
      put(vertex_map, v, o == none ? Refined_mesh_property_names::no_index
                                   : has_vertex ? get(refined_vertex, V(static_cast<typename Mesh::size_type>(o))) : o);
    }
    for (E e : igm.edges()) {
      const std::size_t o = r.edge_origin[std::size_t(e)];
      const E oe(static_cast<typename Mesh::size_type>(o == none ? 0 : o));
      put(edge_map, e, o == none ? Refined_mesh_property_names::no_index : has_edge ? get(refined_edge, oe) : o);
      put(feature, e, o != none && is_feature && is_feature(oe) && wall[std::size_t(e)]);
      put(igm_hard, e, o != none && found_hard && get(hard, oe) && wall[std::size_t(e)]);
    }
  }
  auto is_wall = [&](E e) { return bool(wall[std::size_t(e)]); };

  // 5. the optimization, with the integer structure kept
  if (options.optimize) {
    clock = Clock::now();
    auto optimization_options = [&](const Mesh& mesh, const std::vector<char>& walls, const std::vector<char>& pinned,
                                    const std::vector<Point_2>& reference) {
      Uv_optimization_options<P> o = options.optimization;
      o.keep_translations = true;
      o.pin_aligned_lines = true;
      o.alignment_tolerance = 0.; // the walls are exact: nothing else is aligned by accident
      o.is_feature_edge = [&walls](E e) { return bool(walls[std::size_t(e)]); };
      o.is_pinned_vertex = [&pinned](V v) { return bool(pinned[std::size_t(v)]); };
      o.face_directions.clear();
      o.reference_uv.clear();
      if (options.optimize_against_seamless_map && reference.size() == mesh.num_halfedges()) o.reference_uv = reference;
      return o;
    };
    auto run = [&](const Mesh& mesh, decltype(uv) map, const Uv_optimization_options<P>& o) {
      try {
        result.optimization = optimize_parameterization(mesh, map, o);
      } catch (const std::exception& e) {
        result.optimization = Uv_optimization_report();
        result.optimization_rejected = std::string("the optimization threw: ") + e.what();
      }
    };
    // on the seamless mesh's triangles (internal/seamless_mesh_map.h): the start map read at the
    // original vertices, optimized there, then affine on every piece of M'; returns why not, or ""
    auto optimize_on_seamless_mesh = [&]() -> std::string {
      std::vector<Point_2> chart(seamless.num_halfedges(), Point_2(0., 0.)), coarse, refined_corner;
      for (H h : seamless.halfedges())
        if (!seamless.is_border(h)) chart[std::size_t(h)] = get(seamless_uv, h);
      std::vector<char> coarse_wall, coarse_pinned;
      std::vector<internal::Grid_motion> piece_to_face;
      std::string problem;
      if (!internal::restrict_to_seamless_mesh(seamless, r, corner, wall, cone, coarse, coarse_wall, coarse_pinned, piece_to_face,
                                               problem))
        return "the start map on the seamless mesh: " + problem;
      internal::untangle_seamless_mesh_map(seamless, coarse, coarse_wall, coarse_pinned, 10);
      const long bad_start = internal::snap_integer_grid_map(seamless, coarse, coarse_wall, coarse_pinned, problem);
      if (bad_start != 0)
        return bad_start < 0 ? "the start map on the seamless mesh: " + problem
                             : "the start map has " + std::to_string(bad_start) + " seamless triangles not positive";
      for (H h : seamless.halfedges())
        if (!seamless.is_border(h)) put(seamless_uv, h, coarse[std::size_t(h)]);
      run(seamless, seamless_uv, optimization_options(seamless, coarse_wall, coarse_pinned, chart));
      if (!result.optimization_rejected.empty()) return result.optimization_rejected;
      result.optimized_on_seamless_mesh = true;
      if (!result.optimization.changed) return ""; // nothing better on these triangles: the start map stays
      for (H h : seamless.halfedges())
        if (!seamless.is_border(h)) coarse[std::size_t(h)] = get(seamless_uv, h);
      long bad_end = internal::snap_integer_grid_map(seamless, coarse, coarse_wall, coarse_pinned, problem);
      if (bad_end == 0) {
        internal::interpolate_on_refined_mesh(seamless, chart, r, coarse, piece_to_face, refined_corner);
        bad_end = internal::snap_integer_grid_map(m, refined_corner, wall, cone, problem);
      }
      if (bad_end != 0) {
        result.optimized_on_seamless_mesh = false;
        return bad_end < 0 ? "the snap after the optimization: " + problem
                           : std::to_string(bad_end) + " triangles not positive after the snap";
      }
      corner = std::move(refined_corner);
      for (H h : igm.halfedges())
        if (!igm.is_border(h)) put(uv, h, corner[std::size_t(h)]);
      result.optimized = true;
      return "";
    };
    bool done = false;
    if (options.optimize_on_seamless_mesh) {
      result.seamless_mesh_fallback = optimize_on_seamless_mesh();
      done = result.seamless_mesh_fallback.empty();
      result.optimization_rejected.clear();
    }
    if (!done) {
      std::vector<Point_2> before(corner), reference;
      if (options.optimize_against_seamless_map) {
        reference.assign(igm.num_halfedges(), Point_2(0., 0.));
        for (H h : igm.halfedges())
          if (!igm.is_border(h)) {
            const Exact_point p = r.uv[std::size_t(h)];
            reference[std::size_t(h)] = Point_2(CGAL::to_double(p.x), CGAL::to_double(p.y));
          }
      }
      run(igm, uv, optimization_options(igm, wall, cone, reference));
      if (result.optimization.changed) {
        for (H h : igm.halfedges())
          if (!igm.is_border(h)) corner[std::size_t(h)] = get(uv, h);
        std::string problem;
        const long after = internal::snap_integer_grid_map(igm, corner, wall, cone, problem);
        if (after == 0) {
          result.optimized = true;
        } else {
          result.optimization_rejected = after < 0 ? "the snap after the optimization: " + problem
                                                   : std::to_string(after) + " triangles not positive after the snap";
          corner = before;
        }
        for (H h : igm.halfedges())
          if (!igm.is_border(h)) put(uv, h, corner[std::size_t(h)]);
      }
    }
    result.seconds_optimization = seconds_since(clock);
  }

  // 6. validation
  result.validation = validate_integer_grid_map(igm, uv, std::function<bool(E)>(is_wall));
  result.quality = measure_distortion(igm, uv);
  if (!result.validation.is_valid())
    return finish(Integer_grid_map_result::Status::map_failed,
                  "the integer-grid map fails its checks: " + std::to_string(result.validation.inverted) + " inverted, " +
                    std::to_string(result.validation.degenerate) + " degenerate, " + std::to_string(result.validation.inexact_transitions) +
                    " inexact and " + std::to_string(result.validation.non_integer_translations) + " non-integer transitions, " +
                    std::to_string(result.validation.cones_off_grid) + " cone corners and " +
                    std::to_string(result.validation.wall_sides_off_grid) + " wall sides off the grid");
  if (layout) {
    layout->arc_length = q.length;
    layout->patch_size = q.patch_size;
    layout->rect = std::move(rect_double);
    layout->motion = std::move(motion);
    layout->tmesh = std::move(tmesh);
  }
  return finish(Integer_grid_map_result::Status::success, "");
}

/// \ingroup PkgPennerParameterizationQuads
/// `compute_integer_grid_map()` on the map in `halfedge_uv_map(refined)`, the pipeline's output.
template <typename P>
Integer_grid_map_result compute_integer_grid_map(const CGAL::Surface_mesh<P>& refined, CGAL::Surface_mesh<P>& igm,
                                                 const Integer_grid_map_options<P>& options = Integer_grid_map_options<P>())
{
  bool found = false;
  const auto uv = internal::find_refined_mesh_property<typename CGAL::Surface_mesh<P>::Halfedge_index, CGAL::Epick::Point_2>(
    refined, Refined_mesh_property_names::uv, found);
  if (!found) {
    Integer_grid_map_result result;
    result.status = Integer_grid_map_result::Status::sanitization_failed;
    result.message = "the mesh has no seamless map (no halfedge_uv_map)";
    return result;
  }
  return compute_integer_grid_map(refined, uv, igm, options);
}

/// \ingroup PkgPennerParameterizationQuads
/// `compute_integer_grid_map()` with CGAL named parameters, all optional:
/// - `Penner_parameterization::parameters::quad_size(L)`: the length of a quad edge, in the units of
///   the mesh (`Integer_grid_map_options::quad_size`; default 0: from `target_quads`);
/// - `Penner_parameterization::parameters::target_quads(n)`: the number of quads aimed at when no
///   quad size is given (default 0: half the faces of `refined`);
/// - `Penner_parameterization::parameters::optimize(bool)`: the post-optimization of the integer-grid
///   map (`true`);
/// - `Penner_parameterization::parameters::options(o)`: every other option, an `Integer_grid_map_options`.
/// Example: `compute_integer_grid_map(refined, halfedge_uv_map(refined), igm, parameters::quad_size(0.05))`.
template <typename P, typename UvMap, typename NamedParameters = CGAL::parameters::Default_named_parameters,
          internal::enable_if_named_parameters<NamedParameters> = 0>
Integer_grid_map_result compute_integer_grid_map(const CGAL::Surface_mesh<P>& refined, UvMap uv, CGAL::Surface_mesh<P>& igm,
                                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  namespace own = Penner_parameterization::parameters::internal_np;
  Integer_grid_map_options<P> options = choose_parameter(get_parameter(np, own::options), Integer_grid_map_options<P>());
  options.quad_size = choose_parameter(get_parameter(np, own::quad_size), options.quad_size);
  options.target_quads = choose_parameter(get_parameter(np, own::target_quads), options.target_quads);
  options.optimize = choose_parameter(get_parameter(np, own::optimize), options.optimize);
  return compute_integer_grid_map(refined, uv, igm, options);
}

#ifdef CGAL_PENNER_PARAMETERIZATION_COMPILED
// compiled in CGAL::Penner_parameterization_compiled (internal/compiled_library.h)
extern template Integer_grid_map_result compute_integer_grid_map<internal::compiled::Point, internal::compiled::Uv_map>(
  const internal::compiled::Mesh&, internal::compiled::Uv_map, internal::compiled::Mesh&,
  const Integer_grid_map_options<internal::compiled::Point>&, internal::Integer_grid_layout<internal::compiled::Point>*);
#endif

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_QUADS_COMPUTE_INTEGER_GRID_MAP_H
