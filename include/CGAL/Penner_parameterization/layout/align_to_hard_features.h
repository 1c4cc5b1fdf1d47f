// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_LAYOUT_ALIGN_TO_HARD_FEATURES_H
#define CGAL_PENNER_PARAMETERIZATION_LAYOUT_ALIGN_TO_HARD_FEATURES_H

#include <CGAL/Penner_parameterization/features/Feature_cut_mesh.h>
#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/internal/compiled_library.h>
#include <CGAL/Penner_parameterization/layout/refined_mesh_property_maps.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationLayout
/// What `align_to_hard_features()` did.
struct Chart_alignment_report
{
  std::size_t charts = 0;         ///< components of the cut mesh with faces
  std::size_t charts_with_hard = 0; ///< of those, the ones bounded by a hard feature edge
  std::size_t rotated = 0;        ///< charts rotated
  /// charts without a hard side rotated by their longest mesh-boundary side instead
  std::size_t rotated_by_boundary = 0;
  double max_rotation = 0.;       ///< largest rotation angle, radians
  std::size_t aligned_sides = 0;  ///< feature sides (hard or soft) aligned to the tolerance
  std::size_t snapped_lines = 0;  ///< lines of aligned sides made exactly axis-parallel
  std::size_t unsnapped_lines = 0; ///< lines left as they were: the snap would invert a uv triangle
  double max_snap = 0.;           ///< largest uv distance a point moved
  /// interior vertices moved off a triangle that the rotation's rounding turned non-positive
  std::size_t nudged_vertices = 0;
};

namespace internal {

// the rotation angle that takes the uv vector (dx, dy) to the nearest axis
inline double rotation_to_nearest_axis(double dx, double dy)
{
  const double quarter = CGAL_PI / 2, alpha = std::atan2(dy, dx);
  return std::round(alpha / quarter) * quarter - alpha;
}

// rotates the uv of every corner of `faces` by `theta` about `pivot`
template <typename Mesh, typename Uv_map, typename Faces>
void rotate_corners(const Mesh& mesh, Uv_map uv, const Faces& faces, const CGAL::Epick::Point_2& pivot, double theta)
{
  using Uv = CGAL::Epick::Point_2;
  const double c = std::cos(theta), s = std::sin(theta);
  for (auto f : faces)
    for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const Uv p = get(uv, h);
      const double x = p.x() - pivot.x(), y = p.y() - pivot.y();
      put(uv, h, Uv(pivot.x() + c * x - s * y, pivot.y() + s * x + c * y));
    }
}

// The longest uv edge at target(h) when that vertex is free: inside the chart and off the seams (all
// its corners share the uv of h); -1 otherwise.
template <typename Mesh, typename Uv_map>
double free_vertex_longest_edge(const Mesh& mesh, const Uv_map& uv, typename Mesh::Halfedge_index h)
{
  if (mesh.is_border(mesh.target(h))) return -1.;
  const CGAL::Epick::Point_2 at = get(uv, h);
  double longest = 0.;
  for (auto g : CGAL::halfedges_around_target(h, mesh)) {
    if (get(uv, g) != at) return -1.;
    const CGAL::Epick::Point_2& q = get(uv, mesh.next(g));
    longest = (std::max)(longest, std::hypot(q.x() - at.x(), q.y() - at.y()));
  }
  return longest;
}

