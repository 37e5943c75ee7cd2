// SPDX-License-Identifier: BSD-3-Clause
// The margins' command-line flags (--clearance, --joint-margin, --singularity-margin, --pose-margin), as
// text; study/margin_options.h parses and checks them.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace swz::cli {

/// Registers --clearance and --joint-margin (text, default "0") on `cmd`.
void AddMarginOptions(CLI::App* cmd, std::string* clearance, std::string* joint_margin);

/// Registers --singularity-margin (text, default "0") on `cmd`.
void AddSingularityMarginOption(CLI::App* cmd, std::string* singularity_margin);

/// Registers --pose-margin (text, default "0") on `cmd`.
void AddPoseMarginOption(CLI::App* cmd, std::string* pose_margin);

}  // namespace swz::cli
