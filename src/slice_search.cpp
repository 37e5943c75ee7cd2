#include "swz/slice_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "swz/angles.h"
#include "swz/collision_pairs.h"
#include "swz/error.h"
#include "swz/joint_limits.h"
#include "swz/link_poses.h"
#include "swz/motion_bounds.h"
#include "swz/singularity.h"

namespace swz {
namespace {

constexpr int kCoarseRays = 64;
/// Rays that give the cover method its first radius (the cells find the rest).
constexpr int kCoverFirstRays = 16;
/// A safe step is sought up to this many angular steps at once, and at most kMaxStepRad: the rate bounds
/// are taken over that reach, so a longer reach loosens them.
constexpr double kMaxStepInAngleSteps = 64;
constexpr double kMaxStepRad = DegToRad(8.0);

/// The step (rad) that a margin m survives at a rate bound (margin units per rad). Rule: an unbounded
/// margin (a joint without limits) allows any step, even at an unbounded rate (inf / inf would be NaN);
/// an unbounded rate with a finite margin allows none.
double StepWithin(double margin, double rate) {
  if (margin == HUGE_VAL) return HUGE_VAL;
  return rate < HUGE_VAL ? margin / rate : 0.0;
}

/// Always-on check: a radius, direction or limiting pose that is not finite is a bug, not bad input.
void CheckFinite(const SliceRadius& r, const char* level, double z_m) {
  if (!(std::isfinite(r.radius_rad) && std::isfinite(r.direction_rad) && std::isfinite(r.limiting_pose.alpha_rad) &&
        std::isfinite(r.limiting_pose.beta_rad) && std::isfinite(r.limiting_pose.z_m))) {
    throw std::logic_error(std::string("slice search: non-finite ") + level + " result at z = " +
                           std::to_string(z_m) + " m");
  }
}

/// Which boundary function a march follows: each level includes the ones before it.
enum class Level { kS1, kS2, kS3 };

/// The state of one point on a ray, with the step its margins provably survive.
struct RayPoint {
  bool ok = false;             ///< Valid at the level evaluated.
  bool reachable = false;
  double safe_step_rad = 0;    ///< No failure of the level within this ray distance.
  LimitKind limit = LimitKind::kNone;  ///< Why !ok.
  int leg = -1;
  std::string element;         ///< Pair or joint for kInterference / kJointLimit.
};

/// Evaluates poses along the rays of one slice. Per-slice scratch: a pose solution, body poses and (for
/// S3) an interference checker.
///
/// Safe steps (unit speed in (alpha, beta)): a leg distance margin m holds for m / V (motion_bounds.h).
/// S2: sigma_min(deta/dphi) >= 2 |det| / |J|_F^2, and sigma_min is 1-Lipschitz in the spectral norm, with
/// |dJ/dt|_F <= 2 sqrt(6) (2 V r + sqrt(3) a V / s_knee). S3: a pair's clearance c holds for
/// c / (speed_a + speed_b), a joint margin m for m / (its rate bound).
class RayEvaluator {
 public:
  RayEvaluator(const RobotModel& model, const SliceSearchOptions& options, double z_m, double s2_centre_sign,
               CrossCheckStats* cross_check, const PlatformSpeedTable* speeds)
      : model_(model),
        options_(options),
        z_m_(z_m),
        s2_sign_(s2_centre_sign),
        cross_check_(cross_check),
        speeds_(speeds) {
    if (options.include_s3) {
      checker_ = std::make_unique<InterferenceChecker>(model, options.collision);
      for (int b = 0; b < kNumBodies; ++b) reach_m_[b] = checker_->BodyReach(b);
    }
  }

  /// Sets the radius of the disk (about alpha = beta = 0) that the following poses lie in; the speed
  /// bounds must hold there. Proofs made under a smaller bound are forgotten.
  void SetRadiusBound(double radius_rad) {
    const double bound = std::min(radius_rad + options_.angle_step_rad, kPi);
    if (bound == radius_bound_rad_) return;
    if (bound > radius_bound_rad_ && checker_) pair_free_.assign(checker_->pairs().size(), FreeDisk{});
    radius_bound_rad_ = bound;
    ball_speed_m_ = BoundMotionRates(model_, radius_bound_rad_, 1.0, reach_m_, speeds_).ball_speed_m;
  }

