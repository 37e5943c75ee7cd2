// SPDX-License-Identifier: BSD-3-Clause
// A safe working zone a controller can query: loaded once from a run's results folder (summary.json,
// slices.csv and, when `swz boundary` wrote one there, boundary_summary.json), then asked "is this pose
// proven safe?" (Contains) and "what is the closest proven pose?" (Nearest) at well over a million queries
// per second, with no allocation per query (docs/safe_zone.md). Angles in rad, heave in m.
//
// Proven semantics: Contains is true only where a proof the folder records covers the pose, at S3 (which
// includes S1 and S2) with the margins the sources were proven with:
// - the convex solids of boundary_summary.json (proven for every heave of their range, CertifySolid);
// - the summary's cylinders (largest_volume, for_height, for_radius; proven for every heave of their range
//   by CertifyCylinder);
// - each row of slices.csv: its disk r_s3 is proven at the slice's own heave only (the cover method
//   proves a slice, not the heave between slices; the proofs between slices are the two above), so a row
//   counts only at exactly its heave, the grid z_min + k z_step of the summary's resolution.
// The sets are closed (every proof covers its boundary) and shrunk by what their printing may have
// widened them: the solids by a relative 1e-12 (ReadProvenSolids' rule), the summary's cylinders' heave
// range by a relative 1e-12 (12 significant digits), each row's radius by 1e-6 deg (6 decimals).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "swz/convex_solids.h"
#include "swz/kinematics.h"
#include "swz/robot_model.h"

namespace swz {

struct SafeZoneOptions {
  /// When given, the folder must be of this robot (its URDF, SRDF and collision meshes by content, as
  /// `swz path --results` checks it).
  const RobotModel* robot = nullptr;
  /// When not empty, the run's working mode ("out", "in", "out,in,out").
  std::string branch;
  /// The margins asked: a source proven with smaller ones is refused (0: the bare constraints).
  double clearance_margin_m = 0, joint_margin_rad = 0;
  /// The singularity margin asked (dimensionless, pose_margins.h): a source proven with a smaller one is
  /// refused.
  double singularity_margin = 0;
  /// The metric's length L (m): Nearest's distance is sqrt(d_alpha^2 + d_beta^2 + (d_z / L)^2) (rad),
  /// so a heave of L weighs as much as a tilt of 1 rad. <= 0: the robot's platform radius a (the
  /// summary's robot.dimensions_m.a; a tilt of 1 rad moves a ball about a).
  double heave_scale_m = 0;
  /// Whether FOLDER/boundary_summary.json (when it exists) adds its proven solids.
  bool use_boundary = true;
};

/// One proven convex solid of the zone and where it comes from ("boundary_summary.json: solids[3]
/// (convex_prism)", "summary.json: cylinders.largest_volume").
struct ZoneSolid {
  ConvexSolid solid;
  std::string source;
};

class SafeZone {
 public:
  /// The zone of the run in `folder`. Checks, each failure one line naming the file (InputError):
  /// summary.json readable and complete and slices.csv its table (the fingerprint it records, as `swz path
  /// --results`), the run certified (the cover method) and with S3 including the joint limits, proven with
  /// margins at least those asked, of `options.robot` and `options.branch` when given;
  /// boundary_summary.json (when used and present) of the same robot (URDF, SRDF, meshes) and working mode
  /// as the summary, with joint limits and margins at least those asked; at least one proven solid.
  static SafeZone Load(const std::string& folder, const SafeZoneOptions& options = {});

  /// A zone of the given solids (already proven; none of Load's checks) and, optionally, slice disks:
  /// `slice_z_m[k]` (exact heaves) with proven radii `slice_radius_rad[k]` on a uniform grid. For tests
  /// and for callers that hold proofs in memory. @throws std::invalid_argument for sizes that differ, a
  /// non-uniform grid or a heave scale <= 0.
  SafeZone(std::vector<ZoneSolid> solids, std::vector<double> slice_z_m, std::vector<double> slice_radius_rad,
           double heave_scale_m);

  /// True only where a proof covers the pose (see the file comment); false for a non-finite pose.
  bool Contains(const PlatformPose& pose) const;
  /// What proves the pose: the sources of the solids that hold it and "slices.csv: slice K (z Z m)" for a
  /// row's disk at its heave; empty exactly when !Contains(pose). Allocates (for reports, not control).
  std::vector<std::string> ProvenBy(const PlatformPose& pose) const;
  /// The pose itself when Contains(pose); else the closest pose of the zone's solids under the metric
  /// (heave_scale_m), which Contains accepts. `distance_rad` (optional): the metric distance to it (0
  /// inside). A non-finite pose gives a non-finite distance and the pose unchanged.
  PlatformPose Nearest(const PlatformPose& pose, double* distance_rad = nullptr) const;
  /// The metric distance from `pose` to Nearest(pose) (rad; 0 inside).
  double Distance(const PlatformPose& pose) const;
  /// The metric: sqrt(d_alpha^2 + d_beta^2 + (d_z / heave_scale_m)^2), rad.
  double MetricDistance(const PlatformPose& a, const PlatformPose& b) const;

  const std::vector<ZoneSolid>& solids() const { return solids_; }
  const std::vector<double>& slice_z_m() const { return slice_z_m_; }
  /// Each row's proven radius as used (after the shrink), 0 for a row that proves nothing.
  const std::vector<double>& slice_radius_rad() const { return slice_radius_rad_; }
  double heave_scale_m() const { return heave_scale_m_; }
  /// What Load read: the folder, the working mode and the margins the zone is proven with (those asked,
  /// which every source meets).
  const std::string& folder() const { return folder_; }
  const std::string& branch() const { return branch_; }
  double clearance_margin_m() const { return clearance_margin_m_; }
  double joint_margin_rad() const { return joint_margin_rad_; }

  /// The query structures (flat arrays; private to safe_zone.cpp).
  struct Index;

 private:
  SafeZone() = default;
  void Build();

  std::vector<ZoneSolid> solids_;
  std::vector<double> slice_z_m_, slice_radius_rad_;
  double heave_scale_m_ = 1;
  std::string folder_, branch_;
  double clearance_margin_m_ = 0, joint_margin_rad_ = 0;
  std::shared_ptr<const Index> index_;
};

}  // namespace swz
