// SPDX-License-Identifier: BSD-3-Clause
// Our convex hull (src/collision/convex_hull.h) against CGAL's convex_hull_3, a test-only oracle (GPL-3.0+,
// never linked into the library: docs/licences.md). The vertex sets must be equal (CGAL returns the
// extreme points only); the triangulation of coplanar points may differ. And the hull's own properties:
// every input point inside or on every triangle's plane (exact orient3d <= 0), a closed surface (each
// edge in two triangles, in opposite directions), V - E + F = 2, vertices the input's doubles in
// increasing input index (the first of equal points). On random clouds and on degenerate input: points on
// faces and edges, duplicates, lattice clouds, a sphere, a grid, cylinder rims, coplanar and collinear
// sets, 1e-300 and 1e300 scales, points within 1 ulp of a plane.
#include "geometry/convex_hull.h"

#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "geometry/exact_predicates.h"
#include "swz/mesh_reader.h"

namespace swz::geometry {
namespace {

using Eigen::Vector3d;
using Coordinates = std::array<double, 3>;

Coordinates Key(const Vector3d& p) {
  return {p.x(), p.y(), p.z()};
}

/// CGAL's hull vertices; empty when its result is not a closed polytope (points on a plane or a line).
std::set<Coordinates> CgalHullVertices(const std::vector<Vector3d>& points) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = Kernel::Point_3;
  std::vector<Point> input;
  for (const Vector3d& p : points) input.emplace_back(p.x(), p.y(), p.z());
  CGAL::Surface_mesh<Point> surface;
  if (input.size() >= 4) CGAL::convex_hull_3(input.begin(), input.end(), surface);
  std::set<Coordinates> vertices;
  if (surface.number_of_faces() < 4 || !CGAL::is_closed(surface)) return vertices;
  for (const auto v : surface.vertices()) {
    const Point& p = surface.point(v);
    vertices.insert({p.x(), p.y(), p.z()});
  }
  return vertices;
}

std::set<Coordinates> VertexSet(const ConvexHull3& hull) {
  std::set<Coordinates> vertices;
  for (const Vector3d& v : hull.vertices) vertices.insert(Key(v));
  return vertices;
}

/// The hull's properties, whatever the oracle says; `check_inside_every` tests every input point against
/// every triangle (quadratic: off for the largest clouds, which test a sample).
void ExpectValidHull(const std::vector<Vector3d>& points, const ConvexHull3& hull, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(hull.vertices.size(), hull.input_indices.size());
  if (hull.vertices.empty()) {
    EXPECT_TRUE(hull.triangles.empty());
    return;
  }
  ASSERT_GE(hull.vertices.size(), 4u);
  // The input's doubles, bit for bit, in increasing input index, the first of equal points.
  std::map<Coordinates, int> first_index;
  for (size_t i = 0; i < points.size(); ++i) first_index.emplace(Key(points[i]), static_cast<int>(i));
  for (size_t i = 0; i < hull.vertices.size(); ++i) {
    const int k = hull.input_indices[i];
    ASSERT_GE(k, 0);
    ASSERT_LT(k, static_cast<int>(points.size()));
    EXPECT_EQ(Key(hull.vertices[i]), Key(points[static_cast<size_t>(k)]));
    EXPECT_EQ(first_index.at(Key(hull.vertices[i])), k);
    if (i > 0) {
      EXPECT_LT(hull.input_indices[i - 1], k);
    }
  }
  // Closed, oriented: each directed edge once, its reverse once; every vertex used; V - E + F = 2.
  std::map<std::pair<int, int>, int> directed;
  std::vector<int> used(hull.vertices.size(), 0);
  for (const auto& t : hull.triangles) {
    for (int i = 0; i < 3; ++i) {
      ASSERT_GE(t[i], 0);
      ASSERT_LT(t[i], static_cast<int>(hull.vertices.size()));
      used[static_cast<size_t>(t[i])] = 1;
      ++directed[{t[i], t[(i + 1) % 3]}];
    }
    EXPECT_TRUE(t[0] != t[1] && t[1] != t[2] && t[2] != t[0]);
  }
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second;
    const auto reverse = directed.find({edge.second, edge.first});
    EXPECT_TRUE(reverse != directed.end() && reverse->second == 1)
        << "edge " << edge.first << "-" << edge.second << " has no opposite";
  }
  for (int u : used) EXPECT_EQ(u, 1);
  const long v = static_cast<long>(hull.vertices.size()), e = static_cast<long>(directed.size()) / 2,
             f = static_cast<long>(hull.triangles.size());
  EXPECT_EQ(v - e + f, 2);
  // Every input point inside or on every triangle's plane, each triangle proper (not on a line), and no
  // vertex inside the hull of the others (checked by CGAL's vertex set in the callers).
  const size_t stride = points.size() > 3000 ? points.size() / 1500 : 1;
  for (const auto& t : hull.triangles) {
    const Orient3DPlane plane(hull.vertices[t[0]], hull.vertices[t[1]], hull.vertices[t[2]]);
    int outside = 0;
    for (size_t i = 0; i < points.size(); i += stride) outside += plane.Side(points[i]) > 0;
    for (const Vector3d& p : hull.vertices) outside += plane.Side(p) > 0;
    EXPECT_EQ(outside, 0);
    const Vector3d& a = hull.vertices[t[0]];
    const Vector3d& b = hull.vertices[t[1]];
    const Vector3d& c = hull.vertices[t[2]];
    EXPECT_FALSE(Orient2DSign(a.x(), a.y(), b.x(), b.y(), c.x(), c.y()) == 0 &&
                 Orient2DSign(a.y(), a.z(), b.y(), b.z(), c.y(), c.z()) == 0 &&
                 Orient2DSign(a.z(), a.x(), b.z(), b.x(), c.z(), c.x()) == 0);
  }
}

