// SPDX-License-Identifier: BSD-3-Clause
// The public, stateless pose verdict (swz::EvaluatePose, swz/pose_margins.h) is the internal prover's
// (margins/pose_evaluator.h) on the pose's own slice, and what it calls proven holds: every pose of a
// level's safe disk satisfies that level.
#include "swz/pose_margins.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "margins/pose_evaluator.h"
#include "swz/angles.h"
#include "swz/robot_loader.h"
#include "test_robots.h"

namespace swz {
namespace {

void ExpectSameVerdict(const PoseVerdict& a, const PoseVerdict& b, const std::string& where) {
  EXPECT_EQ(a.ok, b.ok) << where;
  EXPECT_EQ(a.reachable, b.reachable) << where;
  EXPECT_EQ(a.safe_radius_rad, b.safe_radius_rad) << where;
  EXPECT_EQ(a.limit, b.limit) << where;
  EXPECT_EQ(a.leg, b.leg) << where;
  EXPECT_EQ(a.element, b.element) << where;
}

TEST(EvaluatePose, EqualsTheProversVerdictOnThePosesSliceAtRandomPoses) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  PoseCheckOptions options;
  options.angle_step_rad = DegToRad(0.5);
  const PlatformSpeedTable speeds(model);
  test::PoseSampler sampler(31, 40, 0.2, 1.5);
  int ok[3] = {0, 0, 0}, failing[3] = {0, 0, 0};
  for (int n = 0; n < 120; ++n) {
    const PlatformPose x = sampler.Next();
    const std::string where = "pose " + std::to_string(n) + " (" + std::to_string(x.alpha_rad) + ", " +
                              std::to_string(x.beta_rad) + ", " + std::to_string(x.z_m) + ")";
    const PoseEvaluation e = EvaluatePose(model, x, options, &speeds);
    // The prover as the searches drive it: the pose's slice, the rates over the disk of its tilt.
    internal::PoseEvaluator prover(model, options, &speeds);
    prover.SetSlice(x.z_m);
    prover.SetRadiusBound(std::hypot(x.alpha_rad, x.beta_rad));
    const ConstraintLevel levels[] = {ConstraintLevel::kS1, ConstraintLevel::kS2, ConstraintLevel::kS3};
    for (int l = 0; l < 3; ++l) {
      const PoseVerdict v = prover.Evaluate(x.alpha_rad, x.beta_rad, levels[l]);
      ExpectSameVerdict(e.at(levels[l]), v, where + " S" + std::to_string(l + 1));
      ++(v.ok ? ok[l] : failing[l]);
    }
    ExpectSameVerdict(e.margins.verdict, e.s3, where + " margins");
    EXPECT_EQ(e.safe(), e.s3.ok);
    EXPECT_EQ(e.pose.z_m, x.z_m);
    // The levels nest: S3 includes S2, S2 includes S1.
    EXPECT_TRUE(!e.s3.ok || e.s2.ok) << where;
    EXPECT_TRUE(!e.s2.ok || e.s1.ok) << where;
    // The margins are the pose's: reachable poses have a positive leg margin (m) and 9 joints.
    if (e.s1.ok) {
      EXPECT_GT(e.margins.leg_margin_m, 0) << where;
      EXPECT_EQ(e.margins.joints.size(), 9u) << where;
    }
  }
  // Both answers occur at every level (the comparison is not of constant verdicts).
  for (int l = 0; l < 3; ++l) {
    EXPECT_GT(ok[l], 10) << "S" << l + 1;
    EXPECT_GT(failing[l], 10) << "S" << l + 1;
  }
}

TEST(EvaluatePose, EveryPoseOfALevelsSafeDiskSatisfiesTheLevel) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  PoseCheckOptions options;
  options.angle_step_rad = DegToRad(0.5);
  test::PoseSampler sampler(7, 20, 0.5, 1.2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  int disks = 0;
  for (int n = 0; n < 40; ++n) {
    const PlatformPose x = sampler.Next();
    const PoseEvaluation e = EvaluatePose(model, x, options);
    for (const ConstraintLevel level : {ConstraintLevel::kS1, ConstraintLevel::kS2, ConstraintLevel::kS3}) {
      const PoseVerdict& v = e.at(level);
      if (!v.ok) {
        EXPECT_EQ(v.safe_radius_rad, 0);
        continue;
      }
      ++disks;
      // Poses on and inside the disk's rim, at the same heave.
      for (int k = 0; k < 6; ++k) {
        const double w = 2 * kPi * unit(rng), t = (k < 3 ? 1.0 : unit(rng)) * v.safe_radius_rad;
        const PlatformPose q{x.alpha_rad + t * std::cos(w), x.beta_rad + t * std::sin(w), x.z_m};
        EXPECT_TRUE(EvaluatePose(model, q, options).at(level).ok)
            << "level " << static_cast<int>(level) << " pose " << n << " radius " << v.safe_radius_rad;
      }
    }
  }
  EXPECT_GT(disks, 20);
}

}  // namespace
}  // namespace swz
