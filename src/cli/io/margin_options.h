// SPDX-License-Identifier: BSD-3-Clause
// The engineering margins of the commands that prove or judge S3 (issue 32): --clearance LENGTH and
// --joint-margin ANGLE, parsed and checked once (one-line errors naming the flag), and their JSON record in
// every output that states what was proven.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "swz/robot_model.h"

namespace CLI {
class App;
}

namespace swz::cli {

/// Registers --clearance and --joint-margin (text, default "0") on `cmd`.
void AddMarginOptions(CLI::App* cmd, std::string* clearance, std::string* joint_margin);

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

/// {"clearance_m": ..., "joint_margin_deg": ...}: the margins a result was proven with (0: none).
nlohmann::json MarginsJson(double clearance_m, double joint_margin_rad);

}  // namespace swz::cli
