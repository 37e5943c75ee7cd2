// SPDX-License-Identifier: BSD-3-Clause
// The proof's arithmetic outside the interval forms (common/proof_arithmetic.h): each predicate at its
// edge, one ulp inside and outside, and against long double where it bounds a real number.
#include "common/proof_arithmetic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "polar_sectors.h"
#include "search/polar_cells.h"
#include "swz/motion_bounds.h"
#include "test_robots.h"

namespace swz {
namespace {

TEST(ProofArithmetic, SafeStepIsBelowTheExactStepOfTheLoweredMargin) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 100000; ++i) {
    const double m = std::ldexp(unit(rng), -static_cast<int>(40 * unit(rng)));
    const double v = std::ldexp(0.5 + unit(rng), static_cast<int>(20 * unit(rng)) - 10);
    const double w = 10 * unit(rng), h = 1e-3 * unit(rng), scale = 2 * unit(rng);
    const double step = SafeStepRad(m, scale, v, w, h);
    const long double left = static_cast<long double>(m) - 1e-12L * scale - static_cast<long double>(w) * h;
    if (left <= 0) {
      EXPECT_EQ(step, 0);
      continue;
    }
    // The margin survives the step at the rate: v step + w h + allowance <= m, in exact arithmetic.
    EXPECT_LE(static_cast<long double>(v) * step, left) << i;
    // And it gives little away: the allowance of the terms' magnitude.
    EXPECT_GT(static_cast<long double>(v) * step, left - 1e-11L * (m + scale + w * h)) << i;
  }
}

TEST(ProofArithmetic, SafeStepAtItsEdgeAndItsRules) {
  const double scale = 1.0, edge = kProofAllowanceRel * scale;
  EXPECT_EQ(SafeStepRad(edge, scale, 1.0), 0);  // the margin is all allowance
  EXPECT_GT(SafeStepRad(std::nextafter(edge, 1.0), scale, 1.0), 0);
  EXPECT_EQ(SafeStepRad(HUGE_VAL, scale, HUGE_VAL), HUGE_VAL);  // a joint without limits
  EXPECT_EQ(SafeStepRad(1.0, scale, HUGE_VAL), 0);              // an unbounded rate
  EXPECT_EQ(SafeStepRad(1.0, scale, 1.0, HUGE_VAL, 0), SafeStepRad(1.0, scale, 1.0));  // h = 0
  EXPECT_EQ(SafeStepRad(1.0, scale, 1.0, HUGE_VAL, 1e-9), 0);
  EXPECT_EQ(SafeStepRad(std::nan(""), scale, 1.0), 0);
  EXPECT_EQ(SafeStepRad(-1.0, scale, 1.0), 0);
}

TEST(ProofArithmetic, DiskHoldsOneUlpInsideAndNotOneUlpOutside) {
  for (const double reach : {1e-9, 1e-4, 0.01, 0.3}) {
    for (const double scale : {0.0, 0.1, 1.0}) {
      const double edge = ReachUpRad(reach, scale);
      EXPECT_TRUE(DiskHolds(edge, reach, scale));
      EXPECT_FALSE(DiskHolds(std::nextafter(edge, 0.0), reach, scale));
      EXPECT_FALSE(DiskHolds(reach, reach, scale));  // the computed reach itself is not enough
      EXPECT_GE(static_cast<long double>(edge) - reach, 1e-12L * (reach + scale) * (1 - 1e-3L));
    }
  }
  EXPECT_FALSE(DiskHolds(std::nan(""), 0.1, 0.1));
}

TEST(ProofArithmetic, DiskLeftIsInsideTheDisk) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coord(-0.3, 0.3);
  for (int i = 0; i < 100000; ++i) {
    const double ca = coord(rng), cb = coord(rng), radius = 0.3 + coord(rng);
    const double pa = ca + 0.3 * coord(rng), pb = cb + 0.3 * coord(rng);
    const double da = pa - ca, db = pb - cb;
    const double scale = std::max({std::abs(ca), std::abs(cb), std::abs(pa), std::abs(pb), radius});
    const double left = DiskLeftRad(radius, da, db, scale);
    // The exact distance of the points plus what is left stays inside the disk.
    if (left == 0) continue;
    const long double ea = static_cast<long double>(pa) - ca, eb = static_cast<long double>(pb) - cb;
    EXPECT_LE(std::sqrt(ea * ea + eb * eb) + left, static_cast<long double>(radius)) << i;
  }
}

TEST(ProofArithmetic, CoveringHalfHeaveCoversBothEnds) {
  std::mt19937_64 rng(5);
  // Heave ranges of a block (mm) and of a whole heave proof (up to a metre, through z = 0): the ends'
  // differences are exact (Sterbenz) only within a factor 2 of each other.
  std::uniform_real_distribution<double> z(-0.5, 1.4), dz(0.0, 1.0), u(0.0, 1.0);
  for (int i = 0; i < 200000; ++i) {
    const double lo = z(rng), hi = lo + (i % 2 ? 0.01 : 1.0) * dz(rng), mid = lo + u(rng) * (hi - lo);
    const double h = CoveringHalfHeave(lo, mid, hi);
    EXPECT_LE(static_cast<long double>(mid) - h, static_cast<long double>(lo)) << i;
    EXPECT_GE(static_cast<long double>(mid) + h, static_cast<long double>(hi)) << i;
  }
  EXPECT_EQ(CoveringHalfHeave(0.7, 0.7, 0.7), 0);  // one slice: no heave
  EXPECT_GT(CoveringHalfHeave(0.7, 0.7, std::nextafter(0.7, 1.0)), 0);
}

