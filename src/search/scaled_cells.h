// SPDX-License-Identifier: BSD-3-Clause
// Polar cells over several slices of a block, scaled in tilt with heave (private header of the swz
// library; search_cover.cpp). A block cell of scaled radii [t0, t1] x [w0, w1] is, at the slice of heave
// z_k and scale S_k, the polar cell of tilts [t0 S_k, t1 S_k] (AtSlice): the same double products on
// either side of a cut, so at every slice the block's cells tile the disk as unscaled ones would, for any
// scale. A scale fitted to the goals (FitScale) makes a goal that moves with heave one scaled radius, so
// the cells along it are shared by the slices instead of searched slice by slice.
#pragma once

#include <vector>

#include "kinematics/cell_enclosure.h"
#include "search/polar_cells.h"

namespace swz::search {

/// The tilt scale S(z) = 1 + scale_per_m (z - z_ref_m), evaluated as a double the same way at every use.
struct BlockScale {
  double scale_per_m = 0;  ///< (1/m)
  double z_ref_m = 0;      ///< (m)
  double At(double z_m) const { return scale_per_m == 0 ? 1.0 : 1 + scale_per_m * (z_m - z_ref_m); }
};

/// The largest change |S - 1| FitScale allows over a block.
inline constexpr double kMaxScaleChange = 0.25;

/// The scale under which the least-squares line through the slices' (heave, goal) pairs is one scaled
/// radius, held to |S - 1| <= kMaxScaleChange over the heaves z_m (increasing; m). None (scale_per_m 0)
/// for fewer than two slices, a mean goal at or below `tolerance_rad`, or a non-finite fit.
BlockScale FitScale(const std::vector<double>& z_m, const std::vector<double>& goal_rad,
                    double tolerance_rad);

/// The cell of scaled radii `cell` at a slice of scale s (> 0): its tilts [t0 s, t1 s] (rad).
PolarCell AtSlice(const PolarCell& cell, double s);

/// The polar cell of tilts [t0 s_lo, t1 s_hi], which holds AtSlice(cell, s) for every scale s in
/// [s_lo, s_hi] (0 < s_lo <= s_hi; rounding is monotonic): the poses a disk about its centre must cover.
PolarCell ScaledFootprint(const PolarCell& cell, double s_lo, double s_hi);

/// A pose cell (cell_enclosure.h) holding, at every heave z_k in [z_lo_m, z_hi_m], every pose of
/// AtSlice(cell, scale.At(z_k)). Precondition: |scale_per_m (z - z_ref_m)| <= 1/2 over the range. The
/// computed S_k is within 5 ulp (relative) of the exact 1 + scale_per_m (z_k - z_ref_m) (three roundings,
/// the exact scale being at least 1/2) and t S_k within half of one more, so the scaled radii are widened
/// by Down and Up twice (16 ulp, over twice the 6 needed).
kinematics::PoseCell ScaledPoseCell(const PolarCell& cell, const BlockScale& scale, double z_lo_m,
                                    double z_hi_m);

}  // namespace swz::search
