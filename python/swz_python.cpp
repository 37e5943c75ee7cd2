// SPDX-License-Identifier: BSD-3-Clause
// Python bindings (pybind11): the robot loader, the kinematics, the pose report of `swz pose` and the
// certified slice search, for scripts and notebooks. SI units and radians, as the library; NumPy arrays
// for vectors and matrices. swz::InputError becomes ValueError with the same one-line message.
#include <pybind11/eigen.h>
#include <pybind11/eval.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "results/pose_report.h"
#include "study/optimize_study.h"
#include "study/optimizer.h"
#include "study/sweep_study.h"
#include "swz/angles.h"
#include "swz/certified_shapes.h"
#include "swz/cylinders.h"
#include "swz/design_evaluation.h"
#include "swz/design_variation.h"
#include "swz/error.h"
#include "swz/heave_proofs.h"
#include "swz/joint_trajectory.h"
#include "swz/kinematics.h"
#include "swz/path_check.h"
#include "swz/path_planner.h"
#include "swz/pose_margin_zone.h"
#include "swz/pose_margins.h"
#include "swz/region_mesh.h"
#include "swz/region_shapes.h"
#include "swz/robot_loader.h"
#include "swz/safe_zone.h"
#include "swz/singularity.h"
#include "swz/slice_boundary.h"
#include "swz/slice_search.h"
#include "swz/swz_run.h"
#include "swz/thread_limits.h"
#include "swz/version.h"

namespace py = pybind11;

