// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTRINSIC_PENNER_TRIANGULATION_H
#define CGAL_PENNER_PARAMETERIZATION_INTRINSIC_PENNER_TRIANGULATION_H

#include <CGAL/Penner_parameterization/intrinsic/internal/Halfedge_connectivity.h>
#include <CGAL/Penner_parameterization/intrinsic/internal/Penner_flip_formulas.h>
#include <CGAL/Penner_parameterization/intrinsic/internal/Source_mesh_data.h>
#include <CGAL/Penner_parameterization/intrinsic/internal/Sparse_row_matrix.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Core>
#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationIntrinsic
/// Types of the halfedges of a symmetric double cover (manual, section PennerHalfedgeTypes), as returned by
/// `Penner_triangulation::halfedge_type()`. A closed input uses `closed_halfedge` everywhere.
enum Halfedge_type : char {
  closed_halfedge = 0,     ///< closed mesh, no reflection
  first_sheet = 1,         ///< in the first copy M^c; R maps it to a `second_sheet` halfedge
  second_sheet = 2,        ///< in the mirrored copy; R maps it to a `first_sheet` halfedge
  crossing_symmetry = 3,   ///< edge crossing Sigma perpendicularly, from k to R(k); R(h) == h
  virtual_diagonal = 4     ///< diagonal of a symmetric isosceles trapezoid; R(h) == h, never tested
};

/// \ingroup PkgPennerParameterizationIntrinsic
/// which flip formula a flip uses: Ptolemy (eq. 8, changes of Penner coordinates) or Euclidean (same
/// metric, new connectivity; only used to compute the Penner coordinates of an embedded mesh).
enum class Flip_kind { ptolemy, euclidean };

/// \ingroup PkgPennerParameterizationIntrinsic
/// one atomic flip of a recorded flip sequence.
struct Flip_record
{
  int halfedge = -1;         ///< the flipped halfedge (ids are stable under flips)
  bool clockwise = false;    ///< a clockwise flip (three ccw flips: the mirror of a ccw flip)
  int copy_from_edge = -1;   ///< >= 0 for a mirror flip, whose coordinate is that of this edge
  int change_begin = 0;      ///< first entry of its reflection changes in `Flip_sequence::changes`
  int change_end = 0;        ///< one past its last entry
};

/// \ingroup PkgPennerParameterizationIntrinsic
/// change of the type and reflection of one halfedge, applied just before the flip it belongs to.
struct Reflection_change
{
  int halfedge = -1;
  char old_type = 0;
  char new_type = 0;
  int old_reflection = -1;
  int new_reflection = -1;
};

/// \ingroup PkgPennerParameterizationIntrinsic
/// the flips done since the last `reset()`, enough to undo them or to replay them on other coordinates.
struct Flip_sequence
{
  std::vector<Flip_record> flips;
  std::vector<Reflection_change> changes;
};

/// \ingroup PkgPennerParameterizationIntrinsic
/// options of `Penner_triangulation::make_delaunay()`.
struct Delaunay_options
{
  /// cap on the number of atomic flips; 0 chooses `100 * number_of_edges() + 1000`
  std::size_t max_flips = 0;
  /// accumulate the Jacobian D = d lambda~ / d lambda0 of the flips (see `flip_jacobian()`)
  bool need_jacobian = false;
  /// when non-zero, the initial work queue is shuffled with this seed (another flip order)
  std::uint32_t shuffle_seed = 0;
  /// checks the reflection structure after every symmetric flip (always on when !NDEBUG)
  bool check_reflection_after_each_flip = false;
};

/// \ingroup PkgPennerParameterizationIntrinsic
/// what `Penner_triangulation::make_delaunay()` did.
struct Delaunay_result
{
  bool success = false;                  ///< Delaunay reached within the cap, no unexpected configuration
  bool reached_flip_limit = false;       ///< the cap stopped the algorithm
  std::size_t flips = 0;                 ///< atomic flips (ccw or cw)
  std::size_t symmetric_flips = 0;       ///< flips of the work loop, each with its mirror and follow-ups
  std::size_t refused_flips = 0;         ///< symmetric configurations that need no flip (manual, PennerSymmetricFlips)
  std::size_t unexpected_configurations = 0; ///< non-Delaunay edges the symmetric table cannot flip
  std::size_t delaunay_tests = 0;        ///< evaluations of eq. (7)
};

/// \ingroup PkgPennerParameterizationIntrinsic
/// An intrinsic triangulation of a closed surface with one log Penner coordinate lambda = 2 log l per
/// edge (paper Section 5), built from a `Surface_mesh`:
/// - a closed mesh gives the triangulation of the mesh itself;
/// - a mesh with boundary gives its symmetric double cover M^d (paper Section 6): a reflection R on
///   the halfedges, halfedge types, the symmetry line Sigma, and one coordinate per symmetric pair of
///   edges (reduced coordinates), so that lambda(R e) == lambda(e) holds by construction.
///
/// The coordinates of the input are its true Penner coordinates: the embedded metric is made Delaunay
/// with Euclidean flips, which are then undone with Ptolemy flips (manual, section PennerInitialCoordinates).
///
/// `reset(lambda0)` returns to the initial connectivity with reduced coordinates `lambda0`;
/// `make_delaunay()` runs Weeks' flip algorithm to Del(M, lambda0) with Ptolemy flips, optionally with
/// the sparse Jacobian D = d lambda~ / d lambda0 (rows: current edges, columns: reduced coordinates);
/// corner angles and their derivatives are then those of the Delaunay metric.
///
/// Conventions (shared with the dual loops): the connectivity is `internal::Halfedge_connectivity`
/// (`opposite(h) == h ^ 1`, id-stable flips); per-halfedge angle arrays hold the angle at the corner
/// opposite `h`, at `target(next(h))`.
class Penner_triangulation
{
public:
  using Index = int;
  using Connectivity = internal::Halfedge_connectivity;

