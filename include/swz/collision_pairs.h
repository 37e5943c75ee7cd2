// SPDX-License-Identifier: BSD-3-Clause
// The collision list: which pairs of collision shapes are checked for interference.
#pragma once

#include <string>
#include <vector>

#include "swz/robot_model.h"

namespace swz {

/// The most checked pairs of collision shapes: 100,000 (the shipped robots have about 350). Each costs a
/// few hundred bytes and a distance query at every pose.
inline constexpr long long kMaxShapePairs = 100000;

/// One checked pair of collision shapes: body index (BodyId) and index into BodyModel::shapes.
struct ShapePair {
  int body_a = 0, shape_a = 0;
  int body_b = 0, shape_b = 0;
};

/// Every pair of shapes on different bodies whose URDF links are not a disabled pair
/// (RobotModel::disabled_collisions, from the SRDF). Shapes on one body never move relative to each
/// other and are never paired. Deterministic order: by body, then shape.
/// @throws InputError when there would be more than kMaxShapePairs (counted before any is made).
std::vector<ShapePair> CollisionShapePairs(const RobotModel& model);

/// How many pairs CollisionShapePairs makes, counted link pair by link pair (no pair is made).
long long CountCollisionShapePairs(const RobotModel& model);

/// Refuses (InputError "SOURCE: N pairs of collision shapes to check, above the limit ...") a model with
/// more than kMaxShapePairs pairs; returns the count.
long long CheckShapePairCount(const RobotModel& model);

/// The distinct URDF link pairs behind CollisionShapePairs, as "link_a link_b" in the same order.
std::vector<std::pair<std::string, std::string>> CollisionLinkPairs(const RobotModel& model);

/// "link_a/link_b" with shape indices when a link has several shapes, e.g. "base_link#3/leg1_passive_link".
std::string ShapePairName(const RobotModel& model, const ShapePair& pair);

}  // namespace swz
