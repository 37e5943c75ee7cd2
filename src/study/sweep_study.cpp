// SPDX-License-Identifier: BSD-3-Clause
// The sweep of `swz sweep` (moved from cli/sweep/cmd_sweep.cpp, which now parses, prints and maps errors).
#include "study/sweep_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "study/margin_options.h"
#include "study/output_files.h"
#include "study/output_lock.h"
#include "study/sweep_journal.h"
#include "swz/angles.h"
#include "swz/design_variation.h"
#include "swz/error.h"
#include "swz/urdf_writer.h"
#include "swz/version.h"

namespace swz::study {
namespace {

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

DesignRecord Evaluate(const SweepSetup& setup, int id, int rank) {
  DesignRecord r;
  r.id = id;
  r.rank = rank;
  r.evaluation = EvaluateDesign(
      setup.base, ToDesignParameters(setup.spec, setup.designs[static_cast<size_t>(id)]), setup.spec.design);
  return r;
}

}  // namespace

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

SweepSetup PrepareSweepStudy(SweepSpec spec, RobotModel base) {
  SweepSetup s;
  s.spec = std::move(spec);
  s.base = std::move(base);
  BindStudyToRobot(&s.spec.fingerprint, s.base, s.spec.design.run.slice.include_s3);
  s.designs = SweepDesigns(s.spec);
  CheckSweepHeaves(s);
  return s;
}

std::string EvaluateSweepPayload(const SweepSetup& setup, const std::string& payload, int rank) {
  const DesignRecord r = Evaluate(setup, std::stoi(payload), rank);
  return r.evaluation.stopped ? std::string() : RecordJson(r);  // a stopped design is not a record
}

SweepOutcome RunSweepStudy(SweepSetup setup, const StudyRunOptions& options) {
  namespace fs = std::filesystem;
  // A stop ends the designs in flight at their next pose (RunOptions::stop).
  setup.spec.design.run.stop = options.stop;
  const SweepSpec& spec = setup.spec;
  const fs::path out(options.out_dir);
  const int n = static_cast<int>(setup.designs.size());
  OutputFolderLock lock(options.out_dir, options.command, options.notes);
  ClaimStudyFolder(&lock, options.out_dir, "a sweep");  // asked once the folder is ours
  SweepJournal journal((out / "journal.jsonl").string(), spec.fingerprint, n, options.mode);
  std::map<int, DesignRecord> records = journal.finished();
  std::vector<int> pending;
  for (int id = 0; id < n; ++id) {
    if (!records.count(id)) pending.push_back(id);
  }
  const int threads = std::max(1, options.threads);
  SweepOutcome outcome;
  outcome.designs_before = records.size();
  outcome.journal_path = journal.path();
  if (options.started) options.started(records.size(), journal.path());
  if (!pending.empty()) {
    std::error_code ec;
    for (const char* stale : {"designs.csv", "curves.csv", "summary.json"}) fs::remove(out / stale, ec);
  }

  const auto start = std::chrono::steady_clock::now();
  DesignDispenser dispenser(pending, options.max_new, options.stop);
  StudyProgress* const progress = options.progress;
  if (progress) progress->Start("designs", n, "designs", static_cast<long>(records.size()));
  int& computed = outcome.computed;
  const EvaluateFn evaluate = [&](int id) { return EvaluateSweepPayload(setup, std::to_string(id), 0); };
  const RecordFn record = [&](int id, const std::string& line) {
    if (line.empty()) return;  // stopped before it was done: computed again on resume
    DesignRecord r = ParseRecord(line);
    if (r.id != id)
      throw std::runtime_error("design record for " + std::to_string(r.id) + " sent as " +
                               std::to_string(id));
    journal.Append(line);
    records[id] = std::move(r);
    ++computed;
    if (progress) progress->Set(static_cast<long>(records.size()));
    if (options.recorded) options.recorded(records[id]);
  };
  RunDesigns(dispenser, evaluate, record, threads, options.remote ? options.remote(nullptr) : nullptr,
             options.poll);
  if (progress) progress->Finish();
  outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  outcome.finished = records.size();
  if (static_cast<int>(records.size()) < n) {
    outcome.stopped = true;
    return outcome;
  }
  std::vector<DesignRecord>& sorted = outcome.records;
  for (auto& [id, r] : records) sorted.push_back(r);
  WriteFileAtomically((out / "designs.csv").string(), DesignsCsv(spec, setup.designs, sorted));
  WriteFileAtomically((out / "curves.csv").string(), CurvesCsv(sorted));
  WriteFileAtomically(
      (out / "summary.json").string(),
      SummaryJson(setup, sorted, computed, outcome.wall_s, options.ranks, threads).dump(2) + "\n");
  outcome.best = BestDesign(sorted);
  if (const int b = outcome.best; b >= 0) {
    // The best design as URDF + SRDF (+ meshes), to run at full resolution, view, or hand on.
    const DesignParameters params = ToDesignParameters(spec, setup.designs[static_cast<size_t>(b)]);
    const VariedDesign best = VaryDesign(setup.base, params, spec.design.run.slice.mode);
    if (best.model) {
      const fs::path urdf = out / "best_design" / ("design_" + std::to_string(b) + ".urdf");
      std::error_code ec;
      fs::create_directories(urdf.parent_path(), ec);
      WriteRobotUrdf(*best.model, urdf.string());
      outcome.best_urdf = urdf.string();
    }
  }
  // How to take a design further: the best and the Pareto designs.
  const std::vector<bool> front = SweepParetoFront(sorted);
  std::vector<int>& ids = outcome.designs;
  if (const int b = outcome.best; b >= 0) ids.push_back(sorted[static_cast<size_t>(b)].id);
  for (size_t k = 0; k < sorted.size(); ++k) {
    if (front[k] && (ids.empty() || ids.front() != sorted[k].id)) ids.push_back(sorted[k].id);
  }
  return outcome;
}

}  // namespace swz::study
