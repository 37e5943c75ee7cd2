// SPDX-License-Identifier: BSD-3-Clause
// r_S3: the reported disk is free of interference and joint-limit violations (checked independently,
// pair by pair, at random poses inside it), its limit really fails, and both collision methods agree.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "swz/collision_pairs.h"
#include "swz/interference.h"
#include "swz/joint_limits.h"
#include "swz/link_poses.h"
#include "swz/pose_sampling.h"
#include "swz/robot_loader.h"
#include "swz/singularity.h"
#include "swz/slice_search.h"
#include "swz/srdf_loader.h"
#include "test_robots.h"

namespace swz {
namespace {

/// S3(q) = 0 by brute force: reachable, S2 of the centre's sign, every joint within limits, every pair free.
bool SafeByBruteForce(const RobotModel& model, const PlatformPose& x, const WorkingMode& mode, double s2_sign,
                      InterferenceChecker* checker) {
  const PoseSolution s = SolvePose(model, x, mode);
  if (!s.reachable || !(s2_sign * GainSingularity(model, s) > 0)) return false;
  const auto X = BodyPoses(model, s);
  for (const JointLimitState& j : JointLimitStates(model, s, X)) {
    if (j.margin_rad < 0) return false;
  }
  checker->SetBodyPoses(X);
  for (int k = 0; k < static_cast<int>(checker->pairs().size()); ++k) {
    if (checker->Check(k).interferes) return false;
  }
  return true;
}

RobotModel ShippedRobot() {
  return LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
}

TEST(S3Search, ReportedDiskIsSafeAndItsLimitFails) {
  const RobotModel model = ShippedRobot();
  ASSERT_FALSE(model.srdf_path.empty());
  InterferenceChecker checker(model, CollisionBackend::kFcl);
  SliceSearchOptions options;
  options.angle_step_rad = DegToRad(0.5);
  int limited_by_s3 = 0;
  for (double z : {0.5, 0.8, 1.1}) {
    const SliceResult slice = SearchSlice(model, z, options);
    ASSERT_TRUE(slice.centre_reachable);
    EXPECT_LE(slice.s3.radius_rad, slice.s2.radius_rad);
    const double sign = slice.s2_at_centre > 0 ? 1 : -1;
    limited_by_s3 += slice.s3.radius_rad < slice.s2.radius_rad;
    std::mt19937 rng(static_cast<unsigned>(z * 100));
    std::uniform_real_distribution<double> unit(0, 1);
    const double inner = slice.s3.radius_rad - options.angle_step_rad;
    for (int k = 0; k < 300 && inner > 0; ++k) {
      const double w = 2 * kPi * unit(rng), t = inner * std::sqrt(unit(rng));
      EXPECT_TRUE(
          SafeByBruteForce(model, {t * std::cos(w), t * std::sin(w), z}, options.mode, sign, &checker))
          << "z " << z << " w " << w << " t " << t;
    }
    EXPECT_FALSE(SafeByBruteForce(model, slice.s3.limiting_pose, options.mode, sign, &checker)) << z;
    const double w3 = slice.s3.direction_rad, r3 = slice.s3.radius_rad;
    EXPECT_TRUE(
        SafeByBruteForce(model, {r3 * std::cos(w3), r3 * std::sin(w3), z}, options.mode, sign, &checker));
  }
  EXPECT_GE(limited_by_s3, 1) << "interference and joint limits never bite";
}

TEST(S3Search, FclAndTriangleTestGiveTheSameRadius) {
  const RobotModel model = ShippedRobot();
  SliceSearchOptions fcl;
  fcl.angle_step_rad = DegToRad(0.5);
  SliceSearchOptions both = fcl;
  both.collision = CollisionBackend::kBoth;
  SliceSearchOptions triangle = fcl;
  triangle.collision = CollisionBackend::kTriangle;
#if defined(SWZ_SANITIZED)
  const std::vector<double> heights_m = {0.6};  // 200 s for three under the sanitizers
#else
  const std::vector<double> heights_m = {0.45, 0.6, 1.0};
#endif
  for (double z : heights_m) {
    const SliceResult a = SearchSlice(model, z, fcl);
    const SliceResult b = SearchSlice(model, z, both);
    const SliceResult c = SearchSlice(model, z, triangle);
    EXPECT_NEAR(a.s3.radius_rad, b.s3.radius_rad, 1e-8) << z;
    EXPECT_NEAR(a.s3.radius_rad, c.s3.radius_rad, 1e-8) << z;
    EXPECT_GT(b.cross_check.poses, 0);
    EXPECT_TRUE(b.cross_check.disagreements.empty()) << b.cross_check.disagreements.front().pair;
    EXPECT_EQ(b.cross_check.agreements, b.cross_check.pair_checks);
  }
}

TEST(S3Search, FclAndTriangleTestAgreeOnEveryPairAtRandomPoses) {
  // Over the whole workspace, tilts up to 60 deg, where links do come close and do collide.
  const RobotModel model = ShippedRobot();
  InterferenceChecker checker(model, CollisionBackend::kBoth);
  long long checks = 0, colliding = 0;
  for (const WorkingMode& mode : {WorkingMode{Branch::kOut, Branch::kOut, Branch::kOut},
                                  WorkingMode{Branch::kIn, Branch::kIn, Branch::kIn}}) {
    for (const PoseSolution& pose : SampleReachablePoses(model, mode, 1500, 5, DegToRad(60))) {
      checker.SetBodyPoses(BodyPoses(model, pose));
      for (int k = 0; k < static_cast<int>(checker.pairs().size()); ++k) {
        const PairVerdict v = checker.Check(k);
        ASSERT_TRUE(v.fcl_checked && v.triangle_checked);
        ++checks;
        colliding += v.fcl_interferes;
        EXPECT_FALSE(v.disagree()) << ShapePairName(model, checker.pairs()[k]) << " at z " << pose.pose.z_m;
      }
    }
  }
  EXPECT_GT(checks, 100000);
  EXPECT_GT(colliding, 100) << "no colliding pair sampled: the comparison would be vacuous";
}

}  // namespace
}  // namespace swz

