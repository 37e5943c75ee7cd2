// SPDX-License-Identifier: BSD-3-Clause
// The one cell refiner of the search's proofs (private header of the swz library): a stack of polar cells,
// each proven by the safe disk of its centre pose or as a whole, else split, written once. The slice
// cover's cells (over one slice or a block of them, search_cover.cpp), the boundary's sector triangles
// (search_boundary.cpp) and the shapes proven over a heave range (heave_proofs.cpp) are its policies: what
// a cell must reach, how its centre is evaluated, what a failure or an unproven cell at the floor does to
// the radius being proven, and when the heave rather than the tilt is split.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "margins/pose_evaluator.h"
#include "search/polar_cells.h"
#include "swz/pose_margins.h"

namespace swz::search {

/// The refiner's work list: cells last in, first out (a cell's halves are refined before its
/// neighbours, a retried cell again at once).
template <class Cell>
class CellStack {
 public:
  bool empty() const { return cells_.empty(); }
  void Push(const Cell& c) { cells_.push_back(c); }
  /// Pushes `cells` in order: the last is looked at first.
  template <std::size_t N>
  void Push(const std::array<Cell, N>& cells) {
    for (const Cell& c : cells) Push(c);
  }
  /// Takes the cell pushed last; false when there is none.
  bool Pop(Cell* c) {
    if (cells_.empty()) return false;
    *c = cells_.back();
    cells_.pop_back();
    return true;
  }

 private:
  std::vector<Cell> cells_;
};

/// Two cells that replace one on the refiner's stack, pushed in order (the second looked at first).
template <class Cell>
using CellPair = std::array<Cell, 2>;

/// What a policy's `Prepare` decided for a cell.
enum class Prepared {
  kProve,      ///< the cell is proven or split (its geometries are set)
  kNotNeeded,  ///< beyond what the proof must reach: dropped
  kReplaced,   ///< cut into the two cells `Prepare` gave, which take its place
};

/// What a policy does with a cell whose centre pose fails.
enum class CentreFailed {
  kRetry,    ///< it lowered what the cells must reach: the cell is looked at again
  kSettled,  ///< the cell is done with (the radius now ends before it)
  kSplit,    ///< the cell is refined as an unproven one
};

/// Refines the cells `first` (the last looked at first) and all they are split into, on the refiner's
/// own stack (CellStack: last in, first out). A `Policy::Cell` holds its polar cell as member `cell`; its
/// other members (a block's slices, a heave range, a sector) go to its tilt halves unchanged. Each cell,
/// in this order:
///  1. `Prepare(cell, &g, &split, &pieces)`: kNotNeeded when the cell is beyond what the proof must
///     reach; kReplaced when it is cut into the two `pieces`; else (kProve) the geometry `g` its centre
///     and safe disk are taken from (cut at what it must reach) and the geometry `split` it is halved by
///     (the same cell, except where the disk must cover more than the cell itself: the footprint of a
///     block cell over its slices);
///  2. `Centre(cell, g)`: the verdict at its centre pose;
///  3. centre safe: `DiskHolds(cell, g, centre)` (the safe disk holds the cell: proven), else
///     `ProveWhole(cell, g, &radially)` (its enclosures: proven; else may say where to split);
///     centre failing: `Failed(cell, g, centre)` (CentreFailed; kRetry pushes the cell again);
///  4. `SplitHeave(cell, g, centre, size, &halves)`: true to halve its heave range instead (the policy
///     gives the two halves);
///  5. at the tilt floor (its larger side at most `FloorRad()`) or `Stuck(...)`: `Unproven(cell, g)`;
///  6. `WitnessRay(cell, g, centre, size)`: true when a ray along its bisector lowered the goal (the cell
///     is pushed again);
///  7. split in two along `radially` (the other side when that one is at the floor; HalvesAlong, the
///     outer or second half looked at last), then `Split(cell, g)`.
/// A proven cell goes to `Proven(cell, g)`.
template <class Policy>
void RefineCells(Policy& policy, const std::vector<typename Policy::Cell>& first) {
  using Cell = typename Policy::Cell;
  CellStack<Cell> stack;
  for (const Cell& c : first) stack.Push(c);
  Cell c;
  CellPair<Cell> pieces;
  CellGeometry g, split;
  while (stack.Pop(&c)) {
    const Prepared prepared = policy.Prepare(c, &g, &split, &pieces);
    if (prepared == Prepared::kReplaced) stack.Push(pieces);
    if (prepared != Prepared::kProve) continue;
    const PoseVerdict centre = policy.Centre(c, g);
    bool radially = split.radial >= split.arc;
    if (centre.ok) {
      if (policy.DiskHolds(c, g, centre) || policy.ProveWhole(c, g, &radially)) {
        policy.Proven(c, g);
        continue;
      }
    } else {
      const CentreFailed failed = policy.Failed(c, g, centre);
      if (failed == CentreFailed::kRetry) stack.Push(c);
      if (failed != CentreFailed::kSplit) continue;
    }
    const double size = std::max(split.radial, split.arc);
    if (policy.SplitHeave(c, g, centre, size, &pieces)) {
      stack.Push(pieces);
      continue;
    }
    const double floor_rad = policy.FloorRad();
    if (size <= floor_rad || policy.Stuck(c, g, centre, size)) {
      policy.Unproven(c, g);
      continue;
    }
    if (policy.WitnessRay(c, g, centre, size)) {
      stack.Push(c);
      continue;
    }
    if ((radially ? split.radial : split.arc) <= floor_rad) radially = !radially;
    for (const PolarCell& half : HalvesAlong(c.cell, split, radially)) {
      Cell h = c;
      h.cell = half;
      stack.Push(h);
    }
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
