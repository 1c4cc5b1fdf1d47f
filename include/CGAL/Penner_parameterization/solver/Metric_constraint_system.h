// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_SOLVER_METRIC_CONSTRAINT_SYSTEM_H
#define CGAL_PENNER_PARAMETERIZATION_SOLVER_METRIC_CONSTRAINT_SYSTEM_H

#include <CGAL/Penner_parameterization/intrinsic/Dual_loop_set.h>
#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>
#include <CGAL/Penner_parameterization/intrinsic/holonomy.h>
#include <CGAL/Penner_parameterization/intrinsic/symmetry_line_paths.h>
#include <CGAL/Penner_parameterization/solver/Feature_constraints.h>
#include <CGAL/Penner_parameterization/solver/Metric_targets.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationSolver
/// what one evaluation of the constraint system did to the triangulation.
struct Metric_evaluation
{
  bool delaunay_succeeded = false;  ///< the Delaunay flips reached a Delaunay triangulation
  std::size_t flips = 0;            ///< atomic flips from the initial connectivity
  std::size_t broken_triangles = 0; ///< triangles violating the triangle inequality (none when Delaunay)
  double min_angle = 0.;            ///< smallest corner angle of Del(M0, lambda)
  double max_circumradius_ratio = 0.; ///< largest R/r over the Delaunay faces (1e10 for broken ones)
  std::size_t multi_segment_paths = 0; ///< Sigma paths that are strips of several segments (no Sigma edge)
  std::size_t degenerate_paths = 0;    ///< Sigma paths with a segment of length zero (their rows are NaN)
  std::size_t broken_paths = 0;        ///< Sigma paths that could not be traced (their rows are NaN)
};

/// \ingroup PkgPennerParameterizationSolver
/// is the independent constraint system F(lambda) = C alpha(Del(M0, lambda)) - Theta of paper eq. (9)
/// on a `Penner_triangulation`, with its Jacobian J = dF/dlambda0, and with features the length rows of
/// eq. (16): the full system F^a of eq. (17) and the hard system F^h of section 7.1.
///
/// Rows, in this order:
/// - vertex rows. In the full set, one per independent vertex: on a double cover a vertex and its
///   mirror share one row (the row sums the corners of the representative only, whose angle equals its
///   mirror's for symmetric coordinates), a symmetry-line vertex has one row summing both sheets; per
///   connected component of the triangulation one representative is dropped, because Gauss-Bonnet makes
///   the angle sums of a closed surface sum to a constant (an interior one when there is one, else a
///   symmetry-line vertex not joined by a soft edge). In the hard set (features with soft edges), the
///   sectors joined across soft edges have one row for their sum, and every soft edge adds its
///   boundary-to-boundary row (`Relaxed_feature_edge`), both written as sums of vertex angle sums;
/// - one per loop of the targets (homology loops, then component loops);
/// - with features, one length row per feature edge: B = 2 ln l(path of one side) - 2 ln l(path of the
///   other side), whose target is 0 (eq. 16); the paths are traced afresh after every Delaunay.
///
/// F is "value minus target" (eq. 9; the other sign would do as well, this one keeps J = C dalpha/dlambda0
/// with the angle derivatives of `Penner_triangulation` as they are).
///
/// The loops follow the Delaunay flips of every evaluation through the triangulation's flip observer;
/// each evaluation starts again from the initial loops on the initial connectivity, so no state
/// carries over between trial points of a line search. Both row sets are computed from the same
/// evaluation (`values()`), so the solver of Algorithm 1 reads F^a and F^h of one metric at once.
class Metric_constraint_system
{
public:
  using Index = int;
  using Sparse_matrix = Eigen::SparseMatrix<double>;
  using Row_major_matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

  /// the two sets of vertex rows: all feature constraints (F^a) or the hard ones (F^h)
  enum class Row_set { full = 0, hard = 1 };

