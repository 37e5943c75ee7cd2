// SPDX-License-Identifier: BSD-3-Clause
// A robot model written back as URDF + SRDF, e.g. a design of a sweep (design_variation.h), so that it can
// be run at full resolution, viewed, or handed to CAD/ROS tools.
#pragma once

#include <string>
#include <vector>

#include "swz/robot_model.h"

namespace swz {

/// Writes `model` to `urdf_path`, its SRDF (collision list, ball cones) beside it with the extension
/// .srdf, and each mesh shape as a binary STL file in the folder meshes/STEM beside them, STEM the URDF's
/// name without its extension (named LINK_INDEX.stl, vertices in the shape frame, scale already applied),
/// so that robots written into one folder keep meshes of their own. LoadRobot(urdf_path) reads back
/// the same robot: every link (a link fixed to a body keeps its name; its frame is the body's, or the
/// ball / socket frame for those links), joint origins, axes and limits, the floating joint's origin,
/// every collision shape (also written as its visual), the disabled pairs and the cones. Boxes,
/// cylinders and spheres are exact to the printed 17 digits; meshes to single precision (STL). Other
/// links fixed to a body are written as fixed children of the body's link, at its frame (a passive body
/// with a fixed link besides its ball link would so give the passive link two fixed children, which the
/// loader refuses; the loader's models have none).
/// @return the files written: the URDF, the SRDF, then the meshes.
/// @throws InputError when a file cannot be written.
std::vector<std::string> WriteRobotUrdf(const RobotModel& model, const std::string& urdf_path);

}  // namespace swz
