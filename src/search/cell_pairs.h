// SPDX-License-Identifier: BSD-3-Clause
// Pairs proven free over a whole cell of poses (private header of the swz library): the fallback of
// PoseEvaluator::PairsFreeOnDisk for the cells proven whole (cell_proof.h) by the slice cover, the
// boundary's sectors and the heave proofs.
// Near a pair that comes close without touching (a passive link passing a motor, an active bar passing
// its own socket housing), one pose's clearance over the bodies' speed bounds proves only a small disk,
// so the cover would cut many small cells along it; the pair's support gap along the centre's nearest
// direction, bounded over the cell from the bodies' affine poses (collision/cell_separation.h), follows
// the relative motion of the near parts instead of the fastest point's speed, and proves larger cells.
#pragma once

#include "kinematics/cell_body_poses.h"
#include "kinematics/cell_enclosure.h"
#include "margins/pose_evaluator.h"
#include "swz/pose_margins.h"

namespace swz::search {

/// Proves pairs free at every pose of one cell: the support gap along pair k's nearest direction at the
/// checker's current poses (the cell's centre), over the cell, above kContactTolerance_m plus the
/// clearance margin (PoseCheckOptions::clearance_margin_m).
class CellPairProof final : public PairProofFallback {
 public:
  /// `model` must outlive this; `legs`: the platform's and legs' forms over the cell (CellProver::Prove's).
  /// `clearance_margin_m` (>= 0): the margin the gap must exceed beyond the contact tolerance.
  CellPairProof(const RobotModel& model, const WorkingMode& mode, const kinematics::CellLegs& legs,
                double clearance_margin_m)
      : poses_(model, mode, legs), clearance_margin_m_(clearance_margin_m) {}
  bool PairFree(InterferenceChecker& checker, int k) override;

 private:
  kinematics::CellBodyPoses poses_;
  double clearance_margin_m_ = 0;
};

}  // namespace swz::search