  /// builds the rows for `targets` on `t`, with the feature rows of `features` when given (then `t` is
  /// the double cover of the feature-cut mesh). Throws `std::invalid_argument` when the targets do not
  /// fit the triangulation (sizes, a loop that is not a closed dual path of the initial connectivity,
  /// a Sigma halfedge that is not one, a component whose only droppable vertex is joined).
  Metric_constraint_system(Penner_triangulation& t, const Metric_targets& targets,
                           const Feature_constraints* features = nullptr)
    : m_t(&t)
  {
    const Index nv = t.number_of_vertices();
    if (targets.vertex_angles.size() != static_cast<std::size_t>(nv))
      throw std::invalid_argument("Metric_constraint_system: one vertex angle per triangulation vertex is needed");
    if (targets.loops.size() != targets.loop_holonomies.size())
      throw std::invalid_argument("Metric_constraint_system: one holonomy target per loop is needed");
    t.reset(t.initial_coordinates());
    const internal::Halfedge_connectivity& c = t.connectivity();
    m_vertex_target = targets.vertex_angles;

    // face components of the initial connectivity, then the component of each vertex
    const Index nf = t.number_of_faces();
    std::vector<Index> component(static_cast<std::size_t>(nf), -1);
    m_number_of_components = 0;
    for (Index f0 = 0; f0 < nf; ++f0) {
      if (component[f0] >= 0) continue;
      std::vector<Index> stack{f0};
      component[f0] = m_number_of_components;
      while (!stack.empty()) {
        const Index f = stack.back();
        stack.pop_back();
        const Index h0 = c.face_halfedge(f);
        Index h = h0;
        do {
          const Index g = c.face(internal::Halfedge_connectivity::opposite(h));
          if (component[g] < 0) { component[g] = m_number_of_components; stack.push_back(g); }
          h = c.next(h);
        } while (h != h0);
      }
      ++m_number_of_components;
    }
    std::vector<Index> vertex_component(static_cast<std::size_t>(nv), -1);
    for (Index h = 0; h < t.number_of_halfedges(); ++h) vertex_component[c.target(h)] = component[c.face(h)];

    // sectors joined across soft edges (hard set only)
    std::vector<Index> group_of(static_cast<std::size_t>(nv), -1);
    if (features) {
      for (std::size_t g = 0; g < features->joined_groups.size(); ++g)
        for (int v : features->joined_groups[g].vertices) {
          if (v < 0 || v >= nv || !t.is_symmetry_line_vertex(v))
            throw std::invalid_argument("Metric_constraint_system: a joined sector is not a symmetry-line vertex");
          group_of[v] = static_cast<Index>(g);
        }
    }

    // representatives: a vertex whose mirror is not smaller (sheet-one vertices come first)
    auto is_representative = [&](Index v) { return t.vertex_reflection(v) >= v; };
    std::vector<Index> dropped(static_cast<std::size_t>(m_number_of_components), -1);
    for (Index v = 0; v < nv; ++v)
      if (is_representative(v) && !t.is_symmetry_line_vertex(v) && dropped[vertex_component[v]] < 0)
        dropped[vertex_component[v]] = v;
    for (Index v = 0; v < nv; ++v)
      if (is_representative(v) && group_of[v] < 0 && dropped[vertex_component[v]] < 0) dropped[vertex_component[v]] = v;
    for (Index v = 0; v < nv; ++v)
      if (is_representative(v) && vertex_component[v] >= 0 && dropped[vertex_component[v]] < 0)
        throw std::invalid_argument("Metric_constraint_system: component " + std::to_string(vertex_component[v]) +
                                    " has no vertex whose row can be dropped (every sector is joined by a soft edge)");
    m_dropped_vertices.clear();
    for (Index v : dropped)
      if (v >= 0) m_dropped_vertices.push_back(v);

    // the full vertex rows
    m_vertex_rows.assign(static_cast<std::size_t>(nv), -1);
    Vertex_row_set& full = m_sets[0];
    for (Index v = 0; v < nv; ++v) {
      if (!is_representative(v) || dropped[vertex_component[v]] == v) continue;
      m_vertex_rows[v] = static_cast<Index>(full.rows.size());
      full.add_row({v}, t.is_symmetry_line_vertex(v) ? Constraint_kind::sector : Constraint_kind::vertex,
                   targets.vertex_angles[v], v);
    }
    // the hard vertex rows: single vertices not joined, then the joined groups, then the soft edges
    Vertex_row_set& hard = m_sets[1];
    for (Index v = 0; v < nv; ++v) {
      if (!is_representative(v) || dropped[vertex_component[v]] == v || group_of[v] >= 0) continue;
      hard.add_row({v}, t.is_symmetry_line_vertex(v) ? Constraint_kind::sector : Constraint_kind::vertex,
                   targets.vertex_angles[v], v);
    }
    if (features) {
      for (std::size_t g = 0; g < features->joined_groups.size(); ++g)
        hard.add_row(features->joined_groups[g].vertices, Constraint_kind::joined_sectors,
                     sum_of_targets(features->joined_groups[g].vertices), static_cast<int>(g));
      for (std::size_t e = 0; e < features->relaxed_edges.size(); ++e) {
        const std::vector<int>& vertices = features->relaxed_edges[e].vertices;
        for (int v : vertices)
          if (v < 0 || v >= nv || !t.is_symmetry_line_vertex(v))
            throw std::invalid_argument("Metric_constraint_system: a relaxed-edge row sums a vertex off Sigma");
        hard.add_row(vertices, Constraint_kind::relaxed_edge, sum_of_targets(vertices), static_cast<int>(e));
      }
    }

    // loops and length rows, shared by both sets
    m_loop_entries = targets.loops;
    const std::size_t first_component_loop = targets.loops.size() - (std::min)(targets.component_loops, targets.loops.size());
    for (std::size_t l = 0; l < targets.loops.size(); ++l)
      m_shared_rows.push_back({l >= first_component_loop ? Constraint_kind::component_loop : Constraint_kind::homology_loop,
                               targets.loop_holonomies[l], static_cast<int>(l)});
    if (features) {
      for (std::size_t p = 0; p < features->length_pairs.size(); ++p) {
        const Feature_length_pair& pair = features->length_pairs[p];
        for (int h : {pair.first_halfedge, pair.second_halfedge})
          if (h < 0 || h >= t.number_of_halfedges() || !t.is_symmetry_line_edge(h / 2) ||
              t.halfedge_type(h) != first_sheet)
            throw std::invalid_argument("Metric_constraint_system: a length pair halfedge is not a first-sheet Sigma halfedge");
        m_path_ends.push_back({c.source(pair.first_halfedge), c.target(pair.first_halfedge)});
        m_path_ends.push_back({c.source(pair.second_halfedge), c.target(pair.second_halfedge)});
        m_shared_rows.push_back({Constraint_kind::length, 0., static_cast<int>(p)});
      }
    }
    use_rows(Row_set::full);
    // validates the loops once, on the initial connectivity
    reset_loops();
  }

