// SPDX-License-Identifier: BSD-3-Clause
// swz plan's planner and trajectories (issue 34): every path returned is re-verified pose by pose by the
// pointwise oracle (tests/search/pointwise_oracle.h, sharing nothing with the proofs) at 0.01 deg and
// 0.1 mm spacing; the same seed gives the same path; a stop outside the zone names what fails there; no
// path within the budget is an error, never a path; the joint trajectory keeps to the URDF's velocity
// limits and the acceleration bound, and its joint angles solve the legs (IK residuals).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "search/pointwise_oracle.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/heave_proofs.h"
#include "swz/joint_trajectory.h"
#include "swz/path_planner.h"
#include "test_robots.h"

namespace swz {
namespace {

/// The shipped robot with its SRDF, as `swz plan` loads it.
RobotModel IzmirFromUrdf() {
  return LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
}

PlatformPose Deg(double a, double b, double z) {
  return {DegToRad(a), DegToRad(b), z};
}

/// A pair at z = 0.5 m between two lobes of the three-lobed S3 region (lobes at 60 and 300 deg): both
/// ends safe, the straight segment between them not (it leaves the region near beta = 0).
const PlatformPose kLobeA = Deg(12.21, 16.74, 0.5), kLobeB = Deg(11.18, -10.7, 0.5);

PlanOptions Options(const RobotModel& model) {
  PlanOptions options;
  options.bounds = RobotPlanBounds(model, options.check);
  return options;
}

/// The independent dense check: every pose of every edge, at most 0.01 deg of tilt and 0.1 mm of heave
/// apart, holds S3 by the pointwise oracle (S2's sign that of the centre pose of its own heave, the
/// reference of the pose verdict). Returns the number of poses checked, -1 at the first failing one.
long long DenseOracleCheck(const RobotModel& model, const std::vector<PlatformPose>& path) {
  PointwiseOracle oracle(model, WorkingMode{Branch::kOut, Branch::kOut, Branch::kOut});
  long long checked = 0;
  for (size_t e = 0; e + 1 < path.size(); ++e) {
    const PlatformPose &a = path[e], &b = path[e + 1];
    const double tilt = std::hypot(b.alpha_rad - a.alpha_rad, b.beta_rad - a.beta_rad);
    const int n = std::max(
        1, static_cast<int>(std::ceil(std::max(tilt / DegToRad(0.01), std::abs(b.z_m - a.z_m) / 1e-4))));
    for (int k = 0; k <= n; ++k) {
      const double s = static_cast<double>(k) / n;
      const PlatformPose x{a.alpha_rad + s * (b.alpha_rad - a.alpha_rad),
                           a.beta_rad + s * (b.beta_rad - a.beta_rad), a.z_m + s * (b.z_m - a.z_m)};
      const PoseSolution centre =
          SolvePose(model, {0, 0, x.z_m}, WorkingMode{Branch::kOut, Branch::kOut, Branch::kOut});
      if (!centre.reachable) return -1;
      const double s2_sign = GainSingularity(model, centre) > 0 ? 1.0 : -1.0;
      if (!oracle.Holds(ConstraintLevel::kS3, x, s2_sign)) return -1;
      ++checked;
    }
  }
  return checked;
}

TEST(PathPlanner, PlansAroundTheRegionsNotchAndEveryPoseHolds) {
  if (!PlannerAvailable()) GTEST_SKIP() << "built without OMPL";
  const RobotModel model = IzmirFromUrdf();
  // The straight segment is not safe (so the planner, not the segment proof, answers).
  ASSERT_LT(DenseOracleCheck(model, {kLobeA, kLobeB}), 0);
  const PlanResult plan = PlanPath(model, {kLobeA, kLobeB}, Options(model));
  // The independent check first: every pose of the answer holds.
  EXPECT_GT(DenseOracleCheck(model, plan.waypoints), 1000);
  ASSERT_EQ(plan.legs.size(), 1u);
  EXPECT_EQ(plan.legs[0].method, "planned");
  ASSERT_GE(plan.waypoints.size(), 3u);
  EXPECT_EQ(plan.waypoints.front().alpha_rad, kLobeA.alpha_rad);
  EXPECT_EQ(plan.waypoints.back().z_m, kLobeB.z_m);
  EXPECT_EQ(plan.edges.size() + 1, plan.waypoints.size());
  for (const PlanEdge& edge : plan.edges) EXPECT_EQ(edge.proof, "segment");
  EXPECT_GE(plan.length, plan.straight_length);
  EXPECT_LE(plan.legs[0].length, plan.legs[0].first_path_length + 1e-12);  // optimised, never longer
}

TEST(PathPlanner, ViasAndStraightLegs) {
  if (!PlannerAvailable()) GTEST_SKIP() << "built without OMPL";
  const RobotModel model = IzmirFromUrdf();
  const PlatformPose start = Deg(0, 0, 0.8), via = Deg(10, 5, 0.9);
  const PlanResult plan = PlanPath(model, {start, via, kLobeA, kLobeB}, Options(model));
  ASSERT_EQ(plan.legs.size(), 3u);
  EXPECT_EQ(plan.legs[0].method, "straight");
  EXPECT_EQ(plan.legs[2].method, "planned");
  // The vias are waypoints, in order.
  EXPECT_NE(
      std::find_if(plan.waypoints.begin(), plan.waypoints.end(),
                   [&](const PlatformPose& x) { return x.alpha_rad == via.alpha_rad && x.z_m == via.z_m; }),
      plan.waypoints.end());
  EXPECT_GT(DenseOracleCheck(model, plan.waypoints), 0);
}

TEST(PathPlanner, TheSameSeedGivesTheSamePath) {
  if (!PlannerAvailable()) GTEST_SKIP() << "built without OMPL";
  const RobotModel model = IzmirFromUrdf();
  PlanOptions options = Options(model);
  options.time_budget_s = 30;  // never the limit: the iterations end RRT*
  const PlanResult a = PlanPath(model, {kLobeA, kLobeB}, options);
  const PlanResult b = PlanPath(model, {kLobeA, kLobeB}, options);
  ASSERT_FALSE(a.legs[0].time_budget_reached);
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (size_t k = 0; k < a.waypoints.size(); ++k) {
    EXPECT_EQ(a.waypoints[k].alpha_rad, b.waypoints[k].alpha_rad);
    EXPECT_EQ(a.waypoints[k].beta_rad, b.waypoints[k].beta_rad);
    EXPECT_EQ(a.waypoints[k].z_m, b.waypoints[k].z_m);
  }
  // Another seed explores otherwise (the first path's vertices differ).
  options.seed = 7;
  const PlanResult c = PlanPath(model, {kLobeA, kLobeB}, options);
  EXPECT_GT(DenseOracleCheck(model, c.waypoints), 0);
  EXPECT_TRUE(c.waypoints.size() != a.waypoints.size() ||
              c.waypoints[1].alpha_rad != a.waypoints[1].alpha_rad);
}

TEST(PathPlanner, AStopOutsideTheZoneNamesWhatFailsThere) {
  if (!PlannerAvailable()) GTEST_SKIP() << "built without OMPL";
  const RobotModel model = IzmirFromUrdf();
  try {
    PlanPath(model, {Deg(0, 0, 0.8), Deg(25, 0, 0.7)}, Options(model));
    FAIL() << "no error";
  } catch (const PlanStopUnsafe& e) {
    EXPECT_EQ(e.stop(), 1);
    EXPECT_EQ(e.limit(), LimitKind::kGainSign);
    EXPECT_NE(std::string(e.what()).find("s2_sign_change"), std::string::npos) << e.what();
  }
  try {
    PlanPath(model, {Deg(6.4, 11.1, 0.45), Deg(0, 0, 0.8)}, Options(model));
    FAIL() << "no error";
  } catch (const PlanStopUnsafe& e) {
    EXPECT_EQ(e.stop(), 0);
    EXPECT_EQ(e.limit(), LimitKind::kJointLimit);
    EXPECT_EQ(e.element(), "leg3_passive_joint");
  }
}

TEST(PathPlanner, NoPathWithinTheBudgetIsAnErrorNeverAPath) {
  if (!PlannerAvailable()) GTEST_SKIP() << "built without OMPL";
  const RobotModel model = IzmirFromUrdf();
  PlanOptions options = Options(model);
  options.time_budget_s = 1e-7;
  EXPECT_THROW(PlanPath(model, {kLobeA, kLobeB}, options), PlanNotFound);
}

/// The trajectory's samples keep to the velocity limits and `a_max`, by its own values and by finite
/// differences of its positions; its joint angles solve the legs; it starts and ends at rest. Returns
/// the largest |velocity| / limit and |acceleration| / a_max reached (so a caller can ask that a limit
/// binds).
std::pair<double, double> CheckTrajectory(const RobotModel& model, const std::vector<PlatformPose>& path,
                                          double a_max) {
  const WorkingMode mode{Branch::kOut, Branch::kOut, Branch::kOut};
  const JointTrajectory t = TimeParametrise(model, mode, path, a_max);
  EXPECT_GT(t.time_s.size(), 10u);
  EXPECT_EQ(t.joint_names,
            (std::vector<std::string>{"leg1_active_joint", "leg2_active_joint", "leg3_active_joint"}));
  EXPECT_EQ(t.waypoint_time_s.size(), path.size());
  const double dt = t.time_s[1] - t.time_s[0];
  double v_ratio = 0, a_ratio = 0;
  for (size_t k = 0; k < t.time_s.size(); ++k) {
    for (int j = 0; j < 3; ++j) {
      const double v_max = model.legs[j].active.velocity_rad_s;
      EXPECT_LE(std::abs(t.velocity_rad_s[k][j]), v_max) << k;
      EXPECT_LE(std::abs(t.acceleration_rad_s2[k][j]), a_max) << k;
      v_ratio = std::max(v_ratio, std::abs(t.velocity_rad_s[k][j]) / v_max);
      a_ratio = std::max(a_ratio, std::abs(t.acceleration_rad_s2[k][j]) / a_max);
    }
    // Finite differences of the positions keep to the limits too (the samples, not only the formula).
    if (k >= 1 && t.time_s[k] - t.time_s[k - 1] > 0.5 * dt) {
      for (int j = 0; j < 3; ++j) {
        const double v = (t.position_rad[k][j] - t.position_rad[k - 1][j]) / (t.time_s[k] - t.time_s[k - 1]);
        EXPECT_LE(std::abs(v), model.legs[j].active.velocity_rad_s * 1.001) << k;
      }
    }
    if (k >= 1 && k + 1 < t.time_s.size() && t.time_s[k + 1] - t.time_s[k] > 0.999 * dt) {
      for (int j = 0; j < 3; ++j) {
        const double a =
            (t.position_rad[k + 1][j] - 2 * t.position_rad[k][j] + t.position_rad[k - 1][j]) / (dt * dt);
        EXPECT_LE(std::abs(a), a_max * 1.001) << k;
      }
    }
    // IK residual: the knee from the active angle theta = theta0 + sign q, at l from the joint, lies at r
    // from the ball centre of the pose.
    const PoseSolution s = SolvePose(model, t.poses[k], mode);
    EXPECT_TRUE(s.reachable);
    for (int i = 0; i < 3; ++i) {
      const LegModel& leg = model.legs[i];
      const double theta = leg.theta_at_zero_rad + leg.theta_sign * t.position_rad[k][i];
      const Eigen::Vector3d knee =
          leg.p_BoBi_B + model.active_length_m *
                             (std::cos(theta) * leg.radial_B() + std::sin(theta) * Eigen::Vector3d::UnitZ());
      EXPECT_NEAR((s.legs[i].p_BoPi_B - knee).norm(), model.passive_length_m, 1e-9) << k;
    }
  }
  // At rest at the start and the end, at the last stop.
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(t.velocity_rad_s.front()[j], 0);
    EXPECT_NEAR(t.velocity_rad_s.back()[j], 0, 1e-12);
  }
  EXPECT_NEAR(t.poses.back().alpha_rad, path.back().alpha_rad, 1e-12);
  return {v_ratio, a_ratio};
}

TEST(JointTrajectory, KeepsToTheLimitsAndSolvesTheLegs) {
  if (!PlannerAvailable()) GTEST_SKIP() << "built without OMPL";
  const RobotModel model = IzmirFromUrdf();
  const PlanResult plan = PlanPath(model, {Deg(0, 0, 0.8), kLobeA, kLobeB, Deg(-20, 5, 1.0)}, Options(model));
  // A low acceleration bound binds (the profile reaches most of it), ...
  const auto [v_low, a_low] = CheckTrajectory(model, plan.waypoints, 3.0);
  EXPECT_GT(a_low, 0.5);
  // ... a high one leaves the velocity limits to bind (some joint reaches most of its limit).
  const auto [v_high, a_high] = CheckTrajectory(model, plan.waypoints, 1000.0);
  EXPECT_GT(v_high, 0.8);
  EXPECT_LT(v_low, v_high + 1e-12);
  EXPECT_LT(a_high, 1.0);
}

TEST(JointTrajectory, NeedsTheVelocityLimits) {
  RobotModel model = IzmirFromUrdf();
  model.legs[1].active.velocity_rad_s = 0;
  const WorkingMode mode{Branch::kOut, Branch::kOut, Branch::kOut};
  try {
    TimeParametrise(model, mode, {Deg(0, 0, 0.8), Deg(5, 0, 0.8)}, 5.0);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("leg2_active_joint"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swz
