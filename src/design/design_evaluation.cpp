// SPDX-License-Identifier: BSD-3-Clause
#include "swz/design_evaluation.h"

#include <chrono>

#include "swz/angles.h"
#include "swz/error.h"

namespace swz {

RunOptions DesignStudyRunOptions() {
  RunOptions run;
  run.threads = 1;
  run.block_heave_m = kDesignBlockHeaveM;
  run.slice.tolerance_rad = kDesignToleranceRad;
  run.slice.max_radius_rad = kDesignMaxRadiusRad;
  run.slice.s1_s2_to_s3 = true;
  run.slice.cover_sectors = kDesignCoverSectors;
  return run;
}

double SwzVolume(const std::vector<double>& z_m, const std::vector<double>& radius_rad) {
  double volume = 0;
  for (size_t k = 1; k < z_m.size(); ++k) {
    const double a0 = kPi * radius_rad[k - 1] * radius_rad[k - 1], a1 = kPi * radius_rad[k] * radius_rad[k];
    volume += 0.5 * (a0 + a1) * (z_m[k] - z_m[k - 1]);
  }
  return volume;
}

std::vector<bool> ParetoFront(const std::vector<double>& radius, const std::vector<double>& height,
                              const std::vector<bool>& eligible) {
  const size_t n = radius.size();
  std::vector<bool> front(n, false);
  for (size_t i = 0; i < n; ++i) {
    if (!eligible[i]) continue;
    bool dominated = false;
    for (size_t j = 0; j < n && !dominated; ++j) {
      dominated = j != i && eligible[j] && radius[j] >= radius[i] && height[j] >= height[i] &&
                  (radius[j] > radius[i] || height[j] > height[i]);
    }
    front[i] = !dominated;
  }
  return front;
}

DesignEvaluation EvaluateDesign(const RobotModel& base, const DesignParameters& params,
                                const DesignRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  DesignEvaluation out;
  const VariedDesign varied = VaryDesign(base, params, options.run.slice.mode);
  if (!varied.model) {
    out.reason = varied.error.reason;
    return out;
  }
  const RobotModel& model = *varied.model;
  RunOptions run = options.run;
  if (options.z_max_is_reach) run.z_max_m = model.active_length_m + model.passive_length_m;
  if (run.z_max_m < run.z_min_m) {
    out.reason = "l + r = " + std::to_string(run.z_max_m) + " m is below the sweep's z_min_m";
    return out;
  }
  RunResult result;
  try {
    result = RunSafeWorkingZone(model, run);
  } catch (const InputError& e) {
    // The varied geometry was refused (e.g. by the interference checker): a row, not a crash.
    out.reason = e.what();
    return out;
  }
  if (!result.complete) {
    out.stopped = true;
    return out;
  }
  std::vector<double> z, r3;
  for (const SliceResult& s : result.slices) {
    DesignCurvePoint p;
    p.z_m = s.z_m;
    p.centre_reachable = s.centre_reachable;
    p.r_s1_rad = s.s1.radius_rad;
    p.r_s2_rad = s.s2.radius_rad;
    p.r_s3_rad = run.slice.include_s3 ? s.s3.radius_rad : s.s2.radius_rad;
    p.s3_limit = run.slice.include_s3 ? s.s3.limit : s.s2.limit;
    out.curve.push_back(p);
    out.slices_assembled += s.centre_reachable;
    out.max_r_s3_rad = std::max(out.max_r_s3_rad, p.r_s3_rad);
    z.push_back(p.z_m);
    r3.push_back(p.r_s3_rad);
  }
  out.pose_evaluations = result.pose_evaluations;
  if (out.slices_assembled == 0) {
    out.reason = "no slice's centre pose (alpha = beta = 0) can be assembled";
  } else {
    out.valid = true;
    out.swz_volume_rad2_m = SwzVolume(z, r3);
    if (options.pose_margin.any()) {
      const ConstraintLevel level = run.slice.include_s3 ? ConstraintLevel::kS3 : ConstraintLevel::kS2;
      for (size_t k = 0; k < r3.size(); ++k) r3[k] = out.curve[k].centre_reachable ? r3[k] : 0.0;
      const std::vector<double> intervals =
          ProveIntervalRadii(model, run.slice, run.speeds, level, z, r3, run.threads, run.stop);
      if (run.stop != nullptr && run.stop->load()) {
        out.valid = false;
        out.stopped = true;
        return out;
      }
      r3 = PoseMarginRadii(z, r3, intervals, options.pose_margin);
    }
    out.largest_volume = LargestVolumeCylinder(z, r3);
    if (options.cylinder_height_m) out.for_height = LargestRadiusForHeight(z, r3, *options.cylinder_height_m);
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace swz
