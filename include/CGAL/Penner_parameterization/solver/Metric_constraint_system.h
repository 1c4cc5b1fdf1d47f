// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_SOLVER_METRIC_CONSTRAINT_SYSTEM_H
#define CGAL_PENNER_PARAMETERIZATION_SOLVER_METRIC_CONSTRAINT_SYSTEM_H

#include <CGAL/Penner_parameterization/intrinsic/Dual_loop_set.h>
#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>
#include <CGAL/Penner_parameterization/intrinsic/holonomy.h>
#include <CGAL/Penner_parameterization/solver/Metric_targets.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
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
};

/// \ingroup PkgPennerParameterizationSolver
/// is the independent constraint system F(lambda) = C alpha(Del(M0, lambda)) - Theta of paper eq. (9)
/// on a `Penner_triangulation`, with its Jacobian J = dF/dlambda0 = C dalpha/dlambda0.
///
/// Rows, in this order:
/// - one per independent vertex: on a double cover a vertex and its mirror share one row (the row
///   sums the corners of the representative only, whose angle equals its mirror's for symmetric
///   coordinates), a symmetry-line vertex has one row summing both sheets; per connected component of
///   the triangulation the first representative off the symmetry line is dropped, because
///   Gauss-Bonnet makes the angle sums of a closed surface sum to a constant (a component made only of
///   symmetry-line vertices drops one of those);
/// - one per loop of the targets.
///
/// F is "value minus target" (notes 3 allow either convention, this one keeps J = C dalpha/dlambda0
/// with the angle derivatives of `Penner_triangulation` as they are).
///
/// The loops follow the Delaunay flips of every evaluation through the triangulation's flip observer;
/// each evaluation starts again from the initial loops on the initial connectivity, so no state
/// carries over between trial points of a line search.
class Metric_constraint_system
{
public:
  using Index = int;
  using Sparse_matrix = Eigen::SparseMatrix<double>;
  using Row_major_matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

  /// builds the rows for `targets` on `t`. Throws `std::invalid_argument` when the targets do not fit
  /// the triangulation (sizes, a loop that is not a closed dual path of the initial connectivity).
  Metric_constraint_system(Penner_triangulation& t, const Metric_targets& targets)
    : m_t(&t)
  {
    const Index nv = t.number_of_vertices();
    if (targets.vertex_angles.size() != static_cast<std::size_t>(nv))
      throw std::invalid_argument("Metric_constraint_system: one vertex angle per triangulation vertex is needed");
    if (targets.loops.size() != targets.loop_holonomies.size())
      throw std::invalid_argument("Metric_constraint_system: one holonomy target per loop is needed");
    t.reset(t.initial_coordinates());
    const internal::Halfedge_connectivity& c = t.connectivity();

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

    // representatives: a vertex whose mirror is not smaller (sheet-one vertices come first)
    auto is_representative = [&](Index v) { return t.vertex_reflection(v) >= v; };
    std::vector<Index> dropped(static_cast<std::size_t>(m_number_of_components), -1);
    for (Index v = 0; v < nv; ++v)
      if (is_representative(v) && !t.is_symmetry_line_vertex(v) && dropped[vertex_component[v]] < 0)
        dropped[vertex_component[v]] = v;
    for (Index v = 0; v < nv; ++v)
      if (is_representative(v) && dropped[vertex_component[v]] < 0) dropped[vertex_component[v]] = v;
    m_dropped_vertices.clear();
    for (Index v : dropped)
      if (v >= 0) m_dropped_vertices.push_back(v);

    m_vertex_rows.assign(static_cast<std::size_t>(nv), -1);
    m_number_of_vertex_rows = 0;
    std::vector<double> target;
    for (Index v = 0; v < nv; ++v) {
      if (!is_representative(v) || dropped[vertex_component[v]] == v) continue;
      m_vertex_rows[v] = m_number_of_vertex_rows++;
      target.push_back(targets.vertex_angles[v]);
    }
    for (double k : targets.loop_holonomies) target.push_back(k);
    m_target = Eigen::Map<const Eigen::VectorXd>(target.data(), static_cast<Eigen::Index>(target.size()));
    m_loop_entries = targets.loops;
    // validates the loops once, on the initial connectivity
    reset_loops();
  }

  Index number_of_rows() const { return static_cast<Index>(m_target.size()); }
  Index number_of_vertex_rows() const { return m_number_of_vertex_rows; }
  Index number_of_loop_rows() const { return static_cast<Index>(m_loop_entries.size()); }
  Index number_of_columns() const { return m_t->number_of_coordinates(); }
  Index number_of_components() const { return m_number_of_components; }
  /// the vertices whose rows Gauss-Bonnet made redundant, one per component that has representatives
  const std::vector<Index>& dropped_vertices() const { return m_dropped_vertices; }
  /// per vertex: its row, or -1 (dropped, or the mirror of a representative)
  const std::vector<Index>& vertex_rows() const { return m_vertex_rows; }
  /// the row targets Theta (vertex rows, then loops)
  const Eigen::VectorXd& targets() const { return m_target; }
  /// the loops as they follow the flips of the last evaluation
  const Dual_loop_set& loops() const { return m_loops; }
  Penner_triangulation& triangulation() const { return *m_t; }

