// SPDX-License-Identifier: BSD-3-Clause
// One design of a sweep, evaluated: the varied model's slice table reduced to its curves and summary
// figures (SWZ volume, the largest-volume cylinder, the largest radius for a height). Deterministic: the
// same design and options give the same result on any machine, thread or rank.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "swz/angles.h"
#include "swz/cylinders.h"
#include "swz/design_variation.h"
#include "swz/pose_margin_zone.h"
#include "swz/swz_run.h"

namespace swz {

/// The design studies' resolution defaults (swz sweep's spec, Python's evaluate_design), where the spec
/// does not set them; each is stated in the sweep's summary.json and can be asked otherwise
/// (resolution.tolerance_deg, max_radius_deg, block_heave_m). A design study compares many designs at a
/// coarse heave step: a bracket of 0.1 deg (r_upper - r; swz run's default is 0.01 deg), a search cap of
/// 60 deg (a larger radius is reported as the cap, limit search_cap: a proven lower bound; the SWZ of
/// 3-RRS designs lies far below it, but S1's disk reaches the parametrisation limit, 127 deg, on most
/// slices, and proving it cost most of a design), and blocks of 40 mm of heave (4 slices at 10 mm) whose
/// cells over several slices share the interior's proofs. `swz run --tolerance 0.1deg --max-radius 60deg
/// --block-heave 40mm` at the same resolution gives a design's rows exactly (tests/cli/sweep_test.sh).
inline constexpr double kDesignToleranceRad = DegToRad(0.1);
inline constexpr double kDesignMaxRadiusRad = DegToRad(60.0);
inline constexpr double kDesignBlockHeaveM = 0.04;
/// The cover's first sectors in design studies (SliceSearchOptions::cover_sectors; swz run: 32): on
/// sweep_lhs200's designs and a CMA-ES study's late ones, 8 cost 11 % and 6 % less CPU than 32
/// (docs/benchmarks.md).
inline constexpr int kDesignCoverSectors = 8;

/// RunOptions with the design studies' defaults above (one thread; the rest swz run's defaults).
RunOptions DesignStudyRunOptions();

struct DesignRunOptions {
  /// z range, step, slice options; `threads` per design (1 in sweeps). swz run's defaults here; a design
  /// study starts from DesignStudyRunOptions().
  RunOptions run;
  bool z_max_is_reach = false;              ///< Take z_max = l + r of each design instead of run.z_max_m.
  std::optional<double> cylinder_height_m;  ///< Also the largest radius for this height (m, > 0).
  ConeAxis cone_axis = ConeAxis::kReaimAtHome;
  /// The pose-error margin (pose_margin_zone.h): the cylinders fitted to the radii with it, proven by the
  /// interval proofs (the curve, volume and largest r_s3 stay the bare ones). None: the slices' cylinders.
  PoseMargin pose_margin;
};

/// One slice of a design's curves (radians, metres).
struct DesignCurvePoint {
  double z_m = 0;
  bool centre_reachable = false;
  double r_s1_rad = 0, r_s2_rad = 0, r_s3_rad = 0;
  LimitKind s3_limit = LimitKind::kNone;
};

struct DesignEvaluation {
  bool valid = false;
  /// options.run.stop was set before every slice was computed: nothing here holds (not to be recorded).
  bool stopped = false;
  std::string reason;  ///< Why !valid: a bad parameter, a shape, or no assembled slice.
  std::vector<DesignCurvePoint> curve;
  int slices_assembled = 0;  ///< Slices whose centre pose is assembled.
  /// Integral over z of the SWZ disk area pi r_s3(z)^2 in (alpha, beta), trapezoid rule over the
  /// slices: rad^2 m (the measure of the region in (alpha, beta, z) coordinates).
  double swz_volume_rad2_m = 0;
  double max_r_s3_rad = 0;
  std::optional<SwzCylinder> largest_volume;  ///< Under r_s3.
  std::optional<SwzCylinder> for_height;      ///< Under r_s3, at least cylinder_height_m tall.
  double wall_time_s = 0;
  long long pose_evaluations = 0;
};

/// Varies `base` by `params` and computes its SWZ. Never throws for a bad design (the reason is
/// returned); throws InputError only for bad options (as RunSafeWorkingZone). Stops, `stopped`, at the
/// next pose once options.run.stop is set (a Ctrl-C).
DesignEvaluation EvaluateDesign(const RobotModel& base, const DesignParameters& params,
                                const DesignRunOptions& options);

/// The trapezoid-rule integral of pi r^2 over z: rad^2 m for r in rad. Precondition: equal sizes.
double SwzVolume(const std::vector<double>& z_m, const std::vector<double>& radius_rad);

/// Marks the non-dominated points of (radius, height), both to maximise: point k is on the front when no
/// other point is at least as large in both and larger in one. Points with `eligible[k]` false are
/// neither on the front nor dominate. Precondition: equal sizes.
std::vector<bool> ParetoFront(const std::vector<double>& radius, const std::vector<double>& height,
                              const std::vector<bool>& eligible);

}  // namespace swz
