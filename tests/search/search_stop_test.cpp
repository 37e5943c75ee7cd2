// SPDX-License-Identifier: BSD-3-Clause
// A stop flag set while a slice is searched ends the search at its next pose (issue 37, item 13: one
// slice at a fine tolerance or step ran for minutes past a Ctrl-C).
#include <gtest/gtest.h>

#include <atomic>

#include "search/prover_searches.h"
#include "swz/pose_margins.h"
#include "swz/slice_search.h"
#include "test_robots.h"

namespace swz {
namespace {

TEST(SearchStop, AStoppedEvaluatorThrowsAtItsNextPose) {
  const RobotModel model = test::IzmirFromUrdf();
  std::atomic<bool> stop{false};
  PoseCheckOptions check;
  check.stop = &stop;
  PoseEvaluator evaluator(model, check);
  evaluator.SetSlice(0.9);
  evaluator.SetRadiusBound(0.1);
  EXPECT_NO_THROW(evaluator.Evaluate(0, 0, ConstraintLevel::kS1));
  stop = true;
  EXPECT_THROW(evaluator.Evaluate(0, 0, ConstraintLevel::kS1), SearchStopped);
}

TEST(SearchStop, ASliceSearchEndsOnceTheFlagIsSet) {
  const RobotModel model = test::IzmirFromUrdf();
  std::atomic<bool> stop{true};
  const SliceSearchOptions options;
  PoseCheckOptions check = PoseCheckOptionsFor(options);
  check.stop = &stop;
  PoseEvaluator evaluator(model, check);
  EXPECT_THROW(SearchSlice(evaluator, 0.9, options), SearchStopped);
  EXPECT_EQ(evaluator.evaluations(), 0);
}

}  // namespace
}  // namespace swz
