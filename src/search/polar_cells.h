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

/// The unit vector (cos w, sin w) of a cell's side at direction `w` (rad): the one place a side's vector
/// is derived from its angle, so that two cells sharing a side's angle share its vector bit for bit.
inline Eigen::Vector2d SideDirection(double w_rad) {
  return {std::cos(w_rad), std::sin(w_rad)};
}

/// The direction (rad) where sector j of `sectors` starts: 2 pi j / sectors, and for j = sectors the end
/// of the last sector, the double just above 2 pi (2 kPi is below it), so that the sectors' angles cover
/// the whole turn: a direction just below 0 (beta = -1e-300, say) is in the last sector's [w0, w1] and
/// its side's vector (SideDirection) turns just past (1, 0), into sector 0.
inline double SectorStartRad(int j, int sectors) {
  return j == sectors ? std::nextafter(2 * kPi, 4 * kPi) : 2 * kPi * j / sectors;
}

/// A polar cell [t0, t1] x [w0, w1] (radii and directions, rad). The cell is its angles: the whole-cell
/// proofs enclose exactly [w0, w1]; the disk proofs (CellGeometry::HeldBy) bound the distance to the
/// points t (cos w, sin w) from the sides' vectors u0, u1 = SideDirection(w0), SideDirection(w1), each
/// within an ulp or two of the exact direction (glibc's cos and sin within 1 ulp), far inside the
/// allowance DiskHolds gives (proof_arithmetic.h): so both proofs cover the same cell. The vectors are
/// kept beside the angles only to save trigonometry; they are set from the angles here and nowhere else
/// (Make, the halves of HalvesAlong through the bisector's SideDirection), and neighbours share a side's
/// angle and its vector bit for bit.
struct PolarCell {
  double t0, t1, w0, w1;
  Eigen::Vector2d u0, u1;
  /// The cell [t0, t1] x [w0, w1], its sides' vectors from its angles.
  static PolarCell Make(double t0, double t1, double w0, double w1) {
    return {t0, t1, w0, w1, SideDirection(w0), SideDirection(w1)};
  }
  /// The same directions (and sides' vectors) over the radii [t0, t1].
  PolarCell WithRadii(double t0_rad, double t1_rad) const { return {t0_rad, t1_rad, w0, w1, u0, u1}; }
};

/// Sector j of `sectors`: [t0, t1] x [SectorStartRad(j), SectorStartRad(j + 1)].
inline PolarCell Sector(int j, int sectors, double t0, double t1) {
  return PolarCell::Make(t0, t1, SectorStartRad(j, sectors), SectorStartRad(j + 1, sectors));
}

/// `sectors` cells [0, t1] x [2 pi j / sectors, 2 pi (j + 1) / sectors] (Sector), sector 0 last (popped
/// first).
inline std::vector<PolarCell> FirstSectors(int sectors, double t1) {
  std::vector<PolarCell> cells;
  for (int j = sectors - 1; j >= 0; --j) cells.push_back(Sector(j, sectors, 0, t1));
  return cells;
}

/// The cell cut at radius `t1` (<= cell.t1): its centre on the bisector, and what proving it takes.
struct CellGeometry {
  double t1 = 0;               ///< The outer radius used (rad).
  double wc = 0;               ///< The bisector's direction (rad).
  Eigen::Vector2d uc;          ///< Its unit vector (SideDirection(wc): a direction halving's new side).
  Eigen::Vector2d centre;      ///< (alpha, beta) of the midpoint of the bisector between t0 and t1.
  double circumradius_sq = 0;  ///< Squared distance from the centre to the farthest point of the cell.
  double radial = 0, arc = 0;  ///< The cell's radial and (outer) arc lengths (rad).

  /// True when a safe disk of radius `safe_rad` about the centre pose holds the whole cell, its reach
  /// grown by `extra_rad` (a centre's drift over a heave range), the centre moved by `offset_rad` of
  /// tilt (its magnitude: the rounding's scale). DiskHolds's arithmetic (proof_arithmetic.h): this covers
  /// the cell as its angles [t0, t1] x [w0, w1] (the corners' vectors within an ulp or two of exact).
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
  g.uc = SideDirection(g.wc);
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
    return {cell.WithRadii(tm, g.t1), cell.WithRadii(cell.t0, tm)};
  }
  return {PolarCell{cell.t0, g.t1, g.wc, cell.w1, g.uc, cell.u1},
          PolarCell{cell.t0, g.t1, cell.w0, g.wc, cell.u0, g.uc}};
}

}  // namespace swz::search
