// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Computes a feature-aligned seamless parameterization of CGAL's fandisk (or of the mesh given as
// first argument): sharp edges detected at 45 degrees, every hard feature edge on an iso-line of the
// map. Prints what each stage did and writes the map as OBJ, with the aligned features as 'l' lines.

#include <CGAL/Penner_parameterization/IO/write_parameterized_obj.h>
#include <CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h>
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

  const std::string name = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/fandisk.off");
  const std::string output = argc > 2 ? argv[2] : "feature_aligned_parameterization.obj";
  Mesh mesh;
  try {
    PP::read_triangle_mesh(name, mesh); // a clear error for a file that is not a valid triangle mesh
  } catch (const PP::Input_error& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }

  // progress: one line per stage
  PP::Parameterization_visitor visitor;
  visitor.stage_started = [](PP::Pipeline_stage s) {
    std::cout << "stage " << PP::to_string(s) << std::endl;
    return true; // false would cancel the run
  };
  Mesh refined;
  const auto r = PP::compute_feature_aligned_parameterization(
    mesh, refined, CGAL::parameters::sharpness_angle(45.).visitor(visitor));
  std::cout << r.features.feature_edges << " feature edges (" << r.features.hard << " hard), " << r.cones << " cones\n";
  if (r.has_features && r.metric.has_metric())
    std::cout << "metric: path " << PP::to_string(r.metric.path) << ", " << r.metric.linear_solves
              << " linear solves, max hard error " << r.metric.solve.max_hard_error << "\n";
  if (!r.ok()) {
    std::cerr << "no valid map: " << r.message << std::endl;
    return EXIT_FAILURE;
  }
  const PP::Parameterization_validation& v = r.validation;
  std::cout << num_faces(refined) << " faces, " << v.inverted << " inverted (exact predicates), seam error "
            << std::max(v.max_seam_angle_error, v.max_seam_length_error) << ", cone error " << v.max_cone_error << "\n"
            << v.hard_feature_edges << " hard edges on iso-lines to " << v.max_hard_alignment_error << " rad; "
            << v.soft_met << " of " << v.soft_feature_edges << " soft edges aligned\n";
  std::ofstream out(output);
  PP::IO::write_parameterized_obj(out, refined, PP::halfedge_uv_map(refined), &v);
  if (!out) {
    std::cerr << "cannot write " << output << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "written to " << output << std::endl;
  return EXIT_SUCCESS;
}
