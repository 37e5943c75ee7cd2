// SPDX-License-Identifier: BSD-3-Clause
// Pairs proven free over a whole cell of poses (cell_pairs.h).
#include "search/cell_pairs.h"

#include "collision/cell_separation.h"
#include "common/proof_arithmetic.h"
#include "swz/interference.h"

namespace swz::search {

bool CellPairProof::PairFree(InterferenceChecker& checker, int k) {
  const ShapePair& p = checker.pairs()[k];
  const kinematics::AffinePose* X_B_a = poses_.Body(p.body_a);
  const kinematics::AffinePose* X_B_b = poses_.Body(p.body_b);
  if (X_B_a == nullptr || X_B_b == nullptr) return false;
  const Eigen::Vector3d n_B = checker.NearestDirection_B(k);
  if (n_B == Eigen::Vector3d::Zero()) return false;
  const double gap_m = collision::CellSupportGap(*X_B_a, checker.HullPoints_Body(p.body_a, p.shape_a), *X_B_b,
                                                 checker.HullPoints_Body(p.body_b, p.shape_b), n_B);
  // The margin raised by the proof's allowance for the addition's rounding (proof_arithmetic.h).
  if (clearance_margin_m_ > 0)
    return gap_m > kContactTolerance_m + clearance_margin_m_ * (1 + kProofAllowanceRel);
  return gap_m > kContactTolerance_m;
}

}  // namespace swz::search
