// SPDX-License-Identifier: BSD-3-Clause
// The singularity margin (issue 32, --singularity-margin X) against oracles that share nothing with the
// proofs: S1's measure, the smallest knee sine, from the knee's own angle (the cross product of the two
// links at the knee, in long double); S2's, sigma_min(d eta / d phi) / sigma_ref, by a long double Jacobi
// SVD. The measures are checked at random poses, next to S2 = 0 and next to stretched and folded legs;
// every pose inside the certified cover's r_s1 (r_s2, r_s3) with a margin X keeps S1's (S2's) measure at
// least X, at random and on the rims, and so does every pose on the rim of the verdict's own safe disks;
// the margin never enlarges the zone, and X = 0 gives the radii without it bit for bit.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "checked_build.h"
#include "kinematics/cell_enclosure.h"
#include "search/prover_searches.h"
#include "swz/angles.h"
#include "swz/kinematics.h"
#include "swz/motion_bounds.h"
#include "swz/pose_margins.h"
#include "swz/robot_loader.h"
#include "swz/singularity.h"
#include "swz/slice_search.h"
#include "test_robots.h"

namespace swz {
namespace {

using Ld = long double;
using Matrix3ld = Eigen::Matrix<Ld, 3, 3>;
using Vector3ld = Eigen::Matrix<Ld, 3, 1>;

const WorkingMode kOut{Branch::kOut, Branch::kOut, Branch::kOut};

/// The smallest knee sine of a solved pose from the knee's angle itself: |u x v| / (|u| |v|), u and v the
/// links from the knee a_i to the active joint b_i and to the ball centre p_i, in long double.
Ld KneeSineOracle(const RobotModel& model, const PoseSolution& s) {
  Ld smallest = 1;
  for (int i = 0; i < 3; ++i) {
    const Vector3ld a = s.legs[i].p_BoAi_B.cast<Ld>();
    const Vector3ld u = model.legs[i].p_BoBi_B.cast<Ld>() - a, v = s.legs[i].p_BoPi_B.cast<Ld>() - a;
    smallest = std::min(smallest, u.cross(v).norm() / (u.norm() * v.norm()));
  }
  return smallest;
}

/// The smallest knee sine from the legs' distances by the law of cosines in long double (1 - c^2 as
/// (1 - c)(1 + c)): 64-bit digits where the knee's position (above) keeps only half of double's next to a
/// stretched or folded leg.
Ld KneeSineFromDistances(const RobotModel& model, const PoseSolution& s) {
  const Ld l = model.active_length_m, r = model.passive_length_m;
  Ld smallest = 1;
  for (int i = 0; i < 3; ++i) {
    const Ld d = s.legs[i].distance_m;
    const Ld c = (l * l + r * r - d * d) / (2 * l * r);
    smallest = std::min(smallest, std::sqrt(std::max(0.0L, (1 - c) * (1 + c))));
  }
  return smallest;
}

/// sigma_min of the gain Jacobian as computed, by a long double Jacobi SVD.
Ld SigmaMinOracle(const RobotModel& model, const PoseSolution& s) {
  const Matrix3ld J = GainJacobian(model, s).cast<Ld>();
  const Eigen::JacobiSVD<Matrix3ld> svd(J);
  return svd.singularValues()(2);
}

SliceSearchOptions Options(double x, const WorkingMode& mode = kOut) {
  SliceSearchOptions o;
  o.mode = mode;
  o.angle_step_rad = DegToRad(0.5);
  o.singularity_margin = x;
  return o;
}

/// Bisects the segment from `inside` (holds) to `outside` (fails) to within 1e-13 rad of where `holds`
/// changes: the last pose that holds.
template <class Holds>
PlatformPose Bisect(PlatformPose inside, PlatformPose outside, const Holds& holds) {
  for (int k = 0; k < 60; ++k) {
    const PlatformPose mid{0.5 * (inside.alpha_rad + outside.alpha_rad),
                           0.5 * (inside.beta_rad + outside.beta_rad), inside.z_m};
    (holds(mid) ? inside : outside) = mid;
  }
  return inside;
}

// The measures against the oracles: at random reachable poses, at poses within 1e-12 rad of S2 = 0 and
// of a stretched or folded leg. The verdict's S2 lower bound never exceeds the long double sigma_min
// (and is within sqrt(3) of it), the reported measure (double JacobiSVD) is the long double one to 1e-9
// of sigma_ref, and the knee sine (law of cosines, Heron's form) is the knee angle's to 1e-9 and never
// above it by more than rounding.
TEST(SingularityMargin, KneeSineDistancesAreWithinTheAllowanceOfExactEvenForEqualLinks) {
  // The S1 singularity margin's distance range against long double: next to l = r and a small X the
  // plain l^2 + r^2 - 2 l r c cancelled (its lower end up to 1e-9 (l + r) below the exact end, where the
  // margins allow 1e-12 (l + r)); without the cancellation every end is within 1e-15 of exact.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const double l = 0.3 + 0.7 * u(rng), r = i % 2 ? l : l * (1 + 2e-6 * (u(rng) - 0.5));
    const double x = std::pow(10.0, -7 + 6.9 * u(rng));
    const RobotModel model = MakeSymmetricRobot({0.55, 0.55, l, r});
    const KneeSineRange range = KneeSineDistances(model, x);
    const long double L = l, R = r, X = x, c = std::sqrt((1 - X) * (1 + X));
    // The lower end's square as (L - R)^2 + 2 L R (1 - c), 1 - c = X^2 / (1 + c): the same real number as
    // L^2 + R^2 - 2 L R c, without the cancellation that long double would suffer too.
    const long double lo = std::sqrt((L - R) * (L - R) + 2 * L * R * (X * X / (1 + c)));
    const long double hi = std::sqrt(L * L + R * R + 2 * L * R * c);
    ASSERT_LE(std::abs(range.lo_m - lo), 1e-15L * (L + R)) << "l " << l << " r " << r << " X " << x;
    ASSERT_LE(std::abs(range.hi_m - hi), 1e-15L * (L + R)) << "l " << l << " r " << r << " X " << x;
  }
}

TEST(SingularityMargin, MeasuresAgreeWithLongDoubleOracles) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> u(0, 1);
  PoseCheckOptions check;
  check.singularity_margin = 0.1;
  PoseEvaluator evaluator(model, check);
  const SingularityReference ref = evaluator.singularity_reference();
  ASSERT_GT(ref.sigma_min_m2, 0);
  // The reference: sigma_min at the home pose by the oracle, and the home pose's legs the best
  // conditioned of the axis grid.
  const PoseSolution home = SolvePose(model, {0, 0, ref.home_z_m}, kOut);
  ASSERT_TRUE(home.reachable);
  EXPECT_NEAR(static_cast<double>(SigmaMinOracle(model, home)), ref.sigma_min_m2, 1e-12 * ref.sigma_min_m2);
  for (int k = 0; k <= 1024; k += 7) {
    const PoseSolution s =
        SolvePose(model, {0, 0, (model.active_length_m + model.passive_length_m) * k / 1024}, kOut);
    if (s.reachable) {
      EXPECT_LE(KneeSineOracle(model, s), KneeSineOracle(model, home) + 1e-12) << k;
    }
  }
  int random = 0, near_s2 = 0, near_s1 = 0;
  auto check_pose = [&](const PlatformPose& x) {
    evaluator.SetSlice(x.z_m);
    evaluator.SetRadiusBound(std::hypot(x.alpha_rad, x.beta_rad));
    const PoseMargins m = evaluator.Inspect(x.alpha_rad, x.beta_rad);
    const PoseSolution s = SolvePose(model, x, kOut);
    if (!s.reachable) return false;
    const Ld sigma = SigmaMinOracle(model, s), knee = KneeSineFromDistances(model, s);
    // The lower bound: never above sigma_min, and within sqrt(3) of it down to J's rounding (1e-12 of
    // |J|: next to S2 = 0 sigma_min is rounding and the bound rightly 0).
    const Ld rounding = 1e-12L * GainJacobian(model, s).norm();
    EXPECT_LE(static_cast<Ld>(m.s2_sigma_min_m2), sigma * (1 + 1e-12L) + 1e-300L);
    EXPECT_GE(static_cast<Ld>(m.s2_sigma_min_m2) * std::sqrt(3.0L) * (1 + 1e-9L) + rounding, sigma);
    EXPECT_NEAR(m.s2_measure, static_cast<double>(sigma / ref.sigma_min_m2), 1e-9);
    EXPECT_LE(m.s2_measure_lower_bound, m.s2_measure * (1 + 1e-12) + 1e-12);
    EXPECT_NEAR(m.knee_sine_min, static_cast<double>(knee), 1e-12);
    EXPECT_LE(static_cast<Ld>(m.knee_sine_min), knee + 1e-15L);
    // The knee's angle from its position: half the digits next to S1 = 0.
    EXPECT_NEAR(m.knee_sine_min, static_cast<double>(KneeSineOracle(model, s)), 1e-7);
    // The verdict's S1 threshold as a distance range: inside it iff the knee sine is at least X.
    const KneeSineRange range = KneeSineDistances(model, check.singularity_margin);
    for (int i = 0; i < 3; ++i) {
      const double d = s.legs[i].distance_m;
      const bool in_range = d > range.lo_m && d < range.hi_m;
      const double ks = KneeSine(model, d);
      if (std::abs(ks - check.singularity_margin) > 1e-9) {
        EXPECT_EQ(in_range, ks > check.singularity_margin) << d;
      }
    }
    return true;
  };
  for (int k = 0; k < 300; ++k) {
    const double t = DegToRad(60) * std::sqrt(u(rng)), w = 2 * kPi * u(rng), z = 0.2 + 1.2 * u(rng);
    random += check_pose({t * std::cos(w), t * std::sin(w), z});
  }
  // Next to S2 = 0: along rays from the centre of slices whose r_s2 is set by the sign change.
  for (const double z : {0.35, 0.4, 0.5, 0.6}) {
    const PoseSolution c = SolvePose(model, {0, 0, z}, kOut);
    ASSERT_TRUE(c.reachable);
    const double sign = GainSingularity(model, c) > 0 ? 1 : -1;
    for (int d = 0; d < 6; ++d) {
      const double w = 2 * kPi * d / 6 + 0.1;
      auto keeps = [&](const PlatformPose& x) {
        const PoseSolution s = SolvePose(model, x, kOut);
        return s.reachable && GainSingularity(model, s) * sign > 0;
      };
      const PlatformPose far{DegToRad(80) * std::cos(w), DegToRad(80) * std::sin(w), z};
      if (keeps(far)) continue;
      const PlatformPose edge = Bisect({0, 0, z}, far, keeps);
      if (!SolvePose(model, edge, kOut).reachable) continue;
      near_s2 += check_pose(edge);
      EXPECT_LT(SigmaMinOracle(model, SolvePose(model, edge, kOut)), 1e-6L * ref.sigma_min_m2) << z;
    }
  }
  // Next to a stretched (high z) or folded (low z) leg.
  for (const double z : {0.12, 0.2, 1.3, 1.42}) {
    for (int d = 0; d < 6; ++d) {
      const double w = 2 * kPi * d / 6 + 0.3;
      auto reach = [&](const PlatformPose& x) { return SolvePose(model, x, kOut).reachable; };
      const PlatformPose far{DegToRad(100) * std::cos(w), DegToRad(100) * std::sin(w), z};
      if (reach(far)) continue;
      const PlatformPose edge = Bisect({0, 0, z}, far, reach);
      near_s1 += check_pose(edge);
      EXPECT_LT(KneeSineFromDistances(model, SolvePose(model, edge, kOut)), 1e-5L) << z;
    }
  }
  std::printf("measures checked at %d random poses, %d next to S2 = 0, %d next to S1 = 0\n", random, near_s2,
              near_s1);
  EXPECT_GT(random, 200);
  EXPECT_GE(near_s2, 6);
  EXPECT_GE(near_s1, 12);
}

