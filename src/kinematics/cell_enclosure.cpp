// SPDX-License-Identifier: BSD-3-Clause
// Affine enclosures of S1, S2 and the joint limits over a cell of poses (cell_enclosure.h).
#include "kinematics/cell_enclosure.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "kinematics/cell_kinematics.h"

namespace swz::kinematics {
namespace {

/// cos and sin of a real angle given as a double (exact), as constants with their rounding.
void CosSin(const Interval& angle, Affine* c, Affine* s) {
  *c = Affine::Of(Cos(angle));
  *s = Affine::Of(Sin(angle));
}

/// Keeps, of the constraints "form > 0" seen, whether all hold and the one closest to failing.
class Tightest {
 public:
  explicit Tightest(CellProof* proof) : proof_(proof) {}
  /// The constraint f > 0 over the cell (the form's range strictly positive).
  bool Positive(const Affine& f) {
    const double radius = f.Radius();
    const bool holds = f.Range().lo > 0;
    // The smaller margin / radius, the closer the constraint is to failing (a failed one is below 1).
    const double score = radius > 0 ? f.c / radius : (f.c > 0 ? HUGE_VAL : -HUGE_VAL);
    if (!(score >= score_)) {
      score_ = score;
      proof_->tilt_share = std::abs(f.a);
      proof_->direction_share = std::abs(f.b);
      proof_->heave_share = std::abs(f.h);
      proof_->remainder = f.err;
    }
    return holds;
  }

