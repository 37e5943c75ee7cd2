#include "swz/motion_bounds.h"

#include <algorithm>
#include <cmath>

#include "swz/angles.h"
#include "swz/kinematics.h"

namespace swz {
namespace {

constexpr double kYawTableStepRad = DegToRad(1.0);
constexpr int kYawTableSize = 181;  // 0 .. 180 deg

std::array<double, kYawTableSize> BuildYawRateTable() {
  // max |grad gamma| over the disk of radius k deg, by central differences on a polar grid.
  std::array<double, kYawTableSize> table{};
  const int rays = 720, radial_samples = 8;
  const double h = 1e-6;
  double running_max = 0;
  for (int k = 1; k < kYawTableSize; ++k) {
    for (int j = 1; j <= radial_samples; ++j) {
      const double t = (k - 1 + static_cast<double>(j) / radial_samples) * kYawTableStepRad;
      for (int w = 0; w < rays; ++w) {
        const double omega = 2 * kPi * w / rays;
        const double a = t * std::cos(omega), b = t * std::sin(omega);
        if (std::cos(std::abs(a) + h) + std::cos(std::abs(b) + h) <= 0) {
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

}  // namespace

double ParasiticYawRateBound(double radius_rad) {
  static const std::array<double, kYawTableSize> table = BuildYawRateTable();
  const double k = std::ceil(std::max(radius_rad, 0.0) / kYawTableStepRad);
  if (!(k < kYawTableSize)) return HUGE_VAL;
  return table[static_cast<int>(k)];
}

double KneeSine(const RobotModel& model, double d_m) {
  const double l = model.active_length_m, r = model.passive_length_m;
  const double c = (l * l + r * r - d_m * d_m) / (2 * l * r);
  return c >= 1 || c <= -1 ? 0.0 : std::sqrt(1 - c * c);
}

namespace {
/// rate * reach, with 0 for a body without shapes even when the rate is unbounded.
double Speed(double rate, double reach_m) { return reach_m > 0 ? rate * reach_m : 0.0; }
}  // namespace

MotionRates BoundMotionRates(const RobotModel& model, double radius_rad, double knee_sine,
                             const std::array<double, kNumBodies>& reach_m) {
  MotionRates m;
  const double s = std::hypot(model.platform_radius_m, model.platform_ball_height_m);
  m.angular_speed = 1 + ParasiticYawRateBound(radius_rad);
  m.ball_speed_m = 3 * s * m.angular_speed;
  const double l = model.active_length_m, r = model.passive_length_m;
  m.theta_rate = knee_sine > 0 ? m.ball_speed_m / (l * knee_sine) : HUGE_VAL;
  m.phi_rate = knee_sine > 0 ? m.ball_speed_m / (r * knee_sine) : HUGE_VAL;
  m.body_speed_m[static_cast<int>(BodyId::kBase)] = 0;
  for (int i = 0; i < 3; ++i) {
    m.body_speed_m[static_cast<int>(ActiveBody(i))] = Speed(m.theta_rate, reach_m[static_cast<int>(ActiveBody(i))]);
    m.body_speed_m[static_cast<int>(PassiveBody(i))] =
        l * m.theta_rate + Speed(m.phi_rate, reach_m[static_cast<int>(PassiveBody(i))]);
  }
  m.body_speed_m[static_cast<int>(BodyId::kPlatform)] =
      2 * s * m.angular_speed + m.angular_speed * reach_m[static_cast<int>(BodyId::kPlatform)];
  return m;
}

}  // namespace swz
