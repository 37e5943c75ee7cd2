// SPDX-License-Identifier: BSD-3-Clause
// Inverse kinematics: the loop-closure equations of Patel et al. (2017) vanish at every solved pose.
#include "swz/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "swz/error.h"
#include "swz/link_poses.h"
#include "test_robots.h"

namespace swz {
namespace {

using test::AllWorkingModes;
using test::PoseSampler;

TEST(Kinematics, LoopClosureResidualsVanishOnEveryBranch) {
  const RobotModel model = test::IzmirInCode();
  for (const WorkingMode& mode : AllWorkingModes()) {
    PoseSampler sampler(7);
    int solved = 0;
    for (int k = 0; k < 400; ++k) {
      const PoseSolution s = SolvePose(model, sampler.Next(), mode);
      if (!s.reachable) continue;
      ++solved;
      const Eigen::Vector3d theta = Thetas(s), phi = Phis(s);
      EXPECT_LT(LoopClosureResidual(model, theta, phi, s).cwiseAbs().maxCoeff(), 1e-12);  // eq. (5)
      EXPECT_LT(LossConstraint(model, theta, s).cwiseAbs().maxCoeff(), 1e-12);            // eq. (6)
      EXPECT_LT(GainConstraint(model, theta, phi).cwiseAbs().maxCoeff(), 1e-12);          // eqs. (8)-(10)
    }
    EXPECT_GT(solved, 100) << WorkingModeName(mode);
  }
}

TEST(Kinematics, BallCentresStayInTheirLegPlanes) {
  // The parasitic motions (p_x, p_y, gamma) exist to keep each spherical joint in its leg's plane.
  for (double psi1 : {0.0, DegToRad(120), DegToRad(33)}) {
    const RobotModel model = test::IzmirInCode(psi1);
    PoseSampler sampler(11, 40);
    for (int k = 0; k < 300; ++k) {
      const PoseSolution s = SolvePose(model, sampler.Next(), {Branch::kOut, Branch::kOut, Branch::kOut});
      ASSERT_TRUE(s.parasitic_ok);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(model.legs[i].normal_B().dot(s.legs[i].p_BoPi_B), 0, 1e-14);
      }
      EXPECT_LT((s.R_BP - PlatformRotation(s.pose.alpha_rad, s.pose.beta_rad, s.gamma_rad)).norm(), 1e-14);
      EXPECT_NEAR(s.p_BoPo_B.z(), s.pose.z_m, 0);
    }
  }
}

TEST(Kinematics, ParasiticYawIsTheRootNearZero) {
  // Residual of sin(g)(m11 + m22) + cos(g)(m21 - m12) = 0 and continuity with gamma(0, 0) = 0.
  PoseSampler sampler(3, 60);
  for (int k = 0; k < 500; ++k) {
    const PlatformPose x = sampler.Next();
    const double g = ParasiticYaw(x.alpha_rad, x.beta_rad);
    const Eigen::Matrix3d M = PlatformRotation(x.alpha_rad, x.beta_rad, 0);
    EXPECT_NEAR(std::sin(g) * (M(0, 0) + M(1, 1)) + std::cos(g) * (M(1, 0) - M(0, 1)), 0, 1e-14);
    EXPECT_LT(std::abs(g), kPi / 2);
  }
  EXPECT_EQ(ParasiticYaw(0.3, 0), 0.0);
  EXPECT_EQ(ParasiticYaw(0, -0.3), 0.0);
}

TEST(Kinematics, BranchOutPutsTheKneeAwayFromTheCentralAxis) {
  const RobotModel model = test::IzmirInCode();
  PoseSampler sampler(5, 20, 0.5, 1.4);
  int checked = 0;
  for (int k = 0; k < 200; ++k) {
    const PlatformPose x = sampler.Next();
    for (Branch branch : {Branch::kOut, Branch::kIn}) {
      const PoseSolution s = SolvePose(model, x, {branch, branch, branch});
      if (!s.reachable) continue;
      for (int i = 0; i < 3; ++i) {
        // Signed side of the line b_i -> p_i in the leg plane (radial, z): knee vs. the base centre.
        const Eigen::Vector3d u = model.legs[i].radial_B();
        const Eigen::Vector3d bp = s.legs[i].p_BoPi_B - model.legs[i].p_BoBi_B;
        const Eigen::Vector3d ba = s.legs[i].p_BoAi_B - model.legs[i].p_BoBi_B;
        const Eigen::Vector3d bo = -model.legs[i].p_BoBi_B;
        auto side = [&](const Eigen::Vector3d& v) { return u.dot(bp) * v.z() - bp.z() * u.dot(v); };
        const bool opposite = side(ba) * side(bo) < 0;
        EXPECT_EQ(opposite, branch == Branch::kOut) << "leg " << i << " z " << x.z_m;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 300);
}

TEST(Kinematics, UnreachablePosesAreReportedPerLeg) {
  const RobotModel model = test::IzmirInCode();
  // a = b: at alpha = beta = 0 each ball centre is straight above its base joint, at distance z.
  const PoseSolution low = SolvePose(model, {0, 0, 0.05}, {Branch::kOut, Branch::kOut, Branch::kOut});
  EXPECT_FALSE(low.reachable);
  for (const auto& leg : low.legs) EXPECT_EQ(leg.reach, LegReach::kTooNear);
  const PoseSolution high = SolvePose(model, {0, 0, 1.48}, {Branch::kOut, Branch::kOut, Branch::kOut});
  EXPECT_FALSE(high.reachable);
  for (const auto& leg : high.legs) EXPECT_EQ(leg.reach, LegReach::kTooFar);
  for (const auto& leg : SolvePose(model, {0, 0, 0.9}, {Branch::kIn, Branch::kIn, Branch::kIn}).legs) {
    EXPECT_NEAR(leg.distance_m, 0.9, 1e-15);
  }
}

TEST(Kinematics, UrdfJointChainsCloseTheLoop) {
  // The joint values of a solution, pushed through the URDF's own joint chain, put each leg's ball frame
  // on the platform socket: an independent check of the conventions the loader derived.
  for (const std::string file : {"robots/3rrs_iztech.urdf", "tests/data/3rrs_iztech_relabelled.urdf"}) {
    const RobotModel model = LoadRobotModel(test::SourcePath(file));
    for (const WorkingMode& mode : AllWorkingModes()) {
      PoseSampler sampler(17, 25, 0.5, 1.4);
      for (int k = 0; k < 50; ++k) {
        const PoseSolution s = SolvePose(model, sampler.Next(), mode);
        if (!s.reachable) continue;
        const auto X_B_Body = BodyPoses(model, s);
        for (int i = 0; i < 3; ++i) {
          const Eigen::Vector3d p_ball =
              LegBallPose(model, i, s.legs[i].q_active_rad, s.legs[i].q_passive_rad).translation();
          const Eigen::Vector3d p_socket =
              (X_B_Body[static_cast<int>(BodyId::kPlatform)] * model.legs[i].X_PlatformSocket).translation();
          EXPECT_LT((p_ball - p_socket).norm(), 1e-12) << file << " leg " << i;
          EXPECT_LT((p_ball - s.legs[i].p_BoPi_B).norm(), 1e-12);
          const Eigen::Vector3d p_knee = (X_B_Body[static_cast<int>(PassiveBody(i))]).translation();
          EXPECT_LT((p_knee - s.legs[i].p_BoAi_B).norm(), 1e-12);
        }
      }
    }
  }
}

TEST(Kinematics, ParsesWorkingModes) {
  EXPECT_EQ(ParseWorkingMode("out"), (WorkingMode{Branch::kOut, Branch::kOut, Branch::kOut}));
  EXPECT_EQ(ParseWorkingMode("in"), (WorkingMode{Branch::kIn, Branch::kIn, Branch::kIn}));
  EXPECT_EQ(ParseWorkingMode("out,in,out"), (WorkingMode{Branch::kOut, Branch::kIn, Branch::kOut}));
  EXPECT_EQ(WorkingModeName({Branch::kOut, Branch::kIn, Branch::kOut}), "out,in,out");
  EXPECT_THROW(ParseWorkingMode("up"), InputError);
  EXPECT_THROW(ParseWorkingMode("out,in"), InputError);
  EXPECT_THROW(ParseWorkingMode("out,in,out,in"), InputError);
  EXPECT_THROW(ParseWorkingMode(""), InputError);
}

}  // namespace
}  // namespace swz
