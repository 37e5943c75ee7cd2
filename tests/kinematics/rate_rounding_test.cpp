// SPDX-License-Identifier: BSD-3-Clause
// The rate bounds' own arithmetic (issue 31): BoundMotionRates and HeaveMotionRates round every operation
// up and KneeSine every operation down, so each is a bound of its closed form's exact value on the very
// doubles it is given, with no allowance. Checked against the closed forms in long double (64-bit
// significand: 2^11 times finer than a double's ulp, so a bound one ulp on the wrong side fails), and
// against central differences of SolvePose at random and near-degenerate poses: knees within 1e-2..1e-6 m
// of stretched and folded, the level platform.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "swz/heave_bounds.h"
#include "swz/link_poses.h"
#include "swz/motion_bounds.h"
#include "test_robots.h"

namespace swz {
namespace {

using Ld = long double;

/// The closed forms of motion_bounds.h in long double, from the same double inputs as the library.
struct ExactRates {
  Ld angular = 0, ball = 0, theta = 0, phi = 0;
  std::array<Ld, kNumBodies> body{};
};

Ld SocketDistance(const RobotModel& model) {
  Ld s = 0;
  for (const LegModel& leg : model.legs) {
    const Eigen::Vector3d q = leg.X_PlatformSocket.translation();
    s = std::max(s, std::sqrt(static_cast<Ld>(q.x()) * q.x() + static_cast<Ld>(q.y()) * q.y() +
                              static_cast<Ld>(q.z()) * q.z()));
  }
  return s;
}

ExactRates ExactTiltRates(const RobotModel& model, double radius_rad, double knee_sine,
                          const std::array<double, kNumBodies>& reach, const PlatformSpeedTable* speeds) {
  ExactRates e;
  const Ld s = SocketDistance(model), l = model.active_length_m, r = model.passive_length_m;
  e.angular = 1 + static_cast<Ld>(ParasiticYawRateBound(radius_rad));
  e.ball = 3 * s * e.angular;
  Ld origin = 2 * s * e.angular;
  if (speeds) {
    e.ball = std::min(e.ball, static_cast<Ld>(speeds->BallSpeed(radius_rad)));
    origin = std::min(origin, static_cast<Ld>(speeds->OriginSpeed(radius_rad)));
  }
  e.theta = e.ball / (l * knee_sine);
  e.phi = e.ball / (r * knee_sine);
  for (int i = 0; i < 3; ++i) {
    e.body[static_cast<int>(ActiveBody(i))] = e.theta * reach[static_cast<int>(ActiveBody(i))];
    e.body[static_cast<int>(PassiveBody(i))] = l * e.theta + e.phi * reach[static_cast<int>(PassiveBody(i))];
  }
  e.body[static_cast<int>(BodyId::kPlatform)] =
      origin + e.angular * reach[static_cast<int>(BodyId::kPlatform)];
  return e;
}

ExactRates ExactHeaveRates(const RobotModel& model, double knee_sine,
                           const std::array<double, kNumBodies>& reach) {
  ExactRates e;
  const Ld l = model.active_length_m, r = model.passive_length_m;
  e.ball = 1;
  e.theta = 1 / (l * knee_sine);
  e.phi = 1 / (r * knee_sine);
  for (int i = 0; i < 3; ++i) {
    e.body[static_cast<int>(ActiveBody(i))] = e.theta * reach[static_cast<int>(ActiveBody(i))];
    e.body[static_cast<int>(PassiveBody(i))] = l * e.theta + e.phi * reach[static_cast<int>(PassiveBody(i))];
  }
  e.body[static_cast<int>(BodyId::kPlatform)] = 1;
  return e;
}

/// Every rate of `m` at or above the exact one, and within a relative 1e-13 of it (outward rounding, not
/// a loose bound). Counts in `nearest_low` the rates whose nearest double lies below the exact value: a
/// bound computed with plain rounding would be one ulp low there.
void ExpectRoundedUp(const MotionRates& m, const ExactRates& e, int* nearest_low, int* compared) {
  auto check = [&](double bound, Ld exact, const char* what) {
    EXPECT_GE(static_cast<Ld>(bound), exact) << what;
    EXPECT_LE(static_cast<Ld>(bound), exact * (1 + 1e-13L) + 1e-300L) << what;
    if (static_cast<Ld>(static_cast<double>(exact)) < exact) ++*nearest_low;
    ++*compared;
  };
  check(m.angular_speed, e.angular, "angular speed");
  check(m.ball_speed_m, e.ball, "ball speed");
  check(m.theta_rate, e.theta, "theta rate");
  check(m.phi_rate, e.phi, "phi rate");
  for (int b = 0; b < kNumBodies; ++b) check(m.body_speed_m[b], e.body[b], "body speed");
}

TEST(RateRounding, TiltAndHeaveRatesAreRoundedUpOnTheirInputs) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> unit(0, 1);
  int nearest_low = 0, compared = 0;
  for (int n = 0; n < 40; ++n) {
    const RobotModel model = MakeSymmetricRobot(
        {0.2 + 0.6 * unit(rng), 0.2 + 0.6 * unit(rng), 0.3 + 0.6 * unit(rng), 0.3 + 0.6 * unit(rng)});
    const PlatformSpeedTable table(model);
    for (int k = 0; k < 50; ++k) {
      const double radius = DegToRad(60) * unit(rng), knee_sine = std::pow(10.0, -6 * unit(rng));
      std::array<double, kNumBodies> reach{};
      for (double& x : reach) x = unit(rng) < 0.2 ? 0.0 : 1.3 * unit(rng);
      for (const PlatformSpeedTable* speeds : {static_cast<const PlatformSpeedTable*>(nullptr), &table}) {
        ExpectRoundedUp(BoundMotionRates(model, radius, knee_sine, reach, speeds),
                        ExactTiltRates(model, radius, knee_sine, reach, speeds), &nearest_low, &compared);
      }
      ExpectRoundedUp(HeaveMotionRates(model, knee_sine, reach), ExactHeaveRates(model, knee_sine, reach),
                      &nearest_low, &compared);
    }
  }
  // The comparison resolves the ulp: plain rounding would have been low on a good share of these.
  EXPECT_GT(nearest_low, compared / 5) << compared;
}

TEST(RateRounding, AnUnboundedKneeGivesUnboundedJointRates) {
  const RobotModel model = test::IzmirInCode();
  std::array<double, kNumBodies> reach{};
  reach.fill(0.2);
  for (const MotionRates& m :
       {BoundMotionRates(model, 0.1, 0.0, reach), HeaveMotionRates(model, 0.0, reach)}) {
    EXPECT_EQ(m.theta_rate, HUGE_VAL);
    EXPECT_EQ(m.phi_rate, HUGE_VAL);
    EXPECT_EQ(m.body_speed_m[static_cast<int>(PassiveBody(0))], HUGE_VAL);
  }
}

/// sin of the knee angle of the triangle (l, r, d) in long double, by Heron's form.
Ld ExactKneeSine(Ld l, Ld r, Ld d) {
  const Ld p = (d - std::fabs(l - r)) * (d + std::fabs(l - r)) * (l + r - d) * (l + r + d);
  return p > 0 ? std::sqrt(p) / (2 * l * r) : 0.0L;
}

TEST(RateRounding, KneeSineIsRoundedDownEverywhere) {
  // At random d over the whole range and next to both ends, with l > r, l < r and l = r: at or below
  // the exact sine, and within 2e-14 of it (no allowance; the old 1e-12 one fails this).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  int nearest_high = 0, compared = 0;
  for (const RobotModel& model :
       {test::IzmirInCode(), MakeSymmetricRobot({0.5, 0.5, 0.7, 0.3}),
        MakeSymmetricRobot({0.5, 0.5, 0.4, 0.4}), MakeSymmetricRobot({0.3, 0.6, 0.1, 0.9})}) {
    const double l = model.active_length_m, r = model.passive_length_m;
    std::vector<double> ds;
    for (int n = 0; n < 2000; ++n) ds.push_back(std::abs(l - r) + (l + r - std::abs(l - r)) * unit(rng));
    for (double gap = 1e-15; gap < 0.1; gap *= 1.3) {
      ds.push_back(l + r - gap);
      ds.push_back(std::abs(l - r) + gap);
    }
    for (const double d : ds) {
      const Ld exact = ExactKneeSine(l, r, d);
      const double bound = KneeSine(model, d);
      ASSERT_LE(static_cast<Ld>(bound), exact) << "l = " << l << ", r = " << r << ", d = " << d;
      EXPECT_GE(static_cast<Ld>(bound), exact * (1 - 2e-14L)) << "d = " << d;
      if (static_cast<Ld>(static_cast<double>(exact)) > exact) ++nearest_high;
      ++compared;
    }
  }
  EXPECT_GT(nearest_high, compared / 5) << compared;
}

TEST(RateRounding, MinKneeSineIsTheSmallestKneeSineBitForBit) {
  // S2's knee sine over a step (pose_margins.cpp) takes one square root for six distances: the result
  // must be min_i KneeSine(d_i) exactly, for sets mixing interior distances, ends a few ulps inside or
  // outside the reach, NaN and infinities, and the largest sine not first or last.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  int differing_sines = 0;
  for (const RobotModel& model : {test::IzmirInCode(), MakeSymmetricRobot({0.5, 0.5, 0.7, 0.3}),
                                  MakeSymmetricRobot({0.5, 0.5, 0.4, 0.4})}) {
    const double l = model.active_length_m, r = model.passive_length_m;
    const double lo = std::abs(l - r), hi = l + r;
    auto draw = [&]() {
      switch (std::uniform_int_distribution<int>(0, 9)(rng)) {
        case 0: return hi - 1e-15 * unit(rng);
        case 1: return lo + 1e-15 * unit(rng);
        case 2: return std::nextafter(hi, 3.0);
        case 3: return std::numeric_limits<double>::quiet_NaN();
        case 4: return HUGE_VAL;
        default: return lo + (hi - lo) * unit(rng);
      }
    };
    for (int n = 0; n < 20000; ++n) {
      const int count = std::uniform_int_distribution<int>(1, 6)(rng);
      double d[6];
      double expected = HUGE_VAL;
      for (int i = 0; i < count; ++i) {
        d[i] = draw();
        expected = std::min(expected, KneeSine(model, d[i]));
      }
      if (count > 1 && KneeSine(model, d[0]) != KneeSine(model, d[count - 1])) ++differing_sines;
      ASSERT_EQ(MinKneeSine(model, d, count), expected) << "l = " << l << ", r = " << r << ", n = " << n;
    }
  }
  EXPECT_GT(differing_sines, 10000);
  EXPECT_EQ(MinKneeSine(test::IzmirInCode(), nullptr, 0), HUGE_VAL);
}

/// A pose whose leg 0 is at distance `d_target` from its active joint: z by bisection at the tilt
/// (alpha, beta) (the distance grows with z above the joints' plane); nullopt-like z < 0 when none.
double HeaveAtLegDistance(const RobotModel& model, double alpha, double beta, const WorkingMode& mode,
                          double d_target) {
  double lo = 1e-3, hi = 3.0;
  auto distance = [&](double z) { return SolvePose(model, {alpha, beta, z}, mode).legs[0].distance_m; };
  if (!(distance(lo) < d_target && distance(hi) > d_target)) return -1;
  for (int n = 0; n < 200; ++n) {
    const double mid = 0.5 * (lo + hi);
    (distance(mid) < d_target ? lo : hi) = mid;
  }
  return lo;
}

/// Points at distance `reach` from a body's frame origin: the axes' ends and the cube's corners.
std::vector<Eigen::Vector3d> PointsAt(double reach) {
  std::vector<Eigen::Vector3d> points;
  for (int a = 0; a < 3; ++a) {
    for (const double sign : {-1.0, 1.0}) points.push_back(sign * reach * Eigen::Vector3d::Unit(a));
  }
  for (int c = 0; c < 8; ++c) {
    points.push_back(reach / std::sqrt(3.0) *
                     Eigen::Vector3d(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1));
  }
  return points;
}

/// Central differences between `plus` and `minus` (2 h apart along a unit-speed path) against `rates`:
/// joint angles, ball centres, the platform's rotation and every body's points at its reach. The
/// difference quotient is the rate at some point of the segment (mean value), so it is at most the
/// bound over the segment; the slack is the rounding of SolvePose's angles over 2 h.
void ExpectBoundedByRates(const RobotModel& model, const PoseSolution& plus, const PoseSolution& minus,
                          double h, const MotionRates& rates, const std::array<double, kNumBodies>& reach,
                          int* checked) {
  const double slack = 1e-12 / h;
  auto expect = [&](double measured, double bound, const char* what) {
    EXPECT_LE(measured, bound * (1 + 1e-9) + slack) << what << " at z = " << plus.pose.z_m << ", h = " << h;
    ++*checked;
  };
  const Eigen::Matrix3d dR = (plus.R_BP - minus.R_BP) / (2 * h);
  expect(dR.jacobiSvd().singularValues()[0], rates.angular_speed, "angular speed");
  for (int i = 0; i < 3; ++i) {
    expect((plus.legs[i].p_BoPi_B - minus.legs[i].p_BoPi_B).norm() / (2 * h), rates.ball_speed_m, "ball");
    expect(std::abs(plus.legs[i].theta_rad - minus.legs[i].theta_rad) / (2 * h), rates.theta_rate, "theta");
    expect(std::abs(plus.legs[i].phi_rad - minus.legs[i].phi_rad) / (2 * h), rates.phi_rate, "phi");
  }
  const auto X_plus = BodyPoses(model, plus), X_minus = BodyPoses(model, minus);
  for (int b = 1; b < kNumBodies; ++b) {
    for (const Eigen::Vector3d& p : PointsAt(reach[b])) {
      expect((X_plus[b] * p - X_minus[b] * p).norm() / (2 * h), rates.body_speed_m[b], "body point");
    }
  }
}

TEST(RateRounding, RatesBoundFiniteDifferencesAtNearDegeneratePoses) {
  // Robots with a knee that folds (d -> |l - r|) and one that stretches (d -> l + r) within reach.
  const std::vector<RobotModel> robots = {test::IzmirInCode(), MakeSymmetricRobot({0.5, 0.5, 0.7, 0.3}),
                                          MakeSymmetricRobot({0.5, 0.3, 0.5, 0.4})};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  std::array<double, kNumBodies> reach{};
  reach.fill(0.35);
  reach[static_cast<int>(BodyId::kBase)] = 0;
  int checked = 0, poses = 0;
  for (const RobotModel& model : robots) {
    const PlatformSpeedTable table(model);
    const double l = model.active_length_m, r = model.passive_length_m;
    for (const WorkingMode& mode : test::AllWorkingModes()) {
      for (const double gap : {1e-2, 1e-4, 1e-6}) {
        for (const double d_target : {l + r - gap, std::abs(l - r) + gap}) {
          // The level platform and random tilts up to 10 deg.
          for (int k = 0; k < 4; ++k) {
            const double radius = k == 0 ? 0.0 : DegToRad(10) * unit(rng), omega = 2 * kPi * unit(rng);
            const double alpha = radius * std::cos(omega), beta = radius * std::sin(omega);
            const double z = HeaveAtLegDistance(model, alpha, beta, mode, d_target);
            if (z < 0) continue;
            const double h = 1e-2 * gap, heading = 2 * kPi * unit(rng);
            // Tilt: a unit-speed step in (alpha, beta) of +-h.
            const PoseSolution plus =
                SolvePose(model, {alpha + h * std::cos(heading), beta + h * std::sin(heading), z}, mode);
            const PoseSolution minus =
                SolvePose(model, {alpha - h * std::cos(heading), beta - h * std::sin(heading), z}, mode);
            // Heave: +-h in z at the same tilt.
            const PoseSolution up = SolvePose(model, {alpha, beta, z + h}, mode);
            const PoseSolution down = SolvePose(model, {alpha, beta, z - h}, mode);
            if (!plus.reachable || !minus.reachable || !up.reachable || !down.reachable) continue;
            auto knee = [&](const PoseSolution& a, const PoseSolution& b) {
              double ks = HUGE_VAL;  // the smallest over the segment: at an end (sin k is concave in d)
              for (const PoseSolution* s : {&a, &b}) {
                for (const auto& leg : s->legs) ks = std::min(ks, KneeSine(model, leg.distance_m));
              }
              return ks;
            };
            const double tilt_knee = knee(plus, minus);
            EXPECT_LT(tilt_knee, 5 * std::sqrt(gap));  // near degenerate indeed (sin k ~ sqrt(gap))
            for (const PlatformSpeedTable* speeds :
                 {static_cast<const PlatformSpeedTable*>(nullptr), &table}) {
              ExpectBoundedByRates(model, plus, minus, h,
                                   BoundMotionRates(model, radius + h, tilt_knee, reach, speeds), reach,
                                   &checked);
            }
            ExpectBoundedByRates(model, up, down, h, HeaveMotionRates(model, knee(up, down), reach), reach,
                                 &checked);
            ++poses;
          }
        }
      }
    }
  }
  std::printf("near-degenerate poses %d, comparisons %d\n", poses, checked);
  EXPECT_GT(poses, 200);
  EXPECT_GT(checked, 20000);
}

}  // namespace
}  // namespace swz
