// SPDX-License-Identifier: BSD-3-Clause
#include "cli/run/run_arguments.h"

#include <filesystem>
#include <utility>
#include <vector>

#include "io/utf8_text.h"
#include "study/margin_options.h"
#include "swz/error.h"
#include "swz/interference.h"
#include "swz/slice_search.h"
#include "swz/thread_limits.h"
#include "swz/units.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

/// The stored text options: JSON key and member.
std::vector<std::pair<const char*, std::string RunArguments::*>> TextFields() {
  return {{"robot", &RunArguments::robot},
          {"z_min", &RunArguments::z_min},
          {"z_max", &RunArguments::z_max},
          {"z_step", &RunArguments::z_step},
          {"angle_step", &RunArguments::angle_step},
          {"max_radius", &RunArguments::max_radius},
          {"tolerance", &RunArguments::tolerance},
          {"branch", &RunArguments::branch},
          {"out", &RunArguments::out_dir},
          {"csv", &RunArguments::csv},
          {"srdf", &RunArguments::srdf},
          {"collision", &RunArguments::collision},
          {"method", &RunArguments::method},
          {"cylinder_height", &RunArguments::cylinder_height},
          {"cylinder_radius", &RunArguments::cylinder_radius}};
}

}  // namespace

void WithRunFlags(const std::function<void()>& check) {
  static const std::vector<std::pair<const char*, const char*>> flags = {
      {kQuantityZMin, "--z-min"},
      {kQuantityZMax, "--z-max"},
      {kQuantityZStep, "--z-step"},
      {kQuantityAngleStep, "--angle-step"},
      {kQuantityMaxRadius, "--max-radius"},
      {kQuantityTolerance, "--tolerance"},
      {kQuantityClearanceMargin, "--clearance"},
      {kQuantityJointMargin, "--joint-margin"},
      {kQuantitySingularityMargin, "--singularity-margin"},
      {kQuantityBlockHeave, "--block-heave"},
      {kQuantityCoverSectors, "--cover-sectors"}};
  try {
    check();
  } catch (const OptionValueError& e) {
    for (const auto& [quantity, flag] : flags) {
      if (e.quantity() == quantity) throw InputError(std::string(flag) + ": " + e.problem());
    }
    throw;
  }
}

RunPlan PlanRun(const RunArguments& args, const RobotModel& model) {
  // summary.json records the working directory (to resume from anywhere): JSON holds only UTF-8.
  CheckUtf8(std::filesystem::current_path().string(), "the working directory");
  RunPlan plan;
  RunOptions& options = plan.options;
  options.slice.include_s3 = !args.skip_s3;
  options.slice.joint_limits = !args.ignore_joint_limits;
  options.slice.s1_s2_to_s3 = args.s1_s2_to_s3;
  options.slice.cover_sectors = args.cover_sectors;
  options.slice.collision = ParseCollisionBackend(args.collision, "--collision");
  options.slice.method = ParseSearchMethod(args.method, "--method");
  // The collision geometry is refused here (an open mesh, ...), before anything is written.
  if (options.slice.include_s3) CheckCollisionGeometry(model);
  options.z_min_m = ParseLength(args.z_min, "--z-min");
  // The default l + r, kept within the reach (below it only for joints under the base plane).
  options.z_max_m = args.z_max.empty() ? std::min(model.active_length_m + model.passive_length_m,
                                                  ReachableHeaves(model).highest_m)
                                       : ParseLength(args.z_max, "--z-max");
  options.z_step_m = ParseLength(args.z_step, "--z-step");
  options.slice.angle_step_rad = ParseAngle(args.angle_step, "--angle-step");
  options.slice.max_radius_rad = ParseAngle(args.max_radius, "--max-radius");
  options.slice.tolerance_rad = ParseAngle(args.tolerance, "--tolerance");
  options.block_heave_m = ParseLength(args.block_heave, "--block-heave");
  options.slice.mode = ParseWorkingMode(args.branch, "--branch");
  options.slice.clearance_margin_m = ParseLength(args.clearance, "--clearance");
  options.slice.joint_margin_rad = ParseAngle(args.joint_margin, "--joint-margin");
  options.slice.singularity_margin = ParseDimensionless(args.singularity_margin, "--singularity-margin");
  if (args.skip_s3 && (options.slice.clearance_margin_m != 0 || options.slice.joint_margin_rad != 0))
    throw InputError("--skip-s3: not with --clearance or --joint-margin (they are S3's margins)");
  CheckThreadCount(args.threads, "--threads");
  options.threads = args.threads;
  WithRunFlags([&]() {
    ValidateSliceOptions(options.slice);
    ValidateBlockHeave(options.block_heave_m);
    CheckJointMarginFits(model, options.slice.joint_margin_rad);
    CheckHeaveRange(model, options.z_min_m, options.z_max_m);
    plan.grid = HeaveGrid(options.z_min_m, options.z_max_m, options.z_step_m);
  });
  if (args.out_dir.empty()) throw InputError("--out: folder name is empty");
  if (!args.cylinder_height.empty()) {
    plan.cylinder_height_m = ParseLength(args.cylinder_height, "--cylinder-height");
    if (!(*plan.cylinder_height_m > 0)) throw InputError("--cylinder-height: must be a positive length");
  }
  if (!args.cylinder_radius.empty()) {
    plan.cylinder_radius_rad = ParseAngle(args.cylinder_radius, "--cylinder-radius");
    if (!(*plan.cylinder_radius_rad > 0)) throw InputError("--cylinder-radius: must be a positive angle");
  }
  if (args.no_cylinders && (plan.cylinder_height_m || plan.cylinder_radius_rad))
    throw InputError("--no-cylinders: not with --cylinder-height or --cylinder-radius");
  plan.cylinders = !args.no_cylinders;
  plan.pose_margin = ParsePoseMargin(args.pose_margin);
  if (!(args.max_estimate_s >= 0))
    throw InputError("--max-estimate: must be a non-negative number of seconds");
  if (args.stop_after_slices < 0) throw InputError("--stop-after-slices: must be 0 (never) or positive");
  return plan;
}