  /// selects the vertex rows that `number_of_rows()`, `targets()`, `evaluate()` and
  /// `assemble_jacobian()` use. Without soft edges both sets are the same.
  void use_rows(Row_set set)
  {
    m_active = set;
    const Vertex_row_set& s = m_sets[static_cast<int>(set)];
    m_rows = s.rows;
    m_rows.insert(m_rows.end(), m_shared_rows.begin(), m_shared_rows.end());
    m_target.resize(static_cast<Eigen::Index>(m_rows.size()));
    for (std::size_t r = 0; r < m_rows.size(); ++r) m_target[static_cast<Eigen::Index>(r)] = m_rows[r].target;
  }
  Row_set active_rows() const { return m_active; }

  Index number_of_rows() const { return static_cast<Index>(m_rows.size()); }
  /// vertex rows of the active set (single vertices, joined sectors and relaxed edges)
  Index number_of_vertex_rows() const { return static_cast<Index>(m_sets[static_cast<int>(m_active)].rows.size()); }
  Index number_of_loop_rows() const { return static_cast<Index>(m_loop_entries.size()); }
  Index number_of_length_rows() const { return static_cast<Index>(m_path_ends.size() / 2); }
  /// number of rows of a set
  Index number_of_rows(Row_set set) const
  {
    return static_cast<Index>(m_sets[static_cast<int>(set)].rows.size() + m_shared_rows.size());
  }
  Index number_of_columns() const { return m_t->number_of_coordinates(); }
  Index number_of_components() const { return m_number_of_components; }
  /// the vertices whose rows Gauss-Bonnet made redundant, one per component that has representatives
  const std::vector<Index>& dropped_vertices() const { return m_dropped_vertices; }
  /// per vertex: its row in the full set, or -1 (dropped, or the mirror of a representative)
  const std::vector<Index>& vertex_rows() const { return m_vertex_rows; }
  /// the rows of the active set: kind, target, element
  const std::vector<Constraint_row>& rows() const { return m_rows; }
  /// the rows of a set
  std::vector<Constraint_row> rows(Row_set set) const
  {
    std::vector<Constraint_row> r = m_sets[static_cast<int>(set)].rows;
    r.insert(r.end(), m_shared_rows.begin(), m_shared_rows.end());
    return r;
  }
  /// the triangulation vertices whose angle sums vertex row `r` of `set` adds
  std::vector<Index> row_vertices(Row_set set, Index r) const
  {
    const Vertex_row_set& s = m_sets[static_cast<int>(set)];
    return std::vector<Index>(s.vertices.begin() + s.start[r], s.vertices.begin() + s.start[r + 1]);
  }
  /// the row targets Theta of the active set (vertex rows, loops, then 0 for the length rows)
  const Eigen::VectorXd& targets() const { return m_target; }
  /// the loops as they follow the flips of the last evaluation
  const Dual_loop_set& loops() const { return m_loops; }
  /// the Sigma paths of the last evaluation, two per length row (first side, second side)
  const std::vector<Symmetry_line_path>& paths() const { return m_paths; }
  Penner_triangulation& triangulation() const { return *m_t; }

