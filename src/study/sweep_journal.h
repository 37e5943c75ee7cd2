// SPDX-License-Identifier: BSD-3-Clause
// The sweep's append-only journal (OUT/journal.jsonl, a StudyJournal): a header line naming the spec's
// fingerprint and design count, then one line per finished design (a DesignRecord), written to disk as it
// arrives, with a checksum of its content and of the header (study/checksum.h). A stopped sweep resumes
// from it; a truncated last line (a kill mid-write) is dropped; an edited, corrupted or foreign line is
// refused.
#pragma once

#include <map>
#include <string>

#include "study/study_journal.h"
#include "study/sweep_records.h"

namespace swz::study {

class SweepJournal {
 public:
  /// Opens or creates `path`. @throws InputError naming the file and line when it belongs to another spec
  /// or design count, a complete line does not verify or is no record of this sweep (id out of range or
  /// twice), or (kResume) the file does not exist.
  SweepJournal(const std::string& path, const std::string& fingerprint, int design_count, JournalMode mode);

  /// The designs finished before this run, by id.
  const std::map<int, DesignRecord>& finished() const { return finished_; }
  /// Appends one record line (RecordJson), checksummed, and flushes it to disk.
  /// @throws InputError on a write error.
  void Append(const std::string& record_line);
  const std::string& path() const { return journal_.path(); }

 private:
  std::map<int, DesignRecord> finished_;  // before journal_: filled while it opens
  StudyJournal journal_;
};

}  // namespace swz::study
