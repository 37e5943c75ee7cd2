// SPDX-License-Identifier: BSD-3-Clause
// The search of `swz optimize` in a build without pagmo2: it says how to get it.
#include "study/optimizer.h"

#include "swz/error.h"

namespace swz::study {

void RunOptimizer(const OptimizerSettings&, const BatchFitness&, const GenerationDone&) {
  throw InputError(
      "swz optimize: this swz was built without pagmo2; install libpagmo-dev (sudo apt-get install "
      "libpagmo-dev, or tools/install-deps.sh) "
      "and rebuild");
}

bool OptimizerBuilt() {
  return false;
}

}  // namespace swz::study