  /// makes `Del(M0, lambda)` in the triangulation and computes F there; with `jacobian`, also J.
  /// `track_jacobian` without `jacobian` keeps the flip Jacobian so that `assemble_jacobian()` can be
  /// called later for the same point (a line search evaluates trial points this way and assembles J
  /// only for the accepted one). A length row whose path is degenerate or broken is NaN.
  Metric_evaluation evaluate(const Eigen::VectorXd& lambda, Eigen::VectorXd& F, Sparse_matrix* jacobian = nullptr,
                             bool track_jacobian = false)
  {
    Penner_triangulation& t = *m_t;
    const bool track = track_jacobian || jacobian != nullptr;
    t.reset(lambda, track);
    reset_loops();
    t.set_flip_observer([this](Index h, bool clockwise) { m_loops.update_before_flip(m_t->connectivity(), h, clockwise); });
    Delaunay_options options;
    options.need_jacobian = track;
    const Delaunay_result delaunay = t.make_delaunay(options);
    t.set_flip_observer(nullptr);

    Metric_evaluation result;
    result.delaunay_succeeded = delaunay.success;
    result.flips = t.flip_sequence().flips.size();
    result.broken_triangles = t.corner_angles(m_angle, &m_cotangent);
    result.min_angle = m_angle.empty() ? 0. : *std::min_element(m_angle.begin(), m_angle.end());
    result.max_circumradius_ratio = max_circumradius_ratio();

    // per-vertex angle sums, loop holonomies and path lengths: everything both row sets need
    const internal::Halfedge_connectivity& c = t.connectivity();
    m_vertex_sum.assign(static_cast<std::size_t>(t.number_of_vertices()), 0.);
    for (Index h = 0; h < t.number_of_halfedges(); ++h) m_vertex_sum[c.target(c.next(h))] += m_angle[h];
    m_loop_value.resize(m_loop_entries.size());
    for (Index l = 0; l < m_loops.number_of_loops(); ++l) m_loop_value[l] = loop_holonomy(c, m_loops, l, m_angle);
    m_paths.resize(m_path_ends.size());
    m_length_value.resize(m_path_ends.size() / 2);
    for (std::size_t p = 0; p < m_path_ends.size(); ++p) {
      m_paths[p] = trace_symmetry_line_path(t, m_path_ends[p].first, m_path_ends[p].second);
      if (m_paths[p].status == Symmetry_line_path::Status::degenerate_segment) ++result.degenerate_paths;
      else if (m_paths[p].status == Symmetry_line_path::Status::broken) ++result.broken_paths;
      else if (!m_paths[p].is_edge()) ++result.multi_segment_paths;
    }
    for (std::size_t r = 0; r < m_length_value.size(); ++r) {
      const Symmetry_line_path& a = m_paths[2 * r];
      const Symmetry_line_path& b = m_paths[2 * r + 1];
      m_length_value[r] = a.status == Symmetry_line_path::Status::ok && b.status == Symmetry_line_path::Status::ok
                            ? 2. * std::log(a.length) - 2. * std::log(b.length)
                            : std::numeric_limits<double>::quiet_NaN();
    }
    values(m_active, F);
    if (jacobian) assemble_jacobian(*jacobian);
    return result;
  }

