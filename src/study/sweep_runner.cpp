// SPDX-License-Identifier: BSD-3-Clause
#include "study/sweep_runner.h"

#include "common/start_threads.h"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <thread>
#include <utility>

namespace swz::study {

std::optional<int> DesignDispenser::Next() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (next_ >= pending_.size()) return std::nullopt;
  if (stopped_ || (stop_ && stop_->load())) return std::nullopt;
  if (max_new_ > 0 && static_cast<int>(next_) >= max_new_) return std::nullopt;
  return pending_[next_++];
}

int DesignDispenser::handed_out() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(next_);
}

void DesignDispenser::Stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  stopped_ = true;
}

void RunDesigns(DesignDispenser& dispenser, const EvaluateFn& evaluate, const RecordFn& record, int threads,
                RemoteWorkers* remote, const std::function<void()>& poll) {
  std::mutex mutex;
  std::condition_variable arrived;
  std::deque<std::pair<int, std::string>> results;
  int running = threads;
  std::exception_ptr failure;
  const RecordFn guarded = [&](int id, const std::string& line) {
    if (failure) return;
    try {
      record(id, line);
    } catch (...) {
      failure = std::current_exception();
      dispenser.Stop();
    }
  };
  std::vector<std::thread> pool;
  StartThreads(
      pool, 0, threads,
      [&](int) {
        for (std::optional<int> id = dispenser.Next(); id; id = dispenser.Next()) {
          std::string line = evaluate(*id);
          std::lock_guard<std::mutex> lock(mutex);
          results.emplace_back(*id, std::move(line));
          arrived.notify_one();
        }
        std::lock_guard<std::mutex> lock(mutex);
        --running;
        arrived.notify_one();
      },
      [&]() { dispenser.Stop(); });
  while (true) {
    std::deque<std::pair<int, std::string>> ready;
    bool local_done = false;
    {
      std::unique_lock<std::mutex> lock(mutex);
      // With remote ranks, wake up every millisecond to poll them (a sleeping poll, not a busy wait).
      const auto wait = remote ? std::chrono::milliseconds(1) : std::chrono::milliseconds(200);
      arrived.wait_for(lock, wait, [&]() { return !results.empty() || running == 0; });
      ready.swap(results);
      local_done = running == 0;
    }
    for (const auto& [id, line] : ready) guarded(id, line);
    if (poll && !failure) {
      try {
        poll();
      } catch (...) {
        failure = std::current_exception();
        dispenser.Stop();
      }
    }
    if (remote) {
      while (remote->Poll(dispenser, guarded)) {
      }
    }
    if (local_done && ready.empty() && (!remote || remote->Done())) {
      std::lock_guard<std::mutex> lock(mutex);
      if (results.empty()) break;
    }
  }
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace swz::study
