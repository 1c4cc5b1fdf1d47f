// Layout stage: simplify_parameterization removes the vertices inserted on input edges wherever the
// uv map stays valid. The refined meshes are built by hand: points inserted on the input edges at
// random parameters, each input face triangulated by random ear clipping, uv per corner from a rule.

#include <CGAL/Penner_parameterization/layout/refined_mesh_property_maps.h>
#include <CGAL/Penner_parameterization/layout/simplify_parameterization.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace PP = CGAL::Penner_parameterization;
using K = CGAL::Epick;
using Point_3 = K::Point_3;
using Point_2 = K::Point_2;
using Vector_3 = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point_3>;
using Names = PP::Refined_mesh_property_names;
constexpr std::size_t no_index = Names::no_index;

namespace {

// Where a refined vertex sits on the input mesh: an input vertex, or inside an input edge.
struct Carrier
{
  bool on_vertex;
  std::size_t index;
};

// uv of a vertex in input face f. An input vertex a is passed as (a, a, 0); a point inserted on the
// input edge (a,b) of f, at parameter t from a to b, as (a, b, t).
using Uv_rule = std::function<Point_2(std::size_t f, std::size_t a, std::size_t b, double t, const Point_3& p)>;

struct Refined
{
  Mesh input;                                                   // the coarse mesh; its indices are the input indices
  std::vector<bool> input_feature;                              // per input edge
  Mesh mesh;                                                    // the refined mesh
  std::vector<Point_3> points;                                  // by test id
  std::vector<Carrier> carriers;                                // by test id
  std::map<std::pair<std::size_t, std::size_t>, Point_2> uv;   // (input face, test id) -> uv
};

const char* test_id_name = "v:test_id";

Mesh::Property_map<Mesh::Vertex_index, std::size_t> test_ids(Mesh& mesh)
{
  return mesh.add_property_map<Mesh::Vertex_index, std::size_t>(test_id_name, no_index).first;
}

Point_2 lerp(const Point_2& a, const Point_2& b, double t)
{
  return Point_2((1 - t) * a.x() + t * b.x(), (1 - t) * a.y() + t * b.y());
}

Point_3 lerp(const Point_3& a, const Point_3& b, double t)
{
  return Point_3((1 - t) * a.x() + t * b.x(), (1 - t) * a.y() + t * b.y(), (1 - t) * a.z() + t * b.z());
}

// A polygon vertex may be cut off as an ear if its triangle is positive and holds no other polygon
// vertex, both in uv and in the face's reference coordinates (which keeps it non-degenerate in 3D).
bool is_ear(const std::vector<Point_2>& ps, std::size_t i)
{
  const std::size_t n = ps.size();
  const Point_2 &a = ps[(i + n - 1) % n], &b = ps[i], &c = ps[(i + 1) % n];
  if (CGAL::orientation(a, b, c) != CGAL::POSITIVE) return false;
  for (std::size_t j = 0; j < n; ++j) {
    if (j == i || j == (i + 1) % n || j == (i + n - 1) % n) continue;
    if (CGAL::orientation(a, b, ps[j]) != CGAL::NEGATIVE && CGAL::orientation(b, c, ps[j]) != CGAL::NEGATIVE &&
        CGAL::orientation(c, a, ps[j]) != CGAL::NEGATIVE)
      return false;
  }
  return true;
}

// The input edge both carriers lie on, or no_index.
std::size_t common_input_edge(const Mesh& input, const Carrier& a, const Carrier& b)
{
  auto endpoint = [&](std::size_t e, std::size_t v) {
    const Mesh::Halfedge_index h = input.halfedge(Mesh::Edge_index(e));
    return std::size_t(input.source(h)) == v || std::size_t(input.target(h)) == v;
  };
  if (a.on_vertex && b.on_vertex) {
    const auto found = CGAL::halfedge(Mesh::Vertex_index(a.index), Mesh::Vertex_index(b.index), input);
    return found.second ? std::size_t(input.edge(found.first)) : no_index;
  }
  if (a.on_vertex) return endpoint(b.index, a.index) ? b.index : no_index;
  if (b.on_vertex) return endpoint(a.index, b.index) ? a.index : no_index;
  return a.index == b.index ? a.index : no_index;
}

// Builds the refined mesh of the input (points, faces): `params[e]` are the parameters, along
// halfedge(e) of the input Surface_mesh, of the points inserted on input edge e.
Refined build(const std::vector<Point_3>& input_points, const std::vector<std::array<std::size_t, 3>>& faces,
              const std::function<std::vector<double>(std::size_t e)>& params, const Uv_rule& uv_rule,
              std::mt19937& rng, const std::function<bool(std::size_t e)>& is_feature = {})
{
  Refined r;
  for (const Point_3& p : input_points) r.input.add_vertex(p);
  for (const auto& f : faces) {
    const Mesh::Face_index face = r.input.add_face(Mesh::Vertex_index(f[0]), Mesh::Vertex_index(f[1]),
                                                   Mesh::Vertex_index(f[2]));
    if (face == Mesh::null_face()) throw std::logic_error("bad input face");
  }
  r.input_feature.assign(r.input.number_of_edges(), false);
  if (is_feature)
    for (std::size_t e = 0; e < r.input.number_of_edges(); ++e) r.input_feature[e] = is_feature(e);

  Mesh& m = r.mesh;
  auto ids = test_ids(m);
  for (std::size_t i = 0; i < input_points.size(); ++i) {
    ids[m.add_vertex(input_points[i])] = i;
    r.points.push_back(input_points[i]);
    r.carriers.push_back({true, i});
  }
  std::vector<std::vector<std::size_t>> edge_points(r.input.number_of_edges());
  std::vector<std::vector<double>> edge_params(r.input.number_of_edges());
  for (Mesh::Edge_index e : r.input.edges()) {
    const Mesh::Halfedge_index h = r.input.halfedge(e);
    edge_params[e] = params(e);
    for (double t : edge_params[e]) {
      const Point_3 p = lerp(r.input.point(r.input.source(h)), r.input.point(r.input.target(h)), t);
      const std::size_t id = r.points.size();
      ids[m.add_vertex(p)] = id;
      r.points.push_back(p);
      r.carriers.push_back({false, std::size_t(e)});
      edge_points[e].push_back(id);
    }
  }

  auto uv = PP::halfedge_uv_map(m);
  auto input_face = PP::face_input_face_map(m);
  const std::array<Point_2, 3> reference = {Point_2(0, 0), Point_2(1, 0), Point_2(0, 1)};
  for (Mesh::Face_index f : r.input.faces()) {
    std::vector<std::size_t> polygon;
    std::vector<Point_2> polygon_uv, polygon_reference;
    std::size_t corner = 0;
    for (Mesh::Halfedge_index h : CGAL::halfedges_around_face(r.input.halfedge(f), r.input)) {
      const std::size_t a = r.input.source(h), b = r.input.target(h);
      const Point_2 ra = reference[corner], rb = reference[(corner + 1) % 3];
      polygon.push_back(a);
      polygon_uv.push_back(uv_rule(f, a, a, 0., r.points[a]));
      polygon_reference.push_back(ra);
      // An Edge_index made by edge(h) remembers h; rebuild it from its index to get halfedge(e).
      const Mesh::Edge_index e(std::size_t(r.input.edge(h)));
      const bool forward = r.input.halfedge(e) == h;
      const std::size_t n = edge_points[e].size();
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t j = forward ? k : n - 1 - k;
        const double t = forward ? edge_params[e][j] : 1. - edge_params[e][j];
        const std::size_t id = edge_points[e][j];
        polygon.push_back(id);
        polygon_uv.push_back(uv_rule(f, a, b, t, r.points[id]));
        polygon_reference.push_back(lerp(ra, rb, t));
      }
      ++corner;
    }
    for (std::size_t i = 0; i < polygon.size(); ++i) r.uv[{std::size_t(f), polygon[i]}] = polygon_uv[i];

    auto add_triangle = [&](std::size_t i0, std::size_t i1, std::size_t i2) {
      const std::array<std::size_t, 3> corners = {polygon[i0], polygon[i1], polygon[i2]};
      const Mesh::Face_index face =
          m.add_face(Mesh::Vertex_index(corners[0]), Mesh::Vertex_index(corners[1]), Mesh::Vertex_index(corners[2]));
      if (face == Mesh::null_face()) throw std::logic_error("add_face failed");
      input_face[face] = f;
      for (Mesh::Halfedge_index h : CGAL::halfedges_around_face(m.halfedge(face), m))
        uv[h] = r.uv.at({std::size_t(f), std::size_t(m.target(h))});
    };
    // Random ear clipping.
    while (polygon.size() > 3) {
      std::vector<std::size_t> ears;
      for (std::size_t i = 0; i < polygon.size(); ++i)
        if (is_ear(polygon_uv, i) && is_ear(polygon_reference, i) &&
            common_input_edge(r.input, r.carriers[polygon[(i + polygon.size() - 1) % polygon.size()]],
                              r.carriers[polygon[(i + 1) % polygon.size()]]) == no_index)
          ears.push_back(i);
      if (ears.empty()) throw std::logic_error("no ear");
      const std::size_t i = ears[std::uniform_int_distribution<std::size_t>(0, ears.size() - 1)(rng)];
      const std::size_t n = polygon.size();
      add_triangle((i + n - 1) % n, i, (i + 1) % n);
      polygon.erase(polygon.begin() + std::ptrdiff_t(i));
      polygon_uv.erase(polygon_uv.begin() + std::ptrdiff_t(i));
      polygon_reference.erase(polygon_reference.begin() + std::ptrdiff_t(i));
    }
    if (CGAL::orientation(polygon_uv[0], polygon_uv[1], polygon_uv[2]) != CGAL::POSITIVE)
      throw std::logic_error("last triangle is not positive in uv");
    add_triangle(0, 1, 2);
  }

