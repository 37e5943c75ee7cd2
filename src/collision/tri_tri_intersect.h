// SPDX-License-Identifier: BSD-3-Clause
// Triangle-triangle intersection (Devillers & Guigue, "Faster triangle-triangle intersection tests",
// INRIA RR-4488, 2002) and, built on it, the box-box interference test of the SWZ paper (Sec. 3.3.2).
// Private header of the swz library (not installed).
//
// Contract common to every function here:
//  * Triangles are closed: touching at a single point or along an edge counts as intersecting.
//  * Degenerate triangles are allowed. A triangle whose vertices are collinear (exactly) is replaced by
//    the convex hull of its vertices: the segment between its two extreme vertices, or a point when all
//    three coincide. It then intersects whatever that segment or point touches. No NaN is ever produced.
//  * Exact: every verdict of TrianglesIntersect is the exact answer for the given doubles, for every
//    finite input (no size limit, no tolerance): each decision is the sign of an orientation
//    determinant of input coordinates, evaluated by exact predicates (exact_predicates.h: a proven
//    floating-point filter, then CGAL's exact predicates), or a comparison of input coordinates. So the
//    verdict does not depend on the order of the triangles or of their vertices, nor on compiler flags
//    (FMA contraction included); degenerate triangles are the segment or point they span, exactly.
//  * The box and mesh wrappers are exact for the world coordinates of the corners and vertices that they
//    compute from the poses (the AABB pre-checks compare those same coordinates). One step rounds: the
//    containment test of BoxesInterfereByTriangles (a corner brought into the other box's frame) accepts
//    points up to kContainmentSlack times the scale beyond the box, so that it never answers "free" for
//    a box inside another; it can answer "interferes" for boxes apart by less than that.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

