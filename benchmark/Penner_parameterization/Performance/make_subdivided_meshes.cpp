// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The inputs of the scale benchmark (manual, section PennerScale): meshes of CGAL's data set cut
// four-to-one by midpoint subdivision (CGAL::Subdivision_method_3::PTQ with the linear mask: every
// new vertex at its edge's midpoint, the old vertices where they were), so the surface, its sharp
// edges and its dihedral angles stay those of the original, written as OFF files with a list for
// scripts/batch.py, never committed. benchmark/Penner_parameterization/scale.sh runs the tool on them.
//
// usage: make_subdivided_meshes OUT_DIR [--meshes meshes/bunny00.off,meshes/fandisk_large.off]
//                               [--levels 0,1,2]
//   a mesh is a path, or a name in CGAL's data set (CGAL::data_file_path); level k has 4^k times the
//   faces of the original.
// Writes OUT_DIR/<stem>_x<4^k>.off and OUT_DIR/list.txt; prints one JSON line per mesh (file, source,
// level, faces). Exit status 0, 1 on bad arguments, 2 when a mesh cannot be read or written.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Subdivision_method_3/subdivision_masks_3.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/config.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> split(const std::string& text)
{
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  if (items.empty()) throw std::invalid_argument("empty list");
  return items;
}

} // namespace

int main(int argc, char** argv)
{
  using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
  std::string out_dir;
  std::vector<std::string> meshes = {"meshes/bunny00.off", "meshes/fandisk_large.off"};
  std::vector<int> levels = {0, 1, 2};
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      const bool has_value = i + 1 < argc;
      if (arg == "--meshes" && has_value) meshes = split(argv[++i]);
      else if (arg == "--levels" && has_value) {
        levels.clear();
        for (const std::string& item : split(argv[++i])) {
          std::size_t used = 0;
          const int level = std::stoi(item, &used);
          if (used != item.size() || level < 0 || level > 5) throw std::invalid_argument("a level must be in [0, 5]: '" + item + "'");
          levels.push_back(level);
        }
      } else if (out_dir.empty() && arg[0] != '-') out_dir = arg;
      else throw std::invalid_argument("unknown argument '" + arg + "'");
    }
    if (out_dir.empty()) throw std::invalid_argument("no OUT_DIR");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_subdivided_meshes: %s\nusage: make_subdivided_meshes OUT_DIR [--meshes A,B] [--levels 0,1,2]\n",
                 e.what());
    return 1;
  }
  std::filesystem::create_directories(out_dir);
  std::ofstream list(out_dir + "/list.txt");
  for (const std::string& source : meshes) {
    const std::string path = std::filesystem::exists(source) ? source : CGAL::data_file_path(source);
    Mesh original;
    if (!CGAL::IO::read_polygon_mesh(path, original) || !CGAL::is_triangle_mesh(original) || original.is_empty()) {
      std::fprintf(stderr, "make_subdivided_meshes: cannot read a triangle mesh from %s\n", path.c_str());
      return 2;
    }
    const std::string stem = std::filesystem::path(source).stem().string();
    for (int level : levels) {
      Mesh mesh = original;
      if (level > 0) CGAL::Subdivision_method_3::PTQ(mesh, CGAL::Linear_mask_3<Mesh>(&mesh, get(CGAL::vertex_point, mesh)), level);
      const std::string name = stem + "_x" + std::to_string(1 << (2 * level)) + ".off";
      const std::string file = out_dir + "/" + name;
      if (!CGAL::IO::write_polygon_mesh(file, mesh, CGAL::parameters::stream_precision(17)) || !(list << name << '\n')) {
        std::fprintf(stderr, "make_subdivided_meshes: cannot write %s\n", file.c_str());
        return 2;
      }
      std::printf("{\"file\": \"%s\", \"source\": \"%s\", \"level\": %d, \"faces\": %zu}\n", file.c_str(), source.c_str(),
                  level, std::size_t(mesh.number_of_faces()));
    }
  }
  return 0;
}
