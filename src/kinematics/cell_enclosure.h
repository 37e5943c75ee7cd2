// SPDX-License-Identifier: BSD-3-Clause
// Enclosures of the S1 and S2 functions over a whole cell of poses (private header of the swz library):
// affine arithmetic (kinematics/interval.h) over a polar cell of tilts, at a range of heave. A cell whose
// enclosures keep every leg inside its reach and S2 off zero is proven at that level as a whole, without
// the disk of one pose's rate bounds: near a boundary that runs along the cell the affine forms' linear
// parts follow it, so a thin cell along the boundary is proven where disks would need many small cells.
//
// Enclosed, over alpha = t cos(w), beta = t sin(w), t in T, w in W, z in Z (radians, metres):
//  - cos(alpha) + cos(beta) (gamma exists where it is positive);
//  - each leg's distance d_i = |p_i - b_i| (m), p_i the ball centre (kinematics.cpp, SolvePose);
//  - S2 = det(d eta / d phi) (m^6) with each knee on its working mode's branch (singularity.cpp): the
//    Jacobian's row k has -2 d_k . w_i and 2 d_k . w_j ((i, j) = (k, k + 1 mod 3), d_k = p_j - p_i, w_i
//    the passive link vector p_i - a_i turned by +90 deg in its leg plane), so
//    det = J00 J11 J22 + J01 J12 J20;
//  - the joint limits (joint_limits.h) as smooth functions: a revolute q lies strictly inside [lo, hi]
//    (hi - lo < 2 pi) iff cos(q - c) > cos(h), c = (lo + hi) / 2, h = (hi - lo) / 2 (with a joint margin
//    m: inside [lo + m, hi - m] iff cos(q - c) > cos(h - m), h - m > 0; likewise the cone's max tilt - m),
//    where cos and sin of the active angle theta and of phi - theta come from the knee and ball positions
//    (theta = atan2 of the knee's leg-plane coordinates, phi of the passive link's) and q = sign (angle -
//    angle at zero); a ball joint's tilt is below its cone's half-angle iff stud . socket > cos(max tilt),
//    the stud (the ball frame's +Z) turned with the passive link in its leg plane from its direction at q =
//    0, the socket's +Z turned by R_BP.
// Every operation is an inclusion (interval.h's contract, outward rounding included), so each enclosure
// contains the function's value at every pose of the cell. Heave is the forms' third coordinate, so a
// cell may be scaled in tilt with heave (PoseCell::scale_per_m) and follow a boundary that moves with it.
#pragma once

#include <array>
#include <cfloat>

#include "kinematics/interval.h"
#include "swz/kinematics.h"
#include "swz/robot_model.h"

