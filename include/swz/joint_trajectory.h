// SPDX-License-Identifier: BSD-3-Clause
// A path of platform poses as joint motion (`swz plan`): the active joints' URDF values (at the URDF's
// zeros) by the working mode's inverse kinematics, time-parametrised under the URDF's velocity limits and
// one acceleration bound. Each edge of the path is travelled with a trapezoidal (or triangular) profile of
// its parameter s in [0, 1], at rest at every waypoint; q(s) is the inverse kinematics on the straight
// edge, so the joints follow the proven path exactly. The profile's top speed and acceleration come from
// the largest |dq/ds| and |d2q/ds2| on the edge (finite differences on 256 pieces, taken with a 10 %
// safety factor): |dq/dt| = |q'| s' <= v_max and |d2q/dt2| <= |q''| s'^2 + |q'| |s''| <= a_max.
#pragma once

#include <string>
#include <vector>

#include "swz/kinematics.h"
#include "swz/robot_model.h"

namespace swz {

/// Samples of the active joints' motion, uniform in time (the last at the end).
struct JointTrajectory {
  std::vector<std::string> joint_names;           ///< The URDF's active joints, leg 1..3.
  std::vector<double> max_velocity_rad_s;         ///< Their URDF velocity limits.
  double max_acceleration_rad_s2 = 0;             ///< The bound asked.
  std::vector<double> time_s;                     ///< Sample times, from 0.
  std::vector<PlatformPose> poses;                ///< The platform pose at each sample.
  std::vector<std::vector<double>> position_rad;  ///< [sample][joint]
  std::vector<std::vector<double>> velocity_rad_s;
  std::vector<std::vector<double>> acceleration_rad_s2;
  std::vector<double> waypoint_time_s;  ///< When the motion is at each waypoint (at rest).
  double duration_s() const { return time_s.empty() ? 0 : time_s.back(); }
};

/// The default acceleration bound of every active joint: 5 rad/s^2 (286.5 deg/s^2).
inline constexpr double kDefaultMaxJointAccelerationRadS2 = 5.0;
/// The default sample period (s).
inline constexpr double kDefaultTrajectoryPeriodS = 0.01;

/// The trajectory through `waypoints` (at least 1, every one reachable in `mode`, as a proven path's are).
/// Checks joint continuity: between neighbouring samples no active joint moves more than its velocity
/// limit allows (plus 1e-6 rad), so the inverse kinematics never jumps branch.
/// @throws InputError when an active joint has no velocity limit (its name) or the bound is not positive;
///         std::logic_error when a pose is unreachable or the continuity check fails.
JointTrajectory TimeParametrise(const RobotModel& model, const WorkingMode& mode,
                                const std::vector<PlatformPose>& waypoints, double max_acceleration_rad_s2,
                                double period_s = kDefaultTrajectoryPeriodS);

/// The URDF joint values of a pose for a viewer (urdf-loader): the six revolute joints' positions (rad)
/// and the floating platform joint's six values x, y, z (m), roll, pitch, yaw (rad; three.js's intrinsic
/// XYZ Euler angles), such that X_value * X_origin is the platform's pose in the base frame, which is how
/// urdf-loader composes a floating joint. Precondition: the pose is reachable in `mode`.
struct ViewerJointValues {
  std::vector<std::string> revolute_names;
  std::vector<double> revolute_rad;
  std::string floating_name;
  std::array<double, 6> floating{};
};
ViewerJointValues ViewerValues(const RobotModel& model, const WorkingMode& mode, const PlatformPose& pose);

}  // namespace swz
