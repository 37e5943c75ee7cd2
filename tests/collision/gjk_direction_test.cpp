// SPDX-License-Identifier: BSD-3-Clause
// The GJK direction finder and the convex hulls behind the support-gap bound (src/collision/
// gjk_direction.h, convex_hull.h), against exact oracles (CGAL): along NearestDirection the support gap
// is the exact distance of two convex solids to 1e-9 m (it can never exceed it: SupportGap is a bound
// for any direction), from any start; the hull holds every input point (exact orientation predicates)
// and is a closed surface made of input points.
#include "collision/gjk_direction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "collision/exact_distance_oracle.h"
#include "geometry/convex_hull.h"
#include "geometry/exact_predicates.h"

namespace swz::collision {
namespace {

using geometry::ComputeConvexHull3;
using geometry::ConvexHull3;
using geometry::Orient3DPlane;

using Eigen::Vector3d;
using test::At;
using test::RandomRotation;

/// `n` random points in a box of half sizes `half_m` about the origin.
std::vector<Vector3d> RandomCloud(std::mt19937& rng, int n, const Vector3d& half_m) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vector3d> points;
  for (int i = 0; i < n; ++i) points.push_back(half_m.cwiseProduct(Vector3d(u(rng), u(rng), u(rng))));
  return points;
}

SupportShape Points(const std::vector<Vector3d>* points_S, const Eigen::Isometry3d& X_WS) {
  SupportShape s;
  s.kind = SupportShape::Kind::kPoints;
  s.points_S = points_S;
  s.X_WS = X_WS;
  return s;
}

std::vector<Vector3d> Placed(const std::vector<Vector3d>& points_S, const Eigen::Isometry3d& X_WS) {
  std::vector<Vector3d> out;
  for (const Vector3d& p : points_S) out.push_back(X_WS * p);
  return out;
}

TEST(ConvexHull3, HoldsEveryPointAndIsAClosedSurfaceOfInputPoints) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 60; ++trial) {
    const std::vector<Vector3d> cloud = RandomCloud(rng, 4 + trial * 3, Vector3d(0.3, 0.2, 0.1));
    const ConvexHull3 hull = ComputeConvexHull3(cloud);
    ASSERT_GE(hull.vertices.size(), 4u) << trial;
    ASSERT_EQ(hull.vertices.size(), hull.input_indices.size());
    for (size_t i = 0; i < hull.vertices.size(); ++i)
      EXPECT_EQ(hull.vertices[i], cloud[hull.input_indices[i]]);
    // Every directed edge once, and its reverse once: closed and consistently oriented.
    std::map<std::pair<int, int>, int> edges;
    for (const auto& t : hull.triangles) {
      for (int c = 0; c < 3; ++c) ++edges[{t[c], t[(c + 1) % 3]}];
    }
    for (const auto& [edge, count] : edges) {
      EXPECT_EQ(count, 1);
      EXPECT_EQ(edges.count({edge.second, edge.first}), 1u);
    }
    // Counter-clockwise seen from outside: no input point beyond any face (exactly).
    for (const auto& t : hull.triangles) {
      const Orient3DPlane plane(hull.vertices[t[0]], hull.vertices[t[1]], hull.vertices[t[2]]);
      for (const Vector3d& p : cloud) EXPECT_LE(plane.Side(p), 0) << trial;
    }
  }
}

TEST(ConvexHull3, FacePointsAreNotVerticesAndFlatSetsHaveNoHull) {
  std::vector<Vector3d> cube;
  for (int c = 0; c < 8; ++c) cube.emplace_back(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1);
  std::vector<Vector3d> with_extras = cube;
  for (int axis = 0; axis < 3; ++axis) {
    with_extras.push_back(Vector3d::Unit(axis));
    with_extras.push_back(-Vector3d::Unit(axis));
  }
  with_extras.emplace_back(1, 1, 0);         // on an edge
  with_extras.emplace_back(0.1, -0.2, 0.3);  // inside
  const ConvexHull3 hull = ComputeConvexHull3(with_extras);
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_EQ(hull.triangles.size(), 12u);
  std::mt19937 rng(5);
  const std::vector<Vector3d> flat = RandomCloud(rng, 30, Vector3d(1, 1, 0));
  EXPECT_TRUE(ComputeConvexHull3(flat).vertices.empty());
  EXPECT_TRUE(ComputeConvexHull3({Vector3d::Zero(), Vector3d::UnitX(), Vector3d::UnitY()}).vertices.empty());
}

