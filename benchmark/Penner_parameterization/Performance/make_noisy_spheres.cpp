// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The inputs of the dense random sharp features benchmark (the paper's Fig. 19 case): noisy spheres
// from make_noisy_sphere(), written as OFF files with a list for scripts/batch.py, never committed.
// benchmark/Penner_parameterization/noisy_spheres.sh runs the tool on them and prints the table.
//
// usage: make_noisy_spheres OUT_DIR [--subdivisions 5,6] [--noise 0.01,0.02,0.04,0.08] [--seeds 1,2,3]
//   5 subdivisions give 20,480 faces, 6 give 81,920; noise is a fraction of the radius.
// Writes OUT_DIR/noisy_sphere_<faces>_<noise in %>pct_seed<seed>.off and OUT_DIR/list.txt; prints one
// JSON line per mesh (file, faces, noise, seed). Exit status 0, 1 on bad arguments, 2 when a file
// cannot be written.

#include <CGAL/Penner_parameterization/input/make_noisy_sphere.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

template <class T>
std::vector<T> parse_list(const std::string& text)
{
  std::vector<T> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::stringstream value(item);
    T v;
    if (!(value >> v) || !value.eof()) throw std::invalid_argument("not a number: '" + item + "'");
    values.push_back(v);
  }
  if (values.empty()) throw std::invalid_argument("empty list");
  return values;
}

} // namespace

int main(int argc, char** argv)
{
  using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
  std::string out_dir;
  std::vector<int> subdivisions = {5, 6};
  std::vector<double> noises = {0.01, 0.02, 0.04, 0.08};
  std::vector<unsigned> seeds = {1, 2, 3};
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      const bool has_value = i + 1 < argc;
      if (arg == "--subdivisions" && has_value) subdivisions = parse_list<int>(argv[++i]);
      else if (arg == "--noise" && has_value) noises = parse_list<double>(argv[++i]);
      else if (arg == "--seeds" && has_value) seeds = parse_list<unsigned>(argv[++i]);
      else if (out_dir.empty() && arg[0] != '-') out_dir = arg;
      else throw std::invalid_argument("unknown argument '" + arg + "'");
    }
    if (out_dir.empty()) throw std::invalid_argument("no OUT_DIR");
    for (int s : subdivisions)
      if (s < 0 || s > 8) throw std::invalid_argument("subdivisions must be in [0, 8]");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_noisy_spheres: %s\nusage: make_noisy_spheres OUT_DIR [--subdivisions 5,6] "
                         "[--noise 0.01,0.02,0.04,0.08] [--seeds 1,2,3]\n", e.what());
    return 1;
  }
  std::filesystem::create_directories(out_dir);
  std::ofstream list(out_dir + "/list.txt");
  for (int s : subdivisions)
    for (double noise : noises)
      for (unsigned seed : seeds) {
        Mesh mesh;
        CGAL::Penner_parameterization::make_noisy_sphere(s, noise, seed, mesh);
        char name[128];
        std::snprintf(name, sizeof name, "noisy_sphere_%zu_%gpct_seed%u.off", std::size_t(mesh.number_of_faces()),
                      100. * noise, seed);
        const std::string path = out_dir + "/" + name;
        if (!CGAL::IO::write_polygon_mesh(path, mesh, CGAL::parameters::stream_precision(17)) || !(list << name << '\n')) {
          std::fprintf(stderr, "make_noisy_spheres: cannot write %s\n", path.c_str());
          return 2;
        }
        std::printf("{\"file\": \"%s\", \"faces\": %zu, \"noise\": %g, \"seed\": %u}\n", path.c_str(),
                    std::size_t(mesh.number_of_faces()), noise, seed);
      }
  return 0;
}
