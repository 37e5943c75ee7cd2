// Link interference (Patel et al. 2017, Sec. 3.3) over the collision list, by FCL or by the paper's
// triangle test (Devillers & Guigue), or both as a cross-check. FCL stays out of this header.
//
// Contract: shapes are closed solids (a mesh must be closed and consistently oriented, see
// triangle_mesh.h; the checker refuses one that is not); two shapes that touch (distance 0) interfere.
// A pair's clearance is the FCL distance (libccd GJK for primitives, accurate to ~1e-9 m for boxes;
// triangle distances for meshes) minus kClearanceSlack_m, so it is a lower bound. When the pair
// interferes the signed value is minus the penetration depth (EPA) for primitives; for a pair with a
// mesh it is 0 when the surfaces meet and minus the surfaces' distance when one solid is wholly inside
// the other.
//
// Meshes: FCL (a BVH of OBBRSS) and the triangle test (the mesh's own triangles, after the bounding
// sphere and capsule pre-check) both see surfaces only. The blind spot, a solid wholly inside another,
// is closed the same way for both: when the surfaces do not meet, one point of each connected shell of
// one shape is tested inside the other (a box's corner; for a mesh its generalised winding number).
#pragma once

#include <array>
#include <memory>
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

/// Checks that every collision shape is one the checker accepts (a mesh must be loaded and closed),
/// without building the collision model. @throws InputError naming the mesh file and link.
void CheckCollisionGeometry(const RobotModel& model);

inline constexpr double kClearanceSlack_m = 1e-7;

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

  /// A cheap lower bound on pair k's clearance (m) from bounding spheres; may be negative.
  double SphereClearance(int k) const;
  /// A cheap lower bound on pair k's clearance (m): the larger of the bounding spheres' and the bounding
  /// capsules' (a box's capsule runs along its longest edge); may be negative.
  double BoundingClearance(int k) const;
  /// Lower bound on pair k's clearance (m): BoundingClearance when it is at least `wanted_m`,
  /// otherwise the FCL distance minus kClearanceSlack_m (<= 0 when the pair may touch).
  double ClearanceLowerBound(int k, double wanted_m);
  /// Signed FCL distance of pair k (m): separation, or minus the penetration depth.
  double SignedDistance(int k);
  /// Does pair k interfere, by the chosen backend(s)?
  PairVerdict Check(int k);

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
