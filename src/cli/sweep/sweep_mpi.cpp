// SPDX-License-Identifier: BSD-3-Clause
// The only source file that includes MPI: the session of `swz sweep` and `swz optimize` under mpirun or
// srun. Rank 0 answers each request or result of a worker rank with the next design of the batch, as
// text (its id, then its payload), or leaves the rank idle until the next batch; a worker rank computes
// one design at a time until told to stop. Built when SWZ_MPI is on; sweep_mpi_none.cpp stands in
// otherwise.
#include <mpi.h>

#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "cli/sweep/sweep_mpi.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

enum Tag : int { kRequest = 1, kResult = 2, kDesign = 3, kStop = 4 };

/// Whether a process manager started us (OpenMPI's mpirun, PMIx or PMI as under srun, MPICH's hydra).
bool LaunchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"}) {
    if (std::getenv(name)) return true;
  }
  return false;
}

/// Receives the message `status` announces.
std::string Receive(const MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string message(static_cast<size_t>(count), '\0');
  MPI_Recv(message.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return message;
}

void Send(const std::string& message, int rank, int tag) {
  MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, rank, tag, MPI_COMM_WORLD);
}

}  // namespace

struct MpiSession::Remote : RemoteWorkers {
  explicit Remote(int size)
      : busy(static_cast<size_t>(size), false), stopped(static_cast<size_t>(size), false) {
    stopped[0] = true;
  }

  /// Gives the next design of the batch to `rank`, or leaves it idle (waiting for the next batch).
  void Serve(DesignDispenser& dispenser, int rank) {
    if (const std::optional<int> id = dispenser.Next()) {
      Send(std::to_string(*id) + "\n" + (payload ? (*payload)(*id) : std::to_string(*id)), rank, kDesign);
      busy[static_cast<size_t>(rank)] = true;
    } else {
      idle.insert(rank);
    }
  }

  bool Poll(DesignDispenser& dispenser, const RecordFn& record) override {
    bool handled = false;
    while (!idle.empty()) {  // a new batch: the ranks waiting since the last one first
      const int rank = *idle.begin();
      idle.erase(idle.begin());
      Serve(dispenser, rank);
      if (idle.count(rank)) break;  // nothing to hand out
      handled = true;
    }
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (!flag) return handled;
    const std::string message = Receive(status);
    busy[static_cast<size_t>(status.MPI_SOURCE)] = false;
    if (status.MPI_TAG == kResult) {
      const size_t newline = message.find('\n');
      record(std::stoi(message.substr(0, newline)), message.substr(newline + 1));
    }
    Serve(dispenser, status.MPI_SOURCE);
    return true;
  }

  bool Done() const override {
    for (bool b : busy) {
      if (b) return false;
    }
    return true;
  }

  /// Tells every rank to stop, once it has asked (its design in flight finished and dropped), so all can
  /// finalise.
  void StopAll() {
    for (size_t r = 1; r < stopped.size(); ++r) {
      if (idle.count(static_cast<int>(r))) {
        Send("", static_cast<int>(r), kStop);
        stopped[r] = true;
      }
    }
    while (true) {
      bool all = true;
      for (bool s : stopped) all = all && s;
      if (all) return;
      MPI_Status status;
      MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
      Receive(status);
      Send("", status.MPI_SOURCE, kStop);
      stopped[static_cast<size_t>(status.MPI_SOURCE)] = true;
    }
  }

  const PayloadFn* payload = nullptr;
  std::vector<bool> busy, stopped;
  std::set<int> idle;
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
  if (remote_) remote_->StopAll();  // also when rank 0 leaves early (an error): release the workers
  delete remote_;
  if (initialised_) MPI_Finalize();
}

RemoteWorkers* MpiSession::remote(const PayloadFn* payload) {
  if (remote_) remote_->payload = payload;
  return remote_;
}

void MpiSession::Work(const PayloadEvaluateFn& evaluate) {
  Send("", 0, kRequest);
  while (true) {
    MPI_Status status;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    const std::string message = Receive(status);
    if (status.MPI_TAG == kStop) return;
    const size_t newline = message.find('\n');
    Send(message.substr(0, newline) + "\n" + evaluate(message.substr(newline + 1)), 0, kResult);
  }
}

bool MpiSession::Built() {
  return true;
}

}  // namespace swz::cli