  /// F of `set` ("value minus target") at the point of the last evaluation
  void values(Row_set set, Eigen::VectorXd& F) const
  {
    const Vertex_row_set& s = m_sets[static_cast<int>(set)];
    F.resize(static_cast<Eigen::Index>(s.rows.size() + m_shared_rows.size()));
    Eigen::Index r = 0;
    for (std::size_t k = 0; k < s.rows.size(); ++k, ++r) {
      double sum = 0.;
      for (Index i = s.start[k]; i < s.start[k + 1]; ++i) sum += m_vertex_sum[s.vertices[i]];
      F[r] = sum - s.rows[k].target;
    }
    for (std::size_t l = 0; l < m_loop_value.size(); ++l, ++r) F[r] = m_loop_value[l] - m_shared_rows[l].target;
    for (std::size_t p = 0; p < m_length_value.size(); ++p, ++r) F[r] = m_length_value[p];
  }

  /// F of the active rows at the current triangulation (that of the last evaluation) with its edge
  /// coordinates shifted by `correction` (one value per current edge, or empty), its angle rows computed
  /// in `long double`: corner angles, their sums and the targets, whose multiples of pi/2 are taken in
  /// `long double` too. The length rows keep their double values. In double, an angle sum carries a
  /// round-off of about 1e-15, and the k pi/2 targets one of their own; the seams of a layout sum such
  /// errors over many vertices (see `angle_error_sum()`). The refinement of `newton_solve()` drives
  /// these values, which resolve a correction far below the double spacing of lambda, to zero.
  /// The errors of the dropped vertices, computed the same way, are returned.
  struct Dropped_vertex_errors
  {
    double max = 0.; ///< the largest |angle sum - target| of a dropped vertex
    double sum = 0.; ///< the sum of these errors over the dropped vertices (one per component)
  };
  Dropped_vertex_errors extended_precision_values(const std::vector<double>& correction, Eigen::VectorXd& F) const
  {
    using Long = long double;
    const Penner_triangulation& t = *m_t;
    const internal::Halfedge_connectivity& c = t.connectivity();
    const Index nh = t.number_of_halfedges();
    std::vector<Long> angle(static_cast<std::size_t>(nh));
    for (Index f = 0; f < t.number_of_faces(); ++f) {
      const Index h[3] = {c.face_halfedge(f), c.next(c.face_halfedge(f)), c.prev(c.face_halfedge(f))};
      Long la[3], a[3], cot[3];
      for (int i = 0; i < 3; ++i) {
        const Index e = internal::Halfedge_connectivity::edge(h[i]);
        la[i] = Long(t.lambda(e)) + (correction.empty() ? Long(0) : Long(correction[static_cast<std::size_t>(e)]));
      }
      internal::triangle_angles(la, a, cot);
      for (int i = 0; i < 3; ++i) angle[static_cast<std::size_t>(h[i])] = a[i];
    }
    std::vector<Long> sum(static_cast<std::size_t>(t.number_of_vertices()), Long(0));
    for (Index h = 0; h < nh; ++h) sum[static_cast<std::size_t>(c.target(c.next(h)))] += angle[static_cast<std::size_t>(h)];
    // a target k pi/2 (to 1e-12) as k pi/2 in long double
    const Long quarter = Long(3.14159265358979323846264338327950288L) / Long(2);
    auto exact_target = [&](double target) -> Long {
      const double k = std::round(target / 1.5707963267948966);
      return std::abs(target - k * 1.5707963267948966) <= 1e-12 ? Long(k) * quarter : Long(target);
    };
    const Vertex_row_set& set = m_sets[static_cast<int>(m_active)];
    F.resize(static_cast<Eigen::Index>(set.rows.size() + m_shared_rows.size()));
    Eigen::Index r = 0;
    for (std::size_t k = 0; k < set.rows.size(); ++k, ++r) {
      Long value = Long(0);
      for (Index i = set.start[k]; i < set.start[k + 1]; ++i) {
        const Index v = set.vertices[static_cast<std::size_t>(i)];
        value += sum[static_cast<std::size_t>(v)] - exact_target(m_vertex_target[static_cast<std::size_t>(v)]);
      }
      F[r] = static_cast<double>(value);
    }
    for (std::size_t l = 0; l < m_loop_value.size(); ++l, ++r) {
      Long value = Long(0);
      m_loops.for_each_segment(static_cast<int>(l), [&](const Dual_segment& segment) {
        const Holonomy_term term = holonomy_term(c, segment);
        value += Long(term.sign) * angle[static_cast<std::size_t>(term.corner)];
      });
      F[r] = static_cast<double>(value - exact_target(m_shared_rows[l].target));
    }
    for (std::size_t p = 0; p < m_length_value.size(); ++p, ++r) F[r] = m_length_value[p];
    Dropped_vertex_errors dropped;
    for (Index v : m_dropped_vertices)
      if (static_cast<std::size_t>(v) < sum.size()) {
        const double e = std::abs(static_cast<double>(sum[static_cast<std::size_t>(v)] -
                                                      exact_target(m_vertex_target[static_cast<std::size_t>(v)])));
        dropped.max = (std::max)(dropped.max, e);
        dropped.sum += e;
      }
    return dropped;
  }

