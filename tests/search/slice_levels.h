// SPDX-License-Identifier: BSD-3-Clause
// A slice's radius at one constraint level, shared by the search tests.
#pragma once

#include "swz/slice_search.h"

namespace swz::test {

/// r_S1, r_S2 or r_S3 of `s` (with its bracket and witness).
inline const SliceRadius& RadiusAt(const SliceResult& s, ConstraintLevel level) {
  return level == ConstraintLevel::kS1 ? s.s1 : (level == ConstraintLevel::kS2 ? s.s2 : s.s3);
}

}  // namespace swz::test
