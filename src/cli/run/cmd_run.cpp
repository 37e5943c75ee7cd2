// SPDX-License-Identifier: BSD-3-Clause
// swz run: the safe working zone (r_s1, r_s2, r_s3) of every heave slice, as a CSV table and a JSON summary.
#include <csignal>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/io/command_line.h"
#include "cli/io/data_folders.h"
#include "cli/io/margin_flags.h"
#include "cli/io/progress.h"
#include "cli/io/robot_input.h"
#include "cli/io/run_folder.h"
#include "cli/io/stop_signals.h"
#include "cli/run/long_run_guard.h"
#include "cli/run/run_arguments.h"
#include "cli/run/run_checkpoint.h"
#include "cli/run/run_outputs.h"
#include "cli/run/run_resume.h"
#include "cli/run/run_state.h"
#include "study/checksum.h"
#include "study/folder_results.h"
#include "study/margin_options.h"
#include "study/output_files.h"
#include "study/output_lock.h"
#include "study/shell_words.h"
#include "swz/angles.h"
#include "swz/certified_shapes.h"
#include "swz/collision_pairs.h"
#include "swz/cylinders.h"
#include "swz/error.h"
#include "swz/heave_proofs.h"
#include "swz/interference.h"
#include "swz/pose_margin_zone.h"
#include "swz/robot_loader.h"
#include "swz/run_estimate.h"
#include "swz/srdf_loader.h"
#include "swz/swz_run.h"
#include "swz/units.h"
#include "swz/urdf_loader.h"
#include "swz/version.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

/// The cylinders of a run, under r_s3 (r_s2 with --skip-s3). With the cover method each is proven for
/// every heave of its range (heave_proofs.h): its radius is lowered to what the intervals between its
/// slices prove.
struct RunCylinders {
  std::optional<CertifiedCylinder> largest_volume, for_height, for_radius;
  double height_m = 0, radius_rad = 0;
  bool height_asked = false, radius_asked = false;
  bool certified = false;
  bool computed = true;      ///< false with --no-cylinders: none fitted, none proven.
  bool stopped = false;      ///< A stop signal came during a proof: nothing here holds.
  bool pose_margin = false;  ///< Fitted to the radii with the pose margin (r_s3_pose_margin_deg).
};

/// With a pose margin (`pose_margin_radii`, PoseMarginTable's), the cylinders are fitted to the radii with
/// the margin, which are proven over heave already (pose_margin_zone.h): nothing is left to certify.
RunCylinders FitCylinders(const RobotModel& model, const RunOptions& options, const RunResult& run,
                          const RunPlan& plan, Progress* progress,
                          const std::vector<std::vector<double>>& pose_margin_radii) {
  RunCylinders c;
  c.certified = options.slice.method == SearchMethod::kCover;
  if (!plan.cylinders) {
    c.computed = false;
    return c;
  }
  const bool with_s3 = options.slice.include_s3;
  std::vector<double> z, r;
  for (const SliceResult& s : run.slices) {
    z.push_back(s.z_m);
    r.push_back(with_s3 ? s.s3.radius_rad : s.s2.radius_rad);
  }
  const bool eroded = !pose_margin_radii.empty();
  if (eroded) {
    c.pose_margin = true;
    r = pose_margin_radii.back();
    c.certified = true;  // proven by the interval proofs of the margin
  }
  std::optional<PlatformSpeedTable> speeds;
  if (c.certified && !eroded) {
    progress->Start("cylinders", 1 + (plan.cylinder_height_m ? 1 : 0) + (plan.cylinder_radius_rad ? 1 : 0),
                    "cylinders");
  }
  auto certify = [&](const std::optional<SwzCylinder>& found) -> std::optional<CertifiedCylinder> {
    if (!found) return std::nullopt;
    if (!c.certified) return CertifiedCylinder{*found, found->radius_rad, 0, {}, 0};
    if (eroded) return CertifiedCylinder{*found, found->radius_rad, found->last - found->first, {}, 0};
    if (!speeds) speeds.emplace(model);
    CertifiedCylinder proven =
        CertifyCylinder(model, options.slice, &*speeds, with_s3 ? ConstraintLevel::kS3 : ConstraintLevel::kS2,
                        z, *found, options.threads > 0 ? options.threads : run.threads_used, options.stop);
    c.stopped = c.stopped || proven.stopped;
    progress->Add();
    return proven;
  };
  c.largest_volume = certify(LargestVolumeCylinder(z, r));
  if (plan.cylinder_height_m) {
    c.height_asked = true;
    c.height_m = *plan.cylinder_height_m;
    c.for_height = certify(LargestRadiusForHeight(z, r, c.height_m));
  }
  if (plan.cylinder_radius_rad) {
    c.radius_asked = true;
    c.radius_rad = *plan.cylinder_radius_rad;
    c.for_radius = certify(TallestForRadius(z, r, c.radius_rad));
    if (c.certified && !eroded && c.for_radius) {
      // This one keeps the radius asked: shortened to its longest run of intervals proven at it.
      const std::optional<SwzCylinder> run_proven = LongestProvenRun(*c.for_radius, z);
      if (run_proven) {
        c.for_radius->cylinder = *run_proven;
      } else {
        c.for_radius.reset();
      }
    }
  }
  progress->Finish();
  return c;
}

