// SPDX-License-Identifier: BSD-3-Clause
// The append-only journal of a design study (swz sweep's and swz optimize's OUT/journal.jsonl): a header
// line naming what the study is (its spec's fingerprint, ...), then one JSON line per finished design
// with a checksum of its content and of the header (study/checksum.h), written to disk (fdatasync)
// before Append returns, so that a design recorded survives a crash or a power cut. A stopped study
// resumes from it: a last line without its newline (torn by a kill or a crash mid-write) is dropped and
// cut off; an edited, corrupted or foreign line is refused.
#pragma once

#include <cstdio>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace swz::study {

enum class JournalMode {
  kAuto,    ///< Resume when the journal exists (it must be this study's), else start one.
  kResume,  ///< The journal must exist.
  kFresh,   ///< Discard an existing journal.
};

/// The words of a journal's errors: "journal of another <mismatch>", "not a checksummed <record>",
/// "... or is another <owner>'s".
struct JournalWords {
  const char* mismatch;  ///< e.g. "spec or robot"
  const char* record;    ///< e.g. "design record"
  const char* owner;     ///< e.g. "sweep"
};

class StudyJournal {
 public:
  /// Called with each verified line of an existing journal (the checksum stripped); throws (any
  /// std::exception) to refuse it, the message then named after the file and line.
  using ReadFn = std::function<void(nlohmann::json record)>;

  /// Opens or creates `path` whose first line is `header`. @throws InputError naming the file (and line)
  /// when the header differs, a complete line does not verify or `read` refuses it, or (kResume) the
  /// file does not exist.
  StudyJournal(const std::string& path, const std::string& header, JournalMode mode,
               const JournalWords& words, const ReadFn& read);
  ~StudyJournal();
  StudyJournal(const StudyJournal&) = delete;
  StudyJournal& operator=(const StudyJournal&) = delete;

  /// Appends `record` as one checksummed line and writes it to disk (fflush + fdatasync).
  /// @throws InputError on a write error.
  void Append(const nlohmann::json& record);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string header_;  ///< The header line: what each record's checksum covers besides the record.
  std::FILE* file_ = nullptr;
};

}  // namespace swz::study
