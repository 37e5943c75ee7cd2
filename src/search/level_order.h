// SPDX-License-Identifier: BSD-3-Clause
// The order of the constraint levels S1 -> S2 -> S3, written once (private header of the swz library):
// for the slices' radii, one slice or a block of them (SearchSlice, SearchBlock: slice_search.cpp), and
// for the boundary's star polygons (SearchSliceBoundary: search_boundary.cpp).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "swz/pose_margins.h"
#include "swz/slice_search.h"

namespace swz::search {

/// A slice's result at `level`: its member s1, s2 or s3 (a radius, or a polygon's vertices).
template <class Slice>
auto& LevelOf(Slice& slice, ConstraintLevel level) {
  return level == ConstraintLevel::kS1 ? slice.s1 : (level == ConstraintLevel::kS2 ? slice.s2 : slice.s3);
}

/// Holds a level's radius to the previous level's.
inline void HoldTo(SliceRadius* level, const SliceRadius& previous) {
  level->radius_rad = std::min(level->radius_rad, previous.radius_rad);
}
/// Holds a level's polygon to the previous level's, vertex by vertex (the smaller polygon lies in both).
inline void HoldTo(std::vector<SliceRadius>* level, const std::vector<SliceRadius>& previous) {
  for (size_t k = 0; k < level->size(); ++k) HoldTo(&(*level)[k], previous[k]);
}

/// Searches the levels of `slices` (each with members s1, s2, s3: SliceResult, SliceBoundary) at the
/// slices `in` (centre reachable, s1 holding S1's start): S1; where S2 is 0 at the centre
/// (`centre_singular(k)` true, having set r_S2 = r_S3 = 0) no further; S2 at the others; where asked,
/// S3 at those whose centre passes S3 (`centre_s3(&in)` drops the others, having set their r_S3 = 0).
/// Each level holds only where the previous one does: r_S3 <= r_S2 <= r_S1. Search no further: each
/// level starts from the previous one's radius, cap and witness (a pose failing a level fails the next),
/// and keeps them when it finds no failure of its own. S2's proofs include S1's margins; S3's include
/// S1's but test S2 only pose by pose, so r_S3 is also held to the proven r_S2. `search(level, in)`
/// searches one level (LevelOf) at the slices `in`.
template <class Slice, class Search, class CentreSingular, class CentreS3>
void SearchLevels(std::vector<Slice>* slices, std::vector<bool> in, bool include_s3, const Search& search,
                  const CentreSingular& centre_singular, const CentreS3& centre_s3) {
  std::vector<Slice>& s = *slices;
  search(ConstraintLevel::kS1, in);
  for (size_t k = 0; k < s.size(); ++k) {
    if (!in[k]) continue;
    if (centre_singular(k)) {
      in[k] = false;
    } else {
      s[k].s2 = s[k].s1;
    }
  }
  search(ConstraintLevel::kS2, in);
  for (size_t k = 0; k < s.size(); ++k) {
    if (in[k]) HoldTo(&s[k].s2, s[k].s1);
  }
  if (!include_s3) return;
  centre_s3(&in);
  for (size_t k = 0; k < s.size(); ++k) {
    if (in[k]) s[k].s3 = s[k].s2;
  }
  search(ConstraintLevel::kS3, in);
  for (size_t k = 0; k < s.size(); ++k) {
    if (in[k]) HoldTo(&s[k].s3, s[k].s2);
  }
}

}  // namespace swz::search
