// SPDX-License-Identifier: BSD-3-Clause
// The CSV files swz reads: a run's slice table (slices.csv, for swz path) and a chain of poses (swz path
// --poses). Parsers take the text and a source name for messages, so the fuzzer (tests/fuzz/) can call
// them without files; the file wrappers only open the file. Fields may be quoted (csv_fields.h).
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "swz/kinematics.h"
#include "swz/path_check.h"

namespace swz::cli {

/// "alpha,beta,z": angles in deg unless suffixed, z in m unless suffixed.
/// @throws InputError naming `where` for anything else.
PlatformPose ParsePose(const std::string& text, const std::string& where);

/// A run's table from `in`: the z_m column and r_s3_deg (r_s2_deg for a run without S3; their
/// r_LEVEL_pose_margin_deg when the run had --pose-margin: its eroded zone), z_m strictly
/// increasing, every value finite. @throws InputError naming `source` and the row.
SwzTable ParseSliceTable(std::istream& in, const std::string& source);
/// ParseSliceTable of `folder`/slices.csv. @throws InputError when it cannot be read.
SwzTable ReadSliceTable(const std::string& folder);

/// A chain of poses: header alpha_deg,beta_deg,z_m, then one pose a row (blank rows skipped), at least
/// two. @throws InputError naming `source` and the row.
std::vector<PlatformPose> ParsePosesCsv(std::istream& in, const std::string& source);
/// ParsePosesCsv of the file at `path`. @throws InputError when it cannot be read.
std::vector<PlatformPose> ReadPosesCsv(const std::string& path);

}  // namespace swz::cli
