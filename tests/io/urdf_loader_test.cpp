// SPDX-License-Identifier: BSD-3-Clause
// Tests of the URDF loader: the shipped İzmir robot, the same robot relabelled with other joint
// conventions, and one inline URDF (Drake style) per refusal, the message matched by regex.
#include "swz/urdf_loader.h"
#include "swz/triangle_mesh.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "input_error_matchers.h"
#include "swz/angles.h"
#include "swz/error.h"

#ifndef SWZ_SOURCE_DIR
#error "SWZ_SOURCE_DIR must name the project source directory"
#endif

namespace swz {
namespace {

namespace fs = std::filesystem;

constexpr double kDeg = DegToRad(1.0);

const std::string kShipped = std::string(SWZ_SOURCE_DIR) + "/robots/3rrs_iztech.urdf";
const std::string kRelabelled = std::string(SWZ_SOURCE_DIR) + "/tests/data/3rrs_iztech_relabelled.urdf";

using test::ThrowsInputError;

std::string Num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

/// A minimal kinematic 3-RRS in the shipped robot's representation, without geometry. Each field can be
/// spoiled by one test.
struct TestRobot {
  std::array<double, 3> psi_deg{0, 120, 240};
  std::array<double, 3> b{0.55, 0.55, 0.55}, l{0.7, 0.7, 0.7}, r{0.775, 0.775, 0.775}, a{0.55, 0.55, 0.55};
  std::array<double, 3> base_z{0, 0, 0};
  std::array<std::string, 3> active_type{"revolute", "revolute", "revolute"};
  std::array<std::string, 3> passive_type{"revolute", "revolute", "revolute"};
  std::array<std::string, 3> active_axis{"0 -1 0", "0 -1 0", "0 -1 0"};
  std::array<std::string, 3> passive_axis{"0 -1 0", "0 -1 0", "0 -1 0"};
  std::array<std::string, 3> active_xyz;        ///< Overrides b, psi when set.
  std::array<std::string, 3> passive_xyz;       ///< Overrides l when set.
  std::array<std::string, 3> ball_xyz;          ///< Overrides r when set.
  std::array<std::string, 3> active_link_body;  ///< Inside <link name="leg{i}_active_link">.
  std::array<bool, 3> has_leg{true, true, true};
  std::array<bool, 3> has_ball{true, true, true};
  std::array<bool, 3> has_socket{true, true, true};
  std::string platform_joint_type = "floating";
  std::string limit = R"(<limit lower="-0.5236" upper="2.618" effort="400" velocity="1.5"/>)";
  std::string extra;  ///< Appended inside <robot>.

