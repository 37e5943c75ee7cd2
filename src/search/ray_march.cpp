// SPDX-License-Identifier: BSD-3-Clause
#include <algorithm>
#include <cmath>
#include <utility>

#include "search/search_methods.h"

namespace swz::search {
namespace {

/// Bisects the bracket [t_ok, t_fail] (the first holds, the second fails with verdict `failure`) to
/// `tolerance`: the outcome with the failing end's verdict.
template <class Evaluate>
RayOutcome Bisect(const Evaluate& evaluate, double t_ok, double t_fail, PoseVerdict failure,
                  double tolerance) {
  while (t_fail - t_ok > tolerance) {
    const double mid = 0.5 * (t_ok + t_fail);
    PoseVerdict at_mid = evaluate(mid);
    if (at_mid.ok) {
      t_ok = mid;
    } else {
      t_fail = mid;
      failure = std::move(at_mid);
    }
  }
  RayOutcome out;
  out.safe_rad = t_ok;
  out.fail_rad = t_fail;
  out.failure = std::move(failure);
  return out;
}

}  // namespace

RayOutcome RayMarcher::March(double omega, double limit_rad, ConstraintLevel level,
                             double bisection_tolerance_rad, double rates_bound_rad, double start_rad) {
  const double tolerance = std::max(options_.bisection_tolerance_rad, bisection_tolerance_rad);
  RayOutcome out;
  if (!(limit_rad > 0)) return out;
  evaluator_->SetRadiusBound(std::max(limit_rad, rates_bound_rad));
  const double cos_omega = std::cos(omega), sin_omega = std::sin(omega);
  auto evaluate = [&](double t) { return evaluator_->Evaluate(t * cos_omega, t * sin_omega, level); };
  double t = std::clamp(start_rad, 0.0, limit_rad);
  PoseVerdict here = evaluate(t);
  if (!here.ok) return Bisect(evaluate, 0.0, t, here, tolerance);  // a caller's start beyond a failure
  while (t < limit_rad) {
    const double t_next = std::min(t + std::max(here.safe_radius_rad, options_.angle_step_rad), limit_rad);
    const PoseVerdict next = evaluate(t_next);
    if (!next.ok) return Bisect(evaluate, t, t_next, next, tolerance);
    t = t_next;
    here = next;
  }
  return out;
}

RayOutcome RayMarcher::Bracket(double omega, double guess_rad, double limit_rad, double step_rad,
                               ConstraintLevel level, double bisection_tolerance_rad,
                               double rates_bound_rad) {
  RayOutcome out;
  if (!(limit_rad > 0) || !(step_rad > 0)) return out;
  evaluator_->SetRadiusBound(std::max(limit_rad, rates_bound_rad));
  const double cos_omega = std::cos(omega), sin_omega = std::sin(omega);
  auto evaluate = [&](double t) { return evaluator_->Evaluate(t * cos_omega, t * sin_omega, level); };
  double t_ok = 0, t_fail = HUGE_VAL;
  const double t = std::min(std::max(guess_rad, 0.0), limit_rad);
  double step = step_rad;
  PoseVerdict failure = evaluate(t);
  if (!failure.ok) {
    // Down to a pose that holds (the centre does).
    t_fail = t;
    while (true) {
      const double t_try = std::max(0.0, t_fail - step);
      if (t_try == 0) break;
      PoseVerdict below = evaluate(t_try);
      if (below.ok) {
        t_ok = t_try;
        break;
      }
      t_fail = t_try;
      failure = std::move(below);
      step *= 4;
    }
  } else {
    // Up to a pose that fails.
    t_ok = t;
    while (t_ok < limit_rad) {
      const double t_try = std::min(limit_rad, t_ok + step);
      PoseVerdict above = evaluate(t_try);
      if (!above.ok) {
        t_fail = t_try;
        failure = std::move(above);
        break;
      }
      t_ok = t_try;
      step *= 4;
    }
    if (!(t_fail < HUGE_VAL)) return out;
  }
  return Bisect(evaluate, t_ok, t_fail, std::move(failure),
                std::max(options_.bisection_tolerance_rad, bisection_tolerance_rad));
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
