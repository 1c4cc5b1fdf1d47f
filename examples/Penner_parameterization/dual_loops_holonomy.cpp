// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Builds the holonomy loops of a mesh (a homology basis for a closed mesh; for a mesh with boundary,
// the sheet basis and the feature-component loops of its symmetric double cover), lets them follow the
// Delaunay flips of the Penner triangulation, and prints their holonomy angles and the size of the
// constraint matrix C of paper eq. (3).

#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>
#include <CGAL/Penner_parameterization/intrinsic/Dual_loop_set.h>
#include <CGAL/Penner_parameterization/intrinsic/Penner_triangulation.h>
#include <CGAL/Penner_parameterization/intrinsic/holonomy.h>
#include <CGAL/Penner_parameterization/intrinsic/homology_basis.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace PP = CGAL::Penner_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/eight.off");
  Mesh tm;
  try {
    PP::read_triangle_mesh(filename, tm); // a clear error for a file that is not a valid triangle mesh
  } catch (const PP::Input_error& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  try {
    PP::Penner_triangulation t(tm);
    const PP::Penner_triangulation::Connectivity& c = t.connectivity();

    // The loops are built on the initial connectivity.
    std::vector<std::vector<int>> loops_entries;
    if (t.is_double_cover()) {
      std::vector<int> sheet(static_cast<std::size_t>(c.number_of_faces()));
      for (int f = 0; f < c.number_of_faces(); ++f) sheet[f] = t.is_initial_first_sheet_face(f) ? 0 : 1;
      const PP::Homology_basis basis = PP::compute_sheet_homology_basis(c, t.reflection_map(), sheet);
      const PP::Feature_component_loops features = PP::compute_feature_component_loops(c, t.reflection_map(), sheet);
      if (features.status != PP::Feature_component_loops::Status::success) {
        std::cerr << "Feature-component loops: " << PP::to_string(features.status) << "\n";
        return EXIT_FAILURE;
      }
      std::cout << basis.loops.size() << " sheet loops, " << features.loops.size() << " feature-component loops\n";
      loops_entries = basis.loops;
      loops_entries.insert(loops_entries.end(), features.loops.begin(), features.loops.end());
    } else {
      loops_entries = PP::compute_homology_basis(c).loops;
      std::cout << loops_entries.size() << " homology loops\n";
    }
    PP::Dual_loop_set loops(c.number_of_halfedges());
    PP::add_loops(loops, c, loops_entries);

    // The loops follow every flip, updated before it on the unflipped connectivity.
    t.set_flip_observer([&](int h, bool clockwise) { loops.update_before_flip(t.connectivity(), h, clockwise); });
    const PP::Delaunay_result result = t.make_delaunay();
    t.set_flip_observer(nullptr);
    if (!result.success) {
      std::cerr << "The Delaunay flips failed\n";
      return EXIT_FAILURE;
    }
    const std::string problem = loops.check_validity(t.connectivity());
    if (!problem.empty()) {
      std::cerr << "Invalid loops: " << problem << "\n";
      return EXIT_FAILURE;
    }

    std::vector<double> angles;
    t.corner_angles(angles);
    std::cout << result.flips << " flips to Delaunay\n";
    for (int l = 0; l < loops.number_of_loops(); ++l)
      std::cout << "loop " << l << ": " << loops.size(l) << " segments, holonomy "
                << PP::loop_holonomy(t.connectivity(), loops, l, angles) << "\n";
    const Eigen::SparseMatrix<double> C = PP::holonomy_constraint_matrix(t.connectivity(), loops);
    std::cout << "C: " << C.rows() << " x " << C.cols() << ", " << C.nonZeros() << " non-zeros\n";
  } catch (const std::exception& e) {
    std::cerr << "Error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
