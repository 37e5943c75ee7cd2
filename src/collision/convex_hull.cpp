#include "collision/convex_hull.h"
#include "collision/position_hash.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <unordered_map>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

namespace swz::collision {

ConvexHull3 ComputeConvexHull3(const std::vector<Eigen::Vector3d>& points) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = Kernel::Point_3;
  ConvexHull3 hull;
  if (points.size() < 4) return hull;
  std::vector<Point> input;
  input.reserve(points.size());
  // The hull's vertices are input points, bit for bit; hashed on the bits (meshes of a million points).
  std::unordered_map<std::array<double, 3>, int, PositionBitsHash> index_of;
  index_of.reserve(2 * points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    input.emplace_back(points[i].x(), points[i].y(), points[i].z());
    index_of.emplace(std::array<double, 3>{points[i].x(), points[i].y(), points[i].z()}, static_cast<int>(i));
  }
  CGAL::Surface_mesh<Point> surface;
  CGAL::convex_hull_3(input.begin(), input.end(), surface);
  // Points on a plane give a triangulated polygon (not closed), on a line or in a point nothing.
  if (surface.number_of_faces() < 4 || !CGAL::is_closed(surface)) return {};
  std::vector<int> hull_index(surface.number_of_vertices(), -1);
  for (const auto v : surface.vertices()) {
    const Point& p = surface.point(v);
    const auto found = index_of.find({p.x(), p.y(), p.z()});
    if (found == index_of.end()) return {};  // cannot happen: convex_hull_3 copies its input points
    hull_index[v.idx()] = static_cast<int>(hull.vertices.size());
    hull.vertices.push_back(points[found->second]);
    hull.input_indices.push_back(found->second);
  }
  for (const auto f : surface.faces()) {
    std::array<int, 3> t{};
    int c = 0;
    for (const auto v : CGAL::vertices_around_face(surface.halfedge(f), surface)) {
      if (c < 3) t[c] = hull_index[v.idx()];
      ++c;
    }
    if (c != 3) return {};  // convex_hull_3 gives triangles
    hull.triangles.push_back(t);
  }
  return hull;
}

}  // namespace swz::collision
