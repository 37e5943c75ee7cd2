// What an interrupted `swz run` keeps so that `swz run --resume DIR` can finish it: every finished slice,
// exactly (doubles as JSON numbers, which round-trip), one JSON object a line in DIR/slices.partial.jsonl,
// appended as each slice finishes. docs/reliability.md describes the files.
#pragma once

#include <cstdint>
#include <istream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swz/slice_search.h"

namespace swz::cli {

inline constexpr const char* kPartialStateFile = "slices.partial.jsonl";
inline constexpr const char* kPartialTableFile = "slices.partial.csv";

/// One slice as one line of JSON (no newline): {"index": k, "z_m": ..., ...}, every field of SliceResult.
std::string SliceStateLine(size_t index, const SliceResult& slice);

/// Reads the lines SliceStateLine wrote. `grid` is the run's heave grid: each line's index must be on it
/// and its z_m equal to grid[index] exactly; an index may appear once. A last line that does not parse is
/// ignored (the run was killed while writing it); any other bad line is an error.
/// @throws InputError naming `source` and the line.
std::map<size_t, SliceResult> ParseSliceStates(std::istream& in, const std::string& source,
                                               const std::vector<double>& grid);

/// 64-bit FNV-1a of `bytes`, as 16 hex digits: detects an edited robot file (not cryptographic).
std::string Fnv1a64Hex(const std::string& bytes);
/// Fnv1a64Hex of the file's contents; "" for an empty path. @throws InputError when it cannot be read.
std::string FileFingerprint(const std::string& path);

}  // namespace swz::cli
