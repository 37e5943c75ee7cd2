// SPDX-License-Identifier: BSD-3-Clause
// How long a run will take, from a few timed slices, before committing to it (issue 7: a resolution that
// would run for days says so first; issue 36: and says so at once, not after minutes of timing).
#pragma once

#include <cmath>
#include <cstddef>
#include <functional>
#include <map>

#include "swz/swz_run.h"

namespace swz {

struct RunEstimate {
  double seconds = 0;     ///< Estimated wall time of the slices still to compute after the sample, s (when
                          ///< cut_short: a lower bound of that estimate, already above the limit).
  int sampled = 0;        ///< Slices timed (when cut_short: those finished before the timing stopped).
  int sample_slices = 0;  ///< Slices the sample would time (its blocks' slices, finished or not).
  int remaining = 0;      ///< Slices left after the sample.
  int threads = 1;        ///< Threads the estimate assumes.
  double sample_wall_time_s = 0;  ///< Wall time spent computing the sample, s.
  int sample_threads_used = 0;    ///< Threads that computed the sample (0: nothing sampled).
  /// The timing stopped before the sample was done: the time already spent on it made the estimate exceed
  /// EstimateWatch::limit_s whatever the rest of the sample would take.
  bool cut_short = false;
  /// The sampled slices' results (grid index -> result): give them to the run as RunOptions::finished so
  /// that the estimate costs nothing extra.
  std::map<size_t, SliceResult> sample;
};

/// What EstimateRun reports as it goes, and when it may stop early.
struct EstimateWatch {
  /// Once the sample's blocks have run long enough for the estimate to exceed this (s), whatever the rest
  /// of the sample would take, the timing stops (RunEstimate::cut_short): a run estimated at hours is
  /// refused in about limit_s * sample slices / remaining slices, not after its whole sample.
  double limit_s = HUGE_VAL;
  /// (sample slices done, sample slices): as RunOptions::progress, counting the sample alone; first
  /// called with 0 done, on the calling thread, before the sample starts.
  std::function<void(int, int)> progress;
};

/// Computes up to `samples` slices spread evenly over the grid slices not in options.finished (the first,
/// the last and evenly between, by grid index), each with its block (RunSafeWorkingZone), on the run's
/// threads, and extrapolates: seconds = (sum of the sampled slices' own times / sampled) * remaining /
/// threads (at most the cores). While the sample runs, the same sum with each block in progress counted
/// at its time so far is a lower bound of it: past watch.limit_s the sample stops and that bound is the
/// estimate (cut_short). Honours options.stop. @throws InputError for invalid options.
RunEstimate EstimateRun(const RobotModel& model, const RunOptions& options, int samples = 6,
                        const EstimateWatch& watch = {});

}  // namespace swz
