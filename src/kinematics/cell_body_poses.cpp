// SPDX-License-Identifier: BSD-3-Clause
// The bodies' poses over a cell of poses in affine forms (cell_body_poses.h).
#include "kinematics/cell_body_poses.h"

#include <cmath>

namespace swz::kinematics {
namespace {

/// Whether x y is exactly a double (so a product of the axis's entries needs no interval).
bool ExactProduct(double x, double y) {
  return std::fma(x, y, -(x * y)) == 0;
}

/// Rot(axis, q) from forms of cos q and sin q: a a^T + cos q (I - a a^T) + sin q [a]x. The products of
/// the axis's doubles are used as doubles where they are exactly -1, 0 or 1 (a coordinate axis), else
/// enclosed as intervals.
AffinePose Rotation(const Eigen::Vector3d& a, const Affine& cos_q, const Affine& sin_q) {
  AffinePose rot;
  // [a]x: row i, column j.
  const double cross[3][3] = {{0, -a.z(), a.y()}, {a.z(), 0, -a.x()}, {-a.y(), a.x(), 0}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double aa = a[i] * a[j], rest = (i == j ? 1.0 : 0.0) - aa;
      const Affine turn = sin_q * cross[i][j];
      // aa exact and in {-1, 0, 1}: then 1 - aa and 0 - aa are exact too.
      if (ExactProduct(a[i], a[j]) && (aa == 0 || aa == 1 || aa == -1)) {
        rot.R[i][j] = Affine(aa) + cos_q * rest + turn;
      } else {
        const Interval aa_range = Interval(a[i]) * Interval(a[j]);
        rot.R[i][j] = Affine::Of(aa_range) + cos_q * (Interval(i == j ? 1.0 : 0.0) - aa_range) + turn;
      }
    }
    rot.p[i] = 0.0;
  }
  return rot;
}

/// X Y for a constant X (exact doubles) and a pose Y over the cell.
AffinePose ConstantTimes(const Eigen::Isometry3d& X, const AffinePose& Y) {
  AffinePose Z;
  const Eigen::Matrix3d& R = X.linear();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) Z.R[i][j] = Y.R[0][j] * R(i, 0) + Y.R[1][j] * R(i, 1) + Y.R[2][j] * R(i, 2);
    Z.p[i] = Y.p[0] * R(i, 0) + Y.p[1] * R(i, 1) + Y.p[2] * R(i, 2) + X.translation()[i];
  }
  return Z;
}

/// cos and sin of k (x - x0) from those of x, for k = +-1 and x0 in an interval (a point: exact).
void Shifted(const Affine& cos_x, const Affine& sin_x, const Interval& x0, double k, Affine* cos_q,
             Affine* sin_q) {
  if (x0.lo == 0 && x0.hi == 0) {
    *cos_q = cos_x;
    *sin_q = sin_x * k;
    return;
  }
  const Affine c0 = Affine::Of(Cos(x0)), s0 = Affine::Of(Sin(x0));
  *cos_q = cos_x * c0 + sin_x * s0;
  *sin_q = (sin_x * c0 - cos_x * s0) * k;
}

}  // namespace

namespace {

CellLegs LegsOf(const RobotModel& model, const PoseCell& cell) {
  CellLegs legs;
  LegsOverCell(model, cell, &legs);  // where it fails, cos_sum is not positive: no poses (below)
  return legs;
}

}  // namespace

CellBodyPoses::CellBodyPoses(const RobotModel& model, const WorkingMode& mode, const PoseCell& cell)
    : CellBodyPoses(model, mode, LegsOf(model, cell)) {}

CellBodyPoses::CellBodyPoses(const RobotModel& model, const WorkingMode& mode, const CellLegs& legs)
    : model_(model), mode_(mode), legs_(legs) {
  valid_ = legs_.cos_sum.Range().lo > 0 && LegsReach();
}

bool CellBodyPoses::LegsReach() const {
  const double l = model_.active_length_m, r = model_.passive_length_m;
  const Interval reach_hi = Sqr(Interval(l) + Interval(r)), reach_lo = Sqr(Interval(l) - Interval(r));
  for (int i = 0; i < 3; ++i) {
    const Interval d_sq = legs_.d_sq[i].Range();
    if (!(d_sq.hi < reach_hi.lo && d_sq.lo > reach_lo.hi)) return false;
  }
  return true;
}

