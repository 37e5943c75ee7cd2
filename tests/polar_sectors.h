// SPDX-License-Identifier: BSD-3-Clause
// Random polar sectors and the exact chord across them (long double), shared by the tests of the
// proofs' chord bounds: ChordTiltUpRad (tests/common/proof_arithmetic_test.cpp) and
// StarPolygonRadiusAtRad (tests/results/region_shapes_test.cpp). A star polygon of n vertices has
// vertex j at the double 2 kPi j / n (search::SectorStartRad, region_shapes.cpp's Direction) and vertex n
// (vertex 0 again) at 2 pi, which no double is; sector k is the triangle (0, vertex k, vertex k + 1).
#pragma once

#include <algorithm>
#include <cmath>

#include "swz/angles.h"

namespace swz::test {

/// 2 pi, in long double (within 1e-19 of it, relative).
inline long double TwoPiL() {
  return 2 * std::acos(-1.0L);
}

/// Sector k of n (0 <= k < n): its sides' directions as the code computes them, w0 and w1 (doubles;
/// the last sector ends at the double just above 2 pi, as search::SectorStartRad's cells do, so that the
/// sectors cover the whole turn), and its end exactly (2 pi for the last sector).
struct PolarSector {
  int n = 3, k = 0;
  double w0 = 0, w1 = 0;
  long double end = 0;
};

inline PolarSector SectorAt(int k, int n) {
  PolarSector s;
  s.n = n;
  s.k = k;
  s.w0 = 2 * kPi * k / n;
  s.w1 = k + 1 < n ? 2 * kPi * (k + 1) / n : std::nextafter(2 * kPi, 4 * kPi);
  s.end = k + 1 < n ? static_cast<long double>(s.w1) : TwoPiL();
  return s;
}

/// A sector of n chosen by unit01() (a uniform number in [0, 1), one call).
template <typename Unit01>
PolarSector RandomSector(int n, Unit01&& unit01) {
  return SectorAt(static_cast<int>(unit01() * n) % n, n);
}

/// A direction uniform in [w0, w1] of the sector (one call of unit01()).
template <typename Unit01>
double RandomDirectionIn(const PolarSector& s, Unit01&& unit01) {
  return s.w0 + (s.w1 - s.w0) * unit01();
}

/// The sector of n that holds the real direction w in [0, 2 pi] (on a shared vertex, the lower one).
inline PolarSector SectorOfDirection(long double w, int n) {
  int k = std::min(n - 1, static_cast<int>(std::floor(w / (TwoPiL() / n))));
  while (k > 0 && w < static_cast<long double>(2 * kPi * k / n)) --k;
  while (k + 1 < n && w > static_cast<long double>(2 * kPi * (k + 1) / n)) ++k;
  return SectorAt(k, n);
}

/// The exact tilt (long double: the chord's polar equation, no cancellation, within 1e-18 relative) at
/// which the ray at from0 past vertex 0 (at r0) and to1 before vertex 1 (at r1) leaves the triangle
/// (0, vertex 0, vertex 1): on a side, that vertex; at most the larger vertex (the tilt along a chord is
/// convex), where long double's own rounding may put it a hair above.
inline long double ExactChordTilt(double r0, double r1, long double from0, long double to1) {
  if (from0 == 0) return r0;
  if (to1 == 0) return r1;
  const long double R0 = r0, R1 = r1;
  return std::min<long double>(std::max(R0, R1),
                               R0 * R1 * std::sin(from0 + to1) / (R0 * std::sin(from0) + R1 * std::sin(to1)));
}

/// The same across sector s at the real direction w (w0 <= w <= end): r0 at w0, r1 at end.
inline long double ExactChordAt(double r0, double r1, const PolarSector& s, long double w) {
  return ExactChordTilt(r0, r1, w - s.w0, s.end - w);
}

}  // namespace swz::test
