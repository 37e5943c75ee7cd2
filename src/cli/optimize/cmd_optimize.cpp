// SPDX-License-Identifier: BSD-3-Clause
// swz optimize SPEC.json: the best designs for a task (docs/optimize.md), searched with pagmo2's
// algorithms, every candidate's SWZ certified as `swz sweep` computes it, in batches over threads;
// journaled as they arrive (a resumed study computes no design twice), tables written at the end.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/io/progress.h"
#include "cli/io/robot_input.h"
#include "cli/sweep/study_options.h"
#include "cli/sweep/sweep_mpi.h"
#include "io/input_limits.h"
#include "study/checksum.h"
#include "study/folder_results.h"
#include "study/optimize_spec.h"
#include "study/optimize_tables.h"
#include "study/optimizer.h"
#include "study/output_files.h"
#include "study/output_lock.h"
#include "study/shell_words.h"
#include "study/study_journal.h"
#include "study/sweep_records.h"
#include "swz/angles.h"
#include "swz/design_variation.h"
#include "swz/error.h"
#include "swz/interference.h"
#include "swz/robot_loader.h"
#include "swz/thread_limits.h"
#include "swz/urdf_writer.h"
#include "swz/version.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// `swz optimize`'s words for the options it shares with `swz sweep`.
constexpr StudyOptionWords kOptimizeWords{
    "Optimisation specification (JSON)",
    "journal.jsonl, evaluations.csv, pareto.csv, convergence.csv, summary.json", "study",
    "--max-evaluations"};

std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};

extern "C" void OnOptimizeInterrupt(int signal_number) {
  g_signal = signal_number;
  g_interrupted = true;
  std::signal(signal_number, SIG_DFL);
}

/// Thrown through pagmo when the study stops (Ctrl-C, --max-evaluations): resumable.
struct StudyStopped {};

std::string Hex(double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(bits));
  return buf;
}

