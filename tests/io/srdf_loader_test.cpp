// SPDX-License-Identifier: BSD-3-Clause
// Tests of the SRDF loader: the shipped collision list and ball cones, one inline SRDF (Drake style) per
// refusal with the one-line message matched by regex, the default SRDF path, and LoadRobot.
#include "swz/srdf_loader.h"
#include "swz/robot_loader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <unistd.h>

#include "input_error_matchers.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/kinematics.h"
#include "swz/link_poses.h"
#include "swz/robot_builder.h"
#include "swz/urdf_loader.h"

#ifndef SWZ_SOURCE_DIR
#error "SWZ_SOURCE_DIR must name the project source directory"
#endif

namespace swz {
namespace {

namespace fs = std::filesystem;

constexpr double kDeg = DegToRad(1.0);

const std::string kShippedUrdf = std::string(SWZ_SOURCE_DIR) + "/robots/3rrs_iztech.urdf";
const std::string kShippedSrdf = std::string(SWZ_SOURCE_DIR) + "/robots/3rrs_iztech.srdf";

using LinkPair = std::pair<std::string, std::string>;

LinkPair Sorted(const std::string& a, const std::string& b) {
  return a < b ? LinkPair{a, b} : LinkPair{b, a};
}

std::set<LinkPair> DisabledSet(const RobotModel& m) {
  std::set<LinkPair> out;
  for (const DisabledCollision& d : m.disabled_collisions) out.insert(Sorted(d.link1, d.link2));
  return out;
}

/// The pairs that touch by construction in robots/3rrs_iztech.urdf.
std::set<LinkPair> ExpectedShippedPairs() {
  std::set<LinkPair> out;
  for (int i = 1; i <= 3; ++i) {
    const std::string n = std::to_string(i);
    out.insert(Sorted("base_link", "leg" + n + "_active_link"));
    out.insert(Sorted("leg" + n + "_active_link", "leg" + n + "_passive_link"));
    out.insert(Sorted("leg" + n + "_passive_link", "platform_link"));
    out.insert(Sorted("leg" + n + "_passive_link", "platform_socket" + n));
  }
  return out;
}

using test::ThrowsInputError;

/// The shipped URDF alone (its joint names are known to the SRDF reader through source_path).
const RobotModel& ShippedUrdfOnly() {
  static const RobotModel model = LoadRobotModel(kShippedUrdf);
  return model;
}

RobotModel Apply(const std::string& srdf, RobotModel model = ShippedUrdfOnly()) {
  ApplySrdfFromString(srdf, "inline.srdf", &model);
  return model;
}

std::function<void()> Applying(const std::string& srdf, RobotModel model = ShippedUrdfOnly()) {
  return [srdf, model]() mutable { ApplySrdfFromString(srdf, "inline.srdf", &model); };
}

/// An SRDF whose first line is <robot ...> and whose elements follow one per line.
std::string Srdf(const std::string& body) {
  return "<robot name=\"3rrs_iztech\">\n" + body + "</robot>\n";
}

std::string Tilt(const std::string& joint, const std::string& value) {
  return "  <joint_property joint_name=\"" + joint + "\" property_name=\"ball_max_tilt\" value=\"" + value +
         "\"/>\n";
}

/// Oriented boxes overlap (touching counts): the separating axis test over the 15 candidate axes.
bool BoxesOverlap(const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& half_a, const Eigen::Isometry3d& X_BB,
                  const Eigen::Vector3d& half_b) {
  const Eigen::Matrix3d R = X_BA.linear().transpose() * X_BB.linear();  // B's axes in A
  const Eigen::Vector3d t = X_BA.linear().transpose() * (X_BB.translation() - X_BA.translation());
  const Eigen::Matrix3d absR = R.cwiseAbs().array() + 1e-12;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(t[i]) > half_a[i] + absR.row(i).dot(half_b)) return false;
  }
  for (int j = 0; j < 3; ++j) {
    if (std::abs(t.dot(R.col(j))) > absR.col(j).dot(half_a) + half_b[j]) return false;
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = half_a[i1] * absR(i2, j) + half_a[i2] * absR(i1, j);
      const double rb = half_b[j1] * absR(i, j2) + half_b[j2] * absR(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

// ---------------------------------------------------------------------------------------------------
// The shipped robot.

TEST(SrdfShipped, LoadRobotFindsTheDefaultSrdf) {
  const RobotModel m = LoadRobot(kShippedUrdf);
  EXPECT_EQ(m.srdf_path, kShippedSrdf);
  EXPECT_EQ(m.disabled_collisions.size(), 12u);
  EXPECT_EQ(DisabledSet(m), ExpectedShippedPairs());
  for (const DisabledCollision& d : m.disabled_collisions) {
    EXPECT_EQ(d.reason, "Adjacent") << d.link1 << " " << d.link2;
    EXPECT_NE(m.BodyOfLink(d.link1), m.BodyOfLink(d.link2)) << d.link1 << " " << d.link2;
  }
  for (const LegModel& leg : m.legs) EXPECT_NEAR(leg.ball_max_tilt_rad, 40 * kDeg, 1e-15) << leg.active.name;
}

TEST(SrdfShipped, ExplicitPathGivesTheSameModel) {
  const RobotModel a = LoadRobot(kShippedUrdf), b = LoadRobot(kShippedUrdf, kShippedSrdf);
  EXPECT_EQ(b.srdf_path, kShippedSrdf);
  EXPECT_EQ(DisabledSet(a), DisabledSet(b));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a.legs[i].ball_max_tilt_rad, b.legs[i].ball_max_tilt_rad);
}

TEST(SrdfShipped, ApplyingTwiceChangesNothing) {
  RobotModel m = LoadRobot(kShippedUrdf);
  ApplySrdf(kShippedSrdf, &m);
  EXPECT_EQ(m.disabled_collisions.size(), 12u);
  EXPECT_EQ(DisabledSet(m), ExpectedShippedPairs());
}

// The collision list's premise: at the home pose the disabled pairs touch (their boxes overlap around the
// joint that joins them) and every checked pair is apart. The ball tilt is 0 there, and the joints are
// inside their limits.
TEST(SrdfShipped, DisabledPairsTouchAtHomeAndCheckedPairsAreApart) {
  const RobotModel m = LoadRobot(kShippedUrdf);
  const PoseSolution s = SolvePose(m, PlatformPose{0, 0, 0.9}, {Branch::kOut, Branch::kOut, Branch::kOut});
  ASSERT_TRUE(s.reachable);
  const auto X_B_Body = BodyPoses(m, s);
  const std::set<LinkPair> disabled = DisabledSet(m);
  std::set<LinkPair> touching;
  for (int a = 0; a < kNumBodies; ++a) {
    for (int b = a + 1; b < kNumBodies; ++b) {
      for (const CollisionShape& sa : m.bodies[a].shapes) {
        for (const CollisionShape& sb : m.bodies[b].shapes) {
          ASSERT_EQ(sa.type, CollisionShape::Type::kBox);
          ASSERT_EQ(sb.type, CollisionShape::Type::kBox);
          const bool overlap = BoxesOverlap(X_B_Body[a] * sa.X_BodyShape, 0.5 * sa.box_size_m,
                                            X_B_Body[b] * sb.X_BodyShape, 0.5 * sb.box_size_m);
          const LinkPair pair = Sorted(sa.link_name, sb.link_name);
          if (overlap) touching.insert(pair);
          if (!disabled.count(pair)) {
            EXPECT_FALSE(overlap) << "checked pair " << sa.link_name << "#" << sa.index_in_link << " / "
                                  << sb.link_name << "#" << sb.index_in_link << " overlaps at home";
          }
        }
      }
    }
  }
  EXPECT_EQ(touching, disabled);
  for (int i = 0; i < 3; ++i) {
    const LegModel& leg = m.legs[i];
    const Eigen::Vector3d z_ball =
        (X_B_Body[static_cast<int>(PassiveBody(i))] * leg.X_PassiveBall).linear().col(2);
    const Eigen::Vector3d z_socket =
        (X_B_Body[static_cast<int>(BodyId::kPlatform)] * leg.X_PlatformSocket).linear().col(2);
    EXPECT_NEAR((z_ball - z_socket).norm(), 0, 1e-12) << "home tilt of leg " << i + 1;
    EXPECT_NEAR(s.legs[i].theta_rad, 33.714814731007806 * kDeg, 1e-9);
    EXPECT_NEAR(s.legs[i].phi_rad - s.legs[i].theta_rad, 104.9894126536205 * kDeg, 1e-9);
    EXPECT_NEAR(s.legs[i].q_active_rad, 0, 1e-12) << "the shipped URDF's joints are zero at home";
    EXPECT_NEAR(s.legs[i].q_passive_rad, 0, 1e-12);
    EXPECT_GT(s.legs[i].q_active_rad, leg.active.lower_rad);
    EXPECT_LT(s.legs[i].q_active_rad, leg.active.upper_rad);
    EXPECT_GT(s.legs[i].q_passive_rad, leg.passive.lower_rad);
    EXPECT_LT(s.legs[i].q_passive_rad, leg.passive.upper_rad);
  }
}

// ---------------------------------------------------------------------------------------------------
// Inline SRDF that loads.

TEST(SrdfInline, EmptyRobotClearsEverything) {
  RobotModel m = LoadRobot(kShippedUrdf);
  ApplySrdfFromString("<robot name=\"3rrs_iztech\"/>", "empty.srdf", &m);
  EXPECT_EQ(m.srdf_path, "empty.srdf");
  EXPECT_TRUE(m.disabled_collisions.empty());
  for (const LegModel& leg : m.legs) EXPECT_EQ(leg.ball_max_tilt_rad, HUGE_VAL);
}

TEST(SrdfInline, DuplicatePairsAreMergedInEitherOrder) {
  const RobotModel m = Apply(
      Srdf("  <disable_collisions link1=\"base_link\" link2=\"leg1_active_link\" reason=\"Adjacent\"/>\n"
           "  <disable_collisions link1=\"leg1_active_link\" link2=\"base_link\" reason=\"Never\"/>\n"
           "  <disable_collisions link1=\"base_link\" link2=\"leg1_active_link\"/>\n"
           "  <disable_collisions link1=\"leg2_ball\" link2=\"platform_socket2\"/>\n"));
  ASSERT_EQ(m.disabled_collisions.size(), 2u);
  EXPECT_EQ(m.disabled_collisions[0].link1, "base_link");
  EXPECT_EQ(m.disabled_collisions[0].link2, "leg1_active_link");
  EXPECT_EQ(m.disabled_collisions[0].reason, "Adjacent");  // the first statement is kept
  EXPECT_EQ(m.disabled_collisions[1].link1, "leg2_ball");  // fixed sub-links are links of the model
  EXPECT_EQ(m.disabled_collisions[1].reason, "");
}

TEST(SrdfInline, OtherElementsAreIgnored) {
  const RobotModel m = Apply(Srdf(
      "  <virtual_joint name=\"world\" type=\"fixed\" parent_frame=\"world\" child_link=\"base_link\"/>\n"
      "  <group name=\"legs\"><joint name=\"leg1_active_joint\"/><chain base_link=\"a\" "
      "tip_link=\"b\"/></group>\n"
      "  <group_state name=\"home\" group=\"legs\"><joint name=\"leg1_active_joint\" "
      "value=\"0.5\"/></group_state>\n"
      "  <end_effector name=\"tool\" parent_link=\"platform_link\" group=\"legs\"/>\n"
      "  <passive_joint name=\"leg1_passive_joint\"/>\n"
      "  <joint_property joint_name=\"no_such_joint\" property_name=\"friction\" value=\"x\"/>\n"
      "  <disable_default_collisions link=\"base_link\"/>\n"
      "  <!-- a comment -->\n"));
  EXPECT_TRUE(m.disabled_collisions.empty());
  for (const LegModel& leg : m.legs) EXPECT_EQ(leg.ball_max_tilt_rad, HUGE_VAL);
}

TEST(SrdfInline, TiltOnEitherEndOfTheBallJoint) {
  const RobotModel m = Apply(Srdf(Tilt("leg1_ball_joint", "0.5") + Tilt("platform_socket1_joint", "0.5") +
                                  Tilt("platform_socket3_joint", " 3.141592653589793 ")));
  EXPECT_EQ(m.legs[0].ball_max_tilt_rad, 0.5);
  EXPECT_EQ(m.legs[1].ball_max_tilt_rad, HUGE_VAL);  // not stated: unlimited
  EXPECT_EQ(m.legs[2].ball_max_tilt_rad, kPi);
}

TEST(SrdfInline, ModelBuiltInCodeNamesBallEndsByLink) {
  // No URDF to read the joint names from: the ball and socket links stand in.
  RobotModel m = MakeSymmetricRobot({0.55, 0.55, 0.7, 0.775});
  ApplySrdfFromString(Srdf(Tilt("platform_socket1", "0.6") + Tilt("leg2_ball", "0.7") +
                           "  <disable_collisions link1=\"base_link\" link2=\"leg3_active_link\"/>\n"),
                      "code.srdf", &m);
  EXPECT_EQ(m.legs[0].ball_max_tilt_rad, 0.6);
  EXPECT_EQ(m.legs[1].ball_max_tilt_rad, 0.7);
  EXPECT_EQ(m.legs[2].ball_max_tilt_rad, HUGE_VAL);
  EXPECT_EQ(m.disabled_collisions.size(), 1u);
  EXPECT_TRUE(
      ThrowsInputError(Applying(Srdf(Tilt("leg1_active_joint", "0.5")), m),
                       R"(^inline\.srdf:2: <joint_property>: joint 'leg1_active_joint' is not a ball )"
                       R"(joint end \(ball_max_tilt belongs on one of .*'platform_socket1'.*\)$)"));
}

// ---------------------------------------------------------------------------------------------------
// Refusals: one line, naming the file, the line and the element.

TEST(SrdfRefusals, MissingOrUnreadableFile) {
  RobotModel m = ShippedUrdfOnly();
  EXPECT_TRUE(ThrowsInputError([&] { ApplySrdf("no_such_dir/nope.srdf", &m); },
                               R"(^no_such_dir/nope\.srdf: cannot read file$)"));
  EXPECT_TRUE(ThrowsInputError([&] { ApplySrdf(SWZ_SOURCE_DIR, &m); }, "cannot read file$"));
  EXPECT_TRUE(
      ThrowsInputError([&] { LoadRobot(kShippedUrdf, "nope.srdf"); }, R"(^nope\.srdf: cannot read file$)"));
}

TEST(SrdfRefusals, MalformedXml) {
  EXPECT_TRUE(ThrowsInputError(Applying("<robot name=\"x\">\n  <disable_collisions link1=\"a\"\n</robot>\n"),
                               R"(^inline\.srdf:[23]: not valid XML: .+)"));
  EXPECT_TRUE(ThrowsInputError(Applying(""), R"(^inline\.srdf(:\d+)?: not valid XML)"));
  // tinyxml2 names the line of the element left open.
  EXPECT_TRUE(ThrowsInputError(Applying("<robot>\n</robt>\n"),
                               R"(^inline\.srdf:1: not valid XML: .*MISMATCHED_ELEMENT.*robot)"));
}

TEST(SrdfRefusals, RootIsNotRobot) {
  EXPECT_TRUE(ThrowsInputError(Applying("<?xml version=\"1.0\"?>\n<model name=\"x\"/>\n"),
                               R"(^inline\.srdf:2: <model>: the root element must be <robot>$)"));
}

TEST(SrdfRefusals, DisableCollisionsWithMissingOrUnknownLinks) {
  EXPECT_TRUE(ThrowsInputError(Applying(Srdf("  <disable_collisions link1=\"base_link\"/>\n")),
                               R"(^inline\.srdf:2: <disable_collisions>: missing attribute link2$)"));
  EXPECT_TRUE(ThrowsInputError(Applying(Srdf("\n  <disable_collisions link1=\"\" link2=\"base_link\"/>\n")),
                               R"(^inline\.srdf:3: <disable_collisions>: missing attribute link1$)"));
  EXPECT_TRUE(ThrowsInputError(
      Applying(Srdf("  <disable_collisions link1=\"base_link\" link2=\"leg4_active_link\"/>\n")),
      R"(^inline\.srdf:2: <disable_collisions>: link2 'leg4_active_link' is not a link of robot )"
      R"('3rrs_iztech'$)"));
  EXPECT_TRUE(ThrowsInputError(
      Applying(Srdf("  <disable_collisions link1=\"leg1_active_joint\" link2=\"base_link\"/>\n")),
      R"(^inline\.srdf:2: <disable_collisions>: link1 'leg1_active_joint' is not a link)"));
  EXPECT_TRUE(ThrowsInputError(
      Applying(Srdf("  <disable_collisions link1=\"base_link\" link2=\"base_link\"/>\n")),
      R"(^inline\.srdf:2: <disable_collisions>: link1 and link2 are the same link 'base_link'$)"));
}

TEST(SrdfRefusals, TiltOnAJointThatIsNotABallEnd) {
  EXPECT_TRUE(ThrowsInputError(
      Applying(Srdf(Tilt("leg1_active_joint", "0.5"))),
      R"(^inline\.srdf:2: <joint_property>: joint 'leg1_active_joint' is not a ball joint end )"
      R"(\(ball_max_tilt belongs on one of .*'leg1_ball_joint'.*'platform_socket3_joint'.*\)$)"));
  EXPECT_TRUE(ThrowsInputError(Applying(Srdf(Tilt("platform_joint", "0.5"))),
                               R"(<joint_property>: joint 'platform_joint' is not a ball joint end)"));
  EXPECT_TRUE(ThrowsInputError(Applying(Srdf(Tilt("leg9_ball_joint", "0.5"))),
                               R"(^inline\.srdf:2: <joint_property>: joint 'leg9_ball_joint' is not a joint )"
                               R"(of robot '3rrs_iztech')"));
  // With the URDF at hand, a link name is not a joint name.
  EXPECT_TRUE(ThrowsInputError(Applying(Srdf(Tilt("platform_socket1", "0.5"))),
                               R"(joint 'platform_socket1' is not a joint of robot)"));
  EXPECT_TRUE(
      ThrowsInputError(Applying(Srdf("  <joint_property property_name=\"ball_max_tilt\" value=\"0.5\"/>\n")),
                       R"(^inline\.srdf:2: <joint_property>: missing attribute joint_name$)"));
}

TEST(SrdfRefusals, MisspeltOrMisplacedPropertyIsNotADroppedCone) {
  // Issue 37: a misspelt ball_max_tilt on a ball joint dropped that ball's cone (r_s3 +0.59 deg).
  const auto property = [](const std::string& joint, const std::string& name) {
    return "  <joint_property joint_name=\"" + joint + "\" property_name=\"" + name + "\" value=\"0.6\"/>\n";
  };
  EXPECT_TRUE(ThrowsInputError(
      Applying(Srdf(property("platform_socket1_joint", "ball_max_tlit"))),
      R"(^inline\.srdf:2: <joint_property>: property 'ball_max_tlit' on ball joint end 'platform_socket1_joint' )"
      R"(is not one swz reads \(a ball joint takes only ball_max_tilt\)$)"));
  EXPECT_TRUE(
      ThrowsInputError(Applying(Srdf(property("leg2_ball_joint", "friction"))),
                       R"(property 'friction' on ball joint end 'leg2_ball_joint' is not one swz reads)"));
  for (const char* near : {"ball_max_tlit", "Ball_Max_Tilt", "ball_maxtilt", "ball_max_tilt_deg"}) {
    EXPECT_TRUE(ThrowsInputError(Applying(Srdf(property("no_such_joint", near))),
                                 R"(<joint_property>: unknown property '.*'; did you mean ball_max_tilt\?$)"))
        << near;
  }
  // Another tool's property on another joint passes (MoveIt's own, say).
  const RobotModel m = Apply(Srdf(property("leg1_active_joint", "angular_distance_weight")));
  for (const LegModel& leg : m.legs) EXPECT_EQ(leg.ball_max_tilt_rad, HUGE_VAL);
}

TEST(SrdfRefusals, TiltValueOutOfRange) {
  const std::string range =
      R"(^inline\.srdf:2: <joint_property>: ball_max_tilt '.*' rad must be in \(0, pi\]$)";
  for (const char* value : {"0", "-0.1", "3.1416", "10", "nan", "inf", "-inf", "1e999"}) {
    EXPECT_TRUE(ThrowsInputError(Applying(Srdf(Tilt("platform_socket2_joint", value))), range)) << value;
  }
  const std::string not_number =
      R"(^inline\.srdf:2: <joint_property>: ball_max_tilt value '.*' is not a number$)";
  for (const char* value : {"", "abc", "0.5rad", "40deg", "0.5 0.6"}) {
    EXPECT_TRUE(ThrowsInputError(Applying(Srdf(Tilt("platform_socket2_joint", value))), not_number)) << value;
  }
  EXPECT_TRUE(ThrowsInputError(
      Applying(Srdf("  <joint_property joint_name=\"leg2_ball_joint\" property_name=\"ball_max_tilt\"/>\n")),
      R"(^inline\.srdf:2: <joint_property>: missing attribute value$)"));
}

TEST(SrdfRefusals, BothEndsMustAgree) {
  EXPECT_TRUE(ThrowsInputError(
      Applying(Srdf(Tilt("platform_socket1_joint", "0.6") + Tilt("platform_socket2_joint", "0.7") +
                    Tilt("leg1_ball_joint", "0.698"))),
      R"(^inline\.srdf:4: <joint_property>: ball_max_tilt '0\.698' of the ball end disagrees with '0\.6' )"
      R"(stated on line 2 for the same ball joint \(leg 'leg1_active_joint'\)$)"));
  EXPECT_TRUE(ThrowsInputError(
      Applying(Srdf(Tilt("platform_socket1_joint", "0.6") + Tilt("platform_socket1_joint", "0.61"))),
      R"(^inline\.srdf:3: .* of the socket end disagrees with .* on line 2)"));
}

TEST(SrdfRefusals, ARefusedSrdfLeavesTheModelUnchanged) {
  RobotModel m = LoadRobot(kShippedUrdf);
  EXPECT_THROW(
      ApplySrdfFromString(Srdf("  <disable_collisions link1=\"base_link\" link2=\"leg2_active_link\"/>\n" +
                               Tilt("platform_socket1_joint", "0.1") + Tilt("leg1_ball_joint", "0.2")),
                          "bad.srdf", &m),
      InputError);
  EXPECT_EQ(m.srdf_path, kShippedSrdf);
  EXPECT_EQ(DisabledSet(m), ExpectedShippedPairs());
  for (const LegModel& leg : m.legs) EXPECT_NEAR(leg.ball_max_tilt_rad, 40 * kDeg, 1e-15);
}

// ---------------------------------------------------------------------------------------------------
// The default SRDF and LoadRobot.

TEST(SrdfDefaultPath, ReplacesUrdfOrAppends) {
  EXPECT_EQ(DefaultSrdfPath("robots/3rrs_iztech.urdf"), "robots/3rrs_iztech.srdf");
  EXPECT_EQ(DefaultSrdfPath("/abs/path/robot.urdf"), "/abs/path/robot.srdf");
  EXPECT_EQ(DefaultSrdfPath("robot.urdf"), "robot.srdf");
  EXPECT_EQ(DefaultSrdfPath("robot.xml"), "robot.xml.srdf");
  EXPECT_EQ(DefaultSrdfPath("robot"), "robot.srdf");
  EXPECT_EQ(DefaultSrdfPath("my.urdf.d/robot"), "my.urdf.d/robot.srdf");
  EXPECT_EQ(DefaultSrdfPath("configs.urdf/robot"), "configs.urdf/robot.srdf");
  EXPECT_EQ(DefaultSrdfPath("robot.URDF"), "robot.URDF.srdf");
  EXPECT_EQ(DefaultSrdfPath("dir/.urdf"), "dir/.urdf.srdf");  // a hidden file, no extension
}

class LoadRobotInTempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("swz_srdf_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    urdf_ = (dir_ / "robot.urdf").string();
    fs::copy_file(kShippedUrdf, urdf_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void Write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }

  fs::path dir_;
  std::string urdf_;
};

// A URDF copied without its SRDF (issue 36) is refused: it would check the adjacent links and drop the
// cones without a word. On purpose (no_srdf), it loads with no disabled pairs and no cone.
TEST_F(LoadRobotInTempDir, AMissingSrdfIsAnErrorUnlessNoneIsAskedFor) {
  const std::string srdf = (dir_ / "robot.srdf").string();
  EXPECT_TRUE(
      ThrowsInputError([&] { LoadRobot(urdf_); },
                       "^.*robot\\.urdf: no SRDF beside it \\(.*robot\\.srdf\\): without one every "
                       "pair of links is checked, adjacent ones too, and the ball joints have no cones; "
                       ".*--no-srdf.*$"));
  RobotLoadOptions none;
  none.no_srdf = true;
  const RobotModel m = LoadRobot(urdf_, "", none);
  EXPECT_EQ(m.srdf_path, "");
  EXPECT_TRUE(m.disabled_collisions.empty());
  for (const LegModel& leg : m.legs) EXPECT_EQ(leg.ball_max_tilt_rad, HUGE_VAL);
  EXPECT_EQ(SrdfUsed(m),
            "SRDF: none (--no-srdf): every pair of links checked, adjacent ones too; no ball cones");
  // no_srdf ignores an SRDF beside the URDF, and refuses one given with it.
  Write("robot.srdf", Srdf(Tilt("leg3_ball_joint", "0.25")));
  EXPECT_EQ(LoadRobot(urdf_, "", none).legs[2].ball_max_tilt_rad, HUGE_VAL);
  EXPECT_TRUE(ThrowsInputError([&] { LoadRobot(urdf_, srdf, none); }, "an SRDF given together with no SRDF"));
}

TEST_F(LoadRobotInTempDir, AnSrdfOfAnotherRobotsNameIsAWarning) {
  Write("robot.srdf", Srdf(Tilt("leg3_ball_joint", "0.25")));
  const RobotModel same = LoadRobot(urdf_);
  EXPECT_EQ(same.srdf_robot_name, same.name);
  EXPECT_EQ(SrdfNameMismatch(same), "");
  EXPECT_EQ(SrdfUsed(same), "SRDF: " + same.srdf_path + " (0 link pairs disabled, 1 ball cones)");
  Write("robot.srdf", "<robot name=\"other_robot\">\n</robot>\n");
  const RobotModel other = LoadRobot(urdf_);
  EXPECT_EQ(other.srdf_robot_name, "other_robot");
  EXPECT_EQ(SrdfNameMismatch(other), "the SRDF " + other.srdf_path +
                                         " is for robot 'other_robot', the URDF " + urdf_ + " is robot '" +
                                         other.name + "': is it the SRDF of another robot?");
}

TEST_F(LoadRobotInTempDir, FindsTheSrdfBesideTheUrdfAndReadsJointNamesFromTheCopy) {
  Write("robot.srdf", Srdf(Tilt("leg3_ball_joint", "0.25") +
                           "  <disable_collisions link1=\"base_link\" link2=\"leg1_active_link\"/>\n"));
  const RobotModel m = LoadRobot(urdf_);
  EXPECT_EQ(m.srdf_path, (dir_ / "robot.srdf").string());
  EXPECT_EQ(m.disabled_collisions.size(), 1u);
  EXPECT_EQ(m.legs[2].ball_max_tilt_rad, 0.25);
  EXPECT_EQ(m.legs[0].ball_max_tilt_rad, HUGE_VAL);
}

TEST_F(LoadRobotInTempDir, ABrokenDefaultSrdfIsAnError) {
  Write("robot.srdf", "<robot>\n  <disable_collisions link1=\"base_link\" link2=\"nope\"/>\n</robot>\n");
  const std::string srdf = (dir_ / "robot.srdf").string();
  EXPECT_TRUE(ThrowsInputError([&] { LoadRobot(urdf_); },
                               "^" +
                                   std::regex_replace(srdf, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                                   R"(:2: <disable_collisions>: link2 'nope' is not a link)"));
}

TEST_F(LoadRobotInTempDir, AnExplicitSrdfOverridesTheDefault) {
  Write("robot.srdf", Srdf(Tilt("leg3_ball_joint", "0.25")));
  Write("other.srdf", Srdf(Tilt("leg3_ball_joint", "0.5")));
  const RobotModel m = LoadRobot(urdf_, (dir_ / "other.srdf").string());
  EXPECT_EQ(m.srdf_path, (dir_ / "other.srdf").string());
  EXPECT_EQ(m.legs[2].ball_max_tilt_rad, 0.5);
}

}  // namespace
}  // namespace swz
