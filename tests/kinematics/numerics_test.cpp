// SPDX-License-Identifier: BSD-3-Clause
// The numerics rules of the kinematics (kinematics.h, SolvePose and ParasiticYaw; motion_bounds.h,
// KneeSine; joint_limits.h, BallTilt; slice_search.cpp): poses exactly at and within 1e-15 of the leg
// reach boundaries, at the branch cut of the parasitic yaw, and non-finite inputs. Nothing may be NaN.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "swz/angles.h"
#include "swz/error.h"
#include "swz/joint_limits.h"
#include "swz/kinematics.h"
#include "swz/link_poses.h"
#include "swz/motion_bounds.h"
#include "swz/robot_builder.h"
#include "swz/robot_model.h"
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

// ---- SolvePose's rounding against the robot's dimensions (robot_model.h: kMaxDimensionRatio) -----------

/// A symmetric robot with heights: its stored a, b, l, r, heights and its legs' transforms one robot.
RobotModel RobotWithHeights(double a, double b, double l, double r, double h_b, double h_p, double psi_0) {
  RobotModel m = MakeSymmetricRobot({a, b, l, r, psi_0});
  m.base_joint_height_m = h_b;
  m.platform_ball_height_m = h_p;
  for (LegModel& leg : m.legs) {
    leg.p_BoBi_B.z() = h_b;
    leg.active.X_ParentJoint.translation().z() = h_b;
    leg.X_PlatformSocket.translation().z() = h_p;
  }
  return m;
}

/// Robots whose (a + b + |h_b| + |h_p|) / (l + r) is `ratio`, the size put into each term in turn.
std::vector<RobotModel> RobotsAtRatio(double ratio) {
  std::vector<RobotModel> robots;
  const double legs[][2] = {{0.6, 0.4}, {0.1, 0.9}, {0.45, 0.5}};
  // Shares of the size: a, b, |h_b|, |h_p| (signs of the heights separately).
  const double shares[][4] = {{0.998, 0.001, 0, 0.001},  {0.001, 0.999, 0, 0}, {0.5, 0.5, 0, 0},
                              {0.3, 0.3, 0.2, 0.2},      {0.05, 0.05, 0.9, 0}, {0.05, 0.05, 0, 0.9},
                              {0.25, 0.25, 0.25, -0.25}, {0.4, 0.1, -0.2, 0.3}};
  int k = 0;
  for (const auto& lr : legs) {
    const double size = ratio * (lr[0] + lr[1]);
    for (const auto& w : shares) {
      robots.push_back(RobotWithHeights(w[0] * size, w[1] * size, lr[0], lr[1], w[2] * size, w[3] * size,
                                        0.7 * k++ - 2.0));
    }
  }
  return robots;
}

using LD = long double;

/// SolvePose's leg distance d_i, every operation in long double (cosl, sinl of the same angles; the
/// model's doubles taken as exact): within ~1e-19 of |p_i - b_i| relative to the robot's size.
LD LongDoubleDistance(const RobotModel& m, const PlatformPose& pose, int i) {
  const LD ca = std::cos(static_cast<LD>(pose.alpha_rad)), sa = std::sin(static_cast<LD>(pose.alpha_rad));
  const LD cb = std::cos(static_cast<LD>(pose.beta_rad)), sb = std::sin(static_cast<LD>(pose.beta_rad));
  const LD t = -sa * sb / (ca + cb);
  const LD cg = 1 / std::sqrt(1 + t * t), sg = t * cg;
  Eigen::Matrix<LD, 3, 3> M, Rz;
  M << ca, 0, sa, sb * sa, cb, -sb * ca, -cb * sa, sb, cb * ca;
  Rz << cg, -sg, 0, sg, cg, 0, 0, 0, 1;
  const Eigen::Matrix<LD, 3, 3> R = Rz * M;
  Eigen::Matrix<LD, 3, 1> p(0, 0, pose.z_m);
  std::array<Eigen::Matrix<LD, 3, 1>, 3> s;
  for (int k = 0; k < 3; ++k) {
    s[k] = R * m.legs[k].X_PlatformSocket.translation().cast<LD>();
    const LD psi = m.legs[k].azimuth_rad();
    const Eigen::Matrix<LD, 3, 1> n(-std::sin(psi), std::cos(psi), 0);
    p -= (LD(2) / 3) * n * n.dot(s[k]);
  }
  p.z() = pose.z_m;
  const LD psi = m.legs[i].azimuth_rad();
  const Eigen::Matrix<LD, 3, 1> u(std::cos(psi), std::sin(psi), 0);
  const Eigen::Matrix<LD, 3, 1> p_i = p + s[i];
  const LD dr = u.dot(p_i) - static_cast<LD>(m.base_radius_m);
  const LD dz = p_i.z() - static_cast<LD>(m.base_joint_height_m);
  return std::sqrt(dr * dr + dz * dz);
}

/// The leg distances' rounding allowance robot_model.h grants (kMaxDimensionRatio): 1e-13 (l + r).
constexpr double kDistanceAllowanceRel = 1e-13;

