// SPDX-License-Identifier: BSD-3-Clause
// The pair separation over a cell of poses (src/collision/cell_separation.h) against an exact oracle
// (CGAL's exact distance of the hulls, exact_distance_oracle.h): at every sampled pose of a cell the
// bound is at most the exact distance of the two point sets as placed there, for boxes translating and
// turning over a cell (random directions too: the bound holds for any direction) and for the mesh
// robot's pairs over random and degenerate cells of poses (level platform, zero-width heave, one-ulp
// cells) with the bodies' poses of kinematics/cell_body_poses.h. Degenerate pairs: aligned boxes whose
// faces touch at the cell's edge give no positive bound; the bound is tight (to 1e-11 m, the rounding
// allowance) for aligned boxes translating along their gap.
#include "collision/cell_separation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "checked_build.h"
#include "collision/exact_distance_oracle.h"
#include "kinematics/pose_cells.h"
#include "swz/interference.h"
#include "swz/link_poses.h"
#include "swz/robot_loader.h"
#include "test_robots.h"

namespace swz {
namespace {

using Eigen::Vector3d;
using kinematics::Affine;
using kinematics::AffinePose;
using kinematics::Interval;

/// A box's corners about its centre (half extents h), in its body frame.
std::vector<Vector3d> Corners(const Vector3d& h) {
  std::vector<Vector3d> corners;
  for (int c = 0; c < 8; ++c) {
    corners.emplace_back((c & 1) ? h.x() : -h.x(), (c & 2) ? h.y() : -h.y(), (c & 4) ? h.z() : -h.z());
  }
  return corners;
}

/// The points placed at a pose (in doubles, as the oracle sees them).
std::vector<Vector3d> Placed(const Eigen::Isometry3d& X, const std::vector<Vector3d>& points) {
  std::vector<Vector3d> placed;
  for (const Vector3d& u : points) placed.push_back(X * u);
  return placed;
}

/// A constant pose (exact: its doubles are the pose).
AffinePose Constant(const Eigen::Isometry3d& X) {
  AffinePose pose;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) pose.R[i][j] = X.linear()(i, j);
    pose.p[i] = X.translation()[i];
  }
  return pose;
}

TEST(CellSupportGap, AlignedBoxesTranslatingAlongTheirGapAreTightAndTouchingGivesNoBound) {
  const Vector3d h(0.1, 0.05, 0.02);
  const std::vector<Vector3d> box = Corners(h);
  const AffinePose fixed = Constant(Eigen::Isometry3d::Identity());
  for (const double gap : {0.0, 1e-9, 1e-6, 0.02, 0.5}) {
    // b's centre runs over x in [0.2 + gap, 0.22 + gap] (and y, z within the faces' overlap): its
    // smallest distance from a, gap, is at the cell's edge x = 0.2 + gap.
    const Interval x(0.2 + gap, 0.22 + gap);
    AffinePose moving = fixed;
    moving.p = {Affine::Coordinate(x, 1), Affine::Coordinate(Interval(-0.03, 0.03), 2),
                Affine::Coordinate(Interval(-0.01, 0.01), 3)};
    const double bound = collision::CellSupportGap(fixed, box, moving, box, Vector3d::UnitX());
    Eigen::Isometry3d X_b = Eigen::Isometry3d::Identity();
    X_b.translation() = Vector3d(x.lo, 0.03, -0.01);
    const test::ExactDistance exact(box, Placed(X_b, box));
    EXPECT_TRUE(exact.BoundHolds(bound)) << "gap " << gap << " bound " << bound;
    EXPECT_GT(bound, exact.distance_m() - 1e-11) << "gap " << gap;
    if (gap == 0) {
      EXPECT_LE(bound, kContactTolerance_m) << "touching faces must not be proven apart";
    }
  }
}

/// A pose turning about an axis through angles in q and translating along v by e2 and along Z by e3,
/// and the same pose at one point (s_q, s_v, s_z in [-1, 1]).
struct MovingBox {
  Eigen::Matrix3d R0;
  Vector3d axis, p0, v;
  Interval q;
  double heave = 0;
  AffinePose Forms() const {
    const Affine angle = Affine::Coordinate(q, 1);
    const Affine c = Cos(angle), s = Sin(angle);
    const Eigen::Matrix3d K =
        (Eigen::Matrix3d() << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0)
            .finished();
    AffinePose X;
    // R0 Rot(axis, q), Rot = aa + c (I - aa) + s K, its constants products of doubles: enclosed.
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        Affine entry = 0.0;
        for (int k = 0; k < 3; ++k) {
          const Interval r0(R0(i, k));
          const Interval aa_kj = Interval(axis[k]) * Interval(axis[j]);
          const Affine rot = Affine::Of(aa_kj) + c * (Interval(k == j ? 1.0 : 0.0) - aa_kj) + s * K(k, j);
          entry = entry + rot * r0;
        }
        X.R[i][j] = entry;
      }
      X.p[i] = Affine(p0[i]) + Affine::Coordinate(Interval(-1, 1), 2) * v[i] +
               (i == 2 ? Affine::Coordinate(Interval(-heave, heave), 3) : Affine(0.0));
    }
    return X;
  }
  Eigen::Isometry3d At(double sq, double sv, double sz) const {
    const double angle = 0.5 * (q.lo + q.hi) + sq * 0.5 * (q.hi - q.lo);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = R0 * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    X.translation() = p0 + sv * v + Vector3d(0, 0, sz * heave);
    return X;
  }
};

