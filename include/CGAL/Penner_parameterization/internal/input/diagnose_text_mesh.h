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

// CGAL's OBJ reader only answers "false" on a bad file. describe_obj_problem() runs after such a
// failure and names the first problem (non-finite coordinate, index out of range), so that the user
// gets an actionable message; it never decides whether a file is accepted.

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

// CGAL 5.5's PLY reader has undefined behaviour on some malformed headers, found by fuzzing
// (test/fuzz): a `property` line before any `element` line calls back() on an empty vector, and a
// vertex coordinate that is not float or double (or a halfedge end that is not uint) is read through
// a failed dynamic_cast. It also reserves whatever element count the header claims. This check runs *before* that reader and rejects such a
// header; it returns the problem, or an empty string for a header the reader may be given.
inline std::string describe_ply_header_problem(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::streamoff file_size = in.tellg();
  in.seekg(0, std::ios::beg);
  std::string line;
  if (!std::getline(in, line) || line.substr(0, 3) != "ply") return "the file does not start with 'ply'";
  bool element = false;
  std::string element_name;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (line.find('\0') != std::string::npos) return "header line " + std::to_string(number) + " holds a NUL byte";
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword)) continue;
    if (keyword == "end_header") return std::string();
    if (keyword == "element") {
      std::string name, count;
      long n = 0;
      if (!(words >> name >> count) || !parse_long(count, n) || n < 0)
        return "header line " + std::to_string(number) + ": 'element' needs a name and a count";
      // every element takes at least one byte, in ASCII as in binary
      if (static_cast<std::streamoff>(n) > file_size)
        return "header line " + std::to_string(number) + ": " + std::to_string(n) + " " + name +
               " elements cannot fit in a file of " + std::to_string(file_size) + " bytes";
      element = true;
      element_name = name;
    } else if (keyword == "property" && !element) {
      return "header line " + std::to_string(number) + ": a property before any element";
    } else if (keyword == "property") {
      // CGAL reads these properties with one type and dereferences a failed cast for any other
      std::string type, property;
      words >> type;
      const bool list = type == "list";
      if (list) words >> type >> type;
      words >> property;
      const bool coordinate = (element_name == "vertex" || element_name == "vertices") &&
                              (property == "x" || property == "y" || property == "z");
      const bool halfedge_end = element_name == "halfedge" && (property == "source" || property == "target");
      const bool floating = type == "float" || type == "float32" || type == "double" || type == "float64";
      const bool unsigned_int = type == "uint" || type == "uint32";
      if (coordinate && (list || !floating))
        return "header line " + std::to_string(number) + ": vertex coordinate '" + property + "' of type '" +
               (list ? "list" : type) + "' (CGAL's PLY reader takes float or double)";
      if (halfedge_end && (list || !unsigned_int))
        return "header line " + std::to_string(number) + ": halfedge property '" + property + "' of type '" +
               (list ? "list" : type) + "' (CGAL's PLY reader takes uint)";
    }
  }
  return "the header has no 'end_header' line";
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_INTERNAL_INPUT_DIAGNOSE_TEXT_MESH_H
