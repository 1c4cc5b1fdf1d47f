// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_LAYOUT_OPTIMIZE_PARAMETERIZATION_H
#define CGAL_PENNER_PARAMETERIZATION_LAYOUT_OPTIMIZE_PARAMETERIZATION_H

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/internal/compiled_library.h>
#include <CGAL/Penner_parameterization/layout/internal/symmetric_dirichlet.h>
#include <CGAL/Penner_parameterization/layout/internal/uv_constraint_elimination.h>
#include <CGAL/Penner_parameterization/layout/refined_mesh_property_maps.h>
#include <CGAL/Penner_parameterization/named_parameters.h>
#include <CGAL/Penner_parameterization/solver/internal/Fill_reducing_ordering.h>
#include <CGAL/Penner_parameterization/validation/measure_distortion.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationLayout
/// Options of `optimize_parameterization()` (paper appendix D; manual, section PennerOptimization).
template <typename P>
struct Uv_optimization_options
{
  using Mesh = CGAL::Surface_mesh<P>;
  using Edge_index = typename Mesh::Edge_index;
  using Vector_3 = CGAL::Epick::Vector_3;

  /// w_symDir and w_orient of eq. 18
  double symmetric_dirichlet_weight = 1e-3;
  double orientation_weight = 1.;
  /// the weight of a conformal (MIPS) term |J|² / det J per face, beside eq. 18's: it lowers the
  /// anisotropy of the map without regard to its scale (0: off, the paper's energy)
  double conformal_weight = 0.;
  /// p of the symmetric Dirichlet term, first and after a failure to converge
  int first_norm = 6;
  int fallback_norm = 2;
  /// Newton steps per norm (appendix D: 500)
  int max_iterations = 500;
  /// Newton steps in all, both norms together; 0: no cap but `max_iterations`. A cap is a
  /// deterministic budget, unlike `time_limit` (the pipeline sets one)
  int max_total_iterations = 0;
  /// Newton steps that reuse the last factorization of the Hessian (a solve instead of a
  /// factorization; the direction still descends, the matrix being positive definite) before the
  /// next one is made; 0: a factorization at every step (Newton's method)
  int reuse_factorization = 0;
  /// convergence: the Newton decrement -g.d below this times the energy
  double decrement_tolerance = 1e-9;
  /// ... unless the largest symmetric Dirichlet energy of a face fell by more than this share in the
  /// last step: the area-weighted energy can settle while the worst triangles still open up (0: the
  /// decrement alone decides). A decrement below 1e-12 times the energy always stops
  double worst_face_progress = 0.1;
  /// stop (keeping the map reached, valid) after this many seconds; 0: no limit
  double time_limit = 0.;
  /// per face (by `std::size_t(f)`): a 3D tangent direction of the cross field, which the
  /// orientation term aligns with the nearest uv axis; empty: the rotation of the start map's
  /// Jacobian in each face (then the term keeps the map's orientation and pulls towards isometry)
  std::vector<Vector_3> face_directions;
  /// edge -> `true` for the feature edges; empty: CGAL's `e:is_feature` property when present
  std::function<bool(Edge_index)> is_feature_edge;
  /// a feature or boundary edge whose uv image is within this angle (radians) of an axis stays on
  /// its iso-line exactly (constraint elimination); a misaligned feature edge gets an augmented
  /// Lagrangian term instead
  double alignment_tolerance = 1e-9;
  /// the augmented Lagrangian of the misaligned feature edges: penalty (times 1 / total 3D area)
  /// and the number of multiplier updates
  double soft_penalty = 100.;
  int multiplier_updates = 5;
  /// For an integer-grid map (`compute_integer_grid_map()`): the translation of every seam is kept
  /// as it is (the rows hold for both ends of a seam edge, not only for its vector), every aligned
  /// feature or boundary side keeps the value of its constant coordinate (not only the equality of
  /// its ends), and every corner of a pinned vertex keeps its uv; so integer translations, cones at
  /// integer points and walls on integer lines stay so.
  bool keep_translations = false;
  bool pin_aligned_lines = false;
  std::function<bool(typename CGAL::Surface_mesh<P>::Vertex_index)> is_pinned_vertex;
  /// per halfedge (`std::size_t(h)`): the rest shapes of the symmetric Dirichlet energy are these uv
  /// triangles instead of the 3D ones (a quantized map against its seamless map); empty: 3D
  std::vector<CGAL::Epick::Point_2> reference_uv;
};

/// \ingroup PkgPennerParameterizationLayout
/// What `optimize_parameterization()` did.
struct Uv_optimization_report
{
  enum class Stop
  {
    converged,          ///< the Newton decrement fell below the tolerance
    iteration_limit,    ///< `max_iterations` steps with both norms, or `max_total_iterations` in all
    time_limit,         ///< `time_limit` seconds
    line_search_failed, ///< no step decreased the energy without flipping a triangle
    not_run             ///< no face to optimize, or an error (see `message`)
  };
  Stop stop = Stop::not_run;
  std::string message;
  bool changed = false; ///< whether the uv map was written
  /// the constraint system: distinct uv values, variables (2 per value), free variables after
  /// the elimination, its rank, rows implied by others, and the rows by kind
  std::size_t uv_values = 0, variables = 0, free_variables = 0, rank = 0, dependent_rows = 0;
  /// pinned_values: one per chart (a component of faces joined across edges with equal uv on both sides)
  std::size_t seam_rows = 0, feature_rows = 0, boundary_rows = 0, pinned_values = 0, soft_rows = 0;
  /// boundary edges that are not on an axis: their end values are pinned
  std::size_t unaligned_boundary_edges = 0;
  /// the largest |row . uv| of the eliminated rows before and after (uv units): they are kept
  double max_constraint_residual_before = 0., max_constraint_residual_after = 0.;
  /// whether the start was made to satisfy the rows exactly (recomputed from the free variables)
  bool sanitized = false;
  /// the largest |row . uv| of the misaligned feature sides before and after
  double max_soft_residual_before = 0., max_soft_residual_after = 0.;
  /// Newton steps with the first norm and with the fallback norm; the norm of the last step
  int iterations_first_norm = 0, iterations_fallback_norm = 0, final_norm = 0;
  bool fell_back = false; ///< the first norm did not converge and the fallback norm ran
  /// steps whose length the largest flip-free step (Smith and Schaefer) cut below the Newton step
  std::size_t steps_limited_by_flips = 0;
  /// line-search trials refused: energy not decreased, or a triangle not positive by the exact predicate
  std::size_t refused_trials = 0;
  std::size_t regularized_steps = 0; ///< Newton systems that needed a diagonal shift
  std::size_t factorizations = 0;    ///< Cholesky factorizations, shifted ones included
  std::size_t reused_factorizations = 0; ///< steps whose direction came from an earlier factorization
  /// an unshifted factorization under the fill-reducing ordering did not give a descent direction,
  /// Eigen's own AMD ordering did, and the Hessian was factored with it from then on (manual,
  /// PennerOptimization)
  bool own_ordering_fallback = false;
  std::size_t multiplier_updates = 0;
  /// eq. 18 with the first norm at the start, and with the final norm at the start and at the end
  double energy_start = 0., energy_start_final_norm = 0., energy_end = 0.;
  /// the energy after each accepted step (with the norm of that step)
  std::vector<double> energy_history;
  std::vector<int> norm_history;
  Distortion_statistics quality_before, quality_after;
  double seconds = 0.;
  /// where the time went: energy derivatives and the reduced system, factorizations and solves,
  /// line searches
  double seconds_assembly = 0., seconds_factorization = 0., seconds_line_search = 0.;
};

