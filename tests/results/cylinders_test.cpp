// SPDX-License-Identifier: BSD-3-Clause
// Cylinders under the SWZ curve, against brute force over every z interval.
#include "swz/cylinders.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace swz {
namespace {

struct Curve {
  std::vector<double> z, r;
};

/// Random curves with plateaus, zeros at the ends and ties, on a 5 mm grid.
Curve RandomCurve(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> unit(0, 1);
  Curve c;
  double r = 0.3 * unit(rng);
  for (int k = 0; k < n; ++k) {
    c.z.push_back(0.1 + 0.005 * k);
    if (unit(rng) < 0.3) r = std::clamp(r + 0.1 * (unit(rng) - 0.5), 0.0, 0.6);
    c.r.push_back(unit(rng) < 0.05 ? 0.0 : std::round(r * 100) / 100);  // ties on purpose
  }
  return c;
}

double MinOver(const Curve& c, int i, int j) {
  return *std::min_element(c.r.begin() + i, c.r.begin() + j + 1);
}

TEST(Cylinders, LargestVolumeMatchesBruteForce) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 300; ++trial) {
    const Curve c = RandomCurve(rng, 1 + trial % 60);
    double best = 0;
    for (size_t i = 0; i < c.r.size(); ++i) {
      for (size_t j = i + 1; j < c.r.size(); ++j) {
        const double rho = MinOver(c, static_cast<int>(i), static_cast<int>(j));
        best = std::max(best, 3.14159265358979323846 * rho * rho * (c.z[j] - c.z[i]));
      }
    }
    const auto cylinder = LargestVolumeCylinder(c.z, c.r);
    if (best == 0) {
      EXPECT_FALSE(cylinder.has_value());
      continue;
    }
    ASSERT_TRUE(cylinder.has_value());
    EXPECT_NEAR(cylinder->volume_rad2_m(), best, 1e-12 * best) << trial;
    EXPECT_NEAR(MinOver(c, cylinder->first, cylinder->last), cylinder->radius_rad, 0) << trial;
  }
}

TEST(Cylinders, LargestRadiusForAHeightMatchesBruteForce) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 300; ++trial) {
    const Curve c = RandomCurve(rng, 2 + trial % 60);
    const double height = 0.005 * (trial % 15);
    double best = 0;
    for (size_t i = 0; i < c.r.size(); ++i) {
      for (size_t j = i; j < c.r.size(); ++j) {
        if (c.z[j] - c.z[i] >= height * (1 - 1e-12)) {
          best = std::max(best, MinOver(c, static_cast<int>(i), static_cast<int>(j)));
        }
      }
    }
    const auto cylinder = LargestRadiusForHeight(c.z, c.r, height);
    if (best == 0) {
      EXPECT_FALSE(cylinder.has_value()) << trial;
      continue;
    }
    ASSERT_TRUE(cylinder.has_value()) << trial;
    EXPECT_EQ(cylinder->radius_rad, best) << trial;
    EXPECT_GE(cylinder->height_m(), height * (1 - 1e-12));
    EXPECT_EQ(MinOver(c, cylinder->first, cylinder->last), best);
  }
}

TEST(Cylinders, TallestForARadiusMatchesBruteForce) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    const Curve c = RandomCurve(rng, 1 + trial % 60);
    const double radius = 0.05 * (trial % 10);
    double best = -1;
    for (size_t i = 0; i < c.r.size(); ++i) {
      for (size_t j = i; j < c.r.size(); ++j) {
        if (MinOver(c, static_cast<int>(i), static_cast<int>(j)) >= radius)
          best = std::max(best, c.z[j] - c.z[i]);
      }
    }
    const auto cylinder = TallestForRadius(c.z, c.r, radius);
    if (best < 0) {
      EXPECT_FALSE(cylinder.has_value()) << trial;
      continue;
    }
    ASSERT_TRUE(cylinder.has_value()) << trial;
    EXPECT_NEAR(cylinder->height_m(), best, 1e-12) << trial;
    EXPECT_GE(MinOver(c, cylinder->first, cylinder->last), radius);
  }
}

}  // namespace
}  // namespace swz
