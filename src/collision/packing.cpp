// SPDX-License-Identifier: BSD-3-Clause
#include "swz/packing.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "swz/angles.h"
#include "swz/triangle_mesh.h"

namespace swz {
namespace {

using Point = Eigen::Vector2d;

double Cross(const Point& o, const Point& a, const Point& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Convex hull, counter-clockwise, collinear points dropped (Andrew's monotone chain).
std::vector<Point> ConvexHull(std::vector<Point> p) {
  std::sort(p.begin(), p.end(), [](const Point& a, const Point& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Point> hull(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, lower = k + 1; i > 0; --i) {
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

struct Circle {
  Point centre = Point::Zero();
  double radius = -1;
  bool Holds(const Point& q, double slack) const { return (q - centre).norm() <= radius + slack; }
};

Circle Through(const Point& a, const Point& b) {
  return {0.5 * (a + b), 0.5 * (a - b).norm()};
}

Circle Through(const Point& a, const Point& b, const Point& c) {
  const Point ab = b - a, ac = c - a;
  const double d = 2 * (ab.x() * ac.y() - ab.y() * ac.x());
  if (std::abs(d) < 1e-300) {  // collinear: the circle on the farthest pair
    Circle best = Through(a, b);
    for (const Circle& other : {Through(a, c), Through(b, c)}) {
      if (other.radius > best.radius) best = other;
    }
    return best;
  }
  const Point centre = a + Point(ac.y() * ab.squaredNorm() - ab.y() * ac.squaredNorm(),
                                 ab.x() * ac.squaredNorm() - ac.x() * ab.squaredNorm()) /
                               d;
  return {centre, (centre - a).norm()};
}

/// Smallest enclosing circle (Welzl's algorithm, iterative, over a fixed shuffle).
Circle SmallestCircle(std::vector<Point> p, double slack) {
  std::shuffle(p.begin(), p.end(), std::mt19937(12345));
  Circle c{p.front(), 0};
  for (size_t i = 1; i < p.size(); ++i) {
    if (c.Holds(p[i], slack)) continue;
    c = {p[i], 0};
    for (size_t j = 0; j < i; ++j) {
      if (c.Holds(p[j], slack)) continue;
      c = Through(p[i], p[j]);
      for (size_t k = 0; k < j; ++k) {
        if (!c.Holds(p[k], slack)) c = Through(p[i], p[j], p[k]);
      }
    }
  }
  return c;
}

}  // namespace

double AxisBoundingVolumes::cylinder_volume_m3() const {
  return kPi * cylinder_radius_m * cylinder_radius_m * length_m;
}

AxisBoundingVolumes BoundingVolumesAlongAxis(const std::vector<Eigen::Vector3d>& points,
                                             const Eigen::Vector3d& axis) {
  const Eigen::Vector3d w = axis.normalized();
  const Eigen::Vector3d u = w.unitOrthogonal(), v = w.cross(u);
  AxisBoundingVolumes out;
  std::vector<Point> projected;
  projected.reserve(points.size());
  double lo = HUGE_VAL, hi = -HUGE_VAL, scale = 0;
  for (const Eigen::Vector3d& p : points) {
    lo = std::min(lo, p.dot(w));
    hi = std::max(hi, p.dot(w));
    projected.emplace_back(p.dot(u), p.dot(v));
    scale = std::max(scale, p.norm());
  }
  out.length_m = hi - lo;
  const std::vector<Point> hull = ConvexHull(projected);
  // The minimum-area rectangle has a side along a hull edge (Freeman & Shapira 1975).
  double best_area = HUGE_VAL;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Point edge = hull[(i + 1) % hull.size()] - hull[i];
    if (edge.norm() == 0) continue;
    const Point e = edge.normalized(), n(-e.y(), e.x());
    double e_lo = HUGE_VAL, e_hi = -HUGE_VAL, n_lo = HUGE_VAL, n_hi = -HUGE_VAL;
    for (const Point& q : hull) {
      e_lo = std::min(e_lo, q.dot(e));
      e_hi = std::max(e_hi, q.dot(e));
      n_lo = std::min(n_lo, q.dot(n));
      n_hi = std::max(n_hi, q.dot(n));
    }
    const double area = (e_hi - e_lo) * (n_hi - n_lo);
    if (area < best_area) {
      best_area = area;
      out.cuboid_width_m = std::max(e_hi - e_lo, n_hi - n_lo);
      out.cuboid_depth_m = std::min(e_hi - e_lo, n_hi - n_lo);
      out.cuboid_angle_rad = e_hi - e_lo >= n_hi - n_lo ? std::atan2(e.y(), e.x()) : std::atan2(n.y(), n.x());
    }
  }
  const Circle circle = SmallestCircle(hull.empty() ? projected : hull, 1e-12 * std::max(scale, 1.0));
  out.cylinder_radius_m = circle.radius;
  out.cylinder_centre_m = circle.centre;
  return out;
}

std::vector<MeshPacking> MeshPackingOf(const RobotModel& model) {
  std::vector<MeshPacking> out;
  for (int b = 0; b < kNumBodies; ++b) {
    for (const CollisionShape& shape : model.bodies[b].shapes) {
      if (shape.type != CollisionShape::Type::kMesh || !shape.mesh) continue;
      MeshPacking p;
      p.link_name = shape.link_name;
      p.index_in_link = shape.index_in_link;
      p.mesh_path = shape.mesh_path;
      p.volume_m3 = MeshVolume_m3(*shape.mesh);  // throws, naming the file, when not closed
      std::vector<Eigen::Vector3d> points_Body;
      for (const Eigen::Vector3d& v : shape.mesh->vertices_S) points_Body.push_back(shape.X_BodyShape * v);
      std::vector<std::pair<std::string, Eigen::Vector3d>> candidates;
      if (b >= static_cast<int>(BodyId::kActive1) && b <= static_cast<int>(BodyId::kActive3)) {
        candidates = {{"joint to knee", model.legs[b - 1].passive.X_ParentJoint.translation()}};
      } else if (b >= static_cast<int>(BodyId::kPassive1) && b <= static_cast<int>(BodyId::kPassive3)) {
        candidates = {{"knee to ball", model.legs[b - 4].X_PassiveBall.translation()}};
      } else {
        for (int k = 0; k < 3; ++k) {
          candidates.push_back(
              {std::string("shape ") + "xyz"[k] + " (smallest cylinder)", shape.X_BodyShape.linear().col(k)});
        }
      }
      bool first = true;
      for (const auto& [rule, axis] : candidates) {
        const AxisBoundingVolumes bounds = BoundingVolumesAlongAxis(points_Body, axis);
        if (first || bounds.cylinder_volume_m3() < p.bounds.cylinder_volume_m3()) {
          p.bounds = bounds;
          p.axis_rule = rule;
          p.axis_Body = axis.normalized();
          first = false;
        }
      }
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace swz
