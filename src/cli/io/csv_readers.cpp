// SPDX-License-Identifier: BSD-3-Clause
#include "cli/io/csv_readers.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "study/csv_fields.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/units.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies

PlatformPose ParsePose(const std::string& text, const std::string& where) {
  const auto parts = SplitCsvRecord(text);
  if (parts.size() != 3) throw InputError(where + ": '" + text + "' is not alpha,beta,z");
  return {ParseAngle(parts[0], where), ParseAngle(parts[1], where), ParseLength(parts[2], where)};
}

namespace {

/// A table cell as a finite number; the whole cell must be the number.
double CellNumber(const std::string& cell, const std::string& where) {
  const char* begin = cell.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (cell.empty() || end != begin + cell.size() || !std::isfinite(value)) {
    throw InputError(where + ": '" + cell + "' is not a finite number");
  }
  return value;
}

}  // namespace

SwzTable ParseSliceTable(std::istream& in, const std::string& source) {
  std::string line;
  int lines = 0;
  if (!ReadCsvRecord(in, &line, &lines)) throw InputError(source + ": empty file");
  const auto header = SplitCsvRecord(line);
  int z_col = -1, r_col = -1;
  for (int c = 0; c < static_cast<int>(header.size()); ++c) {
    if (header[c] == "z_m") z_col = c;
    if (header[c] == "r_s3_deg" || (header[c] == "r_s2_deg" && r_col < 0)) r_col = c;
  }
  // A table run with --pose-margin: its zone is the eroded one (pose_margin_zone.h), of the same level.
  for (int c = 0; c < static_cast<int>(header.size()); ++c) {
    if (r_col >= 0 && header[c] == header[static_cast<size_t>(r_col)].substr(0, 4) + "_pose_margin_deg")
      r_col = c;
  }
  if (z_col < 0 || r_col < 0) throw InputError(source + ": no z_m or r_s3_deg / r_s2_deg column");
  SwzTable table;
  for (int row = lines + 1; ReadCsvRecord(in, &line, &lines); row = lines + 1) {
    const std::string where = source + ":" + std::to_string(row);
    const auto cells = SplitCsvRecord(line);
    if (static_cast<int>(cells.size()) <= std::max(z_col, r_col))
      throw InputError(where + ": too few columns");
    const double z_m = CellNumber(cells[z_col], where);
    const double r_deg = CellNumber(cells[r_col], where);
    if (!table.z_m.empty() && !(z_m > table.z_m.back())) throw InputError(where + ": z_m must increase");
    if (r_deg < 0) throw InputError(where + ": a radius must not be negative");
    table.z_m.push_back(z_m);
    table.radius_rad.push_back(DegToRad(r_deg));
  }
  return table;
}

SwzTable ReadSliceTable(const std::string& folder) {
  const std::string path = folder + "/slices.csv";
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read file (run swz run --out " + folder + " first)");
  return ParseSliceTable(in, path);
}

std::vector<PlatformPose> ParsePosesCsv(std::istream& in, const std::string& source) {
  std::string line;
  int lines = 0;
  if (!ReadCsvRecord(in, &line, &lines)) throw InputError(source + ": empty file");
  const auto header = SplitCsvRecord(line);
  if (header != std::vector<std::string>{"alpha_deg", "beta_deg", "z_m"}) {
    throw InputError(source + ":1: the header must be alpha_deg,beta_deg,z_m");
  }
  std::vector<PlatformPose> poses;
  for (int row = lines + 1; ReadCsvRecord(in, &line, &lines); row = lines + 1) {
    if (line.empty() || line == "\r") continue;
    const std::string where = source + ":" + std::to_string(row);
    if (SplitCsvRecord(line).size() != 3) throw InputError(where + ": expected 3 values");
    poses.push_back(ParsePose(line, where));
  }
  if (poses.size() < 2) throw InputError(source + ": a path needs at least 2 poses");
  return poses;
}

std::vector<PlatformPose> ReadPosesCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read file");
  return ParsePosesCsv(in, path);
}

}  // namespace swz::cli