  /// the largest angle-sum error at the dropped vertices (last evaluation): their rows are left out of F,
  /// and their residual is minus the sum of all the others of their component
  double max_dropped_vertex_error() const
  {
    double e = 0.;
    for (Index v : m_dropped_vertices)
      if (static_cast<std::size_t>(v) < m_vertex_sum.size())
        e = (std::max)(e, std::abs(m_vertex_sum[v] - m_vertex_target[v]));
    return e;
  }
  /// the sum of |F| over the angle rows of `residual` (vertex and loop rows of the active set) and
  /// of the errors of the dropped vertices. The rotation error of a loop of the layout is the sum of
  /// the errors of the vertices it encloses (paper section 5, eq. 8), so this bounds the seam and
  /// cone errors of the map, which the largest |F| alone does not.
  double angle_error_sum(const Eigen::VectorXd& residual) const
  {
    double e = angle_row_error_sum(residual);
    for (Index v : m_dropped_vertices)
      if (static_cast<std::size_t>(v) < m_vertex_sum.size()) e += std::abs(m_vertex_sum[v] - m_vertex_target[v]);
    return e;
  }
  /// the sum of |F| over the angle rows of `residual` alone (vertex and loop rows of the active set)
  double angle_row_error_sum(const Eigen::VectorXd& residual) const
  {
    const Eigen::Index rows = (std::min)(static_cast<Eigen::Index>(number_of_vertex_rows() + number_of_loop_rows()), residual.size());
    return residual.head(rows).cwiseAbs().sum();
  }
  /// the angle sum of every vertex at the last evaluation
  const std::vector<double>& vertex_angle_sums() const { return m_vertex_sum; }
  /// the length rows' values 2 log l_a - 2 log l_b at the last evaluation, one per pair of paths (NaN
  /// where a path is broken)
  const std::vector<double>& length_row_values() const { return m_length_value; }

  /// J = dF/dlambda0 of the active rows at the point of the last evaluation (which must have tracked the
  /// Jacobian); the row-major angle Jacobian's storage is reused from call to call.
  void assemble_jacobian(Sparse_matrix& jacobian)
  {
    assemble_jacobian(m_row_major_jacobian);
    jacobian = m_row_major_jacobian;
  }

