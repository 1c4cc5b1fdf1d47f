// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTRINSIC_HOMOLOGY_BASIS_H
#define CGAL_PENNER_PARAMETERIZATION_INTRINSIC_HOMOLOGY_BASIS_H

#include <CGAL/Penner_parameterization/intrinsic/Dual_loop_set.h>
#include <CGAL/Penner_parameterization/intrinsic/internal/Halfedge_connectivity.h>
#include <CGAL/Penner_parameterization/intrinsic/internal/dual_spanning_forest.h>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

// The loops of the holonomy constraints (paper eqs. 2, 11, 12): a homology basis of a closed
// triangulation, and for a symmetric double cover the basis of the original sheet plus the loops that
// join the boundary loops of the cut mesh across the symmetry line. All are built once on the initial
// connectivity and then follow the flips in a `Dual_loop_set`.

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationIntrinsic
/// is a system of dual loops from a tree-cotree decomposition. Each loop is given by its entry
/// halfedges (see `Dual_loop_set`). Loop `i` enters `face(handle_halfedges[i])` through
/// `handle_halfedges[i]`, crosses that *handle* edge exactly once and crosses no other handle edge:
/// all its other crossings are dual-tree edges.
struct Homology_basis
{
  std::vector<std::vector<int>> loops;
  std::vector<int> handle_halfedges;
};

/// \ingroup PkgPennerParameterizationIntrinsic
/// tells whether `edge(h)` lies on the symmetry line of a double cover with reflection `reflection`.
inline bool is_symmetry_line_halfedge(const std::vector<int>& reflection, int h)
{
  return internal::Halfedge_connectivity::opposite(h) == reflection[static_cast<std::size_t>(h)];
}

/// \ingroup PkgPennerParameterizationIntrinsic
/// returns the dual edge lengths of a metric, for the `dual_edge_weights` of the basis constructions:
/// per edge `e`, the distance between the circumcentres of its two triangles,
/// `|(cot alpha + cot beta) / 2| * l_e`, with `alpha`, `beta` the corner angles opposite `e` and `l_e`
/// its length. `edge_lengths` has one entry per edge and `corner_angles` one per halfedge (the angle
/// opposite `h`). A cotangent of a degenerate corner is clamped to +-1e10, as in the reference.
inline std::vector<double> dual_edge_lengths(const internal::Halfedge_connectivity& c,
                                             const std::vector<double>& edge_lengths,
                                             const std::vector<double>& corner_angles)
{
  auto cotangent = [](double angle) {
    const double s = std::sin(angle);
    if (std::abs(s) * 1e10 <= std::abs(std::cos(angle))) return std::cos(angle) >= 0. ? 1e10 : -1e10;
    return std::cos(angle) / s;
  };
  std::vector<double> lengths(static_cast<std::size_t>(c.number_of_edges()));
  for (int e = 0; e < c.number_of_edges(); ++e) {
    const double cot_sum = cotangent(corner_angles[static_cast<std::size_t>(2 * e)]) +
                           cotangent(corner_angles[static_cast<std::size_t>(2 * e + 1)]);
    lengths[static_cast<std::size_t>(e)] = std::abs(0.5 * cot_sum * edge_lengths[static_cast<std::size_t>(e)]);
  }
  return lengths;
}

