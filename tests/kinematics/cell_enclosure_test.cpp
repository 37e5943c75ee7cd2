// SPDX-License-Identifier: BSD-3-Clause
// The cell enclosures behind the whole-cell proofs (kinematics/cell_enclosure.h) contain the functions'
// values at every pose of the cell: cos(alpha) + cos(beta), each leg's d^2, S2 and the joints' limit
// functions, recomputed at sampled poses (corners, edges, random interior points) by the point code
// (SolvePose, GainSingularity, JointLimitStates), for all 8 working modes, at random cells and at
// degenerate ones (cells at the centre, on the axes alpha = 0 and beta = 0, tilts of 1e-6 deg, heave
// ranges of zero width, cells one ulp wide), and cells scaled in tilt with heave (PoseCell::scale_per_m,
// the block cover's cells that follow a moving boundary). A cell proven at S1, S2 or its joints has every
// sampled pose reachable, of the asked S2 sign and inside its limits. The enclosures are also tight (a small
// cell's enclosure is small), so that a vacuous [-inf, inf] cannot pass.
#include "kinematics/cell_enclosure.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "pose_cells.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/joint_limits.h"
#include "swz/link_poses.h"
#include "swz/robot_loader.h"
#include "swz/singularity.h"
#include "test_robots.h"

