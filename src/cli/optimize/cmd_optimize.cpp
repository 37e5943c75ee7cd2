// SPDX-License-Identifier: BSD-3-Clause
// swz optimize SPEC.json: the best designs for a task (docs/optimize.md), searched with pagmo2's
// algorithms, every candidate's SWZ certified as `swz sweep` computes it, in batches over threads;
// journaled as they arrive (a resumed study computes no design twice), tables written at the end. The
// study itself is the library's (study/optimize_study.h); here the command line, the MPI session, the
// signals, what is printed and the exit code.
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/io/progress.h"
#include "cli/io/robot_input.h"
#include "cli/sweep/study_options.h"
#include "cli/sweep/sweep_mpi.h"
#include "study/optimize_spec.h"
#include "study/optimize_study.h"
#include "study/optimize_tables.h"
#include "study/optimizer.h"
#include "swz/error.h"
#include "swz/robot_loader.h"
#include "swz/thread_limits.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

namespace fs = std::filesystem;

/// `swz optimize`'s words for the options it shares with `swz sweep`.
constexpr StudyOptionWords kOptimizeWords{
    "Optimisation specification (JSON)",
    "journal.jsonl, evaluations.csv, pareto.csv, convergence.csv, summary.json", "study",
    "--max-evaluations"};

int Optimize(const StudyArguments& args) {
  MpiSession mpi;
  OptimizeSpec spec;
  RobotModel base;
  try {
    spec = LoadOptimizeSpec(args.spec);
    if (!OptimizerBuilt()) RunOptimizer({}, {}, {});  // says how to get pagmo2 (after the spec's own errors)
    base = LoadCommandRobot(spec.sweep.robot_path, spec.sweep.srdf_path, spec.sweep.no_srdf, args.yes);
    PrepareOptimizeStudy(&spec, base);
    CheckStudyArguments(args, kOptimizeWords);
  } catch (const InputError&) {
    if (mpi.rank() != 0) return 2;  // rank 0 says why
    throw;
  }
  if (mpi.rank() != 0) {
    // A design travels as text: its values' exact bits.
    spec.sweep.design.run.stop = StudyStopSignals::Flag();
    StudyStopSignals signals;
    signals.Install();
    mpi.Work(
        [&](const std::string& payload) { return EvaluateOptimizePayload(spec, base, payload, mpi.rank()); });
    return 0;
  }

  const fs::path out(args.out_dir);
  const int threads =
      (args.threads == -1 && mpi.size() > 1) ? 1 : ResolveThreadCount(std::max(0, args.threads));
  const bool quiet = args.verbosity.quiet;
  Progress progress(ChooseProgressMode(args.verbosity), "swz optimize");
  StudyProgressLine report(&progress);
  StudyStopSignals signals;
  StudyRunOptions options = StudyRunOptionsOf(args, "swz optimize", threads, &report, &mpi);
  options.started = [&](size_t designs_in_journal, const std::string& journal_path) {
    if (!quiet) {
      std::cout << "swz optimize: " << spec.algorithm << ", population " << spec.population << ", "
                << (spec.generations ? std::to_string(spec.generations) + " generations"
                                     : std::to_string(spec.evaluations) + " evaluations")
                << ", seed " << spec.seed << " (" << designs_in_journal << " designs already in "
                << journal_path << "), " << threads << " design thread" << (threads == 1 ? "" : "s") << "\n  "
                << SrdfUsed(base) << std::endl;
    }
    signals.Install();
  };
  const OptimizeOutcome outcome = RunOptimizeStudy(spec, base, options);
  signals.Restore();
  if (outcome.stopped) {
    std::cout << "swz optimize: stopped after " << outcome.computed << " new designs ("
              << (outcome.designs_before + static_cast<size_t>(outcome.computed)) << " in "
              << outcome.journal_path << "); run the same command again to resume\n";
    return StudyStopSignals::StoppedExitCode();
  }
  const std::vector<Evaluation>& evaluations = outcome.evaluations;
  const int best = outcome.best;
  const std::vector<int>& ids = outcome.designs;
  const double wall_s = outcome.wall_s;
  const int computed = outcome.computed;

  std::ostream quiet_stream(nullptr);
  std::ostream& say = quiet ? quiet_stream : std::cout;
  char line[256];
  std::snprintf(line, sizeof line,
                "  %zu designs evaluated, %d new in %.2f s (%.3f s per design of wall time)\n",
                evaluations.size(), computed, wall_s, computed ? wall_s / computed : 0.0);
  say << line;
  if (best >= 0) {
    say << "  best: evaluation " << best << ", " << BestText(spec, evaluations) << "\n    "
        << DesignLabel(spec, evaluations[static_cast<size_t>(best)]) << "\n";
  } else {
    say << "  no feasible design found\n";
  }
  if (!ids.empty()) {
    say << "  to write a design's URDF + SRDF (best" << (ids.size() > 1 ? ", then the Pareto front" : "")
        << "; also in " << (out / "design_commands.sh").string() << "):\n";
    const size_t shown = std::min<size_t>(ids.size(), 12);
    for (size_t k = 0; k < shown; ++k)
      say << "    " << DesignCommand(spec, evaluations[static_cast<size_t>(ids[k])]) << "\n";
    if (shown < ids.size()) say << "    ... " << ids.size() - shown << " more\n";
  }
  say << "  tables: " << (out / "evaluations.csv").string() << ", " << (out / "pareto.csv").string() << ", "
      << (out / "convergence.csv").string() << "\n";
  return 0;
}

}  // namespace

std::function<int()> AddOptimizeCommand(CLI::App& app) {
  auto args = std::make_shared<StudyArguments>();
  args->out_dir = "optimize";
  CLI::App* cmd = app.add_subcommand(
      "optimize",
      "The best designs for a task (JSON spec; docs/optimize.md): pagmo2's NSGA-II, MOEA/D, CMA-ES, SADE or "
      "DE over a sweep spec's parameters, each candidate's SWZ certified as swz sweep computes it.");
  AddStudyOptions(cmd, args.get(), kOptimizeWords);
  return [args]() { return Optimize(*args); };
}

}  // namespace swz::cli
