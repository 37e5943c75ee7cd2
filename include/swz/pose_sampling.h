// SPDX-License-Identifier: BSD-3-Clause
// Random poses inside the workspace, for the collision-list assistant and the FCL / triangle comparison.
#pragma once

#include <functional>
#include <vector>

#include "swz/kinematics.h"

namespace swz {

/// `count` reachable poses of working mode `mode`: z uniform in [|l - r|, l + r] (above the base joints),
/// (alpha, beta) uniform in the disk of radius `max_tilt_rad`; unreachable draws are redrawn (at most
/// 1000 draws per pose, then fewer poses are returned). Deterministic for a seed.
std::vector<PoseSolution> SampleReachablePoses(const RobotModel& model, const WorkingMode& mode, int count,
                                               unsigned seed, double max_tilt_rad);

/// The same poses, in the same order, handed to `visit` one at a time instead of kept (constant memory:
/// `swz compare --samples 10^7` would keep 7 GB); returns how many were visited.
int ForEachReachablePose(const RobotModel& model, const WorkingMode& mode, int count, unsigned seed,
                         double max_tilt_rad, const std::function<void(const PoseSolution&)>& visit);

}  // namespace swz
