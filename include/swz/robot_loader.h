// SPDX-License-Identifier: BSD-3-Clause
// Loading a robot: the URDF (urdf_loader.h) and the SRDF beside it (srdf_loader.h), as every command does.
#pragma once

#include <string>

#include "swz/robot_model.h"
#include "swz/urdf_loader.h"

namespace swz {

/// LoadRobotModel(urdf_path, options), then ApplySrdf with `srdf_path`, or with DefaultSrdfPath(urdf_path)
/// when `srdf_path` is empty. With options.no_srdf, no SRDF is applied (and `srdf_path` must be empty).
/// @throws InputError (one line naming the file and element) for a bad URDF or SRDF, and when no SRDF is
///         given, none is beside the URDF and options.no_srdf is not set: a missing SRDF checks adjacent
///         links and drops the ball cones, which changes the answer.
RobotModel LoadRobot(const std::string& urdf_path, const std::string& srdf_path = "",
                     const RobotLoadOptions& options = {});

/// A one-line warning when the SRDF applied to `model` names another robot than the URDF (it may be the
/// SRDF of another robot); empty when the names agree or no SRDF was applied.
std::string SrdfNameMismatch(const RobotModel& model);

/// One line saying which SRDF `model` was loaded with: its path, disabled pairs and ball cones, or that
/// there is none (every pair checked, no cones). For terminals and logs.
std::string SrdfUsed(const RobotModel& model);

}  // namespace swz
