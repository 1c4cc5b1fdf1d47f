// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_LAYOUT_COMPUTE_SEAMLESS_LAYOUT_H
#define CGAL_PENNER_PARAMETERIZATION_LAYOUT_COMPUTE_SEAMLESS_LAYOUT_H

#include <CGAL/Penner_parameterization/internal/compiled_library.h>
#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>
#include <CGAL/Penner_parameterization/layout/internal/Overlay_tracker.h>
#include <CGAL/Penner_parameterization/layout/internal/build_overlay_mesh.h>
#include <CGAL/Penner_parameterization/layout/refined_mesh_property_maps.h>
#include <CGAL/Penner_parameterization/layout/simplify_parameterization.h>
#include <CGAL/Penner_parameterization/named_parameters.h>
#include <CGAL/Penner_parameterization/validation/validate_parameterization.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#ifdef CGAL_PENNER_HAS_MPFR
#include <boost/multiprecision/mpfr.hpp>
#endif

#include <Eigen/Core>

#include <array>
#include <chrono>
#include <cmath>
#include <deque>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationLayout
/// options of `compute_seamless_layout()`.
struct Layout_options
{
  enum class Precision
  {
    automatic,   ///< double, then again with MPFR (about 100 bits) if the double map fails its checks
    double_only, ///< double only; a failed check is reported, not repaired
    high         ///< MPFR directly (for tests and hard cases)
  };
  Precision precision = Precision::automatic;
  /// the seam and orientation checks that decide the high-precision rerun
  double seam_tolerance = 1e-10;
  /// remove the inserted vertices whose removal keeps every uv triangle positive
  /// (`simplify_parameterization()`)
  bool simplify = true;
};

/// \ingroup PkgPennerParameterizationLayout
/// what `compute_seamless_layout()` did.
struct Layout_report
{
  std::size_t flips = 0;            ///< Ptolemy flips from the input connectivity to Del(M, lambda)
  std::size_t crossings = 0;        ///< crossings of input edges with final edges (inserted vertices)
  std::size_t regions = 0;          ///< overlay polygons
  std::size_t order_violations = 0; ///< numerical disagreements with the combinatorial order
  std::size_t vertices = 0, faces = 0;
  std::size_t cut_edges = 0;        ///< input edges the layout is cut along
  bool used_high_precision = false;
  std::string high_precision_reason; ///< why the MPFR rerun happened (empty if it did not)
  double max_lambda_difference = 0.; ///< replayed flips against the triangulation's own (round-off)
  std::size_t inserted_before_simplification = 0; ///< inserted vertices of the overlay
  std::size_t removed_by_simplification = 0;
  double seconds_overlay = 0., seconds_layout = 0., seconds_simplification = 0.;
};