  /// builds the triangulation of a closed triangle mesh, or the symmetric double cover of a triangle
  /// mesh with boundary. Throws `std::invalid_argument` on an unusable mesh (garbage, non-triangle,
  /// zero-length edges) and `std::runtime_error` if the Euclidean Delaunay flips fail.
  template <typename Point>
  explicit Penner_triangulation(const CGAL::Surface_mesh<Point>& tm)
  {
    initialize(CGAL::is_closed(tm) ? internal::closed_mesh_data(tm) : internal::double_cover_data(tm));
  }

  // --- sizes and connectivity --------------------------------------------------------------------

  const Connectivity& connectivity() const { return m_connectivity; }
  Index number_of_halfedges() const { return m_connectivity.number_of_halfedges(); }
  Index number_of_edges() const { return m_connectivity.number_of_edges(); }
  Index number_of_faces() const { return m_connectivity.number_of_faces(); }
  Index number_of_vertices() const { return m_connectivity.number_of_vertices(); }
  /// number of reduced coordinates: edges of a closed mesh; sheet-one and Sigma edges of a double cover
  Index number_of_coordinates() const { return m_number_of_coordinates; }
  bool is_double_cover() const { return m_is_double_cover; }

  // --- coordinates -------------------------------------------------------------------------------

  /// the current log coordinate of edge `e`
  double lambda(Index e) const { return m_lambda[e]; }
  const std::vector<double>& lambdas() const { return m_lambda; }
  /// the Penner coordinates of the input metric on the initial connectivity (reduced)
  const Eigen::VectorXd& initial_coordinates() const { return m_initial_coordinates; }
  /// the initial connectivity (the one `reset()` returns to)
  const internal::Halfedge_connectivity& initial_connectivity() const { return m_initial_connectivity; }
  /// reduced coordinate of edge `e` of the *initial* connectivity
  Index coordinate_index(Index e) const { return m_edge_coordinate[e]; }

  /// returns to the initial connectivity, types and reflection, with reduced coordinates `lambda0`;
  /// empties the flip sequence and resets the flip Jacobian to the selection of reduced coordinates.
  void reset(const Eigen::VectorXd& lambda0, bool track_jacobian = false)
  {
    CGAL_precondition(lambda0.size() == m_number_of_coordinates);
    m_connectivity = m_initial_connectivity;
    m_type = m_initial_type;
    m_reflection = m_initial_reflection;
    for (Index e = 0; e < number_of_edges(); ++e) m_lambda[e] = lambda0[m_edge_coordinate[e]];
    m_sequence.flips.clear();
    m_sequence.changes.clear();
    m_track_jacobian = track_jacobian;
    if (track_jacobian) m_jacobian.reset_to_selection(m_edge_coordinate, m_number_of_coordinates);
  }
  /// `reset(initial_coordinates())`
  void reset() { reset(m_initial_coordinates); }

  /// restriction of reduced coordinates to the source mesh: the coordinate of each source edge
  /// (a source edge and its mirror share one coordinate, Sigma edges are the boundary edges).
  std::vector<double> source_edge_coordinates(const Eigen::VectorXd& lambda0) const
  {
    std::vector<double> result(static_cast<std::size_t>(m_number_of_source_edges), 0.);
    for (Index e = 0; e < static_cast<Index>(m_edge_to_source.size()); ++e)
      result[m_edge_to_source[e]] = lambda0[m_edge_coordinate[e]];
    return result;
  }

  // --- maps to the source mesh -------------------------------------------------------------------

  /// source vertex of vertex `v`; a vertex and its mirror have the same source vertex
  Index source_vertex(Index v) const { return m_vertex_to_source[v]; }
  /// mirror of vertex `v` (`v` itself on Sigma or on a closed mesh)
  Index vertex_reflection(Index v) const { return m_is_double_cover ? m_vertex_reflection[v] : v; }
  bool is_symmetry_line_vertex(Index v) const { return m_is_double_cover && m_vertex_reflection[v] == v; }
  /// source face of face `f` of the initial connectivity (face ids are kept by flips, faces are not)
  Index source_face(Index f) const { return m_face_to_source[f]; }
  /// whether face `f` of the initial connectivity lies in the first sheet
  bool is_initial_first_sheet_face(Index f) const { return m_face_in_first_sheet[f] != 0; }
  /// source edge of edge `e` of the initial connectivity
  Index source_edge(Index e) const { return m_edge_to_source[e]; }

  // --- reflection structure ----------------------------------------------------------------------

  /// the reflection R of halfedge `h` of a double cover (`-1` on a closed mesh)
  Index reflection(Index h) const { return m_is_double_cover ? m_reflection[h] : -1; }
  /// the whole reflection map (empty on a closed mesh)
  const std::vector<int>& reflection_map() const { return m_reflection; }
  char halfedge_type(Index h) const { return m_type[h]; }
  /// whether edge `e` lies on the symmetry line: `opposite(h) == R(h)`
  bool is_symmetry_line_edge(Index e) const
  {
    return m_is_double_cover && m_reflection[2 * e] == 2 * e + 1;
  }
  /// sheet of face `f` in the current connectivity: 1 or 2 when all its halfedges are of that sheet,
  /// 0 for a face meeting a crossing edge or a virtual diagonal
  int face_sheet(Index f) const
  {
    const Index h = m_connectivity.face_halfedge(f);
    const char t0 = m_type[h], t1 = m_type[m_connectivity.next(h)], t2 = m_type[m_connectivity.prev(h)];
    if (t0 == t1 && t1 == t2 && (t0 == first_sheet || t0 == second_sheet)) return t0;
    return 0;
  }

