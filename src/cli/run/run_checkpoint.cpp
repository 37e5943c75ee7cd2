// SPDX-License-Identifier: BSD-3-Clause
#include "cli/run/run_checkpoint.h"

#include <filesystem>
#include <sstream>

#include "cli/run/run_state.h"
#include "io/input_limits.h"
#include "study/output_files.h"
#include "swz/error.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

namespace fs = std::filesystem;

std::string InDir(const std::string& dir, const char* file) {
  return (fs::path(dir) / file).string();
}

}  // namespace

RunCheckpoint::RunCheckpoint(const std::string& dir, const nlohmann::json& resume, size_t total_slices,
                             const std::map<size_t, SliceResult>& finished)
    : dir_(dir),
      state_path_(InDir(dir, kPartialStateFile)),
      table_path_(InDir(dir, kPartialTableFile)),
      summary_path_(InDir(dir, kPartialSummaryFile)),
      run_id_(RunIdentity(resume)) {
  summary_ = {{"complete", false},    {"slices_total", total_slices}, {"slices_done", finished.size()},
              {"state", state_path_}, {"partial_table", nullptr},     {"resume", resume}};
  std::string state;
  for (const auto& [k, slice] : finished) state += SliceStateLine(k, slice, run_id_) + "\n";
  WriteFileAtomically(state_path_, state);
  WriteFileAtomically(summary_path_, summary_.dump(2) + "\n");
  std::error_code ec;
  fs::remove(table_path_, ec);
  state_.open(state_path_, std::ios::app | std::ios::binary);
  if (!state_) throw InputError(state_path_ + ": cannot append to file");
}

void RunCheckpoint::Append(size_t index, const SliceResult& slice) {
  const std::string line = SliceStateLine(index, slice, run_id_) + '\n';
  const std::lock_guard<std::mutex> lock(state_mutex_);
  state_ << line;
  state_.flush();
  if (!state_) throw InputError(state_path_ + ": write failed (disk full?)");
}

std::string RunCheckpoint::WritePartial(const RunResult& run, bool with_s3) {
  state_.close();
  RunResult done_only;
  for (size_t k = 0; k < run.slices.size(); ++k) {
    if (run.done[k]) done_only.slices.push_back(run.slices[k]);
  }
  WriteFileAtomically(table_path_, SliceTableCsv(done_only, with_s3));
  summary_["slices_done"] = done_only.slices.size();
  summary_["partial_table"] = table_path_;
  WriteFileAtomically(summary_path_, summary_.dump(2) + "\n");
  return table_path_;
}

void RunCheckpoint::Finish() {
  state_.close();
  std::error_code ec;
  fs::remove(state_path_, ec);
  fs::remove(table_path_, ec);
  fs::remove(summary_path_, ec);
}

std::string ResumeSummaryPath(const std::string& dir) {
  const std::string partial = InDir(dir, kPartialSummaryFile);
  std::error_code ec;
  return fs::exists(partial, ec) ? partial : InDir(dir, "summary.json");
}

nlohmann::json ReadResumeInfo(const std::string& dir) {
  const std::string path = ResumeSummaryPath(dir);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(dir + ": no resumable run (" + path + " cannot be read)");
  CheckFileSize(path, kJsonLimits);
  std::ostringstream text;
  text << in.rdbuf();
  CheckJsonLimits(text.str(), path, kJsonLimits);
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception&) {
    throw InputError(path + ": not valid JSON; no resumable run in " + dir);
  }
  const bool incomplete = summary.is_object() && summary.contains("complete") &&
                          summary["complete"].is_boolean() && !summary["complete"].get<bool>();
  if (!incomplete) {
    throw InputError(dir + ": no resumable run (" + fs::path(path).filename().string() +
                     " does not describe an interrupted run)");
  }
  const auto resume = summary.find("resume");
  if (resume == summary.end() || !resume->is_object()) throw InputError(path + ": no \"resume\" object");
  return *resume;
}

std::map<size_t, SliceResult> ReadFinishedSlices(const std::string& dir, const SliceStateRules& rules) {
  const std::string path = InDir(dir, kPartialStateFile);
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  return ParseSliceStates(in, path, rules);
}

}  // namespace swz::cli
