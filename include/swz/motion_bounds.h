// Proven bounds on how fast the manipulator moves when the pose moves at unit speed in (alpha, beta)
// (1 rad of roll/pitch travel) within a heave slice. They turn a margin at one pose (a leg distance, a
// clearance, a joint-limit margin) into a step along which the margin provably stays positive.
//
// Derivation (angles in rad, lengths in m):
//  - R_BP = R_Z(gamma) R_X(beta) R_Y(alpha): the angular velocity is |Omega| <= 1 + G, G >= |d gamma/dt|
//    (ParasiticYawRateBound).
//  - The parasitic translation p_xy = -(2/3) sum n_i (n_i . s_i) moves at most 2 |s| |Omega|, |s| the
//    ball centres' distance from the platform origin, so a ball centre moves at V = 3 |s| (1 + G).
//  - Leg i's two-link inverse kinematics in its plane: |theta'| <= V / (l |sin k|), |phi'| <= V / (r |sin
//  k|),
//    k = phi - theta the knee angle, whose sine is bounded below over a step from the leg distances.
//  - Any point of the active body at distance rho from its joint origin moves at most |theta'| rho; of the
//    passive body, l |theta'| + |phi'| rho; of the platform, 2 |s| (1 + G) + (1 + G) rho.
#pragma once

#include <array>
#include <vector>

#include "swz/robot_model.h"

namespace swz {

/// Upper bound on |d gamma / dt| for unit-speed motion in (alpha, beta) inside the disk of radius
/// `radius_rad` (robot-independent; tabulated once per degree from a dense sampling, plus 10%);
/// +infinity where gamma is undefined.
double ParasiticYawRateBound(double radius_rad);

/// |sin| of the knee angle of a leg whose ball centre is at distance d_m from its active joint (law of
/// cosines); 0 outside (|l - r|, l + r) and for a non-finite d (never NaN).
double KneeSine(const RobotModel& model, double d_m);

/// Per-robot speeds of the platform, per degree of disk radius, tabulated once: the largest speed of a
/// ball centre and of the platform origin for unit-speed motion in (alpha, beta), from the exact
/// Jacobians (central differences) on a dense polar grid, plus 10%. Tighter than the closed-form bounds
/// 3 |s| (1 + G) and 2 |s| (1 + G), which it never exceeds.
class PlatformSpeedTable {
 public:
  explicit PlatformSpeedTable(const RobotModel& model);
  /// Bounds inside the disk of radius `radius_rad` (m/rad); +infinity beyond 180 deg.
  double BallSpeed(double radius_rad) const;
  double OriginSpeed(double radius_rad) const;

 private:
  std::vector<double> ball_speed_m_, origin_speed_m_;  // index: radius in whole degrees, rounded up
};

/// Rates valid over a step, given the disk radius reached and the smallest knee sine over the step.
struct MotionRates {
  double angular_speed = 0;                       ///< Bound on |Omega|, rad/rad.
  double ball_speed_m = 0;                        ///< V, m/rad.
  double theta_rate = 0;                          ///< Bound on |theta_i'|, rad/rad (all legs).
  double phi_rate = 0;                            ///< Bound on |phi_i'|, rad/rad.
  std::array<double, kNumBodies> body_speed_m{};  ///< Bound on any point's speed per body, m/rad.
};

/// `reach_m[b]`: largest distance of body b's collision shapes from its frame origin (0 when none).
/// `speeds`: optional tighter platform speeds (nullptr: the closed-form bounds).
MotionRates BoundMotionRates(const RobotModel& model, double radius_rad, double knee_sine,
                             const std::array<double, kNumBodies>& reach_m,
                             const PlatformSpeedTable* speeds = nullptr);

}  // namespace swz
