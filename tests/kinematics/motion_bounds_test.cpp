// SPDX-License-Identifier: BSD-3-Clause
// The rate bounds behind every safe step really bound the motion, from the side that matters (bound >=
// true rate): the yaw-rate table against the closed-form gradient (itself checked against central
// differences of ParasiticYaw), the platform speed table against the largest singular value of
// finite-difference Jacobians of SolvePose's points. Each table entry is compared with the maximum over
// its disk found by dense sampling and a local maximisation (and must be within the refinement's stated
// tolerance above it), and with the rates at dense random and adversarial poses (the rim, just past a
// whole degree, the axes, the diagonals, next to the branch cut). A violated bound would let the search
// step over a failure.
#include "swz/motion_bounds.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include "swz/link_poses.h"
#include "test_robots.h"

namespace swz {
namespace {

/// |grad gamma| in closed form (the header's formula).
double YawGradientNorm(double a, double b) {
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
  const double D = (ca + cb) * (ca + cb) + sa * sa * sb * sb;
  return std::abs(1 + ca * cb) * std::hypot(sa, sb) / D;
}

/// |grad gamma| by central differences of ParasiticYaw.
double YawGradientNormByDifferences(double a, double b, double h = 1e-6) {
  const double ga = (ParasiticYaw(a + h, b) - ParasiticYaw(a - h, b)) / (2 * h);
  const double gb = (ParasiticYaw(a, b + h) - ParasiticYaw(a, b - h)) / (2 * h);
  return std::hypot(ga, gb);
}

/// Poses (alpha, beta) in rad: dense random ones in the disk of radius k deg (uniform in area) and
/// adversarial ones: on its rim (the exact k deg, 1e-12 inside, 1e-12 outside), just past the whole
/// degree (k deg + 1e-9 rad), on the axes and the diagonals.
std::vector<std::array<double, 2>> DiskPoses(int k, int random_count, std::mt19937* rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  const double R = k * DegToRad(1.0);
  std::vector<std::array<double, 2>> poses;
  auto add = [&](double t, double omega) { poses.push_back({t * std::cos(omega), t * std::sin(omega)}); };
  for (int n = 0; n < random_count; ++n) add(R * std::sqrt(unit(*rng)), 2 * kPi * unit(*rng));
  for (double t : {R, R * (1 - 1e-12), R * (1 + 1e-12), R + 1e-9, R - DegToRad(0.5)}) {
    for (int w = 0; w < 8; ++w) add(t, w * kPi / 4);  // axes and diagonals
    for (int n = 0; n < 16; ++n) add(t, 2 * kPi * unit(*rng));
  }
  return poses;
}

/// The largest value of f(alpha, beta) over the disk of radius R found by sampling a polar grid (`rings`
/// circles including the rim, `rays` directions) and a compass search from the best `starts` samples in
/// polar coordinates, the radius clamped to [0, R], until the steps are below 1e-10 rad.
template <class F>
double LocalMaximum(F&& f, double R, int rings, int rays, int starts = 6) {
  std::vector<std::tuple<double, double, double>> samples;  // value, radius, angle
  for (int i = 1; i <= rings; ++i) {
    const double t = R * i / rings;
    for (int j = 0; j < rays; ++j) {
      const double w = 2 * kPi * j / rays;
      samples.emplace_back(f(t * std::cos(w), t * std::sin(w)), t, w);
    }
  }
  const int n = std::min<int>(starts, static_cast<int>(samples.size()));
  std::partial_sort(samples.begin(), samples.begin() + n, samples.end(),
                    [](const auto& x, const auto& y) { return std::get<0>(x) > std::get<0>(y); });
  double best = std::get<0>(samples[0]);
  for (int s = 0; s < n; ++s) {
    auto [value, t, w] = samples[static_cast<size_t>(s)];
    double step_t = R / rings, step_w = 2 * kPi / rays;
    while (step_t > 1e-10 || step_w * R > 1e-10) {
      bool moved = false;
      for (const auto& [dt, dw] : {std::pair{step_t, 0.0}, {-step_t, 0.0}, {0.0, step_w}, {0.0, -step_w}}) {
        const double t_new = std::clamp(t + dt, 0.0, R), w_new = w + dw;
        const double v = f(t_new * std::cos(w_new), t_new * std::sin(w_new));
        if (v > value) {
          value = v, t = t_new, w = w_new, moved = true;
          break;
        }
      }
      if (!moved) step_t *= 0.5, step_w *= 0.5;
    }
    best = std::max(best, value);
  }
  return best;
}

TEST(MotionBounds, YawGradientClosedFormMatchesDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-DegToRad(89), DegToRad(89));
  for (int n = 0; n < 20000; ++n) {
    const double a = angle(rng), b = angle(rng);
    EXPECT_NEAR(YawGradientNorm(a, b), YawGradientNormByDifferences(a, b), 1e-7 * (1 + YawGradientNorm(a, b)))
        << a << " " << b;
  }
  // On the axes |grad gamma| = tan(t / 2) (gamma_alpha = -tan(beta / 2) at alpha = 0).
  for (double t : {0.1, 0.7, 1.5, 2.5}) EXPECT_NEAR(YawGradientNorm(0, t), std::tan(t / 2), 1e-12);
}

TEST(MotionBounds, ParasiticYawRateBoundsTheGradientInEveryDisk) {
  std::mt19937 rng(3);
  int checked = 0;
  for (int k = 1; k <= 127; ++k) {
    const double bound_k = ParasiticYawRateBound(DegToRad(k));
    ASSERT_TRUE(std::isfinite(bound_k)) << k;
    for (const auto& [a, b] : DiskPoses(k, 2000, &rng)) {
      const double tilt = std::hypot(a, b);
      if (!(std::cos(a) + std::cos(b) > 0)) continue;  // beyond the branch cut (k = 127, 1e-9 past)
      const double bound = ParasiticYawRateBound(tilt);
      const double closed = YawGradientNorm(a, b), by_differences = YawGradientNormByDifferences(a, b);
      EXPECT_LE(closed, bound) << k << ": " << a << " " << b;
      EXPECT_LE(by_differences, bound * (1 + 1e-7)) << k << ": " << a << " " << b;
      if (tilt <= DegToRad(k)) {
        EXPECT_LE(closed, bound_k) << k << ": " << a << " " << b;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 127 * 2000);
  // A random unit direction never exceeds the gradient's norm, so neither the bound (the old test).
  std::uniform_real_distribution<double> unit(0, 1);
  const double h = 1e-7;
  for (int n = 0; n < 20000; ++n) {
    const double radius = DegToRad(80) * unit(rng), omega = 2 * kPi * unit(rng),
                 heading = 2 * kPi * unit(rng);
    const double a = radius * std::cos(omega), b = radius * std::sin(omega);
    const double rate = std::abs(ParasiticYaw(a + h * std::cos(heading), b + h * std::sin(heading)) -
                                 ParasiticYaw(a - h * std::cos(heading), b - h * std::sin(heading))) /
                        (2 * h);
    EXPECT_LE(rate, ParasiticYawRateBound(radius) * (1 + 1e-6)) << radius;
  }
}

TEST(MotionBounds, ParasiticYawRateBoundHoldsNextToTheBranchCut) {
  // On the diagonal cos a + cos b reaches 0 at a = b = pi / 2 (tilt 127.28 deg); just inside, the
  // gradient stays finite (about sqrt 2) and the bound must cover it; past 127 deg the table is infinite.
  for (double tilt_deg = 120; tilt_deg <= 127; tilt_deg += 0.001) {
    const double t = DegToRad(tilt_deg);
    for (const auto& [a, b] : {std::array<double, 2>{t / std::sqrt(2.0), t / std::sqrt(2.0)},
                               std::array<double, 2>{-t / std::sqrt(2.0), t / std::sqrt(2.0)},
                               std::array<double, 2>{t * std::cos(0.8), t * std::sin(0.8)}}) {
      EXPECT_LE(YawGradientNorm(a, b), ParasiticYawRateBound(std::hypot(a, b))) << tilt_deg;
      EXPECT_LE(YawGradientNormByDifferences(a, b, 1e-8),
                ParasiticYawRateBound(std::hypot(a, b)) * (1 + 1e-6))
          << tilt_deg;
    }
  }
  EXPECT_TRUE(std::isfinite(ParasiticYawRateBound(DegToRad(127))));
  EXPECT_FALSE(std::isfinite(ParasiticYawRateBound(DegToRad(127.3))));
  EXPECT_FALSE(std::isfinite(ParasiticYawRateBound(kPi)));
  EXPECT_FALSE(std::isfinite(ParasiticYawRateBound(4)));
  EXPECT_EQ(ParasiticYawRateBound(0), 0);
  EXPECT_EQ(ParasiticYawRateBound(-1), 0);
}

TEST(MotionBounds, ParasiticYawRateBoundIsAtLeastTheLocalMaximumAndTight) {
  // Every entry against the maximum of the closed-form |grad gamma| over its disk (sampling + local
  // maximisation; its differences agree, above): never below it, and within the refinement's tolerance
  // (0.1% + 1e-4 rad/rad, motion_bounds.cpp) above it.
  for (int k = 1; k <= 127; ++k) {
    const double R = DegToRad(k);
    const double maximum = LocalMaximum(
        [](double a, double b) { return std::cos(a) + std::cos(b) > 0 ? YawGradientNorm(a, b) : HUGE_VAL; },
        R, 8, 360);
    ASSERT_TRUE(std::isfinite(maximum)) << k;
    const double bound = ParasiticYawRateBound(R);
    EXPECT_GE(bound, maximum) << k << " deg";
    EXPECT_LE(bound, (1 + 1e-3) * maximum + 1e-4) << k << " deg: " << bound << " vs " << maximum;
    EXPECT_LE(ParasiticYawRateBound(DegToRad(k - 1)), bound) << k;  // running maxima
  }
  for (int k = 128; k <= 181; ++k) EXPECT_FALSE(std::isfinite(ParasiticYawRateBound(DegToRad(k)))) << k;
}

/// Ball centres 0..2 and the platform origin (3) at (alpha, beta), z = 0.9 m.
std::array<Eigen::Vector3d, 4> PlatformPoints(const RobotModel& model, double a, double b) {
  PoseSolution s;
  SolvePose(model, {a, b, 0.9}, {Branch::kOut, Branch::kOut, Branch::kOut}, &s, SolveDetail::kPositions);
  EXPECT_TRUE(s.parasitic_ok);
  return {s.legs[0].p_BoPi_B, s.legs[1].p_BoPi_B, s.legs[2].p_BoPi_B, s.p_BoPo_B};
}

/// The true speeds at (a, b) in the worst direction: the largest singular value of the central-difference
/// Jacobian of each point, and the speed along its top right singular vector measured anew.
struct TrueSpeeds {
  double ball_m = 0, origin_m = 0;
};
TrueSpeeds MeasureSpeeds(const RobotModel& model, double a, double b) {
  const double h = 1e-6;
  const auto pa = PlatformPoints(model, a + h, b), ma = PlatformPoints(model, a - h, b);
  const auto pb = PlatformPoints(model, a, b + h), mb = PlatformPoints(model, a, b - h);
  TrueSpeeds v;
  for (int i = 0; i < 4; ++i) {
    Eigen::Matrix<double, 3, 2> J;
    J.col(0) = (pa[i] - ma[i]) / (2 * h);
    J.col(1) = (pb[i] - mb[i]) / (2 * h);
    const Eigen::JacobiSVD<Eigen::Matrix<double, 3, 2>> svd(J, Eigen::ComputeFullV);
    const Eigen::Vector2d u = svd.matrixV().col(0);
    const auto pu = PlatformPoints(model, a + h * u.x(), b + h * u.y());
    const auto mu = PlatformPoints(model, a - h * u.x(), b - h * u.y());
    const double speed = std::max(svd.singularValues()[0], (pu[i] - mu[i]).norm() / (2 * h));
    (i < 3 ? v.ball_m : v.origin_m) = std::max(i < 3 ? v.ball_m : v.origin_m, speed);
  }
  return v;
}

/// The paper's robot (URDF), the same rotated by 40 deg about Z, and one with its sockets raised 8 cm
/// above the platform origin (h_p != 0) and a smaller platform.
std::vector<RobotModel> SpeedTestRobots() {
  std::vector<RobotModel> robots{test::IzmirFromUrdf(), test::IzmirInCode(DegToRad(40))};
  RobotModel raised = MakeSymmetricRobot({0.35, 0.55, 0.7, 0.775, DegToRad(10)});
  for (LegModel& leg : raised.legs) leg.X_PlatformSocket.translation().z() += 0.08;
  raised.platform_ball_height_m += 0.08;
  robots.push_back(raised);
  return robots;
}

TEST(MotionBounds, PlatformSpeedTableBoundsTheTrueSpeedsInEveryDisk) {
  std::mt19937 rng(11);
  for (const RobotModel& model : SpeedTestRobots()) {
    const PlatformSpeedTable table(model);
    int checked = 0;
    for (int k = 1; k <= 126; k += (k < 40 ? 1 : 3)) {
      ASSERT_TRUE(std::isfinite(table.BallSpeed(DegToRad(k)))) << k;
      for (const auto& [a, b] : DiskPoses(k, 200, &rng)) {
        const double tilt = std::hypot(a, b);
        const TrueSpeeds v = MeasureSpeeds(model, a, b);
        // 1e-8 m/rad: above the differences' error (h^2 |p'''| + eps |p| / h), far below any speed here.
        EXPECT_LE(v.ball_m, table.BallSpeed(tilt) + 1e-8) << k << ": " << a << " " << b;
        EXPECT_LE(v.origin_m, table.OriginSpeed(tilt) + 1e-8) << k << ": " << a << " " << b;
        EXPECT_LE(v.ball_m, table.BallSpeed(DegToRad(k) * (1 + 1e-12)) + 1e-8);
        ++checked;
      }
    }
    EXPECT_GT(checked, 60 * 200);
    // Entry 0 is the single pose alpha = beta = 0, where the speeds are not 0.
    const TrueSpeeds at_zero = MeasureSpeeds(model, 0, 0);
    EXPECT_LE(at_zero.ball_m, table.BallSpeed(0) + 1e-8);
    EXPECT_LE(at_zero.origin_m, table.OriginSpeed(0) + 1e-8);
    EXPECT_LE(at_zero.ball_m, table.BallSpeed(1e-300) + 1e-8);  // the smallest disks use entry 1
    EXPECT_FALSE(std::isfinite(table.BallSpeed(DegToRad(127.3))));
    EXPECT_FALSE(std::isfinite(table.OriginSpeed(4)));
  }
}

TEST(MotionBounds, PlatformSpeedTableHoldsNextToTheBranchCut) {
  const RobotModel model = test::IzmirFromUrdf();
  const PlatformSpeedTable table(model);
  for (double tilt_deg = 124; tilt_deg <= 127; tilt_deg += 0.01) {
    const double t = DegToRad(tilt_deg);
    for (double omega : {kPi / 4, 3 * kPi / 4, -kPi / 4, -3 * kPi / 4, kPi / 4 + 0.01}) {
      const double a = t * std::cos(omega), b = t * std::sin(omega);
      const TrueSpeeds v = MeasureSpeeds(model, a, b);
      EXPECT_LE(v.ball_m, table.BallSpeed(std::hypot(a, b)) + 1e-8) << tilt_deg;
      EXPECT_LE(v.origin_m, table.OriginSpeed(std::hypot(a, b)) + 1e-8) << tilt_deg;
    }
  }
}

/// At tilt radius k degrees the table bounds the speeds measured by finite differences (a local
/// maximum over the disk), never below them (up to the differences' 1e-8 m/rad) and within the
/// refinement's tolerance (0.5% + 1e-3 |s|, motion_bounds.cpp) above them.
void ExpectTableBoundsMeasuredSpeeds(const RobotModel& model, const PlatformSpeedTable& table, int k) {
  const double R = DegToRad(k);
  const double s = std::hypot(model.platform_radius_m, model.platform_ball_height_m);
  const double ball =
      LocalMaximum([&](double a, double b) { return MeasureSpeeds(model, a, b).ball_m; }, R, 3, 120);
  const double origin =
      LocalMaximum([&](double a, double b) { return MeasureSpeeds(model, a, b).origin_m; }, R, 3, 120);
  EXPECT_GE(table.BallSpeed(R) + 1e-8, ball) << k << " deg";
  EXPECT_GE(table.OriginSpeed(R) + 1e-8, origin) << k << " deg";
  EXPECT_LE(table.BallSpeed(R), (1 + 5e-3) * ball + 1e-3 * s) << k << " deg";
  EXPECT_LE(table.OriginSpeed(R), (1 + 5e-3) * origin + 1e-3 * s) << k << " deg";
}

TEST(MotionBounds, PlatformSpeedTableIsAtLeastTheLocalMaximumAndTight) {
  // Entries against the maxima of the measured speeds over their disks (sampling + local maximisation).
  for (const RobotModel& model : SpeedTestRobots()) {
    const PlatformSpeedTable table(model);
    for (int k : {1, 2, 3, 5, 8, 13, 20, 30, 45, 60, 75, 90, 105, 115, 120, 124, 126}) {
      ExpectTableBoundsMeasuredSpeeds(model, table, k);
    }
  }
}

TEST(MotionBounds, PlatformSpeedTableOfAScaledPlatformIsTheScaledTable) {
  // Tables are built for the platform's shape and scaled (motion_bounds.cpp), with a proven correction:
  // a robot whose sockets are scaled (another platform radius a) gets the first one's table scaled, and
  // it must still bound its own speeds as tightly as a table of its own would.
  const PlatformSpeedTable first(test::IzmirInCode());  // a = 0.55 m
  const RobotModel scaled = MakeSymmetricRobot({0.40, 0.55, 0.7, 0.775, 0});
  const PlatformSpeedTable table(scaled);
  for (int k : {1, 5, 20, 45, 90, 126}) {
    const double R = DegToRad(k);
    EXPECT_NEAR(table.BallSpeed(R), first.BallSpeed(R) * 0.40 / 0.55, 1e-10) << k;
    EXPECT_NEAR(table.OriginSpeed(R), first.OriginSpeed(R) * 0.40 / 0.55, 1e-10) << k;
    ExpectTableBoundsMeasuredSpeeds(scaled, table, k);
  }
  EXPECT_FALSE(std::isfinite(table.BallSpeed(DegToRad(128))));
  // Sockets raised above the platform origin are not a scaled copy: that table is its own, and bounds.
  RobotModel raised = scaled;
  for (LegModel& leg : raised.legs) leg.X_PlatformSocket.translation().z() += 0.08;
  raised.platform_ball_height_m += 0.08;
  const PlatformSpeedTable raised_table(raised);
  for (int k : {1, 20, 60, 120}) {
    ExpectTableBoundsMeasuredSpeeds(raised, raised_table, k);
  }
}

TEST(MotionBounds, PlatformSpeedTableIsAFunctionOfTheRobotAlone) {
  // Whatever the process built before (the memo of shapes, motion_bounds.cpp), a robot gets the same
  // table to the last bit: a run's results do not depend on the runs before it, nor on thread order.
  const RobotModel model = test::IzmirFromUrdf();
  const PlatformSpeedTable before(model);
  for (int n = 1; n <= 9; ++n) {  // more shapes than the memo keeps
    RobotModel other = model;
    for (LegModel& leg : other.legs) leg.X_PlatformSocket.translation().z() += 0.01 * n;
    const PlatformSpeedTable evicting(other);
  }
  const PlatformSpeedTable after(model);
  for (int k = 0; k <= 180; ++k) {
    const double R = DegToRad(k);
    EXPECT_EQ(before.BallSpeed(R), after.BallSpeed(R)) << k;
    EXPECT_EQ(before.OriginSpeed(R), after.OriginSpeed(R)) << k;
  }
}

TEST(MotionBounds, PlatformSpeedTableIsBelowTheClosedForm) {
  // BoundMotionRates takes the smaller of the two; the table should be the one that matters.
  for (const RobotModel& model : SpeedTestRobots()) {
    const PlatformSpeedTable table(model);
    const double s = std::hypot(model.platform_radius_m, model.platform_ball_height_m);
    for (int k = 1; k <= 90; ++k) {
      const double G = ParasiticYawRateBound(DegToRad(k));
      EXPECT_LE(table.BallSpeed(DegToRad(k)), 3 * s * (1 + G)) << k;
      EXPECT_LE(table.OriginSpeed(DegToRad(k)), 2 * s * (1 + G)) << k;
      EXPECT_LE(table.BallSpeed(DegToRad(k - 1)), table.BallSpeed(DegToRad(k))) << k;
    }
  }
}

TEST(MotionBounds, BallCentresJointsAndBodiesMoveNoFasterThanBounded) {
  // Unit-speed motion in (alpha, beta) in a random direction from random reachable poses.
  const RobotModel model = test::IzmirFromUrdf();
  std::array<double, kNumBodies> reach{};
  for (int b = 0; b < kNumBodies; ++b) {
    for (const CollisionShape& s : model.bodies[b].shapes) {
      reach[b] = std::max(reach[b], s.X_BodyShape.translation().norm() + 0.5 * s.box_size_m.norm());
    }
  }
  const PlatformSpeedTable table(model);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(0, 1);
  const double h = 1e-6;
  int checked = 0;
  for (const WorkingMode& mode : test::AllWorkingModes()) {
    for (int k = 0; k < 400; ++k) {
      const double radius = DegToRad(40) * std::sqrt(unit(rng)), omega = 2 * kPi * unit(rng);
      const double heading = 2 * kPi * unit(rng), z = 0.3 + 1.1 * unit(rng);
      const PlatformPose x{radius * std::cos(omega), radius * std::sin(omega), z};
      const PlatformPose dx{h * std::cos(heading), h * std::sin(heading), 0};
      const PoseSolution plus =
          SolvePose(model, {x.alpha_rad + dx.alpha_rad, x.beta_rad + dx.beta_rad, z}, mode);
      const PoseSolution minus =
          SolvePose(model, {x.alpha_rad - dx.alpha_rad, x.beta_rad - dx.beta_rad, z}, mode);
      if (!plus.reachable || !minus.reachable) continue;
      double knee_sine = HUGE_VAL;
      for (const PoseSolution* s : {&plus, &minus}) {
        for (const auto& leg : s->legs) knee_sine = std::min(knee_sine, KneeSine(model, leg.distance_m));
      }
      // The closed-form rates and those with the platform speed table.
      for (const PlatformSpeedTable* speeds : {static_cast<const PlatformSpeedTable*>(nullptr), &table}) {
        const MotionRates rates = BoundMotionRates(model, radius + h, knee_sine, reach, speeds);
        const Eigen::Matrix3d dR = (plus.R_BP - minus.R_BP) / (2 * h);
        // |dR/dt| (spectral) = |Omega|.
        EXPECT_LE(dR.jacobiSvd().singularValues()[0], rates.angular_speed * (1 + 1e-6));
        const auto X_plus = BodyPoses(model, plus), X_minus = BodyPoses(model, minus);
        for (int i = 0; i < 3; ++i) {
          const double ball_speed = (plus.legs[i].p_BoPi_B - minus.legs[i].p_BoPi_B).norm() / (2 * h);
          EXPECT_LE(ball_speed, rates.ball_speed_m * (1 + 1e-6));
          EXPECT_LE(std::abs(plus.legs[i].theta_rad - minus.legs[i].theta_rad) / (2 * h),
                    rates.theta_rate * (1 + 1e-6));
          EXPECT_LE(std::abs(plus.legs[i].phi_rad - minus.legs[i].phi_rad) / (2 * h),
                    rates.phi_rate * (1 + 1e-6));
        }
        // Every vertex of every collision box.
        for (int b = 0; b < kNumBodies; ++b) {
          for (const CollisionShape& s : model.bodies[b].shapes) {
            for (int corner = 0; corner < 8; ++corner) {
              const Eigen::Vector3d c(corner & 1 ? 0.5 : -0.5, corner & 2 ? 0.5 : -0.5,
                                      corner & 4 ? 0.5 : -0.5);
              const Eigen::Vector3d p_S = c.cwiseProduct(s.box_size_m);
              const double speed =
                  ((X_plus[b] * s.X_BodyShape * p_S) - (X_minus[b] * s.X_BodyShape * p_S)).norm() / (2 * h);
              EXPECT_LE(speed, rates.body_speed_m[b] * (1 + 1e-6) + 1e-9) << model.bodies[b].name;
            }
          }
        }
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 1500);
}

}  // namespace
}  // namespace swz
