// SPDX-License-Identifier: BSD-3-Clause
// Packing efficiency: exact bounding volumes on shapes with known answers, and the paper's two numbers
// for the shipped I-section passive link.
#include "swz/packing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "input_error_matchers.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/urdf_loader.h"
#include "test_robots.h"

namespace swz {
namespace {

TEST(BoundingVolumes, RotatedBoxIsFoundWhateverTheTurn) {
  // The corners of a 0.3 x 0.1 x 2 box turned by 30 deg about its long axis z, and shifted.
  std::vector<Eigen::Vector3d> corners;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(DegToRad(30), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int c = 0; c < 8; ++c) {
    corners.push_back(R * Eigen::Vector3d(c & 1 ? 0.15 : -0.15, c & 2 ? 0.05 : -0.05, c & 4 ? 1 : -1) +
                      Eigen::Vector3d(3, -2, 5));
  }
  const AxisBoundingVolumes v = BoundingVolumesAlongAxis(corners, Eigen::Vector3d(0, 0, -4));
  EXPECT_NEAR(v.length_m, 2, 1e-12);
  EXPECT_NEAR(v.cuboid_width_m, 0.3, 1e-12);
  EXPECT_NEAR(v.cuboid_depth_m, 0.1, 1e-12);
  EXPECT_NEAR(v.cylinder_radius_m, std::hypot(0.15, 0.05), 1e-12);  // the section's circumcircle
}

TEST(BoundingVolumes, SmallestCircleAgainstBruteForce) {
  std::mt19937 rng(4);
  std::normal_distribution<double> g(0, 1);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 12; ++i) points.emplace_back(g(rng), g(rng), 10 * g(rng));
    const AxisBoundingVolumes v = BoundingVolumesAlongAxis(points, Eigen::Vector3d::UnitZ());
    // Every point is inside; and no circle through 2 or 3 of the points that holds them all is smaller.
    const Eigen::Vector3d w = Eigen::Vector3d::UnitZ(), u = w.unitOrthogonal(), n = w.cross(u);
    std::vector<Eigen::Vector2d> q;
    for (const auto& p : points) q.emplace_back(p.dot(u), p.dot(n));
    for (const auto& p : q) EXPECT_LE((p - v.cylinder_centre_m).norm(), v.cylinder_radius_m + 1e-12);
    double best = HUGE_VAL;
    auto consider = [&](const Eigen::Vector2d& c, double r) {
      for (const auto& p : q) {
        if ((p - c).norm() > r + 1e-12) return;
      }
      best = std::min(best, r);
    };
    for (size_t i = 0; i < q.size(); ++i) {
      for (size_t j = i + 1; j < q.size(); ++j) {
        consider(0.5 * (q[i] + q[j]), 0.5 * (q[i] - q[j]).norm());
        for (size_t k = j + 1; k < q.size(); ++k) {
          const Eigen::Vector2d b = q[j] - q[i], c = q[k] - q[i];
          const double d = 2 * (b.x() * c.y() - b.y() * c.x());
          if (std::abs(d) < 1e-12) continue;
          const Eigen::Vector2d centre =
              q[i] + Eigen::Vector2d(c.y() * b.squaredNorm() - b.y() * c.squaredNorm(),
                                     b.x() * c.squaredNorm() - c.x() * b.squaredNorm()) /
                         d;
          consider(centre, (centre - q[i]).norm());
        }
      }
    }
    EXPECT_NEAR(v.cylinder_radius_m, best, 1e-9);
  }
}

TEST(Packing, PassiveLinkHasThePapersEfficiencies) {
  const RobotModel model = LoadRobotModel(test::SourcePath("robots/3rrs_iztech_mesh.urdf"));
  int passive = 0;
  for (const MeshPacking& p : MeshPackingOf(model)) {
    if (p.link_name.find("_passive_link") == std::string::npos) continue;
    ++passive;
    EXPECT_EQ(p.axis_rule, "knee to ball");
    EXPECT_NEAR(p.cuboid_efficiency(), 0.541, 0.0005);    // Sec. 3.3.1: 0.541
    EXPECT_NEAR(p.cylinder_efficiency(), 0.311, 0.0005);  // and 0.311
    EXPECT_NEAR(p.bounds.length_m, 0.855, 1e-6);
  }
  EXPECT_EQ(passive, 3);
}

TEST(Packing, BoxMeshPacksPerfectlyAndOpenMeshesAreRefused) {
  RobotModel model = test::IzmirInCode();
  CollisionShape s;
  s.type = CollisionShape::Type::kMesh;
  s.link_name = "leg1_passive_link";
  std::vector<Eigen::Vector3d> v;
  for (int c = 0; c < 8; ++c) v.emplace_back(c & 1 ? 0.775 : 0, c & 2 ? 0.03 : -0.03, c & 4 ? 0.05 : -0.05);
  std::vector<std::array<int, 3>> f = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                       {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  s.mesh = MakeTriangleMesh(v, f, "beam.stl");
  model.bodies[static_cast<int>(BodyId::kPassive1)].shapes = {s};
  const auto rows = MeshPackingOf(model);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR(rows[0].cuboid_efficiency(), 1, 1e-12);
  EXPECT_NEAR(rows[0].cylinder_efficiency(), 0.06 * 0.1 / (kPi * (0.03 * 0.03 + 0.05 * 0.05)), 1e-12);
  f.pop_back();
  model.bodies[static_cast<int>(BodyId::kPassive1)].shapes[0].mesh = MakeTriangleMesh(v, f, "beam.stl");
  EXPECT_TRUE(test::ThrowsInputError([&] { MeshPackingOf(model); }, "^beam\\.stl: mesh is not closed"));
}

}  // namespace
}  // namespace swz
