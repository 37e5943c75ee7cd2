// SPDX-License-Identifier: BSD-3-Clause
// A whole optimisation study (docs/optimize.md) into an output folder, as a library call: `swz optimize`
// and Python's swz.optimize both run it. The folder is locked, the journal opened (resumed or fresh), the
// candidates pagmo2 asks for computed in batches over threads (and, under the CLI's MPI session, other
// ranks: a RemoteWorkers), each journaled as it arrives, and the tables written at the end
// (evaluations.csv, pareto.csv, convergence.csv, design_commands.sh, summary.json). Nothing is printed:
// the caller is told what happens (StudyProgress, StudyRunOptions::started) and gets the outcome.
#pragma once

#include <atomic>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "study/optimize_spec.h"
#include "study/optimize_tables.h"
#include "study/output_lock.h"
#include "study/study_journal.h"
#include "study/sweep_records.h"
#include "study/sweep_runner.h"
#include "swz/robot_model.h"

namespace swz::study {

/// What a running study reports (the CLI's progress line): all on the study's thread but Add.
class StudyProgress {
 public:
  virtual ~StudyProgress() = default;
  /// A stage of `total` items starts ("generation 1, best ...,"), `done_before` of them done.
  virtual void Start(const std::string& stage, long total, const std::string& unit, long done_before) = 0;
  /// One more item done.
  virtual void Add() = 0;
  /// The items done, as a total.
  virtual void Set(long done) = 0;
  /// The study's computing ends.
  virtual void Finish() = 0;
};

/// How a study runs (the CLI's flags and MPI session map onto it).
struct StudyRunOptions {
  std::string out_dir;
  std::string command = "swz optimize";  ///< The folder lock's holder and design_commands.sh's header.
  std::string spec_argument;             ///< The spec's path as given (design_commands.sh's header).
  int threads = 1;                       ///< Local design threads (already resolved: at least 1).
  JournalMode mode = JournalMode::kAuto;
  int max_new = 0;  ///< New designs at most (0: no limit), then the study stops (resumable).
  /// Set from anywhere (a signal handler): the study stops after the designs in flight (resumable).
  const std::atomic<bool>* stop = nullptr;
  /// Called on the study's thread every 200 ms at most while designs compute (e.g. to check for Ctrl-C
  /// and set `stop`); may throw, which ends the study as an error of the design's record would.
  std::function<void()> poll;
  /// Called once the journal is open, before any design is computed: the designs already in it.
  std::function<void(size_t designs_in_journal, const std::string& journal_path)> started;
  StudyProgress* progress = nullptr;
  /// A sweep's: called on the study's thread with each design recorded (swz sweep --verbose's line).
  std::function<void(const DesignRecord& record)> recorded;
  std::ostream* notes = nullptr;  ///< The folder lock's one-line notes (a stale lock taken over).
  /// The other ranks (the CLI's MpiSession::remote), given the payload of a design; nullptr: none.
  std::function<RemoteWorkers*(const PayloadFn* payload)> remote;
  int ranks = 1;  ///< summary.json's timings.ranks.
};

/// What a study ended with. When `stopped` (the stop flag, the cap on new designs), the tables were not
/// written and the study resumes from the journal.
struct OptimizeOutcome {
  bool stopped = false;
  size_t designs_before = 0;  ///< In the journal before this run.
  int computed = 0;           ///< New designs this run.
  std::string journal_path;
  double wall_s = 0;
  std::vector<Evaluation> evaluations;  ///< By id (complete unless stopped).
  int best = -1;                        ///< BestOf; -1: no feasible design.
  std::vector<int> designs;  ///< design_commands.sh's designs: the best, then the rest of the front.
};

/// Both studies' (optimisation and sweep): `fingerprint` (a spec's: its URDF and SRDF) joined by the
/// robot's collision meshes', so that an edited mesh makes a journal of another study; with S3
/// (`include_s3`) the collision geometry checked. @throws InputError.
void BindStudyToRobot(std::string* fingerprint, const RobotModel& base, bool include_s3);

/// Both studies': the folder `lock` holds is the study's to write once it holds no run's results (a run
/// writes summary.json too), then the lock names this process. `study` ("a study", "a sweep") for the
/// message. @throws InputError.
void ClaimStudyFolder(OutputFolderLock* lock, const std::string& dir, const char* study);

/// Completes a spec loaded with LoadOptimizeSpec for its robot `base`: the meshes' fingerprint joins the
/// spec's, and with S3 the collision geometry is checked. @throws InputError.
void PrepareOptimizeStudy(OptimizeSpec* spec, const RobotModel& base);

/// Runs the study of `spec` (PrepareOptimizeStudy'd) on `base` into options.out_dir.
/// @throws InputError (one line: the folder, the journal, a design not this study's, pagmo2 missing).
OptimizeOutcome RunOptimizeStudy(OptimizeSpec spec, const RobotModel& base, const StudyRunOptions& options);

/// A worker rank's side: the record line (RecordJson) of the design whose payload (its parameters' exact
/// bits, as RunOptimizeStudy sends it) is `payload`; "" when stopped (spec.sweep.design.run.stop).
std::string EvaluateOptimizePayload(const OptimizeSpec& spec, const RobotModel& base,
                                    const std::string& payload, int rank);

}  // namespace swz::study
