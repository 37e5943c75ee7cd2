// SPDX-License-Identifier: BSD-3-Clause
// The JSON description of one solved pose: parasitic motion, joint angles, S1, S2, collision shapes
// (private header of the swz library: `swz pose` and the Python module's pose_report write it).
#pragma once

#include <nlohmann/json.hpp>

#include "swz/kinematics.h"
#include "swz/pose_margins.h"

namespace swz {

/// What a pose report holds beyond the verdict, the kinematics, the joints and the shapes.
struct PoseJsonOptions {
  bool pairs = false;  ///< `collision_pairs`: every listed pair's verdict and distances (`swz pose --pairs`).
};

/// Angles in degrees (keys end in _deg), lengths in metres (_m), vectors in the base frame. `margins` is
/// PoseEvaluator::Inspect of the same pose: the verdict, the joint limits and every pair come from it.
/// Keys in a fixed order, the verdict first (README.md, "swz pose's report", names every key).
nlohmann::ordered_json PoseJson(const RobotModel& model, const PoseSolution& solution,
                                const PoseMargins& margins, const PoseJsonOptions& json = {});

/// The report of `swz pose` for `pose`: solved on `options.mode`, inspected by a PoseEvaluator with
/// `options` on the pose's slice (radius bound: the pose's tilt), then PoseJson. `margins`, when given,
/// receives the inspection (e.g. to colour the interfering shapes).
nlohmann::ordered_json PoseReport(const RobotModel& model, const PlatformPose& pose,
                                  const PoseCheckOptions& options, PoseMargins* margins = nullptr,
                                  const PoseJsonOptions& json = {});

}  // namespace swz