namespace swz {
namespace {

/// The working mode named by `branch` (the CLI's --branch); `mode`, the module's old name for it, still
/// works with a DeprecationWarning (issue 36: the module speaks the CLI's names).
WorkingMode BranchArgument(const std::string& branch, const py::object& mode) {
  if (mode.is_none()) return ParseWorkingMode(branch, "branch");
  if (PyErr_WarnEx(PyExc_DeprecationWarning, "swz: 'mode' is deprecated; use 'branch' (as swz --branch)", 1) <
      0)
    throw py::error_already_set();
  const std::string old = py::str(mode);
  if (branch != "out" && branch != old)
    throw InputError("branch/mode: give one of them (mode is deprecated)");
  return ParseWorkingMode(old, "mode");
}

/// "leg1", "leg2", "leg3" as in the CSV tables' <s>_leg columns, or None.
py::object LegName(int leg) {
  return leg >= 0 ? py::object(py::str("leg" + std::to_string(leg + 1))) : py::object(py::none());
}

/// `value` finite, or InputError naming `name` (a pose's coordinate).
void CheckFinite(double value, const char* name) {
  if (!std::isfinite(value))
    throw InputError(std::string(name) + ": must be finite, got " + std::to_string(value));
}

/// The heaves z_min_m..z_max_m within the robot's reach (CheckHeaveRange), or InputError naming the
/// argument (`min_name`, `max_name`).
void CheckHeaves(const RobotModel& model, double z_min_m, double z_max_m, const char* min_name,
                 const char* max_name) {
  try {
    CheckHeaveRange(model, z_min_m, z_max_m);
  } catch (const OptionValueError& e) {
    throw InputError(std::string(e.quantity() == kQuantityZMin ? min_name : max_name) + ": " + e.problem());
  }
}

py::dict SolvePoseDict(const RobotModel& model, double alpha_rad, double beta_rad, double z_m,
                       const std::string& branch, const py::object& mode) {
  CheckFinite(alpha_rad, "alpha_rad");
  CheckFinite(beta_rad, "beta_rad");
  CheckFinite(z_m, "z_m");
  const PoseSolution s = SolvePose(model, {alpha_rad, beta_rad, z_m}, BranchArgument(branch, mode));
  py::dict d;
  d["reachable"] = s.reachable;
  d["parasitic_ok"] = s.parasitic_ok;
  d["gamma_rad"] = s.gamma_rad;
  d["p_BoPo_B_m"] = Eigen::Vector3d(s.p_BoPo_B);
  d["R_BP"] = Eigen::Matrix3d(s.R_BP);
  Eigen::Vector3d theta, phi, q_active, q_passive;
  Eigen::Matrix3d balls;
  for (int i = 0; i < 3; ++i) {
    theta[i] = s.legs[i].theta_rad;
    phi[i] = s.legs[i].phi_rad;
    q_active[i] = s.legs[i].q_active_rad;
    q_passive[i] = s.legs[i].q_passive_rad;
    balls.row(i) = s.legs[i].p_BoPi_B.transpose();
  }
  d["theta_rad"] = theta;
  d["phi_rad"] = phi;
  d["q_active_rad"] = q_active;
  d["q_passive_rad"] = q_passive;
  d["ball_centres_B_m"] = balls;  // row i: ball centre of leg i + 1 in B
  const double nan = std::numeric_limits<double>::quiet_NaN();
  d["s1_det_m6"] = s.reachable ? LossSingularity(model, s) : nan;  // zero: singular (not "safe")
  d["s2_det_m6"] = s.reachable ? GainSingularity(model, s) : nan;
  return d;
}

/// S1 and S2 of N poses (rows alpha_rad, beta_rad, z_m): an N x 2 array, NaN where unreachable.
py::array_t<double> Singularities(const RobotModel& model, const py::array_t<double>& poses,
                                  const std::string& branch, const py::object& mode) {
  const auto x = poses.unchecked<2>();
  if (x.shape(1) != 3) throw InputError("poses: expected an N x 3 array (alpha_rad, beta_rad, z_m)");
  const WorkingMode working_mode = BranchArgument(branch, mode);
  py::array_t<double> out({x.shape(0), py::ssize_t{2}});
  auto o = out.mutable_unchecked<2>();
  PoseSolution s;
  for (py::ssize_t k = 0; k < x.shape(0); ++k) {
    SolvePose(model, {x(k, 0), x(k, 1), x(k, 2)}, working_mode, &s, SolveDetail::kPositions);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    o(k, 0) = s.reachable ? LossSingularity(model, s) : nan;
    o(k, 1) = s.reachable ? GainSingularity(model, s) : nan;
  }
  return out;
}

/// The engineering margins (issue 32) from the keyword arguments clearance_m and joint_margin_rad,
/// checked as the command line checks --clearance and --joint-margin (InputError naming the argument).
void SetMargins(double clearance_m, double joint_margin_rad, bool joint_limits, double* clearance_out,
                double* joint_out) {
  try {
    ValidateMargins(clearance_m, joint_margin_rad);
  } catch (const OptionValueError& e) {
    throw InputError(std::string(e.quantity() == std::string(kQuantityClearanceMargin) ? "clearance_m"
                                                                                       : "joint_margin_rad") +
                     ": " + e.problem());
  }
  if (joint_margin_rad > 0 && !joint_limits)
    throw InputError("joint_margin_rad: needs the joint limits (not with joint_limits=False)");
  *clearance_out = clearance_m;
  *joint_out = joint_margin_rad;
}

/// The singularity margin (issue 32) from the keyword argument singularity_margin, checked as
/// --singularity-margin (InputError naming the argument).
double SingularityMarginArgument(double singularity_margin) {
  try {
    ValidateSingularityMargin(singularity_margin);
  } catch (const OptionValueError& e) {
    throw InputError("singularity_margin: " + e.problem());
  }
  return singularity_margin;
}

/// The pose-error margin (issue 32) from the keyword arguments pose_margin_rad and pose_margin_m, checked
/// as --pose-margin (InputError naming the argument).
PoseMargin PoseMarginArgument(double pose_margin_rad, double pose_margin_m) {
  const PoseMargin pose_margin{pose_margin_rad, pose_margin_m};
  try {
    ValidatePoseMargin(pose_margin);
  } catch (const OptionValueError& e) {
    throw InputError(std::string(e.quantity() == std::string(kQuantityPoseMarginAngle) ? "pose_margin_rad"
                                                                                       : "pose_margin_m") +
                     ": " + e.problem());
  }
  return pose_margin;
}

/// The JSON report of `swz pose` as a dict; with a pose margin its 'pose_margin' (swz pose --pose-margin:
/// whether the margin's whole box about the pose is proven safe at S3).
py::object PoseReportDict(const RobotModel& model, double alpha_rad, double beta_rad, double z_m,
                          const std::string& branch, const std::string& collision, bool joint_limits,
                          bool pairs, const py::object& mode, double clearance_m, double joint_margin_rad,
                          double singularity_margin, double pose_margin_rad, double pose_margin_m) {
  CheckFinite(alpha_rad, "alpha_rad");
  CheckFinite(beta_rad, "beta_rad");
  CheckFinite(z_m, "z_m");
  PoseCheckOptions options;
  options.mode = BranchArgument(branch, mode);
  options.collision = ParseCollisionBackend(collision, "collision");
  options.joint_limits = joint_limits;
  SetMargins(clearance_m, joint_margin_rad, joint_limits, &options.clearance_margin_m,
             &options.joint_margin_rad);
  options.singularity_margin = SingularityMarginArgument(singularity_margin);
  const PoseMargin pose_margin = PoseMarginArgument(pose_margin_rad, pose_margin_m);
  PoseJsonOptions json;
  json.pairs = pairs;
  const PlatformPose pose{alpha_rad, beta_rad, z_m};
  PoseMargins margins;
  nlohmann::ordered_json report = PoseReport(model, pose, options, &margins, json);
  if (pose_margin.any()) {
    // As swz pose --pose-margin (its box proven with FCL's distances when both backends are asked).
    PoseCheckOptions box_check = options;
    if (box_check.collision == CollisionBackend::kBoth) box_check.collision = CollisionBackend::kFcl;
    MarginBoxProof box;
    {
      py::gil_scoped_release release;
      const PlatformSpeedTable speeds(model);
      box = ProveMarginBox(model, box_check, &speeds, ConstraintLevel::kS3, pose, pose_margin);
    }
    report["pose_margin"] = {{"angle_deg", RadToDeg(pose_margin.angle_rad)},
                             {"length_m", pose_margin.length_m},
                             {"box_proven_safe", margins.verdict.ok && box.proven},
                             {"proven_angle_deg", RadToDeg(box.scale * pose_margin.angle_rad)},
                             {"axis_s2_proven", box.axis_proven}};
  }
  return py::module_::import("json").attr("loads")(report.dump());
}

py::dict RadiusDict(const SliceRadius& r) {
  py::dict d;
  d["radius_rad"] = r.radius_rad;
  d["upper_rad"] = r.upper_rad;
  d["limit"] = LimitKindName(r.limit);
  d["leg"] = LegName(r.limiting_leg);
  d["element"] = r.limiting_element;
  d["witness"] = py::make_tuple(r.limiting_pose.alpha_rad, r.limiting_pose.beta_rad, r.limiting_pose.z_m);
  return d;
}

/// The slice search's options from the module's arguments, each checked (InputError naming it).
SliceSearchOptions SliceOptions(const WorkingMode& mode, double angle_step_rad, double tolerance_rad,
                                bool joint_limits, const std::string& collision, double clearance_m,
                                double joint_margin_rad, double singularity_margin) {
  SliceSearchOptions options;
  options.mode = mode;
  if (!(angle_step_rad > 0 && angle_step_rad <= kMaxAngleStepRad)) {
    throw InputError("angle_step_rad: must be in (0, " + std::to_string(kMaxAngleStepRad) + "]");
  }
  if (!(tolerance_rad > 0 && tolerance_rad <= kMaxToleranceRad)) {
    throw InputError("tolerance_rad: must be in (0, " + std::to_string(kMaxToleranceRad) + "]");
  }
  options.angle_step_rad = angle_step_rad;
  options.tolerance_rad = tolerance_rad;
  options.joint_limits = joint_limits;
  options.collision = ParseCollisionBackend(collision, "collision");
  SetMargins(clearance_m, joint_margin_rad, joint_limits, &options.clearance_margin_m,
             &options.joint_margin_rad);
  options.singularity_margin = SingularityMarginArgument(singularity_margin);
  return options;
}

py::dict SearchSliceDict(const RobotModel& model, double z_m, const std::string& branch,
                         double angle_step_rad, double tolerance_rad, bool include_s3, bool joint_limits,
                         const std::string& collision, const py::object& mode, double clearance_m,
                         double joint_margin_rad, double singularity_margin) {
  CheckHeaves(model, z_m, z_m, "z_m", "z_m");
  SliceSearchOptions options =
      SliceOptions(BranchArgument(branch, mode), angle_step_rad, tolerance_rad, joint_limits, collision,
                   clearance_m, joint_margin_rad, singularity_margin);
  options.include_s3 = include_s3;
  const PlatformSpeedTable speeds(model);
  SliceResult result;
  {
    py::gil_scoped_release release;  // seconds of C++: other Python threads may run
    result = SearchSlice(model, z_m, options, &speeds);
  }
  py::dict d;
  d["z_m"] = result.z_m;
  d["centre_reachable"] = result.centre_reachable;
  d["s2_at_centre_m6"] = result.s2_at_centre;
  d["s1"] = RadiusDict(result.s1);
  d["s2"] = RadiusDict(result.s2);
  if (include_s3) d["s3"] = RadiusDict(result.s3);
  d["pose_evaluations"] = result.pose_evaluations;
  return d;
}

py::object CylinderDict(const std::optional<SwzCylinder>& c) {
  if (!c) return py::none();
  py::dict d;
  d["radius_rad"] = c->radius_rad;
  d["z_min_m"] = c->z_min_m;
  d["z_max_m"] = c->z_max_m;
  d["height_m"] = c->height_m();
  d["volume_rad2_m"] = c->volume_rad2_m();
  return d;
}

/// A cylinder of the slices with its radius proven for every heave of its range (as summary.json's).
py::object ProvenCylinderDict(const std::optional<CertifiedCylinder>& c) {
  if (!c) return py::none();
  py::dict d = CylinderDict(c->cylinder);
  d["slice_radius_rad"] = c->slice_radius_rad;
  d["proven_for_every_z"] = true;
  d["heave_intervals_proven"] = c->intervals;
  d["proof_pose_evaluations"] = c->pose_evaluations;
  return d;
}

/// A whole run over a heave range, as NumPy arrays per column (one entry per slice, increasing z).
py::dict RunSwzDict(const RobotModel& model, double z_min_m, double z_max_m, double z_step_m,
                    const std::string& branch, double angle_step_rad, double tolerance_rad, bool include_s3,
                    bool joint_limits, const std::string& collision, int threads, bool prove_cylinders,
                    std::optional<double> cylinder_height_m, const py::object& mode, double clearance_m,
                    double joint_margin_rad, double pose_margin_rad, double pose_margin_m,
                    double singularity_margin) {
  const PoseMargin pose_margin = PoseMarginArgument(pose_margin_rad, pose_margin_m);
  if (cylinder_height_m && !(*cylinder_height_m > 0)) {
    throw InputError("cylinder_height_m: must be positive (m)");
  }
  CheckHeaves(model, z_min_m, z_max_m, "z_min_m", "z_max_m");
  if (!(z_step_m > 0) || !std::isfinite(z_step_m))
    throw InputError("z_step_m: must be a positive length (m)");
  RunOptions run;
  run.z_min_m = z_min_m;
  run.z_max_m = z_max_m;
  run.z_step_m = z_step_m;
  run.threads = threads;
  run.slice.mode = BranchArgument(branch, mode);
  run.slice.angle_step_rad = angle_step_rad;
  run.slice.tolerance_rad = tolerance_rad;
  run.slice.include_s3 = include_s3;
  run.slice.joint_limits = joint_limits;
  run.slice.collision = ParseCollisionBackend(collision, "collision");
  SetMargins(clearance_m, joint_margin_rad, joint_limits && include_s3, &run.slice.clearance_margin_m,
             &run.slice.joint_margin_rad);
  run.slice.singularity_margin = SingularityMarginArgument(singularity_margin);
  RunResult result;
  {
    py::gil_scoped_release release;
    result = RunSafeWorkingZone(model, run);
  }
  const size_t n = result.slices.size();
  std::vector<double> z(n), centre(n), s2_sign(n);
  std::map<std::string, std::vector<double>> radius, upper, direction, witness_alpha, witness_beta;
  std::map<std::string, std::vector<std::string>> limit;
  std::map<std::string, py::list> leg, element;
  for (size_t k = 0; k < n; ++k) {
    const SliceResult& r = result.slices[k];
    z[k] = r.z_m;
    centre[k] = r.centre_reachable;
    s2_sign[k] = (r.s2_at_centre > 0) - (r.s2_at_centre < 0);
    for (const auto& [name, level] :
         {std::pair<const char*, const SliceRadius*>{"s1", &r.s1}, {"s2", &r.s2}, {"s3", &r.s3}}) {
      radius[name].push_back(level->radius_rad);
      upper[name].push_back(level->upper_rad);
      direction[name].push_back(level->direction_rad);
      witness_alpha[name].push_back(level->limiting_pose.alpha_rad);
      witness_beta[name].push_back(level->limiting_pose.beta_rad);
      limit[name].push_back(LimitKindName(level->limit));
      leg[name].append(LegName(level->limiting_leg));
      element[name].append(level->limiting_element);
    }
  }
  const auto array = [](const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); };
  py::dict d;
  d["z_m"] = array(z);
  d["centre_reachable"] = py::array_t<double>(centre.size(), centre.data()).attr("astype")("bool");
  const char* levels[] = {"s1", "s2", "s3"};
  for (const char* level : levels) {
    if (std::string(level) == "s3" && !include_s3) continue;
    // The columns of swz run's slices.csv, in radians: radius, bracket, witness (direction and pose),
    // what fails there, which leg ("leg1", as the CSV; None for none) and which pair or joint.
    const std::string s(level);
    d[("r_" + s + "_rad").c_str()] = array(radius[level]);
    d[("r_" + s + "_upper_rad").c_str()] = array(upper[level]);
    d[(s + "_direction_rad").c_str()] = array(direction[level]);
    d[(s + "_alpha_rad").c_str()] = array(witness_alpha[level]);
    d[(s + "_beta_rad").c_str()] = array(witness_beta[level]);
    d[(s + "_limit").c_str()] = limit[level];
    d[(s + "_leg").c_str()] = leg[level];
    d[(s + "_element").c_str()] = element[level];
  }
  d["s2_centre_sign"] = array(s2_sign);
  std::vector<double> under = radius[include_s3 ? "s3" : "s2"];
  // With a pose margin: each level's radii with it (pose_margin_zone.h), as swz run --pose-margin's
  // r_*_pose_margin_deg; the cylinders are fitted to them and need no further proof.
  if (pose_margin.any()) {
    std::vector<std::vector<double>> eroded;
    {
      py::gil_scoped_release release;
      eroded = PoseMarginTable(model, run.slice, nullptr, result.slices, pose_margin, result.threads_used);
    }
    for (size_t level = 0; level < eroded.size(); ++level)
      d[("r_" + std::string(levels[level]) + "_pose_margin_rad").c_str()] = array(eroded[level]);
    under = eroded.back();
  }
  const std::optional<SwzCylinder> largest = LargestVolumeCylinder(z, under);
  d["largest_volume_cylinder"] = CylinderDict(largest);
  if (prove_cylinders && pose_margin.any()) {
    const auto proven = [](const std::optional<SwzCylinder>& found) -> std::optional<CertifiedCylinder> {
      if (!found) return std::nullopt;
      return CertifiedCylinder{*found, found->radius_rad, found->last - found->first, {}, 0};
    };
    py::dict cylinders;
    cylinders["under"] = include_s3 ? "r_s3_pose_margin" : "r_s2_pose_margin";
    cylinders["largest_volume"] = ProvenCylinderDict(proven(largest));
    cylinders["for_height"] =
        cylinder_height_m ? ProvenCylinderDict(proven(LargestRadiusForHeight(z, under, *cylinder_height_m)))
                          : py::object(py::none());
    d["cylinders"] = cylinders;
  } else if (prove_cylinders) {
    // As swz run's summary: the cylinders found on the slices, proven between them (every heave).
    const PlatformSpeedTable speeds(model);
    const ConstraintLevel level = include_s3 ? ConstraintLevel::kS3 : ConstraintLevel::kS2;
    const auto prove = [&](const std::optional<SwzCylinder>& found) -> std::optional<CertifiedCylinder> {
      if (!found) return std::nullopt;
      py::gil_scoped_release release;
      return CertifyCylinder(model, run.slice, &speeds, level, z, *found, result.threads_used);
    };
    py::dict cylinders;
    cylinders["under"] = include_s3 ? "r_s3" : "r_s2";
    cylinders["largest_volume"] = ProvenCylinderDict(prove(largest));
    cylinders["for_height"] =
        cylinder_height_m ? ProvenCylinderDict(prove(LargestRadiusForHeight(z, under, *cylinder_height_m)))
                          : py::object(py::none());
    d["cylinders"] = cylinders;
  }
  d["pose_evaluations"] = result.pose_evaluations;
  d["wall_time_s"] = result.wall_time_s;
  return d;
}

PlatformPose PoseRow(const py::detail::unchecked_reference<double, 2>& x, py::ssize_t k) {
  return {x(k, 0), x(k, 1), x(k, 2)};
}

py::tuple PoseTuple(const PlatformPose& x) {
  return py::make_tuple(x.alpha_rad, x.beta_rad, x.z_m);
}

/// `swz path` on a chain of poses (rows alpha_rad, beta_rad, z_m): per segment the proof, the dense
/// check, and (with a run's table: z_m and r_s3_rad, as run_swz returns) whether it lies inside the SWZ.
py::list CheckPath(const RobotModel& model, const py::array_t<double>& poses, const py::object& table,
                   const std::string& branch, const std::string& collision, double angle_step_rad,
                   double z_step_m, const py::object& mode, double clearance_m, double joint_margin_rad,
                   double singularity_margin, double pose_margin_rad, double pose_margin_m) {
  const PoseMargin pose_margin = PoseMarginArgument(pose_margin_rad, pose_margin_m);
  const auto x = poses.unchecked<2>();
  if (x.shape(1) != 3 || x.shape(0) < 2) {
    throw InputError("poses: expected an N x 3 array (alpha_rad, beta_rad, z_m), N >= 2");
  }
  for (py::ssize_t k = 0; k < x.shape(0); ++k) {
    for (py::ssize_t c = 0; c < 3; ++c) {
      if (!std::isfinite(x(k, c))) throw InputError("poses: row " + std::to_string(k) + " is not finite");
    }
  }
  if (!(angle_step_rad > 0) || !(z_step_m > 0)) throw InputError("angle_step_rad/z_step_m: must be positive");
  std::optional<SwzTable> swz_table;
  if (!table.is_none()) {
    swz_table.emplace();
    swz_table->z_m = table["z_m"].cast<std::vector<double>>();
    swz_table->radius_rad = table["r_s3_rad"].cast<std::vector<double>>();
    if (swz_table->z_m.size() != swz_table->radius_rad.size() || swz_table->z_m.size() < 2) {
      throw InputError("table: z_m and r_s3_rad must be of the same length, at least 2");
    }
  }
  PoseCheckOptions check;
  check.mode = BranchArgument(branch, mode);
  check.collision = ParseCollisionBackend(collision, "collision");
  check.angle_step_rad = angle_step_rad;
  SetMargins(clearance_m, joint_margin_rad, true, &check.clearance_margin_m, &check.joint_margin_rad);
  check.singularity_margin = SingularityMarginArgument(singularity_margin);
  std::vector<SegmentProof> proofs;
  std::vector<DenseVerdict> dense;
  std::vector<TableVerdict> inside;
  {
    py::gil_scoped_release release;
    const PlatformSpeedTable speeds(model);
    std::vector<PlatformPose> path;
    for (py::ssize_t k = 0; k < x.shape(0); ++k) path.push_back(PoseRow(x, k));
    // With a pose margin: every pose within it of each segment's (swz path --pose-margin).
    proofs = ProvePath(model, check, path, ConstraintLevel::kS3, pose_margin.angle_rad, pose_margin.length_m,
                       &speeds);
    for (py::ssize_t k = 0; k + 1 < x.shape(0); ++k) {
      const PlatformPose from = PoseRow(x, k), to = PoseRow(x, k + 1);
      dense.push_back(CheckSegmentDensely(model, check, from, to, angle_step_rad, z_step_m));
      if (swz_table) inside.push_back(SegmentInsideTable(*swz_table, from, to));
    }
  }
  py::list segments;
  for (size_t k = 0; k < proofs.size(); ++k) {
    const SegmentProof& proof = proofs[k];
    py::dict s;
    s["from"] = PoseTuple(PoseRow(x, static_cast<py::ssize_t>(k)));
    s["to"] = PoseTuple(PoseRow(x, static_cast<py::ssize_t>(k + 1)));
    s["proof"] = SegmentOutcomeName(proof.outcome);
    s["proof_verdicts"] = proof.verdicts;
    if (proof.outcome != SegmentProof::Outcome::kProvenSafe) {
      // As swz path: the failing pose the proof found, or where it stopped.
      s[proof.outcome == SegmentProof::Outcome::kUnsafe ? "proof_failure" : "proof_stuck_at"] =
          PoseTuple(proof.pose);
      s["proof_limit"] = LimitKindName(proof.limit);
      s["proof_element"] = proof.element;
    }
    s["verified_safe"] = dense[k].safe;
    s["poses_checked"] = dense[k].samples;
    if (!dense[k].safe) {
      s["first_failure"] = PoseTuple(dense[k].first_failure);
      s["failure"] = LimitKindName(dense[k].limit);
      s["failure_element"] = dense[k].element;
    }
    s["inside_swz_table"] = swz_table ? py::object(py::bool_(inside[k].inside)) : py::object(py::none());
    if (swz_table && !inside[k].inside) s["first_outside_table"] = PoseTuple(inside[k].first_outside);
    segments.append(s);
  }
  return segments;
}

/// One design of a sweep: `base` varied by the given parameters (None keeps the base's) and its SWZ
/// reduced as swz sweep reduces it (its curves.csv rows and designs.csv figures).
py::dict EvaluateDesignDict(const RobotModel& base, const py::dict& parameters, double z_min_m,
                            std::optional<double> z_max_m, double z_step_m, const std::string& branch,
                            double angle_step_rad, double tolerance_rad, bool include_s3,
                            const std::string& collision, std::optional<double> cylinder_height_m,
                            const std::string& cone_axis, int threads, const py::object& mode,
                            double max_radius_rad, double block_heave_m) {
  DesignParameters params;
  std::map<std::string, std::optional<double>*> fields = {{"a_m", &params.platform_radius_m},
                                                          {"b_m", &params.base_radius_m},
                                                          {"l_m", &params.active_length_m},
                                                          {"r_m", &params.passive_length_m},
                                                          {"ball_max_tilt_rad", &params.ball_max_tilt_rad},
                                                          {"link_section_scale", &params.link_section_scale},
                                                          {"active_lower_rad", &params.active_lower_rad},
                                                          {"active_upper_rad", &params.active_upper_rad},
                                                          {"passive_lower_rad", &params.passive_lower_rad},
                                                          {"passive_upper_rad", &params.passive_upper_rad}};
  // The sweep spec's names for the angles (ball_max_tilt_deg, active_lower_deg, ...) are taken too, in
  // degrees, converted to radians; one parameter given both ways is refused.
  std::map<std::string, std::string> given;  // field -> the key it was given by
  for (const auto& [key, value] : parameters) {
    std::string name = py::str(key);
    const std::string asked = name;
    double scale = 1;
    if (name.size() > 4 && name.compare(name.size() - 4, 4, "_deg") == 0) {
      name = name.substr(0, name.size() - 4) + "_rad";
      scale = DegToRad(1.0);
    }
    const auto field = fields.find(name);
    if (field == fields.end()) {
      std::string known;
      for (const auto& f : fields) {
        known += (known.empty() ? "" : ", ") + f.first;
        const size_t rad = f.first.rfind("_rad");
        if (rad != std::string::npos) known += " (or " + f.first.substr(0, rad) + "_deg)";
      }
      throw InputError("parameters: unknown design parameter '" + asked + "' (known: " + known + ")");
    }
    if (!given.emplace(name, asked).second) {
      throw InputError("parameters: '" + given[name] + "' and '" + asked + "' give the same parameter");
    }
    if (!value.is_none()) *field->second = value.cast<double>() * scale;
  }
  if (cone_axis != "reaim" && cone_axis != "fixed") {
    throw InputError("cone_axis: must be \"reaim\" or \"fixed\", got \"" + cone_axis + "\"");
  }
  params.cone_axis = cone_axis == "reaim" ? ConeAxis::kReaimAtHome : ConeAxis::kFixed;
  DesignRunOptions options;
  options.run = DesignStudyRunOptions();
  options.cone_axis = params.cone_axis;
  // Finite only: the reach is the varied design's (EvaluateDesign reports a design below z_min_m).
  CheckFinite(z_min_m, "z_min_m");
  if (z_max_m) CheckFinite(*z_max_m, "z_max_m");
  options.run.z_min_m = z_min_m;
  options.z_max_is_reach = !z_max_m;
  options.run.z_max_m = z_max_m.value_or(z_min_m);
  options.run.z_step_m = z_step_m;
  options.run.threads = threads;
  options.run.slice.mode = BranchArgument(branch, mode);
  options.run.slice.angle_step_rad = angle_step_rad;
  options.run.slice.tolerance_rad = tolerance_rad;
  options.run.slice.max_radius_rad = max_radius_rad;
  options.run.block_heave_m = block_heave_m;
  options.run.slice.include_s3 = include_s3;
  options.run.slice.collision = ParseCollisionBackend(collision, "collision");
  options.cylinder_height_m = cylinder_height_m;
  DesignEvaluation e;
  {
    py::gil_scoped_release release;
    e = EvaluateDesign(base, params, options);
  }
  py::dict d;
  d["valid"] = e.valid;
  d["reason"] = e.reason;
  const size_t n = e.curve.size();
  std::vector<double> z(n), r1(n), r2(n), r3(n);
  std::vector<bool> centre(n);
  std::vector<std::string> limit(n);
  for (size_t k = 0; k < n; ++k) {
    const DesignCurvePoint& p = e.curve[k];
    z[k] = p.z_m;
    centre[k] = p.centre_reachable;
    r1[k] = p.r_s1_rad;
    r2[k] = p.r_s2_rad;
    r3[k] = p.r_s3_rad;
    limit[k] = LimitKindName(p.s3_limit);
  }
  const auto array = [](const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); };
  d["z_m"] = array(z);
  d["centre_reachable"] = py::array(py::cast(centre)).attr("astype")("bool");
  d["r_s1_rad"] = array(r1);
  d["r_s2_rad"] = array(r2);
  d["r_s3_rad"] = array(r3);
  d["s3_limit"] = limit;
  d["slices_assembled"] = e.slices_assembled;
  d["swz_volume_rad2_m"] = e.swz_volume_rad2_m;
  d["max_r_s3_rad"] = e.max_r_s3_rad;
  d["largest_volume_cylinder"] = CylinderDict(e.largest_volume);
  d["cylinder_for_height"] = CylinderDict(e.for_height);
  d["pose_evaluations"] = e.pose_evaluations;
  d["wall_time_s"] = e.wall_time_s;
  return d;
}

