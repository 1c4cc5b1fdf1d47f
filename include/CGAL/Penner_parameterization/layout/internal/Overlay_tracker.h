// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_LAYOUT_INTERNAL_OVERLAY_TRACKER_H
#define CGAL_PENNER_PARAMETERIZATION_LAYOUT_INTERNAL_OVERLAY_TRACKER_H

#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>
#include <CGAL/Penner_parameterization/intrinsic/internal/Halfedge_connectivity.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

/// Follows the edges of the initial connectivity (the *input curves*) through the Ptolemy flips that
/// take a decorated hyperbolic surface to its Delaunay triangulation (manual, section PennerOverlayDetails;
/// Capouellez and Zorin 2023). Every input curve stays a geodesic; it is stored as the ordered list of its
/// crossings with the current edges.
///
/// Geometry. An ideal vertex carries a decorated light-like vector p in R^{2,1} with
/// <p_u, p_v> = -l_uv^2 / 2. A point of edge uv is [(1 - t) p_u + t p_v]; the parameter t does not
/// depend on the triangle the edge is seen from, and it is the Euclidean barycentric coordinate of the
/// point when the triangle is drawn with the lengths l (the identification of a Euclidean and an
/// ideal triangle that maps barycentric coordinates b to [sum b_v p_v]). Inside the quad of a flip all
/// points are written in the basis (p_i, p_j, p_k) of one triangle, p_l = x p_i + y p_j + z p_k in
/// closed form, and a crossing with the new diagonal is a linear combination of the two ends of a
/// curve segment. The position of a crossing along its input curve (from q0 to q1) follows from
/// gamma = (-<Z, q0>, -<Z, q1>) / (l_in^2 / 2), linear in the representative Z; its parameter is
/// s = gamma_0 / (gamma_0 + gamma_1).
///
/// Order. The crossings of the new diagonal are ordered combinatorially, from the order of their
/// segments' ends on the quad boundary (the segments are disjoint chords), so the topology never
/// depends on round-off; numerical parameters that disagree with it are counted in
/// `order_violations()`, a sign that higher precision is needed.
///
/// `FT` is `double` or a multiprecision type; the flips recompute the coordinates in `FT`.
template <typename FT>
class Overlay_tracker
{
public:
  using Index = int;
  using Connectivity = Halfedge_connectivity;

  /// a crossing of an input curve with a current edge
  struct Node
  {
    Index curve = -1;
    Index edge = -1;
    FT t = FT(0);           ///< position along halfedge 2 * edge, from its source
    Index enters = -1;      ///< halfedge of `edge` whose face the curve enters, walking from its start
    FT gamma0 = FT(0), gamma1 = FT(0); ///< position along the curve (see the class comment)
    Index prev = -1, next = -1;        ///< neighbours along the curve
  };

  /// curve c is edge c of `initial`, from source(2c) to target(2c); `lambda` are the log squared
  /// lengths of the edges of `initial` (the decoration does not change under Ptolemy flips)
  Overlay_tracker(const Connectivity& initial, std::vector<FT> lambda)
    : m_conn(initial), m_lambda(std::move(lambda))
  {
    const Index ne = m_conn.number_of_edges();
    if (static_cast<Index>(m_lambda.size()) != ne)
      throw std::invalid_argument("Overlay_tracker: one coordinate per edge expected");
    m_curve_lambda = m_lambda;
    m_curve_start.resize(ne);
    m_curve_end.resize(ne);
    m_first.assign(ne, -1);
    m_last.assign(ne, -1);
    m_coincident.resize(ne);
    m_edge_curve.resize(ne);
    m_edge_nodes.assign(ne, {});
    for (Index c = 0; c < ne; ++c) {
      m_curve_start[c] = m_conn.source(2 * c);
      m_curve_end[c] = m_conn.target(2 * c);
      m_coincident[c] = 2 * c;
      m_edge_curve[c] = c;
    }
  }

  /// replays the flips of `sequence` (recorded by `Penner_triangulation` from the connectivity given
  /// to the constructor)
  void replay(const Flip_sequence& sequence)
  {
    for (const Flip_record& r : sequence.flips) flip(r.halfedge, r.clockwise);
  }

  /// Ptolemy flip of the edge of `h`, ccw or cw (see `Halfedge_connectivity`)
  void flip(Index h, bool clockwise);

