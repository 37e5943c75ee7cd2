// SPDX-License-Identifier: BSD-3-Clause
// Joint limits, which the paper folds into S3: the revolute joints' URDF <limit> ranges and the ball
// joints' tilt cones (RobotModel::legs[i].ball_max_tilt_rad, from the SRDF).
#pragma once

#include <array>
#include <string>

#include <Eigen/Geometry>

#include "swz/kinematics.h"

namespace swz {

enum class JointKind { kActive, kPassive, kBall };

/// One joint at one pose. Angles in radians.
struct JointLimitState {
  JointKind kind = JointKind::kActive;
  int leg = 0;
  const std::string* name =
      nullptr;            ///< URDF joint name (revolute) or the socket link (ball); owned by the model.
  double value_rad = 0;   ///< URDF joint value, or the ball tilt.
  double lower_rad = 0;   ///< -infinity when unlimited; 0 for a ball.
  double upper_rad = 0;   ///< +infinity when unlimited; the cone half-angle for a ball.
  double margin_rad = 0;  ///< Distance to the nearer limit; negative when violated.
};
inline constexpr int kNumLimitedJoints = 9;  ///< 3 active, 3 passive, 3 ball joints.

/// Ball joint tilt: the angle between the ball frame's +Z and the socket frame's +Z, in [0, pi].
double BallTilt(const RobotModel& model, int leg, const Eigen::Isometry3d& X_B_Passive,
                const Eigen::Isometry3d& X_B_Platform);

/// The 9 joints' states, ordered active 1..3, passive 1..3, ball 1..3. A revolute value is compared
/// with its limits modulo 2 pi (the best representative counts). Preconditions: `solution` solved with
/// SolveDetail::kJointAngles and reachable; `X_B_Body` from BodyPoses(model, solution).
std::array<JointLimitState, kNumLimitedJoints> JointLimitStates(
    const RobotModel& model, const PoseSolution& solution,
    const std::array<Eigen::Isometry3d, kNumBodies>& X_B_Body);

}  // namespace swz
