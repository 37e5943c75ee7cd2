// Scene export: what assimp reads back is the collision geometry at the pose.
#include "swz/scene_export.h"

#include <gtest/gtest.h>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <filesystem>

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
    EXPECT_LT((read.min() - bounds.min()).norm() + (read.max() - bounds.max()).norm(), 1e-5) << name;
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

}  // namespace
}  // namespace swz
