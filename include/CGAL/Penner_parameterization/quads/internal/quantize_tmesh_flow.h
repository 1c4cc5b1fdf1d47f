// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_QUANTIZE_TMESH_FLOW_H
#define CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_QUANTIZE_TMESH_FLOW_H

// The flow machinery behind quantize_tmesh() (quantize_tmesh.h): one connected component of the
// bidirected graph of Heistermann, Warnett, Bommes 2023 (Bi-MDF), and the min-cost-flow networks built
// from it for LEMON's NetworkSimplex. The manual's section PennerQuantization describes the model and
// what each solve proves.

#include <lemon/network_simplex.h>
#include <lemon/list_graph.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {
namespace tmesh_flow {

constexpr long long infinite = -1;

/// One edge of the bidirected graph. At node n, sum over head ends of x minus sum over tail ends of
/// x is 0; a self-loop (u == v) thus counts twice at its node.
struct Bi_edge
{
  int u = 0, v = 0;
  bool u_head = true, v_head = true;
  long long lower = 0;
  double tau = 0., weight = 0.; // weight 0: no cost (patch edges, the boundary loop)
  bool boundary = false;        // an arc on one side only: v is the boundary node
};

struct Bi_graph
{
  int nodes = 0;
  std::vector<Bi_edge> edges;
};

inline double edge_cost(const Bi_edge& e, long long x)
{
  const double d = double(x) - e.tau;
  return e.weight * d * d;
}

/// c(x + k) - c(x), written so that it does not cancel for large x
inline double step_cost(const Bi_edge& e, long long x, long long k)
{
  return e.weight * double(k) * (2. * (double(x) - e.tau) + double(k));
}

inline double total_cost(const Bi_graph& g, const std::vector<long long>& x)
{
  double c = 0.;
  for (std::size_t e = 0; e < g.edges.size(); ++e) c += edge_cost(g.edges[e], x[e]);
  return c;
}

/// heads minus tails of x at every node
inline std::vector<long long> imbalance(const Bi_graph& g, const std::vector<long long>& x)
{
  std::vector<long long> b(std::size_t(g.nodes), 0);
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const Bi_edge& be = g.edges[e];
    b[std::size_t(be.u)] += be.u_head ? x[e] : -x[e];
    b[std::size_t(be.v)] += be.v_head ? x[e] : -x[e];
  }
  return b;
}

// ---------------------------------------------------------------------------------------------------
// Networks and their solve

/// An arc of a min-cost-flow network; a unit of its flow changes bidirected edge `edge` by `delta`
/// (in half units in the relaxation).
struct Net_arc
{
  int source = 0, target = 0;
  long long capacity = infinite;
  double cost = 0.;
  std::size_t edge = 0;
  int delta = 1;
};

struct Network
{
  int nodes = 0;
  std::vector<long long> supply; // LEMON's sign: outflow - inflow
  std::vector<Net_arc> arcs;
};

enum class Net_status { optimal, infeasible, unbounded, too_costly };

struct Net_solution
{
  Net_status status = Net_status::infeasible;
  std::vector<long long> flow;    // per arc
  long double objective = 0.;     // sum of flow times the integer cost, in units of 1/scale
  double scale = 1.;
};

