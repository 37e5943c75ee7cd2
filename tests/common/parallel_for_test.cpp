// SPDX-License-Identifier: BSD-3-Clause
// A thread pool that cannot start all its threads stops, joins and says so (issue 37, item 11).
#include "common/parallel_for.h"

#include <atomic>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "swz/thread_limits.h"

namespace swz {
namespace {

TEST(ParallelFor, AThreadThatCannotStartIsOneErrorAfterTheOthersAreJoined) {
  std::atomic<int> items{0};
  std::atomic<bool> on_calling_thread{false};
  const std::thread::id caller = std::this_thread::get_id();
  g_fail_thread_start_for_testing = 3;  // the 4th thread of 8
  try {
    ParallelFor(
        1000, 8, []() { return 0; },
        [&](int&, int) {
          ++items;
          if (std::this_thread::get_id() == caller) on_calling_thread = true;
        });
    g_fail_thread_start_for_testing = -1;
    FAIL() << "no ThreadStartError";
  } catch (const ThreadStartError& e) {
    g_fail_thread_start_for_testing = -1;
    EXPECT_THAT(e.what(), ::testing::StartsWith("cannot start thread 4 of 8: "));
  }
  // The calling thread (worker 0) took no item: the pool stopped there; and the pool works again.
  EXPECT_FALSE(on_calling_thread.load());
  items = 0;
  ParallelFor(
      1000, 8, []() { return 0; }, [&](int&, int) { ++items; });
  EXPECT_EQ(items.load(), 1000);
}

TEST(ThreadLimits, CountsAboveTheCapAreRefusedNamingTheOption) {
  EXPECT_NO_THROW(CheckThreadCount(0, "--threads"));
  EXPECT_NO_THROW(CheckThreadCount(kMaxThreads, "--threads"));
  try {
    CheckThreadCount(50000, "--threads");
    FAIL() << "50000 threads accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--threads: must be at most 256, got 50000");
  }
  EXPECT_THROW(CheckThreadCount(-1, "--threads"), InputError);
  EXPECT_EQ(ResolveThreadCount(100000), kMaxThreads);
  EXPECT_GE(ResolveThreadCount(0), 1);
}

}  // namespace
}  // namespace swz
