// SPDX-License-Identifier: BSD-3-Clause
// Disks and paths proven over a range of heave (heave_proofs.h).
#include "swz/heave_proofs.h"

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "common/parallel_for.h"
#include "common/proof_arithmetic.h"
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
/// A convex solid's heave range is halved at most until it is 1 / kSolidHeaveSplits of an interval between
/// slices (the slices of a boundary are far apart: 50 mm by default).
constexpr double kSolidHeaveSplits = 1024;
/// A failing pose inside a solid lowers it at once to this many tolerances below the pose (as the slice
/// boundary's vertices sit below their witnesses).
constexpr double kFailureMargin = 0.95;

PlatformPose Lerp(const PlatformPose& a, const PlatformPose& b, double s) {
  return {a.alpha_rad + s * (b.alpha_rad - a.alpha_rad), a.beta_rad + s * (b.beta_rad - a.beta_rad),
          a.z_m + s * (b.z_m - a.z_m)};
}

/// Failures that belong to the heave's centre pose (the S2 reference), not to the pose asked.
bool IsCentreFailure(LimitKind k) {
  return k == LimitKind::kCentreUnreachable || k == LimitKind::kCentreSingular;
}

}  // namespace

double ProveShapeOverHeave(PoseEvaluator& evaluator, ConstraintLevel level, double z_lo_m, double z_hi_m,
                           const HeaveShape& shape, double floor_rad, double heave_floor_m,
                           double failure_margin_rad) {
  const double height = z_hi_m - z_lo_m;
  // The centre's drift per metre of heave, and whether the cells are polar about alpha = beta = 0 (then
  // the enclosures of search/cell_proof.h apply).
  const Eigen::Vector2d drift = height > 0
                                    ? Eigen::Vector2d((shape.centre_hi_rad - shape.centre_lo_rad) / height)
                                    : Eigen::Vector2d::Zero();
  const bool about_axis = shape.centre_lo_rad.isZero(0) && shape.centre_hi_rad.isZero(0);
  const auto centre_at = [&](double z) -> Eigen::Vector2d {
    return shape.centre_lo_rad + (z - z_lo_m) * drift;
  };
  std::vector<search::PolarCell> first = search::FirstSectors(kSectors, 0);
  double reach = 0;
  for (search::PolarCell& c : first) {
    c.t1 = shape.max_radius_rad(c.w0, c.w1);
    reach = std::max(reach, c.t1);
  }
  evaluator.SetSlice(0.5 * (z_lo_m + z_hi_m));  // the S2 reference: the middle heave's centre
  evaluator.SetRadiusBound(reach + std::max(shape.centre_lo_rad.norm(), shape.centre_hi_rad.norm()));
  const kinematics::CellProver prover(evaluator.model(), evaluator.options().mode,
                                      evaluator.options().joint_margin_rad);
  // Cells in (tilt, direction, heave) about the shape's centre: a polar cell over a heave range.
  struct HeaveCell {
    search::PolarCell cell;
    double z_lo, z_hi;
  };
  std::vector<HeaveCell> stack;
  for (const search::PolarCell& c : first) stack.push_back({c, z_lo_m, z_hi_m});
  if (!(heave_floor_m > 0)) heave_floor_m = height / kHeaveSplits;
  // Every cell left unproven lies at or beyond `scale` times the shape (its inner edge is beyond the
  // scaled boundary on all its directions), so the scaled shape lies in proven cells over the whole heave
  // range (a cell's inner edge is the outer edge of cells proven or split further; a heave split keeps
  // the polar cell).
  double scale = 1;
  const auto lower_to = [&](const search::PolarCell& cell) {
    const double outer = shape.max_radius_rad(cell.w0, cell.w1);
    double s = outer > 0 ? cell.t0 / outer : 0.0;
    if (s * outer > cell.t0) s = std::nextafter(s, 0.0);  // so that the cell is beyond the scaled shape
    scale = std::min(scale, s);
  };
  while (!stack.empty()) {
    const HeaveCell hc = stack.back();
    stack.pop_back();
    const search::PolarCell& cell = hc.cell;
    const double need = scale * shape.max_radius_rad(cell.w0, cell.w1);
    if (cell.t0 >= need) continue;
    const search::CellGeometry g = search::Geometry(cell, std::min(cell.t1, need));
    const double z_mid = 0.5 * (hc.z_lo + hc.z_hi), h = CoveringHalfHeave(hc.z_lo, z_mid, hc.z_hi);
    // The cell's poses lie within its circumradius of the centre pose plus the centre's drift over h.
    const double shift = drift.norm() * h;
    const Eigen::Vector2d offset = centre_at(z_mid), pose = offset + g.centre;
    const double offset_rad = offset.cwiseAbs().maxCoeff();
    evaluator.SetHeave(z_mid);
    const PoseVerdict centre = evaluator.Evaluate(pose.x(), pose.y(), level, h);
    if (centre.ok && g.HeldBy(centre.safe_radius_rad, shift, offset_rad)) continue;
    bool radially = g.radial >= g.arc;
    if (centre.ok && about_axis && search::ProveCellWhole(prover, evaluator, level, cell, g, h, &radially)) {
      continue;
    }
    if (IsCentreFailure(centre.limit)) {
      lower_to(cell);
      continue;
    }
    if (!centre.ok && failure_margin_rad > 0) {
      // A failing pose inside the scaled shape: the shape ends failure_margin_rad before it, and the cell
      // is looked at again (the scale falls by at least failure_margin_rad / rho each time).
      const double tc = 0.5 * (cell.t0 + g.t1), rho = shape.max_radius_rad(g.wc, g.wc);
      if (rho > 0 && tc <= scale * rho) {
        scale = std::min(scale, std::max(0.0, tc - failure_margin_rad) / rho);
        stack.push_back(hc);
        continue;
      }
    }
    const bool at_floor = std::max(g.radial, g.arc) <= floor_rad;
    // Split the heave range when the heave is what is missing: the cell is at the tilt floor, or the
    // centre's safe disk at its own heave alone would contain it.
    bool split_heave = false;
    if (centre.ok && h > heave_floor_m) {
      if (at_floor) {
        split_heave = true;
      } else {
        const PoseVerdict flat = evaluator.Evaluate(pose.x(), pose.y(), level);
        split_heave = flat.ok && g.HeldBy(flat.safe_radius_rad, 0, offset_rad);
      }
    }
    if (split_heave) {
      stack.push_back({cell, z_mid, hc.z_hi});
      stack.push_back({cell, hc.z_lo, z_mid});
      continue;
    }
    if (at_floor) {
      lower_to(cell);
      continue;
    }
    if ((radially ? g.radial : g.arc) <= floor_rad) radially = !radially;
    for (const search::PolarCell& half : search::HalvesAlong(cell, g, radially))
      stack.push_back({half, hc.z_lo, hc.z_hi});
  }
  return scale;
}

