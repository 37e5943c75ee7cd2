// SPDX-License-Identifier: BSD-3-Clause
// swz::SafeZone (safe_zone.h) on a coarse run's folder (tests/data/safe_zone: swz run and swz boundary,
// z 0.6..1.0 m every 50 mm, 0.5 deg, 32 directions; regenerate with the commands in its summaries'
// command_line and delete the boundary's tables and meshes): every pose it contains near the zone's edge,
// at the slices and between them, holds by the pointwise oracle; Nearest is contained, the identity inside
// and no farther than dense sampling of the solids; bad folders give one-line errors naming the file.
#include "swz/safe_zone.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../search/pointwise_oracle.h"
#include "input_error_matchers.h"
#include "swz/angles.h"
#include "swz/robot_loader.h"
#include "swz/singularity.h"
#include "swz/urdf_loader.h"
#include "test_robots.h"

namespace swz {
namespace {

namespace fs = std::filesystem;

constexpr WorkingMode kOut{Branch::kOut, Branch::kOut, Branch::kOut};

std::string Fixture() {
  return test::SourcePath("tests/data/safe_zone");
}

double CentreSign(const RobotModel& model, double z) {
  return GainSingularity(model, SolvePose(model, {0, 0, z}, kOut)) > 0 ? 1 : -1;
}

/// The point of the solid's lateral boundary at heave z in direction w (from its centre there).
PlatformPose EdgePose(const ConvexSolid& s, double z, double w, double scale) {
  const Eigen::Vector2d c = s.CentreAt(z);
  const double r = s.MaxRadiusRad(w, w) * scale;
  return {c.x() + r * std::cos(w), c.y() + r * std::sin(w), z};
}

TEST(SafeZone, LoadsTheRunsProofs) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  SafeZoneOptions options;
  options.robot = &model;
  options.branch = "out";
  const SafeZone zone = SafeZone::Load(Fixture(), options);
  ASSERT_EQ(zone.solids().size(), 5u);  // the summary's cylinder and the boundary's four solids
  EXPECT_EQ(zone.solids()[0].source, "summary.json: cylinders.largest_volume");
  EXPECT_EQ(zone.solids()[4].source, "boundary_summary.json: solids[3] (convex_prism)");
  EXPECT_EQ(zone.slice_z_m().size(), 9u);
  EXPECT_EQ(zone.heave_scale_m(), 0.55);  // the platform radius a
  EXPECT_EQ(zone.branch(), "out");
  // The proven cylinder is the smallest slice radius (18.896769 deg at 0.6 m), a hair less.
  EXPECT_NEAR(RadToDeg(zone.solids()[0].solid.radius_rad), 18.8967685635, 1e-9);
  EXPECT_LT(RadToDeg(zone.slice_radius_rad()[0]), 18.896769 - 0.9e-6);
  // The centre of every slice, and a pose between slices on the axis.
  for (double z : zone.slice_z_m()) EXPECT_TRUE(zone.Contains({0, 0, z}));
  EXPECT_TRUE(zone.Contains({0, 0, 0.625}));
  EXPECT_FALSE(zone.Contains({0, 0, 0.59}));
  EXPECT_FALSE(zone.Contains({0, 0, 1.01}));
  EXPECT_FALSE(zone.Contains({NAN, 0, 0.8}));
  EXPECT_FALSE(zone.Contains({DegToRad(40), 0, 0.8}));
}

/// Poses near the zone's edge, each by the oracle when the zone contains it: for every solid, 64
/// directions (the tilt axes among them) at every slice, halfway between and at random heaves, at 0.999
/// of its edge, and random poses in its outer 2 %; at every slice's own heave, 0.999 of its row's radius
/// in 64 directions. A zone a little wider than proven (a radius inflated by 0.05 deg or 1 %; the mutants
/// safe-zone-*-inflated) lets poses beyond the SWZ in, and the oracle refuses them.
TEST(SafeZone, EveryPoseItContainsHoldsByThePointwiseOracle) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const SafeZone zone = SafeZone::Load(Fixture());
  PointwiseOracle oracle(model, kOut);
  std::mt19937 rng(34);
  std::uniform_real_distribution<double> unit(0, 1);
  int contained = 0, failed = 0;
  auto check = [&](const PlatformPose& x) {
    if (!zone.Contains(x)) return;
    ++contained;
    if (!oracle.Holds(ConstraintLevel::kS3, x, CentreSign(model, x.z_m))) {
      if (++failed <= 5) {
        ADD_FAILURE() << "the zone contains alpha " << RadToDeg(x.alpha_rad) << " deg, beta "
                      << RadToDeg(x.beta_rad) << " deg, z " << x.z_m << " m, which fails S3";
      }
    }
  };
  const std::vector<double>& slices = zone.slice_z_m();
  for (const ZoneSolid& zs : zone.solids()) {
    const ConvexSolid& s = zs.solid;
    std::vector<double> heaves;
    for (size_t k = 0; k < slices.size(); ++k) {
      heaves.push_back(slices[k]);
      if (k + 1 < slices.size()) heaves.push_back(0.5 * (slices[k] + slices[k + 1]));
    }
    for (int i = 0; i < 8; ++i) heaves.push_back(s.z_min_m + unit(rng) * s.height_m());
    heaves.push_back(s.z_min_m);
    heaves.push_back(s.z_max_m);
    for (double z : heaves) {
      for (int j = 0; j < 64; ++j) check(EdgePose(s, z, 2 * kPi * j / 64, 0.999));
    }
    for (int i = 0; i < 300; ++i) {
      check(EdgePose(s, s.z_min_m + unit(rng) * s.height_m(), 2 * kPi * unit(rng), 0.98 + 0.02 * unit(rng)));
    }
  }
  for (size_t k = 0; k < slices.size(); ++k) {
    const double r = zone.slice_radius_rad()[k] * 0.999;
    for (int j = 0; j < 64; ++j) {
      const double w = 2 * kPi * j / 64;
      const PlatformPose x{r * std::cos(w), r * std::sin(w), slices[k]};
      EXPECT_TRUE(zone.Contains(x));
      check(x);
    }
  }
  EXPECT_EQ(failed, 0);
  EXPECT_GT(contained, 5 * 33 * 64);
}

