// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTERNAL_INPUT_WELD_CLOSE_POINTS_H
#define CGAL_PENNER_PARAMETERIZATION_INTERNAL_INPUT_WELD_CLOSE_POINTS_H

#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <boost/iterator/counting_iterator.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

struct Weld_report
{
  std::size_t welded_points = 0; ///< points moved onto an earlier point within the tolerance
  double distance = 0.;          ///< the absolute tolerance used (relative tolerance times the diagonal)
};

/// Moves every point of the soup that lies within `relative_tolerance` times the diagonal of the
/// bounding box of the used points onto the first earlier point of that neighbourhood (in index
/// order), so that CGAL's `repair_polygon_soup()`, which merges equal points only, merges them after
/// (manual, section PennerToolOptions, `--repair`). A soup whose faces each carry their own corners, written by an
/// exporter that transformed each face on its own, has such near-equal copies. Deterministic: the
/// result depends on the points and their order only. Range queries on CGAL's kd-tree.
template <class Point>
Weld_report weld_close_points(std::vector<Point>& points, const std::vector<std::vector<std::size_t>>& polygons,
                              double relative_tolerance)
{
  Weld_report report;
  if (!(relative_tolerance > 0.) || points.empty()) return report;
  using K = CGAL::Simple_cartesian<double>;
  using Base_traits = CGAL::Search_traits_3<K>;
  using Point_map = CGAL::Pointer_property_map<K::Point_3>::type;
  using Traits = CGAL::Search_traits_adapter<std::size_t, Point_map, Base_traits>;
  using Tree = CGAL::Kd_tree<Traits>;
  using Ball = CGAL::Fuzzy_sphere<Traits>;

  std::vector<char> used(points.size(), 0);
  for (const auto& polygon : polygons)
    for (std::size_t v : polygon) used[v] = 1;
  std::vector<K::Point_3> at;
  std::vector<std::size_t> index; // used points only: an isolated outlier neither widens the box nor welds
  at.reserve(points.size());
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (std::size_t v = 0; v < points.size(); ++v) {
    if (!used[v]) continue;
    const double x[3] = {CGAL::to_double(points[v].x()), CGAL::to_double(points[v].y()), CGAL::to_double(points[v].z())};
    for (int k = 0; k < 3; ++k) lo[k] = (std::min)(lo[k], x[k]), hi[k] = (std::max)(hi[k], x[k]);
    at.emplace_back(x[0], x[1], x[2]);
    index.push_back(v);
  }
  if (at.empty()) return report;
  report.distance = relative_tolerance * std::sqrt(CGAL::square(hi[0] - lo[0]) + CGAL::square(hi[1] - lo[1]) + CGAL::square(hi[2] - lo[2]));
  if (!(report.distance > 0.)) return report;

  const Point_map point_map = CGAL::make_property_map(at);
  Tree tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(at.size()), typename Tree::Splitter(),
            Traits(point_map));
  tree.build();
  constexpr std::size_t none = std::size_t(-1);
  std::vector<std::size_t> representative(at.size(), none);
  std::vector<std::size_t> near;
  for (std::size_t i = 0; i < at.size(); ++i) {
    if (representative[i] != none) continue;
    representative[i] = i;
    near.clear();
    tree.search(std::back_inserter(near), Ball(at[i], report.distance, 0., tree.traits()));
    for (std::size_t j : near) {
      if (representative[j] != none) continue;
      representative[j] = i;
      if (!(points[index[j]] == points[index[i]])) ++report.welded_points; // exact copies are repair_polygon_soup()'s
      points[index[j]] = points[index[i]];
    }
  }
  return report;
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTERNAL_INPUT_WELD_CLOSE_POINTS_H
