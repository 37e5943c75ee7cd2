// SPDX-License-Identifier: BSD-3-Clause
#include "io/ros_package.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

#include <tinyxml2.h>

namespace swz {
namespace {

namespace fs = std::filesystem;

/// A package.xml is small; a larger file is not read (it names no package).
constexpr std::uintmax_t kMaxPackageXmlBytes = 1 << 20;
/// How deep a ROS_PACKAGE_PATH entry is searched, and how many folders at most (a path naming "/" must
/// not search the whole disk).
constexpr int kMaxCrawlDepth = 20;
constexpr int kMaxCrawlFolders = 100000;

bool Exists(const fs::path& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

std::string Trimmed(const char* text) {
  std::string s = text ? text : "";
  const size_t first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

/// The package in `folder` when its package.xml names `name`.
bool IsPackage(const fs::path& folder, const std::string& name) {
  return RosPackageName(folder) == name;
}

fs::path Crawl(const std::string& name, const fs::path& entry) {
  std::vector<std::pair<fs::path, int>> stack = {{entry, 0}};
  std::set<fs::path> seen;  // canonical folders: a symbolic link loop is searched once
  int folders = 0;
  while (!stack.empty() && folders < kMaxCrawlFolders) {
    const auto [folder, depth] = stack.back();
    stack.pop_back();
    std::error_code ec;
    const fs::path canonical = fs::canonical(folder, ec);
    if (ec || !fs::is_directory(canonical, ec) || !seen.insert(canonical).second) continue;
    ++folders;
    if (Exists(folder / "package.xml")) {
      if (IsPackage(folder, name)) return folder;
      continue;  // a package: its subfolders hold no other package
    }
    if (depth >= kMaxCrawlDepth || Exists(folder / "rospack_nosubdirs")) continue;
    std::vector<fs::path> children;
    for (fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end;
         !ec && it != end; it.increment(ec)) {
      const std::string leaf = it->path().filename().string();
      if (leaf.empty() || leaf[0] == '.') continue;
      std::error_code dir_ec;
      if (!it->is_directory(dir_ec)) continue;
      if (Exists(it->path() / "CATKIN_IGNORE") || Exists(it->path() / "COLCON_IGNORE") ||
          Exists(it->path() / "AMENT_IGNORE")) {
        continue;
      }
      children.push_back(it->path());
    }
    // Depth first, in name order (the first match is the same on every file system).
    std::sort(children.rbegin(), children.rend());
    for (const fs::path& child : children) stack.emplace_back(child, depth + 1);
  }
  return {};
}

}  // namespace

std::string RosPackageName(const fs::path& folder) {
  const fs::path file = folder / "package.xml";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec) || fs::file_size(file, ec) > kMaxPackageXmlBytes || ec) return "";
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) return "";
  const tinyxml2::XMLElement* package = doc.RootElement();
  if (!package || std::string(package->Name()) != "package") return "";
  const tinyxml2::XMLElement* name = package->FirstChildElement("name");
  return name ? Trimmed(name->GetText()) : "";
}

fs::path FindRosPackage(const std::string& name, const fs::path& urdf_folder,
                        const std::string& ros_package_path) {
  for (fs::path p = urdf_folder; !p.empty(); p = p.parent_path()) {
    if (IsPackage(p, name)) return p;
    if (p == p.parent_path()) break;
  }
  std::stringstream entries(ros_package_path);
  for (std::string entry; std::getline(entries, entry, ':');) {
    if (entry.empty()) continue;
    const fs::path found = Crawl(name, fs::absolute(entry).lexically_normal());
    if (!found.empty()) return found;
  }
  for (fs::path p = urdf_folder; !p.empty(); p = p.parent_path()) {
    if (p.filename() == name) return p;
    if (p == p.parent_path()) break;
  }
  return {};
}

}  // namespace swz