// Where the rotation's rounding has flattened a stack of slivers along one line, no single vertex can
// be moved: an overlay crossing within 1e-17 of a hard side's line, past the corner where the side
// ends, lies between two slivers that need it on opposite sides of the line until a neighbouring
// crossing on the same line has moved first (an 81,920-face sphere at 8% noise: manual, section
// PennerFeatureMap). The free vertices within two rings of the non-positive triangles whose star
// holds a sliver then move, one at a time and for at most 64 passes, each to the best point of a
// small search (16 directions, 1e-14 to 1e-8 times its longest edge) by the smallest doubled area
// of the triangles around it, until every triangle there is positive (exact orientation); unless
// fewer triangles there are non-positive than before, every move is undone. Returns the number of
// vertices moved.
template <typename Mesh, typename Uv_map, typename Faces>
std::size_t untangle_rounding_flips(const Mesh& mesh, Uv_map uv, const Faces& faces)
{
  using Uv = CGAL::Epick::Point_2;
  using H = typename Mesh::Halfedge_index;
  using V = typename Mesh::Vertex_index;
  using F = typename Mesh::Face_index;
  auto positive_face = [&](F f) {
    const H h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    return CGAL::orientation(get(uv, h0), get(uv, h1), get(uv, h2)) == CGAL::POSITIVE;
  };
  std::vector<F> bad;
  for (auto f : faces)
    if (!positive_face(f)) bad.push_back(f);
  if (bad.empty()) return 0;
  std::vector<char> in_ring(mesh.num_vertices(), 0);
  std::vector<V> ring;
  for (F f : bad)
    for (V v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      if (!in_ring[std::size_t(v)]) {
        in_ring[std::size_t(v)] = 1;
        ring.push_back(v);
      }
  for (int k = 0; k < 2; ++k)
    for (std::size_t i = 0, n = ring.size(); i < n; ++i)
      for (V w : CGAL::vertices_around_target(mesh.halfedge(ring[i]), mesh))
        if (!in_ring[std::size_t(w)]) {
          in_ring[std::size_t(w)] = 1;
          ring.push_back(w);
        }
  // the smallest doubled area of the star of v with v at p
  auto star_minimum = [&](V v, const Uv& p) {
    double m = std::numeric_limits<double>::infinity();
    for (H g : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      const Uv &a = get(uv, mesh.next(g)), &b = get(uv, mesh.prev(g));
      m = (std::min)(m, (a.x() - p.x()) * (b.y() - p.y()) - (a.y() - p.y()) * (b.x() - p.x()));
    }
    return m;
  };
  struct Free_vertex { V v; Uv start; double longest; };
  std::vector<Free_vertex> region;
  std::vector<F> checked = bad;
  for (V v : ring) {
    for (H g : CGAL::halfedges_around_target(mesh.halfedge(v), mesh))
      if (!mesh.is_border(g)) checked.push_back(mesh.face(g));
    const double longest = free_vertex_longest_edge(mesh, uv, mesh.halfedge(v));
    const Uv at = get(uv, mesh.halfedge(v));
    // a star without a sliver is left where it is
    if (longest > 0. && star_minimum(v, at) < 1e-6 * longest * longest) region.push_back({v, at, longest});
  }
  std::sort(checked.begin(), checked.end());
  checked.erase(std::unique(checked.begin(), checked.end()), checked.end());
  auto non_positive_count = [&]() {
    std::size_t n = 0;
    for (F f : checked) n += !positive_face(f);
    return n;
  };
  auto place = [&](V v, const Uv& p) {
    for (H g : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) put(uv, g, p);
  };
  const std::size_t before = non_positive_count();
  std::size_t now = before;
  for (int pass = 0; pass < 64 && now > 0; ++pass) {
    for (const Free_vertex& x : region) {
      const Uv at = get(uv, mesh.halfedge(x.v));
      Uv best_point = at;
      double best = star_minimum(x.v, at);
      for (double t = 1e-14; t <= 1.5e-8; t *= 10.)
        for (int k = 0; k < 16; ++k) {
          const double angle = k * CGAL_PI / 8;
          const Uv p(at.x() + t * x.longest * std::cos(angle), at.y() + t * x.longest * std::sin(angle));
          const double m = star_minimum(x.v, p);
          if (m > best) {
            best = m;
            best_point = p;
          }
        }
      if (best_point != at) place(x.v, best_point);
    }
    now = non_positive_count();
  }
  std::size_t moved = 0;
  for (const Free_vertex& x : region) {
    if (!(now < before)) place(x.v, x.start);
    else moved += get(uv, mesh.halfedge(x.v)) != x.start;
  }
  return moved;
}

// A rotation in double rounds every uv, and a positive triangle thinner than that rounding (an
// overlay crossing within 1e-16 of a feature side: manual, section PennerFeatureMap) can come out
// non-positive. Such a triangle gets one of its vertices moved off the line through the other two:
// a vertex inside the chart and off the seams (all its corners share one uv), by the smallest of
// 1e-14, 1e-13, ..., 1e-6 times its longest edge that leaves every triangle around it positive
// (exact orientation). Returns the number of vertices moved.
template <typename Mesh, typename Uv_map, typename Faces>
std::size_t nudge_rounding_flips(const Mesh& mesh, Uv_map uv, const Faces& faces)
{
  using Uv = CGAL::Epick::Point_2;
  using H = typename Mesh::Halfedge_index;
  std::size_t nudged = 0;
  std::vector<typename Mesh::Face_index> unmended; // for untangle_rounding_flips()
  auto positive = [&](H h, const Uv& at) { return CGAL::orientation(at, get(uv, mesh.next(h)), get(uv, mesh.prev(h))) == CGAL::POSITIVE; };
  for (auto f : faces) {
    const H h0 = mesh.halfedge(f);
    if (positive(h0, get(uv, h0))) continue;
    for (H h : CGAL::halfedges_around_face(h0, mesh)) {
      const double longest = free_vertex_longest_edge(mesh, uv, h);
      if (longest < 0.) continue;
      const Uv at = get(uv, h);
      const Uv &y = get(uv, mesh.next(h)), &z = get(uv, mesh.prev(h));
      const double dx = z.x() - y.x(), dy = z.y() - y.y(), length = std::hypot(dx, dy);
      if (!(length > 0.)) continue;
      bool moved = false;
      for (double t = 1e-14; t <= 1.5e-6 && !moved; t *= 10.) {
        // to the left of y -> z, where (x, y, z) is positive
        const Uv to(at.x() - t * longest * dy / length, at.y() + t * longest * dx / length);
        bool all = true;
        for (H g : CGAL::halfedges_around_target(h, mesh)) all = all && positive(g, to);
        if (!all) continue;
        for (H g : CGAL::halfedges_around_target(h, mesh)) put(uv, g, to);
        moved = true;
      }
      if (moved) {
        ++nudged;
        break;
      }
    }
    if (!positive(h0, get(uv, h0))) unmended.push_back(f);
  }
  // a triangle this loop left non-positive is in `unmended`: a move keeps every triangle around it positive
  return nudged + untangle_rounding_flips(mesh, uv, unmended);
}

} // namespace internal

