// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FIELD_COMPUTE_HOLONOMY_SIGNATURE_H
#define CGAL_PENNER_PARAMETERIZATION_FIELD_COMPUTE_HOLONOMY_SIGNATURE_H

#include <CGAL/Penner_parameterization/field/compute_cross_field.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationField
/// One angle target of the holonomy signature: the total angle `quarter_turns · π/2` of either an
/// interior vertex (a cone when it differs from 4) or a sector of a vertex on a feature or boundary
/// curve (the corners between two consecutive feature or boundary edges).
struct Angle_target
{
  /// the vertex (index in the mesh)
  std::size_t vertex = 0;
  /// for a sector, its first corner: the halfedge `h` with `target(h)` the vertex, `face(h)` inside the
  /// sector and `edge(h)` a feature or boundary edge; the sector runs clockwise from `face(h)`.
  /// For an interior vertex: an arbitrary incoming halfedge.
  std::size_t first_halfedge = 0;
  bool is_sector = false;
  /// the sector is bounded by a single dangling feature edge on both sides
  bool is_dangling_end = false;
  /// target angle in units of π/2
  int quarter_turns = 4;
  /// the target as the field gave it, before the guards moved quarter turns to or from it
  int field_quarter_turns = 4;
  /// Σ corner angles − Σ field rotations before rounding (radians); a multiple of π/2 up to round-off
  double raw_angle = 0.;
  /// Σ of the input metric's corner angles
  double input_angle = 0.;
};

/// \ingroup PkgPennerParameterizationField
/// The angle part of the holonomy signature read from a cross field (paper §3, §6, eq. 10-11).
struct Holonomy_signature
{
  std::vector<Angle_target> targets;
  /// per halfedge `h` with a face: the index in `targets` of the vertex or sector holding the corner
  /// at `target(h)` in `face(h)`; -1 for border halfedges
  std::vector<int> target_of_corner;
  /// largest distance of a raw angle to its multiple of π/2, before rounding (radians)
  double max_rounding_error = 0.;
  /// human-readable record of every change the guards made to the field's period jumps
  std::vector<std::string> corrections;
  /// targets below their minimum angle as read from the field, before the guards
  std::size_t below_minimum = 0;
  /// targets whose minimum angle could not be reached
  std::size_t unresolved = 0;
  /// targets that got their missing quarter turn along a path (no neighbour could spare one)
  std::size_t path_corrections = 0;

  /// the smallest allowed value of a target in quarter turns: π at interior vertices (no π/2 cones,
  /// appendix B(3)), π/2 for sectors (no zero sector), π at the end of a dangling feature edge
  static int minimum_quarter_turns(const Angle_target& t)
  {
    if (!t.is_sector || t.is_dangling_end) return 2;
    return 1;
  }
};

namespace internal {

// Visits the corners of the sector whose first corner is `first` (see `Angle_target::first_halfedge`),
// clockwise: from face(g) across edge(next(g)), which is not cut, into face(opposite(next(g))), until
// edge(next(g)) is a cut edge. Every corner after the first is entered across its own edge, counter-
// clockwise seen from the next one. Returns the last corner.
template <class Mesh, class IsCut, class Visit>
typename Mesh::Halfedge_index for_each_sector_corner(const Mesh& mesh, const IsCut& cut, typename Mesh::Halfedge_index first,
                                                    Visit visit)
{
  for (typename Mesh::Halfedge_index g = first;; g = mesh.opposite(mesh.next(g))) {
    visit(g);
    if (cut(mesh.next(g))) return g;
  }
}

} // namespace internal

/// \ingroup PkgPennerParameterizationField
/// moves π/2 of target angle across the non-cut edge of `h`, from the target holding the corners at
/// `source(h)` to the one holding the corners at `target(h)`, by changing the edge's period jump; the
/// field and the signature stay consistent, and the change is recorded in `signature.corrections`.
template <class Point>
void move_quarter_turn(const CGAL::Surface_mesh<Point>& mesh, Cross_field<Point>& field, Holonomy_signature& signature,
                       typename CGAL::Surface_mesh<Point>::Halfedge_index h)
{
  const double quarter = CGAL_PI / 2;
  const int to = signature.target_of_corner[std::size_t(h)];
  const int from = signature.target_of_corner[std::size_t(mesh.opposite(h))];
  CGAL_precondition(to >= 0 && from >= 0 && to != from);
  // Crossing edge(h) from face(h) to face(opp h) is counter-clockwise around target(h); lowering that
  // rotation by π/2 raises the target there (Θ̂ = Σα − Σω) and lowers the one at the other end.
  const std::size_t e = std::size_t(mesh.edge(h));
  const int sign = internal::is_canonical_halfedge(mesh, h) ? -1 : 1;
  field.period_jump[e] += sign;
  field.rotation[e] += sign * quarter;
  signature.targets[to].quarter_turns += 1;
  signature.targets[to].raw_angle += quarter;
  signature.targets[from].quarter_turns -= 1;
  signature.targets[from].raw_angle -= quarter;
  signature.corrections.push_back("moved pi/2 from vertex " + std::to_string(signature.targets[from].vertex) +
                                  " to vertex " + std::to_string(signature.targets[to].vertex) + " across edge " +
                                  std::to_string(e));
}

