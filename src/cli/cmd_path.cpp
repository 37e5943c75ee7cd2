// swz path: is a straight path (or a chain of them) safe? By a run's SWZ table, and verified densely.
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/path_check.h"
#include "swz/srdf_loader.h"
#include "swz/units.h"

namespace swz::cli {
namespace {

struct PathArguments {
  std::string robot = kDefaultRobot;
  std::string srdf;
  std::string from, to, poses_csv;
  std::string results = "results";
  std::string branch = "out";
  std::string collision = "fcl";
  std::string angle_step = "0.125deg";
  std::string z_step = "0.5mm";
};

std::vector<std::string> SplitCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    while (!part.empty() && part.front() == ' ') part.erase(part.begin());
    while (!part.empty() && (part.back() == ' ' || part.back() == '\r')) part.pop_back();
    parts.push_back(part);
  }
  return parts;
}

/// "alpha,beta,z" (angles in deg unless suffixed, z in m unless suffixed).
PlatformPose ParsePose(const std::string& text, const std::string& where) {
  const auto parts = SplitCommas(text);
  if (parts.size() != 3) throw InputError(where + ": '" + text + "' is not alpha,beta,z");
  return {ParseAngle(parts[0], where), ParseAngle(parts[1], where), ParseLength(parts[2], where)};
}

/// The run's table: z_m and r_s3_deg (r_s2_deg for a run without S3).
SwzTable ReadTable(const std::string& folder) {
  const std::string path = folder + "/slices.csv";
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read file (run swz run --out " + folder + " first)");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty file");
  const auto header = SplitCommas(line);
  int z_col = -1, r_col = -1;
  for (int c = 0; c < static_cast<int>(header.size()); ++c) {
    if (header[c] == "z_m") z_col = c;
    if (header[c] == "r_s3_deg" || (header[c] == "r_s2_deg" && r_col < 0)) r_col = c;
  }
  if (z_col < 0 || r_col < 0) throw InputError(path + ": no z_m or r_s3_deg / r_s2_deg column");
  SwzTable table;
  for (int row = 2; std::getline(in, line); ++row) {
    const auto cells = SplitCommas(line);
    if (static_cast<int>(cells.size()) <= std::max(z_col, r_col)) {
      throw InputError(path + ":" + std::to_string(row) + ": too few columns");
    }
    try {
      table.z_m.push_back(std::stod(cells[z_col]));
      table.radius_rad.push_back(DegToRad(std::stod(cells[r_col])));
    } catch (const std::exception&) {
      throw InputError(path + ":" + std::to_string(row) + ": not a number");
    }
    if (!std::isfinite(table.z_m.back()) || !std::isfinite(table.radius_rad.back()) ||
        (table.z_m.size() > 1 && !(table.z_m.back() > table.z_m[table.z_m.size() - 2]))) {
      throw InputError(path + ":" + std::to_string(row) + ": z_m must increase and values be finite");
    }
  }
  return table;
}

std::vector<PlatformPose> ReadPoses(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read file");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty file");
  const auto header = SplitCommas(line);
  if (header != std::vector<std::string>{"alpha_deg", "beta_deg", "z_m"}) {
    throw InputError(path + ":1: the header must be alpha_deg,beta_deg,z_m");
  }
  std::vector<PlatformPose> poses;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    const auto cells = SplitCommas(line);
    if (cells.size() != 3) throw InputError(path + ":" + std::to_string(row) + ": expected 3 values");
    poses.push_back(ParsePose(line, path + ":" + std::to_string(row)));
  }
  if (poses.size() < 2) throw InputError(path + ": a path needs at least 2 poses");
  return poses;
}

nlohmann::json PoseJson(const PlatformPose& x) {
  return {{"alpha_deg", RadToDeg(x.alpha_rad)}, {"beta_deg", RadToDeg(x.beta_rad)}, {"z_m", x.z_m}};
}

