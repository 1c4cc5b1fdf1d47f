// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "features_test_support.h"

#include <CGAL/Penner_parameterization/features/read_feature_edges.h>
#include <CGAL/Penner_parameterization/input/Input_error.h>

#include <fstream>
#include <sstream>

namespace {

using namespace penner_features_test;

// A 3x3 vertex grid (vertex (i, j) has index 3j + i); only vertex 4 is interior, so the interior edges
// are the four edges at vertex 4 plus the diagonals 0-4 and 4-8 (diagonals run (i,j)-(i+1,j+1)).
Mesh small_grid() { return make_grid(2, 2, [](int, int) { return 0.; }); }

/// returns the Input_error message for `text`, or "" when nothing is thrown.
std::string parse_error(const std::string& text)
{
  const Mesh mesh = small_grid();
  std::istringstream in(text);
  try {
    PP::parse_feature_edges(in, mesh);
  } catch (const PP::Input_error& error) {
    return error.what();
  }
  return "";
}

TEST(FeaturesFile, ParsesEdgesCommentsAndBlankLines)
{
  const Mesh mesh = small_grid();
  std::istringstream in("# features\n\n1 4\n4 3   # trailing comment\r\n  4 1\n\t7 4\n");
  const std::vector<Mesh::Edge_index> edges = PP::parse_feature_edges(in, mesh);
  ASSERT_EQ(edges.size(), 3u); // "4 1" repeats "1 4"
  EXPECT_EQ(edges[0], mesh.edge(halfedge(Mesh::Vertex_index(1), Mesh::Vertex_index(4), mesh).first));
  EXPECT_EQ(edges[1], mesh.edge(halfedge(Mesh::Vertex_index(3), Mesh::Vertex_index(4), mesh).first));
  EXPECT_EQ(edges[2], mesh.edge(halfedge(Mesh::Vertex_index(4), Mesh::Vertex_index(7), mesh).first));
}

TEST(FeaturesFile, NonIntegerLinesNameTheLine)
{
  for (const std::string bad : {"1 x", "1.5 4", "4", "1 4 7", "0x1 4", "+1 4", "1,4"}) {
    const std::string message = parse_error("# ok\n1 4\n" + bad + "\n3 4\n");
    EXPECT_NE(message.find("line 3"), std::string::npos) << bad << ": " << message;
    EXPECT_NE(message.find("'" + bad + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("two integer"), std::string::npos) << message;
  }
}

TEST(FeaturesFile, OutOfRangeIndexNamesTheLine)
{
  for (const std::string bad : {"4 9", "-1 4", "4 99999999999999999999"}) {
    const std::string message = parse_error("\n" + bad);
    EXPECT_NE(message.find("line 2"), std::string::npos) << bad << ": " << message;
    EXPECT_TRUE(message.find("out of range") != std::string::npos || message.find("two integer") != std::string::npos)
        << message;
  }
  EXPECT_NE(parse_error("4 9").find("out of range"), std::string::npos);
}

TEST(FeaturesFile, UnjoinedVerticesNameTheLine)
{
  for (const std::string bad : {"0 8", "4 4", "2 6"}) {
    const std::string message = parse_error("1 4\n3 4\n\n# x\n" + bad);
    EXPECT_NE(message.find("line 5"), std::string::npos) << bad << ": " << message;
    EXPECT_NE(message.find("not joined"), std::string::npos) << message;
  }
}

TEST(FeaturesFile, BoundaryEdgeNamesTheLine)
{
  const std::string message = parse_error("1 4\n0 1\n");
  EXPECT_NE(message.find("line 2"), std::string::npos) << message;
  EXPECT_NE(message.find("boundary"), std::string::npos) << message;
}

TEST(FeaturesFile, ReadSetsExactlyTheFileEdges)
{
  Mesh mesh = small_grid();
  const std::string path = ::testing::TempDir() + "penner_features_file_good.txt";
  std::ofstream(path) << "1 4\n4 7\n";
  auto is_feature = PP::edge_is_feature_map(mesh);
  put(is_feature, mesh.edge(halfedge(Mesh::Vertex_index(3), Mesh::Vertex_index(4), mesh).first), true);
  EXPECT_EQ(PP::read_feature_edges(path, mesh), 2u);
  EXPECT_EQ(count_features(mesh), 2u);

  // A rejected file leaves the flags alone, and the message names the file.
  const std::string bad_path = ::testing::TempDir() + "penner_features_file_bad.txt";
  std::ofstream(bad_path) << "3 4\n1 2 3\n";
  try {
    PP::read_feature_edges(bad_path, mesh);
    ADD_FAILURE() << "no Input_error";
  } catch (const PP::Input_error& error) {
    EXPECT_NE(std::string(error.what()).find(bad_path), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("line 2"), std::string::npos) << error.what();
  }
  EXPECT_EQ(count_features(mesh), 2u);
  EXPECT_THROW(PP::read_feature_edges(::testing::TempDir() + "penner_no_such_file.txt", mesh), PP::Input_error);

  PP::Feature_options options;
  options.source = PP::Feature_source::file;
  EXPECT_THROW(PP::compute_feature_structure(mesh, options), PP::Input_error);
}

} // namespace
