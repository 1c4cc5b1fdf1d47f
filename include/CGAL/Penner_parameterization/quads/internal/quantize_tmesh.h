// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_QUANTIZE_TMESH_H
#define CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_QUANTIZE_TMESH_H

// Quantization of a T-mesh: integer lengths for its arcs, equal on opposite sides of every patch, as
// close as possible to the scaled parametric lengths (Capouellez et al. 2025, §8, after Campen,
// Bommes, Kobbelt 2015 and Heistermann, Warnett, Bommes 2023). The manual's section
// PennerQuantization describes the model, what is proven and what was measured. Header-only; its only
// dependency is LEMON (Debian's liblemon-dev).

#include <CGAL/Penner_parameterization/quads/internal/quantize_tmesh_component.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

/// A T-mesh's quantization problem: integers l_a >= lower_a per arc with, per patch, the sum over
/// side 0 equal to the sum over side 2 and the sum over side 1 equal to the sum over side 3, that
/// minimize the sum over arcs of weight_a (l_a - target_a)^2.
struct Tmesh_quantization_problem
{
  std::vector<double> target; ///< per arc: tau_a >= 0, the scaled parametric length
  std::vector<double> weight; ///< per arc, > 0; empty: 1 / max(tau_a, 1), a deviation relative to the length
  std::vector<int> lower;     ///< per arc, >= 0; empty: all 1, so that every patch stays a rectangle
  /// Per patch: its four sides (0, 1, 2, 3 counter-clockwise; 0 opposite 2, 1 opposite 3), each the
  /// list of arcs along it. An arc is on one side (a boundary arc) or on two: of two patches, of one
  /// patch (a self-adjacent patch), or twice on the same side. The last is a side folded onto itself
  /// (a cone of angle pi on it): the arc then counts twice in that side's sum, and its edge is a
  /// head-head loop of the bidirected graph, where a loop counts twice at its node (Heistermann et al.
  /// 2023), so the model needs no exception for it. An arc on no side, or on three or more, is an
  /// error. A side without arcs is an error too.
  std::vector<std::array<std::vector<std::size_t>, 4>> patch_sides;
};

struct Tmesh_quantization_options
{
  int max_deviation = 5;             ///< half-width of the blocks around the rounded guess, in [1, 1000]
  bool exact_when_orientable = true; ///< off: the double cover and local search even when orientable
  int local_search_passes = 100;     ///< at most this many improvement passes (non-orientable)
  /// every patch is at least this many quads across, in both directions (0: patches may collapse, as
  /// zero arcs would need)
  int min_patch_size = 1;
  int max_extension_rounds = 20;     ///< orientable: at most this many re-solves with moved windows
  bool compute_lower_bound = true;   ///< non-orientable: solve the linear relaxation for a lower bound
  /// non-orientable and above the bound: a branch and bound on the relaxation of at most this many
  /// nodes (0: none; needs compute_lower_bound)
  int max_branch_nodes = 100;
};

struct Tmesh_quantization_result
{
  bool ok = false;
  std::string message;                        ///< why not ok: invalid input, infeasible, or a bug
  std::vector<int> length;                    ///< per arc
  std::vector<std::array<int, 2>> patch_size; ///< per patch: (sum of side 0 = side 2, sum of side 1 = side 3)
  double cost = 0.;                           ///< sum w (l - tau)^2
  /// the optimum is proven: each component orientable and inside its windows, or at its relaxation's
  /// bound, or closed by the branch and bound
  bool exact = false;
  bool orientable = false;                    ///< every component orientable
  std::size_t components = 0, nodes = 0, edges = 0, zero_arcs = 0;
  int max_deviation_from_guess = 0;           ///< max |l - round(tau)|
  double seconds = 0.;

