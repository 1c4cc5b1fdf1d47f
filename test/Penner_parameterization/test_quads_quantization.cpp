// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// quantize_tmesh(): integer arc lengths of a T-mesh, checked against a branch-and-bound search over
// every integer assignment in a box that provably holds the optimum, on hand-made, combinatorial and
// random T-meshes, orientable or not (manual: section PennerQuantization).

#include <CGAL/Penner_parameterization/quads/internal/quantize_tmesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace PPI = CGAL::Penner_parameterization::internal;
using Problem = PPI::Tmesh_quantization_problem;
using Options = PPI::Tmesh_quantization_options;
using Result = PPI::Tmesh_quantization_result;
using Sides = std::array<std::vector<std::size_t>, 4>;

double quant_weight(const Problem& p, std::size_t a)
{
  return p.weight.empty() ? 1. / std::max(p.target[a], 1.) : p.weight[a];
}
int quant_lower(const Problem& p, std::size_t a) { return p.lower.empty() ? 1 : p.lower[a]; }

double quant_cost(const Problem& p, const std::vector<int>& l)
{
  double c = 0.;
  for (std::size_t a = 0; a < l.size(); ++a) c += quant_weight(p, a) * (l[a] - p.target[a]) * (l[a] - p.target[a]);
  return c;
}

/// an independent check of a result: empty if feasible, else what is wrong
std::string quant_infeasibility(const Problem& p, const std::vector<int>& l, int min_patch_size)
{
  if (l.size() != p.target.size()) return "wrong number of lengths";
  for (std::size_t a = 0; a < l.size(); ++a)
    if (l[a] < quant_lower(p, a)) return "arc " + std::to_string(a) + " below its lower bound";
  for (std::size_t q = 0; q < p.patch_sides.size(); ++q) {
    long long s[4] = {0, 0, 0, 0};
    for (int j = 0; j < 4; ++j)
      for (std::size_t a : p.patch_sides[q][std::size_t(j)]) s[j] += l[a];
    if (s[0] != s[2] || s[1] != s[3]) return "patch " + std::to_string(q) + " has unequal opposite sides";
    if (s[0] < min_patch_size || s[1] < min_patch_size) return "patch " + std::to_string(q) + " too small";
  }
  return {};
}

/// Branch and bound over all integer lengths. With a feasible incumbent of cost C, every solution of
/// cost <= C has w_a (l_a - tau_a)^2 <= C for each arc, so the box |l_a - tau_a| <= sqrt(C / w_a) holds
/// every optimum: the search is exhaustive. Without one, the box is +-radius around the targets.
struct Quant_exhaustive
{
  bool found = false;
  double cost = std::numeric_limits<double>::infinity();
  std::vector<int> length;
  double box = 1.; // number of assignments in the box
  std::size_t visited = 0;
};

Quant_exhaustive quant_exhaustive(const Problem& p, double incumbent, int min_patch_size, int radius = 3)
{
  const std::size_t n = p.target.size();
  Quant_exhaustive out;
  std::vector<int> lo(n), hi(n);
  for (std::size_t a = 0; a < n; ++a) {
    if (std::isfinite(incumbent)) {
      const double r = std::sqrt(incumbent / quant_weight(p, a)) * (1. + 1e-9) + 1e-9;
      lo[a] = std::max(quant_lower(p, a), int(std::ceil(p.target[a] - r)));
      hi[a] = int(std::floor(p.target[a] + r));
    } else {
      lo[a] = std::max(quant_lower(p, a), int(std::floor(p.target[a])) - radius);
      hi[a] = int(std::ceil(p.target[a])) + radius;
    }
    out.box *= std::max(0, hi[a] - lo[a] + 1);
  }
  // arcs in the order a breadth-first walk over patches meets them, so that constraints close early
  std::vector<std::vector<std::size_t>> patches_of(n);
  for (std::size_t q = 0; q < p.patch_sides.size(); ++q)
    for (const auto& side : p.patch_sides[q])
      for (std::size_t a : side) patches_of[a].push_back(q);
  std::vector<std::size_t> order;
  std::vector<char> arc_seen(n, 0), patch_seen(p.patch_sides.size(), 0);
  for (std::size_t root = 0; root < p.patch_sides.size(); ++root) {
    if (patch_seen[root]) continue;
    std::vector<std::size_t> queue{root};
    patch_seen[root] = 1;
    for (std::size_t k = 0; k < queue.size(); ++k)
      for (const auto& side : p.patch_sides[queue[k]])
        for (std::size_t a : side) {
          if (!arc_seen[a]) {
            arc_seen[a] = 1;
            order.push_back(a);
          }
          for (std::size_t q : patches_of[a])
            if (!patch_seen[q]) {
              patch_seen[q] = 1;
              queue.push_back(q);
            }
        }
  }
  std::vector<std::size_t> position(n);
  for (std::size_t k = 0; k < order.size(); ++k) position[order[k]] = k;
  // constraints: sum coef * l == 0 (opposite sides) or >= min_patch_size (a side)
  struct Constraint { std::vector<std::pair<std::size_t, int>> terms; bool equality; };
  std::vector<Constraint> constraints;
  for (const Sides& sides : p.patch_sides)
    for (int j = 0; j < 2; ++j) {
      std::map<std::size_t, int> coef, side;
      for (std::size_t a : sides[std::size_t(j)]) ++coef[a], ++side[a];
      for (std::size_t a : sides[std::size_t(j + 2)]) --coef[a];
      Constraint eq{{}, true}, ge{{}, false};
      for (auto [a, c] : coef)
        if (c != 0) eq.terms.push_back({a, c});
      for (auto [a, c] : side) ge.terms.push_back({a, c});
      constraints.push_back(eq);
      constraints.push_back(ge);
    }
  std::vector<std::vector<std::size_t>> constraints_of(n);
  for (std::size_t c = 0; c < constraints.size(); ++c)
    for (auto [a, coef] : constraints[c].terms) constraints_of[a].push_back(c);
  std::vector<double> suffix_min(n + 1, 0.);
  for (std::size_t k = n; k-- > 0;) {
    const std::size_t a = order[k];
    double best = std::numeric_limits<double>::infinity();
    for (int l = lo[a]; l <= hi[a]; ++l) best = std::min(best, quant_weight(p, a) * (l - p.target[a]) * (l - p.target[a]));
    suffix_min[k] = suffix_min[k + 1] + best;
  }
  double bound = std::isfinite(incumbent) ? incumbent * (1. + 1e-9) + 1e-12 : std::numeric_limits<double>::infinity();
  std::vector<int> l(n, 0);
  auto consistent = [&](std::size_t depth, std::size_t a) {
    for (std::size_t c : constraints_of[a]) {
      long long sum = 0, rest_min = 0, rest_max = 0;
      for (auto [b, coef] : constraints[c].terms) {
        if (position[b] < depth) sum += (long long)coef * l[b];
        else if (coef > 0) rest_min += (long long)coef * lo[b], rest_max += (long long)coef * hi[b];
        else rest_min += (long long)coef * hi[b], rest_max += (long long)coef * lo[b];
      }
      if (constraints[c].equality && (sum + rest_min > 0 || sum + rest_max < 0)) return false;
      if (!constraints[c].equality && sum + rest_max < min_patch_size) return false;
    }
    return true;
  };
  auto search = [&](auto&& self, std::size_t depth, double partial) -> void {
    ++out.visited;
    if (depth == n) {
      if (partial <= bound) {
        bound = partial;
        out.found = true;
        out.cost = partial;
        out.length = l;
      }
      return;
    }
    const std::size_t a = order[depth];
    for (int v = lo[a]; v <= hi[a]; ++v) {
      const double c = partial + quant_weight(p, a) * (v - p.target[a]) * (v - p.target[a]);
      if (c + suffix_min[depth + 1] > bound) continue;
      l[a] = v;
      if (consistent(depth + 1, a)) self(self, depth + 1, c);
    }
  };
  search(search, 0, 0.);
  if (out.found) out.cost = quant_cost(p, out.length); // the same sum in arc order
  return out;
}

