// SPDX-License-Identifier: BSD-3-Clause
// What an interrupted `swz run` keeps so that `swz run --resume DIR` can finish it: every finished slice,
// exactly (doubles as JSON numbers, which round-trip), one JSON object a line in DIR/slices.partial.jsonl,
// appended as each slice finishes. Each line carries a checksum of its content and of the run's identity,
// so that an edited, corrupted or foreign line is refused on resume. docs/reliability.md describes the
// files.
#pragma once

#include <cstdint>
#include <istream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/checksum.h"
#include "swz/slice_search.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies

inline constexpr const char* kPartialStateFile = "slices.partial.jsonl";
inline constexpr const char* kPartialTableFile = "slices.partial.csv";
inline constexpr const char* kPartialSummaryFile = "summary.partial.json";

/// The identity of a run: Fnv1a64Hex of its "resume" object (options, robot fingerprints). Every state
/// line's checksum covers it, so a line copied from another run's folder does not verify.
std::string RunIdentity(const nlohmann::json& resume_info);

/// One slice as one line of JSON (no newline): {"index": k, "z_m": ..., ..., "check": C}, every field of
/// SliceResult; C = Fnv1a64Hex(run_id + "\n" + the line's JSON without "check").
std::string SliceStateLine(size_t index, const SliceResult& slice, const std::string& run_id);

/// What a run's state lines must satisfy to be resumed.
struct SliceStateRules {
  std::vector<double> grid;  ///< The run's heave grid (m): an index is on it, its z_m equals grid[index].
  std::string run_id;        ///< RunIdentity of the run: the checksum must match with it.
  /// The largest bracket upper_rad - radius_rad of a radius that is not capped (IsCappedLimit: search_cap,
  /// centre_unreachable, proof_cap): the run's tolerance (cover) or angle step (scan, rays); rad.
  double max_bracket_rad = 0;
};

/// Reads the lines SliceStateLine wrote, and verifies each: its checksum, index and z on the grid (an
/// index appears once), r_s3 <= r_s2 <= r_s1, and each radius's bracket. A last line that does not parse
/// is ignored (the run was killed while writing it); any other bad line is an error.
/// @throws InputError naming `source` and the line.
std::map<size_t, SliceResult> ParseSliceStates(std::istream& in, const std::string& source,
                                               const SliceStateRules& rules);

}  // namespace swz::cli
