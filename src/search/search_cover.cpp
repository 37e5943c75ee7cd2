// SPDX-License-Identifier: BSD-3-Clause
// SearchMethod::kCover, certified: witnesses from rays, then a covering of the disk by polar cells, each
// proven by the safe disk of its centre pose (pose_margins.h) or as a whole (search/cell_proof.h),
// refined only where a boundary is near; cells over several slices of a block share the work, scaled in
// tilt with heave as the block's goals are (so that along a moving boundary they stay shared).
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "search/cell_proof.h"
#include "search/cell_refiner.h"
#include "search/polar_cells.h"
#include "search/proof_constants.h"
#include "search/scaled_cells.h"
#include "search/search_methods.h"
#include "swz/angles.h"

namespace swz::search {
namespace {

/// Rays that give the cover method its first witnesses (the cells find the rest).
constexpr int kCoverFirstRays = 4;
/// A cell over the slices a..b of a block (heave span s = z_b - z_a) reaches the largest of their scaled
/// goals. Unproven, it is split into two slice ranges rather than in tilt or direction: when it fails at
/// its centre; when its enclosures' heave share is the largest; when their remainder is and its size is
/// below kSharedRemainderRadPerM s (the remainder shrinks with the tilt sides too: a larger factor split
/// the heave of cells that smaller tilt cells prove, 1.6x the paper run's time at 16); when the side it
/// would split is below tolerance / kSharedMinSideFraction (so a cell that some slice's boundary crosses is
/// not refined along that boundary); when its pairs fail and it is below kSharedFloorRadPerM s or the
/// centre's disk at its own heave would hold it; at the floor.
constexpr double kSharedRemainderRadPerM = 2;
constexpr double kSharedFloorRadPerM = 16;
constexpr double kSharedMinSideFraction = 16;
/// A slice's first witness ray follows its neighbour's limiting pose: the bracket grows from the tilt that
/// the two slices before extrapolate to along that direction (or the neighbour's failing tilt), in steps
/// from the witness bisection's tolerance (where the boundary moves smoothly, two poses bracket it). Then
/// rays kProbeDeg and more to either side look for a nearer failure as the limiting direction moves with
/// heave, doubling the offset while they find one (at most kMaxProbes rays), each bracket growing in
/// steps from tolerance / kWarmStepFraction. The probes run when the slice before moved its witness, and
/// otherwise once every kProbeHeaveM of heave (where the limiting direction stays put, each slice's
/// probes find nothing: 0.05 mm slices pay 8% fewer evaluations).
constexpr double kWarmStepFraction = 8;
constexpr double kProbeDeg = 0.2;
constexpr int kMaxProbes = 6;
constexpr double kProbeHeaveM = 2e-4;

thread_local std::vector<CoverCell>* cover_observer = nullptr;

/// Reports `cell` (tilts) at slice z to the observer, if any.
void Observe(ConstraintLevel level, double z_m, double t0, double t1, const PolarCell& cell, CoverVerdict v) {
  if (cover_observer != nullptr) cover_observer->push_back({level, z_m, t0, t1, cell.w0, cell.w1, v});
}

/// The witness search's state: the smallest failing tilt found, and the radius the cells must prove.
class Witness {
 public:
  Witness(SliceRadius* radius, double tolerance_rad, double z_m)
      : radius_(radius), tolerance_rad_(tolerance_rad), z_m_(z_m) {}

  double upper_rad() const { return radius_->upper_rad; }
  /// The radius the cells prove: r_upper - kGoalFraction tolerance once a failure is known, else the cap.
  double goal_rad() const {
    return radius_->limit == LimitKind::kNone
               ? radius_->upper_rad
               : std::max(0.0, radius_->upper_rad - kGoalFraction * tolerance_rad_);
  }
  /// Keeps ray `omega`'s failure when it is the nearest so far; true when it lowered r_upper.
  bool Record(double omega, const RayOutcome& o) {
    if (!(o.fail_rad < radius_->upper_rad)) return false;
    radius_->upper_rad = o.fail_rad;
    RecordLimitingPose(omega, o, z_m_, radius_);
    return true;
  }

