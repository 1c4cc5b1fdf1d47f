// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Dual loops under ccw flips of the connectivity alone: validity after thousands of random flips, the
// split / flip / combine cases on vertex loops, the exact crossing index, and Z2 independence after
// the flips.

#include "loops_test_support.h"

#include <CGAL/Penner_parameterization/intrinsic/holonomy.h>
#include <CGAL/Penner_parameterization/intrinsic/homology_basis.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <ostream>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace loops_test;
namespace PP = CGAL::Penner_parameterization;

int valence(const Connectivity& c, int v) { return static_cast<int>(vertex_loop(c, v).size()); }

// The vertex row of C for v, as a dense vector over corners.
std::vector<double> vertex_row(const Connectivity& c, int v)
{
  std::vector<double> row(c.number_of_halfedges(), 0.);
  for (int h = 0; h < c.number_of_halfedges(); ++h)
    if (c.target(c.next(h)) == v) row[h] += 1.;
  return row;
}

std::vector<double> dense(const Eigen::SparseVector<double>& v)
{
  std::vector<double> d(static_cast<std::size_t>(v.size()), 0.);
  for (Eigen::SparseVector<double>::InnerIterator it(v); it; ++it) d[static_cast<std::size_t>(it.index())] = it.value();
  return d;
}

// Flipping a spoke of v combines two segments of the vertex loop of v; flipping the rim edge opposite v
// splits one; in both cases the loop is again the ring of faces around v.
TEST(Loops_flips, VertexLoopCombineAndSplit)
{
  Connectivity c = connectivity_of(load_mesh("meshes/eight.off"));
  const int v = 5;
  Dual_loop_set loops(c.number_of_halfedges());
  loops.add_loop(c, vertex_loop(c, v));
  const int degree = valence(c, v);
  ASSERT_EQ(loops.size(0), degree);

  // spoke: combine
  const int spoke = c.vertex_halfedge(v);
  ASSERT_TRUE(PP::flip_ccw(c, loops, spoke));
  ASSERT_EQ(loops.check_validity(c), "");
  EXPECT_EQ(valence(c, v), degree - 1);
  EXPECT_EQ(loops.size(0), degree - 1);
  EXPECT_EQ(dense(PP::loop_holonomy_gradient(c, loops, 0)), vertex_row(c, v));

  // rim edge of a face around v: split
  const int rim = c.next(c.vertex_halfedge(v));
  ASSERT_NE(c.source(rim), v);
  ASSERT_NE(c.target(rim), v);
  ASSERT_TRUE(PP::flip_ccw(c, loops, rim));
  ASSERT_EQ(loops.check_validity(c), "");
  EXPECT_EQ(valence(c, v), degree);
  EXPECT_EQ(loops.size(0), degree);
  EXPECT_EQ(dense(PP::loop_holonomy_gradient(c, loops, 0)), vertex_row(c, v));
}

// Four ccw flips of one edge are the identity on the connectivity (three are the cw flip, the inverse
// of one); a loop crossing that edge goes through the flip, split or combine cases on the way and must
// come back to exactly its original segments.
TEST(Loops_flips, StraightCrossingAndFullTurn)
{
  Connectivity c = connectivity_of(load_mesh("meshes/pipe.off"));
  const PP::Homology_basis basis = PP::compute_homology_basis(c);
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, basis.loops);
  const std::vector<Dual_segment> before = loops.segments(0);
  // pick an edge crossed by loop 0
  const int h = before[1].halfedge_in;
  for (int k = 0; k < 4; ++k) {
    ASSERT_TRUE(PP::flip_ccw(c, loops, h));
    ASSERT_EQ(loops.check_validity(c), "") << "after flip " << k;
  }
  std::vector<Dual_segment> after = loops.segments(0);
  ASSERT_EQ(after.size(), before.size());
  // same cyclic sequence, possibly from another start
  std::size_t shift = 0;
  while (shift < after.size() && !(after[shift] == before[0])) ++shift;
  ASSERT_LT(shift, after.size());
  for (std::size_t k = 0; k < before.size(); ++k) EXPECT_EQ(after[(k + shift) % after.size()], before[k]);
}

struct Flip_case
{
  std::string file;
  int genus;
  int flips;
};

void PrintTo(const Flip_case& m, std::ostream* os) { *os << m.file << " (" << m.flips << " flips)"; }

class Loops_random_flips : public ::testing::TestWithParam<Flip_case>
{};