nlohmann::json CylinderJson(const std::optional<CertifiedCylinder>& c, bool certified) {
  if (!c) return nullptr;
  const SwzCylinder& y = c->cylinder;
  // A proven radius is rounded down (run_folder.h), so that the digits printed are proven too.
  nlohmann::json j = {{"radius_deg", RoundedDown(RadToDeg(y.radius_rad))},
                      {"z_min_m", y.z_min_m},
                      {"z_max_m", y.z_max_m},
                      {"height_m", y.height_m()},
                      {"volume_deg2_m", Rad2ToDeg2(y.volume_rad2_m())},
                      {"slice_radius_deg", RoundedDown(RadToDeg(c->slice_radius_rad))},
                      {"proven_for_every_z", certified}};
  if (certified) {
    j["heave_intervals_proven"] = c->intervals;
    j["proof_pose_evaluations"] = c->pose_evaluations;
  }
  return j;
}

nlohmann::json CylindersJson(const RunCylinders& c, bool with_s3) {
  const std::string under =
      std::string(with_s3 ? "r_s3" : "r_s2") + (c.pose_margin ? "_pose_margin_deg" : "_deg");
  nlohmann::json j = {{"under", under},
                      {"computed", c.computed},
                      {"largest_volume", CylinderJson(c.largest_volume, c.certified)},
                      {"for_height", nullptr},
                      {"for_radius", nullptr}};
  if (c.height_asked) {
    j["for_height"] = CylinderJson(c.for_height, c.certified);
    if (c.for_height) j["for_height"]["height_asked_m"] = c.height_m;
  }
  if (c.radius_asked) {
    j["for_radius"] = CylinderJson(c.for_radius, c.certified);
    if (c.for_radius) j["for_radius"]["radius_asked_deg"] = RadToDeg(c.radius_rad);
  }
  return j;
}

std::string CylinderLine(const char* what, const std::optional<CertifiedCylinder>& found) {
  char line[200];
  if (!found) {
    std::snprintf(line, sizeof line, "  %s: none\n", what);
  } else {
    const SwzCylinder& c = found->cylinder;
    std::snprintf(line, sizeof line, "  %s: radius %.4f deg, z %.4f..%.4f m (height %.4f m)\n", what,
                  RadToDeg(c.radius_rad), c.z_min_m, c.z_max_m, c.height_m());
  }
  return line;
}

nlohmann::json RadiusJson(const SliceRadius& r) {
  return {{"radius_deg", RoundedDown(RadToDeg(r.radius_rad))},
          {"direction_deg", RadToDeg(r.direction_rad)},
          {"limiting_pose",
           {{"alpha_deg", RadToDeg(r.limiting_pose.alpha_rad)},
            {"beta_deg", RadToDeg(r.limiting_pose.beta_rad)},
            {"z_m", r.limiting_pose.z_m}}},
          {"limit", LimitKindName(r.limit)},
          {"leg", LegLabel(r.limiting_leg)},
          {"element", r.limiting_element}};
}

nlohmann::json CrossCheckJson(const RunResult& run, const std::string& disagreements_path) {
  long long poses = 0, pair_checks = 0, agreements = 0, disagreements = 0, contained = 0;
  for (const SliceResult& s : run.slices) {
    poses += s.cross_check.poses;
    pair_checks += s.cross_check.pair_checks;
    agreements += s.cross_check.agreements;
    disagreements += static_cast<long long>(s.cross_check.disagreements.size());
    for (const auto& d : s.cross_check.disagreements) contained += d.contained;
  }
  return {{"poses", poses},
          {"pair_checks", pair_checks},
          {"agreements", agreements},
          {"disagreements", disagreements},
          {"disagreements_with_containment", contained},
          {"disagreements_table", disagreements_path}};
}

