// SPDX-License-Identifier: BSD-3-Clause
#include "cli/run/long_run_guard.h"

#include <cstdio>

#include "swz/error.h"

namespace swz::cli {

std::string Duration(double seconds) {
  char text[64];
  if (seconds < 120) {
    std::snprintf(text, sizeof text, "%.0f s", seconds);
  } else if (seconds < 7200) {
    std::snprintf(text, sizeof text, "%.0f min", seconds / 60);
  } else {
    std::snprintf(text, sizeof text, "%.1f h", seconds / 3600);
  }
  return text;
}

void CheckLongRun(const std::string& command, const LongRunEstimate& estimate, double max_s, bool yes) {
  if (!(estimate.seconds > max_s) || yes) return;
  char from[160];
  if (estimate.cut_short) {
    std::snprintf(from, sizeof from, "timing stopped after %s, %d of %d sample slices done",
                  Duration(estimate.timed_s).c_str(), estimate.sampled, estimate.sample_slices);
  } else {
    std::snprintf(from, sizeof from, "from %d timed slices", estimate.sampled);
  }
  char line[400];
  std::snprintf(line, sizeof line,
                "%s: estimated %s%s for %d more slices on %d threads (%s), above %s; give --yes to run it "
                "anyway, or a coarser --z-step / --angle-step",
                command.c_str(), estimate.cut_short ? "over " : "", Duration(estimate.seconds).c_str(),
                estimate.remaining, estimate.threads, from, Duration(max_s).c_str());
  throw InputError(line);
}

}  // namespace swz::cli
