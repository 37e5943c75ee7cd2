// SPDX-License-Identifier: BSD-3-Clause
// swz sweep SPEC.json: the SWZ of every design of a spec (docs/sweeps.md), on the threads of one machine or
// on the ranks of an mpirun / srun job; results journaled as they arrive, tables written at the end. The
// sweep itself is the library's (study/sweep_study.h); here the command line, the MPI session, the
// signals, what is printed and the exit code.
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
#include "study/sweep_study.h"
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

SweepSetup Prepare(const StudyArguments& args) {
  SweepSpec spec = LoadSweepSpec(args.spec);
  RobotModel base = LoadCommandRobot(spec.robot_path, spec.srdf_path, spec.no_srdf, args.yes);
  SweepSetup s = PrepareSweepStudy(std::move(spec), std::move(base));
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

int Sweep(const StudyArguments& args) {
  MpiSession mpi;
  SweepSetup setup;
  try {
    setup = Prepare(args);
  } catch (const InputError&) {
    if (mpi.rank() != 0) return 2;  // rank 0 says why
    throw;
  }
  if (mpi.rank() != 0) {
    // A stop ends the designs in flight at their next pose (RunOptions::stop).
    setup.spec.design.run.stop = StudyStopSignals::Flag();
    mpi.Work([&](const std::string& id) { return EvaluateSweepPayload(setup, id, mpi.rank()); });
    return 0;
  }

  namespace fs = std::filesystem;
  const fs::path out(args.out_dir);
  const SweepSpec& spec = setup.spec;
  const int n = static_cast<int>(setup.designs.size());
  const int threads =
      (args.threads == -1 && mpi.size() > 1) ? 1 : ResolveThreadCount(std::max(0, args.threads));
  const bool quiet = args.verbosity.quiet;
  Progress progress(ChooseProgressMode(args.verbosity), "swz sweep");
  StudyProgressLine report(&progress);
  StudyStopSignals signals;
  StudyRunOptions options = StudyRunOptionsOf(args, "swz sweep", threads, &report, &mpi);
  options.started = [&](size_t designs_in_journal, const std::string& journal_path) {
    if (!quiet) {
      std::cout << "swz sweep: " << n << " designs (" << designs_in_journal << " already in " << journal_path
                << "), " << mpi.size() << (mpi.size() == 1 ? " rank" : " ranks") << ", " << threads
                << " design thread" << (threads == 1 ? "" : "s") << " on rank 0\n  " << SrdfUsed(setup.base)
                << "\n  " << ResolutionLine(spec.design.run) << std::endl;
    }
    // Ctrl-C or SIGTERM: the designs in flight stop at their next pose and are not journaled,
    // no design is started, and the sweep stops (a signal ignored by the caller, as nohup ignores SIGINT,
    // stays so).
    signals.Install();
  };
  if (args.verbosity.verbose) {
    options.recorded = [&](const DesignRecord& done) {
      char text[160];
      std::snprintf(text, sizeof text, "swz sweep: design %d %s in %.2f s (rank %d)\n", done.id,
                    done.evaluation.valid ? "done" : "invalid", done.evaluation.wall_time_s, done.rank);
      progress.Say(text);
    };
  }
  const SweepOutcome outcome = RunSweepStudy(setup, options);
  signals.Restore();
  if (outcome.stopped) {
    std::cout << "swz sweep: stopped after " << outcome.computed << " new designs (" << outcome.finished
              << " of " << n << " in " << outcome.journal_path << "); run the same command again to resume\n";
    return StudyStopSignals::StoppedExitCode();
  }
  const std::vector<DesignRecord>& sorted = outcome.records;
  // With --quiet the files are written as ever, and nothing said of them.
  std::ostream quiet_stream(nullptr);
  std::ostream& say = quiet ? quiet_stream : std::cout;
  char line[256];
  std::snprintf(line, sizeof line, "  %d new designs in %.2f s (%.3f s per design of wall time)\n",
                outcome.computed, outcome.wall_s, outcome.computed ? outcome.wall_s / outcome.computed : 0.0);
  say << line;
  if (const int b = outcome.best; b >= 0) {
    const SwzCylinder& c = *sorted[static_cast<size_t>(b)].evaluation.largest_volume;
    std::snprintf(line, sizeof line, "  best: design %d, cylinder %.4f deg x %.4f m (z %.4f..%.4f m)\n", b,
                  RadToDeg(c.radius_rad), c.height_m(), c.z_min_m, c.z_max_m);
    say << line << "    " << DesignLabel(spec, setup.designs[static_cast<size_t>(b)]) << "\n";
    if (!outcome.best_urdf.empty()) say << "  best design's URDF: " << outcome.best_urdf << "\n";
  }
  // How to take a design further (its URDF + SRDF, to run at full resolution, view or hand on): the best
  // and the Pareto designs, as commands to paste.
  const std::vector<int>& ids = outcome.designs;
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
