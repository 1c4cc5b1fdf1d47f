// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTRINSIC_DUAL_LOOP_SET_H
#define CGAL_PENNER_PARAMETERIZATION_INTRINSIC_DUAL_LOOP_SET_H

#include <CGAL/Penner_parameterization/intrinsic/internal/Halfedge_connectivity.h>

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

/// \ingroup PkgPennerParameterizationIntrinsic
/// is one step of a dual loop inside a triangle: the loop enters the face of `halfedge_in` through the
/// edge of `halfedge_in` and leaves it through the edge of `halfedge_out`. Both halfedges belong to the
/// same face and differ.
struct Dual_segment
{
  int halfedge_in = -1;
  int halfedge_out = -1;
};

inline bool operator==(const Dual_segment& a, const Dual_segment& b)
{
  return a.halfedge_in == b.halfedge_in && a.halfedge_out == b.halfedge_out;
}

/// \ingroup PkgPennerParameterizationIntrinsic
/// stores a set of closed dual loops on an intrinsic triangulation (`internal::Halfedge_connectivity`)
/// and keeps every loop homotopic to itself while the triangulation is changed by ccw flips.
///
/// A loop is a cyclic sequence of `Dual_segment`s in which consecutive segments `s`, `t` satisfy
/// `s.halfedge_out == opposite(t.halfedge_in)`. It can equivalently be given by its *entry halfedges*
/// `e_0, ..., e_{n-1}`: the halfedges through which it enters successive faces, so that segment `k` is
/// `(e_k, opposite(e_{k+1}))`. Entry halfedges are unambiguous even where two faces share several
/// edges, which face sequences are not.
///
/// Storage is one pool of segments shared by all loops, as flat index arrays: a doubly linked cyclic list
/// per loop, and per halfedge `h` a doubly linked list of the segments (of every loop) that enter through
/// `h`. The second list is an exact halfedge -> crossings index: the loops crossing edge `e` are exactly
/// the owners of the segments entering through `2e` or `2e+1`. A flip therefore touches only the
/// segments entering its quad, in O(1) each; freed segments are recycled, so a flip allocates only when
/// the pool has to grow.
///
/// `update_before_flip_ccw(c, h)` must be called with the connectivity as it is *before*
/// `c.flip_ccw(h)`: the update reads the old quad, and relies on the flip keeping the halfedge ids of
/// the flipped edge and of the four quad sides. `flip_ccw(c, loops, h)` does both in the right order;
/// `update_before_flip_cw`, `flip_cw` and `replay_flips` (for a recorded flip sequence) are the same for
/// clockwise flips and sequences, and `update_before_flip(c, h, clockwise)` fits a flip observer.
///
/// The set is a value: copy it to keep the loops of the initial connectivity, and assign the copy back
/// when the triangulation is reset to that connectivity (each Newton evaluation restarts from there).
/// `check_validity` verifies every invariant and is meant for tests and debugging.
class Dual_loop_set
{
public:
  using Index = int;
  using Connectivity = internal::Halfedge_connectivity;
  static constexpr Index null = -1;

  Dual_loop_set() = default;

  /// creates an empty set for a triangulation with `number_of_halfedges` halfedges.
  explicit Dual_loop_set(Index number_of_halfedges) { reset(number_of_halfedges); }

  /// removes all loops and resizes the per-halfedge index.
  void reset(Index number_of_halfedges)
  {
    m_first_entering.assign(static_cast<std::size_t>(number_of_halfedges), null);
    m_in.clear(); m_out.clear(); m_next.clear(); m_prev.clear(); m_loop.clear();
    m_next_entering.clear(); m_prev_entering.clear();
    m_free.clear();
    m_loop_head.clear(); m_loop_size.clear();
    m_runs.clear();
    m_runs.reserve(16);
  }

  Index number_of_halfedges() const { return static_cast<Index>(m_first_entering.size()); }
  Index number_of_loops() const { return static_cast<Index>(m_loop_head.size()); }
  /// number of segments of `loop`
  Index size(Index loop) const { return m_loop_size[loop]; }
  /// number of live segments of all loops
  Index number_of_segments() const { return static_cast<Index>(m_in.size() - m_free.size()); }

