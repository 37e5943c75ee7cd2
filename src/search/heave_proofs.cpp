// Disks and paths proven over a range of heave (heave_proofs.h).
#include "swz/heave_proofs.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <utility>
#include <vector>

#include "search/polar_cells.h"

namespace swz {
namespace {

/// Sectors of the first cells (as the slice cover's).
constexpr int kSectors = 64;

PlatformPose Lerp(const PlatformPose& a, const PlatformPose& b, double s) {
  return {a.alpha_rad + s * (b.alpha_rad - a.alpha_rad), a.beta_rad + s * (b.beta_rad - a.beta_rad),
          a.z_m + s * (b.z_m - a.z_m)};
}

/// Failures that belong to the heave's centre pose (the S2 reference), not to the pose asked.
bool IsCentreFailure(LimitKind k) {
  return k == LimitKind::kCentreUnreachable || k == LimitKind::kCentreSingular;
}

}  // namespace

double ProveDiskOverHeave(PoseEvaluator& evaluator, ConstraintLevel level, double z_lo_m, double z_hi_m,
                          double radius_rad, double floor_rad) {
  const double z_mid = 0.5 * (z_lo_m + z_hi_m), h = 0.5 * (z_hi_m - z_lo_m);
  evaluator.SetSlice(z_mid);
  evaluator.SetRadiusBound(radius_rad);
  std::vector<search::PolarCell> stack = search::FirstSectors(kSectors, radius_rad);
  // Every cell left unproven has its inner edge at or beyond `proven`, so the closed disk of that radius
  // lies in proven cells (a cell's inner edge is the outer edge of cells proven or split further).
  double proven = radius_rad;
  while (!stack.empty()) {
    const search::PolarCell cell = stack.back();
    stack.pop_back();
    if (cell.t0 >= proven) continue;
    const search::CellGeometry g = search::Geometry(cell, std::min(cell.t1, proven));
    const PoseVerdict centre = evaluator.Evaluate(g.centre.x(), g.centre.y(), level, h);
    if (centre.ok && centre.safe_radius_rad * centre.safe_radius_rad >= g.circumradius_sq) continue;
    if (std::max(g.radial, g.arc) <= floor_rad || IsCentreFailure(centre.limit)) {
      proven = std::min(proven, cell.t0);
      continue;
    }
    search::PushHalves(cell, g, &stack);
  }
  return proven;
}

CertifiedCylinder CertifyCylinder(const RobotModel& model, const SliceSearchOptions& options,
                                  const PlatformSpeedTable* speeds, ConstraintLevel level,
                                  const std::vector<double>& z_m, const SwzCylinder& cylinder, int threads) {
  CertifiedCylinder out;
  out.cylinder = cylinder;
  out.slice_radius_rad = cylinder.radius_rad;
  const int intervals = std::max(0, cylinder.last - cylinder.first);
  out.intervals = intervals;
  if (intervals == 0) return out;
  std::vector<double> proven(static_cast<size_t>(intervals), cylinder.radius_rad);
  std::vector<long long> evaluations(static_cast<size_t>(std::max(1, threads)), 0);
  std::atomic<int> next{0};
  auto work = [&](int worker) {
    PoseEvaluator evaluator(model, PoseCheckOptionsFor(options), speeds);
    for (int i = next++; i < intervals; i = next++) {
      const size_t k = static_cast<size_t>(cylinder.first) + static_cast<size_t>(i);
      proven[static_cast<size_t>(i)] = ProveDiskOverHeave(evaluator, level, z_m[k], z_m[k + 1],
                                                          cylinder.radius_rad, options.tolerance_rad / 64);
    }
    evaluations[static_cast<size_t>(worker)] = evaluator.evaluations();
  };
  const int n = std::clamp(threads, 1, intervals);
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& t : pool) t.join();
  out.cylinder.radius_rad = *std::min_element(proven.begin(), proven.end());
  out.interval_radius_rad = std::move(proven);
  for (long long e : evaluations) out.pose_evaluations += e;
  return out;
}

std::optional<SwzCylinder> LongestProvenRun(const CertifiedCylinder& certified,
                                            const std::vector<double>& z_m) {
  const SwzCylinder& c = certified.cylinder;
  if (certified.intervals == 0) return c;
  int best_first = -1, best_count = 0;
  for (int i = 0, run = 0; i < certified.intervals; ++i) {
    run = certified.interval_radius_rad[static_cast<size_t>(i)] >= certified.slice_radius_rad ? run + 1 : 0;
    if (run > best_count) {
      best_count = run;
      best_first = i - run + 1;
    }
  }
  if (best_count == 0) return std::nullopt;
  SwzCylinder out = c;
  out.radius_rad = certified.slice_radius_rad;
  out.first = c.first + best_first;
  out.last = out.first + best_count;
  out.z_min_m = z_m[static_cast<size_t>(out.first)];
  out.z_max_m = z_m[static_cast<size_t>(out.last)];
  return out;
}

const char* SegmentOutcomeName(SegmentProof::Outcome outcome) {
  switch (outcome) {
    case SegmentProof::Outcome::kProvenSafe: return "proven_safe";
    case SegmentProof::Outcome::kUnsafe: return "unsafe";
    case SegmentProof::Outcome::kUnproven: break;
  }
  return "unproven";
}

SegmentProof ProveSegment(PoseEvaluator& evaluator, ConstraintLevel level, const PlatformPose& from,
                          const PlatformPose& to, double floor_rad, double floor_m) {
  const double tilt_bound =
      std::max(std::hypot(from.alpha_rad, from.beta_rad), std::hypot(to.alpha_rad, to.beta_rad));
  const double angle = std::hypot(to.alpha_rad - from.alpha_rad, to.beta_rad - from.beta_rad);
  const double heave = std::abs(to.z_m - from.z_m);
  SegmentProof proof;
  double slice_z = HUGE_VAL;
  std::vector<std::pair<double, double>> stack = {{0.0, 1.0}};  // pieces [s0, s1], nearest the start last
  while (!stack.empty()) {
    const auto [s0, s1] = stack.back();
    stack.pop_back();
    const PlatformPose mid = Lerp(from, to, 0.5 * (s0 + s1));
    const double half_angle = 0.5 * (s1 - s0) * angle, half_heave = 0.5 * (s1 - s0) * heave;
    if (mid.z_m != slice_z) {
      evaluator.SetSlice(mid.z_m);
      evaluator.SetRadiusBound(tilt_bound);
      slice_z = mid.z_m;
    }
    const PoseVerdict v = evaluator.Evaluate(mid.alpha_rad, mid.beta_rad, level, half_heave);
    ++proof.verdicts;
    if (v.ok && v.safe_radius_rad >= half_angle) continue;
    if (!v.ok || (half_angle <= floor_rad && half_heave <= floor_m)) {
      proof.outcome = !v.ok && !IsCentreFailure(v.limit) ? SegmentProof::Outcome::kUnsafe
                                                         : SegmentProof::Outcome::kUnproven;
      proof.pose = mid;
      proof.limit = v.limit;
      proof.element = v.element;
      return proof;
    }
    const double sm = 0.5 * (s0 + s1);
    stack.emplace_back(sm, s1);
    stack.emplace_back(s0, sm);
  }
  proof.outcome = SegmentProof::Outcome::kProvenSafe;
  return proof;
}

}  // namespace swz
