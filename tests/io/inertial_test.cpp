// SPDX-License-Identifier: BSD-3-Clause
// The shipped URDFs' <inertial> elements (written by tools/make_meshes.py: 2700 kg/m^3 times the
// collision geometry) against an independent computation from the geometry swz loads: boxes in closed
// form, meshes by the divergence theorem over swz's own triangles.
#include <gtest/gtest.h>

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <map>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "swz/robot_loader.h"
#include "test_robots.h"

namespace swz {
namespace {

constexpr double kDensity_kg_m3 = 2700;

/// Volume, integral of x and integral of x x^T of a shape, in its body frame.
struct Moments {
  double volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
};

Moments ShapeMoments(const CollisionShape& shape) {
  Moments m;  // in the shape frame first
  if (shape.type == CollisionShape::Type::kBox) {
    const Eigen::Vector3d s = shape.box_size_m;
    m.volume = s.prod();
    m.second = (m.volume / 12 * s.cwiseProduct(s)).asDiagonal();
  } else {
    // Each triangle with the origin is a signed tetrahedron; its moments are exact for polynomials.
    for (int t = 0; t < static_cast<int>(shape.mesh->triangles.size()); ++t) {
      const auto c = shape.mesh->Corners(t);
      const double v = shape.mesh->orientation * c[0].dot(c[1].cross(c[2])) / 6;
      const Eigen::Vector3d sum = c[0] + c[1] + c[2];
      m.volume += v;
      m.first += v * sum / 4;
      m.second += v / 20 *
                  (c[0] * c[0].transpose() + c[1] * c[1].transpose() + c[2] * c[2].transpose() +
                   sum * sum.transpose());
    }
  }
  const Eigen::Matrix3d R = shape.X_BodyShape.linear();
  const Eigen::Vector3d t = shape.X_BodyShape.translation();
  Moments placed;
  placed.volume = m.volume;
  placed.first = R * m.first + m.volume * t;
  const Eigen::Vector3d r1 = R * m.first;
  placed.second =
      R * m.second * R.transpose() + t * r1.transpose() + r1 * t.transpose() + m.volume * t * t.transpose();
  return placed;
}

TEST(Inertials, EveryMovingLinkCarriesTheMassAndInertiaOfItsCollisionGeometry) {
  for (const char* robot : {"robots/3rrs_iztech.urdf", "robots/3rrs_iztech_mesh.urdf"}) {
    SCOPED_TRACE(robot);
    const RobotModel model = LoadRobot(test::SourcePath(robot));
    const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(test::SourcePath(robot));
    ASSERT_TRUE(urdf);
    EXPECT_FALSE(urdf->getRoot()->inertial) << "the fixed root has none (KDL refuses one)";
    std::map<std::string, Moments> of_link;  // summed over the link's collisions, in its body's frame
    std::map<std::string, bool> is_body_frame;
    for (const BodyModel& body : model.bodies) {
      for (const CollisionShape& shape : body.shapes) {
        const Moments m = ShapeMoments(shape);
        Moments& sum = of_link[shape.link_name];
        sum.volume += m.volume;
        sum.first += m.first;
        sum.second += m.second;
        is_body_frame[shape.link_name] = shape.link_name == body.name;
      }
    }
    // Relative tolerance: 1e-8 for boxes (the URDF prints 9 digits); 1e-6 where a mesh is involved, as
    // swz reads the STL files' coordinates in single precision (assimp), the generator had them exact.
    std::map<std::string, bool> has_mesh;
    for (const BodyModel& body : model.bodies) {
      for (const CollisionShape& shape : body.shapes) {
        has_mesh[shape.link_name] = has_mesh[shape.link_name] || shape.type == CollisionShape::Type::kMesh;
      }
    }
    int compared = 0;
    for (const auto& [name, m] : of_link) {
      if (name == model.body(BodyId::kBase).name) continue;
      SCOPED_TRACE(name);
      const urdf::LinkConstSharedPtr link = urdf->getLink(name);
      ASSERT_TRUE(link && link->inertial);
      const urdf::Inertial& in = *link->inertial;
      const double tolerance = has_mesh[name] ? 1e-6 : 1e-8;
      EXPECT_NEAR(in.mass, kDensity_kg_m3 * m.volume, tolerance * in.mass);
      if (!is_body_frame[name]) continue;  // a link fixed to its body: its own frame is not kept
      const Eigen::Vector3d c = m.first / m.volume;
      EXPECT_LT(
          (Eigen::Vector3d(in.origin.position.x, in.origin.position.y, in.origin.position.z) - c).norm(),
          tolerance);
      const Eigen::Matrix3d about_c = m.second - m.volume * c * c.transpose();
      const Eigen::Matrix3d I = kDensity_kg_m3 * (about_c.trace() * Eigen::Matrix3d::Identity() - about_c);
      Eigen::Matrix3d urdf_I;
      urdf_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      EXPECT_LT((urdf_I - I).norm(), 10 * tolerance * I.norm()) << "\n" << urdf_I << "\nvs\n" << I;
      // A physical inertia: positive definite, each principal moment at most the sum of the others.
      const Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(urdf_I).eigenvalues();
      EXPECT_GT(principal.minCoeff(), 0);
      EXPECT_LE(principal.maxCoeff(), principal.sum() - principal.maxCoeff() + 1e-12);
      ++compared;
    }
    EXPECT_EQ(compared, 7) << "three active, three passive links and the platform";
  }
}

}  // namespace
}  // namespace swz
