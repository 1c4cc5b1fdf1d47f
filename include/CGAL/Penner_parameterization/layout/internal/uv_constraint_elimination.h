// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_LAYOUT_INTERNAL_UV_CONSTRAINT_ELIMINATION_H
#define CGAL_PENNER_PARAMETERIZATION_LAYOUT_INTERNAL_UV_CONSTRAINT_ELIMINATION_H

#include <CGAL/Surface_mesh.h>
#include <CGAL/number_type_config.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <Eigen/Dense>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

/// The distinct uv values of a per-corner uv map (the OBJ's `vt`): corners of one vertex that meet
/// across an edge whose two uv images agree at both ends are one value; a seam edge separates them.
struct Uv_values
{
  std::vector<std::size_t> of_corner; ///< per halfedge: its value, or `none` on a border halfedge
  std::size_t count = 0;
  static constexpr std::size_t none = std::size_t(-1);
};

template <typename P, typename Corner_uv>
Uv_values group_uv_values(const CGAL::Surface_mesh<P>& mesh, const Corner_uv& uv)
{
  using Halfedge_index = typename CGAL::Surface_mesh<P>::Halfedge_index;
  std::vector<std::size_t> parent(mesh.num_halfedges());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  std::function<std::size_t(std::size_t)> find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  auto unite = [&](Halfedge_index a, Halfedge_index b) { parent[find(std::size_t(a))] = find(std::size_t(b)); };
  for (auto e : mesh.edges()) {
    if (mesh.is_border(e)) continue;
    const Halfedge_index h = mesh.halfedge(e), o = mesh.opposite(h);
    // source(h): prev(h) in face(h), o in face(o); target(h): h and prev(o)
    if (uv(mesh.prev(h)) == uv(o) && uv(h) == uv(mesh.prev(o))) {
      unite(mesh.prev(h), o);
      unite(h, mesh.prev(o));
    }
  }
  Uv_values values;
  values.of_corner.assign(mesh.num_halfedges(), Uv_values::none);
  std::vector<std::size_t> index_of_root(mesh.num_halfedges(), Uv_values::none);
  for (auto h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    std::size_t& index = index_of_root[find(std::size_t(h))];
    if (index == Uv_values::none) index = values.count++;
    values.of_corner[std::size_t(h)] = index;
  }
  return values;
}

/// A homogeneous linear constraint on the uv variables, `sum coefficient * x[variable] = 0`, where
/// variable `2 i + c` is coordinate c of uv value i.
using Sparse_row = std::vector<std::pair<std::size_t, double>>;

/// sorts a row by variable, adds up repeated variables and drops the zeros
inline void normalize_row(Sparse_row& row)
{
  std::sort(row.begin(), row.end());
  Sparse_row merged;
  for (const auto& entry : row) {
    if (!merged.empty() && merged.back().first == entry.first) merged.back().second += entry.second;
    else merged.push_back(entry);
  }
  double largest = 0.;
  for (const auto& entry : merged) largest = (std::max)(largest, std::abs(entry.second));
  // the rows have entries 0 and ±1 and the pivots are ±1 in practice, so the sums are exact; the
  // relative cut only removes the rounding left by an unusual fractional pivot
  merged.erase(std::remove_if(merged.begin(), merged.end(),
                              [&](const std::pair<std::size_t, double>& x) { return !(std::abs(x.second) > 1e-12 * largest); }),
               merged.end());
  row.swap(merged);
}

/// the rotation k (of k pi/2) that takes the edge vector (x0, y0) to (x1, y1): the seam rotation
/// read from a map whose sides agree up to rounding
inline int quarter_turns_between(double x0, double y0, double x1, double y1)
{
  return int(std::lround(std::atan2(x0 * y1 - y0 * x1, x0 * x1 + y0 * y1) / (CGAL_PI / 2))) & 3;
}

/// R^k (x, y), k quarter turns counter-clockwise
template <typename FT>
std::pair<FT, FT> rotate_quarter_turns(int k, const FT& x, const FT& y)
{
  switch (k & 3) {
  case 1: return {-y, x};
  case 2: return {-x, -y};
  case 3: return {y, -x};
  default: return {x, y};
  }
}

