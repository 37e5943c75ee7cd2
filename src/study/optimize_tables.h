// SPDX-License-Identifier: BSD-3-Clause
// The results of `swz optimize`: every evaluated design (evaluations.csv), the Pareto front (pareto.csv),
// the convergence per generation (convergence.csv), the `swz design` command of a design, summary.json.
// Everything here depends only on the evaluations, so that a study gives the same files on any thread
// count and after a resume.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/optimize_spec.h"
#include "study/sweep_records.h"

namespace swz::study {

/// One evaluated design, in the order the search asked for it (its id).
struct Evaluation {
  int id = 0;
  int generation = 0;          ///< The generation that asked (0: the initial population).
  std::vector<double> x;       ///< The decision vector (the varied parameters).
  std::vector<double> values;  ///< Every spec parameter (spec units).
  DesignRecord record;
  ObjectiveValues objectives;
  bool done = false;
};

struct ConvergenceRow {
  int generation = 0;
  long evaluations = 0, feasible = 0;
  std::vector<double> best;  ///< Per objective, the best feasible value so far (NaN: none yet).
  long pareto = 0;           ///< The size of the Pareto front so far.
};

/// Pareto front of the feasible evaluations in the objectives (one objective: its best ones).
std::vector<bool> ParetoOf(const OptimizeSpec& spec, const std::vector<Evaluation>& evaluations);
/// The front's ids by the first objective, best first (ties: the lower id).
std::vector<int> ParetoOrder(const OptimizeSpec& spec, const std::vector<Evaluation>& evaluations,
                             const std::vector<bool>& front);
/// The best design: the best in the first objective of the front (ties: the lower id); -1 when none is
/// feasible.
int BestOf(const OptimizeSpec& spec, const std::vector<Evaluation>& evaluations);
/// "cylinder_volume_deg2_m 1234.5678 (maximize)" for the best design so far; "" when none is feasible.
std::string BestText(const OptimizeSpec& spec, const std::vector<Evaluation>& evaluations);
/// "a_m = 0.5123, b_m = ...".
std::string DesignLabel(const OptimizeSpec& spec, const Evaluation& e);
ConvergenceRow ConvergenceAt(const OptimizeSpec& spec, const std::vector<Evaluation>& evaluations,
                             int generation);

std::string EvaluationsCsv(const OptimizeSpec& spec, const std::vector<Evaluation>& evaluations,
                           const std::vector<bool>& front);
/// The front's rows of evaluations.csv, in ParetoOrder.
std::string ParetoCsv(const OptimizeSpec& spec, const std::vector<Evaluation>& evaluations,
                      const std::vector<bool>& front);
std::string ConvergenceCsv(const OptimizeSpec& spec, const std::vector<ConvergenceRow>& rows);

/// The shell-quoted `swz design` command writing the design's URDF + SRDF (design_ID.urdf): the base
/// robot with every spec parameter, values written so that they read back to the same bits.
std::string DesignCommand(const OptimizeSpec& spec, const Evaluation& e);

/// summary.json without "spec" and "timings" (the command adds them).
nlohmann::json SummaryJson(const OptimizeSpec& spec, const RobotModel& base,
                           const std::vector<Evaluation>& evaluations, const std::vector<bool>& front,
                           int best, const std::vector<ConvergenceRow>& convergence);
double MeanDesignSeconds(const std::vector<Evaluation>& evaluations);

}  // namespace swz::study
