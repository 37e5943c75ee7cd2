// SPDX-License-Identifier: BSD-3-Clause
// Packing efficiency of collision meshes (Patel et al. 2017, Sec. 3.3.1): the volume of a link's mesh over
// the volume of its tight bounding cuboid or cylinder, both with an axis along the link axis. The paper
// finds 0.541 (cuboid) and 0.311 (cylinder) for the I-section passive link, and so chose cuboids.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "swz/robot_model.h"

namespace swz {

/// The tightest cuboid and cylinder around a point set whose axis is parallel to a given unit axis.
struct AxisBoundingVolumes {
  double length_m = 0;  ///< Extent of the points along the axis.
  double cuboid_width_m = 0,
         cuboid_depth_m = 0;     ///< Minimum-area rectangle of the projection (width >= depth).
  double cuboid_angle_rad = 0;   ///< Its width direction, about the axis, from the frame's first normal.
  double cylinder_radius_m = 0;  ///< Smallest circle holding the projection.
  Eigen::Vector2d cylinder_centre_m = Eigen::Vector2d::Zero();  ///< Its centre in that normal plane.
  double cuboid_volume_m3() const { return length_m * cuboid_width_m * cuboid_depth_m; }
  double cylinder_volume_m3() const;
};

/// Bounding volumes of `points` (any frame, m) with axis `axis` (same frame; normalised here).
/// Projection plane basis: any orthonormal pair normal to the axis (results do not depend on it).
/// Exact: the rectangle by rotating calipers over the 2-D convex hull, the circle by Welzl's algorithm.
/// Precondition: points not empty, axis non-zero.
AxisBoundingVolumes BoundingVolumesAlongAxis(const std::vector<Eigen::Vector3d>& points,
                                             const Eigen::Vector3d& axis);

/// One mesh collision element and its packing efficiencies.
struct MeshPacking {
  std::string link_name;
  int index_in_link = 0;
  std::string mesh_path;
  std::string axis_rule;                                 ///< How the axis was chosen (see MeshPackingOf).
  Eigen::Vector3d axis_Body = Eigen::Vector3d::UnitX();  ///< Unit axis in the body frame.
  double volume_m3 = 0;                                  ///< Enclosed by the (closed) mesh.
  AxisBoundingVolumes bounds;
  double cuboid_efficiency() const { return volume_m3 / bounds.cuboid_volume_m3(); }
  double cylinder_efficiency() const { return volume_m3 / bounds.cylinder_volume_m3(); }
};

/// Packing of every mesh collision element of the model, body by body. The link axis: for an active
/// link, from its joint to the knee (the passive joint); for a passive link, from the knee to the ball
/// centre; for the base and the platform, which have none, the one of the shape frame's three axes that
/// gives the smallest cylinder. @throws InputError naming the file when a mesh is not closed.
std::vector<MeshPacking> MeshPackingOf(const RobotModel& model);

}  // namespace swz
