// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The seam and cone errors of the layout are bounded by the sum of the solver's angle errors, not by
// the largest one (label `large`: Release suite only). On CGAL's lion, diplodocus and blade without
// features, a metric with max |F| near 1e-14 laid out with seam and cone errors of 1.3e-10 to 3.9e-10:
// the unfolding of the layout closes its loops with the sum of the errors the loops enclose, left on
// one triangle. The extended-precision refinement of the solver (Newton_options::
// extended_precision_steps) brings that sum to 1e-14, and the maps within 1e-10. Without the
// refinement, diplodocus still fails, so that this test shows the class of failure is real. And a map
// above the tolerance is written with exit status 4.

#include <CGAL/Penner_parameterization/compute_seamless_parameterization.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "file_test_support.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

namespace PP = CGAL::Penner_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

Mesh load(const std::string& name)
{
  Mesh mesh;
  EXPECT_TRUE(CGAL::IO::read_polygon_mesh(CGAL::data_file_path("meshes/" + name), mesh)) << name;
  return mesh;
}

TEST(Seam_bound, LionDiplodocusAndBladeMapWithin1e10)
{
  for (const char* name : {"lion.off", "diplodocus.off", "blade.off"}) {
    SCOPED_TRACE(name);
    const Mesh mesh = load(name);
    Mesh refined;
    const PP::Seamless_parameterization_result r = PP::compute_seamless_parameterization(mesh, refined);
    ASSERT_TRUE(r.ok()) << "seam " << r.validation.max_seam_angle_error << " cone " << r.validation.max_cone_error;
    EXPECT_EQ(r.validation.inverted, 0u);
    EXPECT_LE(r.validation.max_seam_angle_error, 1e-10);
    EXPECT_LE(r.validation.max_seam_length_error, 1e-10);
    EXPECT_LE(r.validation.max_cone_error, 1e-10);
    // the bound itself: the sum of the angle errors after the refinement
    EXPECT_LT(r.solve.extended_angle_error_sum, 1e-13);
    EXPECT_FALSE(r.solve.lambda_correction.empty());
    RecordProperty(std::string(name) + "_sum_before", std::to_string(r.solve.angle_error_sum));
    RecordProperty(std::string(name) + "_sum_after", std::to_string(r.solve.extended_angle_error_sum));
    RecordProperty(std::string(name) + "_seam_error", std::to_string(r.validation.max_seam_angle_error));
  }
}

TEST(Seam_bound, WithoutTheRefinementDiplodocusIsAboveTolerance)
{
  const Mesh mesh = load("diplodocus.off");
  Mesh refined;
  PP::Seamless_parameterization_options options;
  options.newton.extended_precision_steps = 0;
  options.optimize = false;
  const PP::Seamless_parameterization_result r = PP::compute_seamless_parameterization(mesh, refined, options);
  // still a valid map, but its seams are off by more than the tolerance
  EXPECT_EQ(r.status, PP::Seamless_parameterization_result::Status::above_tolerance);
  EXPECT_TRUE(r.has_map());
  EXPECT_EQ(r.validation.inverted, 0u);
  EXPECT_GT(r.validation.max_seam_angle_error, 1e-10);
  EXPECT_LE(r.solve.max_error, 1e-13); // ... although every row of F is met far better
  // The post-optimization starts by making the seam rows exact (its sanitization), so the same map
  // comes out within the tolerance.
  options.optimize = true;
  const PP::Seamless_parameterization_result o = PP::compute_seamless_parameterization(mesh, refined, options);
  EXPECT_EQ(o.status, PP::Seamless_parameterization_result::Status::success);
  EXPECT_TRUE(o.optimized);
  EXPECT_TRUE(o.optimization.sanitized);
  EXPECT_LE(o.validation.max_seam_angle_error, 1e-10);
  EXPECT_EQ(o.validation.inverted + o.validation.degenerate, 0u);
}

using penner_test_files::read_all;

TEST(Seam_bound, ToolWritesAMapAboveToleranceWithExitStatus4)
{
  // in double only (no MPFR layout) and without the post-optimization, whose sanitization would make
  // them exact, lion's seams are 1.3e-10 off
  const std::string obj = ::testing::TempDir() + "penner_seam_bound_lion.obj";
  const std::string report = ::testing::TempDir() + "penner_seam_bound_lion.json";
  std::remove(obj.c_str());
  const std::string command = std::string(CGAL_PENNER_TEST_TOOL) + " '" + CGAL::data_file_path("meshes/lion.off") +
                              "' --features none --precision double --no-optimize -q -o '" + obj + "' --report '" + report +
                              "' 2>/dev/null";
  const int raw = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 4);
  EXPECT_FALSE(read_all(obj).empty()); // the map is written
  const std::string json = read_all(report);
  EXPECT_NE(json.find("\"status\": \"above_tolerance\""), std::string::npos) << json.substr(0, 2000);
  EXPECT_NE(json.find("seam error"), std::string::npos);
}

} // namespace
