// SPDX-License-Identifier: BSD-3-Clause
// The safe working zone of one heave slice (Patel et al. 2017, Sec. 4): the radii of the largest disks
// centred at alpha = beta = 0 inside which (S1) the inverse kinematics of the chosen working mode exists
// everywhere, (S2) in addition S2 keeps the sign it has at the centre, and (S3) in addition no listed
// pair of links interferes and every joint is within its limits.
//
// Method (SearchMethod below): the pose verdict and its safe radii (pose_margins.h) are evaluated at poses
// of the disk; every level is searched inside the previous one (r_S3 <= r_S2 <= r_S1). The first failing
// bracket on a ray is refined by bisection to `bisection_tolerance_rad`; a reported radius is the last
// verified-safe t of the limiting ray.
#pragma once

#include <string>
#include <vector>

#include "swz/interference.h"
#include "swz/kinematics.h"
#include "swz/motion_bounds.h"
#include "swz/pose_margins.h"

namespace swz {

/// How a slice's disks are found.
///  - kCover (default, certified): 4 rays find first failing poses (witnesses), then the disk is covered
///    by polar cells, each proven safe when the safe disk of its centre pose contains it or when the
///    enclosures of the whole cell prove it (search/cell_proof.h), else split; a failing cell centre sends
///    a ray from the slice centre that finds a failure on it and lowers the witness. No cell is accepted
///    by its centre alone: the reported radius is proven (every pose of tilt at most it is shown safe by
///    the bounds), and the witness's tilt r_upper is at most `tolerance_rad` beyond it (cells are proven
///    up to r_upper - kGoalToleranceFraction tolerance).
///  - kRays: rays with arc spacing <= the angular step at the radius found, each sphere-traced (a
///    baseline: a radius verified on rays, not proven between them).
///  - kScan: the paper's method, as a baseline: grow the disk in rings one angular step apart, testing
///    every point of each ring at that spacing, until a point fails (no bisection: the radius is the
///    last ring that passed).
enum class SearchMethod { kCover, kRays, kScan };
const char* SearchMethodName(SearchMethod method);
/// "cover", "rays" or "scan". @throws InputError naming `option`.
SearchMethod ParseSearchMethod(const std::string& text, const std::string& option = "search method");

/// The angular resolution when none is asked (the paper's grid), and the largest accepted.
inline constexpr double kDefaultAngleStepRad = kDefaultPoseCheckAngleStepRad;
inline constexpr double kMaxAngleStepRad = 10 * kPi / 180;
/// The finest angular resolution accepted: 0.001 deg. The cover method's radii are proven to the
/// tolerance whatever the step, which only caps its safe steps at 64 steps (one slice: 0.1 s at the
/// default, 17 s at 0.001 deg); the baselines are accurate to one step and scan tests pi (r / step)^2
/// poses a slice (3 h at 0.001 deg). Finer steps buy nothing but time.
inline constexpr double kMinAngleStepRad = 0.001 * kPi / 180;
/// The certified bracket r_upper - r asked when none is (rad): 0.01 deg; and the largest accepted.
inline constexpr double kDefaultToleranceRad = 0.01 * kPi / 180;
inline constexpr double kMaxToleranceRad = 1.0 * kPi / 180;
/// kCover proves a radius up to r_upper - kGoalToleranceFraction tolerance once a failure is known (the
/// bracket, with room for rounding below the tolerance); the proofs of convex solids lower a solid to as
/// many tolerances below a failing pose.
inline constexpr double kGoalToleranceFraction = 0.95;
/// The finest bracket accepted (rad): 1e-9 rad (5.7e-8 deg). The cells go down to 1/2048 of the
/// tolerance, 4.9e-13 rad here, about 1100 ulps of pi; a tenth of it, the margins near the boundary are
/// at rounding (1e-9 m is contact, docs/collision.md) and one slice takes 100 times longer.
inline constexpr double kMinToleranceRad = 1e-9;
/// SliceSearchOptions::cover_sectors: swz run's default and the range accepted.
inline constexpr int kDefaultCoverSectors = 32;
inline constexpr int kMinCoverSectors = 4;
inline constexpr int kMaxCoverSectors = 256;

struct SliceSearchOptions {
  SearchMethod method = SearchMethod::kCover;
  WorkingMode mode{Branch::kOut, Branch::kOut, Branch::kOut};
  double angle_step_rad = kDefaultAngleStepRad;  ///< Resolution; in (0, kMaxAngleStepRad].
  double max_radius_rad = kPi;                   ///< Search cap; in (0, pi].
  double bisection_tolerance_rad = 1e-9;
  /// kCover: the largest bracket r_upper - r between the proven radius and its witness's tilt; in
  /// (0, kMaxToleranceRad]. Not used by the baselines.
  double tolerance_rad = kDefaultToleranceRad;
  bool include_s3 = true;  ///< Compute r_S3 (interference and joint limits).
  /// With include_s3: also bound r_S3 by the joint limits and ball cones (false: interference only, to
  /// see what the collision geometry alone allows, e.g. boxes against meshes).
  bool joint_limits = true;
  CollisionBackend collision = CollisionBackend::kFcl;
  /// With include_s3: the engineering margins of PoseCheckOptions (0: none; ValidateSliceOptions' ranges).
  double clearance_margin_m = 0;
  double joint_margin_rad = 0;
  /// At every level: the singularity margin X of PoseCheckOptions (0: none; in [0, 1)).
  double singularity_margin = 0;
  /// kCover with include_s3 (design studies, whose figures are r_S3's): r_S1 and r_S2 are searched only
  /// as far as r_S3 needs, to the nearest S3 failure found on kS3ReachRays rays of the slice plus the
  /// tolerance (0 plus the tolerance when the centre fails S3), at most max_radius_rad. A radius that
  /// reaches it is reported at it, limit search_cap (a proven lower bound, as at max_radius_rad); r_S3 is
  /// searched and proven as without it.
  bool s1_s2_to_s3 = false;
  /// kCover: the sectors of the disk's first cells (each refined from there); in [kMinCoverSectors,
  /// kMaxCoverSectors]. Fewer sectors start coarser: at the design studies' coarse bracket (0.1 deg) the
  /// cells the search ends with are larger, so fewer first proofs pay (DesignStudyRunOptions: 8).
  int cover_sectors = kDefaultCoverSectors;
};

/// Rays of the S3 reach (SliceSearchOptions::s1_s2_to_s3): evenly spaced from direction 0 (0 and 180 deg;
/// on sweep_lhs200's designs 2 rays cost less than 3, 4, 6 or 12: a larger reach costs S1 and S2 less
/// than the rays it saves).
inline constexpr int kS3ReachRays = 2;

/// One radius of one slice, and where it is attained.
struct SliceRadius {
  /// kCover: proven radius (every pose of tilt <= it satisfies the level); the baselines: the largest
  /// radius verified on their rays or rings.
  double radius_rad = 0;
  /// The tilt of the witness `limiting_pose` (a pose that fails the level), >= radius_rad; with kCover
  /// at most radius_rad + tolerance unless capped (IsCappedLimit: then `limit` says which cap). When
  /// nothing failed (limit kNone, the search cap): the cap. With a cap above the parametrisation
  /// boundary's nearest point (tilt pi / sqrt(2) at alpha = beta = 90 deg), S1 starts from the failing
  /// pose just beyond that point, so no bracket ends above it.
  double upper_rad = 0;
  double direction_rad = 0;    ///< Direction w of the limiting ray.
  PlatformPose limiting_pose;  ///< The witness: a failing pose just beyond radius_rad.
  LimitKind limit = LimitKind::kNone;
  int limiting_leg = -1;         ///< 0-based leg for kLegStretched / kLegFolded / kJointLimit, else -1.
  std::string limiting_element;  ///< kInterference: "link_a/link_b"; kJointLimit: the joint.
};

struct SliceResult {
  double z_m = 0;
  bool centre_reachable = false;
  double s2_at_centre = 0;  ///< S2 at alpha = beta = 0 (m^6); 0 when the centre is unreachable.
  SliceRadius s1, s2, s3;
  int s1_rays = 0;  ///< Rays searched for r_S1 (2 pi r_S1 / s1_rays <= angle step).
  int s2_rays = 0;  ///< Rays searched for r_S2.
  int s3_rays = 0;  ///< Rays searched for r_S3 (0 when not computed).
  long long pose_evaluations = 0;
  CrossCheckStats cross_check;  ///< Filled with CollisionBackend::kBoth.
};

/// Computes the radii of slice `z_m`. Thread-safe (no shared state). `speeds` (optional, built once per
/// robot) tightens the speed bounds and so lengthens the safe steps; the answer is the same within the
/// resolution.
SliceResult SearchSlice(const RobotModel& model, double z_m, const SliceSearchOptions& options,
                        const PlatformSpeedTable* speeds = nullptr);

/// The verdict's options that a search with `options` uses.
PoseCheckOptions PoseCheckOptionsFor(const SliceSearchOptions& options);

/// kCover: names the cap of every radius whose bracket exceeds the tolerance and is not capped already
/// (the cover's proofs stopped below the witness): limit kProofCap, the witness kept. SearchSlice and
/// SearchBlock apply it to every result, so a row either meets the tolerance or IsCappedLimit says so.
void MarkProofCaps(const SliceSearchOptions& options, SliceResult* result);

}  // namespace swz
