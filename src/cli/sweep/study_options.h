// SPDX-License-Identifier: BSD-3-Clause
// The command line shared by the design studies, `swz sweep` and `swz optimize`: the spec, the output
// folder, threads, resume / fresh, the cap on new designs, --yes and the verbosity flags.
#pragma once

#include <atomic>
#include <string>

#include "cli/io/progress.h"
#include "study/optimize_study.h"

namespace CLI {
class App;
}

namespace swz::cli {

struct StudyArguments {
  std::string spec;
  std::string out_dir;
  int threads = -1;  // -1: all cores on a single rank, 1 on rank 0 of a multi-rank job
  bool resume = false;
  bool fresh = false;
  int max_new = 0;      ///< --max-designs / --max-evaluations: new designs at most (0: no limit)
  bool yes = false;     ///< --yes: load large meshes
  Verbosity verbosity;  ///< --quiet, --verbose, --progress (rank 0 alone prints)
};

/// What a command calls its spec, its folder's files, itself and its cap.
struct StudyOptionWords {
  const char* spec;          ///< e.g. "Sweep specification (JSON)"
  const char* out_files;     ///< e.g. "journal.jsonl, designs.csv, curves.csv, summary.json"
  const char* study;         ///< e.g. "sweep"
  const char* max_new_flag;  ///< e.g. "--max-designs"
};

/// Registers the options on `cmd`, filling `args` (whose out_dir is the default folder).
void AddStudyOptions(CLI::App* cmd, StudyArguments* args, const StudyOptionWords& words);

/// The checks that need no file: --out not empty, --threads, the cap not negative, --resume without
/// --fresh. @throws InputError.
void CheckStudyArguments(const StudyArguments& args, const StudyOptionWords& words);

/// The progress line (cli/io/progress.h) as a study reports it.
class StudyProgressLine : public study::StudyProgress {
 public:
  explicit StudyProgressLine(Progress* progress) : progress_(progress) {}
  void Start(const std::string& stage, long total, const std::string& unit, long done_before) override {
    progress_->Start(stage, total, unit, done_before);
  }
  void Add() override { progress_->Add(); }
  void Set(long done) override { progress_->Set(done); }
  void Finish() override { progress_->Finish(); }

 private:
  Progress* progress_;
};

/// Ctrl-C and SIGTERM during a study: the designs in flight stop at their next pose and are not
/// journaled, no design is started, and the study stops (resumable). The flag is the process's own (one
/// study per process); a second signal stops at once.
class StudyStopSignals {
 public:
  /// The flag a signal sets (RunOptions::stop, StudyRunOptions::stop).
  static const std::atomic<bool>* Flag();
  /// Installs the handler for SIGINT and SIGTERM; a signal the caller ignores (as nohup ignores SIGINT)
  /// stays ignored.
  void Install();
  /// Puts back what Install replaced.
  void Restore();
  /// Whether a signal stopped the study.
  static bool Interrupted();
  /// A stopped study's exit code: 128 + the signal, or 3 when its cap stopped it.
  static int StoppedExitCode();

 private:
  bool sigint_ignored_ = false, sigterm_ignored_ = false;
};

class MpiSession;

/// What `args` ask of a study run by `command` ("swz sweep", "swz optimize") on `threads` local
/// threads, reporting to `progress`, with the other ranks of `mpi`, stopped by StudyStopSignals.
study::StudyRunOptions StudyRunOptionsOf(const StudyArguments& args, const char* command, int threads,
                                         study::StudyProgress* progress, MpiSession* mpi);

}  // namespace swz::cli
