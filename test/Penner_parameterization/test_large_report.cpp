// The report a program gets from the library (IO/write_report_json.h) is the tool's --report: the
// same sections with the same members in the same order and the same values, timings left out
// (manual, section PennerReport). In the large suite, where the pipeline is compiled already.

#include <CGAL/Penner_parameterization/IO/write_report_json.h>
#include <CGAL/Penner_parameterization/compute_feature_aligned_parameterization.h>
#include <CGAL/Penner_parameterization/input/mesh_statistics.h>
#include <CGAL/Penner_parameterization/input/read_triangle_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/config.h>

#include "file_test_support.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

namespace PPR = CGAL::Penner_parameterization;
using Report = PPR::IO::Report_json;
using Report_mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

// the report without what measures time or the process: the `timings` and `peak_memory_mb` sections
// (the tool's own) and every member named seconds..., ..._seconds or seconds_per_solve, at any depth
void erase_timings(Report& j)
{
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end();) {
    const std::string& key = it.key();
    const bool timing = key == "timings" || key == "peak_memory_mb" || key.rfind("seconds", 0) == 0 ||
                        (key.size() > 8 && key.compare(key.size() - 8, 8, "_seconds") == 0);
    if (timing) {
      it = j.erase(it);
    } else {
      erase_timings(*it);
      ++it;
    }
  }
}

} // namespace

TEST(ReportLarge, TheLibrarysReportIsTheTools)
{
  for (const char* name : {"meshes/joint.off", "meshes/sphere.off"}) {
    SCOPED_TRACE(name);
    const std::string input = CGAL::data_file_path(name);
    const std::string base = ::testing::TempDir() + "penner_report_" + std::to_string(std::hash<std::string>()(name));
    const std::string report_path = base + ".json", obj = base + ".obj";
    const int raw = std::system((std::string(CGAL_PENNER_TEST_TOOL) + " '" + input + "' -q -o '" + obj + "' --report '" + report_path + "'").c_str());
    ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0);
    Report tool = Report::parse(penner_test_files::read_all(report_path));

    // the tool's run, through the library with the tool's default options
    Report_mesh mesh, refined;
    PPR::read_triangle_mesh(input, mesh);
    Report library = Report::object();
    library["input_file"] = input;
    library["input"] = PPR::IO::statistics_to_json(PPR::compute_mesh_statistics(mesh));
    const auto result = PPR::compute_feature_aligned_parameterization(mesh, refined, PPR::Feature_aligned_parameterization_options<Report_mesh::Point>());
    ASSERT_TRUE(result.ok()) << result.message;
    PPR::IO::add_parameterization_report(library, result, refined);
    library["status"] = "parameterized";

    EXPECT_TRUE(library.contains("layout") && library.contains("quality") && library.contains("solve"));
    erase_timings(tool);
    erase_timings(library);
    EXPECT_EQ(library, tool);
    // the same text, so the same order of the members too
    std::ostringstream a, b;
    PPR::IO::write_report_json(a, library);
    PPR::IO::write_report_json(b, tool);
    EXPECT_EQ(a.str(), b.str());
  }
}
