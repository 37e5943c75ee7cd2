// SPDX-License-Identifier: BSD-3-Clause
// The stateful pose prover behind EvaluatePose (swz/pose_margins.h): the protocol the searches use to
// evaluate many poses of one robot fast (a slice and its S2 reference, the heave, the disk the rate bounds
// hold over, caches of pairs proven free on disks of poses). Private to the library (namespace
// swz::internal, as Drake's internal namespace): not installed, and its call order is the searches'
// business. Library users call swz::EvaluatePose; what a verdict means is stated in swz/pose_margins.h.
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "swz/interference.h"
#include "swz/kinematics.h"
#include "swz/motion_bounds.h"
#include "swz/pose_margins.h"

namespace swz {
namespace internal {

/// Proves a pair free over a set of poses by other means than one pose's disk of rate bounds (e.g. over a
/// whole cell of poses: src/search/cell_pairs.h), for PoseEvaluator::PairsFreeOnDisk.
class PairProofFallback {
 public:
  virtual ~PairProofFallback() = default;
  /// Whether pair k (InterferenceChecker::pairs()) is proven apart by more than kContactTolerance_m plus
  /// the clearance margin (PoseCheckOptions::clearance_margin_m) at every pose of the implementation's set.
  /// `checker` has its shapes placed at the last verdict's pose.
  virtual bool PairFree(InterferenceChecker& checker, int k) = 0;
};

/// Evaluates poses of one robot. Per-thread scratch (a pose solution, an interference checker and a cache
/// of pairs proven free on disks of poses); not thread-safe: make one per thread and reuse it across
/// slices (SetSlice). `model` and `speeds` must outlive it.
class PoseEvaluator {
 public:
  /// `speeds` (optional, built once per robot) tightens the speed bounds; `cross_check` (optional, with
  /// CollisionBackend::kBoth) receives the comparison of the two backends on every pair checked both ways.
  /// @throws LogicError when the model's stored a, b, l, r and heights and its legs' transforms are not one
  /// robot (DemandOneLegGeometry, robot_model.h).
  PoseEvaluator(const RobotModel& model, const PoseCheckOptions& options,
                const PlatformSpeedTable* speeds = nullptr);
  ~PoseEvaluator();
  PoseEvaluator(const PoseEvaluator&) = delete;
  PoseEvaluator& operator=(const PoseEvaluator&) = delete;

  /// Sets the heave (m) of the poses that follow and solves its centre (0, 0, z), whose S2 sign is the
  /// reference for the S2 level. Forgets the proofs made at another heave.
  void SetSlice(double z_m);
  bool centre_reachable() const { return centre_reachable_; }
  double s2_at_centre_m6() const { return s2_centre_; }
  /// The centre's first failing leg (0-based; -1 when the centre is reachable).
  int centre_failing_leg() const { return centre_failing_leg_; }

  /// Moves the heave (m) of the poses that follow, keeping the slice's S2 reference, its centre's
  /// reachability and the pair proofs (each holds over its own heave range): for proofs over a heave range
  /// about the slice (heave_proofs.h). Precondition: SetSlice.
  void SetHeave(double z_m);

  /// The radius (rad) of the disk about alpha = beta = 0 that the following poses lie in: the rate bounds
  /// are taken over it (plus one angular step). A larger bound forgets the pair proofs.
  void SetRadiusBound(double radius_rad);

  /// The verdict on (alpha, beta, z of SetSlice) at `level`. Preconditions: SetSlice, SetRadiusBound.
  /// With `heave_half_m` > 0 the safe radius holds on the same disk at every heave within that distance
  /// of the slice's (m), and is 0 when some margin does not survive the heave alone; `ok` is still the
  /// verdict on the pose itself. The S2 sign's reference stays the slice centre's: a caller proving a
  /// heave range must also prove the axis alpha = beta = 0 over it (its S2 sign is then constant).
  PoseVerdict Evaluate(double alpha_rad, double beta_rad, ConstraintLevel level, double heave_half_m = 0);