  auto input_vertex = PP::vertex_input_vertex_map(m);
  for (Mesh::Vertex_index v : m.vertices()) input_vertex[v] = r.carriers[ids[v]].on_vertex ? ids[v] : no_index;
  auto input_edge = PP::edge_input_edge_map(m);
  auto feature = get(CGAL::edge_is_feature, m);
  for (Mesh::Edge_index e : m.edges()) {
    input_edge[e] = no_index;
    put(feature, e, false);
  }
  for (std::size_t e = 0; e < edge_points.size(); ++e) {
    const Mesh::Halfedge_index h = r.input.halfedge(Mesh::Edge_index(e));
    std::vector<std::size_t> chain = {std::size_t(r.input.source(h))};
    chain.insert(chain.end(), edge_points[e].begin(), edge_points[e].end());
    chain.push_back(r.input.target(h));
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      const auto found = CGAL::halfedge(Mesh::Vertex_index(chain[k]), Mesh::Vertex_index(chain[k + 1]), m);
      if (!found.second) throw std::logic_error("missing piece of an input edge");
      input_edge[m.edge(found.first)] = e;
      put(feature, m.edge(found.first), bool(r.input_feature[e]));
    }
  }
  return r;
}

bool carrier_in_face(const Mesh& input, const Carrier& c, std::size_t f)
{
  for (Mesh::Halfedge_index h : CGAL::halfedges_around_face(input.halfedge(Mesh::Face_index(f)), input))
    if (c.on_vertex ? std::size_t(input.target(h)) == c.index : std::size_t(input.edge(h)) == c.index) return true;
  return false;
}

