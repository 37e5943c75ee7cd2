// SPDX-License-Identifier: BSD-3-Clause
// Design variation: a varied model closes its loops, equals a URDF edited by hand to the same
// dimensions, leaves the base untouched when nothing changes, and its stretched shapes enclose the
// stretched originals.
#include "swz/design_variation.h"

#include <gtest/gtest.h>

#include "swz/urdf_loader.h"

#include <random>

#include "swz/design_evaluation.h"
#include "swz/joint_limits.h"
#include "swz/link_poses.h"
#include "swz/robot_loader.h"
#include "swz/slice_search.h"
#include "swz/srdf_loader.h"
#include "swz/triangle_mesh.h"
#include "test_robots.h"

namespace swz {
namespace {

using test::SourcePath;

constexpr WorkingMode kOut{Branch::kOut, Branch::kOut, Branch::kOut};

RobotModel Base() {
  return LoadRobot(SourcePath("robots/3rrs_iztech.urdf"));
}

/// The design of tests/data/3rrs_iztech_edited.urdf.
DesignParameters EditedDesign() {
  DesignParameters p;
  p.platform_radius_m = 0.60;
  p.base_radius_m = 0.50;
  p.active_length_m = 0.75;
  p.passive_length_m = 0.80;
  p.link_section_scale = 1.25;
  return p;
}

void ExpectIsometryNear(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tol,
                        const std::string& what) {
  EXPECT_LE((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), tol) << what;
}

void ExpectShapesNear(const RobotModel& a, const RobotModel& b, double tol) {
  for (int body = 0; body < kNumBodies; ++body) {
    ASSERT_EQ(a.bodies[body].shapes.size(), b.bodies[body].shapes.size());
    for (size_t k = 0; k < a.bodies[body].shapes.size(); ++k) {
      const CollisionShape& sa = a.bodies[body].shapes[k];
      const CollisionShape& sb = b.bodies[body].shapes[k];
      const std::string what = sa.link_name + "#" + std::to_string(sa.index_in_link);
      EXPECT_EQ(sa.link_name, sb.link_name);
      EXPECT_LE((sa.box_size_m - sb.box_size_m).cwiseAbs().maxCoeff(), tol) << what;
      EXPECT_NEAR(sa.radius_m, sb.radius_m, tol) << what;
      EXPECT_NEAR(sa.length_m, sb.length_m, tol) << what;
      ExpectIsometryNear(sa.X_BodyShape, sb.X_BodyShape, tol, what);
    }
  }
}

TEST(DesignVariation, NothingChangedGivesTheBaseExactly) {
  const RobotModel base = Base();
  DesignParameters same;
  same.platform_radius_m = base.platform_radius_m;
  same.base_radius_m = base.base_radius_m;
  same.active_length_m = base.active_length_m;
  same.passive_length_m = base.passive_length_m;
  same.link_section_scale = 1.0;
  for (const DesignParameters& p : {DesignParameters{}, same}) {
    const VariedDesign v = VaryDesign(base, p);
    ASSERT_TRUE(v.model) << v.error.reason;
    ExpectShapesNear(*v.model, base, 0);
    for (int i = 0; i < 3; ++i) {
      ExpectIsometryNear(v.model->legs[i].X_PlatformSocket, base.legs[i].X_PlatformSocket, 0, "socket");
      ExpectIsometryNear(v.model->legs[i].passive.X_ParentJoint, base.legs[i].passive.X_ParentJoint, 0,
                         "knee");
    }
    SliceSearchOptions options;
    options.angle_step_rad = DegToRad(1);
    const SliceResult a = SearchSlice(base, 0.9, options), b = SearchSlice(*v.model, 0.9, options);
    EXPECT_EQ(a.s3.radius_rad, b.s3.radius_rad);
    EXPECT_EQ(a.s2.radius_rad, b.s2.radius_rad);
    EXPECT_EQ(a.pose_evaluations, b.pose_evaluations);
  }
}

TEST(DesignVariation, EqualsTheHandEditedUrdf) {
  const RobotModel edited =
      LoadRobot(SourcePath("tests/data/3rrs_iztech_edited.urdf"), SourcePath("robots/3rrs_iztech.srdf"));
  const VariedDesign v = VaryDesign(Base(), EditedDesign(), kOut);
  ASSERT_TRUE(v.model) << v.error.reason;
  const RobotModel& m = *v.model;
  EXPECT_NEAR(m.platform_radius_m, edited.platform_radius_m, 1e-12);
  EXPECT_NEAR(m.base_radius_m, edited.base_radius_m, 1e-12);
  EXPECT_NEAR(m.active_length_m, edited.active_length_m, 1e-12);
  EXPECT_NEAR(m.passive_length_m, edited.passive_length_m, 1e-12);
  for (int i = 0; i < 3; ++i) {
    const LegModel &a = m.legs[i], &b = edited.legs[i];
    EXPECT_LT((a.p_BoBi_B - b.p_BoBi_B).norm(), 1e-12);
    ExpectIsometryNear(a.active.X_ParentJoint, b.active.X_ParentJoint, 1e-12, "active joint");
    ExpectIsometryNear(a.passive.X_ParentJoint, b.passive.X_ParentJoint, 1e-12, "passive joint");
    ExpectIsometryNear(a.X_PassiveBall, b.X_PassiveBall, 1e-12, "ball");
    // The re-aimed socket: the hand edit took the home height from the same rule in closed form.
    ExpectIsometryNear(a.X_PlatformSocket, b.X_PlatformSocket, 1e-9, "socket");
    EXPECT_NEAR(a.theta_at_zero_rad, b.theta_at_zero_rad, 1e-12);
    EXPECT_NEAR(a.phi_rel_at_zero_rad, b.phi_rel_at_zero_rad, 1e-12);
    EXPECT_EQ(a.ball_max_tilt_rad, b.ball_max_tilt_rad);
  }
  ExpectShapesNear(m, edited, 1e-9);
  test::PoseSampler sampler(5);
  int solved = 0;
  for (int k = 0; k < 300; ++k) {
    const PlatformPose x = sampler.Next();
    const PoseSolution a = SolvePose(m, x, kOut), b = SolvePose(edited, x, kOut);
    ASSERT_EQ(a.reachable, b.reachable);
    if (!a.reachable) continue;
    ++solved;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(a.legs[i].q_active_rad, b.legs[i].q_active_rad, 1e-12);
      EXPECT_NEAR(a.legs[i].q_passive_rad, b.legs[i].q_passive_rad, 1e-12);
    }
  }
  EXPECT_GT(solved, 100);
  SliceSearchOptions options;
  options.angle_step_rad = DegToRad(1);
  for (double z : {0.6, 0.9, 1.2}) {
    const SliceResult a = SearchSlice(m, z, options), b = SearchSlice(edited, z, options);
    EXPECT_NEAR(a.s3.radius_rad, b.s3.radius_rad, 1e-6) << z;
    EXPECT_EQ(a.s3.limit, b.s3.limit) << z;
  }
}

TEST(DesignVariation, LoopsCloseThroughTheUrdfChainsOfRandomDesigns) {
  const RobotModel base = Base();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  int solved = 0;
  for (int design = 0; design < 20; ++design) {
    DesignParameters p;
    p.platform_radius_m = 0.35 + 0.4 * unit(rng);
    p.base_radius_m = 0.35 + 0.4 * unit(rng);
    p.active_length_m = 0.5 + 0.4 * unit(rng);
    p.passive_length_m = 0.5 + 0.5 * unit(rng);
    const VariedDesign v = VaryDesign(base, p, kOut);
    ASSERT_TRUE(v.model) << v.error.reason;
    test::PoseSampler sampler(static_cast<unsigned>(design));
    for (int k = 0; k < 100; ++k) {
      const PoseSolution s = SolvePose(*v.model, sampler.Next(), kOut);
      if (!s.reachable) continue;
      ++solved;
      EXPECT_LT(LoopClosureResidual(*v.model, Thetas(s), Phis(s), s).cwiseAbs().maxCoeff(), 1e-12);
      for (int i = 0; i < 3; ++i) {
        // The ball frame reached through the URDF joints coincides with the socket on the platform.
        const Eigen::Vector3d chain =
            LegBallPose(*v.model, i, s.legs[i].q_active_rad, s.legs[i].q_passive_rad).translation();
        EXPECT_LT((chain - PlatformBallPosition(*v.model, i, s.p_BoPo_B, s.R_BP)).norm(), 1e-12);
      }
    }
    // The cones were re-aimed: no ball tilt at the design's home pose.
    const auto home = HomeHeight(*v.model, kOut);
    ASSERT_TRUE(home);
    const PoseSolution s = SolvePose(*v.model, PlatformPose{0, 0, *home}, kOut);
    ASSERT_TRUE(s.reachable);
    const auto X = BodyPoses(*v.model, s);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(
          BallTilt(*v.model, i, X[static_cast<int>(PassiveBody(i))], X[static_cast<int>(BodyId::kPlatform)]),
          1e-6);
    }
  }
  EXPECT_GT(solved, 500);
}

