// SPDX-License-Identifier: BSD-3-Clause
// The tolerance contract over the design space (issue 38), not only the paper's robot: designs drawn
// from robots/sweep_lhs200.json's ranges (each range's extremes, random designs, and the issue's
// a = 0.25 m) in random working modes. For every slice: each bracket is at most the tolerance or its
// limit is a documented cap (IsCappedLimit); every witness fails under the pointwise oracle; sampled poses
// of every disk (uniform and in its outer ring) hold; a slice searched alone and in a block give brackets
// that overlap; and every row reads back from the resume state (SliceStateLine, ParseSliceStates under
// the run's bracket), as swz run --resume reads it. The long version: tools/design_space_audit.sh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/run/run_state.h"
#include "search/pointwise_oracle.h"
#include "search/prover_searches.h"
#include "search/slice_levels.h"
#include "swz/angles.h"
#include "swz/design_variation.h"
#include "swz/slice_search.h"
#include "swz/swz_run.h"
#include "test_robots.h"

namespace swz {
namespace {

struct Range {
  double lo, hi;
};

struct Design {
  double a_m, b_m, l_m, r_m;
  WorkingMode mode;
  std::string Name() const {
    char buf[160];
    std::snprintf(buf, sizeof buf, "a %.4f b %.4f l %.4f r %.4f mode %s,%s,%s", a_m, b_m, l_m, r_m,
                  BranchName(mode[0]), BranchName(mode[1]), BranchName(mode[2]));
    return buf;
  }
};

/// The sweep's ranges of a, b, l, r (robots/sweep_lhs200.json), in that order.
std::vector<Range> SweepRanges() {
  std::ifstream in(test::SourcePath("robots/sweep_lhs200.json"));
  const nlohmann::json spec = nlohmann::json::parse(in);
  std::vector<Range> ranges;
  for (const char* key : {"a_m", "b_m", "l_m", "r_m"}) {
    const auto& r = spec.at("parameters").at(key).at("range");
    ranges.push_back({r.at(0).get<double>(), r.at(1).get<double>()});
  }
  return ranges;
}

/// The designs: the issue's a = 0.25 m (the paper's b, l, r), each range's ends with the others at
/// their middles, then `random` uniform draws; working modes at random (the first, out).
std::vector<Design> Designs(int random, unsigned seed) {
  const std::vector<Range> ranges = SweepRanges();
  const std::vector<WorkingMode> modes = test::AllWorkingModes();
  std::mt19937 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, modes.size() - 1);
  std::vector<Design> designs = {{0.25, 0.55, 0.70, 0.775, modes[0]}};
  auto at = [&](const std::vector<double>& v) { return Design{v[0], v[1], v[2], v[3], modes[pick(rng)]}; };
  std::vector<double> mid;
  for (const Range& r : ranges) mid.push_back(0.5 * (r.lo + r.hi));
  for (size_t p = 0; p < ranges.size(); ++p) {
    for (double end : {ranges[p].lo, ranges[p].hi}) {
      std::vector<double> v = mid;
      v[p] = end;
      designs.push_back(at(v));
    }
  }
  std::uniform_real_distribution<double> unit(0, 1);
  for (int k = 0; k < random; ++k) {
    std::vector<double> v;
    for (const Range& r : ranges) v.push_back(r.lo + (r.hi - r.lo) * unit(rng));
    designs.push_back(at(v));
  }
  return designs;
}

/// What the audit saw over all designs.
struct Tally {
  double worst_bracket_rad = 0;  // over brackets that are not capped
  int slices = 0, capped = 0, designs = 0, skipped = 0;
};

/// Checks one slice's result (see the file comment); `ring` poses per level in the outer ring of one
/// tolerance and as many uniform over the disk.
void AuditSlice(const SliceSearchOptions& options, const SliceResult& s, PointwiseOracle* oracle,
                std::mt19937* rng, int poses, const std::string& where, Tally* tally) {
  ++tally->slices;
  if (!s.centre_reachable) return;
  const double sign = s.s2_at_centre > 0 ? 1 : -1;
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<ConstraintLevel> levels = {ConstraintLevel::kS1, ConstraintLevel::kS2};
  if (options.include_s3) levels.push_back(ConstraintLevel::kS3);
  for (ConstraintLevel level : levels) {
    const SliceRadius& r = test::RadiusAt(s, level);
    const std::string at = where + " z " + std::to_string(s.z_m) + " level " +
                           std::to_string(static_cast<int>(level)) + " limit " + LimitKindName(r.limit);
    EXPECT_GE(r.upper_rad, r.radius_rad) << at;
    const double width = r.upper_rad - r.radius_rad;
    if (IsCappedLimit(r.limit)) {
      ++tally->capped;
    } else {
      EXPECT_LE(width, options.tolerance_rad) << "bracket " << RadToDeg(width) << " deg: " << at;
      tally->worst_bracket_rad = std::max(tally->worst_bracket_rad, width);
    }
    const bool has_witness = r.limit != LimitKind::kNone && r.limit != LimitKind::kCentreUnreachable &&
                             r.limit != LimitKind::kCentreSingular;
    if (has_witness) {
      EXPECT_FALSE(oracle->Holds(level, r.limiting_pose, sign))
          << "the witness holds: " << at << " alpha " << RadToDeg(r.limiting_pose.alpha_rad) << " beta "
          << RadToDeg(r.limiting_pose.beta_rad);
    }
    for (int k = 0; k < 2 * poses && r.radius_rad > 0; ++k) {
      const double w = 2 * kPi * unit(*rng);
      const double t = k % 2 == 0 ? r.radius_rad * std::sqrt(unit(*rng))
                                  : std::max(0.0, r.radius_rad - options.tolerance_rad * unit(*rng));
      const PlatformPose x{t * std::cos(w), t * std::sin(w), s.z_m};
      EXPECT_TRUE(oracle->Holds(level, x, sign)) << "inside the disk and failing: " << at << " alpha "
                                                 << RadToDeg(x.alpha_rad) << " beta " << RadToDeg(x.beta_rad);
      if (::testing::Test::HasFailure()) return;
    }
  }
}

/// Brackets of the same slice from two searches overlap (each holds the true radius), unless capped.
void ExpectOverlap(const SliceResult& a, const SliceResult& b, const std::string& where) {
  for (ConstraintLevel level : {ConstraintLevel::kS1, ConstraintLevel::kS2, ConstraintLevel::kS3}) {
    const SliceRadius &x = test::RadiusAt(a, level), &y = test::RadiusAt(b, level);
    if (IsCappedLimit(x.limit) || IsCappedLimit(y.limit)) continue;
    EXPECT_LE(std::max(x.radius_rad, y.radius_rad), std::min(x.upper_rad, y.upper_rad) + 1e-12)
        << where << " z " << a.z_m << " level " << static_cast<int>(level) << ": [" << RadToDeg(x.radius_rad)
        << ", " << RadToDeg(x.upper_rad) << "] alone against [" << RadToDeg(y.radius_rad) << ", "
        << RadToDeg(y.upper_rad) << "] in its block";
  }
}

/// Audits `designs`: per design a block of `slices` slices 0.5 mm apart at a random heave of its assembly
/// interval, searched together (SearchBlock) and one by one (SearchSlice).
Tally AuditDesigns(const std::vector<Design>& designs, int slices, int poses, bool with_s3, unsigned seed) {
  const RobotModel base = test::IzmirFromUrdf();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  Tally tally;
  for (const Design& d : designs) {
    DesignParameters p;
    p.platform_radius_m = d.a_m;
    p.base_radius_m = d.b_m;
    p.active_length_m = d.l_m;
    p.passive_length_m = d.r_m;
    const VariedDesign varied = VaryDesign(base, p, d.mode);
    const auto interval = varied.model ? AssemblyInterval(*varied.model) : std::nullopt;
    if (!interval) {
      ++tally.skipped;
      continue;
    }
    ++tally.designs;
    const RobotModel& model = *varied.model;
    SliceSearchOptions options;
    options.mode = d.mode;
    options.include_s3 = with_s3;
    const double step_m = 5e-4;
    const double span_m = step_m * (slices - 1);
    const double z0 =
        interval->first + unit(rng) * std::max(0.0, interval->second - interval->first - span_m);
    // The heave grid of a run from z0 (so the state reader checks the slices against it).
    const std::vector<double> grid = HeaveGrid(z0, z0 + span_m, step_m);
    const PlatformSpeedTable speeds(model);
    PoseEvaluator evaluator(model, PoseCheckOptionsFor(options), &speeds);
    const std::vector<SliceResult> block = SearchBlock(evaluator, grid, options);
    PointwiseOracle oracle(model, d.mode);
    const std::string run_id = cli::RunIdentity({{"design", d.Name()}});
    std::string state;
    for (size_t k = 0; k < grid.size(); ++k) {
      const SliceResult alone = SearchSlice(evaluator, grid[k], options);
      AuditSlice(options, block[k], &oracle, &rng, poses, d.Name() + " (block)", &tally);
      AuditSlice(options, alone, &oracle, &rng, poses, d.Name() + " (alone)", &tally);
      ExpectOverlap(alone, block[k], d.Name());
      state += cli::SliceStateLine(k, block[k], run_id) + "\n" + cli::SliceStateLine(k, alone, run_id) + "\n";
      if (::testing::Test::HasFailure()) return tally;
    }
    // Every row the search wrote reads back under the run's bracket (swz run --resume's check). The
    // block's and the lone search's rows alternate per index, so read them as two runs.
    std::istringstream lines(state);
    std::string line, first, second;
    for (int n = 0; std::getline(lines, line); ++n) (n % 2 == 0 ? first : second) += line + "\n";
    for (const std::string* text : {&first, &second}) {
      std::istringstream in(*text);
      EXPECT_NO_THROW(
          cli::ParseSliceStates(in, "state.jsonl", cli::SliceStateRules{grid, run_id, options.tolerance_rad}))
          << d.Name();
    }
  }
  return tally;
}

/// An environment variable's integer value, or `fallback` when unset (the long run sets them).
int EnvInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? std::atoi(v) : fallback;
}

