// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_SOLVER_INTERNAL_MIN_NORM_STEP_H
#define CGAL_PENNER_PARAMETERIZATION_SOLVER_INTERNAL_MIN_NORM_STEP_H

#include <CGAL/Penner_parameterization/solver/internal/Fill_reducing_ordering.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#ifdef CGAL_PENNER_HAS_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <algorithm>
#include <chrono>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

/// The minimum-norm Newton step d = -J^T (J J^T)^{-1} F (manual, section PennerNewtonDetails): the smallest change
/// of the reduced coordinates that solves the linearized constraints. J J^T is symmetric positive
/// definite exactly when the rows of J are independent, which the constraint system guarantees
/// structurally, so a Cholesky factorization applies. Where a row becomes dependent at particular
/// metrics, a regularized step takes over (see `compute()`, counted in `regularized_solves()`); a
/// system that stays singular fails and is reported.
///
/// The symbolic analysis (fill-reducing ordering, elimination tree, supernodes) depends only on the
/// pattern of J J^T, which changes only when flips change the pattern of J; it is redone only then
/// (see `fit_analyzed_pattern()` for the exact rule). The fill-reducing ordering is kept even longer:
/// a new pattern is analyzed under the old ordering, and a new ordering is computed only for a new
/// number of rows or when the factor would grow by more than a quarter (`analyze()`).
class Min_norm_step
{
public:
  using Sparse_matrix = Eigen::SparseMatrix<double>;
#ifdef CGAL_PENNER_HAS_CHOLMOD
  // under an active ordering CHOLMOD's simplicial LL^T up to `Fill_reducing_ordering::supernodal_flops`
  // and the supernodal one above: with Debian's reference BLAS the simplicial factors the
  // METIS-ordered normal matrix of a 92,000-face feature solve (0.6e9 operations) in 0.2-0.3 s, the
  // supernodal in 0.35-0.45 s, but the supernodes pay on larger factors; without an active ordering
  // the supernodal LL^T with CHOLMOD's own ordering (`configure_solver()`)
  using Solver = Eigen::CholmodDecomposition<Sparse_matrix, Eigen::Lower>;
  static constexpr const char* solver_name = "cholmod";
#else
  using Solver = Eigen::SimplicialLDLT<Sparse_matrix>;
  static constexpr const char* solver_name = "simplicial_ldlt";
#endif

  using Row_major_matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

  Min_norm_step()
  {
#ifdef CGAL_PENNER_HAS_CHOLMOD
    // a failed factorization is reported through the return value; CHOLMOD's own warnings on stderr
    // would only repeat it
    m_solver.cholmod().print = 0;
#endif
  }

  /// computes `step` for Jacobian `J` and residual `F`; returns false if the factorization or the
  /// solve failed, or if the solution does not solve the normal equations (the step is then undefined).
  bool compute(const Row_major_matrix& J, const Eigen::VectorXd& F, Eigen::VectorXd& step)
  {
    const auto start = std::chrono::steady_clock::now();
    m_columns = J;
    assemble_lower_normal_matrix(J);
    const auto product_end = std::chrono::steady_clock::now();
    m_product_seconds = std::chrono::duration<double>(product_end - start).count();
    m_factorization_seconds = 0.;
    m_last_shift = 0.;
    if (fit_analyzed_pattern()) update_factored_matrix();
    else if (!analyze()) return finish(start, false);
    if (solve_shifted(F, 0.)) {
      step = J.transpose() * m_mu;
      return finish(start, step.allFinite());
    }
    // J J^T numerically singular: at metrics where a row becomes dependent on the others (a flat band
    // whose geodesic boundaries are forced parallel makes its component loop redundant there), the
    // regularized step -J^T (J J^T + mu I)^{-1} F, still a descent direction of ||F||^2, replaces the
    // min-norm step; mu grows from 1e-12 to 1e-4 of the largest diagonal entry.
    double scale = 0.;
    for (Eigen::Index j = 0; j < m_normal.outerSize(); ++j)
      for (Sparse_matrix::InnerIterator it(m_normal, j); it; ++it)
        if (it.row() == j) scale = (std::max)(scale, it.value());
    if (!(scale > 0.) || m_max_relative_shift <= 0.) return finish(start, false);
    for (double shift = 1e-12 * scale; shift <= m_max_relative_shift * scale * (1. + 1e-9); shift *= 100.) {
      if (m_outer.empty() && !analyze()) return finish(start, false);
      if (solve_shifted(F, shift)) {
        ++m_regularized_solves;
        m_last_shift = shift;
        step = J.transpose() * m_mu;
        return finish(start, step.allFinite());
      }
    }
    return finish(start, false);
  }

