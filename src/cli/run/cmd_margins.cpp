// SPDX-License-Identifier: BSD-3-Clause
// swz margins: the price of safety (issue 32). Each engineering margin varied alone over a range, the
// others at 0, and for each value the largest-volume certified cylinder under r_s3 and the widest one of a
// height, as swz run gives them (margins.csv, margins_summary.json; tools/plot_margins.py draws them).
// A margin kind is one row of kMarginKinds.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/io/command_line.h"
#include "cli/io/data_folders.h"
#include "cli/io/robot_input.h"
#include "cli/io/run_folder.h"
#include "cli/run/run_arguments.h"
#include "study/output_files.h"
#include "study/output_target.h"
#include "swz/angles.h"
#include "swz/certified_shapes.h"
#include "swz/cylinders.h"
#include "swz/error.h"
#include "swz/motion_bounds.h"
#include "swz/pose_margin_zone.h"
#include "swz/swz_run.h"
#include "swz/units.h"
#include "swz/version.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

/// What one row of the price-of-safety table sets: the search's margins and the pose margin.
struct MarginSettings {
  SliceSearchOptions slice;
  PoseMargin pose;
};

/// How a margin's text is read.
enum class MarginUnit { kLength, kAngle, kNumber };

/// One kind of margin: its name (the CSV's `varied` and the JSON key), the flag of its range and the
/// range by default, how its values are read and printed (`column`, in `scale` per SI unit), and where a
/// value goes. `after_run`: the margin erodes a run's zone (the pose margin) instead of entering its search.
struct MarginKind {
  const char* name;
  const char* flag;
  const char* default_range;
  MarginUnit unit;
  const char* column;
  double scale;
  bool after_run;
  void (*apply)(double value, MarginSettings* settings);
};

const MarginKind kMarginKinds[] = {
    {"clearance", "--clearance", "0:20mm:5", MarginUnit::kLength, "clearance_m", 1, false,
     [](double v, MarginSettings* s) { s->slice.clearance_margin_m = v; }},
    {"joint_margin", "--joint-margin", "0:5deg:5", MarginUnit::kAngle, "joint_margin_deg", 180 / kPi, false,
     [](double v, MarginSettings* s) { s->slice.joint_margin_rad = v; }},
    {"pose_margin", "--pose-margin-angle", "0:2deg:5", MarginUnit::kAngle, "pose_margin_deg", 180 / kPi, true,
     [](double v, MarginSettings* s) { s->pose.angle_rad = v; }},
    {"singularity_margin", "--singularity-margin", "0:0.3:5", MarginUnit::kNumber, "singularity_margin", 1,
     false, [](double v, MarginSettings* s) { s->slice.singularity_margin = v; }},
};

struct MarginsArguments {
  std::string robot = kDefaultRobot;
  std::string srdf;
  bool no_srdf = false;
  bool yes = false;
  std::string z_min = "0", z_max, z_step = "0.5mm", angle_step = "0.125deg", tolerance = "0.01deg",
              max_radius = "180deg", branch = "out";
  std::string cylinder_height = "0.5m";
  std::string pose_margin_length = "0";  ///< The pose margin's heave part, held while its angle varies.
  std::vector<std::string> ranges = std::vector<std::string>(std::size(kMarginKinds));
  std::string out_dir = "margins";
  int threads = 0;
  bool quiet = false;
};

/// Reads a value of `kind` (a bare number in a range takes the unit of the range's end).
double ParseMarginValue(const MarginKind& kind, const std::string& text, const std::string& where) {
  if (kind.unit == MarginUnit::kLength) return ParseLength(text, where);
  if (kind.unit == MarginUnit::kAngle) return ParseAngle(text, where);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw InputError(where + ": '" + text + "' is not a finite number");
  return v;
}

