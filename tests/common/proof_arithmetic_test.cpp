// SPDX-License-Identifier: BSD-3-Clause
// The proof's arithmetic outside the interval forms (common/proof_arithmetic.h): each predicate at its
// edge, one ulp inside and outside, and against long double where it bounds a real number.
#include "common/proof_arithmetic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "search/polar_cells.h"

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

}  // namespace
}  // namespace swz
