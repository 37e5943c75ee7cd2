// SPDX-License-Identifier: BSD-3-Clause
// `swz run --resume DIR`: what an interrupted run stored about itself in DIR/summary.json ("resume"), how
// it is read back, and the check that the robot did not change. The slices themselves: run_checkpoint.h.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "cli/run/run_arguments.h"
#include "swz/robot_model.h"

namespace swz::cli {

/// The "resume" object of a new run: the command that finishes it, the options as given, the working
/// directory (relative paths resolve against it), the URDF and SRDF named as the run names them, and the
/// FNV-1a 64 fingerprints of their contents. `args.robot` must be readable.
nlohmann::json NewResumeInfo(const RunArguments& args, const RobotModel& model);

/// What --resume DIR read from DIR/summary.json.
// NOLINTNEXTLINE(bugprone-exception-escape): false positive, json's noexcept members seen as throwing
struct ResumeState {
  nlohmann::json info;  ///< The "resume" object, stored again unchanged if the run stops once more.
  std::string summary_path;
};

/// Replaces the stored options of `args` by those in args->resume_dir (paths resolved against the
/// original working directory; out_dir becomes resume_dir; the options that do not change the table,
/// such as threads, are kept). @throws InputError (one line) when the folder holds no resumable run.
ResumeState ApplyResume(RunArguments* args);

/// Refuses (InputError) when the URDF at `urdf_path` or the model's SRDF differs from the interrupted
/// run's by fingerprint; otherwise renames model->source_path and srdf_path as the interrupted run named
/// them, so that the summary is the same as an uninterrupted run's.
void CheckSameRobot(const ResumeState& resume, const std::string& urdf_path, RobotModel* model);

}  // namespace swz::cli
