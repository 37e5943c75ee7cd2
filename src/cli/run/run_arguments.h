// SPDX-License-Identifier: BSD-3-Clause
// The options of `swz run` as given on the command line (text, units unparsed), and their JSON form in an
// interrupted run's summary.json, from which `swz run --resume DIR` takes them back.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/io/progress.h"
#include "swz/pose_margin_zone.h"
#include "swz/robot_model.h"
#include "swz/swz_run.h"

namespace swz::cli {

struct RunArguments {
  // What the table depends on; stored for --resume.
  std::string robot = kDefaultRobot;
  std::string z_min = "0";
  std::string z_max;  // default: l + r of the robot
  std::string z_step = "0.5mm";
  std::string angle_step = "0.125deg";
  std::string max_radius = "180deg";
  std::string tolerance = "0.01deg";  // the certified bracket r_upper - r
  std::string block_heave = "8mm";    // --block-heave: the heave of a block of slices searched together
  std::string branch = "out";
  std::string out_dir = "results";
  std::string csv;
  std::string srdf;
  bool no_srdf = false;  // --no-srdf: no SRDF, on purpose
  std::string collision = "fcl";
  std::string method = "cover";
  bool skip_s3 = false;
  bool ignore_joint_limits = false;          // r_s3 from interference alone
  bool s1_s2_to_s3 = false;                  // --s1-s2-to-s3: r_s1, r_s2 searched only as far as r_s3 needs
  int cover_sectors = kDefaultCoverSectors;  // --cover-sectors: the cover's first sectors
  std::string clearance = "0";     // --clearance: every pair's clearance lower bound above it (length)
  std::string joint_margin = "0";  // --joint-margin: every joint this far inside its range (angle)
  std::string pose_margin = "0";   // --pose-margin ANGLE,LENGTH: the tracking error (pose_margin_zone.h)
  std::string singularity_margin = "0";  // --singularity-margin: knee sines and sigma_min / sigma_ref >= X
  std::string cylinder_height;           // empty: not asked
  std::string cylinder_radius;
  // How this invocation runs; not stored.
  int threads = 0;
  bool no_cylinders = false;     // the table alone: no cylinders fitted or proven
  bool yes = false;              // run even when the estimate exceeds max_estimate_s
  double max_estimate_s = 3600;  // hidden --max-estimate
  int stop_after_slices = 0;     // hidden --stop-after-slices: 0 = never
  std::string resume_dir;
  Verbosity verbosity;  // --quiet, --verbose, --progress
};

/// The arguments converted to the library's options, once: every option parsed and checked, with the
/// errors naming the flag.
struct RunPlan {
  RunOptions options;
  std::vector<double> grid;                   ///< HeaveGrid of the options.
  std::optional<double> cylinder_height_m;    ///< --cylinder-height, when given.
  std::optional<double> cylinder_radius_rad;  ///< --cylinder-radius, when given.
  bool cylinders = true;                      ///< Fit and prove the cylinders (false: --no-cylinders).
  PoseMargin pose_margin;                     ///< --pose-margin (none: 0).
};
/// @throws InputError naming the flag at fault.
RunPlan PlanRun(const RunArguments& args, const RobotModel& model);

/// Calls `check` (a library validation); an OptionValueError from it is rethrown naming the run's flag for
/// its quantity (--z-step for the heave step, ...).
void WithRunFlags(const std::function<void()>& check);

/// The stored options, as JSON (strings and a bool).
nlohmann::json RunArgumentsJson(const RunArguments& args);
/// Back from RunArgumentsJson; the fields not stored keep their values in `base`.
/// @throws InputError naming `source` when a field is missing or of the wrong type.
RunArguments RunArgumentsFromJson(const nlohmann::json& j, const RunArguments& base,
                                  const std::string& source);

}  // namespace swz::cli
