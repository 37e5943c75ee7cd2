// SPDX-License-Identifier: BSD-3-Clause
// The results that are proven for every heave between their slices: a run's cylinders (cylinders.h) and
// a boundary's convex solids (convex_solids.h), each certified by the search stage's heave proofs
// (heave_proofs.h). Angles in rad, heave in m.
#pragma once

#include <atomic>
#include <optional>
#include <vector>

#include "swz/convex_solids.h"
#include "swz/cylinders.h"
#include "swz/heave_proofs.h"
#include "swz/motion_bounds.h"
#include "swz/robot_model.h"
#include "swz/slice_search.h"

namespace swz {

/// A cylinder of the run table whose radius is proven for every heave of its z range.
struct CertifiedCylinder {
  SwzCylinder cylinder;         ///< Its radius_rad is the proven one (<= slice_radius_rad).
  double slice_radius_rad = 0;  ///< The radius chosen on the slices (the smallest slice radius it spans).
  int intervals = 0;            ///< Heave intervals proven (one per pair of neighbouring slices).
  /// The radius proven on each interval [z_m[first + i], z_m[first + i + 1]] (rad).
  std::vector<double> interval_radius_rad;
  long long pose_evaluations = 0;
  bool stopped = false;  ///< `stop` was set before every block was proven: the radius proves nothing.
};

/// Proves `cylinder` (found on the slices z_m[first..last] of a run with `options`) between its slices:
/// blocks of 32 intervals [z_m[k], z_m[k + 1]] are proven at the cylinder's radius by ProveDiskOverHeave
/// (floor options.tolerance_rad / 64, heave floor a 64th of an interval) at `level`, a block that falls
/// short interval by interval, and the radius becomes the smallest result. The same for any thread count
/// (the blocks are fixed by the cylinder's first slice and proven independently). `speeds` may be null.
/// Once `stop` (when given) is true no block is started: the result is `stopped` (a Ctrl-C, say).
CertifiedCylinder CertifyCylinder(const RobotModel& model, const SliceSearchOptions& options,
                                  const PlatformSpeedTable* speeds, ConstraintLevel level,
                                  const std::vector<double>& z_m, const SwzCylinder& cylinder, int threads,
                                  const std::atomic<bool>* stop = nullptr);

/// A convex solid (convex_solids.h) proven between its slices.
struct CertifiedSolid {
  ConvexSolid solid;   ///< The proven solid: `fitted` scaled about its axis by `scale`.
  ConvexSolid fitted;  ///< As fitted on the slices.
  double scale = 1;    ///< The smallest of interval_scale.
  /// Per interval [z_m[first + i], z_m[first + i + 1]]: the scale proven there.
  std::vector<double> interval_scale;
  long long pose_evaluations = 0;
};

/// Proves `solid` (fitted on the slices z_m of a boundary with `options`) for every heave of its range:
/// each interval between its slices by ProveShapeOverHeave at `level` (floor options.tolerance_rad / 64,
/// heave floor a 1024th of the interval, a failing pose lowering the solid to 0.95 tolerance below it), and
/// the axis alpha = beta = 0 over it too when the solid's centre leaves the axis (the S2 reference; unproven,
/// the interval's scale is 0). Scaled down by the smallest interval's scale, the solid is proven whole; being
/// convex, so is every straight path in it. The same for any thread count. `speeds` may be null. Once
/// `stop` (when given) is true the proof is abandoned: SearchStopped is thrown (a Ctrl-C, say).
CertifiedSolid CertifySolid(const RobotModel& model, const SliceSearchOptions& options,
                            const PlatformSpeedTable* speeds, ConstraintLevel level,
                            const std::vector<double>& z_m, const ConvexSolid& solid, int threads,
                            const std::atomic<bool>* stop = nullptr);

/// The convex solids of FitConvexSolids(z_m, regions) (the slices' S3 regions), each proven by CertifySolid
/// at S3. In FitConvexSolids' order.
std::vector<CertifiedSolid> ProveConvexSolids(const RobotModel& model, const SliceSearchOptions& options,
                                              const PlatformSpeedTable* speeds,
                                              const std::vector<double>& z_m,
                                              const std::vector<std::vector<SliceRadius>>& regions,
                                              int threads);

/// For a cylinder that must keep its radius (the tallest for a radius asked): the longest run of its
/// intervals proven at that radius, as a cylinder over those slices; empty when no interval is.
std::optional<SwzCylinder> LongestProvenRun(const CertifiedCylinder& certified,
                                            const std::vector<double>& z_m);

}  // namespace swz
