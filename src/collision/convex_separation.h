// SPDX-License-Identifier: BSD-3-Clause
// Proven lower bounds on the distance between solids, from support functions: the one routine that
// replaces FCL's distance wherever the distance has to be a bound (FCL 0.7's libccd GJK overstates the
// box-box distance of aligned boxes by centimetres, FCL issue #508). Private header of the swz library.
//
// The proof, for every function here: for convex sets A and B and any unit vector n, the slab
// {x : max_A n.x <= n.x <= min_B n.x} separates them, so its width
//     gap(n) = min_B n.x - max_A n.x = -h_B(-n) - h_A(n)        (h: the support function)
// never exceeds dist(A, B) (when gap(n) <= 0 it bounds nothing, and dist >= 0 still holds). This holds
// for *every* n: an n from an unreliable source (FCL's nearest points, approximate closest points of two
// triangles) can make the bound loose, never wrong. The directions only decide how tight it is.
//
// Arithmetic: doubles. The shapes are what the callers' doubles describe: a box is the parallelepiped
// centre + sum_i s_i half_i axis_i (s_i in [-1, 1]) for the axes as stored (orthonormal or not; its
// support h(n) = n.centre + sum_i half_i |n.axis_i| is exact for any axes); a point set is the convex
// hull of its points. Each bound is a sum of at most ~40 products of numbers of magnitude at most the
// pair's scale S (m: the largest coordinate plus the sizes), so its rounding is below ~40 eps S = 1e-14 S
// (eps = 2^-53); the backends' own world coordinates (a corner computed as X * v) differ from the exact
// image by ~4 eps S. RoundingAllowance_m is 1e-12 S, a hundredfold margin over both: callers subtract it
// once from the final bound (InterferenceChecker::ClearanceLowerBound does). Tested against CGAL's exact
// distance on the boxes' double corners (tests/collision/clearance_oracle_test.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "collision/tri_tri_intersect.h"

