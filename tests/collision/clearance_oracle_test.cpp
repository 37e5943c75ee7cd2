// SPDX-License-Identifier: BSD-3-Clause
// The clearance bounds against an exact oracle (CGAL): ClearanceLowerBound and the routines behind it
// (src/collision/convex_separation.h) never exceed the exact distance of the shapes as the checker holds
// them, at random poses and at degenerate ones (aligned boxes, touching faces, parallel edges, a box
// turned by exactly 90 degrees, the level platform); and they are tight where they should be (boxes
// separated along a face normal).
//
// Oracle: CGAL::Polytope_distance_d with an exact number type (Gmpzf) on the boxes' corners (or a convex
// mesh's vertices) placed in doubles, as X_B_Shape * corner_S: the exact distance of the convex hulls of
// those doubles, compared with the bound exactly (bound^2 * denominator <= numerator in Gmpzf).
#include "collision/convex_separation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "collision/exact_distance_oracle.h"
#include "swz/angles.h"
#include "swz/collision_pairs.h"
#include "swz/interference.h"
#include "swz/kinematics.h"
#include "swz/link_poses.h"
#include "swz/robot_loader.h"
#include "swz/triangle_mesh.h"
#include "test_robots.h"
#include "test_shapes.h"

namespace swz {
namespace {

using test::BoxMesh;

using Eigen::Vector3d;
using test::At;
using test::BoxCorners_B;
using test::BoxShape;
using test::ExactDistance;
using test::LPrism;
using test::MeshShape;
using test::RandomRotation;
using test::TwoShapes;

collision::OrientedBox PlacedBox(const Eigen::Isometry3d& X_B_Shape, const Vector3d& size_m) {
  collision::OrientedBox box;
  box.centre_W = X_B_Shape.translation();
  box.axes_W = X_B_Shape.linear();
  box.half_m = 0.5 * size_m;
  return box;
}

/// A rotation whose matrix has entries 0 and +-1 only: a quarter turn about axis `axis` (0, 1, 2).
Eigen::Matrix3d ExactQuarterTurn(int axis) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  R(axis, axis) = 1;
  R(j, i) = 1;
  R(i, j) = -1;
  return R;
}

/// A convex mesh: the octahedron with vertices at +-r_m[i] along axis i.
std::shared_ptr<const TriangleMesh> Octahedron(const Vector3d& r_m) {
  std::vector<Vector3d> v = {{r_m.x(), 0, 0},  {-r_m.x(), 0, 0}, {0, r_m.y(), 0},
                             {0, -r_m.y(), 0}, {0, 0, r_m.z()},  {0, 0, -r_m.z()}};
  return MakeTriangleMesh(
      v, {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}},
      "octahedron");
}

/// Two boxes in a checker (base and platform bodies), with the oracle at the poses the checker holds.
class BoxPairOracle {
 public:
  BoxPairOracle(const Vector3d& size_a_m, const Vector3d& size_b_m, CollisionBackend backend)
      : size_a_m_(size_a_m),
        size_b_m_(size_b_m),
        checker_(TwoShapes(BoxShape("base_link", size_a_m), BoxShape("platform_link", size_b_m)), backend) {}

  /// Places box a at X_a and box b at X_b (the base and the platform bodies).
  void Place(const Eigen::Isometry3d& X_a, const Eigen::Isometry3d& X_b) {
    std::array<Eigen::Isometry3d, kNumBodies> X;
    X.fill(Eigen::Isometry3d::Identity());
    X[static_cast<int>(BodyId::kBase)] = X_a;
    X[static_cast<int>(BodyId::kPlatform)] = X_b;
    checker_.SetBodyPoses(X);
    X_a_ = X_a;
    X_b_ = X_b;
  }
  ExactDistance Exact() const {
    return ExactDistance(BoxCorners_B(X_a_, size_a_m_), BoxCorners_B(X_b_, size_b_m_));
  }
  collision::BoxSeparation Sat() const {
    return collision::BoxSatSeparation(PlacedBox(X_a_, size_a_m_), PlacedBox(X_b_, size_b_m_));
  }
  InterferenceChecker& checker() { return checker_; }

 private:
  Vector3d size_a_m_, size_b_m_;
  InterferenceChecker checker_;
  Eigen::Isometry3d X_a_ = Eigen::Isometry3d::Identity(), X_b_ = Eigen::Isometry3d::Identity();
};

