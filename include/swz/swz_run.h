// SPDX-License-Identifier: BSD-3-Clause
// A whole safe-working-zone computation: every heave slice of a range, on several threads; a run can be
// stopped between slices and continued from the slices it finished.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <map>
#include <vector>

#include "swz/slice_search.h"

namespace swz {

/// The heave length of a block of slices searched together (RunOptions::block_heave_m, BlockSlices):
/// the default, and the largest accepted (m).
inline constexpr double kBlockHeaveM = 0.008;
inline constexpr double kMaxBlockHeaveM = 1.0;

struct RunOptions {
  double z_min_m = 0;
  double z_max_m = 0;      ///< Included when it falls on the grid up to rounding.
  double z_step_m = 5e-4;  ///< > 0.
  /// The heave length of a block of slices searched together (BlockSlices; m, in [0, kMaxBlockHeaveM]):
  /// the default suits the paper's 0.5 mm step (blocks of 16 slices) and gives blocks of one slice at
  /// steps of 16 mm and more; design studies at coarse steps take longer blocks (kDesignBlockHeaveM,
  /// design_evaluation.h). Part of what a run's numbers depend on, as the tolerance is.
  double block_heave_m = kBlockHeaveM;
  SliceSearchOptions slice;
  int threads = 0;  ///< 0: all hardware threads.
  /// Called from the worker threads, serialised, after each finished slice: (done, total), counting the
  /// slices in `finished`.
  std::function<void(int, int)> progress;
  /// Called from the worker threads after each slice computed by this call, before it counts as done
  /// (and before its progress call): (grid index, result). Not called for the slices in `finished`.
  /// Calls from different threads may run at the same time: the callee serialises what they share (a
  /// file, say), so that its slow part (encoding a slice) need not hold up the other threads.
  std::function<void(size_t, const SliceResult&)> on_slice;
  /// Called from a worker thread as it starts a block of slices [first, last) (its search; the time the
  /// block adds to RunResult::slice_time_s runs from here, and ends before the block's on_slice calls):
  /// to watch a run's cost while it goes (EstimateRun's limit). Calls may run at the same time.
  std::function<void(size_t first, size_t last)> on_block_start;
  /// When set and true, workers take no new block of slices and abandon the blocks in progress at their
  /// next pose (PoseCheckOptions::stop): the run stops early with RunResult::complete false, keeping the
  /// blocks finished. Safe to set from a signal handler (lock-free atomic).
  const std::atomic<bool>* stop = nullptr;
  /// Slices already computed for this grid and these options (grid index -> result), e.g. by an
  /// interrupted run or by EstimateRun's sample: kept as they are, not recomputed.
  std::map<size_t, SliceResult> finished;
  /// When non-empty, only these grid indices are computed (in addition to `finished`).
  std::vector<size_t> only_indices;
  /// The robot's speed table (slice_search.h), when the caller has one already (e.g. shared by EstimateRun
  /// and the run); null: built by the run. Must belong to the same model.
  const PlatformSpeedTable* speeds = nullptr;
};

struct RunResult {
  std::vector<SliceResult> slices;  ///< One per grid slice, in increasing z; identical for any thread count.
  std::vector<bool> done;           ///< done[k]: slices[k] holds a result (computed or from `finished`).
  bool complete = false;            ///< Every grid slice is done.
  double wall_time_s = 0;
  double slice_time_s = 0;  ///< Sum over the slices computed by this call of their own time.
  int threads_used = 1;
  int computed = 0;                ///< Slices computed by this call.
  long long pose_evaluations = 0;  ///< Over the done slices.
};

/// The names of the run's quantities in OptionValueError (the command line maps them to its flags).
inline constexpr const char* kQuantityZMin = "smallest heave";
inline constexpr const char* kQuantityZMax = "largest heave";
inline constexpr const char* kQuantityZStep = "heave step";
inline constexpr const char* kQuantityAngleStep = "angle step";
inline constexpr const char* kQuantityMaxRadius = "search cap";
inline constexpr const char* kQuantityTolerance = "certified bracket";
inline constexpr const char* kQuantityClearanceMargin = "clearance margin";
inline constexpr const char* kQuantityJointMargin = "joint margin";
inline constexpr const char* kQuantitySingularityMargin = "singularity margin";
inline constexpr const char* kQuantityBlockHeave = "block heave";
inline constexpr const char* kQuantityCoverSectors = "first cover sectors";
/// The most slices a run may have.
inline constexpr double kMaxSlices = 1e7;

/// The heave grid z_min + k z_step, k = 0 .. floor((z_max - z_min) / z_step + 1e-9).
/// @throws OptionValueError when a value is non-finite, the step is not positive, z_min > z_max, or the
///         grid has more than kMaxSlices slices.
std::vector<double> HeaveGrid(double z_min_m, double z_max_m, double z_step_m);

/// The heaves at which a pose of `model` can be reachable, in metres: outside [lowest_m, highest_m] no
/// roll/pitch is. Every leg's ball centre lies within l + r of its active joint, so it is at most l + r
/// above or below the joints' plane (Z = base_joint_height_m); and the mean of the three ball centres'
/// heights is z + (R_BP c).z, c the centroid of the ball centres in P, so some ball is at most |c| below z
/// and some at most |c| above it. Hence a reachable z lies in
/// base_joint_height_m +/- (l + r + |c|); for the paper's robot (joints and balls in their planes, c = 0)
/// that is |z| <= l + r. A necessary bound, not the workspace: most of that range may be unreachable.
struct HeaveReach {
  double lowest_m = 0, highest_m = 0;
};
HeaveReach ReachableHeaves(const RobotModel& model);

/// The slack of CheckHeaveRange beyond ReachableHeaves, in metres (rounding of l + r).
inline constexpr double kHeaveReachSlackM = 1e-9;

/// Refuses heaves that leave ReachableHeaves(model) by more than kHeaveReachSlackM (a range given in
/// millimetres, say) before any work.
/// @throws OptionValueError for kQuantityZMin (z_min_m) or kQuantityZMax (z_max_m): not finite, or beyond
///         the reach; the message gives the value, l + r and the reachable range, in m.
void CheckHeaveRange(const RobotModel& model, double z_min_m, double z_max_m);

/// The slices are computed in blocks of neighbouring slices about RunOptions::block_heave_m of heave long
/// (default kBlockHeaveM; at least one slice, at most kMaxBlockSlices), fixed by the grid:
/// BlockSlices(z_step_m, block_heave_m) slices each, the first from index 0.
inline constexpr long kMaxBlockSlices = 256;
size_t BlockSlices(double z_step_m, double block_heave_m = kBlockHeaveM);

/// Checks a block heave: finite, in [0, kMaxBlockHeaveM] m. @throws OptionValueError for kQuantityBlockHeave.
void ValidateBlockHeave(double block_heave_m);

/// Computes every slice not in options.finished (or only options.only_indices), until done or stopped,
/// block by block (SearchBlock): a block with a slice to compute is computed whole, and its other slices
/// that are not finished are kept too (so the table is the same however the work was asked or shared).
/// @throws InputError for invalid options, or an index in `finished` / `only_indices` off the grid; and
///         rethrows the first exception of a worker (e.g. from on_slice) once all workers have stopped.
RunResult RunSafeWorkingZone(const RobotModel& model, const RunOptions& options);

/// Checks the slice options: angle step in [kMinAngleStepRad, kMaxAngleStepRad], search cap in
/// (0, 180 deg], tolerance in [kMinToleranceRad, kMaxToleranceRad], clearance margin in
/// [0, kMaxClearanceMarginM], joint margin in [0, kMaxJointMarginRad] (and 0 when the joint limits are off).
/// @throws OptionValueError.
void ValidateSliceOptions(const SliceSearchOptions& options);

/// Checks the engineering margins (PoseCheckOptions): finite, clearance in [0, kMaxClearanceMarginM] m,
/// joint margin in [0, kMaxJointMarginRad] rad. For the commands that build a verdict without a search.
/// @throws OptionValueError for kQuantityClearanceMargin or kQuantityJointMargin.
void ValidateMargins(double clearance_margin_m, double joint_margin_rad);

/// Checks the singularity margin (PoseCheckOptions::singularity_margin): finite, in [0, 1).
/// @throws OptionValueError for kQuantitySingularityMargin.
void ValidateSingularityMargin(double singularity_margin);

/// Refuses a joint margin that no pose of `model` can hold: at least half the range of a limited revolute
/// joint (range narrower than a full turn) or a ball cone's half-angle.
/// @throws OptionValueError for kQuantityJointMargin naming the joint and its room.
void CheckJointMarginFits(const RobotModel& model, double joint_margin_rad);

}  // namespace swz
