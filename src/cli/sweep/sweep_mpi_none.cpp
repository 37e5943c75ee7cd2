// SPDX-License-Identifier: BSD-3-Clause
// The MPI session of `swz sweep` and `swz optimize` in a build without MPI: always a single rank.
#include "cli/sweep/sweep_mpi.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies

struct MpiSession::Remote {};

MpiSession::MpiSession() = default;
MpiSession::~MpiSession() {
  // Nothing to finalise; the MPI build's fields stay unused here.
  static_cast<void>(initialised_);
  static_cast<void>(remote_);
}
RemoteWorkers* MpiSession::remote(const PayloadFn*) {
  return nullptr;
}
void MpiSession::Work(const PayloadEvaluateFn&) {}
bool MpiSession::Built() {
  return false;
}

}  // namespace swz::cli
