// SPDX-License-Identifier: BSD-3-Clause
// The SWZ of a slice: the disks it reports are really free, their limits really fail, and the answer
// does not depend on how the legs are labelled.
#include "swz/slice_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "swz/error.h"
#include "swz/robot_loader.h"
#include "swz/singularity.h"
#include "swz/srdf_loader.h"
#include "swz/swz_run.h"
#include "test_robots.h"

namespace swz {
namespace {

SliceSearchOptions Options(Branch branch, double step_deg, SearchMethod method = SearchMethod::kCover) {
  SliceSearchOptions o;
  o.method = method;
  o.mode = {branch, branch, branch};
  o.angle_step_rad = DegToRad(step_deg);
  return o;
}

TEST(SliceSearch, CentreOutsideTheWorkspaceGivesRadiusZero) {
  const RobotModel model = test::IzmirInCode();
  // a = b, so at alpha = beta = 0 a ball centre is at distance z from its base joint: reachable from
  // |l - r| = 0.075 m to l + r = 1.475 m.
  for (double z : {0.0, 0.07, 1.48}) {
    const SliceResult s = SearchSlice(model, z, Options(Branch::kOut, 0.5));
    EXPECT_FALSE(s.centre_reachable) << z;
    EXPECT_EQ(s.s1.radius_rad, 0);
    EXPECT_EQ(s.s2.radius_rad, 0);
    EXPECT_EQ(s.s1.limit, LimitKind::kCentreUnreachable);
  }
  EXPECT_TRUE(SearchSlice(model, 0.08, Options(Branch::kOut, 0.5)).centre_reachable);
}

/// Every point of the reported disks (shrunk by one angular step, the stated resolution) is valid, the
/// limiting pose fails, and the ray count keeps neighbouring rays one step apart at r_S1.
void ExpectDisksAreSafe(const RobotModel& model, double z, Branch branch, double step_deg,
                        SearchMethod method) {
  const SliceSearchOptions options = Options(branch, step_deg, method);
  const SliceResult slice = SearchSlice(model, z, options);
  ASSERT_TRUE(slice.centre_reachable);
  const double step = options.angle_step_rad;
  ASSERT_GT(slice.s2.radius_rad, step);
  EXPECT_LE(slice.s2.radius_rad, slice.s1.radius_rad);
  if (method == SearchMethod::kRays) {
    EXPECT_LE(2 * kPi * slice.s1.radius_rad / slice.s1_rays, step * (1 + 1e-12));
    EXPECT_LE(2 * kPi * slice.s2.radius_rad / slice.s2_rays, step * (1 + 1e-12));
  }
  const double sign = slice.s2_at_centre > 0 ? 1 : -1;
  std::mt19937 rng(static_cast<unsigned>(z * 1000));
  std::uniform_real_distribution<double> unit(0, 1);
  // The cover's radii are proven (every pose inside holds), the baselines' only up to one step.
  const double shrink = method == SearchMethod::kCover ? 0.0 : step;
  if (method == SearchMethod::kCover) {
    for (const SliceRadius* r : {&slice.s1, &slice.s2}) {
      EXPECT_LE(r->upper_rad - r->radius_rad, options.tolerance_rad) << "z " << z;
      EXPECT_GE(r->upper_rad, r->radius_rad) << "z " << z;
    }
  }
  for (int k = 0; k < 3000; ++k) {
    const double w = 2 * kPi * unit(rng), rho = std::sqrt(unit(rng));
    const double t1 = rho * (slice.s1.radius_rad - shrink), t2 = rho * (slice.s2.radius_rad - shrink);
    EXPECT_TRUE(SolvePose(model, {t1 * std::cos(w), t1 * std::sin(w), z}, options.mode).reachable);
    const PoseSolution s = SolvePose(model, {t2 * std::cos(w), t2 * std::sin(w), z}, options.mode);
    ASSERT_TRUE(s.reachable);
    EXPECT_GT(sign * GainSingularity(model, s), 0) << "z " << z << " w " << w << " t " << t2;
  }
  // The limits are real: the S1 limiting pose (the witness, at r_upper) is unreachable, the S2 one has
  // lost the sign (or the workspace), and the poses at the reported radii on the limiting rays are valid.
  EXPECT_FALSE(SolvePose(model, slice.s1.limiting_pose, options.mode).reachable);
  const PoseSolution s2_limit = SolvePose(model, slice.s2.limiting_pose, options.mode);
  EXPECT_FALSE(s2_limit.reachable && sign * GainSingularity(model, s2_limit) > 0);
  const double w2 = slice.s2.direction_rad, r2 = slice.s2.radius_rad;
  const PoseSolution inside = SolvePose(model, {r2 * std::cos(w2), r2 * std::sin(w2), z}, options.mode);
  EXPECT_TRUE(inside.reachable && sign * GainSingularity(model, inside) > 0);
  EXPECT_NEAR(std::hypot(slice.s2.limiting_pose.alpha_rad, slice.s2.limiting_pose.beta_rad),
              slice.s2.upper_rad, 1e-12);
}

TEST(SliceSearch, NonFiniteHeaveIsBadInputNotABug) {
  // Issue 37: a NaN heave (Python's search_slice) ended in "internal error: ... z = -nan m".
  const RobotModel model = test::IzmirInCode();
  for (double z : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    try {
      SearchSlice(model, z, Options(Branch::kOut, 0.5));
      ADD_FAILURE() << "no error for z = " << z;
    } catch (const OptionValueError& e) {
      EXPECT_EQ(e.quantity(), "heave z");
    }
  }
}

TEST(SliceSearch, ReportedDisksAreSafeBranchOut) {
  const RobotModel model = test::IzmirInCode();
  for (SearchMethod method : {SearchMethod::kCover, SearchMethod::kRays}) {
    for (double z : {0.3, 0.6, 0.9, 1.2}) ExpectDisksAreSafe(model, z, Branch::kOut, 0.25, method);
  }
}

TEST(SliceSearch, ReportedDisksAreSafeBranchIn) {
  const RobotModel model = test::IzmirInCode();
#if defined(SWZ_SANITIZED)
  const std::vector<double> heights_m = {0.6, 1.2};  // 90 s for four under the sanitizers
#else
  const std::vector<double> heights_m = {0.3, 0.6, 0.9, 1.2};
#endif
  for (SearchMethod method : {SearchMethod::kCover, SearchMethod::kRays}) {
    for (double z : heights_m) ExpectDisksAreSafe(model, z, Branch::kIn, 0.25, method);
  }
}

TEST(SliceSearch, TighterSpeedTableGivesTheSameRadii) {
  const RobotModel model = test::IzmirFromUrdf();
  const PlatformSpeedTable speeds(model);
  // The table never exceeds the closed-form bounds, and the radii agree within the resolution.
  for (double t : {0.0, 0.1, 0.5, 1.0, 1.5}) {
    EXPECT_LE(speeds.BallSpeed(t), BoundMotionRates(model, t, 1, {}).ball_speed_m) << t;
  }
  for (double z : {0.5, 1.0}) {
    const SliceSearchOptions o = Options(Branch::kOut, 0.5);
    const SliceResult a = SearchSlice(model, z, o), b = SearchSlice(model, z, o, &speeds);
    EXPECT_NEAR(a.s1.radius_rad, b.s1.radius_rad, DegToRad(0.5));
    EXPECT_NEAR(a.s2.radius_rad, b.s2.radius_rad, DegToRad(0.5));
    EXPECT_LT(b.pose_evaluations, a.pose_evaluations);
  }
}

TEST(SliceSearch, RelabellingTheLegsLeavesTheRadiiUnchanged) {
  // The same robot with leg 1 at 120 deg (a 120 deg rotation of the labels), in code and from URDF.
  const RobotModel reference = test::IzmirInCode();
  const RobotModel rotated = test::IzmirInCode(DegToRad(120));
  const RobotModel relabelled = LoadRobotModel(test::SourcePath("tests/data/3rrs_iztech_relabelled.urdf"));
  for (Branch branch : {Branch::kOut, Branch::kIn}) {
    for (double z : {0.4, 0.9, 1.3}) {
      const SliceSearchOptions o = Options(branch, 0.25);
      const SliceResult a = SearchSlice(reference, z, o);
      for (const RobotModel* other : {&rotated, &relabelled}) {
        const SliceResult b = SearchSlice(*other, z, o);
        EXPECT_NEAR(a.s1.radius_rad, b.s1.radius_rad, 1e-8) << z;
        EXPECT_NEAR(a.s2.radius_rad, b.s2.radius_rad, 1e-8) << z;
      }
    }
  }
}

TEST(SliceSearch, MirrorSymmetryOfTheRobot) {
  // Leg 1 at azimuth 0: the robot is symmetric under y -> -y, which maps (alpha, beta) to (alpha, -beta).
  const RobotModel model = test::IzmirInCode();
  test::PoseSampler sampler(31, 30);
  for (int k = 0; k < 300; ++k) {
    const PlatformPose x = sampler.Next();
    for (Branch branch : {Branch::kOut, Branch::kIn}) {
      const PoseSolution a = SolvePose(model, x, {branch, branch, branch});
      const PoseSolution b = SolvePose(model, {x.alpha_rad, -x.beta_rad, x.z_m}, {branch, branch, branch});
      ASSERT_EQ(a.reachable, b.reachable);
      if (!a.reachable) continue;
      EXPECT_NEAR(LossSingularity(model, a), LossSingularity(model, b), 1e-12);
      EXPECT_NEAR(GainSingularity(model, a), GainSingularity(model, b), 1e-12);
    }
  }
}

TEST(SliceSearch, FinerStepsAgreeWithinTheCoarserStep) {
  const RobotModel model = test::IzmirInCode();
  for (double z : {0.5, 1.0}) {
    const SliceResult coarse = SearchSlice(model, z, Options(Branch::kOut, 0.5));
    const SliceResult fine = SearchSlice(model, z, Options(Branch::kOut, 0.125));
    EXPECT_NEAR(coarse.s1.radius_rad, fine.s1.radius_rad, DegToRad(0.5));
    EXPECT_NEAR(coarse.s2.radius_rad, fine.s2.radius_rad, DegToRad(0.5));
  }
}

TEST(SearchMethods, FastMethodsAgreeWithThePapersScanWithinOneStep) {
  // On a reduced z range and a coarser step, for S1, S2 and S3: cover and rays against scan.
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const PlatformSpeedTable speeds(model);
  const double step = DegToRad(0.5);
  for (double z : {0.45, 0.7, 1.0, 1.3}) {
    SliceSearchOptions o = Options(Branch::kOut, 0.5, SearchMethod::kScan);
    const SliceResult scan = SearchSlice(model, z, o, &speeds);
    for (SearchMethod method : {SearchMethod::kCover, SearchMethod::kRays}) {
      o.method = method;
      const SliceResult fast = SearchSlice(model, z, o, &speeds);
      const char* name = SearchMethodName(method);
      // The scan's radius is the last full ring that passed: at most one step below the true radius.
      EXPECT_NEAR(fast.s1.radius_rad, scan.s1.radius_rad, step) << name << " z " << z;
      EXPECT_NEAR(fast.s2.radius_rad, scan.s2.radius_rad, step) << name << " z " << z;
      EXPECT_NEAR(fast.s3.radius_rad, scan.s3.radius_rad, step) << name << " z " << z;
      EXPECT_GE(fast.s3.radius_rad, scan.s3.radius_rad - 1e-9) << name << " z " << z;
    }
  }
}

TEST(HeaveGrid, IncludesTheUpperEndUpToRounding) {
  EXPECT_EQ(HeaveGrid(0.3, 1.2, 0.3).size(), 4u);
  EXPECT_EQ(HeaveGrid(0, 1.475, 0.0005).size(), 2951u);
  EXPECT_EQ(HeaveGrid(0.5, 0.5, 0.1).size(), 1u);
  EXPECT_THROW(HeaveGrid(1, 0.5, 0.1), InputError);
  EXPECT_THROW(HeaveGrid(0, 1, 0), InputError);
  EXPECT_THROW(HeaveGrid(0, 1, -0.1), InputError);
  EXPECT_THROW(HeaveGrid(0, NAN, 0.1), InputError);
}

TEST(RunSafeWorkingZone, TableDoesNotDependOnTheThreadCount) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  RunOptions options;
  options.z_min_m = 0.2;
  options.z_max_m = 1.4;
  options.z_step_m = 0.1;
  options.slice = Options(Branch::kOut, 0.5);
  options.threads = 1;
  const RunResult one = RunSafeWorkingZone(model, options);
  options.threads = 3;
  const RunResult three = RunSafeWorkingZone(model, options);
  ASSERT_EQ(one.slices.size(), 13u);
  options.threads = 2;
  const RunResult two = RunSafeWorkingZone(model, options);
  ASSERT_EQ(one.slices.size(), three.slices.size());
  for (size_t k = 0; k < one.slices.size(); ++k) {
    EXPECT_EQ(one.slices[k].s1.radius_rad, three.slices[k].s1.radius_rad);
    EXPECT_EQ(one.slices[k].s2.radius_rad, three.slices[k].s2.radius_rad);
    EXPECT_EQ(one.slices[k].s2.direction_rad, three.slices[k].s2.direction_rad);
    EXPECT_EQ(one.slices[k].s3.radius_rad, two.slices[k].s3.radius_rad);
    EXPECT_EQ(one.slices[k].s3.radius_rad, three.slices[k].s3.radius_rad);
  }
}

}  // namespace
}  // namespace swz