  /// checks the reflection structure (manual, section PennerHalfedgeTypes): R∘R = id, R∘opp = opp∘R, types 1 <-> 2
  /// under R, types 3 and 4 fixed by R; returns an empty string when valid, else the first problem.
  std::string check_reflection_structure() const
  {
    if (!m_is_double_cover) return std::string();
    const Index nh = number_of_halfedges();
    for (Index h = 0; h < nh; ++h) {
      const Index r = m_reflection[h];
      if (r < 0 || r >= nh) return "reflection out of range at " + std::to_string(h);
      if (m_reflection[r] != h) return "R(R(h)) != h at " + std::to_string(h);
      if (m_reflection[h ^ 1] != (r ^ 1)) return "R(opp(h)) != opp(R(h)) at " + std::to_string(h);
      const char t = m_type[h];
      if (t == first_sheet || t == second_sheet) {
        if (m_type[r] != 3 - t) return "R does not swap sheets at " + std::to_string(h);
      } else if (t == crossing_symmetry || t == virtual_diagonal) {
        if (r != h) return "type " + std::to_string(int(t)) + " halfedge not fixed by R at " + std::to_string(h);
        if (m_type[h ^ 1] != t) return "mixed types on edge of " + std::to_string(h);
      } else {
        return "invalid type at " + std::to_string(h);
      }
    }
    return std::string();
  }

  // --- flips -------------------------------------------------------------------------------------

  /// counter-clockwise Ptolemy flip of the edge of `h` (closed meshes; use `flip_symmetric` on a
  /// double cover). Returns false, and changes nothing, when both sides are the same face.
  bool flip_ccw(Index h) { return atomic_flip(h, false, -1, Flip_kind::ptolemy, true); }
  /// clockwise Ptolemy flip, the inverse of `flip_ccw(h)`; one Ptolemy update (a cw flip creates the
  /// same diagonal as a ccw flip, and eq. (8) is an involution), three ccw connectivity flips
  bool flip_cw(Index h) { return atomic_flip(h, true, -1, Flip_kind::ptolemy, true); }

  /// symmetric Ptolemy flip of edge `e` of a double cover: `e`, its mirror and the follow-up flips of
  /// the symmetric case table (manual, section PennerSymmetricFlips); a plain ccw flip on a closed mesh. Returns false
  /// when no flip was done (refused or unexpected configuration, self-adjacent edge).
  bool flip_symmetric(Index e)
  {
    Delaunay_result stats;
    return symmetric_flip(e, Flip_kind::ptolemy, stats);
  }
  /// the same with the flip formula `kind`: Euclidean flips keep the metric (a convex quad's other
  /// diagonal), which tests of metric quantities such as the symmetry-line paths need.
  bool flip_symmetric(Index e, Flip_kind kind)
  {
    Delaunay_result stats;
    return symmetric_flip(e, kind, stats);
  }

  /// the flips done since the last `reset()`
  const Flip_sequence& flip_sequence() const { return m_sequence; }

  /// called before every atomic flip (Delaunay, replay, undo) with the flipped halfedge and the
  /// direction, on the unflipped connectivity: the hook for data that must follow the flips, such as
  /// dual loops, which are updated before the mesh flip with stable halfedge ids (manual, section PennerDualLoops).
  using Flip_observer = std::function<void(Index halfedge, bool clockwise)>;
  void set_flip_observer(Flip_observer observer) { m_observer = std::move(observer); }

  /// undoes the recorded flips in reverse order with Ptolemy flips, restoring types and reflection;
  /// the sequence is emptied. (With Euclidean flips recorded, this yields the Penner coordinates of
  /// the Euclidean metric: manual, section PennerInitialCoordinates.)
  void undo_flips()
  {
    for (std::size_t i = m_sequence.flips.size(); i-- > 0;) {
      const Flip_record r = m_sequence.flips[i];
      atomic_flip(r.halfedge, !r.clockwise, -1, Flip_kind::ptolemy, false);
      for (int c = r.change_end; c-- > r.change_begin;) {
        const Reflection_change& ch = m_sequence.changes[c];
        m_type[ch.halfedge] = ch.old_type;
        m_reflection[ch.halfedge] = ch.old_reflection;
      }
    }
    m_sequence.flips.clear();
    m_sequence.changes.clear();
  }

  /// replays a flip sequence recorded on this triangulation (typically after `reset()` with other
  /// coordinates): the same flips in the same order, with Ptolemy flips and no Delaunay test.
  void replay_flips(const Flip_sequence& sequence)
  {
    CGAL_precondition(&sequence != &m_sequence);
    for (const Flip_record& r : sequence.flips) {
      const int begin = static_cast<int>(m_sequence.changes.size());
      for (int c = r.change_begin; c < r.change_end; ++c) {
        const Reflection_change& ch = sequence.changes[c];
        set_type_and_reflection(ch.halfedge, ch.new_type, ch.new_reflection);
      }
      atomic_flip(r.halfedge, r.clockwise, r.copy_from_edge, Flip_kind::ptolemy, true, begin);
    }
  }

  // --- Delaunay ----------------------------------------------------------------------------------

  /// whether edge `e` is Delaunay in the sense used by the flip algorithm: it passes eq. (7), or it
  /// fails it but its flipped edge would fail too (the tie-break of the manual's section PennerDelaunayTest, which stops endless flips
  /// of cocircular quads). Virtual diagonals always count as Delaunay.
  bool is_delaunay(Index e) const { return !is_non_delaunay(e, Flip_kind::ptolemy); }

