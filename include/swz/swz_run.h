// A whole safe-working-zone computation: every heave slice of a range, on several threads.
#pragma once

#include <functional>
#include <vector>

#include "swz/slice_search.h"

namespace swz {

struct RunOptions {
  double z_min_m = 0;
  double z_max_m = 0;      ///< Included when it falls on the grid up to rounding.
  double z_step_m = 5e-4;  ///< > 0.
  SliceSearchOptions slice;
  int threads = 0;         ///< 0: all hardware threads.
  /// Called from the worker threads, serialised, after each finished slice: (done, total).
  std::function<void(int, int)> progress;
};

struct RunResult {
  std::vector<SliceResult> slices;  ///< In increasing z; identical for any thread count.
  double wall_time_s = 0;
  int threads_used = 1;
  long long pose_evaluations = 0;
};

/// The heave grid z_min + k z_step, k = 0 .. floor((z_max - z_min) / z_step + 1e-9).
/// @throws InputError when a value is non-finite, the step is not positive or z_min > z_max.
std::vector<double> HeaveGrid(double z_min_m, double z_max_m, double z_step_m);

/// Computes every slice. @throws InputError for invalid options.
RunResult RunSafeWorkingZone(const RobotModel& model, const RunOptions& options);

/// Checks the slice options (positive finite step, cap in (0, 85 deg]). @throws InputError.
void ValidateSliceOptions(const SliceSearchOptions& options);

}  // namespace swz
