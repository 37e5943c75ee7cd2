// SPDX-License-Identifier: BSD-3-Clause
#include "swz/link_poses.h"

#include "common/demand.h"

namespace swz {
namespace {

Eigen::Isometry3d JointTransform(const RevoluteJointModel& joint, double q_rad) {
  return joint.X_ParentJoint * Eigen::AngleAxisd(q_rad, joint.axis_J);
}

}  // namespace

std::array<Eigen::Isometry3d, kNumBodies> BodyPoses(const RobotModel& model, const PoseSolution& s) {
  SWZ_ASSERT(s.reachable);
  std::array<Eigen::Isometry3d, kNumBodies> X;
  X[static_cast<int>(BodyId::kBase)] = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    const LegModel& leg = model.legs[i];
    const Eigen::Isometry3d X_B_Active = JointTransform(leg.active, s.legs[i].q_active_rad);
    X[static_cast<int>(ActiveBody(i))] = X_B_Active;
    X[static_cast<int>(PassiveBody(i))] = X_B_Active * JointTransform(leg.passive, s.legs[i].q_passive_rad);
  }
  Eigen::Isometry3d X_B_Platform = Eigen::Isometry3d::Identity();
  X_B_Platform.linear() = s.R_BP;
  X_B_Platform.translation() = s.p_BoPo_B;
  X[static_cast<int>(BodyId::kPlatform)] = X_B_Platform;
  return X;
}

Eigen::Isometry3d LegBallPose(const RobotModel& model, int leg, double q_active_rad, double q_passive_rad) {
  const LegModel& m = model.legs[leg];
  return JointTransform(m.active, q_active_rad) * JointTransform(m.passive, q_passive_rad) * m.X_PassiveBall;
}

}  // namespace swz