  /// the value of eq. (7) for edge `e` (sum of the doubled cosines of the opposite angles)
  double delaunay_value(Index e) const
  {
    Quad q = quad(2 * e);
    return internal::delaunay_value(m_lambda[e], m_lambda[q.ea], m_lambda[q.eb], m_lambda[q.ec], m_lambda[q.ed]);
  }

  /// runs Weeks' flip algorithm to Del(M, lambda) from the current state with Ptolemy flips
  /// (paper Section 5), with a work queue and in-queue flags, the flips being appended to
  /// `flip_sequence()`.
  Delaunay_result make_delaunay(const Delaunay_options& options = Delaunay_options())
  {
    if (options.need_jacobian && !m_track_jacobian) {
      if (!m_sequence.flips.empty())
        throw std::logic_error("Penner_triangulation::make_delaunay: the Jacobian was not tracked since reset()");
      m_jacobian.reset_to_selection(m_edge_coordinate, m_number_of_coordinates);
      m_track_jacobian = true;
      // rows are indexed by current edges, which all still hold their initial coordinates
    }
    return make_delaunay_impl(options, Flip_kind::ptolemy);
  }

  /// the Jacobian D = d lambda~ / d lambda0 of the current coordinates with respect to the reduced
  /// coordinates given to `reset()`, as sparse rows (one per current edge).
  const internal::Sparse_row_matrix& flip_jacobian_rows() const
  {
    if (!m_track_jacobian) throw std::logic_error("Penner_triangulation: the flip Jacobian is not tracked");
    return m_jacobian;
  }
  /// D as an Eigen sparse matrix, number_of_edges() x number_of_coordinates()
  Eigen::SparseMatrix<double> flip_jacobian() const { return flip_jacobian_rows().to_sparse(); }

  // --- angles ------------------------------------------------------------------------------------

  /// corner angles and cotangents per halfedge (the corner opposite `h`, at `target(next(h))`),
  /// stable for near-degenerate triangles (manual, section PennerCornerAngles); a broken triangle gets pi and 0.
  /// Returns the number of broken triangles.
  std::size_t corner_angles(std::vector<double>& angle, std::vector<double>* cotangent = nullptr) const
  {
    const Index nh = number_of_halfedges();
    angle.resize(nh);
    if (cotangent) cotangent->resize(nh);
    std::size_t broken = 0;
    for (Index f = 0; f < number_of_faces(); ++f) {
      const Index h[3] = {m_connectivity.face_halfedge(f), m_connectivity.next(h[0]), m_connectivity.prev(h[0])};
      double la[3], a[3], c[3];
      for (int i = 0; i < 3; ++i) la[i] = m_lambda[Connectivity::edge(h[i])];
      if (!internal::triangle_angles(la, a, c)) ++broken;
      for (int i = 0; i < 3; ++i) {
        angle[h[i]] = a[i];
        if (cotangent) (*cotangent)[h[i]] = c[i];
      }
    }
    return broken;
  }

  /// sum of the corner angles at each vertex
  std::vector<double> vertex_angle_sums() const
  {
    std::vector<double> angle;
    corner_angles(angle);
    std::vector<double> sums(static_cast<std::size_t>(number_of_vertices()), 0.);
    for (Index h = 0; h < number_of_halfedges(); ++h)
      sums[m_connectivity.target(m_connectivity.next(h))] += angle[h];
    return sums;
  }

  /// d alpha / d lambda~ with respect to the current edge coordinates (manual, section PennerCornerAngles):
  /// for alpha_i opposite edge jk, d alpha_i/d lambda_jk = (cot alpha_j + cot alpha_k)/2,
  /// d alpha_i/d lambda_ij = -cot alpha_j / 2 and d alpha_i/d lambda_ki = -cot alpha_k / 2.
  /// Broken triangles have locally constant angles (pi, 0, 0), hence zero rows.
  Eigen::SparseMatrix<double> corner_angle_jacobian_current() const
  {
    Eigen::SparseMatrix<double, Eigen::RowMajor> m(number_of_halfedges(), number_of_edges());
    m.reserve(static_cast<Eigen::Index>(3 * number_of_halfedges()));
    std::vector<double> angle, cot;
    corner_angles(angle, &cot);
    for (Index h = 0; h < number_of_halfedges(); ++h) {
      Index e[3];
      double w[3];
      const int n = corner_derivative(h, angle, cot, e, w);
      // insertBack needs sorted, distinct columns within the row (a face may use one edge twice)
      for (int x = 1; x < n; ++x)
        for (int y = x; y > 0 && e[y] < e[y - 1]; --y) {
          std::swap(e[y], e[y - 1]);
          std::swap(w[y], w[y - 1]);
        }
      m.startVec(h);
      for (int k = 0; k < n;) {
        double v = w[k];
        int l = k + 1;
        for (; l < n && e[l] == e[k]; ++l) v += w[l];
        m.insertBack(h, e[k]) = v;
        k = l;
      }
    }
    m.finalize();
    return Eigen::SparseMatrix<double>(m);
  }