  /// the same, row-major (the storage the Newton step uses)
  void assemble_jacobian(Row_major_matrix& jacobian)
  {
    // J = C dalpha/dlambda0 row by row, without forming C: a vertex row is the sum of the angle
    // Jacobian rows of the corners at its vertices, a loop row the signed sum of the rows of the
    // corners it turns around (holonomy_term). Scattering into a dense accumulator avoids the sorting
    // and allocation of a general sparse product. Length rows combine rows of the flip Jacobian D
    // with the path gradient of appendix A.
    const Penner_triangulation& t = *m_t;
    const internal::Halfedge_connectivity& c = t.connectivity();
    t.corner_angle_jacobian(m_angle_jacobian);
    const Index nh = t.number_of_halfedges(), nv = t.number_of_vertices();
    const Index rows = number_of_rows(), columns = number_of_columns();
    const Vertex_row_set& set = m_sets[static_cast<int>(m_active)];
    const Index vertex_rows = static_cast<Index>(set.rows.size());
    const Index angle_rows = vertex_rows + number_of_loop_rows();

    // corners by vertex
    m_corner_start.assign(static_cast<std::size_t>(nv) + 1, 0);
    for (Index h = 0; h < nh; ++h) ++m_corner_start[c.target(c.next(h)) + 1];
    for (Index v = 0; v < nv; ++v) m_corner_start[v + 1] += m_corner_start[v];
    m_corner_list.resize(static_cast<std::size_t>(nh));
    m_term_fill.assign(m_corner_start.begin(), m_corner_start.end() - 1);
    for (Index h = 0; h < nh; ++h) m_corner_list[m_term_fill[c.target(c.next(h))]++] = h;

    // the terms (corner, sign) of every angle row, bucketed by row
    m_term_start.assign(static_cast<std::size_t>(angle_rows) + 1, 0);
    for (Index r = 0; r < vertex_rows; ++r)
      for (Index i = set.start[r]; i < set.start[r + 1]; ++i) {
        const Index v = set.vertices[i];
        m_term_start[r + 1] += m_corner_start[v + 1] - m_corner_start[v];
      }
    for (Index l = 0; l < m_loops.number_of_loops(); ++l) m_term_start[vertex_rows + l + 1] += m_loops.size(l);
    for (Index r = 0; r < angle_rows; ++r) m_term_start[r + 1] += m_term_start[r];
    m_term_corner.resize(static_cast<std::size_t>(m_term_start[angle_rows]));
    m_term_sign.resize(m_term_corner.size());
    m_term_fill.assign(m_term_start.begin(), m_term_start.end() - 1);
    for (Index r = 0; r < vertex_rows; ++r)
      for (Index i = set.start[r]; i < set.start[r + 1]; ++i) {
        const Index v = set.vertices[i];
        for (Index k = m_corner_start[v]; k < m_corner_start[v + 1]; ++k) {
          m_term_corner[m_term_fill[r]] = m_corner_list[k];
          m_term_sign[m_term_fill[r]++] = 1.;
        }
      }
    for (Index l = 0; l < m_loops.number_of_loops(); ++l) {
      const Index r = vertex_rows + l;
      m_loops.for_each_segment(l, [&](const Dual_segment& segment) {
        const Holonomy_term term = holonomy_term(c, segment);
        m_term_corner[m_term_fill[r]] = term.corner;
        m_term_sign[m_term_fill[r]++] = term.sign;
      });
    }

    m_accumulator.assign(static_cast<std::size_t>(columns), 0.);
    m_occupied.assign(static_cast<std::size_t>(columns), 0);
    m_outer.assign(static_cast<std::size_t>(rows) + 1, 0);
    m_inner.clear();
    m_values.clear();
    for (Index r = 0; r < angle_rows; ++r) {
      m_list.clear();
      for (Index k = m_term_start[r]; k < m_term_start[r + 1]; ++k) {
        const double sign = m_term_sign[k];
        for (Row_major_matrix::InnerIterator a(m_angle_jacobian, m_term_corner[k]); a; ++a) {
          const Index j = static_cast<Index>(a.col());
          if (!m_occupied[j]) { m_occupied[j] = 1; m_list.push_back(j); }
          m_accumulator[j] += sign * a.value();
        }
      }
      std::sort(m_list.begin(), m_list.end());
      for (const Index j : m_list) {
        // every structural entry is kept, zero or not: whether a sum cancels to exactly 0 or to 1e-16
        // is round-off, and dropping exact zeros would change the pattern (and force a new symbolic
        // analysis) between steps with the same connectivity
        m_inner.push_back(j);
        m_values.push_back(m_accumulator[j]);
        m_accumulator[j] = 0.;
        m_occupied[j] = 0;
      }
      m_outer[r + 1] = static_cast<Index>(m_inner.size());
    }
    // length rows: (d lambda_path / d lambda~) D, through the scatter accumulator of D
    internal::Sparse_row_matrix& d = const_cast<internal::Sparse_row_matrix&>(t.flip_jacobian_rows());
    for (Index p = 0; p < number_of_length_rows(); ++p) {
      const Index r = angle_rows + p;
      m_path_edges.clear();
      m_path_weights.clear();
      for (int side = 0; side < 2; ++side) {
        const Symmetry_line_path& path = m_paths[static_cast<std::size_t>(2 * p + side)];
        if (path.status != Symmetry_line_path::Status::ok) continue; // the row is NaN; no gradient
        symmetry_line_path_gradient(t, path, m_path_terms);
        for (const std::pair<int, double>& term : m_path_terms) {
          m_path_edges.push_back(term.first);
          m_path_weights.push_back(side == 0 ? term.second : -term.second);
        }
      }
      if (!m_path_edges.empty()) {
        const std::vector<Index>& cols = d.accumulate(m_path_edges.data(), m_path_weights.data(),
                                                      static_cast<int>(m_path_edges.size()));
        for (const Index j : cols) {
          m_inner.push_back(j);
          m_values.push_back(d.accumulated(j));
        }
      }
      m_outer[r + 1] = static_cast<Index>(m_inner.size());
    }
    jacobian = Eigen::Map<const Row_major_matrix>(rows, columns, static_cast<Eigen::Index>(m_inner.size()),
                                                  m_outer.data(), m_inner.data(), m_values.data());
  }

