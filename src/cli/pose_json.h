// The JSON description of one solved pose: parasitic motion, joint angles, S1, S2, collision shapes.
#pragma once

#include <nlohmann/json.hpp>

#include "swz/kinematics.h"

namespace swz::cli {

/// Angles in degrees (keys end in _deg), lengths in metres (_m), vectors in the base frame.
nlohmann::json PoseJson(const RobotModel& model, const PoseSolution& solution);

}  // namespace swz::cli
