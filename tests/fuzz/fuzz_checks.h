// What the fuzzers count as a finding besides a crash or a sanitizer report: a non-finite value that a
// reader let through. InputError is the expected outcome for bad input; any other exception escapes to
// libFuzzer, which reports it ("deadly signal" after std::terminate).
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <Eigen/Geometry>

namespace swz::fuzz {

/// Aborts (a finding) when `ok` is false, naming what was wrong.
inline void Require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz finding: %s\n", what);
    std::abort();
  }
}

inline bool Finite(double x) {
  return std::isfinite(x);
}
template <typename Derived>
bool Finite(const Eigen::MatrixBase<Derived>& m) {
  return m.allFinite();
}
inline bool Finite(const Eigen::Isometry3d& X) {
  return X.matrix().allFinite();
}

}  // namespace swz::fuzz
