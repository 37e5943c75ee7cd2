#include "swz/slice_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "swz/angles.h"
#include "swz/singularity.h"

namespace swz {
namespace {

constexpr int kCoarseRays = 64;
constexpr double kYawTableStepRad = DegToRad(1.0);
constexpr int kYawTableSize = 181;  // 0 .. 180 deg

std::array<double, kYawTableSize> BuildYawRateTable() {
  // max |grad gamma| over the disk of radius k deg, by central differences on a polar grid.
  std::array<double, kYawTableSize> table{};
  const int rays = 720;
  const double h = 1e-6;
  double running_max = 0;
  for (int k = 1; k < kYawTableSize; ++k) {
    const int radial_samples = 8;
    for (int j = 1; j <= radial_samples; ++j) {
      const double t = (k - 1 + static_cast<double>(j) / radial_samples) * kYawTableStepRad;
      for (int w = 0; w < rays; ++w) {
        const double omega = 2 * kPi * w / rays;
        const double a = t * std::cos(omega), b = t * std::sin(omega);
        if (std::cos(a + h) + std::cos(b + h) <= 0 || std::cos(a + h) + std::cos(b - h) <= 0 ||
            std::cos(a - h) + std::cos(b + h) <= 0 || std::cos(a - h) + std::cos(b - h) <= 0) {
          running_max = HUGE_VAL;
          continue;
        }
        const double ga = (ParasiticYaw(a + h, b) - ParasiticYaw(a - h, b)) / (2 * h);
        const double gb = (ParasiticYaw(a, b + h) - ParasiticYaw(a, b - h)) / (2 * h);
        running_max = std::max(running_max, std::hypot(ga, gb));
      }
    }
    table[k] = 1.1 * running_max;
  }
  return table;
}

/// The state of one point on a ray, with the safe steps its margins allow.
struct RayPoint {
  bool reachable = false;
  bool s2_ok = false;           ///< reachable and S2 has the centre's sign.
  double leg_margin_m = 0;      ///< min over legs of the distance of |p_i - b_i| to |l-r| and l+r.
  double s1_safe_step_rad = 0;  ///< No leg leaves its range within this ray distance.
  double s2_safe_step_rad = 0;  ///< deta/dphi stays regular (so S2 keeps its sign) within this distance.
  LimitKind s1_limit = LimitKind::kNone;
  int s1_leg = -1;
};

/// Evaluates poses along the rays of one slice and bounds how far each margin is guaranteed to hold.
///
/// Bounds (unit speed in (alpha, beta), angles in rad): the platform's angular velocity is at most
/// 1 + G (G = ParasiticYawRateBound), so a ball centre moves at most V = 3 |s| (1 + G) m/rad (|s| its
/// distance from the platform origin; the parasitic translation contributes 2 |s| (1 + G)). Hence a leg
/// distance margin m holds for m / V. For S2: sigma_min(deta/dphi) >= 2 |det| / |J|_F^2, and sigma_min is
/// 1-Lipschitz in the spectral norm, with |dJ/dt|_F <= 2 sqrt(6) (2 V r + sqrt(3) a V / s_knee), where
/// s_knee >= |sin(phi_i - theta_i)| lower-bounds the knee sines over the step (from the leg distances).
class RayEvaluator {
 public:
  RayEvaluator(const RobotModel& model, const SliceSearchOptions& options, double z_m, double s2_centre_sign)
      : model_(model), options_(options), z_m_(z_m), s2_sign_(s2_centre_sign) {
    socket_radius_m_ = std::hypot(model.platform_radius_m, model.platform_ball_height_m);
  }

  /// Sets the furthest ray parameter the bounds must hold to.
  void SetReach(double t_max_rad) {
    speed_bound_m_ = 3 * socket_radius_m_ *
                     (1 + ParasiticYawRateBound(std::min(t_max_rad + options_.angle_step_rad, kPi)));
  }

  /// Sets the ray direction omega for the following evaluations.
  void SetDirection(double omega) {
    cos_omega_ = std::cos(omega);
    sin_omega_ = std::sin(omega);
  }

