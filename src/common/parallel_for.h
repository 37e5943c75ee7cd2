// SPDX-License-Identifier: BSD-3-Clause
// A fixed pool of threads over independent items (private header of the swz library): what a run's
// blocks, the heave proofs and `swz boundary`'s slices share out. Results go by item index, so they do not
// depend on the thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

#include "common/start_threads.h"

namespace swz {

/// Never stop early (ParallelFor's default).
struct NeverStop {
  bool operator()() const { return false; }
};

/// Calls body(state, i) for every i in [0, count) on min(threads, count) threads (at least one; the calling
/// thread is one of them), each with its own state = make_state() (an evaluator, say) made on that thread.
/// Items are handed out in increasing order; none is started once stop() is true (a Ctrl-C, say). The
/// first exception stops the items not yet started and is rethrown here once every thread has finished. A
/// thread that cannot be started stops the items not yet started too: ThreadStartError (StartThreads).
template <class MakeState, class Body, class Stop = NeverStop>
void ParallelFor(int count, int threads, const MakeState& make_state, const Body& body,
                 const Stop& stop = Stop()) {
  if (count <= 0) return;
  const int n = std::clamp(threads, 1, count);
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> errors(static_cast<size_t>(n));
  auto work = [&](int worker) {
    try {
      auto state = make_state();
      for (int i = next++; i < count && !stop(); i = next++) body(state, i);
    } catch (...) {
      errors[static_cast<size_t>(worker)] = std::current_exception();
      next = count;
    }
  };
  std::vector<std::thread> pool;
  StartThreads(pool, 1, n, work, [&]() { next = count; });
  work(0);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace swz