  /// d alpha / d lambda0 = (d alpha / d lambda~) D, number_of_halfedges() x number_of_coordinates(),
  /// chained through the flip Jacobian row by row (never densified). Needs the Jacobian tracked.
  /// This overload fills a row-major matrix in place, reusing its storage from one Newton step to the
  /// next.
  void corner_angle_jacobian(Eigen::SparseMatrix<double, Eigen::RowMajor>& m) const
  {
    const internal::Sparse_row_matrix& d = flip_jacobian_rows();
    std::vector<double>& angle = m_angle_scratch;
    std::vector<double>& cot = m_cotangent_scratch;
    corner_angles(angle, &cot);
    m.resize(number_of_halfedges(), m_number_of_coordinates);
    m.reserve(static_cast<Eigen::Index>(3 * d.number_of_nonzeros() + 3 * number_of_halfedges()));
    // the scatter accumulator lives in the row matrix; it is scratch space, not state
    internal::Sparse_row_matrix& scratch = const_cast<internal::Sparse_row_matrix&>(d);
    for (Index h = 0; h < number_of_halfedges(); ++h) {
      Index e[3];
      double w[3];
      const int n = corner_derivative(h, angle, cot, e, w);
      m.startVec(h);
      if (n == 0) continue;
      const std::vector<Index>& cols = scratch.accumulate(e, w, n);
      for (const Index c : cols) {
        const double v = scratch.accumulated(c);
        if (v != 0.) m.insertBack(h, c) = v;
      }
    }
    m.finalize();
  }

  /// d alpha / d lambda0 as a column-major matrix (see the row-major overload)
  Eigen::SparseMatrix<double> corner_angle_jacobian() const
  {
    Eigen::SparseMatrix<double, Eigen::RowMajor> m;
    corner_angle_jacobian(m);
    return Eigen::SparseMatrix<double>(m);
  }

private:
  struct Quad
  {
    Index h = -1, o = -1, a = -1, b = -1, c = -1, d = -1;
    Index ea = -1, eb = -1, ec = -1, ed = -1;
  };

  // Quad of the edge of h: faces (h, a, b) and (o, c, d); (a, c) and (b, d) are opposite sides.
  Quad quad(Index h) const
  {
    Quad q;
    q.h = h;
    q.o = h ^ 1;
    q.a = m_connectivity.next(q.h);
    q.b = m_connectivity.next(q.a);
    q.c = m_connectivity.next(q.o);
    q.d = m_connectivity.next(q.c);
    q.ea = Connectivity::edge(q.a);
    q.eb = Connectivity::edge(q.b);
    q.ec = Connectivity::edge(q.c);
    q.ed = Connectivity::edge(q.d);
    return q;
  }

  int corner_derivative(Index h, const std::vector<double>& angle, const std::vector<double>& cot,
                        Index e[3], double w[3]) const
  {
    const Index n = m_connectivity.next(h), p = m_connectivity.next(n);
    // a broken triangle has one angle pi: its angles do not move under small changes
    if (angle[h] == internal::penner_pi || angle[n] == internal::penner_pi || angle[p] == internal::penner_pi) return 0;
    e[0] = Connectivity::edge(h);
    w[0] = 0.5 * (cot[n] + cot[p]);
    e[1] = Connectivity::edge(n); // joins the corner and target(h), whose angle is alpha[p]
    w[1] = -0.5 * cot[p];
    e[2] = Connectivity::edge(p); // joins the corner and source(h), whose angle is alpha[n]
    w[2] = -0.5 * cot[n];
    return 3;
  }

  void initialize(const internal::Source_mesh_data& d)
  {
    m_is_double_cover = d.is_double_cover;
    m_connectivity = Connectivity(d.next, d.target, d.face, d.number_of_faces, d.number_of_vertices);
    const std::string problem = m_connectivity.check_validity();
    if (!problem.empty()) throw std::invalid_argument("Penner_triangulation: invalid connectivity: " + problem);
    m_initial_connectivity = m_connectivity;
    m_type = d.type;
    m_initial_type = d.type;
    m_reflection = d.reflection;
    m_initial_reflection = d.reflection;
    m_vertex_to_source = d.vertex_to_source;
    m_vertex_reflection = d.vertex_reflection;
    m_face_to_source = d.face_to_source;
    m_face_in_first_sheet = d.face_in_first_sheet;
    m_edge_to_source = d.edge_to_source;
    m_edge_coordinate = d.edge_coordinate;
    m_number_of_coordinates = d.number_of_coordinates;
    m_number_of_source_edges = 0;
    for (const int s : d.edge_to_source) m_number_of_source_edges = (std::max)(m_number_of_source_edges, s + 1);
    m_lambda = d.log_squared_length;
    m_queue.assign(static_cast<std::size_t>(number_of_edges()) + 1, 0);
    m_in_queue.assign(static_cast<std::size_t>(number_of_edges()), 0);
    const std::string r = check_reflection_structure();
    if (!r.empty()) throw std::logic_error("Penner_triangulation: invalid double cover: " + r);

    // True Penner coordinates of the embedded metric (manual, section PennerInitialCoordinates): Euclidean flips to the intrinsic
    // Delaunay triangulation, then the same flips undone with Ptolemy flips. Raw log lengths of a
    // non-Delaunay mesh would be the coordinates of a different metric.
    m_track_jacobian = false;
    m_construction_result = make_delaunay_impl(Delaunay_options(), Flip_kind::euclidean);
    if (!m_construction_result.success)
      throw std::runtime_error("Penner_triangulation: the Euclidean Delaunay flips failed");
    m_construction_flips = m_sequence.flips.size();
    undo_flips();
    m_initial_coordinates.resize(m_number_of_coordinates);
    for (Index e = number_of_edges(); e-- > 0;) m_initial_coordinates[m_edge_coordinate[e]] = m_lambda[e];
    // mirror edges share the coordinate of their sheet-one edge (bitwise equal already, see
    // internal::log_sum_exp); assigning makes the symmetry hold by construction
    for (Index e = 0; e < number_of_edges(); ++e) m_lambda[e] = m_initial_coordinates[m_edge_coordinate[e]];
  }

public:
  /// what the Euclidean Delaunay flips of the construction did
  const Delaunay_result& construction_result() const { return m_construction_result; }
  /// number of Euclidean flips needed to make the input intrinsic Delaunay
  std::size_t construction_flips() const { return m_construction_flips; }

private:
  void set_type_and_reflection(Index h, char type, Index reflection)
  {
    Reflection_change c;
    c.halfedge = h;
    c.old_type = m_type[h];
    c.new_type = type;
    c.old_reflection = m_reflection[h];
    c.new_reflection = reflection;
    m_sequence.changes.push_back(c);
    m_type[h] = type;
    m_reflection[h] = reflection;
  }
  void set_type(Index h, char type) { set_type_and_reflection(h, type, m_reflection[h]); }
  void set_reflection(Index h, Index reflection) { set_type_and_reflection(h, m_type[h], reflection); }

