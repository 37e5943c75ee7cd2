// SPDX-License-Identifier: BSD-3-Clause
// A program outside the swz tree: loads the installed robot, computes one slice and one pose verdict
// (the public EvaluatePose), checks they are sane.
#include <cstdio>

#include "swz/angles.h"
#include "swz/pose_margins.h"
#include "swz/robot_loader.h"
#include "swz/slice_search.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const swz::RobotModel model = swz::LoadRobot(argv[1]);  // the URDF and the SRDF beside it
  swz::SliceSearchOptions options;
  options.angle_step_rad = swz::DegToRad(1.0);
  const swz::SliceResult slice = swz::SearchSlice(model, 0.9, options);
  std::printf("consumer: l + r = %.3f m, r_s1(0.9 m) = %.2f deg, r_s2(0.9 m) = %.2f deg\n",
              model.active_length_m + model.passive_length_m, swz::RadToDeg(slice.s1.radius_rad),
              swz::RadToDeg(slice.s2.radius_rad));
  // One pose by the public verdict: the slice centre is safe at S3, with a positive safe radius.
  const swz::PoseEvaluation pose = swz::EvaluatePose(model, {0, 0, 0.9}, swz::PoseCheckOptions());
  std::printf(
      "consumer: pose (0, 0, 0.9 m) safe = %d (limit %s), S3 safe radius %.2f deg, leg margin %.4f m\n",
      pose.safe() ? 1 : 0, swz::LimitKindName(pose.s3.limit), swz::RadToDeg(pose.s3.safe_radius_rad),
      pose.margins.leg_margin_m);
  const bool ok = slice.centre_reachable && slice.s2.radius_rad > 0 &&
                  slice.s2.radius_rad <= slice.s1.radius_rad && pose.safe() && pose.s3.safe_radius_rad > 0;
  return ok ? 0 : 1;
}
