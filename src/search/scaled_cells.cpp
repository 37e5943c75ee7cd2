// SPDX-License-Identifier: BSD-3-Clause
// Polar cells scaled in tilt with heave (scaled_cells.h).
#include "search/scaled_cells.h"

#include <algorithm>
#include <cmath>

#include "kinematics/interval.h"

namespace swz::search {

BlockScale FitScale(const std::vector<double>& z_m, const std::vector<double>& goal_rad,
                    double tolerance_rad) {
  const size_t n = z_m.size();
  BlockScale scale;
  if (n < 2) return scale;
  double z_mean = 0, g_mean = 0;
  for (size_t k = 0; k < n; ++k) z_mean += z_m[k], g_mean += goal_rad[k];
  z_mean /= static_cast<double>(n), g_mean /= static_cast<double>(n);
  double szz = 0, szg = 0;
  for (size_t k = 0; k < n; ++k) {
    szz += (z_m[k] - z_mean) * (z_m[k] - z_mean);
    szg += (z_m[k] - z_mean) * (goal_rad[k] - g_mean);
  }
  if (!(szz > 0) || !(g_mean > tolerance_rad)) return scale;
  // |z - z_mean| <= the span for every z of the block, so |S - 1| <= limit times the span.
  const double limit = kMaxScaleChange / (z_m.back() - z_m.front());
  const double fitted = szg / szz / g_mean;
  if (!std::isfinite(fitted) || !std::isfinite(limit)) return scale;
  scale.scale_per_m = std::clamp(fitted, -limit, limit);
  scale.z_ref_m = z_mean;
  return scale;
}

PolarCell AtSlice(const PolarCell& cell, double s) {
  return cell.WithRadii(cell.t0 * s, cell.t1 * s);
}

PolarCell ScaledFootprint(const PolarCell& cell, double s_lo, double s_hi) {
  // Rounding is monotonic: t s for s in [s_lo, s_hi] rounds to a double between these two.
  return cell.WithRadii(cell.t0 * s_lo, cell.t1 * s_hi);
}

kinematics::PoseCell ScaledPoseCell(const PolarCell& cell, const BlockScale& scale, double z_lo_m,
                                    double z_hi_m) {
  using kinematics::Down, kinematics::Interval, kinematics::Up;
  return {Interval(std::max(0.0, Down(Down(cell.t0))), Up(Up(cell.t1))), Interval(cell.w0, cell.w1),
          Interval(z_lo_m, z_hi_m), scale.scale_per_m, scale.z_ref_m};
}

}  // namespace swz::search