TEST(Numerics, RobotsAboveTheDimensionRatioAreRefused) {
  for (const double ratio : {kMaxDimensionRatio * (1 - 1e-9), kMaxDimensionRatio * (1 + 1e-9)}) {
    for (const RobotModel& m : RobotsAtRatio(ratio)) {
      EXPECT_EQ(LegGeometryMismatch(m), "");
      EXPECT_NEAR(DimensionRatio(m), ratio, 1e-12 * ratio);
      const bool accepted = ratio <= kMaxDimensionRatio;
      EXPECT_EQ(DimensionRatioExcess(m).empty(), accepted) << ratio;
      if (accepted) {
        EXPECT_NO_THROW(DemandOneLegGeometry(m, "test"));
        continue;
      }
      try {
        DemandOneLegGeometry(m, "test");
        ADD_FAILURE() << "accepted at ratio " << ratio;
      } catch (const LogicError& e) {
        EXPECT_NE(std::string(e.what()).find("impossible dimensions"), std::string::npos) << e.what();
      }
    }
  }
  RobotModel no_legs = Izmir();
  no_legs.active_length_m = no_legs.passive_length_m = 0;  // l + r = 0: no ratio
  EXPECT_NE(DimensionRatioExcess(no_legs), "");
  EXPECT_LT(DimensionRatio(Izmir()), 1);  // the paper's robot: (0.55 + 0.55) / 1.475
}

TEST(Numerics, LegDistancesAreWithinTheirAllowanceAtTheLargestAcceptedRatio) {
  // Random poses (tilts within +-86 deg, heaves over and beyond the reach; a tenth level, a fifth with one
  // tilt zero, a tenth level with the legs stretched to the reach) of robots at the largest
  // ratio accepted: every d within 1e-13 (l + r) of the long-double d. And no verdict flips: a leg whose
  // exact d exceeds l + r by more than the allowance is never kOk. (With kMaxDimensionRatio raised x100
  // the first fails: the a-heavy robots round d to ~1e-12 (l + r).)
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> unit(-1, 1);
  int checked = 0, stretched = 0;
  for (const RobotModel& m : RobotsAtRatio(kMaxDimensionRatio)) {
    const double reach = m.active_length_m + m.passive_length_m;
    const double q = m.legs[0].X_PlatformSocket.translation().norm();
    const double z_mid = m.base_joint_height_m - m.platform_ball_height_m;
    double worst = 0;
    for (int k = 0; k < 3000; ++k) {
      // Half the heaves about where the legs reach, half anywhere a socket could be within l + r.
      const double z = k % 2 == 0 ? z_mid + 1.2 * reach * unit(rng)
                                  : m.base_joint_height_m + (q + 1.2 * reach) * unit(rng);
      PlatformPose pose{1.5 * unit(rng), 1.5 * unit(rng), z};
      // Degenerate poses among them: the level platform, one tilt zero, and level poses whose legs are
      // stretched to the reach (d = l + r, where the verdict's reach test decides) and a few ulps either
      // side of it.
      switch (k % 10) {
        case 1: pose.alpha_rad = pose.beta_rad = 0; break;
        case 3: pose.alpha_rad = 0; break;
        case 5: pose.beta_rad = 0; break;
        case 7: {
          const double dr = std::abs(m.platform_radius_m - m.base_radius_m);
          pose = {0, 0,
                  m.base_joint_height_m - m.platform_ball_height_m + std::sqrt(reach * reach - dr * dr) +
                      reach * 1e-15 * std::round(8 * unit(rng))};
          ++stretched;
          break;
        }
        default: break;
      }
      const PoseSolution s = SolvePose(m, pose, kOut);
      if (!s.parasitic_ok) continue;
      for (int i = 0; i < 3; ++i) {
        const LD exact = LongDoubleDistance(m, pose, i);
        worst = std::max(worst, static_cast<double>(std::abs(s.legs[i].distance_m - exact)) / reach);
        if (exact > reach * (1 + kDistanceAllowanceRel)) {
          EXPECT_NE(s.legs[i].reach, LegReach::kOk) << m.platform_radius_m << " " << z;
        }
        ++checked;
      }
    }
    EXPECT_LE(worst, kDistanceAllowanceRel)
        << "a = " << m.platform_radius_m << ", b = " << m.base_radius_m << ", h_b = " << m.base_joint_height_m
        << ", h_p = " << m.platform_ball_height_m << ", l + r = " << reach;
  }
  EXPECT_GT(checked, 100000);
  EXPECT_GT(stretched, 5000);
}

TEST(Numerics, HeavesFarOutsideTheReachStayUnreachable) {
  // z >> l + r: d rounds to a number above l + r (or to infinity when d^2 overflows), never below.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  const double big = std::numeric_limits<double>::max();
  for (const RobotModel& m : RobotsAtRatio(kMaxDimensionRatio)) {
    const double reach = m.active_length_m + m.passive_length_m;
    const double q = m.legs[0].X_PlatformSocket.translation().norm();
    for (const double f : {1.01, 2.0, 1e3, 1e8, 1e16, 1e100, 1e300}) {
      for (const double sign : {-1.0, 1.0}) {
        const double z = m.base_joint_height_m + sign * f * (q + reach);  // |dz| >= f (q + l + r) - q
        for (int k = 0; k < 20; ++k) {
          const PoseSolution s = SolvePose(m, {1.5 * unit(rng), 1.5 * unit(rng), z}, kOut);
          if (!s.parasitic_ok) continue;
          EXPECT_FALSE(s.reachable) << z;
          for (const LegSolution& leg : s.legs) EXPECT_EQ(leg.reach, LegReach::kTooFar) << z;
        }
      }
    }
    for (const double z : {big, -big}) {
      const PoseSolution s = SolvePose(m, {0.1, -0.2, z}, kOut);
      ASSERT_TRUE(s.parasitic_ok);
      for (const LegSolution& leg : s.legs) EXPECT_EQ(leg.reach, LegReach::kTooFar) << z;
    }
  }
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