/// One slice's safe region per direction (swz boundary) and the convex shapes inside its S3 region.
py::dict SliceBoundaryDict(const RobotModel& model, double z_m, int directions, const std::string& branch,
                           double angle_step_rad, double tolerance_rad, bool joint_limits,
                           const std::string& collision, const py::object& mode, double clearance_m,
                           double joint_margin_rad, double singularity_margin) {
  CheckHeaves(model, z_m, z_m, "z_m", "z_m");
  const SliceSearchOptions options =
      SliceOptions(BranchArgument(branch, mode), angle_step_rad, tolerance_rad, joint_limits, collision,
                   clearance_m, joint_margin_rad, singularity_margin);
  SliceBoundary b;
  RegionShapes shapes;
  {
    py::gil_scoped_release release;
    const PlatformSpeedTable speeds(model);
    b = SearchSliceBoundaries(model, options, &speeds, {z_m}, directions, 1).front();
    shapes = FitRegionShapes(b.s3);
  }
  const CentredEllipse& ellipse = shapes.ellipse;
  const OffCentreDisk& disk = shapes.disk;
  const auto array = [](const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); };
  const auto radii = [&](const std::vector<SliceRadius>& level, double SliceRadius::*field) {
    std::vector<double> v;
    for (const SliceRadius& r : level) v.push_back(r.*field);
    return array(v);
  };
  py::dict d;
  d["z_m"] = b.z_m;
  d["centre_reachable"] = b.centre_reachable;
  d["direction_rad"] = array(b.direction_rad);
  for (const auto& [name, level] :
       {std::pair<const char*, const std::vector<SliceRadius>*>{"s1", &b.s1}, {"s2", &b.s2}, {"s3", &b.s3}}) {
    const std::string s(name);
    d[("r_" + s + "_rad").c_str()] = radii(*level, &SliceRadius::radius_rad);
    d[("r_" + s + "_upper_rad").c_str()] = radii(*level, &SliceRadius::upper_rad);
    std::vector<std::string> limits;
    for (const SliceRadius& r : *level) limits.push_back(LimitKindName(r.limit));
    d[(s + "_limit").c_str()] = limits;
    d[(s + "_disk_rad").c_str()] = StarPolygonInradiusRad(*level);
    d[(s + "_area_rad2").c_str()] = StarPolygonAreaRad2(*level);
  }
  d["s3_convex_rad"] = radii(shapes.hull, &SliceRadius::radius_rad);
  d["s3_convex_area_rad2"] = StarPolygonAreaRad2(shapes.hull);
  py::dict e;
  e["a_rad"] = ellipse.a_rad;
  e["b_rad"] = ellipse.b_rad;
  e["angle_rad"] = ellipse.angle_rad;
  d["s3_ellipse"] = e;
  d["s3_disk_anywhere"] = py::make_tuple(disk.alpha_rad, disk.beta_rad, disk.radius_rad);
  d["pose_evaluations"] = b.pose_evaluations;
  return d;
}

