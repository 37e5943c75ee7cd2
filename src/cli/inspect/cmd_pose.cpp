// SPDX-License-Identifier: BSD-3-Clause
// swz pose: everything about one pose, as JSON on standard output.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/io/data_folders.h"
#include "cli/io/margin_flags.h"
#include "cli/io/robot_input.h"
#include "results/pose_report.h"
#include "study/margin_options.h"
#include "study/output_files.h"
#include "study/output_target.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/motion_bounds.h"
#include "swz/pose_margin_zone.h"
#include "swz/pose_margins.h"
#include "swz/robot_loader.h"
#include "swz/safe_zone.h"
#include "swz/scene_export.h"
#include "swz/srdf_loader.h"
#include "swz/units.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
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
  std::string results;  ///< --results: a run's folder whose proven zone (swz::SafeZone) is asked too
  std::string pose_margin = "0";         ///< --pose-margin ANGLE,LENGTH
  std::string singularity_margin = "0";  ///< --singularity-margin
};

/// The pose against the proven zone of a run's folder (swz/safe_zone.h): inside or not, what proves it,
/// and the closest proven pose with its distance under the zone's metric.
nlohmann::ordered_json SafeZoneJson(const SafeZone& zone, const PlatformPose& pose) {
  double distance_rad = 0;
  const PlatformPose nearest = zone.Nearest(pose, &distance_rad);
  nlohmann::ordered_json j;
  j["results"] = zone.folder();
  j["inside_proven_zone"] = zone.Contains(pose);
  j["proven_by"] = zone.ProvenBy(pose);
  j["nearest"] = {{"alpha_deg", RadToDeg(nearest.alpha_rad)},
                  {"beta_deg", RadToDeg(nearest.beta_rad)},
                  {"z_m", nearest.z_m}};
  j["distance_rad"] = distance_rad;
  j["heave_scale_m"] = zone.heave_scale_m();
  return j;
}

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
  const PoseMargin pose_margin = ParsePoseMargin(args.pose_margin);
  check.singularity_margin = ParseSingularityMargin(args.singularity_margin);
  PoseMargins margins;
  PoseJsonOptions json;
  json.pairs = args.pairs;
  // The zone first (its folder checked before anything is computed), asked after the report.
  std::optional<SafeZone> zone;
  if (!args.results.empty()) {
    SafeZoneOptions zone_options;
    zone_options.robot = &model;
    zone_options.branch = WorkingModeName(mode);
    zone_options.clearance_margin_m = margin_values.clearance_m;
    zone_options.joint_margin_rad = margin_values.joint_margin_rad;
    zone_options.singularity_margin = check.singularity_margin;
    zone = SafeZone::Load(args.results, zone_options);
  }
  nlohmann::ordered_json report = PoseReport(model, pose, check, &margins, json);
  // With --pose-margin: is every pose within the tracking error of this one proven safe at S3?
  std::optional<MarginBoxProof> box;
  if (pose_margin.any()) {
    PoseCheckOptions box_check = check;
    box_check.collision = CollisionBackend::kFcl;
    const PlatformSpeedTable speeds(model);
    box = ProveMarginBox(model, box_check, &speeds, ConstraintLevel::kS3, pose, pose_margin);
    report["pose_margin"] = {{"angle_deg", RadToDeg(pose_margin.angle_rad)},
                             {"length_m", pose_margin.length_m},
                             {"box_proven_safe", margins.verdict.ok && box->proven},
                             {"proven_angle_deg", RadToDeg(box->scale * pose_margin.angle_rad)},
                             {"axis_s2_proven", box->axis_proven}};
  }
  if (zone) report["safe_zone"] = SafeZoneJson(*zone, pose);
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
  if (!margins.verdict.ok) return kExitUnsafe;
  return box && !box->proven ? kExitUnproven : 0;
}

}  // namespace

std::function<int()> AddPoseCommand(CLI::App& app) {
  auto args = std::make_shared<PoseArguments>();
  CLI::App* cmd = app.add_subcommand(
      "pose",
      "Solve one pose: the verdict first (safe at S1, S2, S3, or what fails), then parasitic motion, joint "
      "angles and limits, the determinants S1 and S2, collision shapes (JSON). Exit code 0 when the pose is "
      "safe, 4 when it is not (unreachable, singular, interfering, beyond a joint limit or short of a "
      "margin: --clearance, --joint-margin, --singularity-margin), 5 when it is safe but the box of "
      "--pose-margin about it is not proven, 2 on bad input.");
  cmd->add_option("robot", args->robot, "Robot URDF file")->capture_default_str();
  cmd->add_flag("--yes", args->yes, "Load meshes estimated above 2 million triangles (about 2 GB)");
  cmd->add_option("--alpha", args->alpha, "Roll alpha (angle; bare number = deg)")->capture_default_str();
  cmd->add_option("--beta", args->beta, "Pitch beta (angle; bare number = deg)")->capture_default_str();
  cmd->add_option("--z", args->z, "Heave z (length; bare number = m)")->required();
  cmd->add_option("--branch", args->branch, "Working mode: out, in, or out,in,out")->capture_default_str();
  AddSrdfOptions(cmd, &args->srdf, &args->no_srdf);
  AddMarginOptions(cmd, &args->clearance, &args->joint_margin);
  cmd->add_option("--results", args->results,
                  "Also ask a run's proven zone (its folder: summary.json, slices.csv, boundary_summary.json "
                  "when there): is the pose inside, what proves it, the nearest proven pose (safe_zone)");
  AddPoseMarginOption(cmd, &args->pose_margin);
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
