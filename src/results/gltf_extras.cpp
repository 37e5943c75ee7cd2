// SPDX-License-Identifier: BSD-3-Clause
#include "results/gltf_extras.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include "swz/error.h"

namespace swz {
namespace {

constexpr std::uint32_t kGlbMagic = 0x46546C67;       // "glTF"
constexpr std::uint32_t kJsonChunkType = 0x4E4F534A;  // "JSON"

std::uint32_t ReadU32(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  std::memcpy(&value, bytes.data() + at, sizeof value);  // little-endian, as the host (x86, ARM)
  return value;
}
void AppendU32(std::string* bytes, std::uint32_t value) {
  char raw[4];
  std::memcpy(raw, &value, sizeof raw);
  bytes->append(raw, sizeof raw);
}

void SetExtras(nlohmann::json* gltf, const std::map<std::string, NodeExtras>& extras_by_node) {
  if (!gltf->contains("nodes")) return;
  for (nlohmann::json& node : (*gltf)["nodes"]) {
    if (!node.contains("name") || !node["name"].is_string()) continue;
    const auto found = extras_by_node.find(node["name"].get<std::string>());
    if (found == extras_by_node.end()) continue;
    for (const auto& [key, value] : found->second) node["extras"][key] = value;
  }
}

}  // namespace

void AddGltfNodeExtras(const std::string& path, const std::map<std::string, NodeExtras>& extras_by_node) {
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot read the glTF file written");
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::string out;
  try {
    if (bytes.size() >= 12 && ReadU32(bytes, 0) == kGlbMagic) {
      // GLB (glTF 2.0, 4.4): a 12-byte header, a JSON chunk (padded with spaces to 4 bytes), then
      // the binary chunk, copied as it is.
      const std::uint32_t json_length = bytes.size() >= 20 ? ReadU32(bytes, 12) : 0;
      if (bytes.size() < 20 || ReadU32(bytes, 16) != kJsonChunkType ||
          20 + std::size_t{json_length} > bytes.size())
        throw InputError(path + ": not a GLB file as assimp writes it (no JSON chunk first)");
      nlohmann::json gltf = nlohmann::json::parse(bytes.substr(20, json_length));
      SetExtras(&gltf, extras_by_node);
      std::string json = gltf.dump();
      json.append((4 - json.size() % 4) % 4, ' ');
      const std::string rest = bytes.substr(20 + std::size_t{json_length});
      out = bytes.substr(0, 8);
      AppendU32(&out, static_cast<std::uint32_t>(12 + 8 + json.size() + rest.size()));
      AppendU32(&out, static_cast<std::uint32_t>(json.size()));
      AppendU32(&out, kJsonChunkType);
      out += json;
      out += rest;
    } else {
      nlohmann::json gltf = nlohmann::json::parse(bytes);
      SetExtras(&gltf, extras_by_node);
      out = gltf.dump(2) + "\n";
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": the glTF file written is not JSON (" + e.what() + ")");
  }
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(out.data(), static_cast<std::streamsize>(out.size()));
  if (!file) throw InputError(path + ": cannot write the glTF file");
}

}  // namespace swz
