// SPDX-License-Identifier: BSD-3-Clause
// The boundary functions of the singularities (Patel et al. 2017, Sec. 3.1-3.2), written by hand.
#pragma once

#include <Eigen/Core>

#include "swz/kinematics.h"

namespace swz {

/// dh/dtheta of eq. (6), 3x3 and diagonal since h_i depends on theta_i only:
/// dh_i/dtheta_i = -2 (p_i - a_i) . da_i/dtheta_i. Precondition: solution.reachable.
Eigen::Matrix3d LossJacobian(const RobotModel& model, const PoseSolution& solution);
/// deta/dphi of eqs. (8)-(10), 3x3, with dp_i/dphi_i = R_Z(psi_i) r (-sin phi_i, 0, cos phi_i).
/// Precondition: solution.reachable.
Eigen::Matrix3d GainJacobian(const RobotModel& model, const PoseSolution& solution);

/// S1 = det(dh/dtheta), m^6; zero on the workspace boundary (a leg fully stretched or folded).
double LossSingularity(const RobotModel& model, const PoseSolution& solution);
/// S2 = det(deta/dphi), m^6; zero where branches of the forward kinematics merge.
double GainSingularity(const RobotModel& model, const PoseSolution& solution);

}  // namespace swz
