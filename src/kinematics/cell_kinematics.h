// SPDX-License-Identifier: BSD-3-Clause
// The kinematics of a cell of poses in affine forms (private header of the swz library): the platform
// and each leg's knee over a PoseCell (cell_enclosure.h), as SolvePose (kinematics.cpp) computes them at
// one pose, in real arithmetic. Shared by the cell's enclosures (cell_enclosure.cpp) and its body poses
// (cell_body_poses.cpp). Every form contains its quantity's value at every pose of the cell
// (interval.h's contract).
#pragma once

#include <array>

#include "kinematics/cell_enclosure.h"
#include "kinematics/interval.h"
#include "swz/kinematics.h"
#include "swz/robot_model.h"

namespace swz::kinematics {

using Vec3 = std::array<Affine, 3>;

inline Affine Dot(const Vec3& u, const Vec3& v) {
  return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}
inline Affine Dot(const Eigen::Vector3d& u, const Vec3& v) {
  return v[0] * u.x() + v[1] * u.y() + v[2] * u.z();
}

/// R_BP = R_Z(gamma) R_X(beta) R_Y(alpha) over a cell (kinematics.cpp), its products of the tilt's
/// cosines and sines formed once per cell.
struct BaseRotation {
  BaseRotation() = default;
  BaseRotation(const PolarTrig& trig, const Affine& cos_gamma, const Affine& sin_gamma)
      : ca(trig.ca),
        sa(trig.sa),
        cb(trig.cb),
        sb(trig.sb),
        sb_sa(trig.sb * trig.sa),
        sb_ca(trig.sb * trig.ca),
        minus_cb_sa(-(trig.cb * trig.sa)),
        cb_ca(trig.cb * trig.ca),
        cg(cos_gamma),
        sg(sin_gamma) {}
  /// R_BP q for a vector q fixed in the platform.
  Vec3 Apply(const Eigen::Vector3d& q) const {
    const Affine m0 = ca * q.x() + sa * q.z();
    const Affine m1 = sb_sa * q.x() + cb * q.y() - sb_ca * q.z();
    const Affine m2 = minus_cb_sa * q.x() + sb * q.y() + cb_ca * q.z();
    return {cg * m0 - sg * m1, sg * m0 + cg * m1, m2};
  }
  Affine ca, sa, cb, sb, sb_sa, sb_ca, minus_cb_sa, cb_ca, cg, sg;
};

/// The platform and the legs' distances over a cell.
struct CellLegs {
  Affine cos_sum;                ///< cos(alpha) + cos(beta): gamma is defined where it is positive.
  BaseRotation R_BP;             ///< Set when gamma is defined over the cell.
  std::array<Vec3, 3> s;         ///< The socket offsets R_BP q_i, in B (m).
  Vec3 p;                        ///< The platform origin p_BoPo_B (m): the parasitic p_xy and z.
  std::array<Affine, 3> dr, dz;  ///< Each ball centre's leg-plane coordinates from b_i (m).
  std::array<Affine, 3> d_sq;    ///< Each leg's d_i^2 = dr^2 + dz^2 (m^2).
};

/// The platform and the legs' distances over `cell`. Returns false, with only cos_sum set, when gamma
/// may be undefined somewhere in the cell (cos_sum's range not positive).
bool LegsOverCell(const RobotModel& model, const PoseCell& cell, CellLegs* legs);

/// One leg's knee over a cell: cos and sin of theta (the active link's angle in the leg plane), and the
/// passive link vector p_i - a_i in leg-plane coordinates (v_r, v_z) = r (cos phi, sin phi) (m).
struct CellKnee {
  Affine cos_theta, sin_theta, v_r, v_z;
};

/// The knee of leg `leg` on `branch` (SolvePose's law of cosines). Precondition: the leg's d_sq lies
/// strictly inside ((l - r)^2, (l + r)^2) over the cell (S1 proven there); otherwise the forms are
/// unbounded, never wrong.
CellKnee KneeOverCell(const RobotModel& model, const CellLegs& legs, int leg, Branch branch);

/// An angle over a cell, as the forms of its cosine and sine.
struct CellAngle {
  Affine cos, sin;
};

/// phi, the passive link's direction in the leg plane: (v_r, v_z) / r.
CellAngle KneePhi(const RobotModel& model, const CellKnee& knee);

/// phi - theta: the passive link's direction relative to the active link's (the passive joint's angle
/// before its zero and sign).
CellAngle KneeRelative(const CellKnee& knee, const CellAngle& phi);

}  // namespace swz::kinematics