/// The hull's properties and its vertex set against CGAL's.
void ExpectMatchesCgal(const std::vector<Vector3d>& points, const std::string& what) {
  const ConvexHull3 hull = ComputeConvexHull3(points);
  ExpectValidHull(points, hull, what);
  EXPECT_EQ(VertexSet(hull), CgalHullVertices(points)) << what << ": the vertex sets differ";
}

std::vector<Vector3d> RandomCloud(std::mt19937& rng, int n, double half_m) {
  std::uniform_real_distribution<double> u(-half_m, half_m);
  std::vector<Vector3d> points;
  for (int i = 0; i < n; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  return points;
}

std::vector<Vector3d> Scaled(std::vector<Vector3d> points, double s) {
  for (Vector3d& p : points) p *= s;
  return points;
}

/// The cube [-1, 1]^3 sampled on a grid of `k` points per side: corners, edges, faces and inside.
std::vector<Vector3d> CubeGrid(int k) {
  std::vector<Vector3d> points;
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) {
      for (int l = 0; l < k; ++l) {
        points.emplace_back(-1 + 2.0 * i / (k - 1), -1 + 2.0 * j / (k - 1), -1 + 2.0 * l / (k - 1));
      }
    }
  }
  return points;
}

TEST(ConvexHullTest, RandomCloudsMatchCgal) {
  std::mt19937 rng(35);
  for (int n : {4, 5, 8, 20, 100, 1000, 20000}) {
    for (int trial = 0; trial < (n < 1000 ? 20 : 2); ++trial) {
      ExpectMatchesCgal(RandomCloud(rng, n, 0.3), "random cloud of " + std::to_string(n));
    }
  }
}

/// Small clouds on a 4 x 4 x 4 integer lattice: coplanar, collinear and repeated points everywhere.
TEST(ConvexHullTest, LatticeCloudsMatchCgal) {
  std::mt19937 rng(37);
  std::uniform_int_distribution<int> coordinate(0, 3), count(4, 40);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<Vector3d> points;
    for (int i = count(rng); i > 0; --i)
      points.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
    ExpectMatchesCgal(points, "lattice cloud, trial " + std::to_string(trial));
    if (HasFailure()) break;
  }
}