/// "FROM:TO:COUNT": COUNT values evenly from FROM to TO (SI units). A bare FROM takes TO's unit suffix.
/// @throws InputError naming the kind's flag.
std::vector<double> ParseMarginRange(const MarginKind& kind, const std::string& text) {
  const std::string flag = kind.flag;
  const std::string usage =
      flag + ": expected FROM:TO:COUNT (e.g. " + kind.default_range + "), got '" + text + "'";
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ':');) parts.push_back(part);
  if (parts.size() != 3 || text.back() == ':') throw InputError(usage);
  std::string from = parts[0];
  const std::string& to = parts[1];
  size_t suffix = to.size();
  while (suffix > 0 && std::isalpha(static_cast<unsigned char>(to[suffix - 1]))) --suffix;
  if (!from.empty() && std::isdigit(static_cast<unsigned char>(from.back()))) from += to.substr(suffix);
  const double a = ParseMarginValue(kind, from, flag), b = ParseMarginValue(kind, to, flag);
  char* end = nullptr;
  const long count = std::strtol(parts[2].c_str(), &end, 10);
  if (parts[2].empty() || end != parts[2].c_str() + parts[2].size() || count < 1 || count > 50)
    throw InputError(flag + ": COUNT must be a whole number in 1..50, got '" + parts[2] + "'");
  if (!(a >= 0)) throw InputError(flag + ": FROM must not be negative");
  if (!(b >= a)) throw InputError(flag + ": TO must not be below FROM");
  if (count == 1 && b != a) throw InputError(flag + ": one value needs FROM = TO");
  std::vector<double> values;
  for (long k = 0; k < count; ++k)
    values.push_back(count == 1 ? a : a + (b - a) * static_cast<double>(k) / static_cast<double>(count - 1));
  return values;
}

/// Every value of a range is checked as the commands check the margin (one line naming the flag).
void CheckMarginSettings(const MarginKind& kind, const MarginSettings& s, const RobotModel& model) {
  try {
    ValidateSliceOptions(s.slice);
    CheckJointMarginFits(model, s.slice.joint_margin_rad);
    ValidatePoseMargin(s.pose);
  } catch (const OptionValueError& e) {
    throw InputError(std::string(kind.flag) + ": " + e.problem());
  }
}

/// One row: the margins and the two cylinders.
struct MarginRow {
  const MarginKind* kind = nullptr;
  double value = 0;  ///< SI
  MarginSettings settings;
  std::optional<SwzCylinder> largest_volume, for_height;
  long long pose_evaluations = 0;
  double wall_s = 0;
};

/// The two cylinders of a run under `r` (S3 radii, rad), as swz run fits and proves them; with a pose
/// margin `r` are the eroded radii, proven already (pose_margin_zone.h).
void FitRowCylinders(const RobotModel& model, const SliceSearchOptions& slice,
                     const PlatformSpeedTable& speeds, const std::vector<double>& z,
                     const std::vector<double>& r, bool proven, double height_m, int threads,
                     MarginRow* row) {
  auto certify = [&](const std::optional<SwzCylinder>& found) -> std::optional<SwzCylinder> {
    if (!found || proven) return found;
    const CertifiedCylinder c =
        CertifyCylinder(model, slice, &speeds, ConstraintLevel::kS3, z, *found, threads);
    row->pose_evaluations += c.pose_evaluations;
    return c.cylinder;
  };
  row->largest_volume = certify(LargestVolumeCylinder(z, r));
  row->for_height = certify(LargestRadiusForHeight(z, r, height_m));
}

const std::vector<const char*>& CylinderColumns() {
  static const std::vector<const char*> columns = {"radius_deg", "height_m", "z_min_m", "z_max_m",
                                                   "volume_deg2_m"};
  return columns;
}

void AppendCylinder(std::ostringstream& out, const std::optional<SwzCylinder>& c) {
  char cells[200];
  if (!c) {
    std::snprintf(cells, sizeof cells, ",0,0,,,0");
  } else {
    // A proven radius is rounded down, so that the digits printed are proven too.
    std::snprintf(cells, sizeof cells, ",%.6f,%.6f,%.6f,%.6f,%.6f",
                  std::floor(RadToDeg(c->radius_rad) * 1e6) / 1e6, c->height_m(), c->z_min_m, c->z_max_m,
                  Rad2ToDeg2(c->volume_rad2_m()));
  }
  out << cells;
}

