// SPDX-License-Identifier: BSD-3-Clause
// The pose verdict: is a pose (alpha, beta, z) safe, by how much, and on how large a disk about it in
// (alpha, beta) is it provably safe? This module is the only place that decides; the slice search, `swz
// path`, `swz pose` and the design sweeps all call it (docs/architecture.md). Library users call
// EvaluatePose (below); the searches' stateful prover behind it (slice, heave, radius bound, caches of
// pairs proven free) is internal: src/margins/pose_evaluator.h.
//
// Levels (each includes the ones before it; Patel et al. 2017, Sec. 3):
//  - S1: the working mode's inverse kinematics exists (every leg distance in [|l - r|, l + r]).
//  - S2: in addition S2 = det(d eta / d phi) has the sign it has at the slice centre (0, 0, z).
//  - S3: in addition every joint is within its limits (when asked) and no listed pair interferes.
//
// Margins and their units: a leg's distance margin (m) to the stretched or folded leg; S2's smallest
// singular value sigma_min(d eta / d phi) (m^2, from the 3 x 3 Jacobian); a joint's margin to its nearer
// limit (rad); a pair's clearance lower bound (m). A margin m at rate bound v (margin units per rad of
// travel in (alpha, beta), motion_bounds.h) cannot vanish within m / v: the safe radius is the smallest of
// these over the constraints of the level, and at most the step reach (below), over which the rates hold.
//   - leg distance m_d: m_d / V, V the ball-centre speed bound;
//   - S2: sigma_min / L, L = 2 sqrt(6) |d| (|Omega| r + V / s_knee) bounds |d J / dt|_F (|d| the distance
//     between ball centres, fixed on the rigid platform; sigma_min is 1-Lipschitz in the spectral norm);
//     sigma_min is bounded below, with the rounding accounted for, by |det| / |adj J|_F and
//     2 |det| / |J|_F^2 (src/margins/sigma_min_bound.h);
//   - joint: margin / (theta rate, theta + phi rate, or phi rate + angular speed for a ball);
//   - pair: clearance / (speed_a + speed_b), the bodies' point-speed bounds.
// Heave: at fixed (alpha, beta) the platform translates along Z at unit speed (gamma and the parasitic
// translation do not depend on z), so per metre of heave every ball centre moves 1 m, the platform does
// not turn, and each rate above holds with V = 1 and |Omega| = 0 (HeaveMotionRates). A verdict asked
// for a heave half-extent h proves the cylinder {tilt distance <= safe radius} x [z - h, z + h]: each
// margin m must exceed v rho + w h (v its tilt rate, w its heave rate), so the radius is min (m - w h) / v.
#pragma once

#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "swz/angles.h"
#include "swz/interference.h"
#include "swz/joint_limits.h"
#include "swz/kinematics.h"
#include "swz/motion_bounds.h"