namespace swz::collision {

/// Tolerance of the containment step of BoxesInterfereByTriangles, relative to max(1, the magnitudes of
/// the coordinates and half extents involved): far above the rounding of a frame change (~1e-16).
inline constexpr double kContainmentSlack = 1e-12;

/// A triangle as three vertices. Orientation does not matter to the intersection tests.
using Triangle = std::array<Eigen::Vector3d, 3>;

/// True iff closed triangle (p1, p2, p3) and closed triangle (q1, q2, q3) share at least one point.
/// Symmetric in the two triangles and invariant under any reordering of either's vertices (exact; see
/// above).
/// Non-coplanar triangles: the paper's interval test on the line where the two planes meet, decided
/// by two orientation predicates after a rotation and swap of each triangle's vertices.
/// Coplanar triangles: projection onto the coordinate plane that drops the dominant axis of the
/// normal, then the paper's 2-D decision trees (p1 in T2, in an edge region or in a vertex region).
/// Degenerate triangles: segment-triangle, point-triangle, segment-segment... tests (see above).
bool TrianglesIntersect(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& p3,
                        const Eigen::Vector3d& q1, const Eigen::Vector3d& q2, const Eigen::Vector3d& q3);

inline bool TrianglesIntersect(const Triangle& p, const Triangle& q) {
  return TrianglesIntersect(p[0], p[1], p[2], q[0], q[1], q[2]);
}

/// The 12 triangles of the surface of the box of half edge lengths `half_extents` (m, in frame B,
/// each >= 0 and finite) centred at Bo with edges along B's axes, expressed in W. Each of the 6
/// faces is split along a diagonal into 2 triangles; every triangle (v0, v1, v2) is oriented outward:
/// (v1 - v0) x (v2 - v0) points out of the box. Order: faces +x, -x, +y, -y, +z, -z (in B), two
/// triangles each. Throws std::invalid_argument if a half extent is negative or not finite.
std::array<Triangle, 12> BoxSurfaceTriangles(const Eigen::Isometry3d& X_WB,
                                             const Eigen::Vector3d& half_extents);

/// Outcome of BoxesInterfereByTriangles for boxes A and B (closed solids).
struct BoxPairVerdict {
  bool surfaces_intersect = false;  ///< Some surface triangle of A meets some surface triangle of B.
  bool a_inside_b = false;          ///< A lies in the interior of B (only set if surfaces do not meet).
  bool b_inside_a = false;          ///< B lies in the interior of A (only set if surfaces do not meet).
  /// The solids share a point: surfaces meet (touching faces, edges or corners included) or one box
  /// is wholly inside the other.
  bool interferes() const { return surfaces_intersect || a_inside_b || b_inside_a; }
};

/// Interference of box A (pose X_WA, half extents half_a) and box B (X_WB, half_b), as in the paper:
/// the 12 x 12 surface triangles are tested pairwise (after a world-AABB pre-check of the two boxes,
/// conservative, that returns "no interference" early when they are apart). If no pair meets, one box
/// may still contain the other, which surface triangles cannot see: A is inside B iff a corner of A
/// lies in the closed box B (a corner, not the centre: the centre of A lies in B also when a small B
/// sits inside A). Exact for the world coordinates of the corners as computed from the poses, but for
/// the containment step, conservative by kContainmentSlack (see the top of this file).
/// Throws std::invalid_argument on negative or non-finite half extents.
BoxPairVerdict BoxesInterfereByTriangles(const Eigen::Isometry3d& X_WA, const Eigen::Vector3d& half_a,
                                         const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& half_b);

/// True iff some triangle of `a` (vertices in frame A, posed by X_WA) meets some triangle of `b`
/// (frame B, X_WB). Surfaces only: a mesh wholly inside the other is not detected. Brute force over
/// all pairs with a per-triangle world AABB pre-check (conservative: it never rejects a pair that
/// TrianglesIntersect would accept for the same world coordinates).
bool TriangleSetsIntersect(const std::vector<Triangle>& a, const Eigen::Isometry3d& X_WA,
                           const std::vector<Triangle>& b, const Eigen::Isometry3d& X_WB);
/// The same for triangles already placed in W (e.g. cached per pose): TriangleSetsIntersect(a_W, I,
/// b_W, I) without the copies.
bool PlacedTriangleSetsIntersect(const std::vector<Triangle>& a_W, const std::vector<Triangle>& b_W);

namespace detail {

/// Every place where TrianglesIntersect decides, for tests that check each one is reached (with each
/// verdict it can give) and agrees with an exact oracle. T1 = (p1, q1, r1) and T2 = (P2, Q2, R2)
/// are the two triangles after the rotations and swaps of the algorithm.
enum class Leaf : int {
  // Proper, non-coplanar triangles.
  kSeparatedByPlaneOfP,   ///< Q strictly on one side of P's plane: false.
  kSeparatedByPlaneOfQ,   ///< P strictly on one side of Q's plane: false.
  kIntervalsApicesOff,    ///< Interval test on the planes' line; both apices off the other's plane.
  kIntervalsApexOnPlane,  ///< Same, an apex lies on the other's plane (its edge meets it there).
  // Proper, coplanar triangles: 2-D, both counter-clockwise. First p1 against T2.
  kP1InsideT2,  ///< p1 in closed T2: true.
  // p1 strictly beyond edge line R2P2 only (edge region): T1 meets T2 iff it meets [R2, P2].
  // "x ccw of P2" means ray p1x is counter-clockwise of ray p1P2.
  kEdgeQ1InCcwOfP2,    ///< q1 on T2's side of line R2P2, at or ccw of P2: is R2 at or ccw of q1?
  kEdgeQ1InCwOfP2,     ///< q1 on T2's side of line R2P2, cw of P2: is P2 in T1?
  kEdgeQ1R1Out,        ///< q1 and r1 strictly beyond line R2P2: false.
  kEdgeR1CwOfP2,       ///< q1 beyond, r1 on T2's side but cw of P2: false.
  kEdgeR1BetweenP2R2,  ///< q1 beyond, r1 on T2's side, between P2 and R2: true.
  kEdgeR1CcwOfR2,      ///< q1 beyond, r1 on T2's side, ccw of R2: is R2 on T1's side of q1r1?
  // p1 strictly beyond edge lines Q2R2 and R2P2 (vertex region of R2).
  kVertexQ1InWedgeCcwOfP2,     ///< q1 in T2's wedge at R2, ccw of P2: is q1 at or cw of Q2?
  kVertexQ1InWedgeCwOfP2,      ///< q1 in T2's wedge at R2, at or cw of P2: is P2 in T1? (erratum)
  kVertexQ1BeyondQ2R2CcwOfQ2,  ///< q1 beyond line Q2R2 only, ccw of Q2: false.
  kVertexQ1BeyondQ2R2,         ///< q1 beyond line Q2R2 only, at or cw of Q2: r1 in, Q2 by q1r1?
  kVertexQ1R1BeyondR2P2,       ///< q1 and r1 strictly beyond line R2P2: false.
  kVertexQ1BeyondR2P2R2In,     ///< q1 beyond line R2P2, R2 on T1's side of q1r1: r1 at or ccw of P2?
  kVertexQ1BeyondR2P2R2Out,    ///< q1 beyond line R2P2, R2 past q1r1: Q2 by q1r1 and r1 in?
  // Coplanar with a projection of zero 2-D area (possible only with inexact input).
  kCoplanarFlatProjection,
  // Degenerate triangles (segments, points) in 3-D.
  kPointPoint,
  kPointSegment,
  kPointTriangle,
  kSegmentSegmentCollinear,
  kSegmentSegmentCoplanar,
  kSegmentSegmentSkew,       ///< false.
  kSegmentTriangleSameSide,  ///< Both ends strictly on one side of the plane: false.
  kSegmentTriangleCrossing,
  kSegmentTriangleCoplanar,
  kCount
};
inline constexpr int kNumLeaves = static_cast<int>(Leaf::kCount);

/// Readable name of a leaf (its enumerator without the k).
const char* LeafName(Leaf leaf);

/// hits[leaf][verdict]: how many calls ended at `leaf` returning `verdict`.
struct LeafTally {
  std::array<std::array<std::uint64_t, 2>, kNumLeaves> hits{};
};

/// Make TrianglesIntersect count, in the calling thread only, where each call ends; nullptr (the
/// default) stops counting. For tests; costs one thread-local load per call when off.
void SetLeafTally(LeafTally* tally);

}  // namespace detail
}  // namespace swz::collision
