// SPDX-License-Identifier: BSD-3-Clause
#include "cli/io/margin_flags.h"

#include <CLI/CLI.hpp>

namespace swz::cli {

void AddMarginOptions(CLI::App* cmd, std::string* clearance, std::string* joint_margin) {
  cmd->add_option("--clearance", *clearance,
                  "S3 with a margin: every listed pair at least this far apart, by its proven clearance "
                  "lower bound, over the whole proven zone (length, at most 1 m; 0: touching is the limit)")
      ->capture_default_str();
  cmd->add_option("--joint-margin", *joint_margin,
                  "S3 with a margin: every limited revolute joint at least this far inside its URDF range "
                  "and every ball joint inside its cone (angle, at most 90 deg; 0: the limits themselves)")
      ->capture_default_str();
}

void AddSingularityMarginOption(CLI::App* cmd, std::string* singularity_margin) {
  cmd->add_option("--singularity-margin", *singularity_margin,
                  "S1 and S2 with a margin: every knee sine at least X and sigma_min(d eta / d phi) at "
                  "least X times its value at the home pose, over the whole proven zone (dimensionless, "
                  "0 <= X < 1; 0: the singularities themselves; docs/margins.md)")
      ->capture_default_str();
}

void AddPoseMarginOption(CLI::App* cmd, std::string* pose_margin) {
  cmd->add_option("--pose-margin", *pose_margin,
                  "The controller's tracking error ANGLE,LENGTH (e.g. 0.5deg,2mm): every pose within that "
                  "tilt distance in (alpha, beta) and that heave of a pose of the reported zone is proven "
                  "safe too (at most 10 deg, 0.1 m; 0: none)")
      ->capture_default_str();
}

}  // namespace swz::cli
