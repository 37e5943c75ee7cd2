// SPDX-License-Identifier: BSD-3-Clause
// The pose-error margin (pose_margin_zone.h) against the pointwise verdict: every pose within the margin
// (tilt distance in (alpha, beta), heave distance) of a pose of the eroded zone is safe by
// PoseEvaluator::Evaluate at that pose, at random poses and at the worst ones (the margin's rim pointed at
// the slices' witnesses, at both heave ends of the window); the radii with a margin never exceed those
// without, nor those with a smaller margin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "checked_build.h"
#include "search/prover_searches.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/pose_margin_zone.h"
#include "swz/pose_margins.h"
#include "swz/robot_loader.h"
#include "swz/swz_run.h"
#include "test_robots.h"

namespace swz {
namespace {

struct Zone {
  RunOptions options;
  RunResult run;
  std::vector<double> z;
};

const Zone& CoarseZone() {
  static const Zone zone = [] {
    Zone out;
    out.options.z_min_m = 0.50;
    out.options.z_max_m = 0.60;
    out.options.z_step_m = 0.005;
    out.options.slice.angle_step_rad = DegToRad(0.5);
    out.options.threads = 2;
    out.run = RunSafeWorkingZone(LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf")), out.options);
    for (const SliceResult& s : out.run.slices) out.z.push_back(s.z_m);
    return out;
  }();
  return zone;
}

const SliceRadius& Level(const SliceResult& s, int level) {
  return level == 0 ? s.s1 : (level == 1 ? s.s2 : s.s3);
}

/// Whether `q` is safe at `level` by the verdict at q itself (its own slice's S2 reference).
bool SafeAt(PoseEvaluator& evaluator, double alpha, double beta, double z, int level) {
  evaluator.SetSlice(z);
  evaluator.SetRadiusBound(std::hypot(alpha, beta));
  static const ConstraintLevel levels[] = {ConstraintLevel::kS1, ConstraintLevel::kS2, ConstraintLevel::kS3};
  return evaluator.Evaluate(alpha, beta, levels[level]).ok;
}

TEST(PoseMarginZone, EveryPoseWithinTheMarginOfTheErodedZoneIsSafe) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const Zone& zone = CoarseZone();
  const PoseMargin margin{DegToRad(0.5), 0.012};
  const std::vector<std::vector<double>> table =
      PoseMarginTable(model, zone.options.slice, nullptr, zone.run.slices, margin, 2);
  ASSERT_EQ(table.size(), 3u);
  PoseEvaluator evaluator(model, PoseCheckOptionsFor(zone.options.slice));
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> unit(0, 1);
  const size_t n = zone.z.size();
  int checked = 0, rows_positive = 0;
  for (int level = 0; level < 3; ++level) {
    const std::vector<double>& r = table[static_cast<size_t>(level)];
    for (size_t j = 0; j + 1 < n; ++j) {
      // The cylinder between slices j and j + 1 (its radius the smaller): the row's claim at z_j and the
      // fitted cylinders' claim between slices.
      const double radius = std::min(r[j], r[j + 1]);
      if (r[j] > 0) ++rows_positive;
      if (!(radius > 0)) continue;
      // The worst poses: the cylinder's rim pointed at each slice's witness in the heave window, moved
      // the whole margin outwards and to that slice's heave (when within the margin's length).
      for (size_t k = 0; k < n; ++k) {
        for (double z_p : {zone.z[j], zone.z[j + 1]}) {
          if (std::abs(zone.z[k] - z_p) > margin.length_m + 1e-12) continue;
          const PlatformPose& w = Level(zone.run.slices[k], level).limiting_pose;
          const double dir = std::atan2(w.beta_rad, w.alpha_rad);
          const double t = radius + margin.angle_rad;
          EXPECT_TRUE(SafeAt(evaluator, t * std::cos(dir), t * std::sin(dir), zone.z[k], level))
              << "level " << level << " slice " << j << " witness of slice " << k;
          ++checked;
        }
      }
      // The margin's heave ends, between slices: pointed at the nearest slice's witness.
      for (double z_p : {zone.z[j], zone.z[j + 1]}) {
        for (double dz : {-margin.length_m, margin.length_m}) {
          const double z_q = z_p + dz;
          const size_t k = static_cast<size_t>(
              std::min_element(zone.z.begin(), zone.z.end(),
                               [z_q](double a, double b) { return std::abs(a - z_q) < std::abs(b - z_q); }) -
              zone.z.begin());
          const PlatformPose& w = Level(zone.run.slices[k], level).limiting_pose;
          const double dir = std::atan2(w.beta_rad, w.alpha_rad);
          const double t = radius + margin.angle_rad;
          EXPECT_TRUE(SafeAt(evaluator, t * std::cos(dir), t * std::sin(dir), z_q, level))
              << "level " << level << " slice " << j << " heave " << z_q;
          ++checked;
        }
      }
      // Random poses of the cylinder and random poses within the margin of each.
      for (int i = 0; i < 12; ++i) {
        const double z_p = zone.z[j] + unit(rng) * (zone.z[j + 1] - zone.z[j]);
        const double rho = radius * std::sqrt(unit(rng)), w = 2 * kPi * unit(rng);
        const double d = margin.angle_rad * std::sqrt(unit(rng)), v = 2 * kPi * unit(rng);
        const double dz = margin.length_m * (2 * unit(rng) - 1);
        const double alpha = rho * std::cos(w) + d * std::cos(v), beta = rho * std::sin(w) + d * std::sin(v);
        EXPECT_TRUE(SafeAt(evaluator, alpha, beta, z_p + dz, level))
            << "level " << level << " z " << z_p + dz << " tilt " << RadToDeg(std::hypot(alpha, beta));
        ++checked;
      }
    }
  }
  EXPECT_GE(rows_positive, 45);  // the test checks a zone, not an empty table
  EXPECT_GT(checked, 800);
}

TEST(PoseMarginZone, AMarginNeverEnlargesTheZone) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const Zone& zone = CoarseZone();
  std::vector<std::vector<double>> previous;
  // The checked build (checked_build.h) leaves out the two middle margins: 0, then 0.5 deg with 20 mm.
  const std::vector<PoseMargin> margins =
      test::kCheckedBuild
          ? std::vector<PoseMargin>{PoseMargin{0, 0}, PoseMargin{DegToRad(0.5), 0.02}}
          : std::vector<PoseMargin>{PoseMargin{0, 0}, PoseMargin{DegToRad(0.25), 0.004},
                                    PoseMargin{DegToRad(0.5), 0.004}, PoseMargin{DegToRad(0.5), 0.02}};
  for (const PoseMargin& margin : margins) {
    const std::vector<std::vector<double>> table =
        PoseMarginTable(model, zone.options.slice, nullptr, zone.run.slices, margin, 2);
    ASSERT_EQ(table.size(), 3u);
    for (size_t level = 0; level < 3; ++level) {
      for (size_t j = 0; j < zone.z.size(); ++j) {
        const double without = Level(zone.run.slices[j], static_cast<int>(level)).radius_rad;
        EXPECT_LE(table[level][j], without) << level << " " << j;
        EXPECT_LE(table[level][j], std::max(0.0, without - margin.angle_rad) + 1e-15) << level << " " << j;
        if (!previous.empty()) {
          EXPECT_LE(table[level][j], previous[level][j]) << level << " " << j;
        }
      }
    }
    previous = table;
  }
  // Rows within the length of the grid's ends prove nothing (their window leaves the grid).
  const std::vector<std::vector<double>> table =
      PoseMarginTable(model, zone.options.slice, nullptr, zone.run.slices, PoseMargin{0, 0.02}, 2);
  EXPECT_EQ(table[2].front(), 0.0);
  EXPECT_EQ(table[2].back(), 0.0);
  EXPECT_GT(table[2][zone.z.size() / 2], 0.0);
}

// The erosion's subtraction is rounded down: r' + angle <= rho in exact arithmetic (long double holds the
// sum of two doubles this close in exponent exactly), where rounding to nearest gives 0.5 - 0.1 = 0.4,
// above the exact difference.
TEST(PoseMarginZone, TheErosionIsRoundedDown) {
  const std::vector<double> z = {0.0, 0.1};
  for (const double rho : {0.5, 0.7, 1.0, 0.3, 1e-3}) {
    for (const double angle : {0.1, 0.2, DegToRad(0.5), 1e-4 / 3}) {
      const std::vector<double> out = PoseMarginRadii(z, {rho, rho}, {rho}, {angle, 0});
      const auto held = [&](double r) {  // 0 when the angle takes all of rho, else r + angle <= rho
        return angle >= rho ? r == 0
                            : static_cast<long double>(r) + static_cast<long double>(angle) <=
                                  static_cast<long double>(rho);
      };
      for (const double r : out) {
        EXPECT_TRUE(held(r)) << rho << " " << angle << ": " << r;
        EXPECT_GE(r, std::nextafter(std::max(0.0, rho - angle), 0.0));
      }
      const std::vector<double> one = PoseMarginRadii({0.0}, {rho}, {}, {angle, 0});
      EXPECT_TRUE(held(one[0])) << rho << " " << angle;
    }
  }
  // 0.5 - 0.1 rounds up to nearest: the witness that the rounding is directed.
  ASSERT_GT(static_cast<long double>(0.5 - 0.1) + static_cast<long double>(0.1), 0.5L);
}

TEST(PoseMarginZone, WindowsAndValidation) {
  const std::vector<double> z = {0.0, 0.1, 0.2, 0.3};
  const std::vector<double> r = {1, 1, 1, 1};
  const std::vector<double> intervals = {0.5, 0.9, 0.7};
  // No heave margin: the intervals touching the slice, less the angle rounded down: at most the
  // nearest double of the difference and within one ulp of it.
  const std::vector<double> narrow = PoseMarginRadii(z, r, intervals, {0.1, 0});
  const std::vector<double> nearest = {0.5 - 0.1, 0.5 - 0.1, 0.7 - 0.1, 0.7 - 0.1};
  ASSERT_EQ(narrow.size(), nearest.size());
  for (size_t j = 0; j < narrow.size(); ++j) {
    EXPECT_LE(narrow[j], nearest[j]) << j;
    EXPECT_GE(narrow[j], std::nextafter(nearest[j], 0.0)) << j;
  }
  // 0.1 m: the windows of the inner slices meet all three intervals (touching counts); the outer ones
  // leave the grid.
  const std::vector<double> wide = PoseMarginRadii(z, r, intervals, {0.1, 0.1});
  EXPECT_EQ(wide[0], 0.0);
  EXPECT_DOUBLE_EQ(wide[1], 0.4);
  EXPECT_DOUBLE_EQ(wide[2], 0.4);
  EXPECT_EQ(wide[3], 0.0);
  EXPECT_THROW(ValidatePoseMargin({-1e-9, 0}), OptionValueError);
  EXPECT_THROW(ValidatePoseMargin({0, NAN}), OptionValueError);
  EXPECT_THROW(ValidatePoseMargin({DegToRad(11), 0}), OptionValueError);
  EXPECT_THROW(ValidatePoseMargin({0, 0.2}), OptionValueError);
  EXPECT_NO_THROW(ValidatePoseMargin({DegToRad(2), 0.002}));
}

}  // namespace
}  // namespace swz
