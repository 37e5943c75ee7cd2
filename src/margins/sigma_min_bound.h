// SPDX-License-Identifier: BSD-3-Clause
// A proven lower bound on the smallest singular value of a 3 x 3 matrix (private header of the swz
// library): the S2 verdict's distance from a gain-type singularity (pose_margins.cpp).
#pragma once

#include <Eigen/Core>

namespace swz::margins {

/// A lower bound on sigma_min(J) for the matrix J as stored (the doubles given, taken as exact), proven
/// in floating point: sigma_min = 1 / |J^-1|_2 >= 1 / |J^-1|_F = |det J| / |adj J|_F, and
/// sigma_min >= 2 |det J| / |J|_F^2 (2 s1 s2 <= s1^2 + s2^2); the larger of the two. |adj J|_F is within
/// sqrt(3) of the exact value and tends to it next to a singularity (s3 -> 0), where the bound matters.
/// Arithmetic: the cofactors and the determinant are computed here, by cofactor expansion along the first
/// row; each cofactor's rounding is bounded by 3u (|ad| + |bc|), the determinant's by 16u times the
/// permanent of |J| (u = 2^-53), and a relative allowance of 1e-12 covers the rounding of the sums, the
/// square root and the division. Round-to-nearest, no -ffast-math. Returns 0 for a singular or
/// non-finite J.
double SigmaMinLowerBound(const Eigen::Matrix3d& J);

}  // namespace swz::margins
