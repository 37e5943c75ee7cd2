// SPDX-License-Identifier: BSD-3-Clause
// The contact policy (kContactTolerance_m): touching interferes, whatever the sign of a rounding error,
// identically for FCL and the triangle test; so symmetric legs get symmetric verdicts. At the level
// platform z = 0.10 m each socket housing lies face to face on base plates: every such pair interferes,
// the same number for each of the three legs, by every backend (before the policy a rounding sign
// decided: base_link#2/platform_socket1 at -4e-17 m interfered, base_link#4/platform_socket1 at 0.0 not).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "swz/collision_pairs.h"
#include "swz/interference.h"
#include "swz/kinematics.h"
#include "swz/link_poses.h"
#include "swz/robot_loader.h"
#include "test_robots.h"

namespace swz {
namespace {

/// The interfering pairs at a pose, by pair name.
std::set<std::string> InterferingPairs(const RobotModel& model, CollisionBackend backend,
                                       const PlatformPose& pose) {
  InterferenceChecker checker(model, backend);
  const PoseSolution s = SolvePose(model, pose, {Branch::kOut, Branch::kOut, Branch::kOut});
  EXPECT_TRUE(s.reachable);
  checker.SetBodyPoses(BodyPoses(model, s));
  std::set<std::string> names;
  for (int k = 0; k < static_cast<int>(checker.pairs().size()); ++k) {
    const PairVerdict v = checker.Check(k);
    EXPECT_FALSE(v.disagree()) << ShapePairName(model, checker.pairs()[k]);
    // The policy in both directions: interfering exactly when the bound does not prove the pair apart.
    EXPECT_EQ(v.interferes, checker.ClearanceLowerBound(k, HUGE_VAL) <= 0)
        << ShapePairName(model, checker.pairs()[k]);
    if (v.interferes) names.insert(ShapePairName(model, checker.pairs()[k]));
  }
  return names;
}

/// Interfering base_link/platform_socket pairs per socket ("platform_socket1" ...).
std::map<std::string, int> BaseContactsPerSocket(const std::set<std::string>& pairs) {
  std::map<std::string, int> per_socket;
  for (const std::string& name : pairs) {
    const size_t slash = name.find('/');
    const std::string a = name.substr(0, slash), b = name.substr(slash + 1);
    if (a.rfind("base_link#", 0) == 0 && b.rfind("platform_socket", 0) == 0)
      ++per_socket[b.substr(0, b.find('#'))];
  }
  return per_socket;
}

/// Interfering pairs per leg: those naming a link of leg i ("legI_..." or "platform_socketI").
std::array<int, 3> ContactsPerLeg(const std::set<std::string>& pairs) {
  std::array<int, 3> per_leg{};
  for (const std::string& name : pairs) {
    for (int i = 0; i < 3; ++i) {
      const std::string n = std::to_string(i + 1);
      per_leg[i] += name.find("leg" + n + "_") != std::string::npos ||
                    name.find("platform_socket" + n) != std::string::npos;
    }
  }
  return per_leg;
}

/// At the level platform z = 0.10 m: the same interfering pairs by every backend, as many for each leg;
/// returns them.
std::set<std::string> ExpectSymmetricContacts(const RobotModel& model) {
  const PlatformPose level{0, 0, 0.10};
  const std::set<std::string> by_fcl = InterferingPairs(model, CollisionBackend::kFcl, level);
  const std::set<std::string> by_triangles = InterferingPairs(model, CollisionBackend::kTriangle, level);
  EXPECT_EQ(by_fcl, by_triangles);  // the same policy in both modes
  EXPECT_EQ(InterferingPairs(model, CollisionBackend::kBoth, level), by_fcl);
  const std::array<int, 3> per_leg = ContactsPerLeg(by_fcl);
  EXPECT_GT(per_leg[0], 0);
  EXPECT_EQ(per_leg[1], per_leg[0]);
  EXPECT_EQ(per_leg[2], per_leg[0]);
  return by_fcl;
}

TEST(ContactPolicy, LevelPlatformSocketsTouchTheBaseAlikeOnEveryLeg) {
  const std::set<std::string> pairs =
      ExpectSymmetricContacts(LoadRobot(test::SourcePath("robots/3rrs_iztech.urdf")));
  const std::map<std::string, int> per_socket = BaseContactsPerSocket(pairs);
  ASSERT_EQ(per_socket.size(), 3u) << "every leg's socket touches the base";
  for (const auto& [socket, n] : per_socket) EXPECT_EQ(n, 2) << socket;  // two plates, face to face
  EXPECT_EQ(pairs.count("base_link#2/platform_socket1"), 1u);
  EXPECT_EQ(pairs.count("base_link#4/platform_socket1"), 1u);  // free by a rounding sign before the policy
}

// The same robot with other labels and joint conventions (no SRDF: each leg's adjacent links touch).
TEST(ContactPolicy, LevelPlatformContactsAlikeOnEveryLegWithLegsRelabelled) {
  RobotLoadOptions no_srdf;
  no_srdf.no_srdf = true;  // on purpose: the adjacent links' contacts are what is compared
  ExpectSymmetricContacts(LoadRobot(test::SourcePath("tests/data/3rrs_iztech_relabelled.urdf"), "", no_srdf));
}

// The documented contact tolerance (interference.h); a compile-time fact, not a test.
static_assert(kContactTolerance_m == 1e-9, "the documented contact tolerance");

}  // namespace
}  // namespace swz
