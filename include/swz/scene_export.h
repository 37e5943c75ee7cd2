// SPDX-License-Identifier: BSD-3-Clause
// The robot at a pose as a 3-D scene file (glTF 2, OBJ, STL, PLY: by the file's extension, any case),
// through assimp, for any viewer: one node and mesh per collision shape, named "link#index", with flat
// per-face normals, coloured by body (PLY: vertex colours), interfering shapes red. glTF is +Y up: its
// root node turns the base frame B (Z up) to Y up, (x, y, z) -> (x, z, -y); each node's extras hold its
// body and link. OBJ, STL and PLY are in B.
#pragma once

#include <string>
#include <vector>

#include "swz/kinematics.h"

namespace swz {

/// Writes the collision shapes of `model` at `solution` (reachable) to `path`. Boxes are exact; cylinders
/// and spheres are tessellated. `interfering[b][s]` marks shape s of body b red (may be empty).
/// @throws InputError for an unknown extension or a file that cannot be written (nothing is left behind).
void ExportScene(const RobotModel& model, const PoseSolution& solution,
                 const std::vector<std::vector<bool>>& interfering, const std::string& path);

}  // namespace swz
