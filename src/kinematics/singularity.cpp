// SPDX-License-Identifier: BSD-3-Clause
#include "swz/singularity.h"

#include <cmath>

#include "common/demand.h"

namespace swz {
namespace {

/// For v = x u_i + y e_z in leg i's plane, returns -y u_i + x e_z (v turned by +90 deg towards +Z).
Eigen::Vector3d PerpendicularInLegPlane(const LegModel& leg, const Eigen::Vector3d& v) {
  const Eigen::Vector3d& u = leg.radial_B();
  return -v.z() * u + u.dot(v) * Eigen::Vector3d::UnitZ();
}

}  // namespace

Eigen::Matrix3d LossJacobian(const RobotModel& model, const PoseSolution& s) {
  SWZ_ASSERT(s.reachable);
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const LegSolution& leg = s.legs[i];
    // da_i/dtheta_i = l (-sin theta u + cos theta e_z): the link vector a_i - b_i turned by +90 deg.
    const Eigen::Vector3d da_dtheta =
        PerpendicularInLegPlane(model.legs[i], leg.p_BoAi_B - model.legs[i].p_BoBi_B);
    J(i, i) = -2 * (leg.p_BoPi_B - leg.p_BoAi_B).dot(da_dtheta);
  }
  return J;
}

Eigen::Matrix3d GainJacobian(const RobotModel& model, const PoseSolution& s) {
  SWZ_ASSERT(s.reachable);
  std::array<Eigen::Vector3d, 3> p, w;  // ball centres and dp_i/dphi_i
  for (int i = 0; i < 3; ++i) {
    const LegSolution& leg = s.legs[i];
    p[i] = leg.p_BoPi_B;
    // dp_i/dphi_i = r (-sin phi u + cos phi e_z): the passive link vector turned by +90 deg.
    w[i] = PerpendicularInLegPlane(model.legs[i], leg.p_BoPi_B - leg.p_BoAi_B);
  }
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  // Row k is eta_k = |p_j - p_i|^2 - 3a^2 with (i, j) = (k, k+1 mod 3).
  for (int k = 0; k < 3; ++k) {
    const int i = k, j = (k + 1) % 3;
    const Eigen::Vector3d d = p[j] - p[i];
    J(k, i) = -2 * d.dot(w[i]);
    J(k, j) = 2 * d.dot(w[j]);
  }
  return J;
}

double LossSingularity(const RobotModel& model, const PoseSolution& s) {
  const Eigen::Matrix3d J = LossJacobian(model, s);
  return J(0, 0) * J(1, 1) * J(2, 2);
}

double GainSingularity(const RobotModel& model, const PoseSolution& s) {
  return GainJacobian(model, s).determinant();
}

}  // namespace swz
