// SPDX-License-Identifier: BSD-3-Clause
// Proven-safe paths between poses (`swz plan`, issue 34): a chain of straight segments in (alpha, beta, z)
// whose every pose, at every heave between its waypoints, is proven safe at S3 (with the margins asked).
// Each leg between two stops is a straight segment when a proven convex solid holds both ends or when
// the segment proof (heave_proofs.h, ProveSegment) closes on it; otherwise OMPL plans it (RRT-Connect for
// a first path, then RRT* for a stated number of iterations, then shortcuts), with the pose verdict as
// the state validity checker and the segment proof as the motion validator, so that no edge is accepted
// unproven. Every edge of the answer is proven again at the end. OMPL stays in the implementation.
//
// The metric: d = sqrt(d_alpha^2 + d_beta^2 + (d_z / L)^2), angles in rad and L = heave_scale_m (m), so
// that L metres of heave cost as much as one radian of tilt (default 0.1 m: 1 mm of heave = 0.573 deg).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "swz/convex_solids.h"
#include "swz/kinematics.h"
#include "swz/pose_margins.h"

namespace swz {

/// Whether this build has the planner (OMPL found at build time). Without it PlanPath throws.
bool PlannerAvailable();

/// The default length L of the metric (m per rad of tilt).
inline constexpr double kDefaultPlanHeaveScaleM = 0.1;

/// The box the planner samples in: |alpha|, |beta| <= tilt_max_rad, z in [z_lo_m, z_hi_m].
struct PlanBounds {
  double tilt_max_rad = 0;
  double z_lo_m = 0, z_hi_m = 0;
};

/// Bounds from the robot alone: the heaves whose axis pose (0, 0, z) is safe at S3 (scanned over
/// ReachableHeaves in 5 mm steps, 20 mm added each side), and the largest S3-safe tilt found along 8
/// directions at 5 of those heaves (2 deg steps to the first failure), plus 10 deg, at most 89 deg (the
/// parasitic yaw's branch cut is at |alpha| + |beta| = 180 deg). A box, not the zone: the validity checker
/// decides.
PlanBounds RobotPlanBounds(const RobotModel& model, const PoseCheckOptions& check);

struct PlanOptions {
  PoseCheckOptions check;  ///< Mode, collision backend, joint limits, margins: the S3 verdict planned for.
  PlanBounds bounds;       ///< The sampling box; widened to hold every stop.
  std::vector<ConvexSolid> solids;  ///< Proven convex solids (swz boundary): a leg inside one is straight.
  double heave_scale_m = kDefaultPlanHeaveScaleM;  ///< L of the metric (m), > 0.
  double time_budget_s = 1.0;     ///< Per planned leg: RRT-Connect and RRT* together stop by then.
  int optimize_iterations = 300;  ///< RRT* iterations after the first path (0: none).
  double range = 0.1;             ///< The planners' longest edge, in the metric's units (rad).
  unsigned seed = 1;              ///< OMPL's seed (> 0); the same seed gives the same path.
  /// ProveSegment's floors (rad, m) for the motion validator and the final check, its defaults (as `swz
  /// path`): a piece shorter than these that is not proven makes the edge unproven (rejected). A stop
  /// closer to the zone's boundary than the floors allow cannot be left by a proven edge.
  double proof_floor_rad = 1e-7, proof_floor_m = 1e-7;
  bool simplify = true;  ///< Shortcut and reduce the path (every new edge proven by the motion validator).
};

/// One edge of the answer and how it is proven.
struct PlanEdge {
  PlatformPose from, to;
  std::string proof;  ///< "solid" (inside a proven convex solid) or "segment" (ProveSegment closed).
  int verdicts = 0;   ///< Pose verdicts of its final proof.
};

/// One leg, between two stops.
struct PlanLeg {
  std::string method;  ///< "solid", "straight" (the segment proof) or "planned" (OMPL).
  int edges = 0;
  double planning_cpu_s = 0;         ///< CPU time of the leg (its planners and proofs).
  double first_path_length = 0;      ///< RRT-Connect's path, before optimisation (planned legs).
  double length = 0;                 ///< The leg's path length in the metric.
  double straight_length = 0;        ///< The straight segment's length between its stops.
  bool time_budget_reached = false;  ///< RRT* stopped by the budget, not by its iterations (then the
                                     ///< path depends on the machine's speed, not only the seed).
};

struct PlanResult {
  std::vector<PlatformPose> waypoints;  ///< From the first stop to the last.
  std::vector<PlanEdge> edges;          ///< waypoints.size() - 1 edges.
  std::vector<PlanLeg> legs;
  double length = 0, straight_length = 0;  ///< In the metric (rad).
};

/// A stop (start, via or goal) that is not safe: what fails there.
class PlanStopUnsafe : public std::runtime_error {
 public:
  PlanStopUnsafe(const std::string& message, int stop, LimitKind limit, std::string element)
      : std::runtime_error(message), stop_(stop), limit_(limit), element_(std::move(element)) {}
  int stop() const { return stop_; }  ///< 0-based index into the stops.
  LimitKind limit() const { return limit_; }
  const std::string& element() const { return element_; }

 private:
  int stop_;
  LimitKind limit_;
  std::string element_;
};

/// No proven path found within the budget between two stops.
class PlanNotFound : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The metric's distance (rad) between two poses.
double PlanDistance(const PlatformPose& a, const PlatformPose& b, double heave_scale_m);

/// A proven path through `stops` (at least 2) in order. Single-threaded; OMPL's seed is set from
/// options.seed before any of its random generators is made, so that the answer depends on the seed only
/// (unless a leg's time budget stopped RRT*: PlanLeg::time_budget_reached).
/// @throws PlanStopUnsafe naming the first stop that is not safe at S3 (its limit kind and element);
///         PlanNotFound when a leg has no proven path within the budget; std::logic_error without OMPL.
PlanResult PlanPath(const RobotModel& model, const std::vector<PlatformPose>& stops,
                    const PlanOptions& options);

}  // namespace swz
