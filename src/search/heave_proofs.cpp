// Disks and paths proven over a range of heave (heave_proofs.h).
#include "swz/heave_proofs.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <utility>
#include <vector>

#include "search/cell_proof.h"
#include "search/polar_cells.h"

namespace swz {
namespace {

/// Sectors of the first cells (as the slice cover's).
constexpr int kSectors = 64;
/// A heave range is halved at most until it is 1 / kHeaveSplits of the interval proven (or of one
/// interval between slices, in a block).
constexpr double kHeaveSplits = 64;
/// Intervals between slices proven at once by CertifyCylinder.
constexpr int kBlockIntervals = 32;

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
                          double radius_rad, double floor_rad, double heave_floor_m) {
  evaluator.SetSlice(0.5 * (z_lo_m + z_hi_m));  // the S2 reference: the middle heave's centre
  evaluator.SetRadiusBound(radius_rad);
  const kinematics::CellProver prover(evaluator.model(), evaluator.options().mode);
  // Cells in (tilt, direction, heave): a polar cell over a heave range [z_lo, z_hi].
  struct HeaveCell {
    search::PolarCell cell;
    double z_lo, z_hi;
  };
  std::vector<HeaveCell> stack;
  for (const search::PolarCell& c : search::FirstSectors(kSectors, radius_rad))
    stack.push_back({c, z_lo_m, z_hi_m});
  if (!(heave_floor_m > 0)) heave_floor_m = (z_hi_m - z_lo_m) / kHeaveSplits;
  // Every cell left unproven has its inner edge at or beyond `proven`, so the closed disk of that radius
  // lies in proven cells over the whole heave range (a cell's inner edge is the outer edge of cells proven
  // or split further; a heave split keeps the polar cell).
  double proven = radius_rad;
  while (!stack.empty()) {
    const HeaveCell hc = stack.back();
    stack.pop_back();
    const search::PolarCell& cell = hc.cell;
    if (cell.t0 >= proven) continue;
    const search::CellGeometry g = search::Geometry(cell, std::min(cell.t1, proven));
    const double z_mid = 0.5 * (hc.z_lo + hc.z_hi), h = 0.5 * (hc.z_hi - hc.z_lo);
    evaluator.SetHeave(z_mid);
    const PoseVerdict centre = evaluator.Evaluate(g.centre.x(), g.centre.y(), level, h);
    if (centre.ok && centre.safe_radius_rad * centre.safe_radius_rad >= g.circumradius_sq) continue;
    bool radially = g.radial >= g.arc;
    if (centre.ok && search::ProveCellWhole(prover, evaluator, level, cell, g, h, &radially)) continue;
    if (IsCentreFailure(centre.limit)) {
      proven = std::min(proven, cell.t0);
      continue;
    }
    const bool at_floor = std::max(g.radial, g.arc) <= floor_rad;
    // Split the heave range when the heave is what is missing: the cell is at the tilt floor, or the
    // centre's safe disk at its own heave alone would contain it.
    bool split_heave = false;
    if (centre.ok && h > heave_floor_m) {
      if (at_floor) {
        split_heave = true;
      } else {
        const PoseVerdict flat = evaluator.Evaluate(g.centre.x(), g.centre.y(), level);
        split_heave = flat.ok && flat.safe_radius_rad * flat.safe_radius_rad >= g.circumradius_sq;
      }
    }
    if (split_heave) {
      stack.push_back({cell, z_mid, hc.z_hi});
      stack.push_back({cell, hc.z_lo, z_mid});
      continue;
    }
    if (at_floor) {
      proven = std::min(proven, cell.t0);
      continue;
    }
    if ((radially ? g.radial : g.arc) <= floor_rad) radially = !radially;
    for (const search::PolarCell& half : search::HalvesAlong(cell, g, radially))
      stack.push_back({half, hc.z_lo, hc.z_hi});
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
  // Blocks of kBlockIntervals intervals, each proven at once (cells in tilt, direction and heave: far
  // from the boundary one cell covers many slices); a block that falls short is proven interval by
  // interval, so that each interval's own radius is known. The blocks start at the cylinder's first
  // slice: the same for any thread count.
  const int blocks = (intervals + kBlockIntervals - 1) / kBlockIntervals;
  const double floor_rad = options.tolerance_rad / 64;
  std::atomic<int> next{0};
  auto work = [&](int worker) {
    PoseEvaluator evaluator(model, PoseCheckOptionsFor(options), speeds);
    for (int b = next++; b < blocks; b = next++) {
      const int i0 = b * kBlockIntervals, i1 = std::min(intervals, i0 + kBlockIntervals);
      const size_t first = static_cast<size_t>(cylinder.first);
      const size_t k0 = first + static_cast<size_t>(i0), k1 = first + static_cast<size_t>(i1);
      // The heave floor of one interval's proof, so that a block reaches what its intervals would.
      const double heave_floor_m = (z_m[k0 + 1] - z_m[k0]) / kHeaveSplits;
      const double block = ProveDiskOverHeave(evaluator, level, z_m[k0], z_m[k1], cylinder.radius_rad,
                                              floor_rad, heave_floor_m);
      for (int i = i0; i < i1; ++i) {
        const size_t k = first + static_cast<size_t>(i);
        proven[static_cast<size_t>(i)] =
            block >= cylinder.radius_rad || i1 - i0 == 1
                ? block
                : ProveDiskOverHeave(evaluator, level, z_m[k], z_m[k + 1], cylinder.radius_rad, floor_rad);
      }
    }
    evaluations[static_cast<size_t>(worker)] = evaluator.evaluations();
  };
  const int n = std::clamp(threads, 1, blocks);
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
