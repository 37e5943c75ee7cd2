// SPDX-License-Identifier: BSD-3-Clause
// Writing an assimp scene to a file (private header of the swz library): the robot's scenes
// (scene_export.cpp) and the SWZ volume (region_mesh.cpp).
#pragma once

#include <map>
#include <string>

#include "results/gltf_extras.h"

struct aiScene;

namespace swz {

/// assimp's exporter id for the file's extension (any case): "gltf2", "glb2", "obj", "stl" or "ply".
/// @throws InputError for another extension.
const char* SceneFormatId(const std::string& path);

/// Exports `scene` as `format_id` to `path`, with `extras` (may be null) set on the glTF nodes by name.
/// Written into a fresh folder beside the target (with the target's name, so that companion files such as
/// .bin and .mtl are named and referenced right), then moved: an interrupted export leaves no half file.
/// @throws InputError when the file cannot be written.
void WriteSceneAtomically(const aiScene* scene, const char* format_id, const std::string& path,
                          const std::map<std::string, NodeExtras>* extras);

}  // namespace swz