// Every property of the refined mesh against the construction: positions, input indices, feature
// flags, the uv of every corner (unchanged per chart), exact orientations, and the 3D area per input face.
testing::AssertionResult is_consistent(const Refined& r, Mesh& m)
{
  std::ostringstream errors;
  std::size_t count = 0;
  auto fail = [&](const std::string& what) {
    if (count++ < 10) errors << what << "\n";
  };
  if (!CGAL::is_valid_polygon_mesh(m) || !CGAL::is_triangle_mesh(m)) fail("invalid triangle mesh");
  auto ids = test_ids(m);
  auto uv = PP::halfedge_uv_map(m);
  auto input_vertex = PP::vertex_input_vertex_map(m);
  auto input_edge = PP::edge_input_edge_map(m);
  auto input_face = PP::face_input_face_map(m);
  auto feature = get(CGAL::edge_is_feature, m);

  for (Mesh::Vertex_index v : m.vertices()) {
    const std::size_t id = ids[v];
    if (id >= r.points.size()) {
      fail("vertex without test id");
      continue;
    }
    if (m.point(v) != r.points[id]) fail("vertex " + std::to_string(id) + " moved");
    const std::size_t expected = r.carriers[id].on_vertex ? id : no_index;
    if (input_vertex[v] != expected) fail("vertex " + std::to_string(id) + ": wrong input vertex");
    if (!r.carriers[id].on_vertex) {
      std::size_t along = 0;
      for (Mesh::Halfedge_index h : CGAL::halfedges_around_target(m.halfedge(v), m))
        if (input_edge[m.edge(h)] == r.carriers[id].index) ++along;
      if (along != 2) fail("inserted vertex " + std::to_string(id) + " has " + std::to_string(along) + " pieces");
    }
  }
  for (Mesh::Edge_index e : m.edges()) {
    const Mesh::Halfedge_index h = m.halfedge(e);
    const std::size_t expected =
        common_input_edge(r.input, r.carriers[ids[m.source(h)]], r.carriers[ids[m.target(h)]]);
    if (input_edge[e] != expected)
      fail("edge " + std::to_string(ids[m.source(h)]) + "-" + std::to_string(ids[m.target(h)]) + ": input edge " +
           std::to_string(input_edge[e]) + ", expected " + std::to_string(expected));
    const bool expected_feature = expected != no_index && r.input_feature[expected];
    if (get(feature, e) != expected_feature) fail("edge: wrong feature flag");
  }
  std::vector<double> area(r.input.number_of_faces(), 0.);
  for (Mesh::Face_index f : m.faces()) {
    const std::size_t F = input_face[f];
    if (F >= r.input.number_of_faces()) {
      fail("face without input face");
      continue;
    }
    std::vector<Point_2> corner_uv;
    std::vector<Point_3> corner_point;
    for (Mesh::Halfedge_index h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
      const std::size_t id = ids[m.target(h)];
      if (!carrier_in_face(r.input, r.carriers[id], F)) fail("vertex " + std::to_string(id) + " not on its face");
      const auto expected = r.uv.find({F, id});
      if (expected == r.uv.end() || expected->second != uv[h])
        fail("corner uv of vertex " + std::to_string(id) + " changed in input face " + std::to_string(F));
      corner_uv.push_back(uv[h]);
      corner_point.push_back(m.point(m.target(h)));
    }
    if (CGAL::orientation(corner_uv[0], corner_uv[1], corner_uv[2]) != CGAL::POSITIVE) fail("uv triangle not positive");
    if (CGAL::collinear(corner_point[0], corner_point[1], corner_point[2])) fail("degenerate 3D triangle");
    area[F] += std::sqrt(CGAL::squared_area(corner_point[0], corner_point[1], corner_point[2]));
  }
  for (Mesh::Face_index F : r.input.faces()) {
    const Mesh::Halfedge_index h = r.input.halfedge(F);
    const double expected = std::sqrt(CGAL::squared_area(r.input.point(r.input.source(h)), r.input.point(r.input.target(h)),
                                                         r.input.point(r.input.target(r.input.next(h)))));
    if (std::abs(area[F] - expected) > 1e-9 * expected) fail("3D area of input face " + std::to_string(F) + " changed");
  }
  if (count == 0) return testing::AssertionSuccess();
  return testing::AssertionFailure() << count << " problems:\n" << errors.str();
}

std::size_t count_inserted(Mesh& m)
{
  auto input_vertex = PP::vertex_input_vertex_map(m);
  std::size_t n = 0;
  for (Mesh::Vertex_index v : m.vertices())
    if (input_vertex[v] == no_index) ++n;
  return n;
}

// Seam transition of an interior edge: the rotation from the uv vector of the edge in one face to
// the vector in the other, as a number of quarter turns, with its error and the length mismatch.
struct Seam
{
  int quarter_turns;
  double angle_error, length_error;
};

Seam seam_of(Mesh& m, Mesh::Halfedge_index h)
{
  auto uv = PP::halfedge_uv_map(m);
  const Mesh::Halfedge_index o = m.opposite(h);
  // In face(h): uv(source) = uv[prev(h)], uv(target) = uv[h]; in face(o) the other way around.
  const Point_2 a0 = uv[m.prev(h)], b0 = uv[h], a1 = uv[o], b1 = uv[m.prev(o)];
  const double x0 = b0.x() - a0.x(), y0 = b0.y() - a0.y(), x1 = b1.x() - a1.x(), y1 = b1.y() - a1.y();
  const double angle = std::atan2(x0 * y1 - y0 * x1, x0 * x1 + y0 * y1);
  const double k = std::round(angle / (CGAL_PI / 2));
  return {int(((long(k) % 4) + 4) % 4), std::abs(angle - k * CGAL_PI / 2),
          std::abs(std::hypot(x0, y0) - std::hypot(x1, y1))};
}

