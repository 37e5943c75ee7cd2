// SPDX-License-Identifier: BSD-3-Clause
// A model written by WriteRobotUrdf reads back as the same robot: the shipped box and mesh robots and a
// varied design of a sweep, compared field by field and by the certified radii of slices.
#include "swz/urdf_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "swz/angles.h"
#include "swz/design_variation.h"
#include "swz/robot_loader.h"
#include "swz/slice_search.h"
#include "test_robots.h"

namespace swz {
namespace {

void ExpectSameRobot(const RobotModel& a, const RobotModel& b, double tolerance_m) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_NEAR(a.base_radius_m, b.base_radius_m, 1e-12);
  EXPECT_NEAR(a.platform_radius_m, b.platform_radius_m, 1e-12);
  EXPECT_NEAR(a.active_length_m, b.active_length_m, 1e-12);
  EXPECT_NEAR(a.passive_length_m, b.passive_length_m, 1e-12);
  EXPECT_TRUE(a.X_B_PlatformJointOrigin.isApprox(b.X_B_PlatformJointOrigin, 1e-12));
  for (int i = 0; i < 3; ++i) {
    const LegModel &p = a.legs[i], &q = b.legs[i];
    EXPECT_EQ(p.active.name, q.active.name);
    EXPECT_NEAR(p.active.lower_rad, q.active.lower_rad, 1e-15);
    EXPECT_NEAR(p.passive.upper_rad, q.passive.upper_rad, 1e-15);
    EXPECT_NEAR(p.theta_at_zero_rad, q.theta_at_zero_rad, 1e-12);
    EXPECT_EQ(p.theta_sign, q.theta_sign);
    EXPECT_NEAR(p.phi_rel_at_zero_rad, q.phi_rel_at_zero_rad, 1e-12);
    EXPECT_EQ(p.phi_rel_sign, q.phi_rel_sign);
    EXPECT_TRUE(p.X_PassiveBall.isApprox(q.X_PassiveBall, 1e-12));
    EXPECT_TRUE(p.X_PlatformSocket.isApprox(q.X_PlatformSocket, 1e-12));
    EXPECT_EQ(p.ball_max_tilt_rad, q.ball_max_tilt_rad);
  }
  for (int body = 0; body < kNumBodies; ++body) {
    const auto &sa = a.bodies[body].shapes, &sb = b.bodies[body].shapes;
    ASSERT_EQ(sa.size(), sb.size()) << a.bodies[body].name;
    for (size_t k = 0; k < sa.size(); ++k) {
      SCOPED_TRACE(sa[k].link_name + "#" + std::to_string(sa[k].index_in_link));
      EXPECT_EQ(sa[k].link_name, sb[k].link_name);
      EXPECT_EQ(sa[k].type, sb[k].type);
      EXPECT_TRUE(sa[k].X_BodyShape.isApprox(sb[k].X_BodyShape, 1e-12));
      EXPECT_LT((sa[k].box_size_m - sb[k].box_size_m).norm(), 1e-15);
      if (sa[k].type == CollisionShape::Type::kMesh) {
        ASSERT_EQ(sa[k].mesh->triangles.size(), sb[k].mesh->triangles.size());
        ASSERT_EQ(sa[k].mesh->vertices_S.size(), sb[k].mesh->vertices_S.size());
        for (size_t v = 0; v < sa[k].mesh->vertices_S.size(); ++v) {
          EXPECT_LT((sa[k].mesh->vertices_S[v] - sb[k].mesh->vertices_S[v]).norm(), tolerance_m);
        }
      }
    }
  }
  ASSERT_EQ(a.disabled_collisions.size(), b.disabled_collisions.size());
}

void ExpectSameRadii(const RobotModel& a, const RobotModel& b, double z_m, double tolerance_deg) {
  SliceSearchOptions options;
  options.angle_step_rad = DegToRad(0.5);
  const SliceResult ra = SearchSlice(a, z_m, options), rb = SearchSlice(b, z_m, options);
  EXPECT_NEAR(RadToDeg(ra.s1.radius_rad), RadToDeg(rb.s1.radius_rad), tolerance_deg);
  EXPECT_NEAR(RadToDeg(ra.s2.radius_rad), RadToDeg(rb.s2.radius_rad), tolerance_deg);
  EXPECT_NEAR(RadToDeg(ra.s3.radius_rad), RadToDeg(rb.s3.radius_rad), tolerance_deg);
  EXPECT_EQ(ra.s3.limit, rb.s3.limit);
  EXPECT_EQ(ra.s3.limiting_element, rb.s3.limiting_element);
}

TEST(UrdfWriter, WrittenRobotsReadBackAsTheSameRobot) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "swz_urdf_writer_test";
  std::filesystem::remove_all(dir);
  const RobotModel box = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const RobotModel mesh = LoadRobot(test::SourcePath("robots/3rrs_iztech_mesh.urdf"));
  DesignParameters params;  // a design of a sweep: every dimension changed, cones re-aimed
  params.platform_radius_m = 0.5;
  params.base_radius_m = 0.6;
  params.active_length_m = 0.75;
  params.passive_length_m = 0.8;
  params.ball_max_tilt_rad = DegToRad(35);
  const VariedDesign varied = VaryDesign(mesh, params, {Branch::kOut, Branch::kOut, Branch::kOut});
  ASSERT_TRUE(varied.model) << varied.error.reason;
  struct Case {
    const char* name;
    const RobotModel* model;
    double tolerance_m;  // meshes go through single-precision STL
  };
  for (const Case& c :
       {Case{"box", &box, 0}, Case{"mesh", &mesh, 1e-6}, Case{"design", &*varied.model, 1e-6}}) {
    SCOPED_TRACE(c.name);
    const std::string path = (dir / c.name / "robot.urdf").string();
    std::filesystem::create_directories(dir / c.name);
    WriteRobotUrdf(*c.model, path);
    const RobotModel again = LoadRobot(path);  // the .srdf beside it
    EXPECT_EQ(again.srdf_path, (dir / c.name / "robot.srdf").string());
    ExpectSameRobot(*c.model, again, std::max(c.tolerance_m, 1e-15));
    for (double z : {0.6, 0.95}) ExpectSameRadii(*c.model, again, z, c.tolerance_m > 0 ? 1e-4 : 1e-9);
  }
  std::filesystem::remove_all(dir);
}

