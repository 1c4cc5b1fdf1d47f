// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_QUANTIZE_TMESH_COMPONENT_H
#define CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_QUANTIZE_TMESH_COMPONENT_H

// The solves of one component of a T-mesh's bidirected graph for quantize_tmesh() (quantize_tmesh.h):
// exact when the component is orientable, else the double cover of Heistermann, Warnett, Bommes 2023
// (Bi-MDF), a local search that keeps feasibility, and the linear relaxation as a lower bound. The
// manual's section PennerQuantization says what each of them proves.

#include <CGAL/Penner_parameterization/quads/internal/quantize_tmesh_flow.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {
namespace tmesh_flow {

struct Component_options
{
  int max_deviation = 5;
  int local_search_passes = 100;
  int max_extension_rounds = 20;
  int max_branch_nodes = 100;
};

struct Component_report
{
  Net_status status = Net_status::optimal;
  bool exact = false;
  double lower_bound = 0., approximate_cost = 0., local_search_cost = 0., resolution = 0.;
  std::size_t extension_rounds = 0, local_search_passes = 0, local_search_moves = 0, branch_nodes = 0;
  bool certified = false;
};

/// two-colours the nodes so that every edge but those at the boundary node runs head to tail once
/// the ends at colour-1 nodes are flipped; `forward[e]` is then whether e runs u -> v. The boundary
/// node needs no colour: its balance is implied by all the others in a directed network, so its loop
/// is dropped and each boundary arc takes the direction of its side node.
inline bool orient(const Bi_graph& g, std::vector<char>& forward)
{
  std::vector<std::vector<std::size_t>> incident(std::size_t(g.nodes));
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    if (g.edges[e].boundary) continue;
    incident[std::size_t(g.edges[e].u)].push_back(e);
    incident[std::size_t(g.edges[e].v)].push_back(e);
  }
  std::vector<int> colour(std::size_t(g.nodes), -1);
  for (int root = 0; root < g.nodes; ++root) {
    if (colour[std::size_t(root)] >= 0) continue;
    colour[std::size_t(root)] = 0;
    std::vector<int> queue{root};
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int n = queue[q];
      for (std::size_t e : incident[std::size_t(n)]) {
        const Bi_edge& be = g.edges[e];
        // head-head and tail-tail edges need different colours at their ends, so a loop never fits
        const int other = be.u == n ? be.v : be.u;
        const int want = colour[std::size_t(n)] ^ (be.u_head == be.v_head ? 1 : 0);
        if (colour[std::size_t(other)] < 0) {
          colour[std::size_t(other)] = want;
          queue.push_back(other);
        } else if (colour[std::size_t(other)] != want) return false;
      }
    }
  }
  forward.assign(g.edges.size(), 1);
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const Bi_edge& be = g.edges[e];
    const bool u_head_after_flip = be.u_head != (colour[std::size_t(be.u)] == 1);
    forward[e] = !u_head_after_flip; // the arc leaves its tail
  }
  return true;
}

/// the guess of Heistermann et al. 2023: each arc rounded (within its bounds), each patch edge the
/// mean of the rounded sums of its two sides, the boundary loop half the rounded boundary
inline std::vector<long long> rounded_guess(const Bi_graph& g)
{
  std::vector<long long> x(g.edges.size(), 0), heads(std::size_t(g.nodes), 0);
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const Bi_edge& be = g.edges[e];
    if (be.weight == 0.) continue;
    x[e] = std::max(be.lower, std::llround(be.tau));
    heads[std::size_t(be.u)] += x[e];
    heads[std::size_t(be.v)] += x[e];
  }
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const Bi_edge& be = g.edges[e];
    if (be.weight != 0.) continue;
    const long long u = heads[std::size_t(be.u)], v = heads[std::size_t(be.v)];
    const long long sum = be.u == be.v ? u / 2 : std::llround(0.5 * double(u + v)); // a loop counts twice
    x[e] = std::max(be.lower, sum);
  }
  return x;
}

/// solves `net` into `sol`, with the resolution of its costs noted in `r`; false, with the status in
/// `r`, when the flow is not optimal
inline bool solve_to_optimum(const Network& net, Net_solution& sol, Component_report& r)
{
  sol = solve_network(net);
  r.resolution = std::max(r.resolution, 1. / sol.scale);
  if (sol.status == Net_status::optimal) return true;
  r.status = sol.status;
  return false;
}

