// SearchMethod::kCover, certified: witnesses from rays, then a covering of the disk by polar cells, each
// proven by the safe disk of its centre pose (pose_margins.h) or as a whole (search/cell_proof.h),
// refined only where a boundary is near; cells over several slices of a block share the work.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "search/cell_proof.h"
#include "search/polar_cells.h"
#include "search/search_methods.h"
#include "swz/angles.h"

namespace swz::search {
namespace {

/// Rays that give the cover method its first witnesses (the cells find the rest).
constexpr int kCoverFirstRays = 4;
/// A cell whose sides are below tolerance / kWitnessRayFraction and still unproven sends one ray along
/// its bisector to look for a failure beyond it; below tolerance / kFloorFraction it stays unproven and
/// bounds the radius from above.
constexpr double kWitnessRayFraction = 32;
constexpr double kFloorFraction = 2048;
/// The cells prove the disk up to r_upper - kGoalFraction tolerance: the bracket, with a margin for
/// rounding below the tolerance.
constexpr double kGoalFraction = 0.95;
/// Witness rays bisect their first failing bracket to tolerance / kWitnessBisectionFraction.
constexpr double kWitnessBisectionFraction = 64;
/// Sectors of the first cells.
constexpr int kCoverSectors = 32;
/// A cell over the slices a..b of a block (heave span s = z_b - z_a) stays over all of them only inside
/// every slice's goal by max(kSharedGapTolerances tolerance, SliceSearchOptions::shared_gap_rad_per_m s):
/// a range of heave costs each margin its heave rate times s / 2, which near a boundary the cell cannot
/// spare (16 rad/m was the best of 2 to 64 on the paper's robot). Below kSharedFloorRadPerM s of size such
/// a cell is split into its slices instead of smaller cells.
constexpr double kSharedGapTolerances = 2;
constexpr double kSharedFloorRadPerM = 16;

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
struct BlockCell {
  PolarCell cell;
  int a, b;
};

/// Pushes the two halves of the slice range of `c` (a < b), the lower half last.
void PushHeaveHalves(const BlockCell& c, std::vector<BlockCell>* stack) {
  const int m = c.a + (c.b - c.a) / 2;
  stack->push_back({c.cell, m + 1, c.b});
  stack->push_back({c.cell, c.a, m});
}

}  // namespace

std::vector<int> SearchRadiiByCover(RayMarcher& marcher, PoseEvaluator& evaluator, ConstraintLevel level,
                                    double tolerance_rad, const std::vector<double>& z_m,
                                    const std::vector<SliceRadius*>& radii) {
  const double shared_gap_rad_per_m = marcher.options().shared_gap_rad_per_m;
  const int n = static_cast<int>(z_m.size());
  std::vector<SliceState> slices;
  for (int k = 0; k < n; ++k) slices.push_back({Witness(radii[k], tolerance_rad, z_m[k]), z_m[k]});
  const kinematics::CellProver prover(evaluator.model(), evaluator.options().mode);
  // A witness's tilt needs to be known to a small part of the bracket only.
  const double witness_bisection = tolerance_rad / kWitnessBisectionFraction;
  for (int k = 0; k < n; ++k) {
    SliceState& s = slices[k];
    evaluator.SetHeave(s.z_m);
    // From the second slice on, the first witness is looked for next to the previous slice's (a warm
    // start: neighbouring slices fail at nearly the same pose); the cells find any nearer failure.
    const SliceRadius* previous = k > 0 ? radii[k - 1] : nullptr;
    if (previous != nullptr && previous->limit != LimitKind::kNone && s.witness.upper_rad() > 0) {
      ++s.rays;
      const RayOutcome o = marcher.Bracket(previous->direction_rad, previous->upper_rad,
                                           s.witness.upper_rad(), tolerance_rad, level, witness_bisection, 0);
      if (s.witness.Record(previous->direction_rad, o)) continue;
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
  auto record = [&](SliceState& s, double omega, const RayOutcome& o) {
    const bool lowered = s.witness.Record(omega, o);
    if (lowered) bound = rates_bound();
    return lowered;
  };
  std::vector<BlockCell> stack;
  for (const PolarCell& c : FirstSectors(kCoverSectors, bound)) stack.push_back({c, 0, n - 1});
  const double witness_ray_size = tolerance_rad / kWitnessRayFraction;
  const double floor_size = tolerance_rad / kFloorFraction;
  while (!stack.empty()) {
    const BlockCell bc = stack.back();
    stack.pop_back();
    const PolarCell& cell = bc.cell;
    double goal_max = 0, goal_min = HUGE_VAL;
    for (int k = bc.a; k <= bc.b; ++k) {
      goal_max = std::max(goal_max, slices[k].goal());
      goal_min = std::min(goal_min, slices[k].goal());
    }
    if (cell.t0 >= goal_max) continue;
    evaluator.SetRadiusBound(bound);
    if (bc.a < bc.b) {
      // A cell over several slices proves what all of them need: it lies inside every slice's goal, by
      // a margin (near a boundary the slices are searched one by one).
      const double span_m = slices[bc.b].z_m - slices[bc.a].z_m;
      const double shared_to =
          goal_min - std::max(kSharedGapTolerances * tolerance_rad, shared_gap_rad_per_m * span_m);
      if (cell.t0 >= shared_to) {
        PushHeaveHalves(bc, &stack);
        continue;
      }
      if (cell.t1 > shared_to) {
        stack.push_back({{shared_to, cell.t1, cell.w0, cell.w1, cell.u0, cell.u1}, bc.a, bc.b});
        stack.push_back({{cell.t0, shared_to, cell.w0, cell.w1, cell.u0, cell.u1}, bc.a, bc.b});
        continue;
      }
      const CellGeometry g = Geometry(cell, cell.t1);
      const double z_lo = slices[bc.a].z_m, z_hi = slices[bc.b].z_m, z_mid = 0.5 * (z_lo + z_hi);
      const double h = std::max(z_mid - z_lo, z_hi - z_mid) * (1 + 1e-12);  // covers both ends
      evaluator.SetHeave(z_mid);
      const PoseVerdict centre = evaluator.Evaluate(g.centre.x(), g.centre.y(), level, h);
      if (centre.ok && centre.safe_radius_rad * centre.safe_radius_rad >= g.circumradius_sq) continue;
      bool radially = g.radial >= g.arc;
      if (centre.ok && ProveCellWhole(prover, evaluator, level, cell, g, h, &radially)) continue;
      // Split the slices apart when the heave is what is missing (the centre's safe disk at its own heave
      // would contain the cell), when the centre fails (a failure is looked at slice by slice), or near
      // the floor; else split in tilt and keep the cell over all its slices.
      bool split_heave = !centre.ok || std::max(g.radial, g.arc) <= kSharedFloorRadPerM * span_m;
      if (!split_heave) {
        const PoseVerdict flat = evaluator.Evaluate(g.centre.x(), g.centre.y(), level);
        split_heave = flat.ok && flat.safe_radius_rad * flat.safe_radius_rad >= g.circumradius_sq;
      }
      if (split_heave) {
        PushHeaveHalves(bc, &stack);
      } else {
        if ((radially ? g.radial : g.arc) <= floor_size) radially = !radially;
        for (const PolarCell& half : HalvesAlong(cell, g, radially)) stack.push_back({half, bc.a, bc.b});
      }
      continue;
    }
    // One slice.
    SliceState& s = slices[bc.a];
    const double goal = s.goal();
    const CellGeometry g = Geometry(cell, std::min(cell.t1, goal));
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
    if (centre.safe_radius_rad * centre.safe_radius_rad >= g.circumradius_sq) continue;  // proven safe
    bool radially = g.radial >= g.arc;
    if (ProveCellWhole(prover, evaluator, level, cell, g, 0, &radially)) continue;
    const double size = std::max(g.radial, g.arc);
    // A safe radius of 0 at a valid pose means a rate bound is infinite there (the disk of the rates
    // reaches gamma's branch cut) or the heave alone uses the margin up: smaller cells cannot help.
    if (size <= floor_size || centre.safe_radius_rad <= 0) {
      s.unproven_from = std::min(s.unproven_from, cell.t0);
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
  }
  std::vector<int> rays(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    radii[k]->radius_rad = slices[k].goal();
    rays[k] = slices[k].rays;
  }
  return rays;
}

int SearchRadiusByCover(RayMarcher& marcher, PoseEvaluator& evaluator, ConstraintLevel level,
                        double tolerance_rad, double z_m, SliceRadius* radius) {
  return SearchRadiiByCover(marcher, evaluator, level, tolerance_rad, {z_m}, {radius})[0];
}

}  // namespace swz::search