  std::string Xml() const {
    std::string x = "<robot name=\"test_3rrs\">\n  <link name=\"base_link\"/>\n";
    for (int k = 0; k < 3; ++k) {
      if (!has_leg[k]) continue;
      const std::string i = std::to_string(k + 1);
      const double psi = psi_deg[k] * kDeg;
      const std::string axyz = active_xyz[k].empty() ? Num(b[k] * std::cos(psi)) + " " +
                                                           Num(b[k] * std::sin(psi)) + " " + Num(base_z[k])
                                                     : active_xyz[k];
      const std::string pxyz = passive_xyz[k].empty() ? Num(l[k]) + " 0 0" : passive_xyz[k];
      const std::string bxyz = ball_xyz[k].empty() ? Num(r[k]) + " 0 0" : ball_xyz[k];
      x += "  <joint name=\"leg" + i + "_active_joint\" type=\"" + active_type[k] + "\">\n" +
           "    <parent link=\"base_link\"/><child link=\"leg" + i + "_active_link\"/>\n" +
           "    <origin xyz=\"" + axyz + "\" rpy=\"0 0 " + Num(psi) + "\"/>\n" + "    <axis xyz=\"" +
           active_axis[k] + "\"/>" + limit + "\n  </joint>\n" + "  <link name=\"leg" + i + "_active_link\">" +
           active_link_body[k] + "</link>\n" + "  <joint name=\"leg" + i + "_passive_joint\" type=\"" +
           passive_type[k] + "\">\n" + "    <parent link=\"leg" + i + "_active_link\"/><child link=\"leg" +
           i + "_passive_link\"/>\n" + "    <origin xyz=\"" + pxyz + "\"/>\n" + "    <axis xyz=\"" +
           passive_axis[k] + "\"/>" + limit + "\n  </joint>\n" + "  <link name=\"leg" + i +
           "_passive_link\"/>\n";
      if (has_ball[k]) {
        x += "  <joint name=\"leg" + i + "_ball_joint\" type=\"fixed\">\n" + "    <parent link=\"leg" + i +
             "_passive_link\"/><child link=\"leg" + i + "_ball\"/>\n" + "    <origin xyz=\"" + bxyz +
             "\"/>\n  </joint>\n" + "  <link name=\"leg" + i + "_ball\"/>\n";
      }
    }
    x += "  <joint name=\"platform_joint\" type=\"" + platform_joint_type + "\">\n" +
         "    <parent link=\"base_link\"/><child link=\"platform_link\"/>\n" +
         "    <origin xyz=\"0 0 1\"/>\n  </joint>\n  <link name=\"platform_link\"/>\n";
    for (int k = 0; k < 3; ++k) {
      if (!has_socket[k]) continue;
      const std::string i = std::to_string(k + 1);
      const double psi = psi_deg[k] * kDeg;
      x += "  <joint name=\"platform_socket" + i + "_joint\" type=\"fixed\">\n" +
           "    <parent link=\"platform_link\"/><child link=\"platform_socket" + i + "\"/>\n" +
           "    <origin xyz=\"" + Num(a[k] * std::cos(psi)) + " " + Num(a[k] * std::sin(psi)) +
           " 0\" rpy=\"0 0 " + Num(psi) + "\"/>\n  </joint>\n" + "  <link name=\"platform_socket" + i +
           "\"/>\n";
    }
    return x + extra + "</robot>\n";
  }
};

RobotModel Load(const TestRobot& t, const std::string& base_dir = ".") {
  return LoadRobotModelFromString(t.Xml(), "inline.urdf", base_dir);
}

std::function<void()> Loading(const TestRobot& t) {
  return [t] { Load(t); };
}

Eigen::Isometry3d JointMotion(const RevoluteJointModel& j, double q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(q, j.axis_J).toRotationMatrix();
  return j.X_ParentJoint * X;
}

struct LegPoints {
  Eigen::Vector3d knee, ball;
};

/// Knee and ball centre in B through the leg's URDF joint chain, for the paper's angles theta, phi.
LegPoints ThroughJointChain(const LegModel& leg, double theta_rad, double phi_rad) {
  const double q_active = (theta_rad - leg.theta_at_zero_rad) / leg.theta_sign;
  const double q_passive = (phi_rad - theta_rad - leg.phi_rel_at_zero_rad) / leg.phi_rel_sign;
  const Eigen::Isometry3d X_BA = JointMotion(leg.active, q_active) * JointMotion(leg.passive, q_passive);
  return {X_BA.translation(), (X_BA * leg.X_PassiveBall).translation()};
}

/// Eqs. (1), (2) of the paper, for a leg of azimuth psi.
LegPoints FromPaper(const RobotModel& m, const LegModel& leg, double theta_rad, double phi_rad) {
  const Eigen::Vector3d u = leg.radial_B(), ez = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d knee =
      leg.p_BoBi_B + m.active_length_m * (std::cos(theta_rad) * u + std::sin(theta_rad) * ez);
  return {knee, knee + m.passive_length_m * (std::cos(phi_rad) * u + std::sin(phi_rad) * ez)};
}

double AngleDiff(double a, double b) {
  return std::abs(std::remainder(a - b, 2 * kPi));
}

// ---------------------------------------------------------------------------------------------------
// The shipped robot.

TEST(UrdfLoaderShipped, Dimensions) {
  const RobotModel m = LoadRobotModel(kShipped);
  EXPECT_EQ(m.name, "3rrs_iztech");
  EXPECT_EQ(m.source_path, kShipped);
  EXPECT_EQ(m.platform_joint, "platform_joint");
  EXPECT_NEAR(m.platform_radius_m, 0.550, 1e-12);
  EXPECT_NEAR(m.base_radius_m, 0.550, 1e-12);
  EXPECT_NEAR(m.active_length_m, 0.700, 1e-12);
  EXPECT_NEAR(m.passive_length_m, 0.775, 1e-12);
  EXPECT_NEAR(m.base_joint_height_m, 0, 1e-12);
  EXPECT_NEAR(m.platform_ball_height_m, 0, 1e-12);
}

TEST(UrdfLoaderShipped, LegsAndConventions) {
  const RobotModel m = LoadRobotModel(kShipped);
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("leg " + std::to_string(i + 1));
    const LegModel& leg = m.legs[i];
    const std::string n = std::to_string(i + 1);
    EXPECT_EQ(leg.active.name, "leg" + n + "_active_joint");
    EXPECT_EQ(leg.passive.name, "leg" + n + "_passive_joint");
    EXPECT_EQ(leg.ball_link, "leg" + n + "_ball");
    EXPECT_EQ(leg.socket_link, "platform_socket" + n);
    EXPECT_LT(AngleDiff(leg.azimuth_rad(), 120 * i * kDeg), 1e-12);
    EXPECT_TRUE(leg.p_BoBi_B.isApprox(0.55 * leg.radial_B(), 1e-12));
    EXPECT_EQ(leg.theta_sign, 1.0);  // theta = theta_home + q: axis 0 -1 0 in a frame with y = n
    EXPECT_EQ(leg.phi_rel_sign, 1.0);
    // Zero is home (the origins are pitched by the home angles, robots/README.md).
    EXPECT_NEAR(leg.theta_at_zero_rad, 33.714814731007806 * kDeg, 1e-12);
    EXPECT_NEAR(leg.phi_rel_at_zero_rad, 104.9894126536205 * kDeg, 1e-12);
    EXPECT_TRUE(leg.active.has_limits);
    // The limits in theta are -40 .. 110 deg, written in joint values.
    EXPECT_NEAR(leg.theta_at_zero_rad + leg.active.lower_rad, -40 * kDeg, 1e-12);
    EXPECT_NEAR(leg.theta_at_zero_rad + leg.active.upper_rad, 110 * kDeg, 1e-12);
    EXPECT_NEAR(leg.phi_rel_at_zero_rad + leg.passive.lower_rad, -30 * kDeg, 1e-12);
    EXPECT_NEAR(leg.phi_rel_at_zero_rad + leg.passive.upper_rad, 150 * kDeg, 1e-12);
    EXPECT_TRUE(leg.active.axis_J.isApprox(-Eigen::Vector3d::UnitY(), 1e-15));
    EXPECT_TRUE(leg.X_PassiveBall.translation().isApprox(Eigen::Vector3d(0.775, 0, 0), 1e-12));
    EXPECT_NEAR((leg.X_PlatformSocket.translation() - 0.55 * leg.radial_B()).norm(), 0, 1e-12);
    for (double theta_deg : {-30.0, 0.0, 40.0, 100.0}) {
      const double theta = theta_deg * kDeg, phi = theta + 1.2;
      const LegPoints chain = ThroughJointChain(leg, theta, phi), paper = FromPaper(m, leg, theta, phi);
      EXPECT_NEAR((chain.knee - paper.knee).norm(), 0, 1e-12) << "theta = " << theta_deg << " deg";
      EXPECT_NEAR((chain.ball - paper.ball).norm(), 0, 1e-12) << "theta = " << theta_deg << " deg";
    }
  }
}

TEST(UrdfLoaderShipped, Bodies) {
  const RobotModel m = LoadRobotModel(kShipped);
  const std::array<std::vector<std::string>, kNumBodies> links = {{
      {"base_link"},
      {"leg1_active_link"},
      {"leg2_active_link"},
      {"leg3_active_link"},
      {"leg1_passive_link", "leg1_ball"},
      {"leg2_passive_link", "leg2_ball"},
      {"leg3_passive_link", "leg3_ball"},
      {"platform_link", "platform_socket1", "platform_socket2", "platform_socket3"},
  }};
  const std::array<size_t, kNumBodies> shape_counts = {15, 2, 2, 2, 1, 1, 1, 7};
  for (int k = 0; k < kNumBodies; ++k) {
    SCOPED_TRACE("body " + std::to_string(k));
    EXPECT_EQ(m.bodies[k].name, links[k].front());
    EXPECT_EQ(m.bodies[k].link_names, links[k]);
    EXPECT_EQ(m.bodies[k].shapes.size(), shape_counts[k]);
    for (const CollisionShape& s : m.bodies[k].shapes) {
      EXPECT_EQ(s.type, CollisionShape::Type::kBox);
      EXPECT_TRUE((s.box_size_m.array() > 0).all());
      EXPECT_EQ(m.BodyOfLink(s.link_name), k);
    }
  }
  EXPECT_EQ(m.BodyOfLink("leg2_ball"), static_cast<int>(PassiveBody(1)));
  EXPECT_EQ(m.BodyOfLink("platform_socket3"), static_cast<int>(BodyId::kPlatform));
  EXPECT_EQ(m.BodyOfLink("no_such_link"), -1);
  // Active bar: 0.82 x 0.08 x 0.08, centred 0.35 along the link.
  const CollisionShape& bar = m.body(ActiveBody(0)).shapes.at(0);
  EXPECT_TRUE(bar.X_BodyShape.translation().isApprox(Eigen::Vector3d(0.35, 0, 0), 1e-12));
  EXPECT_TRUE(bar.box_size_m.isApprox(Eigen::Vector3d(0.82, 0.08, 0.08), 1e-12));
  // Base shapes are indexed within base_link in order.
  for (size_t k = 0; k < m.body(BodyId::kBase).shapes.size(); ++k) {
    EXPECT_EQ(m.body(BodyId::kBase).shapes[k].index_in_link, static_cast<int>(k));
  }
}

TEST(UrdfLoaderShipped, LegFrameHelpers) {
  LegModel leg;
  leg.SetAzimuth(120 * kDeg);
  EXPECT_TRUE(leg.radial_B().isApprox(Eigen::Vector3d(-0.5, std::sqrt(3.0) / 2, 0), 1e-15));
  EXPECT_TRUE(leg.normal_B().isApprox(Eigen::Vector3d::UnitZ().cross(leg.radial_B()), 1e-15));
}

// ---------------------------------------------------------------------------------------------------
// The same robot relabelled, with other joint conventions.

TEST(UrdfLoaderRelabelled, SameDimensionsPermutedAzimuths) {
  const RobotModel m = LoadRobotModel(kRelabelled);
  EXPECT_NEAR(m.platform_radius_m, 0.550, 1e-12);
  EXPECT_NEAR(m.base_radius_m, 0.550, 1e-12);
  EXPECT_NEAR(m.active_length_m, 0.700, 1e-12);
  EXPECT_NEAR(m.passive_length_m, 0.775, 1e-12);
  EXPECT_LT(AngleDiff(m.legs[0].azimuth_rad(), 120 * kDeg), 1e-12);
  EXPECT_LT(AngleDiff(m.legs[1].azimuth_rad(), 240 * kDeg), 1e-12);
  EXPECT_LT(AngleDiff(m.legs[2].azimuth_rad(), 0), 1e-12);
  // leg1: frame pitched up by 0.3 rad; leg3: flipped frames, passive sign reversed.
  EXPECT_NEAR(m.legs[0].theta_at_zero_rad, 0.3, 1e-12);
  EXPECT_NEAR(m.legs[0].phi_rel_at_zero_rad, -0.3, 1e-12);
  EXPECT_EQ(m.legs[2].theta_sign, 1.0);
  EXPECT_EQ(m.legs[2].phi_rel_sign, -1.0);
  // leg2: the ball and socket frames through two fixed joints each.
  EXPECT_EQ(m.legs[1].ball_link, "leg2_ball");
  EXPECT_TRUE(m.legs[1].X_PassiveBall.isApprox(Eigen::Isometry3d(Eigen::Translation3d(0.775, 0, 0)), 1e-12));
  EXPECT_EQ(m.legs[1].socket_link, "platform_socket2");
  EXPECT_EQ(m.body(PassiveBody(1)).link_names,
            (std::vector<std::string>{"leg2_passive_link", "leg2_ball_mount", "leg2_ball"}));
}

TEST(UrdfLoaderRelabelled, JointChainsMatchThePaperAndTheShippedRobot) {
  const RobotModel shipped = LoadRobotModel(kShipped);
  const RobotModel m = LoadRobotModel(kRelabelled);
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("relabelled leg " + std::to_string(i + 1));
    const LegModel& leg = m.legs[i];
    const LegModel& same = shipped.legs[(i + 1) % 3];  // relabelled leg i sits where shipped leg i+1 does
    ASSERT_LT(AngleDiff(leg.azimuth_rad(), same.azimuth_rad()), 1e-12);
    const double theta = 40 * kDeg, phi = 130 * kDeg;
    const LegPoints chain = ThroughJointChain(leg, theta, phi);
    const Eigen::Vector3d u = leg.radial_B(), ez = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d knee = leg.p_BoBi_B + 0.7 * (std::cos(theta) * u + std::sin(theta) * ez);
    EXPECT_NEAR((chain.knee - knee).norm(), 0, 1e-12);
    EXPECT_NEAR((chain.ball - (knee + 0.775 * (std::cos(phi) * u + std::sin(phi) * ez))).norm(), 0, 1e-12);
    const LegPoints ref = ThroughJointChain(same, theta, phi);
    EXPECT_NEAR((chain.ball - ref.ball).norm(), 0, 1e-12);
    // Physical limits agree: theta in [-30, 150] deg on both.
    const double lo = leg.theta_at_zero_rad +
                      leg.theta_sign * (leg.theta_sign > 0 ? leg.active.lower_rad : leg.active.upper_rad);
    EXPECT_NEAR(lo, -0.5236, 1e-12);
  }
}