/// solves p, checks feasibility independently, compares with the exhaustive optimum and prints both
struct Quant_check
{
  Result result;
  Quant_exhaustive exhaustive;
};

Quant_check quant_solve_and_compare(const std::string& name, const Problem& p, const Options& o = {})
{
  Quant_check c;
  c.result = PPI::quantize_tmesh(p, o);
  EXPECT_TRUE(c.result.ok) << name << ": " << c.result.message;
  if (c.result.ok) {
    EXPECT_EQ(quant_infeasibility(p, c.result.length, o.min_patch_size), "") << name;
  }
  c.exhaustive = quant_exhaustive(p, c.result.ok ? c.result.cost : std::numeric_limits<double>::infinity(), o.min_patch_size);
  std::printf("%s: %zu arcs, %zu patches, %s, cost %.9g (double cover %.9g, local search %.9g, lower bound %.9g), "
              "exhaustive %.9g (box %.3g, %zu nodes), exact %d, %zu moves, %zu branch nodes, %.4f s\n",
              name.c_str(), p.target.size(), p.patch_sides.size(), c.result.orientable ? "orientable" : "not orientable",
              c.result.cost, c.result.approximate_cost, c.result.local_search_cost, c.result.lower_bound, c.exhaustive.cost,
              c.exhaustive.box, c.exhaustive.visited, int(c.result.exact), c.result.local_search_moves,
              c.result.branch_nodes, c.result.seconds);
  EXPECT_TRUE(c.exhaustive.found) << name;
  if (c.result.ok && c.exhaustive.found) {
    const double tol = 1e-9 * (1. + c.exhaustive.cost);
    EXPECT_GE(c.result.cost, c.exhaustive.cost - tol) << name << ": better than the exhaustive optimum?";
    EXPECT_LE(c.result.lower_bound, c.exhaustive.cost + tol) << name << ": the lower bound is not one";
    if (c.result.exact) {
      EXPECT_NEAR(c.result.cost, c.exhaustive.cost, tol) << name << ": claimed exact";
    }
  }
  return c;
}

// ---------------------------------------------------------------------------------------------------
// T-meshes