/// Random poses of the disk of radius r_rad about (a0, b0): uniform, and on its rim (r (1 - 1e-9)).
std::vector<PlatformPose> PosesInside(double a0, double b0, double r_rad, double z_m, std::mt19937& rng,
                                      int count) {
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<PlatformPose> poses;
  for (int k = 0; k < count; ++k) {
    const double w = 2 * kPi * u(rng);
    const double t = k % 2 == 0 ? r_rad * std::sqrt(u(rng)) : r_rad * (1 - 1e-9);
    poses.push_back({a0 + t * std::cos(w), b0 + t * std::sin(w), z_m});
  }
  return poses;
}

// Inside the certified radii with --singularity-margin X: every pose of r_s1's disk has every knee sine
// at least X, every pose of r_s2's (and so r_s3's) disk also sigma_min at least X sigma_ref, by the long
// double oracles, at random and on the rims; on slices where the margin binds the witness fails it.
TEST(SingularityMargin, MeasuresHoldInsideTheProvenRadii) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  std::mt19937 rng(7);
  int poses = 0, binding_s1 = 0, binding_s2 = 0, binding_s3 = 0;
  for (const double x : {0.05, 0.3}) {
    const Ld sigma_ref = SingularityMarginReference(model, kOut).sigma_min_m2;
    for (const double z_m : {0.15, 0.3, 0.55, 0.8, 1.05, 1.4}) {
      const SliceResult r = SearchSlice(model, z_m, Options(x));
      ASSERT_TRUE(r.centre_reachable);
      // A zero radius claims nothing (not even the centre: its limit is named).
      for (const PlatformPose& p :
           PosesInside(0, 0, r.s1.radius_rad, z_m, rng, r.s1.radius_rad > 0 ? 200 : 0)) {
        const PoseSolution s = SolvePose(model, p, kOut);
        ASSERT_TRUE(s.reachable);
        ASSERT_GE(KneeSineOracle(model, s), static_cast<Ld>(x))
            << "X " << x << " alpha " << RadToDeg(p.alpha_rad) << " beta " << RadToDeg(p.beta_rad) << " z "
            << z_m << " (r_s1 " << RadToDeg(r.s1.radius_rad) << " deg)";
        ++poses;
      }
      for (const double radius : {r.s2.radius_rad, r.s3.radius_rad}) {
        for (const PlatformPose& p : PosesInside(0, 0, radius, z_m, rng, radius > 0 ? 200 : 0)) {
          const PoseSolution s = SolvePose(model, p, kOut);
          ASSERT_TRUE(s.reachable);
          ASSERT_GE(KneeSineOracle(model, s), static_cast<Ld>(x));
          ASSERT_GE(SigmaMinOracle(model, s) / sigma_ref, static_cast<Ld>(x))
              << "X " << x << " alpha " << RadToDeg(p.alpha_rad) << " beta " << RadToDeg(p.beta_rad) << " z "
              << z_m << " (radius " << RadToDeg(radius) << " deg)";
          ++poses;
        }
      }
      binding_s1 += r.s1.limit == LimitKind::kSingularityMargin;
      binding_s2 += r.s2.limit == LimitKind::kSingularityMargin;
      binding_s3 += r.s3.limit == LimitKind::kSingularityMargin;
      // (A knee's margin names its leg; S2's measure none.)
      if (r.s2.limit == LimitKind::kSingularityMargin && r.s2.limiting_leg < 0 && r.s2.radius_rad > 0) {
        // The witness: below X by the oracle, to within what the proven lower bound gives away.
        const PoseSolution w = SolvePose(model, r.s2.limiting_pose, kOut);
        EXPECT_LT(SigmaMinOracle(model, w) / sigma_ref, static_cast<Ld>(x) * std::sqrt(3.0L)) << z_m;
      }
      if (r.s1.limit == LimitKind::kSingularityMargin && r.s1.radius_rad > 0) {
        const PoseSolution w = SolvePose(model, r.s1.limiting_pose, kOut);
        EXPECT_LT(KneeSineOracle(model, w), static_cast<Ld>(x) + 1e-9L) << z_m;
      }
    }
  }
  std::printf("%d poses inside r_s1/r_s2/r_s3 keep the measures; limits at the margin: s1 %d, s2 %d, s3 %d\n",
              poses, binding_s1, binding_s2, binding_s3);
  EXPECT_GT(binding_s1, 0);
  EXPECT_GT(binding_s2, 0);
  EXPECT_GT(binding_s3, 0);
}

