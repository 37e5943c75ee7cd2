// SPDX-License-Identifier: BSD-3-Clause
// Is a straight path in (alpha, beta, z) safe? Two independent answers: from a run's SWZ table, and by
// evaluating S1, S2 and S3 densely along the path.
#pragma once

#include <string>
#include <vector>

#include "swz/heave_proofs.h"
#include "swz/interference.h"
#include "swz/kinematics.h"
#include "swz/slice_search.h"

namespace swz {

/// A run's SWZ radii per slice (increasing z_m, uniform step).
struct SwzTable {
  std::vector<double> z_m;
  std::vector<double> radius_rad;
};

/// The segment against the table. Between two slices the smaller radius counts; outside the table's z
/// range nothing is inside. The disk radius along a straight segment is convex in its parameter, so
/// checking the ends of the pieces between slices is exact for this model.
struct TableVerdict {
  bool inside = false;
  PlatformPose first_outside;  ///< The first piece end found outside (when !inside).
};
TableVerdict SegmentInsideTable(const SwzTable& table, const PlatformPose& from, const PlatformPose& to);

/// The segment checked pose by pose, at most a quarter angular step and a quarter heave step apart:
/// reachable, S2 of the sign it has at (0, 0, z), joints within limits, no listed pair interfering.
struct DenseVerdict {
  bool safe = false;
  int samples = 0;
  PlatformPose first_failure;  ///< When !safe.
  LimitKind limit = LimitKind::kNone;
  std::string element;  ///< Pair or joint, when the limit is interference or a joint limit.
};
DenseVerdict CheckSegmentDensely(const RobotModel& model, const WorkingMode& mode, CollisionBackend collision,
                                 const PlatformPose& from, const PlatformPose& to, double angle_step_rad,
                                 double z_step_m);
/// As above with the verdict's options (`options`: mode, backend, margins); options.angle_step_rad is
/// replaced by `angle_step_rad`.
DenseVerdict CheckSegmentDensely(const RobotModel& model, const PoseCheckOptions& options,
                                 const PlatformPose& from, const PlatformPose& to, double angle_step_rad,
                                 double z_step_m);

/// Each segment of the polyline `poses` (at least two) proven at `level` with the verdict's `options`
/// (ProveSegment, heave_proofs.h: a proof of every pose of the segment, or a pose that fails, or where
/// the proof stopped), one pose prover serving the whole path. With a pose margin (`margin_rad` of tilt
/// distance, `margin_m` of heave) every pose within it of the path is proven too. `speeds` (optional)
/// tightens the rate bounds. Pieces are halved down to 1e-7 rad and 1e-7 m. @throws InputError for fewer
/// than two poses.
std::vector<SegmentProof> ProvePath(const RobotModel& model, const PoseCheckOptions& options,
                                    const std::vector<PlatformPose>& poses,
                                    ConstraintLevel level = ConstraintLevel::kS3, double margin_rad = 0,
                                    double margin_m = 0, const PlatformSpeedTable* speeds = nullptr);

/// The poses CheckSegmentDensely tests on the segment (pieces + 1), as a double: it may be huge.
double DenseSamples(const PlatformPose& from, const PlatformPose& to, double angle_step_rad, double z_step_m);

/// The most poses `swz path` checks densely over all its segments: 10^7 (about a minute).
inline constexpr double kMaxDenseSamples = 1e7;

}  // namespace swz
