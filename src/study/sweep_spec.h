// SPDX-License-Identifier: BSD-3-Clause
// The sweep specification (JSON, docs/sweeps.md): the base robot, the parameters varied and how (a grid
// or a Latin hypercube), the run's resolution, branch and collision backend; and the list of designs it
// defines, deterministic for a given spec.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "swz/design_evaluation.h"

namespace swz::study {

/// One varied parameter: its key (with unit: "a_m", "ball_max_tilt_deg", ...), its range in that unit,
/// and the grid count (0 with a Latin hypercube). A fixed value has min == max and count 1.
struct SweepParameter {
  std::string key;
  double min = 0, max = 0;
  int count = 0;
};

struct SweepSpec {
  std::string spec_path;
  std::string robot_path;                  ///< Resolved against the spec's folder.
  std::string srdf_path;                   ///< Resolved; empty: the URDF's default SRDF.
  bool no_srdf = false;                    ///< "no_srdf": true: no SRDF, on purpose (LoadRobot).
  std::vector<SweepParameter> parameters;  ///< In the canonical order of SweepParameterKeys().
  int samples = 0;                         ///< > 0: Latin hypercube with `seed`; 0: the grid of the counts.
  std::uint64_t seed = 0;
  DesignRunOptions design;  ///< Resolution, branch, collision, cylinder height, cone axis.
  std::string fingerprint;  ///< Hex hash of the spec's canonical JSON and the robot files' contents.
};

/// The keys a spec may vary, in canonical order (also the order of designs.csv's columns).
const std::vector<std::string>& SweepParameterKeys();

/// Reads and checks a spec. @throws InputError, one line "FILE: key 'a.b': reason".
SweepSpec LoadSweepSpec(const std::string& path);

/// A spec already read (`root`, from `path`): LoadSweepSpec's checks and fingerprint. With `extra_keys`
/// (swz optimize's spec: those keys are the caller's), every parameter is a range or a value, with no
/// samples or count. @throws InputError as LoadSweepSpec.
SweepSpec SweepSpecFromJson(const std::string& path, const nlohmann::json& root,
                            const std::set<std::string>& extra_keys);

/// A JSON file (a spec, a sweep's summary.json) within the input limits (kJsonLimits: size and nesting
/// checked before the parser sees it). @throws InputError "PATH: cannot read file", a limit, or
/// "PATH: not valid JSON: ...".
nlohmann::json ReadJsonFile(const std::string& path);

/// One design: its id (0-based) and the value of each spec parameter (same order, spec units).
struct SweepDesign {
  int id = 0;
  std::vector<double> values;
};

/// The designs of the spec: the grid (first parameter slowest) or the Latin hypercube (one stratum per
/// sample in each parameter, strata permuted and points placed within them by a 64-bit Mersenne twister
/// seeded with `seed`; the same on every platform).
std::vector<SweepDesign> SweepDesigns(const SweepSpec& spec);

/// The swz run flags that give a design's rows exactly, with its URDF (the resolution but z_max, which is
/// each design's l + r or the spec's z_max_m): summary.json's resolution.swz_run_flags of swz sweep and
/// swz optimize.
std::string SwzRunFlags(const RunOptions& run);
/// A design study's summary.json "resolution" (swz sweep and swz optimize write the same object): the
/// heave range (z_max "l + r of each design" when `z_max_is_reach`), steps, bracket, cap, blocks, the
/// design studies' switches and SwzRunFlags.
nlohmann::json StudyResolutionJson(const RunOptions& run, bool z_max_is_reach);

/// The design's parameters for VaryDesign (SI units).
DesignParameters ToDesignParameters(const SweepSpec& spec, const SweepDesign& design);

}  // namespace swz::study
