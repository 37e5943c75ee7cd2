// SPDX-License-Identifier: BSD-3-Clause
// Starting the threads of a pool (private header of the swz library): a thread the system will not start
// stops and joins the ones already started, then is one ThreadStartError instead of std::terminate.
#pragma once

#include <atomic>
#include <cerrno>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "swz/thread_limits.h"

namespace swz {

/// A test seam: when k >= 0, starting the pool thread of index k fails as the system would (EAGAIN).
inline std::atomic<int> g_fail_thread_start_for_testing{-1};

/// Starts `pool` threads of index first..total-1, the thread of index w running work(w). When one cannot
/// be started, calls stop() (which makes the running workers return soon), joins those started and throws
/// ThreadStartError "cannot start thread w+1 of total: REASON".
template <class Work, class Stop>
void StartThreads(std::vector<std::thread>& pool, int first, int total, const Work& work, const Stop& stop) {
  for (int w = first; w < total; ++w) {
    try {
      if (w == g_fail_thread_start_for_testing.load()) {
        throw std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again));
      }
      pool.emplace_back(work, w);
    } catch (const std::system_error& e) {
      stop();
      for (std::thread& t : pool) t.join();
      pool.clear();
      throw ThreadStartError("cannot start thread " + std::to_string(w + 1) + " of " + std::to_string(total) +
                             ": " + e.code().message() + " (fewer --threads may do)");
    }
  }
}

}  // namespace swz
