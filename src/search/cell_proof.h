// A polar cell proven as a whole (private header of the swz library): by the enclosures of S1, S2 and
// the joint limits over the cell (kinematics/cell_enclosure.h) and, at S3, the pairs on the disk about
// the centre pose just evaluated (PoseEvaluator::PairsFreeOnDisk). Used where the centre's safe disk
// alone does not contain the cell: the slice cover (search_cover.cpp) and the heave proofs
// (heave_proofs.cpp).
#pragma once

#include "kinematics/cell_enclosure.h"
#include "search/polar_cells.h"
#include "swz/pose_margins.h"

namespace swz::search {

/// Proves `cell` (cut at g.t1) at `level` for every heave within `heave_half_m` of the evaluator's (its
/// slice), the S2 sign being the slice centre's. Precondition: the evaluator's last Evaluate was the
/// cell's centre, at `level`, with that heave half-extent. When the enclosures fail, sets `radially` to
/// where their uncertainty comes from (the tilt or the direction coordinate; the longer side when the
/// remainder dominates); otherwise leaves it.
bool ProveCellWhole(const kinematics::CellProver& prover, PoseEvaluator& evaluator, ConstraintLevel level,
                    const PolarCell& cell, const CellGeometry& g, double heave_half_m, bool* radially);

}  // namespace swz::search
