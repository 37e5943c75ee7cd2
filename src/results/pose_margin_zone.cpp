// SPDX-License-Identifier: BSD-3-Clause
// The zone eroded by the pose-error margin (pose_margin_zone.h): interval proofs over heave, then a
// sliding minimum over each slice's heave window less the tilt margin.
#include "swz/pose_margin_zone.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

#include "common/parallel_for.h"
#include "common/proof_arithmetic.h"
#include "search/prover_searches.h"
#include "swz/error.h"
#include "swz/heave_proofs.h"

namespace swz {
namespace {

/// r - a (r, a >= 0) rounded down, never negative: the radius left to a disk eroded by the angle a. The
/// subtraction's error is exact by TwoSum (Knuth); when it is negative the rounded difference lies above
/// the exact one and is moved one ulp towards 0, so the eroded radius is never larger than r - a.
double ErodedRadiusRad(double r, double a) {
  const double d = r - a;
  if (!(d > 0)) return 0.0;
  const double bv = d - r;
  const double error = (r - (d - bv)) + (-a - bv);
  return error < 0 ? std::nextafter(d, 0.0) : d;
}

}  // namespace

void ValidatePoseMargin(const PoseMargin& margin) {
  if (!std::isfinite(margin.angle_rad) || margin.angle_rad < 0 || margin.angle_rad > kMaxPoseMarginAngleRad)
    throw OptionValueError(kQuantityPoseMarginAngle, "must be an angle in [0, 10] deg");
  if (!std::isfinite(margin.length_m) || margin.length_m < 0 || margin.length_m > kMaxPoseMarginLengthM)
    throw OptionValueError(kQuantityPoseMarginLength, "must be a length in [0, 0.1] m");
}

std::vector<double> ProveIntervalRadii(const RobotModel& model, const SliceSearchOptions& options,
                                       const PlatformSpeedTable* speeds, ConstraintLevel level,
                                       const std::vector<double>& z_m, const std::vector<double>& radius_rad,
                                       int threads, const std::atomic<bool>* stop) {
  if (z_m.size() < 2) return {};
  const int intervals = static_cast<int>(z_m.size()) - 1;
  std::vector<double> proven(static_cast<size_t>(intervals), 0.0);
  const double floor_rad = options.tolerance_rad / 64;
  std::atomic<int> started{0};
  ParallelFor(
      intervals, threads, [&]() { return PoseEvaluator(model, PoseCheckOptionsFor(options), speeds); },
      [&](PoseEvaluator& evaluator, int i) {
        ++started;
        const size_t k = static_cast<size_t>(i);
        const double r = std::min(radius_rad[k], radius_rad[k + 1]);
        proven[k] = r > 0 ? ProveDiskOverHeave(evaluator, level, z_m[k], z_m[k + 1], r, floor_rad) : 0.0;
      },
      [stop]() { return stop != nullptr && stop->load(); });
  if (started < intervals) return {};
  return proven;
}

std::vector<double> PoseMarginRadii(const std::vector<double>& z_m, const std::vector<double>& radius_rad,
                                    const std::vector<double>& interval_radius_rad,
                                    const PoseMargin& margin) {
  const size_t n = z_m.size();
  std::vector<double> out(n, 0.0);
  if (n == 0) return out;
  if (n == 1) {
    if (margin.length_m == 0) out[0] = ErodedRadiusRad(radius_rad[0], margin.angle_rad);
    return out;
  }
  // The heave window [z_j - h, z_j + h], widened by the proof allowance so that rounding of the grid's
  // heaves can only add intervals to it (a larger window gives a smaller, still proven, radius).
  const double h = margin.length_m;
  const double slack = kProofAllowanceRel * std::max(std::abs(z_m.front()), std::abs(z_m.back())) + 1e-15;
  for (size_t j = 0; j < n; ++j) {
    const double lo = z_m[j] - h, hi = z_m[j] + h;
    if (lo < z_m.front() - slack || hi > z_m.back() + slack) continue;  // beyond the grid: nothing proven
    // Intervals [z_k, z_k+1] that meet [lo - slack, hi + slack] (touching counts): k from the last slice at
    // or below lo to the first slice at or above hi, less one.
    size_t k0 = static_cast<size_t>(std::upper_bound(z_m.begin(), z_m.end(), lo - slack) - z_m.begin());
    k0 = k0 == 0 ? 0 : k0 - 1;
    size_t k1 = static_cast<size_t>(std::lower_bound(z_m.begin(), z_m.end(), hi + slack) - z_m.begin());
    k1 = std::min(k1, n - 1);
    // Touching: the interval ending at z_j and the one starting there both meet a window of h = 0.
    k0 = std::min(k0, j == 0 ? 0 : j - 1);
    k1 = std::max(k1, std::min(j + 1, n - 1));
    double r = HUGE_VAL;
    for (size_t k = k0; k < k1; ++k) r = std::min(r, interval_radius_rad[k]);
    out[j] = r == HUGE_VAL ? 0.0 : ErodedRadiusRad(r, margin.angle_rad);
  }
  return out;
}

std::vector<std::vector<double>> PoseMarginTable(const RobotModel& model, const SliceSearchOptions& options,
                                                 const PlatformSpeedTable* speeds,
                                                 const std::vector<SliceResult>& slices,
                                                 const PoseMargin& margin, int threads,
                                                 const std::atomic<bool>* stop) {
  std::vector<double> z;
  for (const SliceResult& s : slices) z.push_back(s.z_m);
  std::vector<std::vector<double>> table;
  const ConstraintLevel levels[] = {ConstraintLevel::kS1, ConstraintLevel::kS2, ConstraintLevel::kS3};
  for (int level = 0; level < (options.include_s3 ? 3 : 2); ++level) {
    std::vector<double> r;
    for (const SliceResult& s : slices) {
      const SliceRadius& radius = level == 0 ? s.s1 : (level == 1 ? s.s2 : s.s3);
      r.push_back(s.centre_reachable ? radius.radius_rad : 0.0);
    }
    const std::vector<double> intervals =
        ProveIntervalRadii(model, options, speeds, levels[level], z, r, threads, stop);
    if (stop != nullptr && stop->load()) return {};
    table.push_back(PoseMarginRadii(z, r, intervals, margin));
  }
  return table;
}

MarginBoxProof ProveMarginBox(const RobotModel& model, const PoseCheckOptions& options,
                              const PlatformSpeedTable* speeds, ConstraintLevel level,
                              const PlatformPose& pose, const PoseMargin& margin) {
  PoseEvaluator evaluator(model, options, speeds);
  MarginBoxProof out;
  const double z_lo = pose.z_m - margin.length_m, z_hi = pose.z_m + margin.length_m;
  HeaveShape shape;
  const double angle = margin.angle_rad;
  shape.max_radius_rad = [angle](double, double) { return angle; };
  shape.centre_lo_rad = shape.centre_hi_rad = Eigen::Vector2d(pose.alpha_rad, pose.beta_rad);
  const double floor_rad = std::max(angle / 256, 1e-9);
  out.scale = ProveShapeOverHeave(evaluator, level, z_lo, z_hi, shape, floor_rad);
  if (level != ConstraintLevel::kS1 && margin.length_m > 0) {
    out.axis_proven =
        ProveSegment(evaluator, ConstraintLevel::kS2, PlatformPose{0, 0, z_lo}, PlatformPose{0, 0, z_hi})
            .outcome == SegmentProof::Outcome::kProvenSafe;
  }
  out.proven = out.scale >= 1 && out.axis_proven;
  return out;
}

std::optional<ConvexSolid> ErodeSolid(const ConvexSolid& solid, const PoseMargin& margin) {
  const double height = solid.z_max_m - solid.z_min_m;
  if (!(height >= 2 * margin.length_m)) return std::nullopt;
  double inradius = 0, drift_per_m = 0;
  switch (solid.kind) {
    case SolidKind::kCentredCylinder: inradius = solid.radius_rad; break;
    case SolidKind::kTiltedCylinder:
      inradius = solid.radius_rad;
      drift_per_m = height > 0 ? (solid.axis_hi_rad - solid.axis_lo_rad).norm() / height : 0.0;
      break;
    case SolidKind::kEllipticCylinder: inradius = std::min(solid.ellipse.a_rad, solid.ellipse.b_rad); break;
    case SolidKind::kConvexPrism: {
      // Vertex k at direction 2 pi k / N: the nearest edge line's distance from the centre.
      const size_t n = solid.polygon.size();
      inradius = n >= 3 ? HUGE_VAL : 0.0;
      for (size_t k = 0; k < n && n >= 3; ++k) {
        const double w0 = 2 * kPi * static_cast<double>(k) / static_cast<double>(n);
        const double w1 = 2 * kPi * static_cast<double>(k + 1) / static_cast<double>(n);
        const double r0 = solid.polygon[k].radius_rad, r1 = solid.polygon[(k + 1) % n].radius_rad;
        const Eigen::Vector2d p0(r0 * std::cos(w0), r0 * std::sin(w0)),
            p1(r1 * std::cos(w1), r1 * std::sin(w1));
        const double edge = (p1 - p0).norm();
        const double cross = std::abs(p0.x() * p1.y() - p0.y() * p1.x());
        inradius = std::min(inradius, edge > 0 ? cross / edge : std::min(r0, r1));
      }
      break;
    }
  }
  // The scale rounded down by the proof allowance (proof_arithmetic.h).
  const double scale =
      (1 - (margin.angle_rad + drift_per_m * margin.length_m) / inradius) * (1 - kProofAllowanceRel);
  if (!(inradius > 0) || !(scale > 0)) return std::nullopt;
  ConvexSolid out = solid.Scaled(scale);
  out.z_min_m = solid.z_min_m + margin.length_m;
  out.z_max_m = solid.z_max_m - margin.length_m;
  out.axis_lo_rad = solid.CentreAt(out.z_min_m);
  out.axis_hi_rad = solid.CentreAt(out.z_max_m);
  return out;
}

}  // namespace swz