/// A one-body test model: the active body of leg 1 carries `shapes`; l = 0.7 along +X.
RobotModel WithActiveShapes(const std::vector<CollisionShape>& shapes) {
  RobotModel m = test::IzmirInCode();
  m.bodies[static_cast<int>(ActiveBody(0))].shapes = shapes;
  return m;
}

CollisionShape Shape(CollisionShape::Type type, const Eigen::Isometry3d& X) {
  CollisionShape s;
  s.type = type;
  s.link_name = "leg1_active_link";
  s.X_BodyShape = X;
  s.box_size_m = Eigen::Vector3d(0.3, 0.05, 0.08);
  s.radius_m = 0.04;
  s.length_m = 0.2;
  return s;
}

/// Points of a shape's surface (box corners; cylinder rim samples; sphere samples), in the body frame.
std::vector<Eigen::Vector3d> SurfacePoints(const CollisionShape& s) {
  std::vector<Eigen::Vector3d> local;
  if (s.type == CollisionShape::Type::kBox) {
    for (int c = 0; c < 8; ++c) {
      local.push_back(0.5 * Eigen::Vector3d((c & 1 ? 1 : -1) * s.box_size_m.x(),
                                            (c & 2 ? 1 : -1) * s.box_size_m.y(),
                                            (c & 4 ? 1 : -1) * s.box_size_m.z()));
    }
  } else {
    for (int k = 0; k < 64; ++k) {
      const double t = 2 * kPi * k / 64;
      for (double z : {-1.0, 1.0}) {
        if (s.type == CollisionShape::Type::kCylinder) {
          local.emplace_back(s.radius_m * std::cos(t), s.radius_m * std::sin(t), 0.5 * z * s.length_m);
        } else {
          const double e = z * 0.6;
          local.emplace_back(s.radius_m * std::cos(e) * std::cos(t), s.radius_m * std::cos(e) * std::sin(t),
                             s.radius_m * std::sin(e));
        }
      }
    }
  }
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : local) out.push_back(s.X_BodyShape * p);
  return out;
}

