// SPDX-License-Identifier: BSD-3-Clause
// The cover's cells tile every slice's disk: a block's slices searched together (SearchBlock), with cells
// shared over ranges of heave and scaled in tilt with it, settle cells that at each slice and level are
// proven, beyond the goal or unproven (search_methods.h, SetCoverObserver). Every pose of tilt up to the
// slice's reported radius lies in a proven cell of that slice: random poses, half of them in the rim one
// tolerance wide, and the poses one ulp past each proven cell's edges (a gap left by the rounding of a
// scaled radius would show there). No unproven cell starts inside the radius.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "search/prover_searches.h"
#include "search/search_methods.h"
#include "slice_levels.h"
#include "swz/angles.h"
#include "swz/kinematics.h"
#include "swz/robot_loader.h"
#include "swz/slice_search.h"
#include "test_robots.h"

namespace swz {
namespace {

using search::CoverCell;
using search::CoverVerdict;
using test::RadiusAt;

constexpr int kSectors = 32;  // the cover's first sectors: each cell lies in one

/// The proven cells of one slice and level, by sector.
class ProvenCells {
 public:
  void Add(const CoverCell& c) {
    const double mid = 0.5 * (c.w0 + c.w1);
    sectors_[static_cast<size_t>(std::clamp(static_cast<int>(mid / (2 * kPi / kSectors)), 0, kSectors - 1))]
        .push_back(c);
  }
  /// Whether a proven cell of the sector of w or a neighbouring one holds (t, w).
  bool ContainsNear(double t, double w) const {
    const int s = static_cast<int>(w / (2 * kPi / kSectors));
    for (int d : {0, -1, 1}) {
      const int k = ((s + d) % kSectors + kSectors) % kSectors;
      for (const CoverCell& c : sectors_[static_cast<size_t>(k)]) {
        if (c.t0 <= t && t <= c.t1 && c.w0 <= w && w <= c.w1) return true;
      }
    }
    return false;
  }
  const std::array<std::vector<CoverCell>, kSectors>& sectors() const { return sectors_; }

 private:
  std::array<std::vector<CoverCell>, kSectors> sectors_;
};

struct Counts {
  long long queries = 0, proven_cells = 0, shared_slices = 0;
};

void CheckBlock(const RobotModel& model, const char* branch, double z_min_m, int n, Counts* counts) {
  SliceSearchOptions options;
  options.mode = ParseWorkingMode(branch);
  const PlatformSpeedTable speeds(model);
  PoseEvaluator evaluator(model, PoseCheckOptionsFor(options), &speeds);
  std::vector<double> z_m;
  for (int k = 0; k < n; ++k) z_m.push_back(z_min_m + 0.0005 * k);
  std::vector<CoverCell> cells;
  search::SetCoverObserver(&cells);
  const std::vector<SliceResult> results = SearchBlock(evaluator, z_m, options);
  search::SetCoverObserver(nullptr);
  std::map<std::pair<int, double>, ProvenCells> proven;
  std::map<std::pair<int, double>, double> unproven_from;
  for (const CoverCell& c : cells) {
    const auto key = std::pair{static_cast<int>(c.level), c.z_m};
    if (c.verdict == CoverVerdict::kProven) proven[key].Add(c), ++counts->proven_cells;
    if (c.verdict == CoverVerdict::kUnproven) {
      unproven_from.try_emplace(key, HUGE_VAL);
      unproven_from[key] = std::min(unproven_from[key], c.t0);
    }
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  for (const SliceResult& r : results) {
    ASSERT_TRUE(r.centre_reachable);
    for (ConstraintLevel level : {ConstraintLevel::kS1, ConstraintLevel::kS2, ConstraintLevel::kS3}) {
      const SliceRadius& radius = RadiusAt(r, level);
      const double rho = radius.radius_rad;
      const auto key = std::pair{static_cast<int>(level), r.z_m};
      SCOPED_TRACE(::testing::Message() << branch << " z " << r.z_m << " level " << static_cast<int>(level)
                                        << " radius " << RadToDeg(rho) << " deg");
      if (rho <= 0) continue;
      ASSERT_TRUE(proven.count(key));
      const ProvenCells& p = proven.at(key);
      if (unproven_from.count(key)) {
        EXPECT_GE(unproven_from.at(key), rho);
      }
      for (int q = 0; q < 4000; ++q, ++counts->queries) {
        const double w = 2 * kPi * unit(rng);
        const double t = q % 2 == 0 ? rho * std::sqrt(unit(rng)) : rho - options.tolerance_rad * unit(rng);
        ASSERT_TRUE(p.ContainsNear(std::max(0.0, t), w)) << "uncovered t " << t << " w " << w;
      }
      // One ulp past each proven cell's outer and side edges, inside the radius.
      for (const auto& sector : p.sectors()) {
        for (const CoverCell& c : sector) {
          const double wm = 0.5 * (c.w0 + c.w1), tm = 0.5 * (c.t0 + c.t1);
          const double t_out = std::nextafter(c.t1, HUGE_VAL);
          if (t_out < rho) {
            ++counts->queries;
            ASSERT_TRUE(p.ContainsNear(t_out, wm)) << "gap past t1 " << c.t1 << " at w " << wm;
          }
          if (c.t0 > 0 && tm < rho) {
            ++counts->queries;
            ASSERT_TRUE(p.ContainsNear(std::nextafter(c.t0, 0.0), wm)) << "gap below t0 " << c.t0;
          }
          const double w_out = std::nextafter(c.w1, HUGE_VAL);
          if (w_out < 2 * kPi && tm < rho) {
            ++counts->queries;
            ASSERT_TRUE(p.ContainsNear(tm, w_out)) << "gap past w1 " << c.w1 << " at t " << tm;
          }
        }
      }
    }
  }
  // Cells were shared: most slices' proven cells came from cells over several slices (a proven cell
  // reported at n slices in one go shows up with the same direction edges at each).
  std::map<std::array<double, 3>, int> seen;
  for (const CoverCell& c : cells) {
    if (c.verdict == CoverVerdict::kProven) ++seen[{static_cast<double>(c.level), c.w0, c.w1}];
  }
  for (const auto& [edges, times] : seen) counts->shared_slices += times > 1;
}

TEST(CoverTiling, ProvenCellsTileEverySlicesDisk) {
  Counts counts;
  const RobotModel box = LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf"));
  CheckBlock(box, "out", 0.28, 16, &counts);  // r_S1 grows by 7 rad/m: scaled cells
  CheckBlock(box, "out,in,out", 0.5, 16, &counts);
  CheckBlock(box, "out", 0.9, 16, &counts);  // r_S3 by a ball cone
  RecordProperty("queries", static_cast<int>(counts.queries));
  EXPECT_GT(counts.queries, 500000);
  EXPECT_GT(counts.proven_cells, 10000);
  EXPECT_GT(counts.shared_slices, 1000);
}

}  // namespace
}  // namespace swz
