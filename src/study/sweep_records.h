// SPDX-License-Identifier: BSD-3-Clause
// A sweep's results: one record per design (a journal line, also what an MPI worker sends to rank 0),
// and the final tables designs.csv and curves.csv built from the records, sorted by design id.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "study/sweep_spec.h"

namespace swz::study {

/// A design's result as rank 0 receives it.
struct DesignRecord {
  int id = -1;
  DesignEvaluation evaluation;
  int rank = 0;  ///< The MPI rank (0 without MPI) that computed it.
};

/// One line of JSON (no newline). Doubles are written so that ParseRecord gives them back exactly.
std::string RecordJson(const DesignRecord& record);
/// @throws std::runtime_error for a malformed line.
DesignRecord ParseRecord(const std::string& line);

/// designs.csv: one row per design (sorted by id): the parameters, status and reason, the summary
/// figures, and `pareto` (1 on the front of largest-volume cylinder radius against height). Units in
/// the column names (m, deg). Precondition: records[k].id == designs[k].id for every k.
std::string DesignsCsv(const SweepSpec& spec, const std::vector<SweepDesign>& designs,
                       const std::vector<DesignRecord>& records);
/// curves.csv: design_id, z_m, centre_reachable, r_s1_deg, r_s2_deg, r_s3_deg, s3_limit.
std::string CurvesCsv(const std::vector<DesignRecord>& records);

/// `v` with `decimals` decimals, -0 written as 0: a CSV cell.
std::string CsvFixed(double v, int decimals);
/// A cylinder's CSV cells: radius_deg, height_m, z_min_m, z_max_m, then (with_volume) its volume
/// pi r^2 h in deg^2 m; all empty when there is none.
std::string CylinderCells(const std::optional<SwzCylinder>& c, bool with_volume);

/// Designs on the Pareto front (same order as `records`).
std::vector<bool> SweepParetoFront(const std::vector<DesignRecord>& records);

}  // namespace swz::study
