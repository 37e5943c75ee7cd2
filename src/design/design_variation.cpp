// SPDX-License-Identifier: BSD-3-Clause
// Design variation: the rules are stated in include/swz/design_variation.h and docs/sweeps.md; keep the
// three in step.
#include "swz/design_variation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "swz/angles.h"
#include "swz/joint_limits.h"
#include "swz/link_poses.h"
#include "swz/triangle_mesh.h"
#include "swz/urdf_loader.h"

namespace swz {
namespace {

constexpr double kAxisTolM = 1e-3;          ///< A shape "on the central axis" / "reaching it".
constexpr double kSectorHalfRad = kPi / 3;  ///< A leg's shapes lie within 60 deg of its azimuth.
constexpr double kAlignedTol = 1e-9;        ///< |cos| of an edge "parallel" to a direction.

std::string Num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

std::string ShapeName(const CollisionShape& s) {
  return "link '" + s.link_name + "' collision " + std::to_string(s.index_in_link);
}

/// The mesh with every vertex v (shape frame) replaced by f(v). Precondition: s.mesh.
template <typename Map>
std::shared_ptr<const TriangleMesh> MapVertices(const CollisionShape& s, const Map& f) {
  std::vector<Eigen::Vector3d> vertices;
  vertices.reserve(s.mesh->vertices_S.size());
  for (const Eigen::Vector3d& v : s.mesh->vertices_S) vertices.push_back(f(v));
  return MakeTriangleMesh(std::move(vertices), s.mesh->triangles, s.mesh->source_path);
}

/// Largest value of u . x over the shape's points x (body frame); for a mesh without triangles, its
/// origin's.
double Support(const CollisionShape& s, const Eigen::Vector3d& u) {
  const Eigen::Matrix3d& R = s.X_BodyShape.linear();
  const double centre = u.dot(s.X_BodyShape.translation());
  switch (s.type) {
    case CollisionShape::Type::kBox: {
      double extent = 0;
      for (int j = 0; j < 3; ++j) extent += 0.5 * s.box_size_m[j] * std::abs(R.col(j).dot(u));
      return centre + extent;
    }
    case CollisionShape::Type::kCylinder: {
      const double c = std::abs(R.col(2).dot(u));
      return centre + 0.5 * s.length_m * c + s.radius_m * std::sqrt(std::max(0.0, 1 - c * c));
    }
    case CollisionShape::Type::kSphere: return centre + s.radius_m;
    case CollisionShape::Type::kMesh: {
      if (!s.mesh || s.mesh->vertices_S.empty()) return centre;
      const Eigen::Vector3d u_S = R.transpose() * u;
      double best = -HUGE_VAL;
      for (const Eigen::Vector3d& v : s.mesh->vertices_S) best = std::max(best, u_S.dot(v));
      return centre + best;
    }
  }
  return centre;
}

/// The leg whose sector holds the shape's centre (body frame, central axis = Z), or -1.
int LegOfShape(const RobotModel& model, const CollisionShape& s) {
  const Eigen::Vector3d p = s.X_BodyShape.translation();
  if (!(std::hypot(p.x(), p.y()) > kAxisTolM)) return -1;
  const double azimuth = std::atan2(p.y(), p.x());
  int best = -1;
  double best_gap = kSectorHalfRad;
  for (int i = 0; i < 3; ++i) {
    const double gap = std::abs(std::remainder(azimuth - model.legs[i].azimuth_rad(), 2 * kPi));
    if (gap < best_gap) {
      best_gap = gap;
      best = i;
    }
  }
  return best;
}

/// Moves leg i's shapes of a base or platform body radially by delta_m (rule in the header).
bool ShiftRadially(const RobotModel& model, double delta_m, BodyModel* body, DesignError* error) {
  for (CollisionShape& s : body->shapes) {
    const int leg = LegOfShape(model, s);
    if (leg < 0) continue;
    const Eigen::Vector3d u = model.legs[leg].radial_B();
    const Eigen::Matrix3d& R = s.X_BodyShape.linear();
    const bool reaches_axis = -Support(s, -u) <= kAxisTolM;
    double* stretched = nullptr;
    if (reaches_axis && s.type == CollisionShape::Type::kBox) {
      for (int j = 0; j < 3; ++j) {
        if (std::abs(std::abs(R.col(j).dot(u)) - 1) < kAlignedTol) stretched = &s.box_size_m[j];
      }
    } else if (reaches_axis && s.type == CollisionShape::Type::kCylinder &&
               std::abs(std::abs(R.col(2).dot(u)) - 1) < kAlignedTol) {
      stretched = &s.length_m;
    } else if (reaches_axis && s.type == CollisionShape::Type::kMesh && s.mesh) {
      // Stretched along u about its inner end: rho -> rho_in + (rho - rho_in) (length + delta) / length.
      const double inner = -Support(s, -u), length = Support(s, u) - inner;
      if (!(length + delta_m > 0)) {
        error->reason = ShapeName(s) + " of body '" + body->name + "' would have a non-positive length (" +
                        Num(length + delta_m) + " m) along the leg's radial direction";
        return false;
      }
      const Eigen::Isometry3d X = s.X_BodyShape, X_inv = X.inverse();
      s.mesh = MapVertices(s, [&](const Eigen::Vector3d& v) {
        const Eigen::Vector3d p = X * v;
        return Eigen::Vector3d(X_inv * (p + (u.dot(p) - inner) * (delta_m / length) * u));
      });
      continue;
    }
    if (stretched) {
      *stretched += delta_m;
      if (!(*stretched > 0)) {
        error->reason = ShapeName(s) + " of body '" + body->name + "' would have a non-positive length (" +
                        Num(*stretched) + " m) along the leg's radial direction";
        return false;
      }
      s.X_BodyShape.translation() += 0.5 * delta_m * u;
    } else {
      s.X_BodyShape.translation() += delta_m * u;
    }
  }
  return true;
}

/// Replaces a shape by the same type enclosing its image under the linear map M (body frame, about the
/// body origin); exact when the shape is aligned with M's eigenvectors. Rule in the header.
bool MapShape(const Eigen::Matrix3d& M, CollisionShape* s, DesignError* error) {
  const Eigen::Matrix3d& R = s->X_BodyShape.linear();
  const Eigen::Matrix3d A = R.transpose() * M * R;
  const Eigen::Matrix3d absA = A.cwiseAbs();
  s->X_BodyShape.translation() = M * s->X_BodyShape.translation();
  switch (s->type) {
    case CollisionShape::Type::kBox: s->box_size_m = absA * s->box_size_m; break;
    case CollisionShape::Type::kCylinder: {
      const double half = 0.5 * s->length_m, rho = s->radius_m;
      const double new_half = absA(2, 2) * half + rho * std::hypot(A(2, 0), A(2, 1));
      const double new_rho =
          A.topLeftCorner<2, 2>().jacobiSvd().singularValues()(0) * rho + half * std::hypot(A(0, 2), A(1, 2));
      s->length_m = 2 * new_half;
      s->radius_m = new_rho;
      break;
    }
    case CollisionShape::Type::kSphere: s->radius_m *= M.jacobiSvd().singularValues()(0); break;
    case CollisionShape::Type::kMesh: {
      // The image of a mesh is a mesh: its vertices (shape frame) map by A, exactly, whatever its pose.
      if (!s->mesh) {
        error->reason = ShapeName(*s) + ": mesh '" + s->mesh_path + "' has no loaded triangles to stretch";
        return false;
      }
      s->mesh = MapVertices(*s, [&A](const Eigen::Vector3d& v) { return Eigen::Vector3d(A * v); });
      break;
    }
  }
  return true;
}

/// Maps every shape of a link body by M = k x x^T + s (I - x x^T) about the body origin.
bool StretchBody(const Eigen::Vector3d& axis, double k, double section, BodyModel* body, DesignError* error) {
  if (k == 1 && section == 1) return true;
  const Eigen::Vector3d x = axis.normalized();
  const Eigen::Matrix3d M =
      k * x * x.transpose() + section * (Eigen::Matrix3d::Identity() - x * x.transpose());
  for (CollisionShape& s : body->shapes) {
    if (!MapShape(M, &s, error)) return false;
  }
  return true;
}

/// The largest ball tilt over the legs at alpha = beta = 0, height z; +inf when not assembled.
double HomeTilt(const RobotModel& model, const WorkingMode& mode, double z_m) {
  const PoseSolution s = SolvePose(model, PlatformPose{0, 0, z_m}, mode);
  if (!s.reachable) return HUGE_VAL;
  const auto X = BodyPoses(model, s);
  double tilt = 0;
  for (int i = 0; i < 3; ++i) {
    tilt = std::max(tilt, BallTilt(model, i, X[static_cast<int>(PassiveBody(i))],
                                   X[static_cast<int>(BodyId::kPlatform)]));
  }
  return tilt;
}

/// The ball frame's +Z of each leg in P at alpha = beta = 0, height z. Precondition: assembled there.
std::array<Eigen::Vector3d, 3> StudDirections_P(const RobotModel& model, const WorkingMode& mode,
                                                double z_m) {
  const PoseSolution s = SolvePose(model, PlatformPose{0, 0, z_m}, mode);
  const auto X = BodyPoses(model, s);
  const Eigen::Matrix3d R_PB = X[static_cast<int>(BodyId::kPlatform)].linear().transpose();
  std::array<Eigen::Vector3d, 3> out;
  for (int i = 0; i < 3; ++i) {
    out[i] =
        R_PB * X[static_cast<int>(PassiveBody(i))].linear() * model.legs[i].X_PassiveBall.linear().col(2);
  }
  return out;
}

bool CheckPositive(const char* name, const std::optional<double>& v, DesignError* error) {
  if (v && !(std::isfinite(*v) && *v > 0)) {
    error->reason = std::string(name) + " = " + Num(*v) + " must be finite and positive";
    return false;
  }
  return true;
}

/// A dimension the loader will read back: finite and above kMinDimensionM.
bool CheckDimension(const char* name, const std::optional<double>& v, DesignError* error) {
  if (v && !(std::isfinite(*v) && *v > kMinDimensionM)) {
    error->reason = std::string(name) + " = " + Num(*v) + " m must be finite and above " +
                    Num(kMinDimensionM) + " m (the loader's length tolerance)";
    return false;
  }
  return true;
}

bool SetLimits(const char* what, const std::optional<double>& lower, const std::optional<double>& upper,
               RevoluteJointModel* joint, DesignError* error) {
  if (!lower && !upper) return true;
  const double lo = lower.value_or(joint->has_limits ? joint->lower_rad : -kPi);
  const double hi = upper.value_or(joint->has_limits ? joint->upper_rad : kPi);
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) {
    error->reason = std::string(what) + " limits " + Num(RadToDeg(lo)) + " .. " + Num(RadToDeg(hi)) +
                    " deg: lower must not exceed upper";
    return false;
  }
  joint->has_limits = true;
  joint->lower_rad = lo;
  joint->upper_rad = hi;
  return true;
}

}  // namespace

