// SPDX-License-Identifier: BSD-3-Clause
#include "swz/robot_builder.h"

#include <cmath>
#include <sstream>

#include "swz/angles.h"
#include "swz/error.h"

namespace swz {

RobotModel MakeSymmetricRobot(const SymmetricRobotDimensions& dims) {
  const std::pair<const char*, double> named[] = {{"a", dims.platform_radius_m},
                                                  {"b", dims.base_radius_m},
                                                  {"l", dims.active_length_m},
                                                  {"r", dims.passive_length_m}};
  for (const auto& [name, value] : named) {
    if (!std::isfinite(value) || value <= 0) {
      std::ostringstream msg;
      msg << "dimension " << name << " = " << value << " m must be finite and positive";
      throw InputError(msg.str());
    }
  }
  if (!std::isfinite(dims.first_leg_azimuth_rad)) throw InputError("first leg azimuth must be finite");
  RobotModel model;
  model.name = "symmetric_3rrs";
  model.base_radius_m = dims.base_radius_m;
  model.platform_radius_m = dims.platform_radius_m;
  model.active_length_m = dims.active_length_m;
  model.passive_length_m = dims.passive_length_m;
  model.platform_joint = "platform_joint";
  model.bodies[static_cast<int>(BodyId::kBase)].name = "base_link";
  model.bodies[static_cast<int>(BodyId::kPlatform)].name = "platform_link";
  for (int i = 0; i < 3; ++i) {
    LegModel& leg = model.legs[i];
    const std::string prefix = "leg" + std::to_string(i + 1);
    leg.SetAzimuth(dims.first_leg_azimuth_rad + i * 2 * kPi / 3);
    const Eigen::AngleAxisd Rz(leg.azimuth_rad(), Eigen::Vector3d::UnitZ());
    leg.p_BoBi_B = dims.base_radius_m * leg.radial_B();
    leg.active.name = prefix + "_active_joint";
    leg.active.X_ParentJoint = Eigen::Translation3d(leg.p_BoBi_B) * Rz;
    leg.active.axis_J = -Eigen::Vector3d::UnitY();
    leg.passive.name = prefix + "_passive_joint";
    leg.passive.X_ParentJoint =
        Eigen::Translation3d(dims.active_length_m, 0, 0) * Eigen::Isometry3d::Identity();
    leg.passive.axis_J = -Eigen::Vector3d::UnitY();
    leg.X_PassiveBall = Eigen::Translation3d(dims.passive_length_m, 0, 0) * Eigen::Isometry3d::Identity();
    leg.X_PlatformSocket = Eigen::Translation3d(dims.platform_radius_m * leg.radial_B()) * Rz;
    leg.ball_link = prefix + "_ball";
    leg.socket_link = "platform_socket" + std::to_string(i + 1);
    model.bodies[static_cast<int>(ActiveBody(i))].name = prefix + "_active_link";
    model.bodies[static_cast<int>(PassiveBody(i))].name = prefix + "_passive_link";
  }
  for (auto& body : model.bodies) body.link_names = {body.name};
  for (int i = 0; i < 3; ++i) {
    model.bodies[static_cast<int>(PassiveBody(i))].link_names.push_back(model.legs[i].ball_link);
    model.bodies[static_cast<int>(BodyId::kPlatform)].link_names.push_back(model.legs[i].socket_link);
  }
  return model;
}

}  // namespace swz
