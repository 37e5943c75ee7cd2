// SPDX-License-Identifier: BSD-3-Clause
// The safe region of one heave slice seen from its centre, not only its largest centred disk: for each
// of N directions w_k = 2 pi k / N the proven radius of every level (S1, S2, S3), as the vertices of a
// star polygon that is proven whole.
//
// Claim (per level): every pose (alpha, beta) = t (cos w, sin w) of the slice inside the polygon with
// vertices r_k (cos w_k, sin w_k) satisfies the level; that is, for w between w_k and w_{k+1}, every t up
// to the chord from vertex k to vertex k + 1. Method: a ray per direction finds a failing pose on it (its
// tilt r_upper_k: the region reaches no further that way), the vertex is set tolerance * 0.95 below it,
// then each sector's triangle is covered by polar cells proven as the slice search proves its disk
// (pose_margins.h, search/cell_proof.h). A failure found inside a triangle, or a cell left unproven at
// the floor, pulls the sector's chord below it (both its vertices scaled down): radii only fall, so a
// cell proven stays proven. The polygon with the smaller of two levels' vertices lies inside both, so
// r_S3,k <= r_S2,k <= r_S1,k hold per direction as on the slice table. The polygon's geometry (area,
// centred disk, containment) and the convex shapes inside it: region_shapes.h.
#pragma once

#include <atomic>
#include <functional>

#include <vector>

#include "swz/pose_margins.h"
#include "swz/slice_search.h"

namespace swz {

/// Directions of a boundary when none is asked, and the accepted range.
inline constexpr int kDefaultBoundaryDirections = 360;
inline constexpr int kMinBoundaryDirections = 3;
inline constexpr int kMaxBoundaryDirections = 8192;

struct SliceBoundary {
  double z_m = 0;
  bool centre_reachable = false;
  std::vector<double> direction_rad;  ///< w_k = 2 pi k / N, k = 0..N-1.
  /// Per direction and level: radius_rad is the proven vertex r_k; upper_rad the tilt of a failing pose
  /// on the ray w_k (limiting_pose, limit, leg, element say what fails there), or the cap when nothing
  /// failed on it. upper_rad - radius_rad is at most the tolerance unless the sector's cells pulled the
  /// vertex lower (the region bends inwards between two rays).
  std::vector<SliceRadius> s1, s2, s3;
  long long pose_evaluations = 0;
};

/// The boundaries of the slices `z_m`, on `threads` threads (one evaluator each, made with
/// PoseCheckOptionsFor(options) and `speeds`, which may be null): each slice by SearchSliceBoundary, alone,
/// so the result is the same for any thread count. `on_slice(k)` (when given) is called from the worker
/// that finished slice k (calls may run at the same time). Once `stop` (when given) is true no slice is
/// started and those in hand are abandoned at their next pose: SearchStopped is thrown (pose_margins.h).
/// @throws as SearchSliceBoundary.
std::vector<SliceBoundary> SearchSliceBoundaries(const RobotModel& model, const SliceSearchOptions& options,
                                                 const PlatformSpeedTable* speeds,
                                                 const std::vector<double>& z_m, int directions, int threads,
                                                 const std::atomic<bool>* stop = nullptr,
                                                 const std::function<void(size_t)>& on_slice = {});

}  // namespace swz