namespace swz {

/// Which constraints a verdict covers: each level includes the ones before it.
enum class ConstraintLevel { kS1, kS2, kS3 };

/// What makes a pose fail (or bounds a radius).
enum class LimitKind {
  kNone,               ///< Nothing failed (as a radius's limit: the search cap was reached).
  kCentreUnreachable,  ///< The slice's centre pose is outside the workspace.
  kLegStretched,       ///< A leg reaches |p_i - b_i| = l + r (S1 = 0).
  kLegFolded,          ///< A leg reaches |p_i - b_i| = |l - r| (S1 = 0).
  kParasitic,          ///< cos(alpha) + cos(beta) reaches 0 (parametrisation limit).
  kGainSign,           ///< S2 has not the sign it has at the slice centre (gain-type singularity).
  kCentreSingular,     ///< S2 = 0 at the slice centre.
  kInterference,       ///< Two listed shapes interfere (touching counts).
  kJointLimit,         ///< A revolute joint leaves its URDF range or a ball joint its cone.
  /// A listed pair is apart (no interference) but its clearance lower bound is not above
  /// PoseCheckOptions::clearance_margin_m (only with a clearance margin).
  kClearanceMargin,
  /// A joint is within its range or cone but less than PoseCheckOptions::joint_margin_rad inside it (only
  /// with a joint margin).
  kJointMargin,
  /// A closeness-to-singularity measure is below PoseCheckOptions::singularity_margin (only with a
  /// singularity margin): at S1 a leg's knee sine (leg set), at S2 sigma_min(d eta / d phi) relative to the
  /// home pose's (leg -1).
  kSingularityMargin,
  /// As a radius's limit only (never a pose's): the cover's proofs stopped more than the tolerance below
  /// the witness (cells left unproven: the rate bounds are unbounded where their disk reaches the branch
  /// cut of the parasitic yaw, cos(alpha) + cos(beta) = 0, or cells at the floor size); the witness is
  /// the nearest failing pose found (slice_search.h, MarkProofCaps).
  kProofCap,
};
/// Every LimitKind, for the readers of saved state (CSV, resume state, sweep journal).
inline constexpr LimitKind kAllLimitKinds[] = {LimitKind::kNone,           LimitKind::kCentreUnreachable,
                                               LimitKind::kLegStretched,   LimitKind::kLegFolded,
                                               LimitKind::kParasitic,      LimitKind::kGainSign,
                                               LimitKind::kCentreSingular, LimitKind::kInterference,
                                               LimitKind::kJointLimit,     LimitKind::kClearanceMargin,
                                               LimitKind::kJointMargin,    LimitKind::kSingularityMargin,
                                               LimitKind::kProofCap};
/// The name used in tables and JSON ("leg_stretched", ...; kNone is "search_cap", kProofCap
/// "proof_cap").
const char* LimitKindName(LimitKind kind);
/// Whether a radius with this limit is capped: its bracket [radius, upper] is not bound by the tolerance
/// contract (search_cap: the search's --max-radius; centre_unreachable; proof_cap). The one predicate of
/// the writers and of every reader of saved state (the resume check, the sweeps).
bool IsCappedLimit(LimitKind kind);

/// A bound on how fast a joint's limit margin (rad) changes per rad of platform travel in
/// (alpha, beta), from motion rates proven on the disk travelled: an active joint moves at theta's rate,
/// a passive one (phi - theta) at theta's plus phi's, a ball joint's tilt at phi's plus the platform's
/// angular speed.
double JointMarginRate(JointKind kind, const MotionRates& rates);

/// One pose at which FCL and the triangle test disagreed on a pair (CollisionBackend::kBoth).
struct CrossCheckDisagreement {
  PlatformPose pose;
  std::string pair;
  /// InterferenceChecker::FclSignedDistance: FCL's distance, or minus collide()'s contact depth (neither
  /// a bound nor a penetration depth: see PairDistances).
  double fcl_signed_distance_m = 0;
  bool fcl_interferes = false, triangle_interferes = false;
  bool contained = false;  ///< The triangle test found one box wholly inside the other.
};

/// Counts of the cross-check (CollisionBackend::kBoth).
struct CrossCheckStats {
  long long poses = 0;        ///< S3 poses evaluated.
  long long pair_checks = 0;  ///< Pair verdicts computed both ways.
  long long agreements = 0;
  std::vector<CrossCheckDisagreement> disagreements;
};

/// Whether a joint's margin applies to it: it has a range narrower than a full turn (a revolute) or a
/// cone narrower than pi (a ball). The others have no limit to keep a margin from (CellProver's rule).
bool JointHasMarginLimit(const JointLimitState& joint);

/// The largest engineering margins accepted (PoseCheckOptions): 1 m of clearance, 90 deg of joint range.
inline constexpr double kMaxClearanceMarginM = 1.0;
inline constexpr double kMaxJointMarginRad = kPi / 2;

/// The singularity margin X (PoseCheckOptions::singularity_margin) is dimensionless, in [0, 1): 1 would ask
/// for perpendicular knees everywhere.
inline constexpr double kMaxSingularityMargin = 1.0;

/// The singularity margin's measures (issue 32; docs/margins.md), each dimensionless and 1 at its
/// reference:
///  - S1 (the inverse kinematics, Gosselin & Angeles 1990's type I): a leg's knee sine |sin psi_i|, psi_i
///    the angle between its active and passive links. With d_i = |p_i - b_i| (active joint to ball
///    centre), d_i^2 = l^2 + r^2 - 2 l r cos psi_i and d d_i / d psi_i = l r sin psi_i / d_i: the leg's own
///    Jacobian, which vanishes exactly where S1 does (the leg stretched or folded), relative to its best
///    value l r (perpendicular links; Yoshikawa's manipulability of the 2R chain, normalised). The measure
///    is min_i |sin psi_i|, its reference 1 (no per-design constant needed); "at least X" is the leg
///    distance range [d_lo, d_hi], d^2 = l^2 + r^2 -+ 2 l r sqrt(1 - X^2) (KneeSineDistances), so its rate
///    bound is the leg distance's (the ball-centre speed V) and the cells' test the same d^2 enclosure.
///  - S2 (gain type): sigma_min(J), J = d eta / d phi (m^2), relative to sigma_ref, its value at the design's
///    home pose (SingularityMarginReference: the axis pose alpha = beta = 0 whose legs are best conditioned,
///    largest smallest knee sine, the links as near perpendicular as the design allows; one constant per
///    design and working mode, not per slice, so the zone is one zone). sigma_min is
///    the distance of J to the nearest singular matrix (Eckart-Young; Salisbury & Craig 1982, Merlet 2006
///    on why it, and not det J, measures closeness) and 1-Lipschitz in J, so S2's proven rate bound
///    |dJ/dt|_F serves it unchanged: sigma_min - X sigma_ref has rate L and is kept positive like sigma_min.
///    The proofs use sigma_min's proven lower bounds (sigma_min_bound.h; on cells |det J| > c |adj J|_F,
///    the first of them), so a pose is held to sigma_min >= X sigma_ref with room to spare.
struct SingularityReference {
  double home_z_m = 0;      ///< The home pose (0, 0, home_z_m) (m).
  double sigma_min_m2 = 0;  ///< sigma_min(d eta / d phi) there (m^2, Eigen's JacobiSVD); 0 when no axis
                            ///< pose is reachable.
};
/// The home pose and sigma_ref of `model` in `mode`: of the axis poses (0, 0, z), z = k (l + r) / 1024,
/// k = 0..1024, that the mode reaches, the one of largest smallest knee sine (the lowest on ties), and
/// sigma_min there. A few milliseconds.
SingularityReference SingularityMarginReference(const RobotModel& model, const WorkingMode& mode);

/// The leg distances (m) whose knee sine is at least `min_knee_sine` (in [0, 1)): d^2 = l^2 + r^2 -+
/// 2 l r sqrt(1 - X^2) (for X = 0, |l - r| and l + r). Double arithmetic without cancellation (the lower
/// end as (l - r)^2 + 2 l r X^2 / (1 + c)), within a few DBL_EPSILON of exact: the callers allow for its
/// rounding (the proof's allowance at the legs' scale; the cells use interval arithmetic of their own).
struct KneeSineRange {
  double lo_m = 0, hi_m = 0;
};
KneeSineRange KneeSineDistances(const RobotModel& model, double min_knee_sine);

/// The paper's angular grid, 0.125 deg (rad): the default resolution everywhere.
inline constexpr double kDefaultPoseCheckAngleStepRad = 0.125 * kPi / 180;

/// What the verdict is asked to cover and how far its safe radius may reach.
struct PoseCheckOptions {
  WorkingMode mode{Branch::kOut, Branch::kOut, Branch::kOut};
  /// At S3: also the joint limits and ball cones (false: interference only).
  bool joint_limits = true;
  CollisionBackend collision = CollisionBackend::kFcl;
  /// Engineering margins at S3 (issue 32; 0: the bare constraints, today's verdict). Every listed pair's
  /// clearance lower bound (InterferenceChecker::ClearanceLowerBound, never FCL's distance) must exceed
  /// clearance_margin_m (m, in [0, kMaxClearanceMarginM]); with joint_limits, every joint with a limit
  /// (JointHasMarginLimit) must be at least joint_margin_rad (rad, in [0, kMaxJointMarginRad]) inside its
  /// range or cone. The proofs keep (margin - threshold) positive, as they keep the margin itself.
  double clearance_margin_m = 0;
  double joint_margin_rad = 0;
  /// The singularity margin X (dimensionless, in [0, kMaxSingularityMargin); 0: none): at S1 and beyond
  /// every leg's knee sine at least X, at S2 and beyond sigma_min(d eta / d phi) at least X sigma_ref
  /// (SingularityReference). The proofs keep both measures less X positive over the proven disks and cells.
  double singularity_margin = 0;
  /// The resolution of the caller (rad, > 0): the safe radius reaches at most 64 of these and 8 deg, and
  /// the disk the rates are bounded over is the caller's radius bound plus one of these.
  double angle_step_rad = kDefaultPoseCheckAngleStepRad;
  /// When set and true, every verdict throws SearchStopped: every search with these options ends at its
  /// next pose (a Ctrl-C). Safe to set from a signal handler (lock-free atomic).
  const std::atomic<bool>* stop = nullptr;
};

/// Thrown by a verdict once PoseCheckOptions::stop is set: the search in hand is abandoned.
struct SearchStopped : std::exception {
  const char* what() const noexcept override { return "search stopped"; }
};

/// The verdict on one pose at one level.
struct PoseVerdict {
  bool ok = false;         ///< The pose satisfies every constraint of the level.
  bool reachable = false;  ///< The inverse kinematics exists (S1).
  /// When ok: the level provably holds on the disk of this radius (rad) about the pose in (alpha, beta)
  /// at the same z (the bounds hold in every direction). 0 when not ok.
  double safe_radius_rad = 0;
  LimitKind limit = LimitKind::kNone;  ///< Why !ok.
  int leg = -1;                        ///< 0-based leg for the leg and joint limits, else -1.
  std::string element;                 ///< The pair ("link#i/link#j") or the joint, when one failed.
};

/// One listed pair at one pose, for inspection (EvaluatePose).
struct PairMargin {
  ShapePair shapes;  ///< Which two shapes (collision_pairs.h).
  std::string pair;  ///< "link_a#i/link_b#j".
  /// InterferenceChecker::ClearanceLowerBound: a proven lower bound on the separation (m) less
  /// kContactTolerance_m; > 0: free by the contact policy, <= 0 when the pair may touch.
  double clearance_lower_bound_m = 0;
  /// The clearance margin asked (PoseCheckOptions::clearance_margin_m, m); the pair holds it when
  /// clearance_lower_bound_m > clearance_threshold_m (and it does not interfere).
  double clearance_threshold_m = 0;
  PairDistances distances;  ///< FCL's distance and contact depth (not bounds); a box pair's exact depth.
  PairVerdict verdict;      ///< Both backends where they apply.
};

/// Every margin of one pose, for inspection (`swz pose`): the same rules as the verdict, nothing skipped.
struct PoseMargins {
  PoseVerdict verdict;         ///< At S3, as Evaluate gives it.
  double leg_margin_m = 0;     ///< The smallest leg distance margin (m); negative when unreachable.
  double s2_m6 = 0;            ///< S2 at the pose.
  double s2_centre_m6 = 0;     ///< S2 at the slice centre (its sign is the reference).
  double s2_sigma_min_m2 = 0;  ///< Lower bound on sigma_min(d eta / d phi).
  /// The singularity margin's measures (SingularityReference): the smallest knee sine (from the legs'
  /// distances; 0 when unreachable), sigma_min (Eigen's JacobiSVD) over sigma_ref and the proven lower
  /// bound s2_sigma_min_m2 over sigma_ref (0 when sigma_ref is); the threshold X asked, and whether each
  /// measure holds it (the S2 one by its lower bound, as the verdict; true when none is asked).
  double knee_sine_min = 0;
  int knee_sine_leg = -1;  ///< The leg of the smallest knee sine (0-based).
  double s2_measure = 0, s2_measure_lower_bound = 0;
  SingularityReference singularity_reference;
  double singularity_threshold = 0;
  bool s1_singularity_margin_held = true, s2_singularity_margin_held = true;
  std::vector<JointLimitState> joints;  ///< The 9 joints (empty when unreachable).
  std::vector<PairMargin> pairs;        ///< Every listed pair (empty when unreachable).
  bool joints_within_limits = true;
  bool interference_free = true;
  /// The margins asked (PoseCheckOptions) and whether every joint and pair holds them (true when none is
  /// asked and the bare constraints hold).
  double joint_threshold_rad = 0, clearance_threshold_m = 0;
  bool joint_margins_held = true, clearance_margins_held = true;
};

/// The verdict on one pose at every level, with every margin: what EvaluatePose returns.
struct PoseEvaluation {
  PlatformPose pose;  ///< The pose evaluated (alpha_rad, beta_rad, z_m).
  /// The verdict at S1, S2 and S3 (each includes the ones before it): ok, the safe radius (rad) about the
  /// pose in (alpha, beta) at its heave on which the level is proven, and when not ok the limiting
  /// constraint (limit, leg, element). S2's sign reference is the slice centre (0, 0, pose.z_m).
  PoseVerdict s1, s2, s3;
  /// Every margin at S3, nothing skipped (leg distance m, S2 and sigma_min m^6 and m^2, each joint rad,
  /// each listed pair's clearance lower bound m); margins.verdict is s3.
  PoseMargins margins;
  bool safe() const { return s3.ok; }
  /// The verdict at `level`.
  const PoseVerdict& at(ConstraintLevel level) const {
    return level == ConstraintLevel::kS1 ? s1 : (level == ConstraintLevel::kS2 ? s2 : s3);
  }
};

/// Is `pose` safe at S1, S2 and S3 for `model` with `options` (working mode, collision backend, joint
/// limits, engineering margins), by how much, why not, and on how large a disk about it in (alpha, beta)
/// is each level proven? The one entry point for library users (`swz pose`, the Python module): stateless
/// and thread-safe, the answer depends on nothing but its arguments. The verdict is the prover's that the
/// searches use (src/margins/pose_evaluator.h, internal) on the pose's own slice, its rate bounds taken
/// over the disk of the pose's tilt plus one angular step (options.angle_step_rad) about the axis.
/// `speeds` (optional, built once per robot) tightens the rate bounds: longer safe radii, the same
/// verdicts. Throws SearchStopped when options.stop is set.
PoseEvaluation EvaluatePose(const RobotModel& model, const PlatformPose& pose,
                            const PoseCheckOptions& options, const PlatformSpeedTable* speeds = nullptr);
}  // namespace swz
