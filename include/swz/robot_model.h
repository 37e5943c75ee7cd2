// SPDX-License-Identifier: BSD-3-Clause
// The immutable model of a 3-RRS parallel manipulator: dimensions, leg layout, joint conventions and
// collision geometry. Built once (from URDF, see urdf_loader.h, or from dimensions, see robot_builder.h)
// and never changed during a run; per-pose scratch data lives in kinematics.h.
//
// Frames: B is the base link frame (Z up, the manipulator's central axis is the Z axis through Bo).
// P is the platform link frame. Leg i lies in the vertical half-plane of azimuth psi_i.
// Notation follows Patel et al. (2017), Sec. 2.1: b, a, l, r; theta (active), phi (passive).
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "swz/triangle_mesh.h"

namespace swz {

/// The most collision elements a robot may have (all links together): 1000 (the shipped robots have 32).
/// Refused by the URDF loader, before any mesh is read.
inline constexpr int kMaxCollisionShapes = 1000;

/// One collision element, posed in the frame of the body it is attached to.
struct CollisionShape {
  enum class Type { kBox, kCylinder, kSphere, kMesh };
  Type type = Type::kBox;
  std::string link_name;  ///< URDF link that declared it (may be fixed to the body).
  int index_in_link = 0;  ///< Position among that link's `<collision>` elements.
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();  ///< Full edge lengths (kBox), m.
  double radius_m = 0;                                   ///< kCylinder, kSphere, m.
  double length_m = 0;                                   ///< kCylinder (along its local Z), m.
  std::string mesh_uri;   ///< kMesh: the filename as the URDF gives it (package://, file://, a path).
  std::string mesh_path;  ///< kMesh: resolved absolute path.
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();  ///< kMesh: URDF scale (already in `mesh`).
  /// kMesh: the triangles in the shape frame, m (scaled), read once by the loader and shared.
  std::shared_ptr<const TriangleMesh> mesh;
  Eigen::Isometry3d X_BodyShape = Eigen::Isometry3d::Identity();  ///< Shape frame in body frame.
};

/// The eight rigid bodies of a 3-RRS. Links joined by fixed joints are folded into one body.
enum class BodyId : int {
  kBase = 0,
  kActive1 = 1,
  kActive2 = 2,
  kActive3 = 3,
  kPassive1 = 4,
  kPassive2 = 5,
  kPassive3 = 6,
  kPlatform = 7,
};
inline constexpr int kNumBodies = 8;
inline BodyId ActiveBody(int leg) {
  return static_cast<BodyId>(1 + leg);
}
inline BodyId PassiveBody(int leg) {
  return static_cast<BodyId>(4 + leg);
}

struct BodyModel {
  std::string name;                     ///< The URDF link that defines the body frame.
  std::vector<std::string> link_names;  ///< That link and every link fixed to it.
  std::vector<CollisionShape> shapes;   ///< Every `<collision>` of those links, in the body frame.
  std::vector<CollisionShape> visuals;  ///< Every `<visual>` of those links (for pictures; never checked).
};

/// A revolute joint as written in URDF.
struct RevoluteJointModel {
  std::string name;
  Eigen::Isometry3d X_ParentJoint = Eigen::Isometry3d::Identity();  ///< `<origin>`, in the parent link frame.
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();  ///< Unit axis, in the joint (= child) frame.
  bool has_limits = false;                            ///< false for URDF "continuous".
  double lower_rad = 0, upper_rad = 0;
  /// `<limit velocity>` (rad/s; 0 when the URDF gives none or 0): what `swz plan`'s trajectories keep to.
  double velocity_rad_s = 0;
};

/// One RRS leg. Maps the paper's planar angles to URDF joint values:
///   theta = theta_at_zero_rad + theta_sign * q_active,
///   phi - theta = phi_rel_at_zero_rad + phi_rel_sign * q_passive,
/// theta and phi measured in the leg plane from the outward radial direction towards +Z (eqs. 1, 2).
struct LegModel {
  /// Sets psi_i and the leg plane's unit vectors u_i, n_i.
  void SetAzimuth(double azimuth_rad);
  /// psi_i, in [0, 2 pi) when loaded from URDF: direction of u_i from B's +X, about +Z.
  double azimuth_rad() const { return azimuth_rad_; }
  Eigen::Vector3d p_BoBi_B = Eigen::Vector3d::Zero();  ///< Active joint centre b_i, m.
  RevoluteJointModel active, passive;
  Eigen::Isometry3d X_PassiveBall = Eigen::Isometry3d::Identity();     ///< Ball centre frame in passive body.
  Eigen::Isometry3d X_PlatformSocket = Eigen::Isometry3d::Identity();  ///< Socket frame in platform body.
  std::string ball_link, socket_link;  ///< URDF links naming the two ends of the loop closure.
  double theta_at_zero_rad = 0, theta_sign = 1;
  double phi_rel_at_zero_rad = 0, phi_rel_sign = 1;
  /// Largest tilt of the ball joint: the angle between the ball frame's +Z (fixed in the passive body,
  /// X_PassiveBall) and the socket frame's +Z (fixed in the platform, X_PlatformSocket). From the SRDF
  /// (see srdf_loader.h); +infinity when not stated.
  double ball_max_tilt_rad = HUGE_VAL;

