// SPDX-License-Identifier: BSD-3-Clause
// S1 and S2: the hand-written Jacobians against finite differences, and their zeros.
#include "swz/singularity.h"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/SVD>

#include "swz/slice_search.h"
#include "test_robots.h"

namespace swz {
namespace {

using test::AllWorkingModes;
using test::PoseSampler;

TEST(Singularity, LossJacobianMatchesCentralDifferences) {
  const RobotModel model = test::IzmirInCode();
  const double h = 1e-6;
  for (const WorkingMode& mode : AllWorkingModes()) {
    PoseSampler sampler(21);
    for (int k = 0; k < 60; ++k) {
      const PoseSolution s = SolvePose(model, sampler.Next(), mode);
      if (!s.reachable) continue;
      const Eigen::Matrix3d J = LossJacobian(model, s);
      Eigen::Matrix3d J_fd;
      for (int c = 0; c < 3; ++c) {
        Eigen::Vector3d plus = Thetas(s), minus = Thetas(s);
        plus[c] += h;
        minus[c] -= h;
        J_fd.col(c) = (LossConstraint(model, plus, s) - LossConstraint(model, minus, s)) / (2 * h);
      }
      EXPECT_LT((J - J_fd).cwiseAbs().maxCoeff(), 1e-8 * std::max(1.0, J.cwiseAbs().maxCoeff()));
      EXPECT_NEAR(LossSingularity(model, s), J.determinant(), 1e-15);
    }
  }
}

TEST(Singularity, GainJacobianMatchesCentralDifferences) {
  const RobotModel model = test::IzmirInCode();
  const double h = 1e-6;
  for (const WorkingMode& mode : AllWorkingModes()) {
    PoseSampler sampler(22);
    for (int k = 0; k < 60; ++k) {
      const PoseSolution s = SolvePose(model, sampler.Next(), mode);
      if (!s.reachable) continue;
      const Eigen::Matrix3d J = GainJacobian(model, s);
      Eigen::Matrix3d J_fd;
      for (int c = 0; c < 3; ++c) {
        Eigen::Vector3d plus = Phis(s), minus = Phis(s);
        plus[c] += h;
        minus[c] -= h;
        J_fd.col(c) =
            (GainConstraint(model, Thetas(s), plus) - GainConstraint(model, Thetas(s), minus)) / (2 * h);
      }
      EXPECT_LT((J - J_fd).cwiseAbs().maxCoeff(), 1e-8 * std::max(1.0, J.cwiseAbs().maxCoeff()));
    }
  }
}

/// First t along the ray (alpha, beta) = t (cos w, sin w) where `ok` fails, by bisection on [lo, hi].
/// First sample t = k * 0.25 deg at which `ok` fails (or 180 deg).
template <typename Ok>
double FirstFailure(Ok ok) {
  for (double t = 0; t < kPi; t += DegToRad(0.25)) {
    if (!ok(t)) return t;
  }
  return kPi;
}

template <typename Ok>
double Bisect(Ok ok, double lo, double hi) {
  for (int k = 0; k < 200 && hi - lo > 1e-15; ++k) {
    const double mid = 0.5 * (lo + hi);
    (ok(mid) ? lo : hi) = mid;
  }
  return lo;
}

TEST(Singularity, LossSingularityVanishesAtTheWorkspaceBoundary) {
  const RobotModel model = test::IzmirInCode();
  const WorkingMode mode{Branch::kOut, Branch::kOut, Branch::kOut};
  int checked = 0;
  for (double z : {0.5, 0.9, 1.3}) {
    for (double omega : {0.0, 0.7, 2.0, 4.1}) {
      auto pose = [&](double t) {
        return SolvePose(model, {t * std::cos(omega), t * std::sin(omega), z}, mode);
      };
      auto reachable = [&](double t) { return pose(t).reachable; };
      ASSERT_TRUE(reachable(0));
      const double first_out = FirstFailure(reachable);
      ASSERT_LT(first_out, kPi);
      if (!pose(first_out).parasitic_ok) continue;  // the (alpha, beta) chart ends before the workspace
      ++checked;
      const double boundary = Bisect(reachable, first_out - DegToRad(0.25), first_out);
      const double s1_centre = std::abs(LossSingularity(model, pose(0)));
      double previous = s1_centre;
      for (double gap : {1e-2, 1e-4, 1e-6, 1e-8, 1e-10}) {
        const double s1 = std::abs(LossSingularity(model, pose(boundary - gap)));
        EXPECT_LT(s1, previous) << "z " << z << " w " << omega << " gap " << gap;
        previous = s1;
      }
      EXPECT_LT(previous, 1e-4 * s1_centre);
    }
  }
  EXPECT_GE(checked, 8);
}

TEST(Singularity, GainSingularityChangesSignAcrossALocatedSingularPose) {
  // Look for a ray along which S2 changes sign while the pose stays reachable, then locate the root.
  const RobotModel model = test::IzmirInCode();
  int found = 0;
  for (const WorkingMode& mode : {WorkingMode{Branch::kOut, Branch::kOut, Branch::kOut},
                                  WorkingMode{Branch::kIn, Branch::kIn, Branch::kIn}}) {
    for (double z = 0.2; z < 1.45 && found < 6; z += 0.05) {
      for (int w = 0; w < 12; ++w) {
        const double omega = 2 * kPi * w / 12;
        auto pose = [&](double t) {
          return SolvePose(model, {t * std::cos(omega), t * std::sin(omega), z}, mode);
        };
        const PoseSolution centre = pose(0);
        if (!centre.reachable) break;
        const double sign = GainSingularity(model, centre) > 0 ? 1 : -1;
        auto same_sign = [&](double t) {
          const PoseSolution s = pose(t);
          return s.reachable && sign * GainSingularity(model, s) > 0;
        };
        auto reachable = [&](double t) { return pose(t).reachable; };
        const double first_out = FirstFailure(reachable);
        const double t_end = Bisect(reachable, std::max(0.0, first_out - DegToRad(0.25)), first_out);
        double t_cross = -1;
        for (double t = 0; t < t_end; t += DegToRad(0.05)) {
          if (!same_sign(t)) {
            t_cross = Bisect(same_sign, t - DegToRad(0.05), t);
            break;
          }
        }
        if (t_cross < 0 || t_cross > t_end - DegToRad(0.1)) continue;  // a sign change, not the boundary
        const double eps = 1e-7;
        const PoseSolution before = pose(t_cross - eps), after = pose(t_cross + eps);
        ASSERT_TRUE(before.reachable && after.reachable);
        EXPECT_LT(GainSingularity(model, before) * GainSingularity(model, after), 0);
        // At the root the forward-kinematics Jacobian deta/dphi loses rank.
        const PoseSolution at = pose(t_cross);
        Eigen::JacobiSVD<Eigen::Matrix3d> svd(GainJacobian(model, at));
        const Eigen::Vector3d sv = svd.singularValues();
        EXPECT_LT(sv[2], 1e-5 * sv[0]) << "z " << z << " w " << omega;
        ++found;
        break;
      }
    }
  }
  EXPECT_GE(found, 2) << "no gain-type singularity found inside the workspace";
}

}  // namespace
}  // namespace swz
