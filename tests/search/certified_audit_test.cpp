// SPDX-License-Identifier: BSD-3-Clause
// The certified SWZ, audited from outside: poses drawn inside the reported disks (and densely at their
// rims) are checked one by one by a plain pointwise oracle that shares nothing with the bounds or the
// search (the inverse kinematics, S2's sign, the joint states and each pair's interference test), over
// branches out, in and mixed, the box robot, the mesh robot and a robot whose tool makes interference
// bound r_S3. Every witness fails, every bracket is within the tolerance, and the cylinders and paths
// proven over a heave range hold at heaves between the slices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "pointwise_oracle.h"
#include "search/prover_searches.h"
#include "slice_levels.h"
#include "swz/certified_shapes.h"
#include "swz/cylinders.h"
#include "swz/heave_bounds.h"
#include "swz/heave_proofs.h"
#include "swz/interference.h"
#include "swz/joint_limits.h"
#include "swz/link_poses.h"
#include "swz/path_check.h"
#include "swz/robot_loader.h"
#include "swz/singularity.h"
#include "swz/slice_search.h"
#include "swz/swz_run.h"
#include "test_robots.h"

namespace swz {
namespace {

using test::RadiusAt;

/// A radius without a bracket to check: a cap (IsCappedLimit, the writers' and readers' predicate) or a
/// singular centre (r = r_upper = 0).
bool IsCapOrCentre(LimitKind k) {
  return IsCappedLimit(k) || k == LimitKind::kCentreSingular;
}

/// Audits one slice's result at every level: `poses` poses per level, half uniform over the disk, half
/// in the outer ring of one tolerance (where a wrong bound shows first). Returns the poses checked.
long long AuditResult(const SliceSearchOptions& options, const SliceResult& slice, int poses, bool with_s3,
                      PointwiseOracle* oracle) {
  const double z = slice.z_m;
  if (!slice.centre_reachable) return 0;
  const double sign = slice.s2_at_centre > 0 ? 1 : -1;
  std::mt19937 rng(static_cast<unsigned>(z * 1e4) + 17);
  std::uniform_real_distribution<double> unit(0, 1);
  long long checked = 0;
  std::vector<ConstraintLevel> levels = {ConstraintLevel::kS1, ConstraintLevel::kS2};
  if (with_s3) levels.push_back(ConstraintLevel::kS3);
  for (ConstraintLevel level : levels) {
    const SliceRadius& r = RadiusAt(slice, level);
    const double rho = r.radius_rad;
    EXPECT_GE(r.upper_rad, rho) << "z " << z;
    if (!IsCapOrCentre(r.limit)) {
      EXPECT_LE(r.upper_rad - rho, options.tolerance_rad)
          << "z " << z << " level " << static_cast<int>(level);
      EXPECT_FALSE(oracle->Holds(level, r.limiting_pose, sign))
          << "the witness holds: z " << z << " level " << static_cast<int>(level);
      EXPECT_NEAR(std::hypot(r.limiting_pose.alpha_rad, r.limiting_pose.beta_rad), r.upper_rad, 1e-12);
    }
    if (rho <= 0) continue;
    for (int k = 0; k < poses; ++k, ++checked) {
      const double w = 2 * kPi * unit(rng);
      const double t =
          k % 2 == 0 ? rho * std::sqrt(unit(rng)) : std::max(0.0, rho - options.tolerance_rad * unit(rng));
      const PlatformPose x{t * std::cos(w), t * std::sin(w), z};
      EXPECT_TRUE(oracle->Holds(level, x, sign))
          << "inside the reported disk and failing: z " << z << " level " << static_cast<int>(level)
          << " alpha " << RadToDeg(x.alpha_rad) << " deg beta " << RadToDeg(x.beta_rad) << " deg";
      if (::testing::Test::HasFailure()) return checked;
    }
  }
  return checked;
}

/// Searches slice z on its own (SearchSlice) and audits it.
long long AuditSlice(const RobotModel& model, const SliceSearchOptions& options, double z, int poses,
                     bool with_s3, PointwiseOracle* oracle) {
  const PlatformSpeedTable speeds(model);
  return AuditResult(options, SearchSlice(model, z, options, &speeds), poses, with_s3, oracle);
}

SliceSearchOptions AuditOptions(const WorkingMode& mode) {
  SliceSearchOptions o;
  o.mode = mode;
  o.angle_step_rad = DegToRad(0.5);
  return o;
}

// The poses each audit test checks (their sum, 1.96 million, is the audit's size; each test asserts its
// own share, so that a slice whose disk vanished would show).
constexpr long long kBoxAllLevelsPoses = 880000, kBoxS1S2Poses = 960000, kMeshPoses = 36000,
                    kToolPoses = 84000;
static_assert(kBoxAllLevelsPoses + kBoxS1S2Poses + kMeshPoses + kToolPoses >= 1000000, "the audit's size");

TEST(CertifiedAudit, BoxRobotEveryBranchEveryLevel) {
  long long audited = 0;
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  for (const char* branch : {"out", "in", "out,in,out"}) {
    const WorkingMode mode = ParseWorkingMode(branch);
    PointwiseOracle oracle(model, mode);
    for (double z : {0.3, 0.45, 0.6, 0.75, 0.9, 1.05, 1.2, 1.35}) {
      audited += AuditSlice(model, AuditOptions(mode), z, 16000, true, &oracle);
      ASSERT_FALSE(HasFailure()) << branch << " z " << z;
    }
  }
  EXPECT_GE(audited, kBoxAllLevelsPoses);
}

TEST(CertifiedAudit, BoxRobotS1S2AtManySlices) {
  long long audited = 0;
  // S1 and S2 are cheap to check: many slices, the whole heave range, with a finer tolerance.
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  for (const char* branch : {"out", "in,out,in"}) {
    const WorkingMode mode = ParseWorkingMode(branch);
    PointwiseOracle oracle(model, mode);
    SliceSearchOptions o = AuditOptions(mode);
    o.include_s3 = false;
    o.tolerance_rad = DegToRad(0.003);
    for (double z = 0.17; z < 1.45; z += 0.0437) {
      audited += AuditSlice(model, o, z, 8000, false, &oracle);
      ASSERT_FALSE(HasFailure()) << branch << " z " << z;
    }
  }
  EXPECT_GE(audited, kBoxS1S2Poses);
}

// A run computes its slices in blocks that share cells over ranges of heave, scaled in tilt with heave
// (SearchBlock): every slice of a block is audited as above, its bracket overlaps the bracket of the
// same slice searched on its own (both contain the true radius), and each witness's limit, leg and
// element are what a fresh evaluator reports at its pose (the rays keep the verdict of the failing end
// of their bracket rather than evaluate it again). On the box robot (two branches) and the mesh robot
// at z = 0.5 m; on the box robot at z = 0.28 m, where r_S1 grows by 7 rad/m and its limiting direction
// turns (the scale and the witnesses' probes at work); and at z = 0.3875-0.4075 m, where the joint limits
// stop failing at the slice centre between z 0.3885 and 0.389 m, inside the first block's first half
// (its S3 centres are proven at once, from its middle slice's centre, only where all of them hold).
TEST(CertifiedAudit, SlicesSearchedInBlocks) {
  struct Case {
    const char* urdf;
    const char* branch;
    double z_min_m;
  };
  long long audited = 0;
  for (const Case& c :
       {Case{"robots/3rrs_iztech.urdf", "out", 0.5}, Case{"robots/3rrs_iztech.urdf", "out,in,out", 0.5},
        Case{"robots/3rrs_iztech_mesh.urdf", "out", 0.5}, Case{"robots/3rrs_iztech.urdf", "out", 0.28},
        Case{"robots/3rrs_iztech.urdf", "out", 0.3875}}) {
    const RobotModel model = LoadRobot(test::SourcePath(c.urdf));
    const PlatformSpeedTable speeds(model);
    const WorkingMode mode = ParseWorkingMode(c.branch);
    PointwiseOracle oracle(model, mode);
    RunOptions run;
    run.slice = AuditOptions(mode);
    run.z_min_m = c.z_min_m, run.z_max_m = c.z_min_m + 0.0005 * 40, run.z_step_m = 0.0005;  // 41 slices
    run.threads = 2;
    run.speeds = &speeds;
    const RunResult result = RunSafeWorkingZone(model, run);
    ASSERT_TRUE(result.complete);
    ASSERT_GT(result.slices.size(), 2 * BlockSlices(run.z_step_m));  // 3 blocks or more
    PoseEvaluator fresh(model, PoseCheckOptionsFor(run.slice), &speeds);
    for (const SliceResult& slice : result.slices) {
      audited += AuditResult(run.slice, slice, 800, true, &oracle);
      ASSERT_FALSE(HasFailure()) << c.urdf << " " << c.branch << " z " << slice.z_m;
      const SliceResult alone = SearchSlice(model, slice.z_m, run.slice, &speeds);
      for (ConstraintLevel level : {ConstraintLevel::kS1, ConstraintLevel::kS2, ConstraintLevel::kS3}) {
        const SliceRadius &b = RadiusAt(slice, level), &a = RadiusAt(alone, level);
        EXPECT_LE(b.radius_rad, a.upper_rad + 1e-12) << c.branch << " z " << slice.z_m;
        EXPECT_LE(a.radius_rad, b.upper_rad + 1e-12) << c.branch << " z " << slice.z_m;
        if (a.upper_rad == 0) {  // the centre fails: it is the witness, in the block too
          EXPECT_EQ(b.upper_rad, 0) << c.branch << " z " << slice.z_m << " level " << static_cast<int>(level);
          EXPECT_EQ(b.limiting_pose.alpha_rad, 0) << c.branch << " z " << slice.z_m;
          EXPECT_EQ(b.limiting_pose.beta_rad, 0) << c.branch << " z " << slice.z_m;
        }
        if (IsCapOrCentre(b.limit)) continue;
        fresh.SetSlice(slice.z_m);
        fresh.SetRadiusBound(std::hypot(b.limiting_pose.alpha_rad, b.limiting_pose.beta_rad));
        const PoseVerdict v = fresh.Evaluate(b.limiting_pose.alpha_rad, b.limiting_pose.beta_rad, level);
        EXPECT_FALSE(v.ok) << c.branch << " z " << slice.z_m;
        EXPECT_EQ(v.limit, b.limit) << c.branch << " z " << slice.z_m << " level " << static_cast<int>(level);
        EXPECT_EQ(v.leg, b.limiting_leg) << c.branch << " z " << slice.z_m;
        EXPECT_EQ(v.element, b.limiting_element) << c.branch << " z " << slice.z_m;
      }
    }
  }
  EXPECT_GE(audited, 320000);
}

TEST(CertifiedAudit, MeshRobot) {
  long long audited = 0;
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech_mesh.urdf"));
  const WorkingMode mode = ParseWorkingMode("out");
  PointwiseOracle oracle(model, mode);
  for (double z : {0.6, 0.95}) {
    audited += AuditSlice(model, AuditOptions(mode), z, 6000, true, &oracle);
    ASSERT_FALSE(HasFailure()) << "z " << z;
  }
  EXPECT_GE(audited, kMeshPoses);
}

// Without the joint limits, S3 is interference alone: on the box robot it bounds r_S3 at low heave, and
// on the mesh robot parts pass close by without touching (an active bar by its own socket housing, a
// passive link by a motor), where the cover proves those pairs free over whole cells
// (search/cell_pairs.h). Audited where both happen (z 0.2 to 0.4 m).
TEST(CertifiedAudit, InterferenceAloneOnTheBoxAndMeshRobots) {
  long long audited = 0;
  int by_interference = 0;
  for (const char* urdf : {"robots/3rrs_iztech.urdf", "robots/3rrs_iztech_mesh.urdf"}) {
    const RobotModel model = LoadRobot(test::SourcePath(urdf));
    const WorkingMode mode = ParseWorkingMode("out");
    PointwiseOracle oracle(model, mode, false);
    SliceSearchOptions o = AuditOptions(mode);
    o.joint_limits = false;
    for (double z : {0.2, 0.3, 0.4}) {
      by_interference += SearchSlice(model, z, o).s3.limit == LimitKind::kInterference;
      audited += AuditSlice(model, o, z, 6000, true, &oracle);
      ASSERT_FALSE(HasFailure()) << urdf << " z " << z;
    }
  }
  EXPECT_GE(by_interference, 2) << "interference should bound r_S3 somewhere";
  EXPECT_GE(audited, 100000);
}

TEST(CertifiedAudit, ToolRobotInterferenceBoundsTheDisk) {
  long long audited = 0;
  const RobotModel model = test::RobotWithTool();
  const WorkingMode mode = ParseWorkingMode("out");
  PointwiseOracle oracle(model, mode);
  int by_interference = 0;
  for (double z : {0.9, 1.0, 1.1}) {
    const SliceSearchOptions o = AuditOptions(mode);
    by_interference += SearchSlice(model, z, o).s3.limit == LimitKind::kInterference;
    audited += AuditSlice(model, o, z, 12000, true, &oracle);
    ASSERT_FALSE(HasFailure()) << "z " << z;
  }
  EXPECT_GE(by_interference, 2) << "the tool should bound r_S3 by interference";
  EXPECT_GE(audited, kToolPoses);
}

// The two cases measured before the certified search (issue 12): each radius excluded a failing pose.
TEST(CertifiedRegression, MixedBranchS2DiskExcludesTheGainSingularPose) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  SliceSearchOptions o;
  o.mode = ParseWorkingMode("out,in,out");
  o.include_s3 = false;
  const SliceResult s = SearchSlice(model, 0.9718, o);
  const PlatformPose bad{DegToRad(26.9836), DegToRad(2.5389), 0.9718};
  PointwiseOracle oracle(model, o.mode);
  ASSERT_FALSE(oracle.Holds(ConstraintLevel::kS2, bad, s.s2_at_centre > 0 ? 1 : -1));
  EXPECT_LT(s.s2.radius_rad, std::hypot(bad.alpha_rad, bad.beta_rad));
  EXPECT_LE(s.s2.upper_rad - s.s2.radius_rad, o.tolerance_rad);
}

TEST(CertifiedRegression, LowBranchOutS1DiskExcludesTheUnreachablePose) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  SliceSearchOptions o;
  o.include_s3 = false;
  const SliceResult s = SearchSlice(model, 0.2867, o);
  const PlatformPose bad{DegToRad(-37.0262), DegToRad(-8.5482), 0.2867};
  ASSERT_FALSE(SolvePose(model, bad, o.mode).reachable);
  EXPECT_LT(s.s1.radius_rad, std::hypot(bad.alpha_rad, bad.beta_rad));
  EXPECT_LE(s.s1.upper_rad - s.s1.radius_rad, o.tolerance_rad);
}