TEST(DesignSpace, EveryBracketWithinTheToleranceOrCappedAndEveryRowResumes) {
  // The short version (ctest); tools/design_space_audit.sh sets SWZ_DESIGN_SPACE_RANDOM, _SLICES,
  // _SEED for the long one.
  const unsigned seed = static_cast<unsigned>(EnvInt("SWZ_DESIGN_SPACE_SEED", 38));
#if defined(SWZ_SANITIZED)
  const std::vector<Design> designs = Designs(0, seed);
  const std::vector<Design> some(designs.begin(), designs.begin() + 3);
  const Tally t = AuditDesigns(some, 2, 10, false, seed);
#else
  const Tally t = AuditDesigns(Designs(EnvInt("SWZ_DESIGN_SPACE_RANDOM", 10), seed),
                               EnvInt("SWZ_DESIGN_SPACE_SLICES", 4), 40, true, seed);
#endif
  std::printf("designs %d (skipped %d), slices %d, capped radii %d, worst bracket %.6f deg\n", t.designs,
              t.skipped, t.slices, t.capped, RadToDeg(t.worst_bracket_rad));
  EXPECT_GT(t.designs, 0);
}

// The issue's reproducers: the a = 0.25 m design's S1 at z = 0 (a 35.8 deg bracket, leg_folded) and at
// z = 0.06 m (its witness (180, 0) alone; 119-126 deg in a block) now end at the parametrisation
// boundary's nearest point, (90, 90) deg, proven to within the tolerance of it, alone and in a block.
TEST(DesignSpace, IssueReproducersEndAtTheParametrisationBoundary) {
  DesignParameters p;
  p.platform_radius_m = 0.25;
  const VariedDesign varied = VaryDesign(test::IzmirFromUrdf(), p);
  ASSERT_TRUE(varied.model);
  SliceSearchOptions options;
  options.include_s3 = false;
  const PlatformSpeedTable speeds(*varied.model);
  PoseEvaluator evaluator(*varied.model, PoseCheckOptionsFor(options), &speeds);
  const double cut_rad = kPi / std::sqrt(2.0);
  const std::vector<double> block_z = {0.0595, 0.06, 0.0605};
  std::vector<SliceResult> results = SearchBlock(evaluator, block_z, options);
  for (double z : {0.0, 0.06}) results.push_back(SearchSlice(evaluator, z, options));
  for (const SliceResult& s : results) {
    EXPECT_EQ(s.s1.limit, LimitKind::kParasitic) << s.z_m;
    EXPECT_NEAR(s.s1.upper_rad, cut_rad, 1e-12) << s.z_m;
    EXPECT_LE(s.s1.upper_rad - s.s1.radius_rad, options.tolerance_rad) << s.z_m;
    EXPECT_NEAR(RadToDeg(s.s1.limiting_pose.alpha_rad), 90, 1e-12);
    EXPECT_NEAR(RadToDeg(s.s1.limiting_pose.beta_rad), 90, 1e-12);
  }
}

}  // namespace
}  // namespace swz
