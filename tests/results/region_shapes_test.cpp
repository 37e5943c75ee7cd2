// SPDX-License-Identifier: BSD-3-Clause
// Shapes inside a slice's proven region (region_shapes.h): exact on polygons whose answers are known
// (a square, a rhombus), inside every polygon by an independent check (boundary points against
// InsideStarPolygon), no smaller than a brute-force search finds on a coarse grid, and on the robot's
// S3 region at z = 0.9 m larger than the centred disk, with every pose drawn inside them safe.
#include "swz/region_shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "../search/pointwise_oracle.h"
#include "polar_sectors.h"
#include "search/prover_searches.h"
#include "swz/angles.h"
#include "swz/robot_loader.h"
#include "swz/slice_boundary.h"
#include "test_robots.h"

namespace swz {
namespace {

std::vector<SliceRadius> Polygon(const std::vector<double>& radii) {
  std::vector<SliceRadius> v(radii.size());
  for (size_t k = 0; k < radii.size(); ++k) v[k].radius_rad = radii[k];
  return v;
}

/// A limacon-like region r(w) = 1 + 0.6 cos(w - 0.4) + 0.15 cos(3 w), N directions: wider on one side.
std::vector<SliceRadius> Lopsided(int n) {
  std::vector<double> r;
  for (int k = 0; k < n; ++k) {
    const double w = 2 * kPi * k / n;
    r.push_back(1 + 0.6 * std::cos(w - 0.4) + 0.15 * std::cos(3 * w));
  }
  return Polygon(r);
}

/// The independent containment check: `points` points of the ellipse's boundary inside the polygon.
bool SampledInside(const std::vector<SliceRadius>& v, const CentredEllipse& e, double shrink = 1,
                   int points = 2000) {
  for (int i = 0; i < points; ++i) {
    const double t = 2 * kPi * i / points, c = std::cos(e.angle_rad), s = std::sin(e.angle_rad);
    const double x = shrink * e.a_rad * std::cos(t), y = shrink * e.b_rad * std::sin(t);
    if (!InsideStarPolygon(v, c * x - s * y, s * x + c * y)) return false;
  }
  return true;
}

bool SampledInside(const std::vector<SliceRadius>& v, const OffCentreDisk& d, double shrink = 1,
                   int points = 2000) {
  for (int i = 0; i < points; ++i) {
    const double t = 2 * kPi * i / points;
    if (!InsideStarPolygon(v, d.alpha_rad + shrink * d.radius_rad * std::cos(t),
                           d.beta_rad + shrink * d.radius_rad * std::sin(t))) {
      return false;
    }
  }
  return true;
}

/// The exact polygon's radius (long double: each chord's polar equation, no cancellation) at the real
/// direction w in [0, 2 pi): vertex k at the double 2 kPi k / N, vertex N at 2 pi (polar_sectors.h).
long double ExactRadiusAt(const std::vector<double>& radii, long double w) {
  const int n = static_cast<int>(radii.size());
  const test::PolarSector s = test::SectorOfDirection(w, n);
  return test::ExactChordAt(radii[static_cast<size_t>(s.k)], radii[static_cast<size_t>((s.k + 1) % n)], s, w);
}

/// The old StarPolygonRadiusAtRad, rounded to nearest: a x (b - a) / (u x (b - a)) of rounded vectors.
double NearestRadiusAt(const std::vector<SliceRadius>& v, double w) {
  const int n = static_cast<int>(v.size());
  const int k = std::min(n - 1, static_cast<int>(std::floor(w / (2 * kPi / n))));
  const auto dir = [n](int j) {
    const double a = 2 * kPi * j / n;
    return Eigen::Vector2d(std::cos(a), std::sin(a));
  };
  const Eigen::Vector2d a = v[k].radius_rad * dir(k), ab = v[(k + 1) % n].radius_rad * dir(k + 1) - a;
  const Eigen::Vector2d u(std::cos(w), std::sin(w));
  return (a.x() * ab.y() - a.y() * ab.x()) / (u.x() * ab.y() - u.y() * ab.x());
}

TEST(RegionShapes, RadiusAtIsAnUpperBoundOfTheExactPolygonWhereNearestRoundingFallsBelow) {
  // The certified convex prism is proven up to StarPolygonMaxRadiusRad (heave_proofs.cpp): an upper
  // bound of the exact polygon (vertex k at the double 2 kPi k / N, vertex N at 2 pi), against long
  // double's polar equation of each chord.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto unit01 = [&] { return unit(rng); };
  const long double two_pi = test::TwoPiL();
  int nearest_below = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 3 + static_cast<int>(unit(rng) * (trial % 2 ? 60 : 4000));
    std::vector<double> radii;
    for (int k = 0; k < n; ++k) radii.push_back(0.05 + 0.3 * unit(rng));
    const std::vector<SliceRadius> v = Polygon(radii);
    for (int i = 0; i < 500; ++i) {
      double w = test::RandomDirectionIn(test::RandomSector(n, unit01), unit01);
      if (i == 0) w = std::nextafter(2 * kPi, 7.0);  // the heave proofs' last side: just past 2 pi
      const long double real_w = i == 0 ? static_cast<long double>(w) - two_pi : w;
      const long double exact = ExactRadiusAt(radii, real_w);
      const double up = StarPolygonRadiusAtRad(v, w);
      ASSERT_GE(up, exact) << "n " << n << " w " << w;
      EXPECT_LE(up, exact * (1 + 2e-12L)) << "n " << n << " w " << w;
      if (i > 0 && NearestRadiusAt(v, w) < exact * (1 - 1e-17L)) ++nearest_below;
    }
  }
  EXPECT_GT(nearest_below, 1000);
}

TEST(RegionShapes, SurelyInsideNeverHoldsAPointOutsideTheExactPolygon) {
  // ConvexSolid::Contains decides what a path planner takes as proven: points next to the boundary,
  // against the exact polygon (long double). InsideStarPolygon, which it used, keeps points up to 1e-12
  // of the polygon's size outside a chord.
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int loose_outside = 0, surely_inside = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + static_cast<int>(unit(rng) * (trial % 2 ? 40 : 2000));
    std::vector<double> radii;
    for (int k = 0; k < n; ++k) radii.push_back((trial % 3 ? 0.02 : 0.2) + 0.3 * unit(rng));
    const std::vector<SliceRadius> v = Polygon(radii);
    for (int i = 0; i < 500; ++i) {
      const double w = 2 * kPi * unit(rng);
      const long double exact = ExactRadiusAt(radii, w);
      const double t = static_cast<double>(exact * (1 + (2 * unit(rng) - 1) * 1e-12L));
      const double x = t * std::cos(w), y = t * std::sin(w);
      long double real_w = std::atan2(static_cast<long double>(y), static_cast<long double>(x));
      if (real_w < 0) real_w += test::TwoPiL();
      const long double norm = std::sqrt(static_cast<long double>(x) * x + static_cast<long double>(y) * y);
      const bool outside = norm > ExactRadiusAt(radii, real_w);
      if (SurelyInsideStarPolygon(v, x, y)) {
        ++surely_inside;
        ASSERT_FALSE(outside) << "n " << n << " w " << w << " t " << t;
      }
      if (outside && InsideStarPolygon(v, x, y)) ++loose_outside;
    }
  }
  EXPECT_GT(surely_inside, 10000);  // it gives away only its rounding
  EXPECT_GT(loose_outside, 1000);
  // Spikes (a long vertex between two short ones): a few ulps from a spike's ray, just inside its tip,
  // a point is outside the chord of its own sector but inside the other side's, and atan2 or the index
  // may put it in either sector: the test asks both.
  int next_to_spikes = 0;
  for (const int n : {12, 20, 360, 1000, 4096}) {
    std::vector<double> radii;
    for (int k = 0; k < n; ++k) radii.push_back(k % 2 ? 0.3 : 0.3e-3 * (1 + 0.01 * k / n));
    const std::vector<SliceRadius> v = Polygon(radii);
    for (int j = 1; j < n; j += 2) {
      const double wj = 2 * kPi * j / n;
      for (int ulps = -4; ulps <= 4; ++ulps) {
        double w = wj;
        for (int u = 0; u < std::abs(ulps); ++u) w = std::nextafter(w, ulps > 0 ? 7.0 : 0.0);
        for (const double shrink : {1e-15, 1e-14, 1e-13, 1e-12}) {
          const double t = 0.3 * (1 - shrink), x = t * std::cos(w), y = t * std::sin(w);
          long double real_w = std::atan2(static_cast<long double>(y), static_cast<long double>(x));
          if (real_w < 0) real_w += test::TwoPiL();
          const long double norm =
              std::sqrt(static_cast<long double>(x) * x + static_cast<long double>(y) * y);
          const bool outside = norm > ExactRadiusAt(radii, real_w);
          if (SurelyInsideStarPolygon(v, x, y)) {
            ASSERT_FALSE(outside) << "n " << n << " vertex " << j << " ulps " << ulps << " shrink " << shrink;
          }
          next_to_spikes += outside && InsideStarPolygon(v, x, y);
        }
      }
    }
  }
  EXPECT_GT(next_to_spikes, 0);
}