 private:
  SliceRadius* radius_;
  double tolerance_rad_, z_m_;
};

/// One slice of a block: its witness, where its cells stopped unproven, and its rays.
struct SliceState {
  Witness witness;
  double z_m;
  double unproven_from = HUGE_VAL;  // the smallest inner radius of a cell left unproven at the floor
  int rays = 0;
  /// The radius the cells prove for this slice.
  double goal() const { return std::min(witness.goal_rad(), unproven_from); }
};

/// A polar cell over the slices a..b of the block (indices; a <= b): over the heave range z_a..z_b.
/// Over several slices (a < b) its radii are scaled ones (scaled_cells.h): at slice k its tilts are
/// AtSlice(cell, S_k); over one slice they are tilts.
struct BlockCell {
  PolarCell cell;
  int a, b;
};

/// The two halves of the slice range of `c` (a < b), the lower half second (looked at first); a half of
/// one slice gets its tilts (AtSlice).
CellPair<BlockCell> HeaveHalves(const BlockCell& c, const std::vector<double>& scale) {
  const int m = c.a + (c.b - c.a) / 2;
  const auto half = [&](int a, int b) {
    return BlockCell{a == b ? AtSlice(c.cell, scale[a]) : c.cell, a, b};
  };
  return {half(m + 1, c.b), half(c.a, m)};
}

/// The policy of the cover's cells (cell_refiner.h) over a block of slices: a cell over several slices
/// (its radii scaled ones, scaled_cells.h) is proven over all of them at once, or split into two ranges of
/// slices or in tilt; a cell over one slice is proven at its slice's heave, and its failures and the cells
/// left unproven at the floor lower that slice's goal.
class CoverCells {
 public:
  using Cell = BlockCell;

  CoverCells(RayMarcher& marcher, PoseEvaluator& evaluator, ConstraintLevel level, double tolerance_rad,
             const std::vector<double>& z_m, std::vector<SliceState>* slices)
      : marcher_(marcher),
        evaluator_(evaluator),
        prover_(evaluator.model(), evaluator.options().mode, evaluator.options().joint_margin_rad,
                evaluator.options().singularity_margin),
        level_(level),
        tolerance_rad_(tolerance_rad),
        slices_(*slices),
        witness_bisection_(tolerance_rad / kWitnessBisectionFraction),
        witness_ray_size_(tolerance_rad / kWitnessRayFraction),
        floor_size_(tolerance_rad / kFloorFraction) {
    const int n = static_cast<int>(z_m.size());
    // The rates are bounded over the disk of the largest witness (it only shrinks, so the pair proofs
    // made under it stay valid: PoseEvaluator::SetRadiusBound).
    bound_ = RatesBound();
    // The block's tilt scale, from the goals the witnesses set (later failures only lower them: the cover
    // holds for any scale).
    for (const SliceState& s : slices_) goals_.push_back(s.goal());
    block_scale_ = FitScale(z_m, goals_, tolerance_rad);
    double tau_reach = 0;  // scaled radius whose cell reaches every slice's bound
    for (int k = 0; k < n; ++k) {
      scale_.push_back(block_scale_.At(z_m[k]));
      tau_reach = std::max(tau_reach, bound_ / scale_[k]);
    }
    first_reach_ = n > 1 ? ReachUpRad(tau_reach, 0) : bound_;
    // Each slice's goal (`goals_`) and its goal over its scale (what a cell over several slices must
    // reach), kept as the witnesses and unproven cells lower them, in arrays: the cells over many slices
    // scan them.
    scaled_goals_.resize(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) Refresh(k);
  }
  /// The outer radius of the first sectors (scaled, over several slices).
  double first_reach() const { return first_reach_; }

  double FloorRad() const { return floor_size_; }