// ---------------------------------------------------------------------------------------------------
// Inline URDF that loads.

TEST(UrdfLoaderInline, MinimalRobotLoads) {
  const RobotModel m = Load(TestRobot{});
  EXPECT_EQ(m.name, "test_3rrs");
  EXPECT_EQ(m.source_path, "inline.urdf");
  EXPECT_NEAR(m.active_length_m, 0.7, 1e-12);
  for (const BodyModel& b : m.bodies) EXPECT_TRUE(b.shapes.empty());
}

TEST(UrdfLoaderInline, ClockwiseLegsAndContinuousJoints) {
  TestRobot t;
  t.psi_deg = {90, -30, 210};  // clockwise order, 120 deg apart
  t.active_type = {"continuous", "continuous", "continuous"};
  t.active_axis = {"0 1 0", "0 1 0", "0 1 0"};  // theta = -q
  const RobotModel m = Load(t);
  EXPECT_LT(AngleDiff(m.legs[0].azimuth_rad(), 90 * kDeg), 1e-12);
  EXPECT_LT(AngleDiff(m.legs[1].azimuth_rad(), -30 * kDeg), 1e-12);
  for (const LegModel& leg : m.legs) {
    EXPECT_FALSE(leg.active.has_limits);
    EXPECT_EQ(leg.theta_sign, -1.0);
    EXPECT_GE(leg.azimuth_rad(), 0);
    EXPECT_LT(leg.azimuth_rad(), 2 * kPi);
    const LegPoints chain = ThroughJointChain(leg, 0.5, 2.0), paper = FromPaper(m, leg, 0.5, 2.0);
    EXPECT_NEAR((chain.ball - paper.ball).norm(), 0, 1e-12);
  }
}