/// What summary.json says of the table and of the folder (run_folder.h).
struct SummaryFiles {
  std::string table_path;          ///< Where the table went ("-": standard output).
  std::string table_fnv1a64;       ///< Fnv1a64Hex of the table's text.
  std::string disagreements_path;  ///< "" without --collision both.
  std::vector<std::string> files;  ///< The run's files in its folder, names.
  std::string command_line;        ///< The command that started the run (a resumed run's first one).
};

/// summary.json; every field is described in docs/summary_json.md (tests/cli/summary_fields_test.sh
/// checks both ways). Numbers are rounded to 12 significant digits (RoundNumbers), proven radii down.
nlohmann::json SummaryJson(const RobotModel& model, const RunOptions& options, const RunResult& run,
                           const SummaryFiles& written, const RunCylinders& cylinders,
                           const PoseMargin& pose_margin) {
  const std::string& disagreements_path = written.disagreements_path;
  nlohmann::json legs = nlohmann::json::array();
  for (const LegModel& leg : model.legs) {
    legs.push_back({{"azimuth_deg", RadToDeg(leg.azimuth_rad())},
                    {"active_joint", leg.active.name},
                    {"passive_joint", leg.passive.name}});
  }
  const bool with_s3 = options.slice.include_s3;
  const SingularityReference singularity_reference =
      options.slice.singularity_margin > 0 ? SingularityMarginReference(model, options.slice.mode)
                                           : SingularityReference{};
  int reachable = 0;
  for (const SliceResult& s : run.slices) reachable += s.centre_reachable;
  nlohmann::json best = nlohmann::json::object();
  for (int level = 0; level < (with_s3 ? 3 : 2); ++level) {
    const SliceResult* best_slice = nullptr;
    auto radius = [level](const SliceResult& s) -> const SliceRadius& {
      return level == 0 ? s.s1 : (level == 1 ? s.s2 : s.s3);
    };
    for (const SliceResult& s : run.slices) {
      if (s.centre_reachable && (!best_slice || radius(s).radius_rad > radius(*best_slice).radius_rad)) {
        best_slice = &s;
      }
    }
    if (best_slice) {
      best[level == 0 ? "s1" : (level == 1 ? "s2" : "s3")] = {{"z_m", best_slice->z_m},
                                                              {"radius", RadiusJson(radius(*best_slice))}};
    }
  }
  nlohmann::json collision = nullptr;
  if (with_s3) {
    collision = {
        {"method", CollisionBackendName(options.slice.collision)},
        {"srdf", model.srdf_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(model.srdf_path)},
        {"shape_pairs_checked", CollisionShapePairs(model).size()},
        {"disabled_link_pairs", model.disabled_collisions.size()},
        {"ball_cones",
         std::count_if(model.legs.begin(), model.legs.end(),
                       [](const LegModel& leg) { return std::isfinite(leg.ball_max_tilt_rad); })},
        {"touching_counts_as_interference", true},
        {"contact_tolerance_m", kContactTolerance_m}};
    if (options.slice.collision == CollisionBackend::kBoth) {
      collision["cross_check"] = CrossCheckJson(run, disagreements_path);
    }
  }
  nlohmann::json robot = {
      {"file", model.source_path},
      {"name", model.name},
      {"srdf", model.srdf_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(model.srdf_path)},
      {"dimensions_m",
       {{"a", model.platform_radius_m},
        {"b", model.base_radius_m},
        {"l", model.active_length_m},
        {"r", model.passive_length_m}}},
      {"base_joint_height_m", model.base_joint_height_m},
      {"platform_ball_height_m", model.platform_ball_height_m},
      {"legs", legs}};
  robot.update(RobotFingerprintsJson(model));
  nlohmann::json summary = {
      {"complete", true},
      {"swz_version", SwzVersionText()},
      {"command_line", written.command_line},
      {"robot", robot},
      {"branch", WorkingModeName(options.slice.mode)},
      {"resolution",
       {{"z_min_m", options.z_min_m},
        {"z_max_m", options.z_max_m},
        {"z_step_m", options.z_step_m},
        {"angle_step_deg", RadToDeg(options.slice.angle_step_rad)},
        {"max_radius_deg", RadToDeg(options.slice.max_radius_rad)},
        {"tolerance_deg", RadToDeg(options.slice.tolerance_rad)},
        {"block_heave_m", options.block_heave_m},
        {"s1_s2_to_s3", options.slice.s1_s2_to_s3},
        {"cover_sectors", options.slice.cover_sectors},
        {"bisection_tolerance_deg", RadToDeg(options.slice.bisection_tolerance_rad)}}},
      {"method", SearchMethodName(options.slice.method)},
      {"certified", options.slice.method == SearchMethod::kCover},
      {"certified_tolerance_deg", options.slice.method == SearchMethod::kCover
                                      ? nlohmann::json(RadToDeg(options.slice.tolerance_rad))
                                      : nlohmann::json(nullptr)},
      {"levels", with_s3 ? "s1,s2,s3" : "s1,s2"},
      {"s3_constraints", !with_s3                     ? nlohmann::json(nullptr)
                         : options.slice.joint_limits ? nlohmann::json("interference,joint_limits")
                                                      : nlohmann::json("interference")},
      {"margins", with_s3 || pose_margin.any() || options.slice.singularity_margin > 0
                      ? MarginsJson(options.slice.clearance_margin_m, options.slice.joint_margin_rad,
                                    options.slice.singularity_margin, &singularity_reference, pose_margin)
                      : nlohmann::json(nullptr)},
      {"collision", collision},
      {"slices", run.slices.size()},
      {"slices_with_reachable_centre", reachable},
      {"largest", best},
      {"cylinders", CylindersJson(cylinders, options.slice.include_s3)},
      {"table", written.table_path},
      {"table_fnv1a64", written.table_fnv1a64},
      {"files", written.files},
      {"timings",
       {{"wall_s", run.wall_time_s},
        {"threads", run.threads_used},
        {"pose_evaluations", run.pose_evaluations},
        {"per_slice_s",
         run.slices.empty() ? 0.0 : run.wall_time_s / static_cast<double>(run.slices.size())}}},
  };
  RoundNumbers(&summary);
  return summary;
}

