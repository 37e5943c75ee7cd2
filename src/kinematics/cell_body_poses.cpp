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

/// X Y for poses over the same cell: R = R_X R_Y, p = R_X p_Y + p_X.
AffinePose Compose(const AffinePose& X, const AffinePose& Y) {
  AffinePose Z;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Z.R[i][j] = X.R[i][0] * Y.R[0][j] + X.R[i][1] * Y.R[1][j] + X.R[i][2] * Y.R[2][j];
    }
    Z.p[i] = X.R[i][0] * Y.p[0] + X.R[i][1] * Y.p[1] + X.R[i][2] * Y.p[2] + X.p[i];
  }
  return Z;
}

/// cos and sin of k (x - x0) from those of x, for k = +-1 and an exact x0.
void Shifted(const Affine& cos_x, const Affine& sin_x, double x0, double k, Affine* cos_q, Affine* sin_q) {
  if (x0 == 0) {
    *cos_q = cos_x;
    *sin_q = sin_x * k;
    return;
  }
  const Affine c0 = Affine::Of(Cos(Interval(x0))), s0 = Affine::Of(Sin(Interval(x0)));
  *cos_q = cos_x * c0 + sin_x * s0;
  *sin_q = (sin_x * c0 - cos_x * s0) * k;
}

}  // namespace

CellBodyPoses::CellBodyPoses(const RobotModel& model, const WorkingMode& mode, const PoseCell& cell)
    : model_(model), mode_(mode), cell_(cell) {}

CellBodyPoses::CellBodyPoses(const RobotModel& model, const WorkingMode& mode, const CellLegs& legs)
    : model_(model), mode_(mode), legs_(legs), legs_made_(true) {
  valid_ = legs_.cos_sum.Range().lo > 0 && LegsReach();
}

bool CellBodyPoses::MakeLegs() {
  legs_made_ = true;
  valid_ = LegsOverCell(model_, cell_, &legs_) && LegsReach();
  return valid_;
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
  if (!legs_made_) MakeLegs();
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
  Affine cos_q, sin_q;
  Shifted(knee.cos_theta, knee.sin_theta, leg.theta_at_zero_rad, leg.theta_sign, &cos_q, &sin_q);
  const int active = static_cast<int>(ActiveBody(i)), passive = static_cast<int>(PassiveBody(i));
  X_B_Body_[active] = ConstantTimes(leg.active.X_ParentJoint, Rotation(leg.active.axis_J, cos_q, sin_q));
  // phi - theta from phi (the passive link's direction v / r) and theta.
  const Affine inv_r = Affine::Of(Interval(1.0) / Interval(model_.passive_length_m));
  const Affine cos_phi = knee.v_r * inv_r, sin_phi = knee.v_z * inv_r;
  const Affine cos_rel = cos_phi * knee.cos_theta + sin_phi * knee.sin_theta;
  const Affine sin_rel = sin_phi * knee.cos_theta - cos_phi * knee.sin_theta;
  Shifted(cos_rel, sin_rel, leg.phi_rel_at_zero_rad, leg.phi_rel_sign, &cos_q, &sin_q);
  X_B_Body_[passive] = Compose(X_B_Body_[active], ConstantTimes(leg.passive.X_ParentJoint,
                                                                Rotation(leg.passive.axis_J, cos_q, sin_q)));
  made_[active] = made_[passive] = true;
}

}  // namespace swz::kinematics
