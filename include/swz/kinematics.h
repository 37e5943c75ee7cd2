// SPDX-License-Identifier: BSD-3-Clause
// Inverse kinematics of the 3-RRS (Patel et al. 2017, Sec. 2): from the pose x = (alpha, beta, z) to the
// parasitic motions (p_x, p_y, gamma), the active angles theta and the passive angles phi.
// All angles in radians, lengths in metres, vectors in the base frame B unless the name says otherwise.
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

#include "swz/robot_model.h"

namespace swz {

/// The controlled coordinates: roll alpha, pitch beta, heave z. R_BP = R_Z(gamma) R_X(beta) R_Y(alpha).
struct PlatformPose {
  double alpha_rad = 0;
  double beta_rad = 0;
  double z_m = 0;
};

/// Inverse-kinematics branch of one leg. kOut: the knee a_i lies on the far side of the line b_i-p_i from
/// the central axis (knee pointing away from the centre); kIn: the other one.
enum class Branch { kOut, kIn };
/// One branch per leg: the 8 working modes.
using WorkingMode = std::array<Branch, 3>;

const char* BranchName(Branch branch);
/// "out,out,in" style; all equal gives the single word ("out").
std::string WorkingModeName(const WorkingMode& mode);
/// Parses "out", "in" (all legs) or "out,in,out" (per leg). @throws InputError naming `option`.
WorkingMode ParseWorkingMode(const std::string& text, const std::string& option = "working mode");

/// Why a leg cannot reach its ball centre.
enum class LegReach { kOk, kTooFar, kTooNear };

/// Per-leg scratch data of one inverse-kinematics evaluation.
struct LegSolution {
  LegReach reach = LegReach::kOk;
  double distance_m = 0;    ///< |p_i - b_i|.
  double theta_rad = 0;     ///< Active angle (paper convention); with SolveDetail::kJointAngles.
  double phi_rad = 0;       ///< Passive angle (paper convention, absolute in the leg plane).
  double q_active_rad = 0;  ///< URDF joint values; with SolveDetail::kJointAngles.
  double q_passive_rad = 0;
  Eigen::Vector3d p_BoAi_B = Eigen::Vector3d::Zero();  ///< Knee a_i.
  Eigen::Vector3d p_BoPi_B = Eigen::Vector3d::Zero();  ///< Ball centre p_i (from the platform side).
};

/// Scratch data of one pose evaluation. Recomputed by SolvePose; holds no reference to the model.
struct PoseSolution {
  PlatformPose pose;
  WorkingMode mode{};
  bool parasitic_ok = false;  ///< false when cos(alpha) + cos(beta) <= 0 (gamma undefined; rule below).
  double gamma_rad = 0;       ///< Parasitic yaw.
  Eigen::Vector3d p_BoPo_B = Eigen::Vector3d::Zero();  ///< Platform frame origin p = (p_x, p_y, z).
  Eigen::Matrix3d R_BP = Eigen::Matrix3d::Identity();
  std::array<LegSolution, 3> legs;
  bool reachable = false;  ///< parasitic_ok and every leg kOk.
};

/// Rotation R_Z(gamma) R_X(beta) R_Y(alpha) (eq. 3).
Eigen::Matrix3d PlatformRotation(double alpha_rad, double beta_rad, double gamma_rad);

/// Parasitic yaw of a 3-RRS whose legs are 120 deg apart: the root near 0 of
/// sin(gamma)(m11 + m22) + cos(gamma)(m21 - m12) = 0 with M = R_X(beta) R_Y(alpha), i.e.
/// gamma = atan(-sin(alpha) sin(beta) / (cos(alpha) + cos(beta))), in (-pi/2, pi/2). Independent of the
/// robot's dimensions. Branch cut: cos(alpha) + cos(beta) <= 0 (|alpha| + |beta| >= 180 deg on the axes
/// of the disk, e.g. alpha = beta = 90 deg up to rounding); there, and for non-finite angles, it returns
/// NaN, and SolvePose reports the pose unreachable (parasitic_ok = false) instead of calling it.
double ParasiticYaw(double alpha_rad, double beta_rad);

/// How much SolvePose computes: positions only (knees, ball centres: enough for S1, S2 and the search),
/// or also the joint angles theta, phi and the URDF joint values.
enum class SolveDetail { kPositions, kJointAngles };

/// Solves the parasitic motions, then each leg's inverse kinematics on the branch `mode` selects.
///
/// Numerics rules (tests/kinematics/numerics_test.cpp checks each):
///  - Non-finite alpha, beta or z, and poses at or beyond the branch cut of gamma (ParasiticYaw), give
///    parasitic_ok = false and reachable = false; every other field of the solution is then left at its
///    default (finite) value. No NaN or infinity ever reaches a reachable solution.
///  - Leg reach: d_i = |p_i - b_i| in the leg plane is compared exactly: d > l + r is kTooFar,
///    d < |l - r| or d = 0 kTooNear; the boundaries themselves are reachable (S1 = 0 there).
///  - The knee angle's cosine (l^2 + d^2 - r^2) / (2 l d) is clamped to [-1, 1] only when it is within
///    1e-12 of it (rounding); further out the leg is unreachable. sin = sqrt(1 - cos^2) of the clamped
///    value, so never NaN. Angles come from atan2 (defined everywhere, atan2(0, 0) = 0), never acos/asin.
///  - A zero-length vector cannot be normalised here: d = 0 is kTooNear before any division by d.
void SolvePose(const RobotModel& model, const PlatformPose& pose, const WorkingMode& mode,
               PoseSolution* solution, SolveDetail detail = SolveDetail::kJointAngles);
inline PoseSolution SolvePose(const RobotModel& model, const PlatformPose& pose, const WorkingMode& mode) {
  PoseSolution s;
  SolvePose(model, pose, mode, &s);
  return s;
}

// ---- The paper's constraint functions, evaluated at arbitrary (theta, phi, x, gamma, p_xy). ----------
// Used by the tests and by the Jacobians; each is a plain function of its arguments.

/// Knee a_i(theta_i), eq. (1).
Eigen::Vector3d KneePosition(const RobotModel& model, int leg, double theta_rad);
/// Ball centre p_i(theta_i, phi_i) from the leg side, eq. (2).
Eigen::Vector3d LegBallPosition(const RobotModel& model, int leg, double theta_rad, double phi_rad);
/// Ball centre p~_i from the platform side, eq. (3), with the full platform pose.
Eigen::Vector3d PlatformBallPosition(const RobotModel& model, int leg, const Eigen::Vector3d& p_BoPo_B,
                                     const Eigen::Matrix3d& R_BP);

/// g(theta, phi, x) of eq. (5): the 9 components p~_i - p_i, stacked by leg.
Eigen::Matrix<double, 9, 1> LoopClosureResidual(const RobotModel& model, const Eigen::Vector3d& theta_rad,
                                                const Eigen::Vector3d& phi_rad, const PoseSolution& platform);
/// h(theta, x) of eq. (6): |p~_i - a_i|^2 - r^2, with p~_i from the platform pose in `platform`.
Eigen::Vector3d LossConstraint(const RobotModel& model, const Eigen::Vector3d& theta_rad,
                               const PoseSolution& platform);
/// eta(theta, phi) of eqs. (8)-(10): |p_j - p_i|^2 - 3 a^2 for (i, j) = (1, 2), (2, 3), (3, 1).
Eigen::Vector3d GainConstraint(const RobotModel& model, const Eigen::Vector3d& theta_rad,
                               const Eigen::Vector3d& phi_rad);

/// Stacks the legs' theta / phi of a solution.
Eigen::Vector3d Thetas(const PoseSolution& s);
Eigen::Vector3d Phis(const PoseSolution& s);

}  // namespace swz
