// SPDX-License-Identifier: BSD-3-Clause
#include "study/optimize_tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>

#include "study/csv_fields.h"
#include "study/shell_words.h"
#include "swz/angles.h"
#include "swz/version.h"

namespace swz::study {
namespace {

using nlohmann::json;

/// The shortest decimal that reads back to the same double.
std::string Exact(double v) {
  char buf[48];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

/// The minimised value of objective k (pagmo's sign).
double Minimised(const OptimizeSpec& spec, const Evaluation& e, size_t k) {
  return spec.objectives[k].maximize ? -e.objectives.values[k] : e.objectives.values[k];
}

bool Dominates(const OptimizeSpec& spec, const Evaluation& a, const Evaluation& b) {
  bool better = false;
  for (size_t k = 0; k < spec.objectives.size(); ++k) {
    const double fa = Minimised(spec, a, k), fb = Minimised(spec, b, k);
    if (fa > fb) return false;
    better = better || fa < fb;
  }
  return better;
}

std::vector<bool> FrontOf(const OptimizeSpec& spec, const std::vector<Evaluation>& evaluations,
                          size_t count) {
  std::vector<bool> front(count, false);
  for (size_t i = 0; i < count; ++i) {
    if (!evaluations[i].objectives.feasible) continue;
    bool dominated = false;
    for (size_t j = 0; j < count && !dominated; ++j) {
      dominated =
          j != i && evaluations[j].objectives.feasible && Dominates(spec, evaluations[j], evaluations[i]);
    }
    front[i] = !dominated;
  }
  return front;
}

const char* Goal(const Objective& o) {
  return o.maximize ? "maximize" : "minimize";
}

std::string RowCells(const OptimizeSpec& spec, const Evaluation& ev, bool on_front) {
  const DesignEvaluation& e = ev.record.evaluation;
  std::ostringstream out;
  out << ev.id << "," << ev.generation;
  for (double v : ev.values) out << "," << CsvFixed(v, 9);
  out << "," << (e.valid ? "ok" : "invalid") << "," << CsvField(e.reason) << ","
      << (ev.objectives.feasible ? 1 : 0) << "," << CsvFixed(ev.objectives.violation, 6);
  for (double v : ev.objectives.values) out << "," << CsvFixed(v, 6);
  const double deg2 = RadToDeg(1) * RadToDeg(1);
  out << "," << e.curve.size() << "," << e.slices_assembled << "," << CsvFixed(e.swz_volume_rad2_m * deg2, 4)
      << "," << CsvFixed(RadToDeg(e.max_r_s3_rad), 6) << "," << CylinderCells(e.largest_volume, true) << ","
      << CylinderCells(e.for_height, false) << "," << (on_front ? 1 : 0) << "\n";
  static_cast<void>(spec);
  return out.str();
}

std::string Header(const OptimizeSpec& spec) {
  std::string h = "evaluation_id,generation";
  for (const SweepParameter& p : spec.sweep.parameters) h += "," + p.key;
  h += ",status,reason,feasible,violation";
  for (const Objective& o : spec.objectives) h += ",objective_" + o.column;
  h += ",slices,slices_assembled,swz_volume_deg2_m,max_r_s3_deg,cylinder_radius_deg,cylinder_height_m,"
       "cylinder_z_min_m,cylinder_z_max_m,cylinder_volume_deg2_m,radius_at_height_deg,radius_at_height_"
       "height_m,"
       "radius_at_height_z_min_m,radius_at_height_z_max_m,pareto\n";
  return h;
}

json CylinderJson(const std::optional<SwzCylinder>& c) {
  if (!c) return nullptr;
  return {{"radius_deg", RadToDeg(c->radius_rad)},
          {"height_m", c->height_m()},
          {"z_min_m", c->z_min_m},
          {"z_max_m", c->z_max_m}};
}

json DesignJson(const OptimizeSpec& spec, const Evaluation& e) {
  json parameters, objectives;
  for (size_t j = 0; j < spec.sweep.parameters.size(); ++j)
    parameters[spec.sweep.parameters[j].key] = e.values[j];
  for (size_t k = 0; k < spec.objectives.size(); ++k)
    objectives[spec.objectives[k].column] = e.objectives.values[k];
  return {{"evaluation_id", e.id},
          {"generation", e.generation},
          {"parameters", parameters},
          {"objectives", objectives},
          {"cylinder", CylinderJson(e.record.evaluation.largest_volume)},
          {"radius_at_height", CylinderJson(e.record.evaluation.for_height)},
          {"design_command", DesignCommand(spec, e)}};
}

}  // namespace

std::vector<bool> ParetoOf(const OptimizeSpec& spec, const std::vector<Evaluation>& evaluations) {
  return FrontOf(spec, evaluations, evaluations.size());
}

std::vector<int> ParetoOrder(const OptimizeSpec& spec, const std::vector<Evaluation>& evaluations,
                             const std::vector<bool>& front) {
  std::vector<int> ids;
  for (size_t k = 0; k < front.size(); ++k) {
    if (front[k]) ids.push_back(static_cast<int>(k));
  }
  std::stable_sort(ids.begin(), ids.end(), [&](int a, int b) {
    return Minimised(spec, evaluations[static_cast<size_t>(a)], 0) <
           Minimised(spec, evaluations[static_cast<size_t>(b)], 0);
  });
  return ids;
}

int BestOf(const OptimizeSpec& spec, const std::vector<Evaluation>& evaluations) {
  const std::vector<int> order = ParetoOrder(spec, evaluations, ParetoOf(spec, evaluations));
  return order.empty() ? -1 : order.front();
}

std::string BestText(const OptimizeSpec& spec, const std::vector<Evaluation>& evaluations) {
  const int best = BestOf(spec, evaluations);
  if (best < 0) return "";
  std::string text;
  char buf[128];
  for (size_t k = 0; k < spec.objectives.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%s%s %.6g (%s)", k ? ", " : "", spec.objectives[k].column.c_str(),
                  evaluations[static_cast<size_t>(best)].objectives.values[k], Goal(spec.objectives[k]));
    text += buf;
  }
  return text;
}

std::string DesignLabel(const OptimizeSpec& spec, const Evaluation& e) {
  std::string label;
  char buf[96];
  for (size_t j = 0; j < spec.sweep.parameters.size(); ++j) {
    std::snprintf(buf, sizeof buf, "%s%s = %.6f", j ? ", " : "", spec.sweep.parameters[j].key.c_str(),
                  e.values[j]);
    label += buf;
  }
  return label;
}

ConvergenceRow ConvergenceAt(const OptimizeSpec& spec, const std::vector<Evaluation>& evaluations,
                             int generation) {
  ConvergenceRow row;
  row.generation = generation;
  row.evaluations = static_cast<long>(evaluations.size());
  row.best.assign(spec.objectives.size(), std::numeric_limits<double>::quiet_NaN());
  for (const Evaluation& e : evaluations) {
    if (!e.objectives.feasible) continue;
    ++row.feasible;
    for (size_t k = 0; k < spec.objectives.size(); ++k) {
      const double v = e.objectives.values[k];
      if (std::isnan(row.best[k]) || (spec.objectives[k].maximize ? v > row.best[k] : v < row.best[k]))
        row.best[k] = v;
    }
  }
  const std::vector<bool> front = ParetoOf(spec, evaluations);
  row.pareto = static_cast<long>(std::count(front.begin(), front.end(), true));
  return row;
}

std::string EvaluationsCsv(const OptimizeSpec& spec, const std::vector<Evaluation>& evaluations,
                           const std::vector<bool>& front) {
  std::string text = Header(spec);
  for (size_t k = 0; k < evaluations.size(); ++k) text += RowCells(spec, evaluations[k], front[k]);
  return text;
}

std::string ParetoCsv(const OptimizeSpec& spec, const std::vector<Evaluation>& evaluations,
                      const std::vector<bool>& front) {
  std::string text = Header(spec);
  for (const int id : ParetoOrder(spec, evaluations, front))
    text += RowCells(spec, evaluations[static_cast<size_t>(id)], true);
  return text;
}

std::string ConvergenceCsv(const OptimizeSpec& spec, const std::vector<ConvergenceRow>& rows) {
  std::string text = "generation,evaluations,feasible_evaluations";
  for (const Objective& o : spec.objectives) text += ",best_" + o.column;
  text += ",pareto_designs\n";
  for (const ConvergenceRow& r : rows) {
    text +=
        std::to_string(r.generation) + "," + std::to_string(r.evaluations) + "," + std::to_string(r.feasible);
    for (double v : r.best) text += "," + (std::isnan(v) ? std::string() : CsvFixed(v, 6));
    text += "," + std::to_string(r.pareto) + "\n";
  }
  return text;
}

std::string DesignCommand(const OptimizeSpec& spec, const Evaluation& e) {
  namespace fs = std::filesystem;
  std::string command =
      "swz design " + ShellQuoted(fs::absolute(spec.sweep.robot_path).lexically_normal().string());
  if (!spec.sweep.srdf_path.empty())
    command += " --srdf " + ShellQuoted(fs::absolute(spec.sweep.srdf_path).lexically_normal().string());
  if (spec.sweep.no_srdf) command += " --no-srdf";
  command += std::string(" --branch ") + WorkingModeName(spec.sweep.design.run.slice.mode) + " --cone-axis " +
             (spec.sweep.design.cone_axis == ConeAxis::kFixed ? "fixed" : "reaim");
  static const std::vector<std::pair<std::string, std::string>> options = {
      {"a_m", "--a"},
      {"b_m", "--b"},
      {"l_m", "--l"},
      {"r_m", "--r"},
      {"ball_max_tilt_deg", "--cone"},
      {"link_section_scale", "--section-scale"},
      {"active_lower_deg", "--active-lower"},
      {"active_upper_deg", "--active-upper"},
      {"passive_lower_deg", "--passive-lower"},
      {"passive_upper_deg", "--passive-upper"}};
  for (size_t j = 0; j < spec.sweep.parameters.size(); ++j) {
    for (const auto& [key, option] : options) {
      if (key == spec.sweep.parameters[j].key)
        command += " " + option + " " + ShellQuoted(Exact(e.values[j]));
    }
  }
  return command + " --out " + ShellQuoted("design_" + std::to_string(e.id) + ".urdf");
}

json SummaryJson(const OptimizeSpec& spec, const RobotModel& base, const std::vector<Evaluation>& evaluations,
                 const std::vector<bool>& front, int best, const std::vector<ConvergenceRow>& convergence) {
  json objectives = json::array();
  for (const Objective& o : spec.objectives)
    objectives.push_back({{"name", o.name}, {"goal", Goal(o)}, {"column", "objective_" + o.column}});
  json bounds;
  for (const SweepParameter& p : spec.sweep.parameters) bounds[p.key] = {p.min, p.max};
  long feasible = 0;
  for (const Evaluation& e : evaluations) feasible += e.objectives.feasible;
  json pareto = json::array();
  for (const int id : ParetoOrder(spec, evaluations, front))
    pareto.push_back(DesignJson(spec, evaluations[static_cast<size_t>(id)]));
  const RunOptions& run = spec.sweep.design.run;
  return {
      {"software", {{"name", "swz"}, {"version", SWZ_VERSION_STRING}}},
      {"robot", spec.sweep.robot_path},
      {"srdf", base.srdf_path.empty() ? json(nullptr) : json(base.srdf_path)},
      {"fingerprint", spec.fingerprint},
      {"algorithm", spec.algorithm},
      {"population", spec.population},
      {"seed", spec.seed},
      {"budget",
       spec.generations ? json{{"generations", spec.generations}} : json{{"evaluations", spec.evaluations}}},
      {"objectives", objectives},
      {"constraints",
       {{"assembles", true},
        {"min_radius_at_height_deg",
         spec.min_radius_at_height_deg ? json(*spec.min_radius_at_height_deg) : json(nullptr)},
        {"min_cylinder_height_m",
         spec.min_cylinder_height_m ? json(*spec.min_cylinder_height_m) : json(nullptr)}}},
      {"bounds", bounds},
      {"branch", WorkingModeName(run.slice.mode)},
      {"resolution", StudyResolutionJson(run, spec.sweep.design.z_max_is_reach)},
      {"cylinder_height_m",
       spec.sweep.design.cylinder_height_m ? json(*spec.sweep.design.cylinder_height_m) : json(nullptr)},
      {"evaluations", evaluations.size()},
      {"feasible_evaluations", feasible},
      {"generations", convergence.empty() ? 0 : convergence.back().generation},
      {"best_design", best >= 0 ? DesignJson(spec, evaluations[static_cast<size_t>(best)]) : json(nullptr)},
      {"pareto", pareto},
      {"tables",
       {{"evaluations", "evaluations.csv"},
        {"pareto", "pareto.csv"},
        {"convergence", "convergence.csv"},
        {"design_commands", "design_commands.sh"},
        {"journal", "journal.jsonl"}}}};
}

double MeanDesignSeconds(const std::vector<Evaluation>& evaluations) {
  double total = 0;
  for (const Evaluation& e : evaluations) total += e.record.evaluation.wall_time_s;
  return evaluations.empty() ? 0.0 : total / static_cast<double>(evaluations.size());
}

}  // namespace swz::study
