// SPDX-License-Identifier: BSD-3-Clause
// A program outside the swz tree: loads the installed robot, computes one slice, checks it is sane.
#include <cstdio>

#include "swz/angles.h"
#include "swz/slice_search.h"
#include "swz/urdf_loader.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const swz::RobotModel model = swz::LoadRobotModel(argv[1]);
  swz::SliceSearchOptions options;
  options.angle_step_rad = swz::DegToRad(1.0);
  const swz::SliceResult slice = swz::SearchSlice(model, 0.9, options);
  std::printf("consumer: l + r = %.3f m, r_s1(0.9 m) = %.2f deg, r_s2(0.9 m) = %.2f deg\n",
              model.active_length_m + model.passive_length_m, swz::RadToDeg(slice.s1.radius_rad),
              swz::RadToDeg(slice.s2.radius_rad));
  const bool ok =
      slice.centre_reachable && slice.s2.radius_rad > 0 && slice.s2.radius_rad <= slice.s1.radius_rad;
  return ok ? 0 : 1;
}
