// SPDX-License-Identifier: BSD-3-Clause
#include "swz/pose_margins.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/SVD>

#include "common/demand.h"
#include "common/proof_arithmetic.h"
#include "margins/pose_evaluator.h"
#include "margins/sigma_min_bound.h"
#include "swz/angles.h"
#include "swz/collision_pairs.h"
#include "swz/heave_bounds.h"
#include "swz/link_poses.h"
#include "swz/singularity.h"

namespace swz {
namespace {

/// A safe radius reaches at most this many angular steps, and at most kMaxStepRad: the rate bounds are
/// taken over that reach, so a longer reach loosens them.
constexpr double kMaxStepInAngleSteps = 64;
constexpr double kMaxStepRad = DegToRad(8.0);

/// Tilt coordinates (rad) are at most pi in magnitude, the scale of the rounding of a test of a pose
/// against a disk of pairs proven free (DiskLeftRad): one constant, no per-pair arithmetic.
constexpr double kTiltScaleRad = kPi;

/// How fast a pair's shapes can close in on each other about a pose: their tilt speed bound (m/rad) and
/// how far they travel over the heave half-extent (m; 0 for a single slice, whatever the heave rate).
/// The clearance margin (m) is a threshold the clearance lower bound must stay above: the proofs keep
/// (clearance - threshold) positive, the subtraction's rounding allowed for at the threshold's scale.
struct PairMotion {
  double speed_m_per_rad = 0;
  double heave_travel_m = 0;
  double threshold_m = 0;
  PairMotion(const ShapePair& pair, const MotionRates& rates, const MotionRates& heave_rates,
             double heave_half_m, double clearance_margin_m)
      : speed_m_per_rad(rates.body_speed_m[pair.body_a] + rates.body_speed_m[pair.body_b]),
        heave_travel_m(heave_half_m > 0
                           ? (heave_rates.body_speed_m[pair.body_a] + heave_rates.body_speed_m[pair.body_b]) *
                                 heave_half_m
                           : 0.0),
        threshold_m(clearance_margin_m) {}
  /// The clearance (m) a tilt of radius_rad needs, raised by the proof's allowance (proof_arithmetic.h).
  double NeededM(double radius_rad) const {
    return (speed_m_per_rad * radius_rad + heave_travel_m) * (1 + kProofAllowanceRel);
  }
  /// The clearance lower bound (m) to ask ClearanceLowerBound for: NeededM above the threshold.
  double WantedM(double radius_rad) const {
    return NeededM(radius_rad) + threshold_m * (1 + kProofAllowanceRel);
  }
  /// Whether `clearance_m` (a clearance lower bound) surely exceeds the threshold plus `needed_m`.
  bool Exceeds(double clearance_m, double needed_m) const {
    return clearance_m > needed_m + threshold_m * (1 + kProofAllowanceRel);
  }
  /// The tilt radius (rad) a pair with the clearance lower bound `clearance_m` (> threshold + heave
  /// travel; its rounding already subtracted: ClearanceLowerBound) stays above the threshold for, at most
  /// tau_rad (the rates hold within tau of the pose): (clearance - threshold - heave travel) / speed, by
  /// SafeStepRad's arithmetic.
  double FreeForRad(double clearance_m, double tau_rad) const {
    if (!(speed_m_per_rad > 0)) return tau_rad;
    return std::min(SafeStepRad(clearance_m - threshold_m - heave_travel_m * (1 + kProofAllowanceRel),
                                threshold_m, speed_m_per_rad),
                    tau_rad);
  }
};

/// The smallest leg distance margin (m) of a solved pose, and which leg and which end of its reach.
struct LegMargin {
  double margin_m = HUGE_VAL;
  LimitKind limit = LimitKind::kNone;
  int leg = -1;
};
LegMargin SmallestLegMargin(const RobotModel& model, const PoseSolution& s) {
  const double l = model.active_length_m, r = model.passive_length_m;
  LegMargin m;
  for (int i = 0; i < 3; ++i) {
    const double d = s.legs[i].distance_m;
    const double to_stretched = (l + r) - d, to_folded = d - std::abs(l - r);
    if (to_stretched < m.margin_m) m = {to_stretched, LimitKind::kLegStretched, i};
    if (to_folded < m.margin_m) m = {to_folded, LimitKind::kLegFolded, i};
  }
  return m;
}

/// The smallest margin (m) of a solved pose's leg distances to the knee-sine range (KneeSineDistances):
/// the S1 singularity margin's measure as a distance, and which leg.
LegMargin SmallestKneeMargin(const KneeSineRange& range, const PoseSolution& s) {
  LegMargin m;
  for (int i = 0; i < 3; ++i) {
    const double d = s.legs[i].distance_m;
    const double room = std::min(range.hi_m - d, d - range.lo_m);
    if (room < m.margin_m) m = {room, LimitKind::kSingularityMargin, i};
  }
  return m;
}

/// Whether a margin (its units) surely exceeds 0 given its rounding at `scale` (proof_arithmetic.h).
bool SurelyPositive(double margin, double scale) {
  return margin > kProofAllowanceRel * scale;
}

}  // namespace

SingularityReference SingularityMarginReference(const RobotModel& model, const WorkingMode& mode) {
  // The home pose: the axis pose whose legs are best conditioned (largest smallest knee sine; the lowest
  // such heave on the grid), where the links are as near perpendicular as the design allows.
  const double top_m = model.active_length_m + model.passive_length_m;
  constexpr int kSteps = 1024;
  double best_knee = -1;
  SingularityReference home;
  PoseSolution best;
  for (int k = 0; k <= kSteps; ++k) {
    const double z = top_m * k / kSteps;
    const PoseSolution s = SolvePose(model, {0, 0, z}, mode);
    if (!s.reachable) continue;
    double knee = HUGE_VAL;
    for (int i = 0; i < 3; ++i) knee = std::min(knee, KneeSine(model, s.legs[i].distance_m));
    if (knee > best_knee) {
      best_knee = knee;
      home.home_z_m = z;
      best = s;
    }
  }
  if (best_knee < 0) return home;  // no axis pose reachable: no reference (sigma_ref 0)
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(GainJacobian(model, best));
  home.sigma_min_m2 = svd.singularValues()(2);
  return home;
}

KneeSineRange KneeSineDistances(const RobotModel& model, double min_knee_sine) {
  const double l = model.active_length_m, r = model.passive_length_m;
  if (!(min_knee_sine > 0)) return {std::abs(l - r), l + r};
  const double c = std::sqrt((1 - min_knee_sine) * (1 + min_knee_sine));  // cos psi at the range's ends
  // d^2 = l^2 + r^2 -+ 2 l r c. The lower end without cancellation: (l - r)^2 + 2 l r (1 - c), with
  // 1 - c = X^2 / (1 + c); l^2 + r^2 - 2 l r c rounded lost its digits next to l = r and a small X (off
  // by 1e-9 of l + r at X = 1e-6, below the exact end, against the margins' allowance of 1e-12). Both
  // ends are then chains on non-negative terms (l - r one rounding of exact lengths), within a few
  // DBL_EPSILON of exact: inside the allowance the knee margin is given (SurelyPositive, SafeStepRad).
  const double lo_sq = (l - r) * (l - r) + 2 * l * r * (min_knee_sine * min_knee_sine / (1 + c));
  return {std::sqrt(lo_sq), std::sqrt(l * l + r * r + 2 * l * r * c)};
}

double JointMarginRate(JointKind kind, const MotionRates& rates) {
  switch (kind) {
    case JointKind::kActive: return rates.theta_rate;
    case JointKind::kPassive: return rates.theta_rate + rates.phi_rate;
    case JointKind::kBall: return rates.phi_rate + rates.angular_speed;
  }
  return HUGE_VAL;
}

bool JointHasMarginLimit(const JointLimitState& joint) {
  return joint.kind == JointKind::kBall ? joint.upper_rad < kPi : joint.upper_rad - joint.lower_rad < 2 * kPi;
}

const char* LimitKindName(LimitKind kind) {
  switch (kind) {
    case LimitKind::kNone: return "search_cap";
    case LimitKind::kCentreUnreachable: return "centre_unreachable";
    case LimitKind::kLegStretched: return "leg_stretched";
    case LimitKind::kLegFolded: return "leg_folded";
    case LimitKind::kParasitic: return "parametrisation_limit";
    case LimitKind::kGainSign: return "s2_sign_change";
    case LimitKind::kCentreSingular: return "centre_singular";
    case LimitKind::kInterference: return "interference";
    case LimitKind::kJointLimit: return "joint_limit";
    case LimitKind::kClearanceMargin: return "clearance_margin";
    case LimitKind::kJointMargin: return "joint_margin";
    case LimitKind::kSingularityMargin: return "singularity_margin";
    case LimitKind::kProofCap: return "proof_cap";
  }
  return "unknown";
}

bool IsCappedLimit(LimitKind kind) {
  return kind == LimitKind::kNone || kind == LimitKind::kCentreUnreachable || kind == LimitKind::kProofCap;
}

namespace internal {

PoseEvaluator::PoseEvaluator(const RobotModel& model, const PoseCheckOptions& options,
                             const PlatformSpeedTable* speeds)
    : model_(model), options_(options), speeds_(speeds) {
  DemandOneLegGeometry(model_, "PoseEvaluator");  // the point checks and the cell enclosures: one robot
  if (options_.singularity_margin > 0) {
    singularity_reference_ = SingularityMarginReference(model_, options_.mode);
    knee_range_ = KneeSineDistances(model_, options_.singularity_margin);
    // X sigma_ref, raised by the rounding of the product.
    sigma_threshold_m2_ =
        options_.singularity_margin * singularity_reference_.sigma_min_m2 * (1 + kProofAllowanceRel);
  }
}

PoseEvaluator::~PoseEvaluator() = default;

void PoseEvaluator::SetSlice(double z_m) {
  z_m_ = z_m;
  slice_set_ = true;
  const PoseSolution centre = SolvePose(model_, {0, 0, z_m}, options_.mode);
  centre_reachable_ = centre.reachable;
  centre_failing_leg_ = -1;
  for (int i = 0; i < 3 && !centre.reachable; ++i) {
    if (centre.legs[i].reach != LegReach::kOk) {
      centre_failing_leg_ = i;
      break;
    }
  }
  s2_centre_ = centre.reachable ? GainSingularity(model_, centre) : 0.0;
  s2_sign_ = s2_centre_ > 0 ? 1.0 : (s2_centre_ < 0 ? -1.0 : 0.0);
  radius_bound_rad_ = -1;
  ball_speed_m_ = HUGE_VAL;
  fallback_failed_ = -1;
  if (checker_) {
    pair_free_.assign(checker_->pairs().size(), FreeDisk{});
    checker_->ForgetWarmStarts();  // a slice's answers do not depend on the slices before it
  }
}

void PoseEvaluator::SetHeave(double z_m) {
  SWZ_DEMAND(slice_set_);
  z_m_ = z_m;
}

void PoseEvaluator::SetRadiusBound(double radius_rad) {
  const double bound = std::min(radius_rad + options_.angle_step_rad, kPi);
  if (bound == radius_bound_rad_) return;
  if (bound > radius_bound_rad_ && checker_) pair_free_.assign(checker_->pairs().size(), FreeDisk{});
  radius_bound_rad_ = bound;
  ball_speed_m_ = BoundMotionRates(model_, radius_bound_rad_, 1.0, reach_m_, speeds_).ball_speed_m;
}

inline bool PoseEvaluator::FreeDisk::CoversHeave(double z, double h) const {
  return CoversHeaveRange(z_m, heave_half_m, z, h);
}

PoseVerdict PoseEvaluator::Evaluate(double alpha_rad, double beta_rad, ConstraintLevel level,
                                    double heave_half_m) {
  if (options_.stop != nullptr && options_.stop->load(std::memory_order_relaxed)) throw SearchStopped();
  // Without them the rates would be taken over no disk and every safe radius would be 0 (silently).
  SWZ_DEMAND(slice_set_ && radius_bound_rad_ >= 0);
  const double h = std::max(heave_half_m, 0.0);
  ++evaluations_;
  last_s3_ok_ = false;
  PoseVerdict point;
  if (!centre_reachable_) {
    point.limit = LimitKind::kCentreUnreachable;
    point.leg = centre_failing_leg_;
    return point;
  }
  if (level == ConstraintLevel::kS3 && !checker_) {
    checker_ = std::make_unique<InterferenceChecker>(model_, options_.collision);
    for (int b = 0; b < kNumBodies; ++b) reach_m_[b] = checker_->BodyReach(b);
    pair_free_.assign(checker_->pairs().size(), FreeDisk{});
  }
  const PlatformPose pose{alpha_rad, beta_rad, z_m_};
  SolvePose(model_, pose, options_.mode, &scratch_,
            level == ConstraintLevel::kS3 ? SolveDetail::kJointAngles : SolveDetail::kPositions);
  if (!scratch_.parasitic_ok) {
    point.limit = LimitKind::kParasitic;
    return point;
  }
  // S1: the legs' distance margins.
  const LegMargin legs = SmallestLegMargin(model_, scratch_);
  const double margin = legs.margin_m;
  // The legs' distances are computed from coordinates of the robot's size: their margins' scale.
  const double leg_scale_m = model_.active_length_m + model_.passive_length_m;
  point.limit = legs.limit;
  point.leg = legs.leg;
  point.reachable = scratch_.reachable;
  if (!point.reachable) return point;
  point.limit = LimitKind::kNone;
  point.leg = -1;
  // With a singularity margin, S1 is every knee sine at least X: the legs' distances inside the knee-sine
  // range, a tighter reach than the stretched and folded legs' (the same rate bound V).
  double s1_margin_m = margin;
  if (options_.singularity_margin > 0) {
    const LegMargin knees = SmallestKneeMargin(knee_range_, scratch_);
    if (!SurelyPositive(knees.margin_m, leg_scale_m)) {
      point.limit = LimitKind::kSingularityMargin;
      point.leg = knees.leg;
      return point;
    }
    s1_margin_m = knees.margin_m;
  }
  // The rates are bounded over the poses a step can reach: tilt at most this pose's plus the step cap
  // (and the radius bound), much tighter near the centre of a wide disk than the bound over the disk.
  const double step_cap = std::min(kMaxStepInAngleSteps * options_.angle_step_rad, kMaxStepRad);
  const double local_bound_rad = std::min(radius_bound_rad_, std::hypot(alpha_rad, beta_rad) + step_cap);
  const double ball_speed_m =
      local_bound_rad == radius_bound_rad_
          ? ball_speed_m_
          : BoundMotionRates(model_, local_bound_rad, 1.0, reach_m_, speeds_).ball_speed_m;
  // A leg's distance moves at most V per rad of tilt and 1 per metre of heave.
  const double s1_step = std::min(step_cap, SafeStepRad(s1_margin_m, leg_scale_m, ball_speed_m, 1.0, h));
  point.safe_radius_rad = s1_step;
  point.ok = true;
  if (level == ConstraintLevel::kS1) return point;

  // Over the candidate step the leg distances stay within +-(V tau + h), so every knee sine is at least
  // the smaller of its values at the ends of that interval (it is concave in the knee angle, which grows
  // with the distance): rising, then falling, so the smaller end of any interval that holds the exact
  // one is a lower bound too, whatever side of the peak the ends are on. So the ends are moved outward
  // (WithinReach): d is a rounded sqrt of rounded terms (within the allowance of l + r, the margins'
  // contract, for the robots kMaxDimensionRatio admits), V tau + h two roundings; an end rounded inward
  // would, next to a folded or stretched knee where the sine is steepest, give a sine above the exact one.
  auto knee_sine_within = [&](double step_rad) {
    const double reach_m = ball_speed_m * step_rad + h;
    double ends_m[6];
    for (int i = 0; i < 3; ++i) {
      const Within d = WithinReach(scratch_.legs[i].distance_m, reach_m, leg_scale_m);
      ends_m[2 * i] = d.lo;
      ends_m[2 * i + 1] = d.hi;
    }
    return MinKneeSine(model_, ends_m, 6);
  };
  const double tau = std::min(step_cap, 0.5 * s1_step);
  const double knee_sine = knee_sine_within(tau);
  const MotionRates rates = BoundMotionRates(model_, local_bound_rad, knee_sine, reach_m_, speeds_);
  const MotionRates heave = HeaveMotionRates(model_, knee_sine, reach_m_);

  // S2: the sign of det(deta/dphi) and the regularity margin.
  if (s2_sign_ == 0) {
    point.ok = false;
    point.safe_radius_rad = 0;
    point.limit = LimitKind::kCentreSingular;
    return point;
  }
  const Eigen::Matrix3d J = GainJacobian(model_, scratch_);
  const double det = J.determinant();
  if (!(det * s2_sign_ > 0)) {
    point.ok = false;
    point.safe_radius_rad = 0;
    point.limit = LimitKind::kGainSign;
    return point;
  }
  // S2's regularity margin: sigma_min less the singularity margin's threshold X sigma_ref (0 without one).
  // At S3 it is computed only with a singularity margin (S3 is searched inside r_S2 without one).
  const bool sigma_kept = options_.singularity_margin > 0;
  const bool sigma_needed = sigma_kept || level == ConstraintLevel::kS2;
  const double sigma_min = sigma_needed ? margins::SigmaMinLowerBound(J) : 0.0;
  // A lower bound for the J computed; J's own rounding moves sigma_min by at most |dJ|_2 (Weyl), a
  // rounding of J's scale (at least the threshold's when the margin is positive).
  const double jacobian_scale = sigma_needed ? J.norm() : 0.0;
  const double sigma_margin = sigma_min - sigma_threshold_m2_;
  if (sigma_kept && !SurelyPositive(sigma_margin, std::max(jacobian_scale, sigma_threshold_m2_))) {
    point.ok = false;
    point.safe_radius_rad = 0;
    point.limit = LimitKind::kSingularityMargin;
    return point;
  }
  // |dJ/dt|_F: each of J's six non-zero entries is 2 d.w with d = p_j - p_i (rigid: |d| fixed, d' =
  // Omega x d) and w = the passive link vector turned in its leg plane (|w| = r, |w'| = r |phi'| <=
  // V / s_knee), so |d(2 d.w)/dt| <= 2 |d| (|Omega| r + V / s_knee). It bounds the rate of sigma_min and
  // of sigma_min - X sigma_ref alike (sigma_min is 1-Lipschitz in the spectral norm, <= Frobenius).
  auto side_m = [&]() {
    double side = 0;
    for (int k = 0; k < 3; ++k) {
      side = std::max(side, (scratch_.legs[(k + 1) % 3].p_BoPi_B - scratch_.legs[k].p_BoPi_B).norm());
    }
    return side;
  };
  auto jacobian_rate = [&](double side, const MotionRates& m, double ks) {
    return ks > 0
               ? 2 * std::sqrt(6.0) * side * (m.angular_speed * model_.passive_length_m + m.ball_speed_m / ks)
               : HUGE_VAL;
  };
  if (level == ConstraintLevel::kS2) {
    const double side = side_m();
    // The step trades reach against the knee sine over it: the best of a few candidate steps.
    double best = 0;
    for (const double fraction : {0.25, 0.5, 0.75, 0.95}) {
      const double step = std::min(step_cap, fraction * s1_step);
      const double ks = fraction == 0.5 ? knee_sine : knee_sine_within(step);
      const MotionRates& m =
          fraction == 0.5 ? rates : BoundMotionRates(model_, local_bound_rad, ks, reach_m_, speeds_);
      const MotionRates& w = fraction == 0.5 ? heave : HeaveMotionRates(model_, ks, reach_m_);
      best =
          std::max(best, std::min(step, SafeStepRad(sigma_margin, jacobian_scale, jacobian_rate(side, m, ks),
                                                    jacobian_rate(side, w, ks), h)));
    }
    point.safe_radius_rad = std::min(s1_step, best);
    return point;
  }
  // S3 is searched inside the disk already proven to keep S2's sign (r_S3 <= r_S2): the sign is still
  // tested at every pose, but S2's margin does not shorten S3's steps.
  point.safe_radius_rad = std::min(s1_step, tau);
  if (sigma_kept) {
    // With a singularity margin S3 keeps S2's measure too (its cells and heave proofs do not rest on
    // r_S2): the rates of the step tau, over which they hold.
    const double side = side_m();
    point.safe_radius_rad =
        std::min(point.safe_radius_rad,
                 SafeStepRad(sigma_margin, jacobian_scale, jacobian_rate(side, rates, knee_sine),
                             jacobian_rate(side, heave, knee_sine), h));
  }
  EvaluateS3(pose, tau, rates, heave, h, &point, nullptr);
  if (!point.ok) point.safe_radius_rad = 0;
  last_s3_ok_ = point.ok;
  last_pose_ = pose;
  last_rates_ = rates;
  last_heave_rates_ = heave;
  last_heave_half_m_ = h;
  last_tau_ = tau;
  return point;
}

void PoseEvaluator::EvaluateS3(const PlatformPose& pose, double tau, const MotionRates& rates,
                               const MotionRates& heave, double heave_half_m, PoseVerdict* point,
                               PoseMargins* detail) {
  const auto X_B_Body = BodyPoses(model_, scratch_);
  // The first failure decides the verdict; with `detail` every joint and pair is still recorded.
  auto fail = [&](LimitKind limit, int leg, const std::string& element) {
    if (!point->ok) return;
    point->ok = false;
    point->limit = limit;
    point->leg = leg;
    point->element = element;
  };
  // Joint limits.
  const auto joints = JointLimitStates(model_, scratch_, X_B_Body);
  // A joint's margin threshold (rad): the joint margin asked, for the joints with a limit to keep it from.
  auto joint_threshold = [&](const JointLimitState& j) {
    return options_.joint_margin_rad > 0 && JointHasMarginLimit(j) ? options_.joint_margin_rad : 0.0;
  };
  if (detail) {
    detail->joints.assign(joints.begin(), joints.end());
    detail->joint_threshold_rad = options_.joint_limits ? options_.joint_margin_rad : 0.0;
    detail->clearance_threshold_m = options_.clearance_margin_m;
    for (const JointLimitState& j : joints) {
      detail->joints_within_limits &= j.margin_rad >= 0;
      if (options_.joint_limits) detail->joint_margins_held &= j.margin_rad >= joint_threshold(j);
    }
  }
  if (options_.joint_limits) {
    for (const JointLimitState& j : joints) {
      const double threshold = joint_threshold(j);
      if (j.margin_rad < 0) {
        fail(LimitKind::kJointLimit, j.leg, *j.name);
        if (!detail) return;
      } else if (j.margin_rad < threshold) {
        fail(LimitKind::kJointMargin, j.leg, *j.name);
        if (!detail) return;
      }
      // The margin less its threshold (the threshold <= pi: kPi is the scale of both).
      point->safe_radius_rad =
          std::min(point->safe_radius_rad,
                   SafeStepRad(threshold > 0 ? j.margin_rad - threshold : j.margin_rad, kPi,
                               JointMarginRate(j.kind, rates), JointMarginRate(j.kind, heave), heave_half_m));
    }
  }
  // Interference over the collision list.
  checker_->SetBodyPoses(X_B_Body);
  // With kBoth the verdicts are FCL's, as without the cross-check (the same search, the same table), and
  // at every pose evaluated every pair whose bounding spheres overlap (or that the bound finds in contact)
  // is also checked both ways, for the record only: InterferenceChecker::CrossCheck leaves the search's
  // state as it was.
  const bool both = options_.collision == CollisionBackend::kBoth;
  const CollisionBackend verdict_backend = both ? CollisionBackend::kFcl : options_.collision;
  CrossCheckStats* const record = both ? cross_check_ : nullptr;
  if (record) ++record->poses;
  auto cross_check = [&](int k) {
    double fcl_signed_m = 0;
    const PairVerdict x = checker_->CrossCheck(k, &fcl_signed_m);
    if (!(x.fcl_checked && x.triangle_checked)) return;
    ++record->pair_checks;
    if (x.disagree()) {
      record->disagreements.push_back({pose, ShapePairName(model_, checker_->pairs()[k]), fcl_signed_m,
                                       x.fcl_interferes, x.triangle_interferes, x.contained});
    } else {
      ++record->agreements;
    }
  };
  const bool check_all_overlapping = options_.collision == CollisionBackend::kTriangle;
  const auto& pairs = checker_->pairs();
  if (!detail) pair_free_here_.assign(pairs.size(), -1.0);
  for (int k = 0; k < static_cast<int>(pairs.size()); ++k) {
    const bool cross_checked = record && checker_->SphereClearance(k) <= 0;
    if (cross_checked) cross_check(k);
    // A pair proven free on a disk of poses that contains this one needs no query, unless what is left
    // of that disk would shorten the safe radius: then a fresh query may give a longer one.
    FreeDisk& known = pair_free_[k];
    const double da = pose.alpha_rad - known.alpha_rad, db = pose.beta_rad - known.beta_rad;
    double known_left_rad = 0;
    const double d_sq = da * da + db * db;
    if (!detail && known.radius_rad > 0 && d_sq < known.radius_rad * known.radius_rad &&
        known.CoversHeave(pose.z_m, heave_half_m)) {
      known_left_rad = DiskLeftRad(known.radius_rad, da, db, kTiltScaleRad);
      if (known_left_rad > 0 && known_left_rad >= point->safe_radius_rad) continue;
    }
    const PairMotion motion(pairs[k], rates, heave, heave_half_m, options_.clearance_margin_m);
    const double clearance = checker_->ClearanceLowerBound(k, detail ? HUGE_VAL : motion.WantedM(tau));
    const bool spheres_overlap = check_all_overlapping && checker_->SphereClearance(k) <= 0;
    PairVerdict v;
    if (clearance <= 0 || spheres_overlap) v = checker_->Check(k, verdict_backend);
    if (record && !cross_checked && clearance <= 0) cross_check(k);
    if (detail) {
      // For the report, both backends on every pair (the verdict above is the one that counts).
      const PairVerdict shown = (clearance <= 0 || spheres_overlap) && !both ? v : checker_->Check(k);
      detail->pairs.push_back({pairs[k], ShapePairName(model_, pairs[k]), clearance,
                               options_.clearance_margin_m, checker_->Distances(k), shown});
      detail->interference_free &= !v.interferes;
      if (options_.clearance_margin_m > 0) detail->clearance_margins_held &= motion.Exceeds(clearance, 0);
    }
    if (v.interferes) {
      fail(LimitKind::kInterference, -1, ShapePairName(model_, pairs[k]));
      if (!detail) return;
    } else if (options_.clearance_margin_m > 0 && !motion.Exceeds(clearance, 0)) {
      // Apart, but not provably by the margin.
      fail(LimitKind::kClearanceMargin, -1, ShapePairName(model_, pairs[k]));
      if (!detail) return;
    }
    if (!detail) pair_free_here_[k] = 0;
    if (!motion.Exceeds(clearance, motion.heave_travel_m)) {
      point->safe_radius_rad = 0;
    } else {
      const double free_for = std::max(motion.FreeForRad(clearance, tau), known_left_rad);
      point->safe_radius_rad = std::min(point->safe_radius_rad, free_for);
      if (!detail) pair_free_here_[k] = free_for;
      if (!spheres_overlap && !detail && free_for > known_left_rad) {
        known = FreeDisk{pose.alpha_rad, pose.beta_rad, free_for, pose.z_m, heave_half_m};
      }
    }
  }
}

bool PoseEvaluator::PairsFreeOnDisk(double radius_rad, PairProofFallback* fallback) {
  if (!last_s3_ok_ || !(radius_rad <= last_tau_)) return false;
  const auto& pairs = checker_->pairs();
  // The pairs the disk leaves go to the fallback after the disk's own proofs, the pair that failed it
  // last first (neighbouring cells tend to fail on the same pair); its first failure decides.
  pairs_left_.clear();
  bool hint_tried = false;
  auto by_fallback = [&](int k) {
    if (!fallback->PairFree(*checker_, k)) {
      fallback_failed_ = k;
      return false;
    }
    return true;
  };
  // The pairs the verdict queried have their free radius at this pose already (a query asked for less
  // would stop no later): any of them short decides at once, before a new query.
  for (int k = 0; k < static_cast<int>(pairs.size()); ++k) {
    if (pair_free_here_[k] >= 0 && pair_free_here_[k] < radius_rad) {
      if (fallback == nullptr) return false;
      if (k != fallback_failed_) {
        pairs_left_.push_back(k);
      } else {
        if (!by_fallback(k)) return false;
        hint_tried = true;
      }
    }
  }
  const double h = last_heave_half_m_;
  for (int k = 0; k < static_cast<int>(pairs.size()); ++k) {
    if (pair_free_here_[k] >= 0) continue;
    FreeDisk& known = pair_free_[k];
    const double da = last_pose_.alpha_rad - known.alpha_rad, db = last_pose_.beta_rad - known.beta_rad;
    const double known_left_rad = known.radius_rad > 0 &&
                                          da * da + db * db < known.radius_rad * known.radius_rad &&
                                          known.CoversHeave(last_pose_.z_m, h)
                                      ? DiskLeftRad(known.radius_rad, da, db, kTiltScaleRad)
                                      : 0.0;
    if (known_left_rad > 0 && known_left_rad >= radius_rad) continue;
    const PairMotion motion(pairs[k], last_rates_, last_heave_rates_, h, options_.clearance_margin_m);
    const double needed_m = motion.NeededM(radius_rad);
    // The body poses of the last verdict are still set (EvaluateS3).
    const double clearance = checker_->ClearanceLowerBound(k, motion.WantedM(radius_rad));
    if (!motion.Exceeds(clearance, needed_m)) {
      if (fallback == nullptr) return false;
      pairs_left_.push_back(k);
      continue;
    }
    const double free_for = motion.FreeForRad(clearance, last_tau_);
    // As in EvaluateS3: with the triangle test, pairs whose spheres overlap are checked at every pose.
    const bool spheres_overlap =
        options_.collision == CollisionBackend::kTriangle && checker_->SphereClearance(k) <= 0;
    if (!spheres_overlap && free_for > known_left_rad) {
      known = FreeDisk{last_pose_.alpha_rad, last_pose_.beta_rad, free_for, last_pose_.z_m, h};
    }
  }
  if (!hint_tried) {
    const auto hint = std::find(pairs_left_.begin(), pairs_left_.end(), fallback_failed_);
    if (hint != pairs_left_.end()) std::iter_swap(pairs_left_.begin(), hint);
  }
  for (const int k : pairs_left_) {
    if (!by_fallback(k)) return false;
  }
  return true;
}

PoseMargins PoseEvaluator::Inspect(double alpha_rad, double beta_rad) {
  PoseMargins m;
  m.s2_centre_m6 = s2_centre_;
  m.singularity_reference = singularity_reference_;
  m.singularity_threshold = options_.singularity_margin;
  m.verdict = Evaluate(alpha_rad, beta_rad, ConstraintLevel::kS3);
  if (!centre_reachable_ || !scratch_.parasitic_ok) return m;
  m.leg_margin_m = SmallestLegMargin(model_, scratch_).margin_m;
  if (!scratch_.reachable) return m;
  const Eigen::Matrix3d J = GainJacobian(model_, scratch_);
  m.s2_m6 = J.determinant();
  m.s2_sigma_min_m2 = margins::SigmaMinLowerBound(J);
  // The singularity margin's measures and whether they hold its threshold, by the verdict's rules.
  for (int i = 0; i < 3; ++i) {
    const double ks = KneeSine(model_, scratch_.legs[i].distance_m);
    if (m.knee_sine_leg < 0 || ks < m.knee_sine_min) {
      m.knee_sine_min = ks;
      m.knee_sine_leg = i;
    }
  }
  if (singularity_reference_.sigma_min_m2 > 0) {
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(J);
    m.s2_measure = svd.singularValues()(2) / singularity_reference_.sigma_min_m2;
    m.s2_measure_lower_bound = m.s2_sigma_min_m2 / singularity_reference_.sigma_min_m2;
  }
  if (options_.singularity_margin > 0) {
    const double leg_scale_m = model_.active_length_m + model_.passive_length_m;
    m.s1_singularity_margin_held =
        SurelyPositive(SmallestKneeMargin(knee_range_, scratch_).margin_m, leg_scale_m);
    m.s2_singularity_margin_held =
        SurelyPositive(m.s2_sigma_min_m2 - sigma_threshold_m2_, std::max(J.norm(), sigma_threshold_m2_));
  }
  // Every joint and pair, with the verdict's rules (the reach of the proofs does not matter here).
  PoseVerdict all = m.verdict;
  all.ok = true;
  all.safe_radius_rad = HUGE_VAL;
  const MotionRates rates = BoundMotionRates(model_, radius_bound_rad_, 1.0, reach_m_, speeds_);
  EvaluateS3({alpha_rad, beta_rad, z_m_}, kMaxStepRad, rates, HeaveMotionRates(model_, 1.0, reach_m_), 0,
             &all, &m);
  return m;
}

}  // namespace internal

PoseEvaluation EvaluatePose(const RobotModel& model, const PlatformPose& pose,
                            const PoseCheckOptions& options, const PlatformSpeedTable* speeds) {
  // A fresh prover on the pose's slice, its rates over the disk of the pose's tilt: the answer depends on
  // the arguments alone. Inspect first (its S3 verdict on an empty cache of pair proofs, as `swz pose`
  // has always reported it), then the S1 and S2 verdicts, which use no pair proofs.
  internal::PoseEvaluator evaluator(model, options, speeds);
  evaluator.SetSlice(pose.z_m);
  evaluator.SetRadiusBound(std::hypot(pose.alpha_rad, pose.beta_rad));
  PoseEvaluation e;
  e.pose = pose;
  e.margins = evaluator.Inspect(pose.alpha_rad, pose.beta_rad);
  e.s1 = evaluator.Evaluate(pose.alpha_rad, pose.beta_rad, ConstraintLevel::kS1);
  e.s2 = evaluator.Evaluate(pose.alpha_rad, pose.beta_rad, ConstraintLevel::kS2);
  e.s3 = e.margins.verdict;
  return e;
}

}  // namespace swz
