// SPDX-License-Identifier: BSD-3-Clause
// swz collision-list: the pairs that will be checked, and (with --samples) which link pairs are in
// contact at every sampled pose, like MoveIt's setup assistant, to help write the SRDF.
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/io/data_folders.h"
#include "cli/io/robot_input.h"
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
namespace {

struct CollisionListArguments {
  bool yes = false;      ///< --yes: load large meshes
  bool no_srdf = false;  ///< --no-srdf: no SRDF, on purpose
  std::string robot = kDefaultRobot;
  std::string srdf;
  int samples = 0;
  unsigned seed = 1;
  std::string max_tilt = "30deg";
  std::string branch = "out";
};

int RunCollisionList(const CollisionListArguments& args) {
  const RobotModel model = LoadCommandRobot(FindDataFile(args.robot), args.srdf, args.no_srdf, args.yes);
  // Every option is checked before anything is printed.
  if (args.samples < 0 || args.samples > 1000000) throw InputError("--samples: must be in 0..10^6 (0: none)");
  const WorkingMode mode = ParseWorkingMode(args.branch, "--branch");
  const double max_tilt_rad = ParseAngle(args.max_tilt, "--max-tilt");
  if (!(max_tilt_rad >= 0 && max_tilt_rad <= DegToRad(180)))
    throw InputError("--max-tilt: must be in [0, 180] deg");
  // Sampling checks every pair, disabled or not: within the limit too.
  RobotModel full = model;
  full.disabled_collisions.clear();
  if (args.samples > 0) CheckShapePairCount(full);
  const auto link_pairs = CollisionLinkPairs(model);
  std::cout << "# " << model.name << ": " << link_pairs.size() << " link pairs ("
            << CollisionShapePairs(model).size()
            << " shape pairs) checked; SRDF: " << (model.srdf_path.empty() ? "none" : model.srdf_path)
            << "\n";
  for (const auto& [a, b] : link_pairs) std::cout << a << " " << b << "\n";
  if (args.samples <= 0) return 0;

  // Sampling over the full list (no pair disabled), counting poses in contact per link pair.
  InterferenceChecker checker(full, CollisionBackend::kFcl);
  std::map<std::pair<std::string, std::string>, int> contacts;
  for (const auto& pair : CollisionLinkPairs(full)) contacts[pair] = 0;
  // The poses one at a time: none is kept.
  const int poses =
      ForEachReachablePose(full, mode, args.samples, args.seed, max_tilt_rad, [&](const PoseSolution& pose) {
        checker.SetBodyPoses(BodyPoses(full, pose));
        std::map<std::pair<std::string, std::string>, bool> in_contact;
        for (int k = 0; k < static_cast<int>(checker.pairs().size()); ++k) {
          const ShapePair& p = checker.pairs()[k];
          const auto key = std::make_pair(full.bodies[p.body_a].shapes[p.shape_a].link_name,
                                          full.bodies[p.body_b].shapes[p.shape_b].link_name);
          if (!in_contact[key] && checker.Check(k).interferes) in_contact[key] = true;
        }
        for (const auto& [key, touching] : in_contact) contacts[key] += touching;
      });
  std::printf("\n# contact over %zu sampled poses (branch %s, tilt up to %s): link1 link2 poses_in_contact\n",
              static_cast<size_t>(poses), args.branch.c_str(), args.max_tilt.c_str());
  for (const auto& [key, count] : contacts) {
    const bool always = count == poses && poses > 0;
    std::printf("%s %s %d%s\n", key.first.c_str(), key.second.c_str(), count,
                always ? "  always: candidate for <disable_collisions reason=\"Adjacent\"/>" : "");
  }
  return 0;
}

}  // namespace

std::function<int()> AddCollisionListCommand(CLI::App& app) {
  auto args = std::make_shared<CollisionListArguments>();
  CLI::App* cmd =
      app.add_subcommand("collision-list",
                         "Print the link pairs checked for interference (URDF + SRDF); with --samples, "
                         "report which pairs touch at every sampled pose.");
  cmd->add_option("robot", args->robot, "Robot URDF file")->capture_default_str();
  cmd->add_flag("--yes", args->yes, "Load meshes estimated above 2 million triangles (about 2 GB)");
  AddSrdfOptions(cmd, &args->srdf, &args->no_srdf);
  cmd->add_option("--samples", args->samples, "Random reachable poses to sample (0: none)")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Random seed")->capture_default_str();
  cmd->add_option("--max-tilt", args->max_tilt, "Largest roll/pitch radius sampled (angle)")
      ->capture_default_str();
  cmd->add_option("--branch", args->branch, "Working mode of the sampled poses")->capture_default_str();
  return [args]() { return RunCollisionList(*args); };
}

}  // namespace swz::cli