std::optional<std::pair<double, double>> AssemblyInterval(const RobotModel& model) {
  const double l = model.active_length_m, r = model.passive_length_m;
  const double offset = model.platform_radius_m - model.base_radius_m;  // radial, in the leg plane
  const double far = (l + r) * (l + r) - offset * offset;
  if (!(far > 0)) return std::nullopt;
  const double near = std::max(0.0, (l - r) * (l - r) - offset * offset);
  // z = dz + (base joint height) - (ball height in P), dz the ball's height above its active joint.
  const double shift = model.base_joint_height_m - model.platform_ball_height_m;
  return std::make_pair(std::sqrt(near) + shift, std::sqrt(far) + shift);
}

std::optional<double> HomeHeight(const RobotModel& model, const WorkingMode& mode) {
  const auto interval = AssemblyInterval(model);
  if (!interval) return std::nullopt;
  const auto [lo, hi] = *interval;
  // A scan, then golden-section refinement in the best grid cell.
  constexpr int kSteps = 2000;
  int best = -1;
  double best_tilt = HUGE_VAL;
  for (int k = 1; k < kSteps; ++k) {
    const double tilt = HomeTilt(model, mode, lo + (hi - lo) * k / kSteps);
    if (tilt < best_tilt) {
      best_tilt = tilt;
      best = k;
    }
  }
  if (best < 0) return std::nullopt;
  double a = lo + (hi - lo) * (best - 1) / kSteps, b = lo + (hi - lo) * (best + 1) / kSteps;
  const double g = (std::sqrt(5.0) - 1) / 2;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = HomeTilt(model, mode, c), fd = HomeTilt(model, mode, d);
  while (b - a > 1e-12) {
    if (fc <= fd) {  // the minimum is in [a, d]
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = HomeTilt(model, mode, c);
    } else {  // in [c, b]
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = HomeTilt(model, mode, d);
    }
  }
  const double z = 0.5 * (a + b);
  return HomeTilt(model, mode, z) <= best_tilt ? z : lo + (hi - lo) * best / kSteps;
}