namespace internal {

inline void check_double_cover_arguments(const Halfedge_connectivity& c, const std::vector<int>& reflection,
                                         const std::vector<int>& face_sheet)
{
  if (reflection.size() != static_cast<std::size_t>(c.number_of_halfedges()))
    throw std::invalid_argument("double cover: the reflection needs one entry per halfedge");
  if (face_sheet.size() != static_cast<std::size_t>(c.number_of_faces()))
    throw std::invalid_argument("double cover: the sheet flags need one entry per face");
  for (int h = 0; h < c.number_of_halfedges(); ++h) {
    const int r = reflection[static_cast<std::size_t>(h)];
    if (r < 0 || r >= c.number_of_halfedges() || reflection[static_cast<std::size_t>(r)] != h)
      throw std::invalid_argument("double cover: the reflection is not an involution at halfedge " +
                                  std::to_string(h));
  }
}

// Tree-cotree on a region: the dual forest spans the included faces across allowed edges; the cotree
// spans the vertices over the region's edges (priority edges first); handles are the allowed edges
// left over, each giving one loop.
inline Homology_basis tree_cotree_basis(const Halfedge_connectivity& c, const std::vector<char>& face_included,
                                        const std::vector<char>& dual_allowed, const std::vector<char>& edge_in_region,
                                        const std::vector<char>& edge_first, const std::vector<double>& weights)
{
  if (!weights.empty() && weights.size() != static_cast<std::size_t>(c.number_of_edges()))
    throw std::invalid_argument("homology basis: the dual edge weights need one entry per edge");
  const auto components = dual_components(c, face_included, dual_allowed);
  std::vector<int> roots(static_cast<std::size_t>(components.second), -1);
  for (int f = c.number_of_faces() - 1; f >= 0; --f)
    if (components.first[f] >= 0) roots[static_cast<std::size_t>(components.first[f])] = f;
  const Dual_spanning_forest forest =
    build_dual_forest(c, face_included, dual_allowed, weights, components.first, roots);
  const std::vector<char> cotree = build_primal_cotree(c, forest, edge_in_region, edge_first, weights);

  Homology_basis basis;
  for (int e = 0; e < c.number_of_edges(); ++e) {
    if (!dual_allowed[e] || forest.is_tree_edge[e] || cotree[e]) continue;
    const int h = Halfedge_connectivity::halfedge(e, 0);
    if (!face_included[c.face(h)] || !face_included[c.face(Halfedge_connectivity::opposite(h))]) continue;
    basis.handle_halfedges.push_back(h);
    basis.loops.push_back(tree_loop_through(c, forest, h));
  }
  return basis;
}

} // namespace internal

/// \ingroup PkgPennerParameterizationIntrinsic
/// computes a homology basis of the closed surface `c`: 2g dual loops per connected component of genus
/// g, by tree-cotree. The dual tree is a shortest-path tree (Dijkstra) rooted at the smallest face of
/// each component, for the per-edge dual lengths `dual_edge_weights` (unit lengths when empty, i.e. a
/// BFS tree; the circumcentre distance of the reference is a good choice with a metric). The primal
/// cotree is a maximum spanning tree for the lengths of the loops the edges would close, which makes
/// the basis the greedy shortest one of Erickson and Whittlesey for that root.
///
/// Why these loops are a basis: the handle edges are the 2g edges in neither tree; the cycle that the
/// cotree closes through handle `j` meets loop `i` exactly when `i == j` (loop `i` crosses only tree
/// edges and handle `i`), so the Z2 intersection matrix of the loops with these cycles is the identity.
///
/// \param c a closed triangulation, possibly with several components
/// \param dual_edge_weights empty, or one non-negative length per edge
/// \return the loops as entry halfedges with their handle halfedges, in increasing handle edge order
/// \throws std::invalid_argument if `dual_edge_weights` has the wrong size or a negative entry
inline Homology_basis compute_homology_basis(const internal::Halfedge_connectivity& c,
                                             const std::vector<double>& dual_edge_weights = {})
{
  const std::vector<char> all_faces(static_cast<std::size_t>(c.number_of_faces()), 1);
  const std::vector<char> all_edges(static_cast<std::size_t>(c.number_of_edges()), 1);
  return internal::tree_cotree_basis(c, all_faces, all_edges, all_edges, std::vector<char>(), dual_edge_weights);
}

