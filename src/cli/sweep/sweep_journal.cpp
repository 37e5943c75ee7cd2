// SPDX-License-Identifier: BSD-3-Clause
#include "cli/sweep/sweep_journal.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cli/io/checksum.h"
#include "io/input_limits.h"
#include "swz/error.h"

namespace swz::cli {
namespace {

namespace fs = std::filesystem;

std::string Header(const std::string& fingerprint, int design_count) {
  return nlohmann::json{{"swz_sweep_journal", 1}, {"fingerprint", fingerprint}, {"designs", design_count}}
      .dump();
}

}  // namespace

SweepJournal::SweepJournal(const std::string& path, const std::string& fingerprint, int design_count,
                           JournalMode mode)
    : path_(path), identity_(Header(fingerprint, design_count)) {
  std::error_code ec;
  const bool exists = fs::exists(path, ec);
  if (mode == JournalMode::kResume && !exists) throw InputError(path + ": --resume: no journal to resume");
  const std::string& header = identity_;
  if (exists && mode != JournalMode::kFresh) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot read file");
    std::string line, first;
    std::getline(in, first);
    if (first != header) {
      throw InputError(path + ": journal of another spec, robot or design count (header " + first +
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
      if (verdict == LineCheck::kMissing) throw InputError(where + "not a checksummed design record");
      if (verdict == LineCheck::kMismatch) {
        throw InputError(where +
                         "checksum mismatch: the line was edited or corrupted, or is another sweep's");
      }
      try {
        DesignRecord r = ParseRecord(j.dump());
        if (r.id < 0 || r.id >= design_count) throw std::runtime_error("design_id out of range");
        const int id = r.id;
        if (!finished_.emplace(id, std::move(r)).second) {
          throw std::runtime_error("design " + std::to_string(id) + " appears twice");
        }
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
    if (file_) {
      std::fputs((header + "\n").c_str(), file_);
      std::fflush(file_);
    }
  }
  if (!file_) throw InputError(path + ": cannot write file");
}

SweepJournal::~SweepJournal() {
  if (file_) std::fclose(file_);
}

void SweepJournal::Append(const std::string& record_line) {
  const std::string line = SignedJsonLine(nlohmann::json::parse(record_line), identity_) + "\n";
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0 ||
      ::fdatasync(::fileno(file_)) != 0) {
    throw InputError(path_ + ": write failed");
  }
}

}  // namespace swz::cli
