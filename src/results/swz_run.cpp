// SPDX-License-Identifier: BSD-3-Clause
#include "swz/swz_run.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>

#include "common/parallel_for.h"
#include "search/prover_searches.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/thread_limits.h"

namespace swz {

std::vector<double> HeaveGrid(double z_min_m, double z_max_m, double z_step_m) {
  if (!std::isfinite(z_min_m)) throw OptionValueError(kQuantityZMin, "must be finite");
  if (!std::isfinite(z_max_m)) throw OptionValueError(kQuantityZMax, "must be finite");
  if (!std::isfinite(z_step_m) || z_step_m <= 0) {
    std::ostringstream msg;
    msg << "must be a positive length, got " << z_step_m << " m";
    throw OptionValueError(kQuantityZStep, msg.str());
  }
  if (z_min_m > z_max_m) {
    std::ostringstream msg;
    msg << "must be at most the largest heave (" << z_min_m << " m > " << z_max_m << " m)";
    throw OptionValueError(kQuantityZMin, msg.str());
  }
  const double count = std::floor((z_max_m - z_min_m) / z_step_m + 1e-9) + 1;
  if (count > kMaxSlices) throw OptionValueError(kQuantityZStep, "more than 10^7 slices requested");
  std::vector<double> grid(static_cast<size_t>(count));
  for (size_t k = 0; k < grid.size(); ++k) grid[k] = z_min_m + static_cast<double>(k) * z_step_m;
  return grid;
}

HeaveReach ReachableHeaves(const RobotModel& model) {
  Eigen::Vector3d centroid_P = Eigen::Vector3d::Zero();
  for (const LegModel& leg : model.legs) centroid_P += leg.X_PlatformSocket.translation() / 3.0;
  const double reach_m = model.active_length_m + model.passive_length_m + centroid_P.norm();
  return {model.base_joint_height_m - reach_m, model.base_joint_height_m + reach_m};
}

void CheckHeaveRange(const RobotModel& model, double z_min_m, double z_max_m) {
  const HeaveReach reach = ReachableHeaves(model);
  auto check = [&](const char* quantity, double z_m) {
    if (!std::isfinite(z_m)) throw OptionValueError(quantity, "must be finite");
    // Within a nanometre of the bound: l + r as written (1.475) and as summed (0.7 + 0.775) may differ.
    if (z_m >= reach.lowest_m - kHeaveReachSlackM && z_m <= reach.highest_m + kHeaveReachSlackM) return;
    std::ostringstream msg;
    msg << z_m << " m is beyond the robot's reach (l + r = " << model.active_length_m + model.passive_length_m
        << " m: no pose is reachable outside z " << reach.lowest_m << ".." << reach.highest_m
        << " m; a length without a unit is in metres)";
    throw OptionValueError(quantity, msg.str());
  };
  check(kQuantityZMin, z_min_m);
  check(kQuantityZMax, z_max_m);
}

void ValidateSliceOptions(const SliceSearchOptions& options) {
  if (!std::isfinite(options.angle_step_rad) || options.angle_step_rad <= 0) {
    throw OptionValueError(kQuantityAngleStep, "must be a positive angle");
  }
  if (options.angle_step_rad > kMaxAngleStepRad) {
    throw OptionValueError(kQuantityAngleStep,
                           "must be at most " +
                               std::to_string(static_cast<int>(std::lround(RadToDeg(kMaxAngleStepRad)))) +
                               " deg");
  }
  if (options.angle_step_rad < kMinAngleStepRad) {
    throw OptionValueError(kQuantityAngleStep, "must be at least 0.001 deg: finer steps only cost time");
  }
  if (!(options.max_radius_rad > 0 && options.max_radius_rad <= kPi)) {
    throw OptionValueError(kQuantityMaxRadius, "must be in (0, 180] deg");
  }
  if (!(options.tolerance_rad > 0 && options.tolerance_rad <= kMaxToleranceRad)) {
    throw OptionValueError(kQuantityTolerance, "must be in (0, 1] deg");
  }
  if (options.tolerance_rad < kMinToleranceRad) {
    throw OptionValueError(kQuantityTolerance,
                           "must be at least 1e-9 rad (5.7e-8 deg): finer brackets are "
                           "below what the margins resolve");
  }
  if (!(options.cover_sectors >= kMinCoverSectors && options.cover_sectors <= kMaxCoverSectors)) {
    throw OptionValueError(kQuantityCoverSectors, "must be a whole number in [" +
                                                      std::to_string(kMinCoverSectors) + ", " +
                                                      std::to_string(kMaxCoverSectors) + "], got " +
                                                      std::to_string(options.cover_sectors));
  }
  ValidateMargins(options.clearance_margin_m, options.joint_margin_rad);
  ValidateSingularityMargin(options.singularity_margin);
  if (options.joint_margin_rad > 0 && !options.joint_limits) {
    throw OptionValueError(kQuantityJointMargin, "needs the joint limits (not with --ignore-joint-limits)");
  }
}

void ValidateMargins(double clearance_margin_m, double joint_margin_rad) {
  if (!(clearance_margin_m >= 0 && clearance_margin_m <= kMaxClearanceMarginM)) {
    throw OptionValueError(kQuantityClearanceMargin, "must be a length in [0, 1] m");
  }
  if (!(joint_margin_rad >= 0 && joint_margin_rad <= kMaxJointMarginRad)) {
    throw OptionValueError(kQuantityJointMargin, "must be an angle in [0, 90] deg");
  }
}

void CheckJointMarginFits(const RobotModel& model, double joint_margin_rad) {
  if (!(joint_margin_rad > 0)) return;
  auto refuse = [&](const std::string& joint, double room_rad, const char* what) {
    std::ostringstream msg;
    msg << RadToDeg(joint_margin_rad) << " deg is not below " << what << " of " << joint << " ("
        << RadToDeg(room_rad) << " deg): no pose can hold it";
    throw OptionValueError(kQuantityJointMargin, msg.str());
  };
  for (const LegModel& leg : model.legs) {
    for (const RevoluteJointModel* joint : {&leg.active, &leg.passive}) {
      if (!joint->has_limits || !(joint->upper_rad - joint->lower_rad < 2 * kPi)) continue;
      const double half_rad = 0.5 * (joint->upper_rad - joint->lower_rad);
      if (joint_margin_rad >= half_rad) refuse(joint->name, half_rad, "half the range");
    }
    if (leg.ball_max_tilt_rad < kPi && joint_margin_rad >= leg.ball_max_tilt_rad)
      refuse(leg.socket_link, leg.ball_max_tilt_rad, "the cone's half-angle");
  }
}

void ValidateSingularityMargin(double singularity_margin) {
  if (!(singularity_margin >= 0 && singularity_margin < kMaxSingularityMargin)) {
    throw OptionValueError(kQuantitySingularityMargin, "must be a number in [0, 1) (dimensionless)");
  }
}

size_t BlockSlices(double z_step_m, double block_heave_m) {
  if (!(z_step_m > 0) || !(block_heave_m > 0)) return 1;
  return static_cast<size_t>(
      std::clamp(std::lround(std::min(block_heave_m, kMaxBlockHeaveM) / z_step_m), 1L, kMaxBlockSlices));
}

void ValidateBlockHeave(double block_heave_m) {
  if (!(block_heave_m >= 0 && block_heave_m <= kMaxBlockHeaveM)) {
    std::ostringstream msg;
    msg << "must be a length in [0, " << kMaxBlockHeaveM << "] m, got " << block_heave_m << " m";
    throw OptionValueError(kQuantityBlockHeave, msg.str());
  }
}

RunResult RunSafeWorkingZone(const RobotModel& model, const RunOptions& options) {
  ValidateSliceOptions(options.slice);
  ValidateBlockHeave(options.block_heave_m);
  const std::vector<double> grid = HeaveGrid(options.z_min_m, options.z_max_m, options.z_step_m);
  RunResult result;
  result.slices.resize(grid.size());
  result.done.assign(grid.size(), false);
  for (const auto& [k, slice] : options.finished) {
    if (k >= grid.size()) throw InputError("finished slice " + std::to_string(k) + " is off the heave grid");
    result.slices[k] = slice;
    result.done[k] = true;
  }
  const std::vector<bool> finished = result.done;  // read-only while the workers run
  std::vector<bool> wanted(grid.size(), options.only_indices.empty());
  for (const size_t k : options.only_indices) {
    if (k >= grid.size()) throw InputError("slice " + std::to_string(k) + " is off the heave grid");
    wanted[k] = true;
  }
  // The work is done in blocks of neighbouring slices (SearchBlock), fixed by the grid alone, and always
  // computed whole: a slice's result depends only on its block, whichever thread computes it, whatever was
  // asked or finished before. A block's slices that are neither finished nor asked are kept too.
  const size_t block = BlockSlices(options.z_step_m, options.block_heave_m);
  std::vector<size_t> todo;  // first slices of the blocks to compute
  for (size_t k0 = 0; k0 < grid.size(); k0 += block) {
    for (size_t k = k0; k < std::min(grid.size(), k0 + block); ++k) {
      if (wanted[k] && !finished[k]) {
        todo.push_back(k0);
        break;
      }
    }
  }
  CheckThreadCount(options.threads, "threads");
  const int threads =
      std::min(ResolveThreadCount(options.threads), std::max(1, static_cast<int>(todo.size())));
  result.threads_used = threads;
  const auto start = std::chrono::steady_clock::now();
  std::optional<PlatformSpeedTable> own_speeds;
  if (options.speeds == nullptr && !todo.empty()) own_speeds.emplace(model);
  const PlatformSpeedTable* speeds =
      options.speeds != nullptr ? options.speeds : (own_speeds ? &*own_speeds : nullptr);
  int done = static_cast<int>(options.finished.size());
  std::mutex progress_mutex;
  // The first exception of any worker (a callback's, or a bug) stops the others and is rethrown by
  // ParallelFor once every thread is joined. A stop request leaves the blocks not yet started, and the
  // evaluators abandon the blocks in hand at their next pose (SearchStopped): those are computed again
  // on resume.
  PoseCheckOptions check = PoseCheckOptionsFor(options.slice);
  check.stop = options.stop;
  try {
    ParallelFor(
        static_cast<int>(todo.size()), threads,
        // One evaluator (and so one collision model) per thread, for every block it computes.
        [&]() { return PoseEvaluator(model, check, speeds); },
        [&](PoseEvaluator& evaluator, int t) {
          const size_t k0 = todo[static_cast<size_t>(t)], k1 = std::min(grid.size(), k0 + block);
          if (options.on_block_start) options.on_block_start(k0, k1);
          const auto block_start = std::chrono::steady_clock::now();
          std::vector<SliceResult> slices =
              SearchBlock(evaluator,
                          std::vector<double>(grid.begin() + static_cast<std::ptrdiff_t>(k0),
                                              grid.begin() + static_cast<std::ptrdiff_t>(k1)),
                          options.slice);
          const double seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - block_start).count();
          if (options.on_slice) {
            for (size_t k = k0; k < k1; ++k) {
              if (!finished[k]) options.on_slice(k, slices[k - k0]);
            }
          }
          std::lock_guard<std::mutex> lock(progress_mutex);
          const double per_slice_s = seconds / static_cast<double>(k1 - k0);
          for (size_t k = k0; k < k1; ++k) {
            if (finished[k]) continue;  // finished before: kept as it is
            result.slices[k] = std::move(slices[k - k0]);
            result.done[k] = true;
            result.slice_time_s += per_slice_s;
            ++result.computed;
            ++done;
            if (options.progress) options.progress(done, static_cast<int>(grid.size()));
          }
        },
        [&]() { return options.stop != nullptr && options.stop->load(); });
  } catch (const SearchStopped&) {
    // Stopped: the blocks finished are kept (result.done), the others are not.
  }
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.complete = std::all_of(result.done.begin(), result.done.end(), [](bool d) { return d; });
  for (size_t k = 0; k < grid.size(); ++k) {
    if (result.done[k]) result.pose_evaluations += result.slices[k].pose_evaluations;
  }
  return result;
}

}  // namespace swz
