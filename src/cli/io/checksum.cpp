#include "cli/io/checksum.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "swz/error.h"

namespace swz::cli {
namespace {

std::string CompactJson(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string Check(const nlohmann::json& record, const std::string& identity) {
  return Fnv1a64Hex(identity + "\n" + CompactJson(record));
}

}  // namespace

std::string Fnv1a64Hex(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::string FileFingerprint(const std::string& path) {
  if (path.empty()) return "";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read file");
  std::ostringstream text;
  text << in.rdbuf();
  return Fnv1a64Hex(text.str());
}

std::string SignedJsonLine(nlohmann::json record, const std::string& identity) {
  record.erase("check");
  const std::string check = Check(record, identity);
  record["check"] = check;
  return CompactJson(record);
}

LineCheck VerifyAndStripCheck(nlohmann::json* record, const std::string& identity) {
  if (!record->is_object()) return LineCheck::kMissing;
  const auto check = record->find("check");
  if (check == record->end() || !check->is_string()) return LineCheck::kMissing;
  const std::string stored = check->get<std::string>();
  record->erase("check");
  return stored == Check(*record, identity) ? LineCheck::kVerified : LineCheck::kMismatch;
}

}  // namespace swz::cli