/// A T-mesh of axis-aligned rectangles that partition an nx x ny grid of cells (rects: i0, j0, i1, j1,
/// half-open), with column widths and row heights as the arcs' lengths; `periodic_x` identifies x = 0
/// with x = nx (a cylinder). Arcs are the maximal runs of grid edges on rectangle boundaries between
/// nodes (rectangle corners), so a rectangle corner inside another's side is a T-junction.
Problem quant_grid_tmesh(int nx, int ny, const std::vector<std::array<int, 4>>& rects, const std::vector<double>& width,
                         const std::vector<double>& height, bool periodic_x)
{
  std::vector<std::vector<int>> cell(std::size_t(nx), std::vector<int>(std::size_t(ny), -1));
  for (std::size_t r = 0; r < rects.size(); ++r)
    for (int i = rects[r][0]; i < rects[r][2]; ++i)
      for (int j = rects[r][1]; j < rects[r][3]; ++j) cell[std::size_t(i)][std::size_t(j)] = int(r);
  const int lines_x = periodic_x ? nx : nx + 1; // vertical lines
  auto wrap = [&](int i) { return periodic_x ? ((i % nx) + nx) % nx : i; };
  std::vector<std::vector<char>> node(std::size_t(nx + 1), std::vector<char>(std::size_t(ny + 1), 0));
  for (const auto& r : rects)
    for (int i : {r[0], r[2]})
      for (int j : {r[1], r[3]}) node[std::size_t(wrap(i))][std::size_t(j)] = 1;
  auto cell_at = [&](int i, int j) -> int {
    if (j < 0 || j >= ny) return -1;
    if (periodic_x) i = wrap(i);
    if (i < 0 || i >= nx) return -1;
    return cell[std::size_t(i)][std::size_t(j)];
  };
  Problem p;
  // arc of each grid segment: vertical (line i, row j) and horizontal (line j, column i)
  std::vector<std::vector<int>> vertical_arc(std::size_t(lines_x), std::vector<int>(std::size_t(ny), -1));
  std::vector<std::vector<int>> horizontal_arc(std::size_t(ny + 1), std::vector<int>(std::size_t(nx), -1));
  for (int i = 0; i < lines_x; ++i) {
    int current = -1;
    for (int j = 0; j < ny; ++j) {
      const int left = cell_at(i - 1, j), right = cell_at(i, j);
      const bool active = left != right || left < 0 || (periodic_x && i == 0);
      if (!active) {
        current = -1;
        continue;
      }
      const bool cont = current >= 0 && !node[std::size_t(i)][std::size_t(j)] && cell_at(i - 1, j - 1) == left &&
                        cell_at(i, j - 1) == right;
      if (!cont) {
        current = int(p.target.size());
        p.target.push_back(0.);
      }
      p.target[std::size_t(current)] += height[std::size_t(j)];
      vertical_arc[std::size_t(i)][std::size_t(j)] = current;
    }
  }
  for (int j = 0; j <= ny; ++j) {
    // a cyclic line starts at a node; every line holds one (a rectangle corner)
    int start = 0;
    if (periodic_x)
      while (start < nx && !node[std::size_t(start)][std::size_t(j)]) ++start;
    int current = -1;
    for (int k = 0; k < nx; ++k) {
      const int i = periodic_x ? (start + k) % nx : k;
      const int below = cell_at(i, j - 1), above = cell_at(i, j);
      if (below == above && below >= 0) {
        current = -1;
        continue;
      }
      const bool cont = current >= 0 && !node[std::size_t(i)][std::size_t(j)] && cell_at(i - 1, j - 1) == below &&
                        cell_at(i - 1, j) == above;
      if (!cont) {
        current = int(p.target.size());
        p.target.push_back(0.);
      }
      p.target[std::size_t(current)] += width[std::size_t(i)];
      horizontal_arc[std::size_t(j)][std::size_t(i)] = current;
    }
  }
  auto push = [](std::vector<std::size_t>& side, int a) {
    if (side.empty() || side.back() != std::size_t(a)) side.push_back(std::size_t(a));
  };
  for (const auto& r : rects) {
    Sides s;
    for (int i = r[0]; i < r[2]; ++i) push(s[0], horizontal_arc[std::size_t(r[1])][std::size_t(i)]);
    for (int j = r[1]; j < r[3]; ++j) push(s[1], vertical_arc[std::size_t(wrap(r[2]))][std::size_t(j)]);
    for (int i = r[2]; i-- > r[0];) push(s[2], horizontal_arc[std::size_t(r[3])][std::size_t(i)]);
    for (int j = r[3]; j-- > r[1];) push(s[3], vertical_arc[std::size_t(r[0])][std::size_t(j)]);
    p.patch_sides.push_back(s);
  }
  return p;
}

/// a random partition of an nx x ny grid into rectangles of at most max_w x max_h cells
std::vector<std::array<int, 4>> quant_random_rectangles(int nx, int ny, int max_w, int max_h, std::mt19937& rng)
{
  std::vector<std::vector<char>> used(std::size_t(nx), std::vector<char>(std::size_t(ny), 0));
  std::vector<std::array<int, 4>> rects;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (used[std::size_t(i)][std::size_t(j)]) continue;
      int w_max = 0;
      while (i + w_max < nx && !used[std::size_t(i + w_max)][std::size_t(j)] && w_max < max_w) ++w_max;
      const int w = std::uniform_int_distribution<int>(1, w_max)(rng);
      int h_max = 0;
      while (j + h_max < ny && h_max < max_h) ++h_max;
      const int h = std::uniform_int_distribution<int>(1, h_max)(rng);
      for (int a = i; a < i + w; ++a)
        for (int b = j; b < j + h; ++b) used[std::size_t(a)][std::size_t(b)] = 1;
      rects.push_back({i, j, i + w, j + h});
    }
  return rects;
}

/// merges boundary arc `b` into boundary arc `a` (a new interior arc) and renumbers the arcs
void quant_glue(Problem& p, std::size_t a, std::size_t b)
{
  for (Sides& s : p.patch_sides)
    for (auto& side : s)
      for (std::size_t& x : side) {
        if (x == b) x = a;
        if (x > b) --x;
      }
  p.target.erase(p.target.begin() + std::ptrdiff_t(b));
}

/// the boundary arcs, each with the side it is on (0..3)
std::vector<std::pair<std::size_t, int>> quant_boundary_sides(const Problem& p)
{
  std::vector<int> count(p.target.size(), 0), side_of(p.target.size(), -1);
  for (const Sides& s : p.patch_sides)
    for (int j = 0; j < 4; ++j)
      for (std::size_t a : s[std::size_t(j)]) ++count[a], side_of[a] = j;
  std::vector<std::pair<std::size_t, int>> out;
  for (std::size_t a = 0; a < count.size(); ++a)
    if (count[a] == 1) out.push_back({a, side_of[a]});
  return out;
}

/// glues up to `glues` random pairs of boundary arcs of equal target on the same kind of side (a
/// half turn, which makes odd cycles through T-junctions); the real targets stay a solution
void quant_glue_random(Problem& p, int glues, std::mt19937& rng)
{
  for (int glue = 0; glue < glues; ++glue) {
    const auto boundary = quant_boundary_sides(p);
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t i = 0; i < boundary.size(); ++i)
      for (std::size_t j = i + 1; j < boundary.size(); ++j)
        if (boundary[i].second == boundary[j].second && p.target[boundary[i].first] == p.target[boundary[j].first])
          pairs.push_back({boundary[i].first, boundary[j].first});
    if (pairs.empty()) return;
    const auto [a, b] = pairs[std::uniform_int_distribution<std::size_t>(0, pairs.size() - 1)(rng)];
    quant_glue(p, a, b);
  }
}