/// The name of `path` in `dir` when it is a file directly in that folder, else "".
std::string NameInFolder(const std::string& path, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(fs::absolute(path), ec);
  const fs::path folder = fs::weakly_canonical(fs::absolute(dir), ec);
  return !ec && file.parent_path() == folder ? file.filename().string() : std::string();
}

void PrintSummary(std::ostream& out, const RobotModel& model, const RunOptions& options, const RunResult& run,
                  const RunCylinders& cylinders, const std::string& table_path,
                  const std::string& summary_path, const PoseMargin& pose_margin) {
  char line[256];
  out << "swz " SWZ_VERSION_STRING ": " << model.name << " (" << model.source_path << ")\n";
  std::snprintf(line, sizeof line, "  a = %.4f m, b = %.4f m, l = %.4f m, r = %.4f m, branch %s\n",
                model.platform_radius_m, model.base_radius_m, model.active_length_m, model.passive_length_m,
                WorkingModeName(options.slice.mode).c_str());
  out << line;
  out << "  " << SrdfUsed(model) << "\n";
  std::snprintf(line, sizeof line,
                "  %zu slices, z %.4f..%.4f m by %.4g mm, angle step %.4g deg: %.2f s on %d threads\n",
                run.slices.size(), options.z_min_m, options.z_max_m, options.z_step_m * 1e3,
                RadToDeg(options.slice.angle_step_rad), run.wall_time_s, run.threads_used);
  out << line;
  const bool with_s3 = options.slice.include_s3;
  if (with_s3 && (options.slice.clearance_margin_m > 0 || options.slice.joint_margin_rad > 0)) {
    std::snprintf(line, sizeof line, "  S3 with margins: clearance %.4g mm, joint margin %.4g deg\n",
                  options.slice.clearance_margin_m * 1e3, RadToDeg(options.slice.joint_margin_rad));
    out << line;
  }
  if (pose_margin.any()) {
    std::snprintf(
        line, sizeof line,
        "  pose margin %.4g deg, %.4g mm: the table's r_*_pose_margin_deg and the cylinders hold it\n",
        RadToDeg(pose_margin.angle_rad), pose_margin.length_m * 1e3);
    out << line;
  }
  if (options.slice.singularity_margin > 0) {
    const SingularityReference ref = SingularityMarginReference(model, options.slice.mode);
    std::snprintf(
        line, sizeof line,
        "  S1, S2 with singularity margin %.4g: knee sines and sigma_min / %.6g m^2 (home z %.4f m) "
        "at least that\n",
        options.slice.singularity_margin, ref.sigma_min_m2, ref.home_z_m);
    out << line;
  }
  out << (with_s3 ? "      z_m   r_s1_deg   r_s2_deg   r_s3_deg  s3_limit\n"
                  : "      z_m   r_s1_deg   r_s2_deg  s2_limit\n");
  const size_t n = run.slices.size();
  const size_t rows = std::min<size_t>(n, 11);
  for (size_t k = 0; k < rows; ++k) {
    const size_t index = rows == 1 ? 0 : k * (n - 1) / (rows - 1);
    const SliceResult& s = run.slices[index];
    if (with_s3) {
      std::snprintf(line, sizeof line, "  %7.4f %10.4f %10.4f %10.4f  %s %s\n", s.z_m,
                    RadToDeg(s.s1.radius_rad), RadToDeg(s.s2.radius_rad), RadToDeg(s.s3.radius_rad),
                    LimitKindName(s.s3.limit), s.s3.limiting_element.c_str());
    } else {
      std::snprintf(line, sizeof line, "  %7.4f %10.4f %10.4f  %s\n", s.z_m, RadToDeg(s.s1.radius_rad),
                    RadToDeg(s.s2.radius_rad), LimitKindName(s.s2.limit));
    }
    out << line;
  }
  if (!cylinders.computed) {
    out << "  cylinders: not computed (--no-cylinders)\n";
  } else {
    out << "  cylinders under " << (with_s3 ? "r_s3" : "r_s2")
        << (cylinders.certified ? ", proven for every z of their range" : "") << ":\n";
    out << CylinderLine("largest volume", cylinders.largest_volume);
    if (cylinders.height_asked)
      out << CylinderLine("largest radius for the height asked", cylinders.for_height);
    if (cylinders.radius_asked) out << CylinderLine("tallest for the radius asked", cylinders.for_radius);
  }
  out << "  table:   " << table_path << "\n  summary: " << summary_path << "\n";
}

