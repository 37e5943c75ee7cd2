// SPDX-License-Identifier: BSD-3-Clause
// SearchSlice: the three radii of one slice, each level searched inside the previous one.
#include "swz/slice_search.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/proof_arithmetic.h"
#include "search/level_order.h"
#include "search/prover_searches.h"
#include "search/search_methods.h"
#include "swz/error.h"

namespace swz {
namespace {

/// Always-on check: a radius, direction or limiting pose that is not finite is a bug, not bad input.
void CheckFinite(const SliceRadius& r, const char* level, double z_m) {
  if (!(std::isfinite(r.radius_rad) && std::isfinite(r.direction_rad) &&
        std::isfinite(r.limiting_pose.alpha_rad) && std::isfinite(r.limiting_pose.beta_rad) &&
        std::isfinite(r.limiting_pose.z_m) && std::isfinite(r.upper_rad))) {
    throw std::logic_error(std::string("slice search: non-finite ") + level +
                           " result at z = " + std::to_string(z_m) + " m");
  }
}

int SearchRadius(search::RayMarcher& marcher, PoseEvaluator& evaluator, ConstraintLevel level,
                 const SliceSearchOptions& options, double z_m, SliceRadius* radius) {
  int rays = 0;
  switch (options.method) {
    case SearchMethod::kCover:
      return search::SearchRadiusByCover(marcher, evaluator, level, options.tolerance_rad, z_m, radius);
    case SearchMethod::kRays:
      rays = search::SearchRadiusByRays(marcher, level, options.angle_step_rad, z_m, radius);
      break;
    case SearchMethod::kScan:
      rays = search::SearchRadiusByScan(evaluator, level, options.angle_step_rad, z_m, radius);
      break;
  }
  // The baselines' witness is their first failing pose; without one, the cap.
  radius->upper_rad = radius->limit == LimitKind::kNone
                          ? radius->radius_rad
                          : std::hypot(radius->limiting_pose.alpha_rad, radius->limiting_pose.beta_rad);
  return rays;
}

/// The start of the S1 search at a slice (the evaluator's): the cap, or, when the cap lies beyond the
/// parametrisation boundary cos(alpha) + cos(beta) = 0, the failing pose just beyond its nearest point
/// alpha = beta = 90 deg (tilt pi / sqrt(2); every pose of smaller tilt has |alpha| + |beta| < pi, so
/// cos(alpha) + cos(beta) > 0). Every slice whose region reaches the boundary then has the same witness,
/// whatever the rays and the other slices of its block find.
void StartS1(PoseEvaluator& evaluator, const SliceSearchOptions& options, double z_m, SliceRadius* r) {
  r->radius_rad = r->upper_rad = options.max_radius_rad;
  const double a = std::nextafter(0.5 * kPi, 2.0);
  const double t = std::hypot(a, a);
  if (!(t < options.max_radius_rad)) return;
  evaluator.SetRadiusBound(t);
  const PoseVerdict v = evaluator.Evaluate(a, a, ConstraintLevel::kS1);
  if (v.ok) return;  // never expected: the pose is beyond the boundary
  r->upper_rad = t;
  r->direction_rad = 0.25 * kPi;
  r->limiting_pose = PlatformPose{a, a, z_m};
  r->limit = v.limit;
  r->limiting_leg = v.leg;
  r->limiting_element = v.element;
}

/// The search cap of S1 and S2 at a slice (SliceSearchOptions::s1_s2_to_s3): S3's nearest failure found on
/// kS3ReachRays rays plus the tolerance, at most the cap; only the tolerance when the centre fails S3 or
/// is singular (r_S3 = 0). Every tilt below S3's witness is then searched at S1 and S2, so r_S3's search
/// (from r_S2's radius, cap and witness) is the same search as without the cap. After SetSlice(z_m), with
/// the centre reachable.
double S3Reach(search::RayMarcher& marcher, PoseEvaluator& evaluator, const SliceSearchOptions& options,
               bool centre_singular) {
  const double cap = options.max_radius_rad, tol = options.tolerance_rad;
  evaluator.SetRadiusBound(0);
  if (centre_singular || !evaluator.Evaluate(0, 0, ConstraintLevel::kS3).ok) return std::min(cap, tol);
  double nearest = HUGE_VAL;
  for (int j = 0; j < kS3ReachRays; ++j) {
    const double omega = 2 * kPi * j / kS3ReachRays;
    // The first failing step of the march is bracketed to the angle step only: any failing tilt will do.
    nearest =
        std::min(nearest, marcher.March(omega, cap, ConstraintLevel::kS3, options.angle_step_rad).fail_rad);
  }
  return nearest < HUGE_VAL ? std::min(cap, nearest + tol) : cap;
}

/// The options of a slice's S1 start: the S3 reach as the cap when asked (S3Reach).
SliceSearchOptions StartOptions(search::RayMarcher& marcher, PoseEvaluator& evaluator,
                                const SliceSearchOptions& options, bool centre_singular) {
  SliceSearchOptions start = options;
  if (options.s1_s2_to_s3 && options.include_s3 && options.method == SearchMethod::kCover) {
    start.max_radius_rad = S3Reach(marcher, evaluator, options, centre_singular);
  }
  return start;
}

/// A radius of 0 because the centre itself fails.
SliceRadius CentreFailure(const PoseVerdict& centre, const PlatformPose& pose) {
  SliceRadius r;
  r.radius_rad = 0;
  r.upper_rad = 0;
  r.limit = centre.limit;
  r.limiting_leg = centre.leg;
  r.limiting_element = centre.element;
  r.limiting_pose = pose;
  return r;
}

/// The slice centre fails S1: every radius 0 (SearchSlice's rule).
void CentreUnreachable(const PoseEvaluator& evaluator, const PlatformPose& centre_pose, SliceResult* result) {
  for (SliceRadius* r : {&result->s1, &result->s2, &result->s3}) {
    *r = SliceRadius{};
    r->limit = LimitKind::kCentreUnreachable;
    r->limiting_leg = evaluator.centre_failing_leg();
    r->limiting_pose = centre_pose;
  }
}

/// S2 = 0 at the slice centre: r_S2 = r_S3 = 0.
void CentreSingular(const PlatformPose& centre_pose, SliceResult* result) {
  result->s2 = SliceRadius{};
  result->s2.limit = LimitKind::kCentreSingular;
  result->s2.limiting_pose = centre_pose;
  result->s3 = result->s2;
}

/// S3 at the slice centre (the evaluator at the slice): false, with r_S3 = 0, when the centre fails it.
bool CentreHoldsS3(PoseEvaluator& evaluator, SliceResult* result) {
  evaluator.SetRadiusBound(0);
  const PoseVerdict at_centre = evaluator.Evaluate(0, 0, ConstraintLevel::kS3);
  if (!at_centre.ok) result->s3 = CentreFailure(at_centre, {0, 0, result->z_m});
  return at_centre.ok;
}

/// The rays searched for a slice's radius at `level`.
int& RaysOf(SliceResult& r, ConstraintLevel level) {
  return level == ConstraintLevel::kS1 ? r.s1_rays : (level == ConstraintLevel::kS2 ? r.s2_rays : r.s3_rays);
}

/// SearchLevels's check of the slice centre's S2 (level_order.h): singular, r_S2 = r_S3 = 0.
bool CentreSingularAt(SliceResult* result) {
  if (result->s2_at_centre != 0) return false;
  CentreSingular({0, 0, result->z_m}, result);
  return true;
}

}  // namespace

void MarkProofCaps(const SliceSearchOptions& options, SliceResult* result) {
  if (options.method != SearchMethod::kCover) return;
  for (SliceRadius* r : {&result->s1, &result->s2, &result->s3}) {
    if (!IsCappedLimit(r->limit) && r->upper_rad - r->radius_rad > options.tolerance_rad) {
      r->limit = LimitKind::kProofCap;
    }
  }
}

const char* SearchMethodName(SearchMethod method) {
  switch (method) {
    case SearchMethod::kCover: return "cover";
    case SearchMethod::kRays: return "rays";
    case SearchMethod::kScan: return "scan";
  }
  return "unknown";
}

SearchMethod ParseSearchMethod(const std::string& text, const std::string& option) {
  if (text == "cover") return SearchMethod::kCover;
  if (text == "rays") return SearchMethod::kRays;
  if (text == "scan") return SearchMethod::kScan;
  throw InputError(option + ": unknown method '" + text + "' (expected cover, rays or scan)");
}

PoseCheckOptions PoseCheckOptionsFor(const SliceSearchOptions& options) {
  PoseCheckOptions o;
  o.mode = options.mode;
  o.joint_limits = options.joint_limits;
  o.collision = options.collision;
  o.clearance_margin_m = options.clearance_margin_m;
  o.joint_margin_rad = options.joint_margin_rad;
  o.singularity_margin = options.singularity_margin;
  o.angle_step_rad = options.angle_step_rad;
  return o;
}

SliceResult SearchSlice(const RobotModel& model, double z_m, const SliceSearchOptions& options,
                        const PlatformSpeedTable* speeds) {
  PoseEvaluator evaluator(model, PoseCheckOptionsFor(options), speeds);
  return SearchSlice(evaluator, z_m, options);
}

SliceResult SearchSlice(PoseEvaluator& evaluator, double z_m, const SliceSearchOptions& options) {
  // Bad input, not a bug: a NaN heave from a library caller (Python's search_slice) used to end in the
  // internal error below, "z = -nan m".
  if (!std::isfinite(z_m)) throw OptionValueError("heave z", "must be finite, got " + std::to_string(z_m));
  std::vector<SliceResult> one(1);
  SliceResult& result = one[0];
  result.z_m = z_m;
  const PlatformPose centre_pose{0, 0, z_m};
  evaluator.SetSlice(z_m);
  const long long evaluations_before = evaluator.evaluations();
  result.pose_evaluations = 1;
  result.centre_reachable = evaluator.centre_reachable();
  if (!result.centre_reachable) {
    CentreUnreachable(evaluator, centre_pose, &result);
    return result;
  }
  result.s2_at_centre = evaluator.s2_at_centre_m6();
  const bool cross_check = options.include_s3 && options.collision == CollisionBackend::kBoth;
  evaluator.SetCrossCheck(cross_check ? &result.cross_check : nullptr);
  search::RayMarcher marcher(options, &evaluator);

  StartS1(evaluator, StartOptions(marcher, evaluator, options, result.s2_at_centre == 0), z_m, &result.s1);
  search::SearchLevels(
      &one, {true}, options.include_s3,
      [&](ConstraintLevel level, const std::vector<bool>& in) {
        if (!in[0]) return;
        RaysOf(result, level) =
            SearchRadius(marcher, evaluator, level, options, z_m, &search::LevelOf(result, level));
      },
      [&](size_t) { return CentreSingularAt(&result); },
      [&](std::vector<bool>* in) { (*in)[0] = CentreHoldsS3(evaluator, &result); });
  evaluator.SetCrossCheck(nullptr);
  result.pose_evaluations += evaluator.evaluations() - evaluations_before;
  MarkProofCaps(options, &result);
  CheckFinite(result.s1, "r_s1", z_m);
  CheckFinite(result.s2, "r_s2", z_m);
  CheckFinite(result.s3, "r_s3", z_m);
  return result;
}

std::vector<SliceResult> SearchBlock(PoseEvaluator& evaluator, const std::vector<double>& z_m,
                                     const SliceSearchOptions& options) {
  const size_t n = z_m.size();
  std::vector<SliceResult> results(n);
  if (options.method != SearchMethod::kCover || n <= 1) {
    for (size_t k = 0; k < n; ++k) results[k] = SearchSlice(evaluator, z_m[k], options);
    return results;
  }
  // The cross-check (kBoth) runs beside the block's search without changing it; its counts are the
  // block's, shared out over its slices below.
  const bool cross_check = options.include_s3 && options.collision == CollisionBackend::kBoth;
  CrossCheckStats block_check;
  struct CrossCheckScope {
    PoseEvaluator& evaluator;
    ~CrossCheckScope() { evaluator.SetCrossCheck(nullptr); }
  } scope{evaluator};
  evaluator.SetCrossCheck(cross_check ? &block_check : nullptr);
  const long long evaluations_before = evaluator.evaluations();
  search::RayMarcher marcher(options, &evaluator);
  for (size_t k = 0; k < n; ++k) {
    SliceResult& r = results[k];
    r.z_m = z_m[k];
    evaluator.SetSlice(z_m[k]);
    r.centre_reachable = evaluator.centre_reachable();
    if (!r.centre_reachable) {
      CentreUnreachable(evaluator, {0, 0, z_m[k]}, &r);
      continue;
    }
    r.s2_at_centre = evaluator.s2_at_centre_m6();
    StartS1(evaluator, StartOptions(marcher, evaluator, options, r.s2_at_centre == 0), z_m[k], &r.s1);
  }
  // Calls run(k0, k1) for each run [k0, k1) of neighbouring slices that take part (`in[k]`) and, unless
  // at S1, share the S2 sign of their centres (the reference of S2, and of S3's pose by pose test).
  auto for_each_run = [&](ConstraintLevel level, const std::vector<bool>& in, const auto& run) {
    auto sign = [&](size_t k) { return results[k].s2_at_centre > 0; };
    for (size_t k0 = 0; k0 < n;) {
      if (!in[k0]) {
        ++k0;
        continue;
      }
      size_t k1 = k0 + 1;
      while (k1 < n && in[k1] && (level == ConstraintLevel::kS1 || sign(k1) == sign(k0))) ++k1;
      run(k0, k1);
      k0 = k1;
    }
  };
  // One level over its runs.
  auto search_level = [&](ConstraintLevel level, const std::vector<bool>& in) {
    for_each_run(level, in, [&](size_t k0, size_t k1) {
      std::vector<double> zs(z_m.begin() + static_cast<std::ptrdiff_t>(k0),
                             z_m.begin() + static_cast<std::ptrdiff_t>(k1));
      std::vector<SliceRadius*> radii;
      for (size_t k = k0; k < k1; ++k) radii.push_back(&search::LevelOf(results[k], level));
      evaluator.SetSlice(z_m[k0 + (k1 - k0) / 2]);
      const std::vector<int> used =
          search::SearchRadiiByCover(marcher, evaluator, level, options.tolerance_rad, zs, radii);
      for (size_t k = k0; k < k1; ++k) RaysOf(results[k], level) = used[k - k0];
    });
  };
  // S3 at the slices' centres: proven for a whole run at once where the safe radius of one centre pose
  // over the run's heave range is positive (the axis then holds at every heave of it), else slice by
  // slice (a failing centre gives r_S3 = 0).
  auto centre_s3 = [&](std::vector<bool>* in) {
    for_each_run(ConstraintLevel::kS3, *in, [&](size_t k0, size_t k1) {
      if (k1 - k0 > 1) {
        const double z_ref = z_m[k0 + (k1 - k0) / 2];
        evaluator.SetSlice(z_ref);
        evaluator.SetRadiusBound(0);
        const double h = CoveringHalfHeave(z_m[k0], z_ref, z_m[k1 - 1]);
        const PoseVerdict axis = evaluator.Evaluate(0, 0, ConstraintLevel::kS3, h);
        if (axis.ok && axis.safe_radius_rad > 0) return;
      }
      for (size_t k = k0; k < k1; ++k) {
        evaluator.SetSlice(z_m[k]);
        (*in)[k] = CentreHoldsS3(evaluator, &results[k]);
      }
    });
  };
  std::vector<bool> in(n);
  for (size_t k = 0; k < n; ++k) in[k] = results[k].centre_reachable;
  search::SearchLevels(
      &results, in, options.include_s3, search_level, [&](size_t k) { return CentreSingularAt(&results[k]); },
      centre_s3);
  // The block's evaluations and cross-check counts, shared out over its slices (their sums are the
  // block's); each disagreement goes to the slice nearest its pose's heave.
  auto share = [n](long long total, size_t k) {
    const long long count = static_cast<long long>(n);
    return total / count + (static_cast<long long>(k) < total % count ? 1 : 0);
  };
  const long long total = evaluator.evaluations() - evaluations_before;
  for (const CrossCheckDisagreement& d : block_check.disagreements) {
    size_t nearest = 0;
    for (size_t k = 1; k < n; ++k) {
      if (std::abs(z_m[k] - d.pose.z_m) < std::abs(z_m[nearest] - d.pose.z_m)) nearest = k;
    }
    results[nearest].cross_check.disagreements.push_back(d);
  }
  for (size_t k = 0; k < n; ++k) {
    SliceResult& r = results[k];
    r.pose_evaluations = share(total, k);
    if (cross_check) {
      r.cross_check.poses = share(block_check.poses, k);
      r.cross_check.agreements = share(block_check.agreements, k);
      r.cross_check.pair_checks =
          r.cross_check.agreements + static_cast<long long>(r.cross_check.disagreements.size());
    }
    MarkProofCaps(options, &r);
    CheckFinite(r.s1, "r_s1", r.z_m);
    CheckFinite(r.s2, "r_s2", r.z_m);
    CheckFinite(r.s3, "r_s3", r.z_m);
  }
  return results;
}

}  // namespace swz
