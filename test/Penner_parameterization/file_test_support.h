// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Files the tests write and read back (the tool's outputs, reports).

#ifndef CGAL_PENNER_TEST_FILE_TEST_SUPPORT_H
#define CGAL_PENNER_TEST_FILE_TEST_SUPPORT_H

#include <fstream>
#include <sstream>
#include <string>

namespace penner_test_files {

// the whole content of a file, empty when it cannot be read
inline std::string read_all(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

} // namespace penner_test_files

#endif // CGAL_PENNER_TEST_FILE_TEST_SUPPORT_H