  /// Whether every listed pair is proven free on the disk of `radius_rad` (rad, in alpha, beta) about the
  /// pose of the last Evaluate, at every heave of its heave half-extent, when that verdict was at S3 and ok
  /// (else false): each pair's clearance lower bound exceeds its bodies' speed bounds times the radius
  /// plus their heave speeds times the half-extent, with the rates of that verdict (so the radius must be
  /// within its rates' reach; beyond it, false). For cells whose joints and S1 are proven otherwise.
  /// With `fallback`, a pair the disk does not prove is handed to it, and the answer is for the poses of
  /// the disk that the fallback's set covers (a caller proving a cell inside the disk passes a fallback
  /// over that cell): every pair free on the disk or on the fallback's set.
  bool PairsFreeOnDisk(double radius_rad, PairProofFallback* fallback = nullptr);

  /// Every margin of the pose at S3 (no cache, every pair and joint), and the verdict of Evaluate.
  PoseMargins Inspect(double alpha_rad, double beta_rad);

  const RobotModel& model() const { return model_; }
  const PoseCheckOptions& options() const { return options_; }
  double z_m() const { return z_m_; }
  /// With a singularity margin: the reference of its S2 measure (else zeros), and the S2 threshold
  /// X sigma_ref raised by the rounding of its product (m^2; 0 without a margin).
  const SingularityReference& singularity_reference() const { return singularity_reference_; }
  double sigma_threshold_m2() const { return sigma_threshold_m2_; }

  /// Where the comparison of the two backends goes (CollisionBackend::kBoth); null: nowhere.
  void SetCrossCheck(CrossCheckStats* stats) { cross_check_ = stats; }
  long long evaluations() const { return evaluations_; }

 private:
  void EvaluateS3(const PlatformPose& pose, double tau, const MotionRates& rates, const MotionRates& heave,
                  double heave_half_m, PoseVerdict* point, PoseMargins* detail);

  /// A disk of poses (in alpha, beta), over heaves within heave_half_m of z_m, on which a pair is proven
  /// free.
  struct FreeDisk {
    double alpha_rad = 0, beta_rad = 0, radius_rad = -1, z_m = 0, heave_half_m = 0;
    /// [z - h, z + h] surely lies in the disk's heave range (proof_arithmetic.h's allowance).
    bool CoversHeave(double z, double h) const;
  };

  const RobotModel& model_;
  PoseCheckOptions options_;
  const PlatformSpeedTable* speeds_;
  CrossCheckStats* cross_check_ = nullptr;
  std::unique_ptr<InterferenceChecker> checker_;  ///< Built once, on first use at S3.
  std::vector<FreeDisk> pair_free_;
  std::array<double, kNumBodies> reach_m_{};
  double z_m_ = 0;
  bool slice_set_ = false;  ///< SetSlice was called (SWZ_DEMAND in Evaluate, SetHeave).
  bool centre_reachable_ = false;
  int centre_failing_leg_ = -1;
  double s2_centre_ = 0, s2_sign_ = 0;
  double radius_bound_rad_ = -1;
  double ball_speed_m_ = HUGE_VAL;
  /// The singularity margin's thresholds: the leg distances of knee sine X (m) and X sigma_ref (m^2).
  SingularityReference singularity_reference_;
  KneeSineRange knee_range_;
  double sigma_threshold_m2_ = 0;
  PoseSolution scratch_;
  long long evaluations_ = 0;
  /// The last S3 verdict's pose, rates, heave half-extent and the rates' reach (for PairsFreeOnDisk);
  /// last_s3_ok_ false when the last verdict was not an ok S3 one.
  bool last_s3_ok_ = false;
  PlatformPose last_pose_;
  MotionRates last_rates_, last_heave_rates_;
  double last_heave_half_m_ = 0, last_tau_ = 0;
  /// Per pair, the free radius the last S3 verdict found for it at its pose (rad), -1 when it was not
  /// queried there (a free disk covered it).
  std::vector<double> pair_free_here_;
  /// PairsFreeOnDisk's scratch: the pairs left to its fallback, and the last one the fallback did not
  /// prove since SetSlice (-1: none), tried first.
  std::vector<int> pairs_left_;
  int fallback_failed_ = -1;
};

}  // namespace internal

// The searches (src/search, src/results, src/plan) name the prover unqualified.
using internal::PairProofFallback;
using internal::PoseEvaluator;

}  // namespace swz