nlohmann::json RunArgumentsJson(const RunArguments& args) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, member] : TextFields()) j[key] = args.*member;
  j["skip_s3"] = args.skip_s3;
  j["ignore_joint_limits"] = args.ignore_joint_limits;
  j["s1_s2_to_s3"] = args.s1_s2_to_s3;
  j["cover_sectors"] = args.cover_sectors;
  j["no_srdf"] = args.no_srdf;
  j["clearance"] = args.clearance;
  j["joint_margin"] = args.joint_margin;
  j["pose_margin"] = args.pose_margin;
  j["singularity_margin"] = args.singularity_margin;
  j["block_heave"] = args.block_heave;
  return j;
}

RunArguments RunArgumentsFromJson(const nlohmann::json& j, const RunArguments& base,
                                  const std::string& source) {
  RunArguments args = base;
  if (!j.is_object()) throw InputError(source + ": \"arguments\" is not an object");
  for (const auto& [key, member] : TextFields()) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_string())
      throw InputError(source + ": arguments." + key + " missing or not text");
    args.*member = it->get<std::string>();
  }
  for (const auto& [key, member] :
       {std::pair<const char*, bool RunArguments::*>{"skip_s3", &RunArguments::skip_s3},
        {"ignore_joint_limits", &RunArguments::ignore_joint_limits}}) {
    const auto flag = j.find(key);
    if (flag == j.end() || !flag->is_boolean())
      throw InputError(source + ": arguments." + key + " missing or not true/false");
    args.*member = flag->get<bool>();
  }
  // Absent from runs started before --s1-s2-to-s3 existed: r_s1 and r_s2 were then searched in full.
  if (const auto flag = j.find("s1_s2_to_s3"); flag != j.end()) {
    if (!flag->is_boolean()) throw InputError(source + ": arguments.s1_s2_to_s3 not true/false");
    args.s1_s2_to_s3 = flag->get<bool>();
  } else {
    args.s1_s2_to_s3 = false;
  }
  // Absent from runs started before --cover-sectors existed: the cover then started from 32 sectors.
  if (const auto sectors = j.find("cover_sectors"); sectors != j.end()) {
    if (!sectors->is_number_integer())
      throw InputError(source + ": arguments.cover_sectors not a whole number");
    args.cover_sectors = sectors->get<int>();
  } else {
    args.cover_sectors = kDefaultCoverSectors;
  }
  // Absent from runs started before --no-srdf existed (an SRDF was then optional; a run without one has
  // an empty srdf_file, which CheckSameRobot compares).
  const auto no_srdf = j.find("no_srdf");
  if (no_srdf != j.end() && !no_srdf->is_boolean())
    throw InputError(source + ": arguments.no_srdf not true/false");
  args.no_srdf = no_srdf != j.end() && no_srdf->get<bool>();
  // Absent from runs started before the margins existed: none.
  for (const auto& [key, member] :
       {std::pair<const char*, std::string RunArguments::*>{"clearance", &RunArguments::clearance},
        {"joint_margin", &RunArguments::joint_margin},
        {"pose_margin", &RunArguments::pose_margin},
        {"singularity_margin", &RunArguments::singularity_margin}}) {
    const auto it = j.find(key);
    if (it != j.end() && !it->is_string()) throw InputError(source + ": arguments." + key + " not text");
    args.*member = it != j.end() ? it->get<std::string>() : "0";
  }
  // Absent from runs started before --block-heave existed: the blocks were then 8 mm.
  const auto block_heave = j.find("block_heave");
  if (block_heave != j.end() && !block_heave->is_string())
    throw InputError(source + ": arguments.block_heave not text");
  args.block_heave = block_heave != j.end() ? block_heave->get<std::string>() : "8mm";
  return args;
}

}  // namespace swz::cli
