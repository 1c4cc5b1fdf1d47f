// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_IO_WRITE_FILE_ATOMICALLY_H
#define CGAL_PENNER_PARAMETERIZATION_IO_WRITE_FILE_ATOMICALLY_H

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace CGAL {
namespace Penner_parameterization {
namespace IO {

/// \ingroup PkgPennerParameterizationIO
/// writes a file through `write(std::ostream&)` into a temporary file next to `path` and renames it
/// over `path` only when everything was written, so that a failure never leaves a partial file.
/// \throws std::runtime_error when the file cannot be written; the temporary file is then removed.
template <class Writer>
void write_file_atomically(const std::string& path, Writer write)
{
  const std::string temporary = path + ".tmp" + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + path + "' (cannot create '" + temporary + "')");
    try {
      write(out);
    } catch (...) {
      out.close();
      std::remove(temporary.c_str());
      throw;
    }
    out.flush();
    if (!out) {
      out.close();
      std::remove(temporary.c_str());
      throw std::runtime_error("cannot write '" + path + "' (write error)");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot write '" + path + "' (rename failed)");
  }
}

} // namespace IO
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_IO_WRITE_FILE_ATOMICALLY_H