double ProveDiskOverHeave(PoseEvaluator& evaluator, ConstraintLevel level, double z_lo_m, double z_hi_m,
                          double radius_rad, double floor_rad, double heave_floor_m) {
  HeaveShape disk;
  disk.max_radius_rad = [radius_rad](double, double) { return radius_rad; };
  const double scale = ProveShapeOverHeave(evaluator, level, z_lo_m, z_hi_m, disk, floor_rad, heave_floor_m);
  return scale >= 1 ? radius_rad : scale * radius_rad;
}

CertifiedCylinder CertifyCylinder(const RobotModel& model, const SliceSearchOptions& options,
                                  const PlatformSpeedTable* speeds, ConstraintLevel level,
                                  const std::vector<double>& z_m, const SwzCylinder& cylinder, int threads,
                                  const std::atomic<bool>* stop) {
  CertifiedCylinder out;
  out.cylinder = cylinder;
  out.slice_radius_rad = cylinder.radius_rad;
  const int intervals = std::max(0, cylinder.last - cylinder.first);
  out.intervals = intervals;
  if (intervals == 0) return out;
  std::vector<double> proven(static_cast<size_t>(intervals), cylinder.radius_rad);
  std::atomic<long long> evaluations{0};
  // Blocks of kBlockIntervals intervals, each proven at once (cells in tilt, direction and heave: far
  // from the boundary one cell covers many slices); a block that falls short is proven interval by
  // interval, so that each interval's own radius is known. The blocks start at the cylinder's first
  // slice: the same for any thread count.
  const int blocks = (intervals + kBlockIntervals - 1) / kBlockIntervals;
  const double floor_rad = options.tolerance_rad / 64;
  std::atomic<int> proven_blocks{0};
  ParallelFor(
      blocks, threads, [&]() { return PoseEvaluator(model, PoseCheckOptionsFor(options), speeds); },
      [&](PoseEvaluator& evaluator, int b) {
        ++proven_blocks;
        const long long before = evaluator.evaluations();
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
        evaluations += evaluator.evaluations() - before;
      },
      [stop]() { return stop != nullptr && stop->load(); });
  out.stopped = proven_blocks < blocks;
  out.cylinder.radius_rad = *std::min_element(proven.begin(), proven.end());
  out.interval_radius_rad = std::move(proven);
  out.pose_evaluations = evaluations;
  return out;
}

