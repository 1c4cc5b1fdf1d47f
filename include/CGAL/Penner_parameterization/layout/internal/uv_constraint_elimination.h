// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_LAYOUT_INTERNAL_UV_CONSTRAINT_ELIMINATION_H
#define CGAL_PENNER_PARAMETERIZATION_LAYOUT_INTERNAL_UV_CONSTRAINT_ELIMINATION_H

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <Eigen/Dense>
#include <cmath>
#include <cstddef>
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
  std::vector<std::size_t> free_index; ///< per variable: its column in N, or `none` when eliminated
  Eigen::SparseMatrix<double> basis;   ///< N, variables x free variables
  static constexpr std::size_t none = std::size_t(-1);
};

inline Constraint_elimination eliminate_constraints(std::size_t variables, const std::vector<Sparse_row>& rows)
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
    // the pivot: the largest coefficient, then the variable used by the fewest expressions
    std::size_t pivot = 0;
    for (std::size_t i = 1; i < reduced.size(); ++i) {
      const double a = std::abs(reduced[i].second), b = std::abs(reduced[pivot].second);
      if (a > b || (a == b && users[reduced[i].first].size() < users[reduced[pivot].first].size())) pivot = i;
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
/// blocks (a face's 6 x 6 Hessian on its uv variables), without forming H or the two sparse products:
/// the lower-triangle pattern of N^T H N is fixed (the elements and N do not change), so every block
/// entry is given once the position in the value array it adds to, and an assembly is a scatter.
class Reduced_system_assembly
{
public:
  using Sparse_matrix = Eigen::SparseMatrix<double>;

  /// `elements[k]`: the variables of element k (any count); `basis` = N
  Reduced_system_assembly(const std::vector<std::vector<std::size_t>>& elements, const Eigen::SparseMatrix<double>& basis)
  {
    const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = basis;
    const Eigen::Index m = basis.cols();
    m_terms_begin.assign(std::size_t(rows.rows()) + 1, 0);
    for (Eigen::Index i = 0; i < rows.rows(); ++i) {
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows, i); it; ++it)
        m_terms.emplace_back(std::size_t(it.col()), it.value());
      m_terms_begin[std::size_t(i) + 1] = m_terms.size();
    }
    // the pattern: every product of two terms of one element, and the diagonal (for the shift)
    std::size_t pairs = 0;
    for_each_pair(elements, [&](std::size_t, std::size_t, std::size_t, std::size_t, double) { ++pairs; });
    std::vector<Eigen::Triplet<double>> pattern;
    pattern.reserve(pairs + std::size_t(m));
    m_slot.reserve(pairs);
    m_weight.reserve(pairs);
    for (Eigen::Index c = 0; c < m; ++c) pattern.emplace_back(int(c), int(c), 0.);
    for_each_pair(elements, [&](std::size_t, std::size_t, std::size_t row, std::size_t col, double) {
      pattern.emplace_back(int(row), int(col), 0.);
    });
    m_lower.resize(m, m);
    m_lower.setFromTriplets(pattern.begin(), pattern.end());
    m_lower.makeCompressed();
    m_element_begin.push_back(0);
    std::size_t element = 0;
    for_each_pair(elements, [&](std::size_t k, std::size_t a, std::size_t row, std::size_t col, double weight) {
      while (element < k) {
        ++element;
        m_element_begin.push_back(m_slot.size());
      }
      (void)a;
      const int* begin = m_lower.innerIndexPtr() + m_lower.outerIndexPtr()[col];
      const int* end = m_lower.innerIndexPtr() + m_lower.outerIndexPtr()[col + 1];
      m_slot.push_back(std::size_t(std::lower_bound(begin, end, int(row)) - m_lower.innerIndexPtr()));
      m_weight.push_back(weight);
    });
    while (m_element_begin.size() <= elements.size()) m_element_begin.push_back(m_slot.size());
    m_diagonal.resize(std::size_t(m));
    for (Eigen::Index c = 0; c < m; ++c) {
      const int* begin = m_lower.innerIndexPtr() + m_lower.outerIndexPtr()[c];
      const int* end = m_lower.innerIndexPtr() + m_lower.outerIndexPtr()[c + 1];
      m_diagonal[std::size_t(c)] = std::size_t(std::lower_bound(begin, end, int(c)) - m_lower.innerIndexPtr());
    }
    m_elements = elements;
  }

  void clear(Eigen::VectorXd& gradient)
  {
    std::fill(m_lower.valuePtr(), m_lower.valuePtr() + m_lower.nonZeros(), 0.);
    gradient.setZero(m_lower.cols());
  }

  /// adds element k's gradient `g` and Hessian `h` (row-major, size count x count) on its variables
  void add(std::size_t k, const double* g, const double* h, Eigen::VectorXd& gradient)
  {
    const std::vector<std::size_t>& vars = m_elements[k];
    const std::size_t count = vars.size();
    for (std::size_t a = 0; a < count; ++a)
      for (std::size_t t = m_terms_begin[vars[a]]; t < m_terms_begin[vars[a] + 1]; ++t)
        gradient[Eigen::Index(m_terms[t].first)] += m_terms[t].second * g[a];
    // the same enumeration as in the constructor
    std::size_t slot = m_element_begin[k];
    double* values = m_lower.valuePtr();
    for (std::size_t a = 0; a < count; ++a)
      for (std::size_t b = 0; b < count; ++b) {
        const double hab = h[a * count + b];
        for (std::size_t s = m_terms_begin[vars[a]]; s < m_terms_begin[vars[a] + 1]; ++s)
          for (std::size_t t = m_terms_begin[vars[b]]; t < m_terms_begin[vars[b] + 1]; ++t) {
            if (m_terms[s].first < m_terms[t].first) continue;
            values[m_slot[slot]] += m_weight[slot] * hab;
            ++slot;
          }
      }
  }

  /// the lower triangle of N^T H N (every diagonal entry present)
  const Sparse_matrix& lower() const { return m_lower; }
  /// the position of diagonal entry c in the value array
  std::size_t diagonal_slot(std::size_t c) const { return m_diagonal[c]; }

private:
  template <typename F>
  void for_each_pair(const std::vector<std::vector<std::size_t>>& elements, const F& f) const
  {
    for (std::size_t k = 0; k < elements.size(); ++k) {
      const std::vector<std::size_t>& vars = elements[k];
      for (std::size_t a = 0; a < vars.size(); ++a)
        for (std::size_t b = 0; b < vars.size(); ++b)
          for (std::size_t s = m_terms_begin[vars[a]]; s < m_terms_begin[vars[a] + 1]; ++s)
            for (std::size_t t = m_terms_begin[vars[b]]; t < m_terms_begin[vars[b] + 1]; ++t) {
              if (m_terms[s].first < m_terms[t].first) continue;
              f(k, a, m_terms[s].first, m_terms[t].first, m_terms[s].second * m_terms[t].second);
            }
    }
  }

  std::vector<std::pair<std::size_t, double>> m_terms; ///< the rows of N, one after the other
  std::vector<std::size_t> m_terms_begin;
  std::vector<std::vector<std::size_t>> m_elements;
  std::vector<std::size_t> m_element_begin, m_slot, m_diagonal;
  std::vector<double> m_weight;
  Sparse_matrix m_lower;
};

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_LAYOUT_INTERNAL_UV_CONSTRAINT_ELIMINATION_H
