// SPDX-License-Identifier: BSD-3-Clause
#include "collision/convex_separation.h"

#include <algorithm>
#include <cmath>

namespace swz::collision {

BoxSeparation BoxSatSeparation(const OrientedBox& a, const OrientedBox& b) {
  const Eigen::Vector3d d_W = b.centre_W - a.centre_W;
  BoxSeparation best;
  best.gap_m = -HUGE_VAL;
  // gap(n) for a unit n, whichever of +-n points from a to b.
  auto try_axis = [&](const Eigen::Vector3d& n_W) {
    const double along_m = n_W.dot(d_W);
    const double gap_m = std::abs(along_m) - a.half_m.dot((a.axes_W.transpose() * n_W).cwiseAbs()) -
                         b.half_m.dot((b.axes_W.transpose() * n_W).cwiseAbs());
    if (gap_m > best.gap_m) {
      best.gap_m = gap_m;
      best.axis_W = along_m >= 0 ? n_W : Eigen::Vector3d(-n_W);
    }
  };
  for (int i = 0; i < 3; ++i) {
    try_axis(a.axes_W.col(i));
    try_axis(b.axes_W.col(i));
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d c_W = a.axes_W.col(i).cross(b.axes_W.col(j));
      const double norm_sq = c_W.squaredNorm();
      if (norm_sq < 1e-30) continue;  // parallel edges (to rounding): no axis of their own
      try_axis(c_W / std::sqrt(norm_sq));
    }
  }
  return best;
}

namespace {

/// The point of `box` nearest to p_W (clamped in the box's frame: exact for orthonormal axes, rounding
/// aside; only the direction towards it is used).
Eigen::Vector3d NearestBoxPoint(const OrientedBox& box, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_box = box.axes_W.transpose() * (p_W - box.centre_W);
  return box.centre_W + box.axes_W * p_box.cwiseMax(-box.half_m).cwiseMin(box.half_m);
}

}  // namespace

double BoxDistanceLowerBound(const OrientedBox& a, const OrientedBox& b, double enough_m) {
  const double sat_m = BoxSatSeparation(a, b).gap_m;
  if (!(sat_m > 0) || sat_m > enough_m) return sat_m;
  // The vertex of either box nearest to the other, and its nearest point there: from_W on a's side.
  Eigen::Vector3d from_W = a.centre_W, to_W = b.centre_W;
  double best_sq = HUGE_VAL;
  auto consider = [&](const OrientedBox& box, const OrientedBox& other, bool box_is_a) {
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d s(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1);
      const Eigen::Vector3d vertex_W = box.centre_W + box.axes_W * box.half_m.cwiseProduct(s);
      const Eigen::Vector3d nearest_W = NearestBoxPoint(other, vertex_W);
      const double d_sq = (nearest_W - vertex_W).squaredNorm();
      if (d_sq < best_sq) {
        best_sq = d_sq;
        from_W = box_is_a ? vertex_W : nearest_W;
        to_W = box_is_a ? nearest_W : vertex_W;
      }
    }
  };
  consider(a, b, true);
  consider(b, a, false);
  const Eigen::Vector3d between_W = to_W - from_W;
  const double length_m = between_W.norm();
  if (!(length_m > 0)) return sat_m;
  const Eigen::Vector3d n_W = between_W / length_m;
  return std::max(sat_m, -BoxSupport(b, -n_W) - BoxSupport(a, n_W));
}

double Support(const SupportShape& shape, const Eigen::Vector3d& n_W) {
  switch (shape.kind) {
    case SupportShape::Kind::kBox: return BoxSupport(shape.box, n_W);
    case SupportShape::Kind::kPoints: {
      const Eigen::Vector3d n_S = shape.X_WS.linear().transpose() * n_W;
      double most = -HUGE_VAL;
      for (const Eigen::Vector3d& p_S : *shape.points_S) most = std::max(most, n_S.dot(p_S));
      return n_W.dot(shape.X_WS.translation()) + most;
    }
    case SupportShape::Kind::kCylinder: {
      const Eigen::Vector3d n_S = shape.X_WS.linear().transpose() * n_W;
      return n_W.dot(shape.X_WS.translation()) + shape.radius_m * std::hypot(n_S.x(), n_S.y()) +
             shape.half_length_m * std::abs(n_S.z());
    }
    case SupportShape::Kind::kSphere: return n_W.dot(shape.X_WS.translation()) + shape.radius_m * n_W.norm();
  }
  return HUGE_VAL;
}

void ClosestSegmentPoints(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
                          const Eigen::Vector3d& q2, Eigen::Vector3d* c1, Eigen::Vector3d* c2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kTiny = 1e-300;
  double s = 0, t = 0;
  if (a <= kTiny && e <= kTiny) {
    // two points
  } else if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denominator = a * e - b * b;
      // Near parallel (the denominator below 1e-12 of its scale, where it is rounding): s = 0, Ericson's
      // choice for parallel segments; t follows from it.
      s = denominator > 1e-12 * a * e ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  *c1 = p1 + s * d1;
  *c2 = p2 + t * d2;
}