TEST(RegionShapes, SurelyInsideAsksTheNeighbourSectorsWhereTheIndexMisplacesAPoint) {
  // SurelyInsideStarPolygon's neighbour sectors. Vertex j long (0.3), one neighbour 1e-15 of it, the
  // other as long: the chord to the short neighbour leaves the tip almost along j's ray, the chord to the
  // long one at a sector's angle to it. A point a few ulps from the ray, 0.5 .. 0.99 of the tip out, on
  // the short neighbour's side is far outside the exact polygon; atan2 and the index may place it in the
  // sector on the other side of the ray, whose chord's line has it well on the centre's side. Only the
  // neighbours' chords refuse it (the test fails with the loop over {k + n - 1, k, k + 1} cut to k).
  int misplaced = 0, tested = 0;
  for (const int n : {12, 21, 360, 999, 4095}) {
    std::vector<double> radii;
    for (int k = 0; k < n; ++k) radii.push_back(k % 3 ? 0.3 : 0.3e-15 * (1 + 0.01 * k / n));
    const std::vector<SliceRadius> v = Polygon(radii);
    for (int j = 1; j < n; ++j) {
      if (j % 3 == 0) continue;
      const double wj = 2 * kPi * j / n;
      for (const double f : {0.5, 0.9, 0.99}) {
        const double x0 = f * 0.3 * std::cos(wj), y0 = f * 0.3 * std::sin(wj);
        for (int dx = -6; dx <= 6; ++dx) {
          for (int dy = -6; dy <= 6; ++dy) {
            double x = x0, y = y0;
            for (int u = 0; u < std::abs(dx); ++u) x = std::nextafter(x, dx > 0 ? 1.0 : -1.0);
            for (int u = 0; u < std::abs(dy); ++u) y = std::nextafter(y, dy > 0 ? 1.0 : -1.0);
            long double real_w = std::atan2(static_cast<long double>(y), static_cast<long double>(x));
            if (real_w < 0) real_w += test::TwoPiL();
            if (real_w == static_cast<long double>(wj)) continue;  // on the ray: inside
            const long double norm =
                std::sqrt(static_cast<long double>(x) * x + static_cast<long double>(y) * y);
            const bool outside = norm > ExactRadiusAt(radii, real_w);
            ++tested;
            // The sector the code's own index gives (as SectorOf in region_shapes.cpp).
            double w = std::atan2(y, x);
            if (w < 0) w += 2 * kPi;
            const int k = std::min(n - 1, static_cast<int>(std::floor(w / (2 * kPi / n))));
            const int true_k = test::SectorOfDirection(real_w, n).k;
            misplaced += outside && k != true_k;
            if (SurelyInsideStarPolygon(v, x, y)) {
              ASSERT_FALSE(outside) << "n " << n << " vertex " << j << " f " << f << " ulps " << dx << " "
                                    << dy << " sector " << k << " exact sector " << true_k;
            }
          }
        }
      }
    }
  }
  EXPECT_GT(tested, 100000);
  EXPECT_GT(misplaced, 100);  // the case the neighbours are asked for does occur
}

