// SPDX-License-Identifier: BSD-3-Clause
// Convex shapes inside a slice's proven safe region (slice_boundary.h), for planners: inside a convex
// shape every straight segment is safe, as inside the centred disk, but these hold more of the region.
// The region is proven whole, so any shape inside its star polygon is proven too; these functions only
// fit shapes, with exact containment tests. Angles in rad, (alpha, beta) in the slice's plane.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "swz/slice_search.h"

namespace swz {

/// An ellipse centred at alpha = beta = 0: semi-axes a >= b (rad), the a axis at `angle_rad` from +alpha
/// towards +beta, in [0, pi).
struct CentredEllipse {
  double a_rad = 0, b_rad = 0, angle_rad = 0;
  double AreaRad2() const;
  /// The distance (rad) from the centre to the boundary in direction w (rad); 0 when b is 0.
  double RadiusAtRad(double w_rad) const;
  /// The largest RadiusAtRad over the directions w0..w1 (w0 <= w1 <= w0 + pi), rounded up: an upper
  /// bound of the exact ellipse's (what a proof that covers the ellipse must reach).
  double MaxRadiusRad(double w0_rad, double w1_rad) const;
  /// Whether (alpha, beta) lies in the closed ellipse.
  bool Contains(double alpha_rad, double beta_rad) const;
};

/// A disk anywhere in the slice: centre (alpha, beta) and radius (rad).
struct OffCentreDisk {
  double alpha_rad = 0, beta_rad = 0, radius_rad = 0;
};

/// A star polygon is given by its vertices' radii (SliceRadius::radius_rad), vertex k at direction
/// w_k = 2 pi k / N about alpha = beta = 0 (slice_boundary.h).
/// The polygon's area (rad^2): 0.5 sin(2 pi / N) sum_k r_k r_{k+1}.
double StarPolygonAreaRad2(const std::vector<SliceRadius>& vertices);
/// The radius (rad) of the largest centred disk inside the polygon: min_k of the distance from the
/// centre to chord k (0 for fewer than 3 vertices).
double StarPolygonInradiusRad(const std::vector<SliceRadius>& vertices);
/// The polygon's radius (rad) in direction w (rad): on the chord of the sector that holds w, rounded up
/// for w in [0, 2 pi] and just past it (the chord's polar equation raised by the proof's allowance: never
/// below the exact polygon's, within 2e-12 above it; what a proof that covers the polygon must reach).
/// Other turns are reduced by fmod first.
double StarPolygonRadiusAtRad(const std::vector<SliceRadius>& vertices, double w_rad);
/// The largest radius of the polygon over the directions w0..w1 (w0 <= w1 <= w0 + pi, any turn): at the
/// ends or at a vertex between them (along a chord the radius has no interior maximum); an upper bound
/// as StarPolygonRadiusAtRad.
double StarPolygonMaxRadiusRad(const std::vector<SliceRadius>& vertices, double w0_rad, double w1_rad);
/// Whether (alpha, beta) lies in the polygon (closed; w measured from +alpha towards +beta), up to a
/// rounding of 1e-12 of the polygon's size either way (for fitting shapes inside it).
bool InsideStarPolygon(const std::vector<SliceRadius>& vertices, double alpha_rad, double beta_rad);
/// Whether (alpha, beta) surely lies in the exact polygon (vertex k at the double 2 kPi k / N): inside
/// the chords of its sector and of both neighbours by more than the tests' rounding. False on the
/// boundary and within a few DBL_EPSILON of the polygon's size inside it; for claims (ConvexSolid::Contains).
bool SurelyInsideStarPolygon(const std::vector<SliceRadius>& vertices, double alpha_rad, double beta_rad);

/// Whether the star polygon itself is convex (every turn from one edge to the next to the left, up to a
/// rounding of 1e-12 of its size): then the region's polygon is itself a convex safe shape. A polygon
/// with a vertex at 0 is not.
bool StarPolygonIsConvex(const std::vector<SliceRadius>& vertices);

/// A convex polygon inside the star polygon: its convex hull scaled about the centre by the largest
/// factor that keeps it inside (exact: both are straight within each sector, so the hull's radius at the
/// N directions decides). Returned as the radii at the same N directions (a star polygon that is
/// convex), with `scale` set to the factor (1 when the polygon is convex). Empty when the polygon has a
/// vertex at 0.
std::vector<SliceRadius> LargestScaledHull(const std::vector<SliceRadius>& vertices, double* scale = nullptr);

/// Whether the ellipse lies inside the star polygon of `vertices` (vertex k at direction 2 pi k / N):
/// on every sector, the ellipse's arc on the centre's side of the chord (exact up to rounding, with a
/// relative margin of 1e-12).
bool EllipseInsideStarPolygon(const std::vector<SliceRadius>& vertices, const CentredEllipse& e);
/// A star polygon's vertices as points, for repeated clearance queries.
class StarPolygonPoints {
 public:
  explicit StarPolygonPoints(const std::vector<SliceRadius>& vertices);
  /// The distance (rad) from (alpha, beta) to the nearest edge when the point is inside (closed), else -1.
  double ClearanceRad(double alpha_rad, double beta_rad) const;

 private:
  std::vector<SliceRadius> vertices_;
  std::vector<Eigen::Vector2d> points_;
};

/// Whether the disk lies inside the polygon: its centre inside, and at least its radius from every edge.
bool DiskInsideStarPolygon(const std::vector<SliceRadius>& vertices, const OffCentreDisk& d);

/// The centred ellipse of (nearly) largest area inside the polygon: for each shape (axis ratio and
/// angle) the largest scale is exact; the shape is searched on a grid of 64 ratios x 90 angles, then
/// refined by a pattern search to 1e-9. Inside the polygon by EllipseInsideStarPolygon. Zero when the
/// polygon has a vertex at 0.
CentredEllipse LargestCentredEllipse(const std::vector<SliceRadius>& vertices);

/// The (nearly) largest disk inside the polygon, anywhere: the centre searched on a 48 x 48 grid over the
/// polygon's bounding box, then refined by a pattern search; radius the centre's distance to the nearest
/// edge. Inside the polygon by DiskInsideStarPolygon.
OffCentreDisk LargestDisk(const std::vector<SliceRadius>& vertices);

/// The convex shapes of one region, each fitted once (what swz boundary and the Python module report).
struct RegionShapes {
  std::vector<SliceRadius> hull;  ///< LargestScaledHull; empty when a vertex is at 0.
  double hull_scale = 0;
  CentredEllipse ellipse;
  OffCentreDisk disk;
};
RegionShapes FitRegionShapes(const std::vector<SliceRadius>& vertices);

}  // namespace swz