TEST(ConvexHullTest, FourPointsGiveATetrahedron) {
  const std::vector<Vector3d> points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const ConvexHull3 hull = ComputeConvexHull3(points);
  ExpectValidHull(points, hull, "tetrahedron");
  EXPECT_EQ(hull.vertices.size(), 4u);
  EXPECT_EQ(hull.triangles.size(), 4u);
  EXPECT_EQ(hull.input_indices, (std::vector<int>{0, 1, 2, 3}));
  // Fewer than four points, or four on a plane: no hull.
  EXPECT_TRUE(ComputeConvexHull3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).vertices.empty());
  EXPECT_TRUE(ComputeConvexHull3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}).vertices.empty());
  EXPECT_TRUE(ComputeConvexHull3({}).vertices.empty());
}

TEST(ConvexHullTest, CubeWithPointsOnFacesEdgesAndDuplicates) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vector3d> points;
  for (int trial = 0; trial < 20; ++trial) {
    points.clear();
    // Points on the faces and edges first, so that some are inserted before the corners that cover them.
    for (int i = 0; i < 50; ++i) {
      Vector3d p(u(rng), u(rng), u(rng));
      const int axis = i % 3;
      p[axis] = (i % 2) ? 1 : -1;                                    // on a face
      if (i % 5 == 0) p[(axis + 1) % 3] = (i % 4 < 2) ? 1.0 : -1.0;  // on an edge
      points.push_back(p);
    }
    for (int c = 0; c < 8; ++c) points.emplace_back(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1);
    for (int i = 0; i < 20; ++i) points.push_back(points[static_cast<size_t>(rng() % points.size())]);
    std::shuffle(points.begin(), points.end(), rng);
    ExpectMatchesCgal(points, "cube with points on faces and edges, trial " + std::to_string(trial));
    const ConvexHull3 hull = ComputeConvexHull3(points);
    EXPECT_EQ(hull.vertices.size(), 8u);
    EXPECT_EQ(hull.triangles.size(), 12u);
  }
  // Edge midpoints and face centres only, then the corners last: every early vertex must go.
  points.clear();
  for (const Vector3d& p : CubeGrid(3)) {
    if (p.cwiseAbs().sum() < 3) points.push_back(p);
  }
  for (const Vector3d& p : CubeGrid(2)) points.push_back(p);
  ExpectMatchesCgal(points, "cube: midpoints before corners");
  EXPECT_EQ(ComputeConvexHull3(points).vertices.size(), 8u);
  // -0.0 and 0.0 are equal points: one vertex, the first.
  points = {{0, 0, 0}, {-0.0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const ConvexHull3 hull = ComputeConvexHull3(points);
  ExpectValidHull(points, hull, "signed zeros");
  EXPECT_EQ(hull.input_indices, (std::vector<int>{0, 2, 3, 4}));
}

TEST(ConvexHullTest, GridSphereAndScales) {
  ExpectMatchesCgal(CubeGrid(10), "grid 10 x 10 x 10");
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0, 1);
  std::vector<Vector3d> sphere;
  for (int i = 0; i < 3000; ++i) sphere.push_back(Vector3d(g(rng), g(rng), g(rng)).normalized());
  ExpectMatchesCgal(sphere, "points on a sphere");
  // A cylinder's rims: every point extreme, four by four on circles in two planes.
  std::vector<Vector3d> rims;
  for (int i = 0; i < 400; ++i) {
    const double t = 2 * M_PI * i / 400;
    rims.emplace_back(0.05 * std::cos(t), 0.05 * std::sin(t), -0.1);
    rims.emplace_back(0.05 * std::cos(t), 0.05 * std::sin(t), 0.1);
  }
  ExpectMatchesCgal(rims, "cylinder rims");
  // At the extreme scales every predicate falls back to exact arithmetic (the filter's range and
  // underflow slack), ours and CGAL's: smaller sets.
  const std::vector<Vector3d> small_sphere(sphere.begin(), sphere.begin() + 300);
  for (double scale : {1e-300, 1e300, 0x1p-1000, 0x1p1000}) {
    ExpectMatchesCgal(Scaled(RandomCloud(rng, 300, 1), scale),
                      "random cloud at scale " + std::to_string(scale));
    ExpectMatchesCgal(Scaled(CubeGrid(4), scale), "cube grid at scale " + std::to_string(scale));
    ExpectMatchesCgal(Scaled(small_sphere, scale), "sphere at scale " + std::to_string(scale));
  }
  // Denormal coordinates.
  ExpectMatchesCgal(Scaled(RandomCloud(rng, 200, 1), 1e-310), "denormal cloud");
}

