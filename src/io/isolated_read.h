// SPDX-License-Identifier: BSD-3-Clause
// Running a third-party file reader in a child process (private header of the swz library).
//
// assimp 5.2 has crashed (SIGSEGV, a bad free), aborted (ai_assert) and hung on broken mesh files
// (docs/reliability.md, fuzz findings). Each one found was checked for before assimp sees the file, but
// the next one is not known yet. So the command line runs the reader in a forked child: a crash or a hang
// of the reader becomes an InputError naming the file, never the end of swz. Only when asked
// (MeshReaderIsolation::kChildProcess, swz/mesh_reader.h): the library's default reads in-process, since a
// fork is wrong inside a multi-threaded host.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace swz {

/// Triangles as three corners each, in the file's frame and units.
using TriangleSoup = std::vector<std::array<Eigen::Vector3d, 3>>;

/// How long a mesh of `bytes` may take to read before its reader counts as hung (s): 20 s plus 2 s per
/// MB (assimp reads about 50 MB of STL per second here). The environment variable
/// SWZ_MESH_READ_TIMEOUT_S, a positive number of seconds, replaces it.
double MeshReadDeadline_s(std::uintmax_t bytes);

/// Runs `read` in a forked child process and returns its triangles, bit for bit. An InputError that
/// `read` throws is rethrown here with the same message; any other exception becomes an InputError
/// "PATH: cannot read mesh (...)". If the child dies (a signal, a non-zero exit) or has not finished
/// after `deadline_s` (it is then killed), InputError "PATH: cannot read mesh (the mesh reader
/// crashed: SIGSEGV)" or "... (the mesh reader did not finish in N s)". Forks are serialised (one at a
/// time); the child only runs `read` and writes to a pipe, then leaves with _exit.
TriangleSoup ReadTrianglesInChild(const std::string& path, const std::function<TriangleSoup()>& read,
                                  double deadline_s);

}  // namespace swz