  const Connectivity& connectivity() const { return m_conn; }
  const std::vector<FT>& lambdas() const { return m_lambda; }
  const FT& lambda(Index e) const { return m_lambda[e]; }
  Index number_of_curves() const { return static_cast<Index>(m_first.size()); }
  const Node& node(Index n) const { return m_nodes[n]; }
  /// crossings of edge e, ordered along halfedge 2e
  const std::vector<Index>& edge_nodes(Index e) const { return m_edge_nodes[e]; }
  Index first_node(Index c) const { return m_first[c]; }
  Index last_node(Index c) const { return m_last[c]; }
  Index curve_start(Index c) const { return m_curve_start[c]; }
  Index curve_end(Index c) const { return m_curve_end[c]; }
  /// the current halfedge that runs along curve c in its direction, or -1 when c crosses edges
  Index coincident_halfedge(Index c) const { return m_first[c] < 0 ? m_coincident[c] : -1; }
  /// parameter of node n along its curve, from the curve's start
  FT curve_parameter(Index n) const { return m_nodes[n].gamma0 / (m_nodes[n].gamma0 + m_nodes[n].gamma1); }
  std::size_t number_of_nodes() const { return m_nodes.size() - m_free.size(); }
  std::size_t order_violations() const { return m_order_violations; }
  std::size_t flips() const { return m_flips; }

  /// checks the data structure: linked lists against edge lists, enters halfedges, parameter ranges;
  /// returns an empty string when valid
  std::string check() const;

private:
  enum End_kind { corner_end, node_end };
  struct End
  {
    End_kind kind = corner_end;
    int corner = -1;   // 0..3 = i, j, k, l
    Index node = -1;
    Index side = -1;   // quad halfedge the node lies on
  };
  struct Segment
  {
    Index curve = -1;
    End start, end;
    Index removed = -1; // node on the flipped edge, or -1
  };
  using Vec = std::array<FT, 3>;

  static FT log_sum_exp(const FT& a, const FT& b)
  {
    using std::exp;
    using std::log;
    const FT hi = a > b ? a : b, lo = a > b ? b : a;
    return hi + log(FT(1) + exp(lo - hi));
  }

  Index new_node()
  {
    if (!m_free.empty()) {
      const Index n = m_free.back();
      m_free.pop_back();
      m_nodes[n] = Node();
      return n;
    }
    m_nodes.emplace_back();
    m_rank_even.push_back(-1);
    m_rank_odd.push_back(-1);
    return static_cast<Index>(m_nodes.size()) - 1;
  }

  Connectivity m_conn;
  std::vector<FT> m_lambda, m_curve_lambda;
  std::vector<Index> m_curve_start, m_curve_end, m_first, m_last, m_coincident, m_edge_curve;
  std::vector<std::vector<Index>> m_edge_nodes;
  std::vector<Node> m_nodes;
  std::vector<Index> m_free;
  std::vector<int> m_rank_even, m_rank_odd; // scratch: rank of a node's end on a quad side
  int m_i_corner_rank = 0, m_j_corner_rank = 0;
  std::size_t m_order_violations = 0;
  std::size_t m_flips = 0;
};

