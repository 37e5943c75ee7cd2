// SPDX-License-Identifier: BSD-3-Clause
#include "results/results_folder.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/file_fingerprint.h"
#include "io/input_limits.h"
#include "swz/angles.h"
#include "swz/error.h"

namespace swz {
namespace {

namespace fs = std::filesystem;

std::string Text(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

/// Field `key` of `j` as a finite number.
double Number(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number() || !std::isfinite(j[key].get<double>())) {
    throw InputError(where + ": '" + key + "' must be a finite number");
  }
  return j[key].get<double>();
}

Eigen::Vector2d PairDeg(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != 2 || !j[key][0].is_number() ||
      !j[key][1].is_number() || !std::isfinite(j[key][0].get<double>()) ||
      !std::isfinite(j[key][1].get<double>())) {
    throw InputError(where + ": '" + key + "' must be [alpha_deg, beta_deg]");
  }
  return {DegToRad(j[key][0].get<double>()), DegToRad(j[key][1].get<double>())};
}

}  // namespace

std::optional<nlohmann::json> ReadJsonObject(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  try {
    CheckFileSize(path, kJsonLimits);
    std::ostringstream text;
    text << in.rdbuf();
    CheckJsonLimits(text.str(), path, kJsonLimits);
    nlohmann::json j = nlohmann::json::parse(text.str());
    if (!j.is_object()) return std::nullopt;
    return j;
  } catch (const InputError&) {
    return std::nullopt;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

nlohmann::json CheckRunSummary(const std::string& dir) {
  const std::string path = (fs::path(dir) / "summary.json").string();
  const std::string table = (fs::path(dir) / "slices.csv").string();
  const std::optional<nlohmann::json> s = ReadJsonObject(path);
  if (!s) throw InputError(path + ": cannot read the run's summary (run swz run --out " + dir + " first)");
  if (!s->value("complete", false)) throw InputError(path + ": the run is not complete (swz run --resume)");
  if (!s->contains("table_fnv1a64")) {
    throw InputError(path + ": no table_fnv1a64 (written by an older swz): run swz run --out " + dir +
                     " again");
  }
  std::error_code ec;
  if (!fs::exists(table, ec)) {
    throw InputError(table + ": missing: the run of " + path + " wrote its table to '" + Text(*s, "table") +
                     "'");
  }
  if (Text(*s, "table_fnv1a64") != FileFingerprint(table)) {
    throw InputError(table + ": not the table of " + path + " (its content differs from the run's " +
                     Text(*s, "table") + "): the folder mixes two runs; run swz run --out " + dir + " again");
  }
  return *s;
}

std::vector<ConvexSolid> ParseProvenSolids(const nlohmann::json& solids, const std::string& path) {
  std::vector<ConvexSolid> out;
  for (size_t i = 0; i < solids.size(); ++i) {
    const nlohmann::json& e = solids[i];
    const std::string where = path + ": solids[" + std::to_string(i) + "]";
    const std::string kind = e.is_object() ? e.value("kind", std::string()) : std::string();
    ConvexSolid s;
    s.z_min_m = Number(e, "z_min_m", where);
    s.z_max_m = Number(e, "z_max_m", where);
    if (kind == "centred_cylinder" || kind == "tilted_cylinder") {
      s.kind = kind == "centred_cylinder" ? SolidKind::kCentredCylinder : SolidKind::kTiltedCylinder;
      s.radius_rad = DegToRad(Number(e, "radius_deg", where));
      if (s.kind == SolidKind::kTiltedCylinder) {
        s.axis_lo_rad = PairDeg(e, "axis_at_z_min_deg", where);
        s.axis_hi_rad = PairDeg(e, "axis_at_z_max_deg", where);
      }
    } else if (kind == "elliptic_cylinder") {
      s.kind = SolidKind::kEllipticCylinder;
      s.ellipse = {DegToRad(Number(e, "a_deg", where)), DegToRad(Number(e, "b_deg", where)),
                   DegToRad(Number(e, "angle_deg", where))};
    } else if (kind == "convex_prism") {
      s.kind = SolidKind::kConvexPrism;
      if (!e.contains("vertex_radius_deg") || !e["vertex_radius_deg"].is_array() ||
          e["vertex_radius_deg"].size() < 3) {
        throw InputError(where + ": 'vertex_radius_deg' must list at least 3 radii");
      }
      for (const nlohmann::json& r : e["vertex_radius_deg"]) {
        if (!r.is_number() || !std::isfinite(r.get<double>()) || r.get<double>() < 0) {
          throw InputError(where + ": 'vertex_radius_deg' must hold finite radii >= 0");
        }
        SliceRadius v;
        v.radius_rad = DegToRad(r.get<double>());
        s.polygon.push_back(v);
      }
    } else {
      throw InputError(where + ": unknown kind '" + kind + "'");
    }
    out.push_back(s.Scaled(1 - 1e-12));
  }
  return out;
}

}  // namespace swz