TEST(ProofArithmetic, HeaveRangesNestAndTheTestIsExactToItsRounding) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> z(0.0, 3.0), dz(1e-6, 0.05);
  for (int i = 0; i < 100000; ++i) {
    // A range, its halves and their halves (a block's heave tree) all fit in the range.
    const double lo = z(rng), hi = lo + dz(rng), mid = 0.5 * (lo + hi);
    const double h = CoveringHalfHeave(lo, mid, hi);
    for (const auto& [a, b] : {std::pair(lo, mid), std::pair(mid, hi)}) {
      const double m = 0.5 * (a + b);
      EXPECT_TRUE(CoversHeaveRange(mid, h, m, CoveringHalfHeave(a, m, b))) << i;
      EXPECT_TRUE(CoversHeaveRange(mid, h, a, 0)) << i;  // its slices
      EXPECT_TRUE(CoversHeaveRange(mid, h, b, 0)) << i;
    }
    // Whatever it accepts lies inside, in exact arithmetic.
    const double zq = mid + (z(rng) - 1.5) * 1.5 * h, hq = h * z(rng) / 3;
    if (CoversHeaveRange(mid, h, zq, hq)) {
      EXPECT_LE(std::abs(static_cast<long double>(zq) - mid) + hq, static_cast<long double>(h)) << i;
    }
  }
  EXPECT_FALSE(CoversHeaveRange(0.7, 1e-3, 0.7 + 1e-3, std::nextafter(0.0, 1.0)));
  EXPECT_TRUE(CoversHeaveRange(0.7, 0.0, 0.7, 0.0));  // a slice holds itself
  EXPECT_FALSE(CoversHeaveRange(0.7, 0.0, std::nextafter(0.7, 1.0), 0.0));
}

TEST(ProofArithmetic, FirstSectorsShareEverySideAndCoverTheTurn) {
  for (const int sectors : {3, 8, 32, 64}) {
    const std::vector<search::PolarCell> cells = search::FirstSectors(sectors, 0.1);
    ASSERT_EQ(static_cast<int>(cells.size()), sectors);
    // Popped last first: cells[sectors - 1] is sector 0; each sector's w1 side is the next one's w0.
    for (int j = 0; j < sectors; ++j) {
      const search::PolarCell& s = cells[static_cast<size_t>(sectors - 1 - j)];
      const search::PolarCell& next = cells[static_cast<size_t>(sectors - 1 - (j + 1) % sectors)];
      if (j + 1 < sectors) {
        EXPECT_EQ(s.w1, next.w0) << "sector " << j << " of " << sectors;
        EXPECT_EQ(s.u1, next.u0) << "sector " << j << " of " << sectors;
      } else {
        // The last sector ends just past 2 pi (2 kPi is below it), its side just past (1, 0): the sectors'
        // angles cover the whole turn, and so do their sides' vectors (tests/search/polar_cells_test.cpp).
        EXPECT_GT(static_cast<long double>(s.w1), 2 * std::acos(-1.0L));
        EXPECT_EQ(next.u0, Eigen::Vector2d(1, 0));
        EXPECT_GT(s.u1.y(), 0);
      }
    }
  }
}

/// search_boundary.cpp's old StarPolygon::Need on one side: the vector form, rounded to nearest.
double NearestChord(double r0, double r1, double w0, double w1, double w) {
  const Eigen::Vector2d a = r0 * search::SideDirection(w0), b = r1 * search::SideDirection(w1), ab = b - a;
  const Eigen::Vector2d u = search::SideDirection(w);
  const double den = u.x() * ab.y() - u.y() * ab.x();
  return (a.x() * ab.y() - a.y() * ab.x()) / den;
}

