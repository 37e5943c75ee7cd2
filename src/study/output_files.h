// SPDX-License-Identifier: BSD-3-Clause
// What a run leaves on disk: the slice table (CSV) and the summary (JSON), written atomically.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swz/swz_run.h"

namespace swz::study {

/// Writes `content` to a temporary file beside `path`, then renames it over `path`, so a reader never sees
/// a half-written file; a symbolic link is followed (the file it names is replaced), and a device or FIFO
/// is written into instead (output_target.h). Creates missing parent folders.
/// @throws InputError naming the path on failure, or when `path` is a folder.
void WriteFileAtomically(const std::string& path, const std::string& content);

/// Writes `text` on standard output and flushes it. @throws InputError "standard output: write failed:
/// REASON" when it could not be written (a full disk, a closed pipe).
void WriteStandardOutput(const std::string& text);
/// Flushes standard output. @throws InputError as WriteStandardOutput when anything written failed.
void CheckStandardOutput();

/// The slice table: one row per slice, every column name carries its unit (_m, _deg). With
/// `pose_margin_radii` (one vector of radii per level, rad, as PoseMarginRadii gives them): a column
/// r_LEVEL_pose_margin_deg per level after the others.
std::string SliceTableCsv(const RunResult& run, bool with_s3,
                          const std::vector<std::vector<double>>* pose_margin_radii = nullptr);

/// Every FCL / triangle-test disagreement of a run (CollisionBackend::kBoth), one row each.
std::string DisagreementsCsv(const RunResult& run);
/// The header line and one row of that table.
const char* DisagreementCsvHeader();
std::string DisagreementCsvRow(const CrossCheckDisagreement& disagreement);

/// Leg number for people (1-based) or "" when none.
std::string LegLabel(int leg);

}  // namespace swz::study