namespace swz::kinematics {
namespace {

using test::AllWorkingModes;
using test::CellCase;
using test::Cells;
using test::IzmirFromUrdf;
using test::IzmirInCode;
using test::Samples;
using test::SourcePath;

/// v lies in x, allowing the point code's own rounding (relative 1e-10 of the larger magnitude).
::testing::AssertionResult Encloses(const Interval& x, double v, const char* what) {
  const double slack = 1e-10 * std::max({std::abs(x.lo), std::abs(x.hi), std::abs(v)}) + 1e-300;
  if (x.lo - slack <= v && v <= x.hi + slack) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << what << " = " << v << " outside [" << x.lo << ", " << x.hi << "]";
}

/// The point value of a joint's limit function (cell_enclosure.h): cos(q - c) - cos(h) for a limited
/// revolute joint, cos(tilt) - cos(max tilt) for a ball joint; +inf without limits.
double JointFunction(const JointLimitState& j) {
  if (j.kind == JointKind::kBall) {
    return j.upper_rad < kPi ? std::cos(j.value_rad) - std::cos(j.upper_rad) : HUGE_VAL;
  }
  if (!(j.upper_rad - j.lower_rad < 2 * kPi)) return HUGE_VAL;
  const double c = 0.5 * (j.lower_rad + j.upper_rad), h = 0.5 * (j.upper_rad - j.lower_rad);
  return std::cos(j.value_rad - c) - std::cos(h);
}

struct Counts {
  int cells = 0, s1 = 0, s2 = 0, joints = 0, poses = 0;
};

void CheckRobot(const RobotModel& model, unsigned seed, Counts* counts) {
  std::mt19937 rng(seed);
  for (const WorkingMode& mode : AllWorkingModes()) {
    const CellProver prover(model, mode, 0);
    for (const CellCase& cc : Cells(seed + 17, 150)) {
      const PoseCell& cell = cc.cell;
      // The reference sign: S2 at the cell's first corner when reachable (either sign is asked somewhere).
      const double t_first = cell.t.lo * (1 + cell.scale_per_m * (cell.z.lo - cell.z_ref_m));
      const PoseSolution first =
          SolvePose(model, {t_first * std::cos(cell.w.lo), t_first * std::sin(cell.w.lo), cell.z.lo}, mode);
      CellProofRequest request;
      request.s2 = true;
      request.joints = true;
      request.s2_sign = first.reachable && GainSingularity(model, first) < 0 ? -1 : 1;
      const CellProof proof = prover.Prove(cell, request);
      ++counts->cells;
      counts->s1 += proof.s1;
      counts->s2 += proof.s2;
      counts->joints += proof.joints;
      for (const PlatformPose& pose : Samples(cell, &rng)) {
        SCOPED_TRACE(::testing::Message()
                     << cc.kind << " cell t [" << cell.t.lo << ", " << cell.t.hi << "] w [" << cell.w.lo
                     << ", " << cell.w.hi << "] z [" << cell.z.lo << ", " << cell.z.hi << "] scale "
                     << cell.scale_per_m << " about " << cell.z_ref_m << ", pose " << pose.alpha_rad << ", "
                     << pose.beta_rad << ", " << pose.z_m);
        ++counts->poses;
        ASSERT_TRUE(Encloses(proof.cos_sum, std::cos(pose.alpha_rad) + std::cos(pose.beta_rad), "cos_sum"));
        if (!(proof.cos_sum.lo > 0)) continue;
        const PoseSolution s = SolvePose(model, pose, mode);
        for (int i = 0; i < 3; ++i) {
          const double d = s.legs[i].distance_m;
          ASSERT_TRUE(Encloses(proof.leg_distance_sq_m2[i], d * d, "d^2"));
        }
        if (!proof.s1) continue;
        ASSERT_TRUE(s.reachable);
        const double s2 = GainSingularity(model, s);
        ASSERT_TRUE(Encloses(proof.s2_m6, s2, "S2"));
        if (proof.s2) {
          ASSERT_GT(s2 * request.s2_sign, 0);
        }
        const auto joints = JointLimitStates(model, s, BodyPoses(model, s));
        for (int k = 0; k < kNumLimitedJoints; ++k) {
          const double f = JointFunction(joints[k]);
          if (f < HUGE_VAL) {
            ASSERT_TRUE(Encloses(proof.joint_margin[k], f, joints[k].name->c_str()));
          } else {
            ASSERT_EQ(proof.joint_margin[k].lo, HUGE_VAL);
          }
          if (proof.joints) {
            ASSERT_GT(joints[k].margin_rad, -1e-12) << *joints[k].name;
          }
        }
      }
    }
  }
}

// With a joint margin m (--joint-margin), a cell whose joints are proven has every limited joint at least
// m inside its range or cone at every sampled pose (JointLimitStates' margins); a margin that takes a
// whole range proves no cell; the margin costs cells (fewer proven than without it).
TEST(CellEnclosure, JointMarginProvesEveryJointThatFarInside) {
  const RobotModel model = LoadRobot(SourcePath("robots/3rrs_iztech.urdf"));
  const WorkingMode out{Branch::kOut, Branch::kOut, Branch::kOut};
  std::mt19937 rng(32);
  int proven_bare = 0;
  std::vector<int> proven(3, 0);
  const std::vector<double> margins_rad = {DegToRad(1.0), DegToRad(3.0), DegToRad(89.0)};
  const CellProver bare(model, out, 0);
  for (const CellCase& cc : Cells(32, 400)) {
    CellProofRequest request;
    request.joints = true;
    proven_bare += bare.Prove(cc.cell, request).joints;
    for (size_t m = 0; m < margins_rad.size(); ++m) {
      const CellProof proof = CellProver(model, out, margins_rad[m]).Prove(cc.cell, request);
      if (!proof.joints) continue;
      ++proven[m];
      for (const PlatformPose& pose : Samples(cc.cell, &rng)) {
        const PoseSolution s = SolvePose(model, pose, out);
        ASSERT_TRUE(s.reachable);
        for (const JointLimitState& j : JointLimitStates(model, s, BodyPoses(model, s))) {
          if (JointFunction(j) == HUGE_VAL) continue;  // no limit to keep a margin from
          ASSERT_GE(j.margin_rad, margins_rad[m] - 1e-12)
              << *j.name << " at " << pose.alpha_rad << ", " << pose.beta_rad << ", " << pose.z_m;
        }
      }
    }
  }
  std::printf("joints proven over %d cells bare, %d at 1 deg, %d at 3 deg, %d at 89 deg\n", proven_bare,
              proven[0], proven[1], proven[2]);
  EXPECT_GT(proven[1], 0);
  EXPECT_LT(proven[0], proven_bare);
  EXPECT_LT(proven[1], proven[0]);
  EXPECT_EQ(proven[2], 0);  // wider than the passive joints' half-ranges
}

TEST(CellEnclosure, ContainsEveryFunctionAtSampledPosesOfRandomAndDegenerateCells) {
  Counts counts;
  CheckRobot(IzmirFromUrdf(), 1, &counts);
  CheckRobot(LoadRobot(SourcePath("robots/3rrs_iztech.urdf")), 2, &counts);  // with the SRDF's ball cones
  CheckRobot(IzmirInCode(0.3), 3, &counts);                                  // legs turned, no limits
  // The cases reach every branch of the proofs: cells proven and not, at every level.
  EXPECT_GT(counts.s1, counts.cells / 10);
  EXPECT_LT(counts.s1, counts.cells);
  EXPECT_GT(counts.s2, counts.cells / 20);
  EXPECT_GT(counts.joints, counts.cells / 50);
  EXPECT_LT(counts.joints, counts.s1);
  RecordProperty("poses", counts.poses);
}

// The ball cones over a cell are enclosed turning the passive link about the leg-plane normal; the point
// check turns it about the URDF's axis. A passive axis 5e-7 rad off the normal (within the loader's 1e-6
// rad) is snapped to the normal at load, so the enclosures contain the point values of the same function
// (without the snap the one-ulp cells' tight enclosures miss the tilt by about 5e-7 rad).
TEST(CellEnclosure, APassiveAxisOffTheLegNormalIsTheFunctionTheEnclosuresBound) {
  std::ifstream in(SourcePath("robots/3rrs_iztech.urdf"));
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  const std::string joint = "<joint name=\"leg1_passive_joint\"";
  const size_t at = urdf.find("<axis xyz=\"0 -1 0\"/>", urdf.find(joint));
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, std::string("<axis xyz=\"0 -1 0\"/>").size(), "<axis xyz=\"0 -1 5e-7\"/>");
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "axis_off_normal";
  std::filesystem::create_directories(dir);
  const std::filesystem::path urdf_path = dir / "3rrs_iztech.urdf";
  std::ofstream(urdf_path) << urdf;
  // The meshes' package:// paths do not matter: the box robot has none.
  const RobotModel model = LoadRobot(urdf_path.string(), SourcePath("robots/3rrs_iztech.srdf"));
  const LegModel& leg = model.legs[0];
  const Eigen::Vector3d axis_B =
      (leg.active.X_ParentJoint * leg.passive.X_ParentJoint).linear() * leg.passive.axis_J;
  EXPECT_LT(axis_B.cross(leg.normal_B()).norm(), 1e-15);  // snapped to the leg normal
  Counts counts;
  CheckRobot(model, 5, &counts);
  EXPECT_GT(counts.joints, counts.cells / 50);
}

/// The shipped box robot (robots/3rrs_iztech.urdf, its SRDF) with each edit {text, replacement, the text
/// after which the first `text` is replaced} applied, written to a temporary directory and loaded.
RobotModel EditedIztech(const std::string& dir_name, const std::vector<std::array<std::string, 3>>& edits) {
  std::ifstream in(SourcePath("robots/3rrs_iztech.urdf"));
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  for (const auto& [from, to, after] : edits) {
    const size_t at = urdf.find(from, urdf.find(after));
    EXPECT_NE(at, std::string::npos) << from << " after " << after;
    if (at == std::string::npos) continue;
    urdf.replace(at, from.size(), to);
  }
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / dir_name;
  std::filesystem::create_directories(dir);
  const std::filesystem::path urdf_path = dir / "3rrs_iztech.urdf";
  std::ofstream(urdf_path) << urdf;
  return LoadRobot(urdf_path.string(), SourcePath("robots/3rrs_iztech.srdf"));
}

// One leg-geometry representation (issue 31): legs that differ by about 5e-7 m in b, l, r, a and the
// socket height and by 5e-7 rad in azimuth (all within the loader's 1e-6) are rewritten at load onto the
// symmetric robot of the averages. The pose SolvePose finds then closes the loop through the legs' own
// transforms (the URDF chain, LegBallPose and BodyPoses) to rounding, and every cell enclosure contains
// the point values (without the rewrite the chain misses the sockets by about 5e-7 m, and the one-ulp
// cells' enclosures miss the ball cones' tilt).
TEST(CellEnclosure, LegsThatDifferWithinTheLoadersToleranceAreOneRobot) {
  const RobotModel model = EditedIztech(
      "legs_differ",
      {{{"<origin xyz=\"-0.275 0.476313972081441 0\" rpy=\"0 -0.5884345237559726 2.0943951023931953\"/>",
         "<origin xyz=\"-0.2750004881571681 0.4763142675939586 0\" rpy=\"0 -0.5884345237559726 "
         "2.0943956023931953\"/>",
         "<joint name=\"leg2_active_joint\""},  // b + 5e-7 m, azimuth + 5e-7 rad
        {"<origin xyz=\"0.7 0 0\"", "<origin xyz=\"0.7000005 0 0\"", "<joint name=\"leg2_passive_joint\""},
        {"<origin xyz=\"0.775 0 0\"", "<origin xyz=\"0.7749995 0 0\"", "<joint name=\"leg3_ball_joint\""},
        {"<origin xyz=\"-0.275 -0.476313972081441 0\"",
         "<origin xyz=\"-0.27499980000000024 -0.4763136256712796 0\"",
         "<joint name=\"platform_socket3_joint\""},  // a - 4e-7 m
        {"<origin xyz=\"0.55 0 0\"", "<origin xyz=\"0.55 0 5e-7\"",
         "<joint name=\"platform_socket1_joint\""}}});
  EXPECT_EQ(LegGeometryMismatch(model), "");
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> tilt(-0.5, 0.5), heave(0.6, 1.2);
  int solved = 0;
  double worst_m = 0;
  for (const WorkingMode& mode : AllWorkingModes()) {
    for (int k = 0; k < 200; ++k) {
      const PoseSolution s = SolvePose(model, {tilt(rng), tilt(rng), heave(rng)}, mode);
      if (!s.reachable) continue;
      ++solved;
      const auto X = BodyPoses(model, s);
      for (int i = 0; i < 3; ++i) {
        const Eigen::Isometry3d X_B_Ball =
            LegBallPose(model, i, s.legs[i].q_active_rad, s.legs[i].q_passive_rad);
        const Eigen::Vector3d socket_B =
            X[static_cast<int>(BodyId::kPlatform)] * model.legs[i].X_PlatformSocket.translation();
        const Eigen::Vector3d knee_B = X[static_cast<int>(PassiveBody(i))].translation();
        worst_m = std::max({worst_m, (X_B_Ball.translation() - socket_B).norm(),
                            (X_B_Ball.translation() - s.legs[i].p_BoPi_B).norm(),
                            (knee_B - s.legs[i].p_BoAi_B).norm()});
      }
    }
  }
  EXPECT_GT(solved, 800);
  EXPECT_LT(worst_m, 1e-12);
  Counts counts;
  CheckRobot(model, 9, &counts);
  EXPECT_GT(counts.joints, counts.cells / 50);
}

// The shipped robots' legs equal to rounding are kept as written, and a robot built in code is already
// the symmetric robot; a model edited in code so that its stored averages and its legs' transforms
// describe different robots is refused where it enters the prover, naming what differs.
TEST(CellEnclosure, AModelWhoseAveragesAndLegsDifferIsRefused) {
  for (const char* urdf : {"robots/3rrs_iztech.urdf", "robots/3rrs_iztech_mesh.urdf"}) {
    EXPECT_EQ(LegGeometryMismatch(LoadRobot(SourcePath(urdf))), "") << urdf;
  }
  for (const double psi : {0.0, 0.3, -2.0, 7.0}) EXPECT_EQ(LegGeometryMismatch(IzmirInCode(psi)), "") << psi;
  const WorkingMode out{Branch::kOut, Branch::kOut, Branch::kOut};
  const RobotModel good = IzmirInCode(0.3);
  EXPECT_NO_THROW({ const CellProver prover(good, out, 0); });
  const auto refused = [&](const RobotModel& model, const std::string& what) {
    try {
      const CellProver prover(model, out, 0);
    } catch (const LogicError& e) {
      return std::string(e.what()).find(what) != std::string::npos
                 ? ::testing::AssertionSuccess()
                 : ::testing::AssertionFailure() << "message " << e.what() << " does not name " << what;
    }
    return ::testing::AssertionFailure() << "accepted, expected refused for " << what;
  };
  RobotModel longer = good;
  longer.active_length_m += 1e-9;  // the stored l, not the knees
  EXPECT_TRUE(refused(longer, "the knee is 0.69999999999999996 m from the active joint"));
  RobotModel raised = good;
  for (LegModel& leg : raised.legs) leg.X_PlatformSocket.translation().z() += 1e-9;  // not the stored h_p
  EXPECT_TRUE(refused(raised, "the socket is"));
  RobotModel moved = good;
  moved.legs[2].p_BoBi_B.x() += 1e-9;  // not the active joint's origin
  EXPECT_TRUE(refused(moved, "leg 3 ('leg3_active_joint'): p_BoBi_B"));
  RobotModel turned = good;
  turned.legs[1].SetAzimuth(turned.legs[1].azimuth_rad() + 1e-9);
  EXPECT_TRUE(refused(turned, "leg 2 ('leg2_active_joint'): azimuth"));
  RobotModel same = good;
  same.legs[2].SetAzimuth(same.legs[1].azimuth_rad());
  EXPECT_TRUE(refused(same, "another leg's"));
  // Within rounding (1e-12 of the robot's size) is one robot.
  RobotModel rounded = good;
  rounded.active_length_m = std::nextafter(rounded.active_length_m, 1.0);
  EXPECT_NO_THROW({ const CellProver prover(rounded, out, 0); });
}

// ---- The ball test's stud constants and their rounding (kStudRoundingErr) ------------------------------

using LD = long double;
using Vec3L = Eigen::Matrix<LD, 3, 1>;
using Mat3L = Eigen::Matrix<LD, 3, 3>;

/// A rotation far from the axes: every entry a rounded irrational.
Eigen::Matrix3d AwkwardRotation(std::mt19937_64* rng) {
  std::uniform_real_distribution<double> unit(-1, 1);
  const Eigen::Vector3d axis = Eigen::Vector3d(unit(*rng), unit(*rng), unit(*rng)).normalized();
  return Eigen::AngleAxisd(3 * unit(*rng), axis).toRotationMatrix();
}

/// The shipped robot with its ball and socket frames turned awkwardly (their +Z axes: the stud and the
/// socket directions; their origins, what LegGeometryMismatch checks, unchanged).
RobotModel AwkwardBalls(std::mt19937_64* rng) {
  static const RobotModel shipped = LoadRobot(SourcePath("robots/3rrs_iztech.urdf"));
  RobotModel m = shipped;
  for (LegModel& leg : m.legs) {
    leg.X_PassiveBall.linear() = AwkwardRotation(rng);
    leg.X_PlatformSocket.linear() = AwkwardRotation(rng);
  }
  return m;
}

/// The stud at q = 0 in leg-plane coordinates (radial, z, normal), in long double from the model's doubles.
Vec3L StudAtZero(const LegModel& leg) {
  const Mat3L R =
      leg.active.X_ParentJoint.linear().cast<LD>() * leg.passive.X_ParentJoint.linear().cast<LD>();
  const Vec3L stud = R * leg.X_PassiveBall.linear().col(2).cast<LD>();
  const LD psi = leg.azimuth_rad();
  const Vec3L u(std::cos(psi), std::sin(psi), 0), n(-std::sin(psi), std::cos(psi), 0);
  return Vec3L(u.dot(stud), stud.z(), n.dot(stud));
}

/// The same as CellProver's constructor computes it, in double.
Eigen::Vector3d RoundedStudAtZero(const LegModel& leg) {
  const Eigen::Vector3d stud = leg.active.X_ParentJoint.linear() * leg.passive.X_ParentJoint.linear() *
                               leg.X_PassiveBall.linear().col(2);
  return {leg.radial_B().dot(stud), stud.z(), leg.normal_B().dot(stud)};
}

/// cos(tilt) of leg i's ball at the pose, every operation in long double: the stud turned with the
/// passive link in its leg plane (the loader's axes are +-n) against the socket turned with the platform.
/// With `rounded_stud`, from the stud constants the prover holds (RoundedStudAtZero) instead of exact ones.
LD ExactBallCosine(const RobotModel& m, const PlatformPose& pose, const WorkingMode& mode, int i,
                   bool rounded_stud = false) {
  const LD ca = std::cos(static_cast<LD>(pose.alpha_rad)), sa = std::sin(static_cast<LD>(pose.alpha_rad));
  const LD cb = std::cos(static_cast<LD>(pose.beta_rad)), sb = std::sin(static_cast<LD>(pose.beta_rad));
  const LD t = -sa * sb / (ca + cb), cg = 1 / std::sqrt(1 + t * t), sg = t * cg;
  Mat3L M, Rz;
  M << ca, 0, sa, sb * sa, cb, -sb * ca, -cb * sa, sb, cb * ca;
  Rz << cg, -sg, 0, sg, cg, 0, 0, 0, 1;
  const Mat3L R = Rz * M;
  Vec3L p(0, 0, pose.z_m);
  std::array<Vec3L, 3> s;
  for (int k = 0; k < 3; ++k) {
    s[k] = R * m.legs[k].X_PlatformSocket.translation().cast<LD>();
    const LD psi = m.legs[k].azimuth_rad();
    const Vec3L n(-std::sin(psi), std::cos(psi), 0);
    p -= (LD(2) / 3) * n * n.dot(s[k]);
  }
  p.z() = pose.z_m;
  const LegModel& leg = m.legs[i];
  const LD psi = leg.azimuth_rad();
  const Vec3L u(std::cos(psi), std::sin(psi), 0), n(-std::sin(psi), std::cos(psi), 0);
  const Vec3L p_i = p + s[i];
  const LD dr = u.dot(p_i) - static_cast<LD>(m.base_radius_m);
  const LD dz = p_i.z() - static_cast<LD>(m.base_joint_height_m);
  const LD d = std::sqrt(dr * dr + dz * dz);
  const LD l = m.active_length_m, r = m.passive_length_m;
  const LD cos_delta = (l * l + d * d - r * r) / (2 * l * d);
  const LD sin_delta = std::sqrt(1 - cos_delta * cos_delta) * (mode[i] == Branch::kOut ? -1 : 1);
  const LD knee_r = l * (cos_delta * dr / d - sin_delta * dz / d),
           knee_z = l * (sin_delta * dr / d + cos_delta * dz / d);
  const LD phi = std::atan2(dz - knee_z, dr - knee_r);
  const LD turn = phi - (static_cast<LD>(leg.theta_at_zero_rad) + leg.phi_rel_at_zero_rad);
  const Vec3L stud0 = rounded_stud ? Vec3L(RoundedStudAtZero(leg).cast<LD>()) : StudAtZero(leg);
  const LD stud_r = std::cos(turn) * stud0[0] - std::sin(turn) * stud0[1];
  const LD stud_z = std::sin(turn) * stud0[0] + std::cos(turn) * stud0[1];
  const Vec3L stud = stud_r * u + stud0[2] * n + stud_z * Vec3L::UnitZ();
  const Vec3L socket = R * leg.X_PlatformSocket.linear().col(2).cast<LD>();
  return stud.dot(socket);
}

TEST(CellEnclosure, TheStudConstantsRoundWithinTheirAllowance) {
  // CellProver's stud constants are rounded products (cell_enclosure.cpp): against long double, for
  // robots whose ball frames are turned awkwardly, each within 12 DBL_EPSILON and their dot with any unit
  // vector within kStudRoundingErr; and not exact (the allowance is needed).
  std::mt19937_64 rng(5);
  double worst = 0, worst_dot = 0;
  for (int k = 0; k < 300; ++k) {
    const RobotModel m = AwkwardBalls(&rng);
    for (const LegModel& leg : m.legs) {
      const Eigen::Vector3d rounded = RoundedStudAtZero(leg);
      const Vec3L exact = StudAtZero(leg);
      for (int j = 0; j < 3; ++j) {
        worst = std::max(worst, static_cast<double>(std::abs(rounded[j] - exact[j])) / DBL_EPSILON);
      }
      const Vec3L socket = AwkwardRotation(&rng).col(0).cast<LD>();
      worst_dot =
          std::max(worst_dot, static_cast<double>(std::abs((rounded.cast<LD>() - exact).dot(socket))));
    }
  }
  EXPECT_GT(worst, 0.25);  // some coordinate is rounded by a quarter of an ulp of 1 or more
  EXPECT_LE(worst, 12);
  EXPECT_LE(worst_dot, kStudRoundingErr);
  EXPECT_GT(worst_dot, 0);
}

TEST(CellEnclosure, ABallMarginAtZeroIsEnclosedWithTheStudsRounding) {
  // Point cells (zero width) of robots with awkward ball frames, each ball's cone set to its exact tilt
  // at the pose, so that the exact margin stud . socket - cos(max tilt) is within an ulp of 0. Its
  // enclosure must hold the long-double value (no slack), and the value for every stud within
  // kStudRoundingErr of the constants the prover holds: the exact stud is known to it only so far. The
  // form's other error terms (rigorous bounds on its own roundings, 16 to 235 DBL_EPSILON here) are 6 to
  // 90 times the margin's actual rounding (at most 2.5 DBL_EPSILON), so the first check passes even without
  // the stud's term; the second fails without it (cell_enclosure.cpp, m.err += kStudRoundingErr dropped).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  const WorkingMode out{Branch::kOut, Branch::kOut, Branch::kOut};
  int cells = 0;
  for (int k = 0; k < 400; ++k) {
    RobotModel m = AwkwardBalls(&rng);
    const double t = DegToRad(15) * (1 + unit(rng)), w = kPi * unit(rng), z = 0.9 + 0.1 * unit(rng);
    const PlatformPose pose{t * std::cos(w), t * std::sin(w), z};
    std::array<LD, 3> cosine{};
    for (int i = 0; i < 3; ++i) {
      cosine[i] = ExactBallCosine(m, pose, out, i);
      m.legs[i].ball_max_tilt_rad = static_cast<double>(std::acos(cosine[i]));
    }
    if (k == 0) {  // the long-double function is the point code's (JointLimitStates)
      const PoseSolution s = SolvePose(m, pose, out);
      ASSERT_TRUE(s.reachable);
      const auto joints = JointLimitStates(m, s, BodyPoses(m, s));
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(std::cos(joints[6 + i].value_rad), static_cast<double>(cosine[i]), 1e-12);
      }
    }
    const CellProver prover(m, out, 0);
    PoseCell cell;
    cell.t = Interval(t);
    cell.w = Interval(w);
    cell.z = Interval(z);
    CellProofRequest request;
    request.joints = true;
    const CellProof proof = prover.Prove(cell, request);
    if (!proof.s1) continue;
    for (int i = 0; i < 3; ++i) {
      const LD cos_max = std::cos(static_cast<LD>(m.legs[i].ball_max_tilt_rad));
      const LD exact = cosine[i] - cos_max;
      const LD held = ExactBallCosine(m, pose, out, i, true) - cos_max;  // the prover's stud, exactly turned
      const Interval& e = proof.joint_margin[6 + i];
      ++cells;
      ASSERT_TRUE(e.lo <= exact && exact <= e.hi)
          << "exact " << static_cast<double>(exact) << " outside [" << e.lo << ", " << e.hi << "]";
      ASSERT_TRUE(e.lo <= held - kStudRoundingErr && held + kStudRoundingErr <= e.hi)
          << "the margin " << static_cast<double>(held) << " +- kStudRoundingErr is not inside [" << e.lo
          << ", " << e.hi << "]";
    }
  }
  EXPECT_GT(cells, 900);
}

