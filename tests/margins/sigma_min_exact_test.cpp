// SPDX-License-Identifier: BSD-3-Clause
// The proven lower bound on sigma_min (src/margins/sigma_min_bound.h) against an exact oracle: b is a
// lower bound on sigma_min(J) exactly when J^T J - b^2 I is positive semidefinite, which rational
// arithmetic (CGAL's Gmpq, every double exact) decides without rounding by the signs of its seven
// principal minors. Checked at degenerate inputs, not only random ones: the robot's own Jacobians at
// level poses and on the gain-type singularity S2 = 0 itself (found by bisection to the last ulp), exactly
// singular and rank-1 matrices, permutations, diagonals spanning 1e-300..1e300, integer matrices.
#include <cmath>
#include <random>
#include <vector>

#include <CGAL/Gmpq.h>
#include <gtest/gtest.h>
#include <Eigen/Core>

#include "margins/sigma_min_bound.h"
#include "swz/kinematics.h"
#include "swz/singularity.h"
#include "test_robots.h"

namespace swz::margins {
namespace {

using Q = CGAL::Gmpq;

/// Whether b <= sigma_min(J), decided exactly: J^T J - b^2 I is positive semidefinite.
bool ExactlyBelowSigmaMin(const Eigen::Matrix3d& J, double b) {
  Q M[3][3];
  const Q b2 = Q(b) * Q(b);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Q s = 0;
      for (int k = 0; k < 3; ++k) s += Q(J(k, i)) * Q(J(k, j));
      M[i][j] = i == j ? s - b2 : s;
    }
  }
  for (int i = 0; i < 3; ++i) {
    if (M[i][i] < 0) return false;
  }
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (M[i][i] * M[j][j] - M[i][j] * M[j][i] < 0) return false;
  }
  const Q det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  return !(det < 0);
}

void ExpectBound(const Eigen::Matrix3d& J, const std::string& what) {
  const double b = SigmaMinLowerBound(J);
  EXPECT_GE(b, 0) << what;
  EXPECT_TRUE(ExactlyBelowSigmaMin(J, b)) << what << ": bound " << b << " above sigma_min\n" << J;
}

TEST(SigmaMinExact, TheRobotsJacobiansAtLevelPosesAndOnTheSingularity) {
  const RobotModel model = test::IzmirInCode();
  int on_singularity = 0, level = 0;
  for (const WorkingMode& mode : test::AllWorkingModes()) {
    for (double z = 0.1; z < 1.47; z += 0.05) {
      // Level platform: alpha = beta = 0, the symmetric pose.
      const PoseSolution s0 = SolvePose(model, {0, 0, z}, mode);
      if (s0.reachable) {
        ExpectBound(GainJacobian(model, s0), "level pose z = " + std::to_string(z));
        ++level;
      }
      // Along alpha, where S2 changes sign: bisect to adjacent doubles, both sides checked.
      double lo = 0, hi = 0;
      double s2_lo = s0.reachable ? GainSingularity(model, s0) : 0;
      for (double alpha = 0.02; alpha < 1.5 && s0.reachable; alpha += 0.02) {
        const PoseSolution s = SolvePose(model, {alpha, 0, z}, mode);
        if (!s.reachable) break;
        const double s2 = GainSingularity(model, s);
        if (s2 * s2_lo <= 0) {
          lo = alpha - 0.02;
          hi = alpha;
          break;
        }
      }
      if (hi == 0) continue;
      for (int k = 0; k < 80 && std::nextafter(lo, hi) < hi; ++k) {
        const double mid = 0.5 * (lo + hi);
        const PoseSolution s = SolvePose(model, {mid, 0, z}, mode);
        if (!s.reachable) break;
        (GainSingularity(model, s) * s2_lo > 0 ? lo : hi) = mid;
      }
      for (const double alpha : {lo, hi}) {
        const PoseSolution s = SolvePose(model, {alpha, 0, z}, mode);
        if (!s.reachable) continue;
        const Eigen::Matrix3d J = GainJacobian(model, s);
        ExpectBound(J, "S2 = 0 at alpha = " + std::to_string(alpha) + ", z = " + std::to_string(z));
        // Next to S2 = 0 the bound is tiny, as sigma_min is.
        EXPECT_LT(SigmaMinLowerBound(J), 1e-6 * J.norm());
        ++on_singularity;
      }
    }
  }
  EXPECT_GT(level, 100);
  EXPECT_GT(on_singularity, 20);
}

TEST(SigmaMinExact, SingularPermutedDiagonalAndIntegerMatrices) {
  std::vector<std::pair<Eigen::Matrix3d, std::string>> cases;
  Eigen::Matrix3d m;
  m << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  cases.emplace_back(m, "rank 2, integers");
  m << 1, 2, 3, 2, 4, 6, -1, -2, -3;
  cases.emplace_back(m, "rank 1");
  m << 0, 0, 0, 1, 2, 3, 4, 5, 6;
  cases.emplace_back(m, "a zero row");
  m << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  cases.emplace_back(m, "a permutation");
  m << 2, 0, 0, 0, 2, 0, 0, 0, 2;
  cases.emplace_back(m, "2 I: three equal singular values");
  for (const double tiny : {1e-8, 1e-16, 1e-150, 1e-300}) {
    cases.emplace_back(Eigen::Vector3d(1, 1, tiny).asDiagonal().toDenseMatrix(), "diag(1, 1, tiny)");
    cases.emplace_back(Eigen::Vector3d(1e150, 1, tiny).asDiagonal().toDenseMatrix(), "diag(1e150, 1, tiny)");
  }
  m << 3, 1, 4, 1, 5, 9, 2, 6, 5;
  cases.emplace_back(m, "integers, det -90");
  m << 1, 1, 1, 1, 1 + 0x1p-52, 1, 1, 1, 1 + 0x1p-51;
  cases.emplace_back(m, "ones plus an ulp: det 2^-103");
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> digit(-3, 3);
  for (int k = 0; k < 300; ++k) {
    for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = digit(rng);
    cases.emplace_back(m, "small integers " + std::to_string(k));  // many exactly singular
  }
  int zero = 0;
  for (const auto& [J, what] : cases) {
    ExpectBound(J, what);
    if (SigmaMinLowerBound(J) == 0) ++zero;
  }
  EXPECT_GT(zero, 10);  // the exactly singular ones among them get 0
}

}  // namespace
}  // namespace swz::margins
