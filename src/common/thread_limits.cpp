// SPDX-License-Identifier: BSD-3-Clause
#include "swz/thread_limits.h"

#include <algorithm>
#include <thread>

namespace swz {

void CheckThreadCount(int threads, const std::string& option) {
  if (threads < 0) throw InputError(option + ": must be 0 (all cores) or positive");
  if (threads > kMaxThreads) {
    throw InputError(option + ": must be at most " + std::to_string(kMaxThreads) + ", got " +
                     std::to_string(threads));
  }
}

int ResolveThreadCount(int threads) {
  const int all = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::clamp(threads > 0 ? threads : all, 1, kMaxThreads);
}

}  // namespace swz
