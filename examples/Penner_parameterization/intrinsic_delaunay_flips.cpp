// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Builds the intrinsic triangulation of a mesh (its symmetric double cover if it has boundary),
// changes its Penner coordinates, flips to Del(M, lambda) and reports the corner-angle derivatives.

#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>
#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char** argv)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  namespace PP = CGAL::Penner_parameterization;

  const std::string name = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/mushroom.off");
  Mesh tm;
  try {
    PP::read_triangle_mesh(name, tm); // a clear error for a file that is not a valid triangle mesh
  } catch (const PP::Input_error& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }

  PP::Penner_triangulation t(tm);
  std::cout << (t.is_double_cover() ? "double cover" : "closed mesh") << ": " << t.number_of_faces()
            << " faces, " << t.number_of_coordinates() << " Penner coordinates, " << t.construction_flips()
            << " Euclidean flips to the intrinsic Delaunay triangulation of the input\n";

  // scale the coordinates of the first half of the edges up: a metric far from the input
  Eigen::VectorXd lambda0 = t.initial_coordinates();
  for (Eigen::Index i = 0; i < lambda0.size() / 2; ++i) lambda0[i] += 1.;
  t.reset(lambda0, true);
  PP::Delaunay_options options;
  options.need_jacobian = true;
  const PP::Delaunay_result result = t.make_delaunay(options);
  if (!result.success) {
    std::cerr << "Delaunay flips failed after " << result.flips << " flips" << std::endl;
    return EXIT_FAILURE;
  }
  if (t.is_double_cover() && !t.check_reflection_structure().empty()) {
    std::cerr << "broken reflection structure: " << t.check_reflection_structure() << std::endl;
    return EXIT_FAILURE;
  }
  const Eigen::SparseMatrix<double> jacobian = t.corner_angle_jacobian();
  std::cout << result.flips << " Ptolemy flips to Del(M, lambda); d alpha / d lambda0 is " << jacobian.rows()
            << " x " << jacobian.cols() << " with " << jacobian.nonZeros() << " non-zeros\n";
  return EXIT_SUCCESS;
}
