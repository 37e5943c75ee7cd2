// SPDX-License-Identifier: BSD-3-Clause
// A run's results folder as a reader checks it (private header of the swz library; docs/summary_json.md,
// "One run per folder"): its summary complete and its table the one that summary fingerprints, and the
// proven convex solids of a boundary_summary.json. `swz path --results` (cli/io/run_folder.h,
// cli/io/solids_json.h) and swz::SafeZone (safe_zone.h) both read a folder through these.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swz/convex_solids.h"

namespace swz {

/// The JSON object in the file at `path`, or nullopt when it is missing, too large (kJsonLimits), not JSON
/// or not an object.
std::optional<nlohmann::json> ReadJsonObject(const std::string& path);

/// DIR/summary.json, checked as the summary of one complete run whose table is DIR/slices.csv: readable,
/// "complete", with "table_fnv1a64" equal to slices.csv's fingerprint. @throws InputError, one line
/// naming the file and what is wrong (missing, incomplete, an older swz's, the table missing or of
/// another run).
nlohmann::json CheckRunSummary(const std::string& dir);

/// The solids of a boundary_summary.json's "solids" list (`solids`, read from `path`), each as written
/// (the proven solid) shrunk by a relative 1e-12 so that the printed digits cannot widen it.
/// @throws InputError naming `path`, the element and the field for a missing or non-finite field or an
/// unknown kind.
std::vector<ConvexSolid> ParseProvenSolids(const nlohmann::json& solids, const std::string& path);

}  // namespace swz
