// SPDX-License-Identifier: BSD-3-Clause
// Devillers & Guigue triangle-triangle test, written from the paper's description; every branch of the
// 2-D trees is re-derived below (the comments give the argument), because the printed trees carry an
// error in the vertex-region case (see kVertexQ1InWedgeCwOfP2; reported in llnl/axom issue #152).
//
// Conventions: Orient3D(a, b, c, d) = ((b - a) x (c - a)) . (d - a) is positive iff d lies on the
// side of plane abc that its normal (b - a) x (c - a) points to. Orient2D(a, b, c) is positive iff
// a, b, c turn counter-clockwise. "x is ccw of ray p1y" means Orient2D(p1, y, x) > 0.
#include "collision/tri_tri_intersect.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "geometry/exact_predicates.h"

namespace swz::collision {
namespace {

using geometry::Orient2DSign;
using geometry::Orient3DPlane;
using geometry::Orient3DSign;

using detail::Leaf;
using Eigen::Vector3d;

thread_local detail::LeafTally* t_tally = nullptr;

/// Records where a call ends and passes the verdict through.
bool Verdict(Leaf leaf, bool verdict) {
  if (t_tally != nullptr) ++t_tally->hits[static_cast<int>(leaf)][verdict ? 1 : 0];
  return verdict;
}

// ---------------------------------------------------------------------------------------------------
// Predicates: exact signs (exact_predicates.h). Every decision below is a sign of Orient2D or Orient3D
// of input coordinates (projections drop a coordinate, so they are input coordinates too) or a comparison
// of input coordinates; there is no other arithmetic in a decision.

Vector3d Cross(const Vector3d& u, const Vector3d& v) {
  return Vector3d(u.y() * v.z() - u.z() * v.y(), u.z() * v.x() - u.x() * v.z(),
                  u.x() * v.y() - u.y() * v.x());
}

int Orient3D(const Vector3d& a, const Vector3d& b, const Vector3d& c, const Vector3d& d) {
  return Orient3DSign(a, b, c, d);
}

struct Vec2 {
  double x;
  double y;
};

int Orient2D(const Vec2& a, const Vec2& b, const Vec2& c) {
  return Orient2DSign(a.x, a.y, b.x, b.y, c.x, c.y);
}

/// Index of the largest |n_i| (the lowest index on ties).
int DominantAxis(const Vector3d& n) {
  const Vector3d m = n.cwiseAbs();
  if (m.x() >= m.y() && m.x() >= m.z()) return 0;
  return m.y() >= m.z() ? 1 : 2;
}

/// Drops coordinate `axis`; keeps the next two in cyclic order, so that Orient2D of the projection of
/// a, b, c is the sign of component `axis` of (b - a) x (c - a) (exactly, as real numbers).
Vec2 Project(const Vector3d& p, int axis) {
  return {p[(axis + 1) % 3], p[(axis + 2) % 3]};
}

/// Exact sign of component `axis` of the normal (b - a) x (c - a).
int NormalSign(const Vector3d& a, const Vector3d& b, const Vector3d& c, int axis) {
  return Orient2D(Project(a, axis), Project(b, axis), Project(c, axis));
}

/// An axis along which the projection of plane abc is one to one: a component of the normal that is
/// exactly nonzero, trying the components in decreasing order of the rounded normal `n_rounded`.
/// -1 when a, b, c are collinear (exactly).
int ProjectionAxis(const Vector3d& a, const Vector3d& b, const Vector3d& c, const Vector3d& n_rounded) {
  const int first = DominantAxis(n_rounded);
  const int second = std::abs(n_rounded[(first + 1) % 3]) >= std::abs(n_rounded[(first + 2) % 3])
                         ? (first + 1) % 3
                         : (first + 2) % 3;
  for (const int axis : {first, second, 3 - first - second}) {
    if (NormalSign(a, b, c, axis) != 0) return axis;
  }
  return -1;
}

/// a, b, c on one line (exactly).
bool Collinear(const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  return NormalSign(a, b, c, 0) == 0 && NormalSign(a, b, c, 1) == 0 && NormalSign(a, b, c, 2) == 0;
}

/// For three collinear points given by their coordinates (dims 2 or 3), the indices of the two
/// extreme ones, ordered along the axis of widest spread (exact comparisons). Equal if all coincide.
std::pair<int, int> ExtremeIndices(const std::array<std::array<double, 3>, 3>& c, int dims) {
  int best_axis = 0;
  double best_range = -1;
  for (int k = 0; k < dims; ++k) {
    const double range = std::max({c[0][k], c[1][k], c[2][k]}) - std::min({c[0][k], c[1][k], c[2][k]});
    if (range > best_range) {
      best_range = range;
      best_axis = k;
    }
  }
  int lo = 0, hi = 0;
  for (int i = 1; i < 3; ++i) {
    if (c[i][best_axis] < c[lo][best_axis]) lo = i;
    if (c[i][best_axis] > c[hi][best_axis]) hi = i;
  }
  return {lo, hi};
}

// ---------------------------------------------------------------------------------------------------
// 2-D. A Hull2 is the convex hull of three points: a counter-clockwise triangle, a segment or a point.

struct Hull2 {
  int size = 0;  // 3, 2 or 1
  std::array<Vec2, 3> v{};
};

Hull2 MakeHull2(const Vec2& a, const Vec2& b, const Vec2& c) {
  const int o = Orient2D(a, b, c);
  if (o > 0) return {3, {a, b, c}};
  if (o < 0) return {3, {a, c, b}};
  const std::array<Vec2, 3> p = {a, b, c};
  const auto [lo, hi] = ExtremeIndices({{{a.x, a.y, 0}, {b.x, b.y, 0}, {c.x, c.y, 0}}}, 2);
  if (p[lo].x == p[hi].x && p[lo].y == p[hi].y) return {1, {p[lo], p[lo], p[lo]}};
  return {2, {p[lo], p[hi], p[hi]}};
}

/// Closed segment [a, b] (a == b allowed) against a counter-clockwise triangle t. Separating-axis
/// test: disjoint iff both ends lie strictly outside one edge line of t, or t lies strictly on one
/// side of line ab (for a segment and a triangle these are the only candidate separating directions).
bool SegmentMeetsTriangle2D(const Vec2& a, const Vec2& b, const std::array<Vec2, 3>& t) {
  for (int i = 0; i < 3; ++i) {
    const Vec2& u = t[i];
    const Vec2& w = t[(i + 1) % 3];
    if (Orient2D(u, w, a) < 0 && Orient2D(u, w, b) < 0) return false;
  }
  const int o0 = Orient2D(a, b, t[0]), o1 = Orient2D(a, b, t[1]), o2 = Orient2D(a, b, t[2]);
  return !((o0 > 0 && o1 > 0 && o2 > 0) || (o0 < 0 && o1 < 0 && o2 < 0));
}

/// Closed segments [a, b] and [c, d] (either may be a point).
bool SegmentsMeet2D(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = Orient2D(a, b, c), o2 = Orient2D(a, b, d);
  const int o3 = Orient2D(c, d, a), o4 = Orient2D(c, d, b);
  if ((o1 > 0 && o2 > 0) || (o1 < 0 && o2 < 0)) return false;
  if ((o3 > 0 && o4 > 0) || (o3 < 0 && o4 < 0)) return false;
  if (o1 == 0 && o2 == 0 && o3 == 0 && o4 == 0) {
    // All on one line (or points): they meet iff their bounding boxes do.
    return std::max(std::min(a.x, b.x), std::min(c.x, d.x)) <=
               std::min(std::max(a.x, b.x), std::max(c.x, d.x)) &&
           std::max(std::min(a.y, b.y), std::min(c.y, d.y)) <=
               std::min(std::max(a.y, b.y), std::max(c.y, d.y));
  }
  return true;  // Each straddles the other's line, and the lines are distinct.
}

// The paper's 2-D test. T1 = (p1, q1, r1) and T2 are counter-clockwise; p1 has been located outside
// T2 and T2 rotated to (P2, Q2, R2) accordingly.

/// p1 strictly beyond edge line R2P2 and on T2's side of the other two edge lines (edge region).
/// Seen from p1, T2 lies in the cone between rays p1P2 (cw) and p1R2 (ccw), behind segment E = [R2, P2],
/// so every segment from p1 into T2 crosses E: T1 meets T2 iff T1 meets E. Only R2, P2 are needed.
bool EdgeRegion(const Vec2& p1, const Vec2& q1, const Vec2& r1, const Vec2& P2, const Vec2& R2) {
  if (Orient2D(R2, P2, q1) >= 0) {
    // Edge p1q1 reaches line R2P2 at u, on the ray p1q1.
    if (Orient2D(p1, P2, q1) >= 0) {
      // Ray p1q1 is at or ccw of ray p1P2. If R2 is at or ccw of it, u lies on E. Otherwise E lies
      // strictly right of line p1q1, outside T1.
      return Verdict(Leaf::kEdgeQ1InCcwOfP2, Orient2D(p1, q1, R2) >= 0);
    }
    // u lies on line R2P2 beyond P2; T1 cuts line R2P2 in a segment through u, which reaches E iff it
    // contains P2. (Orient2D(p1, q1, P2) > 0 holds here.)
    return Verdict(Leaf::kEdgeQ1InCwOfP2, Orient2D(q1, r1, P2) >= 0 && Orient2D(r1, p1, P2) >= 0);
  }
  // q1 strictly on p1's side of line R2P2.
  if (Orient2D(R2, P2, r1) < 0) return Verdict(Leaf::kEdgeQ1R1Out, false);  // T1 strictly outside.
  // T1 cuts line R2P2 in [v, w], v on edge p1r1 (in the direction of r1), w on q1r1 (cw of v seen from p1).
  // If r1 is cw of ray p1P2, all of [v, w] is seen cw of P2: it misses E.
  if (Orient2D(p1, P2, r1) < 0) return Verdict(Leaf::kEdgeR1CwOfP2, false);
  // If r1 is between rays p1P2 and p1R2, v lies on E.
  if (Orient2D(p1, r1, R2) >= 0) return Verdict(Leaf::kEdgeR1BetweenP2R2, true);
  // v lies beyond R2, so [v, w] reaches E iff it contains R2. R2 is strictly on T1's side of r1p1 (it
  // is cw of ray p1r1), and line R2P2 separates r1 from p1 and q1, so its points inside the angle of
  // T1 at r1 all lie in T1: only edge q1r1 decides.
  return Verdict(Leaf::kEdgeR1CcwOfR2, Orient2D(q1, r1, R2) >= 0);
}

/// p1 strictly beyond edge lines Q2R2 and R2P2 (vertex region of R2). Seen from p1 the ccw order is
/// P2, R2, Q2; T1 meets T2 iff it meets the front chain [P2, R2] + [R2, Q2].
bool VertexRegion(const Vec2& p1, const Vec2& q1, const Vec2& r1, const Vec2& P2, const Vec2& Q2,
                  const Vec2& R2) {
  if (Orient2D(R2, P2, q1) >= 0) {
    if (Orient2D(Q2, R2, q1) >= 0) {
      // q1 in the wedge of T2 at R2: edge p1q1 crosses the boundary of that wedge on ray R2P2 or R2Q2.
      if (Orient2D(p1, P2, q1) > 0) {
        // Ray p1q1 strictly ccw of p1P2. At or cw of p1Q2 it crosses the front chain (q1 is behind it);
        // strictly ccw of p1Q2, the whole cone of T1 at p1 lies ccw of T2's cone: disjoint.
        return Verdict(Leaf::kVertexQ1InWedgeCcwOfP2, Orient2D(p1, Q2, q1) <= 0);
      }
      // Ray p1q1 at or cw of p1P2: p1q1 meets line R2P2 at or beyond P2, so (as in the edge region)
      // T1 reaches [P2, R2] iff it contains P2, and it cannot reach [R2, Q2] without containing P2.
      // Erratum (reported in llnl/axom issue #152): the paper's tree tests r1 against line R2P2 here;
      // the right test is P2 in T1, i.e. P2 on T1's side of q1r1 and of r1p1 (p1q1 is known). Example: P2 =
      // (16, 0), Q2 = (0, 16), R2 = (0, 0), T1 = (-4, -4), (100, 16), (8, -1) meet at P2 although r1 is
      // beyond line R2P2.
      return Verdict(Leaf::kVertexQ1InWedgeCwOfP2, Orient2D(q1, r1, P2) >= 0 && Orient2D(r1, p1, P2) >= 0);
    }
    // q1 on T2's side of line R2P2 but strictly beyond line Q2R2 (like p1): p1q1 crosses line R2P2
    // beyond R2, away from P2, so ray p1q1 is strictly ccw of p1R2 and T1 misses [P2, R2].
    // If q1 is strictly ccw of p1Q2 as well, T1's cone at p1 misses T2's: disjoint.
    if (Orient2D(p1, Q2, q1) > 0) return Verdict(Leaf::kVertexQ1BeyondQ2R2CcwOfQ2, false);
    // Otherwise T1 reaches [R2, Q2] iff r1 is on T2's side of line Q2R2 (else T1 is strictly beyond it)
    // and Q2 is on T1's side of q1r1 (T1's cut of line Q2R2 starts on the Q2 side of R2, on ray p1r1).
    return Verdict(Leaf::kVertexQ1BeyondQ2R2, Orient2D(Q2, R2, r1) >= 0 && Orient2D(q1, r1, Q2) >= 0);
  }
  // q1 strictly beyond line R2P2, like p1.
  if (Orient2D(R2, P2, r1) < 0) return Verdict(Leaf::kVertexQ1R1BeyondR2P2, false);  // T1 strictly beyond.
  if (Orient2D(q1, r1, R2) >= 0) {
    // R2 on T1's side of its far edge q1r1. If r1 is at or ccw of ray p1P2, T1's cut of line R2P2 reaches
    // [P2, R2] (R2 itself, or the point of p1r1 on it). If r1 is strictly cw of p1P2, every direction
    // of T1 that points to T2's side of line R2P2 is cw of P2, and all of T2 is seen ccw of P2.
    return Verdict(Leaf::kVertexQ1BeyondR2P2R2In, Orient2D(p1, P2, r1) >= 0);
  }
  // R2 strictly beyond q1r1. Then T1 misses [P2, R2] (r1 is seen strictly ccw of R2), and it reaches
  // [R2, Q2] iff q1r1 crosses it: Q2 on T1's side of q1r1 and r1 on T2's side of line Q2R2 (then q1 is
  // strictly beyond line Q2R2, so the crossing point lies on edge q1r1).
  return Verdict(Leaf::kVertexQ1BeyondR2P2R2Out, Orient2D(q1, r1, Q2) >= 0 && Orient2D(Q2, R2, r1) >= 0);
}

/// Counter-clockwise triangles t1 = (p1, q1, r1) and t2 = (p2, q2, r2): locate p1 against t2's edge
/// lines (inside, one of 3 edge regions or one of 3 vertex regions), rotate t2 to the canonical case.
bool TrianglesMeet2D(const std::array<Vec2, 3>& t1, const std::array<Vec2, 3>& t2) {
  const Vec2 &p1 = t1[0], &q1 = t1[1], &r1 = t1[2];
  const Vec2 &p2 = t2[0], &q2 = t2[1], &r2 = t2[2];
  const int o_pq = Orient2D(p2, q2, p1), o_qr = Orient2D(q2, r2, p1), o_rp = Orient2D(r2, p2, p1);
  if (o_pq >= 0) {
    if (o_qr >= 0) {
      if (o_rp >= 0) return Verdict(Leaf::kP1InsideT2, true);
      return EdgeRegion(p1, q1, r1, /*P2=*/p2, /*R2=*/r2);  // beyond r2p2 only
    }
    if (o_rp >= 0) return EdgeRegion(p1, q1, r1, /*P2=*/r2, /*R2=*/q2);  // beyond q2r2 only
    return VertexRegion(p1, q1, r1, p2, q2, r2);                         // beyond q2r2 and r2p2: at r2
  }
  if (o_qr >= 0) {
    if (o_rp >= 0) return EdgeRegion(p1, q1, r1, /*P2=*/q2, /*R2=*/p2);  // beyond p2q2 only
    return VertexRegion(p1, q1, r1, q2, r2, p2);                         // beyond r2p2 and p2q2: at p2
  }
  return VertexRegion(p1, q1, r1, r2, p2, q2);  // beyond p2q2 and q2r2: at q2
}

/// Any two 2-D hulls.
bool HullsMeet2D(const Hull2& h1, const Hull2& h2) {
  if (h1.size == 3 && h2.size == 3) return TrianglesMeet2D(h1.v, h2.v);
  if (h1.size == 3) return SegmentMeetsTriangle2D(h2.v[0], h2.v[1], h1.v);
  if (h2.size == 3) return SegmentMeetsTriangle2D(h1.v[0], h1.v[1], h2.v);
  return SegmentsMeet2D(h1.v[0], h1.v[1], h2.v[0], h2.v[1]);
}

Hull2 ProjectHull(const Triangle& t, int axis) {
  return MakeHull2(Project(t[0], axis), Project(t[1], axis), Project(t[2], axis));
}

// ---------------------------------------------------------------------------------------------------
// 3-D, proper triangles.

bool StrictlyOneSide(const std::array<int, 3>& d) {
  return (d[0] > 0 && d[1] > 0 && d[2] > 0) || (d[0] < 0 && d[1] < 0 && d[2] < 0);
}

bool AllZero(const std::array<int, 3>& d) {
  return d[0] == 0 && d[1] == 0 && d[2] == 0;
}

/// The vertex of a triangle that lies alone on its side of the other triangle's plane.
struct Apex {
  int index;      ///< Vertex to rotate to the front.
  bool positive;  ///< The apex is on the positive side (else flip the other triangle).
  bool on_plane;  ///< The apex lies on the plane (its two neighbours are then strictly on one side).
};

/// d: signed distances (up to a positive factor) of the vertices to the other triangle's plane;
/// neither all zero nor all strictly of one sign. Finds k and s = +-1 with s d[k] >= 0 and
/// s d[k+1], s d[k+2] <= 0 so that both edges from vertex k meet the plane in one point each:
/// if d[k] = 0 the other two must be nonzero, which rules out e.g. (0, 0, +) with k = 0.
Apex FindApex(const std::array<int, 3>& d) {
  for (int k = 0; k < 3; ++k) {
    const int a = d[k], b = d[(k + 1) % 3], c = d[(k + 2) % 3];
    if (a > 0 && b <= 0 && c <= 0) return {k, true, false};
    if (a < 0 && b >= 0 && c >= 0) return {k, false, false};
  }
  // Only (0, +, +) and (0, -, -) up to rotation remain.
  for (int k = 0; k < 3; ++k) {
    const int b = d[(k + 1) % 3], c = d[(k + 2) % 3];
    if (d[k] == 0 && b > 0 && c > 0) return {k, false, true};
    if (d[k] == 0 && b < 0 && c < 0) return {k, true, true};
  }
  return {0, true, false};  // Unreachable for inputs satisfying the precondition.
}

Triangle Rotated(const Triangle& t, int k) {
  return {t[k], t[(k + 1) % 3], t[(k + 2) % 3]};
}

/// Coplanar proper triangles: 2-D test in a coordinate plane onto which p's plane projects one to one.
bool CoplanarTrianglesIntersect(const Triangle& p, const Vector3d& n_p, const Triangle& q) {
  const int axis = ProjectionAxis(p[0], p[1], p[2], n_p);
  const Hull2 hp = ProjectHull(p, axis), hq = ProjectHull(q, axis);
  if (hp.size == 3 && hq.size == 3) return TrianglesMeet2D(hp.v, hq.v);
  return Verdict(Leaf::kCoplanarFlatProjection, HullsMeet2D(hp, hq));
}

/// Proper triangles p, q with rounded normals n_p = (p1 - p0) x (p2 - p0) and their planes (p0, p1, p2),
/// (q0, q1, q2) for the orientation predicates.
bool ProperTrianglesIntersect(const Triangle& p, const Vector3d& n_p, const Orient3DPlane& plane_p,
                              const Triangle& q, const Orient3DPlane& plane_q) {
  std::array<int, 3> dq, dp;
  for (int i = 0; i < 3; ++i) dq[i] = plane_p.Side(q[i]);
  if (StrictlyOneSide(dq)) return Verdict(Leaf::kSeparatedByPlaneOfP, false);
  for (int i = 0; i < 3; ++i) dp[i] = plane_q.Side(p[i]);
  if (StrictlyOneSide(dp)) return Verdict(Leaf::kSeparatedByPlaneOfQ, false);
  // Exact signs: either all of dq and dp vanish (coplanar) or none of the two triples does.
  if (AllZero(dq) || AllZero(dp)) return CoplanarTrianglesIntersect(p, n_p, q);

  // Rotate each triangle so that its apex comes first; swapping the last two vertices of the OTHER
  // triangle (which flips the other's normal) puts the apex on the non-negative side. The rotation
  // and the swap commute here because each triangle is rotated by its own apex and swapped by the
  // other's: rotations keep a triangle's normal, swaps keep its first vertex.
  const Apex ap = FindApex(dp), aq = FindApex(dq);
  Triangle a = Rotated(p, ap.index), b = Rotated(q, aq.index);
  if (!ap.positive) std::swap(b[1], b[2]);
  if (!aq.positive) std::swap(a[1], a[2]);
  // Now a0 is on the non-negative side of plane b (oriented by b0 b1 b2), a1 and a2 on the
  // non-positive side, and symmetrically for b0. Edges a0a1, a0a2 cut the line L of the two planes at
  // i, j; edges b0b1, b0b2 at k, l. Orient3D(a0, a1, b0, b1) vanishes iff lines a0a1 and b0b1 meet,
  // i.e. iff i = k, and its sign tells on which side of k the point i lies along L; likewise
  // Orient3D(a0, a2, b2, b0) compares j and l. Intervals [i, j] and [l, k] overlap iff both <= 0.
  const bool verdict = Orient3D(a[0], a[1], b[0], b[1]) <= 0 && Orient3D(a[0], a[2], b[2], b[0]) <= 0;
  return Verdict(ap.on_plane || aq.on_plane ? Leaf::kIntervalsApexOnPlane : Leaf::kIntervalsApicesOff,
                 verdict);
}

// ---------------------------------------------------------------------------------------------------
// 3-D, degenerate triangles.

/// Convex hull of a triangle's vertices: a proper triangle, a segment [a, b] or a point a. n is the
/// normal as rounded (it only orders the projection axes to try; ProjectionAxis decides exactly).
struct Hull3 {
  int size = 0;  // 3, 2 or 1
  Triangle t{};
  Vector3d n = Vector3d::Zero();
  Orient3DPlane plane;  ///< Of t, when size == 3.
};

Hull3 MakeHull3(const Vector3d& p1, const Vector3d& p2, const Vector3d& p3) {
  Hull3 h;
  h.t = {p1, p2, p3};
  h.n = Cross(p2 - p1, p3 - p1);
  if (!Collinear(p1, p2, p3)) {
    h.size = 3;
    h.plane = Orient3DPlane(p1, p2, p3);
    return h;
  }
  const auto [lo, hi] =
      ExtremeIndices({{{p1.x(), p1.y(), p1.z()}, {p2.x(), p2.y(), p2.z()}, {p3.x(), p3.y(), p3.z()}}}, 3);
  const Vector3d a = h.t[lo], b = h.t[hi];
  h.t = {a, b, b};
  h.size = (a == b) ? 1 : 2;
  return h;
}

bool PointOnSegment(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  if (!Collinear(a, b, p)) return false;
  for (int k = 0; k < 3; ++k) {
    if (p[k] < std::min(a[k], b[k]) || p[k] > std::max(a[k], b[k])) return false;
  }
  return true;
}

/// Closed segments [a, b] and [c, d], a != b, c != d.
bool SegmentsIntersect3D(const Vector3d& a, const Vector3d& b, const Vector3d& c, const Vector3d& d) {
  const Vector3d u = b - a;
  const bool c_on_line = Collinear(a, b, c), d_on_line = Collinear(a, b, d);
  if (c_on_line && d_on_line) {
    // One line: compare the intervals along an axis where a and b differ (the rounded u is zero in a
    // component exactly when a and b agree in it, so its dominant component is one).
    const int k = DominantAxis(u);
    const bool meet = std::max(std::min(a[k], b[k]), std::min(c[k], d[k])) <=
                      std::min(std::max(a[k], b[k]), std::max(c[k], d[k]));
    return Verdict(Leaf::kSegmentSegmentCollinear, meet);
  }
  if (Orient3D(a, b, c, d) != 0) return Verdict(Leaf::kSegmentSegmentSkew, false);
  // Coplanar: project along an axis onto which the common plane projects one to one.
  const int axis =
      c_on_line ? ProjectionAxis(a, b, d, Cross(u, d - a)) : ProjectionAxis(a, b, c, Cross(u, c - a));
  return Verdict(Leaf::kSegmentSegmentCoplanar,
                 SegmentsMeet2D(Project(a, axis), Project(b, axis), Project(c, axis), Project(d, axis)));
}

/// Closed segment [a, b] (a != b) against proper triangle t with normal n.
bool SegmentTriangleIntersect3D(const Vector3d& a, const Vector3d& b, const Triangle& t, const Vector3d& n) {
  const int da = Orient3D(t[0], t[1], t[2], a), db = Orient3D(t[0], t[1], t[2], b);
  if ((da > 0 && db > 0) || (da < 0 && db < 0)) return Verdict(Leaf::kSegmentTriangleSameSide, false);
  if (da == 0 && db == 0) {
    const int axis = ProjectionAxis(t[0], t[1], t[2], n);
    Hull2 s;
    s.size = 2;
    s.v = {Project(a, axis), Project(b, axis), Project(b, axis)};
    return Verdict(Leaf::kSegmentTriangleCoplanar, HullsMeet2D(ProjectHull(t, axis), s));
  }
  // Line ab crosses the plane at one point x of [a, b]. Orient3D(a, b, t_i, t_j) = ((b - a) . n_hat) *
  // (twice the signed area of x t_i t_j), so x is in closed t iff the three have one sign (or vanish).
  const int v0 = Orient3D(a, b, t[0], t[1]), v1 = Orient3D(a, b, t[1], t[2]), v2 = Orient3D(a, b, t[2], t[0]);
  return Verdict(Leaf::kSegmentTriangleCrossing,
                 (v0 >= 0 && v1 >= 0 && v2 >= 0) || (v0 <= 0 && v1 <= 0 && v2 <= 0));
}

bool PointInTriangle3D(const Vector3d& p, const Triangle& t, const Vector3d& n) {
  if (Orient3D(t[0], t[1], t[2], p) != 0) return Verdict(Leaf::kPointTriangle, false);
  const int axis = ProjectionAxis(t[0], t[1], t[2], n);
  Hull2 s;
  s.size = 1;
  s.v = {Project(p, axis), Project(p, axis), Project(p, axis)};
  return Verdict(Leaf::kPointTriangle, HullsMeet2D(ProjectHull(t, axis), s));
}

/// Hulls with h1.size >= h2.size, not both triangles.
bool DegenerateHullsIntersect(const Hull3& h1, const Hull3& h2) {
  const Vector3d& a = h1.t[0];
  const Vector3d& b = h1.t[1];
  const Vector3d& c = h2.t[0];
  const Vector3d& d = h2.t[1];
  if (h1.size == 3) {
    return h2.size == 2 ? SegmentTriangleIntersect3D(c, d, h1.t, h1.n) : PointInTriangle3D(c, h1.t, h1.n);
  }
  if (h1.size == 2) {
    return h2.size == 2 ? SegmentsIntersect3D(a, b, c, d)
                        : Verdict(Leaf::kPointSegment, PointOnSegment(c, a, b));
  }
  return Verdict(Leaf::kPointPoint, a == c);
}

/// TrianglesIntersect on prepared hulls (their planes computed once for many pairs).
bool HullsIntersect(const Hull3& hp, const Hull3& hq) {
  if (hp.size == 3 && hq.size == 3) return ProperTrianglesIntersect(hp.t, hp.n, hp.plane, hq.t, hq.plane);
  return hp.size >= hq.size ? DegenerateHullsIntersect(hp, hq) : DegenerateHullsIntersect(hq, hp);
}

Hull3 MakeHull3(const Triangle& t) {
  return MakeHull3(t[0], t[1], t[2]);
}

// ---------------------------------------------------------------------------------------------------
// Boxes.

void CheckHalfExtents(const char* function, const char* argument, const Vector3d& h) {
  if (h.allFinite() && (h.array() >= 0).all()) return;
  std::ostringstream message;
  message << function << ": " << argument << " must be finite and >= 0, got (" << h.x() << ", " << h.y()
          << ", " << h.z() << ")";
  throw std::invalid_argument(message.str());
}

/// Corner i of the box in W: bit k of i set means +half_extents[k] along axis k of B.
std::array<Vector3d, 8> BoxCorners(const Eigen::Isometry3d& X_WB, const Vector3d& half_extents) {
  std::array<Vector3d, 8> corners;
  for (int i = 0; i < 8; ++i) {
    const Vector3d p_BoC_B((i & 1) ? half_extents.x() : -half_extents.x(),
                           (i & 2) ? half_extents.y() : -half_extents.y(),
                           (i & 4) ? half_extents.z() : -half_extents.z());
    corners[i] = X_WB * p_BoC_B;
  }
  return corners;
}

std::array<Triangle, 12> TrianglesFromCorners(const std::array<Vector3d, 8>& c) {
  std::array<Triangle, 12> triangles;
  int n = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = 1 << ((axis + 1) % 3), v = 1 << ((axis + 2) % 3);
    for (const bool plus : {true, false}) {
      const int base = plus ? (1 << axis) : 0;
      // Going (-,-) (+,-) (+,+) (-,+) in the (u, v) axes turns about e_u x e_v = +e_axis.
      std::array<int, 4> quad = {base, base | u, base | u | v, base | v};
      if (!plus) std::swap(quad[1], quad[3]);
      triangles[n++] = {c[quad[0]], c[quad[1]], c[quad[2]]};
      triangles[n++] = {c[quad[0]], c[quad[2]], c[quad[3]]};
    }
  }
  return triangles;
}

struct Aabb {
  Vector3d lo = Vector3d::Constant(INFINITY);
  Vector3d hi = Vector3d::Constant(-INFINITY);
  void Add(const Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool Overlaps(const Aabb& o) const {
    return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all();
  }
};

Aabb BoundsOf(const Triangle& t) {
  Aabb box;
  for (const Vector3d& p : t) box.Add(p);
  return box;
}

/// p_W in the closed box (X_WB, half_extents) grown by kContainmentSlack (relative to the box's scale):
/// conservative, the frame change rounds (see BoxesInterfereByTriangles).
bool PointInBox(const Vector3d& p_W, const Eigen::Isometry3d& X_WB, const Vector3d& half_extents) {
  const Vector3d p_B = X_WB.linear().transpose() * (p_W - X_WB.translation());
  const double scale = std::max(
      {1.0, half_extents.maxCoeff(), X_WB.translation().cwiseAbs().maxCoeff(), p_W.cwiseAbs().maxCoeff()});
  return (p_B.cwiseAbs().array() <= half_extents.array() + kContainmentSlack * scale).all();
}

}  // namespace

bool TrianglesIntersect(const Vector3d& p1, const Vector3d& p2, const Vector3d& p3, const Vector3d& q1,
                        const Vector3d& q2, const Vector3d& q3) {
  return HullsIntersect(MakeHull3(p1, p2, p3), MakeHull3(q1, q2, q3));
}

std::array<Triangle, 12> BoxSurfaceTriangles(const Eigen::Isometry3d& X_WB, const Vector3d& half_extents) {
  CheckHalfExtents("BoxSurfaceTriangles", "half_extents", half_extents);
  return TrianglesFromCorners(BoxCorners(X_WB, half_extents));
}

BoxPairVerdict BoxesInterfereByTriangles(const Eigen::Isometry3d& X_WA, const Vector3d& half_a,
                                         const Eigen::Isometry3d& X_WB, const Vector3d& half_b) {
  CheckHalfExtents("BoxesInterfereByTriangles", "half_a", half_a);
  CheckHalfExtents("BoxesInterfereByTriangles", "half_b", half_b);
  const std::array<Vector3d, 8> corners_a = BoxCorners(X_WA, half_a), corners_b = BoxCorners(X_WB, half_b);
  Aabb box_a, box_b;
  for (const Vector3d& p : corners_a) box_a.Add(p);
  for (const Vector3d& p : corners_b) box_b.Add(p);
  BoxPairVerdict verdict;
  if (!box_a.Overlaps(box_b)) return verdict;  // Contains every triangle and the containment cases.

  const std::array<Triangle, 12> tri_a = TrianglesFromCorners(corners_a),
                                 tri_b = TrianglesFromCorners(corners_b);
  std::array<Hull3, 12> hulls_b;
  for (int j = 0; j < 12; ++j) hulls_b[j] = MakeHull3(tri_b[j]);
  for (const Triangle& s : tri_a) {
    const Hull3 hull_s = MakeHull3(s);
    for (const Hull3& hull_t : hulls_b) {
      if (HullsIntersect(hull_s, hull_t)) {
        verdict.surfaces_intersect = true;
        return verdict;
      }
    }
  }
  // Surfaces apart: each box is inside the other or outside it, and any surface point tells which.
  verdict.a_inside_b = PointInBox(corners_a[0], X_WB, half_b);
  verdict.b_inside_a = PointInBox(corners_b[0], X_WA, half_a);
  return verdict;
}

namespace {

using PlacedTriangles = std::vector<std::pair<const Triangle*, Aabb>>;

PlacedTriangles Bounded(const std::vector<Triangle>& triangles_W, Aabb* all) {
  PlacedTriangles out;
  out.reserve(triangles_W.size());
  for (const Triangle& t : triangles_W) {
    out.emplace_back(&t, BoundsOf(t));
    all->Add(out.back().second.lo);
    all->Add(out.back().second.hi);
  }
  return out;
}

bool BoundedSetsIntersect(const PlacedTriangles& a, const Aabb& all_a, const PlacedTriangles& b,
                          const Aabb& all_b) {
  // Only triangles that reach into the other set's box can meet one of its triangles (conservative:
  // the boxes are of the same world coordinates that TrianglesIntersect sees).
  std::vector<size_t> near_b;
  std::vector<Hull3> hulls_b;  // each triangle's hull (its degeneracy, by exact predicates) once
  for (size_t j = 0; j < b.size(); ++j) {
    if (!b[j].second.Overlaps(all_a)) continue;
    near_b.push_back(j);
    hulls_b.push_back(MakeHull3(*b[j].first));
  }
  if (near_b.empty()) return false;
  for (const auto& [s, box_s] : a) {
    if (!box_s.Overlaps(all_b)) continue;
    std::optional<Hull3> hull_s;
    for (size_t n = 0; n < near_b.size(); ++n) {
      if (!box_s.Overlaps(b[near_b[n]].second)) continue;
      if (!hull_s) hull_s = MakeHull3(*s);
      if (HullsIntersect(*hull_s, hulls_b[n])) return true;
    }
  }
  return false;
}

}  // namespace

bool PlacedTriangleSetsIntersect(const std::vector<Triangle>& a_W, const std::vector<Triangle>& b_W) {
  Aabb all_a, all_b;
  const PlacedTriangles a = Bounded(a_W, &all_a), b = Bounded(b_W, &all_b);
  return BoundedSetsIntersect(a, all_a, b, all_b);
}

bool TriangleSetsIntersect(const std::vector<Triangle>& a, const Eigen::Isometry3d& X_WA,
                           const std::vector<Triangle>& b, const Eigen::Isometry3d& X_WB) {
  auto to_world = [](const std::vector<Triangle>& mesh, const Eigen::Isometry3d& X) {
    std::vector<Triangle> out;
    out.reserve(mesh.size());
    for (const Triangle& t : mesh) out.push_back({X * t[0], X * t[1], X * t[2]});
    return out;
  };
  return PlacedTriangleSetsIntersect(to_world(a, X_WA), to_world(b, X_WB));
}

namespace detail {

const char* LeafName(Leaf leaf) {
  switch (leaf) {
    case Leaf::kSeparatedByPlaneOfP: return "SeparatedByPlaneOfP";
    case Leaf::kSeparatedByPlaneOfQ: return "SeparatedByPlaneOfQ";
    case Leaf::kIntervalsApicesOff: return "IntervalsApicesOff";
    case Leaf::kIntervalsApexOnPlane: return "IntervalsApexOnPlane";
    case Leaf::kP1InsideT2: return "P1InsideT2";
    case Leaf::kEdgeQ1InCcwOfP2: return "EdgeQ1InCcwOfP2";
    case Leaf::kEdgeQ1InCwOfP2: return "EdgeQ1InCwOfP2";
    case Leaf::kEdgeQ1R1Out: return "EdgeQ1R1Out";
    case Leaf::kEdgeR1CwOfP2: return "EdgeR1CwOfP2";
    case Leaf::kEdgeR1BetweenP2R2: return "EdgeR1BetweenP2R2";
    case Leaf::kEdgeR1CcwOfR2: return "EdgeR1CcwOfR2";
    case Leaf::kVertexQ1InWedgeCcwOfP2: return "VertexQ1InWedgeCcwOfP2";
    case Leaf::kVertexQ1InWedgeCwOfP2: return "VertexQ1InWedgeCwOfP2";
    case Leaf::kVertexQ1BeyondQ2R2CcwOfQ2: return "VertexQ1BeyondQ2R2CcwOfQ2";
    case Leaf::kVertexQ1BeyondQ2R2: return "VertexQ1BeyondQ2R2";
    case Leaf::kVertexQ1R1BeyondR2P2: return "VertexQ1R1BeyondR2P2";
    case Leaf::kVertexQ1BeyondR2P2R2In: return "VertexQ1BeyondR2P2R2In";
    case Leaf::kVertexQ1BeyondR2P2R2Out: return "VertexQ1BeyondR2P2R2Out";
    case Leaf::kCoplanarFlatProjection: return "CoplanarFlatProjection";
    case Leaf::kPointPoint: return "PointPoint";
    case Leaf::kPointSegment: return "PointSegment";
    case Leaf::kPointTriangle: return "PointTriangle";
    case Leaf::kSegmentSegmentCollinear: return "SegmentSegmentCollinear";
    case Leaf::kSegmentSegmentCoplanar: return "SegmentSegmentCoplanar";
    case Leaf::kSegmentSegmentSkew: return "SegmentSegmentSkew";
    case Leaf::kSegmentTriangleSameSide: return "SegmentTriangleSameSide";
    case Leaf::kSegmentTriangleCrossing: return "SegmentTriangleCrossing";
    case Leaf::kSegmentTriangleCoplanar: return "SegmentTriangleCoplanar";
    case Leaf::kCount: break;
  }
  return "?";
}

void SetLeafTally(LeafTally* tally) {
  t_tally = tally;
}

}  // namespace detail
}  // namespace swz::collision