/// solves `net` by LEMON's NetworkSimplex on integer costs c * 2^k. k is chosen so that the sum of
/// |c * 2^k| is at most 2^50: node potentials stay within NetworkSimplex's artificial cost (2^62 for
/// long long) plus that sum, so no reduced cost overflows, and the cost resolution is 2^-50 of the
/// total (libSatsuma uses a fixed 2^20 and refuses sums above 2^40, Heistermann et al. 2023).
inline Net_solution solve_network(const Network& net)
{
  Net_solution out;
  long double sum = 0.;
  for (const Net_arc& a : net.arcs) sum += std::fabs((long double)a.cost);
  if (!std::isfinite((double)sum)) {
    out.status = Net_status::too_costly;
    return out;
  }
  int exponent = 0;
  if (sum > 0.) exponent = 50 - int(std::ceil(std::log2((double)sum)));
  exponent = std::max(-1000, std::min(1000, exponent));
  out.scale = std::ldexp(1., exponent);
  long long supply_sum = 0;
  for (long long s : net.supply) supply_sum += s;
  if (supply_sum != 0) return out; // cannot happen for a balanced graph; reported as infeasible

  // ListDigraph rather than SmartDigraph: GCC 12 warns (-Wmaybe-uninitialized) inside
  // SmartDigraph::addNode() once it is inlined here
  lemon::ListDigraph g;
  g.reserveNode(net.nodes);
  g.reserveArc(int(net.arcs.size()));
  std::vector<lemon::ListDigraph::Node> node(std::size_t(net.nodes));
  for (auto& n : node) n = g.addNode();
  for (const Net_arc& a : net.arcs) g.addArc(node[std::size_t(a.source)], node[std::size_t(a.target)]);
  lemon::ListDigraph::ArcMap<long long> capacity(g), cost(g);
  lemon::ListDigraph::NodeMap<long long> supply(g);
  std::vector<long long> integer_cost(net.arcs.size());
  long double rounded_sum = 0.;
  for (std::size_t i = 0; i < net.arcs.size(); ++i) {
    const lemon::ListDigraph::Arc arc = g.arcFromId(int(i));
    capacity[arc] = net.arcs[i].capacity == infinite ? std::numeric_limits<long long>::max() : net.arcs[i].capacity;
    integer_cost[i] = std::llround((double)((long double)net.arcs[i].cost * out.scale));
    cost[arc] = integer_cost[i];
    rounded_sum += std::fabs((long double)integer_cost[i]);
  }
  if (rounded_sum > std::ldexp(1., 52)) {
    out.status = Net_status::too_costly;
    return out;
  }
  for (std::size_t n = 0; n < node.size(); ++n) supply[node[n]] = net.supply[n];

  lemon::NetworkSimplex<lemon::ListDigraph, long long, long long> simplex(g);
  simplex.upperMap(capacity).costMap(cost).supplyMap(supply);
  const auto status = simplex.run();
  if (status == decltype(simplex)::INFEASIBLE) return out;
  if (status == decltype(simplex)::UNBOUNDED) {
    out.status = Net_status::unbounded;
    return out;
  }
  out.status = Net_status::optimal;
  out.flow.resize(net.arcs.size());
  for (std::size_t i = 0; i < net.arcs.size(); ++i) {
    out.flow[i] = simplex.flow(g.arcFromId(int(i)));
    out.objective += (long double)out.flow[i] * (long double)integer_cost[i];
  }
  return out;
}

/// per bidirected edge: the sum of delta * flow
inline std::vector<long long> edge_changes(const Network& net, const Net_solution& s, std::size_t edges)
{
  std::vector<long long> change(edges, 0);
  for (std::size_t i = 0; i < net.arcs.size(); ++i) change[net.arcs[i].edge] += net.arcs[i].delta * s.flow[i];
  return change;
}

// ---------------------------------------------------------------------------------------------------
// Blocks: the convex cost of one edge as parallel arcs of increasing unit cost (Bi-MDF's linearization)

/// `capacity` units of change `delta`, each at `cost`
struct Block
{
  long long capacity = infinite;
  double cost = 0.;
  int delta = 1;
};

/// Unit blocks of the exact marginal costs for x in [lo, hi] around base g (lower <= lo <= g <= hi <=
/// upper), then one block above hi (up to `upper`, unbounded if infinite) and one down to `lower`,
/// both at the last marginal. By convexity the blocks' piecewise-linear function is <= c everywhere
/// and equal to c on [lo - 1, hi + 1], so a flow optimum that stays there is an optimum of c.
inline std::vector<Block> window_blocks(const Bi_edge& e, long long g, long long lo, long long hi, long long lower,
                                        long long upper = infinite)
{
  std::vector<Block> b;
  if (e.weight == 0.) {
    if (upper == infinite || upper > g) b.push_back({upper == infinite ? infinite : upper - g, 0., +1});
    if (g > lower) b.push_back({g - lower, 0., -1});
    return b;
  }
  for (long long k = g; k < hi; ++k) b.push_back({1, step_cost(e, k, 1), +1});
  if (upper == infinite || upper > hi)
    b.push_back({upper == infinite ? infinite : upper - hi, step_cost(e, hi, 1), +1});
  for (long long k = g; k > lo; --k) b.push_back({1, step_cost(e, k, -1), -1});
  if (lo > lower) b.push_back({lo - lower, step_cost(e, lo, -1), -1});
  return b;
}

