// The sweep's append-only journal (OUT/journal.jsonl): a header line naming the spec's fingerprint and
// design count, then one line per finished design (a DesignRecord), flushed to disk as it arrives. A
// stopped sweep resumes from it; a truncated last line (a kill mid-write) is dropped.
#pragma once

#include <cstdio>
#include <map>
#include <string>

#include "cli/sweep/sweep_records.h"

namespace swz::cli {

enum class JournalMode {
  kAuto,    ///< Resume when the journal exists (it must be this spec's), else start one.
  kResume,  ///< The journal must exist.
  kFresh,   ///< Discard an existing journal.
};

class SweepJournal {
 public:
  /// Opens or creates `path`. @throws InputError naming the file when it belongs to another spec or
  /// design count, is malformed before its last line, or (kResume) does not exist.
  SweepJournal(const std::string& path, const std::string& fingerprint, int design_count, JournalMode mode);
  ~SweepJournal();
  SweepJournal(const SweepJournal&) = delete;
  SweepJournal& operator=(const SweepJournal&) = delete;

  /// The designs finished before this run, by id.
  const std::map<int, DesignRecord>& finished() const { return finished_; }
  /// Appends one record line (RecordJson) and flushes it to disk. @throws InputError on a write error.
  void Append(const std::string& record_line);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::map<int, DesignRecord> finished_;
};

}  // namespace swz::cli
