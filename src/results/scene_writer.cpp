// SPDX-License-Identifier: BSD-3-Clause
#include "results/scene_writer.h"

#include <assimp/scene.h>
#include <assimp/Exporter.hpp>

#include <filesystem>
#include <system_error>

#include "io/file_extension.h"
#include "swz/error.h"

namespace swz {

const char* SceneFormatId(const std::string& path) {
  const std::string ext = LowercaseExtension(path);
  if (ext == ".gltf") return "gltf2";
  if (ext == ".glb") return "glb2";
  if (ext == ".obj") return "obj";
  if (ext == ".stl") return "stl";
  if (ext == ".ply") return "ply";
  throw InputError(path + ": unknown scene format '" + ext + "' (expected .gltf, .glb, .obj, .stl or .ply)");
}

void WriteSceneAtomically(const aiScene* scene, const char* format_id, const std::string& path,
                          const std::map<std::string, NodeExtras>* extras) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  fs::path temp_dir;
  for (int attempt = 0; attempt < 100; ++attempt) {
    temp_dir = folder / (".swz_scene_" + std::to_string(attempt));
    if (fs::create_directory(temp_dir, ec)) break;
    temp_dir.clear();
  }
  if (temp_dir.empty()) throw InputError(path + ": cannot create a temporary folder beside it");
  Assimp::Exporter exporter;
  const std::string written = (temp_dir / target.filename()).string();
  const bool ok = exporter.Export(scene, format_id, written) == AI_SUCCESS;
  if (ok && extras != nullptr) {
    try {
      AddGltfNodeExtras(written, *extras);
    } catch (const InputError&) {
      fs::remove_all(temp_dir, ec);
      throw;
    }
  }
  if (ok) {
    for (const auto& entry : fs::directory_iterator(temp_dir))
      fs::rename(entry.path(), folder / entry.path().filename(), ec);
  }
  fs::remove_all(temp_dir, ec);
  if (!ok) throw InputError(path + ": cannot export scene: " + exporter.GetErrorString());
}

}  // namespace swz
