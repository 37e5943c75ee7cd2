// SPDX-License-Identifier: BSD-3-Clause
#include "search/cell_proof.h"

#include <algorithm>
#include <cmath>

#include "kinematics/cell_kinematics.h"
#include "search/cell_pairs.h"

namespace swz::search {

WholeCellOutcome ProveCellWhole(const kinematics::CellProver& prover, PoseEvaluator& evaluator,
                                ConstraintLevel level, const kinematics::PoseCell& cell,
                                double disk_radius_rad, bool longer_side_radial) {
  kinematics::CellProofRequest request;
  // With a singularity margin S3's cells keep S2's measure too (as the verdict's S3 disks do).
  const bool sigma_kept = evaluator.options().singularity_margin > 0;
  request.s2 = level == ConstraintLevel::kS2 || (sigma_kept && level == ConstraintLevel::kS3);
  request.sigma_threshold_m2 = evaluator.sigma_threshold_m2();
  request.s2_sign = evaluator.s2_at_centre_m6() > 0 ? 1.0 : -1.0;
  request.joints = level == ConstraintLevel::kS3 && evaluator.options().joint_limits;
  kinematics::CellLegs legs;
  const kinematics::CellProof proof = prover.Prove(cell, request, &legs);
  WholeCellOutcome outcome;
  outcome.enclosures_held = proof.s1 && (!request.s2 || proof.s2) && (!request.joints || proof.joints);
  if (!outcome.enclosures_held) {
    const double linear = proof.tilt_share + proof.direction_share;
    // The heave counts with the remainder here: a split in tilt or direction does not reduce it.
    outcome.radially = proof.remainder + proof.heave_share > linear
                           ? longer_side_radial
                           : proof.tilt_share >= proof.direction_share;
    outcome.heave_dominant = proof.heave_share > std::max(proof.tilt_share, proof.direction_share);
    outcome.remainder_dominant = proof.remainder > linear + proof.heave_share;
    return outcome;
  }
  if (level != ConstraintLevel::kS3) {
    outcome.proven = true;
    return outcome;
  }
  // The pairs on the disk about the centre, and those it leaves over the cell itself.
  CellPairProof over_cell(evaluator.model(), evaluator.options().mode, legs,
                          evaluator.options().clearance_margin_m);
  outcome.proven = evaluator.PairsFreeOnDisk(disk_radius_rad, &over_cell);
  return outcome;
}

bool ProveCellWhole(const kinematics::CellProver& prover, PoseEvaluator& evaluator, ConstraintLevel level,
                    const PolarCell& cell, const CellGeometry& g, double heave_half_m, bool* radially) {
  using kinematics::Interval;
  const double z = evaluator.z_m();
  const WholeCellOutcome outcome = ProveCellWhole(
      prover, evaluator, level,
      {Interval(cell.t0, g.t1), Interval(cell.w0, cell.w1),
       heave_half_m > 0 ? Interval(kinematics::Down(z - heave_half_m), kinematics::Up(z + heave_half_m))
                        : Interval(z, z)},
      g.ReachUp(), g.radial >= g.arc);
  if (!outcome.enclosures_held) *radially = outcome.radially;
  return outcome.proven;
}

}  // namespace swz::search
