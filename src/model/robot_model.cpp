// SPDX-License-Identifier: BSD-3-Clause
#include "swz/robot_model.h"

#include <cmath>
#include <sstream>
#include <string>

#include "swz/angles.h"
#include "swz/error.h"

namespace swz {
namespace {

constexpr double kThirdTurn = 2 * kPi / 3;

/// Wraps an angle to (-pi, pi].
double WrapPi(double a) {
  double w = std::remainder(a, 2 * kPi);
  if (w <= -kPi) w += 2 * kPi;
  return w;
}

/// How far psi is from the nearest azimuth of the pattern psi_0 + k 120 deg, signed (rad).
double OffPattern(double psi_0, double psi) {
  const double from_0 = WrapPi(psi - psi_0);
  return WrapPi(from_0 - std::round(from_0 / kThirdTurn) * kThirdTurn);
}

/// t (a point in a joint's frame R_B_Frame) moved into the leg plane of normal n and to `length` from the
/// frame's origin, its direction in the plane kept; t itself when it has no direction in the plane.
Eigen::Vector3d InLegPlane(const Eigen::Matrix3d& R_B_Frame, const Eigen::Vector3d& t,
                           const Eigen::Vector3d& n, double length) {
  const Eigen::Vector3d n_F = R_B_Frame.transpose() * n;
  const Eigen::Vector3d v = t - n_F * n_F.dot(t);
  const double norm = v.norm();
  return norm > 0 ? Eigen::Vector3d(v * (length / norm)) : t;
}

std::string Num(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

/// Six significant digits, for messages about a user's dimensions.
std::string Short(double x) {
  std::ostringstream out;
  out.precision(6);
  out << x;
  return out.str();
}

}  // namespace

void CanonicaliseLegs(RobotModel* model, double keep_within) {
  const double psi_0 = model->legs[0].azimuth_rad();
  const double a = model->platform_radius_m, b = model->base_radius_m;
  const double l = model->active_length_m, r = model->passive_length_m;
  const Eigen::Vector3d e_z = Eigen::Vector3d::UnitZ();
  for (LegModel& leg : model->legs) {
    // Onto the pattern: the whole leg turned about Z (its active joint frame, and so all below it).
    const double turn = -OffPattern(psi_0, leg.azimuth_rad());
    if (std::abs(turn) > keep_within) {
      Eigen::Isometry3d Rz = Eigen::Isometry3d::Identity();
      Rz.linear() = Eigen::AngleAxisd(turn, e_z).toRotationMatrix();
      leg.active.X_ParentJoint = Rz * leg.active.X_ParentJoint;
      const double psi = leg.azimuth_rad();
      double turned = psi + turn;
      if (psi >= 0 && psi < 2 * kPi) {  // keep the loader's [0, 2 pi)
        if (turned < 0) turned += 2 * kPi;
        if (turned >= 2 * kPi) turned -= 2 * kPi;
      }
      leg.SetAzimuth(turned);
    }
    const Eigen::Vector3d &u = leg.radial_B(), &n = leg.normal_B();
    Eigen::Isometry3d& X_B_Active = leg.active.X_ParentJoint;
    const Eigen::Vector3d centre = b * u + model->base_joint_height_m * e_z;
    if ((X_B_Active.translation() - centre).norm() > keep_within) X_B_Active.translation() = centre;
    leg.p_BoBi_B = X_B_Active.translation();
    // The revolute axes onto +-n (07c8dee): the cell enclosures turn the links about n exactly.
    const auto snap = [&](const Eigen::Matrix3d& R_B_Joint, Eigen::Vector3d* axis_J) {
      const Eigen::Vector3d axis_B = R_B_Joint * *axis_J;
      if (axis_B.cross(n).norm() <= keep_within) return;
      *axis_J = R_B_Joint.transpose() * (axis_B.dot(n) > 0 ? n : Eigen::Vector3d(-n));
    };
    snap(X_B_Active.linear(), &leg.active.axis_J);
    auto knee = leg.passive.X_ParentJoint.translation();  // in the active joint's frame
    const Eigen::Vector3d knee_in_plane = InLegPlane(X_B_Active.linear(), knee, n, l);
    if ((knee_in_plane - knee).norm() > keep_within) knee = knee_in_plane;
    const Eigen::Matrix3d R_B_Passive = X_B_Active.linear() * leg.passive.X_ParentJoint.linear();
    snap(R_B_Passive, &leg.passive.axis_J);
    auto ball = leg.X_PassiveBall.translation();  // in the passive joint's frame
    const Eigen::Vector3d ball_in_plane = InLegPlane(R_B_Passive, ball, n, r);
    if ((ball_in_plane - ball).norm() > keep_within) ball = ball_in_plane;
    auto socket = leg.X_PlatformSocket.translation();  // in P
    const Eigen::Vector3d socket_symmetric = a * u + model->platform_ball_height_m * e_z;
    if ((socket_symmetric - socket).norm() > keep_within) socket = socket_symmetric;
  }
}

std::string LegGeometryMismatch(const RobotModel& model) {
  const double a = model.platform_radius_m, b = model.base_radius_m;
  const double l = model.active_length_m, r = model.passive_length_m;
  const double tol_m = kLegGeometryTolRel * (std::abs(a) + std::abs(b) + std::abs(l) + std::abs(r));
  const double tol_rad = kLegGeometryTolRel;
  const Eigen::Vector3d e_z = Eigen::Vector3d::UnitZ();
  const double psi_0 = model.legs[0].azimuth_rad();
  bool slot_taken[3] = {false, false, false};  // k of psi_0 + k 120 deg
  for (int i = 0; i < 3; ++i) {
    const LegModel& leg = model.legs[i];
    const auto who = [&]() { return "leg " + std::to_string(i + 1) + " ('" + leg.active.name + "'): "; };
    const Eigen::Vector3d &u = leg.radial_B(), &n = leg.normal_B();
    const double off_pattern = OffPattern(psi_0, leg.azimuth_rad());
    if (!(std::abs(off_pattern) <= tol_rad)) {
      return who() + "azimuth " + Num(leg.azimuth_rad()) + " rad is " + Num(off_pattern) +
             " rad off leg 1's + k 120 deg";
    }
    const int slot = (static_cast<int>(std::lround(WrapPi(leg.azimuth_rad() - psi_0) / kThirdTurn)) + 3) % 3;
    if (slot_taken[slot]) return who() + "azimuth " + Num(leg.azimuth_rad()) + " rad is another leg's";
    slot_taken[slot] = true;
    const Eigen::Isometry3d& X_B_Active = leg.active.X_ParentJoint;
    if (!((leg.p_BoBi_B - X_B_Active.translation()).norm() <= tol_m)) {
      return who() + "p_BoBi_B is not the active joint's origin";
    }
    const Eigen::Vector3d centre = b * u + model.base_joint_height_m * e_z;
    if (!((X_B_Active.translation() - centre).norm() <= tol_m)) {
      return who() + "the active joint is " + Num((X_B_Active.translation() - centre).norm()) +
             " m from b u_i + base_joint_height_m e_z (b = " + Num(b) + " m)";
    }
    const Eigen::Vector3d knee = leg.passive.X_ParentJoint.translation();
    const Eigen::Vector3d knee_B = X_B_Active.linear() * knee;
    if (!(std::abs(knee.norm() - l) <= tol_m)) {
      return who() + "the knee is " + Num(knee.norm()) + " m from the active joint, l = " + Num(l) + " m";
    }
    if (!(std::abs(n.dot(knee_B)) <= tol_m)) {
      return who() + "the knee is " + Num(n.dot(knee_B)) + " m off the leg plane";
    }
    const Eigen::Matrix3d R_B_Passive = X_B_Active.linear() * leg.passive.X_ParentJoint.linear();
    const Eigen::Vector3d ball = leg.X_PassiveBall.translation();
    if (!(std::abs(ball.norm() - r) <= tol_m)) {
      return who() + "the ball is " + Num(ball.norm()) + " m from the knee, r = " + Num(r) + " m";
    }
    if (!(std::abs(n.dot(R_B_Passive * ball)) <= tol_m)) {
      return who() + "the ball is " + Num(n.dot(R_B_Passive * ball)) + " m off the leg plane";
    }
    const Eigen::Vector3d socket = a * u + model.platform_ball_height_m * e_z;
    if (!((leg.X_PlatformSocket.translation() - socket).norm() <= tol_m)) {
      return who() + "the socket is " + Num((leg.X_PlatformSocket.translation() - socket).norm()) +
             " m from a u_i + platform_ball_height_m e_z (a = " + Num(a) + " m)";
    }
  }
  return {};
}

namespace {
/// a + b + |base_joint_height_m| + |platform_ball_height_m| (m): DimensionRatio's numerator.
double DimensionSizeM(const RobotModel& model) {
  return std::abs(model.platform_radius_m) + std::abs(model.base_radius_m) +
         std::abs(model.base_joint_height_m) + std::abs(model.platform_ball_height_m);
}
}  // namespace

double DimensionRatio(const RobotModel& model) {
  const double size = DimensionSizeM(model);
  const double reach = model.active_length_m + model.passive_length_m;
  if (!(reach > 0) || !std::isfinite(reach) || !std::isfinite(size)) return std::nan("");
  return size / reach;
}

std::string DimensionRatioExcess(const RobotModel& model) {
  const double ratio = DimensionRatio(model);
  if (ratio <= kMaxDimensionRatio) return {};
  return "impossible dimensions: a + b + |heights| = " + Short(DimensionSizeM(model)) +
         " m (a = " + Short(model.platform_radius_m) + ", b = " + Short(model.base_radius_m) + ", heights " +
         Short(model.base_joint_height_m) + ", " + Short(model.platform_ball_height_m) + ") is " +
         Short(ratio) + " times l + r = " + Short(model.active_length_m + model.passive_length_m) +
         " m, above " + Short(kMaxDimensionRatio) +
         ": the leg distances would round beyond the proof's allowance (robot_model.h: kMaxDimensionRatio)";
}

void DemandOneLegGeometry(const RobotModel& model, const char* who) {
  const std::string excess = DimensionRatioExcess(model);
  if (!excess.empty()) throw LogicError(std::string(who) + ": robot '" + model.name + "': " + excess);
  const std::string mismatch = LegGeometryMismatch(model);
  if (mismatch.empty()) return;
  throw LogicError(
      std::string(who) + ": robot '" + model.name +
      "': its stored a, b, l, r and heights and its legs' transforms are not one symmetric robot (" +
      mismatch + "; robot_model.h: CanonicaliseLegs)");
}

void LegModel::SetAzimuth(double azimuth_rad) {
  azimuth_rad_ = azimuth_rad;  // psi_i
  radial_B_ = Eigen::Vector3d(std::cos(azimuth_rad), std::sin(azimuth_rad), 0.0);
  normal_B_ = Eigen::Vector3d(-std::sin(azimuth_rad), std::cos(azimuth_rad), 0.0);  // e_z x u_i
}

int RobotModel::BodyOfLink(const std::string& link_name) const {
  for (int i = 0; i < kNumBodies; ++i) {
    for (const std::string& link : bodies[i].link_names) {
      if (link == link_name) return i;
    }
  }
  return -1;
}

}  // namespace swz
