// SPDX-License-Identifier: BSD-3-Clause
// Node extras for the glTF files of a scene export (private header of the swz library): assimp 5.2's
// glTF 2 exporter drops a node's metadata, so what a viewer should show of each node (its body, its
// link) is added to the written file's JSON afterwards.
#pragma once

#include <map>
#include <string>

namespace swz {

/// String properties of a node, by property name.
using NodeExtras = std::map<std::string, std::string>;

/// Sets `extras` of every node of the glTF 2.0 file at `path` (.gltf JSON, or .glb: its JSON chunk
/// rewritten, the binary chunk kept) whose name is a key of `extras_by_node`. @throws InputError naming
/// the file when it is not glTF 2.0 as assimp writes it.
void AddGltfNodeExtras(const std::string& path, const std::map<std::string, NodeExtras>& extras_by_node);

}  // namespace swz
