// SPDX-License-Identifier: BSD-3-Clause
// SearchMethod::kCover, certified: witnesses from rays, then a covering of the disk by polar cells, each
// proven by the safe disk of its centre pose (pose_margins.h) or as a whole (search/cell_proof.h),
// refined only where a boundary is near; cells over several slices of a block share the work, scaled in
// tilt with heave as the block's goals are (so that along a moving boundary they stay shared).
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "search/cell_proof.h"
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

/// Pushes the two halves of the slice range of `c` (a < b), the lower half last; a half of one slice
/// gets its tilts (AtSlice).
void PushHeaveHalves(const BlockCell& c, const std::vector<double>& scale, std::vector<BlockCell>* stack) {
  const int m = c.a + (c.b - c.a) / 2;
  for (const auto& [a, b] : {std::pair{m + 1, c.b}, std::pair{c.a, m}}) {
    stack->push_back({a == b ? AtSlice(c.cell, scale[a]) : c.cell, a, b});
  }
}

}  // namespace

std::vector<int> SearchRadiiByCover(RayMarcher& marcher, PoseEvaluator& evaluator, ConstraintLevel level,
                                    double tolerance_rad, const std::vector<double>& z_m,
                                    const std::vector<SliceRadius*>& radii) {
  const int n = static_cast<int>(z_m.size());
  std::vector<SliceState> slices;
  for (int k = 0; k < n; ++k) slices.push_back({Witness(radii[k], tolerance_rad, z_m[k]), z_m[k]});
  const kinematics::CellProver prover(evaluator.model(), evaluator.options().mode,
                                      evaluator.options().joint_margin_rad,
                                      evaluator.options().singularity_margin);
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
  // The rates are bounded over the disk of the largest witness (it only shrinks, so the pair proofs made
  // under it stay valid: PoseEvaluator::SetRadiusBound).
  auto rates_bound = [&]() {
    double bound = 0;
    for (const SliceState& s : slices) bound = std::max(bound, s.witness.upper_rad());
    return bound;
  };
  double bound = rates_bound();
  // The block's tilt scale, from the goals the witnesses set (later failures only lower them: the cover
  // holds for any scale).
  std::vector<double> goals;
  for (const SliceState& s : slices) goals.push_back(s.goal());
  const BlockScale block_scale = FitScale(z_m, goals, tolerance_rad);
  std::vector<double> scale;
  double tau_reach = 0;  // scaled radius whose cell reaches every slice's bound
  for (int k = 0; k < n; ++k) {
    scale.push_back(block_scale.At(z_m[k]));
    tau_reach = std::max(tau_reach, bound / scale[k]);
  }
  // Each slice's goal (`goals`) and its goal over its scale (what a cell over several slices must reach),
  // kept as the witnesses and unproven cells lower them, in arrays: the cells over many slices scan them.
  std::vector<double> scaled_goals(static_cast<size_t>(n));
  auto refresh = [&](int k) {
    goals[k] = slices[k].goal();
    scaled_goals[k] = goals[k] / scale[k];
  };
  for (int k = 0; k < n; ++k) refresh(k);
  auto record = [&](SliceState& s, double omega, const RayOutcome& o) {
    const bool lowered = s.witness.Record(omega, o);
    if (lowered) {
      bound = rates_bound();
      refresh(static_cast<int>(&s - slices.data()));
    }
    return lowered;
  };
  std::vector<BlockCell> stack;
  for (const PolarCell& c : FirstSectors(kCoverSectors, n > 1 ? ReachUpRad(tau_reach, 0) : bound)) {
    stack.push_back({c, 0, n - 1});
  }
  const double witness_ray_size = tolerance_rad / kWitnessRayFraction;
  const double floor_size = tolerance_rad / kFloorFraction;
  while (!stack.empty()) {
    const BlockCell bc = stack.back();
    stack.pop_back();
    const PolarCell& cell = bc.cell;
    if (bc.a < bc.b) {
      // A cell over several slices (its radii scaled ones) is cut at the largest of their scaled goals and
      // proven over all of them, or split; it is not needed once it lies beyond every slice's goal.
      const double goal_max = *std::max_element(scaled_goals.begin() + bc.a, scaled_goals.begin() + bc.b + 1);
      // Below the largest scaled goal by more than the rounding of t0 S_k and of g_k / S_k, a cell is
      // needed by that slice; else each slice is asked exactly (a shortcut: it decides no proof).
      bool needed = cell.t0 < goal_max * (1 - kProofAllowanceRel);
      for (int k = bc.a; k <= bc.b && !needed; ++k) needed = cell.t0 * scale[k] < goals[k];
      // Reports the cell at each of its slices, in their tilts.
      auto observe = [&](CoverVerdict v) {
        for (int k = bc.a; k <= bc.b && cover_observer != nullptr; ++k) {
          const PolarCell at = AtSlice(cell, scale[k]);
          Observe(level, slices[k].z_m, at.t0, at.t1, at, v);
        }
      };
      if (!needed) {
        observe(CoverVerdict::kBeyondGoal);
        continue;
      }
      evaluator.SetRadiusBound(bound);
      const double span_m = slices[bc.b].z_m - slices[bc.a].z_m;
      if (cell.t0 >= goal_max) {  // needed by a rounding of goal / S_k only: slice by slice
        PushHeaveHalves(bc, scale, &stack);
        continue;
      }
      if (cell.t1 > goal_max) {
        stack.push_back({cell.WithRadii(goal_max, cell.t1), bc.a, bc.b});
        stack.push_back({cell.WithRadii(cell.t0, goal_max), bc.a, bc.b});
        continue;
      }
      // Its poses over the block (S_k lies between the scales of the block's ends: S is monotonic).
      const PolarCell foot =
          ScaledFootprint(cell, std::min(scale[bc.a], scale[bc.b]), std::max(scale[bc.a], scale[bc.b]));
      const CellGeometry g = Geometry(foot, foot.t1), own = Geometry(cell, cell.t1);
      const double z_lo = slices[bc.a].z_m, z_hi = slices[bc.b].z_m, z_mid = 0.5 * (z_lo + z_hi);
      const double h = CoveringHalfHeave(z_lo, z_mid, z_hi);
      evaluator.SetHeave(z_mid);
      const PoseVerdict centre = evaluator.Evaluate(g.centre.x(), g.centre.y(), level, h);
      if (centre.ok && g.HeldBy(centre.safe_radius_rad)) {
        observe(CoverVerdict::kProven);
        continue;
      }
      bool radially = own.radial >= own.arc;
      bool split_heave = !centre.ok;  // a failure is looked at slice by slice
      bool decided = split_heave;
      if (centre.ok) {
        // The enclosures over the scaled cell at every heave of the block, so at each slice's tilts.
        const kinematics::PoseCell whole = ScaledPoseCell(cell, block_scale, z_lo, z_hi);
        const WholeCellOutcome outcome =
            ProveCellWhole(prover, evaluator, level, whole, g.ReachUp(), radially);
        if (outcome.proven) {
          observe(CoverVerdict::kProven);
          continue;
        }
        if (!outcome.enclosures_held) {
          // Split where the enclosures' uncertainty is: the heave when its share is the largest, or when
          // the remainder is and the cell is small against its heave span (the heave's cross terms).
          radially = outcome.radially;
          split_heave = outcome.heave_dominant ||
                        (outcome.remainder_dominant &&
                         std::max(own.radial, own.arc) <= kSharedRemainderRadPerM * span_m) ||
                        (radially ? own.radial : own.arc) <= tolerance_rad / kSharedMinSideFraction;
          decided = true;
        }
      }
      const double size = std::max(own.radial, own.arc);
      if (!decided) {
        // The pairs failed (or the cell is beyond the enclosures' reach): split the slices apart when the
        // heave is what is missing (the centre's safe disk at its own heave would contain the cell) or the
        // cell is small against the heave span; else split in tilt and keep the cell over its slices.
        split_heave = size <= kSharedFloorRadPerM * span_m;
        if (!split_heave) {
          const PoseVerdict flat = evaluator.Evaluate(g.centre.x(), g.centre.y(), level);
          split_heave = flat.ok && g.HeldBy(flat.safe_radius_rad);
        }
      }
      if (split_heave || size <= floor_size) {
        PushHeaveHalves(bc, scale, &stack);
      } else {
        if ((radially ? own.radial : own.arc) <= floor_size) radially = !radially;
        for (const PolarCell& half : HalvesAlong(cell, own, radially)) stack.push_back({half, bc.a, bc.b});
      }
      continue;
    }
    // One slice.
    SliceState& s = slices[bc.a];
    const double goal = s.goal();
    if (cell.t0 >= goal) {
      Observe(level, s.z_m, cell.t0, cell.t1, cell, CoverVerdict::kBeyondGoal);
      continue;
    }
    evaluator.SetRadiusBound(bound);
    const CellGeometry g = Geometry(cell, std::min(cell.t1, goal));
    // Reports the cell as settled (cut at the goal) and its part beyond the goal.
    auto settle = [&](CoverVerdict v) {
      if (v != CoverVerdict::kBeyondGoal) Observe(level, s.z_m, cell.t0, g.t1, cell, v);
      if (g.t1 < cell.t1) Observe(level, s.z_m, g.t1, cell.t1, cell, CoverVerdict::kBeyondGoal);
    };
    const double tc = 0.5 * (cell.t0 + g.t1), wc = g.wc;
    evaluator.SetHeave(s.z_m);
    const PoseVerdict centre = evaluator.Evaluate(g.centre.x(), g.centre.y(), level);
    if (!centre.ok) {
      // A failure inside the goal lowers the witness: the first one the march finds on its ray, or the
      // centre itself (the march's steps are at least the angular step, so it may step over a small
      // failing set); then the cell is looked at again, against the lower goal.
      ++s.rays;
      if (!record(s, wc, marcher.March(wc, tc, level, witness_bisection, bound))) {
        RayOutcome at_centre;
        at_centre.fail_rad = tc;
        at_centre.failure = centre;
        record(s, wc, at_centre);
      }
      stack.push_back(bc);
      continue;
    }
    bool radially = g.radial >= g.arc;
    if (g.HeldBy(centre.safe_radius_rad) ||  // proven safe
        ProveCellWhole(prover, evaluator, level, cell, g, 0, &radially)) {
      settle(CoverVerdict::kProven);
      continue;
    }
    const double size = std::max(g.radial, g.arc);
    // A safe radius of 0 at a valid pose means a rate bound is infinite there (the disk of the rates
    // reaches gamma's branch cut) or the heave alone uses the margin up. The rates are bounded over the
    // tilts a step from the pose reaches and the cell's enclosures need no rates, so smaller cells may
    // still be proven: such a cell is split as any other, down to the floor.
    if (size <= floor_size) {
      s.unproven_from = std::min(s.unproven_from, cell.t0);
      refresh(bc.a);
      settle(CoverVerdict::kUnproven);
      continue;
    }
    if (size <= witness_ray_size && 2 * size > witness_ray_size) {
      // Near a boundary that no witness explains yet: look for a failure along the cell's bisector.
      ++s.rays;
      if (record(s, wc, marcher.March(wc, s.witness.upper_rad(), level, witness_bisection, bound))) {
        stack.push_back(bc);
        continue;
      }
    }
    // Split where the uncertainty is, unless that side is already at the floor.
    if ((radially ? g.radial : g.arc) <= floor_size) radially = !radially;
    for (const PolarCell& half : HalvesAlong(cell, g, radially)) stack.push_back({half, bc.a, bc.a});
    settle(CoverVerdict::kBeyondGoal);
  }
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