  /// the step for a new residual `F` with the factorization of the last successful `compute()` on the
  /// same `J` (no new factorization); returns false if there is none or the solve fails.
  bool resolve(const Row_major_matrix& J, const Eigen::VectorXd& F, Eigen::VectorXd& step)
  {
    if (m_outer.empty() || m_solver.info() != Eigen::Success || F.size() != m_normal.rows()) return false;
    if (!solve_factored(F)) return false;
    step = J.transpose() * m_mu;
    return step.allFinite();
  }

  /// regularized solves so far (see `compute()`)
  std::size_t regularized_solves() const { return m_regularized_solves; }
  /// the shift mu of the last `compute()` (0 for an unregularized step)
  double last_shift() const { return m_last_shift; }
  /// the largest shift, relative to the largest diagonal entry of J J^T, that `compute()` tries
  /// (0, the default: no regularization, a singular J J^T fails)
  void set_max_relative_shift(double shift) { m_max_relative_shift = shift; }

  /// relative residual ||J J^T mu + F|| / ||F|| above which a solve counts as failed
  void set_residual_tolerance(double tolerance) { m_residual_tolerance = tolerance; }
  double residual_tolerance() const { return m_residual_tolerance; }
  /// number of symbolic analyses done so far
  std::size_t analyses() const { return m_analyses; }
  /// number of fill-reducing orderings computed so far (see `analyze()`)
  std::size_t orderings() const { return m_orderings; }
  /// whether the factorization is CHOLMOD's supernodal one under the fill-reducing ordering
  /// (`Fill_reducing_ordering::prefers_supernodal()`)
  bool supernodal() const { return m_ordering.prefers_supernodal(); }
  /// `Fill_reducing_ordering::set_supernodal_flops()` of the ordering
  void set_supernodal_flops(double flops) { m_ordering.set_supernodal_flops(flops); }
  /// seconds spent in the last `compute()` (normal matrix, analysis, factorization, solves)
  double last_seconds() const { return m_last_seconds; }
  /// seconds of the product J J^T in the last `compute()`
  double last_product_seconds() const { return m_product_seconds; }
  /// seconds of the numeric factorization in the last `compute()`
  double last_factorization_seconds() const { return m_factorization_seconds; }
  /// the lower triangle of J J^T of the last `compute()` (the solvers read only that triangle)
  const Sparse_matrix& normal_matrix() const { return m_normal; }

private:
  bool analyze()
  {
    if (m_ordering.size() != m_normal.rows()) {
      m_ordering.compute(m_normal); // on failure the identity, and CHOLMOD's own ordering
      ++m_orderings;
    }
    if (!analyze_under_ordering()) return false;
#ifdef CGAL_PENNER_HAS_CHOLMOD
    // flips moved the pattern far from the one the ordering was computed for
    if (m_ordering.active() && m_solver.cholmod().lnz > 1.25 * m_ordering.fill()) {
      m_ordering.compute(m_normal);
      ++m_orderings;
      if (!analyze_under_ordering()) return false;
    }
#endif
    ++m_analyses;
    m_outer.assign(m_normal.outerIndexPtr(), m_normal.outerIndexPtr() + m_normal.outerSize() + 1);
    m_inner.assign(m_normal.innerIndexPtr(), m_normal.innerIndexPtr() + m_normal.nonZeros());
    return true;
  }

  bool analyze_under_ordering()
  {
    configure_solver();
    update_factored_matrix();
    m_solver.analyzePattern(factored_matrix());
    return m_solver.info() == Eigen::Success;
  }