template <typename FT>
void Overlay_tracker<FT>::flip(Index h, bool clockwise)
{
  using std::exp;
  const Index o = h ^ 1;
  const Index a = m_conn.next(h), b = m_conn.next(a), c = m_conn.next(o), d = m_conn.next(c);
  const Index e = Connectivity::edge(h);
  const Index f0 = m_conn.face(h), f1 = m_conn.face(o);
  if (f0 == f1) throw std::logic_error("Overlay_tracker: flip of a self-adjacent edge");
  ++m_flips;

  // Coordinates: corners i = source(h), j = target(h), k = target(a), l = target(c).
  const FT le = m_lambda[e], la = m_lambda[Connectivity::edge(a)], lb = m_lambda[Connectivity::edge(b)],
           lc = m_lambda[Connectivity::edge(c)], ld = m_lambda[Connectivity::edge(d)];
  const FT ln = FT(2) * log_sum_exp((la + lc) / FT(2), (lb + ld) / FT(2)) - le; // Ptolemy, eq. (8)
  const FT x = exp((ld + ln - lb - le) / FT(2)), y = exp((lc + ln - la - le) / FT(2)),
           z = -exp((ld + lc - lb - la) / FT(2));
  const Vec corner_vec[4] = {Vec{FT(1), FT(0), FT(0)}, Vec{FT(0), FT(1), FT(0)}, Vec{FT(0), FT(0), FT(1)},
                             Vec{x, y, z}};
  enum { I = 0, J = 1, K = 2, L = 3 };
  // quad sides: halfedge, source corner, target corner, the corner opposite in its face
  const Index side_he[4] = {a, b, c, d};
  const int side_src[4] = {J, K, I, L}, side_tgt[4] = {K, I, L, J}, side_opp[4] = {I, J, J, I};
  auto side_slot = [&](Index s) {
    for (int q = 0; q < 4; ++q)
      if (side_he[q] == s) return q;
    return -1;
  };
  // the corner of face(s) opposite halfedge s, for s one of h, o, a, b, c, d
  auto opposite_corner = [&](Index s) -> int {
    if (s == h) return K;
    if (s == o) return L;
    const int q = side_slot(s);
    if (q < 0) throw std::logic_error("Overlay_tracker: segment leaves the quad");
    return side_opp[q];
  };
  // true for ends on the i side of the new diagonal, false for the j side; corners k, l have neither
  auto on_i_side = [&](const End& x_end) {
    if (x_end.kind == corner_end) return x_end.corner == I;
    const int q = side_slot(x_end.side);
    return q == 1 || q == 2;
  };
  auto is_corner_kl = [&](const End& x_end) {
    return x_end.kind == corner_end && (x_end.corner == K || x_end.corner == L);
  };

  // 1. The curve segments inside the quad, each between two ends on its boundary.
  std::vector<Segment> segments;
  // `last` is the crossing before `next_node` (the start node, or -1 when the walk starts at a corner)
  auto walk = [&](Index curve, End start, Index last, Index next_node) {
    Segment s;
    s.curve = curve;
    s.start = start;
    Index cur = next_node;
    while (true) {
      if (cur < 0) {
        s.end.kind = corner_end;
        s.end.corner = opposite_corner(m_nodes[last].enters);
        break;
      }
      const Node& n = m_nodes[cur];
      if (n.edge == e) {
        if (s.removed >= 0) throw std::logic_error("Overlay_tracker: a segment crosses the diagonal twice");
        s.removed = cur;
        last = cur;
        cur = n.next;
        continue;
      }
      s.end.kind = node_end;
      s.end.node = cur;
      s.end.side = n.enters ^ 1;
      if (side_slot(s.end.side) < 0) throw std::logic_error("Overlay_tracker: segment end off the quad");
      break;
    }
    segments.push_back(s);
  };
  for (int q = 0; q < 4; ++q) {
    const Index s = side_he[q];
    if (q > 0 && std::find(side_he, side_he + q, s) != side_he + q) continue;
    for (const Index n : m_edge_nodes[Connectivity::edge(s)]) {
      const Node& node = m_nodes[n];
      if (node.enters == s) {
        End st;
        st.kind = node_end;
        st.node = n;
        st.side = s;
        walk(node.curve, st, n, node.next);
      } else if (node.prev < 0) {
        // the curve starts at the corner opposite s and leaves the quad here
        Segment seg;
        seg.curve = node.curve;
        seg.start.kind = corner_end;
        seg.start.corner = side_opp[q];
        seg.end.kind = node_end;
        seg.end.node = n;
        seg.end.side = s;
        segments.push_back(seg);
      }
    }
  }
  for (const Index n : m_edge_nodes[e]) {
    const Node& node = m_nodes[n];
    if (node.prev >= 0) continue;
    End st;
    st.kind = corner_end;
    st.corner = node.enters == o ? K : L;
    walk(node.curve, st, -1, n);
  }
  const Index diagonal_curve = m_edge_curve[e];
  if (diagonal_curve >= 0) {
    Segment seg;
    seg.curve = diagonal_curve;
    seg.start.kind = corner_end;
    seg.end.kind = corner_end;
    const bool along_h = m_coincident[diagonal_curve] == h;
    seg.start.corner = along_h ? I : J;
    seg.end.corner = along_h ? J : I;
    segments.push_back(seg);
  }

  // 2. Ranks of the ends on the two arcs of the quad boundary cut by the new diagonal l -> k:
  // i arc = side c from l to i, corner i, side b from i to k; j arc = side d from l to j, corner j,
  // side a from j to k.
  auto ordered_along = [&](Index s) {
    std::vector<Index> nodes = m_edge_nodes[Connectivity::edge(s)];
    if (s & 1) std::reverse(nodes.begin(), nodes.end());
    return nodes;
  };
  auto set_rank = [&](Index n, Index s, int r) {
    if (s & 1) m_rank_odd[n] = r;
    else m_rank_even[n] = r;
  };
  auto rank_of = [&](const End& x_end, bool i_arc) -> int {
    if (x_end.kind == corner_end) return i_arc ? m_i_corner_rank : m_j_corner_rank;
    return (x_end.side & 1) ? m_rank_odd[x_end.node] : m_rank_even[x_end.node];
  };
  {
    int r = 0;
    std::vector<Index> along_c = ordered_along(c); // i -> l
    for (auto it = along_c.rbegin(); it != along_c.rend(); ++it) set_rank(*it, c, r++);
    m_i_corner_rank = r++;
    std::vector<Index> along_b = ordered_along(b); // k -> i
    for (auto it = along_b.rbegin(); it != along_b.rend(); ++it) set_rank(*it, b, r++);
    r = 0;
    for (const Index n : ordered_along(d)) set_rank(n, d, r++); // l -> j
    m_j_corner_rank = r++;
    for (const Index n : ordered_along(a)) set_rank(n, a, r++); // j -> k
  }

  // 3. New crossings with the diagonal l -> k: n . v = 0 with n = p_k x p_l = (-y, x, 0).
  auto end_point = [&](const End& x_end, Index curve, bool is_start, Vec& p, FT& g0, FT& g1) {
    if (x_end.kind == corner_end) {
      p = corner_vec[x_end.corner];
      g0 = is_start ? FT(0) : FT(1);
      g1 = is_start ? FT(1) : FT(0);
      (void)curve;
      return;
    }
    const Node& n = m_nodes[x_end.node];
    const int q = side_slot(x_end.side);
    const FT tau = (x_end.side & 1) ? FT(1) - n.t : n.t; // along the side halfedge
    const Vec& ps = corner_vec[side_src[q]];
    const Vec& pt = corner_vec[side_tgt[q]];
    for (int r = 0; r < 3; ++r) p[r] = (FT(1) - tau) * ps[r] + tau * pt[r];
    g0 = n.gamma0;
    g1 = n.gamma1;
  };
  struct Crossing
  {
    std::size_t segment;
    int rank_i, rank_j;
    FT t_from_l;
    FT gamma0, gamma1;
    bool from_i; // the curve runs from the i side to the j side
  };
  std::vector<Crossing> crossings;
  for (std::size_t si = 0; si < segments.size(); ++si) {
    const Segment& s = segments[si];
    if (is_corner_kl(s.start) || is_corner_kl(s.end)) continue;
    const bool si_start = on_i_side(s.start), si_end = on_i_side(s.end);
    if (si_start == si_end) continue;
    Vec X, Y;
    FT gx0, gx1, gy0, gy1;
    end_point(s.start, s.curve, true, X, gx0, gx1);
    end_point(s.end, s.curve, false, Y, gy0, gy1);
    FT sx = -y * X[0] + x * X[1], sy = -y * Y[0] + x * Y[1];
    using std::abs;
    const FT alpha = abs(sy), beta = abs(sx);
    Vec W;
    for (int r = 0; r < 3; ++r) W[r] = alpha * X[r] + beta * Y[r];
    const FT mu_l = (W[0] + W[1]) / (x + y);
    const FT mu_k = W[2] - mu_l * z;
    const FT norm = mu_l + mu_k;
    Crossing cr;
    cr.segment = si;
    cr.from_i = si_start;
    cr.rank_i = rank_of(si_start ? s.start : s.end, true);
    cr.rank_j = rank_of(si_start ? s.end : s.start, false);
    cr.t_from_l = mu_k / norm;
    cr.gamma0 = (alpha * gx0 + beta * gy0) / norm;
    cr.gamma1 = (alpha * gx1 + beta * gy1) / norm;
    crossings.push_back(cr);
  }
  std::sort(crossings.begin(), crossings.end(), [](const Crossing& p, const Crossing& q) {
    return p.rank_i != q.rank_i ? p.rank_i < q.rank_i : p.rank_j < q.rank_j;
  });
  for (std::size_t r = 1; r < crossings.size(); ++r)
    if (!(crossings[r - 1].t_from_l < crossings[r].t_from_l)) ++m_order_violations;
  for (const Crossing& cr : crossings)
    if (!(cr.t_from_l > FT(0) && cr.t_from_l < FT(1))) ++m_order_violations;

  // 4. Unlink the crossings of the old diagonal and flip the connectivity.
  for (const Index n : m_edge_nodes[e]) m_free.push_back(n);
  m_edge_nodes[e].clear();
  if (diagonal_curve >= 0) m_edge_curve[e] = -1;
  if (clockwise) m_conn.flip_cw(h);
  else m_conn.flip_ccw(h);
  m_lambda[e] = ln;
  // after a ccw flip h runs l -> k and face(h) holds corner i; after a cw flip h runs k -> l and
  // face(h) holds corner j
  const Index into_i_face = clockwise ? o : h, into_j_face = clockwise ? h : o;
  const bool even_runs_l_to_k = ((2 * e) == h) != clockwise;

  // 5. Relink the curves.
  std::vector<Index> new_nodes(segments.size(), -1);
  for (const Crossing& cr : crossings) {
    const Segment& s = segments[cr.segment];
    const Index n = new_node();
    Node& node = m_nodes[n];
    node.curve = s.curve;
    node.edge = e;
    node.t = even_runs_l_to_k ? cr.t_from_l : FT(1) - cr.t_from_l;
    node.enters = cr.from_i ? into_j_face : into_i_face;
    node.gamma0 = cr.gamma0;
    node.gamma1 = cr.gamma1;
    new_nodes[cr.segment] = n;
    m_edge_nodes[e].push_back(n);
  }
  if (!even_runs_l_to_k) std::reverse(m_edge_nodes[e].begin(), m_edge_nodes[e].end());
  for (std::size_t si = 0; si < segments.size(); ++si) {
    const Segment& s = segments[si];
    const Index before = s.start.kind == node_end ? s.start.node : -1;
    const Index after = s.end.kind == node_end ? s.end.node : -1;
    const Index middle = new_nodes[si];
    if (s.removed < 0 && middle < 0) continue; // the segment did not change
    Index left = before;
    if (middle >= 0) {
      m_nodes[middle].prev = before;
      if (before >= 0) m_nodes[before].next = middle;
      else m_first[s.curve] = middle;
      left = middle;
    }
    if (left >= 0) m_nodes[left].next = after;
    else m_first[s.curve] = after;
    if (after >= 0) m_nodes[after].prev = left;
    else m_last[s.curve] = left;
    if (m_first[s.curve] < 0) {
      // a curve from k to l through the old diagonal now runs along the new one
      if (!is_corner_kl(s.start) || !is_corner_kl(s.end))
        throw std::logic_error("Overlay_tracker: curve lost its crossings");
      m_edge_curve[e] = s.curve;
      const bool starts_at_l = s.start.corner == L;
      m_coincident[s.curve] = (starts_at_l == even_runs_l_to_k) ? 2 * e : 2 * e + 1;
    }
  }
}