TEST(RegionShapes, EllipseMaxRadiusIsAnUpperBoundOfTheExactEllipse) {
  // The certified elliptic cylinder is proven up to CentredEllipse::MaxRadiusRad (heave_proofs.cpp).
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int nearest_below = 0;
  for (int i = 0; i < 200000; ++i) {
    const double a = 0.05 + 0.3 * unit(rng), b = a * (i % 2 ? 0.02 + unit(rng) : 1e-3 + 0.05 * unit(rng));
    const CentredEllipse e{a, b, kPi * unit(rng)};
    const double w0 = 2 * kPi * unit(rng), w1 = w0 + 1e-3 * unit(rng);
    const auto exact_at = [&](double w) {
      const long double t = static_cast<long double>(w) - e.angle_rad, c = std::cos(t), s = std::sin(t);
      return 1 /
             std::sqrt(c * c / (static_cast<long double>(a) * a) + s * s / (static_cast<long double>(b) * b));
    };
    const long double exact = std::max(exact_at(w0), exact_at(w1));
    const double up = e.MaxRadiusRad(w0, w1);
    if (up == a) continue;  // an axis inside: a itself
    ASSERT_GE(up, exact) << i;
    if (std::max(e.RadiusAtRad(w0), e.RadiusAtRad(w1)) < exact * (1 - 1e-17L)) ++nearest_below;
  }
  EXPECT_GT(nearest_below, 1000);
}