/// The checker's proven separation (its bound plus the contact tolerance it subtracts) is at most the
/// exact distance, and so is the SAT separation; returns the exact distance.
double ExpectBoundsHold(BoxPairOracle& o, const std::string& where) {
  const ExactDistance exact = o.Exact();
  const double clearance_m = o.checker().ClearanceLowerBound(0, HUGE_VAL);
  EXPECT_TRUE(exact.BoundHolds(clearance_m, kContactTolerance_m))
      << where << ": bound " << clearance_m + kContactTolerance_m << " > exact " << exact.distance_m();
  // The SAT separation before its rounding allowance may exceed the exact distance by rounding only.
  const double sat_m = o.Sat().gap_m;
  EXPECT_TRUE(exact.BoundHolds(sat_m, -collision::RoundingAllowance_m(2)))
      << where << ": SAT " << sat_m << " > exact " << exact.distance_m();
  // The verdict follows the contact policy.
  const PairVerdict v = o.checker().Check(0);
  EXPECT_EQ(v.interferes, clearance_m <= 0) << where;
  EXPECT_FALSE(v.disagree()) << where;
  return exact.distance_m();
}

// Random boxes at random poses, and the same moved towards each other to near contact: the bound holds,
// and for two boxes it is tight (the exact distance to rounding, the allowances aside).
TEST(ClearanceOracle, RandomPosesNeverExceedTheExactDistanceAndAreTight) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), size(0.02, 0.6);
  int apart = 0, near = 0;
  for (int i = 0; i < 1500; ++i) {
    const Vector3d size_a(size(rng), size(rng), size(rng)), size_b(size(rng), size(rng), size(rng));
    BoxPairOracle o(size_a, size_b, CollisionBackend::kBoth);
    const Eigen::Isometry3d X_a = At(RandomRotation(rng), 0.3 * Vector3d(u(rng), u(rng), u(rng)));
    Eigen::Isometry3d X_b = At(RandomRotation(rng), 0.8 * Vector3d(u(rng), u(rng), u(rng)));
    o.Place(X_a, X_b);
    double d = ExpectBoundsHold(o, "pose " + std::to_string(i));
    if (d > 0 && i % 2) {
      // Towards a along the centres' line by 0.99 of the distance: apart by at most ~0.01 of it, or in.
      X_b.translation() -= 0.99 * d * (X_b.translation() - X_a.translation()).normalized();
      o.Place(X_a, X_b);
      d = ExpectBoundsHold(o, "moved pose " + std::to_string(i));
    }
    if (d > 0) {
      ++apart;
      near += d < 0.01;
      EXPECT_GE(o.checker().ClearanceLowerBound(0, HUGE_VAL) + kContactTolerance_m, d - 1e-11)
          << "pose " << i;
    }
  }
  EXPECT_GT(apart, 500);
  EXPECT_GT(near, 50);
}

/// Two aligned boxes for case `i`: sizes, box b turned by an exact quarter turn or not at all (still
/// aligned), b's centre p from a's separated by gap_m along axis i % 3 (the other projections
/// overlapping), a's centre p_a on a dyadic grid. The gaps cycle through 0, 1e-12 ... 0.25 m.
struct AlignedPair {
  Vector3d size_a, size_b, p, p_a;
  Eigen::Matrix3d R_b;
  double gap_m = 0;
};
AlignedPair DrawAlignedPair(int i, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1, 1), size(0.02, 0.6);
  const std::array<double, 7> gaps_m = {0, 1e-12, 1e-9, 2e-9, 1e-6, 1e-3, 0.25};
  AlignedPair pair;
  pair.size_a = Vector3d(size(*rng), size(*rng), size(*rng));
  pair.size_b = Vector3d(size(*rng), size(*rng), size(*rng));
  const int axis = i % 3;
  pair.gap_m = gaps_m[i % gaps_m.size()];
  pair.R_b = (i / 3) % 2 ? ExactQuarterTurn((i / 6) % 3) : Eigen::Matrix3d::Identity();
  const Vector3d half_b_B = (pair.R_b * (0.5 * pair.size_b)).cwiseAbs();
  pair.p = Vector3d::Zero();
  for (int j = 0; j < 3; ++j) pair.p[j] = 0.9 * u(*rng) * std::min(0.5 * pair.size_a[j], half_b_B[j]);
  pair.p[axis] =
      0.5 * pair.size_a[axis] + half_b_B[axis] + pair.gap_m;  // in doubles: the oracle has the real gap
  pair.p_a = 0.125 * Vector3d(u(*rng), u(*rng), u(*rng)).array().round().matrix();  // dyadic
  return pair;
}

