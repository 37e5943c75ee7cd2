// SPDX-License-Identifier: BSD-3-Clause
// The order of the levels (search/level_order.h), on three slices and a search that reports what it is
// given: S1 at every slice; a singular centre stops its slice after S1; S2 starts from S1's result and is
// held to it; a centre failing S3 stops its slice after S2; S3 starts from S2's and is held to it. The
// searches on the paper's robot never find a level wider than the one before (the goldens cannot see the
// holds), so here the search widens every radius it is given.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "search/level_order.h"

namespace swz::search {
namespace {

struct ThreeLevels {
  SliceRadius s1, s2, s3;
};

TEST(LevelOrder, EachLevelFromThePreviousHeldToItAndStoppedByTheCentreChecks) {
  std::vector<ThreeLevels> slices(3);
  std::vector<std::string> searched;
  const auto search = [&](ConstraintLevel level, const std::vector<bool>& in) {
    for (size_t k = 0; k < slices.size(); ++k) {
      if (!in[k]) continue;
      SliceRadius& r = LevelOf(slices[k], level);
      searched.push_back(std::to_string(static_cast<int>(level)) + ":" + std::to_string(k) + " from " +
                         std::to_string(static_cast<int>(r.radius_rad)));
      r.radius_rad = level == ConstraintLevel::kS1 ? 10.0 : r.radius_rad + 5;  // wider than it was given
    }
  };
  // Slice 1's centre is singular; slice 2's fails S3.
  const auto centre_singular = [&](size_t k) {
    if (k != 1) return false;
    slices[k].s2.limit = slices[k].s3.limit = LimitKind::kCentreSingular;
    return true;
  };
  const auto centre_s3 = [&](std::vector<bool>* in) {
    (*in)[2] = false;
    slices[2].s3.limit = LimitKind::kCentreUnreachable;
  };
  SearchLevels(&slices, {true, true, true}, true, search, centre_singular, centre_s3);
  const std::vector<std::string> expected = {"0:0 from 0",  "0:1 from 0",  "0:2 from 0",
                                             "1:0 from 10", "1:2 from 10", "2:0 from 10"};
  EXPECT_EQ(searched, expected);
  EXPECT_EQ(slices[0].s1.radius_rad, 10);
  EXPECT_EQ(slices[0].s2.radius_rad, 10);  // held to r_S1
  EXPECT_EQ(slices[0].s3.radius_rad, 10);  // held to r_S2
  EXPECT_EQ(slices[1].s2.limit, LimitKind::kCentreSingular);
  EXPECT_EQ(slices[1].s2.radius_rad, 0);
  EXPECT_EQ(slices[2].s2.radius_rad, 10);
  EXPECT_EQ(slices[2].s3.limit, LimitKind::kCentreUnreachable);
  EXPECT_EQ(slices[2].s3.radius_rad, 0);

  // Without S3: no S3 centre check, no S3 search.
  std::vector<ThreeLevels> two_levels(1);
  slices.swap(two_levels);
  searched.clear();
  bool centre_checked = false;
  SearchLevels(&slices, {true}, false, search, centre_singular,
               [&](std::vector<bool>*) { centre_checked = true; });
  EXPECT_EQ(searched, (std::vector<std::string>{"0:0 from 0", "1:0 from 10"}));
  EXPECT_FALSE(centre_checked);
}

TEST(LevelOrder, PolygonsHeldVertexByVertex) {
  std::vector<SliceRadius> level(3), previous(3);
  for (int k = 0; k < 3; ++k) {
    level[k].radius_rad = 2.0 * k;
    previous[k].radius_rad = 3.0 - k;
  }
  HoldTo(&level, previous);
  EXPECT_EQ(level[0].radius_rad, 0);
  EXPECT_EQ(level[1].radius_rad, 2);
  EXPECT_EQ(level[2].radius_rad, 1);
}

}  // namespace
}  // namespace swz::search
