// SPDX-License-Identifier: BSD-3-Clause
// Running a design study's designs (swz sweep, swz optimize): rank 0 (the only process without MPI) hands
// design ids out one at a time, to its own worker threads and, under mpirun, to the other ranks; every
// result is recorded on rank 0's main thread as it arrives. MPI itself is confined to sweep_mpi.cpp
// (sweep_mpi_none.cpp without it).
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace swz::cli {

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
void RunDesigns(DesignDispenser& dispenser, const EvaluateFn& evaluate, const RecordFn& record, int threads,
                RemoteWorkers* remote);

/// The text of design `id` that rank 0 sends a worker rank (swz optimize: its parameters' exact bits).
using PayloadFn = std::function<std::string(int id)>;
/// Computes a design from that text, on a worker rank, and returns its record line (RecordJson).
using PayloadEvaluateFn = std::function<std::string(const std::string& payload)>;

/// The MPI session of a design study, `swz sweep` or `swz optimize` (a single rank without MPI or without
/// mpirun). Rank 0 hands each design, as text, to a worker rank that asks; a worker rank computes one
/// design at a time and stays, idle, between the batches of a study (RunDesigns once per batch), until
/// rank 0's session ends.
class MpiSession {
 public:
  MpiSession();   ///< Initialises MPI when built with it and launched by mpirun (or srun).
  ~MpiSession();  ///< On rank 0: tells every other rank to stop (after its design in flight).
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// On rank 0 with size > 1: the other ranks, to pass to RunDesigns (for every batch), sent the text
  /// `payload` gives (nullptr: the design's id in decimal). Else nullptr.
  RemoteWorkers* remote(const PayloadFn* payload = nullptr);
  /// On a rank > 0: computes the designs rank 0 sends until told to stop.
  void Work(const PayloadEvaluateFn& evaluate);
  /// Whether this build has MPI.
  static bool Built();

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
  struct Remote;
  Remote* remote_ = nullptr;
};

}  // namespace swz::cli