  /// Sets the ray direction for Evaluate(t, level).
  void SetDirection(double omega) {
    cos_omega_ = std::cos(omega);
    sin_omega_ = std::sin(omega);
  }

  /// The pose at parameter t of the current ray.
  RayPoint Evaluate(double t, Level level) { return EvaluateAt(t * cos_omega_, t * sin_omega_, level); }

  /// The pose (alpha, beta, z); safe_step_rad is then the radius of a disk about (alpha, beta) on which
  /// the level provably holds (the bounds are the same in every direction).
  RayPoint EvaluateAt(double alpha_rad, double beta_rad, Level level) {
    ++evaluations_;
    RayPoint point;
    const PlatformPose pose{alpha_rad, beta_rad, z_m_};
    SolvePose(model_, pose, options_.mode, &scratch_,
              level == Level::kS3 ? SolveDetail::kJointAngles : SolveDetail::kPositions);
    if (!scratch_.parasitic_ok) {
      point.limit = LimitKind::kParasitic;
      return point;
    }
    // S1: the legs' distance margins.
    const double l = model_.active_length_m, r = model_.passive_length_m;
    double margin = HUGE_VAL;
    for (int i = 0; i < 3; ++i) {
      const double d = scratch_.legs[i].distance_m;
      const double to_stretched = (l + r) - d, to_folded = d - std::abs(l - r);
      if (to_stretched < margin) {
        margin = to_stretched;
        point.limit = LimitKind::kLegStretched;
        point.leg = i;
      }
      if (to_folded < margin) {
        margin = to_folded;
        point.limit = LimitKind::kLegFolded;
        point.leg = i;
      }
    }
    point.reachable = scratch_.reachable;
    if (!point.reachable) return point;
    point.limit = LimitKind::kNone;
    point.leg = -1;
    const double s1_step = margin / ball_speed_m_;
    point.safe_step_rad = s1_step;
    point.ok = true;
    if (level == Level::kS1) return point;

    // Over the candidate step the leg distances stay within +-V tau, so every knee sine is at least the
    // smaller of its values at the ends of that interval (it is concave in the knee angle, which grows
    // with the distance).
    const double tau = std::min({kMaxStepInAngleSteps * options_.angle_step_rad, kMaxStepRad, 0.5 * s1_step});
    double knee_sine = HUGE_VAL;
    for (int i = 0; i < 3; ++i) {
      const double d = scratch_.legs[i].distance_m;
      knee_sine = std::min({knee_sine, KneeSine(model_, d - ball_speed_m_ * tau),
                            KneeSine(model_, d + ball_speed_m_ * tau)});
    }
    const MotionRates rates = BoundMotionRates(model_, radius_bound_rad_, knee_sine, reach_m_, speeds_);

    // S2: the sign of det(deta/dphi) and the regularity margin.
    const Eigen::Matrix3d J = GainJacobian(model_, scratch_);
    const double det = J.determinant();
    if (!(det * s2_sign_ > 0)) {
      point.ok = false;
      point.limit = LimitKind::kGainSign;
      return point;
    }
    // sigma_min(J) from the eigenvalues of J^T J (closed form for 3 x 3), floored by 2 |det| / |J|_F^2.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(J.transpose() * J, Eigen::EigenvaluesOnly);
    // Rule: a zero Jacobian (only where det = 0, refused above) would make the floor 0/0; it counts as 0.
    const double j_norm_sq = J.squaredNorm();
    const double sigma_min = std::max(j_norm_sq > 0 ? 2 * std::abs(det) / j_norm_sq : 0.0,
                                      0.999 * std::sqrt(std::max(0.0, eigen.eigenvalues()[0])));
    const double a = model_.platform_radius_m, V = rates.ball_speed_m;
    const double jacobian_rate =
        knee_sine > 0 ? 2 * std::sqrt(6.0) * (2 * V * r + std::sqrt(3.0) * a * V / knee_sine) : HUGE_VAL;
    if (level == Level::kS2) {
      point.safe_step_rad = std::min({s1_step, tau, sigma_min / jacobian_rate});
      return point;
    }
    // S3 is searched inside the disk already proven to keep S2's sign (r_S3 <= r_S2): the sign is still
    // tested at every pose, but S2's margin does not shorten S3's steps.
    point.safe_step_rad = std::min(s1_step, tau);
    EvaluateS3(pose, tau, rates, &point);
    return point;
  }

