// SPDX-License-Identifier: BSD-3-Clause
#include "study/sweep_records.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "study/csv_fields.h"
#include "swz/angles.h"

namespace swz::study {
namespace {

using nlohmann::json;

json CylinderJson(const std::optional<SwzCylinder>& c) {
  if (!c) return nullptr;
  return {{"radius_rad", c->radius_rad},
          {"z_min_m", c->z_min_m},
          {"z_max_m", c->z_max_m},
          {"first", c->first},
          {"last", c->last}};
}

std::optional<SwzCylinder> ParseCylinder(const json& j) {
  if (j.is_null()) return std::nullopt;
  SwzCylinder c;
  c.radius_rad = j.at("radius_rad").get<double>();
  c.z_min_m = j.at("z_min_m").get<double>();
  c.z_max_m = j.at("z_max_m").get<double>();
  c.first = j.at("first").get<int>();
  c.last = j.at("last").get<int>();
  return c;
}

LimitKind ParseLimit(const std::string& name) {
  for (const LimitKind kind : kAllLimitKinds) {
    if (name == LimitKindName(kind)) return kind;
  }
  throw std::runtime_error("unknown limit '" + name + "'");
}

}  // namespace

std::string CsvFixed(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v == 0 ? 0.0 : v);
  return buf;
}

std::string CylinderCells(const std::optional<SwzCylinder>& c, bool with_volume) {
  if (!c) return with_volume ? ",,,," : ",,,";
  std::string cells = CsvFixed(RadToDeg(c->radius_rad), 6) + "," + CsvFixed(c->height_m(), 6) + "," +
                      CsvFixed(c->z_min_m, 6) + "," + CsvFixed(c->z_max_m, 6);
  if (with_volume)
    cells += "," + CsvFixed(kPi * RadToDeg(c->radius_rad) * RadToDeg(c->radius_rad) * c->height_m(), 4);
  return cells;
}

std::string RecordJson(const DesignRecord& r) {
  const DesignEvaluation& e = r.evaluation;
  json curve = json::array();
  for (const DesignCurvePoint& p : e.curve) {
    curve.push_back(
        {p.z_m, p.centre_reachable ? 1 : 0, p.r_s1_rad, p.r_s2_rad, p.r_s3_rad, LimitKindName(p.s3_limit)});
  }
  const json j = {{"design_id", r.id},
                  {"rank", r.rank},
                  {"valid", e.valid},
                  {"reason", e.reason},
                  {"slices_assembled", e.slices_assembled},
                  {"swz_volume_rad2_m", e.swz_volume_rad2_m},
                  {"max_r_s3_rad", e.max_r_s3_rad},
                  {"largest_volume", CylinderJson(e.largest_volume)},
                  {"for_height", CylinderJson(e.for_height)},
                  {"wall_time_s", e.wall_time_s},
                  {"pose_evaluations", e.pose_evaluations},
                  {"curve", curve}};
  return j.dump(-1, ' ', false, json::error_handler_t::replace);  // a reason may quote non-UTF-8 paths
}

DesignRecord ParseRecord(const std::string& line) {
  try {
    const json j = json::parse(line);
    DesignRecord r;
    r.id = j.at("design_id").get<int>();
    r.rank = j.at("rank").get<int>();
    DesignEvaluation& e = r.evaluation;
    e.valid = j.at("valid").get<bool>();
    e.reason = j.at("reason").get<std::string>();
    e.slices_assembled = j.at("slices_assembled").get<int>();
    e.swz_volume_rad2_m = j.at("swz_volume_rad2_m").get<double>();
    e.max_r_s3_rad = j.at("max_r_s3_rad").get<double>();
    e.largest_volume = ParseCylinder(j.at("largest_volume"));
    e.for_height = ParseCylinder(j.at("for_height"));
    e.wall_time_s = j.at("wall_time_s").get<double>();
    e.pose_evaluations = j.at("pose_evaluations").get<long long>();
    for (const json& p : j.at("curve")) {
      DesignCurvePoint c;
      c.z_m = p.at(0).get<double>();
      c.centre_reachable = p.at(1).get<int>() != 0;
      c.r_s1_rad = p.at(2).get<double>();
      c.r_s2_rad = p.at(3).get<double>();
      c.r_s3_rad = p.at(4).get<double>();
      c.s3_limit = ParseLimit(p.at(5).get<std::string>());
      e.curve.push_back(c);
    }
    return r;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("malformed design record: ") + e.what());
  }
}

std::vector<bool> SweepParetoFront(const std::vector<DesignRecord>& records) {
  std::vector<double> radius, height;
  std::vector<bool> eligible;
  for (const DesignRecord& r : records) {
    const auto& c = r.evaluation.largest_volume;
    eligible.push_back(r.evaluation.valid && c.has_value());
    radius.push_back(c ? c->radius_rad : 0);
    height.push_back(c ? c->height_m() : 0);
  }
  return ParetoFront(radius, height, eligible);
}

std::string DesignsCsv(const SweepSpec& spec, const std::vector<SweepDesign>& designs,
                       const std::vector<DesignRecord>& records) {
  std::ostringstream out;
  out << "design_id";
  for (const SweepParameter& p : spec.parameters) out << "," << p.key;
  out << ",status,reason,slices,slices_assembled,swz_volume_deg2_m,max_r_s3_deg,"
         "cylinder_radius_deg,cylinder_height_m,cylinder_z_min_m,cylinder_z_max_m,cylinder_volume_deg2_m,"
         "radius_at_height_deg,radius_at_height_height_m,radius_at_height_z_min_m,radius_at_height_z_max_m,"
         "pareto\n";
  const std::vector<bool> front = SweepParetoFront(records);
  for (size_t k = 0; k < designs.size(); ++k) {
    const DesignEvaluation& e = records[k].evaluation;
    out << designs[k].id;
    for (double v : designs[k].values) out << "," << CsvFixed(v, 9);
    const double deg2 = RadToDeg(1) * RadToDeg(1);
    out << "," << (e.valid ? "ok" : "invalid") << "," << CsvField(e.reason) << "," << e.curve.size() << ","
        << e.slices_assembled << "," << CsvFixed(e.swz_volume_rad2_m * deg2, 4) << ","
        << CsvFixed(RadToDeg(e.max_r_s3_rad), 6) << "," << CylinderCells(e.largest_volume, true) << ","
        << CylinderCells(e.for_height, false) << "," << (front[k] ? 1 : 0) << "\n";
  }
  return out.str();
}

std::string CurvesCsv(const std::vector<DesignRecord>& records) {
  std::ostringstream out;
  out << "design_id,z_m,centre_reachable,r_s1_deg,r_s2_deg,r_s3_deg,s3_limit\n";
  for (const DesignRecord& r : records) {
    for (const DesignCurvePoint& p : r.evaluation.curve) {
      out << r.id << "," << CsvFixed(p.z_m, 6) << "," << (p.centre_reachable ? 1 : 0) << ","
          << CsvFixed(RadToDeg(p.r_s1_rad), 6) << "," << CsvFixed(RadToDeg(p.r_s2_rad), 6) << ","
          << CsvFixed(RadToDeg(p.r_s3_rad), 6) << "," << LimitKindName(p.s3_limit) << "\n";
    }
  }
  return out.str();
}

}  // namespace swz::study
