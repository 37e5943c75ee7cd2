// SPDX-License-Identifier: BSD-3-Clause
// TriangleMesh's geometry: closedness, shells, orientation, hull, convexity, volume and containment
// (swz/triangle_mesh.h). Reading files is io/mesh_reader.cpp.
#include "swz/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <utility>

#include "geometry/convex_hull.h"
#include "swz/angles.h"
#include "swz/error.h"

namespace swz {
namespace {

/// Why the surface is not a closed, consistently oriented 2-manifold ("" when it is), and its
/// orientation (+1 outward, -1 inward) when it is.
std::string ClosedDefect(const TriangleMesh& mesh) {
  // Each directed edge must appear exactly once and its reverse exactly once. The directed edges as
  // sorted 64-bit keys (from << 32 | to): lexicographic order, as a map of pairs would visit them, at a
  // fraction of the memory and time (meshes of millions of triangles).
  std::vector<std::uint64_t> keys;
  keys.reserve(3 * mesh.triangles.size());
  const auto key = [](int from, int to) {
    return static_cast<std::uint64_t>(from) << 32 | static_cast<std::uint32_t>(to);
  };
  for (const auto& f : mesh.triangles) {
    for (int k = 0; k < 3; ++k) keys.push_back(key(f[k], f[(k + 1) % 3]));
  }
  std::sort(keys.begin(), keys.end());
  const auto count_of = [&keys](std::uint64_t k) {
    const auto range = std::equal_range(keys.begin(), keys.end(), k);
    return static_cast<int>(range.second - range.first);
  };
  for (size_t i = 0; i < keys.size();) {
    size_t j = i;
    while (j < keys.size() && keys[j] == keys[i]) ++j;
    const std::pair<int, int> edge{static_cast<int>(keys[i] >> 32), static_cast<int>(keys[i] & 0xffffffffu)};
    const int count = static_cast<int>(j - i);
    i = j;
    const int reverse_count = count_of(key(edge.second, edge.first));
    if (count != 1 || reverse_count != 1) {
      const int users = count + reverse_count;
      if (users != 2) {
        return "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " is used by " +
               std::to_string(users) + " triangle" + (users == 1 ? "" : "s");
      }
      return "triangles are not consistently oriented at edge " + std::to_string(edge.first) + "-" +
             std::to_string(edge.second);
    }
  }
  return "";
}

/// One vertex per connected component of the triangles (union-find over shared vertices).
std::vector<int> ShellSeeds(const TriangleMesh& mesh) {
  std::vector<int> parent(mesh.vertices_S.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::vector<char> used(mesh.vertices_S.size(), 0);
  for (const auto& f : mesh.triangles) {
    for (int k = 0; k < 3; ++k) used[f[k]] = 1;
    parent[find(f[1])] = find(f[0]);
    parent[find(f[2])] = find(f[0]);
  }
  std::vector<int> seeds;
  for (int v = 0; v < static_cast<int>(parent.size()); ++v) {
    if (used[v] && find(v) == v) seeds.push_back(v);
  }
  return seeds;
}

/// Six times the signed volume (divergence theorem over the triangles, as oriented).
double SignedVolumeTimesSix(const TriangleMesh& mesh) {
  double six_v = 0;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const auto c = mesh.Corners(t);
    six_v += c[0].dot(c[1].cross(c[2]));
  }
  return six_v;
}

/// The hull vertices adjacent to each hull vertex (from the hull's triangles).
std::vector<std::vector<int>> HullNeighbours(const TriangleMesh& mesh) {
  std::vector<std::vector<int>> neighbours(mesh.hull_vertices_S.size());
  for (const auto& t : mesh.hull_triangles) {
    for (int k = 0; k < 3; ++k) neighbours[t[k]].push_back(t[(k + 1) % 3]);
  }
  return neighbours;
}

/// The hull vertex farthest along `u`, by hill climbing over the hull's edges from `start`: a linear
/// function on a convex polytope's vertex graph has no local maximum that is not global.
int HullSupport(const TriangleMesh& mesh, const std::vector<std::vector<int>>& neighbours,
                const Eigen::Vector3d& u, int start) {
  int best = start;
  double best_value = u.dot(mesh.hull_vertices_S[best]);
  for (bool moved = true; moved;) {
    moved = false;
    for (const int v : neighbours[best]) {
      const double value = u.dot(mesh.hull_vertices_S[v]);
      if (value > best_value) {
        best = v;
        best_value = value;
        moved = true;
      }
    }
  }
  return best;
}

/// Precondition: closed with orientation set, hull computed.
bool IsConvex(const TriangleMesh& mesh) {
  if (mesh.hull_vertices_S.empty()) return false;
  const std::vector<std::vector<int>> neighbours = HullNeighbours(mesh);
  int support = 0;  // warm start: neighbouring triangles have nearby normals
  Eigen::Vector3d lo = mesh.vertices_S.front(), hi = lo;
  for (const Eigen::Vector3d& v : mesh.vertices_S) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  // 1e-6 of the size: STL stores single precision (a float32 round-off is 6e-8 of a coordinate), so a
  // curved convex part exported from CAD is not convex to 1e-9. Taking a mesh within it as its hull is
  // conservative: the hull holds the mesh and lies at most this far outside it.
  const double tolerance = 1e-6 * (hi - lo).norm();
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const auto c = mesh.Corners(t);
    const Eigen::Vector3d normal = mesh.orientation * (c[1] - c[0]).cross(c[2] - c[0]);
    const double length = normal.norm();
    if (!(length > 0)) continue;  // a sliver: its neighbours decide
    const Eigen::Vector3d unit = normal / length;
    // The farthest point beyond the plane is a vertex of the hull, found by hill climbing (about
    // O(triangles), not O(triangles x hull vertices)).
    support = HullSupport(mesh, neighbours, unit, support);
    if (unit.dot(mesh.hull_vertices_S[support] - c[0]) > tolerance) return false;
  }
  return true;
}

}  // namespace

