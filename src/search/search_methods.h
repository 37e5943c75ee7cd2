// SPDX-License-Identifier: BSD-3-Clause
// The slice search's pieces (private to src/search/): marching one ray, and the three ways of finding a
// radius (cover, rays, scan), each in a file of its own. SearchSlice (slice_search.cpp) drives them.
#pragma once

#include <cmath>
#include <vector>

#include "margins/pose_evaluator.h"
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
  /// options.bisection_tolerance_rad, or to `bisection_tolerance_rad` when that is larger. The rates are
  /// bounded over the disk of radius max(limit_rad, rates_bound_rad) (SetRadiusBound).
  /// `start_rad` (default 0): the march begins there, the ray before it being known to hold.
  RayOutcome March(double omega, double limit_rad, ConstraintLevel level, double bisection_tolerance_rad = 0,
                   double rates_bound_rad = 0, double start_rad = 0);

  /// A failing pose on ray `omega` near tilt `guess_rad` (a neighbouring slice's witness): steps from the
  /// guess down (when it fails) or up (when it holds) by `step_rad`, growing fourfold, to a bracket
  /// [ok, failing], bisected to `bisection_tolerance_rad`. Not the first failure on the ray (a witness
  /// needs only to fail); no failure (fail_rad infinite) when none is found below `limit_rad`.
  /// Precondition: the slice centre satisfies `level`.
  RayOutcome Bracket(double omega, double guess_rad, double limit_rad, double step_rad, ConstraintLevel level,
                     double bisection_tolerance_rad, double rates_bound_rad);
  const SliceSearchOptions& options() const { return options_; }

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
/// The cover method over a block of slices at heaves z_m (increasing; every slice's centre reachable
/// and of the same nonzero S2 sign, the evaluator's slice one of them), radii[k] read and set as by
/// SearchRadiusByCover: cells over several slices (a heave range; their tilts scaled with heave,
/// scaled_cells.h) prove what all of them need, so one proof serves many slices, along a boundary that
/// moves with heave too; where that fails the cells are split into ranges of slices, down to one, and
/// each slice's radius, witness and bracket are its own. Returns each slice's rays.
std::vector<int> SearchRadiiByCover(RayMarcher& marcher, PoseEvaluator& evaluator, ConstraintLevel level,
                                    double tolerance_rad, const std::vector<double>& z_m,
                                    const std::vector<SliceRadius*>& radii);
/// For tests: how the cover settled one cell at one slice, in that slice's tilts (rad) and directions
/// (rad, in [0, 2 pi]): proven at the level, not needed (beyond the slice's goal), or left unproven at
/// the floor (the radius then stays below its t0).
enum class CoverVerdict { kProven, kBeyondGoal, kUnproven };
struct CoverCell {
  ConstraintLevel level;
  double z_m, t0, t1, w0, w1;
  CoverVerdict verdict;
};
/// While set (non-null), the cover methods on this thread append every cell they settle to `cells`.
void SetCoverObserver(std::vector<CoverCell>* cells);

int SearchRadiusByRays(RayMarcher& marcher, ConstraintLevel level, double step_rad, double z_m,
                       SliceRadius* radius);
int SearchRadiusByScan(PoseEvaluator& evaluator, ConstraintLevel level, double step_rad, double z_m,
                       SliceRadius* radius);

/// Rays of the first pass (rays method; the cover's first sectors are search/proof_constants.h's).
inline constexpr int kCoarseRays = 64;

}  // namespace swz::search
