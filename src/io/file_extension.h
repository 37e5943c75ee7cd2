// SPDX-License-Identifier: BSD-3-Clause
// A file's extension in lower case (private header of the swz library): mesh and scene formats are
// chosen by extension, in any case (".STL", ".Glb").
#pragma once

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace swz {

/// The extension of `path` with its dot, lower-cased ("" when none).
inline std::string LowercaseExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace swz
