// SPDX-License-Identifier: BSD-3-Clause
// The pose-error margin (issue 32, `--pose-margin ANGLE,LENGTH`): the controller tracks a pose only to
// within some tilt and heave error, so a pose of the reported zone must have every pose within that
// error safe too. A pose q is within the margin (angle a, length h) of p when its tilt distance
// |(alpha_q, beta_q) - (alpha_p, beta_p)| (the Euclidean distance in (alpha, beta), rad: the metric of the
// SWZ's disks) is at most a and |z_q - z_p| <= h. The zone with the margin is the run's zone eroded by that
// box: {p : every q within the margin of p is safe}.
//
// Proof route: a table's radius r_k proves the disk {tilt <= r_k} at the slice z_k alone, nothing between
// slices; the erosion needs what holds over continuous heave. So every interval [z_k, z_k+1] of the grid is
// proven at radius min(r_k, r_k+1) by ProveDiskOverHeave (heave_proofs.h: the verdict's cylinders
// {tilt <= rho} x [z - h, z + h], cells in tilt, direction and heave), giving rho_k: the cylinder
// {tilt <= rho_k} x [z_k, z_k+1] is safe. The slice's radius with the margin is then
//   r'_j = min { rho_k : [z_k, z_k+1] meets [z_j - h, z_j + h] } - a   (0 when negative, or when
//          [z_j - h, z_j + h] leaves the grid: nothing is proven there),
// so that every pose within the margin of a pose {tilt <= r'_j} x {z_j} is safe (its tilt is at most
// r'_j + a and its heave within h of z_j, inside intervals proven at rho_k >= r'_j + a). Between two
// slices the window of either slice covers the interval between them, so a cylinder over slices i..j of
// radius min r'_k has every pose of {tilt <= that} x [z_i, z_j] within the margin of safe poses only: a
// cylinder fitted to the eroded radii (cylinders.h) is proven as it is. r' <= r always (rho_k <= r_k).
#pragma once

#include <atomic>
#include <optional>
#include <vector>

#include "swz/convex_solids.h"
#include "swz/motion_bounds.h"
#include "swz/pose_margins.h"
#include "swz/robot_model.h"
#include "swz/slice_search.h"

namespace swz {

/// The controller's tracking error: tilt distance (rad) and heave distance (m). Zero: no margin.
struct PoseMargin {
  double angle_rad = 0;
  double length_m = 0;
  bool any() const { return angle_rad > 0 || length_m > 0; }
};

/// The largest pose margin accepted: 10 deg of tilt and 0.1 m of heave (a tracking error beyond these is
/// not a margin but another robot).
inline constexpr double kMaxPoseMarginAngleRad = 10 * kPi / 180;
inline constexpr double kMaxPoseMarginLengthM = 0.1;
/// The names of its quantities in OptionValueError (the command line maps them to --pose-margin).
inline constexpr const char* kQuantityPoseMarginAngle = "pose margin angle";
inline constexpr const char* kQuantityPoseMarginLength = "pose margin length";

/// Finite, angle in [0, kMaxPoseMarginAngleRad], length in [0, kMaxPoseMarginLengthM].
/// @throws OptionValueError for kQuantityPoseMarginAngle or kQuantityPoseMarginLength.
void ValidatePoseMargin(const PoseMargin& margin);

/// The radius proven over each interval [z_m[k], z_m[k + 1]] of a run's grid at `level`: the largest
/// radius at most min(radius_rad[k], radius_rad[k + 1]) such that every pose of tilt at most it and heave
/// in the interval is proven (ProveDiskOverHeave, floor options.tolerance_rad / 64, heave floor a 64th of
/// the interval). Size z_m.size() - 1 (empty for fewer than 2 slices). The same for any thread count.
/// `speeds` may be null; once `stop` is set no interval is started and the result is empty.
/// Preconditions: equal sizes, z_m increasing.
std::vector<double> ProveIntervalRadii(const RobotModel& model, const SliceSearchOptions& options,
                                       const PlatformSpeedTable* speeds, ConstraintLevel level,
                                       const std::vector<double>& z_m, const std::vector<double>& radius_rad,
                                       int threads, const std::atomic<bool>* stop = nullptr);

/// r'_j of the header comment, from the interval radii of ProveIntervalRadii: the radius of each slice
/// with the pose margin (rad, >= 0, <= the interval radii about it). With one slice only (no interval),
/// and no heave margin, r'_0 = max(0, radius_rad[0] - angle); with a heave margin, 0. Each subtraction of
/// the angle is rounded down (towards 0), so r'_j + angle never exceeds, in exact arithmetic, the radii it
/// comes from.
/// Preconditions: interval_radius_rad.size() == z_m.size() - 1 (or both of size <= 1).
std::vector<double> PoseMarginRadii(const std::vector<double>& z_m, const std::vector<double>& radius_rad,
                                    const std::vector<double>& interval_radius_rad, const PoseMargin& margin);

/// Every level's radii with the margin for the slices of a run (in increasing z) computed with `options`:
/// one vector per level, S1, S2 and (with options.include_s3) S3, each PoseMarginRadii of that level's
/// ProveIntervalRadii. Empty when `stop` was set before the proofs ended.
std::vector<std::vector<double>> PoseMarginTable(const RobotModel& model, const SliceSearchOptions& options,
                                                 const PlatformSpeedTable* speeds,
                                                 const std::vector<SliceResult>& slices,
                                                 const PoseMargin& margin, int threads,
                                                 const std::atomic<bool>* stop = nullptr);

/// Whether the margin's box about one pose, {q : |tilt(q) - tilt(pose)| <= angle, |z_q - z| <= length},
/// is proven to satisfy `level` (`swz pose --pose-margin`): ProveShapeOverHeave on the disk of the angle
/// about the pose over [z - length, z + length] (cells down to a 256th of the angle), and, for S2 and S3,
/// the axis alpha = beta = 0 proven at S2 over that heave range (ProveSegment), so that the S2 reference of
/// every heave of the box has the sign of the middle's. `scale`: the fraction of the angle proven about
/// the pose over the heave range (1: all). `options` say the mode, backend and margins; `speeds` (optional)
/// tightens the rate bounds.
struct MarginBoxProof {
  bool proven = false;
  double scale = 0;
  bool axis_proven = true;
};
MarginBoxProof ProveMarginBox(const RobotModel& model, const PoseCheckOptions& options,
                              const PlatformSpeedTable* speeds, ConstraintLevel level,
                              const PlatformPose& pose, const PoseMargin& margin);

/// A convex solid proven for every heave of its range (CertifySolid), eroded by the margin: its heave
/// range shortened by the length at each end and its cross-section scaled about its centre by
/// s = 1 - (angle + |dc/dz| length) / rho_in, rho_in the distance from the centre to the cross-section's
/// boundary (a cylinder's radius, an ellipse's smaller semi-axis, a prism polygon's nearest edge line) and
/// dc/dz the axis's drift per metre (tilted cylinder). Every pose within the margin of a pose of the
/// result lies in `solid`: the margin moves it at most angle + |dc/dz| length from the cross-section's
/// centre at its own heave, and s K plus a disk of (1 - s) rho_in lies in the convex K. Empty when s <= 0
/// or the heave range is shorter than twice the length.
std::optional<ConvexSolid> ErodeSolid(const ConvexSolid& solid, const PoseMargin& margin);

}  // namespace swz