/// \ingroup PkgPennerParameterizationField
/// reads cone and sector angles from `field`, then
/// enforces the minimum angles of `Holonomy_signature::minimum_quarter_turns` by moving quarter turns
/// across edges from the neighbouring target with the largest surplus, or, when no neighbour has one,
/// along the shortest path of non-cut edges from the nearest target that has (each target on the way
/// takes one quarter turn and passes one on), updating the period jumps and rotations of `field`
/// accordingly so that the field and the signature stay consistent.
///
/// A target is Θ̂ = Σ α − Σ ω over its corners and the edges between them, with ω the field's rotation
/// when crossing counter-clockwise around the vertex: parallel transport around a vertex turns by its
/// curvature 2π − Σ α, so the metric in which the field is parallel has angle Σ α − Σ ω there. Θ̂ is
/// a multiple of π/2 up to round-off (`max_rounding_error`) and is rounded to it.
template <class Point, class EdgeIsFeatureMap>
Holonomy_signature compute_holonomy_signature(const CGAL::Surface_mesh<Point>& mesh, EdgeIsFeatureMap is_feature,
                                              Cross_field<Point>& field, int max_corrections = 100000)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  using Halfedge_index = typename Mesh::Halfedge_index;
  Holonomy_signature signature;
  signature.target_of_corner.assign(mesh.num_halfedges(), -1);
  const double quarter = CGAL_PI / 2;
  auto cut = [&](Halfedge_index h) { return internal::is_cut_edge(mesh, is_feature, mesh.edge(h)); };

  for (auto v : mesh.vertices()) {
    std::vector<Halfedge_index> incoming;
    std::size_t cut_edges = 0;
    for (Halfedge_index h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      incoming.push_back(h);
      if (cut(h)) ++cut_edges;
    }
    if (cut_edges == 0) {
      Angle_target t;
      t.vertex = std::size_t(v);
      t.first_halfedge = std::size_t(incoming.front());
      for (Halfedge_index h : incoming) {
        t.input_angle += field.corner_angle[std::size_t(h)];
        t.raw_angle += field.corner_angle[std::size_t(h)] - field.rotation_across(mesh, h);
        signature.target_of_corner[std::size_t(h)] = int(signature.targets.size());
      }
      signature.targets.push_back(t);
      continue;
    }
    for (Halfedge_index h : incoming) {
      if (!cut(h) || mesh.is_border(h)) continue;
      Angle_target t;
      t.vertex = std::size_t(v);
      t.first_halfedge = std::size_t(h);
      t.is_sector = true;
      t.is_dangling_end = cut_edges == 1;
      internal::for_each_sector_corner(mesh, cut, h, [&](Halfedge_index g) {
        t.input_angle += field.corner_angle[std::size_t(g)];
        t.raw_angle += field.corner_angle[std::size_t(g)];
        // entered across edge(g), counter-clockwise from face(g) to the previous corner's face
        if (g != h) t.raw_angle -= field.rotation_across(mesh, g);
        signature.target_of_corner[std::size_t(g)] = int(signature.targets.size());
      });
      signature.targets.push_back(t);
    }
  }
  for (Angle_target& t : signature.targets) {
    t.quarter_turns = t.field_quarter_turns = int(std::lround(t.raw_angle / quarter));
    signature.max_rounding_error = (std::max)(signature.max_rounding_error, std::abs(t.raw_angle - t.quarter_turns * quarter));
  }

  // Guards: a target below its minimum takes quarter turns from a neighbour across a non-cut edge.
  // Changing the period jump of edge e by ±1 moves π/2 between the targets at its two ends.
  auto surplus = [&](const Angle_target& t) { return t.quarter_turns - Holonomy_signature::minimum_quarter_turns(t); };
  int corrections = 0;
  for (const Angle_target& t : signature.targets) signature.below_minimum += surplus(t) < 0;
  for (std::size_t i = 0; i < signature.targets.size(); ++i) {
    while (surplus(signature.targets[i]) < 0 && corrections < max_corrections) {
      // Candidate edges: the non-cut edges at the target's corners; h_v has the target's vertex as target.
      Halfedge_index best;
      int best_surplus = 0;
      for (Halfedge_index h : CGAL::halfedges_around_target(typename Mesh::Vertex_index(signature.targets[i].vertex), mesh)) {
        if (cut(h) || signature.target_of_corner[std::size_t(h)] != int(i)) continue;
        // The corner at source(h) in face(opp h) belongs to the target at the other end of edge(h).
        const int neighbour = signature.target_of_corner[std::size_t(mesh.opposite(h))];
        if (neighbour < 0 || neighbour == int(i)) continue;
        const int s = surplus(signature.targets[neighbour]);
        if (s > best_surplus) {
          best_surplus = s;
          best = h;
        }
      }
      if (best != Halfedge_index()) {
        move_quarter_turn(mesh, field, signature, best);
        ++corrections;
        continue;
      }
      // No neighbour can spare one: the nearest target that can (breadth first over the non-cut
      // edges between the targets' corners) gives a quarter turn along the path, each target on the
      // way taking one and passing one on, so only the two ends change (appendix C's correction
      // along a path)
      std::vector<std::pair<int, Halfedge_index>> parent(signature.targets.size(), {-1, Halfedge_index()});
      std::vector<int> queue{int(i)};
      parent[i].first = int(i);
      int found = -1;
      for (std::size_t head = 0; head < queue.size() && found < 0; ++head) {
        const int j = queue[head];
        for (Halfedge_index h : CGAL::halfedges_around_target(typename Mesh::Vertex_index(signature.targets[j].vertex), mesh)) {
          if (cut(h) || signature.target_of_corner[std::size_t(h)] != j) continue;
          const int k = signature.target_of_corner[std::size_t(mesh.opposite(h))];
          if (k < 0 || parent[k].first >= 0) continue;
          parent[k] = {j, h};
          if (surplus(signature.targets[k]) > 0) {
            found = k;
            break;
          }
          queue.push_back(k);
        }
      }
      if (found < 0) break;
      std::size_t edges = 0;
      for (int k = found; k != int(i); k = parent[k].first, ++edges) {
        move_quarter_turn(mesh, field, signature, parent[k].second);
        ++corrections;
      }
      ++signature.path_corrections;
      signature.corrections.push_back("moved pi/2 from vertex " + std::to_string(signature.targets[found].vertex) + " to vertex " +
                                      std::to_string(signature.targets[i].vertex) + " along a path of " + std::to_string(edges) +
                                      " edges (the moves above)");
    }
  }
  for (const Angle_target& t : signature.targets)
    if (surplus(t) < 0) ++signature.unresolved;
  return signature;
}

