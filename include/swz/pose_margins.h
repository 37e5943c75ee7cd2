// SPDX-License-Identifier: BSD-3-Clause
// The pose verdict: is a pose (alpha, beta, z) safe, by how much, and on how large a disk about it in
// (alpha, beta) is it provably safe? This module is the only place that decides; the slice search, `swz
// path`, `swz pose` and the design sweeps all call it (docs/architecture.md).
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
/// 2 l r sqrt(1 - X^2) (for X = 0, |l - r| and l + r). Plain double arithmetic: the callers allow for its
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
  /// When set and true, PoseEvaluator::Evaluate throws SearchStopped: every search on the evaluator ends
  /// at its next pose (a Ctrl-C). Safe to set from a signal handler (lock-free atomic).
  const std::atomic<bool>* stop = nullptr;
};

/// Thrown by PoseEvaluator::Evaluate once PoseCheckOptions::stop is set: the search in hand is abandoned.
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

/// One listed pair at one pose, for inspection (PoseEvaluator::Inspect).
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

/// Proves a pair free over a set of poses by other means than one pose's disk of rate bounds (e.g. over a
/// whole cell of poses: src/search/cell_pairs.h), for PoseEvaluator::PairsFreeOnDisk.
class PairProofFallback {
 public:
  virtual ~PairProofFallback() = default;
  /// Whether pair k (InterferenceChecker::pairs()) is proven apart by more than kContactTolerance_m plus
  /// the clearance margin (PoseCheckOptions::clearance_margin_m) at every pose of the implementation's set.
  /// `checker` has its shapes placed at the last verdict's pose.
  virtual bool PairFree(InterferenceChecker& checker, int k) = 0;
};

/// Evaluates poses of one robot. Per-thread scratch (a pose solution, an interference checker and a cache
/// of pairs proven free on disks of poses); not thread-safe: make one per thread and reuse it across
/// slices (SetSlice). `model` and `speeds` must outlive it.
class PoseEvaluator {
 public:
  /// `speeds` (optional, built once per robot) tightens the speed bounds; `cross_check` (optional, with
  /// CollisionBackend::kBoth) receives the comparison of the two backends on every pair checked both ways.
  PoseEvaluator(const RobotModel& model, const PoseCheckOptions& options,
                const PlatformSpeedTable* speeds = nullptr);
  ~PoseEvaluator();
  PoseEvaluator(const PoseEvaluator&) = delete;
  PoseEvaluator& operator=(const PoseEvaluator&) = delete;

  /// Sets the heave (m) of the poses that follow and solves its centre (0, 0, z), whose S2 sign is the
  /// reference for the S2 level. Forgets the proofs made at another heave.
  void SetSlice(double z_m);
  bool centre_reachable() const { return centre_reachable_; }
  double s2_at_centre_m6() const { return s2_centre_; }
  /// The centre's first failing leg (0-based; -1 when the centre is reachable).
  int centre_failing_leg() const { return centre_failing_leg_; }

  /// Moves the heave (m) of the poses that follow, keeping the slice's S2 reference, its centre's
  /// reachability and the pair proofs (each holds over its own heave range): for proofs over a heave range
  /// about the slice (heave_proofs.h). Precondition: SetSlice.
  void SetHeave(double z_m);

  /// The radius (rad) of the disk about alpha = beta = 0 that the following poses lie in: the rate bounds
  /// are taken over it (plus one angular step). A larger bound forgets the pair proofs.
  void SetRadiusBound(double radius_rad);

  /// The verdict on (alpha, beta, z of SetSlice) at `level`. Preconditions: SetSlice, SetRadiusBound.
  /// With `heave_half_m` > 0 the safe radius holds on the same disk at every heave within that distance
  /// of the slice's (m), and is 0 when some margin does not survive the heave alone; `ok` is still the
  /// verdict on the pose itself. The S2 sign's reference stays the slice centre's: a caller proving a
  /// heave range must also prove the axis alpha = beta = 0 over it (its S2 sign is then constant).
  PoseVerdict Evaluate(double alpha_rad, double beta_rad, ConstraintLevel level, double heave_half_m = 0);