namespace {

/// Closest point of triangle (a, b, c) to p (Ericson 5.1.5, by Voronoi regions).
Eigen::Vector3d ClosestTrianglePoint(const Eigen::Vector3d& p, const Triangle& tri) {
  const Eigen::Vector3d &a = tri[0], &b = tri[1], &c = tri[2];
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double sum = va + vb + vc;
  if (!(sum > 0)) return a;  // a degenerate triangle: its vertex and edge cases above cover it
  return a + ab * (vb / sum) + ac * (vc / sum);
}

/// A lower bound on dist(s, t): gap(n) of the two triangles along the direction of their (approximate)
/// closest points; 0 when those points coincide (dist >= 0).
double TrianglePairLowerBound(const Triangle& s, const Triangle& t) {
  Eigen::Vector3d best_s = s[0], best_t = t[0];
  double best_sq = HUGE_VAL;
  auto consider = [&](const Eigen::Vector3d& on_s, const Eigen::Vector3d& on_t) {
    const double d_sq = (on_t - on_s).squaredNorm();
    if (d_sq < best_sq) {
      best_sq = d_sq;
      best_s = on_s;
      best_t = on_t;
    }
  };
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d c1, c2;
      ClosestSegmentPoints(s[i], s[(i + 1) % 3], t[j], t[(j + 1) % 3], &c1, &c2);
      consider(c1, c2);
    }
  }
  for (int i = 0; i < 3; ++i) {
    consider(s[i], ClosestTrianglePoint(s[i], t));
    consider(ClosestTrianglePoint(t[i], s), t[i]);
  }
  if (!(best_sq > 0)) return 0;
  const Eigen::Vector3d n = (best_t - best_s) / std::sqrt(best_sq);
  const double max_s = std::max({n.dot(s[0]), n.dot(s[1]), n.dot(s[2])});
  const double min_t = std::min({n.dot(t[0]), n.dot(t[1]), n.dot(t[2])});
  return min_t - max_s;
}

struct Ball {
  Eigen::Vector3d centre;
  double radius = 0;
};

/// A ball holding the triangle: about its vertices' mean.
Ball TriangleBall(const Triangle& t) {
  Ball b;
  b.centre = (t[0] + t[1] + t[2]) / 3;
  b.radius = std::max({(t[0] - b.centre).norm(), (t[1] - b.centre).norm(), (t[2] - b.centre).norm()});
  return b;
}

double BallGap(const Ball& x, const Ball& y) {
  return (x.centre - y.centre).norm() - x.radius - y.radius;
}

/// A ball holding all the balls (about the centre of their centres' box).
Ball HoldingBall(const std::vector<Ball>& balls) {
  Eigen::Vector3d lo = balls.front().centre, hi = lo;
  for (const Ball& ball : balls) {
    lo = lo.cwiseMin(ball.centre);
    hi = hi.cwiseMax(ball.centre);
  }
  Ball all;
  all.centre = 0.5 * (lo + hi);
  for (const Ball& ball : balls)
    all.radius = std::max(all.radius, (ball.centre - all.centre).norm() + ball.radius);
  return all;
}

/// The indices of `balls` apart from `other` by less than `below_m`, nearest first, and their gaps.
std::vector<std::pair<double, size_t>> NearBalls(const std::vector<Ball>& balls, const Ball& other,
                                                 double below_m) {
  std::vector<std::pair<double, size_t>> near;
  for (size_t i = 0; i < balls.size(); ++i) {
    const double gap_m = BallGap(balls[i], other);
    if (gap_m < below_m) near.emplace_back(gap_m, i);
  }
  std::sort(near.begin(), near.end());
  return near;
}

}  // namespace

double TriangleSetsSeparationLowerBound(const std::vector<Triangle>& a_W, const std::vector<Triangle>& b_W,
                                        double enough_m) {
  if (a_W.empty() || b_W.empty()) return enough_m;
  std::vector<Ball> balls_a(a_W.size()), balls_b(b_W.size());
  std::transform(a_W.begin(), a_W.end(), balls_a.begin(), TriangleBall);
  std::transform(b_W.begin(), b_W.end(), balls_b.begin(), TriangleBall);
  // Only triangles whose balls come within the cap of the other set's ball can bring the answer below
  // it; rows nearest first, so that the running minimum drops early and prunes the rest.
  const auto rows = NearBalls(balls_a, HoldingBall(balls_b), enough_m);
  if (rows.empty()) return enough_m;
  const auto columns = NearBalls(balls_b, HoldingBall(balls_a), enough_m);
  double lowest = enough_m;
  for (const auto& [row_gap_m, i] : rows) {
    if (row_gap_m >= lowest) break;  // sorted: no later row can lower it either
    for (const auto& [column_gap_m, j] : columns) {
      if (column_gap_m >= lowest) break;
      const double ball_gap_m = BallGap(balls_a[i], balls_b[j]);
      if (ball_gap_m >= lowest) continue;
      lowest = std::min(lowest, std::max(ball_gap_m, TrianglePairLowerBound(a_W[i], b_W[j])));
      if (lowest <= 0) return lowest;  // some pair may touch; any value <= 0 bounds a distance
    }
  }
  return lowest;
}

}  // namespace swz::collision