inline const char* to_string(Uv_optimization_report::Stop s)
{
  switch (s) {
  case Uv_optimization_report::Stop::converged: return "converged";
  case Uv_optimization_report::Stop::iteration_limit: return "iteration_limit";
  case Uv_optimization_report::Stop::time_limit: return "time_limit";
  case Uv_optimization_report::Stop::line_search_failed: return "line_search_failed";
  case Uv_optimization_report::Stop::not_run: return "not_run";
  }
  return "unknown";
}

namespace internal {

/// the linear constraints of a uv map's structure, read from the map itself
struct Uv_constraint_rows
{
  std::vector<Sparse_row> kept; ///< eliminated: they hold as they do at the start
  std::vector<Sparse_row> soft; ///< misaligned feature sides: u_b - u_a = 0 (or v), augmented Lagrangian
  std::size_t seam = 0, feature = 0, boundary = 0, pinned = 0, unaligned_boundary = 0;
};

inline double row_value(const Sparse_row& row, const std::vector<double>& x)
{
  double value = 0.;
  for (const auto& entry : row) value += entry.second * x[entry.first];
  return value;
}

/// what `uv_constraint_rows()` keeps besides the structure (see `Uv_optimization_options`)
template <typename P>
struct Uv_row_kinds
{
  bool keep_translations = false, pin_aligned_lines = false;
  std::function<bool(typename CGAL::Surface_mesh<P>::Vertex_index)> is_pinned_vertex;
};

template <typename P, typename Corner_uv, typename Is_feature>
Uv_constraint_rows uv_constraint_rows(const CGAL::Surface_mesh<P>& mesh, const Corner_uv& uv, const Uv_values& values,
                                      const Is_feature& is_feature, double alignment_tolerance,
                                      const Uv_row_kinds<P>& kinds = Uv_row_kinds<P>())
{
  using Halfedge_index = typename CGAL::Surface_mesh<P>::Halfedge_index;
  Uv_constraint_rows rows;
  auto var = [&](Halfedge_index h, int c) { return 2 * values.of_corner[std::size_t(h)] + std::size_t(c); };

  // One pinned value per chart, the first corner reached: a chart is a component of faces joined
  // across edges whose uv agrees on both sides. The seam rows relate the edge vectors of the two
  // sides, not their positions, so each chart can move by a translation that changes no face and no
  // row (the charts of a feature-aligned map are apart in uv); it must be pinned, or the Hessian is
  // singular.
  auto joined = [&](Halfedge_index k) {
    const Halfedge_index o = mesh.opposite(k);
    return values.of_corner[std::size_t(mesh.prev(k))] == values.of_corner[std::size_t(o)] &&
           values.of_corner[std::size_t(k)] == values.of_corner[std::size_t(mesh.prev(o))];
  };
  std::vector<char> seen(mesh.num_faces(), 0);
  for (auto f : mesh.faces()) {
    if (seen[std::size_t(f)]) continue;
    const Halfedge_index h = mesh.halfedge(f);
    rows.kept.push_back({{var(h, 0), 1.}});
    rows.kept.push_back({{var(h, 1), 1.}});
    ++rows.pinned;
    std::vector<typename CGAL::Surface_mesh<P>::Face_index> stack{f};
    seen[std::size_t(f)] = 1;
    while (!stack.empty()) {
      const auto g = stack.back();
      stack.pop_back();
      for (Halfedge_index k : CGAL::halfedges_around_face(mesh.halfedge(g), mesh)) {
        const Halfedge_index o = mesh.opposite(k);
        if (mesh.is_border(o) || seen[std::size_t(mesh.face(o))] || !joined(k)) continue;
        seen[std::size_t(mesh.face(o))] = 1;
        stack.push_back(mesh.face(o));
      }
    }
  }

  // feature and boundary sides: the edge stays on its iso-line, u_b = u_a for a vertical image
  std::vector<Sparse_row> unaligned_boundary_pins;
  for (auto e : mesh.edges()) {
    const bool border = mesh.is_border(e), feature = is_feature(e);
    if (!border && !feature) continue;
    for (Halfedge_index h : {mesh.halfedge(e), mesh.opposite(mesh.halfedge(e))}) {
      if (mesh.is_border(h)) continue;
      const auto a = uv(mesh.prev(h)), b = uv(h);
      const double dx = b.x() - a.x(), dy = b.y() - a.y();
      const double quarter = CGAL_PI / 2, angle = std::atan2(dy, dx);
      const double error = std::abs(angle - quarter * std::round(angle / quarter));
      const int c = std::abs(dx) <= std::abs(dy) ? 0 : 1;
      Sparse_row row{{var(h, c), 1.}, {var(mesh.prev(h), c), -1.}};
      if (error <= alignment_tolerance) {
        if (kinds.pin_aligned_lines) {
          rows.kept.push_back({{var(h, c), 1.}});
          rows.kept.push_back({{var(mesh.prev(h), c), 1.}});
        } else {
          rows.kept.push_back(row);
        }
        ++(feature ? rows.feature : rows.boundary);
      } else if (feature) {
        rows.soft.push_back(row);
      } else {
        ++rows.unaligned_boundary;
        for (Halfedge_index k : {h, mesh.prev(h)})
          for (int d = 0; d < 2; ++d) unaligned_boundary_pins.push_back({{var(k, d), 1.}});
      }
    }
  }
  rows.kept.insert(rows.kept.end(), unaligned_boundary_pins.begin(), unaligned_boundary_pins.end());

  // seams: the image in face(opposite h) is that in face(h) rotated by k pi/2, k read from the map;
  // the translation is free, the rotation exact (entries 0 and ±1), which keeps the cone angles
  for (auto e : mesh.edges()) {
    if (mesh.is_border(e)) continue;
    const Halfedge_index h = mesh.halfedge(e), o = mesh.opposite(h);
    const Halfedge_index a0 = mesh.prev(h), b0 = h, a1 = o, b1 = mesh.prev(o);
    if (values.of_corner[std::size_t(a0)] == values.of_corner[std::size_t(a1)] &&
        values.of_corner[std::size_t(b0)] == values.of_corner[std::size_t(b1)])
      continue;
    const double x0 = uv(b0).x() - uv(a0).x(), y0 = uv(b0).y() - uv(a0).y();
    const double x1 = uv(b1).x() - uv(a1).x(), y1 = uv(b1).y() - uv(a1).y();
    const int k = quarter_turns_between(x0, y0, x1, y1);
    const double c = k == 0 ? 1. : k == 2 ? -1. : 0., s = k == 1 ? 1. : k == 3 ? -1. : 0.;
    // (b1 - a1) - R_k (b0 - a0) = 0, R_k = [c -s; s c]
    Sparse_row u{{var(b1, 0), 1.}, {var(a1, 0), -1.}}, v{{var(b1, 1), 1.}, {var(a1, 1), -1.}};
    if (c != 0.) {
      u.insert(u.end(), {{var(b0, 0), -c}, {var(a0, 0), c}});
      v.insert(v.end(), {{var(b0, 1), -c}, {var(a0, 1), c}});
    }
    if (s != 0.) {
      u.insert(u.end(), {{var(b0, 1), s}, {var(a0, 1), -s}});
      v.insert(v.end(), {{var(b0, 0), -s}, {var(a0, 0), s}});
    }
    if (kinds.keep_translations) {
      // b1 = R_k b0 + t and a1 = R_k a0 + t with t kept: the rows on both ends
      for (const auto& ends : {std::make_pair(b1, b0), std::make_pair(a1, a0)})
        for (Sparse_row& row : seam_end_rows(var(ends.first, 0), var(ends.second, 0), k)) {
          normalize_row(row);
          rows.kept.push_back(row);
        }
    } else {
      normalize_row(u);
      normalize_row(v);
      rows.kept.push_back(u);
      rows.kept.push_back(v);
    }
    ++rows.seam;
  }
  if (kinds.is_pinned_vertex)
    for (auto h : mesh.halfedges()) {
      if (mesh.is_border(h) || !kinds.is_pinned_vertex(mesh.target(h))) continue;
      rows.kept.push_back({{var(h, 0), 1.}});
      rows.kept.push_back({{var(h, 1), 1.}});
    }
  return rows;
}

/// The Newton solver of the reduced system: Eigen's simplicial LDL^T, analyzed once (the pattern is
/// fixed), on the matrix permuted by CHOLMOD's better of AMD and METIS (`Fill_reducing_ordering`) when
/// it has at least `Fill_reducing_ordering::min_rows` rows, with Eigen's AMD otherwise. Where the
/// factor takes at least `Fill_reducing_ordering::supernodal_flops` operations (maps of more than
/// about 100,000 faces), CHOLMOD's supernodal LL^T of the permuted matrix comes first, and the
/// LDL^T only when the Hessian, semidefinite up to rounding, has no LL^T.
/// Measured on fandisk's map (12,335 free variables) Eigen factors in 55 ms, CHOLMOD's simplicial
/// LDL^T in 70 ms, and CHOLMOD's supernodal LL^T in 72 ms with Debian's reference BLAS, which moreover
/// fails on the (projected, hence only semidefinite up to rounding) Hessian at almost every step and
/// needs a second, shifted factorization. On the map of a 92,000-face noisy sphere (75,724 free
/// variables) METIS halves the factor's operations, and Eigen factors in 0.35-0.45 s instead of
/// 1.05-1.25 s with its own AMD ordering (manual, section PennerOptimization).
/// The Hessian is semidefinite up to rounding, and the ordering decides where the rounding leaves
/// negative pivots: on some maps the METIS order gives a direction that does not descend where AMD's
/// gives one, at almost every step. A caller may therefore switch to AMD (`use_own_ordering()`) and
/// back (`use_fill_reducing_ordering()`); each switch costs a symbolic analysis and frees the other
/// factor.
class Uv_newton_solver
{
public:
  using Sparse_matrix = Eigen::SparseMatrix<double>;
  /// factors the lower triangle `lower` (its pattern fixed after the first call); false on failure
  bool factor(const Sparse_matrix& lower)
  {
    if (!m_analyzed) {
      m_ordering.compute(lower);
      m_analyzed = true;
    }
    if (permuted()) {
      m_ordering.permute(lower, m_permuted);
#ifdef CGAL_PENNER_HAS_CHOLMOD
      // a semidefinite Hessian (up to rounding) may have no LL^T: then LDL^T under the same ordering,
      // and after two such failures LDL^T only, so that a map whose Hessians have none does not pay
      // for a failed factorization at every step
      m_supernodal_factored = false;
      if (m_ordering.prefers_supernodal() && m_supernodal_failures < 2) {
        if (!m_supernodal_solver) {
          m_supernodal_solver = std::make_unique<Supernodal_solver>();
          m_supernodal_solver->cholmod().print = 0;
          m_supernodal_solver->cholmod().nmethods = 1;
          m_supernodal_solver->cholmod().method[0].ordering = CHOLMOD_NATURAL; // the rows arrive permuted
          m_supernodal_solver->analyzePattern(m_permuted);
        }
        m_supernodal_solver->factorize(m_permuted);
        m_supernodal_factored = m_supernodal_solver->info() == Eigen::Success;
        if (m_supernodal_factored) {
          m_permuted_solver.reset(); // one factor at a time: the LDL^T of an earlier failure goes
          return true;
        }
        ++m_supernodal_failures;
        m_supernodal_solver.reset(); // a failed numeric factorization may leave the analysis unusable
      }
#endif
      if (!m_permuted_solver) {
        m_permuted_solver = std::make_unique<Permuted_solver>();
        m_permuted_solver->analyzePattern(m_permuted);
      }
      m_permuted_solver->factorize(m_permuted);
      return m_permuted_solver->info() == Eigen::Success;
    }
    if (!m_own_solver) {
      m_own_solver = std::make_unique<Own_solver>();
      m_own_solver->analyzePattern(lower);
    }
    m_own_solver->factorize(lower);
    return m_own_solver->info() == Eigen::Success;
  }
  /// solves with the last factorization; false if there is none or it failed
  bool solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x)
  {
    if (!permuted()) {
      if (!m_own_solver) return false;
      x = m_own_solver->solve(rhs);
      return m_own_solver->info() == Eigen::Success && x.allFinite();
    }
#ifdef CGAL_PENNER_HAS_CHOLMOD
    if (m_supernodal_factored) return m_ordering.solve(*m_supernodal_solver, rhs, x);
#endif
    return m_permuted_solver && m_ordering.solve(*m_permuted_solver, rhs, x);
  }