namespace internal {

#ifdef CGAL_PENNER_HAS_MPFR
using Layout_high_precision = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<30>>;
#endif

/// Overlay, refined mesh and uv layout in number type FT. The layout is cut along input edges only: a
/// spanning tree of the input faces' dual graph is kept, and the other input edges are cuts.
template <typename FT, typename P>
void seamless_layout_in(const CGAL::Surface_mesh<P>& input, const Halfedge_connectivity& initial,
                        const std::vector<double>& initial_lambda, const Flip_sequence& flips,
                        const std::vector<int>& output_face, const std::vector<int>& source_vertex,
                        const std::vector<int>& source_edge, const std::vector<int>& source_face,
                        const std::vector<double>& reference_lambda, const std::vector<double>& lambda_correction,
                        CGAL::Surface_mesh<P>& refined, Layout_report& report)
{
  using Mesh = CGAL::Surface_mesh<P>;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::vector<FT> lambda(initial_lambda.begin(), initial_lambda.end());
  Overlay_tracker<FT> tracker(initial, std::move(lambda));
  tracker.replay(flips);
  report.flips = tracker.flips();
  report.order_violations = tracker.order_violations();
  report.max_lambda_difference = 0.;
  for (std::size_t e = 0; e < reference_lambda.size(); ++e)
    report.max_lambda_difference = (std::max)(
      report.max_lambda_difference, std::abs(layout_to_double(tracker.lambda(static_cast<int>(e))) - reference_lambda[e]));
  {
    const std::string problem = tracker.check();
    if (!problem.empty()) throw std::logic_error("overlay: " + problem);
  }
  report.crossings = tracker.number_of_nodes();

  std::vector<std::array<double, 3>> points(num_vertices(input));
  for (auto v : vertices(input)) {
    const P& p = input.point(v);
    points[v.idx()] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }
  // The final triangles are drawn with the coordinates of the triangulation's own flips: the solver
  // met the targets on those, and long flip chains make them differ from a replay in another
  // precision by more than the seam tolerance allows (1e-10 in angle sums on CGAL's lion).
  // The solver's extended-precision correction (far below the double spacing of lambda) only
  // counts in a number type that holds it.
  std::vector<FT> chart_lambda(reference_lambda.begin(), reference_lambda.end());
  if (sizeof(FT) > sizeof(double) && lambda_correction.size() == chart_lambda.size())
    for (std::size_t e = 0; e < chart_lambda.size(); ++e) chart_lambda[e] += FT(lambda_correction[e]);
  const Overlay_soup<FT> soup = build_overlay_soup(initial, tracker, output_face, source_vertex, source_edge,
                                                   source_face, points, &chart_lambda);
  report.regions = soup.regions;
  report.seconds_overlay = std::chrono::duration<double>(Clock::now() - start).count();

  // The refined mesh.
  const auto layout_start = Clock::now();
  refined.clear();
  const auto uv_map = halfedge_uv_map(refined);
  const auto input_vertex_map = vertex_input_vertex_map(refined);
  const auto input_edge_map = edge_input_edge_map(refined);
  const auto input_face_map = face_input_face_map(refined);
  std::vector<typename Mesh::Vertex_index> vid(soup.points.size());
  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    vid[v] = refined.add_vertex(P(soup.points[v][0], soup.points[v][1], soup.points[v][2]));
    put(input_vertex_map, vid[v], soup.vertex_input_vertex[v]);
  }
  std::vector<typename Mesh::Face_index> fid(soup.triangles.size());
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    const auto& tri = soup.triangles[t];
    fid[t] = refined.add_face(vid[tri[0]], vid[tri[1]], vid[tri[2]]);
    if (fid[t] == Mesh::null_face())
      throw std::logic_error("overlay: the refined mesh is not manifold at triangle " + std::to_string(t));
    put(input_face_map, fid[t], soup.triangle_input_face[t]);
  }
  // per halfedge: the local uv of its target in the triangle's chart; edges get their input edge
  std::vector<std::array<FT, 2>> local(num_halfedges(refined));
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    for (auto h : CGAL::halfedges_around_face(refined.halfedge(fid[t]), refined)) {
      const auto target = refined.target(h), source = refined.source(h);
      for (int r = 0; r < 3; ++r) {
        if (vid[soup.triangles[t][r]] == target) local[h.idx()] = soup.local_uv[t][r];
        if (vid[soup.triangles[t][r]] == source && vid[soup.triangles[t][(r + 1) % 3]] == target) {
          const std::size_t ie = soup.triangle_edge_input_edge[t][r];
          if (ie != overlay_no_index) put(input_edge_map, refined.edge(h), ie);
        }
      }
    }
  }

  // refined edges on input feature edges keep the feature flag
  {
    bool has_features = false;
    const auto input_feature = internal::find_feature_property<typename Mesh::Edge_index, bool>(
      input, Feature_property_names::feature, has_features);
    if (has_features) {
      auto refined_feature =
        refined.template add_property_map<typename Mesh::Edge_index, bool>(Feature_property_names::feature, false).first;
      for (auto e : edges(refined)) {
        const std::size_t ie = get(input_edge_map, e);
        if (ie != Refined_mesh_property_names::no_index &&
            get(input_feature, typename Mesh::Edge_index(static_cast<typename Mesh::size_type>(ie))))
          put(refined_feature, e, true);
      }
    }
  }

  // Cut: a spanning tree of the input faces' dual graph (breadth first); other input edges are cut.
  std::vector<char> cut_input_edge(num_edges(input), 1), face_seen(num_faces(input), 0);
  {
    std::vector<char> is_output(num_faces(input), 0);
    for (const int f : output_face) is_output[source_face[f]] = 1;
    for (auto f0 : faces(input)) {
      if (!is_output[f0.idx()] || face_seen[f0.idx()]) continue;
      std::deque<typename Mesh::Face_index> queue{f0};
      face_seen[f0.idx()] = 1;
      while (!queue.empty()) {
        const auto f = queue.front();
        queue.pop_front();
        for (auto h : CGAL::halfedges_around_face(input.halfedge(f), input)) {
          const auto g = input.face(input.opposite(h));
          if (g == Mesh::null_face() || face_seen[g.idx()] || !is_output[g.idx()]) continue;
          face_seen[g.idx()] = 1;
          cut_input_edge[input.edge(h).idx()] = 0;
          queue.push_back(g);
        }
      }
    }
    // Trim the branches of the cut that end at a vertex without curvature: there the two sides of
    // the cut differ by the identity, so the cut is not needed (what is left joins cones, boundary
    // components and the loops of the topology).
    std::vector<double> angle_sum(num_vertices(input), 0.);
    for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
      for (int r = 0; r < 3; ++r) {
        const std::size_t s = soup.vertex_input_vertex[soup.triangles[t][r]];
        if (s == overlay_no_index) continue;
        const auto& p0 = soup.local_uv[t][r];
        const auto& p1 = soup.local_uv[t][(r + 1) % 3];
        const auto& p2 = soup.local_uv[t][(r + 2) % 3];
        const double ax = layout_to_double(p1[0] - p0[0]), ay = layout_to_double(p1[1] - p0[1]);
        const double bx = layout_to_double(p2[0] - p0[0]), by = layout_to_double(p2[1] - p0[1]);
        angle_sum[s] += std::atan2(ax * by - ay * bx, ax * bx + ay * by);
      }
    }
    std::vector<int> cut_degree(num_vertices(input), 0);
    for (auto e : edges(input))
      if (cut_input_edge[e.idx()] && !input.is_border(e)) {
        ++cut_degree[input.vertex(e, 0).idx()];
        ++cut_degree[input.vertex(e, 1).idx()];
      }
    auto removable = [&](typename Mesh::Vertex_index v) {
      return cut_degree[v.idx()] == 1 && !input.is_border(v, true) &&
             std::abs(angle_sum[v.idx()] - 6.283185307179586) < 1e-6;
    };
    std::vector<typename Mesh::Vertex_index> stack;
    for (auto v : vertices(input))
      if (removable(v)) stack.push_back(v);
    while (!stack.empty()) {
      const auto v = stack.back();
      stack.pop_back();
      if (!removable(v)) continue;
      for (auto h : CGAL::halfedges_around_target(input.halfedge(v), input)) {
        const auto e = input.edge(h);
        if (!cut_input_edge[e.idx()] || input.is_border(e)) continue;
        cut_input_edge[e.idx()] = 0;
        --cut_degree[v.idx()];
        const auto w = input.source(h);
        --cut_degree[w.idx()];
        if (removable(w)) stack.push_back(w);
        break;
      }
    }
    report.cut_edges = 0;
    for (auto e : edges(input))
      if (cut_input_edge[e.idx()] && !input.is_border(e)) ++report.cut_edges;
  }

  // Layout: unfold triangle by triangle; a neighbour is placed by the rigid motion that maps its
  // shared edge, in its own chart, onto the edge already placed.
  std::vector<std::array<FT, 2>> uv(num_halfedges(refined));
  std::vector<char> placed(num_faces(refined), 0);
  for (auto f0 : faces(refined)) {
    if (placed[f0.idx()]) continue;
    placed[f0.idx()] = 1;
    for (auto h : CGAL::halfedges_around_face(refined.halfedge(f0), refined)) uv[h.idx()] = local[h.idx()];
    std::deque<typename Mesh::Face_index> queue{f0};
    while (!queue.empty()) {
      const auto f = queue.front();
      queue.pop_front();
      for (auto ha : CGAL::halfedges_around_face(refined.halfedge(f), refined)) {
        const auto hb = refined.opposite(ha);
        const auto g = refined.face(hb);
        if (g == Mesh::null_face() || placed[g.idx()]) continue;
        const std::size_t ie = get(input_edge_map, refined.edge(ha));
        if (ie != Refined_mesh_property_names::no_index && cut_input_edge[ie]) continue;
        placed[g.idx()] = 1;
        // shared vertices a = source(ha) = target(hb), b = target(ha) = source(hb)
        const std::array<FT, 2>& ga = uv[refined.prev(ha).idx()];
        const std::array<FT, 2>& gb = uv[ha.idx()];
        const std::array<FT, 2>& la = local[hb.idx()];
        const std::array<FT, 2>& lb = local[refined.prev(hb).idx()];
        const std::array<FT, 2>& lc = local[refined.next(hb).idx()];
        using std::sqrt;
        const FT dgx = gb[0] - ga[0], dgy = gb[1] - ga[1], dlx = lb[0] - la[0], dly = lb[1] - la[1];
        const FT ng = sqrt(dgx * dgx + dgy * dgy), nl = sqrt(dlx * dlx + dly * dly);
        // rotation taking the local edge direction to the placed one
        const FT cr = (dgx * dlx + dgy * dly) / (ng * nl), sr = (dgy * dlx - dgx * dly) / (ng * nl);
        const FT mx = (ga[0] + gb[0]) / FT(2), my = (ga[1] + gb[1]) / FT(2);
        const FT lmx = (la[0] + lb[0]) / FT(2), lmy = (la[1] + lb[1]) / FT(2);
        const FT rx = lc[0] - lmx, ry = lc[1] - lmy;
        uv[hb.idx()] = ga;
        uv[refined.prev(hb).idx()] = gb;
        uv[refined.next(hb).idx()] = {mx + cr * rx - sr * ry, my + sr * rx + cr * ry};
        queue.push_back(g);
      }
    }
  }
  // Corners of a vertex between two cut edges are one point of the map: give them one uv, so that the
  // map is continuous exactly where it is not cut (the unfolding reaches them along different paths).
  auto is_cut = [&](typename Mesh::Halfedge_index h) {
    if (refined.is_border(refined.edge(h))) return true;
    const std::size_t ie = get(input_edge_map, refined.edge(h));
    return ie != Refined_mesh_property_names::no_index && cut_input_edge[ie] != 0;
  };
  for (auto v : vertices(refined)) {
    // start after a cut (or border) edge when there is one; halfedges around v point to v
    typename Mesh::Halfedge_index start = refined.halfedge(v);
    for (auto h : CGAL::halfedges_around_target(refined.halfedge(v), refined))
      if (is_cut(h)) {
        start = h;
        break;
      }
    bool have = false;
    std::array<FT, 2> wedge_uv;
    for (auto h : CGAL::halfedges_around_target(start, refined)) {
      // h and opposite(next(h)) ... the corner of face(h) at v lies between edge(h) and edge(next(h))
      if (is_cut(h)) have = false;
      if (refined.is_border(h)) continue;
      if (!have) {
        wedge_uv = uv[h.idx()];
        have = true;
      } else {
        uv[h.idx()] = wedge_uv;
      }
    }
  }
  for (auto h : halfedges(refined)) {
    if (refined.is_border(h)) continue;
    put(uv_map, h, typename Refined_mesh_maps<P>::Uv(layout_to_double(uv[h.idx()][0]), layout_to_double(uv[h.idx()][1])));
  }
  report.vertices = num_vertices(refined);
  report.faces = num_faces(refined);
  report.seconds_layout = std::chrono::duration<double>(Clock::now() - layout_start).count();
}

} // namespace internal

