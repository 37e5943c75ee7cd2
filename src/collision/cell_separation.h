// SPDX-License-Identifier: BSD-3-Clause
// A pair's separation over a whole cell of poses (private header of the swz library): the support gap
// (convex_separation.h) along one fixed direction, bounded at every pose of the cell at once from the
// affine forms of the two bodies' poses (kinematics/cell_body_poses.h).
//
// Proof: at each pose of the cell, gap(n) = min_B n.y - max_A n.x (A, B the convex hulls of the shapes'
// points placed by their bodies' poses) bounds dist(A, B) from below for any unit n (convex_separation.h).
// With x_v = R_a u_v + p_a (u_v a's points in its body frame) and m_a = R_a^T n, n.x_v = m_a.u_v + n.p_a.
// Let v* be the point of a largest at the cell's centre; then max_v n.x_v <= n.x_v* + max_v
// sup m_a.(u_v - u_v*), each a form of m_a and the difference of the two points (so that m_a's linear
// parts and error scale with |u_v - u_v*|, small for points close to the extreme one), and the same for
// b at its lowest point w*. So, over the whole cell,
//     gap(n) >= inf (n.y_w* - n.x_v*) - max_v sup m_a.(u_v - u_v*) - max_w sup m_b.(u_w* - u_w),
// every term from forms that contain their quantity at every pose (interval.h's contract). The body-frame
// points are the caller's doubles (u_v = X_BodyShape v rounded); their rounding, and n's distance from
// unit length, are below RoundingAllowance_m of the pair's scale, subtracted once.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "kinematics/cell_body_poses.h"

namespace swz::collision {

/// A lower bound (m) on gap(n_B) between the hulls of `points_a_Body` (on a body at X_B_a) and of
/// `points_b_Body` (at X_B_b) at every pose of the cell the forms are over, less the rounding allowance;
/// > 0 proves the hulls apart by at least that much everywhere in the cell. n is `direction_B` normalised:
/// from a towards b, e.g. the direction of the nearest points at the cell's centre (zero or not finite:
/// -inf). Precondition: non-empty point sets.
double CellSupportGap(const kinematics::AffinePose& X_B_a, const std::vector<Eigen::Vector3d>& points_a_Body,
                      const kinematics::AffinePose& X_B_b, const std::vector<Eigen::Vector3d>& points_b_Body,
                      const Eigen::Vector3d& direction_B);

}  // namespace swz::collision
