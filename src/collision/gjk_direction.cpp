// SPDX-License-Identifier: BSD-3-Clause
#include "collision/gjk_direction.h"

#include <array>
#include <cmath>
#include <initializer_list>

namespace swz::collision {

Eigen::Vector3d SupportPoint(const SupportShape& shape, const Eigen::Vector3d& n_W) {
  switch (shape.kind) {
    case SupportShape::Kind::kBox: {
      const Eigen::Vector3d n_box = shape.box.axes_W.transpose() * n_W;
      Eigen::Vector3d corner = shape.box.half_m;
      for (int i = 0; i < 3; ++i) {
        if (n_box[i] < 0) corner[i] = -corner[i];
      }
      return shape.box.centre_W + shape.box.axes_W * corner;
    }
    case SupportShape::Kind::kPoints: {
      const Eigen::Vector3d n_S = shape.X_WS.linear().transpose() * n_W;
      const std::vector<Eigen::Vector3d>& points = *shape.points_S;
      size_t best = 0;
      double most = -HUGE_VAL;
      for (size_t i = 0; i < points.size(); ++i) {
        const double value = n_S.dot(points[i]);
        if (value > most) {
          most = value;
          best = i;
        }
      }
      return shape.X_WS * points[best];
    }
    case SupportShape::Kind::kCylinder: {
      const Eigen::Vector3d n_S = shape.X_WS.linear().transpose() * n_W;
      const double radial = std::hypot(n_S.x(), n_S.y());
      Eigen::Vector3d p_S(0, 0, n_S.z() < 0 ? -shape.half_length_m : shape.half_length_m);
      if (radial > 0) p_S.head<2>() = shape.radius_m / radial * n_S.head<2>();
      return shape.X_WS * p_S;
    }
    case SupportShape::Kind::kSphere: {
      const double length = n_W.norm();
      const Eigen::Vector3d centre_W = shape.X_WS.translation();
      return length > 0 ? Eigen::Vector3d(centre_W + shape.radius_m / length * n_W) : centre_W;
    }
  }
  return Eigen::Vector3d::Zero();
}

namespace {

Eigen::Vector3d Centre(const SupportShape& shape) {
  return shape.kind == SupportShape::Kind::kBox ? shape.box.centre_W
                                                : Eigen::Vector3d(shape.X_WS.translation());
}

/// Points of the difference body b - a; `size` of them in use.
struct Simplex {
  std::array<Eigen::Vector3d, 4> w{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                   Eigen::Vector3d::Zero()};
  int size = 0;
  /// Keeps the points at the given indices (increasing), in that order.
  void Keep(std::initializer_list<int> which) {
    int n = 0;
    for (const int i : which) w[n++] = w[i];  // i >= n: nothing is overwritten before it is read
    size = n;
  }
};

/// The point of segment w0 w1 nearest the origin; the simplex reduced to the points that span it.
Eigen::Vector3d ClosestOnSegment(Simplex* s) {
  const Eigen::Vector3d a = s->w[0], ab = s->w[1] - s->w[0];
  const double t = -a.dot(ab), length_sq = ab.squaredNorm();
  if (t <= 0) {
    s->Keep({0});
    return s->w[0];
  }
  if (t >= length_sq) {
    s->Keep({1});
    return s->w[0];
  }
  return a + (t / length_sq) * ab;
}

/// The point of triangle w0 w1 w2 nearest the origin (Ericson, Real-Time Collision Detection, 5.1.5,
/// by Voronoi regions); the simplex reduced as above.
Eigen::Vector3d ClosestOnTriangle(Simplex* s) {
  const Eigen::Vector3d a = s->w[0], b = s->w[1], c = s->w[2];
  const Eigen::Vector3d ab = b - a, ac = c - a;
  const double d1 = -ab.dot(a), d2 = -ac.dot(a);
  if (d1 <= 0 && d2 <= 0) {
    s->Keep({0});
    return s->w[0];
  }
  const double d3 = -ab.dot(b), d4 = -ac.dot(b);
  if (d3 >= 0 && d4 <= d3) {
    s->Keep({1});
    return s->w[0];  // b
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    s->Keep({0, 1});
    return a + d1 / (d1 - d3) * ab;
  }
  const double d5 = -ab.dot(c), d6 = -ac.dot(c);
  if (d6 >= 0 && d5 <= d6) {
    s->Keep({2});
    return s->w[0];  // c
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    s->Keep({0, 2});
    return a + d2 / (d2 - d6) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    s->Keep({1, 2});
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) {  // a degenerate triangle: its edges decide
    Simplex edge = *s;
    edge.Keep({0, 1});
    Eigen::Vector3d best = ClosestOnSegment(&edge);
    Simplex best_simplex = edge;
    for (const auto& pair : {std::array<int, 2>{0, 2}, std::array<int, 2>{1, 2}}) {
      Simplex other = *s;
      other.Keep({pair[0], pair[1]});
      const Eigen::Vector3d p = ClosestOnSegment(&other);
      if (p.squaredNorm() < best.squaredNorm()) {
        best = p;
        best_simplex = other;
      }
    }
    *s = best_simplex;
    return best;
  }
  return a + (vb / sum) * ab + (vc / sum) * ac;
}

/// The point of tetrahedron w0..w3 nearest the origin: zero when it holds the origin; else the nearest
/// over the faces that the origin lies beyond.
Eigen::Vector3d ClosestOnTetrahedron(Simplex* s) {
  static constexpr std::array<std::array<int, 4>, 4> kFaces = {
      {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}}};  // three corners and the opposite one
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double best_sq = HUGE_VAL;
  Simplex best_simplex;
  for (const auto& f : kFaces) {
    const Eigen::Vector3d &a = s->w[f[0]], &b = s->w[f[1]], &c = s->w[f[2]], &d = s->w[f[3]];
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    const double origin_side = -normal.dot(a), other_side = normal.dot(d - a);
    // The origin beyond this face (or a flat tetrahedron: every face counts).
    if (origin_side * other_side < 0 || other_side == 0) {
      Simplex face = *s;
      face.Keep({f[0], f[1], f[2]});
      const Eigen::Vector3d p = ClosestOnTriangle(&face);
      if (p.squaredNorm() < best_sq) {
        best_sq = p.squaredNorm();
        best = p;
        best_simplex = face;
      }
    }
  }
  if (best_sq == HUGE_VAL) return Eigen::Vector3d::Zero();  // inside: the solids meet
  *s = best_simplex;
  return best;
}

}  // namespace

