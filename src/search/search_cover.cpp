// SearchMethod::kCover: a first radius from a few rays, then a covering of the disk by polar cells.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "search/search_methods.h"
#include "swz/angles.h"

namespace swz::search {
namespace {

/// Rays that give the cover method its first radius (the cells find the rest).
constexpr int kCoverFirstRays = 16;

}  // namespace

int SearchRadiusByCover(RayMarcher& marcher, PoseEvaluator& evaluator, ConstraintLevel level, double step_rad,
                        double z_m, SliceRadius* radius) {
  int rays = 0;
  for (int j = 0; j < kCoverFirstRays; ++j, ++rays) {
    const double omega = 2 * kPi * j / kCoverFirstRays;
    RecordRay(omega, marcher.March(omega, radius->radius_rad, level), z_m, radius);
  }
  // A polar cell [t0, t1] x [w0, w1], with the unit directions of its two sides (no trigonometry in the
  // loop: a side's bisector is the normalised sum of the sides' directions, sectors being under pi wide).
  struct Cell {
    double t0, t1, w0, w1;   // radii and directions, rad
    Eigen::Vector2d u0, u1;  // (cos w, sin w) of w0 and w1
  };
  auto direction = [](double w) { return Eigen::Vector2d(std::cos(w), std::sin(w)); };
  std::vector<Cell> stack;
  for (int j = kCoarseRays - 1; j >= 0; --j) {
    const double w0 = 2 * kPi * j / kCoarseRays, w1 = 2 * kPi * (j + 1) / kCoarseRays;
    stack.push_back({0, radius->radius_rad, w0, w1, direction(w0), direction(w1)});
  }
  while (!stack.empty()) {
    const Cell cell = stack.back();
    stack.pop_back();
    const double r_max = radius->radius_rad;
    if (cell.t0 >= r_max) continue;
    const double t1 = std::min(cell.t1, r_max);
    const double tc = 0.5 * (cell.t0 + t1), wc = 0.5 * (cell.w0 + cell.w1);
    const Eigen::Vector2d uc = (cell.u0 + cell.u1).normalized();
    const Eigen::Vector2d c = tc * uc;
    evaluator.SetRadiusBound(r_max);
    const PoseVerdict centre = evaluator.Evaluate(c.x(), c.y(), level);
    if (!centre.ok) {
      // A failure inside the disk: the first one on its ray sets the new radius; look at the cell again.
      const double before = radius->radius_rad;
      RecordRay(wc, marcher.March(wc, tc, level), z_m, radius);
      ++rays;
      if (radius->radius_rad < before) stack.push_back(cell);
      continue;
    }
    double circumradius_sq = 0;
    for (double t : {cell.t0, t1}) {
      for (const Eigen::Vector2d* u : {&cell.u0, &cell.u1}) {
        circumradius_sq = std::max(circumradius_sq, (t * *u - c).squaredNorm());
      }
    }
    if (centre.safe_radius_rad * centre.safe_radius_rad >= circumradius_sq) continue;  // proven safe
    const double radial = t1 - cell.t0, arc = t1 * (cell.w1 - cell.w0);
    if (radial <= step_rad && arc <= step_rad) continue;  // resolution reached: the centre was verified
    if (radial >= arc) {
      const double tm = 0.5 * (cell.t0 + t1);
      stack.push_back({tm, t1, cell.w0, cell.w1, cell.u0, cell.u1});
      stack.push_back({cell.t0, tm, cell.w0, cell.w1, cell.u0, cell.u1});
    } else {
      stack.push_back({cell.t0, t1, wc, cell.w1, uc, cell.u1});
      stack.push_back({cell.t0, t1, cell.w0, wc, cell.u0, uc});
    }
  }
  return rays;
}

}  // namespace swz::search
