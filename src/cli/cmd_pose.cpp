// swz pose: everything about one pose, as JSON on standard output.
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/pose_json.h"
#include "swz/srdf_loader.h"
#include "swz/units.h"

namespace swz::cli {
namespace {

struct PoseArguments {
  std::string robot = kDefaultRobot;
  std::string alpha = "0", beta = "0", z;
  std::string branch = "out";
  std::string srdf;
};

int RunPose(const PoseArguments& args) {
  const RobotModel model = LoadRobot(args.robot, args.srdf);
  const PlatformPose pose{ParseAngle(args.alpha, "--alpha"), ParseAngle(args.beta, "--beta"),
                          ParseLength(args.z, "--z")};
  const WorkingMode mode = ParseWorkingMode(args.branch, "--branch");
  std::cout << PoseJson(model, SolvePose(model, pose, mode)).dump(2) << "\n";
  return 0;
}

}  // namespace

std::function<int()> AddPoseCommand(CLI::App& app) {
  auto args = std::make_shared<PoseArguments>();
  CLI::App* cmd = app.add_subcommand(
      "pose", "Solve one pose: parasitic motion, joint angles and limits, S1, S2, S3, every listed pair "
      "(collide, distance), collision shapes (JSON).");
  cmd->add_option("robot", args->robot, "Robot URDF file")->capture_default_str();
  cmd->add_option("--alpha", args->alpha, "Roll alpha (angle; bare number = deg)")->capture_default_str();
  cmd->add_option("--beta", args->beta, "Pitch beta (angle; bare number = deg)")->capture_default_str();
  cmd->add_option("--z", args->z, "Heave z (length; bare number = m)")->required();
  cmd->add_option("--branch", args->branch, "Working mode: out, in, or out,in,out")->capture_default_str();
  cmd->add_option("--srdf", args->srdf, "Collision list and ball cones [default: the URDF's path with .srdf]");
  return [args]() { return RunPose(*args); };
}

}  // namespace swz::cli
