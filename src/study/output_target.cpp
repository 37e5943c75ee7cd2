// SPDX-License-Identifier: BSD-3-Clause
#include "study/output_target.h"

#include <filesystem>
#include <system_error>

#include "swz/error.h"

namespace swz::study {

namespace fs = std::filesystem;

std::string FollowLinks(const std::string& path) {
  fs::path p(path);
  std::error_code ec;
  for (int hops = 0; fs::is_symlink(p, ec); ++hops) {
    if (hops == 40) throw InputError(path + ": too many levels of symbolic links");
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) throw InputError(path + ": cannot read the symbolic link: " + ec.message());
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  return p.string();
}

OutputKind CheckOutputTarget(const std::string& option, const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);  // follows links
  const std::string where = option.empty() ? path : option + ": " + path;
  if (fs::is_directory(status)) throw InputError(where + " is a folder, not a file");
  if (fs::is_character_file(status) || fs::is_fifo(status) || fs::is_socket(status))
    return OutputKind::kWriteInto;
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw InputError(where + " is not a regular file, device or FIFO");
  return OutputKind::kReplace;
}

std::vector<NamedFile> RobotFiles(const RobotModel& model) {
  std::vector<NamedFile> files;
  if (!model.source_path.empty()) files.push_back({model.source_path, "the URDF"});
  if (!model.srdf_path.empty()) files.push_back({model.srdf_path, "the SRDF"});
  for (const BodyModel& body : model.bodies) {
    for (const CollisionShape& shape : body.shapes) {
      if (!shape.mesh_path.empty()) files.push_back({shape.mesh_path, "a collision mesh of the robot"});
    }
  }
  return files;
}

bool SameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  const fs::path real_a = fs::weakly_canonical(fs::absolute(FollowLinks(a), ec), ec);
  const fs::path real_b = fs::weakly_canonical(fs::absolute(FollowLinks(b), ec), ec);
  return !real_a.empty() && real_a == real_b;
}

void RefuseSameFile(const std::string& option, const std::string& path,
                    const std::vector<NamedFile>& others) {
  for (const NamedFile& other : others) {
    if (SameFile(path, other.path)) {
      throw InputError((option.empty() ? "" : option + ": ") + path + " is " + other.what +
                       "; refusing to overwrite it");
    }
  }
}

}  // namespace swz::study