// The verdict's own safe disks (the proofs' building block), at S1, S2 and S3 (with the joint limits, and
// with interference alone, where S2's measure is what bounds S3's steps), about poses just inside the
// margin's edge (found by bisection along rays, then moved in by 0.1 % to 3 % of their tilt) and at random:
// every pose the verdict calls safe keeps the level's measures, and so does every pose on its safe disk's
// rim, by the oracles.
TEST(SingularityMargin, TheVerdictsSafeDisksKeepTheMeasures) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  const double x = 0.15;
  int safe = 0, rims = 0, s3_sigma_bound = 0;
  for (const bool joint_limits : {true, false}) {
    SliceSearchOptions o = Options(x);
    o.joint_limits = joint_limits;
    PoseEvaluator evaluator(model, PoseCheckOptionsFor(o));
    const Ld sigma_ref = evaluator.singularity_reference().sigma_min_m2;
    for (const ConstraintLevel level : {ConstraintLevel::kS1, ConstraintLevel::kS2, ConstraintLevel::kS3}) {
      if (!joint_limits && level != ConstraintLevel::kS3) continue;
      for (const double z_m : {0.2, 0.45, 0.7, 0.9, 1.35}) {
        const SliceResult bare = SearchSlice(model, z_m, Options(0));
        const double reach = std::max(bare.s1.upper_rad, bare.s2.upper_rad);
        evaluator.SetSlice(z_m);
        evaluator.SetRadiusBound(reach);
        // The level at the margin's own measures (S2's for S3: S3's other constraints are not the point).
        const ConstraintLevel edge_level = level == ConstraintLevel::kS3 ? ConstraintLevel::kS2 : level;
        std::vector<PlatformPose> poses;
        for (int k = 0; k < 40; ++k) {
          const double t = reach * (0.5 + 0.5 * u(rng)), w = 2 * kPi * u(rng);
          poses.push_back({t * std::cos(w), t * std::sin(w), z_m});
          const PlatformPose far{reach * std::cos(w), reach * std::sin(w), z_m};
          auto holds = [&](const PlatformPose& p) {
            return evaluator.Evaluate(p.alpha_rad, p.beta_rad, edge_level).ok;
          };
          if (holds(far) || !holds({0, 0, z_m})) continue;
          const PlatformPose edge = Bisect({0, 0, z_m}, far, holds);
          const double in = 1 - std::pow(10.0, -3 + 1.5 * u(rng));
          poses.push_back({edge.alpha_rad * in, edge.beta_rad * in, z_m});
        }
        for (const PlatformPose& c : poses) {
          const PoseVerdict v = evaluator.Evaluate(c.alpha_rad, c.beta_rad, level);
          if (!v.ok) continue;
          ++safe;
          std::vector<PlatformPose> checked = {c};
          if (v.safe_radius_rad > 0) {
            for (const PlatformPose& p :
                 PosesInside(c.alpha_rad, c.beta_rad, v.safe_radius_rad, z_m, rng, 16))
              checked.push_back(p);
          }
          for (const PlatformPose& p : checked) {
            const PoseSolution s = SolvePose(model, p, kOut);
            ASSERT_TRUE(s.reachable);
            ++rims;
            ASSERT_GE(KneeSineOracle(model, s), static_cast<Ld>(x)) << z_m;
            if (level != ConstraintLevel::kS1) {
              ASSERT_GE(SigmaMinOracle(model, s) / sigma_ref, static_cast<Ld>(x))
                  << "level " << static_cast<int>(level) << " joint limits " << joint_limits << " z " << z_m
                  << " safe radius " << RadToDeg(v.safe_radius_rad);
            }
          }
          s3_sigma_bound += level == ConstraintLevel::kS3 && !joint_limits;
        }
      }
    }
  }
  std::printf(
      "%d safe poses (%d at S3 by interference alone), %d poses of them and on their safe disks' "
      "rims keep the measures\n",
      safe, s3_sigma_bound, rims);
  EXPECT_GT(safe, 300);
}

