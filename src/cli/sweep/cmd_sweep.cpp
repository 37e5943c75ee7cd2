// SPDX-License-Identifier: BSD-3-Clause
// swz sweep SPEC.json: the SWZ of every design of a spec (docs/sweeps.md), on the threads of one machine or
// on the ranks of an mpirun / srun job; results journaled as they arrive, tables written at the end.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/io/progress.h"
#include "cli/io/robot_input.h"
#include "cli/sweep/study_options.h"
#include "cli/sweep/sweep_mpi.h"
#include "study/checksum.h"
#include "study/folder_results.h"
#include "study/margin_options.h"
#include "study/output_files.h"
#include "study/output_lock.h"
#include "study/shell_words.h"
#include "study/sweep_journal.h"
#include "study/sweep_records.h"
#include "swz/angles.h"
#include "swz/design_variation.h"
#include "swz/error.h"
#include "swz/interference.h"
#include "swz/robot_loader.h"
#include "swz/srdf_loader.h"
#include "swz/thread_limits.h"
#include "swz/urdf_writer.h"
#include "swz/version.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

/// `swz sweep`'s words for the options it shares with `swz optimize`.
constexpr StudyOptionWords kSweepWords{"Sweep specification (JSON)",
                                       "journal.jsonl, designs.csv, curves.csv, summary.json", "sweep",
                                       "--max-designs"};

std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};

extern "C" void OnInterrupt(int signal_number) {
  g_signal = signal_number;
  g_interrupted = true;
  std::signal(signal_number, SIG_DFL);  // a second Ctrl-C (or SIGTERM) stops at once
}

/// Everything every rank needs, checked before anything is written.
struct SweepSetup {
  SweepSpec spec;
  RobotModel base;
  std::vector<SweepDesign> designs;
};

/// Refuses a heave range beyond the reach of every design (millimetres given as metres): each design's
/// reachable heaves (ReachableHeaves) lie within the base's joint height +/- (l + r + a + |ball height|),
/// the largest l + r and a over the designs; a design's own shortfall is a row of designs.csv.
void CheckSweepHeaves(const SweepSetup& s) {
  double reach_m = 0;
  for (const SweepDesign& d : s.designs) {
    const DesignParameters p = ToDesignParameters(s.spec, d);
    reach_m = std::max(reach_m, p.active_length_m.value_or(s.base.active_length_m) +
                                    p.passive_length_m.value_or(s.base.passive_length_m) +
                                    std::abs(p.platform_radius_m.value_or(s.base.platform_radius_m)) +
                                    std::abs(s.base.platform_ball_height_m));
  }
  const double lowest_m = s.base.base_joint_height_m - reach_m,
               highest_m = s.base.base_joint_height_m + reach_m;
  const RunOptions& run = s.spec.design.run;
  auto check = [&](const char* key, double z_m) {
    if (z_m >= lowest_m && z_m <= highest_m) return;
    std::ostringstream msg;
    msg << s.spec.spec_path << ": key '" << key << "': " << z_m
        << " m is beyond the reach of every design (l + r + a at most " << reach_m
        << " m: no pose is reachable outside z " << lowest_m << ".." << highest_m << " m; lengths are in m)";
    throw InputError(msg.str());
  };
  check("resolution.z_min_m", run.z_min_m);
  if (!s.spec.design.z_max_is_reach) check("resolution.z_max_m", run.z_max_m);
}

SweepSetup Prepare(const StudyArguments& args) {
  SweepSetup s;
  s.spec = LoadSweepSpec(args.spec);
  s.base = LoadCommandRobot(s.spec.robot_path, s.spec.srdf_path, s.spec.no_srdf, args.yes);
  // The journal's designs depend on the robot's collision meshes too (the spec's fingerprint has the
  // URDF and SRDF): an edited mesh makes a journal of another sweep.
  if (const std::string meshes = MeshesFingerprint(s.base); !meshes.empty()) {
    s.spec.fingerprint = Fnv1a64Hex(s.spec.fingerprint + " meshes " + meshes);
  }
  const RunOptions& run = s.spec.design.run;
  if (run.slice.include_s3) CheckCollisionGeometry(s.base);
  s.designs = SweepDesigns(s.spec);
  CheckSweepHeaves(s);
  CheckStudyArguments(args, kSweepWords);
  return s;
}