/// Orientable component: an ordinary min-cost flow whose blocks are the exact marginals on a window
/// around the rounded guess. When an edge ends outside its window (where the blocks underestimate its
/// cost), its window moves to that value and grows, and the flow is solved again; once every edge is
/// inside, the flow is an optimum of the integer problem (window_blocks()). Windows stop growing at
/// 4096 each way, which bounds the number of blocks.
inline bool solve_directed(const Bi_graph& g, const std::vector<char>& forward, const Component_options& o,
                           std::vector<long long>& x, Component_report& r)
{
  constexpr long long widest = 4096;
  std::vector<long long> center = rounded_guess(g), deviation(g.edges.size(), o.max_deviation);
  for (std::size_t e = 0; e < g.edges.size(); ++e)
    if (g.edges[e].weight == 0.) center[e] = g.edges[e].lower; // free edges: only their lower bound
  for (int round = 0;; ++round) {
    Network net;
    net.nodes = g.nodes;
    net.supply.assign(std::size_t(g.nodes), 0);
    std::vector<long long> lo(g.edges.size()), hi(g.edges.size());
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      const Bi_edge& be = g.edges[e];
      if (be.boundary && be.u == be.v) continue; // the boundary loop
      lo[e] = std::max(be.lower, center[e] - deviation[e]);
      hi[e] = center[e] + deviation[e];
      const int s = forward[e] ? be.u : be.v, t = forward[e] ? be.v : be.u;
      net.supply[std::size_t(s)] -= center[e]; // the base flow leaves s and enters t
      net.supply[std::size_t(t)] += center[e];
      add_directed_blocks(net, be, e, forward[e] != 0, window_blocks(be, center[e], lo[e], hi[e], be.lower));
    }
    Net_solution sol;
    if (!solve_to_optimum(net, sol, r)) return false;
    const std::vector<long long> change = edge_changes(net, sol, g.edges.size());
    x.assign(g.edges.size(), 0);
    bool inside = true, widened = false;
    long long boundary_sum = 0;
    std::size_t loop = g.edges.size();
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      const Bi_edge& be = g.edges[e];
      if (be.boundary && be.u == be.v) {
        loop = e;
        continue;
      }
      x[e] = center[e] + change[e];
      if (be.boundary) boundary_sum += x[e];
      if (be.weight == 0. || (x[e] >= lo[e] - 1 && x[e] <= hi[e] + 1)) continue;
      inside = false;
      widened = widened || deviation[e] < widest;
      center[e] = x[e];
      deviation[e] = std::min(widest, 2 * deviation[e]);
    }
    if (loop < g.edges.size()) x[loop] = boundary_sum / 2; // even: the other balances imply it
    r.extension_rounds = std::size_t(round);
    if (inside || !widened || round >= o.max_extension_rounds) {
      r.exact = inside;
      return true;
    }
  }
}

/// the double-cover solve of Heistermann et al. 2023 from the evened guess; the result is feasible
/// but only approximately optimal
inline bool solve_cover(const Bi_graph& g, const Component_options& o, std::vector<long long>& x,
                        Component_report& r)
{
  x = rounded_guess(g);
  if (!make_demands_even(g, x)) {
    r.status = Net_status::infeasible; // cannot happen (see make_demands_even())
    return false;
  }
  std::vector<long long> demand = imbalance(g, x);
  for (long long& d : demand) d = -d;
  Network net;
  net.nodes = 2 * g.nodes;
  net.supply = cover_supply(demand, false);
  const int pairs = std::max(1, o.max_deviation / 2);
  for (std::size_t e = 0; e < g.edges.size(); ++e)
    add_cover_blocks(net, g.edges[e], e, even_blocks(g.edges[e], x[e], pairs), false);
  Net_solution sol;
  if (!solve_to_optimum(net, sol, r)) return false;
  const std::vector<long long> change = edge_changes(net, sol, g.edges.size());
  for (std::size_t e = 0; e < g.edges.size(); ++e) x[e] += change[e];
  return true;
}

