// SPDX-License-Identifier: BSD-3-Clause
#include "swz/kinematics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "swz/angles.h"
#include "swz/error.h"

namespace swz {
namespace {

/// How far the law-of-cosines argument (l^2 + d^2 - r^2) / (2 l d) may stray outside [-1, 1] by rounding
/// and still be clamped to it (see SolvePose in kinematics.h). The leg reach test before it is exact in d,
/// so inside it the argument is within a few ulps of [-1, 1]; anything further is not rounding.
constexpr double kCosineClampTolerance = 1e-12;

/// Wraps an angle to (-pi, pi].
double WrapAngle(double angle_rad) {
  if (!(std::abs(angle_rad) < 64 * kPi)) angle_rad = std::remainder(angle_rad, 2 * kPi);
  while (angle_rad > kPi) angle_rad -= 2 * kPi;
  while (angle_rad <= -kPi) angle_rad += 2 * kPi;
  return angle_rad;
}

/// Ball centre offset s_i = R_BP (a R_Z(psi_i) e_x + h_p e_z) from the platform origin, in B; the socket
/// position in P is (a cos psi_i, a sin psi_i, h_p), as the loader verified.
Eigen::Vector3d SocketOffset(const RobotModel& model, int leg, const Eigen::Matrix3d& R_BP) {
  return R_BP * model.legs[leg].X_PlatformSocket.translation();
}

}  // namespace

const char* BranchName(Branch branch) {
  return branch == Branch::kOut ? "out" : "in";
}

std::string WorkingModeName(const WorkingMode& mode) {
  if (mode[0] == mode[1] && mode[1] == mode[2]) return BranchName(mode[0]);
  return std::string(BranchName(mode[0])) + "," + BranchName(mode[1]) + "," + BranchName(mode[2]);
}

WorkingMode ParseWorkingMode(const std::string& text, const std::string& option) {
  auto parse_one = [&](const std::string& word) {
    if (word == "out") return Branch::kOut;
    if (word == "in") return Branch::kIn;
    throw InputError(option + ": unknown branch '" + word + "' in '" + text +
                     "' (expected out, in, or three of them separated by commas, e.g. out,in,out)");
  };
  std::vector<std::string> words;
  std::string::size_type start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    words.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (words.size() == 1) {
    const Branch b = parse_one(words[0]);
    return {b, b, b};
  }
  if (words.size() != 3) {
    throw InputError(option + ": '" + text + "' names " + std::to_string(words.size()) +
                     " branches; give one for all legs or exactly three");
  }
  return {parse_one(words[0]), parse_one(words[1]), parse_one(words[2])};
}

Eigen::Matrix3d PlatformRotation(double alpha_rad, double beta_rad, double gamma_rad) {
  return (Eigen::AngleAxisd(gamma_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(beta_rad, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(alpha_rad, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

double ParasiticYaw(double alpha_rad, double beta_rad) {
  const double denominator = std::cos(alpha_rad) + std::cos(beta_rad);
  if (!(denominator > 0)) return std::nan("");  // beyond the branch cut, or a non-finite angle
  return std::atan(-std::sin(alpha_rad) * std::sin(beta_rad) / denominator);
}

void SolvePose(const RobotModel& model, const PlatformPose& pose, const WorkingMode& mode, PoseSolution* s,
               SolveDetail detail) {
  s->pose = pose;
  s->mode = mode;
  s->reachable = false;
  const double ca = std::cos(pose.alpha_rad), sa = std::sin(pose.alpha_rad);
  const double cb = std::cos(pose.beta_rad), sb = std::sin(pose.beta_rad);
  // Rule (branch cut): gamma is the root in (-pi/2, pi/2); it exists while cos(alpha) + cos(beta) > 0.
  // At and beyond the cut, and for a non-finite alpha, beta or z, the pose is reported unreachable
  // (parasitic_ok = false). Just inside the cut tan(gamma) is huge but finite (|sin a sin b| <= 1 over
  // a positive double), and cos/sin(gamma) come from hypot, which does not overflow.
  const double denominator = ca + cb;
  s->parasitic_ok = denominator > 0 && std::isfinite(denominator) && std::isfinite(pose.z_m);
  if (!s->parasitic_ok) {
    for (auto& leg : s->legs) leg = LegSolution{};
    return;
  }
  const double tan_gamma = -sa * sb / denominator;
  const double cg = 1.0 / std::hypot(1.0, tan_gamma), sg = tan_gamma * cg;
  s->gamma_rad = std::atan(tan_gamma);
  // R_Z(gamma) R_X(beta) R_Y(alpha), expanded.
  Eigen::Matrix3d M;  // R_X(beta) R_Y(alpha)
  M << ca, 0, sa, sb * sa, cb, -sb * ca, -cb * sa, sb, cb * ca;
  Eigen::Matrix3d Rz;
  Rz << cg, -sg, 0, sg, cg, 0, 0, 0, 1;
  s->R_BP.noalias() = Rz * M;

  // Parasitic translation: n_i . (p + s_i) = 0 for each leg; the three equations are consistent for the
  // gamma above, and sum(n_i n_i^T) = 3/2 I_xy gives p_xy = -(2/3) sum n_i (n_i . s_i).
  std::array<Eigen::Vector3d, 3> s_offsets;
  Eigen::Vector3d p = Eigen::Vector3d(0, 0, pose.z_m);
  for (int i = 0; i < 3; ++i) {
    s_offsets[i] = SocketOffset(model, i, s->R_BP);
    const Eigen::Vector3d n = model.legs[i].normal_B();
    p -= (2.0 / 3.0) * n * n.dot(s_offsets[i]);
  }
  p.z() = pose.z_m;
  s->p_BoPo_B = p;

  const double l = model.active_length_m, r = model.passive_length_m, b = model.base_radius_m;
  bool all_ok = true;
  for (int i = 0; i < 3; ++i) {
    const LegModel& leg_model = model.legs[i];
    LegSolution& leg = s->legs[i];
    leg.p_BoPi_B = p + s_offsets[i];
    const Eigen::Vector3d u = leg_model.radial_B();
    // Leg-plane coordinates of p_i relative to b_i: radial offset and height.
    const double dr = u.dot(leg.p_BoPi_B) - b;
    const double dz = leg.p_BoPi_B.z() - model.base_joint_height_m;
    const double d = std::sqrt(dr * dr + dz * dz);
    leg.distance_m = d;
    // Rule (reach): exact comparisons of d; d = l + r and d = |l - r| exactly are reachable (S1 = 0).
    const double cos_delta_raw = (l * l + d * d - r * r) / (2 * l * d);
    if (d > l + r) {
      leg.reach = LegReach::kTooFar;
    } else if (d < std::abs(l - r) || d == 0) {
      leg.reach = LegReach::kTooNear;
    } else if (!(std::abs(cos_delta_raw) <= 1 + kCosineClampTolerance)) {
      // Rule (law of cosines): clamped only within the tolerance; beyond it there is no IK.
      leg.reach = d >= l ? LegReach::kTooFar : LegReach::kTooNear;
    } else {
      leg.reach = LegReach::kOk;
    }
    if (leg.reach != LegReach::kOk) {
      all_ok = false;
      continue;
    }
    // Knee by the law of cosines, without trigonometry: rotate the unit vector b_i -> p_i (in the leg
    // plane) by -delta (out) or +delta (in), delta the angle at b_i.
    const double cos_delta = std::clamp(cos_delta_raw, -1.0, 1.0);
    const double sin_delta = std::sqrt(1 - cos_delta * cos_delta) * (mode[i] == Branch::kOut ? -1 : 1);
    const double ux = dr / d, uz = dz / d;
    const double knee_r = l * (cos_delta * ux - sin_delta * uz),
                 knee_z = l * (sin_delta * ux + cos_delta * uz);
    leg.p_BoAi_B = leg_model.p_BoBi_B + knee_r * u + knee_z * Eigen::Vector3d::UnitZ();
    if (detail == SolveDetail::kPositions) continue;
    leg.theta_rad = std::atan2(knee_z, knee_r);
    leg.phi_rad = std::atan2(dz - knee_z, dr - knee_r);
    leg.q_active_rad = leg_model.theta_sign * WrapAngle(leg.theta_rad - leg_model.theta_at_zero_rad);
    leg.q_passive_rad =
        leg_model.phi_rel_sign * WrapAngle(leg.phi_rad - leg.theta_rad - leg_model.phi_rel_at_zero_rad);
  }
  s->reachable = all_ok;
}

Eigen::Vector3d KneePosition(const RobotModel& model, int leg, double theta_rad) {
  const LegModel& m = model.legs[leg];
  return m.p_BoBi_B + model.active_length_m * (std::cos(theta_rad) * m.radial_B() +
                                               std::sin(theta_rad) * Eigen::Vector3d::UnitZ());
}

Eigen::Vector3d LegBallPosition(const RobotModel& model, int leg, double theta_rad, double phi_rad) {
  const LegModel& m = model.legs[leg];
  return KneePosition(model, leg, theta_rad) +
         model.passive_length_m *
             (std::cos(phi_rad) * m.radial_B() + std::sin(phi_rad) * Eigen::Vector3d::UnitZ());
}

Eigen::Vector3d PlatformBallPosition(const RobotModel& model, int leg, const Eigen::Vector3d& p_BoPo_B,
                                     const Eigen::Matrix3d& R_BP) {
  return p_BoPo_B + SocketOffset(model, leg, R_BP);
}

Eigen::Matrix<double, 9, 1> LoopClosureResidual(const RobotModel& model, const Eigen::Vector3d& theta_rad,
                                                const Eigen::Vector3d& phi_rad,
                                                const PoseSolution& platform) {
  Eigen::Matrix<double, 9, 1> g;
  for (int i = 0; i < 3; ++i) {
    g.segment<3>(3 * static_cast<Eigen::Index>(i)) =
        PlatformBallPosition(model, i, platform.p_BoPo_B, platform.R_BP) -
        LegBallPosition(model, i, theta_rad[i], phi_rad[i]);
  }
  return g;
}

Eigen::Vector3d LossConstraint(const RobotModel& model, const Eigen::Vector3d& theta_rad,
                               const PoseSolution& platform) {
  Eigen::Vector3d h;
  const double r = model.passive_length_m;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d d = PlatformBallPosition(model, i, platform.p_BoPo_B, platform.R_BP) -
                              KneePosition(model, i, theta_rad[i]);
    h[i] = d.squaredNorm() - r * r;
  }
  return h;
}

Eigen::Vector3d GainConstraint(const RobotModel& model, const Eigen::Vector3d& theta_rad,
                               const Eigen::Vector3d& phi_rad) {
  std::array<Eigen::Vector3d, 3> p;
  for (int i = 0; i < 3; ++i) p[i] = LegBallPosition(model, i, theta_rad[i], phi_rad[i]);
  // Side of the equilateral triangle of the ball centres, squared: 3 a^2 (eq. 8).
  const double side_sq = 3 * model.platform_radius_m * model.platform_radius_m;
  return Eigen::Vector3d((p[1] - p[0]).squaredNorm() - side_sq, (p[2] - p[1]).squaredNorm() - side_sq,
                         (p[0] - p[2]).squaredNorm() - side_sq);
}

Eigen::Vector3d Thetas(const PoseSolution& s) {
  return Eigen::Vector3d(s.legs[0].theta_rad, s.legs[1].theta_rad, s.legs[2].theta_rad);
}
Eigen::Vector3d Phis(const PoseSolution& s) {
  return Eigen::Vector3d(s.legs[0].phi_rad, s.legs[1].phi_rad, s.legs[2].phi_rad);
}

}  // namespace swz
