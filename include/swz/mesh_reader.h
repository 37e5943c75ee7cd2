// SPDX-License-Identifier: BSD-3-Clause
// Mesh files (assimp: STL, OBJ, DAE, PLY, ...) read into TriangleMesh (swz/triangle_mesh.h), with the
// estimate of a file's size that guards a load.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "swz/triangle_mesh.h"

namespace swz {

/// Where the mesh reader (assimp) runs.
enum class MeshReaderIsolation {
  /// In the calling process and thread (the library's and the Python module's default): no fork, no
  /// change to the environment, safe inside a multi-threaded host (a Python program, a ROS node). A
  /// file that crashes or hangs assimp 5.2 crashes or hangs the host: the checks made before assimp sees
  /// a file refuse every such file found so far (docs/reliability.md), not ones not found yet.
  kInProcess,
  /// In a forked child process (what the command line asks for): a crash of the reader becomes an
  /// InputError "PATH: cannot read mesh (the mesh reader crashed: SIGSEGV)", a hang one at a deadline
  /// (MeshReadDeadline_s, SWZ_MESH_READ_TIMEOUT_S). fork() copies only the calling thread: meant for a
  /// single-threaded caller (the CLI loads its robot before it starts threads); the child sets
  /// LIBC_FATAL_STDERR_ in its own environment.
  kChildProcess,
};

/// Reads `path` with assimp (every format it imports; triangulated, identical vertices joined, all
/// meshes of the file's node tree placed by their node transforms), then scales each coordinate by
/// `scale` (a negative factor mirrors; the triangle order is then flipped so orientation is kept).
/// `isolation` says where assimp runs; the triangles are the same, bit for bit, either way.
/// @throws InputError "PATH: ..." when the file cannot be read, holds no triangles, or has a
///         non-finite coordinate. A mesh that is not closed is returned with closed_defect set.
std::shared_ptr<const TriangleMesh> LoadTriangleMesh(
    const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones(),
    MeshReaderIsolation isolation = MeshReaderIsolation::kInProcess);

/// Meshes above this many triangles (estimated before reading) are loaded only when asked (--yes): about
/// 1 kB of memory and 10 us per triangle (docs/meshes.md, "Large meshes").
inline constexpr std::size_t kMaxMeshTrianglesUnasked = 2000000;
/// Bytes of memory a loaded triangle costs, about (measured: 0.7 kB convex, more through FCL's BVH).
inline constexpr double kMeshBytesPerTriangle = 1000;

/// The triangle count of a mesh file, from its header where the format has one (binary STL, PLY: exact),
/// counted from its face lines for OBJ and ASCII STL (a scan in constant memory, io/mesh_face_count.h),
/// and from its size otherwise (COLLADA and others: 40 bytes a triangle). 0 when the file cannot be read
/// (the reader says why).
std::size_t EstimateMeshTriangles(const std::string& path);

/// Refuses (InputError "PATH: about N triangles, about M GB to load ...; give --yes") a mesh estimated
/// above kMaxMeshTrianglesUnasked triangles.
void CheckMeshLoadEstimate(const std::string& path);

}  // namespace swz