int Run(RunArguments args, const std::vector<const CLI::Option*>& table_options) {
  // Validate everything before anything is written.
  std::optional<ResumeState> resume;
  if (!args.resume_dir.empty()) {
    for (const CLI::Option* option : table_options) {
      if (option->count() > 0) {
        throw InputError("--resume: the run's options come from " + ResumeSummaryPath(args.resume_dir) +
                         "; " + option->get_name() + " cannot be given with it");
      }
    }
    resume = ApplyResume(&args);
  } else {
    args.robot = FindDataFile(args.robot);  // the default robot from any folder
  }
  RobotModel model = LoadCommandRobot(args.robot, args.srdf, args.no_srdf, args.yes);
  CheckRunOutputs(args, RobotFiles(model));  // before CheckSameRobot renames the robot's files
  if (resume) CheckSameRobot(*resume, args.robot, &model);
  RunPlan plan = PlanRun(args, model);
  RunOptions& options = plan.options;
  const std::vector<double>& grid = plan.grid;
  // One run per output folder, until the run ends: taken now when the folder exists (always for
  // --resume: before its state is read), else just before the first write, so that a refusal below
  // leaves no folder behind.
  const char* lock_holder = resume ? "swz run --resume" : "swz run";
  std::optional<OutputFolderLock> lock;
  std::error_code no_folder;
  if (std::filesystem::is_directory(args.out_dir, no_folder))
    lock.emplace(args.out_dir, lock_holder, &std::cerr);
  // A sweep's folder is not a run's: both write summary.json (asked once the folder is ours).
  if (const std::string sweep = SweepResultsIn(args.out_dir); !sweep.empty()) {
    throw InputError("--out: " + args.out_dir + " holds " + sweep +
                     ", whose summary.json a run would replace; choose another folder");
  }
  if (resume) {
    // The bracket each method leaves between a radius and its witness (slice_search.h).
    const double max_bracket_rad = options.slice.method == SearchMethod::kCover
                                       ? options.slice.tolerance_rad
                                       : options.slice.angle_step_rad;
    options.finished = ReadFinishedSlices(args.resume_dir,
                                          SliceStateRules{grid, RunIdentity(resume->info), max_bracket_rad});
  }

  // Long-run guard: time a few slices (kept for the run) and refuse a run estimated over the limit.
  const PlatformSpeedTable speeds(model);
  options.speeds = &speeds;
  // Without --yes the timing stops as soon as the estimate is sure to be above the limit.
  const bool quiet = args.verbosity.quiet, verbose = args.verbosity.verbose;
  Progress progress(ChooseProgressMode(args.verbosity), "swz run");
  EstimateWatch watch;
  if (!args.yes) watch.limit_s = args.max_estimate_s;
  watch.progress = [&progress](int done, int total) {
    if (done == 0) {
      progress.Start("estimate", total, "slices");  // called so before the sample starts
    } else {
      progress.Set(done);
    }
  };
  const RunEstimate estimate = EstimateRun(model, options, 6, watch);
  progress.Finish();
  if (verbose) {
    char line[320];
    std::snprintf(
        line, sizeof line,
        "swz run: estimate: %d of %d sample slices in %.2f s on %d threads%s: %s for %d more slices "
        "(limit %s%s)\n",
        estimate.sampled, estimate.sample_slices, estimate.sample_wall_time_s, estimate.sample_threads_used,
        estimate.cut_short ? " (stopped early)" : "", Duration(estimate.seconds).c_str(), estimate.remaining,
        Duration(args.max_estimate_s).c_str(), args.yes ? ", --yes" : "");
    progress.Say(line);
  }
  CheckLongRun("run",
               {estimate.seconds, estimate.remaining, estimate.threads, estimate.sampled, estimate.cut_short,
                estimate.sample_slices, estimate.sample_wall_time_s},
               args.max_estimate_s, args.yes);
  options.finished.insert(estimate.sample.begin(), estimate.sample.end());

  const std::filesystem::path out_dir(args.out_dir);
  const bool csv_to_stdout = args.csv == "-";
  const std::string table_path = args.csv.empty() ? (out_dir / "slices.csv").string() : args.csv;
  const std::string summary_path = (out_dir / "summary.json").string();
  const bool cross_check = options.slice.include_s3 && options.slice.collision == CollisionBackend::kBoth;
  const std::string disagreements_path =
      cross_check ? (out_dir / "cross_check_disagreements.csv").string() : "";

  // From here on the run can be interrupted and resumed.
  const nlohmann::json resume_info = resume ? resume->info : NewResumeInfo(args, model);
  if (!lock) lock.emplace(args.out_dir, lock_holder, &std::cerr);
  lock->WriteHolder();
  RunCheckpoint checkpoint(args.out_dir, resume_info, grid.size(), options.finished);
  StopSignals signals;
  options.stop = &signals.flag();
  std::atomic<int> computed{0};
  options.on_slice = [&](size_t index, const SliceResult& slice) {
    checkpoint.Append(index, slice);
    if (args.stop_after_slices > 0 && ++computed >= args.stop_after_slices) signals.Request(SIGINT);
  };
  progress.Start("slices", static_cast<long>(grid.size()), "slices",
                 static_cast<long>(options.finished.size()));
  options.progress = [&progress](int done, int) { progress.Set(done); };
  RunResult run = RunSafeWorkingZone(model, options);
  progress.Finish();
  if (verbose) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "swz run: slices: %d computed in %.2f s on %d threads (%zu done before: the estimate's, a "
                  "resumed run's)\n",
                  run.computed, run.wall_time_s, run.threads_used, options.finished.size());
    progress.Say(line);
  }
  // The estimate's sample is part of this run: its time counts (a short run is all sample).
  run.wall_time_s += estimate.sample_wall_time_s;
  if (run.computed == 0) run.threads_used = std::max(1, estimate.sample_threads_used);
  // The cylinders' proof honours the stop flag too; stopped there, the run is kept as a partial one whose
  // every slice is done: --resume proves the cylinders and writes the table.
  const auto cylinders_start = std::chrono::steady_clock::now();
  // The pose margin's interval proofs (pose_margin_zone.h): every level's radii with the margin.
  std::vector<std::vector<double>> pose_margin_radii;
  bool pose_margin_stopped = false;
  if (run.complete && plan.pose_margin.any()) {
    pose_margin_radii =
        PoseMarginTable(model, options.slice, &speeds, run.slices, plan.pose_margin,
                        options.threads > 0 ? options.threads : run.threads_used, options.stop);
    pose_margin_stopped = pose_margin_radii.empty();
  }
  const RunCylinders cylinders = run.complete && !pose_margin_stopped
                                     ? FitCylinders(model, options, run, plan, &progress, pose_margin_radii)
                                     : RunCylinders{};
  if (verbose && run.complete) {
    char line[160];
    std::snprintf(line, sizeof line, "swz run: cylinders: %s in %.2f s\n",
                  !cylinders.computed   ? "none (--no-cylinders)"
                  : cylinders.certified ? "fitted and proven"
                                        : "fitted",
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - cylinders_start).count());
    progress.Say(line);
  }
  if (!run.complete || cylinders.stopped || pose_margin_stopped) {
    const std::string partial = checkpoint.WritePartial(run, options.slice.include_s3);
    const int signal_number = signals.signal_number();
    const long done = std::count(run.done.begin(), run.done.end(), true);
    std::cerr << "swz: interrupted by " << (signal_number == SIGTERM ? "SIGTERM" : "SIGINT") << ": " << done
              << " of " << grid.size() << " slices kept in " << partial << "; finish with: swz run --resume "
              << ShellQuoted(args.out_dir) << "\n";
    return 128 + signal_number;
  }
  const std::string table =
      SliceTableCsv(run, options.slice.include_s3, plan.pose_margin.any() ? &pose_margin_radii : nullptr);
  // The files of the folder's earlier run (its summary's "files"), and of a boundary there of another
  // robot, SRDF or branch: removed below, once this run's are written, so that the folder holds this
  // run alone (docs/summary_json.md, "One run per folder"). Files no swz run or tool listed stay.
  const std::vector<std::string> former =
      RunFilesIn(args.out_dir, "summary.json", {"slices.csv", "cross_check_disagreements.csv"});
  std::vector<std::string> former_boundary;
  RunOrigin boundary_origin;
  if (ReadBoundaryOrigin(args.out_dir, &boundary_origin) &&
      !OriginMismatch(boundary_origin, OriginOf(model, WorkingModeName(options.slice.mode))).empty()) {
    former_boundary = RunFilesIn(args.out_dir, "boundary_summary.json", kBoundaryFiles);
  }
  SummaryFiles written{csv_to_stdout ? std::string("-") : table_path,
                       Fnv1a64Hex(table),
                       disagreements_path,
                       {"summary.json"},
                       resume_info.contains("command_line") && resume_info["command_line"].is_string()
                           ? resume_info["command_line"].get<std::string>()
                           : CommandLine()};
  if (csv_to_stdout) {
    WriteStandardOutput(table);  // a failed write stops here: no summary saying complete
  } else {
    WriteFileAtomically(table_path, table);
    if (const std::string name = NameInFolder(table_path, args.out_dir); !name.empty())
      written.files.push_back(name);
  }
  // The folder's earlier result stays until here: replaced now, complete.
  if (cross_check) {
    WriteFileAtomically(disagreements_path, DisagreementsCsv(run));
    written.files.push_back("cross_check_disagreements.csv");
  }
  std::vector<std::string> removed = RemoveFiles(args.out_dir, former, written.files);
  const std::vector<std::string> removed_boundary = RemoveFiles(args.out_dir, former_boundary, {});
  removed.insert(removed.end(), removed_boundary.begin(), removed_boundary.end());
  WriteFileAtomically(
      summary_path,
      DumpShortest(SummaryJson(model, options, run, written, cylinders, plan.pose_margin)) + "\n");
  checkpoint.Finish();
  if (!quiet && !removed.empty()) {
    std::cerr << "swz: removed the earlier run's files from " << args.out_dir << ":";
    for (const std::string& path : removed)
      std::cerr << " " << std::filesystem::path(path).filename().string();
    std::cerr << "\n";
  }
  if (!quiet) {
    PrintSummary(csv_to_stdout ? std::cerr : std::cout, model, options, run, cylinders, table_path,
                 summary_path, plan.pose_margin);
  }
  return 0;
}

}  // namespace