std::string MarginsCsv(const std::vector<MarginRow>& rows) {
  std::ostringstream out;
  out << "varied";
  for (const MarginKind& kind : kMarginKinds) out << "," << kind.column;
  out << ",pose_margin_m";
  for (const char* which : {"largest_volume", "for_height"}) {
    for (const char* column : CylinderColumns()) out << "," << which << "_" << column;
  }
  out << ",pose_evaluations,wall_s\n";
  for (const MarginRow& row : rows) {
    out << row.kind->name;
    for (const MarginKind& kind : kMarginKinds) {
      char cell[40];
      std::snprintf(cell, sizeof cell, ",%.9g", &kind == row.kind ? row.value * kind.scale : 0.0);
      out << cell;
    }
    char cell[40];
    std::snprintf(cell, sizeof cell, ",%.9g", row.settings.pose.length_m);
    out << cell;
    AppendCylinder(out, row.largest_volume);
    AppendCylinder(out, row.for_height);
    std::snprintf(cell, sizeof cell, ",%lld,%.3f\n", row.pose_evaluations, row.wall_s);
    out << cell;
  }
  return out.str();
}

nlohmann::json CylinderJson(const std::optional<SwzCylinder>& c) {
  if (!c) return nullptr;
  return {{"radius_deg", RoundedDown(RadToDeg(c->radius_rad))},
          {"height_m", c->height_m()},
          {"z_min_m", c->z_min_m},
          {"z_max_m", c->z_max_m},
          {"volume_deg2_m", Rad2ToDeg2(c->volume_rad2_m())}};
}