  long long evaluations() const { return evaluations_; }

 private:
  void EvaluateS3(const PlatformPose& pose, double tau, const MotionRates& rates, RayPoint* point) {
    const auto X_B_Body = BodyPoses(model_, scratch_);
    // Joint limits.
    if (options_.joint_limits) {
      const auto joints = JointLimitStates(model_, scratch_, X_B_Body);
      for (const JointLimitState& j : joints) {
        if (j.margin_rad < 0) {
          point->ok = false;
          point->limit = LimitKind::kJointLimit;
          point->leg = j.leg;
          point->element = *j.name;
          return;
        }
        const double rate = j.kind == JointKind::kActive    ? rates.theta_rate
                            : j.kind == JointKind::kPassive ? rates.theta_rate + rates.phi_rate
                                                            : rates.phi_rate + rates.angular_speed;
        point->safe_step_rad = std::min(point->safe_step_rad, StepWithin(j.margin_rad, rate));
      }
    }
    // Interference over the collision list.
    checker_->SetBodyPoses(X_B_Body);
    if (cross_check_) ++cross_check_->poses;
    const bool check_all_overlapping = options_.collision != CollisionBackend::kFcl;
    const auto& pairs = checker_->pairs();
    for (int k = 0; k < static_cast<int>(pairs.size()); ++k) {
      // A pair proven free on a disk of poses that contains this one needs no query.
      FreeDisk& known = pair_free_[k];
      const double da = pose.alpha_rad - known.alpha_rad, db = pose.beta_rad - known.beta_rad;
      const double d_sq = da * da + db * db;
      if (known.radius_rad > 0 && d_sq < known.radius_rad * known.radius_rad) {
        point->safe_step_rad = std::min(point->safe_step_rad, known.radius_rad - std::sqrt(d_sq));
        continue;
      }
      const double speed = rates.body_speed_m[pairs[k].body_a] + rates.body_speed_m[pairs[k].body_b];
      const double clearance = checker_->ClearanceLowerBound(k, speed * tau);
      const bool spheres_overlap = check_all_overlapping && checker_->SphereClearance(k) <= 0;
      if (clearance <= 0 || spheres_overlap) {
        const PairVerdict v = checker_->Check(k);
        if (cross_check_ && v.fcl_checked && v.triangle_checked) {
          ++cross_check_->pair_checks;
          if (v.disagree()) {
            cross_check_->disagreements.push_back({pose, ShapePairName(model_, pairs[k]),
                                                   checker_->SignedDistance(k), v.fcl_interferes,
                                                   v.triangle_interferes, v.contained});
          } else {
            ++cross_check_->agreements;
          }
        }
        if (v.interferes) {
          point->ok = false;
          point->limit = LimitKind::kInterference;
          point->element = ShapePairName(model_, pairs[k]);
          return;
        }
      }
      if (clearance <= 0) {
        point->safe_step_rad = 0;
      } else {
        // The rates hold within tau of this pose; there the clearance survives clearance / speed.
        const double free_for = speed > 0 ? std::min(clearance / speed, tau) : tau;
        point->safe_step_rad = std::min(point->safe_step_rad, free_for);
        if (!spheres_overlap) known = FreeDisk{pose.alpha_rad, pose.beta_rad, free_for};
      }
    }
  }

  /// A disk of poses (in alpha, beta) on which a pair is proven free.
  struct FreeDisk {
    double alpha_rad = 0, beta_rad = 0, radius_rad = -1;
  };
  std::vector<FreeDisk> pair_free_;

