// SPDX-License-Identifier: BSD-3-Clause
// Convex shapes fitted inside a slice's star polygon (region_shapes.h).
#include "swz/region_shapes.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "common/proof_arithmetic.h"
#include "swz/angles.h"

namespace swz {
namespace {

constexpr double kRelativeMargin = 1e-12;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// The unit direction w_k = 2 pi k / n of a star polygon's vertex k.
Eigen::Vector2d Direction(int k, int n) {
  const double w = 2 * kPi * k / n;
  return {std::cos(w), std::sin(w)};
}

double SegmentDistance(const Eigen::Vector2d& c, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length_sq = ab.squaredNorm();
  const double t = length_sq > 0 ? std::clamp((c - a).dot(ab) / length_sq, 0.0, 1.0) : 0.0;
  return (a + t * ab - c).norm();
}

/// The polygon's vertices as points, and per sector its chord's outward normal and distance.
struct Polygon {
  std::vector<Eigen::Vector2d> u, p;  // unit directions, vertices
  std::vector<Eigen::Vector2d> normal;
  std::vector<double> distance;
  explicit Polygon(const std::vector<SliceRadius>& vertices) {
    const int n = static_cast<int>(vertices.size());
    for (int k = 0; k < n; ++k) {
      u.push_back(Direction(k, n));
      p.push_back(vertices[k].radius_rad * u.back());
    }
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d edge = p[(k + 1) % n] - p[k];
      Eigen::Vector2d out(edge.y(), -edge.x());  // the right of the edge: away from the centre (CCW)
      const double length = out.norm();
      out = length > 0 ? Eigen::Vector2d(out / length) : Eigen::Vector2d(u[k]);
      normal.push_back(out);
      distance.push_back(out.dot(p[k]));
    }
  }
  int size() const { return static_cast<int>(u.size()); }
  /// Whether direction x lies in sector k (between u_k and u_{k+1}, sectors under pi wide).
  bool InSector(int k, const Eigen::Vector2d& x) const {
    return Cross(u[k], x) >= 0 && Cross(x, u[(k + 1) % size()]) >= 0;
  }
};

/// The ellipse M v, |v| <= 1, with M = R(angle) diag(a, b).
Eigen::Matrix2d EllipseMatrix(double a, double b, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix2d m;
  m << c * a, -s * b, s * a, c * b;
  return m;
}

/// The largest scale s of the shape M1 (ellipse M1 v, |v| <= 1) such that s M1's ellipse lies in the
/// polygon: per sector, its radius on the sector's two rays at most the vertices', and its tangent
/// point with the chord's direction, when that point lies in the sector, at most the chord's distance.
double LargestScale(const Polygon& poly, const Eigen::Matrix2d& m1) {
  const Eigen::Matrix2d inverse = m1.inverse();
  double scale = HUGE_VAL;
  const int n = poly.size();
  for (int k = 0; k < n; ++k) {
    scale = std::min(scale, poly.p[k].norm() * (inverse * poly.u[k]).norm());
    const Eigen::Vector2d mt_n = m1.transpose() * poly.normal[k];
    const Eigen::Vector2d tangent = m1 * mt_n;  // the support point's direction
    if (poly.InSector(k, tangent)) scale = std::min(scale, std::max(0.0, poly.distance[k]) / mt_n.norm());
  }
  return scale;
}

/// Maximises f over (x, y) from `start` by a pattern search: 8 directions, the step halved when none
/// improves, down to `floor`. `clamp` keeps a trial point in the domain.
void PatternSearch(const std::function<double(double, double)>& f, const std::array<double, 2>& step0,
                   double floor, const std::function<void(double*, double*)>& clamp, double* x, double* y,
                   double* best) {
  std::array<double, 2> step = step0;
  const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (std::max(step[0], step[1]) > floor) {
    bool moved = false;
    for (int d = 0; d < 8; ++d) {
      double tx = *x + dx[d] * step[0], ty = *y + dy[d] * step[1];
      clamp(&tx, &ty);
      const double v = f(tx, ty);
      if (v > *best) {
        *best = v;
        *x = tx;
        *y = ty;
        moved = true;
      }
    }
    if (!moved) step = {0.5 * step[0], 0.5 * step[1]};
  }
}

}  // namespace

double StarPolygonAreaRad2(const std::vector<SliceRadius>& vertices) {
  const int n = static_cast<int>(vertices.size());
  if (n < 3) return 0;
  double sum = 0;
  for (int k = 0; k < n; ++k) sum += vertices[k].radius_rad * vertices[(k + 1) % n].radius_rad;
  return 0.5 * std::sin(2 * kPi / n) * sum;
}

