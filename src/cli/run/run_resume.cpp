// SPDX-License-Identifier: BSD-3-Clause
#include "cli/run/run_resume.h"

#include <filesystem>

#include "cli/io/command_line.h"
#include "cli/run/run_checkpoint.h"
#include "cli/run/run_state.h"
#include "study/shell_words.h"
#include "swz/error.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

/// A stored path as it was given, resolved against the folder the interrupted run was started from.
std::string ResolveStored(const std::string& path, const std::string& working_directory) {
  if (path.empty() || path == "-" || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(working_directory) / path).string();
}

/// The stored text field `key` of the resume object, or "".
std::string StoredText(const nlohmann::json& info, const char* key) {
  const auto it = info.find(key);
  return it != info.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

ResumeState ApplyResume(RunArguments* args) {
  ResumeState state;
  state.summary_path = ResumeSummaryPath(args->resume_dir);
  state.info = ReadResumeInfo(args->resume_dir);
  const auto where = state.info.find("working_directory");
  if (where == state.info.end() || !where->is_string() || !state.info.contains("arguments")) {
    throw InputError(state.summary_path + ": resume.working_directory or resume.arguments missing");
  }
  const std::string working_directory = where->get<std::string>();
  const std::string dir = args->resume_dir;
  *args = RunArgumentsFromJson(state.info["arguments"], *args, state.summary_path);
  args->robot = ResolveStored(args->robot, working_directory);
  args->srdf = ResolveStored(args->srdf, working_directory);
  args->csv = ResolveStored(args->csv, working_directory);
  args->out_dir = dir;
  return state;
}

void CheckSameRobot(const ResumeState& resume, const std::string& urdf_path, RobotModel* model) {
  if (FileFingerprint(urdf_path) != StoredText(resume.info, "urdf_fnv1a64")) {
    throw InputError("--resume: " + urdf_path + " changed since the run in " + resume.summary_path +
                     " started; start a new run instead");
  }
  if (FileFingerprint(model->srdf_path) != StoredText(resume.info, "srdf_fnv1a64")) {
    const std::string srdf = model->srdf_path.empty() ? std::string("none") : model->srdf_path;
    throw InputError("--resume: the SRDF (" + srdf + ") changed since the run in " + resume.summary_path +
                     " started; start a new run instead");
  }
  if (MeshesFingerprint(*model) != StoredText(resume.info, "meshes_fnv1a64")) {
    throw InputError("--resume: a collision mesh of " + urdf_path + " changed since the run in " +
                     resume.summary_path + " started; start a new run instead");
  }
  model->source_path = StoredText(resume.info, "robot_file");
  model->srdf_path = StoredText(resume.info, "srdf_file");
}

nlohmann::json NewResumeInfo(const RunArguments& args, const RobotModel& model) {
  return {{"command", "swz run --resume " + ShellQuoted(args.out_dir)},
          {"command_line", CommandLine()},  // the command that started the run, for its summary.json
          {"arguments", RunArgumentsJson(args)},
          {"working_directory", std::filesystem::current_path().string()},
          {"robot_file", model.source_path},
          {"srdf_file", model.srdf_path},
          {"urdf_fnv1a64", FileFingerprint(args.robot)},
          {"srdf_fnv1a64", FileFingerprint(model.srdf_path)},
          {"meshes_fnv1a64", MeshesFingerprint(model)}};
}

}  // namespace swz::cli
