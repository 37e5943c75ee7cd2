// SPDX-License-Identifier: BSD-3-Clause
// A design of a sweep stops with its run when the stop flag is set, and is then no result (issue 37,
// item 13: a sweep at a fine step ignored Ctrl-C until its designs in flight were done).
#include <gtest/gtest.h>

#include <atomic>

#include "swz/design_evaluation.h"
#include "test_robots.h"

namespace swz {
namespace {

TEST(DesignStop, AStopSetBeforeTheRunMakesTheDesignReturnStoppedAndInvalid) {
  const RobotModel base = test::IzmirFromUrdf();
  std::atomic<bool> stop{true};
  DesignRunOptions options;
  options.run.z_min_m = 0.3;
  options.run.z_max_m = 1.2;
  options.run.z_step_m = 0.01;
  options.run.threads = 1;
  options.run.stop = &stop;
  const DesignEvaluation e = EvaluateDesign(base, DesignParameters{}, options);
  EXPECT_TRUE(e.stopped);
  EXPECT_FALSE(e.valid);
  EXPECT_TRUE(e.curve.empty());
  stop = false;
  options.run.z_step_m = 0.3;
  const DesignEvaluation done = EvaluateDesign(base, DesignParameters{}, options);
  EXPECT_FALSE(done.stopped);
  EXPECT_TRUE(done.valid);
}

}  // namespace
}  // namespace swz