double StarPolygonInradiusRad(const std::vector<SliceRadius>& vertices) {
  if (vertices.size() < 3) return 0;
  const Polygon poly(vertices);
  double inradius = HUGE_VAL;
  // The distance from the centre to each chord (its foot may lie beyond an end).
  for (int k = 0; k < poly.size(); ++k) {
    inradius = std::min(inradius,
                        SegmentDistance(Eigen::Vector2d::Zero(), poly.p[k], poly.p[(k + 1) % poly.size()]));
  }
  return inradius;
}

namespace {
/// The sector k of n (directions 2 pi k / n to 2 pi (k + 1) / n) that holds the direction of p != 0, by
/// atan2 (within a few ulp of p's exact direction).
int SectorOf(const Eigen::Vector2d& p, int n) {
  double w = std::atan2(p.y(), p.x());
  if (w < 0) w += 2 * kPi;
  return std::min(n - 1, static_cast<int>(std::floor(w / (2 * kPi / n))));
}
}  // namespace

bool InsideStarPolygon(const std::vector<SliceRadius>& vertices, double alpha_rad, double beta_rad) {
  const int n = static_cast<int>(vertices.size());
  if (n < 3) return false;
  const Eigen::Vector2d p(alpha_rad, beta_rad);
  if (p.squaredNorm() == 0) return true;
  // Only the sector that holds p (no Polygon: this is called in the shapes' searches' inner loops).
  const int k = SectorOf(p, n);
  const Eigen::Vector2d a = vertices[k].radius_rad * Direction(k, n);
  const Eigen::Vector2d b = vertices[(k + 1) % n].radius_rad * Direction(k + 1, n);
  // Inside the triangle (0, a, b): on the centre's side of the chord, up to rounding (a point on a side
  // may fall in either sector).
  return Cross(b - a, p - a) >= -1e-12 * (b - a).norm() * std::max(a.norm(), b.norm());
}

bool SurelyInsideStarPolygon(const std::vector<SliceRadius>& vertices, double alpha_rad, double beta_rad) {
  const int n = static_cast<int>(vertices.size());
  if (n < 3) return false;
  const Eigen::Vector2d p(alpha_rad, beta_rad);
  if (p.squaredNorm() == 0) return true;
  const int k = SectorOf(p, n);
  // atan2 and the sector's index are within a few ulp of p's exact direction, far less than a sector:
  // p's sector is k or a neighbour, and p inside all three triangles' chords (on the centre's side) is
  // inside its own triangle. Each test Cross(e, f), e = b - a, f = p - a, on the rounded vertices a, b
  // (each coordinate within 1.5 DBL_EPSILON of its vertex's radius: cos, sin within 1 ulp, one product)
  // has e's coordinates within E = 1.5 eps (r_a + r_b) + 0.5 eps |e|, f's within F = 1.5 eps r_a +
  // 0.5 eps |f| (sup norms), so it errs by at most E |f|_1 + F |e|_1 + 2 E F + eps |e|_1 |f|_1: below the
  // margin asked, 4 DBL_EPSILON ((r_a + r_b + |e|_1) |f|_1 + (r_a + |f|_1) |e|_1) + DBL_MIN.
  for (const int s : {k + n - 1, k, k + 1}) {
    const int i = s % n, j = (s + 1) % n;
    const double ri = std::abs(vertices[static_cast<size_t>(i)].radius_rad),
                 rj = std::abs(vertices[static_cast<size_t>(j)].radius_rad);
    const Eigen::Vector2d a = ri * Direction(i, n), b = rj * Direction(j, n), e = b - a, f = p - a;
    const double e1 = e.lpNorm<1>(), f1 = f.lpNorm<1>();
    const double margin = 4 * DBL_EPSILON * ((ri + rj + e1) * f1 + (ri + f1) * e1) + DBL_MIN;
    if (!(Cross(e, f) >= margin)) return false;
  }
  return true;
}

double CentredEllipse::AreaRad2() const {
  return kPi * a_rad * b_rad;
}

double CentredEllipse::RadiusAtRad(double w_rad) const {
  if (!(a_rad > 0) || !(b_rad > 0)) return 0;
  const double c = std::cos(w_rad - angle_rad), s = std::sin(w_rad - angle_rad);
  return 1 / std::sqrt(c * c / (a_rad * a_rad) + s * s / (b_rad * b_rad));
}