/// The cube: a patch per face, sides counter-clockwise seen from outside, an arc per cube edge.
Problem quant_cube(const std::vector<double>& tau)
{
  Problem p;
  std::map<std::pair<int, int>, std::size_t> arc_of_edge;
  for (int axis = 0; axis < 3; ++axis)
    for (int s = 0; s < 2; ++s) {
      // the face x[axis] = s, walked counter-clockwise around its outward normal
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      std::array<std::array<int, 2>, 4> uv = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
      if (s == 0) std::swap(uv[1], uv[3]); // (e_u, e_v, e_axis) is right-handed: reverse on the far side
      std::array<int, 4> corner{};
      for (int k = 0; k < 4; ++k) {
        int x[3];
        x[axis] = s;
        x[u] = uv[std::size_t(k)][0];
        x[v] = uv[std::size_t(k)][1];
        corner[std::size_t(k)] = x[0] + 2 * x[1] + 4 * x[2];
      }
      Sides sides;
      for (int k = 0; k < 4; ++k) {
        const auto key = std::minmax(corner[std::size_t(k)], corner[std::size_t((k + 1) % 4)]);
        auto it = arc_of_edge.find(key);
        if (it == arc_of_edge.end()) it = arc_of_edge.emplace(key, arc_of_edge.size()).first;
        sides[std::size_t(k)].push_back(it->second);
      }
      p.patch_sides.push_back(sides);
    }
  p.target = tau;
  return p;
}

/// Patch 0 has two arcs on its side 0; a strip of k patches leaves from the first one and comes back,
/// turned by a half turn, to the second (an odd cycle of the bidirected graph).
Problem quant_returning_strip(int k, const std::vector<double>& strip_tau, double tau_a, double tau_b, double tau_c)
{
  Problem p;
  auto arc = [&](double t) { p.target.push_back(t); return p.target.size() - 1; };
  const std::size_t a = arc(tau_a), b = arc(tau_b), c = arc(tau_c);
  p.patch_sides.push_back({{{a, b}, {arc(1.2)}, {c}, {arc(1.3)}}});
  std::size_t top = a;
  for (int i = 0; i < k; ++i) {
    const std::size_t bottom = i + 1 < k ? arc(strip_tau[std::size_t(i)]) : b;
    p.patch_sides.push_back({{{bottom}, {arc(0.9 + 0.1 * i)}, {top}, {arc(1.1 + 0.1 * i)}}});
    top = bottom;
  }
  return p;
}

// ---------------------------------------------------------------------------------------------------

TEST(Quads_quantization, Rectangle)
{
  // sides 0 and 2 have tau 2.4 and sides 1 and 3 tau 3.6, one arc each: the constraints only make
  // opposite arcs equal, and each pair rounds on its own: 2 costs 2 * 0.16 / 2.4, 3 costs 2 * 0.36 / 2.4
  // ((3, 4) is feasible too, but costs more)
  Problem p;
  p.target = {2.4, 3.6, 2.4, 3.6};
  p.patch_sides = {{{{0}, {1}, {2}, {3}}}};
  for (bool exact : {true, false}) {
    Options o;
    o.exact_when_orientable = exact;
    const Result r = PPI::quantize_tmesh(p, o);
    ASSERT_TRUE(r.ok) << r.message;
    std::printf("rectangle (%s): lengths %d %d %d %d, patch %d x %d, cost %.9g, lower bound %.9g, exact %d\n",
                exact ? "directed" : "double cover", r.length[0], r.length[1], r.length[2], r.length[3],
                r.patch_size[0][0], r.patch_size[0][1], r.cost, r.lower_bound, int(r.exact));
    EXPECT_EQ(r.length, (std::vector<int>{2, 4, 2, 4}));
    EXPECT_EQ(r.patch_size[0], (std::array<int, 2>{2, 4}));
    EXPECT_NEAR(r.cost, 2 * 0.16 / 2.4 + 2 * 0.16 / 3.6, 1e-12);
    EXPECT_TRUE(r.orientable);
    EXPECT_TRUE(r.exact);
    EXPECT_EQ(r.components, 2u); // the 0/2 and the 1/3 side nodes never meet
  }
}

TEST(Quads_quantization, L_shape_against_exhaustive)
{
  // A = [0,w1] x [0,h1+h2] with B = [w1,w1+w2] x [0,h1] and C right of B: A's side 1 holds the arc
  // shared with B and a boundary arc above it, a T-junction at (w1, h1). Rounded separately, a4 (3.85)
  // gives 4 but a1 + a2 (1.4 + 2.45) gives 3, so the rounding conflicts.
  const double w1 = 2.3, w2 = 1.6, w3 = 2.7, h1 = 1.4, h2 = 2.45;
  Problem p;
  p.target = {w1, h1, h2, w1, h1 + h2, w2, h1, w2, w3, h1, w3};
  enum { a0, a1, a2, a3, a4, b0, b1, b2, c0, c1, c2 };
  p.patch_sides = {{{{a0}, {a1, a2}, {a3}, {a4}}}, {{{b0}, {b1}, {b2}, {a1}}}, {{{c0}, {c1}, {c2}, {b1}}}};
  for (bool exact : {true, false}) {
    Options o;
    o.exact_when_orientable = exact;
    const Quant_check c = quant_solve_and_compare(exact ? "L-shape" : "L-shape, double cover", p, o);
    EXPECT_TRUE(c.result.orientable);
    if (exact) {
      EXPECT_TRUE(c.result.exact);
    }
    EXPECT_NEAR(c.result.cost, c.exhaustive.cost, 1e-9);
  }
}