// Planar n x n grid of unit squares, each cut by a diagonal (alternating).
void grid(std::size_t n, std::vector<Point_3>& points, std::vector<std::array<std::size_t, 3>>& faces)
{
  for (std::size_t j = 0; j <= n; ++j)
    for (std::size_t i = 0; i <= n; ++i) points.emplace_back(double(i), double(j), 0.);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      if ((i + j) % 2 == 0) {
        faces.push_back({a, b, c});
        faces.push_back({a, c, d});
      } else {
        faces.push_back({a, b, d});
        faces.push_back({b, c, d});
      }
    }
}

// 0 to `most` sorted random parameters in (0.05, 0.95).
std::function<std::vector<double>(std::size_t)> random_params(std::mt19937& rng, std::size_t most)
{
  return [&rng, most](std::size_t) {
    const std::size_t k = std::uniform_int_distribution<std::size_t>(0, most)(rng);
    std::vector<double> ts;
    for (std::size_t i = 0; i < k; ++i) ts.push_back(std::uniform_real_distribution<double>(0.05, 0.95)(rng));
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    return ts;
  };
}

Uv_rule global_uv(const std::function<Point_2(const Point_3&)>& map)
{
  return [map](std::size_t, std::size_t, std::size_t, double, const Point_3& p) { return map(p); };
}

// The unit cube, each square cut in two, with one chart per square: an isometry onto a unit square
// placed at its own offset in uv. Every cube edge is a seam; its rotation depends on the frames.
struct Cube
{
  std::vector<Point_3> points;
  std::vector<std::array<std::size_t, 3>> faces;
  std::vector<std::array<Vector_3, 3>> frames; // per input face: origin (as a vector), e1, e2
  std::vector<Point_2> offsets;                // per input face

  Cube()
  {
    const Vector_3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1), o(0, 0, 0);
    // origin, e1, e2 with e1 x e2 the outward normal.
    const std::array<std::array<Vector_3, 3>, 6> squares = {{{x, y, z}, {o, z, y}, {y, z, x},
                                                             {o, x, z}, {z, x, y}, {o, y, x}}};
    std::map<std::array<double, 3>, std::size_t> index;
    auto vertex = [&](const Vector_3& p) {
      const std::array<double, 3> key = {p.x(), p.y(), p.z()};
      const auto it = index.find(key);
      if (it != index.end()) return it->second;
      index[key] = points.size();
      points.emplace_back(p.x(), p.y(), p.z());
      return points.size() - 1;
    };
    for (std::size_t s = 0; s < squares.size(); ++s) {
      const auto& q = squares[s];
      const std::size_t c0 = vertex(q[0]), c1 = vertex(q[0] + q[1]), c2 = vertex(q[0] + q[1] + q[2]),
                        c3 = vertex(q[0] + q[2]);
      faces.push_back({c0, c1, c2});
      faces.push_back({c0, c2, c3});
      for (int k = 0; k < 2; ++k) {
        frames.push_back(q);
        offsets.emplace_back(3. * double(s), 0.5 * double(s));
      }
    }
  }

  Point_2 chart(std::size_t f, const Point_3& p) const
  {
    const Vector_3 d = p - CGAL::ORIGIN - frames[f][0];
    return Point_2(offsets[f].x() + d * frames[f][1], offsets[f].y() + d * frames[f][2]);
  }
};

} // namespace

// (a) uv = xy: every inserted point can go; the result is the input triangulation.
TEST(LayoutSimplification, IdentityUvRemovesEverything)
{
  for (unsigned seed = 1; seed <= 300; ++seed) {
    std::mt19937 rng(seed);
    std::vector<Point_3> points;
    std::vector<std::array<std::size_t, 3>> faces;
    grid(3, points, faces);
    Refined r = build(points, faces, random_params(rng, 3),
                      global_uv([](const Point_3& p) { return Point_2(p.x(), p.y()); }), rng);
    ASSERT_TRUE(is_consistent(r, r.mesh)) << "construction, seed " << seed;
    const std::size_t inserted = count_inserted(r.mesh);
    const PP::Simplification_report report = PP::simplify_parameterization(r.mesh);
    EXPECT_EQ(report.inserted_before, inserted);
    EXPECT_EQ(report.removed, inserted);
    EXPECT_EQ(report.inserted_after, 0u) << "seed " << seed;
    EXPECT_EQ(count_inserted(r.mesh), 0u);
    EXPECT_EQ(r.mesh.number_of_faces(), faces.size());
    EXPECT_EQ(r.mesh.number_of_vertices(), points.size());
    EXPECT_FALSE(r.mesh.has_garbage());
    EXPECT_TRUE(is_consistent(r, r.mesh)) << "seed " << seed;
    if (seed == 1)
      std::cout << "grid seed 1: " << report.inserted_before << " inserted, " << report.removed << " removed in "
                << report.passes << " passes, " << r.mesh.number_of_faces() << " faces\n";
  }
}

