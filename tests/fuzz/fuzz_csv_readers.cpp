// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the command line's text readers. The first byte picks the reader, the rest is its
// input: 't' a run's slice table (slices.csv, swz path --results), 'p' a pose chain (swz path --poses),
// 'x' one pose "alpha,beta,z" (--from/--to) with unit suffixes, 's' an interrupted run's state
// (slices.partial.jsonl, read by swz run --resume; heave grid 0.3..1.2 m by 2 mm), each line that parses
// as a JSON object re-signed first so that mutations reach the checks behind the checksum ('c': as is,
// the checksum itself); any other byte: the slice table.
// Expected outcomes: a value, or swz::InputError. Findings: a crash, a sanitizer report, any other
// exception, a non-finite value or a table whose z_m does not increase.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/io/csv_readers.h"
#include "cli/run/run_state.h"
#include "fuzz_checks.h"
#include "swz/error.h"
#include "swz/swz_run.h"

namespace {

using swz::fuzz::Finite;
using swz::fuzz::Require;

constexpr const char* kFuzzRunId = "fuzz";

/// Each line of `text` that parses as a JSON object, signed again as the writer signs it.
std::string Resigned(const std::string& text) {
  std::istringstream in(text);
  std::string out, line;
  while (std::getline(in, line)) {
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_object()) line = swz::study::SignedJsonLine(j, kFuzzRunId);
    out += line;
    if (!in.eof()) out += '\n';
  }
  return out;
}

void CheckPose(const swz::PlatformPose& x) {
  Require(Finite(x.alpha_rad) && Finite(x.beta_rad) && Finite(x.z_m), "non-finite pose");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const char reader = static_cast<char>(data[0]);
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::istringstream in(text);
  try {
    if (reader == 'p') {
      const auto poses = swz::cli::ParsePosesCsv(in, "fuzz.csv");
      Require(poses.size() >= 2, "pose chain shorter than 2");
      for (const auto& x : poses) CheckPose(x);
    } else if (reader == 's' || reader == 'c') {
      static const swz::cli::SliceStateRules rules{swz::HeaveGrid(0.3, 1.2, 0.002), kFuzzRunId,
                                                   1.0 * 3.141592653589793 / 180};
      std::istringstream state(reader == 's' ? Resigned(text) : text);
      for (const auto& [k, slice] : swz::cli::ParseSliceStates(state, "slices.partial.jsonl", rules)) {
        const std::vector<double>& grid = rules.grid;
        Require(k < grid.size() && slice.z_m == grid[k], "state slice off the grid");
        for (const swz::SliceRadius* r : {&slice.s1, &slice.s2, &slice.s3}) {
          Require(Finite(r->radius_rad) && r->radius_rad >= 0 && Finite(r->direction_rad),
                  "non-finite radius");
          CheckPose(r->limiting_pose);
        }
        Require(Finite(slice.s2_at_centre), "non-finite S2 at the centre");
        Require(slice.s3.radius_rad <= slice.s2.radius_rad && slice.s2.radius_rad <= slice.s1.radius_rad,
                "state radii not nested");
      }
    } else if (reader == 'x') {
      CheckPose(swz::cli::ParsePose(text, "--from"));
    } else {
      const swz::SwzTable table = swz::cli::ParseSliceTable(in, "slices.csv");
      Require(table.z_m.size() == table.radius_rad.size(), "table columns of different lengths");
      for (size_t k = 0; k < table.z_m.size(); ++k) {
        Require(Finite(table.z_m[k]) && Finite(table.radius_rad[k]) && table.radius_rad[k] >= 0,
                "non-finite or negative table value");
        Require(k == 0 || table.z_m[k] > table.z_m[k - 1], "table z_m not increasing");
      }
    }
  } catch (const swz::InputError&) {
    // The expected outcome for bad input.
  }
  return 0;
}
