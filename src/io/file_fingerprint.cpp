// SPDX-License-Identifier: BSD-3-Clause
#include "io/file_fingerprint.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "swz/error.h"

namespace swz {

std::string Fnv1a64Hex(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::string FileFingerprint(const std::string& path) {
  if (path.empty()) return "";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read file");
  std::ostringstream text;
  text << in.rdbuf();
  return Fnv1a64Hex(text.str());
}

std::string MeshesFingerprint(const RobotModel& model) {
  std::map<std::string, std::string> meshes;  // URDF filename -> resolved path
  for (const BodyModel& body : model.bodies) {
    for (const CollisionShape& shape : body.shapes) {
      if (shape.type == CollisionShape::Type::kMesh) meshes[shape.mesh_uri] = shape.mesh_path;
    }
  }
  if (meshes.empty()) return "";
  std::string listing;
  for (const auto& [uri, path] : meshes) listing += uri + "\n" + FileFingerprint(path) + "\n";
  return Fnv1a64Hex(listing);
}

}  // namespace swz
