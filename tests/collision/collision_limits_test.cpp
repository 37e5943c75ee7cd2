// SPDX-License-Identifier: BSD-3-Clause
// Collision shapes and pairs within stated limits, refused before any pair is made (issue 37, item 14).
#include <gtest/gtest.h>

#include <string>

#include "swz/collision_pairs.h"
#include "swz/error.h"
#include "test_robots.h"

namespace swz {
namespace {

/// The shipped robot with `count` more boxes on the link `link` of body `body`.
void AddBoxes(RobotModel* model, BodyId body, const std::string& link, int count) {
  for (int k = 0; k < count; ++k) {
    CollisionShape s;
    s.link_name = link;
    s.index_in_link = 1000 + k;
    s.box_size_m = Eigen::Vector3d::Constant(0.001);
    model->bodies[static_cast<int>(body)].shapes.push_back(s);
  }
}

TEST(CollisionLimits, PairsAreCountedWithoutMakingThem) {
  const RobotModel model = test::IzmirFromUrdf();
  EXPECT_EQ(CountCollisionShapePairs(model), static_cast<long long>(CollisionShapePairs(model).size()));
}

TEST(CollisionLimits, MorePairsThanTheLimitAreRefusedGivingTheCount) {
  RobotModel model = test::IzmirFromUrdf();
  AddBoxes(&model, BodyId::kBase, "base_link", 500);
  AddBoxes(&model, BodyId::kPlatform, "platform_link", 400);
  const long long count = CountCollisionShapePairs(model);
  ASSERT_GT(count, kMaxShapePairs);
  try {
    CollisionShapePairs(model);
    FAIL() << count << " pairs made";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(count) + " pairs of collision shapes"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("above the limit of 100000"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swz