namespace swz {
namespace {

TEST(S3Search, InterferenceBoundsTheDiskAndEveryPoseInsideIsFree) {
  const RobotModel model = test::RobotWithTool();
  InterferenceChecker checker(model, CollisionBackend::kFcl);
  const PlatformSpeedTable speeds(model);
  int by_interference = 0;
  for (SearchMethod method : {SearchMethod::kCover, SearchMethod::kRays}) {
    SliceSearchOptions options;
    options.method = method;
    options.angle_step_rad = DegToRad(0.25);
    for (double z : {0.9, 1.0, 1.1}) {
      const SliceResult slice = SearchSlice(model, z, options, &speeds);
      ASSERT_TRUE(slice.centre_reachable);
      by_interference += slice.s3.limit == LimitKind::kInterference;
      const double sign = slice.s2_at_centre > 0 ? 1 : -1;
      std::mt19937 rng(static_cast<unsigned>(z * 1000));
      std::uniform_real_distribution<double> unit(0, 1);
      const double inner = slice.s3.radius_rad - options.angle_step_rad;
      for (int k = 0; k < 400 && inner > 0; ++k) {
        const double w = 2 * kPi * unit(rng), t = inner * std::sqrt(unit(rng));
        EXPECT_TRUE(
            SafeByBruteForce(model, {t * std::cos(w), t * std::sin(w), z}, options.mode, sign, &checker))
            << SearchMethodName(method) << " z " << z << " w " << w << " t " << t;
      }
      EXPECT_FALSE(SafeByBruteForce(model, slice.s3.limiting_pose, options.mode, sign, &checker));
    }
  }
  EXPECT_GE(by_interference, 4) << "the tool should bound r_S3 by interference";
}

}  // namespace
}  // namespace swz