  /// the corner angles of the last evaluation (per halfedge, the corner opposite `h`)
  const std::vector<double>& corner_angles() const { return m_angle; }

private:
  struct Vertex_row_set
  {
    std::vector<Index> start{0};
    std::vector<Index> vertices;
    std::vector<Constraint_row> rows;

    void add_row(const std::vector<int>& row_vertices, Constraint_kind kind, double target, int element)
    {
      vertices.insert(vertices.end(), row_vertices.begin(), row_vertices.end());
      start.push_back(static_cast<Index>(vertices.size()));
      rows.push_back({kind, target, element});
    }
  };

  double sum_of_targets(const std::vector<int>& vertices) const
  {
    double s = 0.;
    for (int v : vertices) s += m_vertex_target.at(static_cast<std::size_t>(v));
    return s;
  }

  void reset_loops()
  {
    m_loops.reset(m_t->number_of_halfedges());
    for (const std::vector<Index>& loop : m_loop_entries) m_loops.add_loop(m_t->connectivity(), loop);
  }

  // R/r = 2abc / ((-a+b+c)(a-b+c)(a+b-c)) (manual, section PennerNewtonDetails), 1e10 for a degenerate face
  double max_circumradius_ratio() const
  {
    const Penner_triangulation& t = *m_t;
    const internal::Halfedge_connectivity& c = t.connectivity();
    double worst = 1.;
    for (Index f = 0; f < t.number_of_faces(); ++f) {
      const Index h0 = c.face_halfedge(f), h1 = c.next(h0), h2 = c.next(h1);
      const double a = std::exp(0.5 * t.lambda(internal::Halfedge_connectivity::edge(h0)));
      const double b = std::exp(0.5 * t.lambda(internal::Halfedge_connectivity::edge(h1)));
      const double d = std::exp(0.5 * t.lambda(internal::Halfedge_connectivity::edge(h2)));
      const double s = a + b + d;
      // in units of the perimeter, so that the ratio is scale free and does not overflow
      const double x = a / s, y = b / s, z = d / s;
      const double denominator = (y + z - x) * (x + z - y) * (x + y - z);
      const double ratio = denominator > 0. ? 2. * x * y * z / denominator : 1e10;
      worst = (std::max)(worst, (std::min)(ratio, 1e10));
    }
    return worst;
  }

  Penner_triangulation* m_t;
  Index m_number_of_components = 0;
  std::vector<Index> m_dropped_vertices;
  std::vector<Index> m_vertex_rows;
  std::vector<double> m_vertex_target;
  Vertex_row_set m_sets[2];
  std::vector<Constraint_row> m_shared_rows, m_rows;
  Row_set m_active = Row_set::full;
  Eigen::VectorXd m_target;
  std::vector<std::vector<Index>> m_loop_entries;
  std::vector<std::pair<Index, Index>> m_path_ends;
  Dual_loop_set m_loops;
  std::vector<double> m_angle, m_cotangent, m_vertex_sum, m_loop_value, m_length_value;
  std::vector<Symmetry_line_path> m_paths;
  Row_major_matrix m_angle_jacobian, m_row_major_jacobian;
  // scratch of assemble_jacobian(), kept to reuse its storage across Newton steps
  std::vector<Index> m_corner_start, m_corner_list;
  std::vector<Index> m_term_start, m_term_fill, m_term_corner, m_outer, m_inner, m_list, m_path_edges;
  std::vector<double> m_term_sign, m_accumulator, m_values, m_path_weights;
  std::vector<std::pair<int, double>> m_path_terms;
  std::vector<char> m_occupied;
};

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_SOLVER_METRIC_CONSTRAINT_SYSTEM_H
