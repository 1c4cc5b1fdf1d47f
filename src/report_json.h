// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_SRC_REPORT_JSON_H
#define CGAL_PENNER_PARAMETERIZATION_SRC_REPORT_JSON_H

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

namespace penner_tool {

/// the tool's report: nlohmann-json's ordered_json keeps the members in the order they were set
using Json = nlohmann::ordered_json;

/// writes `j` as the report's layout: one member a line in objects, two spaces per level, arrays on
/// one line, reals with 17 significant digits and the non-finite ones as null (JSON has no inf or
/// nan). nlohmann's dump() puts every array element on its own line, which makes the per-component
/// lists and histograms of a report hard to read.
inline void write_json(std::ostream& out, const Json& j, int indent = 0)
{
  switch (j.type()) {
  case Json::value_t::object: {
    if (j.empty()) {
      out << "{}";
      return;
    }
    out << "{\n";
    std::size_t k = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++k) {
      out << std::string(static_cast<std::size_t>(indent + 2), ' ') << Json(it.key()).dump() << ": ";
      write_json(out, it.value(), indent + 2);
      out << (k + 1 < j.size() ? ",\n" : "\n");
    }
    out << std::string(static_cast<std::size_t>(indent), ' ') << "}";
    return;
  }
  case Json::value_t::array: {
    out << "[";
    for (std::size_t i = 0; i < j.size(); ++i) {
      out << (i ? ", " : "");
      write_json(out, j[i], indent + 2);
    }
    out << "]";
    return;
  }
  case Json::value_t::number_float: {
    const double x = j.get<double>();
    if (!std::isfinite(x)) {
      out << "null";
      return;
    }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", x);
    out << buffer;
    return;
  }
  default:
    out << j.dump(); // null, booleans, integers and strings (escaped) as nlohmann writes them
  }
}

} // namespace penner_tool

#endif // CGAL_PENNER_PARAMETERIZATION_SRC_REPORT_JSON_H