/// the cover around a feasible x (no supply): step_blocks() in full copies, or even_blocks() with
/// `pairs` pairs split floor/ceil (whose charge is never below the cost)
inline Network step_network(const Bi_graph& g, const std::vector<long long>& x, int pairs)
{
  Network net;
  net.nodes = 2 * g.nodes;
  net.supply.assign(std::size_t(net.nodes), 0);
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    if (pairs == 0) add_cover_blocks(net, g.edges[e], e, step_blocks(g.edges[e], x[e]), true);
    else add_cover_blocks(net, g.edges[e], e, even_blocks(g.edges[e], x[e], pairs), false);
  }
  return net;
}

using Edge_change = std::vector<std::pair<std::size_t, long long>>; // (edge, change), an edge maybe repeated

/// the circulation of `sol` split into cycles, each as its changes per bidirected edge; each cycle
/// alone keeps every balance, since any cover circulation does
inline std::vector<Edge_change> circulation_cycles(const Network& net, const Net_solution& sol)
{
  std::vector<std::vector<std::size_t>> out(std::size_t(net.nodes));
  std::vector<long long> left = sol.flow;
  for (std::size_t i = 0; i < net.arcs.size(); ++i)
    if (left[i] > 0) out[std::size_t(net.arcs[i].source)].push_back(i);
  std::vector<std::size_t> next(std::size_t(net.nodes), 0);
  std::vector<long long> position(std::size_t(net.nodes), -1);
  std::vector<Edge_change> cycles;
  auto out_arc = [&](int n) -> long long {
    auto& k = next[std::size_t(n)];
    while (k < out[std::size_t(n)].size() && left[out[std::size_t(n)][k]] == 0) ++k;
    return k < out[std::size_t(n)].size() ? (long long)out[std::size_t(n)][k] : -1;
  };
  for (int start = 0; start < net.nodes; ++start) {
    std::vector<int> path_nodes;
    std::vector<std::size_t> path_arcs;
    int n = start;
    while (true) {
      if (position[std::size_t(n)] >= 0) { // closed a cycle: take it off the path
        const std::size_t from = std::size_t(position[std::size_t(n)]);
        long long amount = std::numeric_limits<long long>::max();
        for (std::size_t k = from; k < path_arcs.size(); ++k) amount = std::min(amount, left[path_arcs[k]]);
        Edge_change cycle;
        for (std::size_t k = from; k < path_arcs.size(); ++k) {
          left[path_arcs[k]] -= amount;
          cycle.push_back({net.arcs[path_arcs[k]].edge, net.arcs[path_arcs[k]].delta});
        }
        cycles.push_back(std::move(cycle));
        for (std::size_t k = from; k < path_nodes.size(); ++k) position[std::size_t(path_nodes[k])] = -1;
        path_nodes.resize(from);
        path_arcs.resize(from);
      }
      const long long a = out_arc(n);
      if (a < 0) break; // by conservation, only at the start of a fresh path
      position[std::size_t(n)] = (long long)path_nodes.size();
      path_nodes.push_back(n);
      path_arcs.push_back(std::size_t(a));
      n = net.arcs[std::size_t(a)].target;
    }
    for (int p : path_nodes) position[std::size_t(p)] = -1;
  }
  return cycles;
}

/// applies `change` to x if it keeps the bounds and lowers the true cost
inline bool apply_if_better(const Bi_graph& g, std::vector<long long>& x, Edge_change change)
{
  std::sort(change.begin(), change.end());
  Edge_change merged;
  for (const auto& [e, d] : change) {
    if (!merged.empty() && merged.back().first == e) merged.back().second += d;
    else merged.push_back({e, d});
  }
  double delta = 0., scale = 1.;
  for (const auto& [e, d] : merged) {
    const Bi_edge& be = g.edges[e];
    if (x[e] + d < be.lower) return false;
    delta += edge_cost(be, x[e] + d) - edge_cost(be, x[e]);
    scale += edge_cost(be, x[e]);
  }
  if (!(delta < -1e-12 * scale)) return false;
  for (const auto& [e, d] : merged) x[e] += d;
  return true;
}