/// One proven solid as a dict (rad, m).
py::dict SolidDict(const CertifiedSolid& c, double centred_volume) {
  const ConvexSolid& s = c.solid;
  py::dict d;
  d["kind"] = SolidKindName(s.kind);
  d["z_min_m"] = s.z_min_m;
  d["z_max_m"] = s.z_max_m;
  d["area_rad2"] = s.AreaRad2();
  d["volume_rad2_m"] = s.VolumeRad2M();
  d["volume_over_centred_cylinder"] = centred_volume > 0 ? s.VolumeRad2M() / centred_volume : 0.0;
  d["proven_scale"] = c.scale;
  d["fitted_volume_rad2_m"] = c.fitted.VolumeRad2M();
  d["pose_evaluations"] = c.pose_evaluations;
  switch (s.kind) {
    case SolidKind::kCentredCylinder: d["radius_rad"] = s.radius_rad; break;
    case SolidKind::kTiltedCylinder:
      d["radius_rad"] = s.radius_rad;
      d["axis_at_z_min_rad"] = py::make_tuple(s.axis_lo_rad.x(), s.axis_lo_rad.y());
      d["axis_at_z_max_rad"] = py::make_tuple(s.axis_hi_rad.x(), s.axis_hi_rad.y());
      break;
    case SolidKind::kEllipticCylinder:
      d["a_rad"] = s.ellipse.a_rad;
      d["b_rad"] = s.ellipse.b_rad;
      d["angle_rad"] = s.ellipse.angle_rad;
      break;
    case SolidKind::kConvexPrism: {
      std::vector<double> radii;
      for (const SliceRadius& r : s.polygon) radii.push_back(r.radius_rad);
      d["vertex_radius_rad"] = py::array_t<double>(radii.size(), radii.data());
      break;
    }
  }
  return d;
}

