// Affine enclosures of S1, S2 and the joint limits over a cell of poses (cell_enclosure.h).
#include "kinematics/cell_enclosure.h"

#include <algorithm>
#include <cmath>

namespace swz::kinematics {
namespace {

using Vec3 = std::array<Affine, 3>;

Affine Dot(const Vec3& u, const Vec3& v) {
  return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}
Affine Dot(const Eigen::Vector3d& u, const Vec3& v) {
  return v[0] * u.x() + v[1] * u.y() + v[2] * u.z();
}

/// R_BP = R_Z(gamma) R_X(beta) R_Y(alpha) over a cell (kinematics.cpp), its products of the tilt's
/// cosines and sines formed once per cell.
struct BaseRotation {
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

CellProver::CellProver(const RobotModel& model, const WorkingMode& mode) : model_(model), mode_(mode) {
  auto revolute = [](const RevoluteJointModel& joint, double at_zero_rad, double sign) {
    RevoluteTest test;
    if (!joint.has_limits || !(joint.upper_rad - joint.lower_rad < 2 * kPi)) return test;
    test.limited = true;
    // cos(q - c) = cos(angle - kappa), kappa = angle at zero + sign c (q = sign (angle - at zero)).
    const Interval c = (Interval(joint.lower_rad) + Interval(joint.upper_rad)) * 0.5;
    const Interval kappa = Interval(at_zero_rad) + c * sign;
    CosSin(kappa, &test.cos_kappa, &test.sin_kappa);
    test.cos_h = Affine::Of(Cos((Interval(joint.upper_rad) - Interval(joint.lower_rad)) * 0.5));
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
    ball.cos_max = Affine::Of(Cos(Interval(leg.ball_max_tilt_rad)));
  }
}

CellProof CellProver::Prove(const PoseCell& cell, const CellProofRequest& request) const {
  const RobotModel& model = model_;
  CellProof proof;
  Tightest tightest(&proof);
  const Affine z = Affine::Coordinate(cell.z, 3);
  Affine tilt = Affine::Coordinate(cell.t, 1);
  if (cell.scale_per_m != 0) tilt = tilt * (1.0 + (z - cell.z_ref_m) * cell.scale_per_m);
  const PolarTrig t(tilt, cell.w);
  Affine cos_sum;
  t.YawDefined(&cos_sum);
  proof.cos_sum = cos_sum.Range();
  if (!tightest.Positive(cos_sum)) return proof;
  // gamma = atan(tan_gamma), R_BP = R_Z(gamma) R_X(beta) R_Y(alpha) (kinematics.cpp).
  const Affine tan_gamma = -(t.sa * t.sb) / cos_sum;
  const Affine cg = 1 / Sqrt(1 + Sqr(tan_gamma)), sg = tan_gamma * cg;
  const BaseRotation R_BP(t, cg, sg);
  std::array<Vec3, 3> s;  // socket offsets R_BP q_i, in B
  for (int i = 0; i < 3; ++i) s[i] = R_BP.Apply(model.legs[i].X_PlatformSocket.translation());
  // Parasitic translation p_xy = -(2/3) sum n_j (n_j . s_j); p_z = z.
  const Interval two_thirds = Interval(2.0) / 3.0;
  Vec3 p{0.0, 0.0, z};
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d& n = model.legs[j].normal_B();
    const Affine along = Dot(n, s[j]) * two_thirds;
    p[0] = p[0] - along * n.x();
    p[1] = p[1] - along * n.y();
  }
  const double l = model.active_length_m, r = model.passive_length_m;
  const Interval reach_hi = Sqr(Interval(l) + Interval(r)), reach_lo = Sqr(Interval(l) - Interval(r));
  std::array<Affine, 3> dr, dz, d_sq;
  bool s1 = true;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& u = model.legs[i].radial_B();
    const Vec3 p_i{p[0] + s[i][0], p[1] + s[i][1], p[2] + s[i][2]};
    dr[i] = Dot(u, p_i) - model.base_radius_m;
    dz[i] = p_i[2] - model.base_joint_height_m;
    d_sq[i] = Sqr(dr[i]) + Sqr(dz[i]);
    proof.leg_distance_sq_m2[i] = d_sq[i].Range();
    s1 = tightest.Positive(reach_hi.lo - d_sq[i]) && s1;
    s1 = tightest.Positive(d_sq[i] - reach_lo.hi) && s1;
  }
  proof.s1 = s1;
  if (!s1 || !(request.s2 || request.joints)) return proof;

