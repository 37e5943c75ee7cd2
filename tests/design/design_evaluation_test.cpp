// SPDX-License-Identifier: BSD-3-Clause
// A design's evaluation: its curves are the varied model's slice table, its figures follow from them.
#include "swz/design_evaluation.h"

#include <gtest/gtest.h>

#include <utility>

#include "swz/angles.h"
#include "swz/error.h"
#include "swz/robot_loader.h"
#include "swz/srdf_loader.h"
#include "test_robots.h"

namespace swz {
namespace {

DesignRunOptions Coarse() {
  DesignRunOptions o;
  o.run.z_min_m = 0.3;
  o.run.z_max_m = 1.2;
  o.run.z_step_m = 0.1;
  o.run.threads = 1;
  o.run.slice.angle_step_rad = DegToRad(2);
  o.cylinder_height_m = 0.3;
  return o;
}

TEST(DesignEvaluation, TheBaseDesignIsTheBaseRun) {
  const RobotModel base = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  const DesignRunOptions options = Coarse();
  const DesignEvaluation e = EvaluateDesign(base, DesignParameters{}, options);
  ASSERT_TRUE(e.valid) << e.reason;
  const RunResult run = RunSafeWorkingZone(base, options.run);
  ASSERT_EQ(e.curve.size(), run.slices.size());
  std::vector<double> z, r;
  for (size_t k = 0; k < run.slices.size(); ++k) {
    EXPECT_EQ(e.curve[k].z_m, run.slices[k].z_m);
    EXPECT_EQ(e.curve[k].r_s1_rad, run.slices[k].s1.radius_rad);
    EXPECT_EQ(e.curve[k].r_s2_rad, run.slices[k].s2.radius_rad);
    EXPECT_EQ(e.curve[k].r_s3_rad, run.slices[k].s3.radius_rad);
    EXPECT_EQ(e.curve[k].s3_limit, run.slices[k].s3.limit);
    z.push_back(run.slices[k].z_m);
    r.push_back(run.slices[k].s3.radius_rad);
  }
  ASSERT_TRUE(e.largest_volume && e.for_height);
  EXPECT_EQ(e.largest_volume->radius_rad, LargestVolumeCylinder(z, r)->radius_rad);
  EXPECT_EQ(e.for_height->radius_rad, LargestRadiusForHeight(z, r, 0.3)->radius_rad);
  EXPECT_EQ(e.swz_volume_rad2_m, SwzVolume(z, r));
  EXPECT_GT(e.swz_volume_rad2_m, e.largest_volume->volume_rad2_m());  // the cylinder is inside the SWZ
}

// The design studies' defaults (a bracket of 0.1 deg, a search cap of 60 deg, blocks of 40 mm of heave)
// on a few designs: each row is the run's at those options on any thread count (what swz run with the
// sweep's flags gives), every radius is proven to the bracket, and each bracket overlaps the one swz run's
// defaults (0.01 deg, 8 mm blocks) prove for the same slice: both contain the true radius.
TEST(DesignEvaluation, TheDesignStudyDefaultsAreTheRunAtThoseOptionsAndStayProven) {
  const RobotModel base = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  DesignRunOptions study;
  study.run = DesignStudyRunOptions();
  EXPECT_EQ(study.run.slice.tolerance_rad, kDesignToleranceRad);
  EXPECT_EQ(study.run.slice.max_radius_rad, kDesignMaxRadiusRad);
  EXPECT_EQ(study.run.block_heave_m, kDesignBlockHeaveM);
  EXPECT_TRUE(study.run.slice.s1_s2_to_s3);
  EXPECT_EQ(study.run.slice.cover_sectors, kDesignCoverSectors);
  study.run.z_min_m = 0.5;
  study.run.z_max_m = 1.1;
  study.run.z_step_m = 0.02;  // blocks of 2 slices at 40 mm
  study.run.slice.angle_step_rad = DegToRad(2);
  ASSERT_EQ(BlockSlices(study.run.z_step_m, study.run.block_heave_m), 2u);
  DesignParameters wide, long_legs, small;
  wide.platform_radius_m = 0.62;
  long_legs.active_length_m = 0.8;
  long_legs.passive_length_m = 0.9;
  small.base_radius_m = 0.45;
  small.passive_length_m = 0.65;
  for (const DesignParameters& p : {wide, long_legs, small}) {
    const DesignEvaluation e = EvaluateDesign(base, p, study);
    ASSERT_TRUE(e.valid) << e.reason;
    const VariedDesign varied = VaryDesign(base, p, study.run.slice.mode);
    ASSERT_TRUE(varied.model);
    RunOptions threaded = study.run;
    threaded.threads = 2;
    const RunResult run = RunSafeWorkingZone(*varied.model, threaded);
    RunOptions reference = study.run;  // swz run's defaults at the same grid
    reference.block_heave_m = kBlockHeaveM;
    reference.slice.tolerance_rad = kDefaultToleranceRad;
    reference.slice.max_radius_rad = kPi;
    reference.slice.s1_s2_to_s3 = false;
    reference.slice.cover_sectors = kDefaultCoverSectors;
    const RunResult fine = RunSafeWorkingZone(*varied.model, reference);
    ASSERT_EQ(e.curve.size(), run.slices.size());
    ASSERT_EQ(fine.slices.size(), run.slices.size());
    int slices_differing = 0;
    for (size_t k = 0; k < run.slices.size(); ++k) {
      const SliceResult& s = run.slices[k];
      EXPECT_EQ(e.curve[k].r_s1_rad, s.s1.radius_rad) << k;
      EXPECT_EQ(e.curve[k].r_s2_rad, s.s2.radius_rad) << k;
      EXPECT_EQ(e.curve[k].r_s3_rad, s.s3.radius_rad) << k;
      EXPECT_EQ(e.curve[k].s3_limit, s.s3.limit) << k;
      const SliceRadius* coarse_levels[] = {&s.s1, &s.s2, &s.s3};
      const SliceRadius* fine_levels[] = {&fine.slices[k].s1, &fine.slices[k].s2, &fine.slices[k].s3};
      for (int level = 0; level < 3; ++level) {
        const SliceRadius& c = *coarse_levels[level];
        const SliceRadius& f = *fine_levels[level];
        EXPECT_LE(c.radius_rad, c.upper_rad) << k << " level " << level;
        EXPECT_LE(c.upper_rad, kDesignMaxRadiusRad) << k << " level " << level;
        if (!IsCappedLimit(c.limit)) {
          EXPECT_LE(c.upper_rad - c.radius_rad, kDesignToleranceRad) << k << " level " << level;
        }
        // Both brackets hold the true radius: neither proven radius exceeds the other's witness.
        EXPECT_LE(c.radius_rad, f.upper_rad) << k << " level " << level;
        if (c.limit != LimitKind::kNone) {
          EXPECT_LE(f.radius_rad, c.upper_rad) << k << " level " << level;
        }
        slices_differing += c.radius_rad != f.radius_rad;
      }
    }
    EXPECT_GT(slices_differing, 0);           // the options are in effect
    RunOptions one_slice_blocks = study.run;  // the blocks too: 8 mm is one slice at 20 mm
    one_slice_blocks.block_heave_m = kBlockHeaveM;
    EXPECT_NE(RunSafeWorkingZone(*varied.model, one_slice_blocks).pose_evaluations, run.pose_evaluations);
    // The blocks share the interior's proofs and the bracket is coarser: fewer evaluations.
    EXPECT_LT(e.pose_evaluations, fine.pose_evaluations);
  }
}

// SliceSearchOptions::s1_s2_to_s3 (a design study's default): r_S1 and r_S2 are searched only as far as
// r_S3 needs. On every slice r_S3 is still searched to the bracket (capped exactly when it is without the
// option, and the two brackets overlap), r_S1 and r_S2 stay proven lower bounds of the full search's, each
// at least r_S3, and cut where S1 or S2 reach beyond S3; single-slice blocks (SearchSlice) too.
TEST(DesignEvaluation, SearchingS1AndS2AsFarAsS3NeedsKeepsR_S3AndEveryRadiusProven) {
  const RobotModel base = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  DesignParameters wide, small;
  wide.platform_radius_m = 0.62;
  small.base_radius_m = 0.45;
  small.passive_length_m = 0.65;
  int cut = 0;
  for (const double block_heave_m : {kDesignBlockHeaveM, 0.0}) {
    for (const DesignParameters& p : {DesignParameters{}, wide, small}) {
      const VariedDesign varied = VaryDesign(base, p, DesignStudyRunOptions().slice.mode);
      ASSERT_TRUE(varied.model);
      RunOptions capped = DesignStudyRunOptions();
      capped.z_min_m = 0.3;
      capped.z_max_m = 1.2;
      capped.z_step_m = 0.02;
      capped.block_heave_m = block_heave_m;
      capped.slice.angle_step_rad = DegToRad(2);
      RunOptions full = capped;
      full.slice.s1_s2_to_s3 = false;
      const RunResult a = RunSafeWorkingZone(*varied.model, capped);
      const RunResult b = RunSafeWorkingZone(*varied.model, full);
      ASSERT_EQ(a.slices.size(), b.slices.size());
      const double tol = capped.slice.tolerance_rad;
      for (size_t k = 0; k < a.slices.size(); ++k) {
        const SliceResult &s = a.slices[k], &f = b.slices[k];
        ASSERT_EQ(s.centre_reachable, f.centre_reachable) << k;
        EXPECT_EQ(IsCappedLimit(s.s3.limit), IsCappedLimit(f.s3.limit))
            << k << " " << LimitKindName(s.s3.limit);
        EXPECT_LE(s.s3.radius_rad, f.s3.upper_rad) << k;
        EXPECT_LE(f.s3.radius_rad, s.s3.upper_rad) << k;
        EXPECT_NEAR(s.s3.radius_rad, f.s3.radius_rad, tol) << k;
        const SliceRadius* levels[] = {&s.s1, &s.s2};
        const SliceRadius* full_levels[] = {&f.s1, &f.s2};
        for (int level = 0; level < 2; ++level) {
          const SliceRadius &c = *levels[level], &g = *full_levels[level];
          EXPECT_GE(c.radius_rad, s.s3.radius_rad) << k << " level " << level;
          EXPECT_LE(c.radius_rad, g.upper_rad) << k << " level " << level;  // a proven lower bound
          if (c.limit != LimitKind::kNone) {
            EXPECT_LE(g.radius_rad, c.upper_rad) << k << " level " << level;
          } else {
            EXPECT_EQ(c.radius_rad, c.upper_rad) << k << " level " << level;
          }
          cut += c.radius_rad < g.radius_rad - tol;
        }
      }
      EXPECT_LT(a.pose_evaluations, b.pose_evaluations);
    }
  }
  EXPECT_GT(cut, 0);  // the option is in effect
}

// SliceSearchOptions::cover_sectors (8 in design studies, 32 in swz run): the cover starts from that many
// sectors and is refined from there. Another count is another search (other cells, other evaluations), and
// every radius stays proven: on each slice and level both brackets hold the true radius, each within the
// tolerance unless capped. Counts outside [4, 256] are refused, naming the option.
TEST(DesignEvaluation, TheCoverSectorsAreAnotherSearchAndEveryRadiusStaysProven) {
  const RobotModel model = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  RunOptions eight = DesignStudyRunOptions();
  eight.z_min_m = 0.6;
  eight.z_max_m = 0.9;
  eight.z_step_m = 0.02;
  eight.slice.angle_step_rad = DegToRad(2);
  ASSERT_EQ(eight.slice.cover_sectors, 8);
  RunOptions standard = eight;
  standard.slice.cover_sectors = kDefaultCoverSectors;
  const RunResult a = RunSafeWorkingZone(model, eight), b = RunSafeWorkingZone(model, standard);
  EXPECT_NE(a.pose_evaluations, b.pose_evaluations);  // the option reaches the cover
  ASSERT_EQ(a.slices.size(), b.slices.size());
  for (size_t k = 0; k < a.slices.size(); ++k) {
    const SliceRadius* x[] = {&a.slices[k].s1, &a.slices[k].s2, &a.slices[k].s3};
    const SliceRadius* y[] = {&b.slices[k].s1, &b.slices[k].s2, &b.slices[k].s3};
    for (int level = 0; level < 3; ++level) {
      for (const auto& [c, f] : {std::pair{x[level], y[level]}, std::pair{y[level], x[level]}}) {
        EXPECT_LE(c->radius_rad, c->upper_rad) << k << " level " << level;
        if (!IsCappedLimit(c->limit)) {
          EXPECT_LE(c->upper_rad - c->radius_rad, kDesignToleranceRad) << k << " level " << level;
        }
        if (f->limit != LimitKind::kNone) {
          EXPECT_LE(c->radius_rad, f->upper_rad) << k << " level " << level;
        }
      }
    }
  }
  for (int sectors : {3, 257}) {
    SliceSearchOptions bad = eight.slice;
    bad.cover_sectors = sectors;
    try {
      ValidateSliceOptions(bad);
      ADD_FAILURE() << sectors << " sectors accepted";
    } catch (const OptionValueError& e) {
      EXPECT_EQ(e.quantity(), kQuantityCoverSectors) << e.what();
    }
  }
}

TEST(DesignEvaluation, ZMaxFollowsEachDesignsReach) {
  const RobotModel base = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  DesignRunOptions options = Coarse();
  options.z_max_is_reach = true;
  DesignParameters p;
  p.active_length_m = 0.6;
  const DesignEvaluation e = EvaluateDesign(base, p, options);
  ASSERT_TRUE(e.valid) << e.reason;
  EXPECT_NEAR(e.curve.back().z_m, 1.3, 1e-9);  // 0.3 + 10 steps of 0.1 <= l + r = 1.375
}

TEST(DesignEvaluation, AnUnassemblableDesignIsARowWithAReason) {
  const RobotModel base = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  DesignRunOptions options = Coarse();
  options.run.z_min_m = 1.6;  // above l + r = 1.475 m: no slice can be assembled
  options.run.z_max_m = 1.8;
  const DesignEvaluation e = EvaluateDesign(base, DesignParameters{}, options);
  EXPECT_FALSE(e.valid);
  EXPECT_NE(e.reason.find("no slice"), std::string::npos) << e.reason;
  EXPECT_EQ(e.curve.size(), 3u);
  DesignParameters bad;
  bad.passive_length_m = 0;
  const DesignEvaluation f = EvaluateDesign(base, bad, Coarse());
  EXPECT_FALSE(f.valid);
  EXPECT_TRUE(f.curve.empty());
}

TEST(DesignEvaluation, SwzVolumeIsTheTrapezoidIntegralOfTheDiskArea) {
  EXPECT_NEAR(SwzVolume({0.1, 0.2, 0.4}, {0.5, 0.5, 0.5}), kPi * 0.25 * 0.3, 1e-15);
  // Linear r: the trapezoid rule on r^2 over one step.
  EXPECT_NEAR(SwzVolume({0, 1}, {0, 1}), kPi * 0.5, 1e-15);
  EXPECT_EQ(SwzVolume({0.5}, {0.3}), 0);
}

TEST(DesignEvaluation, ParetoFrontKeepsTheNonDominated) {
  //            0    1    2    3    4    5 (ineligible, would dominate all)
  const std::vector<double> radius = {1.0, 2.0, 2.0, 0.5, 3.0, 9.0};
  const std::vector<double> height = {3.0, 2.0, 1.0, 3.0, 0.5, 9.0};
  const std::vector<bool> eligible = {true, true, true, true, true, false};
  const std::vector<bool> front = ParetoFront(radius, height, eligible);
  EXPECT_EQ(front, (std::vector<bool>{true, true, false, false, true, false}));
  // Equal points do not dominate each other.
  EXPECT_EQ(ParetoFront({1, 1}, {1, 1}, {true, true}), (std::vector<bool>{true, true}));
}

}  // namespace
}  // namespace swz
