// SPDX-License-Identifier: BSD-3-Clause
// The poses of the manipulator's bodies over a whole cell of poses (private header of the swz library):
// X_B_Body of link_poses.h's BodyPoses, entry by entry in affine forms over a PoseCell
// (cell_enclosure.h), so that a pair's separation can be bounded over the cell at once
// (collision/cell_separation.h) where one pose's clearance and the bodies' speed bounds prove only a
// small disk.
//
// Formulas (real arithmetic on the model's doubles, as BodyPoses at each pose):
//  - base: the identity;
//  - platform: R_BP and p_BoPo_B over the cell (cell_kinematics.h);
//  - active body of leg i: X_ParentJoint(active) Rot(axis, q_a), q_a = theta_sign (theta - theta at zero);
//  - passive body: the active body's pose times X_ParentJoint(passive) Rot(axis, q_p),
//    q_p = phi_rel_sign ((phi - theta) - phi_rel at zero);
//  - Rot(a, q) = a a^T + cos q (I - a a^T) + sin q [a]x (Rodrigues, Eigen's AngleAxis for the axis as
//    stored), cos q and sin q from the knee's forms by the angle-difference identities.
#pragma once

#include <array>

#include "kinematics/cell_enclosure.h"
#include "kinematics/cell_kinematics.h"
#include "swz/kinematics.h"
#include "swz/robot_model.h"

namespace swz::kinematics {

/// A rigid pose over a cell: x_B = R x_Body + p for every point x_Body fixed in the body; R by rows.
struct AffinePose {
  std::array<Vec3, 3> R;
  Vec3 p;  ///< m.
};

/// X_B_Body over one cell on one working mode, each body's made on first use: each entry's form contains
/// BodyPoses' value (in real arithmetic) at every pose of the cell.
class CellBodyPoses {
 public:
  /// `model` must outlive this.
  CellBodyPoses(const RobotModel& model, const WorkingMode& mode, const PoseCell& cell);
  /// With the platform's and legs' forms over the cell already computed (LegsOverCell's, or
  /// CellProver::Prove's).
  CellBodyPoses(const RobotModel& model, const WorkingMode& mode, const CellLegs& legs);
  /// The pose of `body` (a BodyId's value) over the cell; null when S1 is not proven over the cell (gamma
  /// or some knee may not exist there).
  const AffinePose* Body(int body);

 private:
  /// Whether every leg's d^2 lies strictly inside the reach over the cell (S1, gamma being defined).
  bool LegsReach() const;
  /// Leg i's active and passive bodies.
  void MakeLeg(int i);

  const RobotModel& model_;
  WorkingMode mode_;
  CellLegs legs_;
  bool valid_ = false;  ///< S1 holds over the cell: the poses exist.
  std::array<bool, kNumBodies> made_{};
  std::array<AffinePose, kNumBodies> X_B_Body_{};
};

}  // namespace swz::kinematics
