// SPDX-License-Identifier: BSD-3-Clause
// swz path: is a straight path (or a chain of them) safe? Proven pose by pose (heave_proofs.h), and
// checked against a run's SWZ table, against the convex solids proven inside the SWZ (swz boundary), and
// densely.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/io/csv_readers.h"
#include "cli/io/data_folders.h"
#include "cli/io/margin_flags.h"
#include "cli/io/robot_input.h"
#include "cli/io/run_folder.h"
#include "cli/io/solids_json.h"
#include "study/margin_options.h"
#include "study/output_files.h"
#include "swz/angles.h"
#include "swz/convex_solids.h"
#include "swz/error.h"
#include "swz/heave_proofs.h"
#include "swz/path_check.h"
#include "swz/robot_loader.h"
#include "swz/slice_search.h"
#include "swz/srdf_loader.h"
#include "swz/units.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

struct PathArguments {
  bool yes = false;      ///< --yes: load large meshes
  bool no_srdf = false;  ///< --no-srdf: no SRDF, on purpose
  std::string robot = kDefaultRobot;
  std::string srdf;
  std::string from, to, poses_csv;
  std::string results = "results";
  std::string branch = "out";
  std::string collision = "fcl";
  std::string angle_step = "0.125deg";
  std::string z_step = "0.5mm";
  std::string solids;  ///< --solids: a boundary_summary.json; default RESULTS/boundary_summary.json if any
  std::string clearance = "0", joint_margin = "0";  ///< --clearance, --joint-margin
  std::string pose_margin = "0";                    ///< --pose-margin ANGLE,LENGTH
  std::string singularity_margin = "0";             ///< --singularity-margin
};

nlohmann::ordered_json PoseJson(const PlatformPose& x) {
  return {{"alpha_deg", RadToDeg(x.alpha_rad)}, {"beta_deg", RadToDeg(x.beta_rad)}, {"z_m", x.z_m}};
}