/// The squared metric distance from p to the nearest of `points`.
double BruteForce(const SafeZone& zone, const std::vector<PlatformPose>& points, const PlatformPose& p) {
  double best = HUGE_VAL;
  for (const PlatformPose& q : points) best = std::min(best, zone.MetricDistance(p, q));
  return best;
}

/// Points of each solid: its lateral boundary at 41 heaves in 720 directions and its caps on 40 rings.
std::vector<PlatformPose> DenseSolidPoints(const SafeZone& zone) {
  std::vector<PlatformPose> points;
  for (const ZoneSolid& zs : zone.solids()) {
    const ConvexSolid& s = zs.solid;
    for (int i = 0; i <= 40; ++i) {
      const double z = s.z_min_m + s.height_m() * i / 40;
      for (int j = 0; j < 720; ++j) points.push_back(EdgePose(s, z, 2 * kPi * j / 720, 1));
    }
    for (double z : {s.z_min_m, s.z_max_m}) {
      for (int ring = 0; ring < 40; ++ring) {
        for (int j = 0; j < 180; ++j) points.push_back(EdgePose(s, z, 2 * kPi * j / 180, ring / 40.0));
      }
    }
  }
  return points;
}

void CheckNearest(const SafeZone& zone, const std::vector<PlatformPose>& dense, std::mt19937* rng,
                  double tilt_rad, double z_lo, double z_hi, int queries) {
  std::uniform_real_distribution<double> unit(0, 1);
  int outside = 0;
  for (int i = 0; i < queries; ++i) {
    const PlatformPose p{tilt_rad * (2 * unit(*rng) - 1), tilt_rad * (2 * unit(*rng) - 1),
                         z_lo + (z_hi - z_lo) * unit(*rng)};
    double d = -1;
    const PlatformPose q = zone.Nearest(p, &d);
    ASSERT_TRUE(zone.Contains(q)) << "Nearest(" << p.alpha_rad << ", " << p.beta_rad << ", " << p.z_m << ")";
    EXPECT_NEAR(d, zone.MetricDistance(p, q), 1e-12);
    EXPECT_EQ(zone.Distance(p), d);
    if (zone.Contains(p)) {
      EXPECT_EQ(d, 0);
      EXPECT_TRUE(q.alpha_rad == p.alpha_rad && q.beta_rad == p.beta_rad && q.z_m == p.z_m);
      continue;
    }
    ++outside;
    EXPECT_GT(d, 0);
    const double brute = BruteForce(zone, dense, p);
    EXPECT_LE(d, brute + 1e-9) << "Nearest of (" << p.alpha_rad << ", " << p.beta_rad << ", " << p.z_m
                               << ") is " << d << " away, a dense sample " << brute;
  }
  EXPECT_GT(outside, queries / 4);
}

