// SPDX-License-Identifier: BSD-3-Clause
#include "swz/run_estimate.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "swz/thread_limits.h"

namespace swz {
namespace {

using Clock = std::chrono::steady_clock;

/// The sample's blocks as they run: the sum of their times so far, each block in progress counted up to
/// now (a lower bound of the sum once they are done: RunOptions::on_block_start).
class BlockClock {
 public:
  void Started(size_t first) {
    std::lock_guard<std::mutex> lock(mutex_);
    start_[first] = Clock::now();
  }
  void Ended(size_t first) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (start_.count(first) != 0 && end_.count(first) == 0) end_[first] = Clock::now();
  }
  double SumS() {
    std::lock_guard<std::mutex> lock(mutex_);
    const Clock::time_point now = Clock::now();
    double sum = 0;
    for (const auto& [first, start] : start_) {
      const auto end = end_.find(first);
      sum += std::chrono::duration<double>((end == end_.end() ? now : end->second) - start).count();
    }
    return sum;
  }

 private:
  std::mutex mutex_;
  std::map<size_t, Clock::time_point> start_, end_;
};

}  // namespace

RunEstimate EstimateRun(const RobotModel& model, const RunOptions& options, int samples,
                        const EstimateWatch& watch) {
  const std::vector<double> grid = HeaveGrid(options.z_min_m, options.z_max_m, options.z_step_m);
  std::vector<size_t> open;
  for (size_t k = 0; k < grid.size(); ++k) {
    if (options.finished.count(k) == 0) open.push_back(k);
  }
  RunOptions sample_options = options;
  sample_options.finished.clear();
  sample_options.progress = nullptr;
  sample_options.on_slice = nullptr;
  sample_options.on_block_start = nullptr;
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
  // The sample's slices are its indices' blocks, computed whole (RunSafeWorkingZone); the open slices
  // outside them are what the estimate is for.
  const size_t block = BlockSlices(options.z_step_m, options.block_heave_m);
  std::set<size_t> sample_blocks;
  for (const size_t k : sample_options.only_indices) sample_blocks.insert(k / block * block);
  for (const size_t k0 : sample_blocks) {
    estimate.sample_slices += static_cast<int>(std::min(grid.size(), k0 + block) - k0);
  }
  for (const size_t k : open) estimate.remaining += sample_blocks.count(k / block * block) == 0;
  // More threads than cores do not run faster.
  const int threads = std::clamp(std::min(estimate.threads, hardware), 1, std::max(1, estimate.remaining));
  const auto extrapolate = [&](double sum_s, int slices) {
    return slices > 0 ? sum_s / slices * estimate.remaining / threads : 0.0;
  };
  if (watch.progress) {
    watch.progress(0, estimate.sample_slices);
    sample_options.progress = [&watch, &estimate](int done, int) {
      watch.progress(done, estimate.sample_slices);
    };
  }

  // The watch: past the limit, or on the caller's stop, the sample stops.
  BlockClock clock;
  std::atomic<bool> stop{false};
  std::atomic<bool> cut{false};
  double cut_seconds = 0;
  std::mutex watch_mutex;
  std::condition_variable sample_done;
  bool finished = false;
  std::thread watcher;
  if (std::isfinite(watch.limit_s)) {
    sample_options.stop = &stop;
    sample_options.on_block_start = [&clock](size_t first, size_t) { clock.Started(first); };
    sample_options.on_slice = [&clock, block](size_t k, const SliceResult&) {
      clock.Ended(k / block * block);
    };
    watcher = std::thread([&]() {
      std::unique_lock<std::mutex> lock(watch_mutex);
      while (!finished) {
        sample_done.wait_for(lock, std::chrono::milliseconds(10), [&finished]() { return finished; });
        if (options.stop != nullptr && options.stop->load()) stop = true;
        const double bound = extrapolate(clock.SumS(), estimate.sample_slices);
        if (!cut && bound > watch.limit_s) {
          cut_seconds = bound;
          cut = true;
          stop = true;
        }
      }
    });
  }
  RunResult run;
  try {
    run = RunSafeWorkingZone(model, sample_options);
  } catch (...) {
    if (watcher.joinable()) {
      {
        std::lock_guard<std::mutex> lock(watch_mutex);
        finished = true;
      }
      sample_done.notify_all();
      watcher.join();
    }
    throw;
  }
  if (watcher.joinable()) {
    {
      std::lock_guard<std::mutex> lock(watch_mutex);
      finished = true;
    }
    sample_done.notify_all();
    watcher.join();
  }
  estimate.sample_wall_time_s = run.wall_time_s;
  estimate.sample_threads_used = run.threads_used;
  // Every slice the sample computed (its blocks' slices too: RunSafeWorkingZone) is kept.
  for (size_t k = 0; k < grid.size(); ++k) {
    if (run.done[k]) estimate.sample.emplace(k, run.slices[k]);
  }
  estimate.sampled = static_cast<int>(estimate.sample.size());
  estimate.cut_short = cut && estimate.sampled < estimate.sample_slices;
  estimate.seconds = estimate.cut_short ? cut_seconds : extrapolate(run.slice_time_s, estimate.sampled);
  return estimate;
}

}  // namespace swz
