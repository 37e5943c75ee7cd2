// SPDX-License-Identifier: BSD-3-Clause
// The semantic description beside the URDF, in MoveIt's SRDF convention: which link pairs are not checked
// for interference, and the ball joints' largest tilt.
//
//   <robot name="...">
//     <disable_collisions link1="base_link" link2="leg1_active_link" reason="Adjacent"/>
//     <joint_property joint_name="platform_socket1_joint" property_name="ball_max_tilt" value="0.698"/>
//   </robot>
//
// The full collision list is every pair of links with collision geometry on different bodies; each
// <disable_collisions> removes one pair. A ball joint's tilt limit (radians) is a <joint_property> named
// "ball_max_tilt" on the fixed joint of either end of the ball joint (the leg's ball frame joint or the
// platform socket joint).
#pragma once

#include <string>

#include "swz/robot_model.h"

namespace swz {

/// The SRDF that belongs to `urdf_path` by default: the same path with the extension .srdf.
std::string DefaultSrdfPath(const std::string& urdf_path);

/// Reads the SRDF at `srdf_path` into `model` (disabled_collisions, legs' ball_max_tilt_rad, srdf_path).
/// @throws InputError (one line naming the file, line and element) for a missing or malformed file, an
///         unknown link or joint, a joint that is not a ball end, or a tilt that is not in (0, pi].
void ApplySrdf(const std::string& srdf_path, RobotModel* model);
/// As ApplySrdf, from SRDF text; `source_name` names it in messages.
void ApplySrdfFromString(const std::string& srdf_xml, const std::string& source_name, RobotModel* model);

}  // namespace swz
