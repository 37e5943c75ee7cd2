// SPDX-License-Identifier: BSD-3-Clause
// The study of `swz optimize` (moved from cli/optimize/cmd_optimize.cpp, which now parses, prints and maps
// errors): the journal, the batches over the runner, pagmo2's search, the tables.
#include "study/optimize_study.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "study/checksum.h"
#include "study/folder_results.h"
#include "study/optimizer.h"
#include "study/output_files.h"
#include "study/output_lock.h"
#include "study/shell_words.h"
#include "study/sweep_records.h"
#include "swz/design_variation.h"
#include "swz/error.h"
#include "swz/interference.h"

namespace swz::study {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// Thrown through pagmo when the study stops (the stop flag, the cap on new designs): resumable.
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

/// Design `id` (its values) computed on rank `rank`.
std::string EvaluateValues(const OptimizeSpec& spec, const RobotModel& base, int id, int rank,
                           const std::vector<double>& values) {
  DesignRecord r;
  r.id = id;
  r.rank = rank;
  SweepDesign d;
  d.values = values;
  r.evaluation = EvaluateDesign(base, ToDesignParameters(spec.sweep, d), spec.sweep.design);
  return r.evaluation.stopped ? std::string() : RecordJson(r);
}

}  // namespace

void BindStudyToRobot(std::string* fingerprint, const RobotModel& base, bool include_s3) {
  if (const std::string meshes = MeshesFingerprint(base); !meshes.empty())
    *fingerprint = Fnv1a64Hex(*fingerprint + " meshes " + meshes);
  if (include_s3) CheckCollisionGeometry(base);
}

void ClaimStudyFolder(OutputFolderLock* lock, const std::string& dir, const char* study) {
  if (const std::string held = RunResultsIn(dir); !held.empty()) {
    throw InputError("--out: " + dir + " holds " + held + ", whose summary.json " + study +
                     " would replace; choose another folder");
  }
  lock->WriteHolder();
}

void PrepareOptimizeStudy(OptimizeSpec* spec, const RobotModel& base) {
  BindStudyToRobot(&spec->fingerprint, base, spec->sweep.design.run.slice.include_s3);
}

std::string EvaluateOptimizePayload(const OptimizeSpec& spec, const RobotModel& base,
                                    const std::string& payload, int rank) {
  std::vector<double> values;
  for (size_t k = 0; k + 16 <= payload.size(); k += 16) values.push_back(FromHex(payload.substr(k, 16)));
  return EvaluateValues(spec, base, 0, rank, values);
}

OptimizeOutcome RunOptimizeStudy(OptimizeSpec spec, const RobotModel& base, const StudyRunOptions& options) {
  if (!OptimizerBuilt()) RunOptimizer({}, {}, {});  // says how to get pagmo2
  spec.sweep.design.run.stop = options.stop;
  const fs::path out(options.out_dir);
  OutputFolderLock lock(options.out_dir, options.command, options.notes);
  ClaimStudyFolder(&lock, options.out_dir, "a study");
  OptimizeJournal journal((out / "journal.jsonl").string(), spec.fingerprint, options.mode);
  std::error_code ec;
  for (const char* stale :
       {"evaluations.csv", "pareto.csv", "convergence.csv", "summary.json", "design_commands.sh"})
    fs::remove(out / stale, ec);
  const int threads = std::max(1, options.threads);
  OptimizeOutcome outcome;
  outcome.designs_before = journal.finished().size();
  outcome.journal_path = journal.path();
  if (options.started) options.started(outcome.designs_before, journal.path());

  std::vector<Evaluation>& evaluations = outcome.evaluations;  // by id
  std::vector<ConvergenceRow> convergence;
  int& computed = outcome.computed;
  StudyProgress* const progress = options.progress;
  const long budget =
      spec.evaluations ? spec.evaluations : static_cast<long>(spec.population) * (spec.generations + 1);
  const auto start = std::chrono::steady_clock::now();
  int max_new = options.max_new;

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
      if (options.max_new > 0 && max_new <= 0) throw StudyStopped{};
      DesignDispenser dispenser(todo, options.max_new > 0 ? max_new : 0, options.stop);
      const EvaluateFn evaluate = [&](int id) {
        return EvaluateValues(spec, base, id, 0, evaluations[static_cast<size_t>(id)].values);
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
        if (progress) progress->Add();
      };
      RunDesigns(dispenser, evaluate, record, threads, options.remote ? options.remote(&payload) : nullptr,
                 options.poll);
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
    if (more && progress) {  // the next generation's line: "generation 3, best cylinder_volume_deg2_m
                             // 1214.75 (maximize), ..."
      const std::string best = BestText(spec, evaluations);
      progress->Start(
          "generation " + std::to_string(generation + 1) + (best.empty() ? "" : ", best " + best) + ",",
          budget, "evaluations", evaluated);
      progress->Set(evaluated);
    }
    return more;
  };
  if (progress) progress->Start("generation 0 (the initial population),", budget, "evaluations", 0);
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
    outcome.stopped = true;
  }
  if (progress) progress->Finish();
  outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (outcome.stopped) return outcome;

  const std::vector<bool> front = ParetoOf(spec, evaluations);
  outcome.best = BestOf(spec, evaluations);
  WriteFileAtomically((out / "evaluations.csv").string(), EvaluationsCsv(spec, evaluations, front));
  WriteFileAtomically((out / "pareto.csv").string(), ParetoCsv(spec, evaluations, front));
  WriteFileAtomically((out / "convergence.csv").string(), ConvergenceCsv(spec, convergence));
  std::vector<int>& ids = outcome.designs;
  if (outcome.best >= 0) ids.push_back(outcome.best);
  for (const int id : ParetoOrder(spec, evaluations, front)) {
    if (id != outcome.best) ids.push_back(id);
  }
  std::string commands = "#!/bin/sh\n# " + options.command + " " + ShellQuoted(options.spec_argument) +
                         ": the URDF + SRDF of the best design, then of each design on the Pareto front\n";
  for (const int id : ids) commands += DesignCommand(spec, evaluations[static_cast<size_t>(id)]) + "\n";
  WriteFileAtomically((out / "design_commands.sh").string(), commands);
  json summary = SummaryJson(spec, base, evaluations, front, outcome.best, convergence);
  summary["spec"] = fs::absolute(spec.sweep.spec_path).lexically_normal().string();
  summary["timings"] = {{"this_run_wall_s", outcome.wall_s},
                        {"this_run_evaluations", computed},
                        {"ranks", options.ranks},
                        {"threads_rank0", threads},
                        {"design_s_mean", MeanDesignSeconds(evaluations)}};
  WriteFileAtomically((out / "summary.json").string(), summary.dump(2) + "\n");
  return outcome;
}

}  // namespace swz::study