/// \ingroup PkgPennerParameterizationLayout
/// Turns the metric with reduced Penner coordinates `lambda` on the triangulation `tri` (built from
/// `input`) into an explicit seamless map: `refined` becomes `input` refined by the crossings of its
/// edges with the edges of Del(M, lambda) (3D positions on the input edges), triangulated, with the
/// uv of every corner in its halfedge property (see `refined_mesh_property_maps.h`), cut to disks
/// along input edges only. On a double cover, the first sheet is laid out. `tri` is left on
/// Del(M, lambda).
///
/// The layout runs in double and, with `Precision::automatic`, once more with MPFR when the double
/// map has a non-finite value, a seam error above `seam_tolerance`, an inverted or degenerate
/// triangle, or a numerical order violation; `report.used_high_precision` says so. Without MPFR the
/// rerun is impossible and a `std::runtime_error` names the reason.
///
/// `lambda_correction`, when given with one value per edge of Del(M, lambda), is added to the final
/// edge coordinates of the MPFR layout: the extended-precision refinement of the solver
/// (`Metric_result::lambda_correction`), which the double layout cannot hold.
template <typename P>
Layout_report compute_seamless_layout(const CGAL::Surface_mesh<P>& input, Penner_triangulation& tri,
                                      const Eigen::VectorXd& lambda, CGAL::Surface_mesh<P>& refined,
                                      const Layout_options& options,
                                      const std::vector<double>& lambda_correction = {})
{
  tri.reset(lambda);
  const internal::Halfedge_connectivity initial = tri.connectivity();
  const std::vector<double> initial_lambda = tri.lambdas();
  const Delaunay_result del = tri.make_delaunay();
  if (!del.success) throw std::runtime_error("layout: the Delaunay flips did not terminate");
  const Flip_sequence flips = tri.flip_sequence();
  std::vector<int> output_face, source_vertex(tri.number_of_vertices()), source_edge(tri.number_of_edges()),
    source_face(tri.number_of_faces());
  for (int f = 0; f < tri.number_of_faces(); ++f) {
    source_face[f] = tri.source_face(f);
    if (tri.is_initial_first_sheet_face(f)) output_face.push_back(f);
  }
  for (int v = 0; v < tri.number_of_vertices(); ++v) source_vertex[v] = tri.source_vertex(v);
  for (int e = 0; e < tri.number_of_edges(); ++e) source_edge[e] = tri.source_edge(e);

  Layout_report report;
  auto run = [&](bool high) {
    if (high) {
#ifdef CGAL_PENNER_HAS_MPFR
      internal::seamless_layout_in<internal::Layout_high_precision>(input, initial, initial_lambda, flips, output_face,
                                                                    source_vertex, source_edge, source_face,
                                                                    tri.lambdas(), lambda_correction, refined, report);
#else
      throw std::runtime_error("layout: high precision is needed (" + report.high_precision_reason +
                               ") but the package was built without MPFR");
#endif
      report.used_high_precision = true;
    } else {
      internal::seamless_layout_in<double>(input, initial, initial_lambda, flips, output_face, source_vertex,
                                           source_edge, source_face, tri.lambdas(), lambda_correction, refined, report);
    }
  };
  auto simplify = [&]() {
    if (!options.simplify) return;
    const auto start = std::chrono::steady_clock::now();
    const Simplification_report sr = simplify_parameterization(refined);
    report.inserted_before_simplification = sr.inserted_before;
    report.removed_by_simplification = sr.removed;
    report.vertices = num_vertices(refined);
    report.faces = num_faces(refined);
    report.seconds_simplification = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (options.precision == Layout_options::Precision::high) {
    report.high_precision_reason = "requested";
    run(true);
    simplify();
    return report;
  }
  // the checks run on the simplified map: the overlay's tiny edges near vertices, whose direction
  // double precision knows poorly, are mostly gone by then
  std::string reason;
  try {
    run(false);
    simplify();
    const auto uv = halfedge_uv_map(refined);
    const Parameterization_validation check = validate_parameterization(refined, uv);
    if (check.non_finite_uv > 0) reason = "non-finite uv";
    else if (check.inverted > 0 || check.degenerate > 0) reason = "inverted or degenerate triangles";
    else if (!(check.max_seam_angle_error <= options.seam_tolerance) ||
             !(check.max_seam_length_error <= options.seam_tolerance))
      reason = "seam error above tolerance";
    else if (report.order_violations > 0) reason = "numerical order violations in the overlay";
  } catch (const std::logic_error& e) {
    reason = std::string("double overlay failed: ") + e.what();
  }
  if (reason.empty()) return report;
  if (options.precision == Layout_options::Precision::double_only) {
    if (refined.is_empty()) throw std::runtime_error("layout: " + reason);
    return report;
  }
  report.high_precision_reason = reason;
  run(true);
  simplify();
  return report;
}

/// \ingroup PkgPennerParameterizationLayout
/// `compute_seamless_layout()` with named parameters, all optional:
/// - `Penner_parameterization::parameters::layout_precision(p)`: a `Layout_options::Precision`
///   (default `automatic`: double, then MPFR if the double map fails its checks);
/// - `CGAL::parameters::accuracy(tol)`: the seam tolerance of those checks (default 1e-10);
/// - `CGAL::parameters::do_collapse(b)`: remove the inserted vertices whose removal keeps every uv
///   triangle positive (`simplify_parameterization()`; default `true`);
/// - `Penner_parameterization::parameters::lambda_correction(v)`: the solver's extended-precision
///   correction of the final edge coordinates, added in the MPFR layout (default: none);
/// - `Penner_parameterization::parameters::options(o)`: a `Layout_options` the others change.
///
/// Example: `compute_seamless_layout(mesh, tri, lambda, refined, CGAL::parameters::do_collapse(false))`.
template <typename P, typename NamedParameters = CGAL::parameters::Default_named_parameters,
          internal::enable_if_named_parameters<NamedParameters> = 0>
Layout_report compute_seamless_layout(const CGAL::Surface_mesh<P>& input, Penner_triangulation& tri,
                                      const Eigen::VectorXd& lambda, CGAL::Surface_mesh<P>& refined,
                                      const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  namespace own = Penner_parameterization::parameters::internal_np;
  Layout_options options = choose_parameter(get_parameter(np, own::options), Layout_options());
  options.precision = choose_parameter(get_parameter(np, own::layout_precision), options.precision);
  options.seam_tolerance = choose_parameter(get_parameter(np, CGAL::internal_np::accuracy), options.seam_tolerance);
  options.simplify = choose_parameter(get_parameter(np, CGAL::internal_np::do_collapse), options.simplify);
  const std::vector<double> no_correction;
  return compute_seamless_layout(input, tri, lambda, refined, options,
                                 choose_parameter(get_parameter(np, own::lambda_correction), no_correction));
}

namespace internal {
/// the target angle of vertex `t` of `tri` on one sheet: `vertex_angles` holds, at a symmetry-line
/// vertex of a double cover, the angle of both sheets
inline double one_sheet_target(const Penner_triangulation& tri, const std::vector<double>& vertex_angles, int t)
{
  const double angle = vertex_angles[static_cast<std::size_t>(t)];
  return tri.is_symmetry_line_vertex(t) ? angle / 2 : angle;
}
} // namespace internal

namespace internal {
/// the one-sided target angle at every vertex of a refined mesh from the targets of the vertices it
/// comes from (its input-vertex property): `per_source[s]` at a vertex of source vertex s, 2 pi at an
/// inserted vertex inside and pi on the boundary; `caller` names the function in the error thrown
/// when the mesh has no input-vertex property
template <typename P>
std::vector<double> targets_by_source_vertex(const CGAL::Surface_mesh<P>& refined, const std::vector<double>& per_source,
                                             const char* caller)
{
  using Mesh = CGAL::Surface_mesh<P>;
  const double two_pi = 6.283185307179586476925286766559;
  bool found = false;
  const auto input_vertex = internal::find_refined_mesh_property<typename Mesh::Vertex_index, std::size_t>(
    refined, Refined_mesh_property_names::input_vertex, found);
  if (!found) throw std::invalid_argument(std::string(caller) + ": the mesh has no input-vertex property");
  std::vector<double> out(refined.num_vertices(), two_pi);
  for (typename Mesh::Vertex_index v : refined.vertices()) {
    const std::size_t s = get(input_vertex, v);
    if (s == Refined_mesh_property_names::no_index) out[v.idx()] = refined.is_border(v, true) ? two_pi / 2 : two_pi;
    else out[v.idx()] = per_source[s];
  }
  return out;
}
} // namespace internal

/// \ingroup PkgPennerParameterizationLayout
/// the one-sided target angle at every vertex of a refined mesh, for `validate_parameterization()`:
/// an input vertex gets its target from `vertex_angles` (indexed by the vertices of `tri`, where a
/// symmetry-line vertex of a double cover sums both sheets, hence half of it), an inserted vertex 2 pi
/// inside and pi on the boundary.
template <typename P>
std::vector<double> refined_cone_targets(const CGAL::Surface_mesh<P>& refined, const Penner_triangulation& tri,
                                         const std::vector<double>& vertex_angles)
{
  // source vertex s is vertex s of the triangulation
  std::vector<double> per_source(vertex_angles.size());
  for (std::size_t t = 0; t < per_source.size(); ++t)
    per_source[t] = internal::one_sheet_target(tri, vertex_angles, static_cast<int>(t));
  return internal::targets_by_source_vertex(refined, per_source, "refined_cone_targets");
}

#ifdef CGAL_PENNER_PARAMETERIZATION_COMPILED
// compiled in CGAL::Penner_parameterization_compiled (internal/compiled_library.h)
extern template Layout_report compute_seamless_layout<internal::compiled::Point>(const internal::compiled::Mesh&, Penner_triangulation&, const Eigen::VectorXd&,
                                                                  internal::compiled::Mesh&, const Layout_options&, const std::vector<double>&);
#endif

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_LAYOUT_COMPUTE_SEAMLESS_LAYOUT_H