// (a) Many points per edge (up to 8), so that the vertices block each other in the first passes.
TEST(LayoutSimplification, DenseIdentityUvRemovesEverything)
{
  std::size_t total = 0, most_passes = 0;
  for (unsigned seed = 1; seed <= 100; ++seed) {
    std::mt19937 rng(1000 + seed);
    std::vector<Point_3> points;
    std::vector<std::array<std::size_t, 3>> faces;
    grid(2, points, faces);
    Refined r = build(points, faces, random_params(rng, 8),
                      global_uv([](const Point_3& p) { return Point_2(p.x(), p.y()); }), rng);
    ASSERT_TRUE(is_consistent(r, r.mesh)) << "construction, seed " << seed;
    const PP::Simplification_report report = PP::simplify_parameterization(r.mesh);
    EXPECT_EQ(report.inserted_after, 0u) << "seed " << seed;
    EXPECT_EQ(r.mesh.number_of_faces(), faces.size());
    EXPECT_TRUE(is_consistent(r, r.mesh)) << "seed " << seed;
    total += report.removed;
    most_passes = (std::max)(most_passes, report.passes);
  }
  std::cout << "dense grids: " << total << " inserted points removed, at most " << most_passes << " passes\n";
}

// (a) A projective uv map (orientation-preserving on the grid) keeps lines straight, so the coarse
// triangles are valid too, although the inserted points are not at their affine positions.
TEST(LayoutSimplification, ProjectiveUvRemovesEverything)
{
  const auto projective = [](const Point_3& p) {
    const double w = 1. + 0.1 * p.x() + 0.05 * p.y();
    return Point_2((p.x() + 0.2 * p.y()) / w, (p.y() - 0.1 * p.x()) / w);
  };
  for (unsigned seed = 11; seed <= 310; ++seed) {
    std::mt19937 rng(seed);
    std::vector<Point_3> points;
    std::vector<std::array<std::size_t, 3>> faces;
    grid(3, points, faces);
    Refined r = build(points, faces, random_params(rng, 3), global_uv(projective), rng);
    ASSERT_TRUE(is_consistent(r, r.mesh)) << "construction, seed " << seed;
    const PP::Simplification_report report = PP::simplify_parameterization(r.mesh);
    EXPECT_GT(report.inserted_before, 0u);
    EXPECT_EQ(report.inserted_after, 0u) << "seed " << seed;
    EXPECT_EQ(r.mesh.number_of_faces(), faces.size());
    EXPECT_TRUE(is_consistent(r, r.mesh)) << "seed " << seed;
  }
}

// (b) A vertex inserted on an interior input edge is pushed so far in uv that both coarse triangles
// would be inverted or folded once it goes: it must stay. A second, harmless one goes.
TEST(LayoutSimplification, BentInteriorEdgeKeepsItsVertex)
{
  // P=0, Q=1, R=2, S=3; input faces (P,Q,R) and (Q,P,S); edge PQ carries v, edge QS carries u.
  const std::vector<Point_3> points = {Point_3(0, 0, 0), Point_3(2, 0, 0), Point_3(1, 1, 0), Point_3(1, -1, 0)};
  const std::vector<std::array<std::size_t, 3>> faces = {{0, 1, 2}, {1, 0, 3}};
  const std::vector<Point_2> corner_uv = {Point_2(0, 0), Point_2(2, 0), Point_2(1, -0.5), Point_2(1, -3)};
  // In uv the coarse (P,Q,R) is inverted: R lies below PQ.
  ASSERT_EQ(CGAL::orientation(corner_uv[0], corner_uv[1], corner_uv[2]), CGAL::NEGATIVE);
  std::mt19937 rng(7);
  Refined r;
  const auto uv_rule = [&](std::size_t, std::size_t a, std::size_t b, double t, const Point_3&) {
    if (a != b && ((a == 0 && b == 1) || (a == 1 && b == 0))) return Point_2(1, -1); // v, bent down
    return lerp(corner_uv[a], corner_uv[b], t);
  };
  Mesh probe;
  for (const Point_3& p : points) probe.add_vertex(p);
  for (const auto& f : faces) probe.add_face(Mesh::Vertex_index(f[0]), Mesh::Vertex_index(f[1]), Mesh::Vertex_index(f[2]));
  const std::size_t pq = probe.edge(CGAL::halfedge(Mesh::Vertex_index(0), Mesh::Vertex_index(1), probe).first);
  const std::size_t qs = probe.edge(CGAL::halfedge(Mesh::Vertex_index(1), Mesh::Vertex_index(3), probe).first);
  r = build(points, faces, [&](std::size_t e) { return (e == pq || e == qs) ? std::vector<double>{0.5} : std::vector<double>{}; },
            uv_rule, rng);
  ASSERT_TRUE(is_consistent(r, r.mesh));
  ASSERT_EQ(count_inserted(r.mesh), 2u);
  const PP::Simplification_report report = PP::simplify_parameterization(r.mesh);
  EXPECT_EQ(report.inserted_before, 2u);
  EXPECT_EQ(report.removed, 1u);
  EXPECT_EQ(report.inserted_after, 1u);
  EXPECT_TRUE(is_consistent(r, r.mesh));
  bool kept_v = false;
  for (Mesh::Vertex_index v : r.mesh.vertices())
    if (r.mesh.point(v) == Point_3(1, 0, 0)) kept_v = true;
  EXPECT_TRUE(kept_v) << "the bent vertex was removed";
  EXPECT_EQ(r.mesh.number_of_faces(), 4u);
}