TEST(UrdfLoaderInline, ParseErrorsAreSilent) {
  ::testing::internal::CaptureStderr();
  EXPECT_THROW(LoadRobotModelFromString("<robot name='x'><link name=", "bad.urdf"), InputError);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  // The previous handler is back: a second failure is captured and silent as well.
  ::testing::internal::CaptureStderr();
  EXPECT_THROW(LoadRobotModelFromString("<robot name='x'/>", "bad.urdf"), InputError);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

class MeshTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) / ("swz_mesh_" + std::to_string(::getpid()));
    fs::create_directories(root_ / "my_robot" / "urdf");
    fs::create_directories(root_ / "my_robot" / "meshes");
    // A closed tetrahedron, corners 0, e_x, e_y, e_z (mm-sized numbers, scaled by the URDF).
    std::ofstream(root_ / "my_robot" / "meshes" / "bar.stl")
        << "solid bar\n"
        << Facet({0, 0, 0}, {0, 1, 0}, {1, 0, 0}) << Facet({0, 0, 0}, {1, 0, 0}, {0, 0, 1})
        << Facet({0, 0, 0}, {0, 0, 1}, {0, 1, 0}) << Facet({1, 0, 0}, {0, 1, 0}, {0, 0, 1})
        << "endsolid bar\n";
    std::ofstream(root_ / "my_robot" / "meshes" / "empty.stl") << "solid empty\nendsolid empty\n";
    std::ofstream(root_ / "my_robot" / "meshes" / "garbage.obj") << "this is not\x01 a mesh\n";
  }
  static std::string Facet(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    std::ostringstream out;
    out << "facet normal 0 0 0\n outer loop\n";
    for (const Eigen::Vector3d& v : {a, b, c})
      out << "  vertex " << v.x() << " " << v.y() << " " << v.z() << "\n";
    out << " endloop\nendfacet\n";
    return out.str();
  }
  void TearDown() override { fs::remove_all(root_); }

  TestRobot WithMesh(const std::string& filename) const {
    TestRobot t;
    t.active_link_body[0] = "<collision><origin xyz=\"0.35 0 0\"/><geometry><mesh filename=\"" + filename +
                            "\" scale=\"1 2 3\"/></geometry></collision>";
    return t;
  }
  std::string UrdfDir() const { return (root_ / "my_robot" / "urdf").string(); }
  std::string Expected() const {
    return (root_ / "my_robot" / "meshes" / "bar.stl").lexically_normal().string();
  }

  fs::path root_;
};

TEST_F(MeshTest, PathsResolve) {
  for (const std::string& name : {std::string("package://my_robot/meshes/bar.stl"),
                                  std::string("../meshes/bar.stl"), Expected(), "file://" + Expected()}) {
    SCOPED_TRACE(name);
    const RobotModel m = Load(WithMesh(name), UrdfDir());
    ASSERT_EQ(m.body(ActiveBody(0)).shapes.size(), 1u);
    const CollisionShape& s = m.body(ActiveBody(0)).shapes[0];
    EXPECT_EQ(s.type, CollisionShape::Type::kMesh);
    EXPECT_EQ(s.mesh_path, Expected());
    EXPECT_TRUE(s.mesh_scale.isApprox(Eigen::Vector3d(1, 2, 3)));
    EXPECT_EQ(s.link_name, "leg1_active_link");
    // The mesh is read, merged (4 corners, not 12) and scaled.
    ASSERT_NE(s.mesh, nullptr);
    EXPECT_EQ(s.mesh->vertices_S.size(), 4u);
    EXPECT_EQ(s.mesh->triangles.size(), 4u);
    EXPECT_TRUE(s.mesh->closed()) << s.mesh->closed_defect;
    EXPECT_NEAR(MeshVolume_m3(*s.mesh), 1.0 * 2 * 3 / 6, 1e-12);
  }
}

// package://NAME as ROS resolves it (issue 36): the package.xml naming NAME above the URDF, however its
// folder is spelled (before, "urdf" and "urdf/" or "." from inside it found different folders), or a
// package in ROS_PACKAGE_PATH; a package found nowhere is one line naming the URI.
TEST_F(MeshTest, PackageUrisResolveAsRosDoes) {
  // A package whose folder is not named after it, its package.xml above the URDF.
  fs::rename(root_ / "my_robot", root_ / "checkout");
  std::ofstream(root_ / "checkout" / "package.xml")
      << "<?xml version=\"1.0\"?>\n<package format=\"3\">\n  <name> my_robot </name>\n</package>\n";
  const std::string expected = (root_ / "checkout" / "meshes" / "bar.stl").string();
  const TestRobot t = WithMesh("package://my_robot/meshes/bar.stl");
  const fs::path urdf_dir = root_ / "checkout" / "urdf";
  const fs::path cwd = fs::current_path();
  fs::current_path(urdf_dir);
  for (const std::string& spelling : {urdf_dir.string(), urdf_dir.string() + "/", std::string("."),
                                      std::string("./"), std::string("../urdf")}) {
    SCOPED_TRACE(spelling);
    const RobotModel m = Load(t, spelling);
    EXPECT_EQ(m.body(ActiveBody(0)).shapes.at(0).mesh_path, expected);
  }
  fs::current_path(cwd);
  // Not above the URDF: found in ROS_PACKAGE_PATH, nested as in a workspace (src/NAME), past an ignored
  // folder that holds another package.xml of the same name.
  const fs::path workspace = root_ / "ws";
  fs::create_directories(workspace / "src" / "a_ignored" / "my_robot");
  std::ofstream(workspace / "src" / "a_ignored" / "CATKIN_IGNORE");
  std::ofstream(workspace / "src" / "a_ignored" / "my_robot" / "package.xml")
      << "<package><name>my_robot</name></package>";
  fs::create_directories(workspace / "src" / "the_robot");
  fs::rename(root_ / "checkout" / "meshes", workspace / "src" / "the_robot" / "meshes");
  std::ofstream(workspace / "src" / "the_robot" / "package.xml")
      << "<package><name>my_robot</name></package>";
  fs::remove(root_ / "checkout" / "package.xml");
  const fs::path elsewhere = root_ / "elsewhere" / "urdf";
  fs::create_directories(elsewhere);
  EXPECT_TRUE(ThrowsInputError(
      [&] { Load(t, elsewhere.string()); },
      "^inline\\.urdf: link 'leg1_active_link' collision 0: mesh "
      "'package://my_robot/meshes/bar\\.stl': package 'my_robot' not found \\(.*ROS_PACKAGE_PATH"));
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + (workspace / "src").string()).c_str(), 1);
  const RobotModel m = Load(t, elsewhere.string());
  EXPECT_EQ(m.body(ActiveBody(0)).shapes.at(0).mesh_path,
            (workspace / "src" / "the_robot" / "meshes" / "bar.stl").string());
  ::unsetenv("ROS_PACKAGE_PATH");
  // No package.xml, no folder of that name: the URDF's parent folder is not guessed.
  EXPECT_TRUE(ThrowsInputError([&] { Load(WithMesh("package://other_name/meshes/bar.stl"), UrdfDir()); },
                               "package 'other_name' not found"));
}

