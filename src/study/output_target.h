// SPDX-License-Identifier: BSD-3-Clause
// Where a command writes, checked before it computes anything (docs/reliability.md, "Output targets").
// A regular file, or a name that does not exist yet, is replaced atomically (output_files.h); a symbolic
// link is followed, so the link stays and the file it names is replaced. A character device, FIFO or
// socket (/dev/null, a pipe) is written into, never replaced. A folder is refused, and so is a path that
// names one of the command's inputs or another of its own outputs.
#pragma once

#include <string>
#include <vector>

#include "swz/robot_model.h"

namespace swz::study {

/// How an output path is written.
enum class OutputKind {
  kReplace,    ///< a regular file or a new name: a temporary file beside it, renamed over it
  kWriteInto,  ///< a character device, FIFO or socket: opened and written, never replaced
};

/// `path` with its symbolic links followed (a dangling link gives the name it points to); `path` itself
/// when it is not a link. @throws InputError naming `path` for a loop of links.
std::string FollowLinks(const std::string& path);

/// How `path` (given to `option`, e.g. "--csv"; "" for a path the command chose) is written.
/// @throws InputError "OPTION: PATH is a folder, not a file" for a folder.
OutputKind CheckOutputTarget(const std::string& option, const std::string& path);

/// A file a command reads or writes, and what it is for messages ("the URDF").
struct NamedFile {
  std::string path;
  std::string what;
};

/// The files a robot was read from: its URDF, its SRDF (when any) and every collision mesh.
std::vector<NamedFile> RobotFiles(const RobotModel& model);

/// True when `a` and `b` name one file: the same inode when both exist, else the same absolute path
/// once their links are followed.
bool SameFile(const std::string& a, const std::string& b);

/// @throws InputError "OPTION: PATH is WHAT; refusing to overwrite it" when `path` is one of `others`.
void RefuseSameFile(const std::string& option, const std::string& path, const std::vector<NamedFile>& others);

}  // namespace swz::study
