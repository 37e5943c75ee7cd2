// SPDX-License-Identifier: BSD-3-Clause
#include "swz/heave_bounds.h"

#include <cmath>

#include "kinematics/interval.h"

namespace swz {

MotionRates HeaveMotionRates(const RobotModel& model, double knee_sine,
                             const std::array<double, kNumBodies>& reach_m) {
  // Every operation rounded up (a divisor down), as in BoundMotionRates: upper bounds without allowance.
  using kinematics::Down;
  using kinematics::Up;
  MotionRates m;
  m.angular_speed = 0;
  m.ball_speed_m = 1;
  const double l = model.active_length_m, r = model.passive_length_m;
  m.theta_rate = knee_sine > 0 ? Up(1 / Down(l * knee_sine)) : HUGE_VAL;
  m.phi_rate = knee_sine > 0 ? Up(1 / Down(r * knee_sine)) : HUGE_VAL;
  // rate * reach rounded up, 0 for a body without shapes even when the rate is unbounded.
  auto speed = [](double rate, double reach) { return reach > 0 ? Up(rate * reach) : 0.0; };
  m.body_speed_m[static_cast<int>(BodyId::kBase)] = 0;
  for (int i = 0; i < 3; ++i) {
    m.body_speed_m[static_cast<int>(ActiveBody(i))] =
        speed(m.theta_rate, reach_m[static_cast<int>(ActiveBody(i))]);
    m.body_speed_m[static_cast<int>(PassiveBody(i))] =
        Up(Up(l * m.theta_rate) + speed(m.phi_rate, reach_m[static_cast<int>(PassiveBody(i))]));
  }
  m.body_speed_m[static_cast<int>(BodyId::kPlatform)] = 1;
  return m;
}

}  // namespace swz