TEST(ConvexHullTest, CoplanarAndCollinearGiveNoHull) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vector3d> plane, line, point;
  for (int i = 0; i < 200; ++i) {
    plane.emplace_back(u(rng), u(rng), 0.25);
    const double t = u(rng);
    line.emplace_back(2 * t, 0.5, -t);  // exact multiples: on one line
    point.emplace_back(0.1, 0.2, 0.3);
  }
  // A tilted plane through exactly representable points: x + 2y + 4z = 1 at dyadic coordinates.
  std::vector<Vector3d> tilted;
  for (int i = 0; i < 16; ++i) {
    for (int j = 0; j < 16; ++j) tilted.emplace_back(i / 16.0, j / 16.0, (1 - i / 16.0 - 2 * j / 16.0) / 4);
  }
  for (const auto& [points, name] : {std::pair{plane, "coplanar"}, std::pair{line, "collinear"},
                                     std::pair{point, "one point"}, std::pair{tilted, "tilted plane"}}) {
    EXPECT_TRUE(ComputeConvexHull3(points).vertices.empty()) << name;
    EXPECT_TRUE(CgalHullVertices(points).empty()) << name;
  }
}

TEST(ConvexHullTest, NearlyCoplanarWithinOneUlp) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    // On z = 0.75 and on a tilted plane (rounded), some points 1 ulp above or below.
    std::vector<Vector3d> flat, tilted;
    for (int i = 0; i < 300; ++i) {
      const double x = u(rng), y = u(rng);
      double z = 0.75, w = 0.3 * x - 0.7 * y + 0.1;
      if (rng() % 10 == 0) {
        const bool up = rng() % 2;
        z = std::nextafter(z, up ? 1.0 : 0.0);
        w = std::nextafter(w, up ? 10.0 : -10.0);
      }
      flat.emplace_back(x, y, z);
      tilted.emplace_back(x, y, w);
    }
    ExpectMatchesCgal(flat, "within 1 ulp of z = 0.75, trial " + std::to_string(trial));
    ExpectMatchesCgal(tilted, "within 1 ulp of a tilted plane, trial " + std::to_string(trial));
  }
}

TEST(ConvexHullTest, NonFiniteInputIsRefused) {
  EXPECT_THROW(ComputeConvexHull3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, NAN}}), std::invalid_argument);
  EXPECT_THROW(ComputeConvexHull3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, INFINITY}}),
               std::invalid_argument);
}

/// The mesh robot's parts (meshes/).
constexpr const char* kShippedMeshes[] = {"active_bar",   "active_hub",   "base_plate",
                                          "gearbox",      "motor",        "passive_link_i_section",
                                          "platform_arm", "platform_hub", "socket_housing"};

/// The shipped meshes' vertices (the mesh robot's parts): the hulls the library computes at load.
TEST(ConvexHullTest, ShippedMeshesMatchCgal) {
  for (const char* name : kShippedMeshes) {
    const auto mesh = LoadTriangleMesh(std::string(SWZ_SOURCE_DIR) + "/meshes/" + name + ".stl");
    ExpectMatchesCgal(mesh->vertices_S, name);
  }
}