TEST(CellEnclosure, SmallCellsHaveSmallEnclosures) {
  const RobotModel model = LoadRobot(SourcePath("robots/3rrs_iztech.urdf"));
  const CellProver prover(model, {Branch::kOut, Branch::kOut, Branch::kOut}, 0);
  CellProofRequest request;
  request.s2 = true;
  request.joints = true;
  request.s2_sign = -1;  // S2 at the centre of this robot's working mode out at z = 0.9 m
  for (const double size : {1e-3, 1e-5}) {
    const double t = DegToRad(10), w = 0.7;
    const CellProof proof =
        prover.Prove({Interval(t, t + size), Interval(w, w + size), Interval(0.9)}, request);
    ASSERT_TRUE(proof.s1);
    ASSERT_TRUE(proof.s2);
    ASSERT_TRUE(proof.joints);
    // d^2 moves at about 2 d V < 3 m^2/rad: the enclosure is within a few times the cell's reach.
    for (const Interval& d_sq : proof.leg_distance_sq_m2) EXPECT_LT(d_sq.hi - d_sq.lo, 10 * size);
    EXPECT_LT(proof.s2_m6.hi - proof.s2_m6.lo, 0.01 * std::abs(proof.s2_m6.lo));
  }
}

/// The first tilt along alpha (beta = 0) at heave z, from 20 deg up by `step_deg`, where some leg is out
/// of reach or some joint beyond its limit (0 when none below 60 deg).
double FirstFailureAlongAlpha(const RobotModel& model, const WorkingMode& mode, double z, double step_deg) {
  for (double t = DegToRad(20); t < DegToRad(60); t += DegToRad(step_deg)) {
    const PoseSolution s = SolvePose(model, {t, 0, z}, mode);
    const auto joints = JointLimitStates(model, s, BodyPoses(model, s));
    if (!s.reachable ||
        std::any_of(joints.begin(), joints.end(), [](const auto& j) { return j.margin_rad < 0; })) {
      return t;
    }
  }
  return 0;
}

