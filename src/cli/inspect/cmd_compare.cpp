// SPDX-License-Identifier: BSD-3-Clause
// swz compare: FCL against the paper's triangle test on random poses in the workspace.
#include <cstdio>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/io/data_folders.h"
#include "cli/io/robot_input.h"
#include "study/output_files.h"
#include "study/output_target.h"
#include "swz/angles.h"
#include "swz/collision_pairs.h"
#include "swz/error.h"
#include "swz/interference.h"
#include "swz/link_poses.h"
#include "swz/pose_sampling.h"
#include "swz/robot_loader.h"
#include "swz/srdf_loader.h"
#include "swz/units.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

struct CompareArguments {
  bool yes = false;      ///< --yes: load large meshes
  bool no_srdf = false;  ///< --no-srdf: no SRDF, on purpose
  std::string robot = kDefaultRobot;
  std::string srdf;
  int samples = 10000;
  unsigned seed = 1;
  std::string max_tilt = "45deg";
  std::string branch = "out";
  std::string csv;
};

int RunCompare(const CompareArguments& args) {
  const RobotModel model = LoadCommandRobot(FindDataFile(args.robot), args.srdf, args.no_srdf, args.yes);
  if (args.samples <= 0 || args.samples > 10000000) throw InputError("--samples: must be in 1..10^7");
  const WorkingMode mode = ParseWorkingMode(args.branch, "--branch");
  const double max_tilt = ParseAngle(args.max_tilt, "--max-tilt");
  if (!(max_tilt >= 0 && max_tilt <= DegToRad(180))) throw InputError("--max-tilt: must be in [0, 180] deg");
  if (!args.csv.empty()) {
    CheckOutputTarget("--csv", args.csv);
    RefuseSameFile("--csv", args.csv, RobotFiles(model));
  }
  InterferenceChecker checker(model, CollisionBackend::kBoth);
  long long checks = 0, agreements = 0, both_collide = 0, fcl_only = 0, triangle_only = 0, contained = 0;
  std::string rows = DisagreementCsvHeader();
  // The poses one at a time (10^7 kept would be 7 GB).
  const int poses =
      ForEachReachablePose(model, mode, args.samples, args.seed, max_tilt, [&](const PoseSolution& pose) {
        checker.SetBodyPoses(BodyPoses(model, pose));
        for (int k = 0; k < static_cast<int>(checker.pairs().size()); ++k) {
          const PairVerdict v = checker.Check(k);
          if (!(v.fcl_checked && v.triangle_checked)) continue;
          ++checks;
          contained += v.contained;
          if (!v.disagree()) {
            ++agreements;
            both_collide += v.fcl_interferes;
            continue;
          }
          (v.fcl_interferes ? fcl_only : triangle_only) += 1;
          rows += DisagreementCsvRow({pose.pose, ShapePairName(model, checker.pairs()[k]),
                                      checker.FclSignedDistance(k), v.fcl_interferes, v.triangle_interferes,
                                      v.contained});
        }
      });
  if (!args.csv.empty()) WriteFileAtomically(args.csv, rows);
  const nlohmann::json report = {{"robot", model.source_path},
                                 {"srdf", model.srdf_path},
                                 {"branch", WorkingModeName(mode)},
                                 {"poses", poses},
                                 {"max_tilt_deg", RadToDeg(max_tilt)},
                                 {"seed", args.seed},
                                 {"pair_checks", checks},
                                 {"agreements", agreements},
                                 {"both_interfere", both_collide},
                                 {"disagreements", fcl_only + triangle_only},
                                 {"fcl_only", fcl_only},
                                 {"triangle_only", triangle_only},
                                 {"contained", contained},
                                 {"disagreements_table", args.csv}};
  WriteStandardOutput(report.dump(2) + "\n");
  return 0;
}

}  // namespace

std::function<int()> AddCompareCommand(CLI::App& app) {
  auto args = std::make_shared<CompareArguments>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Check every listed pair by FCL and by the triangle test at random poses; report agreement (JSON).");
  cmd->add_option("robot", args->robot, "Robot URDF file")->capture_default_str();
  cmd->add_flag("--yes", args->yes, "Load meshes estimated above 2 million triangles (about 2 GB)");
  AddSrdfOptions(cmd, &args->srdf, &args->no_srdf);
  cmd->add_option("--samples", args->samples, "Random reachable poses")->capture_default_str();
  cmd->add_option("--seed", args->seed, "Random seed")->capture_default_str();
  cmd->add_option("--max-tilt", args->max_tilt, "Largest roll/pitch radius sampled (angle)")
      ->capture_default_str();
  cmd->add_option("--branch", args->branch, "Working mode")->capture_default_str();
  cmd->add_option("--csv", args->csv, "Write the disagreements to this CSV file");
  return [args]() { return RunCompare(*args); };
}

}  // namespace swz::cli
