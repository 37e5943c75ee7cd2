// SPDX-License-Identifier: BSD-3-Clause
// swz design: one design as a robot of its own (URDF + SRDF + meshes, swz/urdf_writer.h), given by its
// parameters on a base robot or by its id in a sweep's folder, mapped exactly as the sweep maps it.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/io/data_folders.h"
#include "cli/io/robot_input.h"
#include "study/output_target.h"
#include "study/sweep_spec.h"
#include "swz/angles.h"
#include "swz/design_evaluation.h"
#include "swz/design_variation.h"
#include "swz/error.h"
#include "swz/robot_loader.h"
#include "swz/units.h"
#include "swz/urdf_writer.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

struct DesignArguments {
  std::string robot = kDefaultRobot;
  std::string srdf;
  std::string a, b, l, r, cone;  ///< Lengths / angle with unit suffixes; empty: the base's.
  std::string active_lower, active_upper, passive_lower, passive_upper;  ///< Joint limits (angles).
  double section_scale = 0;                                              ///< 0: the base's.
  std::string cone_axis = "reaim";
  std::string branch = "out";
  std::string sweep_dir;
  int id = -1;
  std::string out;
  bool yes = false;
  bool no_srdf = false;
};

/// The margins of a sweep's spec as swz run's flags (" --clearance 5mm ..."), "" when none: what its
/// designs' cylinders were proven with, to run the written design the same way.
std::string MarginFlags(const DesignRunOptions& design) {
  std::string flags;
  char text[96];
  if (design.run.slice.clearance_margin_m > 0) {
    std::snprintf(text, sizeof text, " --clearance %.9gmm", design.run.slice.clearance_margin_m * 1e3);
    flags += text;
  }
  if (design.run.slice.joint_margin_rad > 0) {
    std::snprintf(text, sizeof text, " --joint-margin %.9gdeg", RadToDeg(design.run.slice.joint_margin_rad));
    flags += text;
  }
  if (design.pose_margin.any()) {
    std::snprintf(text, sizeof text, " --pose-margin %.9gdeg,%.9gmm", RadToDeg(design.pose_margin.angle_rad),
                  design.pose_margin.length_m * 1e3);
    flags += text;
  }
  if (design.run.slice.singularity_margin > 0) {
    std::snprintf(text, sizeof text, " --singularity-margin %.9g", design.run.slice.singularity_margin);
    flags += text;
  }
  return flags;
}