bool Inside(const CollisionShape& s, const Eigen::Vector3d& p_Body, double tol) {
  const Eigen::Vector3d p = s.X_BodyShape.inverse() * p_Body;
  switch (s.type) {
    case CollisionShape::Type::kBox: return (p.cwiseAbs() - 0.5 * s.box_size_m).maxCoeff() <= tol;
    case CollisionShape::Type::kCylinder:
      return std::hypot(p.x(), p.y()) <= s.radius_m + tol && std::abs(p.z()) <= 0.5 * s.length_m + tol;
    case CollisionShape::Type::kSphere: return p.norm() <= s.radius_m + tol;
    case CollisionShape::Type::kMesh: return false;
  }
  return false;
}

TEST(DesignVariation, StretchedShapesEncloseTheStretchedOriginals) {
  const Eigen::Isometry3d aligned = Eigen::Translation3d(0.35, 0.02, 0) * Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d turned =
      Eigen::Translation3d(0.3, -0.05, 0.01) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  std::vector<CollisionShape> shapes;
  for (auto type :
       {CollisionShape::Type::kBox, CollisionShape::Type::kCylinder, CollisionShape::Type::kSphere}) {
    shapes.push_back(Shape(type, aligned));
    shapes.push_back(Shape(type, turned));
  }
  const RobotModel base = WithActiveShapes(shapes);
  for (const auto& [l, section] : {std::pair{0.9, 1.0}, {0.5, 1.0}, {0.7, 1.5}, {1.0, 0.6}}) {
    DesignParameters p;
    p.active_length_m = l;
    p.link_section_scale = section;
    p.cone_axis = ConeAxis::kFixed;
    const VariedDesign v = VaryDesign(base, p);
    ASSERT_TRUE(v.model) << v.error.reason;
    const double k = l / 0.7;
    const Eigen::Matrix3d M = Eigen::Vector3d(k, section, section).asDiagonal();
    const auto& after = v.model->bodies[static_cast<int>(ActiveBody(0))].shapes;
    for (size_t n = 0; n < shapes.size(); ++n) {
      for (const Eigen::Vector3d& q : SurfacePoints(shapes[n])) {
        EXPECT_TRUE(Inside(after[n], M * q, 1e-12)) << "shape " << n << " l " << l << " s " << section;
      }
    }
    // Aligned shapes are the exact image: the box's corners map onto the new box's corners, the
    // cylinder (axis across the link) keeps its rim samples on the new rim when the section scales alone.
    const std::vector<Eigen::Vector3d> corners = SurfacePoints(shapes[0]),
                                       new_corners = SurfacePoints(after[0]);
    for (size_t c = 0; c < corners.size(); ++c) EXPECT_LT((M * corners[c] - new_corners[c]).norm(), 1e-12);
    EXPECT_LT((after[0].X_BodyShape.translation() - M * aligned.translation()).norm(), 1e-15);
  }
  // The knee moved with l.
  DesignParameters p;
  p.active_length_m = 0.9;
  const VariedDesign v = VaryDesign(base, p);
  ASSERT_TRUE(v.model);
  EXPECT_NEAR(v.model->legs[0].passive.X_ParentJoint.translation().x(), 0.9, 1e-15);
}

