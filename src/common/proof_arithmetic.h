// SPDX-License-Identifier: BSD-3-Clause
// The arithmetic of a proof outside the interval and affine forms (private header of the swz library).
//
// A safe radius and the test "this disk holds that cell" are decided from numbers computed in double
// precision from a pose: a margin at the disk's centre (a leg's distance, sigma_min, a joint's room, a
// pair's clearance), a rate bound, a cell's reach from its centre, a heave half-extent. Each such number
// is a chain of at most a few hundred correctly rounded operations (each within DBL_EPSILON / 2 of its
// exact result) on non-negative terms, or a difference formulated without cancellation (KneeSine), with
// glibc's sin, cos, atan2 within 1 ulp and sqrt correctly rounded; so it lies within 1e-13 of its exact
// value relative to its scale (the largest magnitude in its chain; a leg distance d, whose chain holds a,
// b, the heights and the heave, is judged at l + r, which robot_model.h's kMaxDimensionRatio keeps within
// a factor that holds d to 1e-13 (l + r)). A proof gives that away once, through
// the functions below, with one stated allowance kProofAllowanceRel = 1e-12 (tenfold over it):
//   - a safe step is (m - 1e-12 m_scale - w h (1 + 1e-12)) / v, times (1 - 1e-12): margins are lowered
//     by the allowance of their scale, rates and heave travel raised (SafeStepRad);
//   - a disk of radius s holds a cell whose computed farthest point is at distance d from its computed
//     centre when s >= d (1 + 1e-12) + 1e-12 c, c the cell's largest coordinate (DiskHolds): so the cell's
//     exact points, its sides' angles and the rounded unit vectors of those sides (polar_cells.h) all lie
//     in the disk;
//   - a heave range [z_lo, z_hi] is covered from z_mid by the half-extent CoveringHalfHeave, and one heave
//     range holds another by CoversHeaveRange. Heaves themselves (a slice's z, a midpoint of two) are
//     exact by definition: the proof is over the heaves the search names. A segment's own heaves are
//     interpolated, so `swz path` widens its pieces by their rounding (heave_proofs.cpp, ProveSegment).
// The interval and affine forms (kinematics/interval.h) round outward on their own and need none of this.
// A -ffast-math build would void every line of it: this header and interval.h refuse to compile then.
#pragma once

#ifdef __FAST_MATH__
#error "swz's proofs need IEEE 754 arithmetic: build without -ffast-math (and -Ofast)"
#endif

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "swz/angles.h"

