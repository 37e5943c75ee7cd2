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
  // The SWZ radii are proven lower bounds: the cylinder's own radius (less a millionth, for the rounding of
  // the random poses) holds, not only one shrunk by a step.
  const double rho = cylinder->radius_rad * (1 - 1e-6);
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
  // The first failure lies beyond the proven radius of z 0.9 (pose by pose, no pose inside it fails) and
  // before the segment's end.
  const double first_failure_rad = std::hypot(out.first_failure.alpha_rad, out.first_failure.beta_rad);
  double radius_at_centre_rad = -1;
  for (std::size_t i = 0; i < table.z_m.size(); ++i)
    if (std::abs(table.z_m[i] - 0.9) < 1e-9) radius_at_centre_rad = table.radius_rad[i];
  ASSERT_GT(radius_at_centre_rad, DegToRad(10));
  EXPECT_GE(first_failure_rad, radius_at_centre_rad * (1 - 1e-9));
  EXPECT_LT(first_failure_rad, DegToRad(40));
  EXPECT_FALSE(SegmentInsideTable(table, centre, {0, 0, 1.3}).inside);
}

}  // namespace
}  // namespace swz
