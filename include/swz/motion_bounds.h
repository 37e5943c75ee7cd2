// SPDX-License-Identifier: BSD-3-Clause
// Proven bounds on how fast the manipulator moves when the pose moves at unit speed in (alpha, beta)
// (1 rad of roll/pitch travel) within a heave slice. They turn a margin at one pose (a leg distance, a
// clearance, a joint-limit margin) into a step along which the margin provably stays positive.
//
// Derivation (angles in rad, lengths in m):
//  - R_BP = R_Z(gamma) R_X(beta) R_Y(alpha): the angular velocity is
//    Omega = gamma' e_z + R_Z(gamma) (beta' e_x + R_X(beta) alpha' e_y), and the two last terms are
//    orthogonal with norm |(alpha', beta')| = 1, so |Omega| <= 1 + G, G >= |grad gamma|
//    (ParasiticYawRateBound).
//  - The parasitic translation p_xy = -(2/3) sum n_i (n_i . s_i) moves at most 2 |s| |Omega|, |s| the
//    ball centres' distance from the platform origin, so a ball centre moves at V = 3 |s| (1 + G).
//  - Leg i's two-link inverse kinematics in its plane: |theta'| <= V / (l |sin k|),
//    |phi'| <= V / (r |sin k|), k = phi - theta the knee angle, whose sine is bounded below over a step
//    from the leg distances.
//  - Any point of the active body at distance rho from its joint origin moves at most |theta'| rho; of the
//    passive body, l |theta'| + |phi'| rho; of the platform, 2 |s| (1 + G) + (1 + G) rho.
//
// The two tables below (G, and the tighter platform speeds) are caches of proven values, not samples.
// Entry k >= 1 bounds the rate over the disk alpha^2 + beta^2 <= (k deg)^2; entry 0 is the single pose
// alpha = beta = 0 (radius <= 0). Why an entry holds:
//  - Cover: entry k is the larger of entry k - 1 and a bound over the ring r in [(k - 1) deg,
//    (k + 1e-8) deg], omega in [0, 2 pi (1 + 1e-12)] (past 2 pi: the double kPi is below pi), cut into
//    polar cells that are split in halves sharing their midpoint doubles, so the cells always cover the
//    ring. The lookup maps a radius to k only when it is at most (k + 2e-9) deg (motion_bounds.cpp), so
//    the 1e-8 deg covers every radius looked up as k.
//  - Enclosure: on each cell, the rate's closed form is evaluated in affine arithmetic over the cell's
//    coordinates (r, omega) (src/kinematics/interval.h: first-order affine forms whose error term takes
//    every rounding, libm's sin and cos included, and the Taylor remainders of the nonlinear operations),
//    whose range contains the rate's values on the cell. The entry is the largest upper end over the cells
//    kept, whatever the refinement did.
//  - Refinement (tightness only): a cell is split while its bound exceeds the largest value found so far
//    at cell centres by more than the stated tolerance (per table below), so each entry is within that
//    tolerance of the true maximum (unless a ring runs out of its budget of cells, which only loosens it).
//  - Branch cut: where gamma is undefined at a point of the ring (cos alpha + cos beta <= 0, from about
//    127.3 deg on) the entry and all later ones are +infinity.
// Tests: tests/kinematics/motion_bounds_test.cpp checks both tables against the true rates (the closed
// form, itself checked against central differences, and finite-difference Jacobians of SolvePose) from
// the side that matters: every entry at least the maximum found over its disk by dense sampling and local
// maximisation, and the rates at dense random and adversarial poses; tests/kinematics/interval_test.cpp
// checks the arithmetic.
#pragma once

#include <array>
#include <vector>

#include "swz/robot_model.h"