template <typename FT>
std::string Overlay_tracker<FT>::check() const
{
  std::vector<char> live(m_nodes.size(), 1);
  for (const Index n : m_free) live[n] = 0;
  std::size_t on_edges = 0;
  for (Index x = 0; x < static_cast<Index>(m_edge_nodes.size()); ++x) {
    FT previous = FT(0);
    for (const Index n : m_edge_nodes[x]) {
      ++on_edges;
      const Node& node = m_nodes[n];
      if (!live[n] || node.edge != x) return "node " + std::to_string(n) + " on the wrong edge list";
      if (Connectivity::edge(node.enters) != x) return "enters of node " + std::to_string(n) + " off its edge";
      if (!(node.t > previous) || !(node.t < FT(1))) return "parameters out of order on edge " + std::to_string(x);
      previous = node.t;
    }
  }
  std::size_t on_curves = 0;
  for (Index c = 0; c < number_of_curves(); ++c) {
    Index prev = -1;
    for (Index n = m_first[c]; n >= 0; n = m_nodes[n].next) {
      if (++on_curves > m_nodes.size()) return "cycle in curve " + std::to_string(c);
      if (m_nodes[n].prev != prev || m_nodes[n].curve != c) return "broken links in curve " + std::to_string(c);
      if (prev >= 0 && m_conn.face(m_nodes[prev].enters) != m_conn.face(m_nodes[n].enters ^ 1))
        return "consecutive crossings of curve " + std::to_string(c) + " are not in one face";
      prev = n;
    }
    if (m_last[c] != prev) return "last node of curve " + std::to_string(c);
    if (m_first[c] < 0) {
      const Index hc = m_coincident[c];
      if (m_conn.source(hc) != m_curve_start[c] || m_conn.target(hc) != m_curve_end[c])
        return "coincident curve " + std::to_string(c) + " off its edge";
    } else {
      const Node& f = m_nodes[m_first[c]];
      if (m_conn.target(m_conn.next(f.enters ^ 1)) != m_curve_start[c]) return "curve " + std::to_string(c) + " does not start at its vertex";
      const Node& l = m_nodes[m_last[c]];
      if (m_conn.target(m_conn.next(l.enters)) != m_curve_end[c])
        return "curve " + std::to_string(c) + " does not end at its vertex";
    }
  }
  if (on_curves != on_edges) return "crossing counts differ between curves and edges";
  return std::string();
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_LAYOUT_INTERNAL_OVERLAY_TRACKER_H
