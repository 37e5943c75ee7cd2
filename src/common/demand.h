// SPDX-License-Identifier: BSD-3-Clause
// Internal checks of the swz library (private header), after Drake's DRAKE_DEMAND / DRAKE_ASSERT:
//   - SWZ_DEMAND(condition): always on. For the stated preconditions of the library's entry points that
//     cost nothing next to the call (sizes agree, an object was set up, a range is ordered): a violation is
//     a bug of the caller that would otherwise give a wrong number silently.
//   - SWZ_ASSERT(condition): on in builds with SWZ_ASSERTIONS (a Debug build, and the sanitizer build of
//     CI: CMake option SWZ_ASSERTIONS), compiled out elsewhere. For checks on hot paths (per pose, per
//     cell) and for invariants of the library's own code.
// A failed check throws swz::LogicError (swz/error.h) naming the file, line and condition: a bug, never bad
// input (InputError), so the CLI reports it as an internal error (exit code 1), and a host (a Python program,
// a ROS node) gets an exception it can report rather than a process that aborts.
#pragma once

#include <string>

#include "swz/error.h"

namespace swz {
namespace internal {
[[noreturn]] inline void ThrowFailedCheck(const char* kind, const char* condition, const char* file,
                                          int line) {
  throw LogicError(std::string(file) + ":" + std::to_string(line) + ": " + kind + "(" + condition +
                   ") failed (a bug in swz or its caller; please report it)");
}
}  // namespace internal

}  // namespace swz

#define SWZ_DEMAND(condition)                                                                          \
  do {                                                                                                 \
    if (!(condition)) ::swz::internal::ThrowFailedCheck("SWZ_DEMAND", #condition, __FILE__, __LINE__); \
  } while (0)

#ifdef SWZ_ASSERTIONS
#define SWZ_ASSERT(condition)                                                                          \
  do {                                                                                                 \
    if (!(condition)) ::swz::internal::ThrowFailedCheck("SWZ_ASSERT", #condition, __FILE__, __LINE__); \
  } while (0)
#else
// Not evaluated, but still compiled (names stay used, typos are errors).
#define SWZ_ASSERT(condition)   \
  do {                          \
    (void)sizeof(!(condition)); \
  } while (0)
#endif
