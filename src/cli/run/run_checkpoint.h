// SPDX-License-Identifier: BSD-3-Clause
// The files of a `swz run` that has not finished, in its output folder DIR (docs/reliability.md):
//   summary.partial.json  from the start: {"complete": false, "resume": {the options, the robot's
//                         fingerprints, ...}}; removed once the full summary.json is written
//   slices.partial.jsonl  every finished slice, exactly (run_state.h), one line appended as each finishes
//   slices.partial.csv    after an interruption: the finished slices as a table (slices.csv's columns)
// A finished run's slices.csv and summary.json stay as they are until the new run replaces them, complete.
#pragma once

#include <fstream>
#include <map>
#include <mutex>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/run/run_state.h"
#include "swz/swz_run.h"

namespace swz::cli {

class RunCheckpoint {
 public:
  /// Writes summary.partial.json (incomplete, `resume` under "resume") and slices.partial.jsonl with
  /// `finished` (both atomically), removes DIR/slices.partial.csv, then opens the state for appending.
  /// @throws InputError when DIR cannot be written.
  RunCheckpoint(const std::string& dir, const nlohmann::json& resume, size_t total_slices,
                const std::map<size_t, SliceResult>& finished);

  /// Appends one finished slice and flushes. Safe to call from several threads at once (as
  /// RunOptions::on_slice is): the line is made before the file is locked.
  void Append(size_t index, const SliceResult& slice);
  /// After a stop: DIR/slices.partial.csv (the done slices) and summary.partial.json with the count done.
  /// Returns the partial table's path.
  std::string WritePartial(const RunResult& run, bool with_s3);
  /// After completion, once slices.csv and summary.json are written: removes the partial files.
  void Finish();

 private:
  std::string dir_, state_path_, table_path_, summary_path_;
  std::string run_id_;  ///< RunIdentity(resume): what each state line's checksum covers.
  nlohmann::json summary_;
  std::mutex state_mutex_;  ///< Guards state_.
  std::ofstream state_;
};

/// The incomplete run's summary in DIR: summary.partial.json, or summary.json when there is none (a run
/// interrupted before 2026-12-24 marked summary.json itself).
std::string ResumeSummaryPath(const std::string& dir);
/// The "resume" object of ResumeSummaryPath(dir), for `swz run --resume DIR`.
/// @throws InputError (one line) when DIR holds no resumable run: no or unreadable summary, a
///         complete run, or no "resume" object.
nlohmann::json ReadResumeInfo(const std::string& dir);
/// The finished slices in DIR/slices.partial.jsonl (none when the file is missing), verified against
/// `rules` (run_state.h). @throws InputError for a bad record, naming the file and line.
std::map<size_t, SliceResult> ReadFinishedSlices(const std::string& dir, const SliceStateRules& rules);

}  // namespace swz::cli
