// Validation stage: validate_parameterization() on hand-built uv maps with known errors.

#include <CGAL/Penner_parameterization/validation/measure_distortion.h>
#include <CGAL/Penner_parameterization/validation/validate_parameterization.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/properties_Surface_mesh_features.h>
#include <CGAL/property_map.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace PP = CGAL::Penner_parameterization;
using Point_3 = CGAL::Epick::Point_3;
using Point_2 = CGAL::Epick::Point_2;
using Mesh = CGAL::Surface_mesh<Point_3>;
using Vertex_index = Mesh::Vertex_index;
using Halfedge_index = Mesh::Halfedge_index;
using Face_index = Mesh::Face_index;
using UV_map = Mesh::Property_map<Halfedge_index, Point_2>;
using Options = PP::Validation_options<Point_3>;

namespace {

constexpr double pi = CGAL_PI;

// An n x n grid of unit squares' corners in the plane z = 0, each square split along the diagonal
// (i, j)-(i+1, j+1) into a lower face (i,j),(i+1,j),(i+1,j+1) and an upper face (i,j),(i+1,j+1),(i,j+1).
struct Grid
{
  Mesh mesh;
  UV_map uv;
  int n = 0;
  std::vector<Face_index> lower, upper; // per square, index i + (n-1) * j

  explicit Grid(int vertices_per_side) : n(vertices_per_side)
  {
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) mesh.add_vertex(Point_3(i, j, 0));
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i) {
        lower.push_back(mesh.add_face(vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)));
        upper.push_back(mesh.add_face(vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)));
      }
    uv = mesh.add_property_map<Halfedge_index, Point_2>("h:uv", Point_2(0, 0)).first;
    set_uv([](const Point_3& p, Face_index) { return Point_2(p.x(), p.y()); });
  }

  Vertex_index vertex(int i, int j) const { return Vertex_index(Mesh::size_type(i + n * j)); }
  Face_index lower_face(int i, int j) const { return lower[std::size_t(i + (n - 1) * j)]; }
  Face_index upper_face(int i, int j) const { return upper[std::size_t(i + (n - 1) * j)]; }

  // uv of every corner from the 3D point of the vertex and the face
  void set_uv(const std::function<Point_2(const Point_3&, Face_index)>& f)
  {
    for (Face_index face : mesh.faces())
      for (Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(face), mesh))
        uv[h] = f(mesh.point(mesh.target(h)), face);
  }

  // the corner of vertex (i, j) in face f
  Halfedge_index corner(Face_index f, int i, int j) const
  {
    for (Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
      if (mesh.target(h) == vertex(i, j)) return h;
    ADD_FAILURE() << "vertex (" << i << ", " << j << ") is not in face " << std::size_t(f);
    return Halfedge_index();
  }

  // the edge between vertices (i0, j0) and (i1, j1)
  Mesh::Edge_index edge(int i0, int j0, int i1, int j1) const
  {
    const Halfedge_index h = mesh.halfedge(vertex(i0, j0), vertex(i1, j1));
    EXPECT_NE(h, Mesh::null_halfedge());
    return mesh.edge(h);
  }

  // the angle sums of the flat grid: π/2 at the four corners, π on the sides, 2π inside
  std::vector<double> flat_targets() const
  {
    std::vector<double> targets(mesh.num_vertices());
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int sides = (i == 0 || i == n - 1) + (j == 0 || j == n - 1);
        targets[std::size_t(vertex(i, j))] = sides == 2 ? pi / 2 : sides == 1 ? pi : 2 * pi;
      }
    return targets;
  }

  Options flat_options() const
  {
    Options options;
    options.target_cone_angles = flat_targets();
    return options;
  }
};

Point_2 rotate(const Point_2& p, double angle)
{
  const double c = std::cos(angle), s = std::sin(angle);
  return Point_2(c * p.x() - s * p.y(), s * p.x() + c * p.y());
}

// The unit cube (8 vertices, 6 squares split into 12 triangles, outward orientation) and a uv per
// corner from the cross-shaped net: the top square in the middle, the four sides around it and the
// bottom below the front.
struct Cube_net
{
  Mesh mesh;
  UV_map uv;
  std::vector<std::size_t> square_of_face;

