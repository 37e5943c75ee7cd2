// SPDX-License-Identifier: BSD-3-Clause
// The bodies' poses over a cell (kinematics/cell_body_poses.h) contain BodyPoses' value at every pose of
// the cell: each rotation entry and origin coordinate of the 8 bodies, recomputed at sampled poses by the
// point code (SolvePose, BodyPoses), for all 8 working modes, at the random, scaled and degenerate cells
// of pose_cells.h, on the default robot, the robot built in code with its legs turned, and a robot whose
// joint frames are turned so that no revolute axis is a coordinate axis (the Rodrigues formula's general
// path). A cell with poses has every sampled pose reachable, and the poses made from the S1 enclosure's
// own forms are the same; a small cell's poses are tight.
#include "kinematics/cell_body_poses.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "pose_cells.h"
#include "swz/link_poses.h"
#include "swz/robot_loader.h"
#include "test_robots.h"

namespace swz::kinematics {
namespace {

/// v lies in x but for the point code's rounding (1e-12, far below what a wrong formula moves).
::testing::AssertionResult Encloses(const Affine& form, double v, const char* what, int body, int i, int j) {
  const Interval x = form.Range();
  if (x.lo - 1e-12 <= v && v <= x.hi + 1e-12) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << what << " of body " << body << " (" << i << ", " << j << ") = " << v
                                       << " outside [" << x.lo << ", " << x.hi << "]";
}

/// The default robot with every revolute joint's frame turned by Q (its axis by Q^T, and what is fixed in
/// its body turned back, so the robot moves as before with each body frame turned by Q): no axis along a
/// coordinate axis. Leg 1's active axis and leg 2's passive axis are also reversed, with their joint's
/// sign (the same motion, q counted the other way); leg 3's passive sign alone is reversed (not a
/// consistent robot, but a pose BodyPoses computes all the same: the passive angle's general path), and
/// leg 1's axes are parallel only to 1e-7 rad.
RobotModel TurnedJointFrames() {
  RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  Eigen::Isometry3d Q = Eigen::Isometry3d::Identity();
  Q.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (LegModel& leg : model.legs) {
    leg.active.X_ParentJoint = leg.active.X_ParentJoint * Q;
    leg.active.axis_J = Q.linear().transpose() * leg.active.axis_J;
    leg.passive.X_ParentJoint = Q.inverse() * leg.passive.X_ParentJoint * Q;
    leg.passive.axis_J = Q.linear().transpose() * leg.passive.axis_J;
    leg.X_PassiveBall = Q.inverse() * leg.X_PassiveBall;
  }
  model.legs[0].active.axis_J *= -1;
  model.legs[0].theta_sign *= -1;
  model.legs[1].passive.axis_J *= -1;
  model.legs[1].phi_rel_sign *= -1;
  model.legs[2].phi_rel_sign *= -1;
  // Leg 1's axes parallel only to 1e-7 rad (the loader accepts 1e-6): the passive angle's tilt allowance.
  const Eigen::Vector3d a = model.legs[0].passive.axis_J, across = a.unitOrthogonal();
  model.legs[0].passive.axis_J = Eigen::AngleAxisd(1e-7, across) * a;
  return model;
}

struct Counts {
  int cells = 0, with_poses = 0, poses = 0;
};

void CheckRobot(const RobotModel& model, unsigned seed, Counts* counts) {
  std::mt19937 rng(seed);
  for (const WorkingMode& mode : test::AllWorkingModes()) {
    for (const test::CellCase& cc : test::Cells(seed + 17, 40)) {
      const PoseCell& cell = cc.cell;
      CellBodyPoses poses(model, mode, cell);
      ++counts->cells;
      if (poses.Body(0) == nullptr) {
        for (int b = 1; b < kNumBodies; ++b) ASSERT_EQ(poses.Body(b), nullptr);
        continue;
      }
      ++counts->with_poses;
      // Made from the enclosures' own platform and legs (as the cover makes them): the same forms.
      CellLegs legs;
      CellProver(model, mode, 0).Prove(cell, {}, &legs);
      CellBodyPoses from_proof(model, mode, legs);
      ASSERT_NE(from_proof.Body(0), nullptr);
      for (int b = 0; b < kNumBodies; ++b) {
        const Affine &x = poses.Body(b)->R[1][2], &y = from_proof.Body(b)->R[1][2];
        ASSERT_TRUE(x.c == y.c && x.a == y.a && x.b == y.b && x.h == y.h && x.err == y.err) << b;
      }
      for (const PlatformPose& pose : test::Samples(cell, &rng)) {
        SCOPED_TRACE(::testing::Message() << cc.kind << " cell t [" << cell.t.lo << ", " << cell.t.hi
                                          << "] w [" << cell.w.lo << ", " << cell.w.hi << "] z [" << cell.z.lo
                                          << ", " << cell.z.hi << "] scale " << cell.scale_per_m << ", pose "
                                          << pose.alpha_rad << ", " << pose.beta_rad << ", " << pose.z_m);
        const PoseSolution s = SolvePose(model, pose, mode);
        ASSERT_TRUE(s.reachable);
        ++counts->poses;
        const auto X = BodyPoses(model, s);
        // In an order that makes the passive bodies before the active ones on some legs.
        for (const int b : {6, 0, 7, 1, 5, 2, 3, 4}) {
          const AffinePose* form = poses.Body(b);
          ASSERT_NE(form, nullptr);
          for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j)
              ASSERT_TRUE(Encloses(form->R[i][j], X[b].linear()(i, j), "R", b, i, j));
            ASSERT_TRUE(Encloses(form->p[i], X[b].translation()[i], "p", b, i, -1));
          }
        }
      }
    }
  }
}

TEST(CellBodyPoses, ContainEveryBodyPoseAtSampledPosesOfRandomAndDegenerateCells) {
  Counts counts;
  CheckRobot(LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf")), 5, &counts);
  CheckRobot(test::IzmirInCode(0.3), 6, &counts);
  CheckRobot(TurnedJointFrames(), 7, &counts);
  EXPECT_GT(counts.with_poses, counts.cells / 10);
  EXPECT_LT(counts.with_poses, counts.cells);
  RecordProperty("poses", counts.poses);
}

/// Every body's forms over small cells of `model` are within ten times the cell's size.
void CheckTight(const RobotModel& model) {
  for (const double size : {1e-3, 1e-6}) {
    const double t = DegToRad(10), w = 0.7;
    CellBodyPoses poses(model, {Branch::kOut, Branch::kIn, Branch::kOut},
                        {Interval(t, t + size), Interval(w, w + size), Interval(0.9, 0.9 + size)});
    for (int b = 0; b < kNumBodies; ++b) {
      const AffinePose* X = poses.Body(b);
      ASSERT_NE(X, nullptr);
      // Points move at most a few m/rad: every entry is within ten times the cell's size.
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) EXPECT_LT(X->R[i][j].Radius(), 10 * size) << b;
        EXPECT_LT(X->p[i].Radius(), 10 * size) << b;
      }
    }
  }
}

TEST(CellBodyPoses, SmallCellsHaveTightPoses) {
  for (const RobotModel& model :
       {LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf")), TurnedJointFrames()}) {
    CheckTight(model);
  }
}

}  // namespace
}  // namespace swz::kinematics
