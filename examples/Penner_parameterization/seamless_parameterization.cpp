// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Computes a seamless parameterization of a CGAL data mesh (by default the mushroom, which has a
// boundary), checks its status and writes it as OBJ with texture coordinates.

#include <CGAL/Penner_parameterization/IO/write_parameterized_obj.h>
#include <CGAL/Penner_parameterization/compute_seamless_parameterization.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

int main(int argc, char** argv)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  namespace PP = CGAL::Penner_parameterization;

  const std::string name = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/mushroom.off");
  const std::string output = argc > 2 ? argv[2] : "seamless_parameterization.obj";
  Mesh mesh;
  try {
    PP::read_triangle_mesh(name, mesh); // a clear error for a file that is not a valid triangle mesh
  } catch (const PP::Input_error& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }

  Mesh refined;
  const PP::Seamless_parameterization_result r = PP::compute_seamless_parameterization(mesh, refined);
  if (!r.solve.ok()) {
    std::cerr << "the metric solve failed: " << PP::to_string(r.solve.status) << ", max error " << r.solve.max_error
              << std::endl;
    return EXIT_FAILURE;
  }
  const PP::Parameterization_validation& v = r.validation;
  std::cout << r.cones << " cones; " << r.solve.newton_iterations << " Newton steps to max error " << r.solve.max_error
            << "\n"
            << num_faces(refined) << " faces (" << num_faces(mesh) << " in the input), " << v.inverted << " inverted, "
            << v.degenerate << " degenerate (exact predicates), seam error "
            << std::max(v.max_seam_angle_error, v.max_seam_length_error) << ", cone error " << v.max_cone_error << "\n";
  if (!r.ok()) {
    std::cerr << "the map failed its checks" << std::endl;
    return EXIT_FAILURE;
  }
  std::ofstream out(output);
  PP::IO::write_parameterized_obj(out, refined, PP::halfedge_uv_map(refined));
  if (!out) {
    std::cerr << "cannot write " << output << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "written to " << output << std::endl;
  return EXIT_SUCCESS;
}
