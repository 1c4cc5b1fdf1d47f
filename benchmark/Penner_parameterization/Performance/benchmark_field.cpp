// Field stage timings: one JSON line per mesh with the features, curvature, field and signature times.
// Usage: benchmark_field [mesh ...]   (default: CGAL's fandisk and refined_elephant, about 89k faces)

#include <CGAL/Penner_parameterization/features/compute_feature_structure.h>
#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/field/salient_curvature_directions.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace PP = CGAL::Penner_parameterization;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

int main(int argc, char** argv)
{
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) files.push_back(argv[i]);
  if (files.empty())
    files = {CGAL::data_file_path("meshes/fandisk.off"), CGAL::data_file_path("meshes/refined_elephant.off")};
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  for (const std::string& file : files) {
    Mesh mesh;
    try {
      PP::read_triangle_mesh(file, mesh);
    } catch (const PP::Input_error& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    }
    const auto t0 = Clock::now();
    const PP::Feature_report features = PP::compute_feature_structure(mesh, PP::Feature_options());
    const auto t1 = Clock::now();
    const auto is_feature = PP::edge_is_feature_map(mesh);
    PP::Cross_field_options options;
    options.soft_directions = PP::salient_curvature_directions(mesh, is_feature);
    const auto t2 = Clock::now();
    PP::Cross_field<Mesh::Point> field = PP::compute_cross_field(mesh, is_feature, options);
    const auto t3 = Clock::now();
    const PP::Holonomy_signature signature = PP::compute_holonomy_signature(mesh, is_feature, field);
    const auto t4 = Clock::now();
    std::size_t cones = 0;
    for (const PP::Angle_target& t : signature.targets) cones += !t.is_sector && t.quarter_turns != 4;
    std::printf("{\"mesh\": \"%s\", \"faces\": %zu, \"feature_edges\": %zu, \"salient_faces\": %zu, \"cones\": %zu, "
                "\"features_s\": %.4f, \"curvature_s\": %.4f, \"field_s\": %.4f, \"signature_s\": %.4f, "
                "\"max_rounding_error\": %.3g}\n",
                file.c_str(), std::size_t(mesh.number_of_faces()), features.feature_edges, options.soft_directions.size(), cones,
                seconds(t0, t1), seconds(t1, t2), seconds(t2, t3), seconds(t3, t4), signature.max_rounding_error);
  }
  return 0;
}