  // One flip of the edge of h, ccw or cw, updating the coordinate (Ptolemy, Euclidean, or copied from
  // a mirror edge) and the Jacobian row, and recording it. Reflection changes made since
  // `change_begin` belong to this flip.
  bool atomic_flip(Index h, bool clockwise, Index copy_from_edge, Flip_kind kind, bool record,
                   int change_begin = -1)
  {
    const Index o = h ^ 1;
    if (m_connectivity.face(h) == m_connectivity.face(o)) return false;
    const Quad q = quad(h);
    const Index e = Connectivity::edge(h);
    const double le = m_lambda[e], la = m_lambda[q.ea], lb = m_lambda[q.eb], lc = m_lambda[q.ec],
                 ld = m_lambda[q.ed];
    double new_lambda;
    if (copy_from_edge >= 0) new_lambda = m_lambda[copy_from_edge];
    else if (kind == Flip_kind::euclidean) new_lambda = internal::euclidean_flip_lambda(le, la, lb, lc, ld);
    else new_lambda = internal::ptolemy_flip_lambda(le, la, lb, lc, ld);
    if (m_track_jacobian) {
      if (copy_from_edge >= 0) {
        m_jacobian.copy_row(e, copy_from_edge);
      } else {
        // derivative of eq. (8) in log coordinates (manual, section PennerFlipJacobian); a cw flip has the same diagonal
        const double w = internal::ptolemy_pair_weight(la, lb, lc, ld);
        const Index source[5] = {e, q.ea, q.ec, q.eb, q.ed};
        const double weight[5] = {-1., w, w, 1. - w, 1. - w};
        m_jacobian.set_linear_combination(e, source, weight, 5);
      }
    }
    if (m_observer) m_observer(h, clockwise);
    if (clockwise) m_connectivity.flip_cw(h);
    else m_connectivity.flip_ccw(h);
    m_lambda[e] = new_lambda;
    if (record) {
      Flip_record r;
      r.halfedge = h;
      r.clockwise = clockwise;
      r.copy_from_edge = copy_from_edge;
      r.change_begin = change_begin >= 0 ? change_begin : static_cast<int>(m_sequence.changes.size());
      r.change_end = static_cast<int>(m_sequence.changes.size());
      m_sequence.flips.push_back(r);
    }
    return true;
  }

  // coordinate of the diagonal the flip of e would create
  double flipped_lambda(const Quad& q, Flip_kind kind) const
  {
    const Index e = Connectivity::edge(q.h);
    if (kind == Flip_kind::euclidean)
      return internal::euclidean_flip_lambda(m_lambda[e], m_lambda[q.ea], m_lambda[q.eb], m_lambda[q.ec],
                                             m_lambda[q.ed]);
    return internal::ptolemy_flip_lambda(m_lambda[e], m_lambda[q.ea], m_lambda[q.eb], m_lambda[q.ec],
                                         m_lambda[q.ed]);
  }

  // Eq. (7) with the tie-break of the manual's section PennerDelaunayTest: non-Delaunay only if e fails and its flip passes.
  bool is_non_delaunay(Index e, Flip_kind kind) const
  {
    if (m_type[2 * e] == virtual_diagonal) return false;
    const Quad q = quad(2 * e);
    if (m_connectivity.face(q.h) == m_connectivity.face(q.o)) return false;
    const double le = m_lambda[e], la = m_lambda[q.ea], lb = m_lambda[q.eb], lc = m_lambda[q.ec],
                 ld = m_lambda[q.ed];
    if (internal::delaunay_value(le, la, lb, lc, ld) >= 0.) return false;
    // after the flip the faces are (h, b, c) and (o, d, a)
    const double ln = flipped_lambda(q, kind);
    return internal::delaunay_value(ln, lb, lc, ld, la) >= 0.;
  }

  static int type_code(char t0, char t1, char t2, char t3, char t4, char t5)
  {
    return ((((t0 * 10 + t1) * 10 + t2) * 10 + t3) * 10 + t4) * 10 + t5;
  }

