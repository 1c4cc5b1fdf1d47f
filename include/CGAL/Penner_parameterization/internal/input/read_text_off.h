// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTERNAL_INPUT_READ_TEXT_OFF_H
#define CGAL_PENNER_PARAMETERIZATION_INTERNAL_INPUT_READ_TEXT_OFF_H

#include <CGAL/Penner_parameterization/internal/input/diagnose_text_mesh.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

// CGAL 5.5's OFF scanner converts face sizes and vertex indices read as doubles to std::size_t,
// which is undefined behaviour for negative or huge values (found by fuzzing, test/fuzz), and it only
// answers "false" on a bad file. Text OFF is therefore read here, line by line as CGAL's scanner
// reads it: the header keyword, the counts, one vertex per line (extra per-vertex data such as
// colours, normals or texture coordinates ignored), one face per line (its size, its indices, then an
// optional colour). A bad file gets a message naming the first problem and its line. Binary OFF and
// the nOFF and 4OFF variants, which carry other layouts, are left to CGAL's reader.
enum class Text_off_result { read, failed, not_text_off };

// One line's whitespace-separated tokens, comments (from '#') removed.
inline void split_off_line(const char* begin, const char* end, std::vector<std::string>& tokens)
{
  tokens.clear();
  const char* p = begin;
  while (p < end && *p != '#') {
    while (p < end && *p != '#' && std::isspace(static_cast<unsigned char>(*p))) ++p;
    const char* start = p;
    while (p < end && *p != '#' && !std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (p > start) tokens.emplace_back(start, p);
  }
}

// A count or an index: a whole number in [0, limit], written as an integer or as an integral
// decimal (CGAL's scanner reads these as doubles, so "3.0" is accepted as it is there).
inline bool parse_off_integer(const std::string& token, double limit, std::size_t& value)
{
  double x = 0;
  if (!parse_finite_double(token, x) || x < 0 || x > limit || x != std::floor(x)) return false;
  value = static_cast<std::size_t>(x);
  return true;
}

template <class Point>
Text_off_result read_text_off(const std::string& path, std::vector<Point>& points,
                              std::vector<std::vector<std::size_t>>& polygons, std::string& problem)
{
  points.clear();
  polygons.clear();
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto fail = [&problem](const std::string& message) {
    problem = message;
    return Text_off_result::failed;
  };

  // the data lines (with their numbers), comments and blank lines skipped
  std::size_t cursor = 0, line_number = 0;
  std::vector<std::string> tokens;
  auto next_line = [&]() {
    while (cursor < text.size()) {
      std::size_t stop = text.find('\n', cursor);
      if (stop == std::string::npos) stop = text.size();
      split_off_line(text.data() + cursor, text.data() + stop, tokens);
      cursor = stop + 1;
      ++line_number;
      if (!tokens.empty()) return true;
    }
    tokens.clear();
    return false;
  };
  auto at_line = [&line_number]() { return " (line " + std::to_string(line_number) + ")"; };

  if (!next_line()) return fail("the file holds no data");
  const std::string header = tokens.front();
  if (header.size() < 3 || header.compare(header.size() - 3, 3, "OFF") != 0) return fail("missing OFF header");
  if (header.find('n') != std::string::npos || header.find('4') != std::string::npos ||
      (tokens.size() > 1 && tokens[1] == "BINARY"))
    return Text_off_result::not_text_off;
  tokens.erase(tokens.begin());
  if (tokens.empty() && !next_line()) return fail("the OFF header has no counts");

  // every vertex and every face takes at least one line, which bounds the counts read
  const double most = static_cast<double>(text.size());
  std::size_t vertices = 0, faces = 0, unused = 0;
  if (tokens.size() < 2 || !parse_off_integer(tokens[0], most, vertices) || !parse_off_integer(tokens[1], most, faces) ||
      (tokens.size() > 2 && !parse_off_integer(tokens[2], 1e18, unused)))
    return fail("malformed OFF header counts" + at_line() + ": expected 'vertices faces edges', " +
                "each a number no larger than the file");

  points.reserve(vertices);
  for (std::size_t v = 0; v < vertices; ++v) {
    if (!next_line())
      return fail("truncated file: " + std::to_string(vertices) + " vertices declared, only " + std::to_string(v) +
                  " found");
    double x[3];
    if (tokens.size() < 3) return fail("vertex " + std::to_string(v) + at_line() + " has fewer than 3 coordinates");
    for (int k = 0; k < 3; ++k)
      if (!parse_finite_double(tokens[k], x[k]))
        return fail("vertex " + std::to_string(v) + at_line() + " has a non-finite or unreadable coordinate '" +
                    tokens[k] + "'");
    points.emplace_back(x[0], x[1], x[2]);
  }

  polygons.reserve(faces);
  for (std::size_t f = 0; f < faces; ++f) {
    if (!next_line())
      return fail("truncated file: " + std::to_string(faces) + " faces declared, only " + std::to_string(f) + " found");
    std::size_t size = 0;
    if (!parse_off_integer(tokens[0], most, size) || size < 1)
      return fail("face " + std::to_string(f) + at_line() + " has a bad vertex count '" + tokens[0] + "'");
    if (tokens.size() < size + 1)
      return fail("face " + std::to_string(f) + at_line() + " lists " + std::to_string(tokens.size() - 1) +
                  " vertex indices, " + std::to_string(size) + " declared");
    std::vector<std::size_t> polygon(size);
    for (std::size_t k = 0; k < size; ++k) {
      const std::string& token = tokens[k + 1];
      double index = 0;
      if (!parse_finite_double(token, index) || index != std::floor(index))
        return fail("face " + std::to_string(f) + at_line() + " has an unreadable vertex index '" + token + "'");
      if (index < 0 || index >= static_cast<double>(vertices))
        return fail("face " + std::to_string(f) + at_line() + " uses vertex index " + token + " out of range [0, " +
                    std::to_string(vertices) + ")");
      polygon[k] = static_cast<std::size_t>(index);
    }
    // any further tokens are the face's colour, which the parameterization does not use
    polygons.push_back(std::move(polygon));
  }
  return Text_off_result::read;
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTERNAL_INPUT_READ_TEXT_OFF_H