  /// The pose at ray parameter t (rad) on the current ray.
  RayPoint Evaluate(double t, bool need_s2) {
    ++evaluations_;
    RayPoint point;
    SolvePose(model_, PlatformPose{t * cos_omega_, t * sin_omega_, z_m_}, options_.mode, &scratch_,
              SolveDetail::kPositions);
    if (!scratch_.parasitic_ok) {
      point.leg_margin_m = -1;
      point.s1_limit = LimitKind::kParasitic;
      return point;
    }
    const double l = model_.active_length_m, r = model_.passive_length_m;
    double margin = HUGE_VAL;
    for (int i = 0; i < 3; ++i) {
      const double d = scratch_.legs[i].distance_m;
      const double to_stretched = (l + r) - d, to_folded = d - std::abs(l - r);
      if (to_stretched < margin) {
        margin = to_stretched;
        point.s1_limit = LimitKind::kLegStretched;
        point.s1_leg = i;
      }
      if (to_folded < margin) {
        margin = to_folded;
        point.s1_limit = LimitKind::kLegFolded;
        point.s1_leg = i;
      }
    }
    point.leg_margin_m = margin;
    point.reachable = scratch_.reachable;
    if (!point.reachable) return point;
    point.s1_safe_step_rad = margin / speed_bound_m_;
    if (need_s2) {
      const Eigen::Matrix3d J = GainJacobian(model_, scratch_);
      const double det = J.determinant();
      point.s2_ok = det * s2_sign_ > 0;
      if (point.s2_ok) point.s2_safe_step_rad = GainSafeStep(J, det, point.s1_safe_step_rad);
    }
    return point;
  }

  long long evaluations() const { return evaluations_; }

 private:
  /// |sin| of the knee angle of a leg at distance d (law of cosines), 0 outside [|l-r|, l+r].
  double KneeSine(double d) const {
    const double l = model_.active_length_m, r = model_.passive_length_m;
    const double c = (l * l + r * r - d * d) / (2 * l * r);
    return c >= 1 || c <= -1 ? 0.0 : std::sqrt(1 - c * c);
  }

  double GainSafeStep(const Eigen::Matrix3d& J, double det, double s1_step) const {
    const double sigma_min = 2 * std::abs(det) / J.squaredNorm();
    // Candidate step: within half the S1 step, so every leg distance stays in range and the knee sine
    // (concave in the knee angle, which grows with d) is smallest at an end of the distance interval.
    const double tau = std::min(32 * options_.angle_step_rad, 0.5 * s1_step);
    const double spread = speed_bound_m_ * tau;
    double knee_sine = HUGE_VAL;
    for (int i = 0; i < 3; ++i) {
      const double d = scratch_.legs[i].distance_m;
      knee_sine = std::min({knee_sine, KneeSine(d - spread), KneeSine(d + spread)});
    }
    if (!(knee_sine > 0)) return 0;
    const double a = model_.platform_radius_m, r = model_.passive_length_m, V = speed_bound_m_;
    const double jacobian_rate = 2 * std::sqrt(6.0) * (2 * V * r + std::sqrt(3.0) * a * V / knee_sine);
    return std::min(tau, sigma_min / jacobian_rate);
  }

  const RobotModel& model_;
  const SliceSearchOptions& options_;
  double z_m_;
  double s2_sign_;
  double socket_radius_m_ = 0;
  double speed_bound_m_ = HUGE_VAL;
  double cos_omega_ = 1, sin_omega_ = 0;
  PoseSolution scratch_;
  long long evaluations_ = 0;
};

/// Result of one ray: first-failure radii (infinity when none before the limit).
struct RayOutcome {
  double safe_rad = HUGE_VAL, fail_rad = HUGE_VAL;
  LimitKind limit = LimitKind::kNone;
  int leg = -1;
};

class SliceSearcher {
 public:
  SliceSearcher(const RobotModel& model, const SliceSearchOptions& options, double z_m, double s2_sign)
      : options_(options), evaluator_(model, options, z_m, s2_sign) {}

  /// Marches along ray `omega` up to `limit_rad`: for S1 (reachability) when `s2` is false, else for S2
  /// (reachable and the centre's sign of S2). Steps are the guaranteed-safe steps of the margins, but never
  /// less than the angular step (the stated resolution); the first failing bracket is bisected.
  RayOutcome March(double omega, double limit_rad, bool s2) {
    RayOutcome out;
    if (!(limit_rad > 0)) return out;
    evaluator_.SetReach(limit_rad);
    evaluator_.SetDirection(omega);
    double t = 0;
    RayPoint here = evaluator_.Evaluate(0, s2);
    while (t < limit_rad) {
      const double safe = s2 ? std::min(here.s1_safe_step_rad, here.s2_safe_step_rad) : here.s1_safe_step_rad;
      const double t_next = std::min(t + std::max(safe, options_.angle_step_rad), limit_rad);
      const RayPoint next = evaluator_.Evaluate(t_next, s2);
      if (!(s2 ? next.s2_ok : next.reachable)) {
        Refine(t, t_next, s2, &out.safe_rad, &out.fail_rad);
        const RayPoint at_fail = evaluator_.Evaluate(out.fail_rad, s2);
        if (s2 && at_fail.reachable) {
          out.limit = LimitKind::kGainSign;
        } else {
          out.limit = at_fail.s1_limit;
          out.leg = at_fail.s1_leg;
        }
        return out;
      }
      t = t_next;
      here = next;
    }
    return out;
  }

  long long evaluations() const { return evaluator_.evaluations(); }