  // Symmetric flip state machine (manual, section PennerSymmetricFlips): from the types of
  // (hki, hjk, hij, hji, him, hmj), read in the direction that puts the smaller end type first, decide
  // the new types and reflection of the flipped edge and the follow-up flips (slots 1, 2, 5, 6 =
  // hki, hjk, him, hmj, mirrored to 7 - slot when read reversed). `tag` 1 is the mirror flip of a
  // sheet-one flip, done clockwise so that halfedge labels stay R-consistent; `mirror_of` is that
  // sheet-one edge.
  bool table_flip(Index e, int tag, Index mirror_of, Flip_kind kind, Delaunay_result& stats)
  {
    const Index hij = 2 * e, hjk = m_connectivity.next(hij), hki = m_connectivity.next(hjk);
    const Index hji = 2 * e + 1, him = m_connectivity.next(hji), hmj = m_connectivity.next(him);
    if (m_connectivity.face(hij) == m_connectivity.face(hji)) return false;
    const int change_begin = static_cast<int>(m_sequence.changes.size());
    int slots[2] = {0, 0};
    int number_of_slots = 0;
    Index copy_from = -1;
    if (m_is_double_cover) {
      const char* t = m_type.data();
      const bool reverse = t[hki] > t[hmj];
      const int code = reverse ? type_code(t[hmj], t[him], t[hji], t[hij], t[hjk], t[hki])
                               : type_code(t[hki], t[hjk], t[hij], t[hji], t[him], t[hmj]);
      switch (code) {
      // configurations that are stable for symmetric Delaunay: t1t, t2t, q1q, q2q
      case 231123: case 231132: case 321123:
      case 132213: case 132231: case 312213:
      case 341143: case 342243:
        ++stats.refused_flips;
        return false;
      case 111222: // Sigma edge between the sheets: becomes a crossing edge
        set_type_and_reflection(hij, crossing_symmetry, hij);
        set_type_and_reflection(hji, crossing_symmetry, hji);
        break;
      case 123312: // crossing edge between two t-triangles: becomes a Sigma edge
        set_type_and_reflection(hij, t[hki], hji);
        set_type_and_reflection(hji, t[hmj], hij);
        break;
      case 111123: case 111132: // sheet edge with one end on Sigma next to a t-triangle
        set_type_and_reflection(hij, virtual_diagonal, hij);
        set_type_and_reflection(hji, virtual_diagonal, hji);
        break;
      case 222214: // its mirror flip; re-flip so that all virtual diagonals point the same way
        set_type_and_reflection(hij, crossing_symmetry, hij);
        set_type_and_reflection(hji, crossing_symmetry, hji);
        slots[number_of_slots++] = 6;
        break;
      case 142222:
        set_type_and_reflection(hij, crossing_symmetry, hij);
        set_type_and_reflection(hji, crossing_symmetry, hji);
        break;
      case 213324: // t-triangle next to a quad
        set_type(hij, second_sheet);
        set_type(hji, second_sheet);
        slots[number_of_slots++] = 6;
        break;
      case 134412:
        set_type(hij, first_sheet);
        set_type(hji, first_sheet);
        if (!reverse) pair_reflection(hji, hmj);
        else pair_reflection(hij, hki);
        copy_from = Connectivity::edge(m_reflection[hij]);
        break;
      case 123314: // quad next to a t-triangle
        set_type(hij, first_sheet);
        set_type(hji, first_sheet);
        slots[number_of_slots++] = 6;
        break;
      case 124432:
        set_type(hij, second_sheet);
        set_type(hji, second_sheet);
        if (!reverse) pair_reflection(hki, hij);
        else pair_reflection(hmj, hji);
        copy_from = Connectivity::edge(m_reflection[hij]);
        break;
      case 111143: // sheet edge next to a quad
        set_type_and_reflection(hij, virtual_diagonal, hij);
        set_type_and_reflection(hji, virtual_diagonal, hji);
        break;
      case 222243:
        set_type_and_reflection(hij, virtual_diagonal, hij);
        set_type_and_reflection(hji, virtual_diagonal, hji);
        slots[number_of_slots++] = 5;
        break;
      case 144442:
        set_type_and_reflection(hij, crossing_symmetry, hij);
        set_type_and_reflection(hji, crossing_symmetry, hji);
        break;
      case 413324: // quad next to a quad
        set_type_and_reflection(hij, virtual_diagonal, hij);
        set_type_and_reflection(hji, virtual_diagonal, hji);
        slots[number_of_slots++] = 6;
        slots[number_of_slots++] = 1;
        break;
      case 423314:
        set_type_and_reflection(hij, virtual_diagonal, hij);
        set_type_and_reflection(hji, virtual_diagonal, hji);
        slots[number_of_slots++] = 1;
        slots[number_of_slots++] = 6;
        break;
      case 134414:
        set_type(hij, first_sheet);
        set_type(hji, first_sheet);
        break;
      case 234424: {
        set_type(hij, second_sheet);
        set_type(hji, second_sheet);
        // the mirror is read on the unflipped quad: prev(opp(hmj)) (resp. prev(opp(hki)))
        if (!reverse) pair_reflection(hji, m_connectivity.prev(hmj ^ 1));
        else pair_reflection(hij, m_connectivity.prev(hki ^ 1));
        copy_from = Connectivity::edge(m_reflection[hij]);
        break;
      }
      case 314423: case 324413: // switch of a virtual diagonal: no relabelling
        break;
      case 111111:
        break;
      case 222222:
        if (tag == 1 && mirror_of >= 0) copy_from = mirror_of; // exact symmetry, also for Euclidean flips
        break;
      default:
        ++stats.unexpected_configurations;
        return false;
      }
      if (reverse)
        for (int s = 0; s < number_of_slots; ++s) slots[s] = 7 - slots[s];
    }
    // A new edge whose mirror already exists (the sheet-one copy of a 1-1 flip, or the second edge of
    // a pair re-paired by hand) takes the mirror's coordinate: equal in exact arithmetic, and copying
    // makes lambda(R e) == lambda(e) hold bitwise, for Euclidean flips too.
    if (copy_from == e) copy_from = -1;
    atomic_flip(hij, tag == 1, copy_from, kind, true, change_begin);
    ++stats.flips;
    for (int s = 0; s < number_of_slots; ++s) {
      const Index h = slots[s] == 1 ? hki : slots[s] == 2 ? hjk : slots[s] == 5 ? him : hmj;
      table_flip(Connectivity::edge(h), 2, -1, kind, stats);
    }
    return true;
  }