double CentredEllipse::MaxRadiusRad(double w0_rad, double w1_rad) const {
  // The radius falls from the a axis (w = angle + m pi) to the b axis and rises again: over an interval,
  // a when it holds an a axis, else the larger end.
  const double first_axis = angle_rad + kPi * std::ceil((w0_rad - angle_rad) / kPi);
  if (first_axis <= w1_rad) return a_rad;
  // Rounded up (the heave proofs cover the ellipse up to this radius): RadiusAtRad is computed from
  // w - angle (within DBL_EPSILON / 2 of |w| + |angle|), cos and sin (1 ulp) and five operations on
  // non-negative terms; its relative error is at most (R / 4) DBL_EPSILON (|w| + |angle|) from the
  // argument (d ln rho / d theta <= R / 2), 4 R^2 DBL_EPSILON from cos and sin and 3 DBL_EPSILON from
  // the rest, R = max(a, b) / min(a, b). An axis a rounding outside [w0, w1] costs the ends only a
  // relative (R theta_err)^2 of a, far inside the allowance.
  const double ends = std::max(RadiusAtRad(w0_rad), RadiusAtRad(w1_rad));
  if (!(ends > 0)) return 0;  // a degenerate ellipse (a segment along its a axis)
  const double ratio = std::max(a_rad, b_rad) / std::min(a_rad, b_rad);
  const double rel = 4 * ratio * ratio * DBL_EPSILON *
                     (2 + std::abs(angle_rad) + std::max(std::abs(w0_rad), std::abs(w1_rad)));
  return ends * (1 + kProofAllowanceRel + rel);
}

bool CentredEllipse::Contains(double alpha_rad, double beta_rad) const {
  if (!(a_rad > 0) || !(b_rad > 0)) return alpha_rad == 0 && beta_rad == 0;
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  const double x = c * alpha_rad + s * beta_rad, y = -s * alpha_rad + c * beta_rad;
  return (x / a_rad) * (x / a_rad) + (y / b_rad) * (y / b_rad) <= 1;
}

double StarPolygonRadiusAtRad(const std::vector<SliceRadius>& vertices, double w_rad) {
  const int n = static_cast<int>(vertices.size());
  if (n < 3) return 0;
  // Vertex k at the double 2 kPi k / n (Direction), vertex n (vertex 0 again) at 2 pi, which no double
  // is: 2 pi - w = (2 kPi - w) + kTwoPiAboveTwoKPiRad. The angles' differences below are exact
  // (Sterbenz) or one rounding of exact ones, what ChordTiltUpRad asks.
  const auto vertex_rad = [n](int k) { return 2 * kPi * k / n; };
  const auto chord_up = [&](int k, double from_rad, double to_rad) {
    return ChordTiltUpRad(vertices[static_cast<size_t>(k)].radius_rad,
                          vertices[static_cast<size_t>((k + 1) % n)].radius_rad, from_rad, to_rad);
  };
  const double turn = 2 * kPi;
  if (w_rad > turn && w_rad - turn <= vertex_rad(1)) {
    // Just past a turn (the heave proofs' last sector ends at the double above 2 kPi): in sector 0, at
    // (w - 2 kPi) - (2 pi - 2 kPi) from vertex 0, the first difference exact.
    const double past = w_rad - turn;
    return chord_up(0, past - kTwoPiAboveTwoKPiRad, (vertex_rad(1) - past) + kTwoPiAboveTwoKPiRad);
  }
  double w = w_rad;
  if (!(w >= 0 && w <= turn)) {
    // Another turn: reduced by fmod, whose rounding (a multiple of 2.4e-16 rad per turn) is not bounded
    // here; the certified shapes ask for directions in [0, 2 pi] only (heave_proofs.h).
    w = std::fmod(w, turn);
    if (w < 0) w += turn;
  }
  int k = std::min(n - 1, static_cast<int>(std::floor(w / (turn / n))));
  while (k > 0 && w < vertex_rad(k)) --k;
  while (k + 1 < n && w > vertex_rad(k + 1)) ++k;
  return chord_up(k, w - vertex_rad(k), k + 1 < n ? vertex_rad(k + 1) - w : AngleToTwoPiRad(w));
}