// (b, (d)) The same bend on a boundary input edge of a single triangle.
TEST(LayoutSimplification, BentBoundaryEdgeKeepsItsVertex)
{
  const std::vector<Point_3> points = {Point_3(0, 0, 0), Point_3(2, 0, 0), Point_3(1, 1, 0)};
  const std::vector<std::array<std::size_t, 3>> faces = {{0, 1, 2}};
  const std::vector<Point_2> corner_uv = {Point_2(0, 0), Point_2(2, 0), Point_2(1, -0.5)};
  std::size_t built = 0, removed = 0;
  for (unsigned seed = 1; seed <= 300; ++seed) {
    std::mt19937 rng(seed);
    const auto uv_rule = [&](std::size_t, std::size_t a, std::size_t b, double t, const Point_3&) {
      if (a != b && a + b == 1 && std::abs(t - 0.5) < 1e-12) return Point_2(1, -1);
      return lerp(corner_uv[a], corner_uv[b], t);
    };
    // Edge 0-1 carries the bent point (t = 0.5) and the other two edges random ones.
    Mesh probe;
    for (const Point_3& p : points) probe.add_vertex(p);
    probe.add_face(Mesh::Vertex_index(0), Mesh::Vertex_index(1), Mesh::Vertex_index(2));
    const std::size_t bent = probe.edge(CGAL::halfedge(Mesh::Vertex_index(0), Mesh::Vertex_index(1), probe).first);
    auto others = random_params(rng, 2);
    Refined r;
    try {
      r = build(points, faces, [&](std::size_t e) { return e == bent ? std::vector<double>{0.5} : others(e); },
                uv_rule, rng);
    } catch (const std::logic_error&) {
      continue; // the random points left no valid ear in the bent uv polygon
    }
    ++built;
    removed += count_inserted(r.mesh) - 1;
    ASSERT_TRUE(is_consistent(r, r.mesh)) << "construction, seed " << seed;
    const PP::Simplification_report report = PP::simplify_parameterization(r.mesh);
    EXPECT_GE(report.inserted_after, 1u);
    EXPECT_TRUE(is_consistent(r, r.mesh)) << "seed " << seed;
    bool kept_v = false;
    for (Mesh::Vertex_index v : r.mesh.vertices())
      if (r.mesh.point(v) == Point_3(1, 0, 0)) kept_v = true;
    EXPECT_TRUE(kept_v) << "the bent vertex was removed, seed " << seed;
    removed -= report.inserted_after - 1;
  }
  std::cout << "bent boundary: " << built << " meshes built, " << removed << " other inserted points removed\n";
  EXPECT_GT(built, 100u);
  EXPECT_GT(removed, 0u);
}

// (c) The cube with one chart per square: every cube edge is a seam with a rotation by k pi/2. After
// the simplification the seams of the input edges keep their rotation and stay exact.
TEST(LayoutSimplification, CubeSeamsKeepTheirRotations)
{
  const Cube cube;
  for (unsigned seed = 1; seed <= 300; ++seed) {
    std::mt19937 rng(seed);
    auto params = random_params(rng, 2);
    Refined r = build(cube.points, cube.faces, [&](std::size_t e) {
      std::vector<double> ts = params(e);
      return ts.empty() ? std::vector<double>{0.3} : ts;
    },
                      [&](std::size_t f, std::size_t, std::size_t, double, const Point_3& p) { return cube.chart(f, p); },
                      rng);
    ASSERT_TRUE(is_consistent(r, r.mesh)) << "construction, seed " << seed;
    // Rotation per input edge before, from every refined piece (all pieces agree).
    auto input_edge = PP::edge_input_edge_map(r.mesh);
    std::map<std::size_t, int> rotation;
    std::size_t odd = 0;
    for (Mesh::Edge_index e : r.mesh.edges()) {
      const Seam seam = seam_of(r.mesh, r.mesh.halfedge(e));
      ASSERT_LT(seam.angle_error, 1e-12);
      ASSERT_LT(seam.length_error, 1e-12);
      if (input_edge[e] == no_index) continue;
      // Orient along halfedge(E) of the input so that rotations compare.
      const Mesh::Halfedge_index hin = r.input.halfedge(Mesh::Edge_index(input_edge[e]));
      const std::size_t a = r.input.source(hin);
      Mesh::Halfedge_index h = r.mesh.halfedge(e);
      const Point_3 pa = r.input.point(Mesh::Vertex_index(a));
      if (CGAL::squared_distance(r.mesh.point(r.mesh.target(h)), pa) < CGAL::squared_distance(r.mesh.point(r.mesh.source(h)), pa))
        h = r.mesh.opposite(h);
      const int k = seam_of(r.mesh, h).quarter_turns;
      const auto inserted = rotation.emplace(input_edge[e], k);
      EXPECT_EQ(inserted.first->second, k) << "pieces of one input edge disagree";
    }
    for (const auto& entry : rotation)
      if (entry.second % 2 == 1) ++odd;
    ASSERT_GT(odd, 0u) << "no pi/2 seam";

    const PP::Simplification_report report = PP::simplify_parameterization(r.mesh);
    EXPECT_EQ(report.inserted_after, 0u) << "seed " << seed;
    EXPECT_EQ(r.mesh.number_of_faces(), 12u);
    EXPECT_TRUE(is_consistent(r, r.mesh)) << "seed " << seed;
    input_edge = PP::edge_input_edge_map(r.mesh);
    std::size_t measured = 0, odd_after = 0;
    for (Mesh::Edge_index e : r.mesh.edges()) {
      ASSERT_NE(input_edge[e], no_index);
      const Mesh::Halfedge_index hin = r.input.halfedge(Mesh::Edge_index(input_edge[e]));
      Mesh::Halfedge_index h = r.mesh.halfedge(e);
      if (r.mesh.point(r.mesh.source(h)) != r.input.point(r.input.source(hin))) h = r.mesh.opposite(h);
      const Seam seam = seam_of(r.mesh, h);
      EXPECT_LT(seam.angle_error, 1e-12);
      EXPECT_LT(seam.length_error, 1e-12);
      EXPECT_EQ(seam.quarter_turns, rotation.at(input_edge[e]));
      if (seam.quarter_turns % 2 == 1) ++odd_after;
      ++measured;
    }
    EXPECT_EQ(measured, 18u);
    EXPECT_EQ(odd_after, odd);
    if (seed == 1)
      std::cout << "cube seed 1: " << report.inserted_before << " inserted, " << report.removed << " removed, "
                << odd_after << " of 18 edges with an odd number of quarter turns\n";
  }
}

