// SPDX-License-Identifier: BSD-3-Clause
#include "swz/scene_export.h"

#include <assimp/scene.h>
#include <assimp/Exporter.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>

#include <Eigen/Geometry>

#include "results/scene_writer.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/link_poses.h"

namespace swz {
namespace {

using Triangle = std::array<Eigen::Vector3d, 3>;

std::vector<Triangle> BoxTriangles(const Eigen::Vector3d& half) {
  std::vector<Triangle> out;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      auto corner = [&](double su, double sv) {
        Eigen::Vector3d p;
        p[axis] = sign * half[axis];
        p[u] = su * half[u];
        p[v] = sv * half[v];
        return p;
      };
      // Counter-clockwise seen from outside.
      const Eigen::Vector3d a = corner(-1, -1), b = corner(1, -1), c = corner(1, 1), d = corner(-1, 1);
      if (sign > 0) {
        out.push_back({a, b, c});
        out.push_back({a, c, d});
      } else {
        out.push_back({a, c, b});
        out.push_back({a, d, c});
      }
    }
  }
  return out;
}

std::vector<Triangle> CylinderTriangles(double radius, double length, int sides = 32) {
  std::vector<Triangle> out;
  const double h = 0.5 * length;
  for (int k = 0; k < sides; ++k) {
    const double a0 = 2 * kPi * k / sides, a1 = 2 * kPi * (k + 1) / sides;
    const Eigen::Vector3d p0(radius * std::cos(a0), radius * std::sin(a0), 0),
        p1(radius * std::cos(a1), radius * std::sin(a1), 0);
    const Eigen::Vector3d up(0, 0, h);
    out.push_back({p0 - up, p1 - up, p1 + up});
    out.push_back({p0 - up, p1 + up, p0 + up});
    out.push_back({-up, p1 - up, p0 - up});
    out.push_back({up, p0 + up, p1 + up});
  }
  return out;
}

std::vector<Triangle> SphereTriangles(double radius, int rings = 12, int sides = 24) {
  std::vector<Triangle> out;
  auto point = [&](int i, int j) {
    const double theta = kPi * i / rings, phi = 2 * kPi * j / sides;
    return Eigen::Vector3d(radius * std::sin(theta) * std::cos(phi), radius * std::sin(theta) * std::sin(phi),
                           radius * std::cos(theta));
  };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < sides; ++j) {
      if (i > 0) out.push_back({point(i, j), point(i + 1, j), point(i, j + 1)});
      if (i + 1 < rings) out.push_back({point(i, j + 1), point(i + 1, j), point(i + 1, j + 1)});
    }
  }
  return out;
}

/// Body colours: base grey, active links blue, passive links orange, platform green; red for interfering.
aiColor4D BodyColour(int body, bool interfering) {
  if (interfering) return {0.9f, 0.1f, 0.1f, 1.0f};
  if (body == static_cast<int>(BodyId::kBase)) return {0.6f, 0.6f, 0.6f, 1.0f};
  if (body == static_cast<int>(BodyId::kPlatform)) return {0.3f, 0.7f, 0.4f, 1.0f};
  if (body <= static_cast<int>(BodyId::kActive3)) return {0.3f, 0.45f, 0.85f, 1.0f};
  return {0.95f, 0.6f, 0.25f, 1.0f};
}

}  // namespace

