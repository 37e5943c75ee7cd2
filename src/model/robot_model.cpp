// SPDX-License-Identifier: BSD-3-Clause
#include "swz/robot_model.h"

#include <cmath>

namespace swz {

void LegModel::SetAzimuth(double azimuth_rad) {
  azimuth_rad_ = azimuth_rad;  // psi_i
  radial_B_ = Eigen::Vector3d(std::cos(azimuth_rad), std::sin(azimuth_rad), 0.0);
  normal_B_ = Eigen::Vector3d(-std::sin(azimuth_rad), std::cos(azimuth_rad), 0.0);  // e_z x u_i
}

int RobotModel::BodyOfLink(const std::string& link_name) const {
  for (int i = 0; i < kNumBodies; ++i) {
    for (const std::string& link : bodies[i].link_names) {
      if (link == link_name) return i;
    }
  }
  return -1;
}

}  // namespace swz