  Prepared Prepare(const Cell& bc, CellGeometry* g, CellGeometry* split, CellPair<Cell>* pieces) {
    const PolarCell& cell = bc.cell;
    if (bc.a < bc.b) {
      // A cell over several slices (its radii scaled ones) is cut at the largest of their scaled goals and
      // proven over all of them, or split; it is not needed once it lies beyond every slice's goal.
      const double goal_max =
          *std::max_element(scaled_goals_.begin() + bc.a, scaled_goals_.begin() + bc.b + 1);
      // Below the largest scaled goal by more than the rounding of t0 S_k and of g_k / S_k, a cell is
      // needed by that slice; else each slice is asked exactly (a shortcut: it decides no proof).
      bool needed = cell.t0 < goal_max * (1 - kProofAllowanceRel);
      for (int k = bc.a; k <= bc.b && !needed; ++k) needed = cell.t0 * scale_[k] < goals_[k];
      if (!needed) {
        ObserveBlock(bc, CoverVerdict::kBeyondGoal);
        return Prepared::kNotNeeded;
      }
      evaluator_.SetRadiusBound(bound_);
      if (cell.t0 >= goal_max) {  // needed by a rounding of goal / S_k only: slice by slice
        *pieces = HeaveHalves(bc, scale_);
        return Prepared::kReplaced;
      }
      if (cell.t1 > goal_max) {  // cut at the largest scaled goal, the inner piece looked at first
        *pieces = {Cell{cell.WithRadii(goal_max, cell.t1), bc.a, bc.b},
                   Cell{cell.WithRadii(cell.t0, goal_max), bc.a, bc.b}};
        return Prepared::kReplaced;
      }
      // Its poses over the block (S_k lies between the scales of the block's ends: S is monotonic): the
      // disk about the footprint's centre must hold them; the cell itself is split.
      const PolarCell foot =
          ScaledFootprint(cell, std::min(scale_[bc.a], scale_[bc.b]), std::max(scale_[bc.a], scale_[bc.b]));
      *g = Geometry(foot, foot.t1);
      *split = Geometry(cell, cell.t1);
      own_ = *split;
      return Prepared::kProve;
    }
    SliceState& s = slices_[bc.a];
    const double goal = s.goal();
    if (cell.t0 >= goal) {
      Observe(level_, s.z_m, cell.t0, cell.t1, cell, CoverVerdict::kBeyondGoal);
      return Prepared::kNotNeeded;
    }
    evaluator_.SetRadiusBound(bound_);
    *g = Geometry(cell, std::min(cell.t1, goal));
    *split = *g;
    return Prepared::kProve;
  }
  PoseVerdict Centre(const Cell& bc, const CellGeometry& g) {
    decided_ = split_heave_ = false;
    if (bc.a < bc.b) {
      const double z_lo = slices_[bc.a].z_m, z_hi = slices_[bc.b].z_m, z_mid = 0.5 * (z_lo + z_hi);
      const double h = CoveringHalfHeave(z_lo, z_mid, z_hi);
      evaluator_.SetHeave(z_mid);
      return evaluator_.Evaluate(g.centre.x(), g.centre.y(), level_, h);
    }
    evaluator_.SetHeave(slices_[bc.a].z_m);
    return evaluator_.Evaluate(g.centre.x(), g.centre.y(), level_);
  }
  bool DiskHolds(const Cell&, const CellGeometry& g, const PoseVerdict& centre) const {
    return g.HeldBy(centre.safe_radius_rad);
  }
  bool ProveWhole(const Cell& bc, const CellGeometry& g, bool* radially) {
    if (bc.a == bc.b) return ProveCellWhole(prover_, evaluator_, level_, bc.cell, g, 0, radially);
    // The enclosures over the scaled cell at every heave of the block, so at each slice's tilts.
    const double z_lo = slices_[bc.a].z_m, z_hi = slices_[bc.b].z_m;
    const kinematics::PoseCell whole = ScaledPoseCell(bc.cell, block_scale_, z_lo, z_hi);
    const WholeCellOutcome outcome =
        ProveCellWhole(prover_, evaluator_, level_, whole, g.ReachUp(), *radially);
    if (outcome.proven) return true;
    if (!outcome.enclosures_held) {
      // Split where the enclosures' uncertainty is: the heave when its share is the largest, or when the
      // remainder is and the cell is small against its heave span (the heave's cross terms).
      *radially = outcome.radially;
      split_heave_ = outcome.heave_dominant ||
                     (outcome.remainder_dominant &&
                      std::max(own_.radial, own_.arc) <= kSharedRemainderRadPerM * (z_hi - z_lo)) ||
                     (*radially ? own_.radial : own_.arc) <= tolerance_rad_ / kSharedMinSideFraction;
      decided_ = true;
    }
    return false;
  }
  void Proven(const Cell& bc, const CellGeometry& g) {
    if (bc.a < bc.b) {
      ObserveBlock(bc, CoverVerdict::kProven);
    } else {
      Settle(bc, g, CoverVerdict::kProven);
    }
  }
  CentreFailed Failed(const Cell& bc, const CellGeometry& g, const PoseVerdict& centre) {
    if (bc.a < bc.b) {
      decided_ = split_heave_ = true;  // a failure is looked at slice by slice
      return CentreFailed::kSplit;
    }
    // A failure inside the goal lowers the witness: the first one the march finds on its ray, or the
    // centre itself (the march's steps are at least the angular step, so it may step over a small failing
    // set); then the cell is looked at again, against the lower goal.
    SliceState& s = slices_[bc.a];
    const double tc = 0.5 * (bc.cell.t0 + g.t1);
    ++s.rays;
    if (!Record(s, g.wc, marcher_.March(g.wc, tc, level_, witness_bisection_, bound_))) {
      RayOutcome at_centre;
      at_centre.fail_rad = tc;
      at_centre.failure = centre;
      Record(s, g.wc, at_centre);
    }
    return CentreFailed::kRetry;
  }
  bool SplitHeave(const Cell& bc, const CellGeometry& g, const PoseVerdict&, double size,
                  CellPair<Cell>* halves) {
    if (bc.a == bc.b) return false;
    if (!decided_) {
      // The pairs failed (or the cell is beyond the enclosures' reach): split the slices apart when the
      // heave is what is missing (the centre's safe disk at its own heave would contain the cell) or the
      // cell is small against the heave span; else split in tilt and keep the cell over its slices.
      split_heave_ = size <= kSharedFloorRadPerM * (slices_[bc.b].z_m - slices_[bc.a].z_m) ||
                     HeaveIsWhatIsMissing(evaluator_, g.centre.x(), g.centre.y(), level_, g);
    }
    if (!(split_heave_ || size <= floor_size_)) return false;
    *halves = HeaveHalves(bc, scale_);
    return true;
  }
  bool Stuck(const Cell&, const CellGeometry&, const PoseVerdict&, double) const { return false; }
  // A safe radius of 0 at a valid pose means a rate bound is infinite there (the disk of the rates reaches
  // gamma's branch cut) or the heave alone uses the margin up. The rates are bounded over the tilts a step
  // from the pose reaches and the cell's enclosures need no rates, so smaller cells may still be proven:
  // such a cell is split as any other, down to the floor.
  void Unproven(const Cell& bc, const CellGeometry& g) {
    SliceState& s = slices_[bc.a];
    s.unproven_from = std::min(s.unproven_from, bc.cell.t0);
    Refresh(bc.a);
    Settle(bc, g, CoverVerdict::kUnproven);
  }
  /// Near a boundary that no witness explains yet: look for a failure along the cell's bisector.
  bool WitnessRay(const Cell& bc, const CellGeometry& g, const PoseVerdict&, double size) {
    if (bc.a < bc.b || !(size <= witness_ray_size_ && 2 * size > witness_ray_size_)) return false;
    SliceState& s = slices_[bc.a];
    ++s.rays;
    return Record(s, g.wc, marcher_.March(g.wc, s.witness.upper_rad(), level_, witness_bisection_, bound_));
  }
  void Split(const Cell& bc, const CellGeometry& g) {
    if (bc.a == bc.b) Settle(bc, g, CoverVerdict::kBeyondGoal);
  }