VariedDesign VaryDesign(const RobotModel& base, const DesignParameters& p, const WorkingMode& mode) {
  VariedDesign out;
  DesignError& error = out.error;
  if (!CheckDimension("a_m", p.platform_radius_m, &error) ||
      !CheckDimension("b_m", p.base_radius_m, &error) || !CheckDimension("l_m", p.active_length_m, &error) ||
      !CheckDimension("r_m", p.passive_length_m, &error) ||
      !CheckPositive("link_section_scale", p.link_section_scale, &error)) {
    return out;
  }
  if (p.ball_max_tilt_rad && !(*p.ball_max_tilt_rad > 0 && *p.ball_max_tilt_rad <= kPi)) {
    error.reason = "ball_max_tilt_deg = " + Num(RadToDeg(*p.ball_max_tilt_rad)) + " must be in (0, 180]";
    return out;
  }
  RobotModel m = base;
  const double a = p.platform_radius_m.value_or(base.platform_radius_m);
  const double b = p.base_radius_m.value_or(base.base_radius_m);
  const double l = p.active_length_m.value_or(base.active_length_m);
  const double r = p.passive_length_m.value_or(base.passive_length_m);
  const double section = p.link_section_scale.value_or(1.0);
  const bool kinematics_changed = a != base.platform_radius_m || b != base.base_radius_m ||
                                  l != base.active_length_m || r != base.passive_length_m;

  if (b != base.base_radius_m) {
    for (LegModel& leg : m.legs) {
      const Eigen::Vector3d shift = (b - base.base_radius_m) * leg.radial_B();
      leg.p_BoBi_B += shift;
      leg.active.X_ParentJoint.translation() += shift;
    }
    if (!ShiftRadially(base, b - base.base_radius_m, &m.bodies[static_cast<int>(BodyId::kBase)], &error))
      return out;
    m.base_radius_m = b;
  }
  if (a != base.platform_radius_m) {
    for (LegModel& leg : m.legs) {
      leg.X_PlatformSocket.translation() += (a - base.platform_radius_m) * leg.radial_B();
    }
    if (!ShiftRadially(base, a - base.platform_radius_m, &m.bodies[static_cast<int>(BodyId::kPlatform)],
                       &error)) {
      return out;
    }
    m.platform_radius_m = a;
  }
  for (int i = 0; i < 3; ++i) {
    LegModel& leg = m.legs[i];
    const Eigen::Vector3d knee_A = leg.passive.X_ParentJoint.translation();
    const Eigen::Vector3d ball_P = leg.X_PassiveBall.translation();
    const double k_active = l / base.active_length_m, k_passive = r / base.passive_length_m;
    if (!StretchBody(knee_A, k_active, section, &m.bodies[static_cast<int>(ActiveBody(i))], &error))
      return out;
    if (!StretchBody(ball_P, k_passive, section, &m.bodies[static_cast<int>(PassiveBody(i))], &error))
      return out;
    if (l != base.active_length_m) leg.passive.X_ParentJoint.translation() = k_active * knee_A;
    if (r != base.passive_length_m) leg.X_PassiveBall.translation() = k_passive * ball_P;
    if (p.ball_max_tilt_rad) leg.ball_max_tilt_rad = *p.ball_max_tilt_rad;
    if (!SetLimits("active joint", p.active_lower_rad, p.active_upper_rad, &leg.active, &error) ||
        !SetLimits("passive joint", p.passive_lower_rad, p.passive_upper_rad, &leg.passive, &error)) {
      return out;
    }
  }
  m.active_length_m = l;
  m.passive_length_m = r;
  // A design SolvePose cannot round within the proof's allowance is refused, as the loader refuses such
  // a URDF (robot_model.h: kMaxDimensionRatio): a row with its reason, like every impossible design.
  if (std::string excess = DimensionRatioExcess(m); !excess.empty()) {
    error.reason = std::move(excess);
    return out;
  }

  if (kinematics_changed && p.cone_axis == ConeAxis::kReaimAtHome) {
    const auto base_interval = AssemblyInterval(base);
    const auto new_interval = AssemblyInterval(m);
    const auto base_home = HomeHeight(base, mode);
    if (!new_interval) {
      error.reason = "cannot be assembled at alpha = beta = 0 at any height (|a - b| >= l + r)";
      return out;
    }
    if (base_interval && base_home) {
      const double fraction =
          (*base_home - base_interval->first) / (base_interval->second - base_interval->first);
      const double home = new_interval->first + fraction * (new_interval->second - new_interval->first);
      if (!(HomeTilt(m, mode, home) < HUGE_VAL)) {
        error.reason = "home pose alpha = beta = 0, z = " + Num(home) + " m cannot be assembled";
        return out;
      }
      const auto before = StudDirections_P(base, mode, *base_home);
      const auto after = StudDirections_P(m, mode, home);
      for (int i = 0; i < 3; ++i) {
        const Eigen::Matrix3d R_delta =
            Eigen::Quaterniond::FromTwoVectors(before[i], after[i]).toRotationMatrix();
        LegModel& leg = m.legs[i];
        leg.X_PlatformSocket.linear() = R_delta * leg.X_PlatformSocket.linear();
        // The shapes fixed to the socket (its housing) turn with it, about the ball centre.
        const Eigen::Vector3d centre = leg.X_PlatformSocket.translation();
        Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
        turn.linear() = R_delta;
        turn.translation() = centre - R_delta * centre;
        for (CollisionShape& s : m.bodies[static_cast<int>(BodyId::kPlatform)].shapes) {
          if (s.link_name == leg.socket_link) s.X_BodyShape = turn * s.X_BodyShape;
        }
      }
    }
  }
  out.model = std::move(m);
  return out;
}

}  // namespace swz
