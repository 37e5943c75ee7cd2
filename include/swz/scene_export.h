// The robot at a pose as a 3-D scene file (glTF 2, OBJ, STL, PLY: by the file's extension), through
// assimp, for any viewer: one mesh per collision shape, coloured by body, interfering shapes red.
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