  Cube_net()
  {
    for (int k = 0; k < 8; ++k) {
      static const int xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      mesh.add_vertex(Point_3(xy[k % 4][0], xy[k % 4][1], k / 4));
    }
    // counter-clockwise seen from outside
    const std::array<std::array<int, 4>, 6> squares = {{{4, 5, 6, 7},   // top (z = 1)
                                                        {0, 1, 5, 4},   // front (y = 0)
                                                        {1, 2, 6, 5},   // right (x = 1)
                                                        {2, 3, 7, 6},   // back (y = 1)
                                                        {0, 4, 7, 3},   // left (x = 0)
                                                        {0, 3, 2, 1}}}; // bottom (z = 0)
    // Unfold: the top keeps its xy; every other square is attached across an edge it shares with a
    // square already laid out (the front, right, back and left to the top, the bottom to the front).
    std::vector<std::map<int, Point_2>> layout(6);
    layout[0] = {{4, Point_2(0, 0)}, {5, Point_2(1, 0)}, {6, Point_2(1, 1)}, {7, Point_2(0, 1)}};
    const std::array<std::pair<std::size_t, std::size_t>, 5> attach = {{{1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 1}}};
    for (const auto& [square, parent] : attach) {
      const std::array<int, 4>& q = squares[square];
      bool placed = false;
      for (int k = 0; k < 4 && !placed; ++k) {
        const int a = q[std::size_t(k)], b = q[std::size_t((k + 1) % 4)];
        if (!layout[parent].count(a) || !layout[parent].count(b)) continue;
        // The square lies to the left of its counter-clockwise edge a -> b.
        const Point_2 pa = layout[parent].at(a), pb = layout[parent].at(b);
        const double dx = pb.x() - pa.x(), dy = pb.y() - pa.y();
        layout[square][a] = pa;
        layout[square][b] = pb;
        layout[square][q[std::size_t((k + 2) % 4)]] = Point_2(pb.x() - dy, pb.y() + dx);
        layout[square][q[std::size_t((k + 3) % 4)]] = Point_2(pa.x() - dy, pa.y() + dx);
        placed = true;
      }
      EXPECT_TRUE(placed) << "square " << square;
    }
    for (std::size_t s = 0; s < 6; ++s) {
      const std::array<int, 4>& q = squares[s];
      auto v = [&](std::size_t k) { return Vertex_index(Mesh::size_type(q[k])); };
      for (const Face_index f : {mesh.add_face(v(0), v(1), v(2)), mesh.add_face(v(0), v(2), v(3))}) {
        EXPECT_NE(f, Mesh::null_face());
        square_of_face.resize((std::max)(square_of_face.size(), std::size_t(f) + 1));
        square_of_face[std::size_t(f)] = s;
      }
    }
    uv = mesh.add_property_map<Halfedge_index, Point_2>("h:uv", Point_2(0, 0)).first;
    for (Face_index f : mesh.faces())
      for (Halfedge_index h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
        uv[h] = layout[square_of_face[std::size_t(f)]].at(int(std::size_t(mesh.target(h))));
  }
};

} // namespace

TEST(Validation, FlatGridIsValid)
{
  Grid grid(4);
  const PP::Parameterization_validation r = PP::validate_parameterization(grid.mesh, grid.uv, grid.flat_options());
  EXPECT_EQ(r.faces, 18u);
  EXPECT_EQ(r.inverted, 0u);
  EXPECT_EQ(r.degenerate, 0u);
  EXPECT_EQ(r.non_finite_uv, 0u);
  EXPECT_EQ(r.interior_edges, 21u);
  EXPECT_EQ(r.seam_edges, 0u);
  EXPECT_EQ(r.max_seam_angle_error, 0.);
  EXPECT_EQ(r.max_seam_length_error, 0.);
  EXPECT_EQ(r.vertices, 16u);
  EXPECT_LE(r.max_cone_error, 1e-14);
  EXPECT_EQ(r.cone_violations, 0u);
  EXPECT_EQ(r.feature_edges, 0u);
  EXPECT_NEAR(r.min_uv_angle, pi / 4, 1e-15);
  EXPECT_DOUBLE_EQ(r.tolerance, 1e-10);
  EXPECT_TRUE(r.valid);
  EXPECT_TRUE(r.is_valid(1e-14));
}

