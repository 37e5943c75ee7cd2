// SPDX-License-Identifier: BSD-3-Clause
#include "study/sweep_journal.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

namespace swz::study {
namespace {

std::string Header(const std::string& fingerprint, int design_count) {
  return nlohmann::json{{"swz_sweep_journal", 1}, {"fingerprint", fingerprint}, {"designs", design_count}}
      .dump();
}

}  // namespace

SweepJournal::SweepJournal(const std::string& path, const std::string& fingerprint, int design_count,
                           JournalMode mode)
    : journal_(path, Header(fingerprint, design_count), mode,
               JournalWords{"spec, robot or design count", "design record", "sweep"},
               [this, design_count](nlohmann::json j) {
                 DesignRecord r = ParseRecord(j.dump());
                 if (r.id < 0 || r.id >= design_count) throw std::runtime_error("design_id out of range");
                 const int id = r.id;
                 if (!finished_.emplace(id, std::move(r)).second) {
                   throw std::runtime_error("design " + std::to_string(id) + " appears twice");
                 }
               }) {}

void SweepJournal::Append(const std::string& record_line) {
  journal_.Append(nlohmann::json::parse(record_line));
}

}  // namespace swz::study
