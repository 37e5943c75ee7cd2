// SPDX-License-Identifier: BSD-3-Clause
// Robots and pose samplers shared by the tests.
#pragma once

#include <array>
#include <random>
#include <string>
#include <vector>

#include "swz/angles.h"
#include "swz/kinematics.h"
#include "swz/robot_builder.h"
#include "swz/robot_loader.h"
#include "swz/urdf_loader.h"

namespace swz::test {

inline std::string SourcePath(const std::string& relative) {
  return std::string(SWZ_SOURCE_DIR) + "/" + relative;
}

/// The paper's robot (Sec. 4), built in code: a = b = 0.550, l = 0.700, r = 0.775 m.
inline RobotModel IzmirInCode(double first_leg_azimuth_rad = 0) {
  return MakeSymmetricRobot({0.550, 0.550, 0.700, 0.775, first_leg_azimuth_rad});
}

inline RobotModel IzmirFromUrdf() {
  return LoadRobotModel(SourcePath("robots/3rrs_iztech.urdf"));
}

/// The shipped robot with a tool hanging under the platform: a box that the passive links hit when the
/// platform tilts, so that interference, not a joint limit, bounds r_S3.
inline RobotModel RobotWithTool() {
  RobotModel model = LoadRobot(SourcePath("robots/3rrs_iztech.urdf"));
  CollisionShape tool;
  tool.link_name = "platform_link";
  tool.index_in_link = 99;
  tool.box_size_m = Eigen::Vector3d(0.75, 0.75, 0.9);
  tool.X_BodyShape.translation() = Eigen::Vector3d(0, 0, -0.47);
  model.bodies[static_cast<int>(BodyId::kPlatform)].shapes.push_back(tool);
  return model;
}

/// Body poses with every body at B's origin except the platform, at X_B_Platform (for checker tests).
inline std::array<Eigen::Isometry3d, kNumBodies> PlatformAt(const Eigen::Isometry3d& X_B_Platform) {
  std::array<Eigen::Isometry3d, kNumBodies> X;
  X.fill(Eigen::Isometry3d::Identity());
  X[static_cast<int>(BodyId::kPlatform)] = X_B_Platform;
  return X;
}

/// All 8 working modes.
inline std::vector<WorkingMode> AllWorkingModes() {
  std::vector<WorkingMode> modes;
  for (int bits = 0; bits < 8; ++bits) {
    WorkingMode m;
    for (int i = 0; i < 3; ++i) m[i] = (bits >> i) & 1 ? Branch::kIn : Branch::kOut;
    modes.push_back(m);
  }
  return modes;
}

/// Random poses with |alpha|, |beta| <= max_tilt_deg and z in [z_lo, z_hi].
class PoseSampler {
 public:
  explicit PoseSampler(unsigned seed, double max_tilt_deg = 30, double z_lo = 0.3, double z_hi = 1.4)
      : rng_(seed), tilt_(-DegToRad(max_tilt_deg), DegToRad(max_tilt_deg)), z_(z_lo, z_hi) {}
  PlatformPose Next() { return PlatformPose{tilt_(rng_), tilt_(rng_), z_(rng_)}; }

 private:
  std::mt19937 rng_;
  std::uniform_real_distribution<double> tilt_, z_;
};

}  // namespace swz::test