TEST(Validation, FlatGridWithDefaultTargetsMissesTheCorners)
{
  // By default a boundary vertex should have angle π; the four corners of the square have π/2.
  // (No flat disk meets these defaults: its boundary turns by 2π in all.)
  Grid grid(4);
  const PP::Parameterization_validation r = PP::validate_parameterization(grid.mesh, grid.uv);
  EXPECT_NEAR(r.max_cone_error, pi / 2, 1e-14);
  EXPECT_EQ(r.cone_violations, 4u);
  const std::size_t v = r.max_cone_error_vertex;
  EXPECT_TRUE(v == std::size_t(grid.vertex(0, 0)) || v == std::size_t(grid.vertex(3, 0)) ||
              v == std::size_t(grid.vertex(0, 3)) || v == std::size_t(grid.vertex(3, 3)))
      << "vertex " << v;
  EXPECT_EQ(r.inverted, 0u);
  EXPECT_EQ(r.seam_edges, 0u);
  EXPECT_FALSE(r.valid);
  // The same targets given as a function.
  Options options;
  const std::vector<double> targets = grid.flat_targets();
  options.target_cone_angle = [&](Vertex_index u) { return targets[std::size_t(u)]; };
  EXPECT_TRUE(PP::validate_parameterization(grid.mesh, grid.uv, options).valid);
}

TEST(Validation, CubeNetHasEightThreeQuarterCones)
{
  Cube_net cube;
  ASSERT_EQ(cube.mesh.number_of_faces(), 12u);
  ASSERT_EQ(cube.mesh.number_of_edges(), 18u);
  Options options;
  options.target_cone_angle = [](Vertex_index) { return 3 * pi / 2; };
  const PP::Parameterization_validation r = PP::validate_parameterization(cube.mesh, cube.uv, options);
  EXPECT_EQ(r.faces, 12u);
  EXPECT_EQ(r.inverted, 0u);
  EXPECT_EQ(r.degenerate, 0u);
  EXPECT_EQ(r.interior_edges, 18u);
  // 12 cube edges, 5 of them folds of the net; the 7 others are cut.
  EXPECT_EQ(r.seam_edges, 7u);
  EXPECT_EQ(r.max_seam_angle_error, 0.);
  EXPECT_EQ(r.max_seam_length_error, 0.);
  EXPECT_EQ(r.seam_rotation_violations, 0u);
  EXPECT_EQ(r.seam_length_violations, 0u);
  EXPECT_EQ(r.vertices, 8u);
  EXPECT_LE(r.max_cone_error, 1e-14);
  EXPECT_NEAR(r.min_uv_angle, pi / 4, 1e-15);
  EXPECT_TRUE(r.valid);

  // The net's cube edges are also iso-lines: as features they are aligned, the diagonals are not.
  options.is_feature_edge = [&](Mesh::Edge_index e) {
    const Point_3 &p = cube.mesh.point(cube.mesh.vertex(e, 0)), &q = cube.mesh.point(cube.mesh.vertex(e, 1));
    return CGAL::squared_distance(p, q) == 1.;
  };
  const PP::Parameterization_validation with_features = PP::validate_parameterization(cube.mesh, cube.uv, options);
  EXPECT_EQ(with_features.feature_edges, 12u);
  EXPECT_EQ(with_features.max_feature_alignment_error, 0.);
  EXPECT_TRUE(with_features.valid);

  // With the default target 2π the angle sum 3π/2 is π/2 short at each corner.
  const PP::Parameterization_validation flat = PP::validate_parameterization(cube.mesh, cube.uv);
  EXPECT_NEAR(flat.max_cone_error, pi / 2, 1e-14);
  EXPECT_EQ(flat.cone_violations, 8u);
  EXPECT_EQ(flat.seam_edges, 7u);
  EXPECT_FALSE(flat.valid);
}