TEST(RegionShapes, KnownAnswersOnASquareAndARhombus) {
  const auto square = Polygon({1, 1, 1, 1});  // vertices (+-1, 0), (0, +-1)
  const CentredEllipse e = LargestCentredEllipse(square);
  EXPECT_NEAR(e.a_rad, std::sqrt(0.5), 1e-7);
  EXPECT_NEAR(e.b_rad, std::sqrt(0.5), 1e-7);
  const OffCentreDisk d = LargestDisk(square);
  EXPECT_NEAR(d.radius_rad, std::sqrt(0.5), 1e-8);
  EXPECT_NEAR(std::hypot(d.alpha_rad, d.beta_rad), 0, 1e-7);
  // The rhombus (+-2, 0), (0, +-1), the square stretched: the stretched circle, a = sqrt 2 along alpha.
  const auto rhombus = Polygon({2, 1, 2, 1});
  const CentredEllipse r = LargestCentredEllipse(rhombus);
  EXPECT_NEAR(r.a_rad, std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(r.b_rad, std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(std::sin(r.angle_rad), 0, 1e-6);
  EXPECT_NEAR(LargestDisk(rhombus).radius_rad, 1 / std::sqrt(1.25), 1e-8);
  EXPECT_TRUE(EllipseInsideStarPolygon(rhombus, r));
  CentredEllipse wider = r;
  wider.a_rad *= 1.001;
  EXPECT_FALSE(EllipseInsideStarPolygon(rhombus, wider));
  EXPECT_FALSE(DiskInsideStarPolygon(rhombus, {0.2, 0, 0.9}));
  EXPECT_TRUE(DiskInsideStarPolygon(rhombus, {0, 0, 0.89}));
}

TEST(RegionShapes, InsideAndNoSmallerThanABruteForceSearch) {
  for (int n : {12, 72, 360}) {
    SCOPED_TRACE("directions " + std::to_string(n));
    const auto v = Lopsided(n);
    const CentredEllipse e = LargestCentredEllipse(v);
    const OffCentreDisk d = LargestDisk(v);
    EXPECT_TRUE(SampledInside(v, e));
    EXPECT_TRUE(SampledInside(v, d));
    EXPECT_FALSE(SampledInside(v, e, 1.01));  // it touches
    EXPECT_FALSE(SampledInside(v, d, 1.01));
    // Brute force: every shape of a coarse grid at its largest sampled-inside scale (bisection).
    double best_area = 0;
    for (int i = 1; i <= 20; ++i) {
      for (int j = 0; j < 36; ++j) {
        CentredEllipse c{1, i / 20.0, kPi * j / 36};
        double lo = 0, hi = 3;
        for (int it = 0; it < 20; ++it) {
          const double mid = 0.5 * (lo + hi);
          (SampledInside(v, CentredEllipse{mid, mid * c.b_rad, c.angle_rad}, 1, 360) ? lo : hi) = mid;
        }
        best_area = std::max(best_area, kPi * lo * lo * c.b_rad);
      }
    }
    EXPECT_GE(e.AreaRad2(), best_area * (1 - 2e-3));  // the brute force samples 360 boundary points
    double best_radius = 0;
    for (int i = 0; i <= 40; ++i) {
      for (int j = 0; j <= 40; ++j) {
        const double x = -1.5 + 3.5 * i / 40, y = -2 + 4.0 * j / 40;
        if (!InsideStarPolygon(v, x, y)) continue;
        double lo = 0, hi = 3;
        for (int it = 0; it < 20; ++it) {
          const double mid = 0.5 * (lo + hi);
          (SampledInside(v, OffCentreDisk{x, y, mid}, 1, 360) ? lo : hi) = mid;
        }
        best_radius = std::max(best_radius, lo);
      }
    }
    EXPECT_GE(d.radius_rad, best_radius * (1 - 2e-3));
    EXPECT_GT(d.alpha_rad, 0.1);  // the region is wider towards +alpha
  }
}

TEST(RegionShapes, TheScaledHullIsConvexInsideAndTouches) {
  const auto square = Polygon({1, 1, 1, 1});
  double scale = 0;
  EXPECT_TRUE(StarPolygonIsConvex(square));
  const auto same = LargestScaledHull(square, &scale);
  EXPECT_EQ(scale, 1);
  for (const SliceRadius& r : same) EXPECT_NEAR(r.radius_rad, 1, 1e-15);
  for (int n : {12, 72, 360}) {
    SCOPED_TRACE("directions " + std::to_string(n));
    std::vector<double> radii;  // five dents: not convex
    for (int k = 0; k < n; ++k) radii.push_back(1 + 0.3 * std::cos(5 * 2 * kPi * k / n));
    const auto star = Polygon(radii);
    EXPECT_FALSE(StarPolygonIsConvex(star));
    const auto hull = LargestScaledHull(star, &scale);
    ASSERT_EQ(hull.size(), star.size());
    EXPECT_TRUE(StarPolygonIsConvex(hull));
    EXPECT_LT(scale, 1);
    EXPECT_GT(scale, 0.5);
    int touching = 0;
    for (int k = 0; k < n; ++k) {
      EXPECT_LE(hull[k].radius_rad, radii[k] * (1 + 1e-12));
      touching += hull[k].radius_rad > radii[k] * (1 - 1e-9);
      // Points along the hull's edges are inside the star.
      for (double f : {0.25, 0.5, 0.75}) {
        const double w0 = 2 * kPi * k / n, w1 = 2 * kPi * (k + 1) / n;
        const double x =
            (1 - f) * hull[k].radius_rad * std::cos(w0) + f * hull[(k + 1) % n].radius_rad * std::cos(w1);
        const double y =
            (1 - f) * hull[k].radius_rad * std::sin(w0) + f * hull[(k + 1) % n].radius_rad * std::sin(w1);
        EXPECT_TRUE(InsideStarPolygon(star, x * (1 - 1e-9), y * (1 - 1e-9)));
      }
    }
    EXPECT_GE(touching, 1);  // the largest factor: it touches the star somewhere
  }
  EXPECT_TRUE(LargestScaledHull(Polygon({1, 0, 1, 1})).empty());
}

TEST(RegionShapes, OnTheRobotsRegionLargerThanTheDiskAndSafe) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  SliceSearchOptions options;
  PoseEvaluator evaluator(model, PoseCheckOptionsFor(options));
  const SliceBoundary b = SearchSliceBoundary(evaluator, 0.9, options, 360);
  const double disk = StarPolygonInradiusRad(b.s3);
  const CentredEllipse e = LargestCentredEllipse(b.s3);
  const OffCentreDisk d = LargestDisk(b.s3);
  EXPECT_TRUE(SampledInside(b.s3, e));
  EXPECT_TRUE(SampledInside(b.s3, d));
  // The region has the legs' 3-fold symmetry, so the best centred ellipse is all but the disk itself
  // (an optimum that a 120 deg turn maps to itself is a circle); the scaled hull takes the lobes.
  EXPECT_GE(e.AreaRad2(), kPi * disk * disk * (1 - 1e-9));
  EXPECT_LT(e.AreaRad2(), 1.05 * kPi * disk * disk);
  EXPECT_GE(d.radius_rad, disk);
  double scale = 0;
  const std::vector<SliceRadius> hull = LargestScaledHull(b.s3, &scale);
  EXPECT_TRUE(StarPolygonIsConvex(hull));
  EXPECT_GT(StarPolygonAreaRad2(hull), 1.2 * kPi * disk * disk);
  PointwiseOracle oracle(model, {Branch::kOut, Branch::kOut, Branch::kOut});
  const double sign = evaluator.s2_at_centre_m6() > 0 ? 1 : -1;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int i = 0; i < 600; ++i) {
    const double t = 2 * kPi * unit(rng), r = std::sqrt(unit(rng));
    const double x = r * e.a_rad * std::cos(t), y = r * e.b_rad * std::sin(t);
    const double c = std::cos(e.angle_rad), s = std::sin(e.angle_rad);
    EXPECT_TRUE(oracle.Holds(ConstraintLevel::kS3, {c * x - s * y, s * x + c * y, 0.9}, sign));
    const PlatformPose in_disk{d.alpha_rad + r * d.radius_rad * std::cos(t),
                               d.beta_rad + r * d.radius_rad * std::sin(t), 0.9};
    EXPECT_TRUE(oracle.Holds(ConstraintLevel::kS3, in_disk, sign));
    // A pose of the convex hull polygon: along a random direction, inside its radius there.
    const int k = static_cast<int>(unit(rng) * 360) % 360;
    const double f = unit(rng), w = 2 * kPi * (k + f) / 360;
    const double rk = hull[k].radius_rad, rj = hull[(k + 1) % 360].radius_rad;
    const double w0 = 2 * kPi * k / 360, w1 = 2 * kPi * (k + 1) / 360;
    // The chord's radius at w (the line through the two vertices).
    const double ax = rk * std::cos(w0), ay = rk * std::sin(w0), bx = rj * std::cos(w1),
                 by = rj * std::sin(w1);
    const double ex = bx - ax, ey = by - ay;
    const double rho = (ax * ey - ay * ex) / (std::cos(w) * ey - std::sin(w) * ex);
    const double tilt = r * rho;
    EXPECT_TRUE(oracle.Holds(ConstraintLevel::kS3, {tilt * std::cos(w), tilt * std::sin(w), 0.9}, sign));
  }
}

}  // namespace
}  // namespace swz