TEST(Quads_quantization, Grid_2x2_against_exhaustive)
{
  // four unit cells; the targets are perturbed per arc, as if the two copies of a seam disagreed, so
  // that the arcs of one chord round differently
  Problem p = quant_grid_tmesh(2, 2, {{0, 0, 1, 1}, {1, 0, 2, 1}, {0, 1, 1, 2}, {1, 1, 2, 2}}, {1.45, 2.5}, {3.3, 0.8}, false);
  ASSERT_EQ(p.target.size(), 12u);
  const double noise[12] = {0.1, -0.2, 0.15, 0.05, -0.1, 0.2, -0.05, 0.12, -0.18, 0.07, 0.0, -0.11};
  for (std::size_t a = 0; a < 12; ++a) p.target[a] += noise[a];
  for (bool exact : {true, false}) {
    Options o;
    o.exact_when_orientable = exact;
    const Quant_check c = quant_solve_and_compare(exact ? "2x2 grid" : "2x2 grid, double cover", p, o);
    EXPECT_TRUE(c.result.orientable);
    if (exact) {
      EXPECT_TRUE(c.result.exact);
    }
    EXPECT_NEAR(c.result.cost, c.exhaustive.cost, 1e-9);
  }
}

TEST(Quads_quantization, Cube)
{
  for (int n : {1, 2, 5}) {
    const Problem p = quant_cube(std::vector<double>(12, double(n)));
    ASSERT_EQ(p.target.size(), 12u);
    const Result r = PPI::quantize_tmesh(p);
    ASSERT_TRUE(r.ok) << r.message;
    std::printf("cube n = %d: %zu components, orientable %d, exact %d, cost %g\n", n, r.components, int(r.orientable),
                int(r.exact), r.cost);
    EXPECT_EQ(r.length, std::vector<int>(12, n));
    for (const auto& s : r.patch_size) EXPECT_EQ(s, (std::array<int, 2>{n, n}));
    EXPECT_TRUE(r.orientable); // three belts of four faces: even cycles
    EXPECT_EQ(r.components, 3u);
    EXPECT_TRUE(r.exact);
    EXPECT_EQ(r.cost, 0.);
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> tau(0.6, 4.4);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> t(12);
    for (double& x : t) x = tau(rng);
    const Problem p = quant_cube(t);
    const Quant_check c = quant_solve_and_compare("cube, random targets " + std::to_string(trial), p);
    EXPECT_TRUE(c.result.exact);
    EXPECT_NEAR(c.result.cost, c.exhaustive.cost, 1e-9);
  }
}

TEST(Quads_quantization, Self_adjacent_torus)
{
  // one patch whose side 0 is glued to its side 2 and side 1 to side 3: every length is free
  Problem p;
  p.target = {3.7, 0.2};
  p.patch_sides = {{{{0}, {1}, {0}, {1}}}};
  const Result r = PPI::quantize_tmesh(p);
  ASSERT_TRUE(r.ok) << r.message;
  std::printf("torus patch: lengths %d %d (tau 3.7, 0.2; tau < 0.5: %zu arcs)\n", r.length[0], r.length[1], r.arcs_below_half);
  EXPECT_EQ(r.length, (std::vector<int>{4, 1}));
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.arcs_below_half, 1u);
}

TEST(Quads_quantization, Not_orientable_hand_made)
{
  // (1) the returning strip: patch 0 has arcs a, b on side 0; the strip leaves from a and comes back to
  // b upside down, so a = b and side 2 of patch 0 is 2a
  struct Case { std::string name; Problem problem; };
  std::vector<Case> cases;
  cases.push_back({"returning strip, 1 patch", quant_returning_strip(1, {}, 1.6, 2.3, 3.7)});
  cases.push_back({"returning strip, 4 patches", quant_returning_strip(4, {1.9, 2.2, 2.6}, 1.6, 2.3, 3.1)});
  // (2) a ring of k patches joined side 1 to side 3, whose last patch comes back to the first one's
  // side 1 (a half turn), next to the arc to the second patch: x = y and side 3 of patch 0 is 2x
  {
    Problem p;
    auto arc = [&](double t) { p.target.push_back(t); return p.target.size() - 1; };
    const int k = 3;
    const std::size_t y = arc(1.3), left = arc(3.4);
    std::vector<std::size_t> x;
    for (int i = 0; i + 1 < k; ++i) x.push_back(arc(1.5 + 0.15 * i));
    p.patch_sides.push_back({{{arc(2.)}, {x[0], y}, {arc(2.1)}, {left}}});
    for (int i = 1; i < k; ++i)
      p.patch_sides.push_back({{{arc(1. + 0.3 * i)}, {i + 1 < k ? x[std::size_t(i)] : y}, {arc(1.1 + 0.3 * i)}, {x[std::size_t(i - 1)]}}});
    cases.push_back({"twisted ring, 3 patches", p});
  }
  // (3) a side folded onto itself: arc a twice on side 0, so side 2 (tau 3.3) is 2a with a near 1.4
  {
    Problem p;
    p.target = {1.4, 3.3, 2.2, 2.0};
    p.patch_sides = {{{{0, 0}, {2}, {1}, {3}}}};
    cases.push_back({"folded side", p});
  }
  for (const Case& c : cases) {
    // the double cover and the local search alone: feasible, between the bound and the first solution
    Options local_only;
    local_only.max_branch_nodes = 0;
    const Quant_check local = quant_solve_and_compare(c.name + ", local search only", c.problem, local_only);
    EXPECT_FALSE(local.result.orientable) << c.name;
    EXPECT_GE(local.result.non_orientable_components, 1u);
    EXPECT_LE(local.result.local_search_cost, local.result.approximate_cost) << c.name;
    std::printf("  %s: local search gap to the optimum %.3g, to the lower bound %.3g\n", c.name.c_str(),
                local.result.cost - local.exhaustive.cost, local.result.cost - local.result.lower_bound);
    // with the branch and bound (default): the optimum, proven
    const Quant_check check = quant_solve_and_compare(c.name, c.problem);
    EXPECT_TRUE(check.result.exact) << c.name;
    EXPECT_NEAR(check.result.cost, check.exhaustive.cost, 1e-9) << c.name;
  }
}

