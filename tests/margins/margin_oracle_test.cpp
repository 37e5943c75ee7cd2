// SPDX-License-Identifier: BSD-3-Clause
// The engineering margins (issue 32: --clearance, --joint-margin) against oracles that share nothing with
// the proofs: the certified cover's r_s3 with a margin is proven pose by pose, so at random poses inside
// it (and on its rim) every listed pair is at least the clearance margin apart by the exact distance of
// the placed boxes (CGAL, exact_distance_oracle.h) and every limited joint at least the joint margin
// inside its range, computed here from the solved angles and the URDF limits; a margin never enlarges
// the zone (r_s3 with margins is below the witness without them, and below the radius with smaller
// margins' witness); the witness beyond r_s3 fails the margin (or a bare constraint).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "checked_build.h"
#include "collision/exact_distance_oracle.h"
#include "search/prover_searches.h"
#include "swz/angles.h"
#include "swz/collision_pairs.h"
#include "swz/interference.h"
#include "swz/joint_limits.h"
#include "swz/kinematics.h"
#include "swz/link_poses.h"
#include "swz/pose_margins.h"
#include "swz/robot_loader.h"
#include "swz/slice_search.h"
#include "test_robots.h"
#include "test_shapes.h"

namespace swz {
namespace {

using Eigen::Vector3d;
using test::BoxCorners_B;

const WorkingMode kOut{Branch::kOut, Branch::kOut, Branch::kOut};

SliceSearchOptions Options(double clearance_m, double joint_rad, bool joint_limits) {
  SliceSearchOptions o;
  o.angle_step_rad = DegToRad(0.5);
  o.joint_limits = joint_limits;
  o.clearance_margin_m = clearance_m;
  o.joint_margin_rad = joint_rad;
  return o;
}

/// The smallest exact distance (m) over the listed pairs at a pose (every shape of the robot is a box),
/// where it is below 0.01 m: a pair whose boxes' circumscribed spheres are further apart than that is
/// counted at the spheres' gap (a smaller distance than its own, and above 0.01 m) without CGAL.
double SmallestExactDistance(const RobotModel& model, const PoseSolution& s) {
  const auto X_B_Body = BodyPoses(model, s);
  double smallest = HUGE_VAL;
  for (const ShapePair& p : CollisionShapePairs(model)) {
    const CollisionShape& a = model.bodies[p.body_a].shapes[p.shape_a];
    const CollisionShape& b = model.bodies[p.body_b].shapes[p.shape_b];
    EXPECT_EQ(a.type, CollisionShape::Type::kBox);
    EXPECT_EQ(b.type, CollisionShape::Type::kBox);
    const Eigen::Isometry3d X_a = X_B_Body[p.body_a] * a.X_BodyShape,
                            X_b = X_B_Body[p.body_b] * b.X_BodyShape;
    const double sphere_gap_m =
        (X_a.translation() - X_b.translation()).norm() - 0.5 * (a.box_size_m.norm() + b.box_size_m.norm());
    if (sphere_gap_m > 0.01) {
      smallest = std::min(smallest, sphere_gap_m);
      continue;
    }
    const test::ExactDistance exact(BoxCorners_B(X_a, a.box_size_m), BoxCorners_B(X_b, b.box_size_m));
    smallest = std::min(smallest, exact.distance_m());
  }
  return smallest;
}

/// The smallest room (rad) of a limited joint to its limits, from the solved angles and the model's
/// limits alone (not JointLimitStates): a revolute's best representative modulo 2 pi, a ball's cone less
/// its tilt (the angle between the stud's and the socket's +Z, by acos here).
double SmallestJointRoom(const RobotModel& model, const PoseSolution& s) {
  const auto X_B_Body = BodyPoses(model, s);
  double smallest = HUGE_VAL;
  auto revolute = [&](const RevoluteJointModel& joint, double q) {
    if (!joint.has_limits || !(joint.upper_rad - joint.lower_rad < 2 * kPi)) return;
    double best = -HUGE_VAL;
    for (const double v : {q - 2 * kPi, q, q + 2 * kPi})
      best = std::max(best, std::min(v - joint.lower_rad, joint.upper_rad - v));
    smallest = std::min(smallest, best);
  };
  for (int i = 0; i < 3; ++i) {
    const LegModel& leg = model.legs[i];
    revolute(leg.active, s.legs[i].q_active_rad);
    revolute(leg.passive, s.legs[i].q_passive_rad);
    if (!(leg.ball_max_tilt_rad < kPi)) continue;
    const Vector3d stud =
        X_B_Body[static_cast<int>(PassiveBody(i))].linear() * leg.X_PassiveBall.linear().col(2);
    const Vector3d socket =
        X_B_Body[static_cast<int>(BodyId::kPlatform)].linear() * leg.X_PlatformSocket.linear().col(2);
    const double tilt = std::acos(std::clamp(stud.normalized().dot(socket.normalized()), -1.0, 1.0));
    smallest = std::min(smallest, leg.ball_max_tilt_rad - tilt);
  }
  return smallest;
}

/// Random poses of the disk of radius r_rad about the slice centre: uniform, and on its rim (r (1 - 1e-9)
/// in many directions: where a margin the proof dropped would show first).
std::vector<PlatformPose> PosesInside(double r_rad, double z_m, std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<PlatformPose> poses;
  for (int k = 0; k < count; ++k) {
    const double w = 2 * kPi * u(rng);
    const double t = k % 2 == 0 ? r_rad * std::sqrt(u(rng)) : r_rad * (1 - 1e-9);
    poses.push_back({t * std::cos(w), t * std::sin(w), z_m});
  }
  return poses;
}

// Clearance: on the box robot with interference alone, r_s3 is set by base_link#2 against the platform at
// z = 0.2 .. 0.3 m. With --clearance 5 mm every pose inside the proven r_s3 has every pair at least 5 mm
// apart (exact distance), and the witness just beyond fails the margin with an exact distance below
// 5 mm plus what the bound gives away (boxes: tight to rounding).
TEST(MarginOracle, ClearanceHoldsInsideTheProvenRadiusByTheExactDistance) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const double clearance_m = 0.005;
  std::mt19937 rng(32);
  int poses = 0, binding = 0;
  for (const double z_m : {0.2, 0.25, 0.3}) {
    const SliceResult bare = SearchSlice(model, z_m, Options(0, 0, false));
    const SliceResult with = SearchSlice(model, z_m, Options(clearance_m, 0, false));
    ASSERT_TRUE(with.centre_reachable);
    EXPECT_LT(with.s3.radius_rad, bare.s3.upper_rad) << z_m;
    EXPECT_LT(with.s3.radius_rad, bare.s3.radius_rad) << "the margin binds here, z " << z_m;
    // 150 poses a slice, 50 in the checked build (checked_build.h; CGAL's exact distance per pose).
    for (const PlatformPose& x : PosesInside(with.s3.radius_rad, z_m, rng, test::SampleSize(150, 50))) {
      const PoseSolution s = SolvePose(model, x, kOut);
      ASSERT_TRUE(s.reachable);
      const double d = SmallestExactDistance(model, s);
      ASSERT_GE(d, clearance_m) << "alpha " << RadToDeg(x.alpha_rad) << " beta " << RadToDeg(x.beta_rad)
                                << " z " << z_m << " (r_s3 " << RadToDeg(with.s3.radius_rad) << " deg)";
      ++poses;
    }
    // The witness: not safe with the margin, by the margin itself here.
    PoseCheckOptions check = PoseCheckOptionsFor(Options(clearance_m, 0, false));
    PoseEvaluator evaluator(model, check);
    evaluator.SetSlice(z_m);
    evaluator.SetRadiusBound(with.s3.upper_rad);
    const PlatformPose& w = with.s3.limiting_pose;
    const PoseVerdict v = evaluator.Evaluate(w.alpha_rad, w.beta_rad, ConstraintLevel::kS3);
    EXPECT_FALSE(v.ok) << z_m;
    EXPECT_LE(with.s3.upper_rad - with.s3.radius_rad, check.angle_step_rad) << z_m;
    if (with.s3.limit == LimitKind::kClearanceMargin) {
      ++binding;
      EXPECT_EQ(v.limit, LimitKind::kClearanceMargin);
      const double d = SmallestExactDistance(model, SolvePose(model, w, kOut));
      EXPECT_LT(d, clearance_m + 1e-6) << "the witness at z " << z_m << " is " << d << " m apart";
    }
  }
  std::printf("clearance 5 mm: %d poses inside r_s3, all at least 5 mm apart; %d witnesses at the margin\n",
              poses, binding);
  EXPECT_EQ(binding, 3);
}

// Joint margin: on the box robot r_s3 is set by the passive joints and the ball cones. With
// --joint-margin 2 deg every pose inside the proven r_s3 has every limited joint at least 2 deg inside
// its range (from the solved angles), and the witness fails the joint margin.
TEST(MarginOracle, JointMarginHoldsInsideTheProvenRadiusFromTheSolvedAngles) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const double margin_rad = DegToRad(2.0);
  std::mt19937 rng(2);
  int poses = 0, binding = 0;
  for (const double z_m : {0.45, 0.5, 0.7, 1.0, 1.3}) {
    const SliceResult bare = SearchSlice(model, z_m, Options(0, 0, true));
    const SliceResult with = SearchSlice(model, z_m, Options(0, margin_rad, true));
    ASSERT_TRUE(with.centre_reachable);
    EXPECT_LT(with.s3.radius_rad, bare.s3.upper_rad) << z_m;
    for (const PlatformPose& x : PosesInside(with.s3.radius_rad, z_m, rng, 400)) {
      const PoseSolution s = SolvePose(model, x, kOut);
      ASSERT_TRUE(s.reachable);
      // acos loses half the digits near 1: 1e-7 rad of slack for the ball's tilt.
      ASSERT_GE(SmallestJointRoom(model, s), margin_rad - 1e-7)
          << "alpha " << RadToDeg(x.alpha_rad) << " beta " << RadToDeg(x.beta_rad) << " z " << z_m;
      ++poses;
    }
    PoseEvaluator evaluator(model, PoseCheckOptionsFor(Options(0, margin_rad, true)));
    evaluator.SetSlice(z_m);
    evaluator.SetRadiusBound(with.s3.upper_rad);
    const PlatformPose& w = with.s3.limiting_pose;
    const PoseVerdict v = evaluator.Evaluate(w.alpha_rad, w.beta_rad, ConstraintLevel::kS3);
    EXPECT_FALSE(v.ok) << z_m;
    if (with.s3.limit == LimitKind::kJointMargin) {
      ++binding;
      const double room = SmallestJointRoom(model, SolvePose(model, w, kOut));
      EXPECT_LT(room, margin_rad + 1e-7) << "the witness at z " << z_m;
      EXPECT_GE(room, 0) << "a bare joint limit would be named joint_limit";
    }
  }
  std::printf("joint margin 2 deg: %d poses inside r_s3, all 2 deg inside; %d witnesses at the margin\n",
              poses, binding);
  EXPECT_EQ(binding, 5);
}

