// SPDX-License-Identifier: BSD-3-Clause
// Cylinders inside the SWZ (Patel et al. 2017, Sec. 4, Fig. 5): z intervals over which every slice's SWZ
// disk has at least a given radius. Inside such a cylinder every straight segment between two poses is
// safe, so path planning is trivial.
#pragma once

#include <optional>
#include <vector>

namespace swz {

/// A cylinder over the slices first..last (inclusive) of a uniformly spaced heave grid: radius (rad) and
/// z interval (m). Its height is z_max - z_min (the slices it spans, both ends verified).
struct SwzCylinder {
  double radius_rad = 0;
  double z_min_m = 0, z_max_m = 0;
  int first = 0, last = 0;
  double height_m() const { return z_max_m - z_min_m; }
  /// pi radius^2 height, in rad^2 m (the volume in (alpha, beta, z)).
  double volume_rad2_m() const;
};

/// The cylinder of largest volume under the radius curve (z_m[k], radius_rad[k]), exactly: its radius is
/// the smallest radius over its slices, so for each slice as that minimum the widest interval around it
/// (nearest smaller radius on each side, by a stack) is the candidate; linear time.
/// Precondition: equal sizes; z_m increasing. Empty when every radius is 0 or no interval has height > 0.
std::optional<SwzCylinder> LargestVolumeCylinder(const std::vector<double>& z_m,
                                                 const std::vector<double>& radius_rad);

/// The largest radius of a cylinder at least `height_m` tall (sliding-window minimum, linear time).
/// Empty when the z range is shorter than the height or the best radius is 0.
std::optional<SwzCylinder> LargestRadiusForHeight(const std::vector<double>& z_m,
                                                  const std::vector<double>& radius_rad, double height_m);

/// The tallest cylinder of radius at least `radius_rad` (the longest run of slices with radius >= it).
/// Empty when no slice reaches the radius.
std::optional<SwzCylinder> TallestForRadius(const std::vector<double>& z_m,
                                            const std::vector<double>& radius_rad, double radius_rad_min);

}  // namespace swz
