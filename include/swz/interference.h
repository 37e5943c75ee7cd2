// SPDX-License-Identifier: BSD-3-Clause
// Link interference (Patel et al. 2017, Sec. 3.3) over the collision list, by FCL or by the paper's
// triangle test (Devillers & Guigue), or both as a cross-check. FCL stays out of this header.
//
// Contract: shapes are closed solids (a mesh must be closed and consistently oriented, see
// triangle_mesh.h; the checker refuses one that is not).
//
// Contact policy: a pair interferes when its solids share a point or are apart by at most
// kContactTolerance_m. Each backend's verdict is its intersection test (FCL's collide(), or the exact
// triangle test) OR "the proven separation bound is at most the tolerance" (ClearanceLowerBound <= 0),
// so that the two backends agree at contact (faces that touch by design, whatever the sign of a rounding
// error). A disagreement is then a test finding interference where the bound proves the pair apart by
// more than the tolerance; a test missing a real contact is overruled by the bound, not reported (the
// tests in tests/collision check each test on its own).
//
// Clearances: ClearanceLowerBound is a proven lower bound on the separation, less kContactTolerance_m;
// it never uses FCL's distance as a value, which is not a bound (FCL 0.7's libccd box-box distance is
// centimetres too large for aligned boxes, FCL issue #508). The bound is the largest of (see
// src/collision/convex_separation.h for the proof and its rounding allowance):
//  1. bounding spheres and capsules;
//  2. two boxes (the shapes themselves when boxes, else the boxes that hold them): the separation over
//     their 15 separating axes, and the support gap along the direction from the vertex nearest to the
//     other box; tight to rounding for two boxes, which end here;
//  3. every other pair: the support gap along the direction of the two solids' nearest points, found by
//     swz's own GJK on their support functions (src/collision/gjk_direction.h, warm-started from the
//     pair's last direction; FCL's distance is not used for it): a non-convex mesh counts here as the
//     hull of its vertices, which holds it; valid for any direction, tight for convex solids when GJK
//     converges, loose for a non-convex mesh where the other shape is near its hull but not near it (in
//     a notch or a channel);
//  4. for two triangulated shapes (a box or a mesh each) that stages 1-3 leave within the tolerance, so
//     to settle contact, and for a non-convex mesh when wanted_m is infinite (a report: swz pose): a
//     bound on the distance of the surfaces, triangle pair by triangle pair (one solid inside the
//     other ruled out by the containment test below). A search keeps stage 3's bound for a non-convex
//     mesh apart by more than the tolerance: stage 4 costs up to ~1 ms a pair there.
// docs/collision.md says which routine replaces FCL's answer for which pair of shapes, and why.
//
// Meshes: FCL (a BVH of OBBRSS) and the triangle test (the mesh's own triangles, after the bounding
// sphere and capsule pre-check) both see surfaces only. The blind spot, a solid wholly inside another,
// is closed the same way for both: when the surfaces do not meet, one point of each connected shell of
// one shape is tested inside the other (a box's corner; for a mesh its generalised winding number).
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "swz/collision_pairs.h"
#include "swz/robot_model.h"

namespace swz {

enum class CollisionBackend { kFcl, kTriangle, kBoth };
const char* CollisionBackendName(CollisionBackend backend);
/// "fcl", "triangle" or "both". @throws InputError naming `option`.
CollisionBackend ParseCollisionBackend(const std::string& text,
                                       const std::string& option = "collision method");

/// Checks that every collision shape is one the checker accepts (a mesh must be loaded and closed) and
/// that the pairs are within kMaxShapePairs, without building the collision model. @throws InputError
/// naming the mesh file and link, or giving the pair count.
void CheckCollisionGeometry(const RobotModel& model);

/// The contact policy's tolerance (m): apart by at most this counts as touching, and touching interferes.
/// Far above the bounds' rounding allowance (1e-12 m at metre scale), far below any clearance that matters.
inline constexpr double kContactTolerance_m = 1e-9;

/// FCL's view of one pair, for reports (none of these is a bound), and the exact depth of a box pair.
struct PairDistances {
  /// FCL's distance (fcl::distance, libccd GJK; for a non-convex mesh, between surfaces) when FCL finds
  /// the pair apart, else 0. Not a bound: too large by centimetres for aligned boxes (FCL #508).
  double fcl_distance_m = 0;
  /// When FCL finds contact: the largest depth of collide()'s contacts (box-box: boxBoxIntersect; other
  /// solids: libccd MPR), an estimate up to ~5x the penetration depth; for a pair with a non-convex mesh
  /// and one solid inside the other, the surfaces' distance. 0 otherwise.
  double fcl_contact_depth_m = 0;
  /// Box pairs only (NaN otherwise): the penetration depth, the smallest translation that separates the
  /// boxes (the smallest overlap over the 15 separating axes, exact but for rounding); 0 when apart.
  double penetration_depth_m = std::numeric_limits<double>::quiet_NaN();
};

/// The verdicts on one pair at one pose.
struct PairVerdict {
  bool interferes = false;  ///< The answer used: with kBoth, either method saying so.
  bool fcl_checked = false, fcl_interferes = false;
  bool triangle_checked = false, triangle_interferes = false;
  bool contained = false;  ///< Triangle test: one shape wholly inside the other.
  bool disagree() const { return fcl_checked && triangle_checked && fcl_interferes != triangle_interferes; }
};

/// Per-thread scratch: one FCL object per collision shape (copied from the model), placed by
/// SetBodyPoses. Not thread-safe; make one per thread.
class InterferenceChecker {
 public:
  InterferenceChecker(const RobotModel& model, CollisionBackend backend);
  ~InterferenceChecker();
  InterferenceChecker(const InterferenceChecker&) = delete;
  InterferenceChecker& operator=(const InterferenceChecker&) = delete;

