// SPDX-License-Identifier: BSD-3-Clause
// Convex hulls of point sets in 3-D (private header of the swz library). Our own incremental hull
// (conflict lists, each face's farthest point next, as in quickhull) in which every decision is the sign
// of an exact orient3d (exact_predicates.h): the hull's combinatorics never depend on rounding, its
// vertices are input points, unchanged, and exactly the extreme ones. CGAL's convex_hull_3 (GPL-3.0+) is
// its test oracle only (tests/collision/convex_hull_test.cpp, docs/licences.md).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace swz::geometry {

/// The convex hull of a point set: its vertices (a subset of the input, the same doubles) and its
/// triangles, indices into `vertices`, counter-clockwise seen from outside.
struct ConvexHull3 {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<int> input_indices;  ///< input_indices[i]: the input index of vertices[i].
  std::vector<std::array<int, 3>> triangles;
};

/// The hull of `points` (finite coordinates; std::invalid_argument otherwise); empty (no vertices) when
/// they span less than three dimensions (all on a plane).
///
/// The vertices are exactly the extreme points of the input (no point on a face or an edge of the hull,
/// no duplicate), in increasing input index; of equal input points, the first. Every input point lies
/// inside or on the plane of every triangle (exact orient3d <= 0), the triangles close the surface (each
/// edge in two triangles, in opposite directions), and coplanar extreme points are triangulated in some
/// order (the triangles, not the vertices, may differ from another hull program's).
/// About n log n on random, spherical and cylindrical inputs (200k points: 0.02-1 s, docs/benchmarks.md).
ConvexHull3 ComputeConvexHull3(const std::vector<Eigen::Vector3d>& points);

}  // namespace swz::geometry
