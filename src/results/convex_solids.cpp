// SPDX-License-Identifier: BSD-3-Clause
// Convex solids fitted on a stack of slices' safe regions (convex_solids.h).
#include "swz/convex_solids.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <numeric>
#include <utility>
#include <vector>

#include "common/demand.h"
#include "swz/angles.h"
#include "swz/cylinders.h"

namespace swz {
namespace {

ConvexSolid Over(SolidKind kind, const std::vector<double>& z_m, int first, int last) {
  ConvexSolid s;
  s.kind = kind;
  s.first = first;
  s.last = last;
  s.z_min_m = z_m[static_cast<size_t>(first)];
  s.z_max_m = z_m[static_cast<size_t>(last)];
  return s;
}

/// Per direction, `minimum` takes `region`'s vertex where that is smaller.
void LowerTo(const std::vector<SliceRadius>& region, std::vector<SliceRadius>* minimum) {
  for (size_t k = 0; k < minimum->size(); ++k) {
    if (region[k].radius_rad < (*minimum)[k].radius_rad) (*minimum)[k] = region[k];
  }
}

/// A range of slices with an upper bound on the volume a kind can have over it.
struct Candidate {
  double bound;
  int first, last;
};
/// Every range of at least two slices whose bound is positive, by decreasing bound.
template <class Bound>
std::vector<Candidate> Candidates(const std::vector<double>& z_m, Bound bound) {
  std::vector<Candidate> out;
  const int n = static_cast<int>(z_m.size());
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const double v = bound(a, b) * (z_m[static_cast<size_t>(b)] - z_m[static_cast<size_t>(a)]);
      if (v > 0) out.push_back({v, a, b});
    }
  }
  std::sort(out.begin(), out.end(), [](const Candidate& x, const Candidate& y) {
    return x.bound != y.bound ? x.bound > y.bound
                              : std::make_pair(x.first, x.last) < std::make_pair(y.first, y.last);
  });
  return out;
}

/// The tilted cylinder's radius for the axis ends (x[0], x[1]) at z_min and (x[2], x[3]) at z_max: the
/// smallest clearance of the axis point over the spanned slices (-1 when it leaves a polygon).
double TiltedRadius(const std::vector<StarPolygonPoints>& points, const std::vector<double>& z_m, int first,
                    int last, const std::array<double, 4>& x) {
  const double z0 = z_m[static_cast<size_t>(first)], height = z_m[static_cast<size_t>(last)] - z0;
  double r = HUGE_VAL;
  for (int i = first; i <= last && r > 0; ++i) {
    const double s = (z_m[static_cast<size_t>(i)] - z0) / height;
    r = std::min(
        r, points[static_cast<size_t>(i)].ClearanceRad(x[0] + s * (x[2] - x[0]), x[1] + s * (x[3] - x[1])));
  }
  return r;
}

/// Maximises the tilted radius over the axis ends by a pattern search (the 8 moves of one end or of
/// both together, the step halved when none improves), from the centred axis.
std::pair<std::array<double, 4>, double> BestTiltedAxis(const std::vector<StarPolygonPoints>& points,
                                                        const std::vector<double>& z_m, int first, int last,
                                                        double span_rad) {
  std::array<double, 4> x = {0, 0, 0, 0};
  double best = TiltedRadius(points, z_m, first, last, x);
  double step = span_rad / 16;
  const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (step > 1e-9 * span_rad) {
    bool moved = false;
    for (int which = 0; which < 3; ++which) {  // the bottom end, the top end, both
      for (int d = 0; d < 8; ++d) {
        std::array<double, 4> t = x;
        if (which != 1) t[0] += dx[d] * step, t[1] += dy[d] * step;
        if (which != 0) t[2] += dx[d] * step, t[3] += dy[d] * step;
        const double v = TiltedRadius(points, z_m, first, last, t);
        if (v > best) best = v, x = t, moved = true;
      }
    }
    if (!moved) step *= 0.5;
  }
  return {x, std::max(0.0, best)};
}

}  // namespace

const char* SolidKindName(SolidKind kind) {
  switch (kind) {
    case SolidKind::kCentredCylinder: return "centred_cylinder";
    case SolidKind::kTiltedCylinder: return "tilted_cylinder";
    case SolidKind::kEllipticCylinder: return "elliptic_cylinder";
    case SolidKind::kConvexPrism: break;
  }
  return "convex_prism";
}

