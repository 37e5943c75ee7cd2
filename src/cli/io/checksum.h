// Checksums for the files a stopped run resumes from (slices.partial.jsonl, a sweep's journal.jsonl): each
// JSON line carries "check", a 64-bit FNV-1a of the run's identity and of the line's own content, so that
// an edited, corrupted or foreign line is refused instead of resumed. Detects accidents (a disk error, a
// half-copied folder, an editor), not tampering: FNV-1a is not cryptographic.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace swz::cli {

/// 64-bit FNV-1a of `bytes`, as 16 hex digits.
std::string Fnv1a64Hex(const std::string& bytes);
/// Fnv1a64Hex of the file's contents; "" for an empty path. @throws InputError when it cannot be read.
std::string FileFingerprint(const std::string& path);

/// `record` (a JSON object) as one line of JSON, no newline, with "check" added as its last member:
/// Fnv1a64Hex(identity + "\n" + the compact JSON of `record` without "check"). JSON objects dump with
/// sorted keys and doubles in their shortest round-trip form, so a line read back and stripped of its
/// check re-dumps to the text that was signed. @throws std::invalid_argument when `record` is no object.
std::string SignedJsonLine(nlohmann::json record, const std::string& identity);

enum class LineCheck { kVerified, kMissing, kMismatch };
/// Checks and removes the "check" of a parsed line. kMissing: `record` is no object or has no string
/// "check"; kMismatch: the content or identity differs from what was signed.
LineCheck VerifyAndStripCheck(nlohmann::json* record, const std::string& identity);

}  // namespace swz::cli
