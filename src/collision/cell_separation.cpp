// SPDX-License-Identifier: BSD-3-Clause
// The support gap of a pair over a cell of poses (cell_separation.h).
#include "collision/cell_separation.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "collision/convex_separation.h"

namespace swz::collision {
namespace {

using kinematics::Affine;
using kinematics::AffinePose;
using kinematics::Vec3;

/// m . u for forms m and an exact u: each coefficient a sum of three products, whose rounding is below
/// 3 DBL_EPSILON times the sum of their magnitudes (Higham's gamma_3 is 1.5 DBL_EPSILON: a twofold
/// margin), plus DBL_MIN per product for underflow; m's errors scale by |u_j|.
Affine DotExact(const Vec3& m, const Eigen::Vector3d& u) {
  Affine z;
  double magnitude = 0, err = 0;
  for (int j = 0; j < 3; ++j) {
    const double uj = u[j];
    z.c += m[j].c * uj, z.a += m[j].a * uj, z.b += m[j].b * uj, z.h += m[j].h * uj;
    magnitude +=
        std::abs(m[j].c * uj) + std::abs(m[j].a * uj) + std::abs(m[j].b * uj) + std::abs(m[j].h * uj);
    err += kinematics::Times(std::abs(uj), m[j].err);
  }
  z.err = kinematics::SumUp(err + 3 * DBL_EPSILON * magnitude + 12 * DBL_MIN);
  return z;
}

/// m . (u - u0) for forms m and exact u, u0: m . d for d = u - u0 rounded, plus m's magnitude times d's
/// rounding (below RoundingError of each coordinate). The same m's error then scales with |u - u0| only,
/// not with |u| + |u0| as for the difference of m . u and m . u0: the two share m.
Affine DotDifference(const Vec3& m, const Eigen::Vector3d& u, const Eigen::Vector3d& u0) {
  const Eigen::Vector3d d = u - u0;
  Affine z = DotExact(m, d);
  double rounding = 0;
  for (int j = 0; j < 3; ++j)
    rounding += kinematics::Times(m[j].Range().Mag(), kinematics::RoundingError(d[j]));
  z.err = kinematics::SumUp(z.err + rounding);
  return z;
}

/// R^T n: the direction in the body frame, as forms.
Vec3 InBody(const AffinePose& X, const Eigen::Vector3d& n) {
  Vec3 m;
  for (int j = 0; j < 3; ++j) m[j] = X.R[0][j] * n.x() + X.R[1][j] * n.y() + X.R[2][j] * n.z();
  return m;
}

/// Of `points`, the form m.u of the point largest at the centre (sign +1) or smallest (-1), an upper
/// bound on sign (m.u - m.u*) over the cell for every point u, and the points' largest |coordinate| (m).
struct Extreme {
  Affine value;
  double excess = 0;
  double reach_m = 0;
};
Extreme ExtremeOf(const Vec3& m, const std::vector<Eigen::Vector3d>& points, double sign) {
  // The extreme point at the centre: by m's centre values (any choice is sound; this one is tight).
  Extreme e;
  size_t best = 0;
  double best_value = -HUGE_VAL;
  for (size_t v = 0; v < points.size(); ++v) {
    const Eigen::Vector3d& u = points[v];
    const double value = sign * (m[0].c * u.x() + m[1].c * u.y() + m[2].c * u.z());
    if (value > best_value) best_value = value, best = v;
    e.reach_m = std::max(e.reach_m, u.cwiseAbs().maxCoeff());
  }
  e.value = DotExact(m, points[best]);
  // A point's excess is at most sign m.c . d + sum_j (|a_j| + |b_j| + |h_j| + err_j) |d_j| (d = u - u*),
  // plus the forms' roundings, far below 1e-12 of sum_j (|c_j| + that) |d_j| (a few dozen DBL_EPSILON of
  // it, and some DBL_MIN). A point this bound keeps at or below the largest excess so far cannot raise
  // it: its form is not made (most of a hull lies well behind its extreme point).
  double wide[3], whole[3];
  for (int j = 0; j < 3; ++j) {
    wide[j] = std::abs(m[j].a) + std::abs(m[j].b) + std::abs(m[j].h) + m[j].err;
    whole[j] = std::abs(m[j].c) + wide[j];
  }
  const Eigen::Vector3d& extreme = points[best];
  for (size_t v = 0; v < points.size(); ++v) {
    if (v == best) continue;
    const Eigen::Vector3d d = points[v] - extreme;
    double centre = 0, spread = 0, size = 0;
    for (int j = 0; j < 3; ++j) {
      centre += m[j].c * d[j];
      spread += wide[j] * std::abs(d[j]);
      size += whole[j] * std::abs(d[j]);
    }
    if (sign * centre + spread + 1e-12 * size + 1e-290 <= e.excess) continue;
    const Affine difference = DotDifference(m, points[v], extreme) * sign;
    e.excess = std::max(e.excess, difference.Range().hi);
  }
  return e;
}

/// The largest |coordinate| (m) that the points of a body at X reach in B, whose own coordinates reach
/// `reach_m`: for the rounding allowance.
double Scale(const AffinePose& X, double reach_m) {
  double origin = 0;
  for (const Affine& p : X.p) origin = std::max(origin, p.Range().Mag());
  return origin + 3 * reach_m;
}

}  // namespace

double CellSupportGap(const AffinePose& X_B_a, const std::vector<Eigen::Vector3d>& points_a_Body,
                      const AffinePose& X_B_b, const std::vector<Eigen::Vector3d>& points_b_Body,
                      const Eigen::Vector3d& direction_B) {
  const double length = direction_B.norm();
  if (!(length > 0) || !std::isfinite(length)) return -HUGE_VAL;
  const Eigen::Vector3d n_B = direction_B / length;  // unit but for rounding
  const Extreme a = ExtremeOf(InBody(X_B_a, n_B), points_a_Body, 1.0);
  const Extreme b = ExtremeOf(InBody(X_B_b, n_B), points_b_Body, -1.0);
  const Affine gap = (b.value + kinematics::Dot(n_B, X_B_b.p)) - (a.value + kinematics::Dot(n_B, X_B_a.p));
  const double scale_m = Scale(X_B_a, a.reach_m) + Scale(X_B_b, b.reach_m);
  return kinematics::Down(kinematics::Down(gap.Range().lo - kinematics::SumUp(a.excess + b.excess)) -
                          RoundingAllowance_m(scale_m));
}

}  // namespace swz::collision
