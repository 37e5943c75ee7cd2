// SPDX-License-Identifier: BSD-3-Clause
// RayMarcher (search/search_methods.h): the outcome of a ray is a bracket [safe_rad, fail_rad] no wider
// than the bisection's tolerance whose ends hold and fail, and its verdict is the failing end's own: the
// limit, leg and element that a fresh evaluator reports at that pose. The rays keep the verdict of the
// last failing pose they evaluated instead of evaluating the end again, so the test takes rays whose
// first failing pose fails for another reason than the end does (a long angular step, or a guess far
// beyond the boundary), where a verdict kept from the wrong pose shows.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "search/prover_searches.h"
#include "search/search_methods.h"
#include "swz/angles.h"
#include "swz/pose_margins.h"
#include "swz/robot_loader.h"
#include "swz/slice_search.h"
#include "test_robots.h"

namespace swz {
namespace {

constexpr double kBisectionRad = 1e-6;

/// Checks `o` (a ray along `omega` at the evaluator's slice, bisected to `width_rad`) against a fresh
/// evaluator; returns whether the verdict at `far_rad` on the ray, a pose the ray evaluated first, names
/// another limit, leg or element than its end.
bool CheckOutcome(const RobotModel& model, const PoseCheckOptions& check, double z, double omega,
                  ConstraintLevel level, const search::RayOutcome& o, double far_rad, double width_rad,
                  const std::string& what) {
  PoseEvaluator fresh(model, check);
  fresh.SetSlice(z);
  fresh.SetRadiusBound(kPi / 2);  // the rays' tilts are at most pi / 2
  const auto at = [&](double t) { return fresh.Evaluate(t * std::cos(omega), t * std::sin(omega), level); };
  const PoseVerdict end = at(o.fail_rad);
  EXPECT_FALSE(end.ok) << what;
  EXPECT_FALSE(o.failure.ok) << what;
  EXPECT_EQ(o.failure.limit, end.limit) << what;
  EXPECT_EQ(o.failure.leg, end.leg) << what;
  EXPECT_EQ(o.failure.element, end.element) << what;
  EXPECT_TRUE(at(o.safe_rad).ok) << what;
  EXPECT_LE(o.fail_rad - o.safe_rad, width_rad) << what;
  const PoseVerdict far = at(far_rad);
  return !far.ok && (far.limit != end.limit || far.leg != end.leg || far.element != end.element);
}

TEST(RayMarcher, AnOutcomesVerdictIsItsFailingEndsOwn) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  SliceSearchOptions options;
  options.angle_step_rad = kMaxAngleStepRad;  // the march's steps go far past the first failure
  const PoseCheckOptions check = PoseCheckOptionsFor(options);
  int rays = 0, differing_march = 0, differing_bracket = 0;
  for (double z : {0.5, 0.7, 0.9, 1.1}) {
    for (ConstraintLevel level : {ConstraintLevel::kS1, ConstraintLevel::kS2, ConstraintLevel::kS3}) {
      for (int j = 0; j < 12; ++j) {
        const double omega = 2 * kPi * (j + 0.37) / 12;
        const std::string what = "z " + std::to_string(z) + " level " +
                                 std::to_string(static_cast<int>(level)) + " ray " + std::to_string(j);
        PoseEvaluator evaluator(model, check);
        evaluator.SetSlice(z);
        if (!evaluator.centre_reachable()) continue;
        search::RayMarcher marcher(options, &evaluator);
        const search::RayOutcome march = marcher.March(omega, kPi / 2, level, kBisectionRad);
        if (!std::isfinite(march.fail_rad)) continue;
        ++rays;
        // The march's first failing pose lies at most one step (the angular step, or a safe radius no
        // larger than the rates allow) past the bracket's end.
        differing_march +=
            CheckOutcome(model, check, z, omega, level, march,
                         std::min(kPi / 2, march.fail_rad + 0.5 * kMaxAngleStepRad), kBisectionRad, what);
        // From a guess well past the boundary the bracket steps down, growing fourfold from 1 mrad;
        // bisected, and not bisected at all (its end is then the last step's pose).
        const double guess = std::min(kPi / 2, march.fail_rad + 0.6);
        for (const double width : {kBisectionRad, 1.0}) {
          const search::RayOutcome down = marcher.Bracket(omega, guess, kPi / 2, 1e-3, level, width, 0);
          ASSERT_TRUE(std::isfinite(down.fail_rad)) << what;
          differing_bracket +=
              CheckOutcome(model, check, z, omega, level, down, guess, width, what + " (down)");
          // From a guess inside the boundary it steps up.
          const search::RayOutcome up =
              marcher.Bracket(omega, 0.5 * march.safe_rad, kPi / 2, 1e-3, level, width, 0);
          ASSERT_TRUE(std::isfinite(up.fail_rad)) << what;
          CheckOutcome(model, check, z, omega, level, up, up.fail_rad, width, what + " (up)");
        }
        if (HasFailure()) return;
      }
    }
  }
  EXPECT_GT(rays, 100);
  // The rays exercise what they must: first failures of another kind than the end's.
  EXPECT_GT(differing_march, 0);
  EXPECT_GT(differing_bracket, 10);
}

}  // namespace
}  // namespace swz
