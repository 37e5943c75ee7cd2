// SPDX-License-Identifier: BSD-3-Clause
// Whose results an output folder holds: `swz run` and `swz sweep` both write OUT/summary.json, so
// neither writes into a folder that holds the other's (docs/reliability.md, "Output targets").
#pragma once

#include <string>

namespace swz::study {

/// What the folder DIR holds, as a phrase for messages: "a run (slices.csv)", "a sweep (journal.jsonl)",
/// or "" when neither (a new or empty folder, or only other files).
std::string RunResultsIn(const std::string& dir);
std::string SweepResultsIn(const std::string& dir);

}  // namespace swz::study
