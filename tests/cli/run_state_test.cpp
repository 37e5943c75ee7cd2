// SPDX-License-Identifier: BSD-3-Clause
// The resume state (src/cli/run_state.h): a slice written by SliceStateLine reads back bit for bit, and
// ParseSliceStates refuses what is not a slice of the grid, a line whose checksum does not verify, and a
// slice that breaks the run's invariants (the fuzzer's findings stay fixed here).
#include "cli/run/run_state.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>

#include "swz/error.h"
#include "swz/swz_run.h"

namespace swz::cli {

using namespace swz::study;
namespace {

const std::vector<double> kGrid = HeaveGrid(0.3, 1.2, 0.002);
const std::string kRunId = RunIdentity({{"z_step", 0.002}, {"robot", "robots/3rrs_iztech.urdf"}});
constexpr double kBracketRad = 1e-4;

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
  return ParseSliceStates(in, "state.jsonl", SliceStateRules{kGrid, kRunId, kBracketRad});
}

/// `line` (a state line, possibly edited) with its checksum recomputed as run_state.h defines it, so that
/// the reader's other checks are what refuses an edit.
std::string Resigned(const std::string& line, const std::string& run_id = kRunId) {
  nlohmann::json j = nlohmann::json::parse(line);
  j.erase("check");
  const std::string body = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  j["check"] = Fnv1a64Hex(run_id + "\n" + body);
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

bool SameBits(double a, double b) {
  std::uint64_t bits_a = 0, bits_b = 0;
  std::memcpy(&bits_a, &a, sizeof a);
  std::memcpy(&bits_b, &b, sizeof b);
  return bits_a == bits_b;
}

TEST(RunState, ASliceReadsBackBitForBit) {
  const SliceResult s = Awkward();
  const auto read = Parse(SliceStateLine(7, s, kRunId) + "\n");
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
  std::string line = SliceStateLine(7, Awkward(), kRunId);
  const size_t at = line.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return line.replace(at, from.size(), to);
}

TEST(RunState, RefusesALineWhoseChecksumDoesNotVerify) {
  const std::string good = SliceStateLine(7, Awkward(), kRunId);
  // The test's resigning is the writer's checksum (the writer puts "check" last; the members' order
  // does not matter to a JSON object).
  EXPECT_EQ(nlohmann::json::parse(Resigned(good)), nlohmann::json::parse(good));
  EXPECT_EQ(good.substr(good.size() - 27),
            "\"check\":\"" + nlohmann::json::parse(good)["check"].get<std::string>() + "\"}");
  // A value that parses, changed by an editor or a flipped bit: refused, also as the last line.
  const std::string edited =
      Edited("\"s2_at_centre\":-0.3358792899398809", "\"s2_at_centre\":-0.3358792899398808");
  EXPECT_THROW(Parse(edited + "\n"), InputError);
  EXPECT_THROW(Parse(good + "\n" + edited + "\n"), InputError);
  // Resigned, the same edit passes the checksum (a value still inside the invariants).
  EXPECT_EQ(Parse(Resigned(edited) + "\n").size(), 1u);
  // A line of another run (another identity), or one without its checksum.
  EXPECT_THROW(Parse(Resigned(good, RunIdentity({{"z_step", 0.001}})) + "\n"), InputError);
  nlohmann::json unsigned_line = nlohmann::json::parse(good);
  unsigned_line.erase("check");
  EXPECT_THROW(Parse(unsigned_line.dump() + "\n"), InputError);
  try {
    Parse(good + "\n" + edited + "\n");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("state.jsonl:2: checksum mismatch"), std::string::npos) << e.what();
  }
}

TEST(RunState, RefusesASliceThatBreaksTheInvariants) {
  SliceResult s = Awkward();
  EXPECT_EQ(Parse(SliceStateLine(7, s, kRunId) + "\n").size(), 1u);
  s.s2.radius_rad = s.s1.radius_rad + 1e-9;  // r_s2 above r_s1: the edit (r_s3 = 1 rad)
  s.s2.upper_rad = s.s2.radius_rad;
  EXPECT_THROW(Parse(SliceStateLine(7, s, kRunId) + "\n"), InputError);
  s = Awkward();
  s.s3.radius_rad = 1e-9;  // r_s3 above r_s2 (0)
  s.s3.upper_rad = 1e-9;
  EXPECT_THROW(Parse(SliceStateLine(7, s, kRunId) + "\n"), InputError);
  s = Awkward();
  s.s1.upper_rad = s.s1.radius_rad + kBracketRad;  // at the bracket: kept
  EXPECT_EQ(Parse(SliceStateLine(7, s, kRunId) + "\n").size(), 1u);
  s.s1.upper_rad = s.s1.radius_rad + 1.01 * kBracketRad;  // beyond it: refused
  EXPECT_THROW(Parse(SliceStateLine(7, s, kRunId) + "\n"), InputError);
  s.s1.limit = LimitKind::kNone;  // a capped radius has no bracket to keep
  EXPECT_EQ(Parse(SliceStateLine(7, s, kRunId) + "\n").size(), 1u);
  // Every cap the search writes (IsCappedLimit), as the writer marks it (issue 38: a wide proof_cap
  // bracket was refused by resume); a wide bracket under any other limit is refused.
  for (const LimitKind kind : kAllLimitKinds) {
    s.s1.limit = kind;
    s.s1.upper_rad = s.s1.radius_rad + 0.6;
    if (IsCappedLimit(kind)) {
      EXPECT_EQ(Parse(SliceStateLine(7, s, kRunId) + "\n").size(), 1u) << LimitKindName(kind);
    } else {
      EXPECT_THROW(Parse(SliceStateLine(7, s, kRunId) + "\n"), InputError) << LimitKindName(kind);
    }
  }
  s.s1.limit = LimitKind::kProofCap;
  EXPECT_EQ(Parse(SliceStateLine(7, s, kRunId) + "\n").size(), 1u);
}

TEST(RunState, RefusesWhatIsNotASliceOfTheGrid) {
  const std::string good = SliceStateLine(7, Awkward(), kRunId);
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
    EXPECT_THROW(Parse(Resigned(bad) + "\n" + good + "\n"), InputError) << bad;
  }
  // The first index past the grid is off it (not read as grid[size()]: mutants.sh's survivor).
  const std::string past = Resigned(Edited("\"index\":7", "\"index\":" + std::to_string(kGrid.size())));
  try {
    Parse(past + "\n");
    ADD_FAILURE() << "index " << kGrid.size() << " accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is off the grid"), std::string::npos) << e.what();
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
