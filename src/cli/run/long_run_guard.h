// SPDX-License-Identifier: BSD-3-Clause
// The long-run guard of swz run and swz boundary: a computation estimated (from a few timed slices)
// above --max-estimate seconds (default an hour) is refused unless --yes is given; without --yes the timing
// stops as soon as the estimate is sure to exceed the limit (EstimateWatch), so that the refusal is quick.
#pragma once

#include <string>

namespace swz::cli {

/// What the guard was told: the estimate and where it came from.
struct LongRunEstimate {
  double seconds = 0;  ///< Estimated time for the slices not yet computed.
  int remaining = 0;   ///< Slices not yet computed.
  int threads = 1;     ///< Threads the estimate assumes.
  int sampled = 0;     ///< Slices timed.
  /// The timing stopped early (RunEstimate::cut_short): `seconds` is a lower bound, found after
  /// `timed_s` seconds with `sampled` of `sample_slices` slices done.
  bool cut_short = false;
  int sample_slices = 0;
  double timed_s = 0;
};

/// "40 s", "12 min", "3.2 h".
std::string Duration(double seconds);

/// Refuses (InputError "COMMAND: estimated T for N more slices on K threads (from S timed slices), above
/// LIMIT; give --yes ...") an estimate above `max_s` seconds, unless `yes`. A cut-short estimate says
/// "estimated over T ... (timing stopped after X s, S of N sample slices done)".
void CheckLongRun(const std::string& command, const LongRunEstimate& estimate, double max_s, bool yes);

}  // namespace swz::cli