TEST_F(MeshTest, VisualMeshesAreReadToo) {
  TestRobot t = WithMesh("../meshes/bar.stl");
  t.active_link_body[0] +=
      "<visual><geometry><mesh filename=\"../meshes/bar.stl\" scale=\"1 2 3\"/></geometry></visual>";
  const RobotModel m = Load(t, UrdfDir());
  ASSERT_EQ(m.body(ActiveBody(0)).visuals.size(), 1u);
  // One file at one scale is read once and shared.
  EXPECT_EQ(m.body(ActiveBody(0)).visuals[0].mesh, m.body(ActiveBody(0)).shapes[0].mesh);
  t.active_link_body[0] = "<visual><geometry><mesh filename=\"../meshes/nope.dae\"/></geometry></visual>";
  EXPECT_TRUE(ThrowsInputError([&] { Load(t, UrdfDir()); },
                               "^inline\\.urdf: link 'leg1_active_link' visual 0: mesh file '.*nope\\.dae'"));
}

TEST_F(MeshTest, EmptyAndUnreadableMeshesNameTheFile) {
  EXPECT_TRUE(ThrowsInputError([&] { Load(WithMesh("../meshes/empty.stl"), UrdfDir()); },
                               "^inline\\.urdf: link 'leg1_active_link' collision 0: .*/meshes/empty\\.stl: "
                               "(mesh has no triangles|cannot read mesh \\(assimp: .*\\))$"));
  EXPECT_TRUE(
      ThrowsInputError([&] { Load(WithMesh("../meshes/garbage.obj"), UrdfDir()); },
                       "^inline\\.urdf: link 'leg1_active_link' collision 0: .*/meshes/garbage\\.obj: "
                       "(mesh has no triangles|cannot read mesh \\(assimp: .*\\))$"));
}

TEST_F(MeshTest, MissingMeshNamesFileAndLink) {
  const TestRobot t = WithMesh("meshes/nope.stl");
  EXPECT_TRUE(
      ThrowsInputError([&] { Load(t, UrdfDir()); },
                       "^inline\\.urdf: link 'leg1_active_link' collision 0: mesh file '.*/my_robot/urdf/"
                       "meshes/nope\\.stl' \\(from 'meshes/nope\\.stl'\\) does not exist$"));
}

// ---------------------------------------------------------------------------------------------------
// Refusals, one inline URDF each.

TEST(UrdfLoaderErrors, MissingFile) {
  EXPECT_TRUE(ThrowsInputError([] { LoadRobotModel("/no/such/dir/robot.urdf"); },
                               "^/no/such/dir/robot\\.urdf: cannot read file$"));
  EXPECT_TRUE(ThrowsInputError([] { LoadRobotModel(SWZ_SOURCE_DIR); }, ": cannot read file$"));
}

TEST(UrdfLoaderErrors, MalformedXml) {
  EXPECT_TRUE(ThrowsInputError([] { LoadRobotModelFromString("<robot name='x'><link name=", "bad.urdf"); },
                               "^bad\\.urdf: not valid URDF: .+"));
  EXPECT_TRUE(ThrowsInputError([] { LoadRobotModelFromString("", "empty.urdf"); },
                               "^empty\\.urdf: not valid URDF: .+"));
}

TEST(UrdfLoaderErrors, ErrorInAFileNamesTheFile) {
  const fs::path path =
      fs::path(::testing::TempDir()) / ("swz_two_legs_" + std::to_string(::getpid()) + ".urdf");
  TestRobot t;
  t.has_leg[2] = false;
  std::ofstream(path) << t.Xml();
  EXPECT_TRUE(ThrowsInputError(
      [&] { LoadRobotModel(path.string()); },
      "^" + std::regex_replace(path.string(), std::regex("[.^$|()\\[\\]{}*+?\\\\]"), "\\$&") +
          ": expected 3 legs"));
  fs::remove(path);
}

TEST(UrdfLoaderErrors, LinkWithTwoParents) {
  TestRobot t;  // urdfdom accepts this; the loader must not.
  t.extra = R"(<joint name="z_extra_joint" type="fixed"><parent link="base_link"/>)"
            R"(<child link="leg1_ball"/></joint>)";
  EXPECT_TRUE(ThrowsInputError(Loading(t),
                               "^inline\\.urdf: link 'leg1_ball' is the child of several joints "
                               "\\('leg1_ball_joint', 'z_extra_joint'\\)"));
}

TEST(UrdfLoaderErrors, NanInOrigin) {
  TestRobot t;  // urdfdom refuses "nan" itself; its reason is passed on
  t.active_xyz[1] = "nan 0 0";
  EXPECT_TRUE(ThrowsInputError(Loading(t), "^inline\\.urdf: not valid URDF: .*\\[nan\\].*leg2_active_joint"));
}

TEST(UrdfLoaderErrors, InfiniteComposedOrigin) {
  TestRobot t;  // finite numbers whose composition overflows
  t.active_xyz[0] = "1.7e308 0 0";
  t.passive_xyz[0] = "1.7e308 0 0";
  EXPECT_TRUE(ThrowsInputError(Loading(t),
                               "^inline\\.urdf: joint 'leg1_passive_joint': knee position is not finite$"));
}

