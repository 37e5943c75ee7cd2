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

/// Reads `path` with assimp (every format it imports; triangulated, identical vertices joined, all
/// meshes of the file's node tree placed by their node transforms), then scales each coordinate by
/// `scale` (a negative factor mirrors; the triangle order is then flipped so orientation is kept).
/// @throws InputError "PATH: ..." when the file cannot be read, holds no triangles, or has a
///         non-finite coordinate. A mesh that is not closed is returned with closed_defect set.
std::shared_ptr<const TriangleMesh> LoadTriangleMesh(const std::string& path,
                                                     const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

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
