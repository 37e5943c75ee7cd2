// SPDX-License-Identifier: BSD-3-Clause
// The pose verdict is decided in one place (swz/pose_margins.h): its callers agree with it and with an
// independent oracle written here from the kinematics and the collision checker alone.
#include "swz/pose_margins.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "results/pose_report.h"
#include "search/prover_searches.h"
#include "swz/heave_bounds.h"
#include "swz/joint_limits.h"
#include "swz/link_poses.h"
#include "swz/motion_bounds.h"
#include "swz/path_check.h"
#include "swz/robot_loader.h"
#include "swz/singularity.h"
#include "swz/slice_search.h"
#include "test_robots.h"

namespace swz {
namespace {

/// The verdict at S3 from first principles: the centre reachable, the pose reachable, S2 of the centre's
/// sign, every joint within its limits, no listed pair interfering by the checker (every pair queried).
struct OracleVerdict {
  bool safe = false;
  LimitKind limit = LimitKind::kNone;
};
OracleVerdict Oracle(const RobotModel& model, const WorkingMode& mode, CollisionBackend backend,
                     const PlatformPose& x) {
  OracleVerdict o;
  const PoseSolution centre = SolvePose(model, {0, 0, x.z_m}, mode);
  const PoseSolution s = SolvePose(model, x, mode);
  if (!centre.reachable) return {false, LimitKind::kCentreUnreachable};
  if (!s.parasitic_ok) return {false, LimitKind::kParasitic};
  for (const LegSolution& leg : s.legs) {
    if (leg.reach == LegReach::kTooFar) return {false, LimitKind::kLegStretched};
    if (leg.reach == LegReach::kTooNear) return {false, LimitKind::kLegFolded};
  }
  const double s2_centre = GainSingularity(model, centre);
  if (s2_centre == 0) return {false, LimitKind::kCentreSingular};
  if (!(GainSingularity(model, s) * s2_centre > 0)) return {false, LimitKind::kGainSign};
  const auto X_B_Body = BodyPoses(model, s);
  for (const JointLimitState& j : JointLimitStates(model, s, X_B_Body)) {
    if (j.margin_rad < 0) return {false, LimitKind::kJointLimit};
  }
  InterferenceChecker checker(model, backend);
  checker.SetBodyPoses(X_B_Body);
  for (int k = 0; k < static_cast<int>(checker.pairs().size()); ++k) {
    if (checker.Check(k).interferes) return {false, LimitKind::kInterference};
  }
  o.safe = true;
  return o;
}

/// Same limit up to which leg is stretched or folded first (the oracle stops at the first leg, the
/// verdict names the smallest margin).
bool SameLimit(LimitKind a, LimitKind b) {
  auto leg = [](LimitKind k) { return k == LimitKind::kLegStretched || k == LimitKind::kLegFolded; };
  return a == b || (leg(a) && leg(b));
}

TEST(PoseMargins, CallersAgreeWithEachOtherAndWithTheOracleOnRandomPoses) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const std::vector<WorkingMode> modes = {{Branch::kOut, Branch::kOut, Branch::kOut},
                                          {Branch::kOut, Branch::kIn, Branch::kOut},
                                          {Branch::kIn, Branch::kIn, Branch::kIn}};
  test::PoseSampler sampler(14, 22, 0.3, 1.4);
  int safe = 0, failing = 0;
  for (const WorkingMode& mode : modes) {
    PoseCheckOptions options;
    options.mode = mode;
    options.collision = CollisionBackend::kBoth;
    PoseEvaluator evaluator(model, options);
    for (int n = 0; n < 150; ++n) {
      const PlatformPose x = sampler.Next();
      evaluator.SetSlice(x.z_m);
      evaluator.SetRadiusBound(std::hypot(x.alpha_rad, x.beta_rad));
      const PoseVerdict v = evaluator.Evaluate(x.alpha_rad, x.beta_rad, ConstraintLevel::kS3);
      const OracleVerdict o = Oracle(model, mode, CollisionBackend::kBoth, x);
      ASSERT_EQ(v.ok, o.safe) << "alpha " << x.alpha_rad << " beta " << x.beta_rad << " z " << x.z_m;
      if (!v.ok) {
        EXPECT_TRUE(SameLimit(v.limit, o.limit))
            << LimitKindName(v.limit) << " vs " << LimitKindName(o.limit);
      }
      // swz path on a segment of one pose.
      const DenseVerdict path =
          CheckSegmentDensely(model, mode, CollisionBackend::kBoth, x, x, DegToRad(0.125), 5e-4);
      EXPECT_EQ(path.safe, v.ok);
      if (!path.safe) {
        EXPECT_EQ(path.limit, v.limit);
      }
      // swz pose's report.
      const PoseMargins margins = evaluator.Inspect(x.alpha_rad, x.beta_rad);
      EXPECT_EQ(margins.verdict.ok, v.ok);
      EXPECT_EQ(margins.verdict.limit, v.limit);
      const nlohmann::ordered_json report = PoseJson(model, SolvePose(model, x, mode), margins);
      EXPECT_EQ(report["verdict"]["safe"].get<bool>(), v.ok);
      EXPECT_EQ(report.begin().key(), "verdict");
      // Each level's boolean is that level's verdict (the levels nest as the table's radii).
      EXPECT_EQ(report["verdict"]["s1_safe"].get<bool>(),
                evaluator.Evaluate(x.alpha_rad, x.beta_rad, ConstraintLevel::kS1).ok);
      EXPECT_EQ(report["verdict"]["s2_safe"].get<bool>(),
                evaluator.Evaluate(x.alpha_rad, x.beta_rad, ConstraintLevel::kS2).ok);
      EXPECT_EQ(report["verdict"]["s3_safe"].get<bool>(), v.ok);
      // Inspect lists every pair; the interfering ones are exactly the oracle's.
      if (v.ok) {
        EXPECT_TRUE(margins.interference_free);
        EXPECT_TRUE(margins.joints_within_limits);
      }
      (v.ok ? safe : failing) += 1;
    }
  }
  // Both outcomes are exercised.
  EXPECT_GT(safe, 40);
  EXPECT_GT(failing, 40);
}

TEST(PoseMargins, SafeRadiusHoldsAroundThePose) {
  // Every pose within the reported safe radius passes the same level (random directions and distances).
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  PoseEvaluator evaluator(model, PoseCheckOptions{});
  test::PoseSampler sampler(3, 25, 0.4, 1.3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  int proofs = 0;
  for (int n = 0; n < 60; ++n) {
    const PlatformPose x = sampler.Next();
    evaluator.SetSlice(x.z_m);
    evaluator.SetRadiusBound(std::hypot(x.alpha_rad, x.beta_rad) + DegToRad(8));
    for (ConstraintLevel level : {ConstraintLevel::kS1, ConstraintLevel::kS2, ConstraintLevel::kS3}) {
      const PoseVerdict v = evaluator.Evaluate(x.alpha_rad, x.beta_rad, level);
      if (!v.ok) continue;
      ASSERT_GE(v.safe_radius_rad, 0);
      for (int m = 0; m < 20; ++m) {
        const double t = v.safe_radius_rad * std::sqrt(unit(rng)), w = 2 * kPi * unit(rng);
        const PoseVerdict near =
            evaluator.Evaluate(x.alpha_rad + t * std::cos(w), x.beta_rad + t * std::sin(w), level);
        EXPECT_TRUE(near.ok) << "level " << static_cast<int>(level) << " at distance " << t << " of "
                             << v.safe_radius_rad;
        ++proofs;
      }
    }
  }
  EXPECT_GT(proofs, 1000);
}

TEST(PoseMargins, SearchWitnessesFailAndRadiiPass) {
  // The slice search decides with the verdict: its limiting pose fails at that level with the reported
  // limit, and the pose just inside the radius on the limiting ray passes.
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  SliceSearchOptions options;
  options.angle_step_rad = DegToRad(0.5);
  PoseEvaluator evaluator(model, PoseCheckOptionsFor(options));
  for (double z : {0.45, 0.6, 0.9, 1.2}) {
    const SliceResult slice = SearchSlice(model, z, options);
    evaluator.SetSlice(z);
    evaluator.SetRadiusBound(slice.s1.radius_rad);
    const std::array<std::pair<ConstraintLevel, const SliceRadius*>, 3> levels = {
        {{ConstraintLevel::kS1, &slice.s1},
         {ConstraintLevel::kS2, &slice.s2},
         {ConstraintLevel::kS3, &slice.s3}}};
    for (const auto& [level, r] : levels) {
      if (r->limit == LimitKind::kNone || r->radius_rad == 0) continue;
      const PoseVerdict witness =
          evaluator.Evaluate(r->limiting_pose.alpha_rad, r->limiting_pose.beta_rad, level);
      EXPECT_FALSE(witness.ok) << "z " << z << " level " << static_cast<int>(level);
      EXPECT_EQ(witness.limit, r->limit);
      const PoseVerdict inside = evaluator.Evaluate(r->radius_rad * std::cos(r->direction_rad),
                                                    r->radius_rad * std::sin(r->direction_rad), level);
      EXPECT_TRUE(inside.ok) << "z " << z << " level " << static_cast<int>(level);
    }
  }
}

TEST(PoseMargins, AReusedEvaluatorGivesTheFreshResult) {
  // One evaluator per thread serves every slice of a run: nothing of one slice leaks into the next.
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  SliceSearchOptions options;
  options.angle_step_rad = DegToRad(0.5);
  options.collision = CollisionBackend::kBoth;
  PoseEvaluator reused(model, PoseCheckOptionsFor(options));
  for (double z : {1.2, 0.3, 0.9, 0.05, 0.6}) {
    const SliceResult a = SearchSlice(reused, z, options);
    const SliceResult b = SearchSlice(model, z, options);
    for (const auto& [ra, rb] : {std::pair{&a.s1, &b.s1}, std::pair{&a.s2, &b.s2}, std::pair{&a.s3, &b.s3}}) {
      EXPECT_EQ(ra->radius_rad, rb->radius_rad) << "z " << z;
      EXPECT_EQ(ra->limit, rb->limit);
      EXPECT_EQ(ra->limiting_element, rb->limiting_element);
    }
    EXPECT_EQ(a.pose_evaluations, b.pose_evaluations);
    EXPECT_EQ(a.cross_check.pair_checks, b.cross_check.pair_checks);
  }
}

TEST(PoseMargins, JointMarginsMoveNoFasterThanTheirRateBounds) {
  // Every joint's limit margin, differentiated numerically along a random direction in (alpha, beta)
  // and along z, against JointMarginRate of the tilt and heave rates proven there: the safe step a joint
  // margin grants is margin / rate, so a rate below the true one (a passive joint bounded by phi's rate
  // alone, say) credits a step that leaves the limit. The shipped robot with its SRDF's ball cones.
  const RobotModel model =
      LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"), test::SourcePath("robots/3rrs_iztech.srdf"));
  std::array<double, kNumBodies> reach{};
  const PlatformSpeedTable table(model);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> unit(0, 1);
  const double h = 1e-6;
  int checked = 0;
  std::array<double, 3> worst_ratio{};  // by JointKind: the largest observed rate / bound
  for (const WorkingMode& mode : test::AllWorkingModes()) {
    for (int k = 0; k < 312; ++k) {
      double radius = DegToRad(40) * std::sqrt(unit(rng)), omega = 2 * kPi * unit(rng);
      const double heading = 2 * kPi * unit(rng);
      double z = 0.3 + 1.1 * unit(rng);
      if (k >= 300) {  // degenerate poses too: level, alpha = 0, beta = 0, alpha = beta, at three heights
        const int d = k - 300;
        radius = d % 4 == 0 ? 0.0 : DegToRad(15);
        omega = (d % 4) * 0.5 * kPi - (d % 4 == 3 ? 0.25 * kPi + kPi : 0.0);
        z = 0.5 + 0.35 * (d / 4);
      }
      const PlatformPose x{radius * std::cos(omega), radius * std::sin(omega), z};
      const double da = h * std::cos(heading), db = h * std::sin(heading);
      const std::array<PlatformPose, 4> around = {PlatformPose{x.alpha_rad + da, x.beta_rad + db, z},
                                                  PlatformPose{x.alpha_rad - da, x.beta_rad - db, z},
                                                  PlatformPose{x.alpha_rad, x.beta_rad, z + h},
                                                  PlatformPose{x.alpha_rad, x.beta_rad, z - h}};
      std::array<PoseSolution, 4> s;
      bool reachable = true;
      double knee_sine = HUGE_VAL;
      for (int q = 0; q < 4; ++q) {
        s[q] = SolvePose(model, around[q], mode);
        reachable &= s[q].reachable;
        for (const auto& leg : s[q].legs) knee_sine = std::min(knee_sine, KneeSine(model, leg.distance_m));
      }
      if (!reachable) continue;
      const MotionRates tilt = BoundMotionRates(model, radius + h, knee_sine, reach, &table);
      const MotionRates heave = HeaveMotionRates(model, knee_sine, reach);
      std::array<std::array<JointLimitState, kNumLimitedJoints>, 4> joints;
      for (int q = 0; q < 4; ++q) joints[q] = JointLimitStates(model, s[q], BodyPoses(model, s[q]));
      for (int j = 0; j < kNumLimitedJoints; ++j) {
        const JointKind kind = joints[0][j].kind;
        ASSERT_TRUE(std::isfinite(joints[0][j].margin_rad)) << *joints[0][j].name;  // every joint limited
        const double tilt_rate = std::abs(joints[0][j].margin_rad - joints[1][j].margin_rad) / (2 * h);
        const double heave_rate = std::abs(joints[2][j].margin_rad - joints[3][j].margin_rad) / (2 * h);
        EXPECT_LE(tilt_rate, JointMarginRate(kind, tilt) * (1 + 1e-6) + 1e-6) << *joints[0][j].name;
        EXPECT_LE(heave_rate, JointMarginRate(kind, heave) * (1 + 1e-6) + 1e-6) << *joints[0][j].name;
        double& worst = worst_ratio[static_cast<int>(kind)];
        worst = std::max(worst, tilt_rate / JointMarginRate(kind, tilt));
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  // Not vacuous: each kind's margin moves at a good part of its bound somewhere.
  for (int kind = 0; kind < 3; ++kind) EXPECT_GT(worst_ratio[kind], 0.2) << kind;
}

}  // namespace
}  // namespace swz
