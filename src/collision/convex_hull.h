// Convex hulls of point sets in 3-D (private header of the swz library). CGAL's convex_hull_3 with exact
// predicates: the hull's combinatorics never depend on rounding; its vertices are input points, unchanged.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace swz::collision {

/// The convex hull of a point set: its vertices (a subset of the input, the same doubles) and its
/// triangles, indices into `vertices`, counter-clockwise seen from outside.
struct ConvexHull3 {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<int> input_indices;  ///< input_indices[i]: the input index of vertices[i].
  std::vector<std::array<int, 3>> triangles;
};

/// The hull of `points`; empty (no vertices) when they span less than three dimensions (all on a plane).
ConvexHull3 ComputeConvexHull3(const std::vector<Eigen::Vector3d>& points);

}  // namespace swz::collision