  /// from the next `factor()` on, factors with Eigen's own AMD ordering; false (and nothing changes)
  /// when it already does (below `Fill_reducing_ordering::min_rows`, or after an earlier call) or
  /// before the first `factor()`
  bool use_own_ordering()
  {
    if (!permuted()) return false;
    m_own_ordering = true;
    m_permuted_solver.reset();
#ifdef CGAL_PENNER_HAS_CHOLMOD
    m_supernodal_solver.reset();
    m_supernodal_factored = false;
#endif
    return true;
  }
  /// undoes `use_own_ordering()`; false (and nothing changes) when there is nothing to undo
  bool use_fill_reducing_ordering()
  {
    if (!m_own_ordering) return false;
    m_own_ordering = false;
    m_own_solver.reset();
    return true;
  }
  /// whether the factorizations are under the fill-reducing ordering (false before the first `factor()`)
  bool permuted() const { return m_analyzed && m_ordering.active() && !m_own_ordering; }
  /// whether the last factorization is CHOLMOD's supernodal LL^T
  bool supernodal_factored() const
  {
#ifdef CGAL_PENNER_HAS_CHOLMOD
    return m_supernodal_factored;
#else
    return false;
#endif
  }
  /// whether the LDL^T under the fill-reducing ordering is held: after a supernodal factorization
  /// failed, until the next one succeeds (the two factors are never both held)
  bool holds_permuted_ldlt() const { return bool(m_permuted_solver); }
  /// `Fill_reducing_ordering::set_supernodal_flops()` of the ordering; before the first `factor()`
  void set_supernodal_flops(double flops) { m_ordering.set_supernodal_flops(flops); }

private:
  using Own_solver = Eigen::SimplicialLDLT<Sparse_matrix>; // with Eigen's AMD ordering
  using Permuted_solver = Eigen::SimplicialLDLT<Sparse_matrix, Eigen::Lower, Eigen::NaturalOrdering<int>>;
  // created at the first factorization under their ordering, released when the other one takes over
  // (the solvers are not copyable)
  std::unique_ptr<Own_solver> m_own_solver;
  std::unique_ptr<Permuted_solver> m_permuted_solver;
#ifdef CGAL_PENNER_HAS_CHOLMOD
  // above `Fill_reducing_ordering::supernodal_flops`, CHOLMOD's supernodal LL^T on the permuted matrix
  using Supernodal_solver = Eigen::CholmodSupernodalLLT<Sparse_matrix, Eigen::Lower>;
  std::unique_ptr<Supernodal_solver> m_supernodal_solver;
  bool m_supernodal_factored = false; // the last factorization is the supernodal one
  int m_supernodal_failures = 0;
#endif
  Fill_reducing_ordering m_ordering;
  Sparse_matrix m_permuted;
  bool m_analyzed = false, m_own_ordering = false;
};

} // namespace internal

