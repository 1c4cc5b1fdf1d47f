// Reads a mesh, runs the features and field stages, and prints the feature counts and the cones.
// Usage: feature_structure [mesh] (default: CGAL's meshes/fandisk.off)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Penner_parameterization/features/compute_feature_structure.h>
#include <CGAL/Penner_parameterization/features/feature_property_maps.h>
#include <CGAL/Penner_parameterization/field/compute_cross_field.h>
#include <CGAL/Penner_parameterization/field/compute_holonomy_signature.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>

#include <cstdlib>
#include <iostream>
#include <map>

namespace PP = CGAL::Penner_parameterization;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/fandisk.off");
  Mesh mesh;
  try {
    PP::read_triangle_mesh(filename, mesh);
  } catch (const PP::Input_error& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }

  PP::Feature_options options; // sharp edges above 60 degrees, cleaned up
  const PP::Feature_report features = PP::compute_feature_structure(mesh, options);
  std::cout << features.feature_edges << " feature edges: " << features.hard << " hard, " << features.soft
            << " soft; " << features.cut_components << " regions\n";

  const auto is_feature = PP::edge_is_feature_map(mesh);
  PP::Cross_field<Mesh::Point> field = PP::compute_cross_field(mesh, is_feature);
  const PP::Holonomy_signature signature = PP::compute_holonomy_signature(mesh, is_feature, field);
  if (signature.unresolved > 0) {
    std::cerr << "error: " << signature.unresolved << " targets below their minimum angle" << std::endl;
    return EXIT_FAILURE;
  }
  std::map<int, int> cones;
  for (const PP::Angle_target& t : signature.targets)
    if (!t.is_sector && t.quarter_turns != 4) ++cones[t.quarter_turns];
  for (const auto& [quarter_turns, count] : cones)
    std::cout << count << " cones of angle " << quarter_turns << " pi/2\n";
  return EXIT_SUCCESS;
}
