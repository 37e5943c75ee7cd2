// SPDX-License-Identifier: BSD-3-Clause
// The long-run guard of swz run and swz boundary: a computation estimated (from a few timed slices)
// above --max-estimate seconds (default an hour) is refused unless --yes is given.
#pragma once

#include <string>

namespace swz::cli {

/// What the guard was told: the estimate and where it came from.
struct LongRunEstimate {
  double seconds = 0;  ///< Estimated time for the slices not yet computed.
  int remaining = 0;   ///< Slices not yet computed.
  int threads = 1;     ///< Threads the estimate assumes.
  int sampled = 0;     ///< Slices timed.
};

/// "40 s", "12 min", "3.2 h".
std::string Duration(double seconds);

/// Refuses (InputError "COMMAND: estimated T for N more slices on K threads (from S timed slices), above
/// LIMIT; give --yes ...") an estimate above `max_s` seconds, unless `yes`.
void CheckLongRun(const std::string& command, const LongRunEstimate& estimate, double max_s, bool yes);

}  // namespace swz::cli
