// SPDX-License-Identifier: BSD-3-Clause
// Triangle meshes for collision geometry: the closed-solid check, the hull, enclosed volume and point
// containment. A mesh is read once (swz/mesh_reader.h), when the URDF is loaded, and then shared
// read-only by every checker (see CollisionShape::mesh).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace swz {

/// An indexed triangle mesh in its shape frame S, in metres (the URDF's `scale` already applied).
struct TriangleMesh {
  std::string source_path;                    ///< File it was read from (for messages).
  std::vector<Eigen::Vector3d> vertices_S;    ///< Positions in S, m; identical positions merged.
  std::vector<std::array<int, 3>> triangles;  ///< Indices into vertices_S.
  /// Empty when the mesh is a closed, consistently oriented 2-manifold surface (every edge is used by
  /// exactly two triangles, once in each direction); otherwise why not, e.g. "edge 3-7 is used by 1
  /// triangle". Only closed meshes bound a solid: volume, containment and interference need one.
  std::string closed_defect;
  /// One vertex index per connected component (shell) of the surface.
  std::vector<int> shell_seed_vertices;
  /// +1 when closed and the triangles face outwards (counter-clockwise seen from outside), -1 when they
  /// all face inwards (the solid is still well defined), 0 when not closed.
  int orientation = 0;
  /// Closed and convex: no vertex lies outside any triangle's plane by more than 1e-6 of the mesh's
  /// size (the bounding box's diagonal; STL's single precision makes curved CAD parts convex only to
  /// about 1e-7). Convex meshes are solids to GJK as their hull, which holds the mesh (conservative),
  /// so FCL takes them as fcl::Convex (fast, exact distance to the hull).
  bool convex = false;
  /// The convex hull of the vertices (closed meshes; empty otherwise): its vertices, a subset of
  /// vertices_S, and its triangles (indices into hull_vertices_S, counter-clockwise seen from outside).
  /// Supports and GJK use these: the same support as all vertices, from fewer points.
  std::vector<Eigen::Vector3d> hull_vertices_S;
  std::vector<std::array<int, 3>> hull_triangles;

  bool closed() const { return closed_defect.empty(); }
  /// Triangle t's three vertices, in S.
  std::array<Eigen::Vector3d, 3> Corners(int t) const {
    const auto& f = triangles[t];
    return {vertices_S[f[0]], vertices_S[f[1]], vertices_S[f[2]]};
  }
};

/// Builds a mesh from vertices and triangles (computes closed_defect, shells, orientation).
/// @throws InputError naming `source_name` on an index out of range or a non-finite vertex.
std::shared_ptr<const TriangleMesh> MakeTriangleMesh(std::vector<Eigen::Vector3d> vertices_S,
                                                     std::vector<std::array<int, 3>> triangles,
                                                     const std::string& source_name);

/// Volume enclosed by a closed mesh (m^3, positive whatever the orientation), by the divergence theorem.
/// @throws InputError "PATH: mesh is not closed (...)" when it is not closed.
double MeshVolume_m3(const TriangleMesh& mesh);

/// Generalised winding number of the closed surface about point p_S (in S): about +-1 inside, about 0
/// outside (the sum of the triangles' signed solid angles over 4 pi, van Oosterom & Strackee), with the
/// mesh's orientation divided out, so inside is ~ +1 either way. Ill-conditioned only within rounding
/// of the surface. Precondition: mesh.closed().
double WindingNumber(const TriangleMesh& mesh, const Eigen::Vector3d& p_S);

/// Is p_S inside the solid bounded by the closed mesh (winding number above 1/2)? Points on the surface
/// may go either way: callers that need "touching counts" test the surfaces as well.
inline bool MeshContainsPoint(const TriangleMesh& mesh, const Eigen::Vector3d& p_S) {
  return WindingNumber(mesh, p_S) > 0.5;
}

}  // namespace swz