 private:
  double RatesBound() const {
    double bound = 0;
    for (const SliceState& s : slices_) bound = std::max(bound, s.witness.upper_rad());
    return bound;
  }
  void Refresh(int k) {
    goals_[k] = slices_[k].goal();
    scaled_goals_[k] = goals_[k] / scale_[k];
  }
  /// Keeps ray `omega`'s failure when it is the nearest so far for slice s; true when it lowered r_upper.
  bool Record(SliceState& s, double omega, const RayOutcome& o) {
    const bool lowered = s.witness.Record(omega, o);
    if (lowered) {
      bound_ = RatesBound();
      Refresh(static_cast<int>(&s - slices_.data()));
    }
    return lowered;
  }
  /// Reports a cell over several slices at each of them, in their tilts.
  void ObserveBlock(const Cell& bc, CoverVerdict v) const {
    for (int k = bc.a; k <= bc.b && cover_observer != nullptr; ++k) {
      const PolarCell at = AtSlice(bc.cell, scale_[k]);
      Observe(level_, slices_[k].z_m, at.t0, at.t1, at, v);
    }
  }
  /// Reports a cell of one slice as settled (cut at the goal) and its part beyond the goal.
  void Settle(const Cell& bc, const CellGeometry& g, CoverVerdict v) const {
    const double z = slices_[bc.a].z_m;
    if (v != CoverVerdict::kBeyondGoal) Observe(level_, z, bc.cell.t0, g.t1, bc.cell, v);
    if (g.t1 < bc.cell.t1) Observe(level_, z, g.t1, bc.cell.t1, bc.cell, CoverVerdict::kBeyondGoal);
  }

