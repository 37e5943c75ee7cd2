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
#include "search/cell_refiner.h"
#include "search/polar_cells.h"
#include "search/proof_constants.h"
#include "search/prover_searches.h"

namespace swz {
namespace {

PlatformPose Lerp(const PlatformPose& a, const PlatformPose& b, double s) {
  return {a.alpha_rad + s * (b.alpha_rad - a.alpha_rad), a.beta_rad + s * (b.beta_rad - a.beta_rad),
          a.z_m + s * (b.z_m - a.z_m)};
}

/// Failures that belong to the heave's centre pose (the S2 reference), not to the pose asked.
bool IsCentreFailure(LimitKind k) {
  return k == LimitKind::kCentreUnreachable || k == LimitKind::kCentreSingular;
}

/// The policy of ProveShapeOverHeave's cells (search/cell_refiner.h): polar cells about the shape's
/// centre over a heave range, proven by the verdict at the cell's centre pose over the range's half-extent
/// or (about alpha = beta = 0 only) by the enclosures. Every cell left unproven lies at or beyond
/// `scale()` times the shape (its inner edge is beyond the scaled boundary on all its directions), so the
/// scaled shape lies in proven cells over the whole heave range (a cell's inner edge is the outer edge of
/// cells proven or split further; a heave split keeps the polar cell).
class HeaveShapeCells {
 public:
  /// Cells in (tilt, direction, heave) about the shape's centre: a polar cell over a heave range.
  struct Cell {
    search::PolarCell cell;
    double z_lo, z_hi;
  };

  HeaveShapeCells(PoseEvaluator& evaluator, const kinematics::CellProver& prover, ConstraintLevel level,
                  const HeaveShape& shape, double z_lo_m, const Eigen::Vector2d& drift, double floor_rad,
                  double heave_floor_m, double failure_margin_rad)
      : evaluator_(evaluator),
        prover_(prover),
        level_(level),
        shape_(shape),
        z_lo_m_(z_lo_m),
        drift_(drift),
        floor_rad_(floor_rad),
        heave_floor_m_(heave_floor_m),
        failure_margin_rad_(failure_margin_rad),
        // The enclosures of search/cell_proof.h apply to cells polar about alpha = beta = 0.
        about_axis_(shape.centre_lo_rad.isZero(0) && shape.centre_hi_rad.isZero(0)) {}

  double scale() const { return scale_; }
  double FloorRad() const { return floor_rad_; }