  /// adds the loop entering faces through `entry_halfedges` (see the class comment) and returns its
  /// index; the loop's first segment is the one entering through `entry_halfedges[0]`.
  /// Throws `std::invalid_argument` if the sequence is not a closed dual path of `c`: a segment that
  /// leaves its face, enters and leaves through the same halfedge, or a halfedge out of range.
  Index add_loop(const Connectivity& c, const std::vector<Index>& entry_halfedges)
  {
    const std::size_t n = entry_halfedges.size();
    std::vector<Dual_segment> segments(n);
    for (std::size_t k = 0; k < n; ++k) {
      segments[k].halfedge_in = entry_halfedges[k];
      segments[k].halfedge_out = Connectivity::opposite(entry_halfedges[(k + 1) % n]);
    }
    return add_loop(c, segments);
  }

  /// adds the loop with the given cyclic segment sequence and returns its index. Throws
  /// `std::invalid_argument` if the sequence is empty or not a closed dual path of `c`.
  Index add_loop(const Connectivity& c, const std::vector<Dual_segment>& segments)
  {
    if (c.number_of_halfedges() != number_of_halfedges())
      throw std::invalid_argument("Dual_loop_set: connectivity size differs from the set's");
    const std::size_t n = segments.size();
    if (n == 0) throw std::invalid_argument("Dual_loop_set: empty loop");
    for (std::size_t k = 0; k < n; ++k) {
      const std::string problem = check_segment(c, segments[k], segments[(k + 1) % n]);
      if (!problem.empty())
        throw std::invalid_argument("Dual_loop_set: segment " + std::to_string(k) + " " + problem);
    }
    const Index loop = number_of_loops();
    m_loop_head.push_back(null);
    m_loop_size.push_back(0);
    Index previous = null;
    for (std::size_t k = 0; k < n; ++k) {
      const Index s = allocate_segment(loop, segments[k].halfedge_in, segments[k].halfedge_out);
      if (previous == null) {
        m_loop_head[loop] = s;
        m_next[s] = s; m_prev[s] = s;
      } else {
        link_after(previous, s);
      }
      previous = s;
    }
    m_loop_size[loop] = static_cast<Index>(n);
    return loop;
  }

  /// a segment of `loop`; the cyclic order starts there
  Index first_segment(Index loop) const { return m_loop_head[loop]; }
  Index next_segment(Index s) const { return m_next[s]; }
  Index previous_segment(Index s) const { return m_prev[s]; }
  Index loop_of_segment(Index s) const { return m_loop[s]; }
  Dual_segment segment(Index s) const { return Dual_segment{m_in[s], m_out[s]}; }

  /// calls `f(Dual_segment)` for the segments of `loop` in cyclic order
  template <typename Function>
  void for_each_segment(Index loop, Function f) const
  {
    const Index head = m_loop_head[loop];
    Index s = head;
    do {
      f(Dual_segment{m_in[s], m_out[s]});
      s = m_next[s];
    } while (s != head);
  }

  /// the segments of `loop` in cyclic order
  std::vector<Dual_segment> segments(Index loop) const
  {
    std::vector<Dual_segment> result;
    result.reserve(static_cast<std::size_t>(m_loop_size[loop]));
    for_each_segment(loop, [&](const Dual_segment& s) { result.push_back(s); });
    return result;
  }

  /// the entry halfedges of `loop` in cyclic order
  std::vector<Index> entry_halfedges(Index loop) const
  {
    std::vector<Index> result;
    result.reserve(static_cast<std::size_t>(m_loop_size[loop]));
    for_each_segment(loop, [&](const Dual_segment& s) { result.push_back(s.halfedge_in); });
    return result;
  }

  /// the faces visited by `loop` in cyclic order
  std::vector<Index> faces(const Connectivity& c, Index loop) const
  {
    std::vector<Index> result;
    result.reserve(static_cast<std::size_t>(m_loop_size[loop]));
    for_each_segment(loop, [&](const Dual_segment& s) { result.push_back(c.face(s.halfedge_in)); });
    return result;
  }

