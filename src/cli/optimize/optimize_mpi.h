// SPDX-License-Identifier: BSD-3-Clause
// The MPI ranks of `swz optimize`: rank 0 runs the search and hands each design of a batch, as text (its
// parameters' exact bits), to its own threads and to the other ranks, which compute one design at a time
// until told to stop; the ranks stay for every batch of the study. MPI is confined to optimize_mpi.cpp
// (optimize_mpi_none.cpp without it).
#pragma once

#include <functional>
#include <string>

#include "cli/sweep/sweep_runner.h"

namespace swz::cli {

/// Computes a design from its text and returns its record line (RecordJson).
using PayloadEvaluateFn = std::function<std::string(const std::string& payload)>;
/// The text of design `id` of the batch in progress.
using PayloadFn = std::function<std::string(int id)>;

class OptimizeMpi {
 public:
  OptimizeMpi();   ///< Initialises MPI when built with it and launched by mpirun (or srun).
  ~OptimizeMpi();  ///< On rank 0: tells every other rank to stop (after its design in flight).
  OptimizeMpi(const OptimizeMpi&) = delete;
  OptimizeMpi& operator=(const OptimizeMpi&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// On rank 0 with size > 1: the other ranks, to pass to RunDesigns for every batch. Else nullptr.
  RemoteWorkers* remote(const PayloadFn* payload);
  /// On a rank > 0: computes the designs rank 0 sends until told to stop.
  void Work(const PayloadEvaluateFn& evaluate);

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
  struct Remote;
  Remote* remote_ = nullptr;
};

}  // namespace swz::cli