double StarPolygonMaxRadiusRad(const std::vector<SliceRadius>& vertices, double w0_rad, double w1_rad) {
  const int n = static_cast<int>(vertices.size());
  if (n < 3) return 0;
  double r = std::max(StarPolygonRadiusAtRad(vertices, w0_rad), StarPolygonRadiusAtRad(vertices, w1_rad));
  const double step = 2 * kPi / n;
  for (int k = static_cast<int>(std::ceil(w0_rad / step)); k * step <= w1_rad; ++k) {
    r = std::max(r, vertices[static_cast<size_t>(((k % n) + n) % n)].radius_rad);
  }
  return r;
}

bool StarPolygonIsConvex(const std::vector<SliceRadius>& vertices) {
  if (vertices.size() < 3) return false;
  const Polygon poly(vertices);
  const int n = poly.size();
  double size = 0;
  for (const Eigen::Vector2d& p : poly.p) size = std::max(size, p.norm());
  for (int k = 0; k < n; ++k) {
    if (!(vertices[k].radius_rad > 0)) return false;
    const Eigen::Vector2d e0 = poly.p[(k + 1) % n] - poly.p[k],
                          e1 = poly.p[(k + 2) % n] - poly.p[(k + 1) % n];
    if (Cross(e0, e1) < -kRelativeMargin * size * size) return false;
  }
  return true;
}

std::vector<SliceRadius> LargestScaledHull(const std::vector<SliceRadius>& vertices, double* scale) {
  if (scale != nullptr) *scale = 0;
  const int n = static_cast<int>(vertices.size());
  if (n < 3) return {};
  for (const SliceRadius& r : vertices) {
    if (!(r.radius_rad > 0)) return {};
  }
  const Polygon poly(vertices);
  // Graham's scan about the centre (the vertices are in angular order about it, and it is inside the
  // hull), from the farthest vertex, which is on the hull.
  int first = 0;
  for (int k = 1; k < n; ++k) {
    if (vertices[k].radius_rad > vertices[first].radius_rad) first = k;
  }
  std::vector<int> hull = {first};
  for (int step = 1; step <= n; ++step) {
    const int k = (first + step) % n;
    while (hull.size() >= 2 && Cross(poly.p[hull[hull.size() - 1]] - poly.p[hull[hull.size() - 2]],
                                     poly.p[k] - poly.p[hull[hull.size() - 1]]) <= 0) {
      hull.pop_back();
    }
    if (step < n) hull.push_back(k);
  }
  // The hull's radius on each direction k: on the hull edge whose directions contain it.
  std::vector<double> rho(static_cast<size_t>(n));
  const int h = static_cast<int>(hull.size());
  for (int e = 0; e < h; ++e) {
    const int i = hull[e], j = hull[(e + 1) % h];
    const Eigen::Vector2d a = poly.p[i], ab = poly.p[j] - a;
    for (int k = i;; k = (k + 1) % n) {
      const double den = Cross(poly.u[k], ab);
      rho[k] = k == i ? vertices[i].radius_rad : (den != 0 ? Cross(a, ab) / den : vertices[k].radius_rad);
      if (k == j) break;
    }
  }
  double factor = 1;
  for (int k = 0; k < n; ++k) factor = std::min(factor, vertices[k].radius_rad / rho[k]);
  std::vector<SliceRadius> out(vertices.size());
  for (int k = 0; k < n; ++k) out[k].radius_rad = factor * rho[k];
  if (scale != nullptr) *scale = factor;
  return out;
}

bool EllipseInsideStarPolygon(const std::vector<SliceRadius>& vertices, const CentredEllipse& e) {
  if (vertices.size() < 3) return false;
  if (e.a_rad == 0 || e.b_rad == 0) return true;
  const Polygon poly(vertices);
  const Eigen::Matrix2d m = EllipseMatrix(e.a_rad, e.b_rad, e.angle_rad);
  return LargestScale(poly, m) >= 1 - kRelativeMargin;
}

bool DiskInsideStarPolygon(const std::vector<SliceRadius>& vertices, const OffCentreDisk& d) {
  if (vertices.size() < 3 || !InsideStarPolygon(vertices, d.alpha_rad, d.beta_rad)) return false;
  const Polygon poly(vertices);
  const Eigen::Vector2d c(d.alpha_rad, d.beta_rad);
  for (int k = 0; k < poly.size(); ++k) {
    const double scale = std::max(poly.p[k].norm(), poly.p[(k + 1) % poly.size()].norm());
    if (SegmentDistance(c, poly.p[k], poly.p[(k + 1) % poly.size()]) <
        d.radius_rad - kRelativeMargin * scale) {
      return false;
    }
  }
  return true;
}