  // additions
  double lower_bound = 0.;      ///< a proven lower bound on the optimal cost (the cost itself when exact)
  double approximate_cost = 0.;  ///< the cost before the local search (the cost itself where orientable)
  double local_search_cost = 0.; ///< the cost after the local search, before the branch and bound
  std::size_t non_orientable_components = 0;
  /// non-orientable components whose local search ended certified (no balanced change of at most one
  /// unit per arc lowers the cost)
  std::size_t certified_components = 0;
  std::size_t local_search_moves = 0, local_search_passes = 0; ///< summed over components
  std::size_t extension_rounds = 0;     ///< orientable: the most window extensions a component needed
  std::size_t branch_nodes = 0;         ///< relaxations solved by the branch and bound, summed over components
  std::size_t arcs_below_half = 0;      ///< arcs with tau < 0.5, which lower = 1 forces to grow
  double cost_resolution = 0.;          ///< the largest unit of the integer costs of any solve
};

namespace tmesh_quantization {

constexpr double max_length = 1e7;  // keeps every side sum within int and every block count small
constexpr double max_weight = 1e12; // keeps every cost (at most max_weight * max_length^2) finite

/// an error message, or empty
inline std::string validate(const Tmesh_quantization_problem& p, const Tmesh_quantization_options& o)
{
  std::ostringstream out;
  const std::size_t arcs = p.target.size();
  if (o.max_deviation < 1 || o.max_deviation > 1000)
    out << "max_deviation " << o.max_deviation << " is not in [1, 1000]";
  else if (o.min_patch_size < 0) out << "min_patch_size " << o.min_patch_size << " is negative";
  else if (o.local_search_passes < 0 || o.max_extension_rounds < 0 || o.max_branch_nodes < 0)
    out << "local_search_passes, max_extension_rounds and max_branch_nodes must be >= 0";
  else if (!p.weight.empty() && p.weight.size() != arcs)
    out << "weight has " << p.weight.size() << " entries for " << arcs << " arcs (0 or one per arc)";
  else if (!p.lower.empty() && p.lower.size() != arcs)
    out << "lower has " << p.lower.size() << " entries for " << arcs << " arcs (0 or one per arc)";
  if (!out.str().empty()) return out.str();
  for (std::size_t a = 0; a < arcs; ++a) {
    const double t = p.target[a];
    if (!std::isfinite(t) || t < 0. || t > max_length) {
      out << "arc " << a << ": target " << t << " is not a finite number in [0, " << max_length << "]";
      return out.str();
    }
    if (!p.weight.empty() && !(p.weight[a] > 0. && p.weight[a] <= max_weight)) {
      out << "arc " << a << ": weight " << p.weight[a] << " is not in (0, " << max_weight << "]";
      return out.str();
    }
    if (!p.lower.empty() && (p.lower[a] < 0 || p.lower[a] > max_length)) {
      out << "arc " << a << ": lower bound " << p.lower[a] << " is not in [0, " << max_length << "]";
      return out.str();
    }
  }
  std::vector<std::vector<std::pair<std::size_t, int>>> sides_of(arcs);
  for (std::size_t q = 0; q < p.patch_sides.size(); ++q)
    for (int j = 0; j < 4; ++j) {
      if (p.patch_sides[q][std::size_t(j)].empty()) {
        out << "patch " << q << " side " << j << " has no arc";
        return out.str();
      }
      for (std::size_t a : p.patch_sides[q][std::size_t(j)]) {
        if (a >= arcs) {
          out << "patch " << q << " side " << j << ": arc " << a << " does not exist (" << arcs << " arcs)";
          return out.str();
        }
        sides_of[a].push_back({q, j});
      }
    }
  for (std::size_t a = 0; a < arcs; ++a) {
    if (sides_of[a].empty()) out << "arc " << a << " is on no side";
    else if (sides_of[a].size() > 2) {
      out << "arc " << a << " is on " << sides_of[a].size() << " sides (";
      for (std::size_t k = 0; k < sides_of[a].size(); ++k)
        out << (k ? ", " : "") << "patch " << sides_of[a][k].first << " side " << sides_of[a][k].second;
      out << "); an arc borders one or two sides";
    }
    if (!out.str().empty()) return out.str();
  }
  return {};
}

/// The bidirected graph of a valid problem, one per connected component, and where each arc went.
struct Bidirected_graphs
{
  std::vector<tmesh_flow::Bi_graph> graphs;
  std::vector<std::size_t> component_of_arc, edge_of_arc;
  std::vector<std::size_t> first_patch; // of each component, for messages
};

/// Side j of patch q is node 4q + j of the graph, before numbering per component.
inline Bidirected_graphs bidirected_graphs(const Tmesh_quantization_problem& problem, int min_patch_size)
{
  namespace flow = tmesh_flow;
  const std::size_t arcs = problem.target.size(), patches = problem.patch_sides.size();
  std::vector<std::vector<std::size_t>> side_nodes_of(arcs);
  for (std::size_t q = 0; q < patches; ++q)
    for (std::size_t j = 0; j < 4; ++j)
      for (std::size_t a : problem.patch_sides[q][j]) side_nodes_of[a].push_back(4 * q + j);
  std::vector<std::size_t> parent(4 * patches);
  for (std::size_t n = 0; n < parent.size(); ++n) parent[n] = n;
  auto join = [&](std::size_t a, std::size_t b) { parent[flow::find_root(parent, a)] = flow::find_root(parent, b); };
  for (std::size_t q = 0; q < patches; ++q) {
    join(4 * q, 4 * q + 2);
    join(4 * q + 1, 4 * q + 3);
  }
  for (std::size_t a = 0; a < arcs; ++a)
    if (side_nodes_of[a].size() == 2) join(side_nodes_of[a][0], side_nodes_of[a][1]);
  Bidirected_graphs out;
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> component_of_root(parent.size(), none), component(parent.size()), local(parent.size());
  for (std::size_t n = 0; n < parent.size(); ++n) {
    const std::size_t r = flow::find_root(parent, n);
    if (component_of_root[r] == none) {
      component_of_root[r] = out.graphs.size();
      out.graphs.emplace_back();
      out.first_patch.push_back(n / 4);
    }
    component[n] = component_of_root[r];
    local[n] = std::size_t(out.graphs[component[n]].nodes++);
  }
  std::vector<int> boundary_node(out.graphs.size(), -1);
  for (std::size_t a = 0; a < arcs; ++a) {
    const std::size_t c = component[side_nodes_of[a][0]];
    if (side_nodes_of[a].size() == 1 && boundary_node[c] < 0) boundary_node[c] = out.graphs[c].nodes++;
  }
  for (std::size_t q = 0; q < patches; ++q)
    for (std::size_t j = 0; j < 2; ++j) {
      flow::Bi_edge e;
      e.u = int(local[4 * q + j]);
      e.v = int(local[4 * q + j + 2]);
      e.u_head = e.v_head = false;
      e.lower = min_patch_size;
      out.graphs[component[4 * q + j]].edges.push_back(e);
    }
  out.component_of_arc.resize(arcs);
  out.edge_of_arc.resize(arcs);
  for (std::size_t a = 0; a < arcs; ++a) {
    const std::size_t c = component[side_nodes_of[a][0]];
    flow::Bi_edge e;
    e.u = int(local[side_nodes_of[a][0]]);
    e.boundary = side_nodes_of[a].size() == 1;
    e.v = e.boundary ? boundary_node[c] : int(local[side_nodes_of[a][1]]);
    e.lower = problem.lower.empty() ? 1 : problem.lower[a];
    e.tau = problem.target[a];
    e.weight = problem.weight.empty() ? 1. / std::max(problem.target[a], 1.) : problem.weight[a];
    out.component_of_arc[a] = c;
    out.edge_of_arc[a] = out.graphs[c].edges.size();
    out.graphs[c].edges.push_back(e);
  }
  for (std::size_t c = 0; c < out.graphs.size(); ++c)
    if (boundary_node[c] >= 0) {
      flow::Bi_edge loop; // absorbs the boundary's total, which is always even, two units per unit
      loop.u = loop.v = boundary_node[c];
      loop.u_head = loop.v_head = false;
      loop.boundary = true;
      out.graphs[c].edges.push_back(loop);
    }
  return out;
}

} // namespace tmesh_quantization