/// the rows `first - R^k second = 0` (u, then v) between two uv values of a seam end, R^k the
/// rotation by k quarter turns; variable `first_var + c` is coordinate c of `first`. The seam's
/// translation is what the caller adds (the integer-grid rows) or leaves out (kept as it is).
inline std::array<Sparse_row, 2> seam_end_rows(std::size_t first_var, std::size_t second_var, int k)
{
  k &= 3;
  const double c = k == 0 ? 1. : k == 2 ? -1. : 0., s = k == 1 ? 1. : k == 3 ? -1. : 0.;
  std::array<Sparse_row, 2> rows{Sparse_row{{first_var, 1.}}, Sparse_row{{first_var + 1, 1.}}};
  if (c != 0.) {
    rows[0].push_back({second_var, -c});
    rows[1].push_back({second_var + 1, -c});
  }
  if (s != 0.) {
    rows[0].push_back({second_var + 1, s});
    rows[1].push_back({second_var, -s});
  }
  return rows;
}

/// divides a row whose coefficients are all integers by their greatest common divisor
inline void divide_by_integer_gcd(Sparse_row& row)
{
  long long g = 0;
  for (const auto& entry : row) {
    const double c = std::abs(entry.second);
    if (c != std::floor(c) || c > 9e15) return;
    long long a = static_cast<long long>(c), b = g;
    while (b != 0) {
      const long long r = a % b;
      a = b;
      b = r;
    }
    g = a;
  }
  if (g > 1)
    for (auto& entry : row) entry.second /= double(g);
}

/// The null space of a set of homogeneous constraint rows on n variables, by exact sparse Gaussian
/// elimination: every eliminated variable is a combination of the free ones, x = N z. The rows of
/// the post-optimization have entries 0 and ±1 (seam rotations by k π/2, equal coordinates, pins),
/// so with ±1 pivots the elimination is exact and N stays as sparse as the constraints; a row that
/// reduces to 0 on the free variables is dependent on the earlier ones (the rank is revealed).
struct Constraint_elimination
{
  std::size_t variables = 0;
  std::size_t rank = 0;           ///< rows that eliminated a variable
  std::size_t dependent_rows = 0; ///< rows implied by earlier ones
  std::size_t inconsistent_rows = 0; ///< rows that reduced to a nonzero multiple of `never_pivot` alone
  std::vector<std::size_t> free_index; ///< per variable: its column in N, or `none` when eliminated
  Eigen::SparseMatrix<double> basis;   ///< N, variables x free variables
  static constexpr std::size_t none = std::size_t(-1);
};

