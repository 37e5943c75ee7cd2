// SPDX-License-Identifier: BSD-3-Clause
// Proofs that cover a range of heave, not only the computed slices: a disk of tilts held over a z
// interval (the summary's cylinders) and a straight path in (alpha, beta, z) (`swz path`). Both are made
// of pose verdicts asked for a heave half-extent (PoseEvaluator::Evaluate, pose_margins.h), whose safe
// radius holds on a cylinder {tilt distance <= radius} x [z - h, z + h] about the pose.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "swz/convex_solids.h"
#include "swz/cylinders.h"
#include "swz/kinematics.h"
#include "swz/pose_margins.h"
#include "swz/slice_search.h"

namespace swz {

/// The largest radius (rad) at most `radius_rad` such that every pose with tilt sqrt(alpha^2 + beta^2) at
/// most it and heave in [z_lo_m, z_hi_m] is proven to satisfy `level`: cells in (tilt, direction, heave)
/// over the cylinder, each proven by the verdict at its centre (heave at the cell's middle, half-extent its
/// half-height) or by its enclosures (search/cell_proof.h); an unproven cell is split in heave when the
/// heave is what is missing (at the tilt floor, or when its centre's safe disk at its own heave would
/// contain it), down to heave ranges of `heave_floor_m` (<= 0: a 64th of the range), else in tilt down to
/// cells of `floor_rad`; the radius is lowered to the inner edge of the nearest cell left unproven (a
/// failing centre or a cell at both floors). 0 when the axis itself cannot be proven. The S2 reference
/// is the centre of the middle heave. Preconditions: z_lo_m <= z_hi_m, radius_rad >= 0, floor_rad > 0.
/// Uses and resets the evaluator's slice.
double ProveDiskOverHeave(PoseEvaluator& evaluator, ConstraintLevel level, double z_lo_m, double z_hi_m,
                          double radius_rad, double floor_rad, double heave_floor_m = 0);

/// A shape of tilts for ProveShapeOverHeave, star-shaped about its centre: `max_radius_rad(w0, w1)` is the
/// largest distance (rad) from the centre to its boundary over the directions w0..w1 (rad, from +alpha
/// towards +beta, w0 < w1 <= w0 + pi / 32, angles in [0, 2 pi]). The centre (alpha, beta) moves linearly
/// with heave, from `centre_lo_rad` at the range's bottom to `centre_hi_rad` at its top (a tilted axis).
struct HeaveShape {
  std::function<double(double, double)> max_radius_rad;
  Eigen::Vector2d centre_lo_rad = Eigen::Vector2d::Zero(), centre_hi_rad = Eigen::Vector2d::Zero();
};

/// The largest scale s in [0, 1] (about the centre) such that every pose centre(z) + t (cos w, sin w)
/// with t <= s rho(w) and z in [z_lo_m, z_hi_m] is proven to satisfy `level`: as ProveDiskOverHeave, with
/// cells about the shape's centre that end at the scaled boundary; an unproven cell lowers s until the
/// shape ends at its inner edge. The enclosures prove cells only when the centre stays at
/// alpha = beta = 0; elsewhere each cell is proven by its centre's safe radius, which must also cover
/// the centre's drift over the cell's heave. The S2 reference is the axis at the middle heave (a shape
/// away from the axis must prove the axis too; see PoseEvaluator::Evaluate). With failure_margin_rad > 0
/// a failing pose inside the scaled shape lowers s at once until the shape ends that far before it;
/// with 0 the cells about it are refined to the floors first (as ProveDiskOverHeave). Preconditions:
/// z_lo_m <= z_hi_m, floor_rad > 0. Uses and resets the evaluator's slice.
double ProveShapeOverHeave(PoseEvaluator& evaluator, ConstraintLevel level, double z_lo_m, double z_hi_m,
                           const HeaveShape& shape, double floor_rad, double heave_floor_m = 0,
                           double failure_margin_rad = 0);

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

/// A straight path from `from` to `to` (alpha, beta, z linear in the parameter) proven by bisection: a
/// piece is proven when the verdict at its midpoint, asked for the piece's heave half-extent, has a safe
/// radius of at least the piece's half-length in (alpha, beta) (the piece lies in that cylinder).
struct SegmentProof {
  enum class Outcome {
    kProvenSafe,  ///< Every pose on the segment satisfies the level.
    kUnsafe,      ///< `pose` is on the segment and fails the level (`limit`, `element`).
    kUnproven,    ///< Neither: a piece below the floor stayed unproven near `pose` (or its heave's centre
                  ///< pose, the S2 reference, is unreachable or singular: `limit`).
  };
  Outcome outcome = Outcome::kUnproven;
  PlatformPose pose;
  LimitKind limit = LimitKind::kNone;
  std::string element;
  int verdicts = 0;  ///< Pose verdicts evaluated.
};
/// Name in JSON: "proven_safe", "unsafe", "unproven".
const char* SegmentOutcomeName(SegmentProof::Outcome outcome);

/// Proves the segment at `level` with `evaluator` (its options say the mode, backend and joint limits).
/// Pieces are halved until proven, failing, or shorter than `floor_rad` in tilt and `floor_m` in heave.
/// The S2 reference of a piece is the centre pose of its middle heave; neighbouring proven pieces share an
/// end, so S2 keeps one sign along a proven segment. Uses and resets the evaluator's slice.
SegmentProof ProveSegment(PoseEvaluator& evaluator, ConstraintLevel level, const PlatformPose& from,
                          const PlatformPose& to, double floor_rad = 1e-7, double floor_m = 1e-7);

}  // namespace swz
