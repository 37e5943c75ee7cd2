// SPDX-License-Identifier: BSD-3-Clause
// SearchMethod::kScan, the paper's method as the baseline: rings t_k = k step (k = 1, 2, ...) of
// ceil(2 pi k) points each; the first ring with a failing point ends the disk at t_{k-1}.
#include <algorithm>
#include <cmath>

#include "search/search_methods.h"
#include "swz/angles.h"

namespace swz::search {

int SearchRadiusByScan(PoseEvaluator& evaluator, ConstraintLevel level, double step_rad, double z_m,
                       SliceRadius* radius) {
  const double cap = radius->radius_rad;
  evaluator.SetRadiusBound(cap);
  int k = 1;
  for (; k * step_rad <= cap * (1 + 1e-12); ++k) {
    const double t = k * step_rad;
    const int n = std::max(1, static_cast<int>(std::ceil(2 * kPi * k)));
    for (int j = 0; j < n; ++j) {
      const double w = 2 * kPi * j / n;
      const PoseVerdict p = evaluator.Evaluate(t * std::cos(w), t * std::sin(w), level);
      if (!p.ok) {
        radius->radius_rad = (k - 1) * step_rad;
        radius->direction_rad = w;
        radius->limiting_pose = PlatformPose{t * std::cos(w), t * std::sin(w), z_m};
        radius->limit = p.limit;
        radius->limiting_leg = p.leg;
        radius->limiting_element = p.element;
        return k;
      }
    }
  }
  return k - 1;
}

}  // namespace swz::search