/// With `unit_pivots`, a reduced row whose coefficients are integers is divided by their greatest
/// common divisor and a coefficient of ±1 is taken as its pivot whenever there is one, so that N has
/// integer entries when the rows do (the exact seams of `make_seams_exact()` need that); otherwise
/// the largest coefficient is the pivot. Both give the same null space.
/// `never_pivot`, when set, is a variable that stays free (the constant 1 of inhomogeneous rows).
inline Constraint_elimination eliminate_constraints(std::size_t variables, const std::vector<Sparse_row>& rows,
                                                    bool unit_pivots = false, std::size_t never_pivot = std::size_t(-1))
{
  Constraint_elimination result;
  result.variables = variables;
  // expression[p]: an eliminated variable in terms of free ones; users[j]: eliminated variables
  // whose expression holds the free variable j
  std::vector<Sparse_row> expression(variables);
  std::vector<char> eliminated(variables, 0);
  std::vector<std::vector<std::size_t>> users(variables);
  for (Sparse_row row : rows) {
    Sparse_row reduced;
    for (const auto& entry : row) {
      if (!eliminated[entry.first]) {
        reduced.push_back(entry);
        continue;
      }
      for (const auto& term : expression[entry.first]) reduced.emplace_back(term.first, entry.second * term.second);
    }
    normalize_row(reduced);
    if (reduced.empty()) {
      ++result.dependent_rows;
      continue;
    }
    if (unit_pivots) divide_by_integer_gcd(reduced);
    // the pivot: the largest coefficient (or a unit one), then the variable used by the fewest expressions
    auto weight = [&](std::size_t i) {
      if (reduced[i].first == never_pivot) return -1.;
      const double a = std::abs(reduced[i].second);
      return unit_pivots ? (a == 1. ? 2. : a > 1. ? 1. : 0.) : a;
    };
    std::size_t pivot = 0;
    for (std::size_t i = 1; i < reduced.size(); ++i) {
      const double a = weight(i), b = weight(pivot);
      if (a > b || (a == b && users[reduced[i].first].size() < users[reduced[pivot].first].size())) pivot = i;
    }
    if (weight(pivot) < 0.) {
      // the row reduced to the constant alone: c * 1 = 0, which no values satisfy
      ++result.inconsistent_rows;
      continue;
    }
    const std::size_t p = reduced[pivot].first;
    const double c = reduced[pivot].second;
    Sparse_row definition;
    for (std::size_t i = 0; i < reduced.size(); ++i)
      if (i != pivot) definition.emplace_back(reduced[i].first, -reduced[i].second / c);
    // substitute p in the expressions that hold it
    for (std::size_t user : users[p]) {
      Sparse_row& x = expression[user];
      double weight = 0.;
      Sparse_row updated;
      for (const auto& term : x) {
        if (term.first == p) weight += term.second;
        else updated.push_back(term);
      }
      if (weight == 0.) continue;
      for (const auto& term : definition) updated.emplace_back(term.first, weight * term.second);
      normalize_row(updated);
      for (const auto& term : updated) {
        auto& u = users[term.first];
        if (std::find(u.begin(), u.end(), user) == u.end()) u.push_back(user);
      }
      x.swap(updated);
    }
    users[p].clear();
    for (const auto& term : definition) users[term.first].push_back(p);
    expression[p] = std::move(definition);
    eliminated[p] = 1;
    ++result.rank;
  }
  result.free_index.assign(variables, Constraint_elimination::none);
  std::size_t columns = 0;
  for (std::size_t i = 0; i < variables; ++i)
    if (!eliminated[i]) result.free_index[i] = columns++;
  std::vector<Eigen::Triplet<double>> triplets;
  for (std::size_t i = 0; i < variables; ++i) {
    if (!eliminated[i]) {
      triplets.emplace_back(int(i), int(result.free_index[i]), 1.);
      continue;
    }
    for (const auto& term : expression[i]) triplets.emplace_back(int(i), int(result.free_index[term.first]), term.second);
  }
  result.basis.resize(int(variables), int(columns));
  result.basis.setFromTriplets(triplets.begin(), triplets.end());
  return result;
}


/// Assembles N^T H N and N^T g, the Newton system of the free variables, straight from per-element
/// blocks (a face's 6 x 6 Hessian on its uv variables), without forming H or the two sparse products.
/// Element k's variables are x_a = Σ_c T_k(a, c) z_c over the few free variables c its rows of N
/// reach, so its reduced block is T_k^T H_k T_k (dense and small: 6 x 6 when no variable of the
/// element is eliminated). The lower-triangle pattern of N^T H N is fixed (the elements and N do
/// not change), so every entry of every reduced block is given once the position in the value array
/// it adds to, and an assembly is a scatter.
class Reduced_system_assembly
{
public:
  using Sparse_matrix = Eigen::SparseMatrix<double>;

