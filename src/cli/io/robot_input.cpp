// SPDX-License-Identifier: BSD-3-Clause
#include "cli/io/robot_input.h"

#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/io/terminal_text.h"
#include "swz/error.h"
#include "swz/robot_loader.h"

namespace swz::cli {

void AddSrdfOptions(CLI::App* cmd, std::string* srdf, bool* no_srdf) {
  cmd->add_option("--srdf", *srdf,
                  "Collision list and ball cones (SRDF) [default: the URDF's path with .srdf; without one "
                  "swz refuses to run unless --no-srdf]");
  cmd->add_flag("--no-srdf", *no_srdf,
                "Use no SRDF, on purpose: every pair of links is checked (adjacent ones too) and the ball "
                "joints have no cones");
}

RobotModel LoadCommandRobot(const std::string& urdf_path, const std::string& srdf_path, bool no_srdf,
                            bool yes) {
  if (no_srdf && !srdf_path.empty()) throw InputError("--no-srdf: not with --srdf " + srdf_path);
  RobotLoadOptions options;
  options.allow_large_meshes = yes;
  options.no_srdf = no_srdf;
  options.mesh_reader = MeshReaderIsolation::kChildProcess;  // a crash of assimp is one line, not the end
  RobotModel model = LoadRobot(urdf_path, srdf_path, options);
  if (const std::string mismatch = SrdfNameMismatch(model); !mismatch.empty()) {
    std::cerr << "swz: warning: " << TerminalText(mismatch) << "\n";
  }
  return model;
}

}  // namespace swz::cli
