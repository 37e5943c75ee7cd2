// SPDX-License-Identifier: BSD-3-Clause
// Scene export: what assimp reads back is the collision geometry at the pose.
#include "swz/scene_export.h"

#include <gtest/gtest.h>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "swz/error.h"
#include "swz/link_poses.h"
#include "swz/robot_loader.h"
#include "swz/srdf_loader.h"
#include "test_robots.h"

namespace swz {
namespace {

/// What assimp reads back from a scene file: its triangle count and the bounds of its vertices.
std::pair<size_t, Eigen::AlignedBox3d> ReadBack(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
  EXPECT_NE(scene, nullptr) << path << ": " << importer.GetErrorString();
  size_t triangles = 0;
  Eigen::AlignedBox3d read;
  for (unsigned m = 0; scene != nullptr && m < scene->mNumMeshes; ++m) {
    triangles += scene->mMeshes[m]->mNumFaces;
    for (unsigned v = 0; v < scene->mMeshes[m]->mNumVertices; ++v) {
      const aiVector3D& p = scene->mMeshes[m]->mVertices[v];
      read.extend(Eigen::Vector3d(p.x, p.y, p.z));
    }
  }
  return {triangles, read};
}

/// What the scene of the model at poses X should hold: the triangle count (12 per box, a mesh's own) and
/// the bounds of the shapes' corners and vertices (the models here have boxes and meshes only).
std::pair<size_t, Eigen::AlignedBox3d> Expected(const RobotModel& model,
                                                const std::array<Eigen::Isometry3d, kNumBodies>& X) {
  size_t triangles = 0;
  Eigen::AlignedBox3d bounds;
  for (int b = 0; b < kNumBodies; ++b) {
    for (const CollisionShape& shape : model.bodies[b].shapes) {
      if (shape.type == CollisionShape::Type::kMesh) {
        triangles += shape.mesh->triangles.size();
        for (const Eigen::Vector3d& v : shape.mesh->vertices_S) bounds.extend(X[b] * shape.X_BodyShape * v);
        continue;
      }
      EXPECT_EQ(shape.type, CollisionShape::Type::kBox);
      triangles += 12;
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5, c & 4 ? 0.5 : -0.5);
        bounds.extend(X[b] * shape.X_BodyShape * corner.cwiseProduct(shape.box_size_m));
      }
    }
  }
  return {triangles, bounds};
}

TEST(SceneExport, ReimportedMeshesAreTheBoxesAtThePose) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const PoseSolution s =
      SolvePose(model, {DegToRad(10), DegToRad(-5), 0.9}, {Branch::kOut, Branch::kOut, Branch::kOut});
  ASSERT_TRUE(s.reachable);
  const auto [expected_triangles, bounds] = Expected(model, BodyPoses(model, s));
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "swz_scene_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const char* name : {"robot.obj", "robot.gltf", "robot.glb", "robot.stl", "robot.ply"}) {
    const std::string path = (dir / name).string();
    ExportScene(model, s, {}, path);
    const auto [triangles, read] = ReadBack(path);
    EXPECT_EQ(triangles, expected_triangles) << name;  // every box, 12 triangles each
    // OBJ is written Y-up, (x, y, z) -> (x, z, -y); the others keep B (glTF turns it in its root node).
    const bool y_up = std::string(name) == "robot.obj";
    const Eigen::Vector3d lo = y_up ? Eigen::Vector3d(bounds.min().x(), bounds.min().z(), -bounds.max().y())
                                    : Eigen::Vector3d(bounds.min());
    const Eigen::Vector3d hi = y_up ? Eigen::Vector3d(bounds.max().x(), bounds.max().z(), -bounds.min().y())
                                    : Eigen::Vector3d(bounds.max());
    EXPECT_LT((read.min() - lo).norm() + (read.max() - hi).norm(), 1e-5) << name;
  }
  // Nothing but the scene files (and their companions) is left in the folder.
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_NE(entry.path().filename().string().rfind(".swz_scene_", 0), 0u) << entry.path();
  }
  EXPECT_THROW(ExportScene(model, s, {}, (dir / "robot.xyz").string()), InputError);
  std::filesystem::remove_all(dir);
}

TEST(SceneExport, MeshesAreExportedAsTheirTriangles) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech_mesh.urdf"));
  const PoseSolution s =
      SolvePose(model, {DegToRad(-8), DegToRad(4), 0.8}, {Branch::kOut, Branch::kOut, Branch::kOut});
  ASSERT_TRUE(s.reachable);
  const auto [expected, bounds] = Expected(model, BodyPoses(model, s));
  const std::string path = (std::filesystem::temp_directory_path() / "swz_scene_mesh_test.stl").string();
  ExportScene(model, s, {}, path);
  const auto [triangles, read] = ReadBack(path);
  EXPECT_EQ(triangles, expected);
  EXPECT_LT((read.min() - bounds.min()).norm() + (read.max() - bounds.max()).norm(), 1e-5);
  std::filesystem::remove(path);
}

/// The node named `name` under `node` (or `node` itself), with its transform from the scene's root
/// (applied to the root's own transform too).
void CollectNodes(const aiNode& node, const aiMatrix4x4& X_parent,
                  std::map<std::string, std::pair<const aiNode*, aiMatrix4x4>>* out) {
  const aiMatrix4x4 X = X_parent * node.mTransformation;
  (*out)[node.mName.C_Str()] = {&node, X};
  for (unsigned c = 0; c < node.mNumChildren; ++c) CollectNodes(*node.mChildren[c], X, out);
}