/// \ingroup PkgPennerParameterizationLayout
/// Rotates the uv map of every connected component of `refined` (a feature-free map of
/// `compute_seamless_layout()`, with the uv of every corner in `halfedge_uv_map(refined)`) rigidly so
/// that its longest boundary edge is parallel to the nearest axis, about that edge's first point. On
/// the symmetric double cover the boundary is the symmetry line, so every boundary edge of the map is
/// a straight segment, and its boundary vertices have angles that are multiples of pi/2 (twice the
/// cross field's sector angle, paper section 6); the loops joining the boundary loops fix the
/// rotations between them (eq. 12). One rotation therefore puts every boundary edge of the component
/// on an iso-line (to the solve's accuracy), which the post-optimization then keeps as a constraint
/// instead of pinning the boundary. A rotation by the same angle of every chart of a component keeps
/// the seam transitions rotations by multiples of pi/2. Returns the number of components rotated;
/// when given, `nudged_vertices` is raised by the vertices moved off a triangle that the rotation's
/// rounding made non-positive (as `Chart_alignment_report::nudged_vertices`).
template <typename P>
std::size_t align_boundary_to_axes(CGAL::Surface_mesh<P>& refined, std::size_t* nudged_vertices = nullptr)
{
  using Mesh = CGAL::Surface_mesh<P>;
  using F = typename Mesh::Face_index;
  using H = typename Mesh::Halfedge_index;
  auto uv = halfedge_uv_map(refined);
  std::vector<std::size_t> component(refined.num_faces(), std::size_t(-1));
  std::size_t rotated = 0, count = 0;
  for (F start : refined.faces()) {
    if (component[std::size_t(start)] != std::size_t(-1)) continue;
    std::vector<F> faces{start}, stack{start};
    component[std::size_t(start)] = count;
    double longest = 0.;
    H reference;
    while (!stack.empty()) {
      const F f = stack.back();
      stack.pop_back();
      for (H h : CGAL::halfedges_around_face(refined.halfedge(f), refined)) {
        const H o = refined.opposite(h);
        if (refined.is_border(o)) {
          const auto a = get(uv, refined.prev(h)), b = get(uv, h);
          const double length = std::hypot(b.x() - a.x(), b.y() - a.y());
          if (length > longest) {
            longest = length;
            reference = h;
          }
          continue;
        }
        const F g = refined.face(o);
        if (component[std::size_t(g)] != std::size_t(-1)) continue;
        component[std::size_t(g)] = count;
        faces.push_back(g);
        stack.push_back(g);
      }
    }
    ++count;
    if (!(longest > 0.)) continue;
    const auto a = get(uv, refined.prev(reference)), b = get(uv, reference);
    const double theta = internal::rotation_to_nearest_axis(b.x() - a.x(), b.y() - a.y());
    if (theta == 0.) continue;
    internal::rotate_corners(refined, uv, faces, a, theta);
    const std::size_t nudged = internal::nudge_rounding_flips(refined, uv, faces);
    if (nudged_vertices) *nudged_vertices += nudged;
    ++rotated;
  }
  return rotated;
}

