// SPDX-License-Identifier: BSD-3-Clause
// Design variation: a new RobotModel from a base model (loaded from URDF + SRDF) and new values of its
// design parameters, consistent in kinematics and collision geometry, for design sweeps (docs/sweeps.md).
//
// How each parameter changes the model (lengths in m, angles in rad; u_i the leg's outward radial unit
// vector, psi_i its azimuth; "leg i's shapes" of a body are those whose centre is off the central axis
// (more than 1 mm) and within 60 deg of psi_i in azimuth):
//  - b (base radius): each active joint moves radially, p_BoBi_B and the active joint's origin by
//    (b' - b) u_i (height kept). Leg i's base shapes move with it by (b' - b) u_i, except a shape that
//    reaches the central axis (its extent along u_i starts within 1 mm of the axis, e.g. a base plate):
//    a box or cylinder with an edge/axis along u_i, or a mesh, is stretched along u_i instead, its inner
//    end kept and its outer end moved by b' - b (a mesh's vertices scale along u_i about the inner end).
//    Shapes on the central axis stay.
//  - a (platform radius): the same rule on the platform body, with a' - a: the sockets (and the ball
//    circle) move radially, the shapes fixed to a socket move with it, an arm that reaches from the
//    central axis is stretched to the new socket radius, a central hub stays.
//  - l (active length): the knee (the passive joint's origin in the active link) moves along the active
//    link's axis (active joint centre to knee) to distance l'. The active body's shapes are mapped by
//    the linear map M = k x x^T + s (I - x x^T) about the active joint centre, x the axis, k = l'/l,
//    s the link section scale: shape origins move by M; each shape is replaced by the shape of the same
//    type that encloses M's image, which is M's image exactly when the shape is aligned with the axis
//    (box edges and cylinder axes parallel or perpendicular to x): box half-extents
//    h'_j = sum_i |A_ji| h_i, A = R^T M R in the shape frame; cylinder half-length |A_zz| h + rho |A_z,xy|
//    and radius ||A_xy,xy|| rho + h |A_xy,z|; sphere radius max(k, s) rho; a mesh's vertices map by A
//    (exact; mesh_scale keeps the URDF's value). A mesh shape without loaded triangles is refused.
//  - r (passive length): the ball centre (X_PassiveBall) moves along the passive link's axis (knee to
//    ball) to distance r', and the passive body's shapes (including those on the ball link) are mapped
//    by the same rule with k = r'/r, about the knee.
//  - link section scale s: the factor s across the axis in both links' maps above (1: unchanged).
//  - ball_max_tilt: every ball joint's cone half-angle (in (0, pi]).
//  - joint limits: the active / passive revolute joints' lower and upper limits (URDF joint values) of
//    all three legs.
//  - cone axis: when a, b, l or r changes, the socket frames are re-aimed (ConeAxis::kReaimAtHome) so the
//    ball tilt at the design's home pose is what it was at the base's home: the home pose is
//    alpha = beta = 0 at the height that lies at the same fraction of the assembly interval (the heights
//    z >= 0 at which alpha = beta = 0 can be assembled) as the base's home, the height of least ball tilt
//    of the base at alpha = beta = 0 on the given working mode. Each socket frame turns by the rotation
//    that takes its leg's ball-frame +Z at the base's home to the one at the design's home (in P), and
//    the shapes fixed to the socket turn with it about the ball centre. kFixed keeps the orientations.
// Parameters left unset keep the base's value; a design equal to the base gives the base model exactly.
#pragma once

#include <optional>
#include <string>

#include "swz/kinematics.h"
#include "swz/robot_model.h"

namespace swz {

enum class ConeAxis { kReaimAtHome, kFixed };

/// New values of the design parameters; unset ones keep the base's.
struct DesignParameters {
  std::optional<double> platform_radius_m;                     ///< a
  std::optional<double> base_radius_m;                         ///< b
  std::optional<double> active_length_m;                       ///< l
  std::optional<double> passive_length_m;                      ///< r
  std::optional<double> ball_max_tilt_rad;                     ///< All three cones, in (0, pi].
  std::optional<double> link_section_scale;                    ///< > 0; 1 keeps the sections.
  std::optional<double> active_lower_rad, active_upper_rad;    ///< All three active joints.
  std::optional<double> passive_lower_rad, passive_upper_rad;  ///< All three passive joints.
  ConeAxis cone_axis = ConeAxis::kReaimAtHome;
};

/// Why a design cannot be built: a one-line reason naming the parameter or shape.
struct DesignError {
  std::string reason;
};

/// The outcome of VaryDesign: a model, or the reason there is none.
struct VariedDesign {
  std::optional<RobotModel> model;
  DesignError error;  ///< Set when !model.
};

/// Builds the varied model. Never throws for a bad design (non-positive or non-finite values, a shape
/// stretched to a non-positive size, a mesh that cannot be stretched, lower limit above upper, a design
/// that cannot be assembled at alpha = beta = 0 at any height when re-aiming, dimensions above
/// kMaxDimensionRatio, robot_model.h): those give a reason.
/// `mode`: the working mode whose home pose re-aims the cones. Precondition: `base` is a valid model
/// (as the loader returns).
VariedDesign VaryDesign(const RobotModel& base, const DesignParameters& params,
                        const WorkingMode& mode = WorkingMode{Branch::kOut, Branch::kOut, Branch::kOut});

/// The height (m) of least ball tilt (the largest over the legs) at alpha = beta = 0 on `mode`, searched
/// over the assembly interval; the model's home. Empty when alpha = beta = 0 cannot be assembled.
std::optional<double> HomeHeight(const RobotModel& model, const WorkingMode& mode);

/// The heights z >= 0 (m) at which alpha = beta = 0 can be assembled: [lower, upper]; empty when none.
std::optional<std::pair<double, double>> AssemblyInterval(const RobotModel& model);

}  // namespace swz
