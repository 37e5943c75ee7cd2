// SPDX-License-Identifier: BSD-3-Clause
// The engineering margins of the commands that prove or judge S3 (issue 32): --clearance LENGTH and
// --joint-margin ANGLE, and the pose-error margin --pose-margin ANGLE,LENGTH (every level: the zone eroded
// by the controller's tracking error, pose_margin_zone.h), parsed and checked once (one-line errors naming
// the flag), and their JSON record in every output that states what was proven.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "swz/pose_margin_zone.h"
#include "swz/pose_margins.h"
#include "swz/robot_model.h"

namespace swz::study {

/// Parses and checks --singularity-margin: a dimensionless number in [0, 1) (ValidateSingularityMargin).
/// @throws InputError naming the flag.
double ParseSingularityMargin(const std::string& text);

/// The margins in the library's units.
struct MarginValues {
  double clearance_m = 0;
  double joint_margin_rad = 0;
};

/// Parses and checks --clearance (length) and --joint-margin (angle): ValidateMargins' ranges; a joint
/// margin needs the joint limits (`joint_limits` false: --ignore-joint-limits) and must fit `model`'s
/// joints (CheckJointMarginFits).
/// @throws InputError naming the flag.
MarginValues ParseMargins(const std::string& clearance, const std::string& joint_margin, bool joint_limits,
                          const RobotModel& model);

/// Parses "ANGLE,LENGTH" (e.g. "0.5deg,2mm"; "0": none) and checks it (ValidatePoseMargin).
/// @throws InputError naming `flag`.
PoseMargin ParsePoseMargin(const std::string& text, const std::string& flag = "--pose-margin");

/// {"clearance_m", "joint_margin_deg", "singularity_margin", "pose_margin_deg", "pose_margin_m"}: the
/// margins a result was proven with (0: none); with a singularity margin and `reference`, also
/// "singularity_reference": {"home_z_m", "sigma_min_m2"} (the S2 measure's reference,
/// SingularityMarginReference).
nlohmann::json MarginsJson(double clearance_m, double joint_margin_rad, double singularity_margin = 0,
                           const SingularityReference* reference = nullptr, const PoseMargin& pose = {});

}  // namespace swz::study
