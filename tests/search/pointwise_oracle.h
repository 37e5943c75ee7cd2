// SPDX-License-Identifier: BSD-3-Clause
// A pointwise oracle for the certified searches' audits (tests only): does one pose satisfy a level,
// checked by the plain inverse kinematics, S2's sign, the joint states and each listed pair's
// interference test, sharing nothing with the bounds or the searches.
#pragma once

#include "swz/interference.h"
#include "swz/joint_limits.h"
#include "swz/kinematics.h"
#include "swz/link_poses.h"
#include "swz/pose_margins.h"
#include "swz/singularity.h"

namespace swz {

/// The pointwise oracle: does the pose satisfy `level`, with S2's reference sign `s2_sign`?
class PointwiseOracle {
 public:
  /// `joint_limits`: whether S3 includes the joint limits (false: interference only).
  PointwiseOracle(const RobotModel& model, const WorkingMode& mode, bool joint_limits = true)
      : model_(model), mode_(mode), joint_limits_(joint_limits), checker_(model, CollisionBackend::kFcl) {}

  bool Holds(ConstraintLevel level, const PlatformPose& x, double s2_sign) {
    const PoseSolution s = SolvePose(model_, x, mode_);
    if (!s.reachable) return false;
    if (level == ConstraintLevel::kS1) return true;
    if (!(s2_sign * GainSingularity(model_, s) > 0)) return false;
    if (level == ConstraintLevel::kS2) return true;
    const auto X = BodyPoses(model_, s);
    for (const JointLimitState& j : JointLimitStates(model_, s, X)) {
      if (joint_limits_ && j.margin_rad < 0) return false;
    }
    checker_.SetBodyPoses(X);
    for (int k = 0; k < static_cast<int>(checker_.pairs().size()); ++k) {
      // Bounding spheres apart by a millimetre cannot interfere; every other pair is tested.
      if (checker_.SphereClearance(k) > 1e-3) continue;
      if (checker_.Check(k).interferes) return false;
    }
    return true;
  }

 private:
  const RobotModel& model_;
  WorkingMode mode_;
  bool joint_limits_;
  InterferenceChecker checker_;
};

}  // namespace swz
