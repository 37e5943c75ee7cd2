// SPDX-License-Identifier: BSD-3-Clause
// Private: where a URDF's package://NAME/... URI points, found as ROS finds a package (robots/README.md).
#pragma once

#include <filesystem>
#include <string>

namespace swz {

/// The `<name>` of the package.xml in `folder`, or "" when there is none or it cannot be read (an
/// unreadable or malformed package.xml names no package).
std::string RosPackageName(const std::filesystem::path& folder);

/// The folder of the package `name` for a URDF in the folder `urdf_folder` (absolute), in this order:
///   1. the URDF folder or the nearest folder above it that holds a package.xml whose <name> is `name`;
///   2. in each entry of `ros_package_path` (':'-separated, ROS_PACKAGE_PATH), a folder found as rospack
///      crawls: a folder with a package.xml is a package (its subfolders are not searched), hidden folders
///      and those with CATKIN_IGNORE, COLCON_IGNORE or AMENT_IGNORE are skipped, rospack_nosubdirs stops
///      the descent; at most 20 levels deep;
///   3. the nearest folder named `name` that is the URDF folder or above it (a copy of a package without
///      its package.xml).
/// Empty when none is found.
std::filesystem::path FindRosPackage(const std::string& name, const std::filesystem::path& urdf_folder,
                                     const std::string& ros_package_path);

}  // namespace swz