std::shared_ptr<const TriangleMesh> MakeTriangleMesh(std::vector<Eigen::Vector3d> vertices_S,
                                                     std::vector<std::array<int, 3>> triangles,
                                                     const std::string& source_name) {
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source_path = source_name;
  for (const Eigen::Vector3d& v : vertices_S) {
    if (!v.allFinite()) throw InputError(source_name + ": mesh has a non-finite vertex");
  }
  const int n = static_cast<int>(vertices_S.size());
  for (const auto& f : triangles) {
    for (int i : f) {
      if (i < 0 || i >= n)
        throw InputError(source_name + ": mesh triangle index " + std::to_string(i) + " out of range");
    }
  }
  if (triangles.empty()) throw InputError(source_name + ": mesh has no triangles");
  mesh->vertices_S = std::move(vertices_S);
  mesh->triangles = std::move(triangles);
  mesh->closed_defect = ClosedDefect(*mesh);
  mesh->shell_seed_vertices = ShellSeeds(*mesh);
  if (mesh->closed()) {
    const double six_v = SignedVolumeTimesSix(*mesh);
    if (!(std::abs(six_v) > 0)) {
      mesh->closed_defect = "the surface encloses no volume";
    } else {
      mesh->orientation = six_v > 0 ? 1 : -1;
      geometry::ConvexHull3 hull = geometry::ComputeConvexHull3(mesh->vertices_S);
      mesh->hull_vertices_S = std::move(hull.vertices);
      mesh->hull_triangles = std::move(hull.triangles);
      mesh->convex = IsConvex(*mesh);
    }
  }
  return mesh;
}

double MeshVolume_m3(const TriangleMesh& mesh) {
  if (!mesh.closed()) {
    throw InputError(mesh.source_path + ": mesh is not closed (" + mesh.closed_defect +
                     "); a volume needs a closed mesh");
  }
  return std::abs(SignedVolumeTimesSix(mesh)) / 6;
}

double WindingNumber(const TriangleMesh& mesh, const Eigen::Vector3d& p_S) {
  // Solid angle of triangle (a, b, c) seen from the origin: 2 atan2(a.(b x c),
  // |a||b||c| + (a.b)|c| + (b.c)|a| + (c.a)|b|)  (van Oosterom & Strackee 1983).
  double total = 0;
  for (const auto& f : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices_S[f[0]] - p_S, b = mesh.vertices_S[f[1]] - p_S,
                          c = mesh.vertices_S[f[2]] - p_S;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2 * std::atan2(numerator, denominator);
  }
  const double sign = mesh.orientation < 0 ? -1.0 : 1.0;
  return sign * total / (4 * kPi);
}

}  // namespace swz