/// \ingroup PkgPennerParameterizationLayout
/// improves the shape of a seamless uv map (paper appendix D): minimizes eq. 18,
/// w_symDir E^p_symDir + w_orient E_orient, over the uv values of `mesh` by Newton's method, with
/// the map's structure kept exactly by constraint elimination:
///
/// - **seams**: across each seam edge the two uv images stay related by the same rotation k π/2 (k
///   read from the map; the translation is free), so the cone angles stay as they are;
/// - **features and boundary**: each feature or boundary edge side whose image is on an iso-line
///   (within `alignment_tolerance`) stays on it, u (or v) equal at both ends; misaligned feature
///   sides get an augmented Lagrangian term that pulls them towards an iso-line;
/// - **one pinned uv value per chart** (faces joined across edges whose uv agrees on both sides): the
///   rows leave every chart free to translate, so that the Hessian is regular only with the pins.
///
/// E^p_symDir is the area-weighted sum of e_f^p, e_f = σ1² + σ2² + σ1⁻² + σ2⁻² (Smith and Schaefer
/// 2015; 4 for an isometry), measured after scaling the uv map to the 3D area as
/// `measure_distortion()` does; E_orient is the area-weighted |J_f - T_f|², T_f the rotation that
/// takes the face's cross-field direction to the nearest uv axis (Bommes et al. 2009). The Newton
/// system uses the symmetric Dirichlet Hessian projected to positive semidefinite, with a diagonal
/// shift that grows tenfold until the direction descends. The line search starts from the largest
/// step that keeps every uv triangle positive (Smith and Schaefer's quadratic per face), halves it
/// until the energy decreases, and accepts a step only when every uv triangle of the result is
/// positive by `CGAL::orientation` (exact predicate). With p = `first_norm` (6) the maximum
/// distortion drops fastest; when it does not converge within `max_iterations`, p = `fallback_norm`
/// (2) continues from the map reached.
///
/// \param mesh a triangle mesh, typically the refined mesh of `compute_seamless_layout()` or of the
///        pipeline
/// \param uv a read-write property map, halfedge -> `Epick::Point_2`, the uv of `target(h)` in
///        `face(h)` (`halfedge_uv_map()`); every face must be positive at the start
/// \param options the weights, norms, budgets and constraints (`Uv_optimization_options`)
/// \returns what was done; the map is changed only when a step was accepted (`changed`)
/// \throws std::invalid_argument when a face is not a triangle or a uv triangle is not positive
template <typename P, typename UVMap>
Uv_optimization_report optimize_parameterization(const CGAL::Surface_mesh<P>& mesh, UVMap uv,
                                                 const Uv_optimization_options<P>& options)
{
  using Mesh = CGAL::Surface_mesh<P>;
  using Halfedge_index = typename Mesh::Halfedge_index;
  using Point_2 = CGAL::Epick::Point_2;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto elapsed = [&]() { return std::chrono::duration<double>(Clock::now() - start).count(); };
  Uv_optimization_report report;

  std::vector<Point_2> corner(mesh.num_halfedges(), Point_2(0., 0.));
  for (auto f : mesh.faces()) {
    if (mesh.degree(f) != 3)
      throw std::invalid_argument("optimize_parameterization: face " + std::to_string(std::size_t(f)) + " is not a triangle");
    for (Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const auto& w = get(uv, h);
      corner[std::size_t(h)] = Point_2(CGAL::to_double(w.x()), CGAL::to_double(w.y()));
    }
    const Halfedge_index h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    if (CGAL::orientation(corner[std::size_t(h0)], corner[std::size_t(h1)], corner[std::size_t(h2)]) != CGAL::POSITIVE)
      throw std::invalid_argument("optimize_parameterization: uv triangle " + std::to_string(std::size_t(f)) +
                                  " is not positive; the start map must be valid");
  }
  report.quality_before = measure_distortion(mesh, uv);
  report.quality_after = report.quality_before;
  if (mesh.number_of_faces() == 0) {
    report.message = "no face";
    return report;
  }
  auto corner_uv = [&](Halfedge_index h) -> const Point_2& { return corner[std::size_t(h)]; };

  // the constraint structure and its null space
  const internal::Uv_values values = internal::group_uv_values(mesh, corner_uv);
  std::function<bool(typename Mesh::Edge_index)> is_feature = options.is_feature_edge;
  if (!is_feature) {
    bool found = false;
    const auto map = internal::find_feature_property<typename Mesh::Edge_index, bool>(mesh, Feature_property_names::feature, found);
    if (found) is_feature = [map](typename Mesh::Edge_index e) { return bool(get(map, e)); };
    else is_feature = [](typename Mesh::Edge_index) { return false; };
  }
  internal::Uv_row_kinds<P> kinds;
  kinds.keep_translations = options.keep_translations;
  kinds.pin_aligned_lines = options.pin_aligned_lines;
  kinds.is_pinned_vertex = options.is_pinned_vertex;
  const internal::Uv_constraint_rows rows =
    internal::uv_constraint_rows(mesh, corner_uv, values, is_feature, options.alignment_tolerance, kinds);
  const std::size_t n = 2 * values.count;
  const internal::Constraint_elimination elimination = internal::eliminate_constraints(n, rows.kept);
  report.uv_values = values.count;
  report.variables = n;
  report.free_variables = std::size_t(elimination.basis.cols());
  report.rank = elimination.rank;
  report.dependent_rows = elimination.dependent_rows;
  report.seam_rows = 2 * rows.seam;
  report.feature_rows = rows.feature;
  report.boundary_rows = rows.boundary;
  report.pinned_values = rows.pinned;
  report.soft_rows = rows.soft.size();
  report.unaligned_boundary_edges = rows.unaligned_boundary;

  std::vector<double> x0(n, 0.);
  for (auto h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    const std::size_t i = values.of_corner[std::size_t(h)];
    x0[2 * i] = corner[std::size_t(h)].x();
    x0[2 * i + 1] = corner[std::size_t(h)].y();
  }
  for (const internal::Sparse_row& row : rows.kept)
    if (row.size() > 1) report.max_constraint_residual_before = (std::max)(report.max_constraint_residual_before, std::abs(internal::row_value(row, x0)));
  for (const internal::Sparse_row& row : rows.soft)
    report.max_soft_residual_before = (std::max)(report.max_soft_residual_before, std::abs(internal::row_value(row, x0)));
  // Sanitization: the map satisfies the rows only to its rounding (about 1e-13 uv units). The steps
  // keep that residual as it is, but the seam check measures an angle, the residual over the edge's
  // length, which grows where the optimization shortens an edge (CGAL's camel: 6e-11 became 1.9e-10).
  // The start is therefore made to satisfy the rows exactly: every variable that the rows without
  // the pins determine is recomputed from the free ones (paper section 8 calls this sanitization),
  // unless that makes a uv triangle non-positive.
  {
    std::vector<internal::Sparse_row> structure;
    for (const internal::Sparse_row& row : rows.kept)
      if (row.size() > 1) structure.push_back(row);
    const internal::Constraint_elimination exact = internal::eliminate_constraints(n, structure);
    Eigen::VectorXd w(exact.basis.cols());
    for (std::size_t i = 0; i < n; ++i)
      if (exact.free_index[i] != internal::Constraint_elimination::none) w[Eigen::Index(exact.free_index[i])] = x0[i];
    const Eigen::VectorXd xs = exact.basis * w;
    bool positive = true;
    for (auto f : mesh.faces()) {
      const Halfedge_index h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
      auto point = [&](Halfedge_index h) {
        const std::size_t i = values.of_corner[std::size_t(h)];
        return Point_2(xs[Eigen::Index(2 * i)], xs[Eigen::Index(2 * i + 1)]);
      };
      if (CGAL::orientation(point(h0), point(h1), point(h2)) != CGAL::POSITIVE) {
        positive = false;
        break;
      }
    }
    if (positive) {
      for (std::size_t i = 0; i < n; ++i) x0[i] = xs[Eigen::Index(i)];
      report.sanitized = true;
    }
  }
  report.max_constraint_residual_after = 0.;
  for (const internal::Sparse_row& row : rows.kept)
    if (row.size() > 1) report.max_constraint_residual_after = (std::max)(report.max_constraint_residual_after, std::abs(internal::row_value(row, x0)));
  report.max_soft_residual_after = report.max_soft_residual_before;
  if (report.free_variables == 0) {
    report.stop = Uv_optimization_report::Stop::converged;
    report.message = "every uv value is fixed by the constraints";
    report.seconds = elapsed();
    return report;
  }

  // the faces: rest shapes in the 3D plane scaled to the uv area (the energy is not scale-invariant
  // and the scale of a seamless map is free: measure_distortion() scales the same way)
  std::vector<std::array<std::size_t, 3>> face_values;
  std::vector<internal::Uv_energy_face> faces;
  face_values.reserve(mesh.number_of_faces());
  faces.reserve(mesh.number_of_faces());
  std::vector<typename Mesh::Face_index> face_of;
  double area_3d = 0., area_uv = 0.;
  for (auto f : mesh.faces()) {
    const Halfedge_index h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    const Point_2 &a = corner_uv(h0), &b = corner_uv(h1), &c = corner_uv(h2);
    area_uv += ((b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y())) / 2;
    face_values.push_back({values.of_corner[std::size_t(h0)], values.of_corner[std::size_t(h1)], values.of_corner[std::size_t(h2)]});
    face_of.push_back(f);
  }
  // the six uv values of face i in `values` (a vector of all of them, x or a step): u0 u1 u2 v0 v1
  // v2, the layout of face_energy()
  auto gather = [&](const auto& values, std::size_t i, double out[6]) {
    for (int a = 0; a < 3; ++a) {
      const std::size_t v = face_values[i][std::size_t(a)];
      out[a] = values[2 * v];
      out[3 + a] = values[2 * v + 1];
    }
  };
  std::vector<std::array<std::array<double, 3>, 3>> points(face_of.size());
  const bool reference = options.reference_uv.size() == mesh.num_halfedges();
  for (std::size_t i = 0; i < face_of.size(); ++i) {
    int k = 0;
    for (Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(face_of[i]), mesh)) {
      if (reference) {
        const Point_2& q = options.reference_uv[std::size_t(h)];
        points[i][k++] = {q.x(), q.y(), 0.};
        continue;
      }
      const P& q = mesh.point(mesh.target(h));
      points[i][k++] = {CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())};
    }
    const double e1[3] = {points[i][1][0] - points[i][0][0], points[i][1][1] - points[i][0][1], points[i][1][2] - points[i][0][2]};
    const double e2[3] = {points[i][2][0] - points[i][0][0], points[i][2][1] - points[i][0][1], points[i][2][2] - points[i][0][2]};
    const double cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2], cz = e1[0] * e2[1] - e1[1] * e2[0];
    area_3d += std::sqrt(cx * cx + cy * cy + cz * cz) / 2;
  }
  if (!(area_3d > 0.) || !(area_uv > 0.)) {
    report.message = "the mesh or its uv map has no area";
    return report;
  }
  // 3D lengths divided by `scale` give the uv scale of the map
  const double scale = std::sqrt(area_3d / area_uv);
  faces.resize(face_of.size());
  for (std::size_t i = 0; i < face_of.size(); ++i) {
    double p[3][3];
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) p[a][c] = points[i][a][c];
    const double twice_area = internal::set_face_rest_shape(faces[i], p, scale);
    faces[i].weight = twice_area / 2 / area_3d;
    if (!(faces[i].weight > 0.)) continue;
    // the orientation target: the field direction (or the start map's rotation) to the nearest axis
    double x6[6];
    gather(x0, i, x6);
    const Eigen::Vector4d j = internal::face_jacobian(faces[i], x6);
    double rotation = std::atan2(j[2] - j[1], j[0] + j[3]); // the closest rotation to J
    const std::size_t fi = std::size_t(face_of[i]);
    if (fi < options.face_directions.size()) {
      const auto& d = options.face_directions[fi];
      // the frame of set_face_rest_shape(): x along p1 - p0, y = n x x, both of unit length
      const double e1[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
      const double e2[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
      const double nz[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
      const double ey[3] = {nz[1] * e1[2] - nz[2] * e1[1], nz[2] * e1[0] - nz[0] * e1[2], nz[0] * e1[1] - nz[1] * e1[0]};
      const double lx = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
      const double ly = std::sqrt(ey[0] * ey[0] + ey[1] * ey[1] + ey[2] * ey[2]);
      const double dx = (d.x() * e1[0] + d.y() * e1[1] + d.z() * e1[2]) / lx;
      const double dy = (d.x() * ey[0] + d.y() * ey[1] + d.z() * ey[2]) / ly;
      if (dx != 0. || dy != 0.) {
        const double phi = std::atan2(dy, dx); // in the face frame of set_face_rest_shape()
        const double image = std::atan2(j[2] * std::cos(phi) + j[3] * std::sin(phi), j[0] * std::cos(phi) + j[1] * std::sin(phi));
        rotation = CGAL_PI / 2 * std::round(image / (CGAL_PI / 2)) - phi;
      }
    }
    faces[i].target[0] = std::cos(rotation);
    faces[i].target[1] = -std::sin(rotation);
    faces[i].target[2] = std::sin(rotation);
    faces[i].target[3] = std::cos(rotation);
  }

  const std::size_t m = report.free_variables;
  const double penalty = options.soft_penalty / area_3d;
  std::vector<double> multiplier(rows.soft.size(), 0.);

  // the energy at x; `worst`, when given, gets the largest symmetric Dirichlet energy of a face
  auto energy_at = [&](const std::vector<double>& x, const internal::Uv_energy_weights& w, double* worst = nullptr) {
    double total = 0.;
    if (worst) *worst = 0.;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      double x6[6], distortion = 0.;
      gather(x, i, x6);
      total += internal::face_energy(faces[i], x6, w, nullptr, nullptr, true, worst ? &distortion : nullptr);
      if (!std::isfinite(total)) return total;
      if (worst) *worst = (std::max)(*worst, distortion);
    }
    for (std::size_t r = 0; r < rows.soft.size(); ++r) {
      const double c = internal::row_value(rows.soft[r], x);
      total += multiplier[r] * c + 0.5 * penalty * c * c;
    }
    return total;
  };
  auto all_positive = [&](const std::vector<double>& x) {
    for (std::size_t i = 0; i < faces.size(); ++i) {
      double x6[6];
      gather(x, i, x6);
      if (CGAL::orientation(Point_2(x6[0], x6[3]), Point_2(x6[1], x6[4]), Point_2(x6[2], x6[5])) != CGAL::POSITIVE)
        return false;
    }
    return true;
  };
  // x = x0 + N z, evaluated afresh so that every iterate keeps the rows exactly as x0 does
  auto map_of = [&](const Eigen::VectorXd& z, std::vector<double>& x) {
    const Eigen::VectorXd dx = elimination.basis * z;
    x.resize(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = x0[i] + dx[Eigen::Index(i)];
  };

  // the elements of the Newton system: the faces with an area (6 variables), the soft rows
  std::vector<std::vector<std::size_t>> elements;
  std::vector<std::size_t> element_face;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (!(faces[i].weight > 0.)) continue;
    const auto& v = face_values[i];
    elements.push_back({2 * v[0], 2 * v[1], 2 * v[2], 2 * v[0] + 1, 2 * v[1] + 1, 2 * v[2] + 1});
    element_face.push_back(i);
  }
  for (const internal::Sparse_row& row : rows.soft) {
    elements.emplace_back();
    for (const auto& entry : row) elements.back().push_back(entry.first);
  }
  internal::Reduced_system_assembly assembly(elements, elimination.basis);

  internal::Uv_energy_weights weights;
  weights.symmetric_dirichlet = options.symmetric_dirichlet_weight;
  weights.orientation = options.orientation_weight;
  weights.conformal = options.conformal_weight;
  // the reduced gradient, and with `hessian` the reduced projected Hessian, at x
  std::vector<double> x;
  auto assemble = [&](bool hessian, Eigen::VectorXd& gz) {
    if (hessian) assembly.clear(gz);
    else gz.setZero(Eigen::Index(m));
    std::vector<double> hs, gs;
    for (std::size_t k = 0; k < element_face.size(); ++k) {
      const std::vector<std::size_t>& vars = elements[k];
      double x6[6];
      for (int a = 0; a < 6; ++a) x6[a] = x[vars[std::size_t(a)]];
      Eigen::Matrix<double, 6, 1> g;
      Eigen::Matrix<double, 6, 6> h; // symmetric: its column-major array is also the row-major one add() reads
      internal::face_energy(faces[element_face[k]], x6, weights, &g, hessian ? &h : nullptr);
      if (hessian) assembly.add(k, g.data(), h.data(), gz);
      else assembly.add_gradient(k, g.data(), gz);
    }
    for (std::size_t r = 0; r < rows.soft.size(); ++r) {
      const internal::Sparse_row& row = rows.soft[r];
      const double c = internal::row_value(row, x);
      gs.assign(row.size(), 0.);
      hs.assign(row.size() * row.size(), 0.);
      for (std::size_t a = 0; a < row.size(); ++a) {
        gs[a] = (multiplier[r] + penalty * c) * row[a].second;
        for (std::size_t b = 0; b < row.size(); ++b) hs[a * row.size() + b] = penalty * row[a].second * row[b].second;
      }
      if (hessian) assembly.add(element_face.size() + r, gs.data(), hs.data(), gz);
      else assembly.add_gradient(element_face.size() + r, gs.data(), gz);
    }
  };
  int reuse_left = 0;
  Eigen::VectorXd z = Eigen::VectorXd::Zero(Eigen::Index(m));
  x = x0;
  std::vector<double> trial;
  internal::Uv_newton_solver solver;
  // The first unshifted direction that does not descend under the fill-reducing ordering is tried
  // again under AMD, which is kept for the remaining steps if its direction descends (manual,
  // PennerOptimization); otherwise the fill-reducing ordering comes back and the shift follows.
  enum class Ordering_trial { untried, trying, decided };
  Ordering_trial ordering_trial = Ordering_trial::untried;
  bool time_out = false, converged = false, stuck = false, budget_spent = false;
  weights.norm = options.first_norm;
  report.energy_start = energy_at(x0, weights);

  for (int phase = 0; phase < 2 && !converged && !time_out && !budget_spent; ++phase) {
    weights.norm = phase == 0 ? options.first_norm : options.fallback_norm;
    if (phase == 1) {
      if (options.fallback_norm == options.first_norm) break;
      report.fell_back = true;
      stuck = false;
    }
    int& iterations = phase == 0 ? report.iterations_first_norm : report.iterations_fallback_norm;
    reuse_left = 0; // the factorization of the other norm's Hessian
    double worst = 0., worst_before = 0.;
    double energy = energy_at(x, weights, &worst);
    worst_before = worst;
    int updates = 0;
    while (iterations < options.max_iterations) {
      if (options.max_total_iterations > 0 &&
          report.iterations_first_norm + report.iterations_fallback_norm >= options.max_total_iterations) {
        budget_spent = true;
        break;
      }
      if (options.time_limit > 0. && elapsed() > options.time_limit) {
        time_out = true;
        break;
      }
      // The direction. While the last factorization may be reused (`reuse_factorization`), the
      // gradient alone is assembled and solved with it: its matrix is positive definite, so the
      // direction descends, and a step costs a solve instead of a factorization. Otherwise, and when
      // that direction fails (too small a decrement, or no step), the projected Hessian is factored.
      auto clock = Clock::now();
      Eigen::VectorXd gz, dz;
      bool reused = false, descent = false;
      if (reuse_left > 0) {
        assemble(false, gz);
        report.seconds_assembly += std::chrono::duration<double>(Clock::now() - clock).count();
        clock = Clock::now();
        if (solver.solve(-gz, dz) && -gz.dot(dz) > options.decrement_tolerance * (std::max)(std::abs(energy), 1e-300)) {
          reused = descent = true;
          --reuse_left;
          ++report.reused_factorizations;
        } else {
          reuse_left = 0;
        }
        report.seconds_factorization += std::chrono::duration<double>(Clock::now() - clock).count();
        clock = Clock::now();
      }
      if (!reused) {
        assemble(true, gz);
        Eigen::SparseMatrix<double>& lower = assembly.lower(); // shifted in place below, cleared at the next assembly
        double diagonal_mean = 0.;
        for (std::size_t c = 0; c < m; ++c) diagonal_mean += std::abs(lower.valuePtr()[assembly.diagonal_slot(c)]);
        diagonal_mean = (std::max)(diagonal_mean / double(m), std::numeric_limits<double>::min());
        report.seconds_assembly += std::chrono::duration<double>(Clock::now() - clock).count();

        // the Newton direction, with a diagonal shift that grows until the direction descends
        clock = Clock::now();
        double shift = 0., applied = 0.;
        for (int attempt = 0; attempt < 25 && !descent; ++attempt) {
          for (std::size_t c = 0; c < m; ++c) lower.valuePtr()[assembly.diagonal_slot(c)] += shift - applied;
          applied = shift;
          ++report.factorizations;
          if (solver.factor(lower) && solver.solve(-gz, dz) && gz.dot(dz) < 0.) {
            descent = true;
            if (ordering_trial == Ordering_trial::trying) {
              ordering_trial = Ordering_trial::decided;
              report.own_ordering_fallback = true;
            }
          } else if (shift == 0. && ordering_trial == Ordering_trial::untried && solver.use_own_ordering()) {
            ordering_trial = Ordering_trial::trying; // the same shift again
          } else {
            if (shift == 0. && ordering_trial == Ordering_trial::trying) { // AMD does not descend either
              solver.use_fill_reducing_ordering();
              ordering_trial = Ordering_trial::decided;
            }
            shift = shift == 0. ? 1e-9 * diagonal_mean : 10 * shift;
          }
        }
        if (shift > 0.) ++report.regularized_steps;
        reuse_left = descent ? options.reuse_factorization : 0;
        report.seconds_factorization += std::chrono::duration<double>(Clock::now() - clock).count();
        clock = Clock::now();
      }
      if (!descent) dz = -gz;
      const double decrement = -gz.dot(dz);
      const double energy_scale = (std::max)(std::abs(energy), 1e-300);
      const bool worst_still_falls = worst < (1. - options.worst_face_progress) * worst_before;
      if (!(decrement > options.decrement_tolerance * energy_scale) &&
          (!worst_still_falls || !(decrement > 1e-12 * energy_scale))) {
        if (!rows.soft.empty() && updates < options.multiplier_updates) {
          for (std::size_t r = 0; r < rows.soft.size(); ++r) multiplier[r] += penalty * internal::row_value(rows.soft[r], x);
          ++updates;
          ++report.multiplier_updates;
          energy = energy_at(x, weights, &worst);
          worst_before = worst;
          continue;
        }
        converged = true;
        break;
      }
      // the line search: from the largest flip-free step, halved until the energy decreases and every
      // triangle is positive by the exact predicate
      const Eigen::VectorXd dx = elimination.basis * dz;
      double alpha_max = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < faces.size(); ++i) {
        double x6[6], d6[6];
        gather(x, i, x6);
        gather(dx, i, d6);
        alpha_max = (std::min)(alpha_max, internal::largest_positive_step(x6, d6));
      }
      double alpha = (std::min)(1., 0.9 * alpha_max);
      if (alpha < 1.) ++report.steps_limited_by_flips;
      const double slope = gz.dot(dz);
      bool accepted = false;
      double trial_energy = energy, trial_worst = worst;
      for (int trial_count = 0; trial_count < 60 && alpha > 0.; ++trial_count, alpha *= 0.5) {
        map_of(z + alpha * dz, trial);
        trial_energy = energy_at(trial, weights, &trial_worst);
        if (std::isfinite(trial_energy) && trial_energy <= energy + 1e-4 * alpha * slope && trial_energy < energy &&
            all_positive(trial)) {
          accepted = true;
          break;
        }
        ++report.refused_trials;
      }
      report.seconds_line_search += std::chrono::duration<double>(Clock::now() - clock).count();
      if (!accepted && reused) {
        reuse_left = 0; // the same step again with a new factorization
        continue;
      }
      if (!accepted) {
        stuck = true;
        break;
      }
      // a factorization is reused only while the quadratic model it stands for is trusted: after a
      // full step (CGAL's anchor, whose steps the flip bound cuts, went from p99 134 to 2596 with 12
      // steps when reusing regardless)
      if (alpha != 1.) reuse_left = 0;
      z += alpha * dz;
      x.swap(trial);
      energy = trial_energy;
      worst_before = worst;
      worst = trial_worst;
      ++iterations;
      report.energy_history.push_back(energy);
      report.norm_history.push_back(weights.norm);
      report.final_norm = weights.norm;
    }
  }
  // the reason the last phase ended
  report.stop = converged ? Uv_optimization_report::Stop::converged
                : time_out ? Uv_optimization_report::Stop::time_limit
                : stuck && !budget_spent ? Uv_optimization_report::Stop::line_search_failed
                           : Uv_optimization_report::Stop::iteration_limit;
  if (report.final_norm == 0) report.final_norm = weights.norm;
  report.energy_end = energy_at(x, weights);
  report.energy_start_final_norm = energy_at(x0, weights);
  if (report.iterations_first_norm + report.iterations_fallback_norm > 0 || report.sanitized) {
    for (auto h : mesh.halfedges()) {
      if (mesh.is_border(h)) continue;
      const std::size_t i = values.of_corner[std::size_t(h)];
      put(uv, h, Point_2(x[2 * i], x[2 * i + 1]));
    }
    report.changed = true;
    report.quality_after = measure_distortion(mesh, uv);
  }
  report.max_constraint_residual_after = 0.;
  for (const internal::Sparse_row& row : rows.kept)
    if (row.size() > 1) report.max_constraint_residual_after = (std::max)(report.max_constraint_residual_after, std::abs(internal::row_value(row, x)));
  report.max_soft_residual_after = 0.;
  for (const internal::Sparse_row& row : rows.soft)
    report.max_soft_residual_after = (std::max)(report.max_soft_residual_after, std::abs(internal::row_value(row, x)));
  report.seconds = elapsed();
  return report;
}

