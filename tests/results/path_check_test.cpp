// SPDX-License-Identifier: BSD-3-Clause
// swz path's two answers agree: segments inside the fitted cylinder are inside the table and verified
// safe pose by pose; a segment leaving the SWZ is caught by both.
#include "swz/path_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "swz/cylinders.h"
#include "swz/robot_loader.h"
#include "swz/srdf_loader.h"
#include "swz/swz_run.h"
#include "test_robots.h"

namespace swz {
namespace {

TEST(PathCheck, SegmentsInsideTheCylinderAreSafeBothWays) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  RunOptions options;
  options.z_min_m = 0.55;
  options.z_max_m = 1.15;
  options.z_step_m = 0.01;
  options.slice.angle_step_rad = DegToRad(0.5);
  const RunResult run = RunSafeWorkingZone(model, options);
  SwzTable table;
  for (const SliceResult& s : run.slices) {
    table.z_m.push_back(s.z_m);
    table.radius_rad.push_back(s.s3.radius_rad);
  }
  const auto cylinder = LargestVolumeCylinder(table.z_m, table.radius_rad);
  ASSERT_TRUE(cylinder.has_value());
  ASSERT_GT(cylinder->height_m(), 0.1);
  // Shrunk by one angular step: the SWZ radii are exact to the resolution.
  const double rho = cylinder->radius_rad - options.slice.angle_step_rad;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> unit(0, 1);
  auto random_pose = [&]() {
    const double t = rho * std::sqrt(unit(rng)), w = 2 * kPi * unit(rng);
    return PlatformPose{t * std::cos(w), t * std::sin(w),
                        cylinder->z_min_m + cylinder->height_m() * unit(rng)};
  };
  for (int k = 0; k < 25; ++k) {
    const PlatformPose a = random_pose(), b = random_pose();
    EXPECT_TRUE(SegmentInsideTable(table, a, b).inside) << k;
    const DenseVerdict dense = CheckSegmentDensely(model, options.slice.mode, CollisionBackend::kFcl, a, b,
                                                   options.slice.angle_step_rad, options.z_step_m);
    EXPECT_TRUE(dense.safe) << k << ": " << LimitKindName(dense.limit) << " " << dense.element;
    EXPECT_GT(dense.samples, 4);
  }
  // Out through the ball cone's limit, and out of the table's z range.
  const PlatformPose centre{0, 0, 0.9}, far{DegToRad(40), 0, 0.9};
  EXPECT_FALSE(SegmentInsideTable(table, centre, far).inside);
  const DenseVerdict out = CheckSegmentDensely(model, options.slice.mode, CollisionBackend::kFcl, centre, far,
                                               options.slice.angle_step_rad, options.z_step_m);
  EXPECT_FALSE(out.safe);
  EXPECT_LT(std::hypot(out.first_failure.alpha_rad, out.first_failure.beta_rad), DegToRad(40));
  EXPECT_FALSE(SegmentInsideTable(table, centre, {0, 0, 1.3}).inside);
}

}  // namespace
}  // namespace swz
