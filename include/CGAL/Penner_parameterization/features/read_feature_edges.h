// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_FEATURES_READ_FEATURE_EDGES_H
#define CGAL_PENNER_PARAMETERIZATION_FEATURES_READ_FEATURE_EDGES_H

#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/input/Input_error.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <charconv>
#include <cstddef>
#include <fstream>
#include <istream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {

namespace internal {

inline bool parse_vertex_index(const std::string& token, long long& value)
{
  const char* first = token.data();
  const char* last = first + token.size();
  const std::from_chars_result result = std::from_chars(first, last, value);
  return result.ec == std::errc() && result.ptr == last;
}

} // namespace internal

/// \ingroup PkgPennerParameterizationFeatures
/// reads a feature-edge list and returns its edges, in file order, duplicates removed.
/// One edge per line, as two 0-based vertex indices of `mesh` separated by blanks; blank lines and
/// everything from a `#` to the end of its line are ignored. `source_name` only prefixes error messages.
/// \throws Input_error, naming the line number and content, on the first line that is not two
///         integers, has an index out of range, names two vertices that no edge joins, or names a
///         boundary edge (features are interior by definition: boundary edges are already cut).
/// \pre `mesh` has no garbage, so that vertex indices are the file's indices.
template <typename P>
std::vector<SM_Edge_index> parse_feature_edges(std::istream& in, const CGAL::Surface_mesh<P>& mesh,
                                               const std::string& source_name = "feature file")
{
  CGAL_precondition(!mesh.has_garbage());
  const long long nv = static_cast<long long>(mesh.number_of_vertices());
  std::vector<SM_Edge_index> result;
  std::vector<bool> seen(mesh.number_of_edges(), false);
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto fail = [&](const std::string& reason) {
      throw Input_error(source_name + " line " + std::to_string(line_number) + " '" + line + "': " + reason);
    };
    std::istringstream tokens(line.substr(0, line.find('#')));
    std::vector<std::string> words;
    for (std::string word; tokens >> word;) words.push_back(word);
    if (words.empty()) continue;
    long long index[2] = {0, 0};
    if (words.size() != 2 || !internal::parse_vertex_index(words[0], index[0]) ||
        !internal::parse_vertex_index(words[1], index[1]))
      fail("expected two integer vertex indices");
    for (long long i : index)
      if (i < 0 || i >= nv)
        fail("vertex index " + std::to_string(i) + " out of range [0, " + std::to_string(nv) + ")");
    const SM_Vertex_index u(static_cast<SM_Vertex_index::size_type>(index[0]));
    const SM_Vertex_index v(static_cast<SM_Vertex_index::size_type>(index[1]));
    const auto found = halfedge(u, v, mesh);
    if (u == v || !found.second) fail("vertices are not joined by an edge");
    const SM_Edge_index e = mesh.edge(found.first);
    if (mesh.is_border(e)) fail("boundary edges cannot be features");
    if (!seen[e]) {
      seen[e] = true;
      result.push_back(e);
    }
  }
  if (in.bad()) throw Input_error(source_name + ": read error after line " + std::to_string(line_number));
  return result;
}

/// \ingroup PkgPennerParameterizationFeatures
/// reads the feature-edge file `filename` (format of `parse_feature_edges()`) and makes its edges, and
/// only them, the features of `mesh` in `get(CGAL::edge_is_feature, mesh)`. The edges are taken as
/// given: no clean-up. The map is left untouched when the file is rejected.
/// \returns the number of distinct feature edges.
/// \throws Input_error if the file cannot be opened or a line is bad.
template <typename P>
std::size_t read_feature_edges(const std::string& filename, CGAL::Surface_mesh<P>& mesh)
{
  std::ifstream in(filename);
  if (!in) throw Input_error("cannot open feature file '" + filename + "'");
  const std::vector<SM_Edge_index> features = parse_feature_edges(in, mesh, "feature file '" + filename + "'");
  auto is_feature = edge_is_feature_map(mesh);
  for (SM_Edge_index e : mesh.edges()) put(is_feature, e, false);
  for (SM_Edge_index e : features) put(is_feature, e, true);
  return features.size();
}

} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_FEATURES_READ_FEATURE_EDGES_H