std::string DesignLabel(const SweepSpec& spec, const SweepDesign& d) {
  std::string label;
  char buf[64];
  for (size_t j = 0; j < spec.parameters.size(); ++j) {
    std::snprintf(buf, sizeof buf, "%s%s = %.4f", j ? ", " : "", spec.parameters[j].key.c_str(), d.values[j]);
    label += buf;
  }
  return label;
}

/// The resolution's accuracy settings, said at the start (the design studies' defaults differ from swz
/// run's).
std::string ResolutionLine(const RunOptions& run) {
  char text[320];
  std::snprintf(text, sizeof text,
                "each design: bracket (tolerance) %.4g deg, search cap %.4g deg, blocks of %.4g m of heave "
                "(z step %.4g m, angle step %.4g deg)%s",
                RadToDeg(run.slice.tolerance_rad), RadToDeg(run.slice.max_radius_rad), run.block_heave_m,
                run.z_step_m, RadToDeg(run.slice.angle_step_rad),
                run.slice.s1_s2_to_s3 ? ", r_s1 and r_s2 searched as far as r_s3 needs" : "");
  if (run.slice.cover_sectors != kDefaultCoverSectors) {
    return std::string(text) + ", " + std::to_string(run.slice.cover_sectors) + " first cover sectors";
  }
  return text;
}

/// The best design: the largest-volume cylinder (ties: the lower id); -1 when no design has one.
int BestDesign(const std::vector<DesignRecord>& records) {
  int best = -1;
  for (size_t k = 0; k < records.size(); ++k) {
    const auto& c = records[k].evaluation.largest_volume;
    if (!records[k].evaluation.valid || !c) continue;
    if (best < 0 || c->volume_rad2_m() > records[best].evaluation.largest_volume->volume_rad2_m()) {
      best = static_cast<int>(k);
    }
  }
  return best;
}

nlohmann::json SummaryJson(const SweepSetup& s, const std::vector<DesignRecord>& records, int computed,
                           double wall_s, int ranks, int threads) {
  int valid = 0;
  double total_s = 0, min_s = HUGE_VAL, max_s = 0;
  for (const DesignRecord& r : records) {
    valid += r.evaluation.valid;
    total_s += r.evaluation.wall_time_s;
    min_s = std::min(min_s, r.evaluation.wall_time_s);
    max_s = std::max(max_s, r.evaluation.wall_time_s);
  }
  const std::vector<bool> front = SweepParetoFront(records);
  nlohmann::json pareto = nlohmann::json::array();
  for (size_t k = 0; k < records.size(); ++k) {
    if (front[k]) pareto.push_back(records[k].id);
  }
  nlohmann::json best = nullptr;
  if (const int b = BestDesign(records); b >= 0) {
    const SwzCylinder& c = *records[b].evaluation.largest_volume;
    nlohmann::json values;
    for (size_t j = 0; j < s.spec.parameters.size(); ++j)
      values[s.spec.parameters[j].key] = s.designs[b].values[j];
    best = {{"design_id", b},
            {"parameters", values},
            {"cylinder_radius_deg", RadToDeg(c.radius_rad)},
            {"cylinder_height_m", c.height_m()},
            {"cylinder_z_min_m", c.z_min_m},
            {"cylinder_z_max_m", c.z_max_m}};
  }
  const RunOptions& run = s.spec.design.run;
  return {
      {"software", {{"name", "swz"}, {"version", SWZ_VERSION_STRING}}},
      {"spec", std::filesystem::absolute(s.spec.spec_path).lexically_normal().string()},
      {"robot", s.spec.robot_path},
      {"srdf", s.base.srdf_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.base.srdf_path)},
      {"fingerprint", s.spec.fingerprint},
      {"designs", records.size()},
      {"valid_designs", valid},
      {"branch", WorkingModeName(run.slice.mode)},
      {"resolution", StudyResolutionJson(run, s.spec.design.z_max_is_reach)},
      {"cylinder_height_m", s.spec.design.cylinder_height_m ? nlohmann::json(*s.spec.design.cylinder_height_m)
                                                            : nlohmann::json(nullptr)},
      // The spec's "margins" (0: none); the cylinders hold them. The singularity margin's reference is each
      // design's own (SingularityMarginReference), so none is recorded here.
      {"margins", MarginsJson(run.slice.clearance_margin_m, run.slice.joint_margin_rad,
                              run.slice.singularity_margin, nullptr, s.spec.design.pose_margin)},
      {"best_design", best},
      {"pareto_design_ids", pareto},
      {"tables", {{"designs", "designs.csv"}, {"curves", "curves.csv"}, {"journal", "journal.jsonl"}}},
      {"timings",
       {{"this_run_wall_s", wall_s},
        {"this_run_designs", computed},
        {"ranks", ranks},
        {"threads_rank0", threads},
        {"design_s_mean", records.empty() ? 0.0 : total_s / static_cast<double>(records.size())},
        {"design_s_min", records.empty() ? 0.0 : min_s},
        {"design_s_max", max_s}}}};
}