// Aligned boxes, separated along a face normal (the other two projections overlapping): the SAT
// separation is the exact distance, and the checker's bound is tight to its allowances.
TEST(ClearanceOracle, AlignedBoxesAreTight) {
  std::mt19937 rng(12);
  for (int i = 0; i < 300; ++i) {
    const AlignedPair pair = DrawAlignedPair(i, &rng);
    const Vector3d &size_a = pair.size_a, &size_b = pair.size_b, &p = pair.p, &p_a = pair.p_a;
    const Eigen::Matrix3d& R_b = pair.R_b;
    const double gap_m = pair.gap_m;
    BoxPairOracle o(size_a, size_b, CollisionBackend::kBoth);
    o.Place(At(Eigen::Matrix3d::Identity(), p_a), At(R_b, p_a + p));
    const std::string where = "pose " + std::to_string(i) + " gap " + std::to_string(gap_m);
    const double exact_m = ExpectBoundsHold(o, where);
    EXPECT_NEAR(exact_m, gap_m, 1e-12) << where;
    EXPECT_GE(o.Sat().gap_m, exact_m - 1e-12) << where;
    EXPECT_GE(o.checker().ClearanceLowerBound(0, HUGE_VAL) + kContactTolerance_m, exact_m - 1e-11) << where;
    EXPECT_EQ(o.checker().Check(0).interferes, gap_m <= kContactTolerance_m) << where;
  }
}

// AlignedBoxesAreTight with the boxes as convex meshes (a box mesh against a box, and two box meshes):
// the GJK of the support-gap stage at its most degenerate (parallel faces, every support point a tie).
// The bound holds exactly, is tight to GJK's tolerance, and the verdict is "interferes" exactly when
// the gap is at most the contact tolerance.
TEST(ClearanceOracle, AlignedBoxMeshesAreTight) {
  std::mt19937 rng(13);
  for (int i = 0; i < 200; ++i) {
    const AlignedPair pair = DrawAlignedPair(i, &rng);
    const Vector3d &size_a = pair.size_a, &size_b = pair.size_b, &p = pair.p, &p_a = pair.p_a;
    const Eigen::Matrix3d& R_b = pair.R_b;
    const double gap_m = pair.gap_m;
    const bool both_meshes = i % 2 == 1;
    InterferenceChecker checker(TwoShapes(MeshShape("base_link", BoxMesh(size_a)),
                                          both_meshes ? MeshShape("platform_link", BoxMesh(size_b))
                                                      : BoxShape("platform_link", size_b)),
                                CollisionBackend::kBoth);
    std::array<Eigen::Isometry3d, kNumBodies> X;
    X.fill(Eigen::Isometry3d::Identity());
    X[static_cast<int>(BodyId::kBase)] = At(Eigen::Matrix3d::Identity(), p_a);
    X[static_cast<int>(BodyId::kPlatform)] = At(R_b, p_a + p);
    checker.SetBodyPoses(X);
    const ExactDistance exact(BoxCorners_B(X[static_cast<int>(BodyId::kBase)], size_a),
                              BoxCorners_B(X[static_cast<int>(BodyId::kPlatform)], size_b));
    const std::string where = "pose " + std::to_string(i) + " gap " + std::to_string(gap_m) +
                              (both_meshes ? " mesh-mesh" : " mesh-box");
    EXPECT_NEAR(exact.distance_m(), gap_m, 1e-12) << where;
    for (const double wanted_m : {0.0, 1e-3, HUGE_VAL}) {
      const double clearance_m = checker.ClearanceLowerBound(0, wanted_m);
      EXPECT_TRUE(exact.BoundHolds(clearance_m, kContactTolerance_m))
          << where << ": bound " << clearance_m + kContactTolerance_m << " > exact " << exact.distance_m();
      if (wanted_m == HUGE_VAL && exact.distance_m() > 0) {
        EXPECT_GE(clearance_m + kContactTolerance_m, exact.distance_m() - 1e-10) << where;
      }
    }
    const PairVerdict v = checker.Check(0);
    EXPECT_EQ(v.interferes, gap_m <= kContactTolerance_m) << where;
    EXPECT_FALSE(v.disagree()) << where;
  }
}

