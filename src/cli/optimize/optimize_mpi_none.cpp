// SPDX-License-Identifier: BSD-3-Clause
// The MPI ranks of `swz optimize` in a build without MPI: always a single rank.
#include "cli/optimize/optimize_mpi.h"

namespace swz::cli {

struct OptimizeMpi::Remote {};

OptimizeMpi::OptimizeMpi() = default;
OptimizeMpi::~OptimizeMpi() {
  static_cast<void>(initialised_);
  static_cast<void>(remote_);
}
RemoteWorkers* OptimizeMpi::remote(const PayloadFn*) {
  return nullptr;
}
void OptimizeMpi::Work(const PayloadEvaluateFn&) {}

}  // namespace swz::cli
