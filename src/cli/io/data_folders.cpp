// SPDX-License-Identifier: BSD-3-Clause
#include "cli/io/data_folders.h"

#include <filesystem>
#include <system_error>

namespace swz::cli {
namespace fs = std::filesystem;

std::vector<std::string> DataFolders() {
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && exe.has_parent_path()) {
    const fs::path bin = exe.parent_path();
    candidates.push_back(bin.parent_path() / "share" / "swz");
    candidates.push_back(bin.parent_path().parent_path());
  }
#ifdef SWZ_SOURCE_DIR
  candidates.emplace_back(SWZ_SOURCE_DIR);
#endif
  std::vector<std::string> folders;
  for (const fs::path& folder : candidates) {
    // A data folder holds the robots and the package manifest (share/swz, or the source tree).
    if (fs::is_regular_file(folder / "package.xml", ec) && fs::is_directory(folder / "robots", ec)) {
      const std::string normal = folder.lexically_normal().string();
      bool seen = false;
      for (const std::string& f : folders) seen |= f == normal;
      if (!seen) folders.push_back(normal);
    }
  }
  return folders;
}

std::string FindDataFile(const std::string& path) {
  std::error_code ec;
  const fs::path given(path);
  if (path.empty() || given.is_absolute() || fs::exists(given, ec)) return path;
  for (const std::string& folder : DataFolders()) {
    const fs::path candidate = fs::path(folder) / given;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  }
  return path;
}

}  // namespace swz::cli
