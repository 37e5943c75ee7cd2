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

#include "swz/kinematics.h"
#include "swz/pose_margins.h"
#include "swz/slice_search.h"

namespace swz {

/// A heave range is halved at most until it is 1 / kHeaveFloorSplits of the range proven (or of one
/// interval between slices, in a block): the default heave floor of the proofs below.
inline constexpr double kHeaveFloorSplits = 64;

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
/// With a pose margin (`margin_rad` of tilt distance, `margin_m` of heave; pose_margin_zone.h) every pose
/// within it of a pose of the segment is proven too: a piece's cylinder is widened by the margin (its
/// verdict asked for the piece's heave half-extent plus margin_m, its safe radius against its half-length
/// plus margin_rad); a piece at the floors still unproven leaves the segment unproven.
SegmentProof ProveSegment(PoseEvaluator& evaluator, ConstraintLevel level, const PlatformPose& from,
                          const PlatformPose& to, double floor_rad = 1e-7, double floor_m = 1e-7,
                          double margin_rad = 0, double margin_m = 0);

}  // namespace swz
