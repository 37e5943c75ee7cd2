// SPDX-License-Identifier: BSD-3-Clause
// Convex solids inside the SWZ (convex_solids.h) and their proofs between slices (heave_proofs.h's
// CertifySolid): the shapes' radius functions against dense sampling, known answers on synthetic regions,
// every cross-section inside every spanned slice's polygon, and on the robot every pose drawn inside a
// proven solid, between the slices too, holds by the pointwise oracle; a cylinder the slices allow but
// the heave between them does not is cut down. The SWZ volume mesh (region_mesh.h) is closed and
// encloses the slices' integral.
#include "swz/convex_solids.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "../search/pointwise_oracle.h"
#include "search/prover_searches.h"
#include "swz/angles.h"
#include "swz/certified_shapes.h"
#include "swz/heave_proofs.h"
#include "swz/region_mesh.h"
#include "swz/region_shapes.h"
#include "swz/robot_loader.h"
#include "swz/singularity.h"
#include "swz/slice_boundary.h"
#include "test_robots.h"

namespace swz {
namespace {

constexpr WorkingMode kOut{Branch::kOut, Branch::kOut, Branch::kOut};

std::vector<SliceRadius> Polygon(const std::vector<double>& radii) {
  std::vector<SliceRadius> out(radii.size());
  for (size_t k = 0; k < radii.size(); ++k) out[k].radius_rad = radii[k];
  return out;
}

/// A disk of radius `r` about `c`, seen from alpha = beta = 0 (inside it) in n directions.
std::vector<SliceRadius> OffCentreCircle(int n, const Eigen::Vector2d& c, double r) {
  std::vector<double> radii;
  for (int k = 0; k < n; ++k) {
    const double w = 2 * kPi * k / n;
    const Eigen::Vector2d u(std::cos(w), std::sin(w));
    const double along = c.dot(u), across = c.x() * u.y() - c.y() * u.x();
    radii.push_back(along + std::sqrt(r * r - across * across));
  }
  return Polygon(radii);
}

TEST(ConvexSolids, RadiusFunctionsMatchDenseSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<double> radii;
  for (int k = 0; k < 24; ++k) radii.push_back(0.2 + 0.3 * unit(rng));
  const std::vector<SliceRadius> poly = Polygon(radii);
  const CentredEllipse e{0.5, 0.2, 2.5};
  for (int trial = 0; trial < 300; ++trial) {
    const double w0 = 2 * kPi * unit(rng), w1 = w0 + (trial % 3 == 0 ? kPi : 0.4) * unit(rng);
    double poly_max = 0, ellipse_max = 0;
    for (int i = 0; i <= 4000; ++i) {
      const double w = w0 + (w1 - w0) * i / 4000;
      poly_max = std::max(poly_max, StarPolygonRadiusAtRad(poly, w));
      ellipse_max = std::max(ellipse_max, e.RadiusAtRad(w));
    }
    // The polygon's radius has kinks at its vertices: those directions are sampled too.
    for (int k = 0; k < 48; ++k) {
      const double w = 2 * kPi * k / 24;
      if (w >= w0 && w <= w1) poly_max = std::max(poly_max, radii[static_cast<size_t>(k % 24)]);
    }
    EXPECT_GE(StarPolygonMaxRadiusRad(poly, w0, w1), poly_max - 1e-15);
    EXPECT_NEAR(StarPolygonMaxRadiusRad(poly, w0, w1), poly_max, 1e-12);
    EXPECT_GE(e.MaxRadiusRad(w0, w1), ellipse_max - 1e-15);
    EXPECT_NEAR(e.MaxRadiusRad(w0, w1), ellipse_max, 1e-6);
  }
  // The radius is where the boundary is: just inside holds, just outside does not.
  for (int trial = 0; trial < 300; ++trial) {
    const double w = 2 * kPi * unit(rng);
    const Eigen::Vector2d u(std::cos(w), std::sin(w));
    const double rp = StarPolygonRadiusAtRad(poly, w), re = e.RadiusAtRad(w);
    EXPECT_TRUE(InsideStarPolygon(poly, rp * (1 - 1e-9) * u.x(), rp * (1 - 1e-9) * u.y()));
    EXPECT_FALSE(InsideStarPolygon(poly, rp * (1 + 1e-9) * u.x(), rp * (1 + 1e-9) * u.y()));
    EXPECT_TRUE(e.Contains(re * (1 - 1e-9) * u.x(), re * (1 - 1e-9) * u.y()));
    EXPECT_FALSE(e.Contains(re * (1 + 1e-9) * u.x(), re * (1 + 1e-9) * u.y()));
  }
  EXPECT_DOUBLE_EQ(e.RadiusAtRad(2.5), 0.5);
  EXPECT_DOUBLE_EQ(e.RadiusAtRad(2.5 + kPi / 2), 0.2);
}

TEST(ConvexSolids, KnownAnswersOnSyntheticRegions) {
  // Slices whose regions are one disk of radius 0.3 whose centre moves from (-0.1, 0) to (0.1, 0.05):
  // the tilted cylinder follows it (radius 0.3 cos(pi / n), the polygon's inscribed circle), the centred
  // one is held to the smallest clearance of the axis, 0.3 - |c| at the ends.
  const int n = 360;
  std::vector<double> z;
  std::vector<std::vector<SliceRadius>> regions;
  const Eigen::Vector2d c0(-0.1, 0), c1(0.1, 0.05);
  for (int i = 0; i <= 8; ++i) {
    z.push_back(0.5 + 0.05 * i);
    regions.push_back(OffCentreCircle(n, c0 + (c1 - c0) * i / 8.0, 0.3));
  }
  const std::vector<ConvexSolid> solids = FitConvexSolids(z, regions);
  ASSERT_EQ(solids.size(), 4u);
  const ConvexSolid &centred = solids[0], &tilted = solids[1], &ellipse = solids[2], &prism = solids[3];
  EXPECT_EQ(centred.kind, SolidKind::kCentredCylinder);
  EXPECT_EQ(tilted.kind, SolidKind::kTiltedCylinder);
  EXPECT_EQ(ellipse.kind, SolidKind::kEllipticCylinder);
  EXPECT_EQ(prism.kind, SolidKind::kConvexPrism);
  EXPECT_EQ(tilted.first, 0);
  EXPECT_EQ(tilted.last, 8);
  // (the pattern search stops within 1e-5 of it: the radius is a minimum over slices, with kinks)
  EXPECT_NEAR(tilted.radius_rad, 0.3 * std::cos(kPi / n), 1e-5);
  EXPECT_NEAR((tilted.axis_lo_rad - c0).norm(), 0, 1e-4);
  EXPECT_NEAR((tilted.axis_hi_rad - c1).norm(), 0, 1e-4);
  // Every solid is at least the centred cylinder; the tilted one here holds far more.
  for (const ConvexSolid& s : solids) EXPECT_GE(s.VolumeRad2M(), centred.VolumeRad2M() * (1 - 1e-12));
  EXPECT_GT(tilted.VolumeRad2M(), 1.5 * centred.VolumeRad2M());
  // Each cross-section lies in every spanned slice's polygon: its boundary sampled at every slice.
  for (const ConvexSolid& s : solids) {
    for (int i = s.first; i <= s.last; ++i) {
      const Eigen::Vector2d c = s.CentreAt(z[static_cast<size_t>(i)]);
      for (int j = 0; j < 720; ++j) {
        const double w = 2 * kPi * j / 720;
        const double r = s.MaxRadiusRad(w, w) * (1 - 1e-9);
        EXPECT_TRUE(InsideStarPolygon(regions[static_cast<size_t>(i)], c.x() + r * std::cos(w),
                                      c.y() + r * std::sin(w)))
            << SolidKindName(s.kind) << " slice " << i << " direction " << j;
      }
    }
  }
  // No region at a slice: no solid spans it.
  regions[4] = Polygon(std::vector<double>(n, 0.0));
  for (const ConvexSolid& s : FitConvexSolids(z, regions)) EXPECT_TRUE(s.last < 4 || s.first > 4);
}

/// S2's sign at the slice centre (0, 0, z).
double CentreSign(const RobotModel& model, double z) {
  return GainSingularity(model, SolvePose(model, {0, 0, z}, kOut)) > 0 ? 1 : -1;
}

/// Draws `poses` poses uniform in the solid's volume (heave uniform in its range, the cross-section by
/// rejection) plus, at the slices and halfway between them, its centre and its boundary pulled in by 1e-9
/// on 36 directions and the tilt axes; all by the oracle at `level`. Returns the poses checked.
int AuditSolid(const RobotModel& model, ConstraintLevel level, const ConvexSolid& s,
               const std::vector<double>& z, int poses) {
  PointwiseOracle oracle(model, kOut);
  std::mt19937 rng(static_cast<unsigned>(s.kind) * 7 + 3);
  std::uniform_real_distribution<double> unit(0, 1);
  int checked = 0;
  auto check = [&](const PlatformPose& x) {
    ASSERT_TRUE(s.Contains(x)) << SolidKindName(s.kind);
    EXPECT_TRUE(oracle.Holds(level, x, CentreSign(model, x.z_m)))
        << SolidKindName(s.kind) << " fails at alpha " << RadToDeg(x.alpha_rad) << " deg, beta "
        << RadToDeg(x.beta_rad) << " deg, z " << x.z_m;
    ++checked;
  };
  double reach = 0;
  for (int j = 0; j < 360; ++j) reach = std::max(reach, s.MaxRadiusRad(2 * kPi * j / 360, 2 * kPi * j / 360));
  reach /= std::cos(kPi / 360);
  while (checked < poses) {
    const double zz = s.z_min_m + unit(rng) * s.height_m();
    const Eigen::Vector2d c = s.CentreAt(zz);
    const double a = reach * (2 * unit(rng) - 1), b = reach * (2 * unit(rng) - 1);
    const PlatformPose x{c.x() + a, c.y() + b, zz};
    if (s.Contains(x)) check(x);
  }
  std::vector<double> heaves;
  for (int i = s.first; i <= s.last; ++i) {
    heaves.push_back(z[static_cast<size_t>(i)]);
    if (i < s.last) heaves.push_back(0.5 * (z[static_cast<size_t>(i)] + z[static_cast<size_t>(i + 1)]));
  }
  for (double zz : heaves) {
    const Eigen::Vector2d c = s.CentreAt(zz);
    check({c.x(), c.y(), zz});
    for (int j = 0; j < 36; ++j) {
      const double w = 2 * kPi * j / 36, r = s.MaxRadiusRad(w, w) * (1 - 1e-9);
      check({c.x() + r * std::cos(w), c.y() + r * std::sin(w), zz});
    }
  }
  return checked;
}

TEST(ConvexSolids, EveryPoseInsideAProvenSolidHoldsBetweenTheSlices) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  SliceSearchOptions options;
  PoseEvaluator evaluator(model, PoseCheckOptionsFor(options));
  std::vector<double> z;
  std::vector<std::vector<SliceRadius>> regions;
  for (int i = 0; i <= 5; ++i) {
    z.push_back(0.6 + 0.1 * i);
    regions.push_back(SearchSliceBoundary(evaluator, z.back(), options, 180).s3);
  }
  const std::vector<ConvexSolid> solids = FitConvexSolids(z, regions);
  ASSERT_EQ(solids.size(), 4u);
  const PlatformSpeedTable speeds(model);
  double centred = 0;
  int checked = 0;
  for (const ConvexSolid& fitted : solids) {
    const CertifiedSolid c = CertifySolid(model, options, &speeds, ConstraintLevel::kS3, z, fitted, 2);
    SCOPED_TRACE(SolidKindName(fitted.kind));
    EXPECT_GT(c.scale, 0.9);
    EXPECT_LE(c.scale, 1.0);
    EXPECT_EQ(c.interval_scale.size(), static_cast<size_t>(fitted.last - fitted.first));
    EXPECT_EQ(c.solid.VolumeRad2M(), fitted.Scaled(c.scale).VolumeRad2M());
    if (fitted.kind == SolidKind::kCentredCylinder) centred = c.solid.VolumeRad2M();
    // The run's cylinder certification, for the same cylinder: its heave floor is a 64th of an interval
    // (the run's slices are 0.5 mm apart), the solid's a 1024th, so the solid's proof reaches as far.
    if (fitted.kind == SolidKind::kCentredCylinder) {
      SwzCylinder cyl{fitted.radius_rad, fitted.z_min_m, fitted.z_max_m, fitted.first, fitted.last};
      const CertifiedCylinder run = CertifyCylinder(model, options, &speeds, ConstraintLevel::kS3, z, cyl, 2);
      EXPECT_GE(c.solid.radius_rad, run.cylinder.radius_rad);
      EXPECT_GT(run.cylinder.radius_rad, 0.95 * fitted.radius_rad);
    }
    // The convex prism holds more than the disk (the region is 1.3x-1.5x its disk per slice).
    if (fitted.kind == SolidKind::kConvexPrism) {
      EXPECT_GT(c.solid.VolumeRad2M(), 1.1 * centred);
    }
    checked += AuditSolid(model, ConstraintLevel::kS3, c.solid, z, 600);
  }
  EXPECT_EQ(checked, 4 * 600 + 4 * 37 * 11);
}

/// A solid of `kind` over the one interval between the slices z[0] and z[1], its shape still to set.
ConvexSolid OneInterval(SolidKind kind, const std::vector<double>& z) {
  ConvexSolid s;
  s.kind = kind;
  s.first = 0;
  s.last = 1;
  s.z_min_m = z[0];
  s.z_max_m = z[1];
  return s;
}

/// The convex hull of the disk of radius `rho` about alpha = beta = 0 and the point (d, 0), d > rho, as a
/// star polygon of n vertices on its boundary (so convex, and inside the hull): a teardrop along +alpha.
std::vector<SliceRadius> Teardrop(int n, double rho, double d) {
  const double phi = std::acos(rho / d);  // the tangent points' directions, +-phi
  std::vector<double> radii;
  for (int k = 0; k < n; ++k) {
    double w = 2 * kPi * k / n;
    if (w > kPi) w -= 2 * kPi;
    if (std::abs(w) >= phi) {
      radii.push_back(rho);
      continue;
    }
    const Eigen::Vector2d p(d, 0), t(rho * std::cos(phi), std::copysign(rho * std::sin(phi), w)),
        u(std::cos(w), std::sin(w));
    const Eigen::Vector2d pt = t - p;
    radii.push_back((p.x() * pt.y() - p.y() * pt.x()) / (u.x() * pt.y() - u.y() * pt.x()));
  }
  return Polygon(radii);
}

TEST(ConvexSolids, ASolidTheSlicesAllowButTheHeaveBetweenDoesNotIsCutDown) {
  // S2's reach along +alpha dips between z = 0.3 and 0.7 m (17.60 deg at 0.40 m; 19.05 deg at 0.3 m, 18.21
  // at the middle, 0.5 m, and 21.33 at 0.7 m): a prism reaching 18 deg that way fits both slices, and the
  // middle, but not the heave between them. (A teardrop, not a disk: S2 is so sensitive to heave there
  // that a whole 18 deg disk takes millions of cells.)
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  SliceSearchOptions options;
  options.tolerance_rad = DegToRad(0.1);
  PoseEvaluator evaluator(model, PoseCheckOptionsFor(options));
  const std::vector<double> z = {0.3, 0.7};
  for (double zz : {0.3, 0.5, 0.7})
    ASSERT_GT(SearchSlice(evaluator, zz, options).s2.radius_rad, DegToRad(18));
  ASSERT_LT(SearchSlice(evaluator, 0.4, options).s2.radius_rad, DegToRad(17.7));
  ConvexSolid prism = OneInterval(SolidKind::kConvexPrism, z);
  prism.polygon = Teardrop(72, DegToRad(4), DegToRad(18));
  ASSERT_TRUE(StarPolygonIsConvex(prism.polygon));
  const CertifiedSolid c = CertifySolid(model, options, nullptr, ConstraintLevel::kS2, z, prism, 1);
  const double reach_deg = RadToDeg(c.solid.polygon[0].radius_rad);
  EXPECT_LT(reach_deg, 17.61);
  EXPECT_GT(reach_deg, 17.0);
  AuditSolid(model, ConstraintLevel::kS2, c.solid, z, 400);
  // A tilted cylinder off the axis proves the axis too; both hold.
  ConvexSolid tilted = prism;
  tilted.kind = SolidKind::kTiltedCylinder;
  tilted.radius_rad = DegToRad(5);
  tilted.axis_lo_rad = {DegToRad(-8), DegToRad(3)};
  tilted.axis_hi_rad = {DegToRad(8), DegToRad(-3)};
  const CertifiedSolid t = CertifySolid(model, options, nullptr, ConstraintLevel::kS2, z, tilted, 1);
  EXPECT_EQ(t.scale, 1.0);
  AuditSolid(model, ConstraintLevel::kS2, t.solid, z, 200);
}

TEST(ConvexSolids, ATiltedAxisThatDriftsFastIsProvenWithItsDrift) {
  // A cylinder of 22 deg whose axis sweeps 20 deg of alpha over 0.2 m of heave (1.75 rad/m): too large at
  // both ends, so the proof cuts it to where it touches S3's boundary, and there each cell's poses lie up
  // to the axis's drift over its heave half-extent away from its centre pose.
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  SliceSearchOptions options;
  options.tolerance_rad = DegToRad(0.1);
  const std::vector<double> z = {0.8, 1.0};
  ConvexSolid tilted = OneInterval(SolidKind::kTiltedCylinder, z);
  tilted.radius_rad = DegToRad(22);
  tilted.axis_lo_rad = {DegToRad(-10), 0};
  tilted.axis_hi_rad = {DegToRad(10), 0};
  const CertifiedSolid t = CertifySolid(model, options, nullptr, ConstraintLevel::kS3, z, tilted, 2);
  EXPECT_LT(t.scale, 1.0);
  EXPECT_GT(t.scale, 0.5);
  AuditSolid(model, ConstraintLevel::kS3, t.solid, z, 300);
  // Its boundary, densely: 201 heaves x 72 directions, pulled in by 1e-9.
  PointwiseOracle oracle(model, kOut);
  int failures = 0;
  for (int i = 0; i <= 200; ++i) {
    const double zz = z[0] + (z[1] - z[0]) * i / 200;
    const Eigen::Vector2d c = t.solid.CentreAt(zz);
    const double sign = CentreSign(model, zz);
    for (int j = 0; j < 72; ++j) {
      const double w = 2 * kPi * j / 72, r = t.solid.radius_rad * (1 - 1e-9);
      failures +=
          !oracle.Holds(ConstraintLevel::kS3, {c.x() + r * std::cos(w), c.y() + r * std::sin(w), zz}, sign);
    }
  }
  EXPECT_EQ(failures, 0);
}

TEST(RegionMesh, ClosedOutwardAndEnclosesTheSlicesIntegral) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.2, 0.5);
  const int n = 48;
  std::vector<double> z;
  std::vector<std::vector<SliceRadius>> regions;
  for (int i = 0; i < 7; ++i) {
    z.push_back(0.4 + 0.1 * i);
    std::vector<double> radii;
    for (int k = 0; k < n; ++k) radii.push_back(i == 0 ? 0.0 : unit(rng));  // slice 0: no region
    regions.push_back(Polygon(radii));
  }
  const RegionMesh mesh = BuildRegionMesh(z, regions);
  EXPECT_EQ(mesh.first_slice, 1);
  EXPECT_EQ(mesh.last_slice, 6);
  EXPECT_EQ(mesh.vertices.size(), static_cast<size_t>(6 * n + 2));
  EXPECT_EQ(mesh.triangles.size(), static_cast<size_t>(2 * 5 * n + 2 * n));
  // The project's closed-mesh checks (triangle_mesh.h, as for a URDF's meshes): closed, facing outwards.
  const auto closed = RegionTriangleMesh(mesh);
  EXPECT_TRUE(closed->closed()) << closed->closed_defect;
  EXPECT_EQ(closed->orientation, 1);
  // The exact volume of the triangulated solid: each interval is a prismatoid (all its vertices in the
  // two slices' planes), h / 6 (A_lo + 4 A_mid + A_hi) with the mid-section through the midpoints of its
  // side edges and of the quads' diagonals.
  double exact = 0;
  for (int i = 1; i < 6; ++i) {
    const auto& lo = regions[static_cast<size_t>(i)];
    const auto& hi = regions[static_cast<size_t>(i + 1)];
    std::vector<Eigen::Vector2d> mid;
    for (int k = 0; k < n; ++k) {
      const auto p = [&](const std::vector<SliceRadius>& r, int j) {
        const double w = 2 * kPi * j / n;
        return Eigen::Vector2d(r[static_cast<size_t>(j % n)].radius_rad * std::cos(w),
                               r[static_cast<size_t>(j % n)].radius_rad * std::sin(w));
      };
      mid.push_back(0.5 * (p(lo, k) + p(hi, k)));
      mid.push_back(0.5 * (p(lo, k) + p(hi, k + 1)));
    }
    double a_mid = 0;
    for (size_t j = 0; j < mid.size(); ++j) {
      const Eigen::Vector2d &a = mid[j], &b = mid[(j + 1) % mid.size()];
      a_mid += 0.5 * (a.x() * b.y() - a.y() * b.x());
    }
    exact += 0.1 / 6 * (StarPolygonAreaRad2(lo) + 4 * a_mid + StarPolygonAreaRad2(hi));
  }
  EXPECT_NEAR(MeshVolume_m3(*closed), exact, 1e-12);
  EXPECT_EQ(RegionMeshVolumeRad2M(mesh), MeshVolume_m3(*closed));
  // With each direction's radius linear in z the area is quadratic: Simpson's rule is exact per interval
  // for that solid, which the triangulation follows up to its quads' diagonals (a few 1e-3 here, where the
  // radii jump at random; 6e-10 on the robot's smooth regions).
  double integral = 0;
  for (int i = 1; i < 6; ++i) {
    std::vector<SliceRadius> mid = regions[static_cast<size_t>(i)];
    for (int k = 0; k < n; ++k) {
      mid[static_cast<size_t>(k)].radius_rad =
          0.5 * (regions[static_cast<size_t>(i)][static_cast<size_t>(k)].radius_rad +
                 regions[static_cast<size_t>(i + 1)][static_cast<size_t>(k)].radius_rad);
    }
    integral += 0.1 / 6 *
                (StarPolygonAreaRad2(regions[static_cast<size_t>(i)]) + 4 * StarPolygonAreaRad2(mid) +
                 StarPolygonAreaRad2(regions[static_cast<size_t>(i + 1)]));
  }
  EXPECT_NEAR(MeshVolume_m3(*closed), integral, 3e-3 * integral);
  // Y-up: the heave is the second coordinate, beta the third with its sign turned.
  EXPECT_DOUBLE_EQ(mesh.vertices[0].y(), z[1]);
  EXPECT_DOUBLE_EQ(mesh.vertices[static_cast<size_t>(n / 4)].z(),
                   -regions[1][static_cast<size_t>(n / 4)].radius_rad);
  // A triangle dropped or turned: not closed.
  RegionMesh open = mesh;
  open.triangles.pop_back();
  EXPECT_FALSE(RegionTriangleMesh(open)->closed());
  RegionMesh turned = mesh;
  std::swap(turned.triangles[5][0], turned.triangles[5][1]);
  EXPECT_FALSE(RegionTriangleMesh(turned)->closed());
  // No two slices with a region: empty.
  const RegionMesh empty = BuildRegionMesh({z[0], z[1]}, {regions[0], regions[1]});
  EXPECT_TRUE(empty.triangles.empty());
  EXPECT_EQ(RegionMeshVolumeRad2M(empty), 0.0);
}

}  // namespace
}  // namespace swz