/// Blocks of two units at the average of two marginals around the evened guess (Heistermann et al.
/// 2023, "even" linearization), `pairs` of them each way, then tails. The upper tail is not allowed a
/// negative cost (an uncapacitated negative arc could make the flow unbounded), so blocks are added
/// until its cost is >= 0. In the double cover, copies carrying f0 and f1 units are charged
/// (c(g + 2 f0) + c(g + 2 f1)) / 2 - c(g) >= c(g + f0 + f1) - c(g) by convexity, never less than the
/// bidirected change costs: every cover flow of negative cost around a feasible g is an improvement.
inline std::vector<Block> even_blocks(const Bi_edge& e, long long g, int pairs)
{
  std::vector<Block> b;
  if (e.weight == 0.) return window_blocks(e, g, g, g, e.lower);
  long long v = g;
  for (int j = 0; j < pairs; ++j, v += 2) b.push_back({2, step_cost(e, v, 2) / 2., +1});
  while (step_cost(e, v, 2) < 0.) {
    b.push_back({2, step_cost(e, v, 2) / 2., +1});
    v += 2;
  }
  b.push_back({infinite, step_cost(e, v, 2) / 2., +1});
  v = g;
  long long room = g - e.lower;
  for (int j = 0; j < pairs && room > 0; ++j) {
    const long long c = std::min<long long>(2, room);
    b.push_back({c, step_cost(e, v, -c) / double(c), -1});
    v -= c;
    room -= c;
  }
  if (room > 0) {
    const long long c = std::min<long long>(2, room);
    b.push_back({room, step_cost(e, v, -c) / double(c), -1});
  }
  return b;
}

/// One step each way around x, for the local search, as blocks of one unit at the exact marginal
/// (meant for full copies, add_cover_blocks()): a change of 2 through both copies is charged
/// 2 (c(x+1) - c(x)), at most its true cost.
inline std::vector<Block> step_blocks(const Bi_edge& e, long long x)
{
  if (e.weight == 0.) return window_blocks(e, x, x, x, e.lower);
  std::vector<Block> b{{1, step_cost(e, x, 1), +1}};
  if (x > e.lower) b.push_back({1, step_cost(e, x, -1), -1});
  return b;
}

// ---------------------------------------------------------------------------------------------------
// The two networks of a bidirected graph

/// Orientable graph: `forward[e]` says whether edge e runs u -> v once every node of colour 1 has its
/// ends flipped; then the bidirected balance is ordinary flow conservation.
inline void add_directed_blocks(Network& net, const Bi_edge& e, std::size_t edge, bool forward,
                                const std::vector<Block>& blocks)
{
  const int s = forward ? e.u : e.v, t = forward ? e.v : e.u;
  for (const Block& b : blocks)
    net.arcs.push_back({b.delta > 0 ? s : t, b.delta > 0 ? t : s, b.capacity, b.cost, edge, b.delta});
}

// The double cover (Heistermann et al. 2023): node n becomes 2n ("plus") and 2n + 1 ("minus"); a head
// end enters plus and leaves minus, a tail end leaves plus and enters minus, so that the net inflow of
// plus minus that of minus is the bidirected balance of the summed flows.
inline int enter_node(int n, bool head) { return head ? 2 * n : 2 * n + 1; }
inline int leave_node(int n, bool head) { return head ? 2 * n + 1 : 2 * n; }

/// Each block becomes two arcs, one per copy. A decrease flips both ends. Capacities are split
/// floor/ceil, so that the summed change stays within the block. With `full_copies` each copy takes
/// the whole capacity instead: in the relaxation, which counts in half units, that is exact (a unit of
/// x is two half units); in the local search it is a relaxation of the bounds (a floor/ceil split
/// leaves a block of one unit in one copy only, and a change that needs it in the other copy would be
/// missed), whose proposals are checked against the bounds before they are applied.
inline void add_cover_blocks(Network& net, const Bi_edge& e, std::size_t edge, const std::vector<Block>& blocks,
                             bool full_copies)
{
  for (const Block& b : blocks) {
    const bool uh = b.delta > 0 ? e.u_head : !e.u_head, vh = b.delta > 0 ? e.v_head : !e.v_head;
    long long c0 = b.capacity, c1 = b.capacity;
    if (b.capacity != infinite && !full_copies) {
      c0 = b.capacity / 2;
      c1 = b.capacity - c0;
    }
    if (c0 != 0) net.arcs.push_back({leave_node(e.u, uh), enter_node(e.v, vh), c0, b.cost, edge, b.delta});
    if (c1 != 0) net.arcs.push_back({leave_node(e.v, vh), enter_node(e.u, uh), c1, b.cost, edge, b.delta});
  }
}