  /// number of times a loop enters `face(h)` through `h` (over all loops)
  Index number_of_segments_entering(Index h) const
  {
    Index count = 0;
    for (Index s = m_first_entering[h]; s != null; s = m_next_entering[s]) ++count;
    return count;
  }

  /// calls `f(segment index)` for every segment (of every loop) entering through `h`
  template <typename Function>
  void for_each_segment_entering(Index h, Function f) const
  {
    for (Index s = m_first_entering[h]; s != null;) {
      const Index next = m_next_entering[s];
      f(s);
      s = next;
    }
  }

  /// the indices of the loops crossing edge `e`, sorted and without repetition
  std::vector<Index> loops_crossing_edge(Index e) const
  {
    std::vector<Index> result;
    for (int side = 0; side < 2; ++side)
      for_each_segment_entering(Connectivity::halfedge(e, side), [&](Index s) { result.push_back(m_loop[s]); });
    std::sort(result.begin(), result.end());
    result.erase(std::unique(result.begin(), result.end()), result.end());
    return result;
  }

  /// updates every loop crossing the quad of `edge(h)` so that it stays homotopic through the flip
  /// `c.flip_ccw(h)`; must be called *before* that flip, on the old connectivity. Does nothing when
  /// both sides of the edge are the same face (`flip_ccw` refuses such flips).
  ///
  /// With the old faces `(h, a, b)` and `(o, cc, d)` the new ones are `(h, b, cc)` and `(o, d, a)`; the
  /// four sides keep their ids. A loop crosses the quad in *runs* that enter through one side and leave
  /// through another, with one segment (same old triangle) or two (across the old diagonal). A run is
  /// determined up to homotopy in the disk of the quad by its entry and exit sides, so it becomes one
  /// segment if both sides lie in the same new triangle and two segments across the new diagonal
  /// otherwise. This covers the split, flip and combine cases of the reference in one rule.
  /// Throws `std::logic_error` if a loop inside the quad is not a valid dual path.
  void update_before_flip_ccw(const Connectivity& c, Index h) { update_before_flip(c, h, false); }

  /// the same for the clockwise flip `c.flip_cw(h)` (the inverse of the ccw flip, equal to three ccw
  /// flips), in one step: the new faces are then `(h, d, a)` and `(o, b, cc)`.
  void update_before_flip_cw(const Connectivity& c, Index h) { update_before_flip(c, h, true); }

  /// `update_before_flip_cw(c, h)` if `clockwise`, else `update_before_flip_ccw(c, h)`: the shape of a
  /// flip observer, e.g. `Penner_triangulation::set_flip_observer`, which calls it on the unflipped
  /// connectivity before every atomic flip.
  void update_before_flip(const Connectivity& c, Index h, bool clockwise)
  {
    const Index o = Connectivity::opposite(h);
    if (c.face(h) == c.face(o)) return;
    const Index a = c.next(h), b = c.next(a), cc = c.next(o), d = c.next(cc);

    m_runs.clear();
    const Index sides[4] = {a, b, cc, d};
    for (int k = 0; k < 4; ++k) {
      const Index x = sides[k];
      const Index old_diagonal = (k < 2) ? h : o;  // the diagonal halfedge in the old face of x
      const Index y0 = (k == 0) ? b : (k == 1) ? a : (k == 2) ? d : cc;  // the other side of that face
      for (Index s = m_first_entering[x]; s != null; s = m_next_entering[s]) {
        Run run{s, null, x, m_out[s]};
        if (run.exit == old_diagonal) {
          run.second = m_next[s];
          const Index y = m_out[run.second];
          const bool other_face_side = (k < 2) ? (y == cc || y == d) : (y == a || y == b);
          if (m_in[run.second] != Connectivity::opposite(old_diagonal) || !other_face_side)
            throw std::logic_error("Dual_loop_set: invalid dual loop across flipped edge " +
                                   std::to_string(Connectivity::edge(h)));
          run.exit = y;
        } else if (run.exit != y0) {
          throw std::logic_error("Dual_loop_set: invalid dual loop in a face of flipped edge " +
                                 std::to_string(Connectivity::edge(h)));
        }
        m_runs.push_back(run);
      }
    }

    for (const Run& run : m_runs) {
      // The sides in the new face of h: ccw (h, b, cc), cw (h, d, a); the others are in the face of o.
      const Index first0 = clockwise ? d : b, first1 = clockwise ? a : cc;
      const bool entry_in_first = (run.entry == first0 || run.entry == first1);
      const bool exit_in_first = (run.exit == first0 || run.exit == first1);
      if (entry_in_first == exit_in_first) {
        m_out[run.first] = run.exit;
        if (run.second != null) erase_segment(run.second);
      } else {
        const Index new_diagonal = entry_in_first ? h : o;
        m_out[run.first] = new_diagonal;
        const Index entering = Connectivity::opposite(new_diagonal);
        Index t = run.second;
        if (t == null) {
          t = allocate_segment(m_loop[run.first], entering, run.exit);
          link_after(run.first, t);
          ++m_loop_size[m_loop[t]];
        } else {
          if (m_in[t] != entering) {
            unlink_entering(t);
            m_in[t] = entering;
            link_entering(t);
          }
          m_out[t] = run.exit;
        }
      }
    }
  }