TEST(Quads_quantization, Random_small_against_exhaustive)
{
  std::mt19937 rng(2026);
  const double widths[4] = {1.0, 1.5, 2.0, 2.5};
  struct Tally
  {
    int runs = 0, optimal = 0, exact = 0, certified = 0, first_optimal = 0;
    double worst_gap = 0., worst_relative = 0., worst_bound_gap = 0., worst_first_relative = 0.;
  };
  Tally orientable, not_orientable, cover_orientable, cover_not_orientable; // default; double cover + local search
  // orientable trials (plain and cylinders) until 200 have run, glued ones until 200 were not orientable
  for (int trial = 0; trial < 20000 && (orientable.runs < 200 || not_orientable.runs < 200); ++trial) {
    const bool twisted = trial % 2 == 1, periodic = !twisted && trial % 4 == 2;
    if ((twisted && not_orientable.runs >= 200) || (!twisted && orientable.runs >= 200)) continue;
    const int nx = std::uniform_int_distribution<int>(1, 4)(rng), ny = std::uniform_int_distribution<int>(1, 4)(rng);
    std::vector<double> w(static_cast<std::size_t>(nx)), h(static_cast<std::size_t>(ny));
    for (double& x : w) x = widths[std::uniform_int_distribution<int>(0, 3)(rng)];
    for (double& x : h) x = widths[std::uniform_int_distribution<int>(0, 3)(rng)];
    Problem p = quant_grid_tmesh(nx, ny, quant_random_rectangles(nx, ny, 2, 2, rng), w, h, periodic);
    if (twisted) quant_glue_random(p, std::uniform_int_distribution<int>(1, 3)(rng), rng);
    // random parities: every target moves by up to 0.45
    std::uniform_real_distribution<double> noise(-0.45, 0.45);
    for (double& t : p.target) t = std::max(0., t * 1.3 + noise(rng));
    if (p.target.size() > 30) continue; // keeps the exhaustive search short
    Options o;
    if (trial % 5 == 4) {
      p.lower.assign(p.target.size(), 0); // zero arcs allowed, patches still >= 1
      for (int& l : p.lower) l = std::uniform_int_distribution<int>(0, 1)(rng);
    }
    const Result r = PPI::quantize_tmesh(p, o);
    ASSERT_TRUE(r.ok) << "trial " << trial << ": " << r.message;
    ASSERT_EQ(quant_infeasibility(p, r.length, o.min_patch_size), "") << "trial " << trial;
    const Quant_exhaustive e = quant_exhaustive(p, r.cost, o.min_patch_size);
    ASSERT_TRUE(e.found) << "trial " << trial;
    const double tol = 1e-9 * (1. + e.cost);
    EXPECT_GE(r.cost, e.cost - tol) << "trial " << trial;
    EXPECT_LE(r.lower_bound, e.cost + tol) << "trial " << trial;
    if (twisted && r.orientable) continue; // counted only where not orientable
    Tally& t = r.orientable ? orientable : not_orientable;
    ++t.runs;
    t.optimal += r.cost <= e.cost + tol;
    t.exact += r.exact;
    t.certified += r.certified_components == r.non_orientable_components;
    t.worst_gap = std::max(t.worst_gap, r.cost - e.cost);
    t.worst_relative = std::max(t.worst_relative, (r.cost - e.cost) / std::max(e.cost, 1e-12));
    t.worst_bound_gap = std::max(t.worst_bound_gap, r.cost - r.lower_bound);
    if (r.orientable) {
      EXPECT_TRUE(r.exact) << "trial " << trial;
      EXPECT_NEAR(r.cost, e.cost, tol) << "trial " << trial;
    }
    if (r.exact) {
      EXPECT_NEAR(r.cost, e.cost, tol) << "trial " << trial;
    }
    // the double cover and local search alone (and, where orientable, instead of the directed solve)
    Options local_only = o;
    local_only.max_branch_nodes = 0;
    local_only.exact_when_orientable = false;
    const Result l = PPI::quantize_tmesh(p, local_only);
    ASSERT_TRUE(l.ok) << "trial " << trial << ": " << l.message;
    ASSERT_EQ(quant_infeasibility(p, l.length, o.min_patch_size), "") << "trial " << trial;
    EXPECT_GE(l.cost, e.cost - tol) << "trial " << trial;
    EXPECT_LE(l.lower_bound, e.cost + tol) << "trial " << trial;
    EXPECT_LE(l.cost, l.approximate_cost + tol) << "trial " << trial;
    if (l.exact) {
      EXPECT_NEAR(l.cost, e.cost, tol) << "trial " << trial;
    }
    Tally& u = r.orientable ? cover_orientable : cover_not_orientable;
    ++u.runs;
    u.optimal += l.cost <= e.cost + tol;
    u.exact += l.exact;
    u.certified += l.certified_components == l.non_orientable_components;
    u.worst_gap = std::max(u.worst_gap, l.cost - e.cost);
    u.worst_relative = std::max(u.worst_relative, (l.cost - e.cost) / std::max(e.cost, 1e-12));
    u.worst_bound_gap = std::max(u.worst_bound_gap, l.cost - l.lower_bound);
    u.first_optimal += l.approximate_cost <= e.cost + tol;
    u.worst_first_relative = std::max(u.worst_first_relative, (l.approximate_cost - e.cost) / std::max(e.cost, 1e-12));
  }
  for (const auto& [name, t] : {std::pair<const char*, const Tally&>{"orientable", orientable}, {"not orientable", not_orientable},
                                 {"orientable, double cover + local search", cover_orientable},
                                 {"not orientable, double cover + local search", cover_not_orientable}}) {
    std::printf("random %s: %d runs, %d optimal, %d proven exact, worst gap %.3g (relative %.3g), worst gap to the "
                "lower bound %.3g\n",
                name, t.runs, t.optimal, t.exact, t.worst_gap, t.worst_relative, t.worst_bound_gap);
    if (&t == &not_orientable || &t == &cover_not_orientable)
      std::printf("  %d of them certified local optima (no improving change of one unit per arc)\n", t.certified);
    if (t.first_optimal > 0)
      std::printf("  before the local search: %d optimal, worst relative gap %.3g\n", t.first_optimal, t.worst_first_relative);
  }
  EXPECT_EQ(orientable.runs, 200);
  EXPECT_EQ(not_orientable.runs, 200);
}

