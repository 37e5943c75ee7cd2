// SPDX-License-Identifier: BSD-3-Clause
// The numerics rules of the kinematics (kinematics.h, SolvePose and ParasiticYaw; motion_bounds.h,
// KneeSine; joint_limits.h, BallTilt; slice_search.cpp): poses exactly at and within 1e-15 of the leg
// reach boundaries, at the branch cut of the parasitic yaw, and non-finite inputs. Nothing may be NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "swz/angles.h"
#include "swz/error.h"
#include "swz/joint_limits.h"
#include "swz/kinematics.h"
#include "swz/link_poses.h"
#include "swz/motion_bounds.h"
#include "swz/robot_builder.h"
#include "swz/slice_search.h"
#include "swz/swz_run.h"
#include "test_robots.h"

namespace swz {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::nan("");
const WorkingMode kOut{Branch::kOut, Branch::kOut, Branch::kOut};

/// The paper's robot with leg 1 at azimuth 0: at alpha = beta = 0 its ball centre is straight above b_1
/// (a = b), so d_1 = z exactly.
RobotModel Izmir() {
  return test::IzmirInCode(0);
}

/// Every number a reachable solution carries is finite; an unreachable one carries no NaN either.
void ExpectNoNaN(const PoseSolution& s) {
  EXPECT_TRUE(std::isfinite(s.gamma_rad));
  EXPECT_TRUE(s.p_BoPo_B.allFinite());
  EXPECT_TRUE(s.R_BP.allFinite());
  for (const LegSolution& leg : s.legs) {
    EXPECT_FALSE(std::isnan(leg.distance_m));
    if (leg.reach != LegReach::kOk) continue;
    EXPECT_TRUE(std::isfinite(leg.theta_rad) && std::isfinite(leg.phi_rad));
    EXPECT_TRUE(std::isfinite(leg.q_active_rad) && std::isfinite(leg.q_passive_rad));
    EXPECT_TRUE(leg.p_BoAi_B.allFinite());
  }
}

TEST(Numerics, StretchedLegExactlyAtTheBoundaryIsReachable) {
  const RobotModel model = Izmir();
  const double l_plus_r = model.active_length_m + model.passive_length_m;
  const PoseSolution at = SolvePose(model, {0, 0, l_plus_r}, kOut);
  ASSERT_EQ(at.legs[0].distance_m, l_plus_r);
  EXPECT_EQ(at.legs[0].reach, LegReach::kOk);
  // The knee lies on the line b_1 -> p_1: theta = 90 deg, the passive link continues it.
  EXPECT_NEAR(at.legs[0].theta_rad, kPi / 2, 1e-7);
  EXPECT_NEAR(at.legs[0].phi_rad, kPi / 2, 1e-7);
  ExpectNoNaN(at);

  const PoseSolution beyond = SolvePose(model, {0, 0, std::nextafter(l_plus_r, kInf)}, kOut);
  EXPECT_EQ(beyond.legs[0].reach, LegReach::kTooFar);
  EXPECT_FALSE(beyond.reachable);
  ExpectNoNaN(beyond);

  const PoseSolution inside = SolvePose(model, {0, 0, l_plus_r - 1e-15}, kOut);
  EXPECT_EQ(inside.legs[0].reach, LegReach::kOk);
  ExpectNoNaN(inside);
}

TEST(Numerics, FoldedLegExactlyAtTheBoundaryIsReachable) {
  const RobotModel model = Izmir();
  const double r_minus_l = model.passive_length_m - model.active_length_m;  // 0.075 m: r > l
  const PoseSolution at = SolvePose(model, {0, 0, r_minus_l}, kOut);
  ASSERT_EQ(at.legs[0].distance_m, r_minus_l);
  EXPECT_EQ(at.legs[0].reach, LegReach::kOk);
  ExpectNoNaN(at);
  const PoseSolution below = SolvePose(model, {0, 0, std::nextafter(r_minus_l, 0.0)}, kOut);
  EXPECT_EQ(below.legs[0].reach, LegReach::kTooNear);
  ExpectNoNaN(below);
  const PoseSolution inside = SolvePose(model, {0, 0, r_minus_l + 1e-15}, kOut);
  EXPECT_EQ(inside.legs[0].reach, LegReach::kOk);
  ExpectNoNaN(inside);
}

TEST(Numerics, LawOfCosinesRoundingNeverGivesNaNNearEitherBoundary) {
  // Walk z ulp by ulp across both reach boundaries, tilted so that no leg is exactly vertical: the
  // cosine's rounding is clamped (within 1e-12) and the knee stays on the circle of radius l about b_i.
  const RobotModel model = Izmir();
  const double l = model.active_length_m;
  for (const double boundary :
       {model.active_length_m + model.passive_length_m, model.passive_length_m - model.active_length_m}) {
    for (const double tilt : {0.0, 1e-9, 1e-3}) {
      double z = boundary;
      for (int k = 0; k < 200; ++k) z = std::nextafter(z, -kInf);
      int reachable_legs = 0;
      for (int k = 0; k < 400; ++k, z = std::nextafter(z, kInf)) {
        const PoseSolution s = SolvePose(model, {tilt, -tilt, z}, {Branch::kOut, Branch::kIn, Branch::kOut});
        ExpectNoNaN(s);
        for (int i = 0; i < 3; ++i) {
          if (s.legs[i].reach != LegReach::kOk) continue;
          ++reachable_legs;
          EXPECT_NEAR((s.legs[i].p_BoAi_B - model.legs[i].p_BoBi_B).norm(), l, 1e-9);
        }
      }
      EXPECT_GT(reachable_legs, 0) << boundary << " " << tilt;
    }
  }
}

TEST(Numerics, ParasiticYawAtItsBranchCut) {
  const double half_pi = kPi / 2;  // the double nearest pi/2: cos(half_pi) = 6.1e-17 > 0
  // Just inside the cut: gamma tends to -pi/2 (alpha, beta > 0), finite, and R_BP is a rotation.
  const double g = ParasiticYaw(half_pi, half_pi);
  EXPECT_TRUE(std::isfinite(g));
  EXPECT_NEAR(g, -half_pi, 1e-12);
  const PoseSolution inside = SolvePose(Izmir(), {half_pi, half_pi, 0.9}, kOut);
  EXPECT_TRUE(inside.parasitic_ok);
  EXPECT_NEAR(inside.gamma_rad, -half_pi, 1e-12);
  EXPECT_LT((inside.R_BP * inside.R_BP.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  ExpectNoNaN(inside);
  // On the cut (cos alpha + cos beta = 0 exactly) and beyond it: NaN from ParasiticYaw, unreachable pose.
  for (const auto& [alpha, beta] :
       {std::pair{kPi, 0.0}, std::pair{0.0, -kPi}, std::pair{half_pi + 1e-15, half_pi + 1e-15},
        std::pair{DegToRad(100), DegToRad(100)}, std::pair{DegToRad(179), DegToRad(-2)}}) {
    EXPECT_TRUE(std::isnan(ParasiticYaw(alpha, beta))) << alpha << " " << beta;
    const PoseSolution s = SolvePose(Izmir(), {alpha, beta, 0.9}, kOut);
    EXPECT_FALSE(s.parasitic_ok);
    EXPECT_FALSE(s.reachable);
    ExpectNoNaN(s);
  }
  // Within 1e-15 of the cut on the inside, |tan gamma| ~ 1e15 and more: still finite.
  const double alpha = kPi - DegToRad(10), beta = DegToRad(10) - 1e-15;
  ASSERT_GT(std::cos(alpha) + std::cos(beta), 0);
  EXPECT_TRUE(std::isfinite(ParasiticYaw(alpha, beta)));
  ExpectNoNaN(SolvePose(Izmir(), {alpha, beta, 0.9}, kOut));
}

TEST(Numerics, NonFinitePosesAreUnreachableWithoutNaN) {
  const RobotModel model = Izmir();
  for (const PlatformPose& x :
       {PlatformPose{kNaN, 0, 0.9}, PlatformPose{0, kInf, 0.9}, PlatformPose{0, 0, kNaN},
        PlatformPose{0, 0, -kInf}, PlatformPose{-kInf, kInf, kInf}}) {
    const PoseSolution s = SolvePose(model, x, kOut);
    EXPECT_FALSE(s.parasitic_ok);
    EXPECT_FALSE(s.reachable);
    ExpectNoNaN(s);
  }
  EXPECT_TRUE(std::isnan(ParasiticYaw(kNaN, 0)));
  EXPECT_TRUE(std::isnan(ParasiticYaw(kInf, 0.1)));
}

TEST(Numerics, NonFiniteValuesAreRefusedWhereTheyEnter) {
  EXPECT_THROW(HeaveGrid(kNaN, 1, 0.1), InputError);
  EXPECT_THROW(HeaveGrid(0, kInf, 0.1), InputError);
  EXPECT_THROW(HeaveGrid(0, 1, kNaN), InputError);
  EXPECT_THROW(MakeSymmetricRobot({kNaN, 0.55, 0.7, 0.775}), InputError);
  EXPECT_THROW(MakeSymmetricRobot({0.55, 0.55, kInf, 0.775}), InputError);
  SliceSearchOptions options;
  options.angle_step_rad = kNaN;
  EXPECT_THROW(ValidateSliceOptions(options), InputError);
}

TEST(Numerics, KneeSineIsZeroAtAndBeyondTheBoundariesAndNeverNaN) {
  const RobotModel model = Izmir();
  const double l = model.active_length_m, r = model.passive_length_m;
  EXPECT_EQ(KneeSine(model, l + r), 0);
  EXPECT_EQ(KneeSine(model, std::abs(l - r)), 0);
  EXPECT_EQ(KneeSine(model, l + r + 1e-3), 0);
  EXPECT_EQ(KneeSine(model, kNaN), 0);
  EXPECT_EQ(KneeSine(model, kInf), 0);
  EXPECT_GT(KneeSine(model, l + r - 1e-15), 0);
  EXPECT_NEAR(KneeSine(model, std::sqrt(l * l + r * r)), 1, 2e-12);  // a right angle at the knee
}

/// sin of the knee angle of the triangle (l, r, d) in long double, by Heron's form.
long double ExactKneeSine(long double l, long double r, long double d) {
  const long double p = (d - std::fabs(l - r)) * (d + std::fabs(l - r)) * (l + r - d) * (l + r + d);
  return p > 0 ? std::sqrt(p) / (2 * l * r) : 0.0L;
}

TEST(Numerics, KneeSineIsALowerBoundNextToStretchedAndFoldedKnees) {
  // The rate bounds divide by the knee sine: it must not exceed the exact value, there least of all.
  // sqrt(1 - c^2) with c rounded is off by a relative sqrt(eps / (1 - c)): 1e-5 at 1e-10 from stretched.
  for (const RobotModel& model : {Izmir(), MakeSymmetricRobot({0.5, 0.5, 0.7, 0.3})}) {
    const double l = model.active_length_m, r = model.passive_length_m;
    for (double gap = 1e-14; gap < 0.1; gap *= 1.7) {
      for (const double d : {l + r - gap, std::abs(l - r) + gap}) {
        const long double exact = ExactKneeSine(l, r, d);
        const double bound = KneeSine(model, d);
        EXPECT_LE(static_cast<long double>(bound), exact) << "d = " << d;
        EXPECT_GE(static_cast<long double>(bound), exact * (1 - 1e-11L)) << "d = " << d;  // and tight
      }
    }
  }
}

TEST(Numerics, BallTiltIsDefinedForParallelAndOppositeAxes) {
  // atan2(|u x v|, u . v): no acos of a rounded dot product, exact at 0 and pi.
  const RobotModel model = Izmir();
  const PoseSolution home = SolvePose(model, {0, 0, 0.9}, kOut);
  ASSERT_TRUE(home.reachable);
  const auto X = BodyPoses(model, home);
  const Eigen::Isometry3d& X_B_Passive = X[static_cast<int>(PassiveBody(0))];
  Eigen::Isometry3d aligned = Eigen::Isometry3d::Identity();
  aligned.linear() = X_B_Passive.linear() * model.legs[0].X_PassiveBall.linear() *
                     model.legs[0].X_PlatformSocket.linear().transpose();
  EXPECT_NEAR(BallTilt(model, 0, X_B_Passive, aligned), 0, 1e-15);
  Eigen::Isometry3d opposite = aligned;
  opposite.linear() = aligned.linear() * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_NEAR(BallTilt(model, 0, X_B_Passive, opposite), kPi, 1e-15);
}

TEST(Numerics, SlicesAtTheReachBoundariesGiveFiniteRadii) {
  // SearchSlice throws std::logic_error on a non-finite result; slices exactly at and next to the reach
  // boundaries, and at z = 0, must not.
  const RobotModel model = Izmir();
  const double l = model.active_length_m, r = model.passive_length_m;
  SliceSearchOptions options;
  options.include_s3 = false;
  options.angle_step_rad = DegToRad(1);
  for (const double z :
       {0.0, r - l, std::nextafter(r - l, 0.0), l + r, std::nextafter(l + r, kInf), l + r - 1e-15}) {
    const SliceResult slice = SearchSlice(model, z, options);
    EXPECT_TRUE(std::isfinite(slice.s1.radius_rad) && std::isfinite(slice.s2.radius_rad)) << z;
    EXPECT_TRUE(std::isfinite(slice.s2_at_centre)) << z;
    EXPECT_LE(slice.s2.radius_rad, slice.s1.radius_rad) << z;
  }
}

}  // namespace
}  // namespace swz
