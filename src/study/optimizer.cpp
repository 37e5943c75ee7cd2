// SPDX-License-Identifier: BSD-3-Clause
#include "study/optimizer.h"

#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <utility>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

namespace swz::study {
namespace {

/// The exact bits of a decision vector: two candidates are the same design only when every bit agrees.
std::string Key(const double* x, size_t n) {
  return std::string(reinterpret_cast<const char*>(x), n * sizeof(double));
}

/// What the problem and the evaluator share (pagmo copies both).
struct Context {
  OptimizerSettings settings;
  BatchFitness batch;
  std::map<std::string, pagmo::vector_double> known;  ///< Fitness by Key.
  std::vector<pagmo::vector_double> unknown;          ///< Met in this pass, not known.
  std::set<std::string> unknown_keys;
  int generation = 0;
  long evaluated = 0;

  /// Computes the candidates of `xs` not yet known, as one batch.
  void Learn(const std::vector<pagmo::vector_double>& xs) {
    std::vector<std::vector<double>> todo;
    std::set<std::string> keys;
    for (const pagmo::vector_double& x : xs) {
      const std::string key = Key(x.data(), x.size());
      if (!known.count(key) && keys.insert(key).second) todo.push_back(x);
    }
    if (todo.empty()) return;
    const std::vector<std::vector<double>> f = batch(todo, generation);
    if (f.size() != todo.size()) throw std::logic_error("swz optimize: a batch's fitness count differs");
    for (size_t k = 0; k < todo.size(); ++k) known[Key(todo[k].data(), todo[k].size())] = f[k];
    evaluated += static_cast<long>(todo.size());
  }
};

/// The user-defined problem: a known fitness, or a placeholder (the candidate is collected).
struct Problem {
  std::shared_ptr<Context> context;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const std::string key = Key(x.data(), x.size());
    const auto it = context->known.find(key);
    if (it != context->known.end()) return it->second;
    if (context->unknown_keys.insert(key).second) context->unknown.push_back(x);
    return pagmo::vector_double(static_cast<size_t>(context->settings.objectives), 1e12);
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {context->settings.lower, context->settings.upper};
  }
  pagmo::vector_double::size_type get_nobj() const {
    return static_cast<pagmo::vector_double::size_type>(context->settings.objectives);
  }
  std::string get_name() const { return "swz optimize: certified safe working zones"; }
};

/// The user-defined batch fitness evaluator: every unknown candidate of the batch computed at once.
struct BatchEvaluator {
  std::shared_ptr<Context> context;
  pagmo::vector_double operator()(const pagmo::problem& problem, const pagmo::vector_double& dvs) const {
    const size_t nx = problem.get_nx(), n = nx ? dvs.size() / nx : 0;
    std::vector<pagmo::vector_double> xs;
    for (size_t k = 0; k < n; ++k) xs.emplace_back(dvs.begin() + k * nx, dvs.begin() + (k + 1) * nx);
    context->Learn(xs);
    pagmo::vector_double fvs;
    for (const pagmo::vector_double& x : xs) {
      const pagmo::vector_double& f = context->known.at(Key(x.data(), x.size()));
      fvs.insert(fvs.end(), f.begin(), f.end());
    }
    return fvs;
  }
  std::string get_name() const { return "swz optimize: designs over threads and MPI ranks"; }
};

pagmo::algorithm MakeAlgorithm(const OptimizerSettings& s, const pagmo::bfe& bfe) {
  // One generation per evolve call (the state carried over: "memory"); no early stop on tolerances.
  if (s.algorithm == "nsga2") {
    pagmo::nsga2 a(1u, 0.95, 10., 0.01, 50., s.seed);
    a.set_bfe(bfe);
    return pagmo::algorithm(a);
  }
  if (s.algorithm == "moead") {
    const auto neighbours = static_cast<pagmo::population::size_type>(std::min(20, s.population - 1));
    return pagmo::algorithm(
        pagmo::moead(1u, "low discrepancy", "tchebycheff", neighbours, 1.0, 0.5, 20., 0.9, 2u, true, s.seed));
  }
  if (s.algorithm == "cmaes")
    return pagmo::algorithm(pagmo::cmaes(1u, -1, -1, -1, -1, 0.5, 0, 0, true, true, s.seed));
  if (s.algorithm == "sade") return pagmo::algorithm(pagmo::sade(1u, 2u, 1u, 0, 0, true, s.seed));
  if (s.algorithm == "de") return pagmo::algorithm(pagmo::de(1u, 0.8, 0.9, 2u, 0, 0, s.seed));
  throw std::invalid_argument("unknown algorithm " + s.algorithm);
}

}  // namespace

void RunOptimizer(const OptimizerSettings& settings, const BatchFitness& batch, const GenerationDone& done) {
  auto context = std::make_shared<Context>();
  context->settings = settings;
  context->batch = batch;
  const pagmo::problem problem{Problem{context}};
  const pagmo::bfe bfe{BatchEvaluator{context}};
  pagmo::population population(problem, bfe, static_cast<pagmo::population::size_type>(settings.population),
                               settings.seed);
  pagmo::algorithm algorithm = MakeAlgorithm(settings, bfe);
  for (int generation = 1; done(generation - 1, context->evaluated); ++generation) {
    context->generation = generation;
    const long before = context->evaluated;
    while (true) {
      context->unknown.clear();
      context->unknown_keys.clear();
      pagmo::algorithm trial = algorithm;
      pagmo::population next = trial.evolve(population);
      if (context->unknown.empty()) {
        algorithm = std::move(trial);
        population = std::move(next);
        break;
      }
      context->Learn(context->unknown);
    }
    // A generation of known candidates only (the search has converged): another would be the same.
    if (context->evaluated == before) {
      done(generation, context->evaluated);
      return;
    }
  }
}

bool OptimizerBuilt() {
  return true;
}

}  // namespace swz::study
