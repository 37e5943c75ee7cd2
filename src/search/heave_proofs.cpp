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

#include "common/demand.h"
#include "common/parallel_for.h"
#include "common/proof_arithmetic.h"
#include "search/cell_proof.h"
#include "search/polar_cells.h"
#include "search/prover_searches.h"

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

double ProveShapeOverHeave(PoseEvaluator& evaluator, ConstraintLevel level, double z_lo_m, double z_hi_m,
                           const HeaveShape& shape, double floor_rad, double heave_floor_m,
                           double failure_margin_rad) {
  SWZ_DEMAND(z_lo_m <= z_hi_m);
  SWZ_DEMAND(floor_rad > 0);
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
                                      evaluator.options().joint_margin_rad,
                                      evaluator.options().singularity_margin);
  // Cells in (tilt, direction, heave) about the shape's centre: a polar cell over a heave range.
  struct HeaveCell {
    search::PolarCell cell;
    double z_lo, z_hi;
  };
  std::vector<HeaveCell> stack;
  for (const search::PolarCell& c : first) stack.push_back({c, z_lo_m, z_hi_m});
  if (!(heave_floor_m > 0)) heave_floor_m = height / kHeaveFloorSplits;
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
  SWZ_DEMAND(radius_rad >= 0);
  HeaveShape disk;
  disk.max_radius_rad = [radius_rad](double, double) { return radius_rad; };
  const double scale = ProveShapeOverHeave(evaluator, level, z_lo_m, z_hi_m, disk, floor_rad, heave_floor_m);
  return scale >= 1 ? radius_rad : scale * radius_rad;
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
                          const PlatformPose& to, double floor_rad, double floor_m, double margin_rad,
                          double margin_m) {
  const double tilt_bound =
      std::max(std::hypot(from.alpha_rad, from.beta_rad), std::hypot(to.alpha_rad, to.beta_rad)) + margin_rad;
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
    const PoseVerdict v = evaluator.Evaluate(mid.alpha_rad, mid.beta_rad, level, half_heave + margin_m);
    ++proof.verdicts;
    if (v.ok && DiskHolds(v.safe_radius_rad, half_angle + margin_rad, tilt_bound)) continue;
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
