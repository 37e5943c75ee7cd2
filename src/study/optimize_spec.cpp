// SPDX-License-Identifier: BSD-3-Clause
#include "study/optimize_spec.h"

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "study/checksum.h"
#include "swz/angles.h"
#include "swz/error.h"

namespace swz::study {
namespace {

using nlohmann::json;

struct ObjectiveInfo {
  ObjectiveKind kind;
  const char* name;
  const char* column;
};

const std::vector<ObjectiveInfo>& Objectives() {
  static const std::vector<ObjectiveInfo> all = {
      {ObjectiveKind::kCylinderVolume, "cylinder_volume", "cylinder_volume_deg2_m"},
      {ObjectiveKind::kRadiusAtHeight, "radius_at_height", "radius_at_height_deg"},
      {ObjectiveKind::kSwzVolume, "swz_volume", "swz_volume_deg2_m"},
      {ObjectiveKind::kFootprint, "footprint", "b_m"},
      {ObjectiveKind::kLinkLength, "link_length", "l_plus_r_m"},
      {ObjectiveKind::kPlatformSize, "platform_size", "a_m"}};
  return all;
}

[[noreturn]] void Fail(const std::string& file, const std::string& key, const std::string& why) {
  throw InputError(file + ": key '" + key + "': " + why);
}

long long Integer(const std::string& file, const json& root, const std::string& key, long long lo,
                  long long hi) {
  const json& v = root.at(key);
  if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi) {
    Fail(file, key,
         "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + v.dump());
  }
  return v.get<long long>();
}

double NonNegative(const std::string& file, const json& object, const std::string& name,
                   const std::string& key) {
  const json& v = object.at(name);
  if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0)
    Fail(file, key, "must be a number >= 0, got " + v.dump());
  return v.get<double>();
}

}  // namespace

const std::vector<std::string>& ObjectiveNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const ObjectiveInfo& o : Objectives()) n.push_back(o.name);
    return n;
  }();
  return names;
}

OptimizeSpec LoadOptimizeSpec(const std::string& path) {
  const json root = ReadJsonFile(path);
  OptimizeSpec spec;
  const std::set<std::string> own = {"algorithm", "population", "generations", "evaluations",
                                     "seed",      "objectives", "constraints"};
  spec.sweep = SweepSpecFromJson(path, root, own);
  for (const char* key : {"algorithm", "population", "objectives"}) {
    if (!root.contains(key)) Fail(path, key, "missing");
  }
  // The algorithm and its population.
  const json& algorithm = root["algorithm"];
  static const std::set<std::string> multi = {"nsga2", "moead"}, single = {"cmaes", "sade", "de"};
  if (!algorithm.is_string() ||
      (!multi.count(algorithm.get<std::string>()) && !single.count(algorithm.get<std::string>()))) {
    Fail(path, "algorithm",
         "must be one of nsga2, moead (multi-objective), cmaes, sade, de, got " + algorithm.dump());
  }
  spec.algorithm = algorithm.get<std::string>();
  spec.population = static_cast<int>(Integer(path, root, "population", 1, 100000));
  // The smallest populations pagmo's algorithms accept (NSGA-II: a multiple of 4).
  const int least = spec.algorithm == "sade" ? 7 : spec.algorithm == "moead" ? 2 : 5;
  if (spec.population < least) {
    Fail(path, "population",
         spec.algorithm + " needs at least " + std::to_string(least) + ", got " +
             std::to_string(spec.population));
  }
  if (spec.algorithm == "nsga2" && (spec.population % 4 != 0 || spec.population < 8))
    Fail(path, "population",
         "nsga2 needs a multiple of 4, at least 8, got " + std::to_string(spec.population));
  // The budget: one of generations, evaluations.
  if (root.contains("generations") == root.contains("evaluations"))
    Fail(path, "generations", "give one budget: 'generations' or 'evaluations'");
  if (root.contains("generations")) {
    spec.generations = static_cast<int>(Integer(path, root, "generations", 1, 1000000));
  } else {
    spec.evaluations = static_cast<int>(Integer(path, root, "evaluations", 1, 10000000));
    if (spec.evaluations < spec.population) {
      Fail(path, "evaluations",
           std::to_string(spec.evaluations) + " is fewer than the population (" +
               std::to_string(spec.population) + ")");
    }
  }
  spec.seed = root.contains("seed") ? static_cast<unsigned>(Integer(path, root, "seed", 0, 4294967295LL)) : 0;
  // The objectives.
  const json& objectives = root["objectives"];
  if (!objectives.is_array() || objectives.empty())
    Fail(path, "objectives", "must be a non-empty list of {\"name\": ..., \"goal\": ...}");
  std::set<std::string> seen;
  for (size_t k = 0; k < objectives.size(); ++k) {
    const std::string key = "objectives[" + std::to_string(k) + "]";
    const json& o = objectives[k];
    if (!o.is_object() || !o.contains("name") || !o["name"].is_string())
      Fail(path, key, "must be an object with a \"name\" (and a \"goal\")");
    for (const auto& [name, value] : o.items()) {
      static_cast<void>(value);
      if (name != "name" && name != "goal") Fail(path, key + "." + name, "unknown key (expected name, goal)");
    }
    const std::string name = o["name"].get<std::string>();
    Objective objective;
    bool known = false;
    std::string names;
    for (const ObjectiveInfo& info : Objectives()) {
      names += (names.empty() ? "" : ", ") + std::string(info.name);
      if (name != info.name) continue;
      known = true;
      objective.kind = info.kind;
      objective.name = info.name;
      objective.column = info.column;
    }
    if (!known)
      Fail(path, key + ".name", "unknown objective \"" + name + "\" (expected one of " + names + ")");
    if (!seen.insert(name).second) Fail(path, key + ".name", "\"" + name + "\" is given twice");
    if (!o.contains("goal")) Fail(path, key + ".goal", "missing (maximize or minimize)");
    const json& goal = o["goal"];
    const std::string g = goal.is_string() ? goal.get<std::string>() : "";
    if (g == "maximize" || g == "maximise") {
      objective.maximize = true;
    } else if (g == "minimize" || g == "minimise") {
      objective.maximize = false;
    } else {
      Fail(path, key + ".goal", "must be \"maximize\" or \"minimize\", got " + goal.dump());
    }
    if (objective.kind == ObjectiveKind::kRadiusAtHeight && !spec.sweep.design.cylinder_height_m)
      Fail(path, key + ".name", "radius_at_height needs the spec's cylinder_height_m");
    spec.objectives.push_back(objective);
  }
  const bool is_multi = multi.count(spec.algorithm) > 0;
  if (is_multi && spec.objectives.size() < 2) {
    Fail(path, "objectives",
         spec.algorithm + " is multi-objective: give two or more (or use cmaes, sade, de)");
  }
  if (!is_multi && spec.objectives.size() != 1) {
    Fail(path, "objectives",
         spec.algorithm + " is single-objective: give one (or use nsga2, moead), got " +
             std::to_string(spec.objectives.size()));
  }
  // The constraints (a design that does not assemble is always infeasible).
  if (root.contains("constraints")) {
    const json& c = root["constraints"];
    if (!c.is_object()) Fail(path, "constraints", "must be an object");
    for (const auto& [name, value] : c.items()) {
      static_cast<void>(value);
      const std::string key = "constraints." + name;
      if (name == "min_radius_at_height_deg") {
        if (!spec.sweep.design.cylinder_height_m) Fail(path, key, "needs the spec's cylinder_height_m");
        spec.min_radius_at_height_deg = NonNegative(path, c, name, key);
      } else if (name == "min_cylinder_height_m") {
        spec.min_cylinder_height_m = NonNegative(path, c, name, key);
      } else if (name == "assembles") {
        if (c[name] != true)
          Fail(path, key, "must be true (a design that does not assemble is never feasible)");
      } else {
        Fail(path, key,
             "unknown key (expected one of assembles, min_cylinder_height_m, min_radius_at_height_deg)");
      }
    }
  }
  for (size_t j = 0; j < spec.sweep.parameters.size(); ++j) {
    if (spec.sweep.parameters[j].min < spec.sweep.parameters[j].max)
      spec.varied.push_back(static_cast<int>(j));
  }
  if (spec.varied.empty()) Fail(path, "parameters", "no parameter has a range to search (min < max)");
  spec.fingerprint = Fnv1a64Hex(spec.sweep.fingerprint + " optimize " + root.dump());
  return spec;
}