TEST(CellSupportGap, TurningBoxesNeverExceedTheExactDistance) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), pos(0, 1);
  int positive = 0, checks = 0;
  for (int n = 0; n < 300; ++n) {
    const Vector3d ha(0.02 + 0.1 * pos(rng), 0.02 + 0.1 * pos(rng), 0.02 + 0.1 * pos(rng));
    const Vector3d hb(0.02 + 0.1 * pos(rng), 0.02 + 0.1 * pos(rng), 0.02 + 0.1 * pos(rng));
    const std::vector<Vector3d> a = Corners(ha), b = Corners(hb);
    // Level and aligned half of the time (the degenerate poses), else turned at random.
    const bool aligned = n % 2 == 0;
    const Eigen::Matrix3d Ra = aligned ? Eigen::Matrix3d::Identity() : test::RandomRotation(rng);
    const Eigen::Isometry3d X_a = test::At(Ra, Vector3d::Zero());
    MovingBox mb;
    mb.R0 = aligned ? Eigen::Matrix3d::Identity() : test::RandomRotation(rng);
    mb.axis = n % 4 == 0 ? Vector3d::UnitZ() : Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double q0 = aligned ? 0.0 : u(rng), dq = (n % 3) * 0.05 * pos(rng);
    mb.q = Interval(q0 - dq, q0 + dq);
    mb.p0 = (0.25 + 0.3 * pos(rng)) * Vector3d(u(rng), u(rng), aligned ? 0.0 : u(rng)).normalized();
    mb.v = 0.02 * Vector3d(u(rng), u(rng), u(rng));
    mb.heave = n % 5 == 0 ? 0.0 : 0.01 * pos(rng);
    // The centres' direction, or any direction (the bound holds for every one).
    const Vector3d n_B = n % 3 == 1 ? Vector3d(u(rng), u(rng), u(rng)).normalized() : mb.p0.normalized();
    const double bound = collision::CellSupportGap(Constant(X_a), a, mb.Forms(), b, n_B);
    if (bound <= 0) continue;
    ++positive;
    for (const double sq : {-1.0, 0.0, 1.0}) {
      for (const double sv : {-1.0, 1.0}) {
        for (const double sz : {-1.0, 1.0}) {
          const test::ExactDistance exact(Placed(X_a, a), Placed(mb.At(sq, sv, sz), b));
          ASSERT_TRUE(exact.BoundHolds(bound))
              << "case " << n << " bound " << bound << " exact " << exact.distance_m();
          ++checks;
        }
      }
    }
  }
  EXPECT_GT(positive, 100);
  RecordProperty("checks", checks);
}

TEST(CellSupportGap, MeshRobotPairsOverCellsNeverExceedTheExactDistance) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech_mesh.urdf"));
  InterferenceChecker checker(model, CollisionBackend::kFcl);
  const WorkingMode mode{Branch::kOut, Branch::kOut, Branch::kOut};
  std::mt19937 rng(3);
  int proven = 0, checks = 0;
  for (const test::CellCase& cc : test::Cells(29, 20)) {
    const kinematics::PoseCell& cell = cc.cell;
    kinematics::CellBodyPoses poses(model, mode, cell);
    if (poses.Body(0) == nullptr) continue;
    // The nearest directions at the cell's centre, as the cover asks for them.
    const double w = 0.5 * (cell.w.lo + cell.w.hi), z = 0.5 * (cell.z.lo + cell.z.hi);
    const double t = 0.5 * (cell.t.lo + cell.t.hi) * (1 + cell.scale_per_m * (z - cell.z_ref_m));
    const PoseSolution centre = SolvePose(model, {t * std::cos(w), t * std::sin(w), z}, mode);
    ASSERT_TRUE(centre.reachable);
    checker.SetBodyPoses(BodyPoses(model, centre));
    const std::vector<PlatformPose> samples = test::Samples(cell, &rng);
    for (int k = 0; k < static_cast<int>(checker.pairs().size()); ++k) {
      if (checker.SphereClearance(k) > 0.02) continue;  // the near pairs, where a bound is tight
      const ShapePair& p = checker.pairs()[k];
      const Vector3d n_B = checker.NearestDirection_B(k);
      if (n_B == Vector3d::Zero()) continue;
      const auto& a = checker.HullPoints_Body(p.body_a, p.shape_a);
      const auto& b = checker.HullPoints_Body(p.body_b, p.shape_b);
      const double bound = collision::CellSupportGap(*poses.Body(p.body_a), a, *poses.Body(p.body_b), b, n_B);
      if (bound <= 0) continue;
      ++proven;
      // Every 4th of the cell's 30 poses (8: corners, edge midpoints, interior), every 12th (3: two
      // corners and an interior pose) in the checked build (checked_build.h; CGAL's exact distance of
      // two mesh hulls per pose).
      const size_t stride = static_cast<size_t>(test::SampleSize(4, 12));
      for (size_t s = 0; s < samples.size(); s += stride) {
        const auto X = BodyPoses(model, SolvePose(model, samples[s], mode));
        const test::ExactDistance exact(Placed(X[p.body_a], a), Placed(X[p.body_b], b));
        ASSERT_TRUE(exact.BoundHolds(bound))
            << cc.kind << " cell, pair " << k << " bound " << bound << " exact " << exact.distance_m();
        ++checks;
      }
    }
  }
  EXPECT_GT(proven, 100);
  RecordProperty("checks", checks);
}

}  // namespace
}  // namespace swz
