// SPDX-License-Identifier: BSD-3-Clause
// The robot of a command: its URDF, and the SRDF (--srdf, or the one beside the URDF) or, on purpose,
// none (--no-srdf). A missing SRDF changes the answer (adjacent links checked, no ball cones), so it is an
// error unless asked for; an SRDF of another robot's name is a warning.
#pragma once

#include <string>

#include "swz/robot_model.h"

namespace CLI {
class App;
}

namespace swz::cli {

/// Registers --srdf FILE and --no-srdf on `cmd`.
void AddSrdfOptions(CLI::App* cmd, std::string* srdf, bool* no_srdf);

/// LoadRobot(urdf_path, srdf_path, {yes, no_srdf}), assimp in a child process (kChildProcess); prints to
/// standard error a warning when the SRDF's robot name is not the URDF's. (Which SRDF was used, or none, each
/// command's summary says: SrdfUsed.)
/// @throws InputError for --srdf with --no-srdf, a missing SRDF without --no-srdf, or a bad URDF/SRDF.
RobotModel LoadCommandRobot(const std::string& urdf_path, const std::string& srdf_path, bool no_srdf,
                            bool yes);

}  // namespace swz::cli