// The cells' enclosures with the margin (kinematics/cell_enclosure.h): over small random polar cells near
// the margin's edges (tilts up to the bare r_s1 and r_s2), a cell proven at S1 has every sampled pose's
// knee sine at least X, one proven at S2 also sigma_min at least X sigma_ref, by the oracles; and some
// cells are proven, some not.
TEST(SingularityMargin, CellsProvenWithTheMarginKeepTheMeasures) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  const double x = 0.15;
  PoseCheckOptions check;
  check.singularity_margin = x;
  const PoseEvaluator evaluator(model, check);
  const Ld sigma_ref = evaluator.singularity_reference().sigma_min_m2;
  const kinematics::CellProver prover(model, kOut, 0, x);
  int proven_s1 = 0, proven_s2 = 0, cells = 0;
  for (const double z_m : {0.2, 0.45, 0.7, 0.9, 1.35}) {
    const SliceResult bare = SearchSlice(model, z_m, Options(0));
    const PoseSolution centre = SolvePose(model, {0, 0, z_m}, kOut);
    ASSERT_TRUE(centre.reachable);
    kinematics::CellProofRequest request;
    request.s2 = true;
    request.s2_sign = GainSingularity(model, centre) > 0 ? 1 : -1;
    request.sigma_threshold_m2 = evaluator.sigma_threshold_m2();
    for (int k = 0; k < 300; ++k) {
      const double reach = std::max(bare.s1.radius_rad, bare.s2.radius_rad);
      const double t0 = reach * u(rng), dt = DegToRad(0.05 + 2 * u(rng)), w0 = 2 * kPi * u(rng),
                   dw = 0.002 + 0.05 * u(rng);
      const kinematics::PoseCell cell{kinematics::Interval(t0, t0 + dt), kinematics::Interval(w0, w0 + dw),
                                      kinematics::Interval(z_m)};
      const kinematics::CellProof proof = prover.Prove(cell, request);
      ++cells;
      if (!proof.s1) continue;
      ++proven_s1;
      proven_s2 += proof.s2;
      for (int j = 0; j < 9; ++j) {
        const double t = t0 + dt * (j / 3) / 2.0, w = w0 + dw * (j % 3) / 2.0;
        const PoseSolution s = SolvePose(model, {t * std::cos(w), t * std::sin(w), z_m}, kOut);
        ASSERT_TRUE(s.reachable);
        ASSERT_GE(KneeSineOracle(model, s), static_cast<Ld>(x)) << z_m;
        if (proof.s2) {
          ASSERT_GE(SigmaMinOracle(model, s) / sigma_ref, static_cast<Ld>(x))
              << "z " << z_m << " t " << RadToDeg(t) << " w " << w;
        }
      }
    }
  }
  std::printf("%d cells, %d proven at S1 with the margin, %d at S2\n", cells, proven_s1, proven_s2);
  EXPECT_GT(proven_s2, cells / 10);
  EXPECT_LT(proven_s1, cells);
  EXPECT_LT(proven_s2, proven_s1);
}