TEST(Quads_quantization, Component_solvers)
{
  // the pieces behind quantize_tmesh(), on the components of the returning strip and the folded side
  namespace flow = PPI::tmesh_flow;
  Problem folded;
  folded.target = {1.4, 3.3, 2.2, 2.0};
  folded.patch_sides = {{{{0, 0}, {2}, {1}, {3}}}};
  for (const auto& [name, p] : {std::pair<const char*, Problem>{"returning strip", quant_returning_strip(2, {1.9}, 1.6, 2.3, 3.1)},
                                {"folded side", folded}}) {
    const PPI::tmesh_quantization::Bidirected_graphs built = PPI::tmesh_quantization::bidirected_graphs(p, 1);
    const Quant_exhaustive e = quant_exhaustive(p, PPI::quantize_tmesh(p).cost, 1);
    double total = 0.;
    bool all_exact = true;
    std::size_t odd_components = 0, nodes = 0;
    for (const flow::Bi_graph& g : built.graphs) {
      std::vector<char> forward;
      odd_components += !flow::orient(g, forward);
      // the evening leaves every demand even
      std::vector<long long> x = flow::rounded_guess(g);
      ASSERT_TRUE(flow::make_demands_even(g, x));
      for (long long b : flow::imbalance(g, x)) EXPECT_EQ(b % 2, 0) << name;
      // the branch and bound alone, from the rounded guess (not feasible): the optimum, proven
      x = flow::rounded_guess(g);
      flow::Component_options o;
      flow::Component_report r;
      ASSERT_TRUE(flow::relaxation_bound(g, o, x, r)) << name;
      ASSERT_TRUE(flow::branch_and_bound(g, o, x, r, false)) << name;
      for (long long b : flow::imbalance(g, x)) EXPECT_EQ(b, 0) << name;
      total += flow::total_cost(g, x);
      all_exact = all_exact && r.exact;
      nodes += r.branch_nodes;
    }
    std::printf("%s: %zu components, %zu not orientable; branch and bound from the guess: cost %.9g in %zu nodes, "
                "exact %d; exhaustive %.9g\n",
                name, built.graphs.size(), odd_components, total, nodes, int(all_exact), e.cost);
    EXPECT_GE(odd_components, 1u);
    EXPECT_TRUE(all_exact);
    EXPECT_NEAR(total, e.cost, 1e-9);
  }
}

TEST(Quads_quantization, Far_from_rounding)
{
  // twelve arcs of tau 0.6 (lower bound 1) on side 0 against one of tau 4 on side 2: side 2 must be 12,
  // 8 beyond its rounding, outside the first window of +-5, so the window must grow (or, in the double
  // cover, the tails carry it); the sides 1 and 3 are one arc each, or a folded arc (not orientable)
  for (bool folded : {false, true}) {
    Problem p;
    p.target.assign(12, 0.6);
    p.target.push_back(4.);
    std::vector<std::size_t> side0(12);
    for (std::size_t a = 0; a < 12; ++a) side0[a] = a;
    if (folded) {
      p.target.push_back(1.5); // arc 13 twice on side 1, against arc 14 (tau 3.2) on side 3
      p.target.push_back(3.2);
      p.patch_sides = {{{side0, {13, 13}, {12}, {14}}}};
    } else {
      p.target.push_back(2.);
      p.target.push_back(2.);
      p.patch_sides = {{{side0, {13}, {12}, {14}}}};
    }
    const Quant_check c = quant_solve_and_compare(folded ? "far from rounding, folded" : "far from rounding", p);
    std::printf("  %zu window extensions, max |l - round(tau)| %d\n", c.result.extension_rounds, c.result.max_deviation_from_guess);
    EXPECT_EQ(c.result.length[12], 12);
    EXPECT_EQ(c.result.max_deviation_from_guess, 8);
    EXPECT_TRUE(c.result.exact);
    EXPECT_NEAR(c.result.cost, c.exhaustive.cost, 1e-9);
    if (!folded) {
      EXPECT_GE(c.result.extension_rounds, 1u);
    } else {
      EXPECT_FALSE(c.result.orientable);
    }
  }
}

TEST(Quads_quantization, Extreme_scales)
{
  // long arcs and weights over twelve orders of magnitude: the integer costs are scaled to a sum of at
  // most 2^50, and the result is the optimum to within that resolution
  const double w1 = 2.3e5 + 0.37, w2 = 1.6e5 + 0.61, w3 = 2.7e5 + 0.52, h1 = 1.4e5 + 0.45, h2 = 2.45e5 + 0.58;
  Problem p;
  p.target = {w1, h1, h2, w1, h1 + h2, w2, h1, w2, w3, h1, w3};
  p.weight = {1e6, 1e-6, 1., 1e3, 1e-3, 1e6, 1., 1e-6, 1., 1e2, 1e-2};
  enum { a0, a1, a2, a3, a4, b0, b1, b2, c0, c1, c2 };
  p.patch_sides = {{{{a0}, {a1, a2}, {a3}, {a4}}}, {{{b0}, {b1}, {b2}, {a1}}}, {{{c0}, {c1}, {c2}, {b1}}}};
  const Quant_check c = quant_solve_and_compare("extreme scales", p);
  std::printf("  cost resolution %.3g\n", c.result.cost_resolution);
  EXPECT_TRUE(c.result.exact);
  EXPECT_NEAR(c.result.cost, c.exhaustive.cost, 1e-9 * (1. + c.exhaustive.cost));
  EXPECT_LE(c.result.cost_resolution, 1e-6);
}