// The verdict's own safe disk (the disk proofs' building block, PoseEvaluator::Evaluate): about random
// safe poses with both margins, every pose on the rim of the safe disk keeps both margins by the oracles.
TEST(MarginOracle, TheVerdictsSafeDiskKeepsBothMargins) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const double clearance_m = 0.005, joint_rad = DegToRad(2.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  int safe = 0, rims = 0;
  for (const bool joint_limits : {true, false}) {
    PoseEvaluator evaluator(
        model, PoseCheckOptionsFor(Options(clearance_m, joint_limits ? joint_rad : 0, joint_limits)));
    for (const double z_m : {0.25, 0.5, 0.8, 1.2}) {
      evaluator.SetSlice(z_m);
      evaluator.SetRadiusBound(DegToRad(30));
      // 60 random poses a slice, 20 in the checked build (checked_build.h): 8 exact distances each.
      for (int k = 0; k < test::SampleSize(60, 20); ++k) {
        const double t = DegToRad(30) * std::sqrt(u(rng)), w = 2 * kPi * u(rng);
        const PoseVerdict v = evaluator.Evaluate(t * std::cos(w), t * std::sin(w), ConstraintLevel::kS3);
        if (!v.ok || !(v.safe_radius_rad > 0)) continue;
        ++safe;
        for (int d = 0; d < 8; ++d) {
          const double wd = 2 * kPi * d / 8, r = v.safe_radius_rad * (1 - 1e-9);
          const PlatformPose x{t * std::cos(w) + r * std::cos(wd), t * std::sin(w) + r * std::sin(wd), z_m};
          const PoseSolution s = SolvePose(model, x, kOut);
          ASSERT_TRUE(s.reachable);
          ++rims;
          ASSERT_GE(SmallestExactDistance(model, s), clearance_m) << z_m;
          if (joint_limits) {
            ASSERT_GE(SmallestJointRoom(model, s), joint_rad - 1e-7) << z_m;
          }
        }
      }
    }
  }
  std::printf("%d safe poses, %d poses on their safe disks' rims keep both margins\n", safe, rims);
  EXPECT_GT(safe, test::SampleSize(50, 15));  // of 480 (160): 233 (79) on 2026-12-24
}

