// The JSON description of one solved pose: parasitic motion, joint angles, S1, S2, collision shapes.
#pragma once

#include <nlohmann/json.hpp>

#include "swz/kinematics.h"
#include "swz/pose_margins.h"

namespace swz::cli {

/// Angles in degrees (keys end in _deg), lengths in metres (_m), vectors in the base frame. `margins` is
/// PoseEvaluator::Inspect of the same pose: the verdict, the joint limits and every pair come from it.
nlohmann::json PoseJson(const RobotModel& model, const PoseSolution& solution, const PoseMargins& margins);

}  // namespace swz::cli