// The mesh robot at level poses (socket housings on the base plates face to face at z = 0.10 m, links
// and housings aligned with the platform): for every pair of convex solids (boxes, convex meshes), the
// proven bound is at most the exact distance of the placed vertices' hulls and tight to 1e-10 m.
TEST(ClearanceOracle, LevelPlatformPairsOfTheMeshRobot) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech_mesh.urdf"));
  InterferenceChecker checker(model, CollisionBackend::kBoth);
  auto placed_points = [&](const CollisionShape& shape, const Eigen::Isometry3d& X_B_Shape) {
    if (shape.type == CollisionShape::Type::kBox) return BoxCorners_B(X_B_Shape, shape.box_size_m);
    std::vector<Vector3d> points;
    for (const Vector3d& v : shape.mesh->vertices_S) points.push_back(X_B_Shape * v);
    return points;
  };
  int convex_pairs = 0, with_mesh = 0, touching = 0;
  for (double z_m : {0.10, 0.3, 0.5, 0.9}) {
    const PoseSolution s =
        SolvePose(model, PlatformPose{0, 0, z_m}, {Branch::kOut, Branch::kOut, Branch::kOut});
    ASSERT_TRUE(s.reachable);
    const auto X_B_Body = BodyPoses(model, s);
    checker.SetBodyPoses(X_B_Body);
    for (int k = 0; k < static_cast<int>(checker.pairs().size()); ++k) {
      const ShapePair& p = checker.pairs()[k];
      const CollisionShape& a = model.bodies[p.body_a].shapes[p.shape_a];
      const CollisionShape& b = model.bodies[p.body_b].shapes[p.shape_b];
      auto convex_solid = [](const CollisionShape& c) {
        return c.type == CollisionShape::Type::kBox ||
               (c.type == CollisionShape::Type::kMesh && c.mesh->convex);
      };
      if (!convex_solid(a) || !convex_solid(b)) continue;
      ++convex_pairs;
      with_mesh += a.type == CollisionShape::Type::kMesh || b.type == CollisionShape::Type::kMesh;
      const ExactDistance exact(placed_points(a, X_B_Body[p.body_a] * a.X_BodyShape),
                                placed_points(b, X_B_Body[p.body_b] * b.X_BodyShape));
      touching += exact.distance_m() == 0;
      const double clearance_m = checker.ClearanceLowerBound(k, HUGE_VAL);
      EXPECT_TRUE(exact.BoundHolds(clearance_m, kContactTolerance_m))
          << ShapePairName(model, p) << " at z " << z_m << ": " << clearance_m << " vs "
          << exact.distance_m();
      if (exact.distance_m() > 0) {  // touching: any bound <= 0 is right
        EXPECT_GE(clearance_m + kContactTolerance_m, exact.distance_m() - 1e-10)
            << ShapePairName(model, p) << " at z " << z_m;
      }
    }
  }
  std::printf("mesh robot, level poses: %d convex pairs (%d with a mesh, %d touching)\n", convex_pairs,
              with_mesh, touching);
  EXPECT_GT(with_mesh, 100);
  EXPECT_GT(touching, 0);  // the socket housings on the base plates at z = 0.10 m
}

// Degenerate contacts: touching faces with random offsets, edges along edges, vertices on vertices,
// parallel edges of boxes turned about a common axis, rotations by pi/2 in doubles (cos = 6e-17).
TEST(ClearanceOracle, DegenerateContactsNeverExceedTheExactDistance) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1, 1), size(0.05, 0.5), angle(-kPi, kPi);
  const std::array<double, 6> gaps_m = {-1e-9, 0, 1e-15, 1e-9, 1e-6, 0.05};
  int n = 0;
  for (int i = 0; i < 600; ++i) {
    const Vector3d size_a(size(rng), size(rng), size(rng)), size_b(size(rng), size(rng), size(rng));
    const double gap_m = gaps_m[i % gaps_m.size()];
    Eigen::Matrix3d R_b = Eigen::Matrix3d::Identity();
    Vector3d p = Vector3d::Zero();
    const Vector3d half_a = 0.5 * size_a;
    switch ((i / gaps_m.size()) % 4) {
      case 0: {  // vertex to vertex, along the diagonal (aligned boxes)
        const Vector3d half_b = 0.5 * size_b;
        p = half_a + half_b + Vector3d::Constant(gap_m / std::sqrt(3.0));
        break;
      }
      case 1: {  // edge to edge: aligned, apart along x and y
        const Vector3d half_b = 0.5 * size_b;
        p = half_a + half_b + Vector3d(gap_m / std::sqrt(2.0), gap_m / std::sqrt(2.0), 0);
        p.z() = 0.5 * u(rng) * std::min(size_a.z(), size_b.z());
        break;
      }
      case 2: {  // parallel edges: b turned about z by any angle, above a's top face
        R_b = Eigen::AngleAxisd(angle(rng), Vector3d::UnitZ()).toRotationMatrix();
        p = Vector3d(0.3 * u(rng), 0.3 * u(rng), half_a.z() + 0.5 * size_b.z() + gap_m);
        break;
      }
      case 3: {  // a quarter turn in doubles about a random axis, face to face along x
        R_b = Eigen::AngleAxisd(kPi / 2, Vector3d::Unit(i % 3)).toRotationMatrix();
        const Vector3d half_b_B = (R_b * (0.5 * size_b)).cwiseAbs();
        p = Vector3d(half_a.x() + half_b_B.x() + gap_m, 0.2 * u(rng) * half_a.y(), 0.2 * u(rng) * half_a.z());
        break;
      }
    }
    BoxPairOracle o(size_a, size_b, CollisionBackend::kBoth);
    const Eigen::Isometry3d X_a = At(RandomRotation(rng), 0.2 * Vector3d(u(rng), u(rng), u(rng)));
    // In a's frame, then both placed by one random pose (rounding moves the contact either way).
    o.Place(X_a, X_a * At(R_b, p));
    ExpectBoundsHold(o, "case " + std::to_string(i));
    // And the same relative pose with a at the origin, unrotated: the aligned cases stay aligned.
    o.Place(Eigen::Isometry3d::Identity(), At(R_b, p));
    ExpectBoundsHold(o, "aligned case " + std::to_string(i));
    ++n;
  }
  EXPECT_EQ(n, 600);
}