// The margin never enlarges the zone: per slice and level, over random margins and three working modes,
// r with a margin is at most r without it and below the witness of a smaller margin; X = 0 is the
// search without a margin, bit for bit.
TEST(SingularityMargin, NeverEnlargesTheZone) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const std::vector<WorkingMode> modes = {
      kOut, {Branch::kOut, Branch::kIn, Branch::kOut}, {Branch::kIn, Branch::kIn, Branch::kIn}};
  int compared = 0, smaller = 0;
  // The checked build (checked_build.h) takes 2 of the 4 slices in each mode.
  const std::vector<double> slices =
      test::kCheckedBuild ? std::vector<double>{0.3, 0.95} : std::vector<double>{0.3, 0.6, 0.95, 1.25};
  for (const WorkingMode& mode : modes) {
    for (const double z_m : slices) {
      SliceSearchOptions none = Options(0, mode);
      none.joint_limits = mode == kOut;  // the other modes have no S3 zone with their joint limits
      const SliceResult base = SearchSlice(model, z_m, none);
      if (!base.centre_reachable) continue;
      SliceResult previous = base;
      double x = 0;
      for (int step = 0; step < 3; ++step) {
        x += 0.12 * u(rng);
        SliceSearchOptions o = none;
        o.singularity_margin = x;
        const SliceResult r = SearchSlice(model, z_m, o);
        const std::pair<const SliceRadius*, const SliceRadius*> levels[] = {
            {&r.s1, &base.s1}, {&r.s2, &base.s2}, {&r.s3, &base.s3}};
        const SliceRadius* before[] = {&previous.s1, &previous.s2, &previous.s3};
        for (int l = 0; l < 3; ++l) {
          const SliceRadius& with = *levels[l].first;
          const SliceRadius& without = *levels[l].second;
          ++compared;
          // Below the witness without the margin (which fails with it too); and at most the radius without
          // it but for what the certified bracket leaves to the cover's order of cells where the margin
          // does not bind (1e-6 rad of a 0.01 deg bracket seen): where it binds, strictly below.
          EXPECT_LE(with.radius_rad, without.radius_rad + none.tolerance_rad)
              << "level " << l + 1 << " z " << z_m << " X " << x;
          if (with.limit == LimitKind::kSingularityMargin) {
            EXPECT_LT(with.radius_rad, without.radius_rad) << "level " << l + 1 << " z " << z_m << " X " << x;
          }
          EXPECT_TRUE(with.radius_rad < without.upper_rad || (with.radius_rad == 0 && without.upper_rad == 0))
              << "level " << l + 1 << " z " << z_m << " X " << x;
          EXPECT_TRUE(with.radius_rad < before[l]->upper_rad ||
                      (with.radius_rad == 0 && before[l]->upper_rad == 0))
              << "level " << l + 1 << " z " << z_m << " X " << x;
          smaller += with.radius_rad < without.radius_rad;
        }
        EXPECT_LE(r.s3.radius_rad, r.s2.radius_rad);
        EXPECT_LE(r.s2.radius_rad, r.s1.radius_rad);
        previous = r;
      }
    }
  }
  std::printf("%d radii with a singularity margin, %d strictly smaller than without\n", compared, smaller);
  EXPECT_GT(smaller, compared / 2);
}

// A margin that leaves no safe centre gives zero radii with the limit named (not an error): at z = 0.1 m
// the centre's legs are folded past a knee sine of 0.2.
TEST(SingularityMargin, NoSafeCentreGivesZeroRadiiWithTheLimitNamed) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const SliceResult r = SearchSlice(model, 0.1, Options(0.2));
  EXPECT_TRUE(r.centre_reachable);
  EXPECT_EQ(r.s1.radius_rad, 0);
  EXPECT_EQ(r.s1.limit, LimitKind::kSingularityMargin);
  EXPECT_EQ(r.s3.radius_rad, 0);
  EXPECT_STREQ(LimitKindName(LimitKind::kSingularityMargin), "singularity_margin");
}

}  // namespace
}  // namespace swz