/// \ingroup PkgPennerParameterizationField
/// Gauss–Bonnet on the regions bounded by features (the components of the feature-cut mesh).
struct Gauss_bonnet_check
{
  std::size_t components = 0;
  /// components whose targets do not add up to 2π χ
  std::size_t violations = 0;
  /// largest |Σ curvature − 2π χ| over the components, in quarter turns
  long max_error_quarter_turns = 0;
};

/// \ingroup PkgPennerParameterizationField
/// checks Gauss–Bonnet for the targets of every component of the feature-cut mesh:
/// Σ (2π − Θ̂) over interior vertices + Σ (π − Θ̂) over sectors = 2π χ, where each sector is one
/// boundary vertex of the cut mesh and each feature edge two boundary edges. Exact, in quarter turns.
template <class Point, class EdgeIsFeatureMap>
Gauss_bonnet_check check_gauss_bonnet(const CGAL::Surface_mesh<Point>& mesh, EdgeIsFeatureMap is_feature,
                                      const Holonomy_signature& signature)
{
  // Union of the targets through their faces: a face's three corners lie in one cut component.
  std::vector<int> parent(signature.targets.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = int(i);
  auto find = [&parent](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (auto f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    const int a = find(signature.target_of_corner[std::size_t(h)]);
    for (auto g : {mesh.next(h), mesh.prev(h)}) parent[find(signature.target_of_corner[std::size_t(g)])] = a;
  }
  // Per component, 2χ = 2V − 2E + 2F in half edges: a non-cut edge is shared by two faces (½ each),
  // a cut edge belongs to one face on this side (1).
  std::vector<long> twice_euler(signature.targets.size(), 0), curvature(signature.targets.size(), 0);
  for (std::size_t i = 0; i < signature.targets.size(); ++i) {
    const Angle_target& t = signature.targets[i];
    twice_euler[find(int(i))] += 2;
    curvature[find(int(i))] += (t.is_sector ? 2 : 4) - t.quarter_turns;
  }
  for (auto f : mesh.faces()) {
    const int c = find(signature.target_of_corner[std::size_t(mesh.halfedge(f))]);
    twice_euler[c] += 2;
    for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
      twice_euler[c] -= internal::is_cut_edge(mesh, is_feature, mesh.edge(h)) ? 2 : 1;
  }
  Gauss_bonnet_check check;
  for (std::size_t i = 0; i < signature.targets.size(); ++i) {
    if (find(int(i)) != int(i)) continue;
    ++check.components;
    const long error = std::abs(curvature[i] - 2 * twice_euler[i]);
    if (error != 0) ++check.violations;
    check.max_error_quarter_turns = (std::max)(check.max_error_quarter_turns, error);
  }
  return check;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_FIELD_COMPUTE_HOLONOMY_SIGNATURE_H
