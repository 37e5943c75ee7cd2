// SPDX-License-Identifier: BSD-3-Clause
// Polar cells over a disk about alpha = beta = 0, shared by the certified slice cover (search_cover.cpp)
// and the proofs over a heave range (heave_proofs.cpp). Private header of the swz library.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "common/proof_arithmetic.h"
#include "swz/angles.h"

namespace swz::search {

/// A polar cell [t0, t1] x [w0, w1] (radii and directions, rad), with the unit directions (cos w, sin w)
/// of its two sides: no trigonometry in the loops, a side's bisector being the normalised sum of the
/// sides' directions (sectors are under pi wide). The cell is its angles; the vectors are their directions
/// rounded (each halving adds a few DBL_EPSILON, far inside the allowance CellGeometry::HeldBy gives), so
/// a proof over either covers the cell. Neighbours share their side's angle and its vector exactly.
struct PolarCell {
  double t0, t1, w0, w1;
  Eigen::Vector2d u0, u1;
};

/// `sectors` cells [0, t1] x [2 pi j / sectors, 2 pi (j + 1) / sectors], sector 0 last (popped first).
inline std::vector<PolarCell> FirstSectors(int sectors, double t1) {
  auto direction = [](double w) { return Eigen::Vector2d(std::cos(w), std::sin(w)); };
  std::vector<PolarCell> cells;
  for (int j = sectors - 1; j >= 0; --j) {
    const double w0 = 2 * kPi * j / sectors, w1 = 2 * kPi * (j + 1) / sectors;
    // The last sector ends where sector 0 starts: the same vector (cos 2 pi, sin 2 pi) is not (1, 0).
    cells.push_back({0, t1, w0, w1, direction(w0), j + 1 == sectors ? direction(0.0) : direction(w1)});
  }
  return cells;
}

/// The cell cut at radius `t1` (<= cell.t1): its centre on the bisector, and what proving it takes.
struct CellGeometry {
  double t1 = 0;               ///< The outer radius used (rad).
  double wc = 0;               ///< The bisector's direction (rad).
  Eigen::Vector2d uc;          ///< Its unit vector.
  Eigen::Vector2d centre;      ///< (alpha, beta) of the midpoint of the bisector between t0 and t1.
  double circumradius_sq = 0;  ///< Squared distance from the centre to the farthest point of the cell.
  double radial = 0, arc = 0;  ///< The cell's radial and (outer) arc lengths (rad).

  /// True when a safe disk of radius `safe_rad` about the centre pose holds the whole cell, its reach
  /// grown by `extra_rad` (a centre's drift over a heave range), the centre moved by `offset_rad` of
  /// tilt (its magnitude: the rounding's scale). DiskHolds's arithmetic (proof_arithmetic.h): this covers
  /// the cell as its angles [t0, t1] x [w0, w1] and as its sides' rounded unit vectors alike.
  bool HeldBy(double safe_rad, double extra_rad = 0, double offset_rad = 0) const {
    return DiskHolds(safe_rad, std::sqrt(circumradius_sq) + extra_rad, t1 + offset_rad);
  }
  /// A radius about the centre that surely holds the cell (what HeldBy compares against).
  double ReachUp() const { return ReachUpRad(std::sqrt(circumradius_sq), t1); }
};
inline CellGeometry Geometry(const PolarCell& cell, double t1) {
  CellGeometry g;
  g.t1 = t1;
  g.wc = 0.5 * (cell.w0 + cell.w1);
  g.uc = (cell.u0 + cell.u1).normalized();
  g.centre = 0.5 * (cell.t0 + t1) * g.uc;
  // From a point of the bisector the farthest point of the cell is a corner: along each arc the distance
  // grows away from the bisector, along each side it is convex.
  for (double t : {cell.t0, t1}) {
    for (const Eigen::Vector2d* u : {&cell.u0, &cell.u1}) {
      g.circumradius_sq = std::max(g.circumradius_sq, (t * *u - g.centre).squaredNorm());
    }
  }
  g.radial = t1 - cell.t0;
  g.arc = t1 * (cell.w1 - cell.w0);
  return g;
}

/// The two halves of `cell` (cut at g.t1), in radius when `radially`, else in direction: the outer or
/// second half first.
inline std::array<PolarCell, 2> HalvesAlong(const PolarCell& cell, const CellGeometry& g, bool radially) {
  if (radially) {
    const double tm = 0.5 * (cell.t0 + g.t1);
    return {PolarCell{tm, g.t1, cell.w0, cell.w1, cell.u0, cell.u1},
            PolarCell{cell.t0, tm, cell.w0, cell.w1, cell.u0, cell.u1}};
  }
  return {PolarCell{cell.t0, g.t1, g.wc, cell.w1, g.uc, cell.u1},
          PolarCell{cell.t0, g.t1, cell.w0, g.wc, cell.u0, g.uc}};
}

/// Pushes the two halves of `cell` (HalvesAlong), the inner or first half last.
inline void PushHalvesAlong(const PolarCell& cell, const CellGeometry& g, bool radially,
                            std::vector<PolarCell>* stack) {
  for (const PolarCell& half : HalvesAlong(cell, g, radially)) stack->push_back(half);
}

/// Pushes the two halves of `cell` (cut at g.t1) along its longer side.
inline void PushHalves(const PolarCell& cell, const CellGeometry& g, std::vector<PolarCell>* stack) {
  PushHalvesAlong(cell, g, g.radial >= g.arc, stack);
}

}  // namespace swz::search
