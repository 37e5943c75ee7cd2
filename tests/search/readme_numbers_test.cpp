// SPDX-License-Identifier: BSD-3-Clause
// The README's published radii (branch out, "Results for the İzmir robot") pinned by a derivation that
// does not call the search: S1 and S2 by marching many rays at a small fixed step and bisecting the
// first failure; S3 by the same march with every joint and pair checked pose by pose. The search's
// proven radius must not exceed this (it is a minimum over fewer directions than all), the witness must
// not be far beyond it, and the README's two-decimal figure must be the proven radius rounded.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "swz/interference.h"
#include "swz/joint_limits.h"
#include "swz/link_poses.h"
#include "swz/robot_loader.h"
#include "swz/singularity.h"
#include "swz/slice_search.h"
#include "test_robots.h"

namespace swz {
namespace {

/// min over `rays` directions of the first failure of `holds` along the ray (march at `step`, then
/// bisection to 1e-8 rad), up to `cap`.
double RadiusByRays(const std::function<bool(double, double)>& holds, int rays, double step, double cap) {
  double best = cap;
  for (int j = 0; j < rays; ++j) {
    const double w = 2 * kPi * j / rays, c = std::cos(w), s = std::sin(w);
    double ok = 0, bad = -1;
    for (double t = step; t <= best + step; t += step) {
      if (!holds(t * c, t * s)) {
        bad = t;
        break;
      }
      ok = t;
    }
    if (bad < 0) continue;
    while (bad - ok > 1e-8) {
      const double m = 0.5 * (ok + bad);
      (holds(m * c, m * s) ? ok : bad) = m;
    }
    best = std::min(best, bad);
  }
  return best;
}

struct Published {
  double z_m, s1_deg, s2_deg, s3_deg;
};
// README.md, "Results for the İzmir robot" (branch out, 0.125 deg).
constexpr Published kReadme[] = {
    {0.6, 97.24, 19.58, 18.90},
    {0.9, 64.70, 25.56, 24.87},
    {1.2, 29.52, 29.52, 15.38},
};

TEST(ReadmeNumbers, IndependentRayDerivationPinsThePublishedRadii) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const WorkingMode mode{Branch::kOut, Branch::kOut, Branch::kOut};
  InterferenceChecker checker(model, CollisionBackend::kFcl);
  const SliceSearchOptions options;  // the README's run: defaults
  for (const Published& p : kReadme) {
    const double sign = GainSingularity(model, SolvePose(model, {0, 0, p.z_m}, mode)) > 0 ? 1 : -1;
    auto s1 = [&](double a, double b) { return SolvePose(model, {a, b, p.z_m}, mode).reachable; };
    auto s2 = [&](double a, double b) {
      const PoseSolution s = SolvePose(model, {a, b, p.z_m}, mode);
      return s.reachable && sign * GainSingularity(model, s) > 0;
    };
    auto s3 = [&](double a, double b) {
      const PoseSolution s = SolvePose(model, {a, b, p.z_m}, mode);
      if (!s.reachable || !(sign * GainSingularity(model, s) > 0)) return false;
      const auto X = BodyPoses(model, s);
      for (const JointLimitState& j : JointLimitStates(model, s, X)) {
        if (j.margin_rad < 0) return false;
      }
      checker.SetBodyPoses(X);
      for (int k = 0; k < static_cast<int>(checker.pairs().size()); ++k) {
        if (checker.SphereClearance(k) <= 1e-3 && checker.Check(k).interferes) return false;
      }
      return true;
    };
    const double r1 = RadiusByRays(s1, 720, DegToRad(0.05), kPi / 2 * 1.4);
    const double r2 = RadiusByRays(s2, 720, DegToRad(0.05), r1);
    const double r3 = RadiusByRays(s3, 240, DegToRad(0.1), r2);
    const SliceResult slice = SearchSlice(model, p.z_m, options);
    const double tol = options.tolerance_rad;
    const double independent[3] = {r1, r2, r3};
    const SliceRadius* searched[3] = {&slice.s1, &slice.s2, &slice.s3};
    const double published[3] = {p.s1_deg, p.s2_deg, p.s3_deg};
    for (int level = 0; level < 3; ++level) {
      // Proven: at most the minimum over these rays. Bracketed: the witness within the tolerance of it
      // (plus what 720 or 240 rays can miss between them, well below that here).
      EXPECT_LE(searched[level]->radius_rad, independent[level] + 1e-8)
          << "z " << p.z_m << " level " << level;
      EXPECT_GE(searched[level]->upper_rad, independent[level] - DegToRad(0.02))
          << "z " << p.z_m << " level " << level;
      EXPECT_NEAR(RadToDeg(searched[level]->radius_rad), published[level], 0.005 + RadToDeg(tol))
          << "README figure drifted: z " << p.z_m << " level " << level;
      EXPECT_NEAR(RadToDeg(independent[level]), published[level], 0.03)
          << "z " << p.z_m << " level " << level;
    }
  }
}

}  // namespace
}  // namespace swz