  /// u_i, the leg plane's outward radial unit vector, in B.
  const Eigen::Vector3d& radial_B() const { return radial_B_; }
  /// n_i = e_z x u_i, the leg plane's normal (parallel to both revolute axes), in B.
  const Eigen::Vector3d& normal_B() const { return normal_B_; }

 private:
  double azimuth_rad_ = 0;
  Eigen::Vector3d radial_B_ = Eigen::Vector3d::UnitX();
  Eigen::Vector3d normal_B_ = Eigen::Vector3d::UnitY();
};

/// A pair of URDF links excluded from interference checks (SRDF `<disable_collisions>`).
struct DisabledCollision {
  std::string link1, link2;
  std::string reason;  ///< SRDF reason, e.g. "Adjacent".
};

/// The robot as the loader derives it from the URDF and SRDF: its dimensions (a, b, l, r), legs and bodies
/// in the base frame B (metres, radians), its collision list and cones. Immutable during a run; the
/// per-evaluation scratch lives elsewhere (the pose prover, src/margins/pose_evaluator.h).
struct RobotModel {
  std::string name;                   ///< `<robot name=...>`.
  std::string source_path;            ///< URDF it was read from; empty when built in code.
  double base_radius_m = 0;           ///< b: circumradius of the active joint centres.
  double platform_radius_m = 0;       ///< a: circumradius of the ball centres in P.
  double active_length_m = 0;         ///< l.
  double passive_length_m = 0;        ///< r.
  double base_joint_height_m = 0;     ///< Z of the active joint centres in B (paper: 0).
  double platform_ball_height_m = 0;  ///< Z of the ball centres in P (paper: 0).
  std::array<LegModel, 3> legs;
  std::array<BodyModel, kNumBodies> bodies;
  std::string platform_joint;  ///< The URDF floating joint that frees the platform.
  /// Its `<origin>`: where URDF consumers (KDL, Pinocchio, urdf-loader) put the platform frame P at a
  /// floating joint value q as X_B_P = X_B_PlatformJointOrigin * X(q). swz ignores it (the pose solves P).
  Eigen::Isometry3d X_B_PlatformJointOrigin = Eigen::Isometry3d::Identity();
  std::string srdf_path;  ///< SRDF applied (collision list, ball cones); empty when none.
  /// The applied SRDF's `<robot name=...>`; a name other than `name` may mean the SRDF of another robot
  /// (SrdfNameMismatch, robot_loader.h).
  std::string srdf_robot_name;
  std::vector<DisabledCollision> disabled_collisions;