TEST(UrdfLoaderErrors, ZeroAxis) {
  TestRobot t;
  t.active_axis[1] = "0 0 0";
  EXPECT_TRUE(ThrowsInputError(Loading(t), "^inline\\.urdf: joint 'leg2_active_joint': axis is zero$"));
}

TEST(UrdfLoaderErrors, AxisNotNormalToLegPlane) {
  TestRobot t;
  t.active_axis[0] = "0 0 1";
  EXPECT_TRUE(ThrowsInputError(Loading(t),
                               "^inline\\.urdf: joint 'leg1_active_joint': axis .* is not parallel "
                               "to the leg-plane normal"));
  TestRobot p;
  p.passive_axis[2] = "1 0 0";
  EXPECT_TRUE(
      ThrowsInputError(Loading(p), "^inline\\.urdf: joint 'leg3_passive_joint': axis .* is not parallel"));
}

TEST(UrdfLoaderErrors, KneeOrBallOutOfLegPlane) {
  TestRobot t;
  t.passive_xyz[1] = "0.7 0.01 0";
  EXPECT_TRUE(ThrowsInputError(Loading(t),
                               "^inline\\.urdf: joint 'leg2_passive_joint': knee is 0\\.01 m off "
                               "the plane of leg 'leg2_active_joint'$"));
  TestRobot b;
  b.ball_xyz[2] = "0.775 -0.02 0";
  EXPECT_TRUE(
      ThrowsInputError(Loading(b), "^inline\\.urdf: link 'leg3_ball': ball centre is -?0\\.02 m off"));
}

TEST(UrdfLoaderErrors, UnequalLegs) {
  TestRobot t;
  t.l[1] = 0.71;
  EXPECT_TRUE(ThrowsInputError(Loading(t),
                               "^inline\\.urdf: leg lengths differ: l = 0\\.7 \\(leg1_active_joint\\) "
                               "vs 0\\.71 \\(leg2_active_joint\\)$"));
  TestRobot r;
  r.r[2] = 0.7;
  EXPECT_TRUE(
      ThrowsInputError(Loading(r), "passive lengths differ: r = 0\\.775 \\(leg1_active_joint\\) vs 0\\.7 "));
  TestRobot b;
  b.b[0] = 0.5;
  EXPECT_TRUE(ThrowsInputError(Loading(b), "base radii differ: b = 0\\.5 "));
  TestRobot a;
  a.a[1] = 0.6;
  EXPECT_TRUE(
      ThrowsInputError(Loading(a), "platform radii differ: a = 0\\.55 \\(leg1_active_joint\\) vs 0\\.6 "));
  TestRobot z;
  z.base_z[2] = 0.1;
  EXPECT_TRUE(ThrowsInputError(Loading(z), "active joint heights differ"));
}

TEST(UrdfLoaderErrors, LegsNot120DegApart) {
  TestRobot t;
  t.psi_deg = {0, 100, 240};
  EXPECT_TRUE(ThrowsInputError(Loading(t),
                               "^inline\\.urdf: legs are not 120 deg apart \\(azimuths 0, 100, 240 deg\\)$"));
  TestRobot s;
  s.psi_deg = {0, 120, 120};
  EXPECT_TRUE(ThrowsInputError(Loading(s), "legs are not 120 deg apart \\(azimuths 0, 120, 120 deg\\)"));
}

TEST(UrdfLoaderErrors, PrismaticJoint) {
  TestRobot t;
  t.active_type[1] = "prismatic";
  EXPECT_TRUE(ThrowsInputError(Loading(t),
                               "^inline\\.urdf: joint 'leg2_active_joint' has type prismatic; a leg "
                               "needs revolute or continuous joints$"));
  TestRobot p;
  p.passive_type[0] = "prismatic";
  EXPECT_TRUE(ThrowsInputError(Loading(p), "^inline\\.urdf: joint 'leg1_passive_joint' has type prismatic"));
}

TEST(UrdfLoaderErrors, WrongNumberOfLegs) {
  TestRobot t;
  t.has_leg[2] = false;
  t.has_socket[2] = false;
  EXPECT_TRUE(ThrowsInputError(Loading(t),
                               "^inline\\.urdf: expected 3 legs \\(revolute joints from 'base_link'\\), "
                               "found 2$"));
  TestRobot f;
  f.extra =
      R"(<link name="x"/><joint name="leg4_active_joint" type="revolute"><parent link="base_link"/>)"
      R"(<child link="x"/><axis xyz="0 1 0"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>)";
  EXPECT_TRUE(
      ThrowsInputError(Loading(f), "expected 3 legs \\(revolute joints from 'base_link'\\), found 4$"));
}

TEST(UrdfLoaderErrors, NoPlatform) {
  TestRobot t;
  t.platform_joint_type = "fixed";
  EXPECT_TRUE(ThrowsInputError(Loading(t), "^inline\\.urdf: no floating joint from 'base_link'"));
  TestRobot two;
  two.extra = R"(<link name="p2"/><joint name="platform2_joint" type="floating"><parent link="base_link"/>)"
              R"(<child link="p2"/></joint>)";
  EXPECT_TRUE(ThrowsInputError(Loading(two),
                               "several floating joints from 'base_link' \\('platform2_joint', "
                               "'platform_joint'\\)"));
}

TEST(UrdfLoaderErrors, MissingOrAmbiguousSocket) {
  TestRobot t;
  t.has_socket[1] = false;
  EXPECT_TRUE(ThrowsInputError(Loading(t),
                               "^inline\\.urdf: no platform socket for leg 'leg2_active_joint': "
                               "expected a link fixed to 'platform_link' at azimuth 120 deg$"));
  TestRobot s;
  s.extra = R"(<link name="marker"/><joint name="marker_joint" type="fixed"><parent link="platform_link"/>)"
            R"(<child link="marker"/><origin xyz="0.3 0 0.05"/></joint>)";
  EXPECT_TRUE(ThrowsInputError(Loading(s),
                               "several platform sockets for leg 'leg1_active_joint' at azimuth 0 deg "
                               "\\('marker', 'platform_socket1'\\)"));
}

TEST(UrdfLoaderErrors, MissingOrAmbiguousBall) {
  TestRobot t;
  t.has_ball[0] = false;
  EXPECT_TRUE(ThrowsInputError(Loading(t),
                               "^inline\\.urdf: passive link 'leg1_passive_link' has no fixed child link"));
  TestRobot s;
  s.extra = R"(<link name="leg1_cover"/><joint name="leg1_cover_joint" type="fixed">)"
            R"(<parent link="leg1_passive_link"/><child link="leg1_cover"/></joint>)";
  EXPECT_TRUE(ThrowsInputError(Loading(s),
                               "passive link 'leg1_passive_link' has several fixed child links "
                               "\\('leg1_ball', 'leg1_cover'\\)"));
}