// The shipped robot at the level platform: every box pair's bound is at most the exact distance, and
// tight (face to face contacts by design at z = 0.10 m; FCL #508 at z = 0.5 m).
TEST(ClearanceOracle, LevelPlatformPairsOfTheShippedRobot) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  InterferenceChecker checker(model, CollisionBackend::kBoth);
  for (double z_m : {0.10, 0.3, 0.5, 0.9}) {
    const PoseSolution s =
        SolvePose(model, PlatformPose{0, 0, z_m}, {Branch::kOut, Branch::kOut, Branch::kOut});
    ASSERT_TRUE(s.reachable);
    const auto X_B_Body = BodyPoses(model, s);
    checker.SetBodyPoses(X_B_Body);
    for (int k = 0; k < static_cast<int>(checker.pairs().size()); ++k) {
      const ShapePair& p = checker.pairs()[k];
      const CollisionShape& a = model.bodies[p.body_a].shapes[p.shape_a];
      const CollisionShape& b = model.bodies[p.body_b].shapes[p.shape_b];
      ASSERT_TRUE(a.type == CollisionShape::Type::kBox && b.type == CollisionShape::Type::kBox);
      const ExactDistance exact(BoxCorners_B(X_B_Body[p.body_a] * a.X_BodyShape, a.box_size_m),
                                BoxCorners_B(X_B_Body[p.body_b] * b.X_BodyShape, b.box_size_m));
      const double clearance_m = checker.ClearanceLowerBound(k, HUGE_VAL);
      EXPECT_TRUE(exact.BoundHolds(clearance_m, kContactTolerance_m))
          << ShapePairName(model, p) << " at z " << z_m << ": " << clearance_m << " vs "
          << exact.distance_m();
      if (exact.distance_m() > 0) {
        EXPECT_GE(clearance_m + kContactTolerance_m, exact.distance_m() - 1e-11) << ShapePairName(model, p);
      }
    }
  }
}

// FCL issue #508: at the level pose z = 0.5 m, libccd's GJK puts leg1_active_link#0/platform_link#0
// 0.5892 m apart; they are 0.5505 m apart. The bound is at most the exact distance, and tight.
TEST(ClearanceOracle, Fcl508AlignedBoxesRegression) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  InterferenceChecker checker(model, CollisionBackend::kFcl);
  const PoseSolution s =
      SolvePose(model, PlatformPose{0, 0, 0.5}, {Branch::kOut, Branch::kOut, Branch::kOut});
  ASSERT_TRUE(s.reachable);
  const auto X_B_Body = BodyPoses(model, s);
  checker.SetBodyPoses(X_B_Body);
  int found = 0;
  for (int k = 0; k < static_cast<int>(checker.pairs().size()); ++k) {
    const ShapePair& p = checker.pairs()[k];
    if (ShapePairName(model, p) != "leg1_active_link#0/platform_link#0") continue;
    ++found;
    const CollisionShape& a = model.bodies[p.body_a].shapes[p.shape_a];
    const CollisionShape& b = model.bodies[p.body_b].shapes[p.shape_b];
    const ExactDistance exact(BoxCorners_B(X_B_Body[p.body_a] * a.X_BodyShape, a.box_size_m),
                              BoxCorners_B(X_B_Body[p.body_b] * b.X_BodyShape, b.box_size_m));
    EXPECT_NEAR(exact.distance_m(), 0.5505, 5e-4);
    const double clearance_m = checker.ClearanceLowerBound(k, HUGE_VAL);
    EXPECT_TRUE(exact.BoundHolds(clearance_m, kContactTolerance_m))
        << clearance_m << " vs " << exact.distance_m();
    EXPECT_GE(clearance_m + kContactTolerance_m, exact.distance_m() - 1e-11);
    // The 15 axes alone are loose here (aligned boxes apart diagonally: nearest points on parallel edges).
    const collision::BoxSeparation sat =
        collision::BoxSatSeparation(PlacedBox(X_B_Body[p.body_a] * a.X_BodyShape, a.box_size_m),
                                    PlacedBox(X_B_Body[p.body_b] * b.X_BodyShape, b.box_size_m));
    EXPECT_LT(sat.gap_m, exact.distance_m() - 1e-3);
    // What FCL says, for the record (not asserted: a fixed FCL would be welcome).
    const double fcl_m = checker.Distances(k).fcl_distance_m;
    RecordProperty("fcl_distance_m", std::to_string(fcl_m));
    RecordProperty("exact_distance_m", std::to_string(exact.distance_m()));
    if (fcl_m > exact.distance_m() + 1e-6) {
      std::printf("FCL #508 still present: FCL %.6f m, exact %.6f m, bound %.6f m\n", fcl_m,
                  exact.distance_m(), clearance_m + kContactTolerance_m);
    }
  }
  EXPECT_EQ(found, 1);
}