/// Solves `problem` per connected component of its bidirected graph (Heistermann et al. 2023: a node
/// per patch side, a tail-tail edge per patch and direction, a head-head edge per arc, boundary arcs to
/// a boundary node with a tail-tail loop). The result is verified in integers before it is returned.
///
/// What is proven:
/// - An orientable component (its side nodes two-coloured so that every edge runs head to tail, as
///   without quarter-turn seams) is solved, with `exact_when_orientable`, as an ordinary min-cost flow
///   with unit blocks of the exact marginal costs; the result is an optimum of the integer problem, to
///   within the integer costs' resolution (`cost_resolution` per unit of change).
/// - Otherwise the double cover from the evened guess gives a feasible solution with no guarantee; the
///   local search only lowers its cost and keeps it feasible. `certified_components` counts where it
///   ended with no balanced change of at most one unit per arc that lowers the cost (a local optimum,
///   not more: a better solution may need larger changes). The linear relaxation gives
///   `lower_bound`, and its branch and bound, when it closes within `max_branch_nodes`, proves the
///   optimum (`exact`). When it does not, cost - lower_bound bounds how far from optimal the result is;
///   there is no bound before solving.
inline Tmesh_quantization_result quantize_tmesh(const Tmesh_quantization_problem& problem,
                                                const Tmesh_quantization_options& options = {})
{
  namespace flow = tmesh_flow;
  const auto started = std::chrono::steady_clock::now();
  Tmesh_quantization_result result;
  auto finish = [&](std::string message) {
    result.ok = message.empty();
    result.message = std::move(message);
    if (!result.ok) {
      result.length.clear();
      result.patch_size.clear();
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
  };
  if (std::string error = tmesh_quantization::validate(problem, options); !error.empty())
    return finish("invalid input: " + error);

  const std::size_t arcs = problem.target.size(), patches = problem.patch_sides.size();
  for (std::size_t a = 0; a < arcs; ++a)
    if (problem.target[a] < 0.5) ++result.arcs_below_half;
  const tmesh_quantization::Bidirected_graphs built = tmesh_quantization::bidirected_graphs(problem, options.min_patch_size);
  const std::vector<flow::Bi_graph>& graphs = built.graphs;
  const std::vector<std::size_t>& first_patch = built.first_patch;

  // solve per component
  flow::Component_options component_options;
  component_options.max_deviation = options.max_deviation;
  component_options.local_search_passes = options.local_search_passes;
  component_options.max_extension_rounds = options.max_extension_rounds;
  component_options.max_branch_nodes = options.max_branch_nodes;
  std::vector<std::vector<long long>> values(graphs.size());
  result.components = graphs.size();
  result.exact = result.orientable = true;
  for (std::size_t c = 0; c < graphs.size(); ++c) {
    const flow::Bi_graph& g = graphs[c];
    result.nodes += std::size_t(g.nodes);
    result.edges += g.edges.size();
    flow::Component_report report;
    std::vector<char> forward;
    const bool orientable = flow::orient(g, forward);
    bool solved = false, proven_infeasible = false;
    if (orientable && options.exact_when_orientable) {
      solved = flow::solve_directed(g, forward, component_options, values[c], report);
      if (solved) {
        report.approximate_cost = report.local_search_cost = flow::total_cost(g, values[c]);
        report.lower_bound = report.exact ? report.approximate_cost : 0.;
      } else
        proven_infeasible = report.status == flow::Net_status::infeasible; // a network's infeasibility is exact
    } else {
      solved = flow::solve_cover(g, component_options, values[c], report);
      if (!solved && report.status == flow::Net_status::infeasible) {
        // The cover's floor/ceil split of the blocks can miss a solution (no case is known); the
        // linear relaxation cannot, and its branch and bound then looks for a first solution.
        values[c] = flow::rounded_guess(g);
        report = flow::Component_report();
        proven_infeasible = !flow::relaxation_bound(g, component_options, values[c], report) &&
                            report.status == flow::Net_status::infeasible;
        solved = !proven_infeasible && report.status == flow::Net_status::optimal &&
                 flow::branch_and_bound(g, component_options, values[c], report, false);
        if (!solved && !proven_infeasible) {
          std::ostringstream out;
          out << "no integer solution found for the component of patch " << first_patch[c]
              << ", though its linear relaxation has one (the problem may have none)";
          return finish(out.str());
        }
      }
      if (solved) {
        report.approximate_cost = flow::total_cost(g, values[c]);
        solved = flow::local_search(g, component_options, values[c], report);
      }
      if (solved) report.local_search_cost = flow::total_cost(g, values[c]);
      if (solved && options.compute_lower_bound)
        solved = flow::relaxation_bound(g, component_options, values[c], report);
      if (solved && options.compute_lower_bound && !report.exact && options.max_branch_nodes > 0)
        flow::branch_and_bound(g, component_options, values[c], report);
    }
    if (!solved) {
      std::ostringstream out;
      if (proven_infeasible)
        out << "infeasible: no lengths within the lower bounds (and patch sizes >= " << options.min_patch_size
            << ") make opposite sides equal in the component of patch " << first_patch[c];
      else
        out << "the flow solver failed on the component of patch " << first_patch[c] << " (a bug, or costs too large)";
      return finish(out.str());
    }
    if (!orientable) ++result.non_orientable_components;
    if (!orientable && report.certified) ++result.certified_components;
    result.orientable = result.orientable && orientable;
    result.exact = result.exact && report.exact;
    result.lower_bound += report.lower_bound;
    result.approximate_cost += report.approximate_cost;
    result.local_search_cost += report.local_search_cost;
    result.local_search_moves += report.local_search_moves;
    result.local_search_passes += report.local_search_passes;
    result.extension_rounds = std::max(result.extension_rounds, report.extension_rounds);
    result.branch_nodes += report.branch_nodes;
    result.cost_resolution = std::max(result.cost_resolution, report.resolution);
  }

  // lengths, then an integer verification, from the problem itself, of everything the flow should
  // have guaranteed
  result.length.resize(arcs);
  for (std::size_t a = 0; a < arcs; ++a) {
    const long long l = values[built.component_of_arc[a]][built.edge_of_arc[a]];
    const long long lower = problem.lower.empty() ? 1 : problem.lower[a];
    const double weight = problem.weight.empty() ? 1. / std::max(problem.target[a], 1.) : problem.weight[a];
    if (l < lower || l > std::numeric_limits<int>::max())
      return finish("verification failed (a bug): arc " + std::to_string(a) + " has length " + std::to_string(l) +
                    " below its lower bound " + std::to_string(lower) + " or beyond int");
    result.length[a] = int(l);
    const double d = double(l) - problem.target[a];
    result.cost += weight * d * d;
    if (l == 0) ++result.zero_arcs;
    const int deviation = int(std::llabs(l - std::llround(problem.target[a])));
    result.max_deviation_from_guess = std::max(result.max_deviation_from_guess, deviation);
  }
  result.patch_size.resize(patches);
  for (std::size_t q = 0; q < patches; ++q) {
    std::array<long long, 4> sum{};
    for (std::size_t j = 0; j < 4; ++j)
      for (std::size_t a : problem.patch_sides[q][j]) sum[j] += result.length[a];
    for (std::size_t j = 0; j < 2; ++j)
      if (sum[j] != sum[j + 2] || sum[j] < options.min_patch_size || sum[j] > std::numeric_limits<int>::max()) {
        std::ostringstream out;
        out << "verification failed (a bug): patch " << q << " sides " << j << " and " << j + 2 << " sum to " << sum[j]
            << " and " << sum[j + 2] << " (at least " << options.min_patch_size << ", within int)";
        return finish(out.str());
      }
    result.patch_size[q] = {int(sum[0]), int(sum[1])};
  }
  if (result.exact) result.lower_bound = result.cost; // the same sum, without the rounding of each component's
  return finish({});
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_QUADS_INTERNAL_QUANTIZE_TMESH_H