TEST(UrdfLoaderErrors, ExtraMovingJoints) {
  TestRobot t;
  t.extra =
      R"(<link name="x"/><joint name="x_joint" type="revolute"><parent link="leg2_passive_link"/>)"
      R"(<child link="x"/><axis xyz="0 1 0"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>)";
  EXPECT_TRUE(ThrowsInputError(Loading(t),
                               "joint 'x_joint' has type revolute and hangs from passive link "
                               "'leg2_passive_link'"));
  TestRobot k;
  k.extra = R"(<link name="x"/><joint name="x_joint" type="continuous"><parent link="leg3_active_link"/>)"
            R"(<child link="x"/><axis xyz="0 1 0"/></joint>)";
  EXPECT_TRUE(ThrowsInputError(Loading(k),
                               "active link 'leg3_active_link' of joint 'leg3_active_joint' has 2 "
                               "revolute child joints \\('leg3_passive_joint', 'x_joint'\\)"));
  TestRobot f;
  f.extra = R"(<link name="m"/><joint name="m_joint" type="fixed"><parent link="base_link"/>)"
            R"(<child link="m"/></joint>)"
            R"(<link name="x"/><joint name="x_joint" type="revolute"><parent link="m"/><child link="x"/>)"
            R"(<axis xyz="0 1 0"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>)";
  EXPECT_TRUE(ThrowsInputError(Loading(f),
                               "joint 'x_joint' has type revolute but its parent 'm' is fixed to "
                               "'base_link'"));
  TestRobot p;
  p.extra =
      R"(<link name="x"/><joint name="x_joint" type="prismatic"><parent link="platform_link"/>)"
      R"(<child link="x"/><axis xyz="0 0 1"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>)";
  EXPECT_TRUE(
      ThrowsInputError(Loading(p), "joint 'x_joint' has type prismatic and hangs from platform link"));
}

TEST(UrdfLoaderErrors, NonPositiveDimensions) {
  TestRobot t;
  t.active_link_body[0] = R"(<collision><geometry><box size="0.7 0 0.05"/></geometry></collision>)";
  EXPECT_TRUE(ThrowsInputError(Loading(t),
                               "^inline\\.urdf: link 'leg1_active_link' collision 0: box size must be "
                               "positive"));
  TestRobot c;
  c.active_link_body[2] =
      R"(<collision><geometry><box size="0.7 0.05 0.05"/></geometry></collision>)"
      R"(<collision><geometry><cylinder radius="-0.1" length="0.3"/></geometry></collision>)";
  EXPECT_TRUE(ThrowsInputError(Loading(c),
                               "link 'leg3_active_link' collision 1: cylinder radius and length must "
                               "be positive"));
  TestRobot s;
  s.active_link_body[1] = R"(<collision><geometry><sphere radius="0"/></geometry></collision>)";
  EXPECT_TRUE(
      ThrowsInputError(Loading(s), "link 'leg2_active_link' collision 0: sphere radius must be positive"));
  TestRobot b;
  b.b = {0, 0, 0};
  EXPECT_TRUE(ThrowsInputError(Loading(b), "joint 'leg1_active_joint': lies on the central axis"));
  TestRobot l;
  l.passive_xyz[0] = "0 0 0";
  EXPECT_TRUE(
      ThrowsInputError(Loading(l), "joint 'leg1_passive_joint': knee coincides with the active joint"));
  TestRobot r;
  r.ball_xyz[0] = "0 0 0";
  EXPECT_TRUE(ThrowsInputError(Loading(r), "link 'leg1_ball': ball centre coincides with the knee"));
}

TEST(UrdfLoaderErrors, DimensionsAboveTheRatioSolvePoseRoundsWithinItsAllowanceAreImpossible) {
  // (a + b + |heights|) / (l + r) <= kMaxDimensionRatio (robot_model.h), here l + r = 1.475 m.
  const double reach = 0.7 + 0.775, allowed = kMaxDimensionRatio * reach;
  TestRobot high;  // the legs' base joints high above the base: a + b = 1.1 m
  high.base_z = {1, 1, 1};
  for (double& z : high.base_z) z = allowed - 1.1 - 1e-9;
  EXPECT_NO_THROW(Load(high));
  for (double& z : high.base_z) z = allowed - 1.1 + 1e-9;
  EXPECT_TRUE(ThrowsInputError(Loading(high),
                               "^inline\\.urdf: joint 'leg1_active_joint': impossible dimensions: "
                               "a \\+ b \\+ \\|heights\\| = 14\\.75 m .* above 10"));
  TestRobot wide;  // a platform and a base far wider than the legs reach
  wide.a = wide.b = {8, 8, 8};
  EXPECT_TRUE(
      ThrowsInputError(Loading(wide), "^inline\\.urdf: link 'platform_socket1': impossible dimensions"));
  TestRobot short_legs;  // l + r = 0.1 m, a = b = 0.55 m (equal terms: the socket is named)
  short_legs.l = short_legs.r = {0.05, 0.05, 0.05};
  EXPECT_TRUE(
      ThrowsInputError(Loading(short_legs),
                       "^inline\\.urdf: link 'platform_socket1': impossible dimensions: .* is 11 times "
                       "l \\+ r = 0\\.1 m"));
}

TEST(UrdfLoaderErrors, InvertedLimits) {
  TestRobot t;
  t.limit = R"(<limit lower="1" upper="-1" effort="1" velocity="1"/>)";
  EXPECT_TRUE(
      ThrowsInputError(Loading(t), "joint 'leg1_active_joint': lower limit 1 rad > upper limit -1 rad"));
}

// ---------------------------------------------------------------------------------------------------
// Issue 37: malformed input that urdfdom passes over in silence must never make the robot smaller.