  search::Prepared Prepare(const Cell& c, search::CellGeometry* g, search::CellGeometry* split,
                           search::CellPair<Cell>*) {
    const double need = scale_ * shape_.max_radius_rad(c.cell.w0, c.cell.w1);
    if (c.cell.t0 >= need) return search::Prepared::kNotNeeded;
    *g = search::Geometry(c.cell, std::min(c.cell.t1, need));
    *split = *g;
    return search::Prepared::kProve;
  }
  PoseVerdict Centre(const Cell& c, const search::CellGeometry& g) {
    z_mid_ = 0.5 * (c.z_lo + c.z_hi);
    h_ = CoveringHalfHeave(c.z_lo, z_mid_, c.z_hi);
    // The cell's poses lie within its circumradius of the centre pose plus the centre's drift over h.
    shift_ = drift_.norm() * h_;
    const Eigen::Vector2d offset = shape_.centre_lo_rad + (z_mid_ - z_lo_m_) * drift_;
    pose_ = offset + g.centre;
    offset_rad_ = offset.cwiseAbs().maxCoeff();
    evaluator_.SetHeave(z_mid_);
    return evaluator_.Evaluate(pose_.x(), pose_.y(), level_, h_);
  }
  bool DiskHolds(const Cell&, const search::CellGeometry& g, const PoseVerdict& centre) const {
    return g.HeldBy(centre.safe_radius_rad, shift_, offset_rad_);
  }
  bool ProveWhole(const Cell& c, const search::CellGeometry& g, bool* radially) {
    return about_axis_ && search::ProveCellWhole(prover_, evaluator_, level_, c.cell, g, h_, radially);
  }
  void Proven(const Cell&, const search::CellGeometry&) {}
  search::CentreFailed Failed(const Cell& c, const search::CellGeometry& g, const PoseVerdict& centre) {
    if (IsCentreFailure(centre.limit)) {
      LowerTo(c.cell);
      return search::CentreFailed::kSettled;
    }
    if (failure_margin_rad_ > 0) {
      // A failing pose inside the scaled shape: the shape ends failure_margin_rad before it, and the cell
      // is looked at again (the scale falls by at least failure_margin_rad / rho each time).
      const double tc = 0.5 * (c.cell.t0 + g.t1), rho = shape_.max_radius_rad(g.wc, g.wc);
      if (rho > 0 && tc <= scale_ * rho) {
        scale_ = std::min(scale_, std::max(0.0, tc - failure_margin_rad_) / rho);
        return search::CentreFailed::kRetry;
      }
    }
    return search::CentreFailed::kSplit;
  }
  /// Split the heave range when the heave is what is missing: the cell is at the tilt floor, or the
  /// centre's safe disk at its own heave alone would contain it. The lower half is looked at first.
  bool SplitHeave(const Cell& c, const search::CellGeometry& g, const PoseVerdict& centre, double size,
                  search::CellPair<Cell>* halves) {
    if (!centre.ok || !(h_ > heave_floor_m_)) return false;
    if (!(size <= floor_rad_ ||
          search::HeaveIsWhatIsMissing(evaluator_, pose_.x(), pose_.y(), level_, g, offset_rad_))) {
      return false;
    }
    *halves = {Cell{c.cell, z_mid_, c.z_hi}, Cell{c.cell, c.z_lo, z_mid_}};
    return true;
  }
  bool Stuck(const Cell&, const search::CellGeometry&, const PoseVerdict&, double) const { return false; }
  void Unproven(const Cell& c, const search::CellGeometry&) { LowerTo(c.cell); }
  bool WitnessRay(const Cell&, const search::CellGeometry&, const PoseVerdict&, double) const {
    return false;
  }
  void Split(const Cell&, const search::CellGeometry&) {}

 private:
  /// The scale falls to where `cell` begins, so that the cell is beyond the scaled shape.
  void LowerTo(const search::PolarCell& cell) {
    const double outer = shape_.max_radius_rad(cell.w0, cell.w1);
    double s = outer > 0 ? cell.t0 / outer : 0.0;
    if (s * outer > cell.t0) s = std::nextafter(s, 0.0);
    scale_ = std::min(scale_, s);
  }

  PoseEvaluator& evaluator_;
  const kinematics::CellProver& prover_;
  ConstraintLevel level_;
  const HeaveShape& shape_;
  double z_lo_m_;
  Eigen::Vector2d drift_;
  double floor_rad_, heave_floor_m_, failure_margin_rad_;
  bool about_axis_;
  double scale_ = 1;
  // The cell being refined: its middle heave, half-extent, the centre's drift over it, its centre pose
  // and the shape centre's magnitude there.
  double z_mid_ = 0, h_ = 0, shift_ = 0, offset_rad_ = 0;
  Eigen::Vector2d pose_ = Eigen::Vector2d::Zero();
};

}  // namespace

double ProveShapeOverHeave(PoseEvaluator& evaluator, ConstraintLevel level, double z_lo_m, double z_hi_m,
                           const HeaveShape& shape, double floor_rad, double heave_floor_m,
                           double failure_margin_rad) {
  SWZ_DEMAND(z_lo_m <= z_hi_m);
  SWZ_DEMAND(floor_rad > 0);
  const double height = z_hi_m - z_lo_m;
  // The centre's drift per metre of heave.
  const Eigen::Vector2d drift = height > 0
                                    ? Eigen::Vector2d((shape.centre_hi_rad - shape.centre_lo_rad) / height)
                                    : Eigen::Vector2d::Zero();
  std::vector<search::PolarCell> first = search::FirstSectors(search::kHeaveSectors, 0);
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
  if (!(heave_floor_m > 0)) heave_floor_m = height / kHeaveFloorSplits;
  HeaveShapeCells cells(evaluator, prover, level, shape, z_lo_m, drift, floor_rad, heave_floor_m,
                        failure_margin_rad);
  std::vector<HeaveShapeCells::Cell> first_cells;
  for (const search::PolarCell& c : first) first_cells.push_back({c, z_lo_m, z_hi_m});
  search::RefineCells(cells, first_cells);
  return cells.scale();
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