 private:
  CellProof* proof_;
  double score_ = HUGE_VAL;
};

}  // namespace

CellProver::CellProver(const RobotModel& model, const WorkingMode& mode, double joint_margin_rad,
                       double min_knee_sine)
    : model_(model), mode_(mode) {
  DemandOneLegGeometry(model, "CellProver");  // the enclosures bound the point checks' robot
  const double l = model.active_length_m, r = model.passive_length_m;
  if (min_knee_sine > 0) {
    // d^2 = l^2 + r^2 - 2 l r cos psi with |cos psi| <= sqrt(1 - X^2) where the knee sine is X or more.
    const Interval base = Sqr(Interval(l)) + Sqr(Interval(r));
    const Interval cross =
        Interval(2 * l) * Interval(r) *
        Sqrt((Interval(1.0) - Interval(min_knee_sine)) * (Interval(1.0) + Interval(min_knee_sine)));
    reach_hi_sq_ = base + cross;
    reach_lo_sq_ = base - cross;
  } else {
    reach_hi_sq_ = Sqr(Interval(l) + Interval(r));
    reach_lo_sq_ = Sqr(Interval(l) - Interval(r));
  }
  // cos(half - margin) as a constant form; a half-range the margin takes all of (half - margin <= 0) gets
  // the threshold 1, which no cosine exceeds: the joint fails over every cell.
  const Interval margin(joint_margin_rad);
  auto cos_within = [&](const Interval& half) {
    const Interval room = joint_margin_rad > 0 ? half - margin : half;
    return room.lo > 0 ? Affine::Of(Cos(room)) : Affine::Of(Interval(1.0));
  };
  auto revolute = [&](const RevoluteJointModel& joint, double at_zero_rad, double sign) {
    RevoluteTest test;
    if (!joint.has_limits || !(joint.upper_rad - joint.lower_rad < 2 * kPi)) return test;
    test.limited = true;
    // cos(q - c) = cos(angle - kappa), kappa = angle at zero + sign c (q = sign (angle - at zero)).
    const Interval c = (Interval(joint.lower_rad) + Interval(joint.upper_rad)) * 0.5;
    const Interval kappa = Interval(at_zero_rad) + c * sign;
    CosSin(kappa, &test.cos_kappa, &test.sin_kappa);
    test.cos_h = cos_within((Interval(joint.upper_rad) - Interval(joint.lower_rad)) * 0.5);
    return test;
  };
  for (int i = 0; i < 3; ++i) {
    const LegModel& leg = model.legs[i];
    active_[i] = revolute(leg.active, leg.theta_at_zero_rad, leg.theta_sign);
    passive_[i] = revolute(leg.passive, leg.phi_rel_at_zero_rad, leg.phi_rel_sign);
    BallTest& ball = ball_[i];
    if (!(leg.ball_max_tilt_rad < kPi)) continue;
    ball.limited = true;
    // At q_active = q_passive = 0 the passive body is X_ParentJoint(active) X_ParentJoint(passive) and
    // its link points at phi = theta at zero + phi_rel at zero.
    const Eigen::Vector3d stud = leg.active.X_ParentJoint.linear() * leg.passive.X_ParentJoint.linear() *
                                 leg.X_PassiveBall.linear().col(2);
    ball.stud_r = leg.radial_B().dot(stud);
    ball.stud_z = stud.z();
    ball.stud_n = leg.normal_B().dot(stud);
    CosSin(Interval(leg.theta_at_zero_rad) + Interval(leg.phi_rel_at_zero_rad), &ball.cos_ref, &ball.sin_ref);
    ball.socket_P = leg.X_PlatformSocket.linear().col(2);
    ball.cos_max = cos_within(Interval(leg.ball_max_tilt_rad));
  }
}

CellProof CellProver::Prove(const PoseCell& cell, const CellProofRequest& request, CellLegs* legs_out) const {
  const RobotModel& model = model_;
  CellProof proof;
  Tightest tightest(&proof);
  CellLegs own_legs;
  CellLegs& legs = legs_out != nullptr ? *legs_out : own_legs;
  const bool yaw_defined = LegsOverCell(model, cell, &legs);
  proof.cos_sum = legs.cos_sum.Range();
  if (!tightest.Positive(legs.cos_sum) || !yaw_defined) return proof;
  const Interval &reach_hi = reach_hi_sq_, &reach_lo = reach_lo_sq_;
  bool s1 = true;
  for (int i = 0; i < 3; ++i) {
    proof.leg_distance_sq_m2[i] = legs.d_sq[i].Range();
    s1 = tightest.Positive(reach_hi.lo - legs.d_sq[i]) && s1;
    s1 = tightest.Positive(legs.d_sq[i] - reach_lo.hi) && s1;
  }
  proof.s1 = s1;
  if (!s1 || !(request.s2 || request.joints)) return proof;

  // Knees by the law of cosines on each working mode's branch (KneeOverCell); w_i = Perp(v) =
  // -v_z u_i + v_r e_z.
  std::array<Vec3, 3> w;
  bool joints = true;
  for (int i = 0; i < 3; ++i) {
    const CellKnee knee = KneeOverCell(model, legs, i, mode_[i]);
    const Affine &cos_theta = knee.cos_theta, &sin_theta = knee.sin_theta, &v_r = knee.v_r, &v_z = knee.v_z;
    const Eigen::Vector3d& u = model.legs[i].radial_B();
    w[i] = {-(v_z * u.x()), -(v_z * u.y()), v_r};  // u_i is horizontal (robot_model.h)
    if (!request.joints) continue;
    const CellAngle phi = KneePhi(model, knee);
    const RevoluteTest& a = active_[i];
    if (a.limited) {
      const Affine m = cos_theta * a.cos_kappa + sin_theta * a.sin_kappa - a.cos_h;
      proof.joint_margin[i] = m.Range();
      joints = tightest.Positive(m) && joints;
    } else {
      proof.joint_margin[i] = Interval(HUGE_VAL);
    }
    const RevoluteTest& q = passive_[i];
    if (q.limited) {
      const CellAngle rel = KneeRelative(knee, phi);
      const Affine m = rel.cos * q.cos_kappa + rel.sin * q.sin_kappa - q.cos_h;
      proof.joint_margin[3 + i] = m.Range();
      joints = tightest.Positive(m) && joints;
    } else {
      proof.joint_margin[3 + i] = Interval(HUGE_VAL);
    }
    const BallTest& b = ball_[i];
    if (b.limited) {
      // The stud turned in the leg plane by phi - phi_ref (its normal part unchanged), against the socket.
      const Affine cos_turn = phi.cos * b.cos_ref + phi.sin * b.sin_ref;
      const Affine sin_turn = phi.sin * b.cos_ref - phi.cos * b.sin_ref;
      const Affine stud_r = cos_turn * b.stud_r - sin_turn * b.stud_z;
      const Affine stud_z = sin_turn * b.stud_r + cos_turn * b.stud_z;
      const Eigen::Vector3d& n = model.legs[i].normal_B();
      const Vec3 stud{stud_r * u.x() + Affine(b.stud_n * n.x()), stud_r * u.y() + Affine(b.stud_n * n.y()),
                      stud_z};
      const Vec3 socket = legs.R_BP.Apply(b.socket_P);
      // The stud's constants are rounded products (two 3x3 rotations and a column, then a dot with u or
      // n, and stud_n n): each coordinate within 12 DBL_EPSILON of the exact product, its norm 1; so the
      // dot with the socket (a rotated unit vector, its form within rounding of norm 1) moves by at most
      // 12 sqrt(3) DBL_EPSILON (1 + its rounding): kStudRoundingErr, in the form's error.
      Affine m = Dot(stud, socket) - b.cos_max;
      m.err = SumUp(m.err + kStudRoundingErr);
      proof.joint_margin[6 + i] = m.Range();
      joints = tightest.Positive(m) && joints;
    } else {
      proof.joint_margin[6 + i] = Interval(HUGE_VAL);
    }
  }
  proof.joints = request.joints && joints;
  if (!request.s2) return proof;
  std::array<Affine, 3> J_ii, J_ij;  // row k: J(k, k) and J(k, k + 1)
  for (int k = 0; k < 3; ++k) {
    const int i = k, j = (k + 1) % 3;
    const Vec3& s_i = legs.s[i];
    const Vec3& s_j = legs.s[j];
    const Vec3 d_k{s_j[0] - s_i[0], s_j[1] - s_i[1], s_j[2] - s_i[2]};
    J_ii[k] = Dot(d_k, w[i]) * -2.0;
    J_ij[k] = Dot(d_k, w[j]) * 2.0;
  }
  const Affine det = J_ii[0] * J_ii[1] * J_ii[2] + J_ij[0] * J_ij[1] * J_ij[2];
  proof.s2_m6 = det.Range();
  proof.s2 = tightest.Positive(request.s2_sign > 0 ? det : -det);
  if (proof.s2 && request.sigma_threshold_m2 > 0) {
    // J = [[a0, b0, 0], [0, a1, b1], [b2, 0, a2]] (a_k = J(k, k), b_k = J(k, k + 1)): its nine cofactors.
    const std::array<Affine, 3>&a = J_ii, &b = J_ij;
    const Affine cofactors[9] = {a[1] * a[2], b[1] * b[2], a[1] * b[2], b[0] * a[2], a[0] * a[2],
                                 b[0] * b[2], b[0] * b[1], a[0] * b[1], a[0] * a[1]};
    Affine adj_sq = cofactors[0] * cofactors[0];
    for (int k = 1; k < 9; ++k) adj_sq = adj_sq + cofactors[k] * cofactors[k];
    const double c_sq = Sqr(Interval(request.sigma_threshold_m2)).hi;
    proof.s2 = tightest.Positive(det * det - adj_sq * c_sq);
  }
  return proof;
}

}  // namespace swz::kinematics
