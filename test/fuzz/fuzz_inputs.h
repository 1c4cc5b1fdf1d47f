// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fuzzed parsers of the tool's inputs: the mesh reader (OFF, OBJ, PLY, STL), the feature-edge file,
// the cones file and the field file. Each function takes one input and returns 0; bad input must end
// in an Input_error, anything else (a crash, a sanitizer report, another exception escaping) is a
// finding. They are driven by libFuzzer (fuzz_main.cpp, scripts/fuzz.sh) and, to check the
// committed corpus under any compiler, by fuzz_corpus_main.cpp (a ctest entry per target).

#ifndef CGAL_PENNER_PARAMETERIZATION_TEST_FUZZ_INPUTS_H
#define CGAL_PENNER_PARAMETERIZATION_TEST_FUZZ_INPUTS_H

#include <CGAL/Penner_parameterization/features/compute_feature_structure.h>
#include <CGAL/Penner_parameterization/features/read_feature_edges.h>
#include <CGAL/Penner_parameterization/field/cross_field_file.h>
#include <CGAL/Penner_parameterization/field/prescribed_cones.h>
#include <CGAL/Penner_parameterization/input/Input_error.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace penner_fuzz {

namespace PP = CGAL::Penner_parameterization;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

// inputs read without an Input_error (the corpus runner reports it, so that a corpus whose valid files
// stopped parsing shows)
inline std::size_t& accepted()
{
  static std::size_t count = 0;
  return count;
}

// the readers take paths: one scratch file per process and extension
inline std::string write_scratch(const std::uint8_t* data, std::size_t size, const std::string& extension)
{
  const std::string path = "/tmp/penner_fuzz_" + std::to_string(::getpid()) + "." + extension;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// a small closed mesh with feature edges: a cube of 12 triangles, all 12 sharp edges features
inline const Mesh& cube()
{
  static const Mesh mesh = [] {
    std::istringstream off("OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                           "3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n"
                           "3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n");
    Mesh m;
    CGAL::IO::read_OFF(off, m);
    PP::Feature_options options;
    PP::compute_feature_structure(m, options);
    return m;
  }();
  return mesh;
}

// the first byte picks the format, the rest is the file
inline int mesh_reader(const std::uint8_t* data, std::size_t size)
{
  if (size == 0) return 0;
  static const char* const extensions[] = {"off", "obj", "ply", "stl"};
  const std::string path = write_scratch(data + 1, size - 1, extensions[data[0] % 4]);
  Mesh mesh;
  try {
    PP::read_triangle_mesh(path, mesh);
    ++accepted();
  } catch (const PP::Input_error&) {
  }
  // the first byte's high bit also tries the repair
  if (data[0] & 0x80) {
    PP::Input_repair_options repair;
    repair.repair = true;
    repair.min_component_faces = 2;
    try {
      PP::read_triangle_mesh(path, mesh, repair);
      ++accepted();
    } catch (const PP::Input_error&) {
    }
  }
  return 0;
}

inline int feature_file(const std::uint8_t* data, std::size_t size)
{
  Mesh mesh = cube();
  try {
    PP::read_feature_edges(write_scratch(data, size, "txt"), mesh);
    ++accepted();
  } catch (const PP::Input_error&) {
  }
  return 0;
}

inline int cones_file(const std::uint8_t* data, std::size_t size)
{
  try {
    PP::read_cone_angles(write_scratch(data, size, "txt"), 8);
    ++accepted();
  } catch (const PP::Input_error&) {
  }
  return 0;
}

inline int field_file(const std::uint8_t* data, std::size_t size)
{
  const Mesh& mesh = cube();
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  bool found = false;
  const auto is_feature = PP::internal::find_feature_property<Mesh::Edge_index, bool>(mesh, PP::Feature_property_names::feature, found);
  try {
    PP::read_cross_field(in, mesh, is_feature);
    ++accepted();
  } catch (const PP::Input_error&) {
  }
  return 0;
}

using Target = int (*)(const std::uint8_t*, std::size_t);

// the target of a name (mesh_reader, feature_file, cones_file, field_file), or nullptr
inline Target target_by_name(const std::string& name)
{
  if (name == "mesh_reader") return mesh_reader;
  if (name == "feature_file") return feature_file;
  if (name == "cones_file") return cones_file;
  if (name == "field_file") return field_file;
  return nullptr;
}

} // namespace penner_fuzz

#endif // CGAL_PENNER_PARAMETERIZATION_TEST_FUZZ_INPUTS_H