// --- the heave continuum ---------------------------------------------------------------------------

TEST(HeaveBounds, RatesPerMetreBoundFiniteDifferences) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const WorkingMode mode = ParseWorkingMode("out");
  test::PoseSampler sampler(11, 25, 0.5, 1.3);
  const std::array<double, kNumBodies> reach{};
  const double eps = 1e-6;
  int checked = 0;
  for (int k = 0; k < 4000; ++k) {
    // The first 800 poses are degenerate: level, alpha = 0, beta = 0, alpha = beta and tilts of 1e-6 deg.
    PlatformPose x = sampler.Next();
    if (k < 800) {
      const double tiny = DegToRad(1e-6);
      const int kind = k % 5;
      if (kind == 0) x.alpha_rad = x.beta_rad = 0;
      if (kind == 1) x.alpha_rad = 0;
      if (kind == 2) x.beta_rad = 0;
      if (kind == 3) x.beta_rad = x.alpha_rad;
      if (kind == 4) x = {tiny * (k % 2 ? 1 : -1), tiny, x.z_m};
    }
    const PoseSolution a = SolvePose(model, {x.alpha_rad, x.beta_rad, x.z_m - eps}, mode);
    const PoseSolution b = SolvePose(model, {x.alpha_rad, x.beta_rad, x.z_m + eps}, mode);
    const PoseSolution c = SolvePose(model, x, mode);
    if (!a.reachable || !b.reachable || !c.reachable) continue;
    double knee_sine = HUGE_VAL;
    for (int i = 0; i < 3; ++i) {
      for (const PoseSolution* s : {&a, &b}) {
        knee_sine = std::min(knee_sine, KneeSine(model, s->legs[i].distance_m));
      }
    }
    const MotionRates w = HeaveMotionRates(model, knee_sine, reach);
    for (int i = 0; i < 3; ++i) {
      const double ball_rate = (b.legs[i].p_BoPi_B - a.legs[i].p_BoPi_B).norm() / (2 * eps);
      EXPECT_LE(ball_rate, w.ball_speed_m * (1 + 1e-6));
      EXPECT_NEAR(ball_rate, 1.0, 1e-6);  // a pure translation along Z
      EXPECT_LE(std::abs(b.legs[i].theta_rad - a.legs[i].theta_rad) / (2 * eps), w.theta_rate * (1 + 1e-6));
      EXPECT_LE(std::abs(b.legs[i].phi_rad - a.legs[i].phi_rad) / (2 * eps), w.phi_rate * (1 + 1e-6));
    }
    EXPECT_NEAR(a.gamma_rad, b.gamma_rad, 1e-15);  // yaw does not depend on z
    ++checked;
  }
  EXPECT_GT(checked, 3000);
}