namespace swz {

/// The one relative allowance of a proof's arithmetic outside the interval forms (see above).
inline constexpr double kProofAllowanceRel = 1e-12;

/// The tilt step (rad) that a margin survives. `margin` is its value at the centre pose (its units;
/// HUGE_VAL for an unbounded one), known to within kProofAllowanceRel * margin_scale; `rate` bounds its
/// change per rad of tilt, `heave_rate` per metre of heave over the heave half-extent `heave_half_m` (m).
/// Rules: an unbounded margin allows any step (HUGE_VAL), even at an unbounded rate; an unbounded rate
/// with a finite margin allows none; h = 0 ignores the heave rate, even unbounded. Never negative or NaN.
inline double SafeStepRad(double margin, double margin_scale, double rate, double heave_rate = 0,
                          double heave_half_m = 0) {
  if (margin == HUGE_VAL) return HUGE_VAL;
  double left = margin - kProofAllowanceRel * margin_scale;
  if (heave_half_m > 0) left -= heave_rate * heave_half_m * (1 + kProofAllowanceRel);
  if (!(left > 0) || !(rate < HUGE_VAL)) return 0.0;
  return left / rate * (1 - kProofAllowanceRel);
}

/// A radius (rad) that surely holds a set whose computed radius about its centre is `reach_rad`, its
/// coordinates at most `scale_rad` in magnitude: what DiskHolds compares against, for callers that pass a
/// radius on (a disk of pairs proven free, say).
inline double ReachUpRad(double reach_rad, double scale_rad) {
  return reach_rad * (1 + kProofAllowanceRel) + kProofAllowanceRel * scale_rad;
}

/// True when the disk of radius `safe_rad` about a cell's computed centre holds the whole cell: its
/// computed farthest point is `reach_rad` from that centre, its coordinates at most `scale_rad` in
/// magnitude (both rad; the cell's outer radius, plus the centre's offset for a moved disk).
inline bool DiskHolds(double safe_rad, double reach_rad, double scale_rad) {
  return safe_rad >= ReachUpRad(reach_rad, scale_rad);
}

/// What is left (rad) of a disk of radius `radius_rad` about a point (da, db) (rad) away from the disk's
/// centre, coordinates at most `scale_rad` in magnitude: a disk about the point inside the first; 0 when
/// the point is not surely inside. The disk's own centre (da = db = 0, nothing computed) keeps all of it.
inline double DiskLeftRad(double radius_rad, double da, double db, double scale_rad) {
  if (da == 0 && db == 0) return radius_rad;
  const double left =
      radius_rad * (1 - kProofAllowanceRel) - ReachUpRad(std::sqrt(da * da + db * db), scale_rad);
  return left > 0 ? left : 0.0;
}

/// 2 (pi - kPi): what 2 pi exceeds 2 kPi by (rad; kPi is the double just below pi), within DBL_EPSILON / 2
/// of it, relative. A star polygon's last sector ends at vertex 0's direction, 2 pi, which no double is.
inline constexpr double kTwoPiAboveTwoKPiRad = 2.4492935982947064e-16;

/// 2 pi - w (rad) for 0 <= w <= 2 kPi: (2 kPi - w), exact by Sterbenz for w >= kPi, plus what 2 pi
/// exceeds 2 kPi by, one rounding in all. The angle from w to a star polygon's vertex 0 seen as its last.
inline double AngleToTwoPiRad(double w_rad) {
  return (2 * kPi - w_rad) + kTwoPiAboveTwoKPiRad;
}

/// An upper bound (rad) on the tilt at which the ray of direction w leaves the triangle (0, p0, p1), p0
/// at tilt r0_rad on direction w0 and p1 at r1_rad on w1 (r0, r1 >= 0; w0 <= w <= w1, w1 - w0 <= 2 pi / 3:
/// a star polygon's sector, at least three of them): `from0_rad` = w - w0 and `to1_rad` = w1 - w, each
/// within DBL_EPSILON / 2 of its exact value, relative (a rounded difference of the exact angles, say).
/// The ray meets the chord p0 p1 at the polar equation of its line,
///   t = r0 r1 sin(a0 + a1) / (r0 sin a0 + r1 sin a1),  a0 = w - w0, a1 = w1 - w,
/// and ends at p0 (a0 = 0: r0) or at p1 (a1 = 0: r1) on the sides; a zero vertex leaves only those. Every
/// term is non-negative, so the computed t is a chain of nine correctly rounded operations and three sines
/// (glibc: 1 ulp; sin x grows an argument's relative error by |x cot x| <= 1.21 for x <= 2 pi / 3): within
/// 12 DBL_EPSILON of exact, relative, far inside the one allowance, by which it is raised; and never above
/// max(r0, r1), exact (the tilt along a chord is convex, at most its larger end). The vector form
/// p0 x (p1 - p0) / (u x (p1 - p0)), with its cancelling difference of rounded vectors, has no such bound.
/// Radii within a factor 1e-100 of each other are normalised first (no product underflows); a smaller
/// ratio gives max(r0, r1).
inline double ChordTiltUpRad(double r0_rad, double r1_rad, double from0_rad, double to1_rad) {
  if (from0_rad == 0) return r0_rad;
  if (to1_rad == 0) return r1_rad;
  if (r0_rad == 0 || r1_rad == 0) return 0.0;
  const double top = std::max(r0_rad, r1_rad), q0 = r0_rad / top, q1 = r1_rad / top;
  if (!(std::min(q0, q1) >= 1e-100)) return top;
  const double t =
      top * (q0 * q1 * std::sin(from0_rad + to1_rad)) / (q0 * std::sin(from0_rad) + q1 * std::sin(to1_rad));
  return std::min(top, t * (1 + kProofAllowanceRel));
}

/// The ends (its units) of an interval that surely holds every value within `reach` of the exact value
/// behind `value`: `value` computed to within kProofAllowanceRel * scale of it (the margins' contract
/// above), `reach` >= 0 to within its own few roundings, |value| <= scale. The reach is raised by the
/// allowance, the ends moved out by the allowance of the scale, which also covers their two roundings
/// (each within DBL_EPSILON / 2 of |value| + reach). lo <= value - reach, hi >= value + reach.
struct Within {
  double lo, hi;
};
inline Within WithinReach(double value, double reach, double scale) {
  const double out = reach * (1 + kProofAllowanceRel) + kProofAllowanceRel * scale;
  return {value - out, value + out};
}

/// The room a heave half-extent gets (relative): so much over one subtraction's rounding that a range's
/// halves, their rounded midpoints included, fit in it (CoversHeaveRange) down to ranges of a micrometre
/// at heaves of a few metres; so the proofs over nested heave ranges reuse each other's disks.
inline constexpr double kHeaveRoomRel = 1e-9;

/// The heave half-extent (m) about `z_mid_m` that covers [z_lo_m, z_hi_m] (z_lo_m <= z_mid_m <= z_hi_m,
/// heaves the proof takes as exact: slices' heaves and their midpoints): the larger distance to an end,
/// one correctly rounded subtraction, raised by kHeaveRoomRel.
inline double CoveringHalfHeave(double z_lo_m, double z_mid_m, double z_hi_m) {
  return std::max(z_mid_m - z_lo_m, z_hi_m - z_mid_m) * (1 + kHeaveRoomRel);
}

/// True when [z - h, z + h] surely lies in [z0 - h0, z0 + h0] (m): |z - z0| + h <= h0 with the two
/// roundings of the left side raised (each within DBL_EPSILON / 2 of its result). A range's halves, cut
/// by CoveringHalfHeave, pass against it.
inline bool CoversHeaveRange(double z0_m, double h0_m, double z_m, double h_m) {
  if (z_m == z0_m && h_m <= h0_m) return true;  // the same heave: nothing computed
  return (std::abs(z_m - z0_m) + h_m) * (1 + 4 * DBL_EPSILON) <= h0_m;
}

}  // namespace swz
