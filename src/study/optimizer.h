// SPDX-License-Identifier: BSD-3-Clause
// The search of `swz optimize`, on pagmo2's algorithms (the only file that includes pagmo). The fitness
// of every candidate comes from `batch`, given all the candidates of a generation that are not yet known
// at once, so that they can be computed in parallel: through a pagmo batch fitness evaluator (pagmo::bfe)
// for the initial population and for NSGA-II, and for the algorithms that call the fitness one candidate
// at a time (CMA-ES, SADE, DE, MOEA/D) by replaying the generation: a copy of the algorithm runs it,
// unknown candidates given a placeholder fitness and collected; they are computed as one batch and the
// generation is run again from the same state, until a pass meets no unknown candidate, and that pass
// is kept. The candidates an algorithm draws do not depend on how the batches were computed, so a seed
// gives the same study on any thread or rank count, and one resumed from its journal.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace swz::study {

struct OptimizerSettings {
  std::string algorithm;  ///< nsga2, moead, cmaes, sade, de.
  int population = 0;
  unsigned seed = 0;
  std::vector<double> lower, upper;  ///< The decision vector's bounds.
  int objectives = 1;
};

/// The fitness (to minimise) of each decision vector of `xs`, in order; `generation` is the one that
/// asks (0: the initial population). May throw to stop the search (the exception is passed on).
using BatchFitness = std::function<std::vector<std::vector<double>>(
    const std::vector<std::vector<double>>& xs, int generation)>;
/// Called after each generation (0: the initial population) with the number of distinct candidates
/// evaluated so far; returns whether to run another generation.
using GenerationDone = std::function<bool(int generation, long evaluated)>;

/// Runs the search. @throws what `batch` throws; std::invalid_argument from pagmo for bad settings.
void RunOptimizer(const OptimizerSettings& settings, const BatchFitness& batch, const GenerationDone& done);

/// Whether this build has pagmo2 (false: RunOptimizer throws InputError saying how to get it).
bool OptimizerBuilt();

}  // namespace swz::study