GjkDirection NearestDirection(const SupportShape& a, const SupportShape& b, const Eigen::Vector3d& start_W,
                              double enough_m, double tolerance_m) {
  GjkDirection out;
  // The point of b - a where dir . x is least: b's support against dir less a's along it.
  auto lowest = [&](const Eigen::Vector3d& dir) {
    ++out.iterations;
    return Eigen::Vector3d(SupportPoint(b, -dir) - SupportPoint(a, dir));
  };
  auto consider = [&](const Eigen::Vector3d& n, const Eigen::Vector3d& w) {
    const double gap = n.dot(w);
    if (gap > out.gap_m) {
      out.gap_m = gap;
      out.n_W = n;
    }
  };
  Eigen::Vector3d d = start_W;
  if (!d.allFinite() || !(d.squaredNorm() > 0)) d = Centre(b) - Centre(a);
  if (!(d.squaredNorm() > 0)) d = Eigen::Vector3d::UnitX();
  d.normalize();
  Simplex simplex;
  simplex.w[0] = lowest(d);
  simplex.size = 1;
  consider(d, simplex.w[0]);
  Eigen::Vector3d v = simplex.w[0];
  double last_sq = HUGE_VAL;
  while (out.iterations < 64 && out.gap_m <= enough_m) {
    const double v_sq = v.squaredNorm();
    if (!(v_sq > 1e-300) || !(v_sq < last_sq)) break;  // the solids meet, or no more progress
    last_sq = v_sq;
    out.upper_m = std::sqrt(v_sq);
    const Eigen::Vector3d n = v / out.upper_m;
    const Eigen::Vector3d w = lowest(n);
    consider(n, w);
    if (out.upper_m - out.gap_m <= tolerance_m) break;
    simplex.w[simplex.size++] = w;
    switch (simplex.size) {
      case 2: v = ClosestOnSegment(&simplex); break;
      case 3: v = ClosestOnTriangle(&simplex); break;
      default: v = ClosestOnTetrahedron(&simplex); break;
    }
  }
  // Near contact |v| is a small difference of large coordinates, and so is its direction: at a gap of
  // 1e-12 m between faces 0.3 m wide it is off by ~1e-5 rad, the gap along it by microns. When the last
  // simplex is a triangle (the nearest feature of b - a is a face: parallel faces, the aligned case),
  // its normal, from differences of points far apart, is the face's normal to rounding: try it too.
  if (simplex.size == 3 && out.gap_m <= enough_m) {
    Eigen::Vector3d normal = (simplex.w[1] - simplex.w[0]).cross(simplex.w[2] - simplex.w[0]);
    const double length = normal.norm();
    if (length > 0 && std::isfinite(length)) {
      normal /= length;
      if (normal.dot(simplex.w[0]) < 0) normal = -normal;  // towards b: the origin's side is behind it
      consider(normal, lowest(normal));
    }
  }
  if (!(out.gap_m > 0)) out.n_W = Eigen::Vector3d::Zero();
  return out;
}

}  // namespace swz::collision