/// A unit cube mesh (12 triangles) centred on its shape frame.
std::shared_ptr<const TriangleMesh> CubeMesh() {
  std::vector<Eigen::Vector3d> v;
  for (int c = 0; c < 8; ++c)
    v.emplace_back(c & 1 ? 0.05 : -0.05, c & 2 ? 0.02 : -0.02, c & 4 ? 0.03 : -0.03);
  const std::vector<std::array<int, 3>> t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},
                                             {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},
                                             {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return MakeTriangleMesh(v, t, "cube");
}

TEST(DesignVariation, MeshVerticesMapExactlyInAnyPose) {
  CollisionShape mesh =
      Shape(CollisionShape::Type::kMesh, Eigen::Translation3d(0.35, 0.01, -0.02) *
                                             Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()));
  mesh.mesh = CubeMesh();
  ASSERT_TRUE(mesh.mesh->closed()) << mesh.mesh->closed_defect;
  DesignParameters p;
  p.active_length_m = 1.05;
  p.link_section_scale = 0.8;
  p.cone_axis = ConeAxis::kFixed;
  const VariedDesign v = VaryDesign(WithActiveShapes({mesh}), p);
  ASSERT_TRUE(v.model) << v.error.reason;
  const CollisionShape& after = v.model->bodies[static_cast<int>(ActiveBody(0))].shapes[0];
  const Eigen::Matrix3d M = Eigen::Vector3d(1.5, 0.8, 0.8).asDiagonal();
  ASSERT_EQ(after.mesh->vertices_S.size(), 8u);
  for (size_t k = 0; k < 8; ++k) {
    const Eigen::Vector3d before_B = mesh.X_BodyShape * mesh.mesh->vertices_S[k];
    EXPECT_LT((after.X_BodyShape * after.mesh->vertices_S[k] - M * before_B).norm(), 1e-12) << k;
  }
  EXPECT_TRUE(after.mesh->closed());
  EXPECT_EQ(mesh.mesh->vertices_S[1], CubeMesh()->vertices_S[1]);  // the base's mesh is shared, not changed
  // A mesh shape whose triangles were never loaded cannot be stretched.
  mesh.mesh.reset();
  mesh.mesh_path = "/nowhere/part.stl";
  const VariedDesign refused = VaryDesign(WithActiveShapes({mesh}), p);
  EXPECT_FALSE(refused.model);
  EXPECT_NE(refused.error.reason.find("link 'leg1_active_link' collision 0"), std::string::npos)
      << refused.error.reason;
}