CertifiedSolid CertifySolid(const RobotModel& model, const SliceSearchOptions& options,
                            const PlatformSpeedTable* speeds, ConstraintLevel level,
                            const std::vector<double>& z_m, const ConvexSolid& solid, int threads,
                            const std::atomic<bool>* stop) {
  CertifiedSolid out;
  out.fitted = solid;
  const int intervals = std::max(0, solid.last - solid.first);
  out.interval_scale.assign(static_cast<size_t>(intervals), 1.0);
  std::atomic<long long> evaluations{0};
  const double floor_rad = options.tolerance_rad / 64;
  // A cross-section away from the axis: the axis is proven too (the S2 reference; see Evaluate).
  const bool prove_axis =
      !solid.CentreAt(solid.z_min_m).isZero(0) || !solid.CentreAt(solid.z_max_m).isZero(0);
  PoseCheckOptions check = PoseCheckOptionsFor(options);
  check.stop = stop;
  ParallelFor(
      intervals, threads, [&]() { return PoseEvaluator(model, check, speeds); },
      [&](PoseEvaluator& evaluator, int i) {
        const long long before = evaluator.evaluations();
        const size_t k = static_cast<size_t>(solid.first) + static_cast<size_t>(i);
        HeaveShape shape;
        shape.max_radius_rad = [&solid](double w0, double w1) { return solid.MaxRadiusRad(w0, w1); };
        shape.centre_lo_rad = solid.CentreAt(z_m[k]);
        shape.centre_hi_rad = solid.CentreAt(z_m[k + 1]);
        double scale = ProveShapeOverHeave(evaluator, level, z_m[k], z_m[k + 1], shape, floor_rad,
                                           (z_m[k + 1] - z_m[k]) / kSolidHeaveSplits,
                                           kFailureMargin * options.tolerance_rad);
        if (prove_axis &&
            ProveDiskOverHeave(evaluator, level, z_m[k], z_m[k + 1], floor_rad, floor_rad) < floor_rad) {
          scale = 0;
        }
        out.interval_scale[static_cast<size_t>(i)] = scale;
        evaluations += evaluator.evaluations() - before;
      },
      [stop]() { return stop != nullptr && stop->load(); });
  if (stop != nullptr && stop->load()) throw SearchStopped();  // some intervals were never started
  out.scale = intervals > 0 ? *std::min_element(out.interval_scale.begin(), out.interval_scale.end()) : 1.0;
  out.solid = solid.Scaled(out.scale);
  out.pose_evaluations = evaluations;
  return out;
}

std::vector<CertifiedSolid> ProveConvexSolids(const RobotModel& model, const SliceSearchOptions& options,
                                              const PlatformSpeedTable* speeds,
                                              const std::vector<double>& z_m,
                                              const std::vector<std::vector<SliceRadius>>& regions,
                                              int threads) {
  std::vector<CertifiedSolid> out;
  for (const ConvexSolid& fitted : FitConvexSolids(z_m, regions)) {
    out.push_back(CertifySolid(model, options, speeds, ConstraintLevel::kS3, z_m, fitted, threads));
  }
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
  // A piece's middle heave is interpolated: within a few DBL_EPSILON of the heaves' magnitude.
  const double heave_rounding_m = 8 * DBL_EPSILON * std::max(std::abs(from.z_m), std::abs(to.z_m));
  SegmentProof proof;
  double slice_z = HUGE_VAL;
  std::vector<std::pair<double, double>> stack = {{0.0, 1.0}};  // pieces [s0, s1], nearest the start last
  while (!stack.empty()) {
    const auto [s0, s1] = stack.back();
    stack.pop_back();
    const PlatformPose mid = Lerp(from, to, 0.5 * (s0 + s1));
    // The piece lies within half_angle of tilt and half_heave of heave from its computed middle pose
    // (the heave's rounding raised: proof_arithmetic.h; a level segment keeps its exact heave).
    const double half_angle = 0.5 * (s1 - s0) * angle;
    const double half_heave =
        heave > 0 ? 0.5 * (s1 - s0) * heave * (1 + kProofAllowanceRel) + heave_rounding_m : 0.0;
    if (mid.z_m != slice_z) {
      evaluator.SetSlice(mid.z_m);
      evaluator.SetRadiusBound(tilt_bound);
      slice_z = mid.z_m;
    }
    const PoseVerdict v = evaluator.Evaluate(mid.alpha_rad, mid.beta_rad, level, half_heave);
    ++proof.verdicts;
    if (v.ok && DiskHolds(v.safe_radius_rad, half_angle, tilt_bound)) continue;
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
