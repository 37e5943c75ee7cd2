// SPDX-License-Identifier: BSD-3-Clause
// Fingerprints of the files results depend on (private header of the swz library): 64-bit FNV-1a of a
// file's bytes, as a run's summary records them for its table and its robot (docs/summary_json.md, "One
// run per folder"), so that a reader (swz path, swz::SafeZone) can check that what it reads belongs
// together. Detects accidents (an edited file, a folder of two runs), not tampering: FNV-1a is not
// cryptographic.
#pragma once

#include <string>

#include "swz/robot_model.h"

namespace swz {

/// 64-bit FNV-1a of `bytes`, as 16 hex digits.
std::string Fnv1a64Hex(const std::string& bytes);
/// Fnv1a64Hex of the file's contents; "" for an empty path. @throws InputError when it cannot be read.
std::string FileFingerprint(const std::string& path);
/// Fnv1a64Hex over the collision meshes the robot read (each URDF filename with its file's fingerprint,
/// sorted by filename); "" when the robot has no collision mesh. @throws InputError when a mesh can no
/// longer be read.
std::string MeshesFingerprint(const RobotModel& model);

}  // namespace swz