double FromHex(const std::string& text) {
  if (text.size() != 16 || text.find_first_not_of("0123456789abcdef") != std::string::npos)
    throw std::runtime_error("bad parameter bits '" + text + "'");
  const std::uint64_t bits = std::stoull(text, nullptr, 16);
  double v = 0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

std::string KeyOf(const std::vector<double>& x) {
  std::string key;
  for (double v : x) key += Hex(v);
  return key;
}

/// The study's journal (OUT/journal.jsonl, a StudyJournal): a header naming the spec's fingerprint, then
/// one checksummed line per evaluated design (its id, generation, the decision vector's exact bits and
/// its record), on disk before the next design is recorded.
class OptimizeJournal {
 public:
  OptimizeJournal(const std::string& path, const std::string& fingerprint, JournalMode mode)
      : journal_(path, json{{"swz_optimize_journal", 1}, {"fingerprint", fingerprint}}.dump(), mode,
                 JournalWords{"spec or robot", "evaluation", "study"}, [this](json j) {
                   Evaluation e;
                   e.id = j.at("evaluation_id").get<int>();
                   e.generation = j.at("generation").get<int>();
                   for (const json& bits : j.at("x")) e.x.push_back(FromHex(bits.get<std::string>()));
                   e.record = ParseRecord(j.at("record").dump());
                   const std::string key = KeyOf(e.x);
                   if (!finished_.emplace(key, std::move(e)).second)
                     throw std::runtime_error("a design appears twice");
                 }) {}

  /// The designs evaluated before this run, by KeyOf their decision vector.
  const std::map<std::string, Evaluation>& finished() const { return finished_; }
  void Append(const Evaluation& e, const std::string& record_line) {
    json bits = json::array();
    for (double v : e.x) bits.push_back(Hex(v));
    journal_.Append({{"evaluation_id", e.id},
                     {"generation", e.generation},
                     {"x", bits},
                     {"record", json::parse(record_line)}});
  }
  const std::string& path() const { return journal_.path(); }

 private:
  std::map<std::string, Evaluation> finished_;  // before journal_: filled while it opens
  StudyJournal journal_;
};

int Optimize(const StudyArguments& args) {
  MpiSession mpi;
  OptimizeSpec spec;
  RobotModel base;
  try {
    spec = LoadOptimizeSpec(args.spec);
    if (!OptimizerBuilt()) RunOptimizer({}, {}, {});  // says how to get pagmo2 (after the spec's own errors)
    base = LoadCommandRobot(spec.sweep.robot_path, spec.sweep.srdf_path, spec.sweep.no_srdf, args.yes);
    if (const std::string meshes = MeshesFingerprint(base); !meshes.empty())
      spec.fingerprint = Fnv1a64Hex(spec.fingerprint + " meshes " + meshes);
    if (spec.sweep.design.run.slice.include_s3) CheckCollisionGeometry(base);
    CheckStudyArguments(args, kOptimizeWords);
  } catch (const InputError&) {
    if (mpi.rank() != 0) return 2;  // rank 0 says why
    throw;
  }
  spec.sweep.design.run.stop = &g_interrupted;
  // Design `id` (its values) computed; a worker rank's id is 0 (rank 0 knows it).
  const auto evaluate_values = [&](int id, const std::vector<double>& values) {
    DesignRecord r;
    r.id = id;
    r.rank = mpi.rank();
    SweepDesign d;
    d.values = values;
    r.evaluation = EvaluateDesign(base, ToDesignParameters(spec.sweep, d), spec.sweep.design);
    return r.evaluation.stopped ? std::string() : RecordJson(r);
  };
  if (mpi.rank() != 0) {
    // A design travels as text: its values' exact bits (KeyOf).
    std::signal(SIGINT, OnOptimizeInterrupt);
    std::signal(SIGTERM, OnOptimizeInterrupt);
    mpi.Work([&](const std::string& payload) {
      std::vector<double> values;
      for (size_t k = 0; k + 16 <= payload.size(); k += 16) values.push_back(FromHex(payload.substr(k, 16)));
      return evaluate_values(0, values);
    });
    return 0;
  }

  const fs::path out(args.out_dir);
  OutputFolderLock lock(args.out_dir, "swz optimize", &std::cerr);
  if (const std::string held = RunResultsIn(args.out_dir); !held.empty()) {
    throw InputError("--out: " + args.out_dir + " holds " + held +
                     ", whose summary.json a study would replace; choose another folder");
  }
  lock.WriteHolder();
  OptimizeJournal journal(
      (out / "journal.jsonl").string(), spec.fingerprint,
      args.fresh ? JournalMode::kFresh : (args.resume ? JournalMode::kResume : JournalMode::kAuto));
  std::error_code ec;
  for (const char* stale :
       {"evaluations.csv", "pareto.csv", "convergence.csv", "summary.json", "design_commands.sh"})
    fs::remove(out / stale, ec);
  const int threads =
      (args.threads == -1 && mpi.size() > 1) ? 1 : ResolveThreadCount(std::max(0, args.threads));
  const bool quiet = args.verbosity.quiet;
  if (!quiet) {
    std::cout << "swz optimize: " << spec.algorithm << ", population " << spec.population << ", "
              << (spec.generations ? std::to_string(spec.generations) + " generations"
                                   : std::to_string(spec.evaluations) + " evaluations")
              << ", seed " << spec.seed << " (" << journal.finished().size() << " designs already in "
              << journal.path() << "), " << threads << " design thread" << (threads == 1 ? "" : "s") << "\n  "
              << SrdfUsed(base) << std::endl;
  }

  std::vector<Evaluation> evaluations;  // by id
  std::vector<ConvergenceRow> convergence;
  int computed = 0;
  Progress progress(ChooseProgressMode(args.verbosity), "swz optimize");
  const long budget =
      spec.evaluations ? spec.evaluations : static_cast<long>(spec.population) * (spec.generations + 1);
  const auto start = std::chrono::steady_clock::now();
  const bool sigint_ignored = std::signal(SIGINT, OnOptimizeInterrupt) == SIG_IGN;
  if (sigint_ignored) std::signal(SIGINT, SIG_IGN);
  const bool sigterm_ignored = std::signal(SIGTERM, OnOptimizeInterrupt) == SIG_IGN;
  if (sigterm_ignored) std::signal(SIGTERM, SIG_IGN);
  int max_new = args.max_new;

  // The fitness of a batch: from the journal, or computed over the threads (the sweep's machinery).
  const BatchFitness batch = [&](const std::vector<std::vector<double>>& xs, int generation) {
    std::vector<int> todo;  // indices into `evaluations` to compute
    std::vector<int> ids;
    for (const std::vector<double>& x : xs) {
      Evaluation e;
      e.id = static_cast<int>(evaluations.size());
      e.generation = generation;
      e.x = x;
      e.values = DesignValues(spec, x);
      const auto it = journal.finished().find(KeyOf(x));
      if (it != journal.finished().end()) {
        if (it->second.id != e.id || it->second.generation != generation) {
          throw InputError(journal.path() + ": evaluation " + std::to_string(it->second.id) +
                           " is not this study's (swz changed since?); pass --fresh to start over");
        }
        e.record = it->second.record;
        e.done = true;
      } else {
        todo.push_back(e.id);
      }
      ids.push_back(e.id);
      evaluations.push_back(std::move(e));
    }
    if (!todo.empty()) {
      if (args.max_new > 0 && max_new <= 0) throw StudyStopped{};
      DesignDispenser dispenser(todo, args.max_new > 0 ? max_new : 0, &g_interrupted);
      const EvaluateFn evaluate = [&](int id) {
        return evaluate_values(id, evaluations[static_cast<size_t>(id)].values);
      };
      const PayloadFn payload = [&](int id) { return KeyOf(evaluations[static_cast<size_t>(id)].values); };
      const RecordFn record = [&](int id, const std::string& line) {
        if (line.empty()) return;
        Evaluation& e = evaluations[static_cast<size_t>(id)];
        e.record = ParseRecord(line);
        e.record.id = id;
        journal.Append(e, RecordJson(e.record));
        e.done = true;
        ++computed;
        --max_new;
        progress.Add();
      };
      RunDesigns(dispenser, evaluate, record, threads, mpi.remote(&payload));
      for (const int id : todo) {
        if (!evaluations[static_cast<size_t>(id)].done) throw StudyStopped{};
      }
    }
    std::vector<std::vector<double>> fitness;
    for (const int id : ids) {
      Evaluation& e = evaluations[static_cast<size_t>(id)];
      e.objectives = EvaluateObjectives(spec, base, e.values, e.record.evaluation);
      fitness.push_back(Fitness(spec, e.objectives));
    }
    return fitness;
  };
  const GenerationDone done = [&](int generation, long evaluated) {
    convergence.push_back(ConvergenceAt(spec, evaluations, generation));
    const bool more = spec.generations ? generation < spec.generations : evaluated < spec.evaluations;
    if (more) {  // the next generation's line: "generation 3, best cylinder_volume_deg2_m 1214.75 (maximize),
                 // ..."
      const std::string best = BestText(spec, evaluations);
      progress.Start(
          "generation " + std::to_string(generation + 1) + (best.empty() ? "" : ", best " + best) + ",",
          budget, "evaluations", evaluated);
      progress.Set(evaluated);
    }
    return more;
  };
  progress.Start("generation 0 (the initial population),", budget, "evaluations", static_cast<long>(0));
  bool stopped = false;
  try {
    OptimizerSettings settings;
    settings.algorithm = spec.algorithm;
    settings.population = spec.population;
    settings.seed = spec.seed;
    settings.objectives = static_cast<int>(spec.objectives.size());
    for (const int j : spec.varied) {
      settings.lower.push_back(spec.sweep.parameters[static_cast<size_t>(j)].min);
      settings.upper.push_back(spec.sweep.parameters[static_cast<size_t>(j)].max);
    }
    RunOptimizer(settings, batch, done);
  } catch (const StudyStopped&) {
    stopped = true;
  }
  std::signal(SIGINT, sigint_ignored ? SIG_IGN : SIG_DFL);
  std::signal(SIGTERM, sigterm_ignored ? SIG_IGN : SIG_DFL);
  progress.Finish();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (stopped) {
    std::cout << "swz optimize: stopped after " << computed << " new designs ("
              << (journal.finished().size() + computed) << " in " << journal.path()
              << "); run the same command again to resume\n";
    return g_interrupted ? 128 + g_signal : 3;
  }
  const std::vector<bool> front = ParetoOf(spec, evaluations);
  const int best = BestOf(spec, evaluations);
  WriteFileAtomically((out / "evaluations.csv").string(), EvaluationsCsv(spec, evaluations, front));
  WriteFileAtomically((out / "pareto.csv").string(), ParetoCsv(spec, evaluations, front));
  WriteFileAtomically((out / "convergence.csv").string(), ConvergenceCsv(spec, convergence));
  std::vector<int> ids;
  if (best >= 0) ids.push_back(best);
  for (const int id : ParetoOrder(spec, evaluations, front)) {
    if (id != best) ids.push_back(id);
  }
  std::string commands = "#!/bin/sh\n# swz optimize " + ShellQuoted(args.spec) +
                         ": the URDF + SRDF of the best design, then of each design on the Pareto front\n";
  for (const int id : ids) commands += DesignCommand(spec, evaluations[static_cast<size_t>(id)]) + "\n";
  WriteFileAtomically((out / "design_commands.sh").string(), commands);
  json summary = SummaryJson(spec, base, evaluations, front, best, convergence);
  summary["spec"] = fs::absolute(spec.sweep.spec_path).lexically_normal().string();
  summary["timings"] = {{"this_run_wall_s", wall_s},
                        {"this_run_evaluations", computed},
                        {"ranks", mpi.size()},
                        {"threads_rank0", threads},
                        {"design_s_mean", MeanDesignSeconds(evaluations)}};
  WriteFileAtomically((out / "summary.json").string(), summary.dump(2) + "\n");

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