// A margin never enlarges the zone: at slices of three working modes, with random
// margins, r_s3 with margins is below the witness of r_s3 with smaller margins (componentwise), which
// fails them too; and the radii at 0 margins are the radii without margins, bit for bit.
TEST(MarginOracle, MarginsNeverEnlargeTheZone) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int compared = 0, smaller = 0;
  // Slices with r_s3 > 0: the out mode with its joint limits, and two more modes with interference alone
  // (with joint limits only the out mode has any S3 zone on this robot).
  struct Case {
    WorkingMode mode;
    bool joint_limits;
    std::vector<double> z_m;
  };
  // The checked build (checked_build.h) takes one slice of each case, 3 of the 7 (5 searches a slice).
  const std::vector<Case> cases =
      test::kCheckedBuild ? std::vector<Case>{{kOut, true, {0.45}},
                                              {{Branch::kOut, Branch::kIn, Branch::kOut}, false, {0.3}},
                                              {{Branch::kIn, Branch::kIn, Branch::kIn}, false, {1.2}}}
                          : std::vector<Case>{{kOut, true, {0.45, 0.55, 0.8, 1.1}},
                                              {{Branch::kOut, Branch::kIn, Branch::kOut}, false, {0.3, 0.4}},
                                              {{Branch::kIn, Branch::kIn, Branch::kIn}, false, {1.2}}};
  for (const Case& c : cases) {
    for (const double z_m : c.z_m) {
      SliceSearchOptions none = Options(0, 0, c.joint_limits);
      none.mode = c.mode;
      const SliceResult base = SearchSlice(model, z_m, none);
      SliceSearchOptions zero = none;
      zero.clearance_margin_m = 0.0;
      zero.joint_margin_rad = 0.0;
      const SliceResult same = SearchSlice(model, z_m, zero);
      EXPECT_EQ(same.s3.radius_rad, base.s3.radius_rad);
      EXPECT_EQ(same.s3.upper_rad, base.s3.upper_rad);
      SliceResult previous = base;
      double clearance_m = 0, joint_rad = 0;
      for (int step = 0; step < 3; ++step) {
        clearance_m += 0.004 * u(rng);
        if (c.joint_limits) joint_rad += DegToRad(1.5) * u(rng);
        SliceSearchOptions o = none;
        o.clearance_margin_m = clearance_m;
        o.joint_margin_rad = joint_rad;
        const SliceResult r = SearchSlice(model, z_m, o);
        ASSERT_GT(base.s3.radius_rad, 0) << z_m;
        ++compared;
        EXPECT_LE(r.s3.radius_rad, r.s2.radius_rad);
        // (A centre that fails S3 gives r = upper = 0.)
        EXPECT_TRUE(r.s3.radius_rad < previous.s3.upper_rad ||
                    (r.s3.radius_rad == 0 && previous.s3.upper_rad == 0))
            << "z " << z_m << " clearance " << clearance_m << " joint " << RadToDeg(joint_rad) << " deg: r "
            << r.s3.radius_rad << " against " << previous.s3.upper_rad;
        EXPECT_LE(r.s3.radius_rad, base.s3.radius_rad) << "z " << z_m;
        smaller += r.s3.radius_rad < base.s3.radius_rad;
        previous = r;
      }
    }
  }
  std::printf("%d radii with margins, %d strictly smaller than without\n", compared, smaller);
  EXPECT_EQ(smaller, compared) << "every margin binds on these slices";
}

