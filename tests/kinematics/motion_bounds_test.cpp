// The speed bounds behind every safe step really bound the motion: finite differences along random rays
// never exceed them. A violated bound would let the search step over a failure.
#include "swz/motion_bounds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "swz/link_poses.h"
#include "test_robots.h"

namespace swz {
namespace {

TEST(MotionBounds, ParasiticYawRateBoundsTheGradient) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  const double h = 1e-7;
  for (int k = 0; k < 20000; ++k) {
    const double radius = DegToRad(80) * unit(rng), omega = 2 * kPi * unit(rng),
                 heading = 2 * kPi * unit(rng);
    const double a = radius * std::cos(omega), b = radius * std::sin(omega);
    const double rate = std::abs(ParasiticYaw(a + h * std::cos(heading), b + h * std::sin(heading)) -
                                 ParasiticYaw(a - h * std::cos(heading), b - h * std::sin(heading))) /
                        (2 * h);
    EXPECT_LE(rate, ParasiticYawRateBound(radius)) << radius;
  }
  EXPECT_EQ(ParasiticYawRateBound(0), 0);
  EXPECT_FALSE(std::isfinite(ParasiticYawRateBound(kPi)));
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
      const MotionRates rates = BoundMotionRates(model, radius + h, knee_sine, reach);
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
      ++checked;
    }
  }
  EXPECT_GT(checked, 1500);
}

}  // namespace
}  // namespace swz