  const RobotModel& model_;
  const SliceSearchOptions& options_;
  double z_m_;
  double s2_sign_;
  CrossCheckStats* cross_check_;
  const PlatformSpeedTable* speeds_;
  std::unique_ptr<InterferenceChecker> checker_;
  std::array<double, kNumBodies> reach_m_{};
  double radius_bound_rad_ = -1;
  double ball_speed_m_ = HUGE_VAL;
  double cos_omega_ = 1, sin_omega_ = 0;
  PoseSolution scratch_;
  long long evaluations_ = 0;
};

/// Result of one ray: the first failure (infinite when none before the limit).
struct RayOutcome {
  double safe_rad = HUGE_VAL, fail_rad = HUGE_VAL;
  RayPoint failure;
};

class SliceSearcher {
 public:
  explicit SliceSearcher(const SliceSearchOptions& options, RayEvaluator* evaluator)
      : options_(options), evaluator_(evaluator) {}

  /// Marches along ray `omega` up to `limit_rad` at `level`. Steps are the guaranteed-safe steps of the
  /// margins, but never less than the angular step (the stated resolution); the first failing bracket is
  /// bisected.
  RayOutcome March(double omega, double limit_rad, Level level) {
    RayOutcome out;
    if (!(limit_rad > 0)) return out;
    evaluator_->SetRadiusBound(limit_rad);
    evaluator_->SetDirection(omega);
    double t = 0;
    RayPoint here = evaluator_->Evaluate(0, level);
    while (t < limit_rad) {
      const double t_next = std::min(t + std::max(here.safe_step_rad, options_.angle_step_rad), limit_rad);
      const RayPoint next = evaluator_->Evaluate(t_next, level);
      if (!next.ok) {
        double t_ok = t, t_fail = t_next;
        while (t_fail - t_ok > options_.bisection_tolerance_rad) {
          const double mid = 0.5 * (t_ok + t_fail);
          (evaluator_->Evaluate(mid, level).ok ? t_ok : t_fail) = mid;
        }
        out.safe_rad = t_ok;
        out.fail_rad = t_fail;
        out.failure = evaluator_->Evaluate(t_fail, level);
        return out;
      }
      t = t_next;
      here = next;
    }
    return out;
  }