/// The default robot in working mode out, with its joints' proofs asked: its ball cones bound r_s3.
class BallConeBoundary : public ::testing::Test {
 protected:
  BallConeBoundary() { request.joints = true; }
  const RobotModel model = LoadRobot(SourcePath("robots/3rrs_iztech.urdf"));
  const WorkingMode out{Branch::kOut, Branch::kOut, Branch::kOut};
  const CellProver prover{model, out, 0};
  CellProofRequest request;
};

TEST_F(BallConeBoundary, CellsAcrossABoundaryAreNotProven) {
  // Along alpha at z = 0.9 m the ball cone of a socket fails between 24 and 40 deg (r_s3 = 24.87 deg).
  const double z = 0.9, t_fail = FirstFailureAlongAlpha(model, out, z, 0.01);
  ASSERT_GT(t_fail, 0);
  const CellProof across =
      prover.Prove({Interval(t_fail - 1e-4, t_fail + 1e-4), Interval(-1e-4, 1e-4), Interval(z)}, request);
  EXPECT_FALSE(across.s1 && across.joints);
  const CellProof inside =
      prover.Prove({Interval(t_fail - 2e-2, t_fail - 1e-2), Interval(-1e-3, 1e-3), Interval(z)}, request);
  EXPECT_TRUE(inside.s1 && inside.joints);
}

