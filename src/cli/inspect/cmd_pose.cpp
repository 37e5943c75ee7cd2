// SPDX-License-Identifier: BSD-3-Clause
// swz pose: everything about one pose, as JSON on standard output.
#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/io/data_folders.h"
#include "cli/io/margin_options.h"
#include "cli/io/output_files.h"
#include "cli/io/output_target.h"
#include "cli/io/robot_input.h"
#include "results/pose_report.h"
#include "swz/error.h"
#include "swz/pose_margins.h"
#include "swz/robot_loader.h"
#include "swz/scene_export.h"
#include "swz/srdf_loader.h"
#include "swz/units.h"

namespace swz::cli {
namespace {

struct PoseArguments {
  bool yes = false;      ///< --yes: load large meshes
  bool no_srdf = false;  ///< --no-srdf: no SRDF, on purpose
  std::string robot = kDefaultRobot;
  std::string alpha = "0", beta = "0", z;
  std::string branch = "out";
  std::string srdf;
  std::string scene;
  bool pairs = false;                               ///< --pairs: every listed pair's verdict and distances
  std::string clearance = "0", joint_margin = "0";  ///< --clearance, --joint-margin
  std::string singularity_margin = "0";             ///< --singularity-margin
};

/// A scene is written as files beside each other (a .gltf and its .bin): --scene must name a file, not a
/// device or folder, and not one of the robot's own files.
void CheckSceneTarget(const std::string& scene, const RobotModel& model) {
  if (CheckOutputTarget("--scene", scene) == OutputKind::kWriteInto)
    throw InputError("--scene: " + scene + " is not a regular file (a scene is written as files)");
  RefuseSameFile("--scene", scene, RobotFiles(model));
}

int RunPose(const PoseArguments& args) {
  const RobotModel model = LoadCommandRobot(FindDataFile(args.robot), args.srdf, args.no_srdf, args.yes);
  const PlatformPose pose{ParseAngle(args.alpha, "--alpha"), ParseAngle(args.beta, "--beta"),
                          ParseLength(args.z, "--z")};
  const WorkingMode mode = ParseWorkingMode(args.branch, "--branch");
  if (!args.scene.empty()) CheckSceneTarget(args.scene, model);
  const PoseSolution solution = SolvePose(model, pose, mode);
  PoseCheckOptions check;
  check.mode = mode;
  check.collision = CollisionBackend::kBoth;  // the report shows both methods on every pair
  const MarginValues margin_values = ParseMargins(args.clearance, args.joint_margin, true, model);
  check.clearance_margin_m = margin_values.clearance_m;
  check.joint_margin_rad = margin_values.joint_margin_rad;
  check.singularity_margin = ParseSingularityMargin(args.singularity_margin);
  PoseMargins margins;
  PoseJsonOptions json;
  json.pairs = args.pairs;
  const nlohmann::ordered_json report = PoseReport(model, pose, check, &margins, json);
  if (!args.scene.empty()) {
    if (!solution.reachable) throw InputError("--scene: the pose is not reachable; there is nothing to draw");
    // Shapes of every interfering pair in red.
    std::vector<std::vector<bool>> red(kNumBodies);
    for (int b = 0; b < kNumBodies; ++b) red[b].assign(model.bodies[b].shapes.size(), false);
    for (const PairMargin& p : margins.pairs) {
      if (!p.verdict.interferes) continue;
      red[p.shapes.body_a][p.shapes.shape_a] = red[p.shapes.body_b][p.shapes.shape_b] = true;
    }
    ExportScene(model, solution, red, FollowLinks(args.scene));
  }
  WriteStandardOutput(report.dump(2) + "\n");
  return margins.verdict.ok ? 0 : kExitUnsafe;
}

}  // namespace

std::function<int()> AddPoseCommand(CLI::App& app) {
  auto args = std::make_shared<PoseArguments>();
  CLI::App* cmd = app.add_subcommand(
      "pose",
      "Solve one pose: the verdict first (safe at S1, S2, S3, or what fails), then parasitic motion, joint "
      "angles and limits, the determinants S1 and S2, collision shapes (JSON). Exit code 0 when the pose is "
      "safe, 4 when it is not (unreachable, singular, interfering, beyond a joint limit or short of a "
      "margin: --clearance, --joint-margin, --singularity-margin), 2 on bad input.");
  cmd->add_option("robot", args->robot, "Robot URDF file")->capture_default_str();
  cmd->add_flag("--yes", args->yes, "Load meshes estimated above 2 million triangles (about 2 GB)");
  cmd->add_option("--alpha", args->alpha, "Roll alpha (angle; bare number = deg)")->capture_default_str();
  cmd->add_option("--beta", args->beta, "Pitch beta (angle; bare number = deg)")->capture_default_str();
  cmd->add_option("--z", args->z, "Heave z (length; bare number = m)")->required();
  cmd->add_option("--branch", args->branch, "Working mode: out, in, or out,in,out")->capture_default_str();
  AddSrdfOptions(cmd, &args->srdf, &args->no_srdf);
  AddMarginOptions(cmd, &args->clearance, &args->joint_margin);
  AddSingularityMarginOption(cmd, &args->singularity_margin);
  cmd->add_flag(
      "--pairs", args->pairs,
      "Also list every checked pair of links: collide (both methods), proven clearance bound, FCL's "
      "distance and depth");
  cmd->add_option(
      "--scene", args->scene,
      "Also export the collision shapes at this pose (.gltf, .glb, .obj, .stl, .ply; interfering red)");
  return [args]() { return RunPose(*args); };
}

}  // namespace swz::cli
