// SPDX-License-Identifier: BSD-3-Clause
#include "cli/io/run_folder.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "io/input_limits.h"
#include "results/results_folder.h"
#include "study/checksum.h"
#include "swz/error.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

namespace fs = std::filesystem;

std::string InDir(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / name).string();
}

std::string Text(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

RunOrigin OriginOf(const RobotModel& model, const std::string& branch) {
  return {FileFingerprint(model.source_path), FileFingerprint(model.srdf_path), MeshesFingerprint(model),
          branch};
}

std::string OriginMismatch(const RunOrigin& a, const RunOrigin& b) {
  if (a.urdf_fnv1a64 != b.urdf_fnv1a64) return "its robot's URDF differs (another robot, or an edited one)";
  if (a.meshes_fnv1a64 != b.meshes_fnv1a64) return "its robot's collision meshes differ";
  if (a.srdf_fnv1a64 != b.srdf_fnv1a64) return "its SRDF differs (or one of the two has none)";
  if (a.branch != b.branch) return "its branch is '" + a.branch + "', not '" + b.branch + "'";
  return "";
}

nlohmann::json RobotFingerprintsJson(const RobotModel& model) {
  return {{"urdf_fnv1a64", FileFingerprint(model.source_path)},
          {"srdf_file", model.srdf_path},
          {"srdf_fnv1a64", FileFingerprint(model.srdf_path)},
          {"meshes_fnv1a64", MeshesFingerprint(model)}};
}

double RoundedDecimal(double x, int digits) {
  if (!std::isfinite(x) || x == 0) return x;
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", digits, x);
  return std::strtod(text, nullptr);
}

double RoundedDown(double x, int digits) {
  double y = RoundedDecimal(x, digits);
  if (!(y > x)) return y;
  // One unit of the last digit down, from the rounded decimal (then at most x).
  const int exponent = static_cast<int>(std::floor(std::log10(std::fabs(x))));
  y -= std::pow(10.0, exponent - digits + 1);
  y = RoundedDecimal(y, digits);
  return y > x ? std::nextafter(x, -INFINITY) : y;
}

void RoundNumbers(nlohmann::json* j, int digits) {
  if (j->is_number_float()) {
    const double x = j->get<double>();
    // Below 1e-12 (deg, m, s) a value is rounding noise, e.g. beta = 1.2e-14 deg of a pose at 180 deg.
    *j = std::fabs(x) < 1e-12 ? 0.0 : RoundedDecimal(x, digits);
  } else if (j->is_structured()) {
    for (nlohmann::json& child : *j) RoundNumbers(&child, digits);
  }
}

namespace {

/// x in as few significant digits as round-trip (std::to_chars), written as nlohmann writes a double:
/// fixed with at least one decimal for exponents -5..15 (0.0005, 120.0), scientific beyond (1e-09).
std::string ShortestNumber(double x) {
  char scientific[64];
  const std::to_chars_result r =
      std::to_chars(scientific, scientific + sizeof scientific, x, std::chars_format::scientific);
  const std::string text(scientific, r.ptr);
  const size_t e = text.find('e');
  if (e == std::string::npos) return text;  // inf or nan: not in JSON
  int digits = 0;
  for (size_t i = 0; i < e; ++i) digits += text[i] >= '0' && text[i] <= '9';
  const int exponent = std::atoi(text.c_str() + e + 1);
  if (exponent < -5 || exponent > 15) return text;
  char fixed[64];
  std::snprintf(fixed, sizeof fixed, "%.*f", std::max(1, digits - 1 - exponent), x);
  return fixed;
}

}  // namespace

std::string DumpShortest(const nlohmann::json& j) {
  const std::string text = j.dump(2);
  std::string out;
  out.reserve(text.size());
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < text.size()) {
        out += text[++i];
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
      out += c;
      continue;
    }
    if (c != '-' && (c < '0' || c > '9')) {
      out += c;
      continue;
    }
    size_t end = i;
    while (end < text.size() && std::string_view("+-0123456789.eE").find(text[end]) != std::string_view::npos)
      ++end;
    const std::string token = text.substr(i, end - i);
    i = end - 1;
    if (token.find_first_of(".eE") == std::string::npos) {
      out += token;  // an integer
      continue;
    }
    out += ShortestNumber(std::strtod(token.c_str(), nullptr));
  }
  return out;
}

std::vector<std::string> RunFilesIn(const std::string& dir, const std::string& summary_name,
                                    const std::vector<std::string>& legacy) {
  const std::optional<nlohmann::json> summary = ReadJsonObject(InDir(dir, summary_name));
  std::vector<std::string> names;
  if (!summary) return names;
  const auto files = summary->find("files");
  if (files == summary->end() || !files->is_array()) {
    std::error_code ec;
    for (const std::string& name : legacy) {
      if (fs::exists(InDir(dir, name), ec)) names.push_back(name);
    }
    return names;
  }
  for (const nlohmann::json& f : *files) {
    if (!f.is_string()) continue;
    const std::string name = f.get<std::string>();
    // A plain file name only: never a path that leaves the folder.
    if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos) continue;
    names.push_back(name);
  }
  return names;
}

std::vector<std::string> RemoveFiles(const std::string& dir, const std::vector<std::string>& names,
                                     const std::vector<std::string>& keep) {
  std::vector<std::string> removed;
  for (const std::string& name : names) {
    if (std::find(keep.begin(), keep.end(), name) != keep.end()) continue;
    const std::string path = InDir(dir, name);
    std::error_code ec;
    if (fs::is_regular_file(fs::symlink_status(path, ec)) && fs::remove(path, ec)) removed.push_back(path);
  }
  return removed;
}

bool ReadRunOrigin(const std::string& dir, RunOrigin* origin) {
  const std::optional<nlohmann::json> s = ReadJsonObject(InDir(dir, "summary.json"));
  if (!s || !s->contains("robot") || !(*s)["robot"].is_object() || !(*s)["robot"].contains("urdf_fnv1a64"))
    return false;
  const nlohmann::json& robot = (*s)["robot"];
  *origin = {Text(robot, "urdf_fnv1a64"), Text(robot, "srdf_fnv1a64"), Text(robot, "meshes_fnv1a64"),
             Text(*s, "branch")};
  return true;
}

bool ReadBoundaryOrigin(const std::string& dir, RunOrigin* origin) {
  const std::optional<nlohmann::json> s = ReadJsonObject(InDir(dir, "boundary_summary.json"));
  if (!s || !s->contains("urdf_fnv1a64")) return false;
  *origin = {Text(*s, "urdf_fnv1a64"), Text(*s, "srdf_fnv1a64"), Text(*s, "meshes_fnv1a64"),
             Text(*s, "working_mode")};
  return true;
}

void CheckRunFolder(const std::string& dir, const RobotModel& model, const std::string& branch) {
  const std::string path = InDir(dir, "summary.json");
  CheckRunSummary(dir);  // complete, its table slices.csv (results/results_folder.h, as swz::SafeZone)
  RunOrigin stored;
  if (!ReadRunOrigin(dir, &stored)) throw InputError(path + ": no robot fingerprints (robot.urdf_fnv1a64)");
  const std::string mismatch = OriginMismatch(stored, OriginOf(model, branch));
  if (!mismatch.empty()) {
    throw InputError(path + ": the run is not of " + model.source_path + " in branch " + branch + ": " +
                     mismatch);
  }
}

}  // namespace swz::cli
