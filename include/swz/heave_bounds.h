// SPDX-License-Identifier: BSD-3-Clause
// Proven bounds on how fast the manipulator moves per metre of heave at fixed roll/pitch (alpha, beta):
// the companion of motion_bounds.h (per radian of tilt travel), for proofs that cover a range of z.
//
// Derivation: gamma and the parasitic translation p_xy depend on (alpha, beta) only (kinematics.cpp), so
// moving z at fixed (alpha, beta) translates the platform along Z at unit speed without turning it. Then
// every ball centre moves at V = 1 m/m, |Omega| = 0, and the legs' two-link bounds of motion_bounds.h hold
// with that V: |theta'| <= 1 / (l |sin k|), |phi'| <= 1 / (r |sin k|), k the knee angle.
#pragma once

#include <array>

#include "swz/motion_bounds.h"
#include "swz/robot_model.h"

namespace swz {

/// The rates per metre of heave (m/m for speeds, rad/m for angles), given the smallest knee sine over the
/// step and each body's reach (as BoundMotionRates, and outward-rounded as it is).
MotionRates HeaveMotionRates(const RobotModel& model, double knee_sine,
                             const std::array<double, kNumBodies>& reach_m);

}  // namespace swz
