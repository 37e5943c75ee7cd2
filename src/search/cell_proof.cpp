#include "search/cell_proof.h"

#include <cmath>

namespace swz::search {

bool ProveCellWhole(const kinematics::CellProver& prover, PoseEvaluator& evaluator, ConstraintLevel level,
                    const PolarCell& cell, const CellGeometry& g, double heave_half_m, bool* radially) {
  using kinematics::Interval;
  kinematics::CellProofRequest request;
  request.s2 = level == ConstraintLevel::kS2;
  request.s2_sign = evaluator.s2_at_centre_m6() > 0 ? 1.0 : -1.0;
  request.joints = level == ConstraintLevel::kS3 && evaluator.options().joint_limits;
  const double z = evaluator.z_m();
  const kinematics::CellProof proof = prover.Prove(
      {Interval(cell.t0, g.t1), Interval(cell.w0, cell.w1), Interval(z - heave_half_m, z + heave_half_m)},
      request);
  const bool proven = proof.s1 && (!request.s2 || proof.s2) && (!request.joints || proof.joints);
  if (!proven) {
    const double linear = proof.tilt_share + proof.direction_share;
    *radially = proof.remainder > linear ? g.radial >= g.arc : proof.tilt_share >= proof.direction_share;
    return false;
  }
  return level != ConstraintLevel::kS3 || evaluator.PairsFreeOnDisk(std::sqrt(g.circumradius_sq));
}

}  // namespace swz::search
