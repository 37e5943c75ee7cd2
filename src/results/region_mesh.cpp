// SPDX-License-Identifier: BSD-3-Clause
// The SWZ volume as a closed mesh (region_mesh.h).
#include "swz/region_mesh.h"

#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <utility>

#include "common/demand.h"
#include "results/scene_writer.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/pose_margins.h"

namespace swz {
namespace {

/// (alpha, beta, z) -> Y-up (alpha, z, -beta).
Eigen::Vector3d YUp(double alpha_rad, double beta_rad, double z_m) {
  return {alpha_rad, z_m, -beta_rad};
}

bool AllPositive(const std::vector<SliceRadius>& region) {
  return region.size() >= 3 &&
         std::all_of(region.begin(), region.end(), [](const SliceRadius& r) { return r.radius_rad > 0; });
}

}  // namespace

RegionMesh BuildRegionMesh(const std::vector<double>& z_m,
                           const std::vector<std::vector<SliceRadius>>& regions) {
  SWZ_DEMAND(regions.size() == z_m.size());
  RegionMesh mesh;
  const int slices = static_cast<int>(z_m.size());
  // The longest run of slices with positive polygons.
  int best_first = 0, best_count = 0;
  for (int i = 0, run = 0; i < slices; ++i) {
    run = AllPositive(regions[static_cast<size_t>(i)]) ? run + 1 : 0;
    if (run > best_count) best_count = run, best_first = i - run + 1;
  }
  if (best_count < 2) return mesh;
  mesh.first_slice = best_first;
  mesh.last_slice = best_first + best_count - 1;
  const int n = static_cast<int>(regions[static_cast<size_t>(best_first)].size());
  // Vertex (i, k) of slice first + i, direction k, at index i n + k; the caps' centres after them.
  for (int i = mesh.first_slice; i <= mesh.last_slice; ++i) {
    const std::vector<SliceRadius>& region = regions[static_cast<size_t>(i)];
    for (int k = 0; k < n; ++k) {
      const double w = 2 * kPi * k / n, r = region[static_cast<size_t>(k)].radius_rad;
      mesh.vertices.push_back(YUp(r * std::cos(w), r * std::sin(w), z_m[static_cast<size_t>(i)]));
      mesh.vertex_limit.push_back(region[static_cast<size_t>(k)].limit);
      mesh.vertex_element.push_back(region[static_cast<size_t>(k)].limiting_element);
    }
  }
  const int bottom = static_cast<int>(mesh.vertices.size()), top = bottom + 1;
  for (int i : {mesh.first_slice, mesh.last_slice}) {
    mesh.vertices.push_back(YUp(0, 0, z_m[static_cast<size_t>(i)]));
    mesh.vertex_limit.push_back(LimitKind::kNone);
    mesh.vertex_element.emplace_back();
  }
  const auto at = [n](int i, int k) { return i * n + (k % n); };
  for (int i = 0; i + 1 < best_count; ++i) {
    for (int k = 0; k < n; ++k) {
      // In (alpha, beta, z), k turns counter-clockwise about +z: (along k) x (up) points outwards.
      mesh.triangles.push_back({at(i, k), at(i, k + 1), at(i + 1, k + 1)});
      mesh.triangles.push_back({at(i, k), at(i + 1, k + 1), at(i + 1, k)});
    }
  }
  for (int k = 0; k < n; ++k) {
    mesh.triangles.push_back({bottom, at(0, k + 1), at(0, k)});
    mesh.triangles.push_back({top, at(best_count - 1, k), at(best_count - 1, k + 1)});
  }
  return mesh;
}

std::shared_ptr<const TriangleMesh> RegionTriangleMesh(const RegionMesh& mesh) {
  return MakeTriangleMesh(mesh.vertices, mesh.triangles, "swz_volume");
}

double RegionMeshVolumeRad2M(const RegionMesh& mesh) {
  return mesh.triangles.empty() ? 0.0 : MeshVolume_m3(*RegionTriangleMesh(mesh));
}

Eigen::Vector3f LimitColour(LimitKind limit, const std::string& element) {
  switch (limit) {
    case LimitKind::kJointLimit:
      return element.rfind("platform_socket", 0) == 0 ? Eigen::Vector3f(0.839f, 0.153f, 0.157f)
                                                      : Eigen::Vector3f(0.580f, 0.404f, 0.741f);
    case LimitKind::kInterference: return {0.2f, 0.2f, 0.2f};
    case LimitKind::kGainSign: return {1.0f, 0.498f, 0.055f};
    case LimitKind::kLegStretched:
    case LimitKind::kLegFolded:
    case LimitKind::kCentreUnreachable: return {0.122f, 0.467f, 0.706f};
    default: return {0.6f, 0.6f, 0.6f};
  }
}

void WriteRegionMesh(const RegionMesh& mesh, const std::string& path) {
  const char* format = SceneFormatId(path);
  const std::string format_id = format;
  if (format_id != "glb2" && format_id != "gltf2" && format_id != "ply") {
    throw InputError(path + ": the SWZ volume is written as .glb, .gltf or .ply");
  }
  if (mesh.triangles.empty())
    throw InputError(path + ": the SWZ volume is empty (no two slices with a region)");
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode("swz_volume");
  auto* m = new aiMesh();
  m->mName = aiString("swz_volume");
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mMaterialIndex = 0;
  m->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
  m->mVertices = new aiVector3D[m->mNumVertices];
  m->mColors[0] = new aiColor4D[m->mNumVertices];
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Eigen::Vector3d& p = mesh.vertices[v];
    m->mVertices[v] =
        aiVector3D(static_cast<ai_real>(p.x()), static_cast<ai_real>(p.y()), static_cast<ai_real>(p.z()));
    const Eigen::Vector3f c = LimitColour(mesh.vertex_limit[v], mesh.vertex_element[v]);
    m->mColors[0][v] = aiColor4D(c.x(), c.y(), c.z(), 1.0f);
  }
  m->mNumFaces = static_cast<unsigned>(mesh.triangles.size());
  m->mFaces = new aiFace[m->mNumFaces];
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    aiFace& face = m->mFaces[t];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3];
    for (int v = 0; v < 3; ++v)
      face.mIndices[v] = static_cast<unsigned>(mesh.triangles[t][static_cast<size_t>(v)]);
  }
  auto* material = new aiMaterial();
  const aiColor4D white(1.0f, 1.0f, 1.0f, 1.0f);
  material->AddProperty(&white, 1, AI_MATKEY_COLOR_DIFFUSE);
  material->AddProperty(&white, 1, AI_MATKEY_BASE_COLOR);
  const aiString name("swz_volume");
  material->AddProperty(&name, AI_MATKEY_NAME);
  scene->mNumMeshes = 1;
  scene->mMeshes = new aiMesh* [1] { m };
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial* [1] { material };
  auto* node = new aiNode("swz_volume");
  node->mNumMeshes = 1;
  node->mMeshes = new unsigned[1]{0};
  node->mParent = scene->mRootNode;
  scene->mRootNode->mNumChildren = 1;
  scene->mRootNode->mChildren = new aiNode* [1] { node };
  const std::map<std::string, NodeExtras> extras = {
      {"swz_volume",
       {{"frame", "Y-up: x = alpha (rad), y = z (m), z = -beta (rad)"},
        {"colour",
         "what limits S3: ball cone red, revolute joint limit purple, interference dark grey, S2 "
         "orange, S1 blue"}}}};
  WriteSceneAtomically(scene.get(), format, path, format_id == "ply" ? nullptr : &extras);
}

}  // namespace swz
