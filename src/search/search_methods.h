// The slice search's pieces (private to src/search/): marching one ray, and the three ways of finding a
// radius (cover, rays, scan), each in a file of its own. SearchSlice (slice_search.cpp) drives them.
#pragma once

#include <cmath>

#include "swz/pose_margins.h"
#include "swz/slice_search.h"

namespace swz::search {

/// Result of one ray: the first failure (infinite when none before the limit).
struct RayOutcome {
  double safe_rad = HUGE_VAL, fail_rad = HUGE_VAL;
  PoseVerdict failure;
};

/// Marches rays alpha = t cos(w), beta = t sin(w) from the slice centre (ray_march.cpp).
class RayMarcher {
 public:
  RayMarcher(const SliceSearchOptions& options, PoseEvaluator* evaluator)
      : options_(options), evaluator_(evaluator) {}

  /// Marches along ray `omega` up to `limit_rad` at `level`. Steps are the verdict's safe radii, but never
  /// less than the angular step (the stated resolution); the first failing bracket is bisected to
  /// options.bisection_tolerance_rad, or to `bisection_tolerance_rad` when that is larger.
  RayOutcome March(double omega, double limit_rad, ConstraintLevel level, double bisection_tolerance_rad = 0);

 private:
  const SliceSearchOptions& options_;
  PoseEvaluator* evaluator_;
};

/// Sets r's limiting pose (the failure of ray `omega` at o.fail_rad), direction, limit, leg and element.
void RecordLimitingPose(double omega, const RayOutcome& o, double z_m, SliceRadius* r);

/// Keeps the outcome of ray `omega` in `r` when it is the smallest radius so far.
void RecordRay(double omega, const RayOutcome& o, double z_m, SliceRadius* r);

/// The methods (SearchMethod). Each lowers `radius` (whose radius_rad is the cap on entry) to the level's
/// radius and returns the number of rays (rings, for the scan) it used.
/// kCover reads the cap or the previous level's witness from radius->upper_rad (and its witness fields,
/// which a failure of the previous level also is at this one) and sets radius_rad to the proven radius.
int SearchRadiusByCover(RayMarcher& marcher, PoseEvaluator& evaluator, ConstraintLevel level,
                        double tolerance_rad, double z_m, SliceRadius* radius);
int SearchRadiusByRays(RayMarcher& marcher, ConstraintLevel level, double step_rad, double z_m,
                       SliceRadius* radius);
int SearchRadiusByScan(PoseEvaluator& evaluator, ConstraintLevel level, double step_rad, double z_m,
                       SliceRadius* radius);

/// Rays of the first pass (rays method; the cover method's cells are that many sectors).
inline constexpr int kCoarseRays = 64;

}  // namespace swz::search
