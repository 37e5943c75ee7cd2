// The safe working zone of one heave slice (Patel et al. 2017, Sec. 4): the radii of the largest disks
// centred at alpha = beta = 0 inside which (S1) the inverse kinematics of the chosen working mode exists
// everywhere, (S2) in addition S2 keeps the sign it has at the centre, and (S3) in addition no listed
// pair of links interferes and every joint is within its limits.
//
// Method: rays alpha = t cos(w), beta = t sin(w) from the centre. The ray count N is a multiple of 64 with
// 2 pi r_S1 / N <= the angular step, so neighbouring rays are at most one step apart (as an arc) at the
// radius found (separately for r_S1, r_S2, r_S3). Along a ray each margin is sphere-traced: a step is taken
// that the margin provably survives (bounds in motion_bounds.h and slice_search.cpp; for S3 the clearance
// of every pair and the joint-limit margins), and never less than the angular step,
// so the ray is checked at least as finely as the paper's scan. The first failing bracket is refined by
// bisection to `bisection_tolerance_rad`. Rays are pruned at the smallest radius found so far. The
// reported radius is the last verified-safe t of the limiting ray.
#pragma once

#include <string>
#include <vector>

#include "swz/interference.h"
#include "swz/kinematics.h"
#include "swz/motion_bounds.h"

namespace swz {

/// How a slice's disks are found.
///  - kCover (default): 64 rays give a first radius, then the disk is covered by polar cells: a cell is
///    proven safe when the safe disk of its centre pose contains it, else split, down to cells of one
///    angular step (then its verified centre stands for it, as a grid point of the paper's scan does).
///    A failing cell centre sends a ray from the centre of the slice to find the first failure exactly.
///  - kRays: rays with arc spacing <= the angular step at the radius found, each sphere-traced.
///  - kScan: the paper's method, as a baseline: grow the disk in rings one angular step apart, testing
///    every point of each ring at that spacing, until a point fails (no bisection: the radius is the
///    last ring that passed).
enum class SearchMethod { kCover, kRays, kScan };
const char* SearchMethodName(SearchMethod method);
/// "cover", "rays" or "scan". @throws InputError naming `option`.
SearchMethod ParseSearchMethod(const std::string& text, const std::string& option = "--method");

struct SliceSearchOptions {
  SearchMethod method = SearchMethod::kCover;
  WorkingMode mode{Branch::kOut, Branch::kOut, Branch::kOut};
  double angle_step_rad = 0.125 * 3.14159265358979323846 / 180;  ///< Resolution; > 0.
  double max_radius_rad = 3.14159265358979323846;  ///< Search cap; (0, 180 deg].
  double bisection_tolerance_rad = 1e-9;
  bool include_s3 = true;  ///< Compute r_S3 (interference and joint limits).
  /// With include_s3: also bound r_S3 by the joint limits and ball cones (false: interference only, to
  /// see what the collision geometry alone allows, e.g. boxes against meshes).
  bool joint_limits = true;
  CollisionBackend collision = CollisionBackend::kFcl;
};

/// What bounds a radius.
enum class LimitKind {
  kNone,               ///< The search cap was reached.
  kCentreUnreachable,  ///< The slice's centre pose is outside the workspace: radius 0.
  kLegStretched,       ///< A leg reaches |p_i - b_i| = l + r (S1 = 0).
  kLegFolded,          ///< A leg reaches |p_i - b_i| = |l - r| (S1 = 0).
  kParasitic,          ///< cos(alpha) + cos(beta) reaches 0 (parametrisation limit).
  kGainSign,           ///< S2 changes sign (gain-type singularity).
  kCentreSingular,     ///< S2 = 0 at the centre: radius 0.
  kInterference,       ///< Two listed shapes interfere (touching counts).
  kJointLimit,         ///< A revolute joint leaves its URDF range or a ball joint its cone.
};
const char* LimitKindName(LimitKind kind);

/// One radius of one slice, and where it is attained.
struct SliceRadius {
  double radius_rad = 0;     ///< Largest verified radius.
  double direction_rad = 0;  ///< Direction w of the limiting ray.
  PlatformPose limiting_pose;  ///< First failing pose found on that ray (just beyond radius_rad).
  LimitKind limit = LimitKind::kNone;
  int limiting_leg = -1;       ///< 0-based leg for kLegStretched / kLegFolded / kJointLimit, else -1.
  std::string limiting_element;  ///< kInterference: "link_a/link_b"; kJointLimit: the joint.
};

/// One pose at which FCL and the triangle test disagreed on a pair (CollisionBackend::kBoth).
struct CrossCheckDisagreement {
  PlatformPose pose;
  std::string pair;
  double fcl_signed_distance_m = 0;  ///< Separation, or minus the penetration depth.
  bool fcl_interferes = false, triangle_interferes = false;
  bool contained = false;  ///< The triangle test found one box wholly inside the other.
};

/// Counts of the cross-check on one slice.
struct CrossCheckStats {
  long long poses = 0;        ///< S3 poses evaluated.
  long long pair_checks = 0;  ///< Pair verdicts computed both ways.
  long long agreements = 0;
  std::vector<CrossCheckDisagreement> disagreements;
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

}  // namespace swz