std::vector<double> DesignValues(const OptimizeSpec& spec, const std::vector<double>& x) {
  std::vector<double> values;
  for (const SweepParameter& p : spec.sweep.parameters) values.push_back(p.min);
  for (size_t k = 0; k < spec.varied.size(); ++k) values[static_cast<size_t>(spec.varied[k])] = x[k];
  return values;
}

ObjectiveValues EvaluateObjectives(const OptimizeSpec& spec, const RobotModel& base,
                                   const std::vector<double>& design_values, const DesignEvaluation& e) {
  SweepDesign design;
  design.values = design_values;
  const DesignParameters p = ToDesignParameters(spec.sweep, design);
  const double a = p.platform_radius_m.value_or(base.platform_radius_m),
               b = p.base_radius_m.value_or(base.base_radius_m),
               l = p.active_length_m.value_or(base.active_length_m),
               r = p.passive_length_m.value_or(base.passive_length_m);
  const double deg2 = RadToDeg(1) * RadToDeg(1);
  ObjectiveValues out;
  const bool has_cylinder = e.valid && e.largest_volume.has_value();
  for (const Objective& o : spec.objectives) {
    double v = 0;
    switch (o.kind) {
      case ObjectiveKind::kCylinderVolume:
        v = has_cylinder ? kPi * RadToDeg(e.largest_volume->radius_rad) *
                               RadToDeg(e.largest_volume->radius_rad) * e.largest_volume->height_m()
                         : 0;
        break;
      case ObjectiveKind::kRadiusAtHeight:
        v = e.valid && e.for_height ? RadToDeg(e.for_height->radius_rad) : 0;
        break;
      case ObjectiveKind::kSwzVolume: v = e.valid ? e.swz_volume_rad2_m * deg2 : 0; break;
      case ObjectiveKind::kFootprint: v = b; break;
      case ObjectiveKind::kLinkLength: v = l + r; break;
      case ObjectiveKind::kPlatformSize: v = a; break;
    }
    out.values.push_back(v);
  }
  if (!has_cylinder) {
    out.violation = 1000;
  } else {
    if (spec.min_radius_at_height_deg) {
      const double got = e.for_height ? RadToDeg(e.for_height->radius_rad) : -1;
      out.violation += std::max(0.0, *spec.min_radius_at_height_deg - got);
      if (!e.for_height) out.violation += 1;
    }
    if (spec.min_cylinder_height_m)
      out.violation += std::max(0.0, *spec.min_cylinder_height_m - e.largest_volume->height_m());
  }
  out.feasible = out.violation == 0;
  return out;
}

std::vector<double> Fitness(const OptimizeSpec& spec, const ObjectiveValues& v) {
  std::vector<double> f;
  for (size_t k = 0; k < spec.objectives.size(); ++k) {
    f.push_back(v.feasible ? (spec.objectives[k].maximize ? -v.values[k] : v.values[k])
                           : kInfeasible + v.violation);
  }
  return f;
}

}  // namespace swz::study
