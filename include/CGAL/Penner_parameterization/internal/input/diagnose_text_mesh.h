// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_INTERNAL_INPUT_DIAGNOSE_TEXT_MESH_H
#define CGAL_PENNER_PARAMETERIZATION_INTERNAL_INPUT_DIAGNOSE_TEXT_MESH_H

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

// CGAL's OFF and OBJ readers only answer "false" on a bad file. These scanners run after such a
// failure and name the first problem (non-finite coordinate, index out of range, truncation), so
// that the user gets an actionable message. They never decide whether a file is accepted.

inline bool parse_finite_double(const std::string& token, double& value)
{
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  return end != begin && *end == '\0' && errno != ERANGE && std::isfinite(value);
}

inline bool parse_long(const std::string& token, long& value)
{
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtol(begin, &end, 10);
  return end != begin && errno != ERANGE && (*end == '\0' || *end == '/');
}

inline std::string describe_off_problem(const std::string& path)
{
  std::ifstream in(path);
  std::vector<std::string> tokens;
  std::vector<std::size_t> token_lines;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string word;
    while (words >> word) {
      tokens.push_back(word);
      token_lines.push_back(line_number);
    }
  }
  if (tokens.empty()) return "the file holds no data";
  std::size_t pos = 0;
  const std::string& header = tokens[pos];
  if (header.size() < 3 || header.compare(header.size() - 3, 3, "OFF") != 0)
    return "missing OFF header";
  ++pos;
  // nOFF inserts a dimension token; the other variants (COFF, NOFF, STOFF, ...) only append
  // per-vertex data on the vertex's own line, which the scan below skips.
  if (header.find('n') != std::string::npos) return "malformed " + header + " file";
  long nv = 0, nf = 0, ne = 0;
  if (pos + 3 > tokens.size() || !parse_long(tokens[pos], nv) || !parse_long(tokens[pos + 1], nf) ||
      !parse_long(tokens[pos + 2], ne) || nv < 0 || nf < 0)
    return "malformed OFF header counts";
  pos += 3;
  for (long v = 0; v < nv; ++v) {
    if (pos + 3 > tokens.size())
      return "truncated file: " + std::to_string(nv) + " vertices declared, only " + std::to_string(v) + " found";
    for (int k = 0; k < 3; ++k) {
      double x;
      if (!parse_finite_double(tokens[pos + k], x))
        return "vertex " + std::to_string(v) + " (line " + std::to_string(token_lines[pos + k]) +
               ") has a non-finite or unreadable coordinate '" + tokens[pos + k] + "'";
    }
    // Coordinates of one vertex are on one line; skip any extra per-vertex data (colors, normals).
    const std::size_t vertex_line = token_lines[pos];
    while (pos < tokens.size() && token_lines[pos] == vertex_line) ++pos;
  }
  for (long f = 0; f < nf; ++f) {
    long size = 0;
    if (pos >= tokens.size())
      return "truncated file: " + std::to_string(nf) + " faces declared, only " + std::to_string(f) + " found";
    if (!parse_long(tokens[pos], size) || size < 1)
      return "face " + std::to_string(f) + " (line " + std::to_string(token_lines[pos]) + ") has a bad vertex count";
    const std::size_t face_line = token_lines[pos];
    ++pos;
    for (long k = 0; k < size; ++k) {
      long index = 0;
      if (pos >= tokens.size()) return "truncated file: face " + std::to_string(f) + " is incomplete";
      if (!parse_long(tokens[pos], index))
        return "face " + std::to_string(f) + " (line " + std::to_string(face_line) + ") has an unreadable vertex index";
      if (index < 0 || index >= nv)
        return "face " + std::to_string(f) + " (line " + std::to_string(face_line) + ") uses vertex index " +
               std::to_string(index) + " out of range [0, " + std::to_string(nv) + ")";
      ++pos;
    }
    while (pos < tokens.size() && token_lines[pos] == face_line) ++pos;
  }
  return "malformed OFF file";
}

inline std::string describe_obj_problem(const std::string& path)
{
  std::ifstream in(path);
  std::string line;
  std::size_t line_number = 0;
  long vertices = 0;
  struct Face_reference { std::size_t line; long index; };
  std::vector<Face_reference> references;
  while (std::getline(in, line)) {
    ++line_number;
    std::istringstream words(line);
    std::string tag;
    if (!(words >> tag)) continue;
    if (tag == "v") {
      for (int k = 0; k < 3; ++k) {
        std::string token;
        double x;
        if (!(words >> token) || !parse_finite_double(token, x))
          return "vertex " + std::to_string(vertices) + " (line " + std::to_string(line_number) +
                 ") has a non-finite, missing or unreadable coordinate" + (token.empty() ? "" : " '" + token + "'");
      }
      ++vertices;
    } else if (tag == "f") {
      std::string token;
      while (words >> token) {
        long index = 0;
        if (!parse_long(token, index) || index == 0)
          return "face on line " + std::to_string(line_number) + " has an unreadable vertex index '" + token + "'";
        // Negative OBJ indices are relative to the vertices read so far.
        references.push_back({line_number, index < 0 ? vertices + index : index - 1});
      }
    }
  }
  for (const Face_reference& r : references)
    if (r.index < 0 || r.index >= vertices)
      return "face on line " + std::to_string(r.line) + " uses vertex " + std::to_string(r.index + 1) +
             " out of range [1, " + std::to_string(vertices) + "]";
  return "malformed OBJ file";
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTERNAL_INPUT_DIAGNOSE_TEXT_MESH_H