namespace swz::kinematics {

/// cos and sin of alpha = t cos(w) and beta = t sin(w) over a polar cell: t a form of the cell (the tilt,
/// over the first coordinate e1 and maybe the heave e3), w over W (the second coordinate e2).
struct PolarTrig {
  Affine ca, sa, cb, sb;
  PolarTrig(const Affine& t, const Interval& W) {
    const Affine w = Affine::Coordinate(W, 2);
    const Affine alpha = t * Cos(w), beta = t * Sin(w);
    ca = Cos(alpha), sa = Sin(alpha), cb = Cos(beta), sb = Sin(beta);
  }
  /// Over the polar cell T x W, t the first coordinate.
  PolarTrig(const Interval& T, const Interval& W) : PolarTrig(Affine::Coordinate(T, 1), W) {}
  /// cos(alpha) + cos(beta) > 0 over the whole cell: gamma is defined there.
  bool YawDefined(Affine* cos_sum) const {
    *cos_sum = ca + cb;
    return cos_sum->Range().lo > 0;
  }
};

/// A cell of poses: directions w in [w.lo, w.hi] (rad, at most pi wide), heaves z in [z.lo, z.hi] (m) and
/// at each heave the tilts tau s(z), tau in [t.lo, t.hi] (rad, t.lo >= 0), scaled by
/// s(z) = 1 + scale_per_m (z - z_ref_m) (real arithmetic; 1 when scale_per_m = 0, the default).
/// Precondition: s(z) > 0 over [z.lo, z.hi].
struct PoseCell {
  Interval t, w, z;
  double scale_per_m = 0;  ///< (1/m)
  double z_ref_m = 0;      ///< (m)
};

/// What the cell's enclosures prove, and where the uncertainty of the tightest one comes from.
struct CellProof {
  /// S1 holds at every pose of the cell: gamma is defined and every leg distance lies strictly inside
  /// [|l - r|, l + r] (with a knee-sine threshold: inside its range).
  bool s1 = false;
  /// S2 (asked) holds too: det(d eta / d phi) has the sign asked at every pose of the cell (and
  /// sigma_min above the request's threshold).
  bool s2 = false;
  /// With S1, every joint (asked) is strictly inside its limits at every pose of the cell.
  bool joints = false;
  /// Of the constraint closest to failing (its margin over its form's radius smallest): the parts of its
  /// form's radius from the tilt coordinate, the direction coordinate, the heave coordinate and the
  /// remainder (rounding, nonlinearity), in its own units. A caller splits the cell along the largest.
  double tilt_share = 0, direction_share = 0, heave_share = 0, remainder = 0;
  /// The enclosures (for tests and reports): cos(alpha) + cos(beta); each leg's d_i^2 (m^2, when gamma is
  /// defined); S2 (m^6, when S1 holds and S2 was asked); each joint's cos(q - c) - cos(h) or
  /// stud . socket - cos(max tilt) (joint_limits.h's order, when S1 holds and joints were asked; +inf for
  /// a joint without limits). [0, 0] where not computed.
  Interval cos_sum, s2_m6;
  std::array<Interval, 3> leg_distance_sq_m2{};
  std::array<Interval, 9> joint_margin{};
};

struct CellLegs;  // cell_kinematics.h

/// Which constraints a cell proof covers beyond S1.
struct CellProofRequest {
  bool s2 = false;
  double s2_sign = 1;  ///< The sign S2 must keep (+1 or -1).
  bool joints = false;
  /// With s2, the singularity margin's S2 threshold c = X sigma_ref (m^2, PoseEvaluator::
  /// sigma_threshold_m2; 0: none): also sigma_min(J) > c at every pose of the cell, proven by
  /// det^2 - c^2 |adj J|_F^2 > 0 (sigma_min >= |det J| / |adj J|_F: sigma_min_bound.h).
  double sigma_threshold_m2 = 0;
};

/// What the ball test's stud constants (rounded products, CellProver's constructor) can move its margin
/// by: each of stud_r, stud_z, stud_n is a product of two 3x3 rotations and a column, then a dot with u
/// or n (or stud . n times n), within 12 DBL_EPSILON of the exact product; the stud has norm 1, so its
/// dot with the socket (a rotated unit vector) moves by at most 12 sqrt(3) DBL_EPSILON (1 + rounding).
/// Entered in the ball margin's form's error (CellProver::Prove).
inline constexpr double kStudRoundingErr = 24 * DBL_EPSILON;

/// Proves cells for one robot and working mode; holds what the joints' tests need (built once).
class CellProver {
 public:
  /// `joint_margin_rad` (>= 0): the joints with a limit must stay that far inside their ranges and cones
  /// (PoseCheckOptions::joint_margin_rad; its tests then compare against cos(h - margin) and
  /// cos(max tilt - margin), and fail everywhere when the margin takes all of a range).
  /// `min_knee_sine` (in [0, 1); PoseCheckOptions::singularity_margin): S1 then needs every leg's knee sine
  /// above it, its distance inside KneeSineDistances' range (d^2 within l^2 + r^2 -+ 2 l r sqrt(1 - X^2),
  /// in interval arithmetic). Throws LogicError when the model's stored dimensions and its legs' transforms
  /// are not one robot (DemandOneLegGeometry, robot_model.h): the enclosures would bound another function.
  CellProver(const RobotModel& model, const WorkingMode& mode, double joint_margin_rad,
             double min_knee_sine = 0);
  /// Precondition: finite cell bounds, lo <= hi. `legs` (optional) receives the platform's and legs'
  /// forms it computed (for the cell's body poses: cell_body_poses.h).
  CellProof Prove(const PoseCell& cell, const CellProofRequest& request, CellLegs* legs = nullptr) const;

 private:
  /// A revolute joint's test cos(angle - kappa) > cos(h), the angle theta (active) or phi - theta.
  struct RevoluteTest {
    bool limited = false;
    Affine cos_kappa, sin_kappa, cos_h;
  };
  /// A ball joint's test: the stud at q = 0 in leg-plane coordinates (radial, z, normal), the passive
  /// link's direction there, the socket's +Z in the platform frame, and cos(max tilt).
  struct BallTest {
    bool limited = false;
    double stud_r = 0, stud_z = 0, stud_n = 0;
    Affine cos_ref, sin_ref;
    Eigen::Vector3d socket_P = Eigen::Vector3d::UnitZ();
    Affine cos_max;
  };
  const RobotModel& model_;
  WorkingMode mode_;
  /// The legs' squared distances S1 keeps strictly between (m^2): (l - r)^2 and (l + r)^2, or the knee-sine
  /// range's.
  Interval reach_lo_sq_, reach_hi_sq_;
  std::array<RevoluteTest, 3> active_, passive_;
  std::array<BallTest, 3> ball_;
};

}  // namespace swz::kinematics