  // Knees by the law of cosines on each working mode's branch (SolvePose): the knee's leg-plane
  // coordinates (knee_r, knee_z) = l (cos theta, sin theta), and the passive link's v = p_i - a_i =
  // r (cos phi, sin phi); w_i = Perp(v) = -v_z u_i + v_r e_z.
  const Affine l_sq_minus_r_sq = Affine::Of(Interval(l) * Interval(l) - Interval(r) * Interval(r));
  const Affine half_inv_l = Affine::Of(Interval(0.5) / Interval(l));
  const Affine inv_r = Affine::Of(Interval(1.0) / Interval(r));
  std::array<Vec3, 3> w;
  bool joints = true;
  for (int i = 0; i < 3; ++i) {
    const Affine d = Sqrt(d_sq[i]);
    const Affine inv_d = Reciprocal(d);
    const Affine cos_d = (d_sq[i] + l_sq_minus_r_sq) * inv_d * half_inv_l;
    const Affine sin_abs = Sqrt(1 - Sqr(cos_d));
    const Affine sin_d = mode_[i] == Branch::kOut ? -sin_abs : sin_abs;
    const Affine ux = dr[i] * inv_d, uz = dz[i] * inv_d;
    const Affine cos_theta = cos_d * ux - sin_d * uz, sin_theta = sin_d * ux + cos_d * uz;
    const Affine v_r = dr[i] - cos_theta * l, v_z = dz[i] - sin_theta * l;
    const Eigen::Vector3d& u = model.legs[i].radial_B();
    w[i] = {-(v_z * u.x()), -(v_z * u.y()), v_r};  // u_i is horizontal (robot_model.h)
    if (!request.joints) continue;
    const Affine cos_phi = v_r * inv_r, sin_phi = v_z * inv_r;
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
      const Affine cos_rel = cos_phi * cos_theta + sin_phi * sin_theta;
      const Affine sin_rel = sin_phi * cos_theta - cos_phi * sin_theta;
      const Affine m = cos_rel * q.cos_kappa + sin_rel * q.sin_kappa - q.cos_h;
      proof.joint_margin[3 + i] = m.Range();
      joints = tightest.Positive(m) && joints;
    } else {
      proof.joint_margin[3 + i] = Interval(HUGE_VAL);
    }
    const BallTest& b = ball_[i];
    if (b.limited) {
      // The stud turned in the leg plane by phi - phi_ref (its normal part unchanged), against the socket.
      const Affine cos_turn = cos_phi * b.cos_ref + sin_phi * b.sin_ref;
      const Affine sin_turn = sin_phi * b.cos_ref - cos_phi * b.sin_ref;
      const Affine stud_r = cos_turn * b.stud_r - sin_turn * b.stud_z;
      const Affine stud_z = sin_turn * b.stud_r + cos_turn * b.stud_z;
      const Eigen::Vector3d& n = model.legs[i].normal_B();
      const Vec3 stud{stud_r * u.x() + Affine(b.stud_n * n.x()), stud_r * u.y() + Affine(b.stud_n * n.y()),
                      stud_z};
      const Vec3 socket = R_BP.Apply(b.socket_P);
      const Affine m = Dot(stud, socket) - b.cos_max;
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
    const Vec3 d_k{s[j][0] - s[i][0], s[j][1] - s[i][1], s[j][2] - s[i][2]};
    J_ii[k] = Dot(d_k, w[i]) * -2.0;
    J_ij[k] = Dot(d_k, w[j]) * 2.0;
  }
  const Affine det = J_ii[0] * J_ii[1] * J_ii[2] + J_ij[0] * J_ij[1] * J_ij[2];
  proof.s2_m6 = det.Range();
  proof.s2 = tightest.Positive(request.s2_sign > 0 ? det : -det);
  return proof;
}

}  // namespace swz::kinematics