  /// Whether every listed pair is proven free on the disk of `radius_rad` (rad, in alpha, beta) about the
  /// pose of the last Evaluate, at every heave of its heave half-extent, when that verdict was at S3 and ok
  /// (else false): each pair's clearance lower bound exceeds its bodies' speed bounds times the radius
  /// plus their heave speeds times the half-extent, with the rates of that verdict (so the radius must be
  /// within its rates' reach; beyond it, false). For cells whose joints and S1 are proven otherwise.
  /// With `fallback`, a pair the disk does not prove is handed to it, and the answer is for the poses of
  /// the disk that the fallback's set covers (a caller proving a cell inside the disk passes a fallback
  /// over that cell): every pair free on the disk or on the fallback's set.
  bool PairsFreeOnDisk(double radius_rad, PairProofFallback* fallback = nullptr);

  /// Every margin of the pose at S3 (no cache, every pair and joint), and the verdict of Evaluate.
  PoseMargins Inspect(double alpha_rad, double beta_rad);

  const RobotModel& model() const { return model_; }
  const PoseCheckOptions& options() const { return options_; }
  double z_m() const { return z_m_; }
  /// With a singularity margin: the reference of its S2 measure (else zeros), and the S2 threshold
  /// X sigma_ref raised by the rounding of its product (m^2; 0 without a margin).
  const SingularityReference& singularity_reference() const { return singularity_reference_; }
  double sigma_threshold_m2() const { return sigma_threshold_m2_; }

  /// Where the comparison of the two backends goes (CollisionBackend::kBoth); null: nowhere.
  void SetCrossCheck(CrossCheckStats* stats) { cross_check_ = stats; }
  long long evaluations() const { return evaluations_; }

 private:
  void EvaluateS3(const PlatformPose& pose, double tau, const MotionRates& rates, const MotionRates& heave,
                  double heave_half_m, PoseVerdict* point, PoseMargins* detail);

  /// A disk of poses (in alpha, beta), over heaves within heave_half_m of z_m, on which a pair is proven
  /// free.
  struct FreeDisk {
    double alpha_rad = 0, beta_rad = 0, radius_rad = -1, z_m = 0, heave_half_m = 0;
    /// [z - h, z + h] surely lies in the disk's heave range (proof_arithmetic.h's allowance).
    bool CoversHeave(double z, double h) const;
  };

  const RobotModel& model_;
  PoseCheckOptions options_;
  const PlatformSpeedTable* speeds_;
  CrossCheckStats* cross_check_ = nullptr;
  std::unique_ptr<InterferenceChecker> checker_;  ///< Built once, on first use at S3.
  std::vector<FreeDisk> pair_free_;
  std::array<double, kNumBodies> reach_m_{};
  double z_m_ = 0;
  bool slice_set_ = false;  ///< SetSlice was called (SWZ_DEMAND in Evaluate, SetHeave).
  bool centre_reachable_ = false;
  int centre_failing_leg_ = -1;
  double s2_centre_ = 0, s2_sign_ = 0;
  double radius_bound_rad_ = -1;
  double ball_speed_m_ = HUGE_VAL;
  /// The singularity margin's thresholds: the leg distances of knee sine X (m) and X sigma_ref (m^2).
  SingularityReference singularity_reference_;
  KneeSineRange knee_range_;
  double sigma_threshold_m2_ = 0;
  PoseSolution scratch_;
  long long evaluations_ = 0;
  /// The last S3 verdict's pose, rates, heave half-extent and the rates' reach (for PairsFreeOnDisk);
  /// last_s3_ok_ false when the last verdict was not an ok S3 one.
  bool last_s3_ok_ = false;
  PlatformPose last_pose_;
  MotionRates last_rates_, last_heave_rates_;
  double last_heave_half_m_ = 0, last_tau_ = 0;
  /// Per pair, the free radius the last S3 verdict found for it at its pose (rad), -1 when it was not
  /// queried there (a free disk covered it).
  std::vector<double> pair_free_here_;
  /// PairsFreeOnDisk's scratch: the pairs left to its fallback, and the last one the fallback did not
  /// prove since SetSlice (-1: none), tried first.
  std::vector<int> pairs_left_;
  int fallback_failed_ = -1;
};

}  // namespace swz
