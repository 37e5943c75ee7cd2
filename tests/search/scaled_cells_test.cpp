// SPDX-License-Identifier: BSD-3-Clause
// Cells scaled in tilt with heave (search/scaled_cells.h): the fitted scale makes steadily moving goals
// one scaled radius; the footprint holds the cell at every scale between its ends; the pose cell given to
// the enclosures holds every slice's own tilts against the exact scale, at random and degenerate cells
// (tilt 0, one-ulp cells, scale 1, the largest scale change), judged in long double.
#include "search/scaled_cells.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace swz::search {
namespace {

using Real = long double;

TEST(ScaledCells, FitScaleMakesSteadilyMovingGoalsOneScaledRadius) {
  std::vector<double> z, goal;
  for (int k = 0; k < 16; ++k) z.push_back(0.3 + 0.0005 * k);
  const double z_mean = 0.30375;
  for (const double rate : {-8.0, 0.0, 3.0, 11.0}) {
    goal.clear();
    for (double zk : z) goal.push_back(0.7 * (1 + rate * (zk - z_mean)));
    const BlockScale s = FitScale(z, goal, 1e-4);
    EXPECT_NEAR(s.scale_per_m, rate, 1e-9) << rate;
    for (size_t k = 0; k < z.size(); ++k) EXPECT_NEAR(goal[k] / s.At(z[k]), 0.7, 1e-12) << rate;
  }
  // Held to |S - 1| <= 0.25 over the block; none for one slice, goals near 0, or no heave span.
  goal.assign(z.size(), 0.5);
  goal.back() = 50;
  const BlockScale steep = FitScale(z, goal, 1e-4);
  EXPECT_GT(steep.scale_per_m, 0);
  for (double zk : z) EXPECT_LE(std::abs(steep.At(zk) - 1), kMaxScaleChange * (1 + 1e-12));
  EXPECT_EQ(FitScale({0.3}, {0.5}, 1e-4).scale_per_m, 0);
  EXPECT_EQ(FitScale(z, std::vector<double>(z.size(), 5e-5), 1e-4).scale_per_m, 0);
  EXPECT_EQ(FitScale({0.3, 0.3}, {0.5, 0.6}, 1e-4).scale_per_m, 0);
  EXPECT_EQ(BlockScale{}.At(0.7), 1.0);
}

/// Random block cells: tilts from 0 to 2 rad, some one ulp wide or starting at 0.
PolarCell RandomCell(std::mt19937* rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  double t0 = 2 * unit(*rng), t1 = t0 + static_cast<double>((*rng)() % 3) * 1e-3 * unit(*rng);
  if ((*rng)() % 5 == 0) t0 = 0;
  if ((*rng)() % 7 == 0) t1 = std::nextafter(t0, 9.0);
  const double w0 = 6 * unit(*rng);
  return {t0, t1, w0, w0 + 0.1, {std::cos(w0), std::sin(w0)}, {std::cos(w0 + 0.1), std::sin(w0 + 0.1)}};
}

TEST(ScaledCells, FootprintHoldsTheCellAtEveryScaleBetweenItsEnds) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 100000; ++trial) {
    const PolarCell cell = RandomCell(&rng);
    const double s_lo = trial % 9 == 0 ? 1.0 : 0.75 + 0.5 * unit(rng);
    const double s_hi = trial % 4 == 0 ? s_lo : s_lo + 0.2 * unit(rng);
    const PolarCell foot = ScaledFootprint(cell, s_lo, s_hi);
    for (const double s : {s_lo, s_hi, s_lo + (s_hi - s_lo) * unit(rng)}) {
      const PolarCell at = AtSlice(cell, s);
      ASSERT_LE(foot.t0, at.t0) << cell.t0 << " " << s;
      ASSERT_GE(foot.t1, at.t1) << cell.t1 << " " << s;
    }
    ASSERT_GE(foot.t0, 0);
    ASSERT_EQ(foot.w0, cell.w0);
    ASSERT_EQ(foot.w1, cell.w1);
    ASSERT_LE(foot.t1 - foot.t0, cell.t1 * s_hi - cell.t0 * s_lo + 1e-14 * cell.t1 * s_hi + 1e-300);  // tight
  }
}

TEST(ScaledCells, PoseCellHoldsEverySlicesTiltsAgainstTheExactScale) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 100000; ++trial) {
    const PolarCell cell = RandomCell(&rng);
    const double z_lo = 0.1 + 1.3 * unit(rng), span = trial % 3 == 0 ? 0.0 : 0.008 * unit(rng);
    const double z_hi = z_lo + span;
    BlockScale scale{0, z_lo + span * unit(rng)};
    // Up to the largest change FitScale allows, and beyond it to the precondition's 1/2.
    if (span > 0 && trial % 5 != 0) scale.scale_per_m = (2 * unit(rng) - 1) * (trial % 2 ? 0.25 : 0.5) / span;
    const kinematics::PoseCell pc = ScaledPoseCell(cell, scale, z_lo, z_hi);
    ASSERT_EQ(pc.scale_per_m, scale.scale_per_m);
    ASSERT_EQ(pc.z_ref_m, scale.z_ref_m);
    ASSERT_EQ(pc.z.lo, z_lo);
    ASSERT_EQ(pc.z.hi, z_hi);
    for (const double z : {z_lo, z_hi, z_lo + span * unit(rng)}) {
      const PolarCell at = AtSlice(cell, scale.At(z));
      const Real exact = 1 + static_cast<Real>(scale.scale_per_m) * (static_cast<Real>(z) - scale.z_ref_m);
      // The slice's tilts t are the cell's tau s(z) for tau = t / s(z) in the pose cell's range.
      ASSERT_LE(static_cast<Real>(pc.t.lo), at.t0 / exact) << cell.t0 << " " << scale.scale_per_m << " " << z;
      ASSERT_GE(static_cast<Real>(pc.t.hi), at.t1 / exact) << cell.t1 << " " << scale.scale_per_m << " " << z;
    }
    ASSERT_GE(pc.t.lo, 0);
    ASSERT_GE(pc.t.lo, cell.t0 * (1 - 1e-14) - 1e-300);  // widened by ulps only
    ASSERT_LE(pc.t.hi, cell.t1 * (1 + 1e-14) + 1e-300);
  }
}

}  // namespace
}  // namespace swz::search
