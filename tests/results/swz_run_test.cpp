// SPDX-License-Identifier: BSD-3-Clause
// RunSafeWorkingZone's stop flag and kept slices, and EstimateRun: what interrupt, resume and the
// long-run guard rely on (the command line end to end: tests/resume_test.sh).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>

#include "swz/error.h"
#include "swz/kinematics.h"
#include "swz/robot_builder.h"
#include "swz/run_estimate.h"
#include "swz/swz_run.h"
#include "test_robots.h"

namespace swz {
namespace {

RunOptions SmallRun() {
  RunOptions options;
  options.z_min_m = 0.3;
  options.z_max_m = 1.2;
  options.z_step_m = 0.05;  // 19 slices
  options.slice.include_s3 = false;
  options.slice.angle_step_rad = DegToRad(1);
  options.threads = 2;
  return options;
}

TEST(RunStopAndResume, AStopSetBeforehandComputesNothing) {
  const RobotModel model = test::IzmirInCode();
  RunOptions options = SmallRun();
  const std::atomic<bool> stop{true};
  options.stop = &stop;
  const RunResult run = RunSafeWorkingZone(model, options);
  EXPECT_FALSE(run.complete);
  EXPECT_EQ(run.computed, 0);
  for (const bool done : run.done) EXPECT_FALSE(done);
}

TEST(RunStopAndResume, FinishedSlicesAreKeptAsGivenAndTheRestEqualsAFullRun) {
  const RobotModel model = test::IzmirInCode();
  RunOptions options = SmallRun();
  const RunResult full = RunSafeWorkingZone(model, options);
  ASSERT_TRUE(full.complete);
  ASSERT_EQ(full.slices.size(), 19u);
  // A marked slice stands for a kept one: it must come back untouched, not recomputed.
  SliceResult marked = full.slices[4];
  marked.s1_rays = -7;
  options.finished = {{4, marked}, {11, full.slices[11]}};
  std::atomic<int> callbacks{0};  // the calls may overlap (RunOptions::on_slice)
  options.on_slice = [&callbacks](size_t index, const SliceResult&) {
    EXPECT_NE(index, 4u);
    EXPECT_NE(index, 11u);
    ++callbacks;
  };
  const RunResult resumed = RunSafeWorkingZone(model, options);
  ASSERT_TRUE(resumed.complete);
  EXPECT_EQ(resumed.computed, 17);
  EXPECT_EQ(callbacks.load(), 17);
  EXPECT_EQ(resumed.slices[4].s1_rays, -7);
  for (size_t k = 0; k < full.slices.size(); ++k) {
    if (k == 4) continue;
    EXPECT_EQ(resumed.slices[k].s1.radius_rad, full.slices[k].s1.radius_rad) << k;
    EXPECT_EQ(resumed.slices[k].s2.radius_rad, full.slices[k].s2.radius_rad) << k;
    EXPECT_EQ(resumed.slices[k].s2.direction_rad, full.slices[k].s2.direction_rad) << k;
  }
  options.finished = {{19, marked}};
  EXPECT_THROW(RunSafeWorkingZone(model, options), InputError);
}

TEST(RunStopAndResume, AStopRaisedMidwayKeepsWhatWasComputed) {
  const RobotModel model = test::IzmirInCode();
  RunOptions options = SmallRun();
  options.threads = 1;
  std::atomic<bool> stop{false};
  options.stop = &stop;
  options.on_slice = [&stop](size_t, const SliceResult&) { stop = true; };
  const RunResult run = RunSafeWorkingZone(model, options);
  EXPECT_FALSE(run.complete);
  EXPECT_EQ(run.computed, 1);  // one thread: the slice in hand is finished, no other is started
  EXPECT_TRUE(run.done[0]);
}

TEST(RunStopAndResume, AWorkersExceptionReachesTheCallerAfterAllThreadsStop) {
  const RobotModel model = test::IzmirInCode();
  RunOptions options = SmallRun();
  options.threads = 3;
  std::atomic<int> calls{0};
  options.on_slice = [&calls](size_t, const SliceResult&) {
    if (++calls == 2) throw InputError("results/slices.partial.jsonl: write failed");
  };
  EXPECT_THROW(RunSafeWorkingZone(model, options), InputError);
  EXPECT_LT(calls.load(), 19);  // the others took no new slice
}

TEST(RunEstimate, SamplesAreSpreadOverTheOpenSlicesAndAreTheRunsOwnResults) {
  const RobotModel model = test::IzmirInCode();
  RunOptions options = SmallRun();
  const RunResult full = RunSafeWorkingZone(model, options);
  options.finished = {{0, full.slices[0]}};
  const RunEstimate estimate = EstimateRun(model, options, 4);
  EXPECT_EQ(estimate.sampled, 4);
  EXPECT_EQ(estimate.remaining, 18 - 4);
  // Slices took time, so 14 remaining ones are estimated to take some (GE 0 could not fail).
  EXPECT_GT(estimate.sample_wall_time_s, 0);
  EXPECT_GE(estimate.sample_threads_used, 1);
  EXPECT_GT(estimate.seconds, 0);
  ASSERT_EQ(estimate.sample.count(0), 0u);  // a finished slice is not sampled again
  EXPECT_EQ(estimate.sample.count(1), 1u);  // the first and the last open slices are
  EXPECT_EQ(estimate.sample.count(18), 1u);
  for (const auto& [k, slice] : estimate.sample) {
    EXPECT_EQ(slice.s2.radius_rad, full.slices[k].s2.radius_rad) << k;
    EXPECT_EQ(slice.z_m, full.slices[k].z_m) << k;
  }
  // Nothing left to estimate.
  for (size_t k = 0; k < full.slices.size(); ++k) options.finished[k] = full.slices[k];
  const RunEstimate none = EstimateRun(model, options);
  EXPECT_EQ(none.sampled, 0);
  EXPECT_EQ(none.seconds, 0);
}

// The heave bound that refuses a range given in millimetres (issue 36): the paper's robot reaches no
// z beyond +/-(l + r) = 1.475 m, and the bound holds for balls above the platform plane and joints above
// the base plane, at any tilt and branch.
TEST(HeaveReach, NoPoseBeyondTheBoundIsReachable) {
  RobotModel paper = test::IzmirInCode();
  const HeaveReach reach = ReachableHeaves(paper);
  EXPECT_DOUBLE_EQ(reach.highest_m, 1.475);
  EXPECT_DOUBLE_EQ(reach.lowest_m, -1.475);
  RobotModel raised = paper;  // joints 0.1 m up, balls 0.2 m above the platform frame
  raised.base_joint_height_m = 0.1;
  raised.platform_ball_height_m = 0.2;
  for (LegModel& leg : raised.legs) {
    leg.p_BoBi_B.z() += 0.1;
    leg.X_PlatformSocket.translation().z() += 0.2;
  }
  EXPECT_NEAR(ReachableHeaves(raised).highest_m, 0.1 + 1.475 + 0.2, 1e-12);
  std::mt19937 rng(36);
  std::uniform_real_distribution<double> tilt(-1.5, 1.5);
  for (const RobotModel* model : {&paper, &raised}) {
    const HeaveReach r = ReachableHeaves(*model);
    for (const WorkingMode& mode : test::AllWorkingModes()) {
      for (int k = 0; k < 2000; ++k) {
        const double alpha = tilt(rng), beta = tilt(rng);
        EXPECT_FALSE(SolvePose(*model, {alpha, beta, r.highest_m + 1e-9}, mode).reachable);
        EXPECT_FALSE(SolvePose(*model, {alpha, beta, r.lowest_m - 1e-9}, mode).reachable);
      }
    }
  }
}

TEST(HeaveReach, ARangeBeyondItIsRefusedNamingTheQuantityAndLPlusR) {
  const RobotModel model = test::IzmirInCode();
  EXPECT_NO_THROW(CheckHeaveRange(model, 0, 1.475));  // l + r as written, whatever 0.7 + 0.775 rounds to
  EXPECT_NO_THROW(CheckHeaveRange(model, -1.475, 0));
  EXPECT_NO_THROW(CheckHeaveRange(model, 0, 0.7 + 0.775));
  EXPECT_NO_THROW(CheckHeaveRange(test::IzmirFromUrdf(), 0, 1.475));
  EXPECT_THROW(CheckHeaveRange(model, 0, 1.475 + 1e-6), OptionValueError);
  try {
    CheckHeaveRange(model, 300, 1200);  // millimetres meant
    ADD_FAILURE() << "accepted";
  } catch (const OptionValueError& e) {
    EXPECT_EQ(e.quantity(), kQuantityZMin);
    EXPECT_NE(e.problem().find("300 m is beyond the robot's reach (l + r = 1.475 m"), std::string::npos)
        << e.problem();
  }
  try {
    CheckHeaveRange(model, 0.3, 1.2 + 1);
    ADD_FAILURE() << "accepted";
  } catch (const OptionValueError& e) {
    EXPECT_EQ(e.quantity(), kQuantityZMax);
  }
  EXPECT_THROW(CheckHeaveRange(model, std::nan(""), 1), OptionValueError);
  EXPECT_THROW(CheckHeaveRange(model, 0, HUGE_VAL), OptionValueError);
}

// The guard's limit (issue 36): a run whose sample alone shows it is above the limit is refused before
// the sample is done, with a lower bound above the limit; the blocks finished are kept whole.
TEST(RunEstimate, StopsTimingOnceTheEstimateIsSureToExceedTheLimit) {
  const RobotModel model = test::IzmirInCode();
  RunOptions options;
  options.z_min_m = 0.3;
  options.z_max_m = 1.2;
  options.z_step_m = 5e-4;  // 1801 slices in blocks of 16: a sample of 5 x 16 + 9 (the last block)
  options.threads = 2;
  EstimateWatch watch;
  watch.limit_s = 1e-3;
  int first_total = -1;
  watch.progress = [&first_total](int done, int total) {
    if (done == 0) first_total = total;
  };
  const RunEstimate estimate = EstimateRun(model, options, 6, watch);
  EXPECT_EQ(first_total, 89);
  EXPECT_EQ(estimate.sample_slices, 89);
  EXPECT_EQ(estimate.remaining, 1801 - 89);
  EXPECT_GT(estimate.seconds, watch.limit_s);
  ASSERT_TRUE(estimate.cut_short);  // its sample takes far longer than the 10 ms the watch needs
  EXPECT_LT(estimate.sampled, estimate.sample_slices);
  const size_t block = BlockSlices(options.z_step_m);
  for (const auto& [k, slice] : estimate.sample) {
    for (size_t j = k / block * block; j < std::min<size_t>(1801, k / block * block + block); ++j)
      EXPECT_EQ(estimate.sample.count(j), 1u) << "block of slice " << k << " kept in part";
  }
  // Without a limit the sample is done whole.
  options.z_min_m = 1.0;  // 401 slices, a shorter sample
  const RunEstimate whole = EstimateRun(model, options, 2);
  EXPECT_FALSE(whole.cut_short);
  EXPECT_EQ(whole.sampled, whole.sample_slices);
}

}  // namespace
}  // namespace swz
