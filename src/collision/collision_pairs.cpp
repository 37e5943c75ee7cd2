// SPDX-License-Identifier: BSD-3-Clause
#include "swz/collision_pairs.h"

#include <algorithm>
#include <map>
#include <set>

#include "swz/error.h"

namespace swz {
namespace {

bool Disabled(const RobotModel& model, const std::string& a, const std::string& b) {
  for (const DisabledCollision& d : model.disabled_collisions) {
    if ((d.link1 == a && d.link2 == b) || (d.link1 == b && d.link2 == a)) return true;
  }
  return false;
}

std::string ShapeName(const RobotModel& model, int body, int shape) {
  const CollisionShape& s = model.bodies[body].shapes[shape];
  int shapes_on_link = 0;
  for (const CollisionShape& other : model.bodies[body].shapes)
    shapes_on_link += other.link_name == s.link_name;
  return shapes_on_link > 1 ? s.link_name + "#" + std::to_string(s.index_in_link) : s.link_name;
}

/// Shapes per link name on `body`.
std::map<std::string, long long> ShapesPerLink(const BodyModel& body) {
  std::map<std::string, long long> counts;
  for (const CollisionShape& s : body.shapes) ++counts[s.link_name];
  return counts;
}

}  // namespace

long long CountCollisionShapePairs(const RobotModel& model) {
  long long pairs = 0;
  for (int a = 0; a < kNumBodies; ++a) {
    for (int b = a + 1; b < kNumBodies; ++b) {
      for (const auto& [link_a, n_a] : ShapesPerLink(model.bodies[a])) {
        for (const auto& [link_b, n_b] : ShapesPerLink(model.bodies[b])) {
          if (!Disabled(model, link_a, link_b)) pairs += n_a * n_b;
        }
      }
    }
  }
  return pairs;
}

long long CheckShapePairCount(const RobotModel& model) {
  const long long count = CountCollisionShapePairs(model);
  if (count > kMaxShapePairs) {
    throw InputError((model.source_path.empty() ? std::string("robot") : model.source_path) + ": " +
                     std::to_string(count) + " pairs of collision shapes to check, above the limit of " +
                     std::to_string(kMaxShapePairs) + "; merge shapes or disable link pairs in the SRDF");
  }
  return count;
}

std::vector<ShapePair> CollisionShapePairs(const RobotModel& model) {
  const long long count = CheckShapePairCount(model);
  std::vector<ShapePair> pairs;
  pairs.reserve(static_cast<size_t>(count));
  for (int a = 0; a < kNumBodies; ++a) {
    for (int b = a + 1; b < kNumBodies; ++b) {
      const auto& shapes_a = model.bodies[a].shapes;
      const auto& shapes_b = model.bodies[b].shapes;
      for (int i = 0; i < static_cast<int>(shapes_a.size()); ++i) {
        for (int j = 0; j < static_cast<int>(shapes_b.size()); ++j) {
          if (Disabled(model, shapes_a[i].link_name, shapes_b[j].link_name)) continue;
          pairs.push_back({a, i, b, j});
        }
      }
    }
  }
  return pairs;
}

std::vector<std::pair<std::string, std::string>> CollisionLinkPairs(const RobotModel& model) {
  std::vector<std::pair<std::string, std::string>> links;
  std::set<std::pair<std::string, std::string>> seen;
  for (const ShapePair& p : CollisionShapePairs(model)) {
    std::pair<std::string, std::string> names{model.bodies[p.body_a].shapes[p.shape_a].link_name,
                                              model.bodies[p.body_b].shapes[p.shape_b].link_name};
    if (seen.insert(names).second) links.push_back(names);
  }
  return links;
}

std::string ShapePairName(const RobotModel& model, const ShapePair& pair) {
  return ShapeName(model, pair.body_a, pair.shape_a) + "/" + ShapeName(model, pair.body_b, pair.shape_b);
}

}  // namespace swz
