// swz pose: everything about one pose, as JSON on standard output.
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/pose_json.h"
#include "swz/urdf_loader.h"
#include "swz/units.h"

namespace swz::cli {
namespace {

struct PoseArguments {
  std::string robot = kDefaultRobot;
  std::string alpha = "0", beta = "0", z;
  std::string branch = "out";
};

int RunPose(const PoseArguments& args) {
  const RobotModel model = LoadRobotModel(args.robot);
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
      "pose", "Solve one pose: parasitic motion, joint angles, S1, S2, reachability, collision shapes (JSON).");
  cmd->add_option("robot", args->robot, "Robot URDF file")->capture_default_str();
  cmd->add_option("--alpha", args->alpha, "Roll alpha (angle; bare number = deg)")->capture_default_str();
  cmd->add_option("--beta", args->beta, "Pitch beta (angle; bare number = deg)")->capture_default_str();
  cmd->add_option("--z", args->z, "Heave z (length; bare number = m)")->required();
  cmd->add_option("--branch", args->branch, "Working mode: out, in, or out,in,out")->capture_default_str();
  return [args]() { return RunPose(*args); };
}

}  // namespace swz::cli