int RunMargins(const MarginsArguments& args, const std::vector<bool>& range_given) {
  const RobotModel model = LoadCommandRobot(FindDataFile(args.robot), args.srdf, args.no_srdf, args.yes);
  // The resolution as swz run reads it (its flags and checks), every margin at 0.
  RunArguments run_args;
  run_args.robot = args.robot;
  run_args.z_min = args.z_min;
  run_args.z_max = args.z_max;
  run_args.z_step = args.z_step;
  run_args.angle_step = args.angle_step;
  run_args.tolerance = args.tolerance;
  run_args.max_radius = args.max_radius;
  run_args.branch = args.branch;
  run_args.threads = args.threads;
  run_args.out_dir = args.out_dir;
  run_args.cylinder_height = args.cylinder_height;
  const RunPlan plan = PlanRun(run_args, model);
  const double height_m = *plan.cylinder_height_m;
  const double pose_length_m = ParseLength(args.pose_margin_length, "--pose-margin-length");
  // Every row's settings, checked before anything is computed.
  std::vector<MarginRow> rows;
  for (size_t k = 0; k < std::size(kMarginKinds); ++k) {
    const MarginKind& kind = kMarginKinds[k];
    const std::string& text = range_given[k] ? args.ranges[k] : std::string(kind.default_range);
    for (double value : ParseMarginRange(kind, text)) {
      MarginRow row;
      row.kind = &kind;
      row.value = value;
      row.settings.slice = plan.options.slice;
      if (kind.after_run) row.settings.pose.length_m = pose_length_m;
      kind.apply(value, &row.settings);
      CheckMarginSettings(kind, row.settings, model);
      rows.push_back(row);
    }
  }
  if (args.out_dir.empty()) throw InputError("--out: folder name is empty");
  const std::filesystem::path out(args.out_dir);
  const std::string csv_path = (out / "margins.csv").string(),
                    json_path = (out / "margins_summary.json").string();
  for (const std::string& path : {csv_path, json_path}) {
    CheckOutputTarget("--out", path);
    RefuseSameFile("--out", path, RobotFiles(model));
  }

  const auto start = std::chrono::steady_clock::now();
  const PlatformSpeedTable speeds(model);
  RunOptions base = plan.options;
  base.speeds = &speeds;
  const int threads = base.threads;
  // The run with no margin, shared by every row whose margin is 0 or erodes a run (after_run), and its
  // S3 interval proofs (one set for every pose margin). Every row's radii are capped by it, slice by
  // slice, and by the previous row's of the same kind (a smaller value of it): each run's radius is
  // certified only to within its tolerance, so a margin that does not bind may come out up to that much
  // above the run without; the smaller of two proven radii is proven, and the table never grows with a
  // margin (docs/margins.md, "A margin never enlarges the zone").
  std::optional<RunResult> bare;
  std::vector<double> previous;  // the radii of the previous row, when it was of the same kind
  const MarginKind* previous_kind = nullptr;
  std::vector<double> z, intervals;
  std::optional<MarginRow> bare_row;
  auto radii_of = [](const RunResult& run) {
    std::vector<double> r;
    for (const SliceResult& s : run.slices) r.push_back(s.centre_reachable ? s.s3.radius_rad : 0.0);
    return r;
  };
  for (MarginRow& row : rows) {
    const auto row_start = std::chrono::steady_clock::now();
    // A row with no margin at all is the bare run's (the pose margin's at angle 0 keeps its length).
    const bool zero = row.value == 0 && !row.settings.pose.any();
    if (!bare) {
      bare = RunSafeWorkingZone(model, base);
      for (const SliceResult& s : bare->slices) z.push_back(s.z_m);
    }
    const int used = threads > 0 ? threads : bare ? bare->threads_used : 0;
    if (zero && bare_row) {
      const MarginRow copy = *bare_row;
      row.largest_volume = copy.largest_volume;
      row.for_height = copy.for_height;
      row.pose_evaluations = copy.pose_evaluations;
      previous = radii_of(*bare);
    } else if (zero) {
      row.pose_evaluations = bare->pose_evaluations;
      FitRowCylinders(model, base.slice, speeds, z, radii_of(*bare), false, height_m, used, &row);
      bare_row = row;
      previous = radii_of(*bare);
    } else if (row.kind->after_run) {
      if (intervals.empty()) {
        intervals =
            ProveIntervalRadii(model, base.slice, &speeds, ConstraintLevel::kS3, z, radii_of(*bare), used);
      }
      const std::vector<double> eroded = PoseMarginRadii(z, radii_of(*bare), intervals, row.settings.pose);
      FitRowCylinders(model, base.slice, speeds, z, eroded, true, height_m, used, &row);
      previous = eroded;  // (each at most the bare run's and smaller for a larger angle by construction)
    } else {
      RunOptions options = base;
      options.slice = row.settings.slice;
      const RunResult run = RunSafeWorkingZone(model, options);
      std::vector<double> rz;
      for (const SliceResult& s : run.slices) rz.push_back(s.z_m);
      row.pose_evaluations = run.pose_evaluations;
      std::vector<double> r = radii_of(run);
      const std::vector<double> without = radii_of(*bare);
      for (size_t j = 0; j < r.size() && j < without.size(); ++j) {
        r[j] = std::min(r[j], without[j]);
        if (previous_kind == row.kind && j < previous.size()) r[j] = std::min(r[j], previous[j]);
      }
      FitRowCylinders(model, options.slice, speeds, rz, r, false, height_m,
                      threads > 0 ? threads : run.threads_used, &row);
      previous = r;
    }
    previous_kind = row.kind;
    row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - row_start).count();
    if (!args.quiet) {
      std::fprintf(stderr, "swz margins: %s %.6g: largest-volume cylinder %.4f deg x %.4f m (%.2f s)\n",
                   row.kind->name, row.value * row.kind->scale,
                   row.largest_volume ? RadToDeg(row.largest_volume->radius_rad) : 0.0,
                   row.largest_volume ? row.largest_volume->height_m() : 0.0, row.wall_s);
    }
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  nlohmann::json kinds = nlohmann::json::object();
  for (const MarginKind& kind : kMarginKinds) {
    nlohmann::json list = nlohmann::json::array();
    for (const MarginRow& row : rows) {
      if (row.kind != &kind) continue;
      list.push_back({{kind.column, row.value * kind.scale},
                      {"largest_volume", CylinderJson(row.largest_volume)},
                      {"for_height", CylinderJson(row.for_height)}});
    }
    kinds[kind.name] = list;
  }
  const RunOptions& o = plan.options;
  nlohmann::json summary = {
      {"swz_version", SwzVersionText()},
      {"command_line", CommandLine()},
      {"robot", model.source_path},
      {"srdf", model.srdf_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(model.srdf_path)},
      {"branch", args.branch},
      {"resolution",
       {{"z_min_m", o.z_min_m},
        {"z_max_m", o.z_max_m},
        {"z_step_m", o.z_step_m},
        {"angle_step_deg", RadToDeg(o.slice.angle_step_rad)},
        {"tolerance_deg", RadToDeg(o.slice.tolerance_rad)}}},
      {"cylinder_height_m", height_m},
      {"pose_margin_m", pose_length_m},
      {"cylinders_under", "r_s3_deg"},
      {"margins", kinds},
      {"table", "margins.csv"},
      {"wall_s", wall_s}};
  RoundNumbers(&summary);
  std::filesystem::create_directories(out);
  WriteFileAtomically(csv_path, MarginsCsv(rows));
  WriteFileAtomically(json_path, DumpShortest(summary) + "\n");
  if (!args.quiet) {
    std::cout << "swz margins: " << rows.size() << " rows in " << wall_s << " s\n  table:   " << csv_path
              << "\n  summary: " << json_path << "\n";
  }
  return 0;
}

}  // namespace