double ConvexSolid::AreaRad2() const {
  switch (kind) {
    case SolidKind::kCentredCylinder:
    case SolidKind::kTiltedCylinder: return kPi * radius_rad * radius_rad;
    case SolidKind::kEllipticCylinder: return ellipse.AreaRad2();
    case SolidKind::kConvexPrism: break;
  }
  return StarPolygonAreaRad2(polygon);
}

Eigen::Vector2d ConvexSolid::CentreAt(double z_m) const {
  if (kind != SolidKind::kTiltedCylinder || !(height_m() > 0)) return axis_lo_rad;
  const double s = (z_m - z_min_m) / height_m();
  return axis_lo_rad + s * (axis_hi_rad - axis_lo_rad);
}

double ConvexSolid::MaxRadiusRad(double w0_rad, double w1_rad) const {
  switch (kind) {
    case SolidKind::kCentredCylinder:
    case SolidKind::kTiltedCylinder: return radius_rad;
    case SolidKind::kEllipticCylinder: return ellipse.MaxRadiusRad(w0_rad, w1_rad);
    case SolidKind::kConvexPrism: break;
  }
  return StarPolygonMaxRadiusRad(polygon, w0_rad, w1_rad);
}

bool ConvexSolid::Contains(const PlatformPose& pose) const {
  if (!(pose.z_m >= z_min_m && pose.z_m <= z_max_m)) return false;
  const Eigen::Vector2d p = Eigen::Vector2d(pose.alpha_rad, pose.beta_rad) - CentreAt(pose.z_m);
  // Surely inside, the rounding on the outside's side (a path planner takes a straight edge between two
  // poses a solid contains as proven): p's norm and the centre's interpolation are within a few
  // DBL_EPSILON of the tilts' magnitudes; the ellipse's coordinates within a few of |p|, so of its axis
  // ratio R once divided by an axis; the prism by SurelyInsideStarPolygon. Not InsideStarPolygon, which
  // keeps a point up to 1e-12 of the polygon's size outside a chord (for fitting shapes, not for claims).
  const double tilt = std::hypot(pose.alpha_rad, pose.beta_rad) + axis_lo_rad.norm() + axis_hi_rad.norm();
  switch (kind) {
    case SolidKind::kCentredCylinder:
    case SolidKind::kTiltedCylinder: return p.norm() + 8 * DBL_EPSILON * (tilt + radius_rad) <= radius_rad;
    case SolidKind::kEllipticCylinder: {
      if (!(ellipse.a_rad > 0) || !(ellipse.b_rad > 0)) return false;
      const double ratio = std::max(ellipse.a_rad, ellipse.b_rad) / std::min(ellipse.a_rad, ellipse.b_rad);
      const double c = std::cos(ellipse.angle_rad), s = std::sin(ellipse.angle_rad);
      const double x = (c * p.x() + s * p.y()) / ellipse.a_rad, y = (-s * p.x() + c * p.y()) / ellipse.b_rad;
      return x * x + y * y <= 1 - 16 * DBL_EPSILON * ratio;
    }
    case SolidKind::kConvexPrism: break;
  }
  return SurelyInsideStarPolygon(polygon, p.x(), p.y());
}

ConvexSolid ConvexSolid::Scaled(double scale) const {
  ConvexSolid s = *this;
  s.radius_rad *= scale;
  s.ellipse.a_rad *= scale;
  s.ellipse.b_rad *= scale;
  for (SliceRadius& r : s.polygon) r.radius_rad *= scale;
  return s;
}

std::vector<SliceRadius> RangeMinimum(const std::vector<std::vector<SliceRadius>>& regions, int first,
                                      int last) {
  std::vector<SliceRadius> out = regions[static_cast<size_t>(first)];
  for (int i = first + 1; i <= last; ++i) LowerTo(regions[static_cast<size_t>(i)], &out);
  return out;
}

