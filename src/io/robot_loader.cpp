// SPDX-License-Identifier: BSD-3-Clause
#include "swz/robot_loader.h"

#include <filesystem>
#include <system_error>

#include "swz/srdf_loader.h"
#include "swz/urdf_loader.h"

namespace swz {

RobotModel LoadRobot(const std::string& urdf_path, const std::string& srdf_path,
                     const RobotLoadOptions& options) {
  RobotModel model = LoadRobotModel(urdf_path, options);
  if (!srdf_path.empty()) {
    ApplySrdf(srdf_path, &model);
  } else {
    const std::string default_path = DefaultSrdfPath(urdf_path);
    std::error_code ec;
    if (std::filesystem::exists(default_path, ec)) ApplySrdf(default_path, &model);
  }
  return model;
}

}  // namespace swz