TEST(Validation, PerturbedCornerBreaksTwoSeams)
{
  // Move A = (1, 1) by (0, -1e-3) in the lower face A, B = (2, 1), C = (2, 2) of square (1, 1).
  Grid grid(4);
  const double eps = 1e-3;
  const Face_index f = grid.lower_face(1, 1);
  const Halfedge_index a = grid.corner(f, 1, 1);
  grid.uv[a] = Point_2(1, 1 - eps);
  const PP::Parameterization_validation r = PP::validate_parameterization(grid.mesh, grid.uv, grid.flat_options());
  // AB now turns by atan(eps) and grows by hypot(1, eps) - 1; AC turns by π/4 - atan(1 / (1 + eps))
  // and grows by hypot(1, 1 + eps) - √2.
  EXPECT_EQ(r.seam_edges, 2u);
  EXPECT_NEAR(r.max_seam_angle_error, std::atan(eps), 1e-13);
  EXPECT_NEAR(r.max_seam_angle_error, 1e-3, 1e-9);
  EXPECT_NEAR(r.max_seam_length_error, std::hypot(1., 1. + eps) - std::sqrt(2.), 1e-13);
  EXPECT_NEAR(r.max_seam_length_error, 7.072834695e-4, 1e-12);
  EXPECT_EQ(r.max_seam_error_edge, std::size_t(grid.edge(1, 1, 2, 1)));
  EXPECT_EQ(r.seam_rotation_violations, 2u);
  EXPECT_EQ(r.seam_length_violations, 2u);
  EXPECT_EQ(r.inverted, 0u);
  EXPECT_EQ(r.degenerate, 0u);
  EXPECT_GT(r.max_cone_error, 1e-4);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(r.is_valid(1e-2));
}

TEST(Validation, SwappedCornersInvertOneFace)
{
  Grid grid(4);
  const Face_index f = grid.lower_face(1, 1);
  const Halfedge_index a = grid.corner(f, 1, 1), b = grid.corner(f, 2, 1);
  std::swap(grid.uv[a], grid.uv[b]);
  const PP::Parameterization_validation r = PP::validate_parameterization(grid.mesh, grid.uv, grid.flat_options());
  EXPECT_EQ(r.inverted, 1u);
  EXPECT_EQ(r.degenerate, 0u);
  // The inverted face's corners have negative signed angles: -π/2 at A (now at (2, 1)), -π/4 at B.
  EXPECT_NEAR(r.min_uv_angle, -pi / 2, 1e-15);
  // A's sum loses π/4 and gains -π/2, B's loses π/2 and gains -π/4: both are 3π/4 short.
  EXPECT_NEAR(r.max_cone_error, 3 * pi / 4, 1e-14);
  EXPECT_EQ(r.cone_violations, 3u); // A, B and C (C: π/4 -> -π/4)
  EXPECT_EQ(r.seam_edges, 3u);
  EXPECT_FALSE(r.valid);
}

TEST(Validation, CollinearCornersMakeOneDegenerateFace)
{
  Grid grid(4);
  const Face_index f = grid.lower_face(1, 1);
  grid.uv[grid.corner(f, 2, 2)] = Point_2(1.5, 1); // on the line through A = (1, 1) and B = (2, 1)
  const PP::Parameterization_validation r = PP::validate_parameterization(grid.mesh, grid.uv, grid.flat_options());
  EXPECT_EQ(r.degenerate, 1u);
  EXPECT_EQ(r.inverted, 0u);
  EXPECT_EQ(r.min_uv_angle, 0.); // the corners are 0, 0 and π (not -π)
  EXPECT_FALSE(r.valid);
}

TEST(Validation, NearlyCollinearCornersAreDecidedExactly)
{
  // Three points on the line y = x, then the third moved by one ulp to either side of it.
  Grid grid(4);
  const Face_index f = grid.lower_face(1, 1);
  const Halfedge_index a = grid.corner(f, 1, 1), b = grid.corner(f, 2, 1), c = grid.corner(f, 2, 2);
  grid.uv[a] = Point_2(0.5, 0.5);
  grid.uv[b] = Point_2(12, 12);
  grid.uv[c] = Point_2(24, 24);
  const PP::Parameterization_validation r = PP::validate_parameterization(grid.mesh, grid.uv, grid.flat_options());
  EXPECT_EQ(r.degenerate, 1u);
  EXPECT_EQ(r.inverted, 0u);
  grid.uv[c] = Point_2(24, std::nextafter(24., 25.));
  const PP::Parameterization_validation above = PP::validate_parameterization(grid.mesh, grid.uv, grid.flat_options());
  EXPECT_EQ(above.degenerate, 0u);
  EXPECT_EQ(above.inverted, 0u); // c above the line y = x: counter-clockwise
  EXPECT_GE(above.min_uv_angle, 0.); // the flat corner at b is just below π, not near -π
  grid.uv[c] = Point_2(24, std::nextafter(24., 23.));
  const PP::Parameterization_validation below = PP::validate_parameterization(grid.mesh, grid.uv, grid.flat_options());
  EXPECT_EQ(below.degenerate, 0u);
  EXPECT_EQ(below.inverted, 1u);
  EXPECT_NEAR(below.min_uv_angle, -pi, 1e-9);
}