TEST(HeaveProofs, CylinderHoldsBetweenTheSlices) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  SliceSearchOptions o = AuditOptions(ParseWorkingMode("out"));
  const PlatformSpeedTable speeds(model);
  std::vector<double> z, r;
  for (double zk = 0.55; zk <= 0.6101; zk += 0.01) {
    z.push_back(zk);
    r.push_back(SearchSlice(model, zk, o, &speeds).s3.radius_rad);
  }
  const std::optional<SwzCylinder> found = LargestVolumeCylinder(z, r);
  ASSERT_TRUE(found);
  const CertifiedCylinder c = CertifyCylinder(model, o, &speeds, ConstraintLevel::kS3, z, *found, 2);
  EXPECT_EQ(c.intervals, found->last - found->first);
  EXPECT_LE(c.cylinder.radius_rad, found->radius_rad);
  EXPECT_GT(c.cylinder.radius_rad, 0.8 * found->radius_rad);
  // Poses at heaves between the slices, inside the proven radius, hold.
  PointwiseOracle oracle(model, o.mode);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  const PoseSolution centre = SolvePose(model, {0, 0, 0.58}, o.mode);
  const double sign = GainSingularity(model, centre) > 0 ? 1 : -1;
  for (int k = 0; k < 20000; ++k) {
    const double w = 2 * kPi * unit(rng);
    const double t = c.cylinder.radius_rad * (k % 2 ? std::sqrt(unit(rng)) : 1 - 1e-4 * unit(rng));
    const PlatformPose x{t * std::cos(w), t * std::sin(w),
                         c.cylinder.z_min_m + unit(rng) * c.cylinder.height_m()};
    ASSERT_TRUE(oracle.Holds(ConstraintLevel::kS3, x, sign))
        << x.alpha_rad << " " << x.beta_rad << " " << x.z_m;
  }
}