namespace swz::collision {

/// Rounding allowance relative to the pair's scale (see the top of this file).
inline constexpr double kRoundingAllowanceRel = 1e-12;

/// What to subtract from a bound computed here for a pair of scale `scale_m` (m: the largest absolute
/// coordinate involved plus the shapes' sizes): kRoundingAllowanceRel * max(1 m, scale_m).
inline double RoundingAllowance_m(double scale_m) {
  return kRoundingAllowanceRel * std::max(1.0, scale_m);
}

/// A box in frame W: centre_W + axes_W * diag(s) * half_m for s in [-1, 1]^3. axes_W's columns are the
/// box's edge directions (unit, orthogonal up to rounding: the rotation of a pose).
struct OrientedBox {
  Eigen::Vector3d centre_W = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes_W = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half_m = Eigen::Vector3d::Zero();  ///< Half edge lengths (m), >= 0.
};

/// max over the box of n_W . x (m times |n_W|), exact but for rounding.
inline double BoxSupport(const OrientedBox& box, const Eigen::Vector3d& n_W) {
  const Eigen::Vector3d n_box = box.axes_W.transpose() * n_W;
  return n_W.dot(box.centre_W) + box.half_m.dot(n_box.cwiseAbs());
}

/// The separation of two boxes over the 15 axes of the separating axis theorem: the 3 + 3 face normals
/// and the 9 normalised cross products of an edge of each, a cross product being skipped only when its
/// norm is below 1e-15 (parallel edges: a rounding-noise direction, and no face of the Minkowski
/// difference).
struct BoxSeparation {
  /// max over the axes of gap(n), m. > 0: a lower bound on the distance (see the top of this file).
  /// <= 0: the boxes overlap (all 15 axes were tried) and -gap_m is their penetration depth, the
  /// smallest translation that separates them: the faces of the Minkowski difference of two boxes have
  /// these normals, so the smallest overlap over them is the distance from the origin to its boundary.
  double gap_m = 0;
  /// The axis attaining gap_m, unit, oriented from a towards b.
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitX();
};
BoxSeparation BoxSatSeparation(const OrientedBox& a, const OrientedBox& b);

/// A lower bound on the distance of two boxes (m), tight to rounding: BoxSatSeparation's gap when <= 0
/// (the boxes overlap), else the larger of it and gap(n) for n the direction from the vertex of either
/// box nearest to the other box to its nearest point there (16 point-box clamps). Tight because some
/// closest pair of two boxes is a vertex and its nearest point (then n is that pair's direction), or lies
/// in the interiors of a face and a face or edge (a face normal: a SAT axis), or of two non-parallel
/// edges (their cross product: a SAT axis); two parallel edges' closest points include an endpoint.
/// The 15 axes alone are loose exactly there: for boxes whose nearest points are a vertex and an edge or
/// a vertex, or two parallel edges (aligned boxes apart diagonally, FCL #508's pair). When the SAT gap
/// alone exceeds `enough_m`, it is returned without the vertices.
double BoxDistanceLowerBound(const OrientedBox& a, const OrientedBox& b, double enough_m = HUGE_VAL);

/// A convex solid known by its support function, in frame W, for SupportGap.
struct SupportShape {
  enum class Kind { kBox, kPoints, kCylinder, kSphere };
  Kind kind = Kind::kBox;
  /// The shape frame S in W (kPoints, kCylinder, kSphere); for kBox, `box` holds the pose.
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  OrientedBox box;                                         ///< kBox.
  const std::vector<Eigen::Vector3d>* points_S = nullptr;  ///< kPoints: the solid is their convex hull.
  double radius_m = 0;                                     ///< kCylinder (about S's z), kSphere.
  double half_length_m = 0;                                ///< kCylinder, along S's z.
};

/// max over the shape of n_W . x (m times |n_W|). kPoints: a loop over the points.
double Support(const SupportShape& shape, const Eigen::Vector3d& n_W);

/// gap(n) = min_B n.x - max_A n.x for n = n_W (callers pass a unit vector, rounding aside): a lower bound
/// on dist(A, B) for any n_W (see the top of this file); tight when n_W is the direction from A's closest
/// point to B's.
inline double SupportGap(const SupportShape& a, const SupportShape& b, const Eigen::Vector3d& n_W) {
  return -Support(b, -n_W) - Support(a, n_W);
}

/// Closest points c1 on segment [p1, q1] and c2 on [p2, q2] (Ericson, Real-Time Collision Detection,
/// 5.1.9), in doubles and approximate near parallel segments: callers use only the direction c2 - c1, and
/// a support gap along any direction is a bound (see the top of this file). The one copy of the routine:
/// the triangle sets' bound below and the capsules' gap (interference_checker.cpp) both call it.
void ClosestSegmentPoints(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
                          const Eigen::Vector3d& q2, Eigen::Vector3d* c1, Eigen::Vector3d* c2);

/// A lower bound on the distance between two triangle sets in W (surfaces: every triangle is a closed
/// convex set, the surface their union): min over pairs (s, t) of a bound on dist(s, t), the larger of
/// the pair's bounding-sphere gap and gap(n) of the two triangles along the direction n of their closest
/// points (Ericson's segment-segment and point-triangle routines, in doubles: approximate, and only the
/// direction is used). A pair whose sphere gap is already at least the running minimum is skipped (it
/// cannot lower it). 0 or less when some pair may touch (it stops at the first such pair: any value
/// <= 0 bounds a distance). Solids: the distance of two solids is the
/// distance of their surfaces unless one holds the other, which the caller rules out.
/// `enough_m` caps the answer, min(enough_m, the bound), and prunes with it from the start: a pair whose
/// sphere gap is at least the cap cannot bring the answer below it, whatever the cap, so any cap (an
/// estimate of the distance, such as FCL's) keeps the answer a bound; an accurate one keeps it tight.
double TriangleSetsSeparationLowerBound(const std::vector<Triangle>& a_W, const std::vector<Triangle>& b_W,
                                        double enough_m = HUGE_VAL);

}  // namespace swz::collision
