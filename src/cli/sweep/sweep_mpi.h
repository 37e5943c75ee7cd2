// SPDX-License-Identifier: BSD-3-Clause
// The MPI session of `swz sweep` and `swz optimize`: the command line's, never the library's (the study
// stage runs on threads and sees the other ranks as a RemoteWorkers, study/sweep_runner.h). MPI itself is
// confined to sweep_mpi.cpp (sweep_mpi_none.cpp without it).
#pragma once

#include "study/sweep_runner.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies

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
