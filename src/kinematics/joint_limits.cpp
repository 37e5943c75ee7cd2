// SPDX-License-Identifier: BSD-3-Clause
#include "swz/joint_limits.h"

#include <algorithm>
#include <cmath>

#include "swz/angles.h"

namespace swz {
namespace {

/// Margin of q against [lower, upper], for the representative q + 2 pi k that fits best.
double RevoluteMargin(double q, double lower, double upper) {
  double best = -HUGE_VAL;
  for (int k = -1; k <= 1; ++k) {
    const double v = q + 2 * kPi * k;
    best = std::max(best, std::min(v - lower, upper - v));
  }
  return best;
}

JointLimitState Revolute(JointKind kind, int leg, const RevoluteJointModel& joint, double q) {
  JointLimitState s;
  s.kind = kind;
  s.leg = leg;
  s.name = &joint.name;
  s.value_rad = q;
  s.lower_rad = joint.has_limits ? joint.lower_rad : -HUGE_VAL;
  s.upper_rad = joint.has_limits ? joint.upper_rad : HUGE_VAL;
  s.margin_rad = joint.has_limits ? RevoluteMargin(q, joint.lower_rad, joint.upper_rad) : HUGE_VAL;
  return s;
}

}  // namespace

double BallTilt(const RobotModel& model, int leg, const Eigen::Isometry3d& X_B_Passive,
                const Eigen::Isometry3d& X_B_Platform) {
  const LegModel& m = model.legs[leg];
  const Eigen::Vector3d stud = X_B_Passive.linear() * m.X_PassiveBall.linear().col(2);
  const Eigen::Vector3d socket = X_B_Platform.linear() * m.X_PlatformSocket.linear().col(2);
  return std::atan2(stud.cross(socket).norm(), stud.dot(socket));
}

std::array<JointLimitState, kNumLimitedJoints> JointLimitStates(
    const RobotModel& model, const PoseSolution& s,
    const std::array<Eigen::Isometry3d, kNumBodies>& X_B_Body) {
  std::array<JointLimitState, kNumLimitedJoints> states;
  for (int i = 0; i < 3; ++i) {
    const LegModel& leg = model.legs[i];
    states[i] = Revolute(JointKind::kActive, i, leg.active, s.legs[i].q_active_rad);
    states[3 + i] = Revolute(JointKind::kPassive, i, leg.passive, s.legs[i].q_passive_rad);
    JointLimitState& ball = states[6 + i];
    ball.kind = JointKind::kBall;
    ball.leg = i;
    ball.name = &leg.socket_link;
    ball.value_rad = BallTilt(model, i, X_B_Body[static_cast<int>(PassiveBody(i))],
                              X_B_Body[static_cast<int>(BodyId::kPlatform)]);
    ball.lower_rad = 0;
    ball.upper_rad = leg.ball_max_tilt_rad;
    ball.margin_rad = leg.ball_max_tilt_rad - ball.value_rad;
  }
  return states;
}

}  // namespace swz
