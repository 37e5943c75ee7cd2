// SPDX-License-Identifier: BSD-3-Clause
#include "study/folder_results.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace swz::study {
namespace {

namespace fs = std::filesystem;

bool Exists(const fs::path& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

/// True when DIR/summary.json has the top-level key `key` (as `"key":`), read as text: the summary is
/// never parsed here, so a broken one is only not recognised.
bool SummaryHasKey(const std::string& dir, const char* key) {
  std::ifstream in(fs::path(dir) / "summary.json", std::ios::binary);
  if (!in) return false;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str().find("\n  \"" + std::string(key) + "\":") != std::string::npos;
}

}  // namespace

std::string RunResultsIn(const std::string& dir) {
  for (const char* file : {"slices.csv", "summary.partial.json", "slices.partial.jsonl"}) {
    if (Exists(fs::path(dir) / file)) return std::string("a run (") + file + ")";
  }
  if (SummaryHasKey(dir, "table") || SummaryHasKey(dir, "resume")) return "a run (summary.json)";
  return "";
}

std::string SweepResultsIn(const std::string& dir) {
  if (Exists(fs::path(dir) / "journal.jsonl")) return "a sweep (journal.jsonl)";
  if (SummaryHasKey(dir, "spec")) return "a sweep (summary.json)";
  return "";
}

}  // namespace swz::study