  /// updates the loops along a recorded flip sequence, replaying it on `c` (which must be the
  /// connectivity the sequence started from): each record `r` has members `r.halfedge` and
  /// `r.clockwise`, as the flip records of the Penner triangulation do. Returns false at the first flip
  /// `c` refuses, leaving the loops consistent with `c`.
  template <typename FlipRecordRange>
  bool replay_flips(Connectivity& c, const FlipRecordRange& flips)
  {
    for (const auto& record : flips) {
      const Index h = static_cast<Index>(record.halfedge);
      if (c.face(h) == c.face(Connectivity::opposite(h))) return false;
      if (record.clockwise) {
        update_before_flip_cw(c, h);
        c.flip_cw(h);
      } else {
        update_before_flip_ccw(c, h);
        c.flip_ccw(h);
      }
    }
    return true;
  }

  /// checks every loop against `c` and the internal indices; returns an empty string when valid,
  /// otherwise the first problem found.
  std::string check_validity(const Connectivity& c) const
  {
    if (c.number_of_halfedges() != number_of_halfedges()) return "connectivity size differs";
    const Index total = static_cast<Index>(m_in.size());
    Index live = 0;
    for (Index loop = 0; loop < number_of_loops(); ++loop) {
      const Index head = m_loop_head[loop];
      if (head < 0 || head >= total || m_loop[head] != loop) return "bad head of loop " + std::to_string(loop);
      Index s = head, count = 0;
      do {
        if (m_loop[s] != loop) return "segment " + std::to_string(s) + " not in loop " + std::to_string(loop);
        if (m_prev[m_next[s]] != s) return "broken links at segment " + std::to_string(s);
        const std::string problem = check_segment(c, segment(s), segment(m_next[s]));
        if (!problem.empty()) return "loop " + std::to_string(loop) + ": segment " + problem;
        s = m_next[s];
        if (++count > total) return "loop " + std::to_string(loop) + " does not close";
      } while (s != head);
      if (count != m_loop_size[loop]) return "wrong size of loop " + std::to_string(loop);
      live += count;
    }
    if (live != number_of_segments()) return "segments outside every loop";
    Index indexed = 0;
    for (Index h = 0; h < number_of_halfedges(); ++h) {
      Index previous = null;
      for (Index s = m_first_entering[h]; s != null; s = m_next_entering[s]) {
        if (m_in[s] != h || m_loop[s] == null) return "crossing index wrong at halfedge " + std::to_string(h);
        if (m_prev_entering[s] != previous) return "crossing list broken at halfedge " + std::to_string(h);
        previous = s;
        if (++indexed > live) return "crossing lists do not end";
      }
    }
    if (indexed != live) return "crossing index misses segments";
    return std::string();
  }

private:
  struct Run
  {
    Index first = null;   // segment entering the quad
    Index second = null;  // segment after crossing the old diagonal, or null
    Index entry = null;   // side through which the run enters
    Index exit = null;    // side through which the run leaves
  };