TEST(UrdfLoaderHostile, MalformedCollisionElementIsAnErrorNotADroppedShape) {
  // Each of these made urdfdom log an error and empty the link's collision list (exit 0 before).
  const char* bodies[] = {
      R"(<collision><geometry><box size="0.7 nan 0.05"/></geometry></collision>)",
      R"(<collision><geometry><box size="0.7 inf 0.05"/></geometry></collision>)",
      R"(<collision><geometry><box size="0.7 0.05"/></geometry></collision>)",
      R"(<collision><geometry><box size="0.7 0.05 0.05 0.05"/></geometry></collision>)",
      R"(<collision><geometry><box size="0,7 0.05 0.05"/></geometry></collision>)",
      R"(<collision><geometry><box/></geometry></collision>)",
      R"(<collision><geometry><cylinder length="0.3"/></geometry></collision>)",
      R"(<collision><geometry><mesh/></geometry></collision>)",
      R"(<collision><origin xyz="inf 0 0"/><geometry><box size="0.7 0.05 0.05"/></geometry></collision>)",
  };
  for (const char* body : bodies) {
    TestRobot t;
    t.active_link_body[0] =
        std::string(R"(<collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>)") + body;
    EXPECT_TRUE(ThrowsInputError(Loading(t), "^inline\\.urdf: not valid URDF: .*leg1_active_link")) << body;
  }
}

TEST(UrdfLoaderHostile, ElementsUrdfdomWouldIgnoreOrDropAreErrors) {
  const std::pair<const char*, const char*> cases[] = {
      {R"(<colision><geometry><box size="0.1 0.1 0.1"/></geometry></colision>)",
       R"(^inline\.urdf:\d+: <colision>: unknown element inside <link>)"},
      {R"(<collision><geometry><box size="0.1 0.1 0.1"/></geometry><geometry><box size="1 1 1"/></geometry></collision>)",
       R"(<geometry>: a second <geometry> inside <collision>; urdfdom would drop it)"},
      {R"(<collision><origin xzy="1 0 0"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision>)",
       R"(<origin>: unknown attribute 'xzy' \(the URDF defines xyz, rpy\))"},
      {R"(<collision><geometry><box size="0.1 0.1 0.1"/><box size="1 1 1"/></geometry></collision>)",
       R"(<geometry>: holds 2 shapes; it must hold exactly one)"},
      {R"(<collision><geometry><box size="0.1 0.1 0.1" sise="1 1 1"/></geometry></collision>)",
       R"(<box>: unknown attribute 'sise')"},
      {R"(<collision><geometry><capsule radius="0.1" length="1"/></geometry></collision>)",
       R"(Unknown geometry type 'capsule')"},
      {R"(<collision name="c"/>)", R"(Could not parse collision element for Link \[leg1_active_link\])"},
  };
  for (const auto& [body, pattern] : cases) {
    TestRobot t;
    t.active_link_body[0] = body;
    EXPECT_TRUE(ThrowsInputError(Loading(t), pattern)) << body;
  }
  TestRobot limit;
  limit.limit = R"(<limit lowr="-0.5" upper="2.6" effort="1" velocity="1"/>)";
  EXPECT_TRUE(ThrowsInputError(Loading(limit), R"(<limit>: unknown attribute 'lowr')"));
  // Extensions (a namespace prefix) and elements swz does not read pass.
  TestRobot ok;
  ok.active_link_body[0] =
      R"(<drake:proximity_properties/><visual><geometry><box size="0.1 0.1 0.1"/></geometry>)"
      R"(<material name="m"><color rgba="1 0 0 1"/></material></visual>)";
  ok.extra = R"(<gazebo reference="base_link"><foo/></gazebo><transmission name="t"/>)";
  EXPECT_EQ(Load(ok).bodies[static_cast<int>(ActiveBody(0))].visuals.size(), 1u);
}

TEST(UrdfLoaderHostile, XmlThatTinyXmlReadsButIsNotXmlIsRefused) {
  // urdfdom's TinyXML takes </b> for the end of <a>; TinyXML-2 does not.
  TestRobot t;
  t.active_link_body[0] = R"(<collision><geometry><box size="0.1 0.1 0.1"/></geometry></colision>)";
  EXPECT_THROW(Load(t), InputError);
}

TEST(UrdfLoaderHostile, HugeAxisNormalisesAsTheUnitAxis) {
  TestRobot t;
  t.active_axis = {"0 -1e200 0", "0 -1e300 0", "0 -1.7e308 0"};
  t.passive_axis[1] = "0 -1e-200 0";  // tiny: refused as zero, as before
  EXPECT_TRUE(ThrowsInputError(Loading(t), "joint 'leg2_passive_joint': axis is zero"));
  t.passive_axis[1] = "0 -1 0";
  const RobotModel m = Load(t);
  for (const LegModel& leg : m.legs) {
    EXPECT_EQ(leg.active.axis_J, Eigen::Vector3d(0, -1, 0));
  }
  const RobotModel reference = Load(TestRobot{});
  EXPECT_EQ(m.legs[0].theta_sign, reference.legs[0].theta_sign);
}

TEST(UrdfLoaderHostile, TextTheXmlParsersCannotReadIsNamed) {
  const std::string xml = TestRobot{}.Xml();
  std::string utf16 = "\xFF\xFE";
  for (const char c : xml) utf16 += std::string{c, '\0'};
  EXPECT_TRUE(ThrowsInputError([&] { LoadRobotModelFromString(utf16, "wide.urdf"); },
                               "^wide\\.urdf: UTF-16 or UTF-32 text; a URDF/SRDF file must be UTF-8"));
  EXPECT_TRUE(ThrowsInputError(
      [&] { LoadRobotModelFromString("<!DOCTYPE robot [<!ENTITY e \"x\">]>\n" + xml, "dtd.urdf"); },
      "^dtd\\.urdf:1: a DOCTYPE with an internal subset"));
  std::string nul = xml;
  nul.insert(nul.find("base_link") + 4, std::string(1, '\0'));
  EXPECT_TRUE(ThrowsInputError([&] { LoadRobotModelFromString(nul, "nul.urdf"); },
                               R"(^nul\.urdf:2: a NUL byte \(offset \d+\); a URDF/SRDF file is text$)"));
  std::string attributes = xml;
  std::string many;
  for (int k = 0; k < 257; ++k) many += " x" + std::to_string(k) + "=\"1\"";
  attributes.insert(attributes.find("<link name=\"base_link\"") + 6, many.substr(1) + " ");
  EXPECT_TRUE(ThrowsInputError([&] { LoadRobotModelFromString(attributes, "attrs.urdf"); },
                               "^attrs\\.urdf:2: an element with more than 256 attributes"));
  // A processing instruction is valid XML: read past, by both parsers.
  std::string pi = xml;
  pi.insert(pi.find("<link"), "<?swz note?>\n");
  EXPECT_EQ(LoadRobotModelFromString(pi, "pi.urdf").name, "test_3rrs");
}

}  // namespace
}  // namespace swz
