// SPDX-License-Identifier: BSD-3-Clause
// The safe working zone as a closed triangle mesh, for any 3-D viewer: each slice's S3 region (a star
// polygon about alpha = beta = 0, slice_boundary.h) joined to the next slice's by quads split in two,
// closed by a fan at the lowest and the highest slice. Coordinates are Y-up like the scenes
// (scene_export.h): the frame (alpha, beta, z) -> (x, y, z) = (alpha, z, -beta), alpha and beta in rad,
// z in m, so volumes are in rad^2 m. Triangles turn counter-clockwise seen from outside.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "swz/slice_search.h"
#include "swz/triangle_mesh.h"

namespace swz {

struct RegionMesh {
  std::vector<Eigen::Vector3d> vertices;  ///< Y-up, as above.
  std::vector<std::array<int, 3>> triangles;
  /// Per vertex, what limits S3 there (its direction's limit on its slice; the caps' centres kNone), and the
  /// element (pair or joint) when a joint limit or interference.
  std::vector<LimitKind> vertex_limit;
  std::vector<std::string> vertex_element;
  int first_slice = 0, last_slice = -1;  ///< The slices it spans (empty when last_slice < first_slice).
};

/// The mesh over the longest run of consecutive slices (at least two) whose polygons have every vertex
/// above 0; empty when there is none. Precondition: regions[i] belongs to z_m[i], all with the same
/// number of directions (at least 3), z_m increasing.
RegionMesh BuildRegionMesh(const std::vector<double>& z_m,
                           const std::vector<std::vector<SliceRadius>>& regions);

/// The mesh as the project's TriangleMesh (triangle_mesh.h), for its checks: closed() and orientation
/// (+1: outward), and MeshVolume_m3 (here in rad^2 m). Precondition: the mesh is not empty.
std::shared_ptr<const TriangleMesh> RegionTriangleMesh(const RegionMesh& mesh);

/// The volume the mesh encloses (rad^2 m; MeshVolume_m3 of RegionTriangleMesh), 0 for an empty mesh.
double RegionMeshVolumeRad2M(const RegionMesh& mesh);

/// The RGB colour (0..1) of a limiting cause, as tools/plot_boundary.py draws it: ball cone red, revolute
/// joint limit purple, interference dark grey, S2 orange, S1 blue, anything else grey.
Eigen::Vector3f LimitColour(LimitKind limit, const std::string& element);

/// Writes the mesh as .glb, .gltf or .ply (by extension; PLY and glTF with vertex colours by limiting cause)
/// through assimp, atomically. @throws InputError for another extension, an empty mesh or a write error.
void WriteRegionMesh(const RegionMesh& mesh, const std::string& path);

}  // namespace swz