std::function<int()> AddMarginsCommand(CLI::App& app) {
  auto args = std::make_shared<MarginsArguments>();
  CLI::App* cmd = app.add_subcommand(
      "margins",
      "The price of safety: each engineering margin varied alone over a range (the others 0), and for each "
      "value the largest-volume certified cylinder under r_s3 and the widest of a height (margins.csv, "
      "margins_summary.json; plot with tools/plot_margins.py).");
  cmd->add_option("robot", args->robot, "Robot URDF file")->capture_default_str();
  cmd->add_option("--z-min", args->z_min, "Lowest heave slice (length)")->capture_default_str();
  cmd->add_option("--z-max", args->z_max, "Highest heave slice (length) [default: l + r of the robot]");
  cmd->add_option("--z-step", args->z_step, "Heave step (length)")->capture_default_str();
  cmd->add_option("--angle-step", args->angle_step, "Angle step (angle), as swz run")->capture_default_str();
  cmd->add_option("--tolerance", args->tolerance, "Certified bracket (angle), as swz run")
      ->capture_default_str();
  cmd->add_option("--max-radius", args->max_radius, "Largest radius searched (angle)")->capture_default_str();
  cmd->add_option("--branch", args->branch, "Working mode")->capture_default_str();
  cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")->capture_default_str();
  cmd->add_option("--cylinder-height", args->cylinder_height,
                  "The height of the second cylinder (the widest at least this tall; length)")
      ->capture_default_str();
  auto given = std::make_shared<std::vector<const CLI::Option*>>();
  for (size_t k = 0; k < std::size(kMarginKinds); ++k) {
    const MarginKind& kind = kMarginKinds[k];
    given->push_back(cmd->add_option(
        kind.flag, args->ranges[k],
        std::string("Range FROM:TO:COUNT of the ") + kind.name +
            " (COUNT values evenly; a bare FROM takes TO's unit) [default: " + kind.default_range + "]"));
  }
  cmd->add_option("--pose-margin-length", args->pose_margin_length,
                  "The pose margin's heave part (length), held while its angle varies")
      ->capture_default_str();
  AddSrdfOptions(cmd, &args->srdf, &args->no_srdf);
  cmd->add_flag("--yes", args->yes, "Load meshes estimated above 2 million triangles");
  cmd->add_option("--out", args->out_dir, "Output folder for margins.csv and margins_summary.json")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "No progress lines or summary");
  return [args, given]() {
    std::vector<bool> range_given;
    for (const CLI::Option* option : *given) range_given.push_back(option->count() > 0);
    return RunMargins(*args, range_given);
  };
}

}  // namespace swz::cli