// Two designs written into one folder (issue 36): each keeps meshes of its own (meshes/STEM/), so the
// second never overwrites the first's; each reads back as the same robot as when written alone.
TEST(UrdfWriter, TwoDesignsInOneFolderKeepTheirOwnMeshes) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "swz_urdf_writer_two_designs";
  std::filesystem::remove_all(dir);
  const RobotModel mesh = LoadRobot(test::SourcePath("robots/3rrs_iztech_mesh.urdf"));
  std::vector<RobotModel> designs;
  for (const double a_m : {0.5, 0.6}) {
    DesignParameters params;
    params.platform_radius_m = a_m;
    const VariedDesign varied = VaryDesign(mesh, params, {Branch::kOut, Branch::kOut, Branch::kOut});
    ASSERT_TRUE(varied.model) << varied.error.reason;
    designs.push_back(*varied.model);
  }
  const std::vector<std::string> first = WriteRobotUrdf(designs[0], (dir / "a05.urdf").string());
  const std::vector<std::string> second = WriteRobotUrdf(designs[1], (dir / "a06.urdf").string());
  ASSERT_GT(first.size(), 2u);  // URDF, SRDF, meshes
  EXPECT_EQ(first.size(), second.size());
  for (size_t k = 2; k < first.size(); ++k) {
    EXPECT_EQ(std::filesystem::path(first[k]).parent_path(), dir / "meshes" / "a05");
    EXPECT_EQ(std::filesystem::path(second[k]).parent_path(), dir / "meshes" / "a06");
  }
  const RobotModel a05 = LoadRobot((dir / "a05.urdf").string()), a06 = LoadRobot((dir / "a06.urdf").string());
  ExpectSameRobot(designs[0], a05, 1e-6);
  ExpectSameRobot(designs[1], a06, 1e-6);
  // As a fresh single design written alone.
  WriteRobotUrdf(designs[0], (dir / "alone" / "a05.urdf").string());
  ExpectSameRobot(LoadRobot((dir / "alone" / "a05.urdf").string()), a05, 1e-15);
  for (double z : {0.6, 0.95}) ExpectSameRadii(designs[0], a05, z, 1e-4);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swz
