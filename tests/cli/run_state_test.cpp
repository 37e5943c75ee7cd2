// The resume state (src/cli/run_state.h): a slice written by SliceStateLine reads back bit for bit, and
// ParseSliceStates refuses what is not a slice of the grid (the fuzzer's findings stay fixed here).
#include "cli/run/run_state.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "swz/error.h"
#include "swz/swz_run.h"

namespace swz::cli {
namespace {

const std::vector<double> kGrid = HeaveGrid(0.3, 1.2, 0.002);

SliceResult Awkward() {
  SliceResult s;
  s.z_m = kGrid[7];
  s.centre_reachable = true;
  s.s2_at_centre = -0.3358792899398809;
  s.s1.radius_rad = 0.1 + 0.2;  // not a short decimal
  s.s1.upper_rad = std::nextafter(s.s1.radius_rad, 1.0);
  s.s1.direction_rad = std::nextafter(3.141592653589793, 0.0);
  s.s1.limiting_pose = {std::numeric_limits<double>::denorm_min(), -0.0, kGrid[7]};
  s.s1.limit = LimitKind::kLegFolded;
  s.s1.limiting_leg = 2;
  s.s2.limit = LimitKind::kGainSign;
  s.s3.limit = LimitKind::kInterference;
  s.s3.limiting_element = "base_link#3/leg1_passive_link, \"quoted\"";
  s.s1_rays = 64;
  s.s3_rays = 2147483647;
  s.pose_evaluations = 1LL << 40;
  s.cross_check.poses = 3;
  CrossCheckDisagreement d;
  d.pose = {1e-300, 2.5, kGrid[7]};
  d.pair = "a/b";
  d.fcl_signed_distance_m = -1.25e-9;
  d.fcl_interferes = true;
  d.contained = true;
  s.cross_check.disagreements = {d};
  return s;
}

std::map<size_t, SliceResult> Parse(const std::string& text) {
  std::istringstream in(text);
  return ParseSliceStates(in, "state.jsonl", kGrid);
}

bool SameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(RunState, ASliceReadsBackBitForBit) {
  const SliceResult s = Awkward();
  const auto read = Parse(SliceStateLine(7, s) + "\n");
  ASSERT_EQ(read.size(), 1u);
  const SliceResult& r = read.at(7);
  EXPECT_TRUE(SameBits(r.z_m, s.z_m));
  EXPECT_TRUE(SameBits(r.s1.radius_rad, s.s1.radius_rad));
  EXPECT_TRUE(SameBits(r.s1.upper_rad, s.s1.upper_rad));
  EXPECT_TRUE(SameBits(r.s1.direction_rad, s.s1.direction_rad));
  EXPECT_TRUE(SameBits(r.s1.limiting_pose.alpha_rad, s.s1.limiting_pose.alpha_rad));
  EXPECT_TRUE(SameBits(r.s1.limiting_pose.beta_rad, -0.0));
  EXPECT_TRUE(SameBits(r.s2_at_centre, s.s2_at_centre));
  EXPECT_EQ(r.s1.limit, LimitKind::kLegFolded);
  EXPECT_EQ(r.s1.limiting_leg, 2);
  EXPECT_EQ(r.s3.limit, LimitKind::kInterference);
  EXPECT_EQ(r.s3.limiting_element, s.s3.limiting_element);
  EXPECT_EQ(r.s3_rays, 2147483647);
  EXPECT_EQ(r.pose_evaluations, 1LL << 40);
  ASSERT_EQ(r.cross_check.disagreements.size(), 1u);
  EXPECT_TRUE(SameBits(r.cross_check.disagreements[0].pose.alpha_rad, 1e-300));
  EXPECT_TRUE(SameBits(r.cross_check.disagreements[0].fcl_signed_distance_m, -1.25e-9));
  EXPECT_TRUE(r.cross_check.disagreements[0].contained);
}

/// The state line of Awkward() with `from` replaced by `to` (once).
std::string Edited(const std::string& from, const std::string& to) {
  std::string line = SliceStateLine(7, Awkward());
  const size_t at = line.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return line.replace(at, from.size(), to);
}

TEST(RunState, RefusesWhatIsNotASliceOfTheGrid) {
  const std::string good = SliceStateLine(7, Awkward());
  for (const std::string& bad : {
           Edited("\"leg\":2", "\"leg\":-1.7777777777777778e+38"),  // fuzzer finding: a float cast to int
           Edited("\"leg\":2", "\"leg\":2.0"),
           Edited("\"leg\":2", "\"leg\":3"),
           Edited("\"s1_rays\":64", "\"s1_rays\":4294967296"),
           Edited("\"s1_rays\":64", "\"s1_rays\":-1"),
           Edited("\"pose_evaluations\":1099511627776", "\"pose_evaluations\":18446744073709551615"),
           Edited("\"radius_rad\":0.30000000000000004", "\"radius_rad\":null"),
           Edited("\"radius_rad\":0.30000000000000004", "\"radius_rad\":-1.0"),
           Edited("\"limit\":\"leg_folded\"", "\"limit\":\"sideways\""),
           Edited("\"index\":7", "\"index\":8"),       // z_m is not grid slice 8
           Edited("\"index\":7", "\"index\":100000"),  // off the grid
           Edited("\"index\":7", "\"index\":-7"),
           Edited("\"centre_reachable\":true", "\"centre_reachable\":1"),
       }) {
    EXPECT_THROW(Parse(bad + "\n" + good + "\n"), InputError) << bad;
  }
  EXPECT_THROW(Parse(good + "\n" + good + "\n"), InputError);                // twice
  EXPECT_THROW(Parse(good.substr(0, 40) + "\n" + good + "\n"), InputError);  // cut short, not last
  EXPECT_EQ(Parse(good + "\n" + good.substr(0, 40)).size(), 1u);             // cut short last line: dropped
  EXPECT_TRUE(Parse("").empty());
}

TEST(RunState, FingerprintsDifferForDifferentContents) {
  EXPECT_EQ(Fnv1a64Hex(""), "cbf29ce484222325");   // the FNV-1a 64 offset basis
  EXPECT_EQ(Fnv1a64Hex("a"), "af63dc4c8601ec8c");  // published test vector
  EXPECT_NE(Fnv1a64Hex("<robot/>"), Fnv1a64Hex("<robot/> "));
  EXPECT_EQ(FileFingerprint(""), "");
  EXPECT_THROW(FileFingerprint("/nonexistent/robot.urdf"), InputError);
}

}  // namespace
}  // namespace swz::cli