/// Local search on a feasible x. First the cover circulation of the exact unit marginals
/// (step_blocks()), every copy with one unit each way: every balanced change of at most one unit per
/// edge lifts to a circulation of this cover at its true cost (follow the change's closed walks; each
/// passage through a node enters and leaves the same copy), so if the circulation's cost is 0, no such
/// change lowers the cost and x is `certified`. The cover also holds changes of 2 charged below their
/// cost, and changes beyond the bounds, so its circulation, whole or cycle by cycle, is applied only
/// where it keeps the bounds and truly lowers the cost. If none does, the cover of the even blocks
/// around x (even_blocks()), which never charges less than the cost. Every accepted change keeps every
/// balance and bound, so x stays feasible.
inline bool local_search(const Bi_graph& g, const Component_options& o, std::vector<long long>& x, Component_report& r)
{
  for (int pass = 0; pass < o.local_search_passes; ++pass) {
    ++r.local_search_passes;
    bool moved = false;
    for (int pairs : {0, std::max(1, o.max_deviation / 2)}) {
      const Network net = step_network(g, x, pairs);
      Net_solution sol;
      if (!solve_to_optimum(net, sol, r)) return false;
      if (sol.objective >= 0.) {
        if (pairs == 0) {
          r.certified = true;
          return true;
        }
        continue;
      }
      Edge_change whole;
      for (std::size_t i = 0; i < net.arcs.size(); ++i)
        if (sol.flow[i] != 0) whole.push_back({net.arcs[i].edge, net.arcs[i].delta * sol.flow[i]});
      if (apply_if_better(g, x, whole)) {
        moved = true;
        ++r.local_search_moves;
        break;
      }
      for (const auto& cycle : circulation_cycles(net, sol))
        if (apply_if_better(g, x, cycle)) {
          moved = true;
          ++r.local_search_moves;
        }
      if (moved) break;
    }
    if (!moved) return true;
  }
  return true;
}

/// the linear relaxation of a component, solved within bounds [lower, upper] per edge (upper may be
/// infinite)
struct Relaxation
{
  Net_status status = Net_status::infeasible;
  double value = 0.;
  std::vector<long long> twice; // per edge: twice its value (the relaxation is half-integral)
  bool inside = true;           // every value where the blocks equal the cost (window_blocks())
};

/// The cover in half units around `center` (clamped to the bounds), with the exact marginals on
/// +-max_deviation and tails below them. It is the linear relaxation of the bidirected problem (a
/// symmetric cover flow is any real bidirected flow, and splitting a flow unevenly over the two copies
/// never costs less, by convexity), so its value is a lower bound; its optimum is half-integral.
inline Relaxation solve_relaxation(const Bi_graph& g, const Component_options& o, const std::vector<long long>& center,
                                   const std::vector<long long>& lower, const std::vector<long long>& upper,
                                   double& resolution)
{
  Relaxation out;
  std::vector<long long> base(g.edges.size()), lo(g.edges.size()), hi(g.edges.size());
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    base[e] = std::max(center[e], lower[e]);
    if (upper[e] != infinite) base[e] = std::min(base[e], upper[e]);
  }
  std::vector<long long> demand = imbalance(g, base);
  for (long long& d : demand) d = -d;
  Network net;
  net.nodes = 2 * g.nodes;
  net.supply = cover_supply(demand, true);
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    lo[e] = std::max(lower[e], base[e] - o.max_deviation);
    hi[e] = base[e] + o.max_deviation;
    if (upper[e] != infinite) hi[e] = std::min(hi[e], upper[e]);
    add_cover_blocks(net, g.edges[e], e, window_blocks(g.edges[e], base[e], lo[e], hi[e], lower[e], upper[e]), true);
  }
  const Net_solution sol = solve_network(net);
  resolution = std::max(resolution, 1. / sol.scale);
  out.status = sol.status;
  if (sol.status != Net_status::optimal) return out;
  out.value = total_cost(g, base) + double(sol.objective / (long double)sol.scale / 2.L);
  const std::vector<long long> change = edge_changes(net, sol, g.edges.size());
  out.twice.resize(g.edges.size());
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    out.twice[e] = 2 * base[e] + change[e];
    const bool outside = out.twice[e] < 2 * (lo[e] - 1) || out.twice[e] > 2 * (hi[e] + 1);
    if (g.edges[e].weight != 0. && outside) out.inside = false;
  }
  return out;
}