  // R(x) = y, R(y) = x and the same on their opposites
  void pair_reflection(Index x, Index y)
  {
    set_reflection(x, y);
    set_reflection(y, x);
    set_reflection(x ^ 1, y ^ 1);
    set_reflection(y ^ 1, x ^ 1);
  }

  // One step of the work loop: the flip of e and, for a sheet-one edge, of its mirror.
  bool symmetric_flip(Index e, Flip_kind kind, Delaunay_result& stats)
  {
    if (!m_is_double_cover) {
      if (!atomic_flip(2 * e, false, -1, kind, true)) return false;
      ++stats.flips;
      return true;
    }
    const char t0 = m_type[2 * e], t1 = m_type[2 * e + 1];
    const Index mirror = (t0 == first_sheet && t1 == first_sheet) ? Connectivity::edge(m_reflection[2 * e]) : -1;
    if (!table_flip(e, 0, -1, kind, stats)) return false;
    if (mirror >= 0) table_flip(mirror, 1, e, kind, stats);
    return true;
  }

  void push(Index e)
  {
    // a sheet-two edge is tested through its sheet-one mirror
    if (m_is_double_cover && m_type[2 * e] == second_sheet && m_type[2 * e + 1] == second_sheet)
      e = Connectivity::edge(m_reflection[2 * e]);
    if (m_in_queue[e]) return;
    m_in_queue[e] = 1;
    m_queue[m_queue_tail] = e;
    if (++m_queue_tail == m_queue.size()) m_queue_tail = 0;
  }

  Delaunay_result make_delaunay_impl(const Delaunay_options& options, Flip_kind kind)
  {
    Delaunay_result result;
    const Index ne = number_of_edges();
    const std::size_t max_flips =
        options.max_flips > 0 ? options.max_flips : 100 * static_cast<std::size_t>(ne) + 1000;
    const bool check = options.check_reflection_after_each_flip
#ifndef NDEBUG
                       || true
#endif
        ;
    // FIFO ring of capacity ne + 1; the in-queue flags keep every edge in it at most once
    m_queue_head = m_queue_tail = 0;
    std::fill(m_in_queue.begin(), m_in_queue.end(), char(0));
    for (Index e = 0; e < ne; ++e) {
      const char t0 = m_type[2 * e], t1 = m_type[2 * e + 1];
      if (t0 == closed_halfedge || t0 == first_sheet || t0 == crossing_symmetry || t1 == first_sheet) {
        m_in_queue[e] = 1;
        m_queue[m_queue_tail++] = e;
      }
    }
    if (options.shuffle_seed != 0) {
      std::mt19937 rng(options.shuffle_seed);
      std::shuffle(m_queue.begin(), m_queue.begin() + static_cast<std::ptrdiff_t>(m_queue_tail), rng);
    }
    while (m_queue_head != m_queue_tail) {
      const Index e = m_queue[m_queue_head];
      if (++m_queue_head == m_queue.size()) m_queue_head = 0;
      m_in_queue[e] = 0;
      const char t0 = m_type[2 * e], t1 = m_type[2 * e + 1];
      if ((t0 == second_sheet && t1 == second_sheet) || t0 == virtual_diagonal) continue;
      ++result.delaunay_tests;
      if (!is_non_delaunay(e, kind)) continue;
      if (result.flips >= max_flips) {
        result.reached_flip_limit = true;
        break;
      }
      const std::size_t first_record = m_sequence.flips.size();
      if (!symmetric_flip(e, kind, result)) continue;
      ++result.symmetric_flips;
      for (std::size_t r = first_record; r < m_sequence.flips.size(); ++r) {
        const Index h = m_sequence.flips[r].halfedge;
        push(Connectivity::edge(m_connectivity.next(h)));
        push(Connectivity::edge(m_connectivity.prev(h)));
        push(Connectivity::edge(m_connectivity.next(h ^ 1)));
        push(Connectivity::edge(m_connectivity.prev(h ^ 1)));
      }
      if (check && m_is_double_cover) {
        const std::string problem = check_reflection_structure();
        if (!problem.empty())
          throw std::logic_error("Penner_triangulation: reflection structure broken by a flip: " + problem);
      }
    }
    result.success = !result.reached_flip_limit && result.unexpected_configurations == 0;
    return result;
  }

  bool m_is_double_cover = false;
  Connectivity m_connectivity, m_initial_connectivity;
  std::vector<double> m_lambda;
  std::vector<char> m_type, m_initial_type;
  std::vector<int> m_reflection, m_initial_reflection;
  std::vector<int> m_vertex_to_source, m_vertex_reflection, m_face_to_source, m_edge_to_source, m_edge_coordinate;
  std::vector<char> m_face_in_first_sheet;
  Index m_number_of_coordinates = 0;
  Index m_number_of_source_edges = 0;
  Eigen::VectorXd m_initial_coordinates;
  Flip_sequence m_sequence;
  bool m_track_jacobian = false;
  internal::Sparse_row_matrix m_jacobian;
  std::vector<Index> m_queue;
  std::vector<char> m_in_queue;
  std::size_t m_queue_head = 0, m_queue_tail = 0;
  Delaunay_result m_construction_result;
  std::size_t m_construction_flips = 0;
  // scratch of the const Jacobian assembly (not thread safe, like the accumulator of m_jacobian)
  mutable std::vector<double> m_angle_scratch, m_cotangent_scratch;
  Flip_observer m_observer;
};

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTRINSIC_PENNER_TRIANGULATION_H