  RayMarcher& marcher_;
  PoseEvaluator& evaluator_;
  const kinematics::CellProver prover_;
  ConstraintLevel level_;
  double tolerance_rad_;
  std::vector<SliceState>& slices_;
  double witness_bisection_, witness_ray_size_, floor_size_;
  double bound_ = 0, first_reach_ = 0;
  BlockScale block_scale_;
  std::vector<double> scale_, goals_, scaled_goals_;
  // The block cell being refined: its own geometry (what it is split by), and whether its split is
  // decided and in heave.
  CellGeometry own_;
  bool decided_ = false, split_heave_ = false;
};

}  // namespace

std::vector<int> SearchRadiiByCover(RayMarcher& marcher, PoseEvaluator& evaluator, ConstraintLevel level,
                                    double tolerance_rad, const std::vector<double>& z_m,
                                    const std::vector<SliceRadius*>& radii) {
  const int n = static_cast<int>(z_m.size());
  std::vector<SliceState> slices;
  for (int k = 0; k < n; ++k) slices.push_back({Witness(radii[k], tolerance_rad, z_m[k]), z_m[k]});
  // A witness's tilt needs to be known to a small part of the bracket only.
  const double witness_bisection = tolerance_rad / kWitnessBisectionFraction;
  double probed_z_m = -HUGE_VAL;  // the heave of the last slice whose probes ran
  bool probe_next = true;         // the slice before did not follow its neighbour, or its probes moved
  for (int k = 0; k < n; ++k) {
    SliceState& s = slices[k];
    const bool probe_now = probe_next;
    probe_next = true;
    evaluator.SetHeave(s.z_m);
    // From the second slice on, the first witness is looked for next to the previous slice's (a warm
    // start: neighbouring slices fail at nearly the same pose); the cells find any nearer failure.
    const SliceRadius* previous = k > 0 ? radii[k - 1] : nullptr;
    if (previous != nullptr && previous->limit != LimitKind::kNone && s.witness.upper_rad() > 0) {
      ++s.rays;
      const SliceRadius* before = k > 1 ? radii[k - 2] : nullptr;
      const bool trend = before != nullptr && before->limit != LimitKind::kNone &&
                         before->direction_rad == previous->direction_rad;
      const double guess = previous->upper_rad + (trend ? previous->upper_rad - before->upper_rad : 0.0);
      const RayOutcome o = marcher.Bracket(previous->direction_rad, guess, s.witness.upper_rad(),
                                           witness_bisection, level, witness_bisection, 0);
      if (s.witness.Record(previous->direction_rad, o)) {
        if (!probe_now && s.z_m - probed_z_m < kProbeHeaveM) {
          probe_next = false;
          continue;
        }
        probed_z_m = s.z_m;
        double omega = previous->direction_rad, offset = DegToRad(kProbeDeg), side = 1;
        bool moved = false;
        for (int probe = 0; probe < kMaxProbes; ++probe, ++s.rays) {
          const double omega_try = omega + side * offset;
          const RayOutcome p =
              marcher.Bracket(omega_try, s.witness.upper_rad(), s.witness.upper_rad(),
                              tolerance_rad / kWarmStepFraction, level, witness_bisection, 0);
          if (s.witness.Record(omega_try, p)) {
            omega = omega_try, offset *= 2, moved = true;
          } else if (!moved && side > 0) {
            side = -1;  // the other side
          } else {
            break;
          }
        }
        probe_next = moved;
        continue;
      }
      // The ray fails, but not inside the witness this level inherited (the previous level's): that one
      // stands, and the cells find any nearer failure.
      if (o.fail_rad < HUGE_VAL) continue;
    }
    for (int j = 0; j < kCoverFirstRays; ++j, ++s.rays) {
      const double omega = 2 * kPi * j / kCoverFirstRays;
      s.witness.Record(omega, marcher.March(omega, s.witness.upper_rad(), level, witness_bisection));
    }
  }
  CoverCells cells(marcher, evaluator, level, tolerance_rad, z_m, &slices);
  std::vector<BlockCell> first;
  for (const PolarCell& c : FirstSectors(marcher.options().cover_sectors, cells.first_reach()))
    first.push_back({c, 0, n - 1});
  RefineCells(cells, first);
  std::vector<int> rays(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    radii[k]->radius_rad = slices[k].goal();
    rays[k] = slices[k].rays;
  }
  return rays;
}

void SetCoverObserver(std::vector<CoverCell>* cells) {
  cover_observer = cells;
}

int SearchRadiusByCover(RayMarcher& marcher, PoseEvaluator& evaluator, ConstraintLevel level,
                        double tolerance_rad, double z_m, SliceRadius* radius) {
  return SearchRadiiByCover(marcher, evaluator, level, tolerance_rad, {z_m}, {radius})[0];
}

}  // namespace swz::search
