// SPDX-License-Identifier: BSD-3-Clause
#include "swz/joint_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "swz/error.h"
#include "swz/link_poses.h"

namespace swz {
namespace {

constexpr int kPieces = 256;      // finite differences of q(s) per edge
constexpr double kSafety = 1.10;  // on the largest |q'| and |q''| found

PlatformPose Lerp(const PlatformPose& a, const PlatformPose& b, double s) {
  return {a.alpha_rad + s * (b.alpha_rad - a.alpha_rad), a.beta_rad + s * (b.beta_rad - a.beta_rad),
          a.z_m + s * (b.z_m - a.z_m)};
}

std::array<double, 3> ActiveJoints(const RobotModel& model, const WorkingMode& mode, const PlatformPose& x) {
  const PoseSolution s = SolvePose(model, x, mode);
  if (!s.reachable) throw std::logic_error("TimeParametrise: a pose of the path is unreachable");
  return {s.legs[0].q_active_rad, s.legs[1].q_active_rad, s.legs[2].q_active_rad};
}

/// A rest-to-rest profile of s in [0, 1] with top speed v and acceleration a: s(t), s'(t), s''(t).
struct Profile {
  double v = 1, a = 1, t_acc = 0, t_cruise = 0;
  double duration() const { return 2 * t_acc + t_cruise; }
  void Make(double v_max, double a_max) {
    a = a_max;
    if (v_max * v_max / a_max <= 1) {  // trapezoid: reaches v_max
      v = v_max;
      t_acc = v / a;
      t_cruise = (1 - v * t_acc) / v;
    } else {  // triangle
      t_acc = std::sqrt(1 / a);
      v = a * t_acc;
      t_cruise = 0;
    }
  }
  void At(double t, double* s, double* ds, double* dds) const {
    const double T = duration();
    if (t <= t_acc) {
      *s = 0.5 * a * t * t, *ds = a * t, *dds = a;
    } else if (t <= t_acc + t_cruise) {
      *s = 0.5 * a * t_acc * t_acc + v * (t - t_acc), *ds = v, *dds = 0;
    } else {
      const double r = std::max(0.0, T - t);
      *s = 1 - 0.5 * a * r * r, *ds = a * r, *dds = -a;
    }
    *s = std::min(1.0, std::max(0.0, *s));
  }
};

}  // namespace

JointTrajectory TimeParametrise(const RobotModel& model, const WorkingMode& mode,
                                const std::vector<PlatformPose>& waypoints, double max_acceleration_rad_s2,
                                double period_s) {
  if (!(max_acceleration_rad_s2 > 0) || !std::isfinite(max_acceleration_rad_s2))
    throw InputError("--max-acceleration: must be positive and finite");
  if (waypoints.empty()) throw std::invalid_argument("TimeParametrise: no waypoints");
  JointTrajectory traj;
  traj.max_acceleration_rad_s2 = max_acceleration_rad_s2;
  for (const LegModel& leg : model.legs) {
    if (!(leg.active.velocity_rad_s > 0))
      throw InputError("joint '" + leg.active.name +
                       "': no <limit velocity> in the URDF (needed for the trajectory)");
    traj.joint_names.push_back(leg.active.name);
    traj.max_velocity_rad_s.push_back(leg.active.velocity_rad_s);
  }
  // Per edge: its profile, from the largest |q'| and |q''| on it.
  std::vector<Profile> profiles;
  for (size_t e = 0; e + 1 < waypoints.size(); ++e) {
    std::vector<std::array<double, 3>> q(kPieces + 1);
    for (int k = 0; k <= kPieces; ++k)
      q[k] =
          ActiveJoints(model, mode, Lerp(waypoints[e], waypoints[e + 1], static_cast<double>(k) / kPieces));
    const double h = 1.0 / kPieces;
    double v_max = HUGE_VAL, a_max = HUGE_VAL;
    double d1[3] = {0, 0, 0}, d2[3] = {0, 0, 0};
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < kPieces; ++k) d1[j] = std::max(d1[j], std::abs(q[k + 1][j] - q[k][j]) / h);
      for (int k = 1; k < kPieces; ++k)
        d2[j] = std::max(d2[j], std::abs(q[k + 1][j] - 2 * q[k][j] + q[k - 1][j]) / (h * h));
      d1[j] *= kSafety;
      d2[j] *= kSafety;
    }
    // Top speed: the velocity limits, and at most half the acceleration spent on the curvature term.
    for (int j = 0; j < 3; ++j) {
      if (d1[j] > 0) v_max = std::min(v_max, traj.max_velocity_rad_s[j] / d1[j]);
      if (d2[j] > 0) v_max = std::min(v_max, std::sqrt(0.5 * max_acceleration_rad_s2 / d2[j]));
    }
    for (int j = 0; j < 3; ++j) {
      const double left = max_acceleration_rad_s2 - d2[j] * (std::isfinite(v_max) ? v_max * v_max : 0);
      if (d1[j] > 0) a_max = std::min(a_max, left / d1[j]);
    }
    Profile p;
    if (!std::isfinite(v_max) || !std::isfinite(a_max)) {  // the joints do not move on this edge
      p.t_acc = p.t_cruise = 0;
    } else {
      p.Make(v_max, a_max);
    }
    profiles.push_back(p);
  }
  std::vector<double> start(profiles.size() + 1, 0.0);  // each edge's start time, then the end
  for (size_t e = 0; e < profiles.size(); ++e) start[e + 1] = start[e] + profiles[e].duration();
  traj.waypoint_time_s = start;
  const double total = start.back();
  const int samples = std::max(1, static_cast<int>(std::ceil(total / period_s - 1e-9)));
  for (int k = 0; k <= samples; ++k) {
    const double t = std::min(total, k * period_s);
    size_t e = 0;
    while (e + 1 < profiles.size() && t >= start[e + 1]) ++e;
    double s = 0, ds = 0, dds = 0;
    if (!profiles.empty()) profiles[e].At(t - start[e], &s, &ds, &dds);
    const PlatformPose x = profiles.empty() ? waypoints.front() : Lerp(waypoints[e], waypoints[e + 1], s);
    const std::array<double, 3> q = ActiveJoints(model, mode, x);
    std::vector<double> vel(3, 0), acc(3, 0);
    if (!profiles.empty()) {
      // q'(s) and q''(s) by central differences on the edge.
      const double h = 1e-4;
      const double s0 = std::max(0.0, s - h), s1 = std::min(1.0, s + h);
      const std::array<double, 3> qa = ActiveJoints(model, mode, Lerp(waypoints[e], waypoints[e + 1], s0));
      const std::array<double, 3> qb = ActiveJoints(model, mode, Lerp(waypoints[e], waypoints[e + 1], s1));
      for (int j = 0; j < 3; ++j) {
        const double d1 = (qb[j] - qa[j]) / (s1 - s0);
        const double d2 = (s1 - s0 > 1.5 * h) ? (qb[j] - 2 * q[j] + qa[j]) / (h * h) : 0.0;
        vel[j] = d1 * ds;
        acc[j] = d2 * ds * ds + d1 * dds;
      }
    }
    traj.time_s.push_back(t);
    traj.poses.push_back(x);
    traj.position_rad.push_back({q[0], q[1], q[2]});
    traj.velocity_rad_s.push_back(vel);
    traj.acceleration_rad_s2.push_back(acc);
  }
  // Continuity: no branch jump between neighbouring samples.
  for (size_t k = 1; k < traj.time_s.size(); ++k) {
    const double dt = traj.time_s[k] - traj.time_s[k - 1];
    for (int j = 0; j < 3; ++j) {
      if (std::abs(traj.position_rad[k][j] - traj.position_rad[k - 1][j]) >
          traj.max_velocity_rad_s[j] * dt + 1e-6) {
        throw std::logic_error("TimeParametrise: joint '" + traj.joint_names[j] +
                               "' jumps at t = " + std::to_string(traj.time_s[k]) + " s (a branch change)");
      }
    }
  }
  return traj;
}