std::function<int()> AddRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Compute the safe working zone slice by slice: r_s1 (workspace, S1), r_s2 (S2 sign kept), "
      "r_s3 (no interference, joints within limits).");
  cmd->add_option("robot", args->robot, "Robot URDF file")->capture_default_str();
  cmd->add_option("--z-min", args->z_min, "Lowest heave slice (length; bare number = m)")
      ->capture_default_str();
  cmd->add_option("--z-max", args->z_max,
                  "Highest heave slice (length), included when on the grid [default: l + r of the robot]");
  cmd->add_option("--z-step", args->z_step, "Heave step (length)")->capture_default_str();
  cmd->add_option("--angle-step", args->angle_step,
                  "Angle step in roll/pitch (angle; bare number = deg). Not the cover method's accuracy "
                  "(that is --tolerance): there it only caps how far one pose's proven safe radius reaches "
                  "(64 steps), so a finer step is slower, not more accurate. With --method rays or scan it "
                  "is the resolution (their bracket is one step)")
      ->capture_default_str();
  cmd->add_option("--tolerance", args->tolerance,
                  "Accuracy of the certified (cover) method: each radius is proven and its witness (a "
                  "failing pose) lies at most this much beyond it (angle)")
      ->capture_default_str();
  cmd->add_option("--block-heave", args->block_heave,
                  "Heave length of a block of slices searched together (length, 0 to 1 m; at least one "
                  "slice): its cells over several slices share the proofs of the disk's interior. The "
                  "results are proven for any value and depend on it within the tolerance; swz sweep's "
                  "designs use 40mm")
      ->capture_default_str();
  cmd->add_option(
         "--max-radius", args->max_radius,
         "Largest radius searched (angle), at most 180 deg (the paper scans alpha, beta in [-180, 180] deg)")
      ->capture_default_str();
  cmd->add_option("--branch", args->branch,
                  "Working mode: out, in, or one per leg such as out,in,out (out: knee away from the centre)")
      ->capture_default_str();
  cmd->add_option("--out", args->out_dir, "Output folder for slices.csv and summary.json")
      ->capture_default_str();
  cmd->add_option("--csv", args->csv, "Write the slice table to this file instead ('-': standard output)");
  cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")->capture_default_str();
  AddSrdfOptions(cmd, &args->srdf, &args->no_srdf);
  cmd->add_option(
         "--collision", args->collision,
         "Interference test: fcl, triangle (Devillers-Guigue on box and mesh faces) or both (fcl's results, "
         "each pair verdict re-checked by the triangle test)")
      ->capture_default_str();
  cmd->add_option(
         "--method", args->method,
         "Search: cover (proven-safe cells, default), rays (dense rays), scan (the paper's rings, slow)")
      ->capture_default_str();
  cmd->add_option("--cylinder-height", args->cylinder_height,
                  "Also report the largest-radius cylinder at least this tall (length)");
  cmd->add_option("--cylinder-radius", args->cylinder_radius,
                  "Also report the tallest cylinder of at least this radius (angle)");
  cmd->add_flag("--skip-s3", args->skip_s3, "Compute only r_s1 and r_s2 (no interference or joint limits)");
  cmd->add_flag(
      "--ignore-joint-limits", args->ignore_joint_limits,
      "r_s3 from interference alone (no joint limits or ball cones): what the collision geometry allows");
  cmd->add_flag("--s1-s2-to-s3", args->s1_s2_to_s3,
                "Search r_s1 and r_s2 only as far as r_s3 needs (swz sweep's designs do): up to S3's nearest "
                "failure found on 2 rays (0 and 180 deg) of each slice plus the tolerance; a larger one is "
                "reported at that tilt, "
                "limit search_cap (a proven lower bound). r_s3 is searched as without it");
  cmd->add_option("--cover-sectors", args->cover_sectors,
                  "Sectors of the cover's first cells, each refined from there (4 to 256; swz sweep's "
                  "and swz optimize's designs: 8, which costs less at their 0.1 deg bracket)")
      ->capture_default_str();
  AddMarginOptions(cmd, &args->clearance, &args->joint_margin);
  AddPoseMarginOption(cmd, &args->pose_margin);
  AddSingularityMarginOption(cmd, &args->singularity_margin);
  // Every option above defines the table, so --resume (which takes them from DIR) refuses them.
  auto table_options = std::make_shared<std::vector<const CLI::Option*>>();
  for (const CLI::Option* option : cmd->get_options()) {
    if (option->get_name() != "--help" && option->get_name() != "--threads") table_options->push_back(option);
  }
  cmd->add_option("--resume", args->resume_dir,
                  "Finish the interrupted run in this folder (its options, kept slices; same table as an "
                  "uninterrupted run)");
  cmd->add_flag("--no-cylinders", args->no_cylinders,
                "The table alone: no cylinders fitted or proven (on a mesh robot their proof can cost more "
                "than the table); summary.json's cylinders are then null");
  cmd->add_flag(
      "--yes", args->yes,
      "Run even when the estimate (from a few timed slices) exceeds an hour (without it the timing stops, "
      "exit 2, as soon as the estimate is sure to), and load meshes estimated above 2 million triangles");
  AddVerbosityFlags(cmd, &args->verbosity);
  // Hidden knobs for tests (docs/reliability.md): the estimate's limit, and a deterministic interrupt.
  cmd->add_option("--max-estimate", args->max_estimate_s, "Longest estimated run allowed without --yes, s")
      ->group("");
  cmd->add_option("--stop-after-slices", args->stop_after_slices,
                  "Stop as if by SIGINT once this many slices are computed")
      ->group("");
  return [args, table_options]() { return Run(*args, *table_options); };
}

}  // namespace swz::cli