  /// makes `Del(M0, lambda)` in the triangulation and computes F there; with `jacobian`, also J.
  /// `track_jacobian` without `jacobian` keeps the flip Jacobian so that `assemble_jacobian()` can be
  /// called later for the same point (a line search evaluates trial points this way and assembles J
  /// only for the accepted one).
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
    F = holonomy_constraint_values(t.connectivity(), m_loops, m_angle, m_vertex_rows, m_number_of_vertex_rows);
    F -= m_target;
    if (jacobian) assemble_jacobian(*jacobian);
    return result;
  }

  /// J = C dalpha/dlambda0 at the point of the last evaluation (which must have tracked the Jacobian);
  /// the row-major angle Jacobian's storage is reused from call to call.
  void assemble_jacobian(Sparse_matrix& jacobian)
  {
    assemble_jacobian(m_row_major_jacobian);
    jacobian = m_row_major_jacobian;
  }

  /// the same, row-major (the storage the Newton step uses)
  void assemble_jacobian(Row_major_matrix& jacobian)
  {
    // J = C dalpha/dlambda0 row by row, without forming C: a vertex row is the sum of the angle
    // Jacobian rows of the corners at the vertex, a loop row the signed sum of the rows of the corners
    // it turns around (holonomy_term). Scattering into a dense accumulator avoids the sorting and
    // allocation of a general sparse product.
    using C = internal::Halfedge_connectivity;
    const Penner_triangulation& t = *m_t;
    const C& c = t.connectivity();
    t.corner_angle_jacobian(m_angle_jacobian);
    const Index nh = t.number_of_halfedges(), rows = number_of_rows(), columns = number_of_columns();

    // the terms (corner, sign) of every row, bucketed by row
    m_term_start.assign(static_cast<std::size_t>(rows) + 1, 0);
    for (Index h = 0; h < nh; ++h) {
      const Index r = m_vertex_rows[c.target(c.next(h))];
      if (r >= 0) ++m_term_start[r + 1];
    }
    for (Index l = 0; l < m_loops.number_of_loops(); ++l) m_term_start[m_number_of_vertex_rows + l + 1] += m_loops.size(l);
    for (Index r = 0; r < rows; ++r) m_term_start[r + 1] += m_term_start[r];
    m_term_corner.resize(static_cast<std::size_t>(m_term_start[rows]));
    m_term_sign.resize(m_term_corner.size());
    m_term_fill.assign(m_term_start.begin(), m_term_start.end() - 1);
    for (Index h = 0; h < nh; ++h) {
      const Index r = m_vertex_rows[c.target(c.next(h))];
      if (r < 0) continue;
      m_term_corner[m_term_fill[r]] = h;
      m_term_sign[m_term_fill[r]++] = 1.;
    }
    for (Index l = 0; l < m_loops.number_of_loops(); ++l) {
      const Index r = m_number_of_vertex_rows + l;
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
    for (Index r = 0; r < rows; ++r) {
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
    jacobian = Eigen::Map<const Row_major_matrix>(rows, columns, static_cast<Eigen::Index>(m_inner.size()),
                                                  m_outer.data(), m_inner.data(), m_values.data());
  }

  /// the corner angles of the last evaluation (per halfedge, the corner opposite `h`)
  const std::vector<double>& corner_angles() const { return m_angle; }

private:
  void reset_loops()
  {
    m_loops.reset(m_t->number_of_halfedges());
    for (const std::vector<Index>& loop : m_loop_entries) m_loops.add_loop(m_t->connectivity(), loop);
  }

  // R/r = 2abc / ((-a+b+c)(a-b+c)(a+b-c)) (notes 8.2), 1e10 for a degenerate face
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
  Index m_number_of_vertex_rows = 0;
  Eigen::VectorXd m_target;
  std::vector<std::vector<Index>> m_loop_entries;
  Dual_loop_set m_loops;
  std::vector<double> m_angle, m_cotangent;
  Row_major_matrix m_angle_jacobian, m_row_major_jacobian;
  // scratch of assemble_jacobian(), kept to reuse its storage across Newton steps
  std::vector<Index> m_term_start, m_term_fill, m_term_corner, m_outer, m_inner, m_list;
  std::vector<double> m_term_sign, m_accumulator, m_values;
  std::vector<char> m_occupied;
};

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_SOLVER_METRIC_CONSTRAINT_SYSTEM_H