/// Seconds of the fastest of `runs` calls of f.
template <typename F>
double BestSeconds(int runs, F f) {
  double best = HUGE_VAL;
  for (int r = 0; r < runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

/// Our hull's time against CGAL's convex_hull_3 (into a Surface_mesh, as the library did before), fastest
/// of three runs each, printed for docs/benchmarks.md. Disabled: run it with
///   build/tests/swz_convex_hull_tests --gtest_also_run_disabled_tests --gtest_filter='*Speed*'
TEST(ConvexHullTest, DISABLED_SpeedAgainstCgal) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = Kernel::Point_3;
  std::vector<std::pair<std::string, std::vector<Vector3d>>> inputs;
  std::vector<Vector3d> all_meshes;
  for (const char* name : kShippedMeshes) {
    const auto mesh = LoadTriangleMesh(std::string(SWZ_SOURCE_DIR) + "/meshes/" + name + ".stl");
    inputs.emplace_back(name, mesh->vertices_S);
  }
  std::mt19937 rng(200);
  inputs.emplace_back("200k random in a cube", RandomCloud(rng, 200000, 0.1));
  std::normal_distribution<double> g(0, 1);
  std::vector<Vector3d> sphere;
  for (int i = 0; i < 200000; ++i) sphere.push_back(0.08 * Vector3d(g(rng), g(rng), g(rng)).normalized());
  inputs.emplace_back("200k on a sphere", sphere);
  // An ellipsoid mesh as tools/bench_large_mesh.sh writes it (float32 vertices, 200k of them).
  std::vector<Vector3d> ellipsoid;
  const int nu = 632, nv = 316;
  for (int j = 1; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const double th = M_PI * j / nv, ph = 2 * M_PI * i / nu;
      ellipsoid.emplace_back(static_cast<float>(0.08 * std::sin(th) * std::cos(ph)),
                             static_cast<float>(0.075 * std::sin(th) * std::sin(ph)),
                             static_cast<float>(0.08 * std::cos(th)));
    }
  }
  ellipsoid.emplace_back(0, 0, 0.08f);
  ellipsoid.emplace_back(0, 0, -0.08f);
  inputs.emplace_back("200k on an ellipsoid (float32)", ellipsoid);
  // Degenerate for a hull: a cylinder's two rims (all points cocircular in pairs of planes), and a cube's
  // faces sampled on a grid (all but the corners on a face's plane). 20k each: CGAL's time grows about
  // quadratically on the rims (ours did too, refining depth first: 17.8 s for 200k).
  std::vector<Vector3d> rims;
  for (int i = 0; i < 10000; ++i) {
    const double t = 2 * M_PI * i / 10000;
    rims.emplace_back(0.05 * std::cos(t), 0.05 * std::sin(t), -0.1);
    rims.emplace_back(0.05 * std::cos(t), 0.05 * std::sin(t), 0.1);
  }
  inputs.emplace_back("20k on a cylinder's rims", rims);
  std::vector<Vector3d> cube_faces;
  for (const Vector3d& p : CubeGrid(59)) {
    if (p.cwiseAbs().maxCoeff() == 1) cube_faces.push_back(p);
  }
  inputs.emplace_back("20k on a cube's faces (grid)", cube_faces);
  std::printf(
      "| input | points | hull vertices | ours (ms) | CGAL (ms) | CGAL / ours |\n| --- | ---: | ---: | ---: "
      "| ---: | ---: |\n");
  double total_ours = 0, total_cgal = 0;
  for (const auto& input_named : inputs) {
    // (Not a structured binding: C++17 lambdas cannot capture those; clang refuses it.)
    const std::string& name = input_named.first;
    const std::vector<Vector3d>& points = input_named.second;
    size_t vertices = 0;
    const double ours = BestSeconds(3, [&] { vertices = ComputeConvexHull3(points).vertices.size(); });
    const double cgal = BestSeconds(3, [&] {
      std::vector<Point> input;
      input.reserve(points.size());
      for (const Vector3d& p : points) input.emplace_back(p.x(), p.y(), p.z());
      CGAL::Surface_mesh<Point> surface;
      CGAL::convex_hull_3(input.begin(), input.end(), surface);
    });
    total_ours += ours, total_cgal += cgal;
    std::printf("| %s | %zu | %zu | %.2f | %.2f | %.2f |\n", name.c_str(), points.size(), vertices,
                1e3 * ours, 1e3 * cgal, cgal / ours);
    std::fflush(stdout);
  }
  std::printf("| all | | | %.2f | %.2f | %.2f |\n", 1e3 * total_ours, 1e3 * total_cgal,
              total_cgal / total_ours);
}

}  // namespace
}  // namespace swz::geometry
