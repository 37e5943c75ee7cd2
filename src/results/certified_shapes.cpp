// SPDX-License-Identifier: BSD-3-Clause
// The run's cylinders and the boundary's convex solids proven between their slices (certified_shapes.h),
// by the heave proofs of the search stage (heave_proofs.h).
#include "swz/certified_shapes.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <vector>

#include "common/parallel_for.h"
#include "search/prover_searches.h"
#include "swz/error.h"
#include "swz/heave_proofs.h"

namespace swz {
namespace {

/// Intervals between slices proven at once by CertifyCylinder.
constexpr int kBlockIntervals = 32;
/// A convex solid's heave range is halved at most until it is 1 / kSolidHeaveSplits of an interval between
/// slices (the slices of a boundary are far apart: 50 mm by default).
constexpr double kSolidHeaveSplits = 1024;

}  // namespace

CertifiedCylinder CertifyCylinder(const RobotModel& model, const SliceSearchOptions& options,
                                  const PlatformSpeedTable* speeds, ConstraintLevel level,
                                  const std::vector<double>& z_m, const SwzCylinder& cylinder, int threads,
                                  const std::atomic<bool>* stop) {
  CertifiedCylinder out;
  out.cylinder = cylinder;
  out.slice_radius_rad = cylinder.radius_rad;
  const int intervals = std::max(0, cylinder.last - cylinder.first);
  out.intervals = intervals;
  if (intervals == 0) return out;
  std::vector<double> proven(static_cast<size_t>(intervals), cylinder.radius_rad);
  std::atomic<long long> evaluations{0};
  // Blocks of kBlockIntervals intervals, each proven at once (cells in tilt, direction and heave: far
  // from the boundary one cell covers many slices); a block that falls short is proven interval by
  // interval, so that each interval's own radius is known. The blocks start at the cylinder's first
  // slice: the same for any thread count.
  const int blocks = (intervals + kBlockIntervals - 1) / kBlockIntervals;
  const double floor_rad = options.tolerance_rad / 64;
  std::atomic<int> proven_blocks{0};
  ParallelFor(
      blocks, threads, [&]() { return PoseEvaluator(model, PoseCheckOptionsFor(options), speeds); },
      [&](PoseEvaluator& evaluator, int b) {
        ++proven_blocks;
        const long long before = evaluator.evaluations();
        const int i0 = b * kBlockIntervals, i1 = std::min(intervals, i0 + kBlockIntervals);
        const size_t first = static_cast<size_t>(cylinder.first);
        const size_t k0 = first + static_cast<size_t>(i0), k1 = first + static_cast<size_t>(i1);
        // The heave floor of one interval's proof, so that a block reaches what its intervals would.
        const double heave_floor_m = (z_m[k0 + 1] - z_m[k0]) / kHeaveFloorSplits;
        const double block = ProveDiskOverHeave(evaluator, level, z_m[k0], z_m[k1], cylinder.radius_rad,
                                                floor_rad, heave_floor_m);
        for (int i = i0; i < i1; ++i) {
          const size_t k = first + static_cast<size_t>(i);
          proven[static_cast<size_t>(i)] =
              block >= cylinder.radius_rad || i1 - i0 == 1
                  ? block
                  : ProveDiskOverHeave(evaluator, level, z_m[k], z_m[k + 1], cylinder.radius_rad, floor_rad);
        }
        evaluations += evaluator.evaluations() - before;
      },
      [stop]() { return stop != nullptr && stop->load(); });
  out.stopped = proven_blocks < blocks;
  out.cylinder.radius_rad = *std::min_element(proven.begin(), proven.end());
  out.interval_radius_rad = std::move(proven);
  out.pose_evaluations = evaluations;
  return out;
}

CertifiedSolid CertifySolid(const RobotModel& model, const SliceSearchOptions& options,
                            const PlatformSpeedTable* speeds, ConstraintLevel level,
                            const std::vector<double>& z_m, const ConvexSolid& solid, int threads,
                            const std::atomic<bool>* stop) {
  CertifiedSolid out;
  out.fitted = solid;
  const int intervals = std::max(0, solid.last - solid.first);
  out.interval_scale.assign(static_cast<size_t>(intervals), 1.0);
  std::atomic<long long> evaluations{0};
  const double floor_rad = options.tolerance_rad / 64;
  // A cross-section away from the axis: the axis is proven too (the S2 reference; see Evaluate).
  const bool prove_axis =
      !solid.CentreAt(solid.z_min_m).isZero(0) || !solid.CentreAt(solid.z_max_m).isZero(0);
  PoseCheckOptions check = PoseCheckOptionsFor(options);
  check.stop = stop;
  ParallelFor(
      intervals, threads, [&]() { return PoseEvaluator(model, check, speeds); },
      [&](PoseEvaluator& evaluator, int i) {
        const long long before = evaluator.evaluations();
        const size_t k = static_cast<size_t>(solid.first) + static_cast<size_t>(i);
        HeaveShape shape;
        shape.max_radius_rad = [&solid](double w0, double w1) { return solid.MaxRadiusRad(w0, w1); };
        shape.centre_lo_rad = solid.CentreAt(z_m[k]);
        shape.centre_hi_rad = solid.CentreAt(z_m[k + 1]);
        double scale = ProveShapeOverHeave(evaluator, level, z_m[k], z_m[k + 1], shape, floor_rad,
                                           (z_m[k + 1] - z_m[k]) / kSolidHeaveSplits,
                                           kGoalToleranceFraction * options.tolerance_rad);
        if (prove_axis &&
            ProveDiskOverHeave(evaluator, level, z_m[k], z_m[k + 1], floor_rad, floor_rad) < floor_rad) {
          scale = 0;
        }
        out.interval_scale[static_cast<size_t>(i)] = scale;
        evaluations += evaluator.evaluations() - before;
      },
      [stop]() { return stop != nullptr && stop->load(); });
  if (stop != nullptr && stop->load()) throw SearchStopped();  // some intervals were never started
  out.scale = intervals > 0 ? *std::min_element(out.interval_scale.begin(), out.interval_scale.end()) : 1.0;
  out.solid = solid.Scaled(out.scale);
  out.pose_evaluations = evaluations;
  return out;
}

std::vector<CertifiedSolid> ProveConvexSolids(const RobotModel& model, const SliceSearchOptions& options,
                                              const PlatformSpeedTable* speeds,
                                              const std::vector<double>& z_m,
                                              const std::vector<std::vector<SliceRadius>>& regions,
                                              int threads) {
  std::vector<CertifiedSolid> out;
  for (const ConvexSolid& fitted : FitConvexSolids(z_m, regions)) {
    out.push_back(CertifySolid(model, options, speeds, ConstraintLevel::kS3, z_m, fitted, threads));
  }
  return out;
}

std::optional<SwzCylinder> LongestProvenRun(const CertifiedCylinder& certified,
                                            const std::vector<double>& z_m) {
  const SwzCylinder& c = certified.cylinder;
  if (certified.intervals == 0) return c;
  int best_first = -1, best_count = 0;
  for (int i = 0, run = 0; i < certified.intervals; ++i) {
    run = certified.interval_radius_rad[static_cast<size_t>(i)] >= certified.slice_radius_rad ? run + 1 : 0;
    if (run > best_count) {
      best_count = run;
      best_first = i - run + 1;
    }
  }
  if (best_count == 0) return std::nullopt;
  SwzCylinder out = c;
  out.radius_rad = certified.slice_radius_rad;
  out.first = c.first + best_first;
  out.last = out.first + best_count;
  out.z_min_m = z_m[static_cast<size_t>(out.first)];
  out.z_max_m = z_m[static_cast<size_t>(out.last)];
  return out;
}

}  // namespace swz
