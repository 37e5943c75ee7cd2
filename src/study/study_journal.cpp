// SPDX-License-Identifier: BSD-3-Clause
#include "study/study_journal.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/input_limits.h"
#include "study/checksum.h"
#include "swz/error.h"

namespace swz::study {
namespace {

namespace fs = std::filesystem;

/// Writes `text` and makes it durable: the stdio buffer flushed, then the file's data on disk.
bool WriteDurably(std::FILE* file, const std::string& text) {
  return std::fwrite(text.data(), 1, text.size(), file) == text.size() && std::fflush(file) == 0 &&
         ::fdatasync(::fileno(file)) == 0;
}

}  // namespace

StudyJournal::StudyJournal(const std::string& path, const std::string& header, JournalMode mode,
                           const JournalWords& words, const ReadFn& read)
    : path_(path), header_(header) {
  std::error_code ec;
  const bool exists = fs::exists(path, ec);
  if (mode == JournalMode::kResume && !exists) throw InputError(path + ": --resume: no journal to resume");
  if (exists && mode != JournalMode::kFresh) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot read file");
    std::string line, first;
    std::getline(in, first);
    if (first != header) {
      throw InputError(path + ": journal of another " + words.mismatch + " (header " + first +
                       "); pass --fresh to discard it, or choose another --out");
    }
    std::streamoff good_end = in.tellg();
    int line_number = 1;
    while (std::getline(in, line)) {
      ++line_number;
      if (in.eof()) break;  // a last line without its newline was cut short by a kill: dropped
      const std::string where = path + ":" + std::to_string(line_number) + ": ";
      CheckJsonLimits(line, path + ":" + std::to_string(line_number), kJsonLimits);
      nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
      const LineCheck verdict = VerifyAndStripCheck(line, &j, header);
      if (verdict == LineCheck::kMissing) throw InputError(where + "not a checksummed " + words.record);
      if (verdict == LineCheck::kMismatch) {
        throw InputError(where + "checksum mismatch: the line was edited or corrupted, or is another " +
                         words.owner + "'s");
      }
      try {
        read(std::move(j));
      } catch (const std::exception& e) {
        throw InputError(where + e.what());
      }
      good_end = in.tellg();
    }
    in.close();
    fs::resize_file(path, static_cast<std::uintmax_t>(good_end), ec);
    if (ec) throw InputError(path + ": cannot truncate the unfinished last line: " + ec.message());
    file_ = std::fopen(path.c_str(), "ab");
  } else {
    if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path(), ec);
    file_ = std::fopen(path.c_str(), "wb");
    if (file_ && !WriteDurably(file_, header + "\n")) {
      std::fclose(file_);
      file_ = nullptr;
    }
  }
  if (!file_) throw InputError(path + ": cannot write file");
}

StudyJournal::~StudyJournal() {
  if (file_) std::fclose(file_);
}

void StudyJournal::Append(const nlohmann::json& record) {
  if (!WriteDurably(file_, SignedJsonLine(record, header_) + "\n"))
    throw InputError(path_ + ": write failed");
}

}  // namespace swz::study
