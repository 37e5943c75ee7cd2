// SPDX-License-Identifier: BSD-3-Clause
// Poses of the manipulator's bodies and collision shapes at a solved pose.
#pragma once

#include <array>

#include <Eigen/Geometry>

#include "swz/kinematics.h"

namespace swz {

/// X_B_Body for every body (indexed by BodyId), from the URDF joint chains at the solution's joint values
/// and the platform pose (p, R_BP). Precondition: solution.reachable.
std::array<Eigen::Isometry3d, kNumBodies> BodyPoses(const RobotModel& model, const PoseSolution& solution);

/// X_B_Ball of leg `leg` through its URDF chain: it coincides with the platform socket when the
/// loop closes (used by tests as an independent check of the joint conventions).
Eigen::Isometry3d LegBallPose(const RobotModel& model, int leg, double q_active_rad, double q_passive_rad);

}  // namespace swz