// (c) A seam whose two pieces at an inserted vertex have different transitions (the vertex slid
// along the edge on one side only): removing it would change the seam, so it stays.
TEST(LayoutSimplification, MismatchedSeamKeepsItsVertex)
{
  const Cube cube;
  std::mt19937 rng(3);
  Mesh probe;
  for (const Point_3& p : cube.points) probe.add_vertex(p);
  for (const auto& f : cube.faces) probe.add_face(Mesh::Vertex_index(f[0]), Mesh::Vertex_index(f[1]), Mesh::Vertex_index(f[2]));
  // A cube edge (not a diagonal) and one of its two faces.
  std::size_t seam_edge = no_index, shifted_face = no_index;
  for (Mesh::Edge_index e : probe.edges()) {
    const Mesh::Halfedge_index h = probe.halfedge(e);
    if (CGAL::squared_distance(probe.point(probe.source(h)), probe.point(probe.target(h))) == 1.) {
      seam_edge = e;
      shifted_face = probe.face(h);
      break;
    }
  }
  ASSERT_NE(seam_edge, no_index);
  const Mesh::Halfedge_index hs = probe.halfedge(Mesh::Edge_index(seam_edge));
  const std::size_t sa = probe.source(hs), sb = probe.target(hs);
  Refined r = build(cube.points, cube.faces,
                    [&](std::size_t e) { return e == seam_edge ? std::vector<double>{0.4} : std::vector<double>{0.5}; },
                    [&](std::size_t f, std::size_t a, std::size_t b, double, const Point_3& p) {
                      Point_2 q = cube.chart(f, p);
                      if (f == shifted_face && a != b && ((a == sa && b == sb) || (a == sb && b == sa))) {
                        const Point_2 pa = cube.chart(f, cube.points[a]), pb = cube.chart(f, cube.points[b]);
                        q = Point_2(q.x() + 0.1 * (pb.x() - pa.x()), q.y() + 0.1 * (pb.y() - pa.y()));
                      }
                      return q;
                    },
                    rng);
  ASSERT_TRUE(is_consistent(r, r.mesh));
  const PP::Simplification_report report = PP::simplify_parameterization(r.mesh);
  EXPECT_EQ(report.inserted_before, 18u);
  EXPECT_EQ(report.inserted_after, 1u);
  EXPECT_TRUE(is_consistent(r, r.mesh));
  const Point_3 slid = lerp(cube.points[sa], cube.points[sb], 0.4);
  bool kept = false;
  for (Mesh::Vertex_index v : r.mesh.vertices())
    if (r.mesh.point(v) == slid) kept = true;
  EXPECT_TRUE(kept);
}

// (d) A point inserted on a boundary input edge of a square of two triangles is removed.
TEST(LayoutSimplification, BoundaryVertexIsRemoved)
{
  const std::vector<Point_3> points = {Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(1, 1, 0), Point_3(0, 1, 0)};
  const std::vector<std::array<std::size_t, 3>> faces = {{0, 1, 2}, {0, 2, 3}};
  for (unsigned seed = 1; seed <= 5; ++seed) {
    std::mt19937 rng(seed);
    Mesh probe;
    for (const Point_3& p : points) probe.add_vertex(p);
    for (const auto& f : faces) probe.add_face(Mesh::Vertex_index(f[0]), Mesh::Vertex_index(f[1]), Mesh::Vertex_index(f[2]));
    const std::size_t bottom = probe.edge(CGAL::halfedge(Mesh::Vertex_index(0), Mesh::Vertex_index(1), probe).first);
    Refined r = build(points, faces, [&](std::size_t e) { return e == bottom ? std::vector<double>{0.37} : std::vector<double>{}; },
                      global_uv([](const Point_3& p) { return Point_2(p.x(), p.y()); }), rng);
    ASSERT_TRUE(is_consistent(r, r.mesh));
    ASSERT_EQ(r.mesh.number_of_faces(), 3u);
    const PP::Simplification_report report = PP::simplify_parameterization(r.mesh);
    EXPECT_EQ(report.inserted_before, 1u);
    EXPECT_EQ(report.inserted_after, 0u);
    EXPECT_EQ(r.mesh.number_of_faces(), 2u);
    std::size_t border = 0;
    for (Mesh::Halfedge_index h : r.mesh.halfedges())
      if (r.mesh.is_border(h)) ++border;
    EXPECT_EQ(border, 4u);
    EXPECT_TRUE(is_consistent(r, r.mesh));
  }
  // With random points on every edge, boundary ones included.
  for (unsigned seed = 1; seed <= 300; ++seed) {
    std::mt19937 rng(100 + seed);
    Refined r = build(points, faces, random_params(rng, 4),
                      global_uv([](const Point_3& p) { return Point_2(p.x(), p.y()); }), rng);
    ASSERT_TRUE(is_consistent(r, r.mesh));
    const PP::Simplification_report report = PP::simplify_parameterization(r.mesh);
    EXPECT_EQ(report.inserted_after, 0u) << "seed " << seed;
    EXPECT_EQ(r.mesh.number_of_faces(), 2u);
    EXPECT_TRUE(is_consistent(r, r.mesh));
  }
}