int Sweep(const StudyArguments& args) {
  MpiSession mpi;
  SweepSetup setup;
  try {
    setup = Prepare(args);
  } catch (const InputError&) {
    if (mpi.rank() != 0) return 2;  // rank 0 says why
    throw;
  }
  // A stop ends the designs in flight at their next pose (RunOptions::stop).
  setup.spec.design.run.stop = &g_interrupted;
  const SweepSpec& spec = setup.spec;
  const EvaluateFn evaluate = [&](int id) {
    DesignRecord r;
    r.id = id;
    r.rank = mpi.rank();
    r.evaluation = EvaluateDesign(setup.base, ToDesignParameters(spec, setup.designs[id]), spec.design);
    return r.evaluation.stopped ? std::string() : RecordJson(r);  // a stopped design is not a record
  };
  if (mpi.rank() != 0) {
    mpi.Work([&](const std::string& id) { return evaluate(std::stoi(id)); });
    return 0;
  }

  namespace fs = std::filesystem;
  const fs::path out(args.out_dir);
  const int n = static_cast<int>(setup.designs.size());
  OutputFolderLock lock(args.out_dir, "swz sweep", &std::cerr);
  // A run's folder is not a sweep's: both write summary.json (asked once the folder is ours).
  if (const std::string held = RunResultsIn(args.out_dir); !held.empty()) {
    throw InputError("--out: " + args.out_dir + " holds " + held +
                     ", whose summary.json a sweep would replace; choose another folder");
  }
  lock.WriteHolder();
  SweepJournal journal(
      (out / "journal.jsonl").string(), spec.fingerprint, n,
      args.fresh ? JournalMode::kFresh : (args.resume ? JournalMode::kResume : JournalMode::kAuto));
  std::map<int, DesignRecord> records = journal.finished();
  std::vector<int> pending;
  for (int id = 0; id < n; ++id) {
    if (!records.count(id)) pending.push_back(id);
  }
  const int threads =
      (args.threads == -1 && mpi.size() > 1) ? 1 : ResolveThreadCount(std::max(0, args.threads));
  const bool quiet = args.verbosity.quiet;
  if (!quiet) {
    std::cout << "swz sweep: " << n << " designs (" << records.size() << " already in " << journal.path()
              << "), " << mpi.size() << (mpi.size() == 1 ? " rank" : " ranks") << ", " << threads
              << " design thread" << (threads == 1 ? "" : "s") << " on rank 0\n  " << SrdfUsed(setup.base)
              << "\n  " << ResolutionLine(spec.design.run) << std::endl;
  }
  if (!pending.empty()) {
    std::error_code ec;
    for (const char* stale : {"designs.csv", "curves.csv", "summary.json"}) fs::remove(out / stale, ec);
  }

  const auto start = std::chrono::steady_clock::now();
  // Ctrl-C or SIGTERM: the designs in flight stop at their next pose and are not journaled,
  // no design is started, and the sweep stops (a signal ignored by the caller, as nohup ignores SIGINT,
  // stays so).
  const bool sigint_ignored = std::signal(SIGINT, OnInterrupt) == SIG_IGN;
  if (sigint_ignored) std::signal(SIGINT, SIG_IGN);
  const bool sigterm_ignored = std::signal(SIGTERM, OnInterrupt) == SIG_IGN;
  if (sigterm_ignored) std::signal(SIGTERM, SIG_IGN);
  DesignDispenser dispenser(pending, args.max_new, &g_interrupted);
  Progress progress(ChooseProgressMode(args.verbosity), "swz sweep");
  progress.Start("designs", n, "designs", static_cast<long>(records.size()));
  int computed = 0;
  const RecordFn record = [&](int id, const std::string& line) {
    if (line.empty()) return;  // stopped before it was done: computed again on resume
    DesignRecord r = ParseRecord(line);
    if (r.id != id)
      throw std::runtime_error("design record for " + std::to_string(r.id) + " sent as " +
                               std::to_string(id));
    journal.Append(line);
    records[id] = std::move(r);
    ++computed;
    progress.Set(static_cast<long>(records.size()));
    if (args.verbosity.verbose) {
      const DesignRecord& done = records[id];
      char text[160];
      std::snprintf(text, sizeof text, "swz sweep: design %d %s in %.2f s (rank %d)\n", id,
                    done.evaluation.valid ? "done" : "invalid", done.evaluation.wall_time_s, done.rank);
      progress.Say(text);
    }
  };
  RunDesigns(dispenser, evaluate, record, threads, mpi.remote());
  std::signal(SIGINT, sigint_ignored ? SIG_IGN : SIG_DFL);
  std::signal(SIGTERM, sigterm_ignored ? SIG_IGN : SIG_DFL);
  progress.Finish();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (static_cast<int>(records.size()) < n) {
    std::cout << "swz sweep: stopped after " << computed << " new designs (" << records.size() << " of " << n
              << " in " << journal.path() << "); run the same command again to resume\n";
    return g_interrupted ? 128 + g_signal : 3;
  }
  std::vector<DesignRecord> sorted;
  for (auto& [id, r] : records) sorted.push_back(r);
  WriteFileAtomically((out / "designs.csv").string(), DesignsCsv(spec, setup.designs, sorted));
  WriteFileAtomically((out / "curves.csv").string(), CurvesCsv(sorted));
  WriteFileAtomically((out / "summary.json").string(),
                      SummaryJson(setup, sorted, computed, wall_s, mpi.size(), threads).dump(2) + "\n");
  // With --quiet the files are written as ever, and nothing said of them.
  std::ostream quiet_stream(nullptr);
  std::ostream& say = quiet ? quiet_stream : std::cout;
  char line[256];
  std::snprintf(line, sizeof line, "  %d new designs in %.2f s (%.3f s per design of wall time)\n", computed,
                wall_s, computed ? wall_s / computed : 0.0);
  say << line;
  if (const int b = BestDesign(sorted); b >= 0) {
    const SwzCylinder& c = *sorted[b].evaluation.largest_volume;
    std::snprintf(line, sizeof line, "  best: design %d, cylinder %.4f deg x %.4f m (z %.4f..%.4f m)\n", b,
                  RadToDeg(c.radius_rad), c.height_m(), c.z_min_m, c.z_max_m);
    say << line << "    " << DesignLabel(spec, setup.designs[b]) << "\n";
    // The best design as URDF + SRDF (+ meshes), to run at full resolution, view, or hand on.
    const DesignParameters params = ToDesignParameters(spec, setup.designs[b]);
    const VariedDesign best = VaryDesign(setup.base, params, spec.design.run.slice.mode);
    if (best.model) {
      const fs::path urdf = out / "best_design" / ("design_" + std::to_string(b) + ".urdf");
      std::error_code ec;
      fs::create_directories(urdf.parent_path(), ec);
      WriteRobotUrdf(*best.model, urdf.string());
      say << "  best design's URDF: " << urdf.string() << "\n";
    }
  }
  // How to take a design further (its URDF + SRDF, to run at full resolution, view or hand on): the best
  // and the Pareto designs, as commands to paste.
  const std::vector<bool> front = SweepParetoFront(sorted);
  std::vector<int> ids;
  if (const int b = BestDesign(sorted); b >= 0) ids.push_back(sorted[b].id);
  for (size_t k = 0; k < sorted.size(); ++k) {
    if (front[k] && (ids.empty() || ids.front() != sorted[k].id)) ids.push_back(sorted[k].id);
  }
  if (!ids.empty()) {
    say << "  to write a design's URDF + SRDF (best" << (ids.size() > 1 ? ", then the Pareto front" : "")
        << "):\n";
  }
  for (const int id : ids) {
    say << "    swz design --sweep " << ShellQuoted(out.string()) << " --id " << id << " --out "
        << ShellQuoted("design_" + std::to_string(id) + ".urdf") << "\n";
  }
  say << "  tables: " << (out / "designs.csv").string() << ", " << (out / "curves.csv").string() << "\n";
  return 0;
}

}  // namespace

std::function<int()> AddSweepCommand(CLI::App& app) {
  auto args = std::make_shared<StudyArguments>();
  args->out_dir = "sweep";
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "The SWZ of every design of a sweep spec (JSON; docs/sweeps.md): designs.csv, curves.csv. Under "
      "mpirun the designs are shared out over the ranks; without it, over threads.");
  AddStudyOptions(cmd, args.get(), kSweepWords);
  return [args]() { return Sweep(*args); };
}

}  // namespace swz::cli