int RunPath(const PathArguments& args) {
  const RobotModel model = LoadRobot(args.robot, args.srdf);
  std::vector<PlatformPose> poses;
  if (!args.poses_csv.empty()) {
    if (!args.from.empty() || !args.to.empty()) throw InputError("--poses: give either --poses or --from/--to");
    poses = ReadPoses(args.poses_csv);
  } else {
    if (args.from.empty() || args.to.empty()) throw InputError("--from/--to: both are needed (or --poses FILE)");
    poses = {ParsePose(args.from, "--from"), ParsePose(args.to, "--to")};
  }
  const WorkingMode mode = ParseWorkingMode(args.branch, "--branch");
  const CollisionBackend collision = ParseCollisionBackend(args.collision, "--collision");
  const double angle_step = ParseAngle(args.angle_step, "--angle-step");
  const double z_step = ParseLength(args.z_step, "--z-step");
  if (!(angle_step > 0) || !(z_step > 0)) throw InputError("--angle-step/--z-step: must be positive");
  const SwzTable table = ReadTable(args.results);

  nlohmann::json segments = nlohmann::json::array();
  bool all_inside = true, all_safe = true;
  for (size_t k = 0; k + 1 < poses.size(); ++k) {
    const TableVerdict in_table = SegmentInsideTable(table, poses[k], poses[k + 1]);
    const DenseVerdict dense =
        CheckSegmentDensely(model, mode, collision, poses[k], poses[k + 1], angle_step, z_step);
    nlohmann::json s = {{"from", PoseJson(poses[k])},
                        {"to", PoseJson(poses[k + 1])},
                        {"inside_swz_table", in_table.inside},
                        {"verified_safe", dense.safe},
                        {"poses_checked", dense.samples}};
    if (!in_table.inside) s["first_outside_table"] = PoseJson(in_table.first_outside);
    if (!dense.safe) {
      s["first_failure"] = PoseJson(dense.first_failure);
      s["failure"] = LimitKindName(dense.limit);
      if (!dense.element.empty()) s["failure_element"] = dense.element;
    }
    segments.push_back(s);
    all_inside = all_inside && in_table.inside;
    all_safe = all_safe && dense.safe;
  }
  const nlohmann::json report = {{"robot", model.source_path},
                                 {"results", args.results + "/slices.csv"},
                                 {"branch", WorkingModeName(mode)},
                                 {"inside_swz_table", all_inside},
                                 {"verified_safe", all_safe},
                                 {"segments", segments}};
  std::cout << report.dump(2) << "\n";
  return 0;
}

}  // namespace

std::function<int()> AddPathCommand(CLI::App& app) {
  auto args = std::make_shared<PathArguments>();
  CLI::App* cmd = app.add_subcommand(
      "path", "Is a straight path safe? Checks it against a run's SWZ table and verifies S1, S2, S3 densely (JSON).");
  cmd->add_option("robot", args->robot, "Robot URDF file")->capture_default_str();
  cmd->add_option("--from", args->from, "Start pose alpha,beta,z (deg, deg, m unless suffixed)");
  cmd->add_option("--to", args->to, "End pose alpha,beta,z");
  cmd->add_option("--poses", args->poses_csv, "CSV with header alpha_deg,beta_deg,z_m: a chain of segments");
  cmd->add_option("--results", args->results, "Folder of the run whose slices.csv is the SWZ")->capture_default_str();
  cmd->add_option("--branch", args->branch, "Working mode")->capture_default_str();
  cmd->add_option("--srdf", args->srdf, "Collision list and ball cones [default: the URDF's path with .srdf]");
  cmd->add_option("--collision", args->collision, "Interference test: fcl, triangle or both")->capture_default_str();
  cmd->add_option("--angle-step", args->angle_step, "Dense check: poses at most a quarter of this apart")
      ->capture_default_str();
  cmd->add_option("--z-step", args->z_step, "Dense check: heave spacing, a quarter of this")->capture_default_str();
  return [args]() { return RunPath(*args); };
}

}  // namespace swz::cli
