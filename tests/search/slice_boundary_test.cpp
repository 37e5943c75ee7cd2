// SPDX-License-Identifier: BSD-3-Clause
// The safe region per direction (slice_boundary.h): every pose drawn inside each level's star polygon
// holds by the pointwise oracle, every witness fails, the polygon's centred disk is the slice table's, and
// the polygon's area against the disk's is what issue 18 measured (about 1.4x at z = 0.6 m for S2).
#include "swz/slice_boundary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "pointwise_oracle.h"
#include "search/prover_searches.h"
#include "slice_levels.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/region_shapes.h"
#include "swz/robot_loader.h"
#include "swz/slice_search.h"
#include "test_robots.h"

namespace swz {
namespace {

constexpr WorkingMode kOut{Branch::kOut, Branch::kOut, Branch::kOut};

const std::vector<SliceRadius>& Level(const SliceBoundary& b, ConstraintLevel level) {
  return level == ConstraintLevel::kS1 ? b.s1 : (level == ConstraintLevel::kS2 ? b.s2 : b.s3);
}

/// Audits a boundary: `poses` poses per level uniform in the polygon (by rejection from its bounding
/// disk) plus `poses` on its chords pulled in by a millionth, all by the oracle; every witness fails its
/// level; radii nest. Returns the poses checked.
int Audit(const RobotModel& model, const SliceBoundary& b, double s2_sign, int poses) {
  PointwiseOracle oracle(model, kOut);
  std::mt19937 rng(static_cast<unsigned>(b.z_m * 1e4) + 5);
  std::uniform_real_distribution<double> unit(0, 1);
  const int n = static_cast<int>(b.direction_rad.size());
  int checked = 0;
  for (ConstraintLevel level : {ConstraintLevel::kS1, ConstraintLevel::kS2, ConstraintLevel::kS3}) {
    SCOPED_TRACE("level " + std::to_string(static_cast<int>(level)) + ", z " + std::to_string(b.z_m));
    const std::vector<SliceRadius>& v = Level(b, level);
    double r_max = 0;
    for (int k = 0; k < n; ++k) {
      EXPECT_LE(v[k].radius_rad, v[k].upper_rad) << "direction " << k;
      r_max = std::max(r_max, v[k].radius_rad);
      if (v[k].limit != LimitKind::kNone) {
        EXPECT_FALSE(oracle.Holds(level, v[k].limiting_pose, s2_sign)) << "witness of direction " << k;
      }
      if (level != ConstraintLevel::kS1) {
        EXPECT_LE(v[k].radius_rad,
                  Level(b, level == ConstraintLevel::kS3 ? ConstraintLevel::kS2 : ConstraintLevel::kS1)[k]
                      .radius_rad);
      }
    }
    // Degenerate poses: the level centre, every vertex pulled in by a billionth (the claim's boundary,
    // where a margin is all but used up), and the tilt axes alpha = 0 and beta = 0 (the legs' mirror
    // symmetry: boxes aligned) at half and nearly all of their polygon radius.
    EXPECT_TRUE(oracle.Holds(level, {0, 0, b.z_m}, s2_sign)) << "centre";
    for (int k = 0; k < n; ++k, ++checked) {
      const double t = v[k].radius_rad * (1 - 1e-9);
      EXPECT_TRUE(oracle.Holds(
          level, {t * std::cos(b.direction_rad[k]), t * std::sin(b.direction_rad[k]), b.z_m}, s2_sign))
          << "vertex " << k << " at " << t << " rad";
    }
    if (n % 4 == 0) {
      for (int k = 0; k < n; k += n / 4) {
        for (double f : {0.5, 1 - 1e-9}) {
          const double t = f * v[k].radius_rad;
          const double a = k == n / 4 || k == 3 * n / 4 ? 0.0 : (k == 0 ? t : -t);
          const double be = k == n / 4 ? t : (k == 3 * n / 4 ? -t : 0.0);
          EXPECT_TRUE(oracle.Holds(level, {a, be, b.z_m}, s2_sign)) << "axis direction " << k << " at " << t;
          ++checked;
        }
      }
    }
    for (int drawn = 0; drawn < poses;) {
      const double t = r_max * std::sqrt(unit(rng)), w = 2 * kPi * unit(rng);
      const double a = t * std::cos(w), be = t * std::sin(w);
      if (!InsideStarPolygon(v, a, be)) continue;
      ++drawn;
      ++checked;
      EXPECT_TRUE(oracle.Holds(level, {a, be, b.z_m}, s2_sign)) << "alpha " << a << " beta " << be;
    }
    for (int drawn = 0; drawn < poses; ++drawn, ++checked) {
      const int k = static_cast<int>(unit(rng) * n) % n;
      const double s = unit(rng), w0 = b.direction_rad[k], w1 = 2 * kPi * (k + 1) / n;
      const double ax = v[k].radius_rad * std::cos(w0), ay = v[k].radius_rad * std::sin(w0);
      const double bx = v[(k + 1) % n].radius_rad * std::cos(w1),
                   by = v[(k + 1) % n].radius_rad * std::sin(w1);
      const double shrink = 1 - 1e-6;
      const PlatformPose x{shrink * (ax + s * (bx - ax)), shrink * (ay + s * (by - ay)), b.z_m};
      EXPECT_TRUE(InsideStarPolygon(v, x.alpha_rad, x.beta_rad));
      EXPECT_TRUE(oracle.Holds(level, x, s2_sign)) << "on chord " << k << " at " << s;
    }
  }
  return checked;
}

TEST(SliceBoundary, EveryPoseInsideTheRegionHoldsAndItsDiskIsTheSlicesDisk) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  SliceSearchOptions options;
  PoseEvaluator evaluator(model, PoseCheckOptionsFor(options));
  int checked = 0;
  for (double z : {0.45, 0.6, 0.9, 1.2}) {
    const SliceBoundary b = SearchSliceBoundary(evaluator, z, options, 360);
    ASSERT_TRUE(b.centre_reachable);
    ASSERT_EQ(b.s3.size(), 360u);
    const SliceResult slice = SearchSlice(evaluator, z, options);
    checked += Audit(model, b, slice.s2_at_centre > 0 ? 1 : -1, 1500);
    // The largest centred disk in the polygon is the slice's r: not below its proven radius by more than
    // the tolerance, and not beyond the failing witness (which lies outside the polygon).
    const double tol = options.tolerance_rad;
    for (ConstraintLevel level : {ConstraintLevel::kS1, ConstraintLevel::kS2, ConstraintLevel::kS3}) {
      const SliceRadius& disk = test::RadiusAt(slice, level);
      const double inradius = StarPolygonInradiusRad(Level(b, level));
      EXPECT_GE(inradius, disk.radius_rad - 2 * tol) << "z " << z;
      EXPECT_LE(inradius, disk.upper_rad) << "z " << z;
      double smallest = HUGE_VAL;
      for (const SliceRadius& r : Level(b, level)) smallest = std::min(smallest, r.radius_rad);
      EXPECT_LE(smallest, disk.upper_rad / std::cos(kPi / 360) + 1e-12) << "z " << z;
    }
    // Most directions' brackets are the tolerance (a ray's witness just beyond its vertex).
    int tight = 0;
    for (const SliceRadius& r : b.s3) tight += r.upper_rad - r.radius_rad <= tol + 1e-12;
    EXPECT_GT(tight, 300) << "z " << z;
    if (z == 0.6) {
      // Issue 18's figures: S1 and S2 reach about 29 deg in some directions against a disk of 19.6 deg,
      // and hold about 1.4x the disk's area.
      double widest = 0;
      for (const SliceRadius& r : b.s2) widest = std::max(widest, r.radius_rad);
      EXPECT_NEAR(RadToDeg(widest), 29, 1.5);
      const double ratio = StarPolygonAreaRad2(b.s2) / (kPi * slice.s2.radius_rad * slice.s2.radius_rad);
      EXPECT_GT(ratio, 1.3);
      EXPECT_LT(ratio, 1.5);
    }
  }
  EXPECT_EQ(checked, 4 * 3 * (2 * 1500 + 360 + 8));
}

TEST(SliceBoundary, FewDirectionsStillProveTheWholePolygon) {
  // Sectors 30 deg wide: the region bends inwards between the rays, so a polygon from the rays alone
  // would hold failing poses; the cells pull the chords in.
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  SliceSearchOptions options;
  options.tolerance_rad = DegToRad(0.05);
  PoseEvaluator evaluator(model, PoseCheckOptionsFor(options));
  for (double z : {0.5, 0.6, 1.0}) {
    const SliceBoundary b = SearchSliceBoundary(evaluator, z, options, 12);
    ASSERT_TRUE(b.centre_reachable);
    Audit(model, b, evaluator.s2_at_centre_m6() > 0 ? 1 : -1, 3000);
  }
}

TEST(SliceBoundary, CentreFailuresAndBadOptions) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  SliceSearchOptions options;
  PoseEvaluator evaluator(model, PoseCheckOptionsFor(options));
  const SliceBoundary unreachable = SearchSliceBoundary(evaluator, 0.0, options, 8);
  EXPECT_FALSE(unreachable.centre_reachable);
  for (const auto* level : {&unreachable.s1, &unreachable.s2, &unreachable.s3}) {
    ASSERT_EQ(level->size(), 8u);
    for (const SliceRadius& r : *level) {
      EXPECT_EQ(r.radius_rad, 0);
      EXPECT_EQ(r.limit, LimitKind::kCentreUnreachable);
    }
  }
  // z = 0.3 m: the centre is reachable but breaks the passive joint's fold stop (r_S3 = 0).
  const SliceBoundary folded = SearchSliceBoundary(evaluator, 0.3, options, 8);
  for (const SliceRadius& r : folded.s3) {
    EXPECT_EQ(r.radius_rad, 0);
    EXPECT_EQ(r.limit, LimitKind::kJointLimit);
  }
  EXPECT_GT(folded.s2[0].radius_rad, 0);
  SliceSearchOptions rays = options;
  rays.method = SearchMethod::kRays;
  EXPECT_THROW(SearchSliceBoundary(evaluator, 0.9, rays, 8), InputError);
  EXPECT_THROW(SearchSliceBoundary(evaluator, 0.9, options, 2), InputError);
  EXPECT_THROW(SearchSliceBoundary(evaluator, 0.9, options, kMaxBoundaryDirections + 1), InputError);
  // The polygon helpers on a square of radius 1 (4 directions): area 2, inradius 1 / sqrt 2.
  std::vector<SliceRadius> square(4);
  for (SliceRadius& r : square) r.radius_rad = 1;
  EXPECT_NEAR(StarPolygonAreaRad2(square), 2, 1e-15);
  EXPECT_NEAR(StarPolygonInradiusRad(square), std::sqrt(0.5), 1e-15);
  EXPECT_TRUE(InsideStarPolygon(square, 0.49, 0.49));
  EXPECT_FALSE(InsideStarPolygon(square, 0.51, 0.51));
  EXPECT_TRUE(InsideStarPolygon(square, 0, -1));
}

}  // namespace
}  // namespace swz