TEST(SafeZone, NearestIsContainedTheIdentityInsideAndNoFartherThanDenseSampling) {
  const SafeZone zone = SafeZone::Load(Fixture());
  const std::vector<PlatformPose> dense = DenseSolidPoints(zone);
  std::mt19937 rng(7);
  CheckNearest(zone, dense, &rng, DegToRad(40), 0.4, 1.2, 300);
}

/// Solids of every kind built in memory, far from round: a tilted cylinder whose axis drifts 10 deg over
/// 0.1 m, a thin rotated ellipse, a teardrop prism of 360 vertices (its sector's edge is far from the
/// nearest one), under a heave scale that makes heave and tilt trade.
TEST(SafeZone, NearestOnSyntheticSolidsOfEveryKindMatchesDenseSampling) {
  std::vector<ZoneSolid> solids;
  ConvexSolid tilted;
  tilted.kind = SolidKind::kTiltedCylinder;
  tilted.z_min_m = 0.5;
  tilted.z_max_m = 0.6;
  tilted.radius_rad = DegToRad(5);
  tilted.axis_lo_rad = {DegToRad(-5), DegToRad(2)};
  tilted.axis_hi_rad = {DegToRad(5), DegToRad(-3)};
  solids.push_back({tilted, "tilted"});
  ConvexSolid ellipse;
  ellipse.kind = SolidKind::kEllipticCylinder;
  ellipse.z_min_m = 0.7;
  ellipse.z_max_m = 0.72;
  ellipse.ellipse = {DegToRad(12), DegToRad(1.5), DegToRad(30)};
  solids.push_back({ellipse, "ellipse"});
  ConvexSolid prism;
  prism.kind = SolidKind::kConvexPrism;
  prism.z_min_m = 0.8;
  prism.z_max_m = 0.9;
  {
    // The hull of a disk of 3 deg and the point (15 deg, 0).
    const double rho = DegToRad(3), dist = DegToRad(15), phi = std::acos(rho / dist);
    for (int k = 0; k < 360; ++k) {
      double w = 2 * kPi * k / 360;
      if (w > kPi) w -= 2 * kPi;
      SliceRadius v;
      if (std::abs(w) >= phi) {
        v.radius_rad = rho;
      } else {
        const Eigen::Vector2d p(dist, 0), t(rho * std::cos(phi), std::copysign(rho * std::sin(phi), w)),
            u(std::cos(w), std::sin(w));
        const Eigen::Vector2d pt = t - p;
        v.radius_rad = (p.x() * pt.y() - p.y() * pt.x()) / (u.x() * pt.y() - u.y() * pt.x());
      }
      prism.polygon.push_back(v);
    }
  }
  solids.push_back({prism, "prism"});
  for (double scale : {0.05, 0.55, 5.0}) {
    SCOPED_TRACE(scale);
    const SafeZone zone(solids, {}, {}, scale);
    const std::vector<PlatformPose> dense = DenseSolidPoints(zone);
    std::mt19937 rng(11);
    for (const ZoneSolid& zs : solids) {
      SCOPED_TRACE(zs.source);
      // Queries about this solid (the others farther, mostly).
      const SafeZone one({zs}, {}, {}, scale);
      const std::vector<PlatformPose> one_dense = DenseSolidPoints(one);
      CheckNearest(one, one_dense, &rng, DegToRad(25), zs.solid.z_min_m - 0.05, zs.solid.z_max_m + 0.05, 200);
    }
    CheckNearest(zone, dense, &rng, DegToRad(25), 0.45, 0.95, 200);
  }
}

