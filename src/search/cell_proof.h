// SPDX-License-Identifier: BSD-3-Clause
// A polar cell proven as a whole (private header of the swz library): by the enclosures of S1, S2 and
// the joint limits over the cell (kinematics/cell_enclosure.h) and, at S3, the pairs on the disk about
// the centre pose just evaluated (PoseEvaluator::PairsFreeOnDisk). Used where the centre's safe disk
// alone does not contain the cell: the slice cover (search_cover.cpp) and the heave proofs
// (heave_proofs.cpp).
#pragma once

#include "kinematics/cell_enclosure.h"
#include "margins/pose_evaluator.h"
#include "search/polar_cells.h"
#include "swz/pose_margins.h"

namespace swz::search {

/// What a whole-cell proof found, and where to split a cell it did not prove.
struct WholeCellOutcome {
  bool proven = false;
  /// The enclosures (S1, S2, joints) held, so what failed was S3's pairs on the disk.
  bool enclosures_held = false;
  /// When the enclosures failed: whether to split in tilt (else in direction), and whether the heave
  /// coordinate's share of the tightest form is the largest (so a split in heave helps most).
  bool radially = false;
  bool heave_dominant = false;
  /// When the enclosures failed: whether the remainder (rounding and nonlinearity, with the cross terms
  /// of heave and tilt) exceeds the three linear shares together.
  bool remainder_dominant = false;
};

/// Proves `cell` at `level`: its enclosures, then (at S3) the pairs on the disk of `disk_radius_rad`
/// about the evaluator's last pose, which must contain every pose of the cell. The S2 sign is the slice
/// centre's. Precondition: the evaluator's last Evaluate was at `level`, about the cell, with a heave
/// half-extent that covers cell.z. `longer_side_radial` is where to split when the remainder dominates.
WholeCellOutcome ProveCellWhole(const kinematics::CellProver& prover, PoseEvaluator& evaluator,
                                ConstraintLevel level, const kinematics::PoseCell& cell,
                                double disk_radius_rad, bool longer_side_radial);

/// Proves `cell` (cut at g.t1) at `level` for every heave within `heave_half_m` of the evaluator's (its
/// slice), the S2 sign being the slice centre's. Precondition: the evaluator's last Evaluate was the
/// cell's centre, at `level`, with that heave half-extent. When the enclosures fail, sets `radially` to
/// where their uncertainty comes from (the tilt or the direction coordinate; the longer side when the
/// remainder dominates); otherwise leaves it.
bool ProveCellWhole(const kinematics::CellProver& prover, PoseEvaluator& evaluator, ConstraintLevel level,
                    const PolarCell& cell, const CellGeometry& g, double heave_half_m, bool* radially);

}  // namespace swz::search