// Random hulls at random poses, apart and overlapping: the gap along the direction found is within
// 1e-9 m of the exact distance when they are apart (and never above it), and no positive gap is claimed
// when they overlap; the start direction (cold, the right one, a wrong one) does not matter.
TEST(NearestDirection, RandomHullsAreTightFromAnyStart) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int apart = 0, overlapping = 0;
  long cold_calls = 0, warm_calls = 0, warm_restart_calls = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const std::vector<Vector3d> a_S =
        ComputeConvexHull3(RandomCloud(rng, 12 + trial % 30, Vector3d(0.3, 0.1, 0.2))).vertices;
    const std::vector<Vector3d> b_S =
        ComputeConvexHull3(RandomCloud(rng, 6 + trial % 17, Vector3d(0.1, 0.25, 0.15))).vertices;
    const Eigen::Isometry3d X_a = At(RandomRotation(rng), 0.2 * Vector3d(u(rng), u(rng), u(rng)));
    const Eigen::Isometry3d X_b = At(RandomRotation(rng), 0.7 * Vector3d(u(rng), u(rng), u(rng)));
    const SupportShape a = Points(&a_S, X_a), b = Points(&b_S, X_b);
    const double exact_m = test::ExactDistance(Placed(a_S, X_a), Placed(b_S, X_b)).distance_m();
    const Vector3d wrong = Vector3d(u(rng), u(rng), u(rng));
    for (const Vector3d& start : {Vector3d(Vector3d::Zero()), wrong}) {
      const GjkDirection d = NearestDirection(a, b, start);
      if (exact_m > 1e-9) {
        ASSERT_NE(d.n_W, Vector3d::Zero()) << trial;
        const double gap_m = SupportGap(a, b, d.n_W);
        EXPECT_LE(gap_m, exact_m + 1e-15) << trial;
        EXPECT_GE(gap_m, exact_m - 1e-9)
            << trial << " start " << start.transpose() << ", " << d.iterations << " iterations";
        EXPECT_GE(d.upper_m, exact_m - 1e-12) << trial;
        // Warm: started from the answer, the same gap, in fewer support calls on the whole.
        const GjkDirection warm = NearestDirection(a, b, d.n_W);
        EXPECT_GE(SupportGap(a, b, warm.n_W), exact_m - 1e-9) << trial;
        (start == Vector3d::Zero() ? cold_calls : warm_calls) += d.iterations;
        warm_restart_calls += start == Vector3d::Zero() ? warm.iterations : 0;
      } else {
        EXPECT_TRUE(d.n_W == Vector3d::Zero() || SupportGap(a, b, d.n_W) <= 1e-12) << trial;
      }
    }
    (exact_m > 1e-9 ? apart : overlapping)++;
  }
  EXPECT_GT(apart, 500);
  EXPECT_GT(overlapping, 50);
  std::printf("support calls: from the centres %ld, from a random direction %ld, from the answer %ld\n",
              cold_calls, warm_calls, warm_restart_calls);
  EXPECT_LT(warm_restart_calls, cold_calls);
}

// `enough_m` ends the search early, with a gap above it.
TEST(NearestDirection, StopsOnceTheGapIsEnough) {
  std::mt19937 rng(12);
  const std::vector<Vector3d> a_S =
      ComputeConvexHull3(RandomCloud(rng, 40, Vector3d(0.2, 0.2, 0.2))).vertices;
  const SupportShape a = Points(&a_S, Eigen::Isometry3d::Identity());
  const SupportShape b = Points(&a_S, At(Eigen::Matrix3d::Identity(), Vector3d(1.0, 0.3, -0.2)));
  const GjkDirection full = NearestDirection(a, b, Vector3d::Zero());
  const GjkDirection early = NearestDirection(a, b, Vector3d::Zero(), 0.1);
  EXPECT_GT(early.gap_m, 0.1);
  EXPECT_LT(early.iterations, full.iterations);
}

// Degenerate poses: aligned boxes face to face (FCL #508's case), edge on edge, a box on a point set's
// face, a sphere and a cylinder at known distances.
TEST(NearestDirection, DegenerateAndCurvedPairsAreTight) {
  SupportShape box_a, box_b;
  box_a.box.half_m = Vector3d(0.2, 0.1, 0.05);
  box_b.box.half_m = Vector3d(0.1, 0.1, 0.1);
  for (const Vector3d& centre : {Vector3d(0.5, 0, 0), Vector3d(0.3 + 1e-6, 0, 0), Vector3d(0.5, 0.4, 0.3),
                                 Vector3d(0.3, 0.2 + 1e-3, 0.15 + 1e-3), Vector3d(0.0, 0.0, 0.15 + 1e-9)}) {
    box_b.box.centre_W = centre;
    const Vector3d gaps = (centre.cwiseAbs() - box_a.box.half_m - box_b.box.half_m).cwiseMax(0.0);
    const double exact_m = gaps.norm();
    const GjkDirection d = NearestDirection(box_a, box_b, Vector3d::Zero());
    ASSERT_NE(d.n_W, Vector3d::Zero()) << centre.transpose();
    EXPECT_NEAR(SupportGap(box_a, box_b, d.n_W), exact_m, 1e-12) << centre.transpose();
  }
  SupportShape sphere, cylinder;
  sphere.kind = SupportShape::Kind::kSphere;
  sphere.radius_m = 0.05;
  cylinder.kind = SupportShape::Kind::kCylinder;
  cylinder.radius_m = 0.1;
  cylinder.half_length_m = 0.3;
  cylinder.X_WS =
      At(Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix(), Vector3d(0.1, -0.2, 0.3));
  const std::vector<std::pair<Vector3d, double>> cases = {
      {Vector3d(0, 0, 0.5), 0.5 - 0.3 - 0.05},                        // beyond the cap, on the axis
      {Vector3d(0.4, 0, 0.1), 0.4 - 0.1 - 0.05},                      // beside the side
      {Vector3d(0.3, 0.4, 0.6), std::hypot(0.5 - 0.1, 0.3) - 0.05}};  // beyond the rim
  for (const auto& [centre_S, exact_m] : cases) {
    sphere.X_WS = At(Eigen::Matrix3d::Identity(), cylinder.X_WS * centre_S);
    const GjkDirection d = NearestDirection(cylinder, sphere, Vector3d::Zero());
    ASSERT_NE(d.n_W, Vector3d::Zero());
    EXPECT_NEAR(SupportGap(cylinder, sphere, d.n_W), exact_m, 1e-9) << centre_S.transpose();
    EXPECT_LE(SupportGap(cylinder, sphere, d.n_W), exact_m + 1e-15);
  }
}

}  // namespace
}  // namespace swz::collision
