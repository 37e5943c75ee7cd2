// SearchMethod::kCover, certified: witnesses from rays, then a covering of the disk by polar cells, each
// proven by the safe disk of its centre pose (pose_margins.h) or, at S1 and S2, by the enclosures of the
// whole cell (kinematics/cell_enclosure.h), refined only where a boundary is near.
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

}  // namespace

int SearchRadiusByCover(RayMarcher& marcher, PoseEvaluator& evaluator, ConstraintLevel level,
                        double tolerance_rad, double z_m, SliceRadius* radius) {
  Witness witness(radius, tolerance_rad, z_m);
  const kinematics::CellProver prover(evaluator.model(), evaluator.options().mode);
  int rays = 0;
  // A witness's tilt needs to be known to a small part of the bracket only.
  const double witness_bisection = tolerance_rad / kWitnessBisectionFraction;
  for (int j = 0; j < kCoverFirstRays; ++j, ++rays) {
    const double omega = 2 * kPi * j / kCoverFirstRays;
    witness.Record(omega, marcher.March(omega, witness.upper_rad(), level, witness_bisection));
  }
  std::vector<PolarCell> stack = FirstSectors(kCoarseRays, witness.upper_rad());
  const double witness_ray_size = tolerance_rad / kWitnessRayFraction;
  const double floor_size = tolerance_rad / kFloorFraction;
  double unproven_from = HUGE_VAL;  // the smallest inner radius of a cell left unproven at the floor
  while (!stack.empty()) {
    const PolarCell cell = stack.back();
    stack.pop_back();
    const double goal = std::min(witness.goal_rad(), unproven_from);
    if (cell.t0 >= goal) continue;
    const CellGeometry g = Geometry(cell, std::min(cell.t1, goal));
    const double tc = 0.5 * (cell.t0 + g.t1), wc = g.wc;
    evaluator.SetRadiusBound(witness.upper_rad());
    const PoseVerdict centre = evaluator.Evaluate(g.centre.x(), g.centre.y(), level);
    if (!centre.ok) {
      // A failure inside the goal lowers the witness: the first one the march finds on its ray, or the
      // centre itself (the march's steps are at least the angular step, so it may step over a small
      // failing set); then the cell is looked at again, against the lower goal.
      ++rays;
      if (!witness.Record(wc, marcher.March(wc, tc, level, witness_bisection))) {
        RayOutcome at_centre;
        at_centre.fail_rad = tc;
        at_centre.failure = centre;
        witness.Record(wc, at_centre);
      }
      stack.push_back(cell);
      continue;
    }
    if (centre.safe_radius_rad * centre.safe_radius_rad >= g.circumradius_sq) continue;  // proven safe
    bool radially = g.radial >= g.arc;
    if (ProveCellWhole(prover, evaluator, level, cell, g, 0, &radially)) continue;
    const double size = std::max(g.radial, g.arc);
    // A safe radius of 0 at a valid pose means a rate bound is infinite there (the disk of the rates
    // reaches gamma's branch cut) or the heave alone uses the margin up: smaller cells cannot help.
    if (size <= floor_size || centre.safe_radius_rad <= 0) {
      unproven_from = std::min(unproven_from, cell.t0);
      continue;
    }
    if (size <= witness_ray_size && 2 * size > witness_ray_size) {
      // Near a boundary that no witness explains yet: look for a failure along the cell's bisector.
      ++rays;
      if (witness.Record(wc, marcher.March(wc, witness.upper_rad(), level, witness_bisection))) {
        stack.push_back(cell);
        continue;
      }
    }
    // Split where the uncertainty is, unless that side is already at the floor.
    if ((radially ? g.radial : g.arc) <= floor_size) radially = !radially;
    PushHalvesAlong(cell, g, radially, &stack);
  }
  radius->radius_rad = std::min(witness.goal_rad(), unproven_from);
  return rays;
}

}  // namespace swz::search
