// SearchMethod::kCover, certified: witnesses from rays, then a covering of the disk by polar cells, each
// proven by the safe disk of its centre pose (pose_margins.h), refined only where a boundary is near.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "search/search_methods.h"
#include "swz/angles.h"

namespace swz::search {
namespace {

/// Rays that give the cover method its first witnesses (the cells find the rest).
constexpr int kCoverFirstRays = 16;
/// A cell whose sides are below tolerance / kWitnessRayFraction and still unproven sends one ray along
/// its bisector to look for a failure beyond it; below tolerance / kFloorFraction it stays unproven and
/// bounds the radius from above.
constexpr double kWitnessRayFraction = 32;
constexpr double kFloorFraction = 2048;
/// The cells prove the disk up to r_upper - kGoalFraction tolerance: the bracket, with a margin for
/// rounding below the tolerance.
constexpr double kGoalFraction = 0.95;

/// A polar cell [t0, t1] x [w0, w1], with the unit directions of its two sides (no trigonometry in the
/// loop: a side's bisector is the normalised sum of the sides' directions, sectors being under pi wide).
struct Cell {
  double t0, t1, w0, w1;   // radii and directions, rad
  Eigen::Vector2d u0, u1;  // (cos w, sin w) of w0 and w1
};

/// The witness search's state: the smallest failing tilt found, and the radius the cells must prove.
class Witness {
 public:
  Witness(SliceRadius* radius, double tolerance_rad, double z_m)
      : radius_(radius), tolerance_rad_(tolerance_rad), z_m_(z_m) {}

  double upper_rad() const { return radius_->upper_rad; }
  /// The radius the cells prove: r_upper - tolerance / 2 once a failure is known, else the cap.
  double goal_rad() const {
    return radius_->limit == LimitKind::kNone
               ? radius_->upper_rad
               : std::max(0.0, radius_->upper_rad - kGoalFraction * tolerance_rad_);
  }
  /// Keeps ray `omega`'s failure when it is the nearest so far; true when it lowered r_upper.
  bool Record(double omega, const RayOutcome& o) {
    if (!(o.fail_rad < radius_->upper_rad)) return false;
    radius_->upper_rad = o.fail_rad;
    radius_->direction_rad = omega;
    radius_->limiting_pose = PlatformPose{o.fail_rad * std::cos(omega), o.fail_rad * std::sin(omega), z_m_};
    radius_->limit = o.failure.limit;
    radius_->limiting_leg = o.failure.leg;
    radius_->limiting_element = o.failure.element;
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
  int rays = 0;
  for (int j = 0; j < kCoverFirstRays; ++j, ++rays) {
    const double omega = 2 * kPi * j / kCoverFirstRays;
    witness.Record(omega, marcher.March(omega, witness.upper_rad(), level));
  }
  auto direction = [](double w) { return Eigen::Vector2d(std::cos(w), std::sin(w)); };
  std::vector<Cell> stack;
  for (int j = kCoarseRays - 1; j >= 0; --j) {
    const double w0 = 2 * kPi * j / kCoarseRays, w1 = 2 * kPi * (j + 1) / kCoarseRays;
    stack.push_back({0, witness.upper_rad(), w0, w1, direction(w0), direction(w1)});
  }
  const double witness_ray_size = tolerance_rad / kWitnessRayFraction;
  const double floor_size = tolerance_rad / kFloorFraction;
  double unproven_from = HUGE_VAL;  // the smallest inner radius of a cell left unproven at the floor
  while (!stack.empty()) {
    const Cell cell = stack.back();
    stack.pop_back();
    const double goal = std::min(witness.goal_rad(), unproven_from);
    if (cell.t0 >= goal) continue;
    const double t1 = std::min(cell.t1, goal);
    const double tc = 0.5 * (cell.t0 + t1), wc = 0.5 * (cell.w0 + cell.w1);
    const Eigen::Vector2d uc = (cell.u0 + cell.u1).normalized();
    const Eigen::Vector2d c = tc * uc;
    evaluator.SetRadiusBound(witness.upper_rad());
    const PoseVerdict centre = evaluator.Evaluate(c.x(), c.y(), level);
    if (!centre.ok) {
      // A failure inside the goal lowers the witness: the first one the march finds on its ray, or the
      // centre itself (the march's steps are at least the angular step, so it may step over a small
      // failing set); then the cell is looked at again, against the lower goal.
      ++rays;
      if (!witness.Record(wc, marcher.March(wc, tc, level))) {
        RayOutcome at_centre;
        at_centre.fail_rad = tc;
        at_centre.failure = centre;
        witness.Record(wc, at_centre);
      }
      stack.push_back(cell);
      continue;
    }
    double circumradius_sq = 0;
    for (double t : {cell.t0, t1}) {
      for (const Eigen::Vector2d* u : {&cell.u0, &cell.u1}) {
        circumradius_sq = std::max(circumradius_sq, (t * *u - c).squaredNorm());
      }
    }
    if (centre.safe_radius_rad * centre.safe_radius_rad >= circumradius_sq) continue;  // proven safe
    const double radial = t1 - cell.t0, arc = t1 * (cell.w1 - cell.w0), size = std::max(radial, arc);
    // A safe radius of 0 at a valid pose means a rate bound is infinite there (the disk of the rates
    // reaches gamma's branch cut) or the heave alone uses the margin up: smaller cells cannot help.
    if (size <= floor_size || centre.safe_radius_rad <= 0) {
      unproven_from = std::min(unproven_from, cell.t0);
      continue;
    }
    if (size <= witness_ray_size && 2 * size > witness_ray_size) {
      // Near a boundary that no witness explains yet: look for a failure along the cell's bisector.
      ++rays;
      if (witness.Record(wc, marcher.March(wc, witness.upper_rad(), level))) {
        stack.push_back(cell);
        continue;
      }
    }
    if (radial >= arc) {
      const double tm = 0.5 * (cell.t0 + t1);
      stack.push_back({tm, t1, cell.w0, cell.w1, cell.u0, cell.u1});
      stack.push_back({cell.t0, tm, cell.w0, cell.w1, cell.u0, cell.u1});
    } else {
      stack.push_back({cell.t0, t1, wc, cell.w1, uc, cell.u1});
      stack.push_back({cell.t0, t1, cell.w0, wc, cell.u0, uc});
    }
  }
  radius->radius_rad = std::min(witness.goal_rad(), unproven_from);
  return rays;
}

}  // namespace swz::search
