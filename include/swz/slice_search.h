// The safe working zone of one heave slice (Patel et al. 2017, Sec. 4): the radii of the largest disks
// centred at alpha = beta = 0 inside which (S1) the inverse kinematics of the chosen working mode exists
// everywhere, and (S2) in addition S2 keeps the sign it has at the centre.
//
// Method: rays alpha = t cos(w), beta = t sin(w) from the centre. The ray count N is a multiple of 64 with
// 2 pi r_S1 / N <= the angular step, so neighbouring rays are at most one step apart (as an arc) at the
// radius found (separately for r_S1 and r_S2). Along a ray each margin is sphere-traced: a step is taken
// that the margin provably survives (bounds in slice_search.cpp), and never less than the angular step,
// so the ray is checked at least as finely as the paper's scan. The first failing bracket is refined by
// bisection to `bisection_tolerance_rad`. Rays are pruned at the smallest radius found so far. The
// reported radius is the last verified-safe t of the limiting ray.
#pragma once

#include <string>

#include "swz/kinematics.h"

namespace swz {

struct SliceSearchOptions {
  WorkingMode mode{Branch::kOut, Branch::kOut, Branch::kOut};
  double angle_step_rad = 0.125 * 3.14159265358979323846 / 180;  ///< Resolution; > 0.
  double max_radius_rad = 3.14159265358979323846;  ///< Search cap; (0, 180 deg].
  double bisection_tolerance_rad = 1e-9;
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
};
const char* LimitKindName(LimitKind kind);

/// One radius of one slice, and where it is attained.
struct SliceRadius {
  double radius_rad = 0;     ///< Largest verified radius.
  double direction_rad = 0;  ///< Direction w of the limiting ray.
  PlatformPose limiting_pose;  ///< First failing pose found on that ray (just beyond radius_rad).
  LimitKind limit = LimitKind::kNone;
  int limiting_leg = -1;       ///< 0-based leg for kLegStretched / kLegFolded, else -1.
};

struct SliceResult {
  double z_m = 0;
  bool centre_reachable = false;
  double s2_at_centre = 0;  ///< S2 at alpha = beta = 0 (m^6); 0 when the centre is unreachable.
  SliceRadius s1, s2;
  int s1_rays = 0;  ///< Rays searched for r_S1 (2 pi r_S1 / s1_rays <= angle step).
  int s2_rays = 0;  ///< Rays searched for r_S2.
  long long pose_evaluations = 0;
};

/// Computes the S1 and S2 radii of slice `z_m`. Thread-safe (no shared state).
SliceResult SearchSlice(const RobotModel& model, double z_m, const SliceSearchOptions& options);

/// Upper bound on |d gamma / dt| for unit-speed motion in (alpha, beta) inside the disk of radius
/// `radius_rad` (robot-independent; tabulated once, with a 10% margin over a dense sampling).
double ParasiticYawRateBound(double radius_rad);

}  // namespace swz
