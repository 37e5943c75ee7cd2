// SPDX-License-Identifier: BSD-3-Clause
// Running a design study's designs (swz sweep, swz optimize): rank 0 (the only process without MPI) hands
// design ids out one at a time, to its own worker threads and, under mpirun, to the other ranks; every
// result is recorded on rank 0's main thread as it arrives. The other ranks are a RemoteWorkers; MPI itself
// is confined to the command line's cli/sweep/sweep_mpi.cpp (sweep_mpi_none.cpp without it).
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace swz::study {

/// Computes design `id` and returns its record line (RecordJson). Thread-safe; deterministic.
using EvaluateFn = std::function<std::string(int id)>;
/// Records a finished design's line on rank 0's main thread (journal, tables).
using RecordFn = std::function<void(int id, const std::string& line)>;

/// The ids still to compute, handed out in order, one per request. Stops handing out when `stop` is set
/// or `max_new` (> 0) designs have been handed out. Thread-safe.
class DesignDispenser {
 public:
  DesignDispenser(std::vector<int> pending, int max_new, const std::atomic<bool>* stop)
      : pending_(std::move(pending)), max_new_(max_new), stop_(stop) {}
  std::optional<int> Next();
  int handed_out() const;
  /// Hands out nothing more.
  void Stop();

 private:
  mutable std::mutex mutex_;
  std::vector<int> pending_;
  size_t next_ = 0;
  bool stopped_ = false;
  int max_new_;
  const std::atomic<bool>* stop_;
};

/// The MPI side of a run, seen from rank 0: polls the other ranks.
class RemoteWorkers {
 public:
  virtual ~RemoteWorkers() = default;
  /// Handles the messages waiting (results are passed to `record`, and each request or result is
  /// answered with the next id or a stop). Returns true when it handled any.
  virtual bool Poll(DesignDispenser& dispenser, const RecordFn& record) = 0;
  /// True when every other rank has been told to stop and has no design in flight.
  virtual bool Done() const = 0;
};

/// Runs the dispenser's designs on `threads` local threads (and on `remote`, when given), calling
/// `record` on this thread for each result. Returns when every handed-out design is recorded. When
/// `record` throws, nothing more is handed out and the exception is rethrown once the workers are done.
/// `poll`, when given, is called on this thread every 200 ms at most (a host's Ctrl-C check); when it
/// throws, the same.
void RunDesigns(DesignDispenser& dispenser, const EvaluateFn& evaluate, const RecordFn& record, int threads,
                RemoteWorkers* remote, const std::function<void()>& poll = {});

/// The text of design `id` that rank 0 sends a worker rank (swz optimize: its parameters' exact bits).
using PayloadFn = std::function<std::string(int id)>;
/// Computes a design from that text, on a worker rank, and returns its record line (RecordJson).
using PayloadEvaluateFn = std::function<std::string(const std::string& payload)>;
}  // namespace swz::study