TEST(Quads_quantization, Invalid_inputs)
{
  Problem good;
  good.target = {2., 3., 2., 3.};
  good.patch_sides = {{{{0}, {1}, {2}, {3}}}};
  ASSERT_TRUE(PPI::quantize_tmesh(good).ok);
  struct Case { std::string name; Problem problem; std::string expected; Options options; };
  std::vector<Case> cases;
  {
    Problem p = good; // arc 0 on side 0, and also on sides 1 and 2
    p.patch_sides[0][1].push_back(0);
    p.patch_sides[0][2].push_back(0);
    cases.push_back({"arc on three sides", p, "arc 0 is on 3 sides", {}});
  }
  {
    Problem p = good;
    p.target[1] = -1.;
    cases.push_back({"negative target", p, "arc 1: target -1", {}});
  }
  {
    Problem p = good;
    p.target[2] = std::numeric_limits<double>::quiet_NaN();
    cases.push_back({"NaN target", p, "arc 2: target nan", {}});
  }
  {
    Problem p = good;
    p.target.push_back(1.);
    cases.push_back({"arc on no side", p, "arc 4 is on no side", {}});
  }
  {
    Problem p = good;
    p.patch_sides[0][3] = {7};
    cases.push_back({"arc out of range", p, "patch 0 side 3: arc 7 does not exist", {}});
  }
  {
    Problem p = good;
    p.patch_sides[0][2].clear();
    cases.push_back({"empty side", p, "patch 0 side 2 has no arc", {}});
  }
  {
    Problem p = good;
    p.weight = {1., 1.};
    cases.push_back({"weights", p, "weight has 2 entries for 4 arcs", {}});
  }
  {
    Problem p = good;
    p.weight = {1., 0., 1., 1.};
    cases.push_back({"zero weight", p, "arc 1: weight 0", {}});
  }
  {
    Problem p = good;
    p.lower = {1, -2, 1, 1};
    cases.push_back({"negative lower bound", p, "arc 1: lower bound -2", {}});
  }
  {
    Options o;
    o.max_deviation = 0;
    cases.push_back({"max_deviation", good, "max_deviation 0", o});
  }
  {
    // orientable and infeasible: side 0 = a + x, side 2 = a, so x = 0 < lower 1 (exactly proven)
    Problem p;
    p.target = {2., 1., 3., 3.};
    p.patch_sides = {{{{0, 1}, {2}, {0}, {3}}}};
    cases.push_back({"infeasible", p, "infeasible", {}});
  }
  {
    // the same through the double cover: its relaxation proves it
    Problem p;
    p.target = {2., 1., 3., 3.};
    p.patch_sides = {{{{0, 1}, {2}, {0}, {3}}}};
    Options o;
    o.exact_when_orientable = false;
    cases.push_back({"infeasible, double cover", p, "infeasible", o});
  }
  for (const Case& c : cases) {
    const Result r = PPI::quantize_tmesh(c.problem, c.options);
    std::printf("%s: ok %d, \"%s\"\n", c.name.c_str(), int(r.ok), r.message.c_str());
    EXPECT_FALSE(r.ok) << c.name;
    EXPECT_NE(r.message.find(c.expected), std::string::npos) << c.name << ": " << r.message;
    EXPECT_TRUE(r.length.empty());
  }
}

TEST(Quads_quantization, Large_random)
{
  std::mt19937 rng(99);
  const int nx = 120, ny = 100;
  for (bool twisted : {false, true}) {
    // widths from a few values, so that boundary arcs of equal length are there to be glued
    std::vector<double> w(nx), h(ny);
    for (double& x : w) x = 0.5 * std::uniform_int_distribution<int>(2, 6)(rng);
    for (double& x : h) x = 0.5 * std::uniform_int_distribution<int>(2, 6)(rng);
    Problem p = quant_grid_tmesh(nx, ny, quant_random_rectangles(nx, ny, 3, 3, rng), w, h, !twisted);
    if (twisted) quant_glue_random(p, 40, rng);
    std::uniform_real_distribution<double> noise(-0.3, 0.3);
    for (double& t : p.target) t = std::max(0., 1.37 * t + noise(rng)); // rounding conflicts everywhere
    const Result r = PPI::quantize_tmesh(p);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(quant_infeasibility(p, r.length, 1), "");
    std::printf("large %s: %zu patches, %zu arcs, %zu components (%zu not orientable, %zu certified), %zu nodes, "
                "%zu edges, cost %.6g (double cover %.6g, local search %.6g, lower bound %.6g), exact %d, "
                "max |l - round(tau)| %d, %zu moves in %zu passes, %zu branch nodes, %zu window extensions, %.3f s\n",
                twisted ? "glued" : "cylinder", p.patch_sides.size(), p.target.size(), r.components,
                r.non_orientable_components, r.certified_components, r.nodes, r.edges, r.cost, r.approximate_cost,
                r.local_search_cost, r.lower_bound, int(r.exact), r.max_deviation_from_guess, r.local_search_moves,
                r.local_search_passes, r.branch_nodes, r.extension_rounds, r.seconds);
    EXPECT_GE(p.patch_sides.size(), 1000u);
    if (twisted) {
      EXPECT_GE(r.non_orientable_components, 1u);
    } else {
      EXPECT_TRUE(r.exact);
    }
    EXPECT_LE(r.lower_bound, r.cost + 1e-9 * r.cost);
  }
}

} // namespace
