// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A minimal JSON value for the tool's report: objects keep insertion order so reports diff well.

#ifndef CGAL_PENNER_PARAMETERIZATION_SRC_JSON_H
#define CGAL_PENNER_PARAMETERIZATION_SRC_JSON_H

#include <cmath>
#include <cstdio>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace penner_tool {

class Json
{
public:
  enum class Kind { null, boolean, integer, real, string, array, object };

  Json() = default;
  Json(bool b) : m_kind(Kind::boolean), m_bool(b) {}
  Json(int i) : m_kind(Kind::integer), m_int(i) {}
  Json(long i) : m_kind(Kind::integer), m_int(i) {}
  Json(long long i) : m_kind(Kind::integer), m_int(i) {}
  Json(unsigned long i) : m_kind(Kind::integer), m_int(static_cast<long long>(i)) {}
  Json(unsigned long long i) : m_kind(Kind::integer), m_int(static_cast<long long>(i)) {}
  Json(double d) : m_kind(Kind::real), m_real(d) {}
  Json(const char* s) : m_kind(Kind::string), m_string(s) {}
  Json(std::string s) : m_kind(Kind::string), m_string(std::move(s)) {}

  static Json object() { Json j; j.m_kind = Kind::object; return j; }
  static Json array() { Json j; j.m_kind = Kind::array; return j; }

  /// object member access; inserts a null member when absent (turns a null value into an object)
  Json& operator[](const std::string& key)
  {
    if (m_kind == Kind::null) m_kind = Kind::object;
    for (auto& member : m_members)
      if (member.first == key) return member.second;
    m_members.emplace_back(key, Json());
    return m_members.back().second;
  }

  void push_back(Json value)
  {
    if (m_kind == Kind::null) m_kind = Kind::array;
    m_items.push_back(std::move(value));
  }

  void write(std::ostream& out, int indent = 0) const
  {
    const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
    switch (m_kind) {
    case Kind::null: out << "null"; break;
    case Kind::boolean: out << (m_bool ? "true" : "false"); break;
    case Kind::integer: out << m_int; break;
    case Kind::real:
      if (std::isfinite(m_real)) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.17g", m_real);
        out << buffer;
      } else {
        out << "null"; // JSON has no inf or nan
      }
      break;
    case Kind::string: write_string(out, m_string); break;
    case Kind::array:
      if (m_items.empty()) { out << "[]"; break; }
      out << "[";
      for (std::size_t i = 0; i < m_items.size(); ++i) {
        out << (i ? ", " : "");
        m_items[i].write(out, indent + 2);
      }
      out << "]";
      break;
    case Kind::object:
      if (m_members.empty()) { out << "{}"; break; }
      out << "{\n";
      for (std::size_t i = 0; i < m_members.size(); ++i) {
        out << pad;
        write_string(out, m_members[i].first);
        out << ": ";
        m_members[i].second.write(out, indent + 2);
        out << (i + 1 < m_members.size() ? ",\n" : "\n");
      }
      out << std::string(static_cast<std::size_t>(indent), ' ') << "}";
      break;
    }
  }

private:
  static void write_string(std::ostream& out, const std::string& s)
  {
    out << '"';
    for (char c : s) {
      switch (c) {
      case '"': out << "\\\""; break;
      case '\\': out << "\\\\"; break;
      case '\n': out << "\\n"; break;
      case '\t': out << "\\t"; break;
      case '\r': out << "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out << buffer;
        } else {
          out << c;
        }
      }
    }
    out << '"';
  }

  Kind m_kind = Kind::null;
  bool m_bool = false;
  long long m_int = 0;
  double m_real = 0.;
  std::string m_string;
  std::vector<Json> m_items;
  std::vector<std::pair<std::string, Json>> m_members;
};

} // namespace penner_tool

#endif // CGAL_PENNER_PARAMETERIZATION_SRC_JSON_H
