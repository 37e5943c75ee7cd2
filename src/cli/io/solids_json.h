// SPDX-License-Identifier: BSD-3-Clause
// Convex solids (convex_solids.h) in JSON, as `swz boundary` writes them to boundary_summary.json and
// `swz path` reads them back: angles in deg, heave in m.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swz/convex_solids.h"
#include "swz/pose_margin_zone.h"
#include "swz/robot_model.h"

namespace swz::cli {

/// The solid's own fields: z range, area and volume, and its kind's shape (radius_deg, axis_at_z_min_deg,
/// a_deg, vertex_radius_deg, ...).
nlohmann::json SolidJson(const ConvexSolid& solid);

/// The proven solids of a boundary_summary.json, each shrunk by a relative 1e-12 (so that the degrees'
/// rounding cannot widen a proven solid). Checks that they belong to `robot` (its name, and its URDF's
/// and SRDF's contents by their FNV-1a fingerprints: an edited robot's solids are refused) and to
/// `working_mode`, with joint limits. @throws InputError naming the file and the field for a missing file,
/// bad JSON, a missing or non-finite field, another robot or working mode, or solids without joint limits,
/// or proven with smaller margins ("margins"; absent: none) than `clearance_margin_m` (m) or
/// `joint_margin_rad` (rad) or `singularity_margin` asked, or eroded by a smaller pose margin (either part)
/// than `pose_margin`.
std::vector<ConvexSolid> ReadProvenSolids(const std::string& path, const RobotModel& robot,
                                          const std::string& working_mode, double clearance_margin_m = 0,
                                          double joint_margin_rad = 0, const PoseMargin& pose_margin = {},
                                          double singularity_margin = 0);

}  // namespace swz::cli