  // the matrix the solver factors: P N P^T under an active ordering, N itself otherwise
  const Sparse_matrix& factored_matrix() const { return m_ordering.active() ? m_permuted : m_normal; }
  void update_factored_matrix()
  {
    if (m_ordering.active()) m_ordering.permute(m_normal, m_permuted);
  }

  // factorizes N + shift I and solves for mu; checks the residual of the normal equations, since a
  // numerically singular matrix can factorize with tiny pivots and return a meaningless solution
  bool solve_shifted(const Eigen::VectorXd& F, double shift)
  {
    m_solver.setShift(shift);
    const auto factorization_start = std::chrono::steady_clock::now();
    m_solver.factorize(factored_matrix());
    m_factorization_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - factorization_start).count();
    m_solver.setShift(0.);
    if (m_solver.info() != Eigen::Success) {
      // a failed numeric factorization can leave the analysis unusable; redo it next time
      m_outer.clear();
      return false;
    }
    if (!solve_factored(F)) return false;
    m_residual = m_normal.selfadjointView<Eigen::Lower>() * m_mu + F + shift * m_mu;
    return m_residual.norm() <= m_residual_tolerance * (F.norm() + 1e-300);
  }

  void configure_solver()
  {
#ifdef CGAL_PENNER_HAS_CHOLMOD
    // the rows arrive permuted by an active m_ordering
    if (m_ordering.active()) {
      m_solver.setMode(m_ordering.prefers_supernodal() ? Eigen::CholmodSupernodalLLt : Eigen::CholmodSimplicialLLt);
      m_solver.cholmod().nmethods = 1;
      m_solver.cholmod().method[0].ordering = CHOLMOD_NATURAL;
    } else {
      cholmod_defaults(&m_solver.cholmod()); // CHOLMOD's own choice of ordering
      m_solver.cholmod().print = 0;
      m_solver.setMode(Eigen::CholmodSupernodalLLt);
    }
#endif
  }

  // mu = -N^{-1} F with the factorization of P N P^T
  bool solve_factored(const Eigen::VectorXd& F)
  {
    return m_ordering.solve(m_solver, -F, m_mu);
  }

  // The lower triangle of N = J J^T, column by column: N(i, j) = sum_k J(i, k) J(j, k) for i >= j, from
  // row j of J (row-major) and the columns k of J (column-major copy), with a dense accumulator and an
  // occupancy list (Gustavson). Only half of N is formed, and no general sparse product (which sorts
  // and allocates per column) is needed.
  void assemble_lower_normal_matrix(const Row_major_matrix& J)
  {
    const Eigen::Index m = J.rows();
    m_accumulator.assign(static_cast<std::size_t>(m), 0.);
    m_occupied.assign(static_cast<std::size_t>(m), 0);
    m_normal_outer.assign(static_cast<std::size_t>(m) + 1, 0);
    m_normal_inner.clear();
    m_normal_values.clear();
    std::vector<int>& list = m_list;
    for (Eigen::Index j = 0; j < m; ++j) {
      list.clear();
      for (Row_major_matrix::InnerIterator a(J, j); a; ++a) {
        const Eigen::Index k = a.col();
        const double v = a.value();
        // columns of the column-major copy are sorted: skip the rows above j
        const int* rows = m_columns.innerIndexPtr() + m_columns.outerIndexPtr()[k];
        const double* values = m_columns.valuePtr() + m_columns.outerIndexPtr()[k];
        const int count = m_columns.outerIndexPtr()[k + 1] - m_columns.outerIndexPtr()[k];
        for (int p = static_cast<int>(std::lower_bound(rows, rows + count, static_cast<int>(j)) - rows); p < count; ++p) {
          const int i = rows[p];
          if (!m_occupied[i]) { m_occupied[i] = 1; list.push_back(i); }
          m_accumulator[i] += v * values[p];
        }
      }
      std::sort(list.begin(), list.end());
      for (const int i : list) {
        m_normal_inner.push_back(i);
        m_normal_values.push_back(m_accumulator[i]);
        m_accumulator[i] = 0.;
        m_occupied[i] = 0;
      }
      m_normal_outer[j + 1] = static_cast<int>(m_normal_inner.size());
    }
    m_normal = Eigen::Map<const Sparse_matrix>(m, m, static_cast<Eigen::Index>(m_normal_inner.size()),
                                               m_normal_outer.data(), m_normal_inner.data(), m_normal_values.data());
  }

  // Exact zeros (a cotangent of a right angle, cancelling flip-Jacobian terms) come and go between
  // Newton steps with the same Delaunay connectivity, and change the pattern of J J^T by an entry or
  // two. A pattern is therefore reused whenever the new one is contained in it, with explicit zeros;
  // when it is not, the new pattern is analyzed together with the previous one if that costs at most
  // 2% more entries (the union then absorbs the flickering entries), and alone otherwise.
  // Returns true when m_normal now lies on the analyzed pattern.
  bool fit_analyzed_pattern()
  {
    const Eigen::Index m = m_normal.outerSize();
    if (m_outer.empty() || m_outer.size() != static_cast<std::size_t>(m + 1)) return false;
    const int* outer = m_normal.outerIndexPtr();
    const int* inner = m_normal.innerIndexPtr();
    const double* values = m_normal.valuePtr();
    m_fitted_values.assign(m_inner.size(), 0.);
    bool subset = true;
    std::size_t union_size = 0;
    for (Eigen::Index j = 0; j < m; ++j) {
      int p = m_outer[j];
      const int p_end = m_outer[j + 1];
      for (int q = outer[j]; q < outer[j + 1]; ++q) {
        while (p < p_end && m_inner[p] < inner[q]) { ++p; ++union_size; }
        if (p < p_end && m_inner[p] == inner[q]) { m_fitted_values[p] = values[q]; ++p; ++union_size; }
        else { subset = false; ++union_size; }
      }
      union_size += static_cast<std::size_t>(p_end - p);
    }
    if (subset) {
      m_normal = Eigen::Map<const Sparse_matrix>(m, m, static_cast<Eigen::Index>(m_inner.size()), m_outer.data(),
                                                 m_inner.data(), m_fitted_values.data());
      return true;
    }
    if (static_cast<double>(union_size) > 1.02 * static_cast<double>(m_normal.nonZeros())) return false;
    // the union, with the new values (zeros elsewhere), is analyzed by the caller
    std::vector<int> union_outer(static_cast<std::size_t>(m) + 1, 0), union_inner;
    std::vector<double> union_values;
    union_inner.reserve(union_size);
    union_values.reserve(union_size);
    for (Eigen::Index j = 0; j < m; ++j) {
      int p = m_outer[j];
      const int p_end = m_outer[j + 1];
      int q = outer[j];
      const int q_end = outer[j + 1];
      while (p < p_end || q < q_end) {
        if (q == q_end || (p < p_end && m_inner[p] < inner[q])) { union_inner.push_back(m_inner[p++]); union_values.push_back(0.); }
        else {
          if (p < p_end && m_inner[p] == inner[q]) ++p;
          union_inner.push_back(inner[q]);
          union_values.push_back(values[q++]);
        }
      }
      union_outer[j + 1] = static_cast<int>(union_inner.size());
    }
    m_normal = Eigen::Map<const Sparse_matrix>(m, m, static_cast<Eigen::Index>(union_inner.size()), union_outer.data(),
                                               union_inner.data(), union_values.data());
    return false;
  }

  bool finish(std::chrono::steady_clock::time_point start, bool ok)
  {
    m_last_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return ok;
  }

  Solver m_solver;
  Fill_reducing_ordering m_ordering;
  Sparse_matrix m_normal, m_permuted, m_columns;
  std::vector<int> m_normal_outer, m_normal_inner, m_list;
  std::vector<double> m_normal_values, m_accumulator, m_fitted_values;
  std::vector<char> m_occupied;
  std::vector<int> m_outer, m_inner;
  Eigen::VectorXd m_mu, m_residual;
  double m_residual_tolerance = 1e-6;
  double m_max_relative_shift = 0., m_last_shift = 0.;
  std::size_t m_analyses = 0, m_orderings = 0, m_regularized_solves = 0;
  double m_last_seconds = 0., m_product_seconds = 0., m_factorization_seconds = 0.;
};

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_SOLVER_INTERNAL_MIN_NORM_STEP_H
