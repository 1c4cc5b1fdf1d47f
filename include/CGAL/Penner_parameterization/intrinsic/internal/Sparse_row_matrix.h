// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTRINSIC_INTERNAL_SPARSE_ROW_MATRIX_H
#define CGAL_PENNER_PARAMETERIZATION_INTRINSIC_INTERNAL_SPARSE_ROW_MATRIX_H

#include <Eigen/Sparse>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

/// Row-sparse matrix built for the flip Jacobian D = d lambda~ / d lambda0 (manual, section PennerFlipJacobian):
/// a flip replaces one row by a linear combination of five rows. Rows are immutable segments of one
/// append-only arena; replacing a row appends its new segment, so a flip allocates nothing except
/// the amortized growth of the arena, and copying a row (mirror flips on the double cover) only
/// aliases the segment. The arena is compacted when dead entries outnumber live ones, which keeps
/// memory linear in the number of non-zeros. Linear combinations use a dense scatter accumulator of
/// one entry per column (allocated once), so merging costs O(nnz) plus a sort of the touched columns.
class Sparse_row_matrix
{
public:
  using Index = int;

  Sparse_row_matrix() = default;

  /// resets to the rows `row(r) = e_{column_of_row[r]}`: the projection from reduced coordinates.
  void reset_to_selection(const std::vector<Index>& column_of_row, Index number_of_columns)
  {
    const std::size_t nr = column_of_row.size();
    m_columns = number_of_columns;
    m_begin.assign(nr, 0);
    m_size.assign(nr, 1);
    m_col.resize(nr);
    m_val.assign(nr, 1.);
    for (std::size_t r = 0; r < nr; ++r) {
      m_begin[r] = static_cast<Index>(r);
      m_col[r] = column_of_row[r];
    }
    m_live = nr;
    if (m_accumulator.size() != static_cast<std::size_t>(number_of_columns)) {
      m_accumulator.assign(static_cast<std::size_t>(number_of_columns), 0.);
      m_stamp.assign(static_cast<std::size_t>(number_of_columns), 0);
      m_current_stamp = 0;
    }
  }

  Index number_of_rows() const { return static_cast<Index>(m_begin.size()); }
  Index number_of_columns() const { return m_columns; }
  Index row_size(Index r) const { return m_size[r]; }
  const Index* row_columns(Index r) const { return m_col.data() + m_begin[r]; }
  const double* row_values(Index r) const { return m_val.data() + m_begin[r]; }
  std::size_t number_of_nonzeros() const { return m_live; }

  /// scatters `sum_i weight[i] * row(source[i])` (`count` terms) into the accumulator and returns the
  /// sorted list of touched columns; read the values with `accumulated(c)` before the next call.
  const std::vector<Index>& accumulate(const Index* source, const double* weight, int count)
  {
    if (++m_current_stamp == 0) { // stamp wrapped: clear the marks once every 2^32 combinations
      std::fill(m_stamp.begin(), m_stamp.end(), 0u);
      m_current_stamp = 1;
    }
    m_touched.clear();
    for (int t = 0; t < count; ++t) {
      const Index r = source[t];
      const Index b = m_begin[r], n = m_size[r];
      const double w = weight[t];
      for (Index k = 0; k < n; ++k) {
        const Index c = m_col[b + k];
        if (m_stamp[c] != m_current_stamp) {
          m_stamp[c] = m_current_stamp;
          m_accumulator[c] = 0.;
          m_touched.push_back(c);
        }
        m_accumulator[c] += w * m_val[b + k];
      }
    }
    std::sort(m_touched.begin(), m_touched.end());
    return m_touched;
  }
  double accumulated(Index c) const { return m_accumulator[c]; }

  /// row(target) <- sum_i weight[i] * row(source[i]); `target` may be one of the sources, whose old
  /// value is read before it is overwritten.
  void set_linear_combination(Index target, const Index* source, const double* weight, int count)
  {
    accumulate(source, weight, count);
    const Index new_begin = static_cast<Index>(m_col.size());
    Index n = 0;
    for (const Index c : m_touched) {
      const double v = m_accumulator[c];
      if (v == 0.) continue; // exact cancellation, e.g. a flip followed by its reverse
      m_col.push_back(c);
      m_val.push_back(v);
      ++n;
    }
    m_live += static_cast<std::size_t>(n);
    m_live -= static_cast<std::size_t>(m_size[target]);
    m_begin[target] = new_begin;
    m_size[target] = n;
    if (m_col.size() > 2 * m_live + 1024) compact();
  }

  /// row(target) <- row(source), sharing the segment.
  void copy_row(Index target, Index source)
  {
    m_live += static_cast<std::size_t>(m_size[source]);
    m_live -= static_cast<std::size_t>(m_size[target]);
    m_begin[target] = m_begin[source];
    m_size[target] = m_size[source];
  }

  /// the matrix as an Eigen sparse matrix (column major).
  Eigen::SparseMatrix<double> to_sparse() const
  {
    Eigen::SparseMatrix<double, Eigen::RowMajor> m(number_of_rows(), m_columns);
    m.reserve(static_cast<Eigen::Index>(m_live));
    for (Index r = 0; r < number_of_rows(); ++r) {
      m.startVec(r);
      for (Index k = 0; k < m_size[r]; ++k) m.insertBack(r, m_col[m_begin[r] + k]) = m_val[m_begin[r] + k];
    }
    m.finalize();
    return Eigen::SparseMatrix<double>(m);
  }

private:
  void compact()
  {
    std::vector<Index> col;
    std::vector<double> val;
    col.reserve(2 * m_live + 1024);
    val.reserve(2 * m_live + 1024);
    std::size_t live = 0;
    for (std::size_t r = 0; r < m_begin.size(); ++r) {
      const Index b = m_begin[r];
      m_begin[r] = static_cast<Index>(col.size());
      col.insert(col.end(), m_col.begin() + b, m_col.begin() + b + m_size[r]);
      val.insert(val.end(), m_val.begin() + b, m_val.begin() + b + m_size[r]);
      live += static_cast<std::size_t>(m_size[r]);
    }
    m_col.swap(col);
    m_val.swap(val);
    m_live = live;
  }

  Index m_columns = 0;
  std::vector<Index> m_begin, m_size, m_col;
  std::vector<double> m_val;
  std::size_t m_live = 0;
  std::vector<double> m_accumulator;
  std::vector<unsigned> m_stamp;
  unsigned m_current_stamp = 0;
  std::vector<Index> m_touched;
};

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTRINSIC_INTERNAL_SPARSE_ROW_MATRIX_H