/// \ingroup PkgPennerParameterizationLayout
/// Rotates the uv chart of every component of the laid-out feature-cut mesh `refined_cut` (the output
/// of `compute_seamless_layout()` on `cut.mesh`) rigidly so that its longest hard feature side is
/// parallel to the nearest axis (paper section 7.3): the metric makes every other hard side, and
/// every met soft side, parallel to an axis as well, so one rotation per chart aligns them all and
/// turns the transitions across the feature edges into rotations by multiples of pi/2. The rotation
/// is about the longest side's first point. A chart without a hard side is rotated by its longest
/// mesh-boundary side instead, which the double cover makes straight and at a multiple of pi/2 to
/// the chart's other boundary sides (see `align_boundary_to_axes()`), and is not rotated when it has
/// neither. Then every
/// feature side whose angle to the nearest axis is at most `tolerance` (radians) gets exactly one
/// constant coordinate, shared by the sides on the same line, so aligned features lie on iso-lines
/// exactly.
template <typename P>
Chart_alignment_report align_to_hard_features(const CGAL::Surface_mesh<P>& input, const Feature_cut_mesh<P>& cut,
                                              CGAL::Surface_mesh<P>& refined_cut, double tolerance = 1e-10)
{
  using Mesh = CGAL::Surface_mesh<P>;
  using V = typename Mesh::Vertex_index;
  using E = typename Mesh::Edge_index;
  using H = typename Mesh::Halfedge_index;
  using Uv = CGAL::Epick::Point_2;
  const std::size_t no_index = Refined_mesh_property_names::no_index;
  Chart_alignment_report report;
  bool found_e = false, found_f = false, found_hard = false;
  const auto rc_edge = internal::find_refined_mesh_property<E, std::size_t>(refined_cut, Refined_mesh_property_names::input_edge, found_e);
  const auto rc_face = internal::find_refined_mesh_property<typename Mesh::Face_index, std::size_t>(
    refined_cut, Refined_mesh_property_names::input_face, found_f);
  if (!found_e || !found_f) throw std::invalid_argument("align_to_hard_features: the cut mesh has no refined-mesh properties");
  const auto input_hard = internal::find_feature_property<E, bool>(input, Feature_property_names::hard, found_hard);
  auto uv = halfedge_uv_map(refined_cut);
  const auto edge_ancestor = cut.edge_ancestor_map();
  const auto component_of_cut_face = cut.face_component_map();
  auto component = [&](typename Mesh::Face_index f) {
    return get(component_of_cut_face, typename Mesh::Face_index(static_cast<typename Mesh::size_type>(get(rc_face, f))));
  };

  // the uv vector from the first to the last point of a side, summed over its segments
  auto side_vector = [&](const std::vector<H>& segments) {
    double dx = 0., dy = 0.;
    for (H g : segments) {
      const Uv a = get(uv, refined_cut.prev(g)), b = get(uv, g);
      dx += b.x() - a.x();
      dy += b.y() - a.y();
    }
    return std::make_pair(dx, dy);
  };

  // the hard sides and the mesh-boundary sides: cut edge -> its segments (interior halfedges along
  // the border)
  std::map<std::size_t, std::vector<H>> hard_sides, boundary_sides;
  for (H b : refined_cut.halfedges()) {
    if (!refined_cut.is_border(b)) continue;
    const std::size_t c = get(rc_edge, refined_cut.edge(b));
    if (c == no_index) continue;
    const E e = get(edge_ancestor, E(static_cast<typename Mesh::size_type>(c)));
    if (input.is_border(e)) boundary_sides[c].push_back(refined_cut.opposite(b));
    else if (found_hard && get(input_hard, e)) hard_sides[c].push_back(refined_cut.opposite(b));
  }
  // the longest hard side of every chart
  std::map<std::size_t, std::pair<double, std::size_t>> longest; // component -> (length, cut edge)
  std::vector<char> has_faces(cut.number_of_components, 0);
  for (auto f : refined_cut.faces()) has_faces[component(f)] = 1;
  for (char c : has_faces) report.charts += c;
  for (const auto& side : hard_sides) {
    const auto [dx, dy] = side_vector(side.second);
    const std::size_t k = component(refined_cut.face(side.second.front()));
    const double length = std::hypot(dx, dy);
    auto it = longest.find(k);
    if (it == longest.end() || length > it->second.first) longest[k] = {length, side.first};
  }
  report.charts_with_hard = longest.size();
  std::map<std::size_t, std::pair<double, std::size_t>> longest_boundary; // charts without a hard side
  for (const auto& side : boundary_sides) {
    const std::size_t k = component(refined_cut.face(side.second.front()));
    if (longest.count(k)) continue;
    const auto [dx, dy] = side_vector(side.second);
    const double length = std::hypot(dx, dy);
    auto it = longest_boundary.find(k);
    if (it == longest_boundary.end() || length > it->second.first) longest_boundary[k] = {length, side.first};
  }

  std::vector<std::vector<typename Mesh::Face_index>> chart_faces(cut.number_of_components);
  for (auto f : refined_cut.faces()) chart_faces[component(f)].push_back(f);
  const double quarter = CGAL_PI / 2;
  auto rotate_chart = [&](std::size_t chart, const std::vector<H>& segments) {
    // the side's first point (a segment whose source is no other segment's target) is the pivot
    std::map<std::size_t, int> is_target;
    for (H g : segments) is_target[std::size_t(refined_cut.target(g))] = 1;
    H first = segments.front();
    for (H g : segments)
      if (!is_target.count(std::size_t(refined_cut.source(g)))) first = g;
    const Uv pivot = get(uv, refined_cut.prev(first));
    const auto [dx, dy] = side_vector(segments);
    const double theta = internal::rotation_to_nearest_axis(dx, dy);
    if (theta == 0.) return false;
    ++report.rotated;
    report.max_rotation = (std::max)(report.max_rotation, std::abs(theta));
    internal::rotate_corners(refined_cut, uv, chart_faces[chart], pivot, theta);
    report.nudged_vertices += internal::nudge_rounding_flips(refined_cut, uv, chart_faces[chart]);
    return true;
  };
  for (const auto& entry : longest) rotate_chart(entry.first, hard_sides[entry.second.second]);
  for (const auto& entry : longest_boundary)
    report.rotated_by_boundary += rotate_chart(entry.first, boundary_sides[entry.second.second]);

  // Every side aligned to the tolerance gets exactly one constant coordinate. Sides that share a
  // point and run along the same axis lie on one line, so the constant is chosen per line: the
  // points (chart corners of one uv value) are joined per axis, and each line takes the mean of its
  // points' coordinate. A point moves by about the alignment error times the side's length.
  std::map<std::pair<std::size_t, std::pair<double, double>>, std::size_t> node_of; // (vertex, uv) -> node
  std::vector<std::pair<V, Uv>> nodes;
  std::vector<std::size_t> chart_of_node;
  auto node = [&](V v, const Uv& p, std::size_t chart) {
    const auto key = std::make_pair(std::size_t(v), std::make_pair(p.x(), p.y()));
    const auto it = node_of.find(key);
    if (it != node_of.end()) return it->second;
    node_of.emplace(key, nodes.size());
    nodes.push_back({v, p});
    chart_of_node.push_back(chart);
    return nodes.size() - 1;
  };
  std::array<std::vector<std::size_t>, 2> parent; // per axis (0: horizontal lines, 1: vertical)
  auto find = [&](int axis, std::size_t x) {
    while (parent[axis][x] != x) x = parent[axis][x] = parent[axis][parent[axis][x]];
    return x;
  };
  std::map<std::size_t, std::vector<H>> sides; // every feature side, hard or soft
  for (H b : refined_cut.halfedges()) {
    if (!refined_cut.is_border(b)) continue;
    const std::size_t c = get(rc_edge, refined_cut.edge(b));
    if (c == no_index) continue;
    const E e = get(edge_ancestor, E(static_cast<typename Mesh::size_type>(c)));
    if (!input.is_border(e)) sides[c].push_back(refined_cut.opposite(b));
  }
  std::vector<std::pair<int, std::vector<std::size_t>>> lines; // (axis, nodes) per aligned side
  for (const auto& side : sides) {
    const auto [dx, dy] = side_vector(side.second);
    const double angle = std::atan2(dy, dx);
    if (!(std::abs(angle - quarter * std::round(angle / quarter)) <= tolerance)) continue;
    const int axis = std::abs(dx) >= std::abs(dy) ? 0 : 1;
    const std::size_t chart = component(refined_cut.face(side.second.front()));
    std::vector<std::size_t> points;
    for (H g : side.second) {
      points.push_back(node(refined_cut.source(g), get(uv, refined_cut.prev(g)), chart));
      points.push_back(node(refined_cut.target(g), get(uv, g), chart));
    }
    lines.push_back({axis, points});
    ++report.aligned_sides;
  }
  for (int axis = 0; axis < 2; ++axis) {
    parent[axis].resize(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) parent[axis][i] = i;
  }
  std::array<std::vector<char>, 2> on_line{std::vector<char>(nodes.size(), 0), std::vector<char>(nodes.size(), 0)};
  for (const auto& line : lines)
    for (std::size_t p : line.second) {
      on_line[line.first][p] = 1;
      parent[line.first][find(line.first, p)] = find(line.first, line.second.front());
    }
  // Line by line: the constant is the mean of its points' coordinate (v on a horizontal line, u on a
  // vertical one). A line whose move would make a uv triangle non-positive (exact predicate) keeps its
  // points where they are; its sides then stay aligned to the tolerance only.
  std::map<std::pair<int, std::size_t>, std::vector<std::size_t>> line_nodes;
  for (int axis = 0; axis < 2; ++axis)
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (on_line[axis][i]) line_nodes[{axis, find(axis, i)}].push_back(i);
  std::vector<Uv> current(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) current[i] = nodes[i].second;
  auto move_corners = [&](std::size_t i, const Uv& from, const Uv& to, std::vector<typename Mesh::Face_index>* touched) {
    for (H h : CGAL::halfedges_around_target(refined_cut.halfedge(nodes[i].first), refined_cut)) {
      if (refined_cut.is_border(h) || component(refined_cut.face(h)) != chart_of_node[i]) continue;
      if (get(uv, h) != from) continue; // other corners of the vertex are another chart piece
      put(uv, h, to);
      if (touched) touched->push_back(refined_cut.face(h));
    }
  };
  for (const auto& line : line_nodes) {
    const int axis = line.first.first;
    double mean = 0.;
    for (std::size_t i : line.second) mean += axis == 0 ? current[i].y() : current[i].x();
    mean /= double(line.second.size());
    std::vector<Uv> moved;
    std::vector<typename Mesh::Face_index> touched;
    for (std::size_t i : line.second) {
      moved.push_back(axis == 0 ? Uv(current[i].x(), mean) : Uv(mean, current[i].y()));
      move_corners(i, current[i], moved.back(), &touched);
    }
    bool positive = true;
    for (auto f : touched) {
      const H h0 = refined_cut.halfedge(f), h1 = refined_cut.next(h0), h2 = refined_cut.next(h1);
      positive = positive && CGAL::orientation(get(uv, h0), get(uv, h1), get(uv, h2)) == CGAL::POSITIVE;
    }
    for (std::size_t k = 0; k < line.second.size(); ++k) {
      const std::size_t i = line.second[k];
      if (!positive) {
        move_corners(i, moved[k], current[i], nullptr);
        continue;
      }
      report.max_snap = (std::max)(report.max_snap, std::hypot(moved[k].x() - current[i].x(), moved[k].y() - current[i].y()));
      current[i] = moved[k];
    }
    ++(positive ? report.snapped_lines : report.unsnapped_lines);
  }
  return report;
}

#ifdef CGAL_PENNER_PARAMETERIZATION_COMPILED
// compiled in CGAL::Penner_parameterization_compiled (internal/compiled_library.h)
extern template Chart_alignment_report align_to_hard_features<internal::compiled::Point>(const internal::compiled::Mesh&, const Feature_cut_mesh<internal::compiled::Point>&,
                                                                           internal::compiled::Mesh&, double);
#endif

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_LAYOUT_ALIGN_TO_HARD_FEATURES_H