py::dict ConvexSolidsDict(const RobotModel& model, const std::vector<double>& z_m, int directions,
                          const std::string& branch, double angle_step_rad, double tolerance_rad,
                          bool joint_limits, const std::string& collision, int threads,
                          const py::object& mode, double clearance_m, double joint_margin_rad,
                          double singularity_margin, double pose_margin_rad, double pose_margin_m) {
  const PoseMargin pose_margin = PoseMarginArgument(pose_margin_rad, pose_margin_m);
  const SliceSearchOptions options =
      SliceOptions(BranchArgument(branch, mode), angle_step_rad, tolerance_rad, joint_limits, collision,
                   clearance_m, joint_margin_rad, singularity_margin);
  if (z_m.size() < 2) throw InputError("z_m: at least two slices");
  for (size_t i = 0; i + 1 < z_m.size(); ++i) {
    if (!(z_m[i + 1] > z_m[i])) throw InputError("z_m: must increase");
  }
  CheckHeaves(model, z_m.front(), z_m.back(), "z_m", "z_m");
  if (threads < 1) throw InputError("threads: must be at least 1");
  std::vector<CertifiedSolid> solids;
  double region = 0;
  {
    py::gil_scoped_release release;
    const PlatformSpeedTable speeds(model);
    std::vector<std::vector<SliceRadius>> regions;
    for (const SliceBoundary& b : SearchSliceBoundaries(model, options, &speeds, z_m, directions, threads))
      regions.push_back(b.s3);
    solids = ProveConvexSolids(model, options, &speeds, z_m, regions, threads);
    // With a pose margin each solid eroded by it, one it leaves nothing of dropped (swz boundary).
    if (pose_margin.any()) {
      std::vector<CertifiedSolid> eroded;
      for (CertifiedSolid& c : solids) {
        const std::optional<ConvexSolid> e = ErodeSolid(c.solid, pose_margin);
        if (!e) continue;
        c.solid = *e;
        eroded.push_back(std::move(c));
      }
      solids = std::move(eroded);
    }
    const RegionMesh mesh = BuildRegionMesh(z_m, regions);
    region = RegionMeshVolumeRad2M(mesh);
  }
  double centred = 0;
  for (const CertifiedSolid& c : solids) {
    if (c.solid.kind == SolidKind::kCentredCylinder) centred = c.solid.VolumeRad2M();
  }
  py::list list;
  for (const CertifiedSolid& c : solids) list.append(SolidDict(c, centred));
  py::dict d;
  d["solids"] = list;
  d["swz_volume_rad2_m"] = region;
  return d;
}

/// Broadcasts the three coordinates (scalars or arrays) as NumPy does, as float64 arrays of one shape.
std::vector<py::array_t<double>> BroadcastPoses(const py::object& alpha_rad, const py::object& beta_rad,
                                                const py::object& z_m) {
  const py::object np = py::module_::import("numpy");
  const py::tuple b = np.attr("broadcast_arrays")(np.attr("asarray")(alpha_rad, "float64"),
                                                  np.attr("asarray")(beta_rad, "float64"),
                                                  np.attr("asarray")(z_m, "float64"));
  std::vector<py::array_t<double>> out;
  for (const py::handle h : b) {
    out.push_back(py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
        np.attr("ascontiguousarray")(h)));
  }
  return out;
}

bool IsScalar(const py::object& x) {
  return py::isinstance<py::float_>(x) || py::isinstance<py::int_>(x) ||
         (py::isinstance<py::array>(x) && py::array(x).ndim() == 0);
}

/// zone.contains / nearest / distance over scalars or arrays: `f(pose, i)` for each pose i.
template <typename F>
void ForEachPose(const std::vector<py::array_t<double>>& xyz, F f) {
  const double* a = xyz[0].data();
  const double* b = xyz[1].data();
  const double* z = xyz[2].data();
  const py::ssize_t n = xyz[0].size();
  py::gil_scoped_release release;
  for (py::ssize_t i = 0; i < n; ++i) f(PlatformPose{a[i], b[i], z[i]}, i);
}

py::object ZoneContains(const SafeZone& zone, const py::object& alpha_rad, const py::object& beta_rad,
                        const py::object& z_m) {
  const auto xyz = BroadcastPoses(alpha_rad, beta_rad, z_m);
  py::array_t<bool> out(std::vector<py::ssize_t>(xyz[0].shape(), xyz[0].shape() + xyz[0].ndim()));
  bool* o = out.mutable_data();
  ForEachPose(xyz, [&](const PlatformPose& x, py::ssize_t i) { o[i] = zone.Contains(x); });
  if (IsScalar(alpha_rad) && IsScalar(beta_rad) && IsScalar(z_m)) return py::bool_(o[0]);
  return std::move(out);
}

py::object ZoneNearest(const SafeZone& zone, const py::object& alpha_rad, const py::object& beta_rad,
                       const py::object& z_m, bool distance_only) {
  const auto xyz = BroadcastPoses(alpha_rad, beta_rad, z_m);
  const std::vector<py::ssize_t> shape(xyz[0].shape(), xyz[0].shape() + xyz[0].ndim());
  py::array_t<double> a(shape), b(shape), z(shape), d(shape);
  double *pa = a.mutable_data(), *pb = b.mutable_data(), *pz = z.mutable_data(), *pd = d.mutable_data();
  ForEachPose(xyz, [&](const PlatformPose& x, py::ssize_t i) {
    const PlatformPose q = zone.Nearest(x, &pd[i]);
    pa[i] = q.alpha_rad;
    pb[i] = q.beta_rad;
    pz[i] = q.z_m;
  });
  const bool scalar = IsScalar(alpha_rad) && IsScalar(beta_rad) && IsScalar(z_m);
  if (distance_only) return scalar ? py::object(py::float_(pd[0])) : py::object(d);
  if (scalar) return py::make_tuple(pa[0], pb[0], pz[0]);
  return py::make_tuple(a, b, z);
}

/// swz plan: a proven path through the rows of `stops` (N x 3, alpha_rad, beta_rad, z_m; N >= 2) and its
/// joint trajectory. ValueError for a stop that is not safe (or bad arguments), RuntimeError when no path
/// is found within the budget.
py::dict PlanDict(const RobotModel& model, const py::array_t<double>& stops, const std::string& branch,
                  const std::string& collision, double clearance_m, double joint_margin_rad,
                  double time_budget_s, int iterations, unsigned seed, double heave_scale_m,
                  const py::object& bounds, double max_acceleration_rad_s2) {
  if (!PlannerAvailable())
    throw InputError("plan: this swz was built without OMPL (install libompl-dev, rebuild)");
  const auto x = stops.unchecked<2>();
  if (x.shape(1) != 3 || x.shape(0) < 2)
    throw InputError("stops: expected an N x 3 array (alpha_rad, beta_rad, z_m), N >= 2");
  std::vector<PlatformPose> poses;
  for (py::ssize_t k = 0; k < x.shape(0); ++k) {
    for (py::ssize_t c = 0; c < 3; ++c) {
      if (!std::isfinite(x(k, c))) throw InputError("stops: row " + std::to_string(k) + " is not finite");
    }
    poses.push_back({x(k, 0), x(k, 1), x(k, 2)});
  }
  if (!(time_budget_s > 0)) throw InputError("time_budget_s: must be positive");
  if (iterations < 0) throw InputError("iterations: must be at least 0");
  if (seed == 0) throw InputError("seed: must be positive");
  if (!(heave_scale_m > 0)) throw InputError("heave_scale_m: must be positive");
  PlanOptions options;
  options.check.mode = ParseWorkingMode(branch, "branch");
  options.check.collision = ParseCollisionBackend(collision, "collision");
  SetMargins(clearance_m, joint_margin_rad, true, &options.check.clearance_margin_m,
             &options.check.joint_margin_rad);
  options.time_budget_s = time_budget_s;
  options.optimize_iterations = iterations;
  options.seed = seed;
  options.heave_scale_m = heave_scale_m;
  PlanResult plan;
  JointTrajectory trajectory;
  {
    py::gil_scoped_release release;
    if (bounds.is_none()) {
      options.bounds = RobotPlanBounds(model, options.check);
    }
  }
  if (!bounds.is_none()) {
    options.bounds.tilt_max_rad = bounds["tilt_max_rad"].cast<double>();
    options.bounds.z_lo_m = bounds["z_min_m"].cast<double>();
    options.bounds.z_hi_m = bounds["z_max_m"].cast<double>();
  }
  try {
    py::gil_scoped_release release;
    plan = PlanPath(model, poses, options);
    trajectory = TimeParametrise(model, options.check.mode, plan.waypoints, max_acceleration_rad_s2);
  } catch (const PlanStopUnsafe& e) {
    throw InputError("stops: row " + std::to_string(e.stop()) + ": " + e.what());
  } catch (const PlanNotFound& e) {
    throw std::runtime_error(std::string("plan: no path: ") + e.what());
  }
  const auto rows = [](const std::vector<PlatformPose>& p) {
    py::array_t<double> out({static_cast<py::ssize_t>(p.size()), py::ssize_t{3}});
    auto o = out.mutable_unchecked<2>();
    for (size_t k = 0; k < p.size(); ++k) {
      const auto i = static_cast<py::ssize_t>(k);
      o(i, 0) = p[k].alpha_rad, o(i, 1) = p[k].beta_rad, o(i, 2) = p[k].z_m;
    }
    return out;
  };
  py::dict d;
  d["waypoints"] = rows(plan.waypoints);
  py::list edges, legs;
  for (const PlanEdge& e : plan.edges) {
    py::dict de;
    de["proof"] = e.proof;
    de["proof_verdicts"] = e.verdicts;
    edges.append(de);
  }
  for (const PlanLeg& leg : plan.legs) {
    py::dict dl;
    dl["method"] = leg.method;
    dl["edges"] = leg.edges;
    dl["length"] = leg.length;
    dl["straight_length"] = leg.straight_length;
    dl["planning_cpu_s"] = leg.planning_cpu_s;
    dl["time_budget_reached"] = leg.time_budget_reached;
    legs.append(dl);
  }
  d["edges"] = edges;
  d["legs"] = legs;
  d["length"] = plan.length;
  d["straight_length"] = plan.straight_length;
  py::dict t;
  t["joint_names"] = trajectory.joint_names;
  t["max_velocity_rad_s"] = trajectory.max_velocity_rad_s;
  t["time_s"] = trajectory.time_s;
  t["position_rad"] = trajectory.position_rad;
  t["velocity_rad_s"] = trajectory.velocity_rad_s;
  t["acceleration_rad_s2"] = trajectory.acceleration_rad_s2;
  t["poses"] = rows(trajectory.poses);
  d["trajectory"] = t;
  return d;
}

