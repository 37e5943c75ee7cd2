// SPDX-License-Identifier: BSD-3-Clause
#include "swz/path_check.h"

#include <algorithm>
#include <cmath>

#include "search/prover_searches.h"
#include "swz/error.h"
#include "swz/pose_margins.h"

namespace swz {
namespace {

PlatformPose Lerp(const PlatformPose& a, const PlatformPose& b, double s) {
  return {a.alpha_rad + s * (b.alpha_rad - a.alpha_rad), a.beta_rad + s * (b.beta_rad - a.beta_rad),
          a.z_m + s * (b.z_m - a.z_m)};
}

/// The radius allowed at heave z: the slice's own on a grid point, else the smaller neighbour's; -1 outside.
double AllowedRadius(const SwzTable& t, double z) {
  const size_t n = t.z_m.size();
  if (n == 0 || z < t.z_m.front() - 1e-9 || z > t.z_m.back() + 1e-9) return -1;
  const size_t upper =
      static_cast<size_t>(std::lower_bound(t.z_m.begin(), t.z_m.end(), z - 1e-9) - t.z_m.begin());
  if (upper < n && std::abs(t.z_m[upper] - z) <= 1e-9) return t.radius_rad[upper];
  if (upper == 0 || upper >= n) return -1;
  return std::min(t.radius_rad[upper - 1], t.radius_rad[upper]);
}

}  // namespace

TableVerdict SegmentInsideTable(const SwzTable& table, const PlatformPose& from, const PlatformPose& to) {
  // The pieces of the segment between consecutive slices' heaves, and the allowed radius on each.
  std::vector<double> cuts = {0.0, 1.0};
  const double dz = to.z_m - from.z_m;
  if (dz != 0) {
    for (double z : table.z_m) {
      const double s = (z - from.z_m) / dz;
      if (s > 0 && s < 1) cuts.push_back(s);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  TableVerdict verdict;
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    const PlatformPose a = Lerp(from, to, cuts[k]), b = Lerp(from, to, cuts[k + 1]);
    const double allowed = AllowedRadius(table, 0.5 * (a.z_m + b.z_m));
    for (const PlatformPose& end : {a, b}) {
      if (!(std::hypot(end.alpha_rad, end.beta_rad) <= allowed) || AllowedRadius(table, end.z_m) < 0) {
        verdict.first_outside = end;
        return verdict;
      }
    }
  }
  verdict.inside = true;
  return verdict;
}

double DenseSamples(const PlatformPose& from, const PlatformPose& to, double angle_step_rad,
                    double z_step_m) {
  const double angle = std::hypot(to.alpha_rad - from.alpha_rad, to.beta_rad - from.beta_rad);
  return 1 + std::max(1.0, std::ceil(std::max(angle / (0.25 * angle_step_rad),
                                              std::abs(to.z_m - from.z_m) / (0.25 * z_step_m))));
}

DenseVerdict CheckSegmentDensely(const RobotModel& model, const WorkingMode& mode, CollisionBackend collision,
                                 const PlatformPose& from, const PlatformPose& to, double angle_step_rad,
                                 double z_step_m) {
  PoseCheckOptions options;
  options.mode = mode;
  options.collision = collision;
  return CheckSegmentDensely(model, options, from, to, angle_step_rad, z_step_m);
}

DenseVerdict CheckSegmentDensely(const RobotModel& model, const PoseCheckOptions& check,
                                 const PlatformPose& from, const PlatformPose& to, double angle_step_rad,
                                 double z_step_m) {
  const int pieces = static_cast<int>(DenseSamples(from, to, angle_step_rad, z_step_m)) - 1;
  PoseCheckOptions options = check;
  options.angle_step_rad = angle_step_rad;
  PoseEvaluator evaluator(model, options);
  const double tilt_bound =
      std::max(std::hypot(from.alpha_rad, from.beta_rad), std::hypot(to.alpha_rad, to.beta_rad));
  DenseVerdict verdict;
  double slice_z = HUGE_VAL;
  for (int k = 0; k <= pieces; ++k) {
    const PlatformPose x = Lerp(from, to, static_cast<double>(k) / pieces);
    ++verdict.samples;
    if (x.z_m != slice_z) {
      evaluator.SetSlice(x.z_m);
      evaluator.SetRadiusBound(tilt_bound);
      slice_z = x.z_m;
    }
    const PoseVerdict v = evaluator.Evaluate(x.alpha_rad, x.beta_rad, ConstraintLevel::kS3);
    if (!v.ok) {
      verdict.first_failure = x;
      verdict.limit = v.limit;
      verdict.element = v.element;
      return verdict;
    }
  }
  verdict.safe = true;
  return verdict;
}

std::vector<SegmentProof> ProvePath(const RobotModel& model, const PoseCheckOptions& options,
                                    const std::vector<PlatformPose>& poses, ConstraintLevel level,
                                    double margin_rad, double margin_m, const PlatformSpeedTable* speeds) {
  if (poses.size() < 2) throw InputError("ProvePath: a path needs at least two poses");
  PoseEvaluator evaluator(model, options, speeds);
  std::vector<SegmentProof> proofs;
  for (size_t k = 0; k + 1 < poses.size(); ++k) {
    proofs.push_back(
        ProveSegment(evaluator, level, poses[k], poses[k + 1], 1e-7, 1e-7, margin_rad, margin_m));
  }
  return proofs;
}

}  // namespace swz
