// SPDX-License-Identifier: BSD-3-Clause
// The only source file that includes MPI: the session of `swz sweep` under mpirun or srun. Rank 0 answers
// each request or result of a worker rank with the next design id (or a stop); a worker rank computes
// one design at a time. Built when SWZ_MPI is on; sweep_mpi_none.cpp stands in otherwise.
#include <mpi.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "cli/sweep/sweep_runner.h"

namespace swz::cli {
namespace {

enum Tag : int { kRequest = 1, kResult = 2, kDesign = 3, kStop = 4 };

/// Whether a process manager started us (OpenMPI's mpirun, PMIx or PMI as under srun, MPICH's hydra).
bool LaunchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"}) {
    if (std::getenv(name)) return true;
  }
  return false;
}

}  // namespace

struct MpiSession::Remote : RemoteWorkers {
  explicit Remote(int size) : stopped(static_cast<size_t>(size), false) { stopped[0] = true; }

  bool Poll(DesignDispenser& dispenser, const RecordFn& record) override {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (!flag) return false;
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    std::string message(static_cast<size_t>(count), '\0');
    MPI_Recv(message.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kResult) {
      const size_t newline = message.find('\n');
      record(std::stoi(message.substr(0, newline)), message.substr(newline + 1));
    }
    if (const std::optional<int> id = dispenser.Next()) {
      int value = *id;
      MPI_Send(&value, 1, MPI_INT, status.MPI_SOURCE, kDesign, MPI_COMM_WORLD);
    } else {
      MPI_Send(nullptr, 0, MPI_INT, status.MPI_SOURCE, kStop, MPI_COMM_WORLD);
      stopped[static_cast<size_t>(status.MPI_SOURCE)] = true;
    }
    return true;
  }

  /// Answers every rank not yet stopped with a stop (after its current design), so all can finalise.
  void StopAll() {
    while (!Done()) {
      MPI_Status status;
      MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
      int count = 0;
      MPI_Get_count(&status, MPI_CHAR, &count);
      std::string message(static_cast<size_t>(count), '\0');
      MPI_Recv(message.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      MPI_Send(nullptr, 0, MPI_INT, status.MPI_SOURCE, kStop, MPI_COMM_WORLD);
      stopped[static_cast<size_t>(status.MPI_SOURCE)] = true;
    }
  }

  bool Done() const override {
    for (bool s : stopped) {
      if (!s) return false;
    }
    return true;
  }

  std::vector<bool> stopped;
};

MpiSession::MpiSession() {
  if (!LaunchedByMpi()) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (rank_ == 0 && size_ > 1) remote_ = new Remote(size_);
}

MpiSession::~MpiSession() {
  if (remote_) remote_->StopAll();  // rank 0 leaving early (an error): release the workers
  delete remote_;
  if (initialised_) MPI_Finalize();
}

RemoteWorkers* MpiSession::remote() {
  return remote_;
}

void MpiSession::Work(const EvaluateFn& evaluate) {
  MPI_Send(nullptr, 0, MPI_CHAR, 0, kRequest, MPI_COMM_WORLD);
  while (true) {
    int id = -1;
    MPI_Status status;
    MPI_Recv(&id, 1, MPI_INT, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kStop) return;
    const std::string message = std::to_string(id) + "\n" + evaluate(id);
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD);
  }
}

bool MpiSession::Built() {
  return true;
}

}  // namespace swz::cli