/// \ingroup PkgPennerParameterizationLayout
/// `optimize_parameterization()` with named parameters, all optional:
/// - `CGAL::parameters::number_of_iterations(n)`: Newton steps per norm (500);
/// - `CGAL::parameters::edge_is_constrained_map(m)`: edge -> bool, the feature edges (default: the
///   mesh's `e:is_feature` property when present);
/// - `Penner_parameterization::parameters::face_directions(v)`: per face, a cross-field direction
///   (default: the start map's rotation in each face);
/// - `Penner_parameterization::parameters::options(o)`: a `Uv_optimization_options<P>` the others change.
///
/// Example: `optimize_parameterization(refined, halfedge_uv_map(refined), CGAL::parameters::number_of_iterations(50))`.
template <typename P, typename UVMap, typename NamedParameters = CGAL::parameters::Default_named_parameters,
          internal::enable_if_named_parameters<NamedParameters> = 0>
Uv_optimization_report optimize_parameterization(const CGAL::Surface_mesh<P>& mesh, UVMap uv,
                                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  using Edge_index = typename CGAL::Surface_mesh<P>::Edge_index;
  namespace own = Penner_parameterization::parameters::internal_np;
  Uv_optimization_options<P> options = choose_parameter(get_parameter(np, own::options), Uv_optimization_options<P>());
  options.max_iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), options.max_iterations);
  options.face_directions = choose_parameter(get_parameter(np, own::face_directions), options.face_directions);
  if constexpr (!is_default_parameter<NamedParameters, CGAL::internal_np::edge_is_constrained_t>::value) {
    const auto features = get_parameter(np, CGAL::internal_np::edge_is_constrained);
    options.is_feature_edge = [features](Edge_index e) { return bool(get(features, e)); };
  }
  return optimize_parameterization(mesh, uv, options);
}