 private:
  const SliceSearchOptions& options_;
  RayEvaluator* evaluator_;
};

void Record(double omega, const RayOutcome& o, double z_m, SliceRadius* r) {
  if (o.safe_rad < r->radius_rad) {
    r->radius_rad = o.safe_rad;
    r->direction_rad = omega;
    r->limiting_pose = PlatformPose{o.fail_rad * std::cos(omega), o.fail_rad * std::sin(omega), z_m};
    r->limit = o.failure.limit;
    r->limiting_leg = o.failure.leg;
    r->limiting_element = o.failure.element;
  }
}

/// Rays for one radius: a coarse pass of kCoarseRays, then refined to N = kCoarseRays * m rays with
/// 2 pi r / N <= the angular step at the radius r found. Returns the number of rays marched.
int SearchRadiusByRays(SliceSearcher& searcher, Level level, double step_rad, double z_m, SliceRadius* radius) {
  auto run_ray = [&](double omega) { Record(omega, searcher.March(omega, radius->radius_rad, level), z_m, radius); };
  for (int j = 0; j < kCoarseRays; ++j) run_ray(2 * kPi * j / kCoarseRays);
  const int per_coarse =
      std::max(1, static_cast<int>(std::ceil(2 * kPi * radius->radius_rad / (kCoarseRays * step_rad))));
  const int rays = kCoarseRays * per_coarse;
  for (int j = 0; j < rays; ++j) {
    if (j % per_coarse != 0) run_ray(2 * kPi * j / rays);
  }
  return rays;
}

/// The coarse rays, then a covering of the disk by polar cells (see SearchMethod::kCover). Returns the
/// number of rays marched.
int SearchRadiusByCover(SliceSearcher& searcher, RayEvaluator& evaluator, Level level, double step_rad,
                        double z_m, SliceRadius* radius) {
  int rays = 0;
  for (int j = 0; j < kCoverFirstRays; ++j, ++rays) {
    const double omega = 2 * kPi * j / kCoverFirstRays;
    Record(omega, searcher.March(omega, radius->radius_rad, level), z_m, radius);
  }
  // A polar cell [t0, t1] x [w0, w1], with the unit directions of its two sides (no trigonometry in the
  // loop: a side's bisector is the normalised sum of the sides' directions, sectors being under pi wide).
  struct Cell {
    double t0, t1, w0, w1;           // radii and directions, rad
    Eigen::Vector2d u0, u1;          // (cos w, sin w) of w0 and w1
  };
  auto direction = [](double w) { return Eigen::Vector2d(std::cos(w), std::sin(w)); };
  std::vector<Cell> stack;
  for (int j = kCoarseRays - 1; j >= 0; --j) {
    const double w0 = 2 * kPi * j / kCoarseRays, w1 = 2 * kPi * (j + 1) / kCoarseRays;
    stack.push_back({0, radius->radius_rad, w0, w1, direction(w0), direction(w1)});
  }
  while (!stack.empty()) {
    const Cell cell = stack.back();
    stack.pop_back();
    const double r_max = radius->radius_rad;
    if (cell.t0 >= r_max) continue;
    const double t1 = std::min(cell.t1, r_max);
    const double tc = 0.5 * (cell.t0 + t1), wc = 0.5 * (cell.w0 + cell.w1);
    const Eigen::Vector2d uc = (cell.u0 + cell.u1).normalized();
    const Eigen::Vector2d c = tc * uc;
    evaluator.SetRadiusBound(r_max);
    const RayPoint centre = evaluator.EvaluateAt(c.x(), c.y(), level);
    if (!centre.ok) {
      // A failure inside the disk: the first one on its ray sets the new radius; look at the cell again.
      const double before = radius->radius_rad;
      Record(wc, searcher.March(wc, tc, level), z_m, radius);
      ++rays;
      if (radius->radius_rad < before) stack.push_back(cell);
      continue;
    }
    double circumradius_sq = 0;
    for (double t : {cell.t0, t1}) {
      for (const Eigen::Vector2d* u : {&cell.u0, &cell.u1}) {
        circumradius_sq = std::max(circumradius_sq, (t * *u - c).squaredNorm());
      }
    }
    if (centre.safe_step_rad * centre.safe_step_rad >= circumradius_sq) continue;  // proven safe
    const double radial = t1 - cell.t0, arc = t1 * (cell.w1 - cell.w0);
    if (radial <= step_rad && arc <= step_rad) continue;  // resolution reached: the centre was verified
    if (radial >= arc) {
      const double tm = 0.5 * (cell.t0 + t1);
      stack.push_back({tm, t1, cell.w0, cell.w1, cell.u0, cell.u1});
      stack.push_back({cell.t0, tm, cell.w0, cell.w1, cell.u0, cell.u1});
    } else {
      stack.push_back({cell.t0, t1, wc, cell.w1, uc, cell.u1});
      stack.push_back({cell.t0, t1, cell.w0, wc, cell.u0, uc});
    }
  }
  return rays;
}

/// The paper's scan: rings t_k = k step (k = 1, 2, ...) of ceil(2 pi k) points each; the first ring with a
/// failing point ends the disk at t_{k-1}. Returns the number of rings scanned.
int SearchRadiusByScan(RayEvaluator& evaluator, Level level, double step_rad, double z_m, SliceRadius* radius) {
  const double cap = radius->radius_rad;
  evaluator.SetRadiusBound(cap);
  int k = 1;
  for (; k * step_rad <= cap * (1 + 1e-12); ++k) {
    const double t = k * step_rad;
    const int n = std::max(1, static_cast<int>(std::ceil(2 * kPi * k)));
    for (int j = 0; j < n; ++j) {
      const double w = 2 * kPi * j / n;
      const RayPoint p = evaluator.EvaluateAt(t * std::cos(w), t * std::sin(w), level);
      if (!p.ok) {
        radius->radius_rad = (k - 1) * step_rad;
        radius->direction_rad = w;
        radius->limiting_pose = PlatformPose{t * std::cos(w), t * std::sin(w), z_m};
        radius->limit = p.limit;
        radius->limiting_leg = p.leg;
        radius->limiting_element = p.element;
        return k;
      }
    }
  }
  return k - 1;
}

int SearchRadius(SliceSearcher& searcher, RayEvaluator& evaluator, Level level, const SliceSearchOptions& options,
                 double z_m, SliceRadius* radius) {
  switch (options.method) {
    case SearchMethod::kCover:
      return SearchRadiusByCover(searcher, evaluator, level, options.angle_step_rad, z_m, radius);
    case SearchMethod::kRays: return SearchRadiusByRays(searcher, level, options.angle_step_rad, z_m, radius);
    case SearchMethod::kScan: return SearchRadiusByScan(evaluator, level, options.angle_step_rad, z_m, radius);
  }
  return 0;
}

/// A radius of 0 because the centre itself fails.
SliceRadius CentreFailure(const RayPoint& centre, const PlatformPose& pose) {
  SliceRadius r;
  r.radius_rad = 0;
  r.limit = centre.limit;
  r.limiting_leg = centre.leg;
  r.limiting_element = centre.element;
  r.limiting_pose = pose;
  return r;
}

}  // namespace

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
  }
  return "unknown";
}