  /// `elements[k]`: the variables of element k (any count); `basis` = N
  Reduced_system_assembly(const std::vector<std::vector<std::size_t>>& elements, const Eigen::SparseMatrix<double>& basis)
  {
    const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = basis;
    const Eigen::Index m = basis.cols();
    // Each element's free columns and its term matrix T (variables x columns, row-major). Most
    // elements have free variables only: their columns are their variables' and T is the identity,
    // which is not stored (memory is what the set-up of a large mesh spends its time on).
    m_count_begin.assign(1, 0);
    m_columns_begin.assign(1, 0);
    m_terms_begin.assign(1, 0);
    m_identity.reserve(elements.size());
    std::vector<Index> columns;
    for (const std::vector<std::size_t>& vars : elements) {
      m_variables.insert(m_variables.end(), vars.begin(), vars.end());
      m_count_begin.push_back(m_variables.size());
      bool identity = true;
      columns.clear();
      for (std::size_t var : vars) {
        Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows, Eigen::Index(var));
        if (!it || it.value() != 1.) identity = false;
        for (; it; ++it) columns.push_back(Index(it.col()));
        if (!identity) break;
      }
      if (identity && columns.size() == vars.size()) {
        std::vector<Index> sorted = columns;
        std::sort(sorted.begin(), sorted.end());
        identity = std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
      } else {
        identity = false;
      }
      if (!identity) {
        columns.clear();
        for (std::size_t var : vars)
          for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows, Eigen::Index(var)); it; ++it)
            columns.push_back(Index(it.col()));
        std::sort(columns.begin(), columns.end());
        columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
        const std::size_t r = columns.size(), base = m_terms.size();
        m_terms.resize(base + vars.size() * r, 0.);
        for (std::size_t a = 0; a < vars.size(); ++a)
          for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows, Eigen::Index(vars[a])); it; ++it) {
            const std::size_t c = std::size_t(std::lower_bound(columns.begin(), columns.end(), Index(it.col())) - columns.begin());
            m_terms[base + a * r + c] += it.value();
          }
      }
      m_identity.push_back(identity ? 1 : 0);
      m_columns.insert(m_columns.end(), columns.begin(), columns.end());
      m_columns_begin.push_back(m_columns.size());
      m_terms_begin.push_back(m_terms.size());
    }
    // the pattern, column by column: the diagonal (for the shift) and every pair of one element
    std::vector<std::vector<Index>> pattern((std::size_t(m)));
    for (Eigen::Index c = 0; c < m; ++c) pattern[std::size_t(c)].push_back(Index(c));
    for (std::size_t k = 0; k < elements.size(); ++k)
      for (std::size_t i = m_columns_begin[k]; i < m_columns_begin[k + 1]; ++i)
        for (std::size_t j = i + 1; j < m_columns_begin[k + 1]; ++j) {
          const Index a = m_columns[i], b = m_columns[j];
          pattern[(std::min)(a, b)].push_back((std::max)(a, b));
        }
    Eigen::VectorXi sizes(m);
    for (Eigen::Index c = 0; c < m; ++c) {
      std::vector<Index>& column = pattern[std::size_t(c)];
      std::sort(column.begin(), column.end());
      column.erase(std::unique(column.begin(), column.end()), column.end());
      sizes[c] = int(column.size());
    }
    m_lower.resize(m, m);
    m_lower.reserve(sizes);
    for (Eigen::Index c = 0; c < m; ++c)
      for (Index row : pattern[std::size_t(c)]) m_lower.insert(Eigen::Index(row), c) = 0.;
    m_lower.makeCompressed();
    pattern.clear();
    // the value slot of every entry (i <= j) of every reduced block, in the order add() uses
    auto slot_of = [&](Index a, Index b) {
      const Index row = (std::max)(a, b), col = (std::min)(a, b);
      const int* begin = m_lower.innerIndexPtr() + m_lower.outerIndexPtr()[col];
      const int* end = m_lower.innerIndexPtr() + m_lower.outerIndexPtr()[col + 1];
      return Index(std::lower_bound(begin, end, int(row)) - m_lower.innerIndexPtr());
    };
    m_slots_begin.assign(1, 0);
    for (std::size_t k = 0; k < elements.size(); ++k) {
      for (std::size_t i = m_columns_begin[k]; i < m_columns_begin[k + 1]; ++i)
        for (std::size_t j = i; j < m_columns_begin[k + 1]; ++j) m_slots.push_back(slot_of(m_columns[i], m_columns[j]));
      m_slots_begin.push_back(m_slots.size());
    }
    m_diagonal.resize(std::size_t(m));
    for (Eigen::Index c = 0; c < m; ++c) m_diagonal[std::size_t(c)] = slot_of(Index(c), Index(c));
  }

  void clear(Eigen::VectorXd& gradient)
  {
    std::fill(m_lower.valuePtr(), m_lower.valuePtr() + m_lower.nonZeros(), 0.);
    gradient.setZero(m_lower.cols());
  }

  /// adds element k's gradient `g` and Hessian `h` (row-major, size count x count) on its variables
  void add(std::size_t k, const double* g, const double* h, Eigen::VectorXd& gradient)
  {
    add_gradient(k, g, gradient);
    const std::size_t count = m_count_begin[k + 1] - m_count_begin[k];
    const std::size_t r = m_columns_begin[k + 1] - m_columns_begin[k];
    const Index* slot = m_slots.data() + m_slots_begin[k];
    double* values = m_lower.valuePtr();
    if (m_identity[k]) { // T = I: the block itself
      for (std::size_t i = 0; i < count; ++i)
        for (std::size_t j = i; j < count; ++j) values[*slot++] += h[i * count + j];
      return;
    }
    // H T, then T^T (H T), of which the entries i <= j are scattered
    const double* t = m_terms.data() + m_terms_begin[k];
    m_ht.assign(count * r, 0.);
    for (std::size_t a = 0; a < count; ++a)
      for (std::size_t b = 0; b < count; ++b) {
        const double hab = h[a * count + b];
        if (hab == 0.) continue;
        for (std::size_t c = 0; c < r; ++c) m_ht[a * r + c] += hab * t[b * r + c];
      }
    for (std::size_t i = 0; i < r; ++i)
      for (std::size_t j = i; j < r; ++j) {
        double sum = 0.;
        for (std::size_t a = 0; a < count; ++a) sum += t[a * r + j] * m_ht[a * r + i];
        values[*slot++] += sum;
      }
  }

  /// adds element k's gradient `g` alone (T^T g; the matrix as it is)
  void add_gradient(std::size_t k, const double* g, Eigen::VectorXd& gradient) const
  {
    const std::size_t count = m_count_begin[k + 1] - m_count_begin[k];
    const Index* columns = m_columns.data() + m_columns_begin[k];
    if (m_identity[k]) {
      for (std::size_t a = 0; a < count; ++a) gradient[Eigen::Index(columns[a])] += g[a];
      return;
    }
    const std::size_t r = m_columns_begin[k + 1] - m_columns_begin[k];
    const double* t = m_terms.data() + m_terms_begin[k];
    for (std::size_t c = 0; c < r; ++c) {
      double sum = 0.;
      for (std::size_t a = 0; a < count; ++a) sum += t[a * r + c] * g[a];
      gradient[Eigen::Index(columns[c])] += sum;
    }
  }

  /// the lower triangle of N^T H N (every diagonal entry present)
  const Sparse_matrix& lower() const { return m_lower; }
  Sparse_matrix& lower() { return m_lower; }
  /// the position of diagonal entry c in the value array
  std::size_t diagonal_slot(std::size_t c) const { return std::size_t(m_diagonal[c]); }

private:
  using Index = std::uint32_t; // columns and value slots: a mesh has far fewer than 2^32
  std::vector<std::size_t> m_variables, m_count_begin; ///< each element's variables
  std::vector<Index> m_columns;                        ///< each element's free columns
  std::vector<std::size_t> m_columns_begin;
  std::vector<double> m_terms; ///< each element's T, row-major; empty for T = I
  std::vector<std::size_t> m_terms_begin;
  /// whether element k's T is the identity. Not to be told from an empty T: an element all of whose
  /// variables are fixed (a face of a small chart whose boundary edges are pinned, CGAL's fold and
  /// boeing) has no free column, hence an empty T too, and its block adds nothing
  std::vector<char> m_identity;
  std::vector<Index> m_slots, m_diagonal;
  std::vector<std::size_t> m_slots_begin;
  std::vector<double> m_ht; ///< scratch: H T of the element being added
  Sparse_matrix m_lower;
};

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_LAYOUT_INTERNAL_UV_CONSTRAINT_ELIMINATION_H
