// SPDX-License-Identifier: BSD-3-Clause
// How many threads swz starts, and what it says when the system will not start one.
#pragma once

#include <string>

#include "swz/error.h"

namespace swz {

/// The most threads one pool starts: `--threads` (and RunOptions::threads) above it is refused, and
/// "all cores" (0) is at most this many.
inline constexpr int kMaxThreads = 256;

/// A thread the system would not start (its thread or process limit, memory): "cannot start thread N of
/// M: REASON", thrown once the threads already started are stopped and joined. An InputError (exit 2): a
/// refused request, to be retried with fewer --threads.
class ThreadStartError : public InputError {
 public:
  using InputError::InputError;
};

/// Refuses (InputError "OPTION: ...") a thread count below 0 or above kMaxThreads; `option` names it
/// ("--threads").
void CheckThreadCount(int threads, const std::string& option);

/// `threads`, or for 0 the hardware threads (at least 1), at most kMaxThreads.
int ResolveThreadCount(int threads);

}  // namespace swz