StarPolygonPoints::StarPolygonPoints(const std::vector<SliceRadius>& vertices) : vertices_(vertices) {
  const int n = static_cast<int>(vertices.size());
  for (int k = 0; k < n; ++k) points_.push_back(vertices[k].radius_rad * Direction(k, n));
}

double StarPolygonPoints::ClearanceRad(double alpha_rad, double beta_rad) const {
  if (!InsideStarPolygon(vertices_, alpha_rad, beta_rad)) return -1.0;
  double d = HUGE_VAL;
  const Eigen::Vector2d c(alpha_rad, beta_rad);
  const size_t n = points_.size();
  for (size_t k = 0; k < n; ++k) d = std::min(d, SegmentDistance(c, points_[k], points_[(k + 1) % n]));
  return d;
}

CentredEllipse LargestCentredEllipse(const std::vector<SliceRadius>& vertices) {
  CentredEllipse best;
  if (vertices.size() < 3) return best;
  const Polygon poly(vertices);
  // Area of the shape (ratio q = b / a in (0, 1], angle) at its largest scale: pi q s^2.
  const auto area = [&](double q, double angle) {
    const double s = LargestScale(poly, EllipseMatrix(1, q, angle));
    return q * s * s;
  };
  constexpr int kRatios = 64, kAngles = 90;
  double q = 1, angle = 0, value = -1;
  for (int i = 0; i < kRatios; ++i) {
    for (int j = 0; j < kAngles; ++j) {
      const double qi = (i + 1.0) / kRatios, aj = kPi * j / kAngles;
      const double v = area(qi, aj);
      if (v > value) value = v, q = qi, angle = aj;
    }
  }
  PatternSearch(
      area, {1.0 / kRatios, kPi / kAngles}, 1e-9,
      [](double* qq, double* aa) {
        *qq = std::clamp(*qq, 1e-6, 1.0);
        *aa = std::fmod(std::fmod(*aa, kPi) + kPi, kPi);
      },
      &q, &angle, &value);
  const double s = LargestScale(poly, EllipseMatrix(1, q, angle));
  best.a_rad = s;
  best.b_rad = q * s;
  best.angle_rad = q == 1 ? 0.0 : angle;
  // The exact scale can sit a rounding above the polygon: shrink to the containment test's side.
  for (int tries = 0; tries < 4 && !EllipseInsideStarPolygon(vertices, best); ++tries) {
    best.a_rad *= 1 - 1e-12;
    best.b_rad *= 1 - 1e-12;
  }
  return best;
}

OffCentreDisk LargestDisk(const std::vector<SliceRadius>& vertices) {
  OffCentreDisk best;
  if (vertices.size() < 3) return best;
  const Polygon poly(vertices);
  Eigen::Vector2d lo(HUGE_VAL, HUGE_VAL), hi(-HUGE_VAL, -HUGE_VAL);
  for (const Eigen::Vector2d& p : poly.p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const StarPolygonPoints points(vertices);
  const auto clearance = [&](double x, double y) { return points.ClearanceRad(x, y); };
  constexpr int kGrid = 48;
  double x = 0, y = 0, value = clearance(0, 0);
  for (int i = 0; i <= kGrid; ++i) {
    for (int j = 0; j <= kGrid; ++j) {
      const double xi = lo.x() + (hi.x() - lo.x()) * i / kGrid, yj = lo.y() + (hi.y() - lo.y()) * j / kGrid;
      const double v = clearance(xi, yj);
      if (v > value) value = v, x = xi, y = yj;
    }
  }
  const double span = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  PatternSearch(
      clearance, {span / kGrid, span / kGrid}, 1e-10 * std::max(span, 1e-300), [](double*, double*) {}, &x,
      &y, &value);
  best.alpha_rad = x;
  best.beta_rad = y;
  best.radius_rad = std::max(0.0, value);
  for (int tries = 0; tries < 4 && !DiskInsideStarPolygon(vertices, best); ++tries)
    best.radius_rad *= 1 - 1e-12;
  return best;
}

RegionShapes FitRegionShapes(const std::vector<SliceRadius>& vertices) {
  RegionShapes shapes;
  shapes.hull = LargestScaledHull(vertices, &shapes.hull_scale);
  shapes.ellipse = LargestCentredEllipse(vertices);
  shapes.disk = LargestDisk(vertices);
  return shapes;
}

}  // namespace swz