/// the relaxation within the problem's own bounds: a lower bound; 0 below the cost of a feasible x
/// proves x optimal
inline bool relaxation_bound(const Bi_graph& g, const Component_options& o, const std::vector<long long>& x,
                             Component_report& r)
{
  std::vector<long long> lower(g.edges.size()), upper(g.edges.size(), infinite);
  for (std::size_t e = 0; e < g.edges.size(); ++e) lower[e] = g.edges[e].lower;
  const Relaxation rel = solve_relaxation(g, o, x, lower, upper, r.resolution);
  r.status = rel.status;
  if (rel.status != Net_status::optimal) return false;
  r.lower_bound = rel.value;
  r.exact = rel.value >= total_cost(g, x) - 1e-9 * (1. + total_cost(g, x));
  return true;
}

/// Branch and bound on the relaxation, from x and the bound r.lower_bound: a node whose relaxation is
/// fractional is split on a half-valued arc (<= its floor, >= its ceiling), and a node is closed when its
/// bound reaches the incumbent or its relaxation is integral inside the windows (then that is the
/// node's optimum). When every node is closed within `max_branch_nodes`, x is optimal; otherwise the
/// smallest open bound is still a lower bound. Without `feasible` x, x only centres the windows and
/// the search looks for a first solution; returns whether x is then feasible.
inline bool branch_and_bound(const Bi_graph& g, const Component_options& o, std::vector<long long>& x,
                             Component_report& r, bool feasible = true)
{
  struct Node { std::vector<long long> lower, upper; double bound; };
  double incumbent = feasible ? total_cost(g, x) : std::numeric_limits<double>::infinity();
  auto tolerance = [&] { return feasible ? 1e-9 * (1. + incumbent) : 0.; };
  std::vector<Node> open(1);
  open[0].upper.assign(g.edges.size(), infinite);
  for (const Bi_edge& e : g.edges) open[0].lower.push_back(e.lower);
  open[0].bound = r.lower_bound;
  double unresolved = std::numeric_limits<double>::infinity(); // the smallest bound of a node left open
  while (!open.empty()) {
    Node node = std::move(open.back());
    open.pop_back();
    if (node.bound >= incumbent - tolerance()) continue;
    if (r.branch_nodes >= std::size_t(o.max_branch_nodes)) {
      unresolved = std::min(unresolved, node.bound);
      continue;
    }
    ++r.branch_nodes;
    Relaxation rel = solve_relaxation(g, o, x, node.lower, node.upper, r.resolution);
    if (rel.status == Net_status::infeasible) continue;
    if (rel.status != Net_status::optimal) {
      unresolved = std::min(unresolved, node.bound);
      continue;
    }
    if (rel.value >= incumbent - tolerance()) continue;
    // branch on the heaviest half-valued arc; with every arc integral, the balances make the patch
    // edges and the loop integral too
    std::size_t branch = g.edges.size();
    bool half_valued = false;
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      if (rel.twice[e] % 2 == 0) continue;
      half_valued = true;
      const bool heavier = branch == g.edges.size() || g.edges[e].weight > g.edges[branch].weight;
      if (g.edges[e].weight != 0. && heavier) branch = e;
    }
    if (half_valued && branch == g.edges.size()) { // cannot happen, see above
      unresolved = std::min(unresolved, rel.value);
      continue;
    }
    if (branch == g.edges.size()) { // integral, hence feasible
      std::vector<long long> y(g.edges.size());
      for (std::size_t e = 0; e < g.edges.size(); ++e) y[e] = rel.twice[e] / 2;
      if (total_cost(g, y) < incumbent) {
        incumbent = total_cost(g, y);
        x = y;
        feasible = true;
      }
      if (!rel.inside) unresolved = std::min(unresolved, rel.value); // its cost may exceed its bound
      continue;
    }
    const long long down = (rel.twice[branch] - 1) / 2; // twice is odd and positive
    Node up = node;
    up.lower[branch] = down + 1;
    up.bound = rel.value;
    node.upper[branch] = down;
    node.bound = rel.value;
    open.push_back(std::move(up));
    open.push_back(std::move(node));
  }
  r.exact = feasible && !(unresolved < incumbent - tolerance());
  r.lower_bound = r.exact ? incumbent : std::max(r.lower_bound, std::min(unresolved, incumbent));
  return feasible;
}

} // namespace tmesh_flow
} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_QUANTIZE_TMESH_COMPONENT_H
