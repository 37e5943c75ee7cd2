// SPDX-License-Identifier: BSD-3-Clause
// The direction of two convex solids' nearest points, by GJK (Gilbert, Johnson & Keerthi 1988) on their
// support functions: the direction along which the support gap (convex_separation.h) is tightest.
// Private header of the swz library.
//
// Only the *direction* leaves this file: callers turn it into a bound with SupportGap, which is a proven
// lower bound on the distance for any direction, so nothing here needs to be exact (a poor direction
// makes the bound loose, never wrong). It replaces fcl::distance (libccd) for that job: FCL spent most of
// the mesh robot's time there (a vector allocation per support call, a BVH walk for non-convex meshes),
// where this is a few support calls, warm-started from the last pose's direction.
#pragma once

#include <Eigen/Core>

#include "collision/convex_separation.h"

namespace swz::collision {

/// A point of the solid where n_W . x is largest (Support(shape, n_W) == n_W . SupportPoint(shape, n_W)
/// but for rounding). n_W need not be unit; for n_W == 0, any point of the solid.
Eigen::Vector3d SupportPoint(const SupportShape& shape, const Eigen::Vector3d& n_W);

struct GjkDirection {
  /// Unit, from a towards b: the best direction found (largest gap). Zero when no direction with a
  /// positive gap was found (the solids meet, or as good as: their distance is within the tolerance).
  Eigen::Vector3d n_W = Eigen::Vector3d::Zero();
  double gap_m = -HUGE_VAL;  ///< The gap along n_W as computed here (callers recompute it: SupportGap).
  double upper_m =
      HUGE_VAL;        ///< Distance of the last simplex's closest point: >= dist(a, b) but for rounding.
  int iterations = 0;  ///< Support calls made.
};

/// GJK on the difference b - a, started from `start_W` (any vector from a towards b, e.g. the last
/// direction of this pair; zero: the centres' difference). Ends when the gap exceeds `enough_m` (the
/// caller needs no more), when the gap is within `tolerance_m` of the distance (upper_m - gap_m), when
/// the iteration stalls, or after 64 iterations; returns the best direction met on the way.
GjkDirection NearestDirection(const SupportShape& a, const SupportShape& b, const Eigen::Vector3d& start_W,
                              double enough_m = HUGE_VAL, double tolerance_m = 1e-10);

}  // namespace swz::collision
