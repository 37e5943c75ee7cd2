// SPDX-License-Identifier: BSD-3-Clause
// Collision shapes for the interference tests: boxes, meshes, an L-shaped prism, and a robot holding
// one shape on the base and one on the platform.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "swz/robot_model.h"
#include "swz/triangle_mesh.h"
#include "test_robots.h"

namespace swz::test {

/// The 8 corners of a box of edge lengths `size_m` placed at X_B_Shape, in doubles (the exact distance
/// oracles' input).
inline std::vector<Eigen::Vector3d> BoxCorners_B(const Eigen::Isometry3d& X_B_Shape,
                                                 const Eigen::Vector3d& size_m) {
  std::vector<Eigen::Vector3d> corners;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d s(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1);
    corners.push_back(X_B_Shape * (0.5 * size_m).cwiseProduct(s));
  }
  return corners;
}

/// A robot with one shape on the base and one on the platform.
inline RobotModel TwoShapes(const CollisionShape& on_base, const CollisionShape& on_platform) {
  RobotModel model = IzmirInCode();
  model.bodies[static_cast<int>(BodyId::kBase)].shapes = {on_base};
  model.bodies[static_cast<int>(BodyId::kPlatform)].shapes = {on_platform};
  return model;
}

/// The closed box of edge lengths `size` (m) centred at the origin, as a mesh: 8 corners (bit k of a
/// corner's index set: +half along axis k), 12 triangles counter-clockwise seen from outside.
inline std::shared_ptr<const TriangleMesh> BoxMesh(const Eigen::Vector3d& size) {
  std::vector<Eigen::Vector3d> v;
  for (int c = 0; c < 8; ++c) {
    v.push_back(0.5 * Eigen::Vector3d(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1).cwiseProduct(size));
  }
  return MakeTriangleMesh(v,
                          {{0, 2, 1},
                           {1, 2, 3},
                           {4, 5, 6},
                           {5, 7, 6},
                           {0, 1, 4},
                           {1, 5, 4},
                           {2, 6, 3},
                           {3, 6, 7},
                           {0, 4, 2},
                           {2, 4, 6},
                           {1, 3, 5},
                           {3, 7, 5}},
                          "box");
}

inline CollisionShape BoxShape(const std::string& link, const Eigen::Vector3d& size_m) {
  CollisionShape s;
  s.link_name = link;
  s.box_size_m = size_m;
  return s;
}

inline CollisionShape MeshShape(const std::string& link, std::shared_ptr<const TriangleMesh> mesh) {
  CollisionShape s;
  s.type = CollisionShape::Type::kMesh;
  s.link_name = link;
  s.mesh = std::move(mesh);
  s.mesh_path = s.mesh->source_path;
  return s;
}

/// A non-convex closed mesh: an L-shaped prism (the square [-0.5, 0.5]^2 less its +x+y quarter), 1 m
/// along z, centred.
inline std::shared_ptr<const TriangleMesh> LPrism() {
  const std::vector<Eigen::Vector2d> p = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0}, {0, 0}, {0, 0.5}, {-0.5, 0.5}};
  std::vector<Eigen::Vector3d> v;
  for (double z : {-0.5, 0.5}) {
    for (const auto& q : p) v.emplace_back(q.x(), q.y(), z);
  }
  std::vector<std::array<int, 3>> f = {{0, 2, 1}, {0, 3, 2}, {0, 5, 3},  {3, 5, 4},     // bottom (-z)
                                       {6, 7, 8}, {6, 8, 9}, {6, 9, 11}, {9, 10, 11}};  // top (+z)
  for (int i = 0; i < 6; ++i) {
    const int j = (i + 1) % 6;
    f.push_back({i, j, 6 + j});
    f.push_back({i, 6 + j, 6 + i});
  }
  return MakeTriangleMesh(v, f, "l_prism");
}

}  // namespace swz::test