TEST(Validation, FeatureEdgesOfARotatedGridAreMisaligned)
{
  Grid grid(4);
  // A horizontal interior edge and a vertical boundary edge, through CGAL's e:is_feature property.
  auto is_feature = get(CGAL::edge_is_feature, grid.mesh);
  put(is_feature, grid.edge(1, 1, 2, 1), true);
  put(is_feature, grid.edge(0, 0, 0, 1), true);
  Options options = grid.flat_options();
  options.is_feature_edge = PP::feature_edge_predicate(std::as_const(grid.mesh));
  ASSERT_TRUE(bool(options.is_feature_edge));

  const PP::Parameterization_validation aligned = PP::validate_parameterization(grid.mesh, grid.uv, options);
  EXPECT_EQ(aligned.feature_edges, 2u);
  EXPECT_EQ(aligned.max_feature_alignment_error, 0.);
  EXPECT_EQ(aligned.misaligned_feature_edges, 0u);
  EXPECT_TRUE(aligned.valid);

  grid.set_uv([](const Point_3& p, Face_index) { return rotate(Point_2(p.x(), p.y()), 0.1); });
  const PP::Parameterization_validation r = PP::validate_parameterization(grid.mesh, grid.uv, options);
  EXPECT_EQ(r.feature_edges, 2u);
  EXPECT_NEAR(r.max_feature_alignment_error, 0.1, 1e-12);
  // the same check through named parameters: the feature map, and a tolerance above the rotation
  const PP::Parameterization_validation named = PP::validate_parameterization(
    grid.mesh, grid.uv, PP::parameters::cone_angles(options.target_cone_angles, CGAL::parameters::edge_is_constrained_map(is_feature)));
  EXPECT_EQ(named.feature_edges, 2u);
  EXPECT_EQ(named.max_feature_alignment_error, r.max_feature_alignment_error);
  EXPECT_EQ(named.misaligned_feature_edges, 2u);
  const PP::Parameterization_validation tolerant = PP::validate_parameterization(
    grid.mesh, grid.uv,
    PP::parameters::cone_angles(options.target_cone_angles,
                                CGAL::parameters::edge_is_constrained_map(is_feature).accuracy(0.2)));
  EXPECT_EQ(tolerant.misaligned_feature_edges, 0u);
  EXPECT_TRUE(tolerant.valid);
  EXPECT_EQ(r.misaligned_feature_edges, 2u);
  EXPECT_EQ(r.seam_edges, 0u);
  EXPECT_EQ(r.inverted, 0u);
  EXPECT_LE(r.max_cone_error, 1e-14);
  EXPECT_FALSE(r.valid);

  // A diagonal is π/4 + 0.1 from the u axis, π/4 - 0.1 from the v axis.
  put(is_feature, grid.edge(1, 1, 2, 2), true);
  const PP::Parameterization_validation diagonal = PP::validate_parameterization(grid.mesh, grid.uv, options);
  EXPECT_EQ(diagonal.feature_edges, 3u);
  EXPECT_NEAR(diagonal.max_feature_alignment_error, pi / 4 - 0.1, 1e-12);
  EXPECT_EQ(diagonal.max_feature_alignment_error_edge, std::size_t(grid.edge(1, 1, 2, 2)));
}

TEST(Validation, MeshWithoutFeaturePropertyHasNoPredicate)
{
  const Grid grid(3);
  EXPECT_FALSE(bool(PP::feature_edge_predicate(grid.mesh)));
}

TEST(Validation, QuarterTurnSeamsPass)
{
  // The last column of squares (x in [2, 3]) is rotated exactly and translated by whole numbers.
  Grid grid(4);
  auto in_last_column = [&](Face_index f) {
    for (int j = 0; j < 3; ++j)
      if (f == grid.lower_face(2, j) || f == grid.upper_face(2, j)) return true;
    return false;
  };
  const std::array<std::function<Point_2(const Point_2&)>, 3> turns = {
      [](const Point_2& p) { return Point_2(10 - p.y(), p.x()); },      // π/2
      [](const Point_2& p) { return Point_2(20 - p.x(), 20 - p.y()); }, // π
      [](const Point_2& p) { return Point_2(p.y() - 7, 3 - p.x()); }};  // -π/2
  for (const auto& turn : turns) {
    grid.set_uv([&](const Point_3& p, Face_index f) {
      const Point_2 q(p.x(), p.y());
      return in_last_column(f) ? turn(q) : q;
    });
    const PP::Parameterization_validation r = PP::validate_parameterization(grid.mesh, grid.uv, grid.flat_options());
    EXPECT_EQ(r.seam_edges, 3u);
    EXPECT_EQ(r.max_seam_angle_error, 0.);
    EXPECT_EQ(r.max_seam_length_error, 0.);
    EXPECT_EQ(r.seam_rotation_violations, 0u);
    EXPECT_EQ(r.inverted, 0u);
    EXPECT_LE(r.max_cone_error, 1e-14);
    EXPECT_TRUE(r.valid);
  }
}

