// SPDX-License-Identifier: BSD-3-Clause
// The interference layer: FCL 0.7's known traps, each pinned down, and the contract on clearances.
#include "swz/interference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "swz/error.h"
#include "test_robots.h"

namespace swz {
namespace {

/// A robot whose base and platform each carry one box (edge lengths given), nothing else.
RobotModel TwoBoxes(const Eigen::Vector3d& base_box_m, const Eigen::Vector3d& platform_box_m) {
  RobotModel model = test::IzmirInCode();
  CollisionShape a;
  a.link_name = "base_link";
  a.box_size_m = base_box_m;
  CollisionShape b = a;
  b.link_name = "platform_link";
  b.box_size_m = platform_box_m;
  model.bodies[static_cast<int>(BodyId::kBase)].shapes = {a};
  model.bodies[static_cast<int>(BodyId::kPlatform)].shapes = {b};
  return model;
}

using test::PlatformAt;

Eigen::Isometry3d Shifted(double x, double y = 0, double z = 0, double yaw_rad = 0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

class InterferenceTraps : public ::testing::TestWithParam<CollisionBackend> {};

TEST_P(InterferenceTraps, TouchingFacesInterfere) {
  InterferenceChecker checker(TwoBoxes({1, 1, 1}, {1, 1, 1}), GetParam());
  ASSERT_EQ(checker.pairs().size(), 1u);
  checker.SetBodyPoses(PlatformAt(Shifted(1.0)));  // faces x = 0.5 coincide
  EXPECT_TRUE(checker.Check(0).interferes);
  checker.SetBodyPoses(PlatformAt(Shifted(1.0, 0.5, 0.5)));  // touching along an edge quarter
  EXPECT_TRUE(checker.Check(0).interferes);
}

// The contact policy at the scale of its tolerance: apart by twice kContactTolerance_m is free, apart by
// half of it touches (and interferes), and a nanometre of overlap interferes, by every backend.
TEST_P(InterferenceTraps, NanometreSeparationsAreResolved) {
  InterferenceChecker checker(TwoBoxes({1, 1, 1}, {1, 1, 1}), GetParam());
  checker.SetBodyPoses(PlatformAt(Shifted(1.0 + 2 * kContactTolerance_m)));
  EXPECT_FALSE(checker.Check(0).interferes);
  EXPECT_GT(checker.ClearanceLowerBound(0, HUGE_VAL), 0);
  checker.SetBodyPoses(PlatformAt(Shifted(1.0 + 0.5 * kContactTolerance_m)));
  EXPECT_TRUE(checker.Check(0).interferes);
  EXPECT_LE(checker.ClearanceLowerBound(0, HUGE_VAL), 0);
  checker.SetBodyPoses(PlatformAt(Shifted(1.0 - 1e-9)));
  EXPECT_TRUE(checker.Check(0).interferes);
}

TEST_P(InterferenceTraps, OneBoxWhollyInsideAnotherInterferes) {
  InterferenceChecker checker(TwoBoxes({1, 1, 1}, {0.2, 0.2, 0.2}), GetParam());
  checker.SetBodyPoses(PlatformAt(Shifted(0.1, -0.1, 0.05, 0.3)));
  const PairVerdict v = checker.Check(0);
  EXPECT_TRUE(v.interferes);
  if (v.triangle_checked) {
    EXPECT_TRUE(v.contained);  // the surfaces do not meet: only containment sees it
  }
  EXPECT_LT(checker.FclSignedDistance(0), 0);
}

TEST_P(InterferenceTraps, FortyFiveDegreeRotations) {
  InterferenceChecker checker(TwoBoxes({1, 1, 1}, {1, 1, 1}), GetParam());
  const double corner = 0.5 + std::sqrt(0.5);  // the rotated box's vertex reaches this far
  checker.SetBodyPoses(PlatformAt(Shifted(corner + 1e-6, 0, 0, kPi / 4)));
  EXPECT_FALSE(checker.Check(0).interferes);
  checker.SetBodyPoses(PlatformAt(Shifted(corner - 1e-6, 0, 0, kPi / 4)));
  EXPECT_TRUE(checker.Check(0).interferes);
  checker.SetBodyPoses(PlatformAt(Shifted(corner, 0, 0, kPi / 4)));  // vertex on the face
  EXPECT_TRUE(checker.Check(0).interferes);
}

TEST_P(InterferenceTraps, MovingAnObjectRefreshesItsBoundingVolume) {
  // FCL caches AABBs; a stale one would keep reporting the old answer.
  InterferenceChecker checker(TwoBoxes({1, 1, 1}, {1, 1, 1}), GetParam());
  for (int round = 0; round < 3; ++round) {
    checker.SetBodyPoses(PlatformAt(Shifted(0.5)));
    EXPECT_TRUE(checker.Check(0).interferes);
    checker.SetBodyPoses(PlatformAt(Shifted(3.0)));
    EXPECT_FALSE(checker.Check(0).interferes);
    EXPECT_NEAR(checker.FclSignedDistance(0), 2.0, 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, InterferenceTraps,
                         ::testing::Values(CollisionBackend::kFcl, CollisionBackend::kTriangle,
                                           CollisionBackend::kBoth),
                         [](const auto& param_info) {
                           return std::string(CollisionBackendName(param_info.param));
                         });

TEST(Interference, ClearanceIsALowerBoundThatSurvivesPerturbation) {
  // coal's perturb-and-recheck: moving the boxes together by less than the reported clearance never
  // makes them interfere, and the distance agrees with the triangle test's verdicts around it.
  InterferenceChecker checker(TwoBoxes({0.3, 0.2, 0.1}, {0.25, 0.05, 0.4}), CollisionBackend::kBoth);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(-1, 1);
  int separated = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d p(0.6 * unit(rng), 0.6 * unit(rng), 0.6 * unit(rng));
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    X.translation() = p;
    checker.SetBodyPoses(PlatformAt(X));
    const double clearance = checker.ClearanceLowerBound(0, HUGE_VAL);
    EXPECT_LE(checker.SphereClearance(0), clearance + kContactTolerance_m + 1e-11);
    EXPECT_LE(checker.BoundingClearance(0), checker.FclSignedDistance(0) + 1e-12);
    const PairVerdict v = checker.Check(0);
    EXPECT_FALSE(v.disagree()) << "pose " << k;
    if (clearance <= 0) continue;
    ++separated;
    EXPECT_FALSE(v.interferes);
    // Move the platform box straight towards the base box's centre by 0.99 of the clearance.
    Eigen::Isometry3d closer = X;
    closer.translation() -= 0.99 * clearance * p.normalized();
    checker.SetBodyPoses(PlatformAt(closer));
    EXPECT_FALSE(checker.Check(0).interferes) << "pose " << k;
  }
  EXPECT_GT(separated, 200);
}

TEST(Interference, ParsesBackendNames) {
  EXPECT_EQ(ParseCollisionBackend("fcl"), CollisionBackend::kFcl);
  EXPECT_EQ(ParseCollisionBackend("triangle"), CollisionBackend::kTriangle);
  EXPECT_EQ(ParseCollisionBackend("both"), CollisionBackend::kBoth);
  EXPECT_THROW(ParseCollisionBackend("gjk"), InputError);
}

}  // namespace
}  // namespace swz
