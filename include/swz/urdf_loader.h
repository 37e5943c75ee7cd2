// SPDX-License-Identifier: BSD-3-Clause
// Reads a 3-RRS from URDF with urdfdom and derives a, b, l, r and the leg layout from the joint origins
// and axes. The representation (each leg an open chain, the platform freed by a floating joint, the
// ball joints as pairs of named frames) is documented in robots/README.md.
#pragma once

#include <string>

#include "swz/mesh_reader.h"
#include "swz/robot_model.h"

namespace swz {

/// The shortest dimension (b, l, r, a) the loader accepts, in metres: shorter ones coincide with the
/// point they start from within the loader's length tolerance.
inline constexpr double kMinDimensionM = 1e-6;

struct RobotLoadOptions {
  /// Load meshes estimated above kMaxMeshTrianglesUnasked triangles (the command line's --yes).
  bool allow_large_meshes = false;
  /// LoadRobot: no SRDF at all, on purpose (the command line's --no-srdf): every pair of links on
  /// different bodies is checked, adjacent ones too, and the ball joints have no cones. Without it a
  /// missing SRDF is an error, since it changes the answer.
  bool no_srdf = false;
  /// Where assimp reads the URDF's mesh files (swz/mesh_reader.h). The library's default runs it in
  /// the calling process: no fork, safe in a multi-threaded host. The command line asks for
  /// kChildProcess, which turns a crash or hang of assimp on a broken file into one InputError.
  MeshReaderIsolation mesh_reader = MeshReaderIsolation::kInProcess;
};

/// Loads and validates the robot in `urdf_path`.
/// @throws InputError (one line naming the file and the element) when the file is missing or malformed,
///         is not a 3-RRS of the documented shape, or names a mesh estimated above
///         kMaxMeshTrianglesUnasked triangles without options.allow_large_meshes.
RobotModel LoadRobotModel(const std::string& urdf_path, const RobotLoadOptions& options = {});

/// As LoadRobotModel, from URDF text; `source_name` names it in error messages and is kept as
/// source_path; mesh paths resolve against `base_dir`.
RobotModel LoadRobotModelFromString(const std::string& urdf_xml, const std::string& source_name,
                                    const std::string& base_dir = ".", const RobotLoadOptions& options = {});

}  // namespace swz
