// SPDX-License-Identifier: BSD-3-Clause
// Proofs that cover a range of heave, not only the computed slices: a disk of tilts held over a z
// interval (the summary's cylinders) and a straight path in (alpha, beta, z) (`swz path`). Both are made
// of pose verdicts asked for a heave half-extent (the pose prover, pose_margins.h), whose safe radius
// holds on a cylinder {tilt distance <= radius} x [z - h, z + h] about the pose. The proofs themselves take
// the library's internal prover (search/prover_searches.h); library users prove a path with ProvePath
// (path_check.h) and a pose's margin box with ProveMarginBox (pose_margin_zone.h).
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

/// A shape of tilts for ProveShapeOverHeave, star-shaped about its centre: `max_radius_rad(w0, w1)` is the
/// largest distance (rad) from the centre to its boundary over the directions w0..w1 (rad, from +alpha
/// towards +beta, w0 < w1 <= w0 + pi / 32, angles in [0, 2 pi]). The centre (alpha, beta) moves linearly
/// with heave, from `centre_lo_rad` at the range's bottom to `centre_hi_rad` at its top (a tilted axis).
struct HeaveShape {
  std::function<double(double, double)> max_radius_rad;
  Eigen::Vector2d centre_lo_rad = Eigen::Vector2d::Zero(), centre_hi_rad = Eigen::Vector2d::Zero();
};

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

}  // namespace swz