// keep_feature_vertices keeps exactly the points on feature edges; features stay flagged either way.
TEST(LayoutSimplification, FeatureVerticesCanBeKept)
{
  for (bool keep : {true, false}) {
    std::mt19937 rng(5);
    std::vector<Point_3> points;
    std::vector<std::array<std::size_t, 3>> faces;
    grid(3, points, faces);
    // The features: the input edges on the line y = 1.
    Mesh probe;
    for (const Point_3& p : points) probe.add_vertex(p);
    for (const auto& f : faces) probe.add_face(Mesh::Vertex_index(f[0]), Mesh::Vertex_index(f[1]), Mesh::Vertex_index(f[2]));
    auto is_feature = [&](std::size_t e) {
      const Mesh::Halfedge_index h = probe.halfedge(Mesh::Edge_index(e));
      return probe.point(probe.source(h)).y() == 1. && probe.point(probe.target(h)).y() == 1.;
    };
    Refined r = build(points, faces, [](std::size_t) { return std::vector<double>{0.3, 0.6}; },
                      global_uv([](const Point_3& p) { return Point_2(p.x(), p.y()); }), rng, is_feature);
    ASSERT_TRUE(is_consistent(r, r.mesh));
    PP::Simplification_options options;
    options.keep_feature_vertices = keep;
    const PP::Simplification_report report = PP::simplify_parameterization(r.mesh, options);
    EXPECT_EQ(report.inserted_before, 2 * probe.number_of_edges());
    EXPECT_EQ(report.inserted_after, keep ? 6u : 0u);
    EXPECT_TRUE(is_consistent(r, r.mesh));
    auto ids = test_ids(r.mesh);
    for (Mesh::Vertex_index v : r.mesh.vertices()) {
      const Carrier& c = r.carriers[ids[v]];
      if (!c.on_vertex) {
        EXPECT_TRUE(r.input_feature[c.index]);
      }
    }
  }
}

TEST(LayoutSimplification, CapAndMissingProperties)
{
  std::mt19937 rng(9);
  std::vector<Point_3> points;
  std::vector<std::array<std::size_t, 3>> faces;
  grid(2, points, faces);
  Refined r = build(points, faces, random_params(rng, 3),
                    global_uv([](const Point_3& p) { return Point_2(p.x(), p.y()); }), rng);
  PP::Simplification_options options;
  options.max_passes = 0;
  const PP::Simplification_report none = PP::simplify_parameterization(r.mesh, options);
  EXPECT_EQ(none.passes, 0u);
  EXPECT_EQ(none.removed, 0u);
  EXPECT_EQ(none.inserted_after, none.inserted_before);
  EXPECT_GT(none.inserted_before, 0u);
  EXPECT_TRUE(none.reached_pass_limit);
  const PP::Simplification_report all = PP::simplify_parameterization(r.mesh);
  EXPECT_GE(all.passes, 2u); // the last pass removes nothing
  EXPECT_FALSE(all.reached_pass_limit);
  EXPECT_EQ(all.inserted_after, 0u);
  EXPECT_TRUE(is_consistent(r, r.mesh));

  Mesh bare;
  bare.add_vertex(Point_3(0, 0, 0));
  EXPECT_THROW(PP::simplify_parameterization(bare), std::invalid_argument);
}


// A vertex whose uv jumps between two faces on the same side of its input edge (a crack, or a seam
// running inside the input face) is not in one chart there: it stays.
TEST(LayoutSimplification, DiscontinuousHalfFanKeepsItsVertex)
{
  const std::vector<Point_3> points = {Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(1, 1, 0), Point_3(0, 1, 0)};
  const std::vector<std::array<std::size_t, 3>> faces = {{0, 1, 2}, {0, 2, 3}};
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    Mesh probe;
    for (const Point_3& p : points) probe.add_vertex(p);
    for (const auto& f : faces) probe.add_face(Mesh::Vertex_index(f[0]), Mesh::Vertex_index(f[1]), Mesh::Vertex_index(f[2]));
    const std::size_t diagonal = probe.edge(CGAL::halfedge(Mesh::Vertex_index(0), Mesh::Vertex_index(2), probe).first);
    Refined r = build(points, faces, [&](std::size_t e) { return e == diagonal ? std::vector<double>{0.5} : std::vector<double>{}; },
                      global_uv([](const Point_3& p) { return Point_2(p.x(), p.y()); }), rng);
    ASSERT_TRUE(is_consistent(r, r.mesh));
    // Slide v along the diagonal in one face of its fan only.
    auto uv = PP::halfedge_uv_map(r.mesh);
    const Mesh::Vertex_index v(4);
    ASSERT_EQ(r.mesh.point(v), Point_3(0.5, 0.5, 0));
    ASSERT_EQ(r.mesh.degree(v), 4u); // two faces on each side
    const Mesh::Halfedge_index h = r.mesh.halfedge(v);
    uv[h] = Point_2(uv[h].x() + 0.01, uv[h].y() + 0.01);
    ASSERT_EQ(CGAL::orientation(uv[h], uv[r.mesh.next(h)], uv[r.mesh.next(r.mesh.next(h))]), CGAL::POSITIVE);
    const PP::Simplification_report report = PP::simplify_parameterization(r.mesh);
    EXPECT_EQ(report.inserted_before, 1u);
    EXPECT_EQ(report.inserted_after, 1u) << "seed " << seed;
    EXPECT_EQ(r.mesh.number_of_faces(), 4u);
    for (Mesh::Face_index f : r.mesh.faces()) {
      const Mesh::Halfedge_index g = r.mesh.halfedge(f);
      EXPECT_EQ(CGAL::orientation(uv[g], uv[r.mesh.next(g)], uv[r.mesh.next(r.mesh.next(g))]), CGAL::POSITIVE);
    }
  }
}
