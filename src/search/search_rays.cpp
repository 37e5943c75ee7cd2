// SPDX-License-Identifier: BSD-3-Clause
// SearchMethod::kRays: rays with arc spacing at most the angular step at the radius found.
#include <algorithm>
#include <cmath>

#include "search/search_methods.h"
#include "swz/angles.h"

namespace swz::search {

int SearchRadiusByRays(RayMarcher& marcher, ConstraintLevel level, double step_rad, double z_m,
                       SliceRadius* radius) {
  auto run_ray = [&](double omega) {
    RecordRay(omega, marcher.March(omega, radius->radius_rad, level), z_m, radius);
  };
  for (int j = 0; j < kCoarseRays; ++j) run_ray(2 * kPi * j / kCoarseRays);
  // Refined to N = kCoarseRays * m rays with 2 pi r / N <= the angular step at the radius r found.
  const int per_coarse =
      std::max(1, static_cast<int>(std::ceil(2 * kPi * radius->radius_rad / (kCoarseRays * step_rad))));
  const int rays = kCoarseRays * per_coarse;
  for (int j = 0; j < rays; ++j) {
    if (j % per_coarse != 0) run_ray(2 * kPi * j / rays);
  }
  return rays;
}

}  // namespace swz::search