// A convex mesh (an octahedron) against a box and against another convex mesh: the bound (SAT of the
// holding boxes, the support gap along FCL's direction over the vertices, the surfaces' bound) is at
// most the exact distance of the vertices' hulls, and mostly tight.
TEST(ClearanceOracle, ConvexMeshesNeverExceedTheExactDistance) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto octahedron = Octahedron({0.3, 0.2, 0.1});
  const Vector3d box_m(0.4, 0.1, 0.25);
  std::vector<Vector3d> box_corners_S = BoxCorners_B(Eigen::Isometry3d::Identity(), box_m);
  for (bool mesh_pair : {false, true}) {
    const CollisionShape on_base =
        mesh_pair ? MeshShape("base_link", Octahedron({0.1, 0.25, 0.15})) : BoxShape("base_link", box_m);
    const std::vector<Vector3d>& base_points_S = mesh_pair ? on_base.mesh->vertices_S : box_corners_S;
    InterferenceChecker checker(TwoShapes(on_base, MeshShape("platform_link", octahedron)),
                                CollisionBackend::kBoth);
    int apart = 0, tight = 0;
    for (int i = 0; i < 800; ++i) {
      const Eigen::Isometry3d X_base = At(RandomRotation(rng), 0.1 * Vector3d(u(rng), u(rng), u(rng)));
      const Eigen::Isometry3d X_platform = At(RandomRotation(rng), 0.6 * Vector3d(u(rng), u(rng), u(rng)));
      std::array<Eigen::Isometry3d, kNumBodies> X;
      X.fill(Eigen::Isometry3d::Identity());
      X[static_cast<int>(BodyId::kBase)] = X_base;
      X[static_cast<int>(BodyId::kPlatform)] = X_platform;
      checker.SetBodyPoses(X);
      std::vector<Vector3d> p_base, p_platform;
      for (const Vector3d& v : base_points_S) p_base.push_back(X_base * v);
      for (const Vector3d& v : octahedron->vertices_S) p_platform.push_back(X_platform * v);
      const ExactDistance exact(p_base, p_platform);
      const double clearance_m = checker.ClearanceLowerBound(0, HUGE_VAL);
      EXPECT_TRUE(exact.BoundHolds(clearance_m, kContactTolerance_m))
          << i << ": " << clearance_m << " vs " << exact.distance_m();
      EXPECT_FALSE(checker.Check(0).disagree()) << i;
      if (exact.distance_m() > 0) {
        ++apart;
        tight += clearance_m + kContactTolerance_m >= exact.distance_m() - 1e-9;
      }
    }
    std::printf("convex %s: %d of %d pairs apart are tight to 1e-9 m\n", mesh_pair ? "mesh-mesh" : "box-mesh",
                tight, apart);
    EXPECT_GT(apart, 200);
    EXPECT_EQ(tight, apart) << "mesh pair " << mesh_pair;  // GJK's direction, to its 1e-10 m tolerance
  }
}