/// swz.optimize's study, in this process: the library's RunOptimizeStudy (study/optimize_study.h), as
/// `swz optimize SPEC --out OUT --quiet [--threads N] [--fresh]` runs it, its robot read as
/// swz.load_robot reads one (meshes in this process). The GIL is released while it runs; every 200 ms
/// the study's thread takes it to check for Ctrl-C (PyErr_CheckSignals), which stops the study after
/// the designs in flight (resumable) and raises KeyboardInterrupt. Returns nothing: the caller reads the
/// tables. @throws InputError (the CLI's one-line message), RuntimeError when stopped.
/// The run options of a study from Python: `threads` (0: all cores) and `fresh` checked as the CLI checks
/// --threads; Ctrl-C (PyErr_CheckSignals, the GIL taken every 200 ms at most) sets `stop`.
study::StudyRunOptions PythonStudyOptions(const std::string& out_dir, const std::string& spec_text,
                                          int threads, bool fresh, std::atomic<bool>* stop) {
  if (out_dir.empty()) throw InputError("--out: folder name is empty");
  CheckThreadCount(threads, "--threads");
  study::StudyRunOptions options;
  options.out_dir = out_dir;
  options.spec_argument = spec_text;
  options.threads = ResolveThreadCount(threads);
  options.mode = fresh ? study::JournalMode::kFresh : study::JournalMode::kAuto;
  options.stop = stop;
  options.poll = [stop]() {
    if (*stop) return;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) *stop = true;  // the error (KeyboardInterrupt) stays set until returned
  };
  return options;
}

/// The spec's robot, read as swz.load_robot reads one (meshes in this process).
RobotModel StudyRobot(const study::SweepSpec& spec) {
  RobotLoadOptions load;
  load.no_srdf = spec.no_srdf;
  return LoadRobot(spec.robot_path, spec.srdf_path, load);
}

/// swz.optimize's study, in this process: the library's RunOptimizeStudy (study/optimize_study.h), as
/// `swz optimize SPEC --out OUT --quiet [--threads N] [--fresh]` runs it. The GIL is released while it
/// runs; Ctrl-C stops it after the designs in flight (resumable) and raises KeyboardInterrupt. Returns
/// nothing: the caller reads the tables. @throws InputError (the CLI's one-line message), RuntimeError
/// when stopped.
void OptimizeStudy(const py::object& spec_path, const py::object& out, int threads, bool fresh) {
  const std::string spec_text = py::str(spec_path).cast<std::string>();
  study::OptimizeSpec spec = study::LoadOptimizeSpec(spec_text);
  if (!study::OptimizerBuilt()) study::RunOptimizer({}, {}, {});  // says how to get pagmo2
  const RobotModel base = StudyRobot(spec.sweep);
  study::PrepareOptimizeStudy(&spec, base);
  std::atomic<bool> stop{false};
  const study::StudyRunOptions options =
      PythonStudyOptions(py::str(out).cast<std::string>(), spec_text, threads, fresh, &stop);
  study::OptimizeOutcome outcome;
  {
    py::gil_scoped_release release;
    outcome = study::RunOptimizeStudy(spec, base, options);
  }
  if (PyErr_Occurred()) throw py::error_already_set();
  if (outcome.stopped) {
    throw std::runtime_error("swz optimize: stopped after " + std::to_string(outcome.computed) +
                             " new designs (" +
                             std::to_string(outcome.designs_before + static_cast<size_t>(outcome.computed)) +
                             " in " + outcome.journal_path + "); run the same call again to resume");
  }
}

/// swz.sweep's study, in this process: the library's RunSweepStudy (study/sweep_study.h), as `swz sweep
/// SPEC --out OUT --quiet [--threads N] [--fresh]` runs it; as OptimizeStudy otherwise.
void SweepStudy(const py::object& spec_path, const py::object& out, int threads, bool fresh) {
  const std::string spec_text = py::str(spec_path).cast<std::string>();
  study::SweepSpec spec = study::LoadSweepSpec(spec_text);
  RobotModel base = StudyRobot(spec);
  const study::SweepSetup setup = study::PrepareSweepStudy(std::move(spec), std::move(base));
  std::atomic<bool> stop{false};
  study::StudyRunOptions options =
      PythonStudyOptions(py::str(out).cast<std::string>(), spec_text, threads, fresh, &stop);
  options.command = "swz sweep";
  study::SweepOutcome outcome;
  {
    py::gil_scoped_release release;
    outcome = study::RunSweepStudy(setup, options);
  }
  if (PyErr_Occurred()) throw py::error_already_set();
  if (outcome.stopped) {
    throw std::runtime_error("swz sweep: stopped after " + std::to_string(outcome.computed) +
                             " new designs (" + std::to_string(outcome.finished) + " of " +
                             std::to_string(setup.designs.size()) + " in " + outcome.journal_path +
                             "); run the same call again to resume");
  }
}

}  // namespace
/// swz.optimize, in Python: the study runs in this process, through the library (OptimizeStudy above:
/// pagmo2, the journal and the threads live in the study stage, src/study); its tables come back as NumPy
/// arrays, read from the files it wrote.
constexpr const char* kOptimizePython = R"PY(
def _study_table(path):
    """A study's CSV table as a dict of columns: NumPy float arrays (NaN for an empty cell), or arrays of
    str for a column that is not all numbers."""
    import csv
    import numpy as np
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        columns = {}
        for c in reader.fieldnames or []:
            cells = [r[c] for r in rows]
            try:
                columns[c] = np.array([float(v) if v != "" else np.nan for v in cells], dtype=float)
            except ValueError:
                columns[c] = np.array(cells, dtype=str)
        return columns


def optimize(spec, out, threads=0, fresh=False):
    """Runs the optimisation study of SPEC (docs/optimize.md) into the folder OUT, in this process, as
    `swz optimize SPEC --out OUT --threads THREADS` does (the same files), and returns its tables: a dict
    with "evaluations", "pareto" and "convergence" (each a dict of columns, as in the CSV files: NumPy
    float arrays, NaN for an empty cell; text columns as NumPy arrays of str) and "summary" (summary.json
    as a dict). threads=0: all cores. A study already in OUT resumes from its journal (fresh=True: starts
    over). The GIL is released while it runs; Ctrl-C stops it after the designs in flight (resumable) and
    raises KeyboardInterrupt. A bad spec raises ValueError (InputError) with swz's one-line message."""
    import json, os
    _optimize_study(os.fspath(spec), os.fspath(out), int(threads), bool(fresh))
    def table(name):
        return _study_table(os.path.join(os.fspath(out), name))
    with open(os.path.join(os.fspath(out), "summary.json")) as f:
        summary = json.load(f)
    return {"evaluations": table("evaluations.csv"), "pareto": table("pareto.csv"),
            "convergence": table("convergence.csv"), "summary": summary}


def sweep(spec, out, threads=0, fresh=False):
    """Runs the sweep of SPEC (docs/sweeps.md) into the folder OUT, in this process, as `swz sweep SPEC
    --out OUT --threads THREADS` does (the same files), and returns its tables: a dict with "designs" and
    "curves" (dicts of columns, as swz.optimize's) and "summary" (summary.json as a dict). threads=0: all
    cores; a sweep already in OUT resumes from its journal (fresh=True: starts over); the GIL is released,
    Ctrl-C raises KeyboardInterrupt (resumable); a bad spec raises ValueError (InputError)."""
    import json, os
    _sweep_study(os.fspath(spec), os.fspath(out), int(threads), bool(fresh))
    def table(name):
        return _study_table(os.path.join(os.fspath(out), name))
    with open(os.path.join(os.fspath(out), "summary.json")) as f:
        summary = json.load(f)
    return {"designs": table("designs.csv"), "curves": table("curves.csv"), "summary": summary}
)PY";

}  // namespace swz