  static std::string check_segment(const Connectivity& c, const Dual_segment& s, const Dual_segment& next)
  {
    const Index nh = c.number_of_halfedges();
    if (s.halfedge_in < 0 || s.halfedge_in >= nh || s.halfedge_out < 0 || s.halfedge_out >= nh)
      return "has a halfedge out of range";
    if (s.halfedge_in == s.halfedge_out) return "enters and leaves through the same halfedge";
    if (c.face(s.halfedge_in) != c.face(s.halfedge_out)) return "leaves its face";
    if (s.halfedge_out != Connectivity::opposite(next.halfedge_in)) return "is not followed by its neighbour";
    return std::string();
  }

  Index allocate_segment(Index loop, Index in, Index out)
  {
    Index s;
    if (!m_free.empty()) {
      s = m_free.back();
      m_free.pop_back();
    } else {
      s = static_cast<Index>(m_in.size());
      m_in.push_back(null); m_out.push_back(null); m_next.push_back(null); m_prev.push_back(null);
      m_loop.push_back(null); m_next_entering.push_back(null); m_prev_entering.push_back(null);
    }
    m_in[s] = in; m_out[s] = out; m_loop[s] = loop;
    m_next[s] = s; m_prev[s] = s;
    link_entering(s);
    return s;
  }

  // inserts `t` after `s` in the cyclic list of `s`
  void link_after(Index s, Index t)
  {
    const Index n = m_next[s];
    m_next[s] = t; m_prev[t] = s;
    m_next[t] = n; m_prev[n] = t;
  }

  void link_entering(Index s)
  {
    const Index h = m_in[s];
    const Index first = m_first_entering[h];
    m_prev_entering[s] = null;
    m_next_entering[s] = first;
    if (first != null) m_prev_entering[first] = s;
    m_first_entering[h] = s;
  }

  void unlink_entering(Index s)
  {
    const Index p = m_prev_entering[s], n = m_next_entering[s];
    if (p != null) m_next_entering[p] = n; else m_first_entering[m_in[s]] = n;
    if (n != null) m_prev_entering[n] = p;
    m_prev_entering[s] = null; m_next_entering[s] = null;
  }

  // removes `s` from its loop, which keeps at least one other segment
  void erase_segment(Index s)
  {
    const Index loop = m_loop[s];
    const Index p = m_prev[s], n = m_next[s];
    m_next[p] = n; m_prev[n] = p;
    if (m_loop_head[loop] == s) m_loop_head[loop] = n;
    --m_loop_size[loop];
    unlink_entering(s);
    m_loop[s] = null;
    m_free.push_back(s);
  }

  // per segment
  std::vector<Index> m_in, m_out, m_next, m_prev, m_loop, m_next_entering, m_prev_entering;
  // per halfedge: first segment entering through it
  std::vector<Index> m_first_entering;
  // recycled segment slots
  std::vector<Index> m_free;
  // per loop
  std::vector<Index> m_loop_head, m_loop_size;
  // scratch buffer of the flip update, kept to avoid allocating per flip
  std::vector<Run> m_runs;
};

/// \ingroup PkgPennerParameterizationIntrinsic
/// flips `edge(h)` counter-clockwise in `c` and updates `loops` so that they stay homotopic, in the
/// required order (loops first, on the old connectivity). Returns false, changing nothing, if the
/// connectivity refuses the flip.
inline bool flip_ccw(internal::Halfedge_connectivity& c, Dual_loop_set& loops, int h)
{
  if (c.face(h) == c.face(internal::Halfedge_connectivity::opposite(h))) return false;
  loops.update_before_flip_ccw(c, h);
  return c.flip_ccw(h);
}

/// \ingroup PkgPennerParameterizationIntrinsic
/// flips `edge(h)` clockwise in `c` (the inverse of `flip_ccw`) and updates `loops` in one step.
/// Returns false, changing nothing, if the connectivity refuses the flip.
inline bool flip_cw(internal::Halfedge_connectivity& c, Dual_loop_set& loops, int h)
{
  if (c.face(h) == c.face(internal::Halfedge_connectivity::opposite(h))) return false;
  loops.update_before_flip_cw(c, h);
  return c.flip_cw(h);
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTRINSIC_DUAL_LOOP_SET_H