/// \ingroup PkgPennerParameterizationIntrinsic
/// computes a homology basis of the original sheet of a symmetric double cover: 2g dual loops per
/// connected component of the cut mesh of genus g (not the 4g of the double; the mirrored loops follow
/// by symmetry), none of them crossing the symmetry line. Together with their mirror images and the
/// feature-component loops they are independent in the homology of the double; the remaining classes
/// (loops parallel to the boundary) are fixed by the symmetry-line vertex angles and must not be added,
/// or the constraint system becomes singular.
///
/// `reflection` is the reflection map R on halfedges, `face_sheet` the sheet per face (0 for the
/// original, 1 for the mirrored copy), both as at the construction of the double cover: an edge is on
/// the symmetry line when `opposite(h) == R(h)`. The dual tree spans the sheet-0 faces without crossing
/// the symmetry line; the cotree takes the symmetry-line edges first, so that it contains all of every
/// boundary loop but one edge, which absorbs the boundary cycles and leaves exactly 2g handles.
///
/// \param c the double cover, in its initial connectivity (before any flip)
/// \param reflection R, one entry per halfedge, an involution
/// \param face_sheet 0 or 1 per face
/// \param dual_edge_weights as in `compute_homology_basis()`
/// \throws std::invalid_argument if the arguments have the wrong sizes or R is not an involution
inline Homology_basis compute_sheet_homology_basis(const internal::Halfedge_connectivity& c,
                                                   const std::vector<int>& reflection,
                                                   const std::vector<int>& face_sheet,
                                                   const std::vector<double>& dual_edge_weights = {})
{
  internal::check_double_cover_arguments(c, reflection, face_sheet);
  const int ne = c.number_of_edges();
  std::vector<char> included(static_cast<std::size_t>(c.number_of_faces()), 0);
  for (int f = 0; f < c.number_of_faces(); ++f) included[f] = (face_sheet[f] == 0);
  std::vector<char> dual_allowed(static_cast<std::size_t>(ne), 0), region(static_cast<std::size_t>(ne), 0),
    first(static_cast<std::size_t>(ne), 0);
  for (int e = 0; e < ne; ++e) {
    const int h = internal::Halfedge_connectivity::halfedge(e, 0);
    const bool in0 = included[c.face(h)], in1 = included[c.face(internal::Halfedge_connectivity::opposite(h))];
    const bool sigma = is_symmetry_line_halfedge(reflection, h);
    dual_allowed[e] = in0 && in1 && !sigma;
    region[e] = in0 || in1;
    first[e] = sigma && region[e];
  }
  return internal::tree_cotree_basis(c, included, dual_allowed, region, first, dual_edge_weights);
}

/// \ingroup PkgPennerParameterizationIntrinsic
/// holds the loops of the double cover that join boundary loops of the cut mesh (the feature-component
/// constraints, paper eq. 12), with the boundary structure they were built from.
struct Feature_component_loops
{
  enum class Status
  {
    success,
    no_admissible_handle  // a boundary loop that needs a handle has only avoided edges
  };

  Status status = Status::success;
  /// when `status` is `no_admissible_handle`: the index of that boundary loop, else -1
  int failed_boundary_loop = -1;
  /// per boundary loop of sheet 0: its symmetry-line halfedges on the sheet-0 side, in order along the
  /// boundary (each loop starts at its smallest halfedge; loops are ordered by that halfedge)
  std::vector<std::vector<int>> boundary_loops;
  /// per boundary loop: the component (of the sheet-0 dual graph) it bounds
  std::vector<int> boundary_loop_component;
  /// per boundary loop: the chosen handle halfedge (sheet-0 side), -1 if none was needed or found
  std::vector<int> handle_halfedges;
  /// per component: its root boundary loop (the last one), -1 for a component with no boundary
  std::vector<int> root_boundary_loops;
  /// the loops, as entry halfedges (see `Dual_loop_set`)
  std::vector<std::vector<int>> loops;
  /// per loop: the non-root boundary loop it starts from
  std::vector<int> loop_boundary_loops;
};