  const BodyModel& body(BodyId id) const { return bodies[static_cast<int>(id)]; }
  /// The body a URDF link belongs to, or -1 when the link is unknown.
  int BodyOfLink(const std::string& link_name) const;
};

/// One representation of the leg geometry (issue 31). The point kinematics (SolvePose) and the cell
/// enclosures use the stored a, b, l, r and heights with each leg's azimuth, normal and socket; the joint
/// chain (BodyPoses, LegBallPose, JointLimitStates) uses each leg's transforms. Both describe one robot
/// when every leg is the symmetric robot's: azimuths psi_0 + k 120 deg (psi_0 = leg 0's), p_BoBi_B =
/// the active joint origin = b u_i + base_joint_height_m e_z, the knee at l and the ball at r from the
/// previous joint in the leg plane at zero, the socket at a u_i + platform_ball_height_m e_z in P.

/// Rewrites every leg onto that symmetric robot, from its stored averages (the URDF loader, which has
/// checked that the legs agree within 1e-6 m and rad): each leg turned about Z onto the 120-deg pattern
/// of leg 0, its active joint moved to b u_i + h e_z, the knee and ball moved into the leg plane at l
/// and r (direction kept), the socket moved to a u_i + h_p e_z, both revolute axes snapped to +-n_i.
/// A quantity within `keep_within` (m or rad) of its symmetric value is kept as written, bit for bit.
/// Refreshes each leg's azimuth (SetAzimuth); the angle conventions (theta_at_zero_rad, ...) are the
/// caller's to derive from the result.
void CanonicaliseLegs(RobotModel* model, double keep_within);

/// How far (relative to the robot's size l + r + a + b, and in rad) the legs may be from the symmetric
/// robot of the stored averages for LegGeometryMismatch: rounding, far below the loader's 1e-6.
inline constexpr double kLegGeometryTolRel = 1e-12;

/// Empty when the legs describe the symmetric robot of the stored averages (above) within
/// kLegGeometryTolRel; else a sentence naming the first leg and quantity that does not. Cheap (a few
/// dozen operations a leg): the provers check it when a model enters them (DemandOneLegGeometry).
std::string LegGeometryMismatch(const RobotModel& model);

/// The largest dimension ratio (a + b + |base_joint_height_m| + |platform_ball_height_m|) / (l + r) of a
/// robot swz accepts (issue 31). SolvePose's leg distance d = |p_i - b_i| is computed from terms of the
/// size of a, b, the heights and the heave, so its rounding grows with them while the margins judge it
/// at the scale l + r: to first order (glibc's sin, cos within 1 ulp, tilts within +-90 deg)
///   |d - d_exact| <= eps (c_a (a + |h_p|) + c_b b + c_z (|z| + |h_b|) + c_d d),  eps = DBL_EPSILON,
/// c_a from the rotated socket offset (the rotation's and the parasitic translation's roundings), c_b
/// and c_z from u . p_i - b and p_i.z - h_b, c_d from the sqrt. The worst alignment of every rounding
/// gives c_a ~ 200, c_b, c_z, c_d ~ 2; 1.2 million random leg distances against long double (20 robots
/// x 20,000 poses, each term in turn up to 100 (l + r)) show at most c_a = 4.4, c_b = 1, c_z = 0.4. A pose
/// the margins judge has d <= l + r (+ rounding), so |z| <= |h_b| + |h_p| + a + (l + r); at a ratio Q the
/// error is then below eps (42 Q + 4) (l + r) with c_a = 40 (the measured 4.4 with a ninefold margin), c_b =
/// c_z = c_d = 2: below 1e-13 (l + r) at Q = 10 (random poses, numerics_test.cpp: below 1e-14 (l + r) there,
/// 9e-13 at Q = 1000): the rounding each number of a proof is granted (proof_arithmetic.h: kProofAllowanceRel
/// = 1e-12 is tenfold over it), and even the worst alignment (c_a = 200: 4.5e-13 (l + r)) stays inside what
/// the margins give away. Beyond 10 the loader (InputError), the provers (DemandOneLegGeometry) and design
/// studies refuse the robot.
inline constexpr double kMaxDimensionRatio = 10;

/// (a + b + |base_joint_height_m| + |platform_ball_height_m|) / (l + r) of the stored dimensions; NaN or
/// infinite when l + r is not positive or a dimension is not finite.
double DimensionRatio(const RobotModel& model);

/// Empty when DimensionRatio(model) <= kMaxDimensionRatio; else a sentence (without the file) saying so,
/// naming a, b, the heights and l + r.
std::string DimensionRatioExcess(const RobotModel& model);

/// Throws LogicError naming the mismatch when LegGeometryMismatch or DimensionRatioExcess is not empty:
/// a model built or edited in code whose stored a, b, l, r, heights and per-leg transforms describe
/// different robots, which the point checks and the cell enclosures would bound differently, or whose
/// dimensions SolvePose cannot round within the proof's allowance. `who` names the caller.
void DemandOneLegGeometry(const RobotModel& model, const char* who);

}  // namespace swz