TEST(ProofArithmetic, ChordTiltUpIsAboveTheExactChordWhereNearestRoundingFallsBelow) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto unit01 = [&] { return unit(rng); };
  int nearest_below = 0;
  for (int i = 0; i < 200000; ++i) {
    const int n = i % 4 == 0 ? 3 + static_cast<int>(unit(rng) * 60) : 1 + static_cast<int>(unit(rng) * 8192);
    if (n < 3) continue;
    const test::PolarSector sector = test::RandomSector(n, unit01);
    const int k = sector.k;
    const double w0 = sector.w0, w1 = sector.w1;
    ASSERT_EQ(w0, search::SectorStartRad(k, n));  // the cells' sectors are the helper's
    ASSERT_EQ(w1, search::SectorStartRad(k + 1, n));
    const double r0 = 0.5 * unit(rng) + 1e-3,
                 r1 = i % 3 == 0 ? r0 * (1 + 1e-3 * unit(rng)) : 0.5 * unit(rng) + 1e-3;
    // A cell's side: anywhere in the sector, or a few ulps from either end.
    double w = test::RandomDirectionIn(sector, unit01);
    if (i % 5 == 1) w = std::nextafter(std::nextafter(w0, 7.0), 7.0);
    if (i % 5 == 2) w = std::nextafter(std::nextafter(w1, 0.0), 0.0);
    if (w > (k + 1 < n ? w1 : 2 * kPi)) continue;
    const double to1 = k + 1 < n ? w1 - w : (2 * kPi - w) + kTwoPiAboveTwoKPiRad;
    const double up = ChordTiltUpRad(r0, r1, w - w0, to1);
    const long double exact = test::ExactChordAt(r0, r1, sector, w);
    ASSERT_GE(up, exact) << "n " << n << " k " << k << " w " << w << " r " << r0 << " " << r1;
    EXPECT_LE(up, exact * (1 + 2e-12L)) << i;  // it gives away the allowance, little more
    if (NearestChord(r0, r1, w0, w1, w) < exact * (1 - 1e-17L)) ++nearest_below;
  }
  // The old rounding is on the wrong side of the claim for many of these cells.
  EXPECT_GT(nearest_below, 1000);
}

TEST(ProofArithmetic, ChordTiltUpAtItsEnds) {
  EXPECT_EQ(ChordTiltUpRad(0.3, 0.2, 0.0, 0.1), 0.3);  // on a side: the vertex, exactly
  EXPECT_EQ(ChordTiltUpRad(0.3, 0.2, 0.1, 0.0), 0.2);
  EXPECT_EQ(ChordTiltUpRad(0.0, 0.2, 0.05, 0.05), 0.0);  // a vertex at the centre: only the other side
  // One ulp past a side: the exact chord is a hair below the vertex, the bound is not.
  const double tiny = std::nextafter(0.0, 1.0);
  EXPECT_EQ(ChordTiltUpRad(0.3, 0.2, tiny, 0.1), 0.3);  // raised, and held to the larger vertex
  EXPECT_GE(ChordTiltUpRad(0.3, 0.2, 0.1, tiny), 0.2);
  EXPECT_LT(ChordTiltUpRad(0.3, 0.2, 0.1, tiny), 0.2 * (1 + 2e-12));
  // Radii 1e-120 apart: the larger one (no product underflows).
  EXPECT_EQ(ChordTiltUpRad(0.3, 0.3e-120, 0.05, 0.05), 0.3);
}

/// The exact |sin| of the knee angle of the triangle (l, r, d) (long double, Heron's form).
long double ExactKneeSine(double l, double r, long double d) {
  const long double L = l, R = r;
  const long double p = (L + R - d) * (d - std::abs(L - R)) * (d + std::abs(L - R)) * (L + R + d);
  return p > 0 ? std::sqrt(p) / (2 * L * R) : 0.0L;
}

TEST(ProofArithmetic, KneeSineOverAReachIsALowerBoundWithTheEndsWithinReach) {
  // pose_margins.cpp's S2 knee sine over a step: the smaller KneeSine at the ends of [d - reach, d +
  // reach]. Next to a stretched or folded knee the sine is steepest: an end rounded inward gives a sine
  // above the exact one there (the old d +- reach, rounded to nearest); the ends of WithinReach do not,
  // even for a d computed an allowance off its exact value.
  const RobotModel model = test::IzmirInCode();
  const double l = model.active_length_m, r = model.passive_length_m, scale = l + r;
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int nearest_above = 0;
  for (int i = 0; i < 100000; ++i) {
    const bool stretched = i % 2 == 0;
    const double gap = std::ldexp(unit(rng), -30 - static_cast<int>(22 * unit(rng)));
    const double reach = std::ldexp(unit(rng), -40 - static_cast<int>(14 * unit(rng)));
    const double d = stretched ? (l + r) - gap - reach : std::abs(l - r) + gap + reach;
    // The exact distance behind the computed d (within 1e-13 of the scale: the margins' contract) and
    // the exact reach behind the rounded one.
    const long double exact_d = d + (i % 4 < 2 ? 0.0L : (2 * unit(rng) - 1) * 1e-13L * scale);
    const long double exact_reach = reach * (1 + (2 * unit(rng) - 1) * 2e-16L);
    const long double exact_min =
        std::min(ExactKneeSine(l, r, exact_d - exact_reach), ExactKneeSine(l, r, exact_d + exact_reach));
    const Within ends = WithinReach(d, reach, scale);
    EXPECT_LE(ends.lo, exact_d - exact_reach) << i;
    EXPECT_GE(ends.hi, exact_d + exact_reach) << i;
    ASSERT_LE(std::min(KneeSine(model, ends.lo), KneeSine(model, ends.hi)), exact_min) << i;
    if (i % 4 < 2 &&
        std::min(KneeSine(model, d - reach), KneeSine(model, d + reach)) > exact_min * (1 + 1e-17L)) {
      ++nearest_above;
    }
  }
  EXPECT_GT(nearest_above, 100);
}

}  // namespace
}  // namespace swz
