// SPDX-License-Identifier: BSD-3-Clause
// Builds a kinematic RobotModel from dimensions, with the joint conventions of robots/3rrs_iztech.urdf
// (theta = q_active, phi - theta = q_passive) and no collision geometry. For tests and design sweeps.
#pragma once

#include "swz/robot_model.h"

namespace swz {

struct SymmetricRobotDimensions {
  double platform_radius_m;          ///< a
  double base_radius_m;              ///< b
  double active_length_m;            ///< l
  double passive_length_m;           ///< r
  double first_leg_azimuth_rad = 0;  ///< psi_1; legs follow CCW at +120 deg, +240 deg.
};

/// @throws InputError when a dimension is non-finite or not positive.
RobotModel MakeSymmetricRobot(const SymmetricRobotDimensions& dims);

}  // namespace swz
