// SPDX-License-Identifier: BSD-3-Clause
// How long a run will take, from a few timed slices, before committing to it (issue 7: a resolution that
// would run for days says so first).
#pragma once

#include <cstddef>
#include <map>

#include "swz/swz_run.h"

namespace swz {

struct RunEstimate {
  double seconds = 0;             ///< Estimated wall time of the slices still to compute after the sample, s.
  int sampled = 0;                ///< Slices timed.
  int remaining = 0;              ///< Slices left after the sample.
  int threads = 1;                ///< Threads the estimate assumes.
  double sample_wall_time_s = 0;  ///< Wall time spent computing the sample, s.
  int sample_threads_used = 0;    ///< Threads that computed the sample (0: nothing sampled).
  /// The sampled slices' results (grid index -> result): give them to the run as RunOptions::finished so
  /// that the estimate costs nothing extra.
  std::map<size_t, SliceResult> sample;
};

/// Computes up to `samples` slices spread evenly over the grid slices not in options.finished (the first,
/// the last and evenly between, by grid index), on the run's threads, and extrapolates:
/// seconds = (sum of the sampled slices' own times / sampled) * remaining / threads.
/// Honours options.stop. @throws InputError for invalid options.
RunEstimate EstimateRun(const RobotModel& model, const RunOptions& options, int samples = 6);

}  // namespace swz
