// SPDX-License-Identifier: BSD-3-Clause
// The checked build (README.md, "Checked builds"; CI's Debug + shared + sanitizer stage): any build with
// the sanitizers (SWZ_SANITIZE defines SWZ_SANITIZED) or without NDEBUG (a Debug build: assert, Eigen's
// asserts and SWZ_ASSERT on). The tests that sample many poses or cells against an oracle take a smaller
// sample there, every one listed with its two sizes in docs/reliability.md ("The checked build's
// samples"); the Release suite keeps the full samples. A smaller sample checks the same property with
// the same code: the checked build is there for the checks the sizes do not change (a failed assert, a
// sanitizer report), the Release suite for the sample's reach.
#pragma once

namespace swz::test {

#if defined(SWZ_SANITIZED) || !defined(NDEBUG)
inline constexpr bool kCheckedBuild = true;
#else
inline constexpr bool kCheckedBuild = false;
#endif

/// A sample's size: `full` in the Release suite, `checked` in the checked build.
constexpr int SampleSize(int full, int checked) {
  return kCheckedBuild ? checked : full;
}

}  // namespace swz::test
