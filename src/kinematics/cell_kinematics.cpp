// SPDX-License-Identifier: BSD-3-Clause
// The platform and knees over a cell of poses in affine forms (cell_kinematics.h).
#include "kinematics/cell_kinematics.h"

namespace swz::kinematics {

bool LegsOverCell(const RobotModel& model, const PoseCell& cell, CellLegs* legs) {
  const Affine z = Affine::Coordinate(cell.z, 3);
  Affine tilt = Affine::Coordinate(cell.t, 1);
  if (cell.scale_per_m != 0) tilt = tilt * (1.0 + (z - cell.z_ref_m) * cell.scale_per_m);
  const PolarTrig t(tilt, cell.w);
  if (!t.YawDefined(&legs->cos_sum)) return false;
  // gamma = atan(tan_gamma), R_BP = R_Z(gamma) R_X(beta) R_Y(alpha) (kinematics.cpp).
  const Affine tan_gamma = -(t.sa * t.sb) / legs->cos_sum;
  const Affine cg = 1 / Sqrt(1 + Sqr(tan_gamma)), sg = tan_gamma * cg;
  legs->R_BP = BaseRotation(t, cg, sg);
  for (int i = 0; i < 3; ++i) legs->s[i] = legs->R_BP.Apply(model.legs[i].X_PlatformSocket.translation());
  // Parasitic translation p_xy = -(2/3) sum n_j (n_j . s_j); p_z = z.
  const Interval two_thirds = Interval(2.0) / 3.0;
  Vec3& p = legs->p;
  p = {0.0, 0.0, z};
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d& n = model.legs[j].normal_B();
    const Affine along = Dot(n, legs->s[j]) * two_thirds;
    p[0] = p[0] - along * n.x();
    p[1] = p[1] - along * n.y();
  }
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& u = model.legs[i].radial_B();
    const Vec3& s = legs->s[i];
    const Vec3 p_i{p[0] + s[0], p[1] + s[1], p[2] + s[2]};
    legs->dr[i] = Dot(u, p_i) - model.base_radius_m;
    legs->dz[i] = p_i[2] - model.base_joint_height_m;
    legs->d_sq[i] = Sqr(legs->dr[i]) + Sqr(legs->dz[i]);
  }
  return true;
}

CellKnee KneeOverCell(const RobotModel& model, const CellLegs& legs, int leg, Branch branch) {
  // The knee's leg-plane coordinates (knee_r, knee_z) = l (cos theta, sin theta), from the angle
  // between the leg's chord and the active link (law of cosines), on the working mode's side.
  const double l = model.active_length_m, r = model.passive_length_m;
  const Affine l_sq_minus_r_sq = Affine::Of(Interval(l) * Interval(l) - Interval(r) * Interval(r));
  const Affine half_inv_l = Affine::Of(Interval(0.5) / Interval(l));
  const Affine& d_sq = legs.d_sq[leg];
  const Affine inv_d = Reciprocal(Sqrt(d_sq));
  const Affine cos_d = (d_sq + l_sq_minus_r_sq) * inv_d * half_inv_l;
  const Affine sin_abs = Sqrt(1 - Sqr(cos_d));
  const Affine sin_d = branch == Branch::kOut ? -sin_abs : sin_abs;
  const Affine ux = legs.dr[leg] * inv_d, uz = legs.dz[leg] * inv_d;
  CellKnee knee;
  knee.cos_theta = cos_d * ux - sin_d * uz;
  knee.sin_theta = sin_d * ux + cos_d * uz;
  knee.v_r = legs.dr[leg] - knee.cos_theta * l;
  knee.v_z = legs.dz[leg] - knee.sin_theta * l;
  return knee;
}

CellAngle KneePhi(const RobotModel& model, const CellKnee& knee) {
  const Affine inv_r = Affine::Of(Interval(1.0) / Interval(model.passive_length_m));
  return {knee.v_r * inv_r, knee.v_z * inv_r};
}

CellAngle KneeRelative(const CellKnee& knee, const CellAngle& phi) {
  return {phi.cos * knee.cos_theta + phi.sin * knee.sin_theta,
          phi.sin * knee.cos_theta - phi.cos * knee.sin_theta};
}

}  // namespace swz::kinematics