/// supplies of the cover for residual demand d (heads minus tails still owed at each node): plus
/// gets -d/2 and minus +d/2; `half_units` doubles them so that odd d needs no evening.
inline std::vector<long long> cover_supply(const std::vector<long long>& demand, bool half_units)
{
  std::vector<long long> s(2 * demand.size());
  for (std::size_t n = 0; n < demand.size(); ++n) {
    const long long d = half_units ? demand[n] : demand[n] / 2;
    s[2 * n] = -d;
    s[2 * n + 1] = d;
  }
  return s;
}

// ---------------------------------------------------------------------------------------------------
// Evening by a T-join on a minimum spanning forest (Heistermann et al. 2023, libSatsuma's MST mode)

inline std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i)
{
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

/// changes `x` by +-1 on a T-join of the odd-demand nodes, so that every demand -imbalance(x) becomes
/// even. Each change is the cheaper direction within the bounds, and the join lies on a minimum
/// spanning forest for those costs, so the free patch edges take most of it. Returns false if some
/// tree holds an odd number of odd nodes (impossible: every component's demands sum to an even number).
inline bool make_demands_even(const Bi_graph& g, std::vector<long long>& x)
{
  const std::vector<long long> b = imbalance(g, x);
  std::vector<char> odd(std::size_t(g.nodes));
  for (std::size_t n = 0; n < odd.size(); ++n) odd[n] = (b[n] % 2) != 0;
  std::vector<std::pair<double, std::size_t>> order;
  std::vector<int> direction(g.edges.size(), 1);
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const Bi_edge& be = g.edges[e];
    if (be.u == be.v) continue; // a loop changes its node's demand by 2: no parity
    double c = step_cost(be, x[e], 1);
    if (x[e] > be.lower && step_cost(be, x[e], -1) < c) {
      c = step_cost(be, x[e], -1);
      direction[e] = -1;
    }
    order.push_back({c, e});
  }
  std::sort(order.begin(), order.end());
  std::vector<std::size_t> parent(std::size_t(g.nodes));
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  std::vector<std::vector<std::pair<int, std::size_t>>> tree(std::size_t(g.nodes));
  for (const auto& [c, e] : order) {
    const Bi_edge& be = g.edges[e];
    const std::size_t ru = find_root(parent, std::size_t(be.u)), rv = find_root(parent, std::size_t(be.v));
    if (ru == rv) continue;
    parent[ru] = rv;
    tree[std::size_t(be.u)].push_back({be.v, e});
    tree[std::size_t(be.v)].push_back({be.u, e});
  }
  // a breadth-first order per tree; then, leaves first, an odd node passes its parity to its parent
  std::vector<char> seen(std::size_t(g.nodes), 0);
  std::vector<std::pair<int, std::size_t>> up(std::size_t(g.nodes), {-1, 0});
  for (int root = 0; root < g.nodes; ++root) {
    if (seen[std::size_t(root)]) continue;
    std::vector<int> queue{root};
    seen[std::size_t(root)] = 1;
    for (std::size_t q = 0; q < queue.size(); ++q)
      for (const auto& [w, e] : tree[std::size_t(queue[q])])
        if (!seen[std::size_t(w)]) {
          seen[std::size_t(w)] = 1;
          up[std::size_t(w)] = {queue[q], e};
          queue.push_back(w);
        }
    for (std::size_t q = queue.size(); q-- > 1;) {
      const int n = queue[q];
      if (!odd[std::size_t(n)]) continue;
      const auto [p, e] = up[std::size_t(n)];
      x[e] += direction[e];
      odd[std::size_t(n)] = 0;
      odd[std::size_t(p)] = !odd[std::size_t(p)];
    }
    if (odd[std::size_t(root)]) return false;
  }
  return true;
}

} // namespace tmesh_flow
} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_QUANTIZE_TMESH_FLOW_H
