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
  const int rays = 360, radial_samples = 4;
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
  // Rule: |c| >= 1 (a stretched or folded knee) and a NaN c (a non-finite d) give 0, the value that makes
  // every rate bound built on it unbounded (conservative), never NaN.
  return c > -1 && c < 1 ? std::sqrt(1 - c * c) : 0.0;
}

namespace {
/// rate * reach, with 0 for a body without shapes even when the rate is unbounded.
double Speed(double rate, double reach_m) {
  return reach_m > 0 ? rate * reach_m : 0.0;
}
}  // namespace

PlatformSpeedTable::PlatformSpeedTable(const RobotModel& model) {
  const int rays = 180, radial_samples = 2;
  const double h = 1e-6;
  const WorkingMode mode{Branch::kOut, Branch::kOut, Branch::kOut};  // the platform does not depend on it
  PoseSolution s;
  auto points = [&](double a, double b, std::array<Eigen::Vector3d, 4>* p) {
    SolvePose(model, {a, b, 0}, mode, &s, SolveDetail::kPositions);
    for (int i = 0; i < 3; ++i) (*p)[i] = s.legs[i].p_BoPi_B;
    (*p)[3] = s.p_BoPo_B;
    return s.parasitic_ok;
  };
  double ball = 0, origin = 0;
  ball_speed_m_.assign(kYawTableSize, HUGE_VAL);
  origin_speed_m_.assign(kYawTableSize, HUGE_VAL);
  ball_speed_m_[0] = origin_speed_m_[0] = 0;
  std::array<Eigen::Vector3d, 4> pa_plus, pa_minus, pb_plus, pb_minus;
  for (int k = 1; k < kYawTableSize; ++k) {
    for (int j = 1; j <= radial_samples && std::isfinite(ball); ++j) {
      const double t = (k - 1 + static_cast<double>(j) / radial_samples) * kYawTableStepRad;
      for (int w = 0; w < rays; ++w) {
        const double omega = 2 * kPi * w / rays;
        const double a = t * std::cos(omega), b = t * std::sin(omega);
        if (!(points(a + h, b, &pa_plus) && points(a - h, b, &pa_minus) && points(a, b + h, &pb_plus) &&
              points(a, b - h, &pb_minus))) {
          ball = origin = HUGE_VAL;
          break;
        }
        for (int i = 0; i < 4; ++i) {
          Eigen::Matrix<double, 3, 2> J;
          J.col(0) = (pa_plus[i] - pa_minus[i]) / (2 * h);
          J.col(1) = (pb_plus[i] - pb_minus[i]) / (2 * h);
          // Largest singular value of J: the fastest direction.
          const Eigen::Matrix2d JtJ = J.transpose() * J;
          const double tr = JtJ.trace(), det = JtJ.determinant();
          const double sigma_max = std::sqrt(0.5 * (tr + std::sqrt(std::max(0.0, tr * tr - 4 * det))));
          (i < 3 ? ball : origin) = std::max(i < 3 ? ball : origin, sigma_max);
        }
      }
    }
    if (!std::isfinite(ball)) break;
    ball_speed_m_[k] = 1.1 * ball;
    origin_speed_m_[k] = 1.1 * origin;
  }
}

double PlatformSpeedTable::BallSpeed(double radius_rad) const {
  const double k = std::ceil(std::max(radius_rad, 0.0) / kYawTableStepRad);
  return k < kYawTableSize ? ball_speed_m_[static_cast<size_t>(k)] : HUGE_VAL;
}

double PlatformSpeedTable::OriginSpeed(double radius_rad) const {
  const double k = std::ceil(std::max(radius_rad, 0.0) / kYawTableStepRad);
  return k < kYawTableSize ? origin_speed_m_[static_cast<size_t>(k)] : HUGE_VAL;
}

MotionRates BoundMotionRates(const RobotModel& model, double radius_rad, double knee_sine,
                             const std::array<double, kNumBodies>& reach_m,
                             const PlatformSpeedTable* speeds) {
  MotionRates m;
  const double s = std::hypot(model.platform_radius_m, model.platform_ball_height_m);
  m.angular_speed = 1 + ParasiticYawRateBound(radius_rad);
  m.ball_speed_m = 3 * s * m.angular_speed;
  double origin_speed = 2 * s * m.angular_speed;
  if (speeds) {
    m.ball_speed_m = std::min(m.ball_speed_m, speeds->BallSpeed(radius_rad));
    origin_speed = std::min(origin_speed, speeds->OriginSpeed(radius_rad));
  }
  const double l = model.active_length_m, r = model.passive_length_m;
  m.theta_rate = knee_sine > 0 ? m.ball_speed_m / (l * knee_sine) : HUGE_VAL;
  m.phi_rate = knee_sine > 0 ? m.ball_speed_m / (r * knee_sine) : HUGE_VAL;
  m.body_speed_m[static_cast<int>(BodyId::kBase)] = 0;
  for (int i = 0; i < 3; ++i) {
    m.body_speed_m[static_cast<int>(ActiveBody(i))] =
        Speed(m.theta_rate, reach_m[static_cast<int>(ActiveBody(i))]);
    m.body_speed_m[static_cast<int>(PassiveBody(i))] =
        l * m.theta_rate + Speed(m.phi_rate, reach_m[static_cast<int>(PassiveBody(i))]);
  }
  m.body_speed_m[static_cast<int>(BodyId::kPlatform)] =
      origin_speed + m.angular_speed * reach_m[static_cast<int>(BodyId::kPlatform)];
  return m;
}

}  // namespace swz
