#include <algorithm>
#include <cmath>

#include "search/search_methods.h"

namespace swz::search {

RayOutcome RayMarcher::March(double omega, double limit_rad, ConstraintLevel level,
                             double bisection_tolerance_rad) {
  const double tolerance = std::max(options_.bisection_tolerance_rad, bisection_tolerance_rad);
  RayOutcome out;
  if (!(limit_rad > 0)) return out;
  evaluator_->SetRadiusBound(limit_rad);
  const double cos_omega = std::cos(omega), sin_omega = std::sin(omega);
  auto evaluate = [&](double t) { return evaluator_->Evaluate(t * cos_omega, t * sin_omega, level); };
  double t = 0;
  PoseVerdict here = evaluate(0);
  while (t < limit_rad) {
    const double t_next = std::min(t + std::max(here.safe_radius_rad, options_.angle_step_rad), limit_rad);
    const PoseVerdict next = evaluate(t_next);
    if (!next.ok) {
      double t_ok = t, t_fail = t_next;
      while (t_fail - t_ok > tolerance) {
        const double mid = 0.5 * (t_ok + t_fail);
        (evaluate(mid).ok ? t_ok : t_fail) = mid;
      }
      out.safe_rad = t_ok;
      out.fail_rad = t_fail;
      out.failure = evaluate(t_fail);
      return out;
    }
    t = t_next;
    here = next;
  }
  return out;
}

void RecordLimitingPose(double omega, const RayOutcome& o, double z_m, SliceRadius* r) {
  r->direction_rad = omega;
  r->limiting_pose = PlatformPose{o.fail_rad * std::cos(omega), o.fail_rad * std::sin(omega), z_m};
  r->limit = o.failure.limit;
  r->limiting_leg = o.failure.leg;
  r->limiting_element = o.failure.element;
}

void RecordRay(double omega, const RayOutcome& o, double z_m, SliceRadius* r) {
  if (o.safe_rad < r->radius_rad) {
    r->radius_rad = o.safe_rad;
    RecordLimitingPose(omega, o, z_m, r);
  }
}

}  // namespace swz::search
