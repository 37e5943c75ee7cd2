// SPDX-License-Identifier: BSD-3-Clause
// Where swz finds its own robots when the working directory does not have them (so that `swz run` works
// from any folder, before and after `cmake --install`).
#pragma once

#include <string>
#include <vector>

namespace swz::cli {

/// swz's data folders, in the order searched: PREFIX/share/swz beside the running executable
/// (PREFIX/bin/swz, installed), the source tree above a build folder inside it (SOURCE/BUILD/src/swz),
/// and the source tree swz was built from. Only those that exist.
std::vector<std::string> DataFolders();

/// The file a command names: `path` when it is absolute or exists relative to the working directory;
/// else the first data folder's `path` that exists (robots/3rrs_iztech.urdf, the default, from any
/// folder); else `path` unchanged, for the loader to refuse.
std::string FindDataFile(const std::string& path);

}  // namespace swz::cli