int RunPath(const PathArguments& args) {
  const RobotModel model = LoadCommandRobot(FindDataFile(args.robot), args.srdf, args.no_srdf, args.yes);
  std::vector<PlatformPose> poses;
  if (!args.poses_csv.empty()) {
    if (!args.from.empty() || !args.to.empty())
      throw InputError("--poses: give either --poses or --from/--to");
    poses = ReadPosesCsv(args.poses_csv);
  } else {
    if (args.from.empty() || args.to.empty())
      throw InputError("--from/--to: both are needed (or --poses FILE)");
    poses = {ParsePose(args.from, "--from"), ParsePose(args.to, "--to")};
  }
  const WorkingMode mode = ParseWorkingMode(args.branch, "--branch");
  const CollisionBackend collision = ParseCollisionBackend(args.collision, "--collision");
  const double angle_step = ParseAngle(args.angle_step, "--angle-step");
  const double z_step = ParseLength(args.z_step, "--z-step");
  const MarginValues margins = ParseMargins(args.clearance, args.joint_margin, true, model);
  const PoseMargin pose_margin = ParsePoseMargin(args.pose_margin);
  const double singularity_margin = ParseSingularityMargin(args.singularity_margin);
  if (!(angle_step > 0) || !(z_step > 0)) throw InputError("--angle-step/--z-step: must be positive");
  if (angle_step < kMinAngleStepRad) throw InputError("--angle-step: must be at least 0.001 deg");
  double samples = 0;
  for (size_t k = 0; k + 1 < poses.size(); ++k)
    samples += DenseSamples(poses[k], poses[k + 1], angle_step, z_step);
  if (!(samples <= kMaxDenseSamples)) {
    char message[200];
    std::snprintf(
        message, sizeof message,
        "--angle-step/--z-step: the dense check would test %.3g poses, above 10^7; give coarser steps",
        samples);
    throw InputError(message);
  }
  // The table is this robot's, in this branch, and the one its summary describes (run_folder.h); a
  // folder whose summary sent the table elsewhere says so.
  if (!std::filesystem::exists(args.results + "/slices.csv") &&
      std::filesystem::exists(args.results + "/summary.json")) {
    CheckRunFolder(args.results, model, WorkingModeName(mode));
  }
  const SwzTable table = ReadSliceTable(args.results);
  CheckRunFolder(args.results, model, WorkingModeName(mode));
  // The convex solids proven inside the SWZ (swz boundary): a segment with both ends in one lies in it.
  std::string solids_path = args.solids;
  if (solids_path.empty() && std::filesystem::exists(args.results + "/boundary_summary.json")) {
    solids_path = args.results + "/boundary_summary.json";
  }
  const std::vector<ConvexSolid> solids =
      solids_path.empty() ? std::vector<ConvexSolid>()
                          : ReadProvenSolids(solids_path, model, WorkingModeName(mode), margins.clearance_m,
                                             margins.joint_margin_rad, pose_margin, singularity_margin);

  PoseCheckOptions check;
  check.mode = mode;
  check.collision = collision;
  check.angle_step_rad = angle_step;
  check.clearance_margin_m = margins.clearance_m;
  check.joint_margin_rad = margins.joint_margin_rad;
  check.singularity_margin = singularity_margin;
  const PlatformSpeedTable speeds(model);
  // With --pose-margin: every pose within the margin of the segments' (heave_proofs.h).
  const std::vector<SegmentProof> proofs = ProvePath(model, check, poses, ConstraintLevel::kS3,
                                                     pose_margin.angle_rad, pose_margin.length_m, &speeds);
  nlohmann::ordered_json segments = nlohmann::ordered_json::array();
  bool all_inside = true, all_safe = true, all_proven = true, all_admitted = true, any_unsafe = false;
  for (size_t k = 0; k + 1 < poses.size(); ++k) {
    const TableVerdict in_table = SegmentInsideTable(table, poses[k], poses[k + 1]);
    const SegmentProof& proof = proofs[k];
    const DenseVerdict dense = CheckSegmentDensely(model, check, poses[k], poses[k + 1], angle_step, z_step);
    // proof_*: the proof's answer (a pose it found failing, or where it stopped); first_failure: the dense
    // check's first failing pose from `from` (an independent check, pose by pose, of the same segment).
    nlohmann::ordered_json s = {{"proof", SegmentOutcomeName(proof.outcome)},
                                {"verified_safe", dense.safe},
                                {"inside_swz_table", in_table.inside},
                                {"from", PoseJson(poses[k])},
                                {"to", PoseJson(poses[k + 1])},
                                {"proof_verdicts", proof.verdicts},
                                {"poses_checked", dense.samples}};
    if (proof.outcome != SegmentProof::Outcome::kProvenSafe) {
      s[proof.outcome == SegmentProof::Outcome::kUnsafe ? "proof_failure" : "proof_stuck_at"] =
          PoseJson(proof.pose);
      s["proof_limit"] = LimitKindName(proof.limit);
      if (!proof.element.empty()) s["proof_element"] = proof.element;
    }
    if (!in_table.inside) s["first_outside_table"] = PoseJson(in_table.first_outside);
    if (!solids_path.empty()) {
      nlohmann::ordered_json admitted = nlohmann::ordered_json::array();
      for (const ConvexSolid& solid : solids) {
        if (solid.Contains(poses[k]) && solid.Contains(poses[k + 1]))
          admitted.push_back(SolidKindName(solid.kind));
      }
      all_admitted = all_admitted && !admitted.empty();
      s["admitted_by"] = admitted;
    }
    if (!dense.safe) {
      s["first_failure"] = PoseJson(dense.first_failure);
      s["failure"] = LimitKindName(dense.limit);
      if (!dense.element.empty()) s["failure_element"] = dense.element;
    }
    segments.push_back(s);
    all_inside = all_inside && in_table.inside;
    all_safe = all_safe && dense.safe;
    all_proven = all_proven && proof.outcome == SegmentProof::Outcome::kProvenSafe;
    any_unsafe = any_unsafe || proof.outcome == SegmentProof::Outcome::kUnsafe || !dense.safe;
  }
  // The verdict first: the proof's (every pose of every segment, every heave), which the exit code says.
  const char* verdict = all_proven ? "proven_safe" : (any_unsafe ? "unsafe" : "unproven");
  nlohmann::ordered_json report = {{"verdict", verdict},
                                   {"proven_safe", all_proven},
                                   {"verified_safe", all_safe},
                                   {"inside_swz_table", all_inside}};
  if (!solids_path.empty()) report["admitted_by_a_solid"] = all_admitted;
  report["robot"] = model.source_path;
  report["srdf"] =
      model.srdf_path.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(model.srdf_path);
  report["results"] = args.results + "/slices.csv";
  if (!solids_path.empty()) report["solids"] = solids_path;
  report["branch"] = WorkingModeName(mode);
  // What the proof and the dense check held every pose to, beyond the bare constraints.
  // (The dense check holds the segment's own poses, not the pose margin's boxes about them.)
  const SingularityReference reference =
      singularity_margin > 0 ? SingularityMarginReference(model, mode) : SingularityReference{};
  report["margins"] =
      MarginsJson(margins.clearance_m, margins.joint_margin_rad, singularity_margin, &reference, pose_margin);
  // ... and what the table was proven with (inside_swz_table is about that zone; null: no margins recorded,
  // a run before them or with --skip-s3).
  {
    std::ifstream in(args.results + "/summary.json");
    const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
    report["table_margins"] =
        summary.is_object() && summary.contains("margins") && summary["margins"].is_object()
            ? nlohmann::ordered_json(summary["margins"])
            : nlohmann::ordered_json(nullptr);
  }
  report["segments"] = segments;
  WriteStandardOutput(report.dump(2) + "\n");
  return all_proven ? 0 : (any_unsafe ? kExitUnsafe : kExitUnproven);
}

}  // namespace