const AffinePose* CellBodyPoses::Body(int body) {
  if (!valid_) return nullptr;
  if (made_[body]) return &X_B_Body_[body];
  AffinePose& X = X_B_Body_[body];
  if (body == static_cast<int>(BodyId::kBase)) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) X.R[i][j] = i == j ? 1.0 : 0.0;
      X.p[i] = 0.0;
    }
  } else if (body == static_cast<int>(BodyId::kPlatform)) {
    for (int j = 0; j < 3; ++j) {
      const Vec3 column = legs_.R_BP.Apply(Eigen::Vector3d::Unit(j));
      for (int i = 0; i < 3; ++i) X.R[i][j] = column[i];
    }
    X.p = legs_.p;
  } else {
    MakeLeg(body <= static_cast<int>(BodyId::kActive3) ? body - static_cast<int>(BodyId::kActive1)
                                                       : body - static_cast<int>(BodyId::kPassive1));
  }
  made_[body] = true;
  return &X;
}

void CellBodyPoses::MakeLeg(int i) {
  const LegModel& leg = model_.legs[i];
  const CellKnee knee = KneeOverCell(model_, legs_, i, mode_[i]);
  Affine cos_q, sin_q;  // of q_a
  Shifted(knee.cos_theta, knee.sin_theta, leg.theta_at_zero_rad, leg.theta_sign, &cos_q, &sin_q);
  const int active = static_cast<int>(ActiveBody(i)), passive = static_cast<int>(PassiveBody(i));
  X_B_Body_[active] = ConstantTimes(leg.active.X_ParentJoint, Rotation(leg.active.axis_J, cos_q, sin_q));
  const CellAngle phi = KneePhi(model_, knee);
  // The passive body: R_PJa Rot(a_a, q_a) R_PJp Rot(a_p, q_p) = M Rot(b, q_a) Rot(a_p, q_p) with
  // M = R_PJa R_PJp and b = R_PJp^T a_a, parallel to a_p (sigma = +-1) to the loader's tolerance: so
  // M Rot(a_p, q_p + sigma q_a) but for Rot(b, q_a) - Rot(sigma a_p, q_a), whose entries are at most
  // 5 |b - sigma a_p| (Rodrigues: |sin| |b - c| + |1 - cos| |b b^T - c c^T|), so at most 15 |b - sigma a_p|
  // for every entry of the product (its Frobenius norm, the other factors orthogonal); 1e-13 more covers
  // the doubles' rounding (b, and M's, R's orthogonality). The angle q_p + sigma q_a is
  // phi_rel_sign (phi - theta - phi_rel at zero) + sigma theta_sign (theta - theta at zero): where the
  // signs agree theta cancels, and it is phi_rel_sign (phi - phi_rel at zero - theta at zero), from phi's
  // own forms. One rotation of that angle instead of a product of two turning matrices: a far smaller
  // remainder.
  const Eigen::Vector3d& a_p = leg.passive.axis_J;
  const Eigen::Vector3d b = leg.passive.X_ParentJoint.linear().transpose() * leg.active.axis_J;
  const double sigma = b.dot(a_p) >= 0 ? 1.0 : -1.0;
  const double tilt_error = SumUp(15 * (b - sigma * a_p).norm() + 1e-13);
  Affine cos_sum, sin_sum;
  if (sigma * leg.theta_sign == leg.phi_rel_sign) {
    Shifted(phi.cos, phi.sin, Interval(leg.phi_rel_at_zero_rad) + Interval(leg.theta_at_zero_rad),
            leg.phi_rel_sign, &cos_sum, &sin_sum);
  } else {
    const CellAngle rel = KneeRelative(knee, phi);
    Affine cos_p, sin_p;
    Shifted(rel.cos, rel.sin, leg.phi_rel_at_zero_rad, leg.phi_rel_sign, &cos_p, &sin_p);
    cos_sum = cos_p * cos_q - sin_p * sin_q * sigma;
    sin_sum = sin_p * cos_q + cos_p * sin_q * sigma;
  }
  const Eigen::Matrix3d &R_a = leg.active.X_ParentJoint.linear(), &R_p = leg.passive.X_ParentJoint.linear();
  const AffinePose turn = Rotation(a_p, cos_sum, sin_sum);
  AffinePose& X = X_B_Body_[passive];
  const AffinePose& A = X_B_Body_[active];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      Affine entry = tilt_error == 0 ? Affine(0.0) : Affine::Of(Interval(-tilt_error, tilt_error));
      for (int k = 0; k < 3; ++k) {
        // M(r, k) enclosed: a sum of three products of doubles.
        const Interval m = Interval(R_a(r, 0)) * Interval(R_p(0, k)) +
                           Interval(R_a(r, 1)) * Interval(R_p(1, k)) +
                           Interval(R_a(r, 2)) * Interval(R_p(2, k));
        entry = entry + turn.R[k][c] * m;
      }
      X.R[r][c] = entry;
    }
    // The passive joint's origin, fixed in the active body.
    const Eigen::Vector3d& t = leg.passive.X_ParentJoint.translation();
    X.p[r] = A.R[r][0] * t.x() + A.R[r][1] * t.y() + A.R[r][2] * t.z() + A.p[r];
  }
  made_[active] = made_[passive] = true;
}

}  // namespace swz::kinematics