void ExportScene(const RobotModel& model, const PoseSolution& solution,
                 const std::vector<std::vector<bool>>& interfering, const std::string& path) {
  const char* format = SceneFormatId(path);
  const std::string format_id = format;
  const bool gltf = format_id == "gltf2" || format_id == "glb2";
  const bool ply = format_id == "ply";
  // OBJ has no up axis of its own, and its importers take +Y as up (Blender's default axis_up = Y, three.js,
  // MeshLab): its vertices are written Y-up, (x, y, z) -> (x, z, -y). STL and PLY keep B's Z-up.
  const bool y_up_vertices = format_id == "obj";
  const auto to_file = [y_up_vertices](const Eigen::Vector3d& v_B) {
    return y_up_vertices ? aiVector3D(static_cast<ai_real>(v_B.x()), static_cast<ai_real>(v_B.z()),
                                      static_cast<ai_real>(-v_B.y()))
                         : aiVector3D(static_cast<ai_real>(v_B.x()), static_cast<ai_real>(v_B.y()),
                                      static_cast<ai_real>(v_B.z()));
  };
  const auto X_B_Body = BodyPoses(model, solution);
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode("robot");
  if (gltf) {
    // glTF is +Y up (glTF 2.0, 3.4), the robot +Z up: the root node turns B's Z-up coordinates, which
    // the meshes keep, to Y-up, (x, y, z) -> (x, z, -y), so that every glTF viewer shows the robot
    // standing on its base.
    scene->mRootNode->mTransformation = aiMatrix4x4(1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1);
  }
  std::vector<aiMesh*> meshes;
  std::vector<aiMaterial*> materials;
  std::vector<aiNode*> nodes;
  std::map<std::string, NodeExtras> extras;  // of each node, by name
  for (int b = 0; b < kNumBodies; ++b) {
    const auto& shapes = model.bodies[b].shapes;
    for (size_t s = 0; s < shapes.size(); ++s) {
      const CollisionShape& shape = shapes[s];
      std::vector<Triangle> triangles;
      switch (shape.type) {
        case CollisionShape::Type::kBox: triangles = BoxTriangles(0.5 * shape.box_size_m); break;
        case CollisionShape::Type::kCylinder:
          triangles = CylinderTriangles(shape.radius_m, shape.length_m);
          break;
        case CollisionShape::Type::kSphere: triangles = SphereTriangles(shape.radius_m); break;
        case CollisionShape::Type::kMesh:
          if (!shape.mesh) continue;
          for (int t = 0; t < static_cast<int>(shape.mesh->triangles.size()); ++t) {
            const auto c = shape.mesh->Corners(t);
            triangles.push_back({c[0], c[1], c[2]});
          }
          break;
      }
      const Eigen::Isometry3d X_B_Shape = X_B_Body[b] * shape.X_BodyShape;
      auto* mesh = new aiMesh();
      mesh->mName = aiString(shape.link_name + "#" + std::to_string(shape.index_in_link));
      mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
      mesh->mMaterialIndex = static_cast<unsigned>(materials.size());
      mesh->mNumVertices = static_cast<unsigned>(3 * triangles.size());
      mesh->mVertices = new aiVector3D[mesh->mNumVertices];
      mesh->mNormals = new aiVector3D[mesh->mNumVertices];
      mesh->mNumFaces = static_cast<unsigned>(triangles.size());
      mesh->mFaces = new aiFace[mesh->mNumFaces];
      const bool red =
          b < static_cast<int>(interfering.size()) && s < interfering[b].size() && interfering[b][s];
      const aiColor4D colour = BodyColour(b, red);
      if (ply) {  // PLY has no materials: the colours go with the vertices
        mesh->mColors[0] = new aiColor4D[mesh->mNumVertices];
        std::fill(mesh->mColors[0], mesh->mColors[0] + mesh->mNumVertices, colour);
      }
      for (size_t t = 0; t < triangles.size(); ++t) {
        aiFace& face = mesh->mFaces[t];
        face.mNumIndices = 3;
        face.mIndices = new unsigned[3];
        std::array<Eigen::Vector3d, 3> p_B;
        for (int v = 0; v < 3; ++v) p_B[v] = X_B_Shape * triangles[t][v];
        // Flat shading: each corner carries its face's normal (the corners are not shared), so that a
        // box shows sharp edges; a sliver without area gets +Z.
        Eigen::Vector3d normal = (p_B[1] - p_B[0]).cross(p_B[2] - p_B[0]);
        normal = normal.norm() > 0 ? normal.normalized() : Eigen::Vector3d::UnitZ();
        for (int v = 0; v < 3; ++v) {
          const unsigned index = static_cast<unsigned>(3 * t + v);
          mesh->mVertices[index] = to_file(p_B[v]);
          mesh->mNormals[index] = to_file(normal);
          face.mIndices[v] = index;
        }
      }
      auto* material = new aiMaterial();
      material->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
      material->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
      const aiString name(mesh->mName.C_Str());
      material->AddProperty(&name, AI_MATKEY_NAME);
      // One node per shape, named as the shape ("link#index"); glTF: its body and link in the node's
      // extras.
      auto* node = new aiNode(mesh->mName.C_Str());
      node->mNumMeshes = 1;
      node->mMeshes = new unsigned[1]{static_cast<unsigned>(meshes.size())};
      extras[node->mName.C_Str()] = {{"body", model.bodies[b].name}, {"link", shape.link_name}};
      node->mParent = scene->mRootNode;
      nodes.push_back(node);
      meshes.push_back(mesh);
      materials.push_back(material);
    }
  }
  scene->mNumMeshes = static_cast<unsigned>(meshes.size());
  scene->mMeshes = new aiMesh*[meshes.size()];
  std::copy(meshes.begin(), meshes.end(), scene->mMeshes);
  scene->mNumMaterials = static_cast<unsigned>(materials.size());
  scene->mMaterials = new aiMaterial*[materials.size()];
  std::copy(materials.begin(), materials.end(), scene->mMaterials);
  scene->mRootNode->mNumChildren = static_cast<unsigned>(nodes.size());
  scene->mRootNode->mChildren = new aiNode*[nodes.size()];
  std::copy(nodes.begin(), nodes.end(), scene->mRootNode->mChildren);

  WriteSceneAtomically(scene.get(), format, path, gltf ? &extras : nullptr);
}

}  // namespace swz
