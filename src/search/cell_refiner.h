// SPDX-License-Identifier: BSD-3-Clause
// The one cell refiner of the search's proofs (private header of the swz library): a stack of polar cells,
// each proven by the safe disk of its centre pose or as a whole, else split, written once. The slice
// cover's cells (over one slice or a block of them, search_cover.cpp), the boundary's sector triangles
// (search_boundary.cpp) and the shapes proven over a heave range (heave_proofs.cpp) are its policies: what
// a cell must reach, how its centre is evaluated, what a failure or an unproven cell at the floor does to
// the radius being proven, and when the heave rather than the tilt is split.
#pragma once

#include <algorithm>

#include "search/polar_cells.h"
#include "swz/pose_margins.h"

namespace swz::search {

/// What a policy does with a cell whose centre pose fails.
enum class CentreFailed {
  kRetry,    ///< it lowered what the cells must reach: the cell is looked at again
  kSettled,  ///< the cell is done with (the radius now ends before it)
  kSplit,    ///< the cell is refined as an unproven one
};

/// Refines the policy's cells until its stack is empty. Each cell, in this order:
///  1. `Prepare(cell, &g, &split)`: false when the cell is not needed (beyond what the proof must reach)
///     or was cut into pieces the policy pushed; else the geometry `g` its centre and safe disk are taken
///     from (cut at what it must reach) and the geometry `split` it is halved by (the same cell, except
///     where the disk must cover more than the cell itself: the footprint of a block cell over its
///     slices);
///  2. `Centre(cell, g)`: the verdict at its centre pose;
///  3. centre safe: `DiskHolds(cell, g, centre)` (the safe disk holds the cell: proven), else
///     `ProveWhole(cell, g, &radially)` (its enclosures: proven; else may say where to split);
///     centre failing: `Failed(cell, g, centre)` (CentreFailed);
///  4. `SplitHeave(cell, g, centre, size)`: true to halve its heave range instead (`PushHeaveHalves`);
///  5. at the tilt floor (its larger side at most `FloorRad()`) or `Stuck(...)`: `Unproven(cell, g)`;
///  6. `WitnessRay(cell, g, centre, size)`: true when a ray along its bisector lowered the goal (retry);
///  7. split in two along `radially` (the other side when that one is at the floor), the halves given to
///     `Push(cell, half)`, then `Split(cell, g)`.
/// A proven cell goes to `Proven(cell, g)`. The policy owns the stack (`Pop`, `PushBack` to retry).
template <class Policy>
void RefineCells(Policy& policy) {
  typename Policy::Cell c;
  CellGeometry g, split;
  while (policy.Pop(&c)) {
    if (!policy.Prepare(c, &g, &split)) continue;
    const PoseVerdict centre = policy.Centre(c, g);
    bool radially = split.radial >= split.arc;
    if (centre.ok) {
      if (policy.DiskHolds(c, g, centre) || policy.ProveWhole(c, g, &radially)) {
        policy.Proven(c, g);
        continue;
      }
    } else {
      const CentreFailed failed = policy.Failed(c, g, centre);
      if (failed == CentreFailed::kRetry) policy.PushBack(c);
      if (failed != CentreFailed::kSplit) continue;
    }
    const double size = std::max(split.radial, split.arc);
    if (policy.SplitHeave(c, g, centre, size)) {
      policy.PushHeaveHalves(c);
      continue;
    }
    const double floor_rad = policy.FloorRad();
    if (size <= floor_rad || policy.Stuck(c, g, centre, size)) {
      policy.Unproven(c, g);
      continue;
    }
    if (policy.WitnessRay(c, g, centre, size)) {
      policy.PushBack(c);
      continue;
    }
    if ((radially ? split.radial : split.arc) <= floor_rad) radially = !radially;
    for (const PolarCell& half : HalvesAlong(c.cell, split, radially)) policy.Push(c, half);
    policy.Split(c, g);
  }
}

/// The heave split rule of the proofs over heave ranges: the heave is what is missing when the safe disk
/// of the cell's centre pose at its own heave alone (no heave half-extent) holds the cell.
inline bool HeaveIsWhatIsMissing(PoseEvaluator& evaluator, double alpha_rad, double beta_rad,
                                 ConstraintLevel level, const CellGeometry& g, double offset_rad = 0) {
  const PoseVerdict flat = evaluator.Evaluate(alpha_rad, beta_rad, level);
  return flat.ok && g.HeldBy(flat.safe_radius_rad, 0, offset_rad);
}

}  // namespace swz::search
