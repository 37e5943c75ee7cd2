// SPDX-License-Identifier: BSD-3-Clause
#include "swz/pose_sampling.h"

#include <cmath>
#include <random>

#include "swz/angles.h"

namespace swz {

std::vector<PoseSolution> SampleReachablePoses(const RobotModel& model, const WorkingMode& mode, int count,
                                               unsigned seed, double max_tilt_rad) {
  std::vector<PoseSolution> poses;
  ForEachReachablePose(model, mode, count, seed, max_tilt_rad,
                       [&poses](const PoseSolution& s) { poses.push_back(s); });
  return poses;
}

int ForEachReachablePose(const RobotModel& model, const WorkingMode& mode, int count, unsigned seed,
                         double max_tilt_rad, const std::function<void(const PoseSolution&)>& visit) {
  std::mt19937_64 rng(seed);
  const double l = model.active_length_m, r = model.passive_length_m;
  std::uniform_real_distribution<double> z(model.base_joint_height_m + std::abs(l - r),
                                           model.base_joint_height_m + l + r);
  std::uniform_real_distribution<double> unit(0, 1);
  int visited = 0;
  for (int n = 0; n < count; ++n) {
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const double rho = max_tilt_rad * std::sqrt(unit(rng)), omega = 2 * kPi * unit(rng);
      const PoseSolution s = SolvePose(model, {rho * std::cos(omega), rho * std::sin(omega), z(rng)}, mode);
      if (s.reachable) {
        visit(s);
        ++visited;
        break;
      }
    }
  }
  return visited;
}

}  // namespace swz
