// SPDX-License-Identifier: BSD-3-Clause
// The library's internal checks (src/common/demand.h) and the preconditions they guard: a broken one is a
// LogicError naming the file, line and condition, never a silent wrong number.
#include "common/demand.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "search/prover_searches.h"
#include "swz/cylinders.h"
#include "swz/pose_margins.h"
#include "test_robots.h"

namespace swz {
namespace {

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const LogicError& e) {
    return e.what();
  }
  return "";
}

TEST(Demand, ThrowsALogicErrorNamingFileLineAndCondition) {
  const int two = 2;
  const std::string what = MessageOf([&] { SWZ_DEMAND(two + two == 5); });
  EXPECT_NE(what.find("demand_test.cpp:"), std::string::npos) << what;
  EXPECT_NE(what.find("SWZ_DEMAND(two + two == 5) failed"), std::string::npos) << what;
  EXPECT_EQ(MessageOf([&] { SWZ_DEMAND(two + two == 4); }), "");
}

TEST(Demand, AssertIsOnExactlyWithAssertions) {
  int evaluated = 0;
  const std::string what = MessageOf([&] { SWZ_ASSERT(++evaluated == 0); });
#ifdef SWZ_ASSERTIONS
  EXPECT_EQ(evaluated, 1);
  EXPECT_NE(what.find("SWZ_ASSERT(++evaluated == 0) failed"), std::string::npos) << what;
#else
  EXPECT_EQ(evaluated, 0) << "compiled out: the condition is not evaluated";
  EXPECT_EQ(what, "");
#endif
}

// The evaluator's call order (issue 31): without SetSlice and SetRadiusBound every safe radius would be 0.
TEST(Demand, PoseEvaluatorRefusesAVerdictBeforeItsSliceAndRadiusBound) {
  const RobotModel model = test::IzmirInCode();
  PoseEvaluator evaluator(model, PoseCheckOptions{});
  EXPECT_NE(MessageOf([&] { evaluator.Evaluate(0, 0, ConstraintLevel::kS2); }).find("slice_set_"),
            std::string::npos);
  EXPECT_NE(MessageOf([&] { evaluator.SetHeave(0.9); }).find("slice_set_"), std::string::npos);
  evaluator.SetSlice(0.9);
  EXPECT_NE(MessageOf([&] { evaluator.Evaluate(0, 0, ConstraintLevel::kS2); }).find("radius_bound_rad_"),
            std::string::npos);
  evaluator.SetRadiusBound(0.1);
  const PoseVerdict v = evaluator.Evaluate(0, 0, ConstraintLevel::kS2);
  EXPECT_TRUE(v.ok);
  EXPECT_GT(v.safe_radius_rad, 0);
}

TEST(Demand, CylindersRefuseTablesOfUnequalSizesOrUnsortedHeaves) {
  EXPECT_THROW(LargestVolumeCylinder({0.1, 0.2}, {0.3}), LogicError);
  EXPECT_THROW(LargestRadiusForHeight({0.2, 0.1}, {0.3, 0.3}, 0.05), LogicError);
  EXPECT_TRUE(LargestVolumeCylinder({0.1, 0.2}, {0.3, 0.3}).has_value());
}

}  // namespace
}  // namespace swz
