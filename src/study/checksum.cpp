// SPDX-License-Identifier: BSD-3-Clause
#include "study/checksum.h"

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string_view>

#include "io/file_fingerprint.h"
#include "swz/error.h"
#include "swz/robot_model.h"

namespace swz::study {
namespace {

std::string CompactJson(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

/// 64-bit FNV-1a of `bytes`, continued from `h`.
std::uint64_t Fnv1a64(std::uint64_t h, const std::string& bytes) {
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ull;
/// What precedes the check's hex digits at the end of a signed line.
constexpr char kCheckKey[] = "\"check\":\"";

std::string Hex(std::uint64_t h) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

/// The check of a record whose compact JSON (without "check") is `body`.
std::string CheckOfBody(const std::string& identity, const std::string& body) {
  return Hex(Fnv1a64(Fnv1a64(Fnv1a64(kFnvOffsetBasis, identity), "\n"), body));
}

}  // namespace

// The file fingerprints are the library's (io/file_fingerprint.h: swz::SafeZone checks a folder as swz
// path does).
std::string Fnv1a64Hex(const std::string& bytes) {
  return swz::Fnv1a64Hex(bytes);
}

std::string FileFingerprint(const std::string& path) {
  return swz::FileFingerprint(path);
}

std::string MeshesFingerprint(const RobotModel& model) {
  return swz::MeshesFingerprint(model);
}

std::string SignedLine(std::string body, const std::string& identity) {
  if (body.empty() || body.back() != '}')
    throw std::invalid_argument("SignedLine: the body is no JSON object");
  const std::string check = CheckOfBody(identity, body);
  body.pop_back();  // the closing brace: the check goes last, after the content it signs
  if (body != "{") body += ',';
  body += kCheckKey;
  body += check;
  body += "\"}";
  return body;
}

std::string SignedJsonLine(nlohmann::json record, const std::string& identity) {
  if (!record.is_object()) throw std::invalid_argument("SignedJsonLine: the record is no JSON object");
  record.erase("check");
  return SignedLine(CompactJson(record), identity);
}

LineCheck VerifyAndStripCheck(const std::string& line, nlohmann::json* record, const std::string& identity) {
  if (!record->is_object()) return LineCheck::kMissing;
  const auto check = record->find("check");
  if (check == record->end() || !check->is_string()) return LineCheck::kMissing;
  const std::string stored = check->get<std::string>();
  record->erase("check");
  // As SignedLine writes it: ...,"check":"<16 hex digits>"} signs the text before it (trailing white
  // space, as a CR a copy may add, is not part of it).
  std::string_view text = line;
  while (!text.empty() && (text.back() == '\r' || text.back() == ' ' || text.back() == '\t')) {
    text.remove_suffix(1);
  }
  const size_t suffix = sizeof kCheckKey - 1 + 16 + 2;
  if (text.size() > suffix && text.compare(text.size() - suffix, sizeof kCheckKey - 1, kCheckKey) == 0 &&
      text[text.size() - suffix - 1] == ',' && text.compare(text.size() - 2, 2, "\"}") == 0 &&
      text.compare(text.size() - 18, 16, stored) == 0 &&
      CheckOfBody(identity, std::string(text.substr(0, text.size() - suffix - 1)) + "}") == stored) {
    return LineCheck::kVerified;
  }
  return stored == CheckOfBody(identity, CompactJson(*record)) ? LineCheck::kVerified : LineCheck::kMismatch;
}

}  // namespace swz::study
