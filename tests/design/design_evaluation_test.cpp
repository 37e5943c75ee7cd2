// SPDX-License-Identifier: BSD-3-Clause
// A design's evaluation: its curves are the varied model's slice table, its figures follow from them.
#include "swz/design_evaluation.h"

#include <gtest/gtest.h>

#include "swz/angles.h"
#include "swz/robot_loader.h"
#include "swz/srdf_loader.h"
#include "test_robots.h"

namespace swz {
namespace {

DesignRunOptions Coarse() {
  DesignRunOptions o;
  o.run.z_min_m = 0.3;
  o.run.z_max_m = 1.2;
  o.run.z_step_m = 0.1;
  o.run.threads = 1;
  o.run.slice.angle_step_rad = DegToRad(2);
  o.cylinder_height_m = 0.3;
  return o;
}

TEST(DesignEvaluation, TheBaseDesignIsTheBaseRun) {
  const RobotModel base = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const DesignRunOptions options = Coarse();
  const DesignEvaluation e = EvaluateDesign(base, DesignParameters{}, options);
  ASSERT_TRUE(e.valid) << e.reason;
  const RunResult run = RunSafeWorkingZone(base, options.run);
  ASSERT_EQ(e.curve.size(), run.slices.size());
  std::vector<double> z, r;
  for (size_t k = 0; k < run.slices.size(); ++k) {
    EXPECT_EQ(e.curve[k].z_m, run.slices[k].z_m);
    EXPECT_EQ(e.curve[k].r_s1_rad, run.slices[k].s1.radius_rad);
    EXPECT_EQ(e.curve[k].r_s2_rad, run.slices[k].s2.radius_rad);
    EXPECT_EQ(e.curve[k].r_s3_rad, run.slices[k].s3.radius_rad);
    EXPECT_EQ(e.curve[k].s3_limit, run.slices[k].s3.limit);
    z.push_back(run.slices[k].z_m);
    r.push_back(run.slices[k].s3.radius_rad);
  }
  ASSERT_TRUE(e.largest_volume && e.for_height);
  EXPECT_EQ(e.largest_volume->radius_rad, LargestVolumeCylinder(z, r)->radius_rad);
  EXPECT_EQ(e.for_height->radius_rad, LargestRadiusForHeight(z, r, 0.3)->radius_rad);
  EXPECT_EQ(e.swz_volume_rad2_m, SwzVolume(z, r));
  EXPECT_GT(e.swz_volume_rad2_m, e.largest_volume->volume_rad2_m());  // the cylinder is inside the SWZ
}

TEST(DesignEvaluation, ZMaxFollowsEachDesignsReach) {
  const RobotModel base = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  DesignRunOptions options = Coarse();
  options.z_max_is_reach = true;
  DesignParameters p;
  p.active_length_m = 0.6;
  const DesignEvaluation e = EvaluateDesign(base, p, options);
  ASSERT_TRUE(e.valid) << e.reason;
  EXPECT_NEAR(e.curve.back().z_m, 1.3, 1e-9);  // 0.3 + 10 steps of 0.1 <= l + r = 1.375
}

TEST(DesignEvaluation, AnUnassemblableDesignIsARowWithAReason) {
  const RobotModel base = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  DesignRunOptions options = Coarse();
  options.run.z_min_m = 1.6;  // above l + r = 1.475 m: no slice can be assembled
  options.run.z_max_m = 1.8;
  const DesignEvaluation e = EvaluateDesign(base, DesignParameters{}, options);
  EXPECT_FALSE(e.valid);
  EXPECT_NE(e.reason.find("no slice"), std::string::npos) << e.reason;
  EXPECT_EQ(e.curve.size(), 3u);
  DesignParameters bad;
  bad.passive_length_m = 0;
  const DesignEvaluation f = EvaluateDesign(base, bad, Coarse());
  EXPECT_FALSE(f.valid);
  EXPECT_TRUE(f.curve.empty());
}

TEST(DesignEvaluation, SwzVolumeIsTheTrapezoidIntegralOfTheDiskArea) {
  EXPECT_NEAR(SwzVolume({0.1, 0.2, 0.4}, {0.5, 0.5, 0.5}), kPi * 0.25 * 0.3, 1e-15);
  // Linear r: the trapezoid rule on r^2 over one step.
  EXPECT_NEAR(SwzVolume({0, 1}, {0, 1}), kPi * 0.5, 1e-15);
  EXPECT_EQ(SwzVolume({0.5}, {0.3}), 0);
}

TEST(DesignEvaluation, ParetoFrontKeepsTheNonDominated) {
  //            0    1    2    3    4    5 (ineligible, would dominate all)
  const std::vector<double> radius = {1.0, 2.0, 2.0, 0.5, 3.0, 9.0};
  const std::vector<double> height = {3.0, 2.0, 1.0, 3.0, 0.5, 9.0};
  const std::vector<bool> eligible = {true, true, true, true, true, false};
  const std::vector<bool> front = ParetoFront(radius, height, eligible);
  EXPECT_EQ(front, (std::vector<bool>{true, true, false, false, true, false}));
  // Equal points do not dominate each other.
  EXPECT_EQ(ParetoFront({1, 1}, {1, 1}, {true, true}), (std::vector<bool>{true, true}));
}

}  // namespace
}  // namespace swz
