// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_SOLVER_INTERNAL_FILL_REDUCING_ORDERING_H
#define CGAL_PENNER_PARAMETERIZATION_SOLVER_INTERNAL_FILL_REDUCING_ORDERING_H

#include <Eigen/Sparse>
#ifdef CGAL_PENNER_HAS_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

/// A fill-reducing ordering of a sparse symmetric matrix, kept while the matrix's pattern changes a
/// little (manual, section PennerLinearSolves). With CHOLMOD it is the better of AMD and METIS nested
/// dissection by the fill of the factor, as CHOLMOD chooses it; the factorization then runs on the
/// permuted matrix with the natural ordering, so a new pattern costs only a symbolic analysis and not
/// a new METIS ordering (about 0.6 s on 95,000 rows, against 0.02 s for the analysis). On the
/// meshes of the package's measurements METIS halves the factor's operations against AMD (1.5e9 ->
/// 0.6e9 on the normal matrix of a 92,000-face feature solve), which AMD alone, CHOLMOD's default
/// choice there, misses. Below `min_rows` rows, and without CHOLMOD, the ordering is the identity
/// (`active()` false) and the factorization keeps its own ordering: there the factorization takes
/// milliseconds, and the analysis of two orderings costs more than it saves (the post-optimization
/// of CGAL's anchor, 9,224 variables: 0.164 s against 0.143 s; of fandisk, 12,311: 0.295 s against
/// 0.356 s).
class Fill_reducing_ordering
{
public:
  using Sparse_matrix = Eigen::SparseMatrix<double>;
  using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;
  static constexpr Eigen::Index min_rows = 10000;

  /// computes the ordering of the matrix whose lower triangle is `lower`; false if CHOLMOD fails
  /// (the ordering is then the identity)
  bool compute(const Sparse_matrix& lower)
  {
    const Eigen::Index n = lower.rows();
    m_permutation.setIdentity(n);
    m_fill = 0.;
    m_flops = 0.;
    m_active = false;
    if (n < min_rows) return true;
#ifdef CGAL_PENNER_HAS_CHOLMOD
    cholmod_common common;
    cholmod_start(&common);
    common.print = 0;
    common.nmethods = 2;
    common.method[0].ordering = CHOLMOD_AMD;
    common.method[1].ordering = CHOLMOD_METIS;
    common.postorder = 1;
    common.supernodal = CHOLMOD_SIMPLICIAL; // only the ordering and its fill are read
    cholmod_sparse view = Eigen::viewAsCholmod(lower.selfadjointView<Eigen::Lower>());
    cholmod_factor* factor = cholmod_analyze(&view, &common);
    const bool ok = factor != nullptr && common.status == CHOLMOD_OK;
    if (ok) {
      const int* order = static_cast<const int*>(factor->Perm);
      // CHOLMOD's Perm[k] is the old index of new index k; Eigen's twistedBy(P) puts old i at P(i)
      for (Eigen::Index k = 0; k < n; ++k) m_permutation.indices()[order[k]] = static_cast<int>(k);
      m_fill = common.lnz;
      m_flops = common.fl;
      m_active = true;
    }
    if (factor) cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
    return ok;
#else
    return true;
#endif
  }

  /// rows of the matrix of the last `compute()`
  Eigen::Index size() const { return m_permutation.size(); }
  /// the ordering is CHOLMOD's and not the identity
  bool active() const { return m_active; }
  /// the entries of the Cholesky factor under this ordering, as CHOLMOD counted them (0 without it)
  double fill() const { return m_fill; }
  /// the floating-point operations of a factorization under this ordering, as CHOLMOD counted them
  /// (0 without it)
  double flops() const { return m_flops; }
  /// Factorizations of at least this many operations run supernodal, smaller ones simplicial. With
  /// Debian's reference BLAS the supernodes pay only on large factors (manual, section
  /// PennerLinearSolves): fandisk_large cut four-to-one factors its feature solve's normal matrix
  /// (2.0e9 operations) supernodal in half the simplicial time and its post-optimization's Hessian
  /// (2.6e9) in 0.7-0.9 of it; a 92,000-face noisy sphere's (0.6e9 and 1.2e9) take the same time
  /// both ways, and fandisk_large's own Hessian (3.4e8) is faster simplicial (0.87).
  static constexpr double supernodal_flops = 1.5e9;
  /// whether a factorization under this ordering should be supernodal: at least `supernodal_flops`
  /// operations, or the threshold of `set_supernodal_flops()`
  bool prefers_supernodal() const { return m_active && m_flops >= m_supernodal_flops; }
  /// the threshold of `prefers_supernodal()` (the tests lower it to reach the supernodal path on small
  /// matrices); it outlives `compute()`
  void set_supernodal_flops(double flops) { m_supernodal_flops = flops; }
  const Permutation& permutation() const { return m_permutation; }

  /// `permuted` = P A P^T in lower-triangle storage, for A given by its lower triangle; explicit zeros
  /// stay, so a pattern fitted onto an analyzed one stays on it
  void permute(const Sparse_matrix& lower, Sparse_matrix& permuted)
  {
    if (!m_active) {
      permuted = lower;
      return;
    }
    // the symmetric permutation leaves the rows of a column unsorted, which CHOLMOD's view of the
    // matrix declares sorted; the transpose of the upper triangle sorts them
    m_upper.resize(lower.rows(), lower.cols());
    m_upper.selfadjointView<Eigen::Upper>() = lower.selfadjointView<Eigen::Lower>().twistedBy(m_permutation);
    permuted = m_upper.transpose();
  }

  /// x = A^-1 rhs with `solver`, which factors P A P^T (the matrix of `permute()`): rhs permuted,
  /// solved and permuted back; false when the solver fails or gives a value that is not finite
  template <typename Solver>
  bool solve(const Solver& solver, const Eigen::VectorXd& rhs, Eigen::VectorXd& x)
  {
    m_permuted_rhs = m_permutation * rhs;
    m_permuted_x = solver.solve(m_permuted_rhs);
    if (solver.info() != Eigen::Success || !m_permuted_x.allFinite()) return false;
    x = m_permutation.transpose() * m_permuted_x;
    return true;
  }

private:
  Permutation m_permutation;
  double m_fill = 0.;
  double m_flops = 0.;
  double m_supernodal_flops = supernodal_flops;
  bool m_active = false;
  Sparse_matrix m_upper;
  Eigen::VectorXd m_permuted_rhs, m_permuted_x;
};

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_SOLVER_INTERNAL_FILL_REDUCING_ORDERING_H