// The contract of every margin against the run without (docs/margins.md, "A margin never enlarges the
// zone"): per slice and level, with the three search margins together at random values and in three
// working modes, (1) the radius with margins is below the witness of the run without (that witness fails
// a bare constraint, so it fails the stronger one with margins: no proven disk reaches it), and (2) it is
// at most the radius without plus the search's tolerance (the two runs' brackets of 0.01 deg are
// certified separately, so the one with margins may end up to that much above where the margin does not
// bind). swz margins, which computes both, caps each row's radii at the run without (cmd_margins.cpp).
TEST(MarginOracle, AMarginsRadiusIsBelowTheWitnessWithoutItAndWithinTheTolerance) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> u(0, 1);
  struct Case {
    WorkingMode mode;
    bool joint_limits;
    std::vector<double> z_m;
  };
  // The checked build (checked_build.h) leaves out the out mode's middle slice and takes 2 draws, not 3.
  const std::vector<Case> cases =
      test::kCheckedBuild ? std::vector<Case>{{kOut, true, {0.45, 1.1}},
                                              {{Branch::kOut, Branch::kIn, Branch::kOut}, false, {0.35}},
                                              {{Branch::kIn, Branch::kIn, Branch::kIn}, false, {1.2}}}
                          : std::vector<Case>{{kOut, true, {0.45, 0.7, 1.1}},
                                              {{Branch::kOut, Branch::kIn, Branch::kOut}, false, {0.35}},
                                              {{Branch::kIn, Branch::kIn, Branch::kIn}, false, {1.2}}};
  int compared = 0, nonzero = 0;
  for (const Case& c : cases) {
    for (const double z_m : c.z_m) {
      SliceSearchOptions none = Options(0, 0, c.joint_limits);
      none.mode = c.mode;
      const SliceResult base = SearchSlice(model, z_m, none);
      for (int draw = 0; draw < test::SampleSize(3, 2); ++draw) {
        SliceSearchOptions o = none;
        o.clearance_margin_m = 0.005 * u(rng);
        o.joint_margin_rad = c.joint_limits ? DegToRad(2.0) * u(rng) : 0.0;
        o.singularity_margin = 0.2 * u(rng);
        const SliceResult r = SearchSlice(model, z_m, o);
        const std::pair<const SliceRadius*, const SliceRadius*> levels[] = {
            {&r.s1, &base.s1}, {&r.s2, &base.s2}, {&r.s3, &base.s3}};
        for (int l = 0; l < 3; ++l) {
          const SliceRadius& with = *levels[l].first;
          const SliceRadius& without = *levels[l].second;
          ++compared;
          nonzero += with.radius_rad > 0;
          EXPECT_TRUE(with.radius_rad < without.upper_rad || (with.radius_rad == 0 && without.upper_rad == 0))
              << "level " << l + 1 << " z " << z_m << ": r " << with.radius_rad << " against the witness at "
              << without.upper_rad;
          EXPECT_LE(with.radius_rad, without.radius_rad + none.tolerance_rad)
              << "level " << l + 1 << " z " << z_m;
        }
      }
    }
  }
  std::printf("%d radii with random margins against the run without, %d of them positive\n", compared,
              nonzero);
  EXPECT_GT(nonzero, compared / 2);
}

}  // namespace
}  // namespace swz