  const std::vector<ShapePair>& pairs() const { return pairs_; }
  CollisionBackend backend() const { return backend_; }

  /// Places every shape: X_B_Body indexed by BodyId (see BodyPoses). Must precede the queries.
  void SetBodyPoses(const std::array<Eigen::Isometry3d, kNumBodies>& X_B_Body);

  /// Bounding spheres: the distance of their centres less their radii (m), exact but for rounding;
  /// <= 0 when they overlap. Cheap.
  double SphereClearance(int k) const;
  /// Bounding spheres and capsules (a box's capsule runs along its longest edge): the larger of the two
  /// bounds on pair k's separation (m), but for rounding (ClearanceLowerBound allows for it); may be
  /// negative. Cheap.
  double BoundingClearance(int k) const;
  /// A proven lower bound on pair k's separation (m) less kContactTolerance_m (the stages at the top of
  /// this file, the first that exceeds `wanted_m` ending the search; a rounding allowance of 1e-12 of the
  /// pair's scale subtracted). > 0: the pair is apart by more than the tolerance, and Check finds it
  /// free. <= 0: Check finds it interfering (the contact policy). The pose verdict turns it into a safe
  /// step. Precondition: SetBodyPoses.
  /// A pair that reaches the support-gap stage first tries the direction that stage found for it at an
  /// earlier pose (a warm start: neighbouring poses have nearly the same one) and ends there when that
  /// already proves more than `wanted_m`; otherwise it asks GJK as if there were no warm start.
  /// @param k the pair's index in the checker's pair list.
  /// @param wanted_m the clearance (m) that is enough for the caller; HUGE_VAL for the tightest bound.
  double ClearanceLowerBound(int k, double wanted_m);
  /// Points in body `body`'s frame (m) whose convex hull holds its shape `shape` (BodyModel::shapes'
  /// order): a mesh's hull vertices, else the corners of the box that holds the shape. For bounds over a
  /// cell of poses (src/collision/cell_separation.h).
  const std::vector<Eigen::Vector3d>& HullPoints_Body(int body, int shape) const;
  /// The direction of pair k's nearest points at the current poses (unit, in B, from shape a towards b),
  /// by GJK on the shapes' support functions (a mesh as its hull), warm-started as ClearanceLowerBound;
  /// zero when the solids meet or as good as. Not a bound: a support gap along any direction is one.
  /// Precondition: SetBodyPoses.
  Eigen::Vector3d NearestDirection_B(int k);
  /// Drops the warm-start directions: the answers from here on depend only on the poses queried after
  /// this call (e.g. one slice's search, whichever thread computed the slices before).
  void ForgetWarmStarts();
  /// FCL's signed value of pair k (m), for the cross-check's records: fcl::distance when FCL finds the
  /// pair apart, else minus PairDistances::fcl_contact_depth_m. Not a bound (FCL #508), not a penetration
  /// depth (see PairDistances).
  double FclSignedDistance(int k);
  /// FCL's distance and contact depth of pair k, and the exact depth of a box pair (see PairDistances).
  PairDistances Distances(int k);
  /// Does pair k interfere, by the chosen backend(s)? Each backend's verdict is its intersection test or
  /// ClearanceLowerBound(k, 0) <= 0 (the contact policy at the top of this file).
  PairVerdict Check(int k) { return Check(k, backend_); }
  /// As above by `backend` (kBoth: both tests, whatever the checker's backend).
  PairVerdict Check(int k, CollisionBackend backend);
  /// The cross-check of pair k: Check(k, kBoth), and, when the two disagree, FCL's signed value in
  /// `*fcl_signed_distance_m` (FclSignedDistance). It leaves the pair's warm start and cached bounds as
  /// they were, so that a search beside it answers as without it (CollisionBackend::kBoth: the verdicts
  /// are FCL's, the triangle test re-checks them).
  PairVerdict CrossCheck(int k, double* fcl_signed_distance_m);

  /// Largest distance (m) of a point of body b's shapes from the body frame origin.
  double BodyReach(int body) const { return body_reach_m_[body]; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  CollisionBackend backend_;
  std::vector<ShapePair> pairs_;
  std::array<double, kNumBodies> body_reach_m_{};
};

}  // namespace swz
