// SPDX-License-Identifier: BSD-3-Clause
// What the fuzzers count as a finding besides a crash or a sanitizer report: a non-finite value that a
// reader let through. InputError is the expected outcome for bad input; any other exception escapes to
// libFuzzer, which reports it ("deadly signal" after std::terminate).
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <Eigen/Geometry>

#include "swz/robot_model.h"

namespace swz::fuzz {

/// Aborts (a finding) when `ok` is false, naming what was wrong.
inline void Require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz finding: %s\n", what);
    std::abort();
  }
}

inline bool Finite(double x) {
  return std::isfinite(x);
}
template <typename Derived>
bool Finite(const Eigen::MatrixBase<Derived>& m) {
  return m.allFinite();
}
inline bool Finite(const Eigen::Isometry3d& X) {
  return X.matrix().allFinite();
}

/// Aborts (a finding) when a loaded or varied model holds a non-finite or impossible value.
inline void CheckModel(const RobotModel& m) {
  Require(Finite(m.base_radius_m) && Finite(m.platform_radius_m) && Finite(m.active_length_m) &&
              Finite(m.passive_length_m) && Finite(m.base_joint_height_m) && Finite(m.platform_ball_height_m),
          "non-finite robot dimension");
  Require(m.active_length_m > 0 && m.passive_length_m > 0 && m.platform_radius_m > 0,
          "non-positive l, r or a");
  for (const LegModel& leg : m.legs) {
    Require(Finite(leg.p_BoBi_B) && Finite(leg.X_PassiveBall) && Finite(leg.X_PlatformSocket) &&
                Finite(leg.azimuth_rad()) && Finite(leg.theta_at_zero_rad) && Finite(leg.phi_rel_at_zero_rad),
            "non-finite leg geometry");
    for (const RevoluteJointModel* j : {&leg.active, &leg.passive}) {
      Require(Finite(j->X_ParentJoint) && Finite(j->axis_J) && std::abs(j->axis_J.norm() - 1) < 1e-9,
              "non-finite joint origin or non-unit axis");
      Require(
          !j->has_limits || (Finite(j->lower_rad) && Finite(j->upper_rad) && j->lower_rad <= j->upper_rad),
          "bad joint limits");
    }
    Require(leg.ball_max_tilt_rad > 0 && (leg.ball_max_tilt_rad <= 3.14159265358979323846 + 1e-12 ||
                                          leg.ball_max_tilt_rad == HUGE_VAL),
            "ball tilt outside (0, pi] and not unset");
  }
  for (const BodyModel& body : m.bodies) {
    for (const CollisionShape& s : body.shapes) {
      Require(Finite(s.box_size_m) && Finite(s.radius_m) && Finite(s.length_m) && Finite(s.mesh_scale) &&
                  Finite(s.X_BodyShape),
              "non-finite collision shape");
    }
  }
}

}  // namespace swz::fuzz