PYBIND11_MODULE(swz, m) {
  using namespace swz;
  m.doc() = "Safe working zones of 3-RRS parallel manipulators (Patel et al. 2017). SI units, radians.";
  m.attr("__version__") = SWZ_VERSION_STRING;
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  py::class_<RobotModel>(m, "RobotModel", "A 3-RRS read from URDF (+ SRDF). Immutable.")
      .def_readonly("name", &RobotModel::name)
      .def_readonly("source_path", &RobotModel::source_path)
      .def_readonly("srdf_path", &RobotModel::srdf_path, "The SRDF applied; empty with no_srdf=True")
      .def_readonly("srdf_robot_name", &RobotModel::srdf_robot_name)
      .def_readonly("base_radius_m", &RobotModel::base_radius_m, "b")
      .def_readonly("platform_radius_m", &RobotModel::platform_radius_m, "a")
      .def_readonly("active_length_m", &RobotModel::active_length_m, "l")
      .def_readonly("passive_length_m", &RobotModel::passive_length_m, "r")
      .def("__repr__", [](const RobotModel& r) {
        return "<swz.RobotModel '" + r.name + "' a=" + std::to_string(r.platform_radius_m) +
               " b=" + std::to_string(r.base_radius_m) + " l=" + std::to_string(r.active_length_m) +
               " r=" + std::to_string(r.passive_length_m) + " m>";
      });

  py::class_<SafeZone>(
      m, "SafeZone",
      "A run's proven safe zone, for a controller (swz/safe_zone.h, docs/safe_zone.md): SafeZone(folder) "
      "reads "
      "FOLDER/summary.json, slices.csv and boundary_summary.json (when there) with swz path's checks. "
      "contains() is True only where a proof covers the pose (S3, the boundary's solids, the summary's "
      "cylinders, each row's disk at exactly its heave); nearest() is the closest pose of a proven solid "
      "under sqrt(d_alpha^2 + d_beta^2 + (d_z / heave_scale_m)^2) (rad). Radians and metres; scalars or "
      "NumPy arrays (broadcast).")
      .def(py::init([](const py::object& folder, const RobotModel* robot, const std::string& branch,
                       double clearance_m, double joint_margin_rad, double heave_scale_m, bool use_boundary) {
             CheckFinite(clearance_m, "clearance_m");
             CheckFinite(joint_margin_rad, "joint_margin_rad");
             CheckFinite(heave_scale_m, "heave_scale_m");
             SafeZoneOptions options;
             options.robot = robot;
             options.branch = branch;
             options.clearance_margin_m = clearance_m;
             options.joint_margin_rad = joint_margin_rad;
             options.heave_scale_m = heave_scale_m;
             options.use_boundary = use_boundary;
             return SafeZone::Load(py::str(folder).cast<std::string>(), options);
           }),
           py::arg("folder"), py::arg("robot") = nullptr, py::arg("branch") = "",
           py::arg("clearance_m") = 0.0, py::arg("joint_margin_rad") = 0.0, py::arg("heave_scale_m") = 0.0,
           py::arg("use_boundary") = true,
           "robot: the folder must be of it (URDF, SRDF, meshes); branch: of that working mode; clearance_m, "
           "joint_margin_rad: the margins asked (a source proven with smaller ones is refused); "
           "heave_scale_m: the metric's length (0: the platform radius a). Raises ValueError (one line "
           "naming the file) for a missing, incomplete or foreign folder.")
      .def("contains", &ZoneContains, py::arg("alpha_rad"), py::arg("beta_rad"), py::arg("z_m"),
           "True where a proof covers the pose (bool, or a bool array of the broadcast shape).")
      .def(
          "nearest",
          [](const SafeZone& zone, const py::object& a, const py::object& b, const py::object& z) {
            return ZoneNearest(zone, a, b, z, false);
          },
          py::arg("alpha_rad"), py::arg("beta_rad"), py::arg("z_m"),
          "The closest proven pose, (alpha_rad, beta_rad, z_m): the pose itself when contains() is True "
          "(a tuple of floats, or of three arrays of the broadcast shape).")
      .def(
          "distance",
          [](const SafeZone& zone, const py::object& a, const py::object& b, const py::object& z) {
            return ZoneNearest(zone, a, b, z, true);
          },
          py::arg("alpha_rad"), py::arg("beta_rad"), py::arg("z_m"),
          "The metric distance to nearest() (rad; 0 inside).")
      .def_property_readonly("heave_scale_m", &SafeZone::heave_scale_m)
      .def_property_readonly("folder", &SafeZone::folder)
      .def_property_readonly("branch", &SafeZone::branch)
      .def_property_readonly(
          "slice_z_m",
          [](const SafeZone& z) { return py::array_t<double>(z.slice_z_m().size(), z.slice_z_m().data()); })
      .def_property_readonly("slice_radius_rad",
                             [](const SafeZone& z) {
                               return py::array_t<double>(z.slice_radius_rad().size(),
                                                          z.slice_radius_rad().data());
                             })
      .def_property_readonly(
          "solids",
          [](const SafeZone& zone) {
            py::list list;
            for (const ZoneSolid& s : zone.solids()) {
              py::dict d;
              d["source"] = s.source;
              d["kind"] = SolidKindName(s.solid.kind);
              d["z_min_m"] = s.solid.z_min_m;
              d["z_max_m"] = s.solid.z_max_m;
              d["volume_rad2_m"] = s.solid.VolumeRad2M();
              list.append(d);
            }
            return list;
          },
          "The proven solids: source (file and field), kind, z range, volume.")
      .def("__repr__", [](const SafeZone& z) {
        return "<swz.SafeZone '" + z.folder() + "' " + std::to_string(z.solids().size()) + " solids, " +
               std::to_string(z.slice_z_m().size()) + " slices>";
      });

  m.def(
      "load_robot",
      [](const py::object& urdf, const py::object& srdf, bool allow_large_meshes, bool no_srdf) {
        RobotLoadOptions options;
        options.allow_large_meshes = allow_large_meshes;
        options.no_srdf = no_srdf;
        const std::string srdf_path = srdf.is_none() ? std::string() : py::str(srdf).cast<std::string>();
        RobotModel model = LoadRobot(py::str(urdf).cast<std::string>(), srdf_path, options);
        if (const std::string mismatch = SrdfNameMismatch(model); !mismatch.empty()) {
          py::module_::import("warnings").attr("warn")(mismatch);
        }
        return model;
      },
      py::arg("urdf"), py::arg("srdf") = py::none(), py::arg("allow_large_meshes") = false,
      py::arg("no_srdf") = false,
      "Loads a robot: the URDF and its SRDF (srdf, or the .srdf beside the URDF when srdf is None). A "
      "missing SRDF raises ValueError unless no_srdf=True (then every pair of links is checked, adjacent "
      "ones too, and the ball joints have no cones); an SRDF naming another robot warns. Raises ValueError "
      "on bad input.");
  m.def("solve_pose", &SolvePoseDict, py::arg("robot"), py::arg("alpha_rad"), py::arg("beta_rad"),
        py::arg("z_m"), py::arg("branch") = "out", py::arg("mode") = py::none(),
        "Parasitic motion, joint angles, ball centres and the determinants s1_det_m6, s2_det_m6 (zero: "
        "singular) of one pose (branch: 'out', 'in' or one branch per leg, 'out,in,out', as swz --branch; "
        "every function takes branch, and mode as its deprecated alias).");
  m.def("singularities", &Singularities, py::arg("robot"), py::arg("poses"), py::arg("branch") = "out",
        py::arg("mode") = py::none(),
        "S1 and S2 (m^6) of the N poses of an N x 3 array (alpha_rad, beta_rad, z_m); NaN if unreachable.");
  m.def("pose_report", &PoseReportDict, py::arg("robot"), py::arg("alpha_rad"), py::arg("beta_rad"),
        py::arg("z_m"), py::arg("branch") = "out", py::arg("collision") = "fcl",
        py::arg("joint_limits") = true, py::arg("pairs") = false, py::arg("mode") = py::none(),
        py::arg("clearance_m") = 0.0, py::arg("joint_margin_rad") = 0.0, py::arg("singularity_margin") = 0.0,
        py::arg("pose_margin_rad") = 0.0, py::arg("pose_margin_m") = 0.0,
        "The report of `swz pose` as a dict, the verdict first (safe, s1_safe, s2_safe, s3_safe, limit, "
        "leg, element): joints and limits, s1_det_m6, s2_det_m6, urdf_joint_positions, and with pairs=True "
        "(swz pose --pairs) every listed pair. With pose_margin_rad / pose_margin_m (swz pose "
        "--pose-margin): 'pose_margin' (angle_deg, length_m, box_proven_safe: every pose within the margin "
        "proven safe at S3, proven_angle_deg, axis_s2_proven).");
  m.def("search_slice", &SearchSliceDict, py::arg("robot"), py::arg("z_m"), py::arg("branch") = "out",
        py::arg("angle_step_rad") = kDefaultAngleStepRad, py::arg("tolerance_rad") = kDefaultToleranceRad,
        py::arg("include_s3") = true, py::arg("joint_limits") = true, py::arg("collision") = "fcl",
        py::arg("mode") = py::none(), py::arg("clearance_m") = 0.0, py::arg("joint_margin_rad") = 0.0,
        py::arg("singularity_margin") = 0.0,
        "The certified radii of one heave slice, as one row of `swz run`: s1, s2, s3 each with the proven "
        "radius_rad, the witness's tilt upper_rad, the limit and the witness pose.");
  m.def("run_swz", &RunSwzDict, py::arg("robot"), py::arg("z_min_m"), py::arg("z_max_m"),
        py::arg("z_step_m") = 5e-4, py::arg("branch") = "out",
        py::arg("angle_step_rad") = kDefaultAngleStepRad, py::arg("tolerance_rad") = kDefaultToleranceRad,
        py::arg("include_s3") = true, py::arg("joint_limits") = true, py::arg("collision") = "fcl",
        py::arg("threads") = 0, py::arg("prove_cylinders") = true, py::arg("cylinder_height_m") = py::none(),
        py::arg("mode") = py::none(), py::arg("clearance_m") = 0.0, py::arg("joint_margin_rad") = 0.0,
        py::arg("pose_margin_rad") = 0.0, py::arg("pose_margin_m") = 0.0, py::arg("singularity_margin") = 0.0,
        "The safe working zone over a heave range, as swz run's table: NumPy arrays per column, slices.csv's "
        "in radians (z_m, r_s1_rad, r_s1_upper_rad, s1_direction_rad, s1_alpha_rad, s1_beta_rad: the "
        "witness; s1_limit, s1_leg ('leg1'... or None), s1_element as lists; the same for s2, s3; "
        "s2_centre_sign), the largest-volume cylinder on the "
        "slices, and (prove_cylinders) 'cylinders': the largest-volume one and, with cylinder_height_m, the "
        "widest of that height, each with its radius proven for every heave of its range, as swz run's "
        "summary. With pose_margin_rad / pose_margin_m (swz run --pose-margin): r_s1_pose_margin_rad... "
        "and the cylinders under them. The GIL is released while it runs.");
  m.def("check_path", &CheckPath, py::arg("robot"), py::arg("poses"), py::arg("table") = py::none(),
        py::arg("branch") = "out", py::arg("collision") = "fcl", py::arg("angle_step_rad") = DegToRad(0.125),
        py::arg("z_step_m") = 5e-4, py::arg("mode") = py::none(), py::arg("clearance_m") = 0.0,
        py::arg("joint_margin_rad") = 0.0, py::arg("singularity_margin") = 0.0,
        py::arg("pose_margin_rad") = 0.0, py::arg("pose_margin_m") = 0.0,
        "swz path: a chain of straight segments through the rows of an N x 3 array (alpha_rad, beta_rad, "
        "z_m). Per segment a dict: 'proof' ('proven_safe', 'unsafe' or 'unproven': every pose of it, every "
        "heave, S1 + S2 + S3; 'proof_failure': a pose it found failing, 'proof_stuck_at': where an unproven "
        "one stopped; with pose_margin_rad / pose_margin_m, as swz path --pose-margin, every pose "
        "within that margin of the segment's too), the dense check ('verified_safe', 'poses_checked', "
        "'first_failure': the segment's own poses), and with a run's table (run_swz's dict) "
        "'inside_swz_table'. The GIL is released while it runs.");
  m.def("plan", &PlanDict, py::arg("robot"), py::arg("stops"), py::arg("branch") = "out",
        py::arg("collision") = "fcl", py::arg("clearance_m") = 0.0, py::arg("joint_margin_rad") = 0.0,
        py::arg("time_budget_s") = 1.0, py::arg("iterations") = 300, py::arg("seed") = 1u,
        py::arg("heave_scale_m") = kDefaultPlanHeaveScaleM, py::arg("bounds") = py::none(),
        py::arg("max_acceleration_rad_s2") = kDefaultMaxJointAccelerationRadS2,
        "swz plan: a path through the rows of `stops` (N x 3: alpha_rad, beta_rad, z_m; start, vias, goal) "
        "whose every pose is proven safe at S3 (straight, or planned by OMPL with every edge proven), and "
        "its joint trajectory. A dict: 'waypoints' (M x 3), 'edges' (each 'proof': 'solid' or 'segment'), "
        "'legs' ('method': 'straight' or 'planned', 'planning_cpu_s', lengths in the metric sqrt(da^2 + "
        "db^2 + (dz / heave_scale_m)^2)), 'length', 'straight_length', and 'trajectory' (joint_names, "
        "time_s, position_rad, velocity_rad_s, acceleration_rad_s2, poses). `bounds`: a dict tilt_max_rad, "
        "z_min_m, z_max_m (None: from the robot). ValueError for a stop that is not safe, RuntimeError when "
        "no path is found within the budget. Deterministic for a seed. The GIL is released while it runs.");
  m.def("slice_boundary", &SliceBoundaryDict, py::arg("robot"), py::arg("z_m"),
        py::arg("directions") = kDefaultBoundaryDirections, py::arg("branch") = "out",
        py::arg("angle_step_rad") = kDefaultAngleStepRad, py::arg("tolerance_rad") = kDefaultToleranceRad,
        py::arg("joint_limits") = true, py::arg("collision") = "fcl", py::arg("mode") = py::none(),
        py::arg("clearance_m") = 0.0, py::arg("joint_margin_rad") = 0.0, py::arg("singularity_margin") = 0.0,
        "swz boundary on one slice: per direction (direction_rad) each level's proven radius r_<s>_rad (the "
        "vertices of a star polygon proven whole), its witness tilt and limit, the polygon's centred disk "
        "and area; and inside the SWZ (S3) the largest convex polygon (s3_convex_rad, per direction), "
        "centred ellipse and disk anywhere (alpha, beta, radius). The GIL is released while it runs.");
  m.def("convex_solids", &ConvexSolidsDict, py::arg("robot"), py::arg("z_m"),
        py::arg("directions") = kDefaultBoundaryDirections, py::arg("branch") = "out",
        py::arg("angle_step_rad") = kDefaultAngleStepRad, py::arg("tolerance_rad") = kDefaultToleranceRad,
        py::arg("joint_limits") = true, py::arg("collision") = "fcl", py::arg("threads") = 1,
        py::arg("mode") = py::none(), py::arg("clearance_m") = 0.0, py::arg("joint_margin_rad") = 0.0,
        py::arg("singularity_margin") = 0.0, py::arg("pose_margin_rad") = 0.0, py::arg("pose_margin_m") = 0.0,
        "swz boundary's convex solids on the slices z_m (increasing): the centred, tilted and elliptic "
        "cylinders and the convex prism, each proven for every heave of its range (kind, z range, shape in "
        "rad, proven_scale, volume_rad2_m and its ratio to the centred cylinder's), and the volume of the "
        "SWZ's mesh (swz_volume_rad2_m, without the pose margin). With pose_margin_rad / pose_margin_m (swz "
        "boundary --pose-margin) each solid eroded by it (a solid it leaves nothing of dropped). The GIL is "
        "released while it runs.");
  m.def("evaluate_design", &EvaluateDesignDict, py::arg("robot"), py::arg("parameters"),
        py::arg("z_min_m") = 0.0, py::arg("z_max_m") = py::none(), py::arg("z_step_m") = 0.02,
        py::arg("branch") = "out", py::arg("angle_step_rad") = DegToRad(1.0),
        py::arg("tolerance_rad") = kDesignToleranceRad, py::arg("include_s3") = true,
        py::arg("collision") = "fcl", py::arg("cylinder_height_m") = py::none(),
        py::arg("cone_axis") = "reaim", py::arg("threads") = 1, py::arg("mode") = py::none(),
        py::arg("max_radius_rad") = kDesignMaxRadiusRad, py::arg("block_heave_m") = kDesignBlockHeaveM,
        "One design of a sweep, as swz sweep evaluates it: the robot varied by `parameters` (a dict of "
        "a_m, b_m, l_m, r_m, ball_max_tilt_rad, link_section_scale, active_/passive_lower_rad/upper_rad, "
        "or the sweep spec's names in degrees: ball_max_tilt_deg, active_lower_deg, ...; absent keys keep "
        "the robot's), its curves (z_m, r_s1_rad, r_s2_rad, r_s3_rad, s3_limit) up to "
        "z_max_m (None: the reach l + r), SWZ volume and cylinders, at the sweep's design-study defaults "
        "(tolerance_rad 0.1 deg, max_radius_rad 60 deg, block_heave_m 0.04; r_s1 and r_s2 searched only as "
        "far as r_s3 needs; 8 first cover sectors). An invalid design gives "
        "valid=False and the reason.");
  m.def(
      "largest_volume_cylinder",
      [](const std::vector<double>& z_m, const std::vector<double>& radius_rad) {
        if (z_m.size() != radius_rad.size()) throw InputError("z_m and radius_rad: not of the same length");
        return CylinderDict(LargestVolumeCylinder(z_m, radius_rad));
      },
      py::arg("z_m"), py::arg("radius_rad"),
      "The cylinder of largest volume under a radius curve (Fig. 5's), or None.");
  m.def("_optimize_study", &OptimizeStudy, py::arg("spec"), py::arg("out"), py::arg("threads") = 0,
        py::arg("fresh") = false, "swz.optimize's study, without its tables (use swz.optimize).");
  m.def("_sweep_study", &SweepStudy, py::arg("spec"), py::arg("out"), py::arg("threads") = 0,
        py::arg("fresh") = false, "swz.sweep's study, without its tables (use swz.sweep).");
  // swz.optimize and swz.sweep (kOptimizePython): defined in the module's own namespace, InputError in
  // reach.
  py::dict scope = m.attr("__dict__");
  py::exec(kOptimizePython, scope);
}