// Thousands of random ccw flips of the bare connectivity (refused flips skipped): the basis loops and
// some vertex loops stay valid closed dual paths, the crossing index stays exact, the vertex loops stay
// vertex rings, and the basis loops still span H1(S; Z2) on the final connectivity.
TEST_P(Loops_random_flips, LoopsStayValid)
{
  Connectivity c = connectivity_of(load_mesh(GetParam().file));
  const PP::Homology_basis basis = PP::compute_homology_basis(c);
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, basis.loops);
  const int n_basis = loops.number_of_loops();
  std::vector<int> vertices;
  for (int v = 0; v < c.number_of_vertices(); v += c.number_of_vertices() / 7 + 1) {
    loops.add_loop(c, vertex_loop(c, v));
    vertices.push_back(v);
  }

  std::mt19937 rng(20260214);
  std::uniform_int_distribution<int> pick(0, c.number_of_halfedges() - 1);
  int done = 0, refused = 0;
  for (int k = 0; k < GetParam().flips; ++k) {
    const int h = pick(rng);
    if (!PP::flip_ccw(c, loops, h)) { ++refused; continue; }
    ++done;
    if (k % 500 == 0) {
      ASSERT_EQ(c.check_validity(), "") << "flip " << k;
      ASSERT_EQ(loops.check_validity(c), "") << "flip " << k;
    }
  }
  EXPECT_GE(done, GetParam().flips * 9 / 10);
  ASSERT_EQ(c.check_validity(), "");
  ASSERT_EQ(loops.check_validity(c), "");

  // exact crossing index: loops_crossing_edge agrees with a scan of all segments
  std::vector<std::vector<int>> scanned(c.number_of_edges());
  for (int l = 0; l < loops.number_of_loops(); ++l)
    loops.for_each_segment(l, [&](const Dual_segment& s) {
      auto& list = scanned[Connectivity::edge(s.halfedge_in)];
      if (list.empty() || list.back() != l) list.push_back(l);
    });
  for (int e = 0; e < c.number_of_edges(); ++e) {
    std::sort(scanned[e].begin(), scanned[e].end());
    scanned[e].erase(std::unique(scanned[e].begin(), scanned[e].end()), scanned[e].end());
    ASSERT_EQ(loops.loops_crossing_edge(e), scanned[e]) << "edge " << e;
  }

  for (std::size_t i = 0; i < vertices.size(); ++i)
    EXPECT_EQ(dense(PP::loop_holonomy_gradient(c, loops, n_basis + static_cast<int>(i))), vertex_row(c, vertices[i]))
      << "vertex loop " << vertices[i];

  std::vector<int> which(n_basis);
  for (int l = 0; l < n_basis; ++l) which[l] = l;
  EXPECT_EQ(z2_homology_rank(c, loops, which), 2 * GetParam().genus);
  (void)refused;
}

INSTANTIATE_TEST_SUITE_P(Meshes, Loops_random_flips,
                         ::testing::Values(Flip_case{"meshes/pipe.off", 1, 5000}, Flip_case{"meshes/eight.off", 2, 5000},
                                           Flip_case{"meshes/helmet.off", 3, 5000}),
                         [](const ::testing::TestParamInfo<Flip_case>& info) {
                           std::string name = info.param.file.substr(7);
                           return name.substr(0, name.find('.'));
                         });

// A cw flip updated in one step gives the same loops as three ccw flips, and undoes a ccw flip.
TEST(Loops_flips, ClockwiseFlipEqualsThreeCounterClockwise)
{
  Connectivity c1 = connectivity_of(load_mesh("meshes/eight.off"));
  Connectivity c2 = c1;
  const PP::Homology_basis basis = PP::compute_homology_basis(c1);
  Dual_loop_set loops1(c1.number_of_halfedges()), loops2(c2.number_of_halfedges());
  PP::add_loops(loops1, c1, basis.loops);
  PP::add_loops(loops2, c2, basis.loops);
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> pick(0, c1.number_of_halfedges() - 1);
  auto same_loops = [&]() {
    for (int l = 0; l < loops1.number_of_loops(); ++l) {
      const std::vector<Dual_segment> s1 = loops1.segments(l), s2 = loops2.segments(l);
      if (s1.size() != s2.size()) return false;
      std::size_t shift = 0;
      while (shift < s2.size() && !(s2[shift] == s1[0])) ++shift;
      if (shift == s2.size()) return false;
      for (std::size_t k = 0; k < s1.size(); ++k)
        if (!(s2[(k + shift) % s2.size()] == s1[k])) return false;
    }
    return true;
  };
  for (int k = 0; k < 2000; ++k) {
    const int h = pick(rng);
    if (!PP::flip_cw(c1, loops1, h)) continue;
    for (int j = 0; j < 3; ++j) ASSERT_TRUE(PP::flip_ccw(c2, loops2, h));
    ASSERT_TRUE(same_loops()) << "flip " << k;
  }
  EXPECT_EQ(loops1.check_validity(c1), "");
  // undo: ccw then cw is the identity
  const std::vector<Dual_segment> before = loops1.segments(0);
  const int h = loops1.segment(loops1.first_segment(0)).halfedge_out;
  ASSERT_TRUE(PP::flip_ccw(c1, loops1, h));
  ASSERT_TRUE(PP::flip_cw(c1, loops1, h));
  EXPECT_EQ(loops1.size(0), static_cast<int>(before.size()));
  EXPECT_EQ(loops1.check_validity(c1), "");
}