/// \ingroup PkgPennerParameterizationIntrinsic
/// returns a short description of `status`.
inline const char* to_string(Feature_component_loops::Status status)
{
  switch (status) {
  case Feature_component_loops::Status::success:
    return "success";
  case Feature_component_loops::Status::no_admissible_handle:
    return "a boundary loop has no admissible (non-avoided) edge for its loop handle";
  }
  return "unknown status";
}

/// \ingroup PkgPennerParameterizationIntrinsic
/// computes the feature-component loops of a symmetric double cover (arguments as in
/// `compute_sheet_homology_basis`): for every connected component of sheet 0 with `N` boundary loops,
/// `N - 1` loops. The last boundary loop of the component is the root. The loop of another boundary
/// loop `B` enters sheet 0 across the handle edge of `B`, follows the sheet-0 shortest-path dual tree
/// (rooted at the face of the root's handle) up to the root face, crosses the symmetry line at the root
/// handle, and comes back through the mirrored faces in reverse order. It crosses the symmetry line
/// exactly twice, at the two handle edges, and R maps its face sequence to itself reversed.
///
/// The handle of a boundary loop is its first edge along the loop that is not avoided; an edge is
/// avoided when `avoided_halfedges` (empty, or one flag per halfedge) flags either of its halfedges.
/// Pass the relaxed feature halfedges so that the loops end on hard features. If a boundary loop that
/// needs a handle (one in a component with at least two boundary loops) has no admissible edge, the
/// result has status `no_admissible_handle`, names the loop and holds no loops.
///
/// \param c the double cover, in its initial connectivity (before any flip)
/// \param reflection R, one entry per halfedge, an involution
/// \param face_sheet 0 or 1 per face
/// \param avoided_halfedges empty, or one flag per halfedge
/// \param dual_edge_weights empty, or one non-negative length per edge (see `compute_homology_basis`)
/// \throws std::invalid_argument on arguments of the wrong size, a reflection that is not an
///         involution, or a symmetry line that does not form closed boundary loops
inline Feature_component_loops compute_feature_component_loops(const internal::Halfedge_connectivity& c,
                                                               const std::vector<int>& reflection,
                                                               const std::vector<int>& face_sheet,
                                                               const std::vector<bool>& avoided_halfedges = {},
                                                               const std::vector<double>& dual_edge_weights = {})
{
  using C = internal::Halfedge_connectivity;
  internal::check_double_cover_arguments(c, reflection, face_sheet);
  if (!avoided_halfedges.empty() && avoided_halfedges.size() != static_cast<std::size_t>(c.number_of_halfedges()))
    throw std::invalid_argument("compute_feature_component_loops: avoided halfedges need one flag per halfedge");
  if (!dual_edge_weights.empty() && dual_edge_weights.size() != static_cast<std::size_t>(c.number_of_edges()))
    throw std::invalid_argument("compute_feature_component_loops: the dual edge weights need one entry per edge");
  const int nh = c.number_of_halfedges(), ne = c.number_of_edges(), nf = c.number_of_faces();

  std::vector<char> included(static_cast<std::size_t>(nf), 0);
  for (int f = 0; f < nf; ++f) included[f] = (face_sheet[f] == 0);
  auto is_boundary = [&](int h) { return is_symmetry_line_halfedge(reflection, h) && included[c.face(h)]; };
  std::vector<char> dual_allowed(static_cast<std::size_t>(ne), 0);
  for (int e = 0; e < ne; ++e) {
    const int h = C::halfedge(e, 0);
    dual_allowed[e] = included[c.face(h)] && included[c.face(C::opposite(h))] && !is_symmetry_line_halfedge(reflection, h);
  }
  const auto components = internal::dual_components(c, included, dual_allowed);

  Feature_component_loops result;
  // Boundary loops of sheet 0: from a boundary halfedge, the next one starts at its target; turn
  // clockwise around that vertex inside sheet 0 until the boundary is met again.
  std::vector<char> visited(static_cast<std::size_t>(nh), 0);
  for (int s = 0; s < nh; ++s) {
    if (visited[s] || !is_boundary(s)) continue;
    std::vector<int> loop;
    int t = s;
    do {
      visited[t] = 1;
      loop.push_back(t);
      int h = c.next(t);
      int guard = 0;
      while (!is_boundary(h)) {
        h = c.next(C::opposite(h));
        if (++guard > nh) throw std::invalid_argument("compute_feature_component_loops: broken boundary at vertex " +
                                                      std::to_string(c.target(t)));
      }
      t = h;
      if (loop.size() > static_cast<std::size_t>(nh))
        throw std::invalid_argument("compute_feature_component_loops: boundary loop does not close");
    } while (t != s);
    result.boundary_loops.push_back(loop);
    result.boundary_loop_component.push_back(components.first[c.face(s)]);
  }

  const int nb = static_cast<int>(result.boundary_loops.size());
  std::vector<int> loops_per_component(static_cast<std::size_t>(components.second), 0);
  result.root_boundary_loops.assign(static_cast<std::size_t>(components.second), -1);
  for (int b = 0; b < nb; ++b) {
    const int k = result.boundary_loop_component[b];
    ++loops_per_component[k];
    result.root_boundary_loops[k] = b;
  }

  // Handles, only for components that get loops.
  result.handle_halfedges.assign(static_cast<std::size_t>(nb), -1);
  for (int b = 0; b < nb; ++b) {
    if (loops_per_component[result.boundary_loop_component[b]] < 2) continue;
    for (int h : result.boundary_loops[b]) {
      const bool avoided = !avoided_halfedges.empty() && (avoided_halfedges[h] || avoided_halfedges[C::opposite(h)]);
      if (!avoided) {
        result.handle_halfedges[b] = h;
        break;
      }
    }
    if (result.handle_halfedges[b] < 0) {
      result.status = Feature_component_loops::Status::no_admissible_handle;
      result.failed_boundary_loop = b;
      return result;
    }
  }

  // One dual tree per component, rooted at the root handle's face where there is one.
  std::vector<int> roots(static_cast<std::size_t>(components.second), -1);
  for (int f = nf - 1; f >= 0; --f)
    if (components.first[f] >= 0) roots[components.first[f]] = f;
  for (int k = 0; k < components.second; ++k)
    if (loops_per_component[k] >= 2) roots[k] = c.face(result.handle_halfedges[result.root_boundary_loops[k]]);
  const internal::Dual_spanning_forest forest =
    internal::build_dual_forest(c, included, dual_allowed, dual_edge_weights, components.first, roots);

  for (int b = 0; b < nb; ++b) {
    const int k = result.boundary_loop_component[b];
    if (loops_per_component[k] < 2 || result.root_boundary_loops[k] == b) continue;
    const int start = result.handle_halfedges[b];
    const int root_handle = result.handle_halfedges[result.root_boundary_loops[k]];
    // sheet 0: across the handle of b, then up the tree to the root face
    std::vector<int> entries{start};
    internal::append_path_up(c, forest, c.face(start), roots[k], entries);
    const std::size_t up_end = entries.size();
    // across the symmetry line at the root handle, into the mirror of the root face
    entries.push_back(C::opposite(root_handle));
    // the mirror of the reversed path: crossing entries[i] backwards is entering through its
    // opposite, and R commutes with opposite
    for (std::size_t i = up_end; i-- > 1;)
      entries.push_back(reflection[static_cast<std::size_t>(C::opposite(entries[i]))]);
    result.loops.push_back(entries);
    result.loop_boundary_loops.push_back(b);
  }
  return result;
}

/// \ingroup PkgPennerParameterizationIntrinsic
/// adds every loop of `loops` (entry-halfedge sequences) to `set` and returns the index of the first.
inline int add_loops(Dual_loop_set& set, const internal::Halfedge_connectivity& c,
                     const std::vector<std::vector<int>>& loops)
{
  const int first = set.number_of_loops();
  for (const std::vector<int>& loop : loops) set.add_loop(c, loop);
  return first;
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTRINSIC_HOMOLOGY_BASIS_H
