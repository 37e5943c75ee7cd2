// SPDX-License-Identifier: BSD-3-Clause
// A hash of 3-D positions by their doubles' bits (private header of the swz library), for the
// unordered maps that merge or look up mesh vertices (millions of them in a CAD export). Positions that
// compare equal must hash equal: callers turn -0.0 into +0.0 before hashing when they merge by value.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace swz::geometry {

struct PositionBitsHash {
  std::size_t operator()(const std::array<double, 3>& p) const {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the three words, with a final mix per word
    for (const double x : p) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &x, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
  }
};

}  // namespace swz::geometry