TEST(DesignVariation, TheMeshRobotsPlatesKeepTheirInnerEnd) {
  const RobotModel base = LoadRobot(SourcePath("robots/3rrs_iztech_mesh.urdf"));
  DesignParameters p;
  p.base_radius_m = base.base_radius_m - 0.05;
  p.active_length_m = 0.75;
  const VariedDesign v = VaryDesign(base, p);
  ASSERT_TRUE(v.model) << v.error.reason;
  int plates = 0;
  const auto& before = base.body(BodyId::kBase).shapes;
  const auto& after = v.model->body(BodyId::kBase).shapes;
  for (size_t k = 0; k < before.size(); ++k) {
    if (before[k].link_name != "base_link" || before[k].type != CollisionShape::Type::kMesh) continue;
    const Eigen::Vector3d c = before[k].X_BodyShape.translation();
    // Radial extent of the vertices along the leg whose azimuth is nearest.
    double best_gap = HUGE_VAL;
    Eigen::Vector3d u = base.legs[0].radial_B();
    for (const LegModel& l : base.legs) {
      const double gap = std::abs(std::remainder(std::atan2(c.y(), c.x()) - l.azimuth_rad(), 2 * kPi));
      if (gap < best_gap) {
        best_gap = gap;
        u = l.radial_B();
      }
    }
    auto extent = [&u](const CollisionShape& s) {
      double lo = HUGE_VAL, hi = -HUGE_VAL;
      for (const auto& vtx : s.mesh->vertices_S) {
        const double x = u.dot(s.X_BodyShape * vtx);
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
      return std::pair{lo, hi};
    };
    const auto [lo0, hi0] = extent(before[k]);
    const auto [lo1, hi1] = extent(after[k]);
    if (lo0 <= 1e-3) {  // a plate from the central axis: stretched
      ++plates;
      EXPECT_NEAR(lo1, lo0, 1e-12);
      EXPECT_NEAR(hi1, hi0 - 0.05, 1e-12);
    } else {  // the drive: moved
      EXPECT_NEAR(lo1, lo0 - 0.05, 1e-12);
      EXPECT_NEAR(hi1, hi0 - 0.05, 1e-12);
    }
  }
  EXPECT_EQ(plates, 3);
  DesignRunOptions options;
  options.run.z_min_m = 0.9;
  options.run.z_max_m = 0.9;
  options.run.threads = 1;
  options.run.slice.angle_step_rad = DegToRad(2);
  const DesignEvaluation e = EvaluateDesign(base, p, options);
  EXPECT_TRUE(e.valid) << e.reason;
  EXPECT_GT(e.max_r_s3_rad, 0);
}

TEST(DesignVariation, InvalidDesignsGiveAReason) {
  const RobotModel base = Base();
  auto reason = [&](const DesignParameters& p) {
    const VariedDesign v = VaryDesign(base, p);
    EXPECT_FALSE(v.model);
    return v.error.reason;
  };
  DesignParameters p;
  p.active_length_m = -0.1;
  EXPECT_NE(reason(p).find("l_m"), std::string::npos);
  // Issue 37: a dimension the loader would refuse is refused here, not written (design --l 1e-9).
  for (double tiny : {1e-9, kMinDimensionM}) {
    p = {};
    p.active_length_m = tiny;
    EXPECT_NE(reason(p).find("l_m = " + std::string(tiny == 1e-9 ? "1e-09" : "1e-06") +
                             " m must be finite and above 1e-06 m"),
              std::string::npos)
        << reason(p);
    p = {};
    p.platform_radius_m = tiny;
    EXPECT_NE(reason(p).find("a_m"), std::string::npos);
  }
  p = {};
  p.link_section_scale = 0;
  EXPECT_NE(reason(p).find("link_section_scale"), std::string::npos);
  // Issue 31: legs so short that (a + b + |heights|) / (l + r) exceeds kMaxDimensionRatio (the URDF
  // loader refuses such a robot; SolvePose would round its leg distances beyond the allowance).
  const double size = base.platform_radius_m + base.base_radius_m + std::abs(base.base_joint_height_m) +
                      std::abs(base.platform_ball_height_m);
  p = {};
  p.active_length_m = p.passive_length_m = 0.5 * size / kMaxDimensionRatio * (1 + 1e-6);
  EXPECT_TRUE(VaryDesign(base, p).model) << VaryDesign(base, p).error.reason;
  p.active_length_m = p.passive_length_m = 0.5 * size / kMaxDimensionRatio * (1 - 1e-6);
  EXPECT_NE(reason(p).find("impossible dimensions"), std::string::npos) << reason(p);
  p = {};
  p.ball_max_tilt_rad = DegToRad(200);
  EXPECT_NE(reason(p).find("ball_max_tilt_deg"), std::string::npos);
  p = {};
  p.active_lower_rad = 1.0;
  p.active_upper_rad = 0.5;
  EXPECT_NE(reason(p).find("active joint limits"), std::string::npos);
  p = {};
  p.platform_radius_m = 3.0;  // |a - b| > l + r
  EXPECT_NE(reason(p).find("cannot be assembled"), std::string::npos);
  // A shape from the central axis that a smaller base radius would shrink to nothing.
  RobotModel short_plate = base;
  CollisionShape plate =
      Shape(CollisionShape::Type::kBox, Eigen::Translation3d(0.05, 0, -0.2) * Eigen::Isometry3d::Identity());
  plate.link_name = "base_link";
  plate.box_size_m = Eigen::Vector3d(0.1, 0.1, 0.02);
  short_plate.bodies[static_cast<int>(BodyId::kBase)].shapes.push_back(plate);
  p = {};
  p.base_radius_m = 0.3;
  const VariedDesign v = VaryDesign(short_plate, p);
  ASSERT_FALSE(v.model);
  EXPECT_NE(v.error.reason.find("non-positive"), std::string::npos) << v.error.reason;
}

TEST(DesignVariation, FixedConeAxisKeepsTheSockets) {
  const RobotModel base = Base();
  DesignParameters p = EditedDesign();
  p.cone_axis = ConeAxis::kFixed;
  const VariedDesign v = VaryDesign(base, p);
  ASSERT_TRUE(v.model);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(v.model->legs[i].X_PlatformSocket.linear(), base.legs[i].X_PlatformSocket.linear());
  }
  EXPECT_NEAR(*HomeHeight(base, kOut), 0.9, 1e-6);  // the base's home, where its tilt is zero
}

}  // namespace
}  // namespace swz
