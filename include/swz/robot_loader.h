// SPDX-License-Identifier: BSD-3-Clause
// Loading a robot: the URDF (urdf_loader.h) and the SRDF beside it (srdf_loader.h), as every command does.
#pragma once

#include <string>

#include "swz/robot_model.h"
#include "swz/urdf_loader.h"

namespace swz {

/// LoadRobotModel(urdf_path, options), then ApplySrdf with `srdf_path`, or with DefaultSrdfPath(urdf_path)
/// when `srdf_path` is empty and that file exists.
/// @throws InputError (one line naming the file and element) for a bad URDF or SRDF.
RobotModel LoadRobot(const std::string& urdf_path, const std::string& srdf_path = "",
                     const RobotLoadOptions& options = {});

}  // namespace swz
