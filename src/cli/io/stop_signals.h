// SPDX-License-Identifier: BSD-3-Clause
// SIGINT and SIGTERM during `swz run`: the handler only sets a lock-free atomic flag (async-signal-safe);
// the run's workers check it between slices. A second signal of the same kind gets the default action
// (SA_RESETHAND), so a stuck process can still be killed with a second Ctrl-C.
#pragma once

#include <atomic>

namespace swz::cli {

/// Installs the handlers for its lifetime (restores the previous ones when destroyed). One at a time.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// Set by the handlers (and by Request); give it to RunOptions::stop.
  const std::atomic<bool>& flag() const;
  /// The signal that set the flag (SIGINT or SIGTERM), or the one passed to Request; 0 when none.
  int signal_number() const;
  /// Sets the flag as if `signal_number` had arrived (the deterministic --stop-after-slices hook).
  void Request(int signal_number);
};

}  // namespace swz::cli