 private:
  /// Bisection on [t_ok, t_fail] for the predicate (S1: reachable; S2: s2_ok).
  void Refine(double t_ok, double t_fail, bool s2, double* safe, double* fail) {
    while (t_fail - t_ok > options_.bisection_tolerance_rad) {
      const double mid = 0.5 * (t_ok + t_fail);
      const RayPoint p = evaluator_.Evaluate(mid, s2);
      (s2 ? p.s2_ok : p.reachable) ? t_ok = mid : t_fail = mid;
    }
    *safe = t_ok;
    *fail = t_fail;
  }

  const SliceSearchOptions& options_;
  RayEvaluator evaluator_;
};

void Record(double omega, const RayOutcome& o, double z_m, SliceRadius* r) {
  if (o.safe_rad < r->radius_rad) {
    r->radius_rad = o.safe_rad;
    r->direction_rad = omega;
    r->limiting_pose = PlatformPose{o.fail_rad * std::cos(omega), o.fail_rad * std::sin(omega), z_m};
    r->limit = o.limit;
    r->limiting_leg = o.leg;
  }
}

/// Rays for one radius: a coarse pass of kCoarseRays, then refined to N = kCoarseRays * m rays with
/// 2 pi r / N <= the angular step at the radius r found. Returns N.
int SearchRadius(SliceSearcher& searcher, bool s2, double step_rad, double z_m, SliceRadius* radius) {
  auto run_ray = [&](double omega) { Record(omega, searcher.March(omega, radius->radius_rad, s2), z_m, radius); };
  for (int j = 0; j < kCoarseRays; ++j) run_ray(2 * kPi * j / kCoarseRays);
  const int per_coarse =
      std::max(1, static_cast<int>(std::ceil(2 * kPi * radius->radius_rad / (kCoarseRays * step_rad))));
  const int rays = kCoarseRays * per_coarse;
  for (int j = 0; j < rays; ++j) {
    if (j % per_coarse != 0) run_ray(2 * kPi * j / rays);
  }
  return rays;
}

}  // namespace

const char* LimitKindName(LimitKind kind) {
  switch (kind) {
    case LimitKind::kNone: return "search_cap";
    case LimitKind::kCentreUnreachable: return "centre_unreachable";
    case LimitKind::kLegStretched: return "leg_stretched";
    case LimitKind::kLegFolded: return "leg_folded";
    case LimitKind::kParasitic: return "parametrisation_limit";
    case LimitKind::kGainSign: return "s2_sign_change";
    case LimitKind::kCentreSingular: return "centre_singular";
  }
  return "unknown";
}

double ParasiticYawRateBound(double radius_rad) {
  static const std::array<double, kYawTableSize> table = BuildYawRateTable();
  const double k = std::ceil(std::max(radius_rad, 0.0) / kYawTableStepRad);
  if (!(k < kYawTableSize)) return HUGE_VAL;
  return table[static_cast<int>(k)];
}

SliceResult SearchSlice(const RobotModel& model, double z_m, const SliceSearchOptions& options) {
  SliceResult result;
  result.z_m = z_m;
  const PoseSolution centre = SolvePose(model, PlatformPose{0, 0, z_m}, options.mode);
  result.pose_evaluations = 1;
  result.centre_reachable = centre.reachable;
  if (!centre.reachable) {
    for (SliceRadius* r : {&result.s1, &result.s2}) {
      *r = SliceRadius{};
      r->limit = LimitKind::kCentreUnreachable;
      for (int i = 0; i < 3; ++i) {
        if (centre.legs[i].reach != LegReach::kOk) {
          r->limiting_leg = i;
          break;
        }
      }
      r->limiting_pose = centre.pose;
    }
    return result;
  }
  result.s2_at_centre = GainSingularity(model, centre);
  const double s2_sign = result.s2_at_centre > 0 ? 1.0 : (result.s2_at_centre < 0 ? -1.0 : 0.0);

  SliceSearcher searcher(model, options, z_m, s2_sign);
  result.s1.radius_rad = options.max_radius_rad;
  result.s1_rays = SearchRadius(searcher, false, options.angle_step_rad, z_m, &result.s1);
  if (s2_sign == 0) {
    result.s2.radius_rad = 0;
    result.s2.limit = LimitKind::kCentreSingular;
    result.s2.limiting_pose = centre.pose;
  } else {
    // S2 holds only where the pose is reachable, so r_S2 <= r_S1: search no further.
    result.s2.radius_rad = result.s1.radius_rad;
    result.s2_rays = SearchRadius(searcher, true, options.angle_step_rad, z_m, &result.s2);
    if (result.s2.limit == LimitKind::kNone && result.s1.limit != LimitKind::kNone) result.s2 = result.s1;
  }
  result.pose_evaluations += searcher.evaluations();
  return result;
}

}  // namespace swz
