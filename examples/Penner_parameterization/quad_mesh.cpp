// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// Computes a quad mesh of CGAL's fandisk (or of the mesh given as first argument) in one call: the
// feature-aligned seamless map, its integer-grid map and the quads extracted from it, checked (manual,
// section PennerQuadMesh). Prints what the quad mesh is and writes it as OBJ, its feature edges as
// 'l' lines. A second argument sets the quad size (the length of a quad edge in the mesh's units).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <iostream>

#ifdef CGAL_PENNER_HAS_LEMON
#include <CGAL/Penner_parameterization/IO/write_parameterized_obj.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>
#include <CGAL/Penner_parameterization/quads/compute_quad_mesh.h>

#include <fstream>
#include <string>

int main(int argc, char** argv)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  namespace PP = CGAL::Penner_parameterization;

  const std::string name = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/fandisk.off");
  const double quad_size = argc > 2 ? std::atof(argv[2]) : 0.; // 0: about half as many quads as faces
  Mesh mesh;
  try {
    PP::read_triangle_mesh(name, mesh); // a clear error for a file that is not a valid triangle mesh
  } catch (const PP::Input_error& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  Mesh quads;
  const auto r = PP::compute_quad_mesh(mesh, quads, PP::parameters::quad_size(quad_size));
  if (!r.ok()) {
    std::cerr << "no quad mesh (" << PP::to_string(r.status) << "): " << r.message << std::endl;
    return EXIT_FAILURE;
  }
  const PP::Quad_mesh_report& q = r.quads;
  std::cout << q.quads << " quads of size " << q.quad_size << ", " << q.irregular << " irregular vertices (the cones and corners), "
            << q.feature_edges << " feature edges, corner angles " << q.min_angle_degrees << " to " << q.max_angle_degrees
            << " degrees, Hausdorff distance " << q.hausdorff_over_diagonal << " of the diagonal\n";
  const auto uv = quads.property_map<Mesh::Halfedge_index, CGAL::Epick::Point_2>(PP::Quad_mesh_property_names::uv).first;
  std::ofstream out("quad_mesh.obj");
  PP::IO::write_parameterized_obj(out, quads, uv);
  if (!out) {
    std::cerr << "cannot write quad_mesh.obj" << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "written to quad_mesh.obj" << std::endl;
  return EXIT_SUCCESS;
}
#else
int main()
{
  std::cerr << "quad_mesh: built without the quad stage (CGAL_PENNER_WITH_QUADS)" << std::endl;
  return EXIT_FAILURE;
}
#endif
