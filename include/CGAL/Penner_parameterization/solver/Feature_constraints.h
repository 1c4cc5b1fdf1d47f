// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_SOLVER_FEATURE_CONSTRAINTS_H
#define CGAL_PENNER_PARAMETERIZATION_SOLVER_FEATURE_CONSTRAINTS_H

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationSolver
/// The kind of a row of the constraint system, for the solver's and the report's messages.
enum class Constraint_kind
{
  vertex,          ///< angle sum at an interior vertex (eq. 1, 11)
  sector,          ///< angle sum of a feature sector: a symmetry-line vertex, twice the sector angle (eq. 11)
  homology_loop,   ///< holonomy of a homology loop of the sheet (eq. 2, 12)
  component_loop,  ///< holonomy of a loop joining two boundary loops across Sigma, 2 kappa^fc (eq. 12)
  length,          ///< 2 ln l_e - 2 ln l_e' of the two sides of a feature edge (eq. 16)
  joined_sectors,  ///< sum of the sectors of one input vertex joined across soft edges (section 7.1)
  relaxed_edge     ///< boundary-to-boundary row of a soft edge, as a sum of sector rows (section 7.1)
};

/// \ingroup PkgPennerParameterizationSolver
/// returns the name of `kind` as the report writes it.
inline const char* to_string(Constraint_kind kind)
{
  switch (kind) {
  case Constraint_kind::vertex: return "vertex";
  case Constraint_kind::sector: return "sector";
  case Constraint_kind::homology_loop: return "homology_loop";
  case Constraint_kind::component_loop: return "component_loop";
  case Constraint_kind::length: return "length";
  case Constraint_kind::joined_sectors: return "joined_sectors";
  case Constraint_kind::relaxed_edge: return "relaxed_edge";
  }
  return "unknown";
}

/// \ingroup PkgPennerParameterizationSolver
/// One row of a `Metric_constraint_system`: its kind, its target and the element it comes from.
struct Constraint_row
{
  Constraint_kind kind = Constraint_kind::vertex;
  double target = 0.;
  /// the triangulation vertex (vertex, sector), the loop index (loops), the index in
  /// `Feature_constraints::length_pairs` (length), `joined_groups` (joined_sectors) or
  /// `relaxed_edges` (relaxed_edge)
  int element = -1;
};

/// \ingroup PkgPennerParameterizationSolver
/// the two sides of one feature edge on the symmetry line of the double cover of the feature-cut
/// mesh: the Sigma halfedges of the *initial* connectivity, each with its sheet-one face on the left,
/// so that the path of each runs from its source to its target.
struct Feature_length_pair
{
  int first_halfedge = -1;
  int second_halfedge = -1;
  std::size_t input_edge = 0; ///< the feature edge of the (refined) input mesh
  bool hard = true;           ///< a hard edge of the forest, or a soft (relaxed) one
};

/// \ingroup PkgPennerParameterizationSolver
/// the sectors of one input vertex joined across its soft feature edges (paper section 7.1): one group
/// of consecutive sectors, counter-clockwise, from a hard (or mesh-boundary) edge to the next.
struct Joined_sector_group
{
  std::size_t input_vertex = 0;
  std::vector<int> vertices; ///< symmetry-line vertices of the triangulation, counter-clockwise
};

/// \ingroup PkgPennerParameterizationSolver
/// the boundary-to-boundary row of one soft edge i -> j (paper section 7.1, Figure 7): the sectors of
/// the group at i from its start to the edge plus the sectors of the group at j from the edge to its
/// end, all on one side of the edge; the row is the sum of their angle sums.
struct Relaxed_feature_edge
{
  std::size_t input_edge = 0;
  std::vector<int> vertices;  ///< symmetry-line vertices whose angle sums the row adds
  int tail_group = -1;        ///< index in `Feature_constraints::joined_groups` of the group at i
  int head_group = -1;        ///< and at j
  int sides[4] = {-1, -1, -1, -1}; ///< the four sectors at the ends: i on both sides, j on both sides
};

/// \ingroup PkgPennerParameterizationSolver
/// The feature rows of the constraint systems F^a and F^h on the double cover of the feature-cut mesh
/// (paper eqs. 16, 17 and section 7.1), built by `compute_feature_constraints()`.
struct Feature_constraints
{
  /// one per feature edge, hard and soft
  std::vector<Feature_length_pair> length_pairs;
  /// per group of sectors joined by soft edges (only groups of two or more sectors)
  std::vector<Joined_sector_group> joined_groups;
  /// one per soft edge
  std::vector<Relaxed_feature_edge> relaxed_edges;
  /// per vertex of the triangulation: the input vertex it comes from
  std::vector<std::size_t> vertex_source;

  std::size_t number_of_hard_edges() const
  {
    std::size_t n = 0;
    for (const Feature_length_pair& p : length_pairs) n += p.hard ? 1 : 0;
    return n;
  }
  std::size_t number_of_soft_edges() const { return relaxed_edges.size(); }
};

/// \ingroup PkgPennerParameterizationSolver
/// the input element a row comes from, for messages and reports.
struct Constraint_source
{
  enum class Element { input_vertex, input_edge, loop, none };
  Element element = Element::none;
  std::size_t index = 0;
};

/// \ingroup PkgPennerParameterizationSolver
/// returns the input vertex (vertex, sector and joined-sector rows), the input edge (length and
/// relaxed-edge rows) or the loop (loop rows) that `row` comes from.
inline Constraint_source constraint_source(const Constraint_row& row, const Feature_constraints& constraints)
{
  Constraint_source s;
  if (row.element < 0) return s;
  const std::size_t k = static_cast<std::size_t>(row.element);
  switch (row.kind) {
  case Constraint_kind::vertex:
  case Constraint_kind::sector:
    if (k < constraints.vertex_source.size()) s = {Constraint_source::Element::input_vertex, constraints.vertex_source[k]};
    break;
  case Constraint_kind::joined_sectors:
    if (k < constraints.joined_groups.size()) s = {Constraint_source::Element::input_vertex, constraints.joined_groups[k].input_vertex};
    break;
  case Constraint_kind::length:
    if (k < constraints.length_pairs.size()) s = {Constraint_source::Element::input_edge, constraints.length_pairs[k].input_edge};
    break;
  case Constraint_kind::relaxed_edge:
    if (k < constraints.relaxed_edges.size()) s = {Constraint_source::Element::input_edge, constraints.relaxed_edges[k].input_edge};
    break;
  case Constraint_kind::homology_loop:
  case Constraint_kind::component_loop:
    s = {Constraint_source::Element::loop, k};
    break;
  }
  return s;
}

/// \ingroup PkgPennerParameterizationSolver
inline const char* to_string(Constraint_source::Element element)
{
  switch (element) {
  case Constraint_source::Element::input_vertex: return "input_vertex";
  case Constraint_source::Element::input_edge: return "input_edge";
  case Constraint_source::Element::loop: return "loop";
  case Constraint_source::Element::none: return "none";
  }
  return "unknown";
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_SOLVER_FEATURE_CONSTRAINTS_H