/// A copy of the fixture in a fresh folder, `edit` applied to its parsed `file` (written back as JSON).
std::string EditedCopy(const std::string& name, const std::string& file,
                       const std::function<void(nlohmann::json*)>& edit) {
  const fs::path dir = fs::temp_directory_path() / ("swz_safe_zone_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* f : {"summary.json", "slices.csv", "boundary_summary.json"})
    fs::copy_file(fs::path(Fixture()) / f, dir / f);
  if (!file.empty()) {
    std::ifstream in(dir / file);
    nlohmann::json j = nlohmann::json::parse(in);
    edit(&j);
    std::ofstream(dir / file) << j.dump(2) << "\n";
  }
  return dir.string();
}

/// Where a containment test's rounding could exceed the read-back's shrink (a thin cylinder far from
/// the origin: the centre's offset cancels in x - c; a very flat ellipse; a prism with r_out far above
/// r_in), SafeZone claims only what it can tell surely: nothing of the thin cylinder, the ellipse's and
/// the prism's inscribed disks. Solids edited into the fixture's boundary summary (the loader does not
/// prove solids again: it trusts the files' proofs), the same solid a little less degenerate as control.
TEST(SafeZone, ClaimsNothingWhereItsOwnRoundingCouldDecide) {
  auto zone_with = [](const std::string& name, int index, const std::function<void(nlohmann::json*)>& edit) {
    return SafeZone::Load(EditedCopy(name, "boundary_summary.json", [&](nlohmann::json* j) {
      edit(&(*j)["solids"][static_cast<size_t>(index)]);
    }));
  };
  // Poses beyond every solid of the fixture (its largest reach is the prism's 25.8 deg) and between its
  // slices, so only the edited solid can hold them.
  const double z = 0.825;
  auto thin_cylinder = [](double radius_deg) {
    return [radius_deg](nlohmann::json* t) {
      (*t)["axis_at_z_min_deg"] = {30.0, 0.0};
      (*t)["axis_at_z_max_deg"] = {30.0, 0.0};
      (*t)["radius_deg"] = radius_deg;
    };
  };
  // On the axis 30 deg off the origin: radius 0.1 deg is a spread of 600, trusted; 0.01 deg: 6000, not.
  EXPECT_TRUE(zone_with("thin_ok", 1, thin_cylinder(0.1)).Contains({DegToRad(30), 0, z}));
  EXPECT_FALSE(zone_with("thin", 1, thin_cylinder(0.01)).Contains({DegToRad(30), 0, z}));
  auto flat_ellipse = [](double b_deg) {
    return [b_deg](nlohmann::json* e) {
      (*e)["a_deg"] = 30.0;
      (*e)["b_deg"] = b_deg;
    };
  };
  // On the long axis at 28 deg: inside the ellipse, far outside its inscribed disk.
  EXPECT_TRUE(zone_with("flat_ok", 2, flat_ellipse(0.1)).Contains({DegToRad(28), 0, z}));  // spread 300
  EXPECT_FALSE(zone_with("flat", 2, flat_ellipse(0.01)).Contains({DegToRad(28), 0, z}));   // 3000
  auto spiky_prism = [](double others_deg) {
    return [others_deg](nlohmann::json* p) {
      std::vector<double> r(32, others_deg);
      r[0] = 40;
      (*p)["vertex_radius_deg"] = r;
    };
  };
  // Towards the 40-deg spike at 28 deg: inside the prism. Other vertices at 1 deg: r_in about 0.2 deg
  // (the spike's edges), a spread of 200; at 0.01 deg: r_in about 0.002 deg, 20000.
  EXPECT_TRUE(zone_with("spike_ok", 3, spiky_prism(1)).Contains({DegToRad(28), 0, z}));
  EXPECT_FALSE(zone_with("spike", 3, spiky_prism(0.01)).Contains({DegToRad(28), 0, z}));
}

TEST(SafeZone, BadFoldersGiveOneLineErrorsNamingTheFile) {
  using test::ThrowsInputError;
  auto load = [](const std::string& dir, const SafeZoneOptions& options = {}) {
    return [dir, options] { SafeZone::Load(dir, options); };
  };
  EXPECT_TRUE(
      ThrowsInputError(load("/nonexistent/results"), "/nonexistent/results/summary.json: cannot read"));
  EXPECT_TRUE(ThrowsInputError(
      load(EditedCopy("incomplete", "summary.json", [](nlohmann::json* j) { (*j)["complete"] = false; })),
      "summary.json: the run is not complete"));
  {
    const std::string dir = EditedCopy("table", "", nullptr);
    std::ofstream(dir + "/slices.csv", std::ios::app) << "1.050000,1,1,1\n";
    EXPECT_TRUE(ThrowsInputError(load(dir), "slices.csv: not the table of .*summary.json"));
  }
  const RobotModel edited = LoadRobotModel(test::SourcePath("tests/data/3rrs_iztech_edited.urdf"));
  SafeZoneOptions other;
  other.robot = &edited;
  EXPECT_TRUE(
      ThrowsInputError(load(Fixture(), other), "summary.json: the run is not of .*3rrs_iztech_edited"));
  SafeZoneOptions in;
  in.branch = "in";
  EXPECT_TRUE(ThrowsInputError(load(Fixture(), in), "summary.json: the run is of branch 'out', not 'in'"));
  EXPECT_TRUE(
      ThrowsInputError(load(EditedCopy("boundary_robot", "boundary_summary.json",
                                       [](nlohmann::json* j) { (*j)["urdf_fnv1a64"] = "0123456789abcdef"; })),
                       "boundary_summary.json: not of the run of .*summary.json: its robot's URDF differs"));
  EXPECT_TRUE(ThrowsInputError(load(EditedCopy("boundary_mode", "boundary_summary.json",
                                               [](nlohmann::json* j) { (*j)["working_mode"] = "in"; })),
                               "boundary_summary.json: .*its working mode is 'in'"));
  EXPECT_TRUE(
      ThrowsInputError(load(EditedCopy("boundary_solid", "boundary_summary.json",
                                       [](nlohmann::json* j) { (*j)["solids"][1].erase("radius_deg"); })),
                       "boundary_summary.json: solids\\[1\\]: 'radius_deg' must be a finite number"));
  SafeZoneOptions margins;
  margins.clearance_margin_m = 0.005;
  EXPECT_TRUE(ThrowsInputError(load(Fixture(), margins), "summary.json: the run was proven with margins"));
  EXPECT_TRUE(ThrowsInputError(load(EditedCopy("rays", "summary.json",
                                               [](nlohmann::json* j) {
                                                 (*j)["certified"] = false;
                                                 (*j)["method"] = "rays";
                                               })),
                               "summary.json: the run's method 'rays' is not certified"));
  EXPECT_TRUE(
      ThrowsInputError(load(EditedCopy("no_limits", "summary.json",
                                       [](nlohmann::json* j) { (*j)["s3_constraints"] = "interference"; })),
                       "summary.json: .*without joint limits"));
  {
    const std::string dir = EditedCopy(
        "no_solid", "summary.json", [](nlohmann::json* j) { (*j)["cylinders"]["largest_volume"] = nullptr; });
    fs::remove(dir + "/boundary_summary.json");
    EXPECT_TRUE(ThrowsInputError(load(dir), "summary.json: no proven solid"));
    // Without the boundary, but with the cylinder: a zone of one solid.
    const std::string cyl = EditedCopy("cylinder_only", "", nullptr);
    fs::remove(cyl + "/boundary_summary.json");
    EXPECT_EQ(SafeZone::Load(cyl).solids().size(), 1u);
  }
}

}  // namespace
}  // namespace swz