// replay_flips on a recorded sequence (records with `halfedge` and `clockwise`) gives the loops of the
// flips done one by one.
TEST(Loops_flips, ReplayRecordedFlips)
{
  struct Record
  {
    int halfedge = -1;
    bool clockwise = false;
  };
  const Connectivity initial = connectivity_of(load_mesh("meshes/helmet.off"));
  const PP::Homology_basis basis = PP::compute_homology_basis(initial);
  Connectivity live = initial;
  Dual_loop_set live_loops(live.number_of_halfedges());
  PP::add_loops(live_loops, live, basis.loops);
  std::vector<Record> records;
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> pick(0, live.number_of_halfedges() - 1);
  std::bernoulli_distribution cw(0.3);
  for (int k = 0; k < 3000; ++k) {
    const Record r{pick(rng), cw(rng)};
    if (r.clockwise ? PP::flip_cw(live, live_loops, r.halfedge) : PP::flip_ccw(live, live_loops, r.halfedge))
      records.push_back(r);
  }
  Connectivity replayed = initial;
  Dual_loop_set loops(replayed.number_of_halfedges());
  PP::add_loops(loops, replayed, basis.loops);
  ASSERT_TRUE(loops.replay_flips(replayed, records));
  ASSERT_EQ(loops.check_validity(replayed), "");
  for (int l = 0; l < loops.number_of_loops(); ++l) EXPECT_EQ(loops.segments(l), live_loops.segments(l));
}

// A flip away from every loop touches no segment.
TEST(Loops_flips, FlipAwayFromLoopsChangesNothing)
{
  Connectivity c = connectivity_of(load_mesh("meshes/helmet.off"));
  const PP::Homology_basis basis = PP::compute_homology_basis(c);
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, basis.loops);
  std::vector<char> touched_face(c.number_of_faces(), 0);
  for (int l = 0; l < loops.number_of_loops(); ++l)
    for (int f : loops.faces(c, l)) touched_face[f] = 1;
  int h = 0;
  while (touched_face[c.face(h)] || touched_face[c.face(h ^ 1)]) ++h;
  std::vector<std::vector<Dual_segment>> before;
  for (int l = 0; l < loops.number_of_loops(); ++l) before.push_back(loops.segments(l));
  ASSERT_TRUE(PP::flip_ccw(c, loops, h));
  for (int l = 0; l < loops.number_of_loops(); ++l) EXPECT_EQ(loops.segments(l), before[l]);
  EXPECT_EQ(loops.check_validity(c), "");
}

// The 7-vertex (Csaszar) torus: every flip quickly creates self-adjacent faces, multi-edges, loops and
// low-valence vertices, the degenerate cases an intrinsic triangulation must survive. The loops are
// checked after every flip. (Random flips act on so small a torus like a random walk in its mapping
// class group, so the loops grow exponentially: a few hundred flips already give over a thousand
// segments.)
TEST(Loops_flips, MinimalTorusDegenerateFlips)
{
  std::vector<std::array<int, 3>> faces;
  for (int i = 0; i < 7; ++i) {
    faces.push_back({i, (i + 1) % 7, (i + 3) % 7});
    faces.push_back({i, (i + 3) % 7, (i + 2) % 7});
  }
  Connectivity c(faces, 7);
  ASSERT_EQ(c.check_validity(), "");
  ASSERT_EQ(genus_of_connected(c), 1);
  const PP::Homology_basis basis = PP::compute_homology_basis(c);
  ASSERT_EQ(basis.loops.size(), 2u);
  Dual_loop_set loops(c.number_of_halfedges());
  PP::add_loops(loops, c, basis.loops);
  for (int v = 0; v < 7; ++v) loops.add_loop(c, vertex_loop(c, v));
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, c.number_of_halfedges() - 1);
  std::bernoulli_distribution clockwise(0.5);
  int done = 0;
  for (int k = 0; k < 400; ++k) {
    const int h = pick(rng);
    if (!(clockwise(rng) ? PP::flip_cw(c, loops, h) : PP::flip_ccw(c, loops, h))) continue;
    ++done;
    ASSERT_EQ(loops.check_validity(c), "") << "flip " << k;
  }
  EXPECT_GE(done, 300);
  RecordProperty("segments", loops.number_of_segments());
  ASSERT_EQ(c.check_validity(), "");
  EXPECT_EQ(z2_homology_rank(c, loops, {0, 1}), 2);
  for (int v = 0; v < 7; ++v)
    EXPECT_EQ(dense(PP::loop_holonomy_gradient(c, loops, 2 + v)), vertex_row(c, v)) << "vertex " << v;
}

} // namespace