TEST(HeaveProofs, ProvenSegmentsHoldAndFailingOnesAreCaught) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  PoseCheckOptions check;
  const PlatformSpeedTable speeds(model);
  PoseEvaluator evaluator(model, check, &speeds);
  PointwiseOracle oracle(model, check.mode);
  const double sign = GainSingularity(model, SolvePose(model, {0, 0, 0.8}, check.mode)) > 0 ? 1 : -1;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> tilt(-DegToRad(22), DegToRad(22)), heave(0.65, 1.0), unit(0, 1);
  int proven = 0, unsafe = 0;
  for (int k = 0; k < 60; ++k) {
    const PlatformPose a{tilt(rng), tilt(rng), heave(rng)}, b{tilt(rng), tilt(rng), heave(rng)};
    const SegmentProof p = ProveSegment(evaluator, ConstraintLevel::kS3, a, b);
    if (p.outcome == SegmentProof::Outcome::kProvenSafe) {
      ++proven;
      for (int j = 0; j < 400; ++j) {
        const double s = unit(rng);
        const PlatformPose x{a.alpha_rad + s * (b.alpha_rad - a.alpha_rad),
                             a.beta_rad + s * (b.beta_rad - a.beta_rad), a.z_m + s * (b.z_m - a.z_m)};
        ASSERT_TRUE(oracle.Holds(ConstraintLevel::kS3, x, sign))
            << "proven segment " << k << " fails at " << s;
      }
    } else if (p.outcome == SegmentProof::Outcome::kUnsafe) {
      ++unsafe;
      EXPECT_FALSE(oracle.Holds(ConstraintLevel::kS3, p.pose, sign))
          << "the failure named holds, segment " << k;
    }
  }
  EXPECT_GE(proven, 10);
  EXPECT_GE(unsafe, 5);
}