// A non-convex mesh (the L prism) against a box: the bound, in the search (wanted 0) and in a report
// (wanted infinite), is at most the exact distance, the least over the L's three convex parts; in a
// report it is tight; and the verdict frees every pair apart by more than twice the tolerance (the
// surfaces' bound settles contact: the hull's gap alone would not free a box in the notch).
TEST(ClearanceOracle, NonConvexMeshNeverExceedsTheExactDistance) {
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> u(-1, 1);
  const Vector3d box_m(0.2, 0.15, 0.3);
  InterferenceChecker checker(TwoShapes(MeshShape("base_link", LPrism()), BoxShape("platform_link", box_m)),
                              CollisionBackend::kBoth);
  int apart = 0, in_notch = 0;
  for (int i = 0; i < 600; ++i) {
    const Eigen::Isometry3d X_base = At(RandomRotation(rng), 0.05 * Vector3d(u(rng), u(rng), u(rng)));
    // A third of the poses in the notch's region, the rest anywhere near.
    const Vector3d p_S = i % 3 ? 1.1 * Vector3d(u(rng), u(rng), u(rng))
                               : Vector3d(0.25 + 0.2 * u(rng), 0.25 + 0.2 * u(rng), 0.3 * u(rng));
    const Eigen::Isometry3d X_platform = At(X_base.linear() * RandomRotation(rng), X_base * p_S);
    std::array<Eigen::Isometry3d, kNumBodies> X;
    X.fill(Eigen::Isometry3d::Identity());
    X[static_cast<int>(BodyId::kBase)] = X_base;
    X[static_cast<int>(BodyId::kPlatform)] = X_platform;
    checker.SetBodyPoses(X);
    const std::vector<Vector3d> box_B = BoxCorners_B(X_platform, box_m);
    double exact_m = HUGE_VAL;
    bool holds_search = true, holds_report = true;
    const double search_m = checker.ClearanceLowerBound(0, 0),
                 report_m = checker.ClearanceLowerBound(0, HUGE_VAL);
    for (const Vector3d& centre_S :
         {Vector3d(-0.25, -0.25, 0), Vector3d(0.25, -0.25, 0), Vector3d(-0.25, 0.25, 0)}) {
      const ExactDistance part(
          BoxCorners_B(X_base * At(Eigen::Matrix3d::Identity(), centre_S), {0.5, 0.5, 1}), box_B);
      exact_m = std::min(exact_m, part.distance_m());
      holds_search &= part.BoundHolds(search_m, kContactTolerance_m);
      holds_report &= part.BoundHolds(report_m, kContactTolerance_m);
    }
    EXPECT_TRUE(holds_search) << i << ": " << search_m << " vs " << exact_m;
    EXPECT_TRUE(holds_report) << i << ": " << report_m << " vs " << exact_m;
    const PairVerdict v = checker.Check(0);
    EXPECT_FALSE(v.disagree()) << i;
    if (exact_m > 2 * kContactTolerance_m + 1e-9) {
      ++apart;
      in_notch += i % 3 == 0;
      EXPECT_FALSE(v.interferes) << i << ": apart by " << exact_m;
      EXPECT_GE(report_m + kContactTolerance_m, exact_m - 1e-6) << i;
    }
  }
  EXPECT_GT(apart, 150);
  EXPECT_GT(in_notch, 20);
}

// The routines on their own: a support gap along any direction is at most the exact distance.
TEST(ClearanceOracle, SupportGapIsABoundForAnyDirection) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto octahedron = Octahedron({0.3, 0.2, 0.1});
  for (int i = 0; i < 300; ++i) {
    collision::SupportShape a, b;
    a.kind = collision::SupportShape::Kind::kBox;
    a.box =
        PlacedBox(At(RandomRotation(rng), 0.1 * Vector3d(u(rng), u(rng), u(rng))), Vector3d(0.3, 0.2, 0.1));
    b.kind = collision::SupportShape::Kind::kPoints;
    b.X_WS = At(RandomRotation(rng), Vector3d(u(rng), u(rng), u(rng)));
    b.points_S = &octahedron->vertices_S;
    std::vector<Vector3d> p_a = BoxCorners_B(At(a.box.axes_W, a.box.centre_W), 2 * a.box.half_m), p_b;
    for (const Vector3d& v : octahedron->vertices_S) p_b.push_back(b.X_WS * v);
    const ExactDistance exact(p_a, p_b);
    for (int j = 0; j < 20; ++j) {
      const Vector3d n = Vector3d(u(rng), u(rng), u(rng)).normalized();
      EXPECT_TRUE(exact.BoundHolds(collision::SupportGap(a, b, n), -collision::RoundingAllowance_m(2)));
    }
  }
}