TEST_F(BallConeBoundary, ScaledCellFollowsABoundaryThatMovesWithHeave) {
  // The ball cone's boundary along alpha moves with heave (about 30 deg/m near z = 0.9 m). A thin cell
  // just inside it over 4 mm of heave is proven when scaled with the boundary, and not when left
  // unscaled: the heave coordinate carries the correlation between tilt and heave.
  const double z0 = 0.9, z1 = 0.904;
  const double t0 = FirstFailureAlongAlpha(model, out, z0, 1e-4),
               t1 = FirstFailureAlongAlpha(model, out, z1, 1e-4);
  ASSERT_GT(t0, 0);
  ASSERT_GT(std::abs(t1 - t0), DegToRad(0.05));  // the boundary moves by more than the cell is thick
  // The cell's tilts are referred to the end where the boundary is farther out, so that unscaled the cell
  // crosses it at the other end.
  const bool outward = t1 > t0;
  const double z_ref = outward ? z1 : z0, t_ref = outward ? t1 : t0, z_other = outward ? z0 : z1;
  const double scale = ((outward ? t0 : t1) / t_ref - 1) / (z_other - z_ref);
  const Interval tau(t_ref - DegToRad(0.03), t_ref - DegToRad(0.01));
  const CellProof scaled =
      prover.Prove({tau, Interval(-1e-4, 1e-4), Interval(z0, z1), scale, z_ref}, request);
  EXPECT_TRUE(scaled.s1 && scaled.joints);
  const CellProof unscaled = prover.Prove({tau, Interval(-1e-4, 1e-4), Interval(z0, z1)}, request);
  EXPECT_FALSE(unscaled.s1 && unscaled.joints);
  // Where the heave is what the unscaled cell lacks, its tightest constraint says so.
  EXPECT_GT(unscaled.heave_share, unscaled.tilt_share);
}

}  // namespace
}  // namespace swz::kinematics