// --- independent checks of single pieces -----------------------------------------------------------

TEST(IndependentMargins, BallTiltFromKneeBallAndSocketPositions) {
  // The ball joint's tilt from positions only: the stud runs along the passive link (knee to ball
  // centre) and the socket's axis turns with the platform. Not the code's joint angles.
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const WorkingMode mode = ParseWorkingMode("out");
  test::PoseSampler sampler(3, 30, 0.5, 1.3);
  int checked = 0;
  for (int k = 0; k < 3000; ++k) {
    const PoseSolution s = SolvePose(model, sampler.Next(), mode);
    if (!s.reachable) continue;
    const auto joints = JointLimitStates(model, s, BodyPoses(model, s));
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d link = (s.legs[i].p_BoPi_B - s.legs[i].p_BoAi_B).normalized();
      const Eigen::Vector3d socket = s.R_BP * model.legs[i].X_PlatformSocket.linear().col(2);
      const double tilt = std::acos(std::clamp(link.dot(socket), -1.0, 1.0));
      const JointLimitState& ball = joints[6 + i];
      EXPECT_NEAR(ball.value_rad, tilt, 1e-7) << "leg " << i;
      EXPECT_NEAR(ball.margin_rad, model.legs[i].ball_max_tilt_rad - tilt, 1e-7) << "leg " << i;
    }
    ++checked;
  }
  EXPECT_GT(checked, 2000);
}

TEST(IndependentMargins, PathBetweenSlicesUsesTheSmallerRadius) {
  // Radii 10, 5, 10 deg at z = 0, 0.1, 0.2 m: between the first two slices 5 deg counts.
  SwzTable t;
  t.z_m = {0.0, 0.1, 0.2};
  t.radius_rad = {DegToRad(10), DegToRad(5), DegToRad(10)};
  EXPECT_FALSE(SegmentInsideTable(t, {DegToRad(7), 0, 0.02}, {DegToRad(7), 0, 0.08}).inside);
  EXPECT_FALSE(SegmentInsideTable(t, {0, DegToRad(7), 0.12}, {0, DegToRad(-7), 0.18}).inside);
  EXPECT_TRUE(SegmentInsideTable(t, {DegToRad(4), 0, 0.02}, {0, DegToRad(4), 0.18}).inside);
  EXPECT_TRUE(SegmentInsideTable(t, {DegToRad(9), 0, 0.0}, {DegToRad(9), 0, 0.0}).inside);
}

}  // namespace
}  // namespace swz
