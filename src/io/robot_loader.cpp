// SPDX-License-Identifier: BSD-3-Clause
#include "swz/robot_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "swz/error.h"
#include "swz/srdf_loader.h"
#include "swz/urdf_loader.h"

namespace swz {

RobotModel LoadRobot(const std::string& urdf_path, const std::string& srdf_path,
                     const RobotLoadOptions& options) {
  if (options.no_srdf && !srdf_path.empty()) {
    throw InputError(srdf_path + ": an SRDF given together with no SRDF (--no-srdf / no_srdf): choose one");
  }
  RobotModel model = LoadRobotModel(urdf_path, options);
  if (options.no_srdf) return model;
  if (!srdf_path.empty()) {
    ApplySrdf(srdf_path, &model);
    return model;
  }
  const std::string default_path = DefaultSrdfPath(urdf_path);
  std::error_code ec;
  if (!std::filesystem::exists(default_path, ec)) {
    throw InputError(urdf_path + ": no SRDF beside it (" + default_path +
                     "): without one every pair of links is checked, adjacent ones too, and the ball joints "
                     "have no cones; give one (--srdf FILE, srdf=) or run without on purpose (--no-srdf, "
                     "no_srdf=True)");
  }
  ApplySrdf(default_path, &model);
  return model;
}

std::string SrdfNameMismatch(const RobotModel& model) {
  if (model.srdf_path.empty() || model.srdf_robot_name == model.name) return "";
  return "the SRDF " + model.srdf_path + " is for robot '" + model.srdf_robot_name + "', the URDF " +
         model.source_path + " is robot '" + model.name + "': is it the SRDF of another robot?";
}

std::string SrdfUsed(const RobotModel& model) {
  if (model.srdf_path.empty()) {
    return "SRDF: none (--no-srdf): every pair of links checked, adjacent ones too; no ball cones";
  }
  const auto cones = std::count_if(model.legs.begin(), model.legs.end(),
                                   [](const LegModel& leg) { return std::isfinite(leg.ball_max_tilt_rad); });
  return "SRDF: " + model.srdf_path + " (" + std::to_string(model.disabled_collisions.size()) +
         " link pairs disabled, " + std::to_string(cones) + " ball cones)";
}

}  // namespace swz
