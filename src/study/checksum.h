// SPDX-License-Identifier: BSD-3-Clause
// Checksums for the files a stopped run resumes from (slices.partial.jsonl, a sweep's journal.jsonl): each
// JSON line carries "check", a 64-bit FNV-1a of the run's identity and of the line's own content, so that
// an edited, corrupted or foreign line is refused instead of resumed. Detects accidents (a disk error, a
// half-copied folder, an editor), not tampering: FNV-1a is not cryptographic.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace swz {
struct RobotModel;
}

namespace swz::study {

/// 64-bit FNV-1a of `bytes`, as 16 hex digits.
std::string Fnv1a64Hex(const std::string& bytes);
/// Fnv1a64Hex of the file's contents; "" for an empty path. @throws InputError when it cannot be read.
std::string FileFingerprint(const std::string& path);

/// Fnv1a64Hex over the collision meshes the robot read (each URDF filename with its file's
/// fingerprint, sorted by filename): a run's, sweep's or solid's results depend on them as much as on the
/// URDF. "" when the robot has no collision mesh, as for state written before meshes were fingerprinted.
/// @throws InputError when a mesh can no longer be read.
std::string MeshesFingerprint(const RobotModel& model);

/// The text of a JSON object (`body`: one line, ending in '}', without "check") with "check" added as its
/// last member: Fnv1a64Hex(identity + "\n" + body), the checksum of the text as written.
/// @throws std::invalid_argument when `body` does not end in '}'.
std::string SignedLine(std::string body, const std::string& identity);
/// `record` (a JSON object, "check" dropped) as SignedLine of its compact JSON. JSON objects dump with
/// sorted keys and doubles in their shortest round-trip form, so that check also signs the compact JSON
/// of the record read back (how lines were checked before SignedLine).
/// @throws std::invalid_argument when `record` is no object.
std::string SignedJsonLine(nlohmann::json record, const std::string& identity);

enum class LineCheck { kVerified, kMissing, kMismatch };
/// Checks and removes the "check" of `record`, parsed from `line`: verified when the line ends with the
/// check as SignedLine appends it and that check signs the text before it, or when the check signs the
/// record's compact JSON without "check" (a line whose check sits among its other members). kMissing:
/// `record` is no object or has no string "check"; kMismatch: the content or identity differs from what
/// was signed.
LineCheck VerifyAndStripCheck(const std::string& line, nlohmann::json* record, const std::string& identity);

}  // namespace swz::study
