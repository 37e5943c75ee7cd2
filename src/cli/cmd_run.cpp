// swz run: the S1/S2 safe working zone of every heave slice, as a CSV table and a JSON summary.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/output_files.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/swz_run.h"
#include "swz/units.h"
#include "swz/urdf_loader.h"
#include "swz/version.h"

namespace swz::cli {
namespace {

struct RunArguments {
  std::string robot = kDefaultRobot;
  std::string z_min = "0";
  std::string z_max;  // default: l + r of the robot
  std::string z_step = "0.5mm";
  std::string angle_step = "0.125deg";
  std::string max_radius = "180deg";
  std::string branch = "out";
  std::string out_dir = "results";
  std::string csv;
  int threads = 0;
};

/// A live progress line on a terminal, after the first second; silent when stderr is not a terminal.
class ProgressLine {
 public:
  ProgressLine() : enabled_(::isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {}
  void Update(int done, int total) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (elapsed < 1.0 || (done < total && now - last_ < std::chrono::milliseconds(100))) return;
    last_ = now;
    const double eta = done > 0 ? elapsed * (total - done) / done : 0;
    std::fprintf(stderr, "\rswz: slice %d/%d, %.1f s elapsed, ~%.0f s left   ", done, total, elapsed, eta);
    std::fflush(stderr);
    shown_ = true;
  }
  void Finish() {
    if (shown_) std::fprintf(stderr, "\r%80s\r", "");
  }

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

nlohmann::json RadiusJson(const SliceRadius& r) {
  return {{"radius_deg", RadToDeg(r.radius_rad)},
          {"direction_deg", RadToDeg(r.direction_rad)},
          {"limiting_pose", {{"alpha_deg", RadToDeg(r.limiting_pose.alpha_rad)},
                             {"beta_deg", RadToDeg(r.limiting_pose.beta_rad)},
                             {"z_m", r.limiting_pose.z_m}}},
          {"limit", LimitKindName(r.limit)},
          {"leg", LegLabel(r.limiting_leg)}};
}

nlohmann::json SummaryJson(const RobotModel& model, const RunOptions& options, const RunResult& run,
                           const std::string& table_path) {
  nlohmann::json legs = nlohmann::json::array();
  for (const LegModel& leg : model.legs) {
    legs.push_back({{"azimuth_deg", RadToDeg(leg.azimuth_rad())},
                    {"active_joint", leg.active.name},
                    {"passive_joint", leg.passive.name}});
  }
  const SliceResult* best_s1 = nullptr;
  const SliceResult* best_s2 = nullptr;
  int reachable = 0;
  for (const SliceResult& s : run.slices) {
    if (!s.centre_reachable) continue;
    ++reachable;
    if (!best_s1 || s.s1.radius_rad > best_s1->s1.radius_rad) best_s1 = &s;
    if (!best_s2 || s.s2.radius_rad > best_s2->s2.radius_rad) best_s2 = &s;
  }
  nlohmann::json best = nlohmann::json::object();
  if (best_s1) best["s1"] = {{"z_m", best_s1->z_m}, {"radius", RadiusJson(best_s1->s1)}};
  if (best_s2) best["s2"] = {{"z_m", best_s2->z_m}, {"radius", RadiusJson(best_s2->s2)}};
  return {
      {"software", {{"name", "swz"}, {"version", SWZ_VERSION_STRING}}},
      {"robot",
       {{"file", model.source_path},
        {"name", model.name},
        {"dimensions_m",
         {{"a", model.platform_radius_m},
          {"b", model.base_radius_m},
          {"l", model.active_length_m},
          {"r", model.passive_length_m}}},
        {"base_joint_height_m", model.base_joint_height_m},
        {"platform_ball_height_m", model.platform_ball_height_m},
        {"legs", legs}}},
      {"branch", WorkingModeName(options.slice.mode)},
      {"resolution",
       {{"z_min_m", options.z_min_m},
        {"z_max_m", options.z_max_m},
        {"z_step_m", options.z_step_m},
        {"angle_step_deg", RadToDeg(options.slice.angle_step_rad)},
        {"max_radius_deg", RadToDeg(options.slice.max_radius_rad)},
        {"bisection_tolerance_deg", RadToDeg(options.slice.bisection_tolerance_rad)}}},
      {"method", "rays: S1 sphere-traced with a speed bound, S2 sampled at the angular step, bisection"},
      {"slices", run.slices.size()},
      {"slices_with_reachable_centre", reachable},
      {"largest", best},
      {"table", table_path},
      {"timings",
       {{"wall_s", run.wall_time_s},
        {"threads", run.threads_used},
        {"pose_evaluations", run.pose_evaluations},
        {"per_slice_ms", run.slices.empty() ? 0.0 : 1e3 * run.wall_time_s / static_cast<double>(run.slices.size())}}},
  };
}

void PrintSummary(std::ostream& out, const RobotModel& model, const RunOptions& options, const RunResult& run,
                  const std::string& table_path, const std::string& summary_path) {
  char line[256];
  out << "swz " SWZ_VERSION_STRING ": " << model.name << " (" << model.source_path << ")\n";
  std::snprintf(line, sizeof line, "  a = %.4f m, b = %.4f m, l = %.4f m, r = %.4f m, branch %s\n",
                model.platform_radius_m, model.base_radius_m, model.active_length_m, model.passive_length_m,
                WorkingModeName(options.slice.mode).c_str());
  out << line;
  std::snprintf(line, sizeof line, "  %zu slices, z %.4f..%.4f m by %.4g mm, angle step %.4g deg: %.2f s on %d threads\n",
                run.slices.size(), options.z_min_m, options.z_max_m, options.z_step_m * 1e3,
                RadToDeg(options.slice.angle_step_rad), run.wall_time_s, run.threads_used);
  out << line;
  out << "      z_m   r_s1_deg   r_s2_deg  s2_limit\n";
  const size_t n = run.slices.size();
  const size_t rows = std::min<size_t>(n, 11);
  for (size_t k = 0; k < rows; ++k) {
    const size_t index = rows == 1 ? 0 : k * (n - 1) / (rows - 1);
    const SliceResult& s = run.slices[index];
    std::snprintf(line, sizeof line, "  %7.4f %10.4f %10.4f  %s\n", s.z_m, RadToDeg(s.s1.radius_rad),
                  RadToDeg(s.s2.radius_rad), LimitKindName(s.s2.limit));
    out << line;
  }
  out << "  table:   " << table_path << "\n  summary: " << summary_path << "\n";
}

int Run(const RunArguments& args) {
  // Validate everything before anything is written.
  const RobotModel model = LoadRobotModel(args.robot);
  RunOptions options;
  options.z_min_m = ParseLength(args.z_min, "--z-min");
  options.z_max_m = args.z_max.empty() ? model.active_length_m + model.passive_length_m
                                       : ParseLength(args.z_max, "--z-max");
  options.z_step_m = ParseLength(args.z_step, "--z-step");
  options.slice.angle_step_rad = ParseAngle(args.angle_step, "--angle-step");
  options.slice.max_radius_rad = ParseAngle(args.max_radius, "--max-radius");
  options.slice.mode = ParseWorkingMode(args.branch, "--branch");
  if (args.threads < 0) throw InputError("--threads: must be 0 (all cores) or positive");
  options.threads = args.threads;
  ValidateSliceOptions(options.slice);
  HeaveGrid(options.z_min_m, options.z_max_m, options.z_step_m);  // throws on a bad range
  if (args.out_dir.empty()) throw InputError("--out: folder name is empty");

  ProgressLine progress;
  options.progress = [&progress](int done, int total) { progress.Update(done, total); };
  const RunResult run = RunSafeWorkingZone(model, options);
  progress.Finish();

  const std::filesystem::path out_dir(args.out_dir);
  const bool csv_to_stdout = args.csv == "-";
  const std::string table_path = args.csv.empty() ? (out_dir / "slices.csv").string() : args.csv;
  const std::string summary_path = (out_dir / "summary.json").string();
  const std::string table = SliceTableCsv(run);
  if (csv_to_stdout) {
    std::cout << table << std::flush;
  } else {
    WriteFileAtomically(table_path, table);
  }
  WriteFileAtomically(summary_path, SummaryJson(model, options, run, table_path).dump(2) + "\n");
  PrintSummary(csv_to_stdout ? std::cerr : std::cout, model, options, run, table_path, summary_path);
  return 0;
}

}  // namespace

std::function<int()> AddRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Compute the safe working zone slice by slice: r_s1 (workspace, S1) and r_s2 (S2 sign kept).");
  cmd->add_option("robot", args->robot, "Robot URDF file")->capture_default_str();
  cmd->add_option("--z-min", args->z_min, "Lowest heave slice (length; bare number = m)")->capture_default_str();
  cmd->add_option("--z-max", args->z_max,
                  "Highest heave slice (length), included when on the grid [default: l + r of the robot]");
  cmd->add_option("--z-step", args->z_step, "Heave step (length)")->capture_default_str();
  cmd->add_option("--angle-step", args->angle_step,
                  "Angular resolution in roll/pitch (angle; bare number = deg)")
      ->capture_default_str();
  cmd->add_option("--max-radius", args->max_radius, "Largest radius searched (angle), at most 180 deg (the paper scans alpha, beta in [-180, 180] deg)")
      ->capture_default_str();
  cmd->add_option("--branch", args->branch,
                  "Working mode: out, in, or one per leg such as out,in,out (out: knee away from the centre)")
      ->capture_default_str();
  cmd->add_option("--out", args->out_dir, "Output folder for slices.csv and summary.json")->capture_default_str();
  cmd->add_option("--csv", args->csv, "Write the slice table to this file instead ('-': standard output)");
  cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")->capture_default_str();
  return [args]() { return Run(*args); };
}

}  // namespace swz::cli
