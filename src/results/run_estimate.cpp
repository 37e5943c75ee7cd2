// SPDX-License-Identifier: BSD-3-Clause
#include "swz/run_estimate.h"

#include <algorithm>
#include <thread>
#include <vector>

#include "swz/thread_limits.h"

namespace swz {

RunEstimate EstimateRun(const RobotModel& model, const RunOptions& options, int samples) {
  const std::vector<double> grid = HeaveGrid(options.z_min_m, options.z_max_m, options.z_step_m);
  std::vector<size_t> open;
  for (size_t k = 0; k < grid.size(); ++k) {
    if (options.finished.count(k) == 0) open.push_back(k);
  }
  RunOptions sample_options = options;
  sample_options.finished.clear();
  sample_options.progress = nullptr;
  sample_options.on_slice = nullptr;
  const size_t m = std::min(open.size(), static_cast<size_t>(std::max(samples, 1)));
  sample_options.only_indices.clear();
  for (size_t j = 0; j < m; ++j)
    sample_options.only_indices.push_back(open[m == 1 ? 0 : j * (open.size() - 1) / (m - 1)]);
  sample_options.only_indices.erase(
      std::unique(sample_options.only_indices.begin(), sample_options.only_indices.end()),
      sample_options.only_indices.end());
  RunEstimate estimate;
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  estimate.threads = ResolveThreadCount(options.threads);
  if (open.empty()) return estimate;
  const RunResult run = RunSafeWorkingZone(model, sample_options);
  estimate.sample_wall_time_s = run.wall_time_s;
  estimate.sample_threads_used = run.threads_used;
  // Every slice the sample computed (its blocks' slices too: RunSafeWorkingZone) is kept.
  for (size_t k = 0; k < grid.size(); ++k) {
    if (run.done[k]) estimate.sample.emplace(k, run.slices[k]);
  }
  estimate.sampled = static_cast<int>(estimate.sample.size());
  estimate.remaining = static_cast<int>(open.size()) - estimate.sampled;
  // More threads than cores do not run faster.
  const int threads = std::clamp(std::min(estimate.threads, hardware), 1, std::max(1, estimate.remaining));
  if (estimate.sampled > 0) {
    estimate.seconds = run.slice_time_s / estimate.sampled * estimate.remaining / threads;
  }
  return estimate;
}

}  // namespace swz