// The one segment-segment routine (both the triangle sets' bound and the capsules' gap take their
// direction from it) against an independent closed form in long double: the distance of two segments is
// the smallest of the four endpoint-to-segment distances and, when the lines' closest points lie inside
// both segments, the distance between the lines. Random segments (at least 1e-3 rad from parallel),
// exactly parallel and collinear ones, crossing ones and points. Only the direction c2 - c1 decides a
// bound, but a wrong pair would leave the capsules' gap loose where the proofs need it tight.
long double PointSegmentDistanceLd(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const long double dx = b.x() - static_cast<long double>(a.x()),
                    dy = b.y() - static_cast<long double>(a.y()),
                    dz = b.z() - static_cast<long double>(a.z());
  const long double px = p.x() - static_cast<long double>(a.x()),
                    py = p.y() - static_cast<long double>(a.y()),
                    pz = p.z() - static_cast<long double>(a.z());
  const long double dd = dx * dx + dy * dy + dz * dz;
  long double t = dd > 0 ? (px * dx + py * dy + pz * dz) / dd : 0;
  t = std::clamp(t, 0.0L, 1.0L);
  const long double ex = px - t * dx, ey = py - t * dy, ez = pz - t * dz;
  return std::sqrt(ex * ex + ey * ey + ez * ez);
}

long double SegmentDistanceLd(const Vector3d& p1, const Vector3d& q1, const Vector3d& p2,
                              const Vector3d& q2) {
  long double best = std::min({PointSegmentDistanceLd(p1, p2, q2), PointSegmentDistanceLd(q1, p2, q2),
                               PointSegmentDistanceLd(p2, p1, q1), PointSegmentDistanceLd(q2, p1, q1)});
  using V = Eigen::Matrix<long double, 3, 1>;
  const V d1 = (q1 - p1).cast<long double>(), d2 = (q2 - p2).cast<long double>(),
          r = (p1 - p2).cast<long double>();
  const long double a = d1.squaredNorm(), e = d2.squaredNorm(), b = d1.dot(d2), c = d1.dot(r), f = d2.dot(r);
  const long double den = a * e - b * b;
  if (den > 1e-6L * a * e) {
    const long double s = (b * f - c * e) / den, t = (a * f - b * c) / den;
    if (s >= 0 && s <= 1 && t >= 0 && t <= 1) best = std::min(best, (r + s * d1 - t * d2).norm());
  }
  return best;
}

TEST(ClearanceOracle, ClosestSegmentPointsAreTheClosest) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-1, 1);
  auto random_point = [&] { return Vector3d(u(rng), u(rng), u(rng)); };
  std::vector<std::array<Vector3d, 4>> cases;
  for (int i = 0; i < 2000; ++i) {
    const std::array<Vector3d, 4> c{random_point(), random_point(), random_point(), random_point()};
    const Vector3d d1 = c[1] - c[0], d2 = c[3] - c[2];
    if (d1.cross(d2).norm() > 1e-3 * d1.norm() * d2.norm()) cases.push_back(c);
  }
  for (int i = 0; i < 300; ++i) {  // exactly parallel (the same direction, scaled by a power of two)
    const Vector3d p1 = random_point(), d = random_point(), p2 = random_point();
    const double scale = std::ldexp(1.0, static_cast<int>(rng() % 5) - 2) * (rng() % 2 ? 1 : -1);
    cases.push_back({p1, p1 + d, p2, p2 + scale * d});
  }
  for (int i = 0; i < 200; ++i) {  // collinear: both on one line
    const Vector3d p = random_point(), d = random_point();
    cases.push_back({p, p + d, p + 0.5 * u(rng) * d, p + (1 + u(rng)) * d});
  }
  for (int i = 0; i < 200; ++i) {  // crossing: the segments share a point
    const Vector3d x = random_point(), d1 = random_point(), d2 = random_point();
    const double s = 0.5 + 0.4 * u(rng), t = 0.5 + 0.4 * u(rng);
    cases.push_back({x - s * d1, x + (1 - s) * d1, x - t * d2, x + (1 - t) * d2});
  }
  for (int i = 0; i < 100; ++i) {  // a point and a segment, two points
    const Vector3d p = random_point(), q = random_point(), r = random_point();
    cases.push_back({p, p, q, r});
    cases.push_back({q, r, p, p});
    cases.push_back({p, p, q, q});
  }
  int checked = 0;
  for (const auto& c : cases) {
    Vector3d c1, c2;
    collision::ClosestSegmentPoints(c[0], c[1], c[2], c[3], &c1, &c2);
    const long double exact = SegmentDistanceLd(c[0], c[1], c[2], c[3]);
    ASSERT_NEAR(static_cast<double>((c2 - c1).norm()), static_cast<double>(exact), 1e-12)
        << "segments (" << c[0].transpose() << ") - (" << c[1].transpose() << ") and (" << c[2].transpose()
        << ") - (" << c[3].transpose() << ")";
    ++checked;
  }
  EXPECT_GE(checked, 2900);  // all but a few of the random pairs are far enough from parallel
}
}  // namespace
}  // namespace swz
