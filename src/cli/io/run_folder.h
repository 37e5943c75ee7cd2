// SPDX-License-Identifier: BSD-3-Clause
// One run per results folder (docs/summary_json.md, "One run per folder"): the files a run owns are
// listed in its summary (summary.json's or boundary_summary.json's "files"), each table's FNV-1a
// fingerprint beside it, and the robot's fingerprints and working mode too, so that a new run removes
// the previous run's files and every reader of a folder can check that what it reads belongs together.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swz/robot_model.h"

namespace swz::cli {

/// What a run's results depend on besides its options: the robot's files (by content) and the branch.
struct RunOrigin {
  std::string urdf_fnv1a64, srdf_fnv1a64, meshes_fnv1a64;  ///< checksum.h; "" for no SRDF / no mesh.
  std::string branch;                                      ///< WorkingModeName, e.g. "out,in,out".
};
/// The origin of results computed now for `model` in working mode `branch`.
RunOrigin OriginOf(const RobotModel& model, const std::string& branch);
/// The first difference between `a` (what a folder holds) and `b`, as a phrase ("its URDF differs",
/// "its branch is 'out', not 'in'"), or "" when they are the same.
std::string OriginMismatch(const RunOrigin& a, const RunOrigin& b);

/// The robot's fingerprints as summary.json writes them under "robot".
nlohmann::json RobotFingerprintsJson(const RobotModel& model);

/// `x` rounded to `digits` significant decimal digits (the double nearest that decimal), so that the
/// shortest round-trip form JSON prints is short: 0.5499999999999999 -> 0.55. Non-finite x unchanged.
double RoundedDecimal(double x, int digits = 12);
/// As RoundedDecimal, but never above x (for a proven radius: rounding must not widen it).
double RoundedDown(double x, int digits = 12);
/// RoundedDecimal applied to every floating-point number in `j` (integers, text and keys unchanged), and
/// magnitudes below 1e-12 written as 0 (noise such as sin(pi)).
void RoundNumbers(nlohmann::json* j, int digits = 12);

/// j.dump(2) with every floating-point number in its shortest round-trip form (std::to_chars; nlohmann's
/// Grisu2 is not always shortest, e.g. 2.3161919090699998e-06 for 2.31619190907e-06), an integral value
/// keeping its ".0" as nlohmann writes it.
std::string DumpShortest(const nlohmann::json& j);

/// The files `swz boundary` writes in its folder (its summary lists those it wrote).
inline const std::vector<std::string> kBoundaryFiles = {
    "boundary.csv", "boundary_slices.csv", "boundary_summary.json", "swz_volume.glb", "swz_volume.ply"};

/// The files of the run whose summary is DIR/`summary_name`, as names in DIR: its "files" list, or, for
/// a summary written before the list existed, the files that summary's command always wrote there
/// (`legacy`, those that exist). Names with a folder part are dropped: a run never owns files elsewhere.
/// None when there is no readable summary.
std::vector<std::string> RunFilesIn(const std::string& dir, const std::string& summary_name,
                                    const std::vector<std::string>& legacy);
/// Removes DIR/name for each of `names` not in `keep`; returns the paths removed.
std::vector<std::string> RemoveFiles(const std::string& dir, const std::vector<std::string>& names,
                                     const std::vector<std::string>& keep);

/// The origin stored in DIR/summary.json (a complete `swz run`), DIR/boundary_summary.json (`swz
/// boundary`). @returns false when the file is missing, not JSON, or lacks the fields (then `origin` is
/// unchanged).
bool ReadRunOrigin(const std::string& dir, RunOrigin* origin);
bool ReadBoundaryOrigin(const std::string& dir, RunOrigin* origin);

/// For a reader of DIR/slices.csv (`swz path --results DIR`): DIR/summary.json must be a complete run's
/// whose table is that slices.csv (same FNV-1a fingerprint), of this robot (URDF, SRDF, meshes by
/// content) and of working mode `branch`. @throws InputError, one line naming the file and the mismatch.
void CheckRunFolder(const std::string& dir, const RobotModel& model, const std::string& branch);

}  // namespace swz::cli