namespace swz {

/// Upper bound G on |grad gamma| (rad/rad) over the disk alpha^2 + beta^2 <= radius_rad^2, gamma =
/// ParasiticYaw(alpha, beta) = atan(-sin a sin b / (cos a + cos b)); robot-independent; +infinity where
/// the disk reaches the branch cut (radius above about 127.3 deg) and beyond 180 deg.
///
/// Proof: differentiating gamma = atan(u), u = -sin a sin b / (cos a + cos b),
///   d gamma / d alpha = -sin b (1 + cos a cos b) / D,  d gamma / d beta = -sin a (1 + cos a cos b) / D,
///   D = (cos a + cos b)^2 + sin^2 a sin^2 b,
/// so |grad gamma| = |1 + cos a cos b| sqrt(sin^2 a + sin^2 b) / D (tested against central differences),
/// which is even in a and in b and symmetric in (a, b): the octant 0 <= omega <= pi/4 (past kPi / 4 by
/// a relative 1e-12) covers the disk up to those symmetries. Bounded on the cells of the file comment,
/// refined to within 0.1% + 1e-4 rad/rad of the maximum. Built once (static) on first use, in a few
/// milliseconds.
double ParasiticYawRateBound(double radius_rad);

/// |sin| of the knee angle of a leg whose ball centre is at distance d_m from its active joint (law of
/// cosines); 0 outside (|l - r|, l + r) and for a non-finite d (never NaN). A lower bound of the exact
/// sine at this d: Heron's form with l + r and l - r carried exactly (no cancellation next to a folded or
/// stretched knee), every operation rounded down (within 2e-14 of the exact value, relative).
double KneeSine(const RobotModel& model, double d_m);

/// min_i KneeSine(model, d_m[i]) over `count` distances (m), bit for bit, at one square root and one
/// division (the sine is a non-decreasing function of Heron's product rounded down); +inf for count 0.
double MinKneeSine(const RobotModel& model, const double* d_m, int count);

/// Per-robot upper bounds on the speeds of the platform, per degree of disk radius: the largest speed of
/// a ball centre and of the platform origin for unit-speed motion in (alpha, beta) (m/rad) over the disk,
/// at any heave (the positions' alpha, beta dependence does not involve z) and in any working mode.
///
/// Proof: with q_i the socket in P (X_PlatformSocket), s_i = R_BP q_i and the parasitic translation
/// p_xy = -(2/3) sum_j n_j (n_j . s_j) (p_z = z, fixed), as SolvePose computes them, and
/// M = R_X(beta) R_Y(alpha), R_BP = R_Z(gamma) M,
///   d s_i / dx = R_Z(gamma) (gamma_x e_z x (M q_i) + M_x q_i),  x = alpha, beta,
/// gamma_x the closed-form gradient of ParasiticYawRateBound; M_alpha q = R_X(beta) (e_y x R_Y(alpha) q),
/// M_beta q = e_x x (M q). Rotating everything by R_Z(-gamma) changes no speed and removes the outer
/// R_Z(gamma): d s'_i / dx = gamma_x e_z x (M q_i) + M_x q_i, and d p' / dx = -(2/3) sum_j n'_j
/// (n'_j . d s'_j / dx) (z row 0) with n'_j = R_Z(-gamma) n_j, cos, sin gamma = (1, tan gamma) /
/// sqrt(1 + tan^2 gamma). A ball centre's Jacobian is [dp'/dalpha + ds'_i/dalpha, dp'/dbeta +
/// ds'_i/dbeta], the origin's [dp'/dalpha, dp'/dbeta]; the speed in the worst direction is the largest
/// singular value, sqrt(h + sqrt(d^2 + F^2)) from the Gram matrix [E F; F G], h = (E + G) / 2,
/// d = (E - G) / 2. On each cell of the file comment that formula is evaluated in affine arithmetic, and
/// the smaller of its range and of the same formula in intervals on the ranges of h, d and F is kept (the
/// latter stays tight where the singular values meet, as the origin's nearly do at small tilts). Refined
/// to within 0.5% + 1e-3 |q| m/rad of the maximum (|q| the sockets' largest distance from the platform
/// origin).
/// Well below the closed-form bounds 3 |s| (1 + G) and 2 |s| (1 + G) (BoundMotionRates takes the
/// smaller). The tables are built for the platform's shape (the sockets divided by |q_0| and snapped to
/// 2^-40, the normals) and scaled by |q_0| with a proven correction for the snapping (motion_bounds.cpp):
/// a pure function of the robot, memoised per shape, so a design sweep's designs that only scale the
/// platform (a, b, l, r, with the sockets at height 0) share one computation. About 0.1 s per shape;
/// construction is thread-safe.
class PlatformSpeedTable {
 public:
  explicit PlatformSpeedTable(const RobotModel& model);
  /// Bounds inside the disk of radius `radius_rad` (m/rad); +infinity beyond the branch cut or 180 deg.
  double BallSpeed(double radius_rad) const;
  double OriginSpeed(double radius_rad) const;

 private:
  std::vector<double> ball_speed_m_, origin_speed_m_;  // index: radius in whole degrees, rounded up
};

/// Rates valid over a step, given the disk radius reached and the smallest knee sine over the step.
struct MotionRates {
  double angular_speed = 0;                       ///< Bound on |Omega|, rad/rad.
  double ball_speed_m = 0;                        ///< V, m/rad.
  double theta_rate = 0;                          ///< Bound on |theta_i'|, rad/rad (all legs).
  double phi_rate = 0;                            ///< Bound on |phi_i'|, rad/rad.
  std::array<double, kNumBodies> body_speed_m{};  ///< Bound on any point's speed per body, m/rad.
};

/// `reach_m[b]`: largest distance of body b's collision shapes from its frame origin (0 when none).
/// `speeds`: optional tighter platform speeds (nullptr: the closed-form bounds). Every rate is proven for
/// poses with alpha^2 + beta^2 <= radius_rad^2 (the closed forms above, with G of ParasiticYawRateBound,
/// |s| the sockets' largest distance from the platform origin, and the table's entries). Outward-rounded:
/// every operation of the closed forms is rounded up (a divisor down, kinematics/interval.h's Up and
/// Down), so each rate is at or above the exact value of its closed form on these inputs, with no
/// allowance (tests/kinematics/rate_rounding_test.cpp compares them in long double).
MotionRates BoundMotionRates(const RobotModel& model, double radius_rad, double knee_sine,
                             const std::array<double, kNumBodies>& reach_m,
                             const PlatformSpeedTable* speeds = nullptr);

}  // namespace swz
