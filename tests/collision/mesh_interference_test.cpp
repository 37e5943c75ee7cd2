// SPDX-License-Identifier: BSD-3-Clause
// Interference with meshes: a mesh of a box behaves as the box; FCL and the triangle test agree on
// meshes; a solid inside another is found by both; the shipped mesh robot is never worse than the boxes
// that enclose its meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "input_error_matchers.h"
#include "swz/error.h"
#include "swz/interference.h"
#include "swz/link_poses.h"
#include "swz/robot_loader.h"
#include "swz/slice_search.h"
#include "swz/srdf_loader.h"
#include "swz/triangle_mesh.h"
#include "test_robots.h"
#include "test_shapes.h"

namespace swz {
namespace {

using test::BoxMesh;
using test::BoxShape;
using test::LPrism;
using test::MeshShape;
using test::PlatformAt;
using test::TwoShapes;

Eigen::Isometry3d RandomPose(std::mt19937& rng, double reach_m) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  X.translation() = reach_m * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return X;
}

TEST(MeshInterference, BoxMeshActsAsTheBox) {
  const Eigen::Vector3d size_a(0.4, 0.2, 0.1), size_b(0.3, 0.3, 0.05);
  for (CollisionBackend backend : {CollisionBackend::kFcl, CollisionBackend::kTriangle}) {
    InterferenceChecker boxes(TwoShapes(BoxShape("base_link", size_a), BoxShape("platform_link", size_b)),
                              backend);
    InterferenceChecker meshes(
        TwoShapes(MeshShape("base_link", BoxMesh(size_a)), MeshShape("platform_link", BoxMesh(size_b))),
        backend);
    std::mt19937 rng(3);
    int hits = 0;
    for (int i = 0; i < 3000; ++i) {
      const auto X = PlatformAt(RandomPose(rng, 0.35));
      boxes.SetBodyPoses(X);
      meshes.SetBodyPoses(X);
      const double d = boxes.FclSignedDistance(0);
      if (std::abs(d) < 1e-6) continue;  // within FCL's accuracy of touching
      const bool interferes = boxes.Check(0).interferes;
      EXPECT_EQ(meshes.Check(0).interferes, interferes) << i;
      hits += interferes;
      if (d > 0) {
        EXPECT_NEAR(meshes.FclSignedDistance(0), d, 1e-6);
      }
      EXPECT_LE(meshes.ClearanceLowerBound(0, HUGE_VAL), std::max(d, 0.0) + 1e-9);
    }
    EXPECT_GT(hits, 300);
    EXPECT_LT(hits, 2700);
  }
}

TEST(MeshInterference, FclAndTrianglesAgreeOnNonConvexMeshes) {
  InterferenceChecker checker(
      TwoShapes(MeshShape("base_link", LPrism()), MeshShape("platform_link", BoxMesh({0.3, 0.2, 0.6}))),
      CollisionBackend::kBoth);
  std::mt19937 rng(11);
  int hits = 0, free = 0;
  for (int i = 0; i < 3000; ++i) {
    checker.SetBodyPoses(PlatformAt(RandomPose(rng, 0.8)));
    const double d = checker.FclSignedDistance(0);  // 0 when the surfaces meet
    if (d != 0 && std::abs(d) < 1e-6) continue;     // within FCL's accuracy of touching
    const PairVerdict v = checker.Check(0);
    ASSERT_TRUE(v.fcl_checked && v.triangle_checked);
    EXPECT_FALSE(v.disagree()) << i;
    hits += v.interferes;
    free += !v.interferes;
  }
  EXPECT_GT(hits, 300);
  EXPECT_GT(free, 300);
}

TEST(MeshInterference, SolidInsideAnotherIsFoundByBothMethods) {
  // A small box inside the L's -x-y arm; the L is not convex, so FCL sees only surfaces.
  for (CollisionBackend backend :
       {CollisionBackend::kFcl, CollisionBackend::kTriangle, CollisionBackend::kBoth}) {
    SCOPED_TRACE(CollisionBackendName(backend));
    InterferenceChecker checker(
        TwoShapes(MeshShape("base_link", LPrism()), MeshShape("platform_link", BoxMesh({0.1, 0.1, 0.1}))),
        backend);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(-0.25, -0.25, 0);
    checker.SetBodyPoses(PlatformAt(X));
    PairVerdict v = checker.Check(0);
    EXPECT_TRUE(v.interferes);
    EXPECT_TRUE(v.contained);
    EXPECT_LT(checker.FclSignedDistance(0), 0);
    EXPECT_LE(checker.ClearanceLowerBound(0, HUGE_VAL), 0);
    // In the notch (the removed quarter): free, 0.2 m from the L's inner faces.
    X.translation() = Eigen::Vector3d(0.25, 0.25, 0);
    checker.SetBodyPoses(PlatformAt(X));
    v = checker.Check(0);
    EXPECT_FALSE(v.interferes);
    EXPECT_NEAR(checker.FclSignedDistance(0), 0.2, 1e-9);
    // And the other way round: a non-convex mesh inside a box primitive.
    InterferenceChecker inside_box(
        TwoShapes(BoxShape("base_link", {3, 3, 3}), MeshShape("platform_link", LPrism())), backend);
    inside_box.SetBodyPoses(PlatformAt(Eigen::Isometry3d::Identity()));
    EXPECT_TRUE(inside_box.Check(0).interferes);
    EXPECT_LE(inside_box.FclSignedDistance(0), 0);  // FCL: the L's triangles are in the solid box
    EXPECT_LE(inside_box.ClearanceLowerBound(0, HUGE_VAL), 0);
  }
}

TEST(MeshInterference, OpenMeshesAreRefusedByName) {
  auto open = std::make_shared<TriangleMesh>(*BoxMesh({1, 1, 1}));
  open->triangles.pop_back();
  const auto holed = MakeTriangleMesh(open->vertices_S, open->triangles, "/some/where/holed.stl");
  EXPECT_TRUE(test::ThrowsInputError(
      [&] {
        InterferenceChecker c(TwoShapes(MeshShape("base_link", holed), BoxShape("platform_link", {1, 1, 1})),
                              CollisionBackend::kFcl);
      },
      "^/some/where/holed\\.stl: mesh is not closed \\(edge .* used by 1 triangle\\); collision meshes must "
      "bound "
      "a solid \\(link 'base_link'\\)$"));
}

// The shipped mesh robot's meshes lie inside the boxes of the box robot: at random poses every pair is
// at least as far apart with meshes, and free with meshes whenever free with boxes.
TEST(MeshRobot, MeshesAreNeverCloserThanTheirBoxes) {
  const RobotModel boxes = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const RobotModel meshes = LoadRobot(test::SourcePath("robots/3rrs_iztech_mesh.urdf"));
  InterferenceChecker box_checker(boxes, CollisionBackend::kFcl),
      mesh_checker(meshes, CollisionBackend::kBoth);
  ASSERT_EQ(box_checker.pairs().size(), mesh_checker.pairs().size());
  test::PoseSampler sampler(5, 40, 0.1, 1.4);
  int poses = 0, box_hits = 0, mesh_hits = 0;
  while (poses < 150) {
    const PoseSolution s = SolvePose(boxes, sampler.Next(), {Branch::kOut, Branch::kOut, Branch::kOut});
    if (!s.reachable) continue;
    ++poses;
    const auto X = BodyPoses(boxes, s);
    box_checker.SetBodyPoses(X);
    mesh_checker.SetBodyPoses(X);
    for (int k = 0; k < static_cast<int>(box_checker.pairs().size()); ++k) {
      const double d_box = box_checker.FclSignedDistance(k), d_mesh = mesh_checker.FclSignedDistance(k);
      if (d_box > 0) {
        EXPECT_GE(d_mesh, d_box - 1e-6) << ShapePairName(meshes, mesh_checker.pairs()[k]);
      }
      const bool box_hit = box_checker.Check(k).interferes;
      const PairVerdict mesh = mesh_checker.Check(k);
      EXPECT_FALSE(mesh.disagree()) << ShapePairName(meshes, mesh_checker.pairs()[k]);
      if (mesh.interferes) {
        EXPECT_TRUE(box_hit);
      }
      box_hits += box_hit;
      mesh_hits += mesh.interferes;
    }
  }
  EXPECT_GT(box_hits, 0);  // the sample reaches poses where boxes collide
  EXPECT_LE(mesh_hits, box_hits);
}

// The SWZ with meshes is never smaller than with the boxes that enclose them (interference alone, so
// that the joint limits, the same for both, do not hide the difference).
TEST(MeshRobot, SafeWorkingZoneIsNeverSmallerWithMeshes) {
#if defined(SWZ_SANITIZED)
  GTEST_SKIP() << "5 s in Release, ten times that under the sanitizers; the Release suite runs it";
#endif
  const RobotModel boxes = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const RobotModel meshes = LoadRobot(test::SourcePath("robots/3rrs_iztech_mesh.urdf"));
  SliceSearchOptions options;
  options.angle_step_rad = DegToRad(1);
  options.tolerance_rad = DegToRad(0.5);  // the comparison is within one angular step: a coarse bracket
  options.joint_limits = false;
  int larger = 0, box_interference = 0;
  for (double z : {0.15, 0.25}) {
    SCOPED_TRACE(z);
    const SliceResult box = SearchSlice(boxes, z, options), mesh = SearchSlice(meshes, z, options);
    EXPECT_DOUBLE_EQ(mesh.s2.radius_rad, box.s2.radius_rad);  // same kinematics
    EXPECT_GE(mesh.s3.radius_rad, box.s3.radius_rad - options.angle_step_rad);
    larger += mesh.s3.radius_rad > box.s3.radius_rad + options.angle_step_rad;
    box_interference += box.s3.limit == LimitKind::kInterference;
  }
  EXPECT_GT(box_interference, 0);
  EXPECT_GT(larger, 0);  // the boxes do cost SWZ somewhere here
}

}  // namespace
}  // namespace swz