std::function<int()> AddPathCommand(CLI::App& app) {
  auto args = std::make_shared<PathArguments>();
  CLI::App* cmd = app.add_subcommand(
      "path",
      "Is a straight path safe? Proves S1, S2, S3 on every pose of it (every heave included), and checks it "
      "against a run's SWZ table and densely (JSON). Exit code 0 when every segment is proven safe, 4 when "
      "a failing pose was found on one (unsafe), 5 when none was but a proof did not close (unproven), 2 "
      "on bad input.");
  cmd->add_option("robot", args->robot, "Robot URDF file")->capture_default_str();
  cmd->add_flag("--yes", args->yes, "Load meshes estimated above 2 million triangles (about 2 GB)");
  cmd->add_option("--from", args->from, "Start pose alpha,beta,z (deg, deg, m unless suffixed)");
  cmd->add_option("--to", args->to, "End pose alpha,beta,z");
  cmd->add_option("--poses", args->poses_csv, "CSV with header alpha_deg,beta_deg,z_m: a chain of segments");
  cmd->add_option("--results", args->results, "Folder of the run whose slices.csv is the SWZ")
      ->capture_default_str();
  cmd->add_option("--solids", args->solids,
                  "Proven convex solids (swz boundary's boundary_summary.json): which admit each segment "
                  "[default: RESULTS/boundary_summary.json when it exists]");
  cmd->add_option("--branch", args->branch, "Working mode")->capture_default_str();
  AddMarginOptions(cmd, &args->clearance, &args->joint_margin);
  AddPoseMarginOption(cmd, &args->pose_margin);
  AddSingularityMarginOption(cmd, &args->singularity_margin);
  AddSrdfOptions(cmd, &args->srdf, &args->no_srdf);
  cmd->add_option("--collision", args->collision, "Interference test: fcl, triangle or both")
      ->capture_default_str();
  cmd->add_option("--angle-step", args->angle_step, "Dense check: poses at most a quarter of this apart")
      ->capture_default_str();
  cmd->add_option("--z-step", args->z_step, "Dense check: heave spacing, a quarter of this")
      ->capture_default_str();
  return [args]() { return RunPath(*args); };
}

}  // namespace swz::cli