namespace internal {

// the options of the pipeline's post-optimization (`Feature_aligned_parameterization_options::optimization`);
// the integer-grid map's optimization starts from them
template <typename P>
Uv_optimization_options<P> pipeline_optimization_options()
{
  Uv_optimization_options<P> options;
  options.max_total_iterations = 12;
  // Within a budget of a few steps p = 2 is the norm that improves the bulk: Newton on e^p moves a
  // nearly degenerate face's smaller singular value by a factor of about 1 + 2 / (2p + 1) per step,
  // so with p = 6 the worst faces take every step (measured on CGAL's bull: p99 23.0 unchanged after
  // 20 steps with p = 6, 7.1 after 6 steps with p = 2; manual, section PennerOptimization)
  options.first_norm = 2;
  options.fallback_norm = 2;
  // Stop once a step's Newton decrement (twice the decrease the quadratic model predicts) is below
  // 1e-3 of the energy and the worst face's energy has stopped falling (`worst_face_progress`): the
  // 99th percentile and the maximum have settled by then while the energy creeps on (CGAL's
  // elephant: 9 steps instead of 12, p99 5.920 and maximum 16.3 both ways; manual, section
  // PennerOptimization)
  options.decrement_tolerance = 1e-3;
  // w_orient = 0.1 instead of eq. 18's 1. The orientation targets are the start map's own rotations
  // (`optimization_follows_field` is off), so the term only holds each face to its rotation; with
  // the weight of 1 it outweighs the distortion within the budget. Swept over CGAL's data set (both
  // feature modes, 278 maps): the p99 fell on 150 and rose on 39 (by at most 8%, oblong 8.8 -> 9.5),
  // the maps at p99 <= 10 went from 134 to 138 with features and 135 to 139 without (three_peaks
  // 12.1 -> 9.9, boeing 13.4 -> 9.98, mask_cone 11.0 -> 9.25), and the sweep took 813 s instead of
  // 1106 (fewer refinement rounds; manual, section PennerOptimization)
  options.orientation_weight = 0.1;
  // A factorization at every step: reusing each for two more full steps (`reuse_factorization` = 2)
  // saves a third of the time on smooth meshes (CGAL's bunny00: 4.5 s instead of 6.6 s, p99 5.67
  // instead of 5.60) but costs the hard ones their 99th percentile (part: 131 instead of 82 after 12
  // steps, camel 10.7 instead of 9.9; manual, section PennerOptimization)
  return options;
}

} // namespace internal

#ifdef CGAL_PENNER_PARAMETERIZATION_COMPILED
// compiled in CGAL::Penner_parameterization_compiled (internal/compiled_library.h)
extern template Uv_optimization_report optimize_parameterization<internal::compiled::Point, internal::compiled::Uv_map>(
  const internal::compiled::Mesh&, internal::compiled::Uv_map, const Uv_optimization_options<internal::compiled::Point>&);
#endif

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_LAYOUT_OPTIMIZE_PARAMETERIZATION_H