SliceResult SearchSlice(const RobotModel& model, double z_m, const SliceSearchOptions& options,
                        const PlatformSpeedTable* speeds) {
  SliceResult result;
  result.z_m = z_m;
  const PlatformPose centre_pose{0, 0, z_m};
  const PoseSolution centre = SolvePose(model, centre_pose, options.mode);
  result.pose_evaluations = 1;
  result.centre_reachable = centre.reachable;
  if (!centre.reachable) {
    for (SliceRadius* r : {&result.s1, &result.s2, &result.s3}) {
      *r = SliceRadius{};
      r->limit = LimitKind::kCentreUnreachable;
      for (int i = 0; i < 3; ++i) {
        if (centre.legs[i].reach != LegReach::kOk) {
          r->limiting_leg = i;
          break;
        }
      }
      r->limiting_pose = centre_pose;
    }
    return result;
  }
  result.s2_at_centre = GainSingularity(model, centre);
  const double s2_sign = result.s2_at_centre > 0 ? 1.0 : (result.s2_at_centre < 0 ? -1.0 : 0.0);
  const bool cross_check = options.include_s3 && options.collision == CollisionBackend::kBoth;
  RayEvaluator evaluator(model, options, z_m, s2_sign, cross_check ? &result.cross_check : nullptr, speeds);
  SliceSearcher searcher(options, &evaluator);

  result.s1.radius_rad = options.max_radius_rad;
  result.s1_rays = SearchRadius(searcher, evaluator, Level::kS1, options, z_m, &result.s1);
  if (s2_sign == 0) {
    result.s2 = SliceRadius{};
    result.s2.limit = LimitKind::kCentreSingular;
    result.s2.limiting_pose = centre_pose;
    result.s3 = result.s2;
  } else {
    // Each level holds only where the previous one does: r_S3 <= r_S2 <= r_S1. Search no further.
    result.s2.radius_rad = result.s1.radius_rad;
    result.s2_rays = SearchRadius(searcher, evaluator, Level::kS2, options, z_m, &result.s2);
    if (result.s2.limit == LimitKind::kNone) result.s2 = result.s1;
    if (options.include_s3) {
      evaluator.SetRadiusBound(0);
      const RayPoint at_centre = evaluator.EvaluateAt(0, 0, Level::kS3);
      if (!at_centre.ok) {
        result.s3 = CentreFailure(at_centre, centre_pose);
      } else {
        result.s3.radius_rad = result.s2.radius_rad;
        result.s3_rays = SearchRadius(searcher, evaluator, Level::kS3, options, z_m, &result.s3);
        if (result.s3.limit == LimitKind::kNone) result.s3 = result.s2;
      }
    }
  }
  result.pose_evaluations += evaluator.evaluations();
  CheckFinite(result.s1, "r_s1", z_m);
  CheckFinite(result.s2, "r_s2", z_m);
  CheckFinite(result.s3, "r_s3", z_m);
  return result;
}

}  // namespace swz