TEST(SceneExport, GltfIsYUpWithOneNamedNodePerShapeAndItsBodyInTheExtras) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const PoseSolution s =
      SolvePose(model, {DegToRad(10), DegToRad(-5), 0.9}, {Branch::kOut, Branch::kOut, Branch::kOut});
  ASSERT_TRUE(s.reachable);
  const auto X_B_Body = BodyPoses(model, s);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "swz_scene_gltf_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const char* name : {"robot.gltf", "ROBOT.GLB"}) {  // extensions in any case
    SCOPED_TRACE(name);
    const std::string path = (dir / name).string();
    ExportScene(model, s, {}, path);
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path, 0);
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    std::map<std::string, std::pair<const aiNode*, aiMatrix4x4>> nodes;
    CollectNodes(*scene->mRootNode, aiMatrix4x4(), &nodes);
    int shapes = 0;
    for (int b = 0; b < kNumBodies; ++b) {
      for (const CollisionShape& shape : model.bodies[b].shapes) {
        ++shapes;
        const std::string node_name = shape.link_name + "#" + std::to_string(shape.index_in_link);
        const auto found = nodes.find(node_name);
        ASSERT_NE(found, nodes.end()) << node_name;
        const aiNode& node = *found->second.first;
        ASSERT_EQ(node.mNumMeshes, 1u) << node_name;
        // Placed by the nodes, every corner of the box is where B's corner is, turned Z-up to Y-up:
        // (x, y, z) -> (x, z, -y).
        const aiMesh& mesh = *scene->mMeshes[node.mMeshes[0]];
        const aiMatrix4x4& X = found->second.second;
        for (int c = 0; c < 8; ++c) {
          const Eigen::Vector3d corner(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5, c & 4 ? 0.5 : -0.5);
          const Eigen::Vector3d p_B = X_B_Body[b] * shape.X_BodyShape * corner.cwiseProduct(shape.box_size_m);
          const Eigen::Vector3d p_gltf(p_B.x(), p_B.z(), -p_B.y());
          double nearest = HUGE_VAL;
          for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D q = X * mesh.mVertices[v];
            nearest = std::min(nearest, (Eigen::Vector3d(q.x, q.y, q.z) - p_gltf).norm());
          }
          EXPECT_LT(nearest, 1e-6) << node_name << " corner " << c;
        }
      }
    }
    EXPECT_EQ(nodes.size(), static_cast<size_t>(shapes) + 1) << "one node per shape under the root";
  }
  // The extras (assimp does not read them back): each node names its body and link.
  std::ifstream in(dir / "robot.gltf");
  const nlohmann::json gltf = nlohmann::json::parse(in);
  int with_extras = 0;
  for (const nlohmann::json& node : gltf["nodes"]) {
    if (!node.contains("extras")) continue;
    ++with_extras;
    const std::string name = node["name"];
    EXPECT_EQ(node["extras"]["link"].get<std::string>(), name.substr(0, name.find('#')));
    EXPECT_FALSE(node["extras"]["body"].get<std::string>().empty());
  }
  EXPECT_EQ(with_extras, 31);
  std::filesystem::remove_all(dir);
}

TEST(SceneExport, NormalsAreFlatAndPlyCarriesColoursWithInterferingShapesRed) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const PoseSolution s =
      SolvePose(model, {DegToRad(10), DegToRad(-5), 0.9}, {Branch::kOut, Branch::kOut, Branch::kOut});
  ASSERT_TRUE(s.reachable);
  std::vector<std::vector<bool>> interfering(kNumBodies);
  for (int b = 0; b < kNumBodies; ++b) interfering[b].assign(model.bodies[b].shapes.size(), false);
  const int platform = static_cast<int>(BodyId::kPlatform);
  interfering[platform][0] = true;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "swz_scene_normals_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const char* name : {"robot.obj", "robot.gltf", "robot.ply"}) {
    SCOPED_TRACE(name);
    const std::string path = (dir / name).string();
    ExportScene(model, s, interfering, path);
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path, 0);  // no post-processing: the file's own normals
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    int faces = 0, red_vertices = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
      const aiMesh& mesh = *scene->mMeshes[m];
      ASSERT_NE(mesh.mNormals, nullptr);
      for (unsigned f = 0; f < mesh.mNumFaces; ++f, ++faces) {
        const aiFace& face = mesh.mFaces[f];
        ASSERT_EQ(face.mNumIndices, 3u);
        auto at = [&](unsigned k) {
          const aiVector3D& v = mesh.mVertices[face.mIndices[k]];
          return Eigen::Vector3d(v.x, v.y, v.z);
        };
        const Eigen::Vector3d normal = (at(1) - at(0)).cross(at(2) - at(0)).normalized();
        for (unsigned k = 0; k < 3; ++k) {
          const aiVector3D& n = mesh.mNormals[face.mIndices[k]];
          EXPECT_GT(normal.dot(Eigen::Vector3d(n.x, n.y, n.z)), 1 - 1e-6) << "face " << f << " corner " << k;
        }
      }
      if (std::string(name) == "robot.ply") {
        ASSERT_NE(mesh.mColors[0], nullptr);
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
          const aiColor4D& c = mesh.mColors[0][v];
          red_vertices += c.r > 0.8f && c.g < 0.2f && c.b < 0.2f;
        }
      }
    }
    EXPECT_EQ(faces, 31 * 12);
    // The one interfering box: 12 triangles, 36 corners, red; nothing else.
    if (std::string(name) == "robot.ply") {
      EXPECT_EQ(red_vertices, 36);
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swz