TEST(Validation, SmallSeamRotationIsCaught)
{
  Grid grid(4);
  auto in_last_column = [&](Face_index f) {
    for (int j = 0; j < 3; ++j)
      if (f == grid.lower_face(2, j) || f == grid.upper_face(2, j)) return true;
    return false;
  };
  for (const double angle : {0.01, pi / 2 + 0.01, -0.01}) {
    grid.set_uv([&](const Point_3& p, Face_index f) {
      const Point_2 q(p.x(), p.y());
      if (!in_last_column(f)) return q;
      const Point_2 r = rotate(q, angle);
      return Point_2(r.x() + 5, r.y());
    });
    const PP::Parameterization_validation r = PP::validate_parameterization(grid.mesh, grid.uv, grid.flat_options());
    EXPECT_EQ(r.seam_edges, 3u) << angle;
    EXPECT_NEAR(r.max_seam_angle_error, 0.01, 1e-12) << angle;
    EXPECT_LE(r.max_seam_length_error, 1e-14) << angle;
    EXPECT_EQ(r.seam_rotation_violations, 3u) << angle;
    EXPECT_EQ(r.seam_length_violations, 0u) << angle;
    EXPECT_LE(r.max_cone_error, 1e-14) << angle;
    EXPECT_FALSE(r.valid) << angle;
    EXPECT_TRUE(r.is_valid(0.011)) << angle;
  }
}

TEST(Validation, NonFiniteUvIsCountedAndItsFaceSkipped)
{
  Grid grid(4);
  const Face_index f = grid.lower_face(1, 1);
  grid.uv[grid.corner(f, 2, 1)] = Point_2(std::numeric_limits<double>::quiet_NaN(), 1);
  const PP::Parameterization_validation r = PP::validate_parameterization(grid.mesh, grid.uv, grid.flat_options());
  EXPECT_EQ(r.non_finite_uv, 1u);
  EXPECT_EQ(r.faces, 18u);
  EXPECT_EQ(r.inverted, 0u);
  EXPECT_EQ(r.degenerate, 0u);
  EXPECT_EQ(r.interior_edges, 21u - 3u); // the face's three edges are interior
  EXPECT_EQ(r.vertices, 16u - 3u);
  EXPECT_EQ(r.seam_edges, 0u);
  EXPECT_LE(r.max_cone_error, 1e-14);
  EXPECT_FALSE(r.valid);
}

TEST(Validation, RejectsPolygonsAndInconsistentOptions)
{
  Mesh quad;
  const Vertex_index v0 = quad.add_vertex(Point_3(0, 0, 0)), v1 = quad.add_vertex(Point_3(1, 0, 0)),
                     v2 = quad.add_vertex(Point_3(1, 1, 0)), v3 = quad.add_vertex(Point_3(0, 1, 0));
  quad.add_face(v0, v1, v2, v3);
  const UV_map uv = quad.add_property_map<Halfedge_index, Point_2>("h:uv", Point_2(0, 0)).first;
  EXPECT_THROW(PP::validate_parameterization(quad, uv), std::invalid_argument);

  Grid grid(3);
  Options both = grid.flat_options();
  both.target_cone_angle = [](Vertex_index) { return 2 * pi; };
  EXPECT_THROW(PP::validate_parameterization(grid.mesh, grid.uv, both), std::invalid_argument);
  Options short_vector;
  short_vector.target_cone_angles.assign(3, 2 * pi);
  EXPECT_THROW(PP::validate_parameterization(grid.mesh, grid.uv, short_vector), std::invalid_argument);
}

