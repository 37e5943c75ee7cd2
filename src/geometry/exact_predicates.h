// SPDX-License-Identifier: BSD-3-Clause
// Exact orientation predicates for the triangle test and the hull (private header of the swz library).
//
// Contract: for every finite double input, the returned sign is the sign of the exact real determinant
// of those doubles; nothing is decided by rounding, by argument order beyond the determinant's own
// symmetry, or by compiler flags. A floating-point filter decides when the computed determinant
// exceeds a proven error bound (Shewchuk's forward error bound for the same expression, doubled, with
// an absolute term for underflow, applied only when every coordinate difference is at most 2^300 in
// magnitude so that nothing overflows); otherwise CGAL's exact predicates
// (Exact_predicates_inexact_constructions_kernel: interval arithmetic, then exact rationals) decide.
// The bound holds with or without fused multiply-add contraction (a fused operation rounds once where
// the bound allows two).
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace swz::geometry {

/// Orient3DSign(a, b, c, d) for one plane abc and many points d: the products of the plane's edge vectors
/// are computed once. Side(d) == Orient3DSign(a, b, c, d), always.
class Orient3DPlane {
 public:
  Orient3DPlane() = default;
  Orient3DPlane(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);
  /// Sign (+1, 0, -1) of ((b - a) x (c - a)) . (d - a).
  int Side(const Eigen::Vector3d& d) const;

 private:
  Eigen::Vector3d a_ = Eigen::Vector3d::Zero(), b_ = Eigen::Vector3d::Zero(), c_ = Eigen::Vector3d::Zero();
  double ux_ = 0, uy_ = 0, uz_ = 0, vx_ = 0, vy_ = 0, vz_ = 0;
  double uyvz_ = 0, uzvy_ = 0, uzvx_ = 0, uxvz_ = 0, uxvy_ = 0, uyvx_ = 0;
  bool in_range_ = false;  ///< Every edge difference within the filter's range.
};

/// Sign (+1, 0, -1) of ((b - a) x (c - a)) . (d - a): positive iff d lies on the side of plane abc that
/// the normal (b - a) x (c - a) points to.
inline int Orient3DSign(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                        const Eigen::Vector3d& d) {
  return Orient3DPlane(a, b, c).Side(d);
}

/// Sign (+1, 0, -1) of (bx - ax)(cy - ay) - (by - ay)(cx - ax): positive iff a, b, c turn
/// counter-clockwise.
int Orient2DSign(double ax, double ay, double bx, double by, double cx, double cy);

namespace detail {
/// How many predicate calls fell back to the exact computation, in the calling thread since it started
/// (for the benchmark and tests; the filter's own decisions are not counted, to keep it cheap).
struct PredicateCounts {
  std::uint64_t exact = 0;
};
PredicateCounts PredicateCountsOfThisThread();
}  // namespace detail

}  // namespace swz::geometry