int RunDesign(const DesignArguments& args, const CLI::App& cmd) {
  RobotModel base;
  DesignParameters params;
  WorkingMode mode = ParseWorkingMode(args.branch, "--branch");
  std::string margins;  // a sweep's margins, as swz run's flags (its cylinders were proven with them)
  if (!args.sweep_dir.empty()) {
    for (const char* option :
         {"--a", "--b", "--l", "--r", "--cone", "--section-scale", "--cone-axis", "--branch",
          "--active-lower", "--active-upper", "--passive-lower", "--passive-upper"}) {
      if (cmd.count(option) > 0)
        throw InputError(std::string(option) + ": not with --sweep (the sweep's spec says it)");
    }
    if (args.id < 0) throw InputError("--id: a design id of the sweep is needed with --sweep");
    const std::string summary_path = args.sweep_dir + "/summary.json";
    const nlohmann::json summary = ReadJsonFile(summary_path);
    if (!summary.contains("spec") || !summary["spec"].is_string())
      throw InputError(summary_path + ": no \"spec\"");
    // The spec as the sweep named it: absolute, or relative to where the sweep ran (the folder above its
    // output folder, or the working directory).
    std::filesystem::path spec_path = summary["spec"].get<std::string>();
    if (spec_path.is_relative() && !std::filesystem::exists(spec_path)) {
      const std::filesystem::path beside = std::filesystem::path(args.sweep_dir).parent_path() / spec_path;
      if (std::filesystem::exists(beside)) spec_path = beside;
    }
    const SweepSpec spec = LoadSweepSpec(spec_path.string());
    const std::vector<SweepDesign> designs = SweepDesigns(spec);
    if (args.id >= static_cast<int>(designs.size())) {
      throw InputError("--id " + std::to_string(args.id) + ": the sweep has designs 0.." +
                       std::to_string(designs.size() - 1));
    }
    if (cmd.count("--srdf") + cmd.count("--no-srdf") > 0)
      throw InputError(std::string(cmd.count("--srdf") ? "--srdf" : "--no-srdf") +
                       ": not with --sweep (the sweep's spec says it)");
    base = LoadCommandRobot(spec.robot_path, spec.srdf_path, spec.no_srdf, args.yes);
    params = ToDesignParameters(spec, designs[args.id]);
    mode = spec.design.run.slice.mode;
    margins = MarginFlags(spec.design);
  } else {
    base = LoadCommandRobot(FindDataFile(args.robot), args.srdf, args.no_srdf, args.yes);
    if (!args.a.empty()) params.platform_radius_m = ParseLength(args.a, "--a");
    if (!args.b.empty()) params.base_radius_m = ParseLength(args.b, "--b");
    if (!args.l.empty()) params.active_length_m = ParseLength(args.l, "--l");
    if (!args.r.empty()) params.passive_length_m = ParseLength(args.r, "--r");
    if (!args.cone.empty()) params.ball_max_tilt_rad = ParseAngle(args.cone, "--cone");
    if (!args.active_lower.empty()) params.active_lower_rad = ParseAngle(args.active_lower, "--active-lower");
    if (!args.active_upper.empty()) params.active_upper_rad = ParseAngle(args.active_upper, "--active-upper");
    if (!args.passive_lower.empty())
      params.passive_lower_rad = ParseAngle(args.passive_lower, "--passive-lower");
    if (!args.passive_upper.empty())
      params.passive_upper_rad = ParseAngle(args.passive_upper, "--passive-upper");
    if (cmd.count("--section-scale") > 0) params.link_section_scale = args.section_scale;
    if (args.cone_axis == "fixed") {
      params.cone_axis = ConeAxis::kFixed;
    } else if (args.cone_axis != "reaim") {
      throw InputError("--cone-axis: must be reaim or fixed, not '" + args.cone_axis + "'");
    }
  }
  // The URDF, its SRDF beside it: files of their own, never the base robot's.
  if (CheckOutputTarget("--out", args.out) == OutputKind::kWriteInto)
    throw InputError("--out: " + args.out + " is not a regular file (a design is written as files)");
  const std::string srdf = std::filesystem::path(FollowLinks(args.out)).replace_extension(".srdf").string();
  CheckOutputTarget("--out", srdf);
  RefuseSameFile("--out", args.out, RobotFiles(base));
  RefuseSameFile("--out", srdf, RobotFiles(base));
  const VariedDesign design = VaryDesign(base, params, mode);
  if (!design.model) throw InputError("the design cannot be built: " + design.error.reason);
  const std::vector<std::string> written = WriteRobotUrdf(*design.model, FollowLinks(args.out));
  // What was written, and only that: the URDF, its SRDF, and the meshes (in a folder of this design's).
  std::cout << "swz design: wrote " << written[0] << " and " << written[1];
  if (written.size() > 2) {
    std::cout << ", " << written.size() - 2 << " meshes in "
              << std::filesystem::path(written[2]).parent_path().string() << "/";
  }
  std::cout << "\n";
  if (!margins.empty()) std::cout << "  the sweep's margins, to give swz run:" << margins << "\n";
  return 0;
}

}  // namespace

std::function<int()> AddDesignCommand(CLI::App& app) {
  auto args = std::make_shared<DesignArguments>();
  CLI::App* cmd = app.add_subcommand(
      "design",
      "Write one design as a robot of its own (URDF + SRDF + meshes): the base robot with new a, b, l, r, "
      "cones "
      "or sections, or design --id of a sweep's folder, mapped as swz sweep maps it (docs/sweeps.md).");
  cmd->add_option("robot", args->robot, "Base robot URDF file")->capture_default_str();
  AddSrdfOptions(cmd, &args->srdf, &args->no_srdf);
  cmd->add_option("--a", args->a, "Platform radius a (m; unit suffixes)");
  cmd->add_option("--b", args->b, "Base radius b (m)");
  cmd->add_option("--l", args->l, "Active link length l (m)");
  cmd->add_option("--r", args->r, "Passive link length r (m)");
  cmd->add_option("--cone", args->cone, "Ball joint cone half-angle (deg; unit suffixes)");
  cmd->add_option("--section-scale", args->section_scale, "Links' section scale (1: unchanged)");
  cmd->add_option("--active-lower", args->active_lower, "Active joints' lower limit (deg; unit suffixes)");
  cmd->add_option("--active-upper", args->active_upper, "Active joints' upper limit (deg)");
  cmd->add_option("--passive-lower", args->passive_lower, "Passive joints' lower limit (deg)");
  cmd->add_option("--passive-upper", args->passive_upper, "Passive joints' upper limit (deg)");
  cmd->add_option("--cone-axis", args->cone_axis,
                  "reaim (socket frames re-aimed at the design's home) or fixed")
      ->capture_default_str();
  cmd->add_option("--branch", args->branch, "Working mode whose home pose re-aims the cones")
      ->capture_default_str();
  cmd->add_option("--sweep", args->sweep_dir, "A finished swz sweep's output folder (with --id)");
  cmd->add_option("--id", args->id, "The design's id in that sweep (designs.csv)");
  cmd->add_option("--out", args->out, "The URDF to write (the SRDF and meshes/ go beside it)")->required();
  cmd->add_flag("--yes", args->yes, "Load meshes above the size limit");
  return [args, cmd] { return RunDesign(*args, *cmd); };
}

}  // namespace swz::cli