TEST(Validation, EmptyMeshIsTriviallyValid)
{
  const Mesh mesh;
  const PP::Parameterization_validation r =
      PP::validate_parameterization(mesh, CGAL::Constant_property_map<Halfedge_index, Point_2>(Point_2(0, 0)));
  EXPECT_EQ(r.faces, 0u);
  EXPECT_EQ(r.max_cone_error_vertex, PP::Parameterization_validation::no_element);
  EXPECT_EQ(r.min_uv_angle, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(r.valid);
}

// measure_distortion(): an isometry, also scaled and rotated, has energy 4 everywhere; the stretch
// u = s x, v = y has singular values (sqrt s, 1/sqrt s) after the area normalization by 1/sqrt s,
// so energy s + 1/s + 1/s + s and conformal distortion s on all of the area.
TEST(Validation, DistortionOfIsometricAndStretchedMaps)
{
  Grid grid(5);
  const PP::Distortion_statistics identity = PP::measure_distortion(grid.mesh, grid.uv);
  EXPECT_EQ(identity.faces, 32u);
  EXPECT_NEAR(identity.symmetric_dirichlet_mean, 4., 1e-12);
  EXPECT_NEAR(identity.symmetric_dirichlet_p99, 4., 1e-12);
  EXPECT_NEAR(identity.symmetric_dirichlet_max, 4., 1e-12);
  EXPECT_NEAR(identity.conformal_max, 1., 1e-12);
  EXPECT_EQ(identity.conformal_above_2_share, 0.);
  EXPECT_NEAR(identity.uv_scale, 1., 1e-15);

  // a similarity: the uv scale is free, so the energy stays 4
  grid.set_uv([](const Point_3& p, Face_index) { return Point_2(3 * (0.6 * p.x() - 0.8 * p.y()), 3 * (0.8 * p.x() + 0.6 * p.y())); });
  const PP::Distortion_statistics similar = PP::measure_distortion(grid.mesh, grid.uv);
  EXPECT_NEAR(similar.symmetric_dirichlet_max, 4., 1e-12);
  EXPECT_NEAR(similar.uv_scale, 1. / 3, 1e-15);

  // u = 3x, v = y: after the area normalization sigma = (sqrt 3, 1/sqrt 3)
  grid.set_uv([](const Point_3& p, Face_index) { return Point_2(3 * p.x(), p.y()); });
  const PP::Distortion_statistics stretched = PP::measure_distortion(grid.mesh, grid.uv);
  const double expected = 3 + 1. / 3 + 1. / 3 + 3;
  EXPECT_NEAR(stretched.symmetric_dirichlet_mean, expected, 1e-12);
  EXPECT_NEAR(stretched.symmetric_dirichlet_p99, expected, 1e-12);
  EXPECT_NEAR(stretched.conformal_max, 3., 1e-12);
  EXPECT_NEAR(stretched.conformal_above_2_share, 1., 1e-15);
}

// The 99th percentile is area-weighted: one stretched face out of 32 (1/32 of the area, above 1%)
// sets it, and an inverted face gives an infinite maximum.
TEST(Validation, DistortionPercentileAndInvertedFace)
{
  Grid grid(5);
  const Face_index stretched = grid.lower_face(1, 1);
  grid.set_uv([stretched](const Point_3& p, Face_index f) {
    return f == stretched ? Point_2(p.x(), 1 + 4 * (p.y() - 1)) : Point_2(p.x(), p.y());
  });
  const PP::Distortion_statistics one = PP::measure_distortion(grid.mesh, grid.uv);
  EXPECT_GT(one.symmetric_dirichlet_p99, 4.5);
  EXPECT_NEAR(one.symmetric_dirichlet_p99, one.symmetric_dirichlet_max, 1e-12);
  EXPECT_LT(one.symmetric_dirichlet_mean, one.symmetric_dirichlet_p99);
  EXPECT_NEAR(one.conformal_above_2_share, 1. / 32, 1e-12);

  grid.set_uv([stretched](const Point_3& p, Face_index f) {
    return f == stretched ? Point_2(p.x(), 2 - p.y()) : Point_2(p.x(), p.y());
  });
  const PP::Distortion_statistics inverted = PP::measure_distortion(grid.mesh, grid.uv);
  EXPECT_TRUE(std::isinf(inverted.symmetric_dirichlet_max));
  EXPECT_TRUE(std::isinf(inverted.symmetric_dirichlet_mean));
  EXPECT_TRUE(std::isinf(inverted.conformal_max));
}