ViewerJointValues ViewerValues(const RobotModel& model, const WorkingMode& mode, const PlatformPose& pose) {
  const PoseSolution s = SolvePose(model, pose, mode);
  if (!s.reachable) throw std::logic_error("ViewerValues: the pose is unreachable");
  ViewerJointValues values;
  for (int i = 0; i < 3; ++i) {
    values.revolute_names.push_back(model.legs[i].active.name);
    values.revolute_rad.push_back(s.legs[i].q_active_rad);
  }
  for (int i = 0; i < 3; ++i) {
    values.revolute_names.push_back(model.legs[i].passive.name);
    values.revolute_rad.push_back(s.legs[i].q_passive_rad);
  }
  const auto X_B_Body = BodyPoses(model, s);
  const Eigen::Isometry3d X_value =
      X_B_Body[static_cast<int>(BodyId::kPlatform)] * model.X_B_PlatformJointOrigin.inverse();
  const Eigen::Vector3d rpy = X_value.linear().eulerAngles(0, 1, 2);
  values.floating_name = model.platform_joint;
  values.floating = {X_value.translation().x(),
                     X_value.translation().y(),
                     X_value.translation().z(),
                     rpy.x(),
                     rpy.y(),
                     rpy.z()};
  return values;
}

}  // namespace swz
