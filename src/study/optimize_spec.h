// SPDX-License-Identifier: BSD-3-Clause
// The specification of `swz optimize` (JSON, docs/optimize.md): a sweep spec's robot, resolution and
// parameters (each range a bound of the search), plus the algorithm (pagmo2's NSGA-II, MOEA/D, CMA-ES,
// SADE or DE), its population and budget (generations or evaluations), the seed, the objectives chosen
// by name with their goals, and the constraints a design must meet.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "study/sweep_records.h"
#include "study/sweep_spec.h"

namespace swz::study {

enum class ObjectiveKind {
  kCylinderVolume,  ///< The largest certified cylinder's volume (deg^2 m), as designs.csv's.
  kRadiusAtHeight,  ///< The largest radius of a cylinder cylinder_height_m tall (deg).
  kSwzVolume,       ///< The SWZ's volume (deg^2 m).
  kFootprint,       ///< The base radius b (m).
  kLinkLength,      ///< l + r (m).
  kPlatformSize,    ///< The platform radius a (m).
};

struct Objective {
  ObjectiveKind kind = ObjectiveKind::kCylinderVolume;
  bool maximize = true;
  std::string name;    ///< As in the spec: "cylinder_volume", "link_length", ...
  std::string column;  ///< The CSV column, with its unit: "cylinder_volume_deg2_m", "l_plus_r_m", ...
};

/// The objective names a spec may give, in the order of ObjectiveKind.
const std::vector<std::string>& ObjectiveNames();

struct OptimizeSpec {
  SweepSpec sweep;        ///< Robot, resolution, parameters (ranges: the bounds; values: fixed).
  std::string algorithm;  ///< nsga2, moead (two or more objectives); cmaes, sade, de (one).
  int population = 0;
  int generations = 0;  ///< The budget: generations after the first population, or
  int evaluations = 0;  ///< designs computed (generations run until this many are reached).
  unsigned seed = 0;
  std::vector<Objective> objectives;
  std::optional<double> min_radius_at_height_deg;  ///< A constraint (needs cylinder_height_m).
  std::optional<double> min_cylinder_height_m;     ///< On the largest-volume cylinder.
  std::vector<int> varied;  ///< The parameters (indices into sweep.parameters) with min < max.
  std::string fingerprint;  ///< The sweep's fingerprint and the whole spec's.
};

/// Reads and checks a spec. @throws InputError, one line "FILE: key 'k': reason".
OptimizeSpec LoadOptimizeSpec(const std::string& path);

/// A decision vector (the varied parameters) as a design's values (every spec parameter, spec units).
std::vector<double> DesignValues(const OptimizeSpec& spec, const std::vector<double>& x);

/// The objectives' values of an evaluated design (spec units, the goals' own signs: a volume as it is),
/// and whether it is feasible: valid, with a cylinder, and meeting the constraints.
struct ObjectiveValues {
  std::vector<double> values;
  bool feasible = false;
  double violation = 0;  ///< How far from feasible (0 when feasible).
};
ObjectiveValues EvaluateObjectives(const OptimizeSpec& spec, const RobotModel& base,
                                   const std::vector<double>& design_values, const DesignEvaluation& e);

/// The values pagmo minimises: -value for a goal to maximise; an infeasible design is worse than every
/// feasible one (kInfeasible + violation in every objective).
std::vector<double> Fitness(const OptimizeSpec& spec, const ObjectiveValues& v);
inline constexpr double kInfeasible = 1e9;

}  // namespace swz::study