std::vector<ConvexSolid> FitConvexSolids(const std::vector<double>& z_m,
                                         const std::vector<std::vector<SliceRadius>>& regions) {
  SWZ_DEMAND(regions.size() == z_m.size());
  SWZ_DEMAND(std::is_sorted(z_m.begin(), z_m.end()));
  const int n = static_cast<int>(z_m.size());
  std::vector<ConvexSolid> out;
  if (n < 2) return out;
  std::vector<double> disk(static_cast<size_t>(n)), offcentre(static_cast<size_t>(n)),
      area(static_cast<size_t>(n));
  double span = 0;
  for (int i = 0; i < n; ++i) {
    const std::vector<SliceRadius>& r = regions[static_cast<size_t>(i)];
    disk[static_cast<size_t>(i)] = StarPolygonInradiusRad(r);
    offcentre[static_cast<size_t>(i)] = LargestDisk(r).radius_rad;
    area[static_cast<size_t>(i)] = StarPolygonAreaRad2(r);
    for (const SliceRadius& v : r) span = std::max(span, v.radius_rad);
  }

  // The paper's centred cylinder: also where the other cylinders' searches start (each kind holds it).
  ConvexSolid centred;
  if (const auto c = LargestVolumeCylinder(z_m, disk)) {
    centred = Over(SolidKind::kCentredCylinder, z_m, c->first, c->last);
    centred.radius_rad = c->radius_rad;
    out.push_back(centred);
  }

  // Tilted cylinder: a range's disk is no larger than its smallest off-centre disk.
  {
    std::vector<StarPolygonPoints> points;
    for (const auto& r : regions) points.emplace_back(r);
    ConvexSolid best = centred;
    best.kind = SolidKind::kTiltedCylinder;
    double best_volume = centred.VolumeRad2M();
    for (const Candidate& c : Candidates(z_m, [&](int a, int b) {
           const double r = *std::min_element(offcentre.begin() + a, offcentre.begin() + b + 1);
           return kPi * r * r;
         })) {
      if (c.bound <= best_volume) break;
      const auto [x, radius] = BestTiltedAxis(points, z_m, c.first, c.last, span);
      ConvexSolid s = Over(SolidKind::kTiltedCylinder, z_m, c.first, c.last);
      s.radius_rad = radius;
      s.axis_lo_rad = {x[0], x[1]};
      s.axis_hi_rad = {x[2], x[3]};
      if (s.VolumeRad2M() > best_volume) best = s, best_volume = s.VolumeRad2M();
    }
    if (best_volume > 0) out.push_back(best);
  }

  // Elliptic cylinder: a range's ellipse is no larger than its smallest polygon.
  {
    ConvexSolid best = centred;
    best.kind = SolidKind::kEllipticCylinder;
    best.ellipse = {centred.radius_rad, centred.radius_rad, 0};
    double best_volume = centred.VolumeRad2M();
    for (const Candidate& c : Candidates(
             z_m, [&](int a, int b) { return *std::min_element(area.begin() + a, area.begin() + b + 1); })) {
      if (c.bound <= best_volume) break;
      ConvexSolid s = Over(SolidKind::kEllipticCylinder, z_m, c.first, c.last);
      s.ellipse = LargestCentredEllipse(RangeMinimum(regions, c.first, c.last));
      if (s.VolumeRad2M() > best_volume) best = s, best_volume = s.VolumeRad2M();
    }
    if (best_volume > 0) out.push_back(best);
  }

  // Convex prism: every range, the running minimum extended one slice at a time.
  {
    ConvexSolid best;
    double best_volume = 0;
    for (int a = 0; a < n; ++a) {
      std::vector<SliceRadius> minimum = regions[static_cast<size_t>(a)];
      for (int b = a + 1; b < n; ++b) {
        LowerTo(regions[static_cast<size_t>(b)], &minimum);
        std::vector<SliceRadius> hull = LargestScaledHull(minimum);
        if (hull.empty()) break;  // a vertex at 0: so is every longer range's
        const double volume =
            StarPolygonAreaRad2(hull) * (z_m[static_cast<size_t>(b)] - z_m[static_cast<size_t>(a)]);
        if (volume > best_volume) {
          best = Over(SolidKind::kConvexPrism, z_m, a, b);
          best.polygon = std::move(hull);
          best_volume = volume;
        }
      }
    }
    if (best_volume > 0) out.push_back(best);
  }
  return out;
}

}  // namespace swz
