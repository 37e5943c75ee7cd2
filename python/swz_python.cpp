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

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "results/pose_report.h"
#include "swz/angles.h"
#include "swz/certified_shapes.h"
#include "swz/cylinders.h"
#include "swz/design_evaluation.h"
#include "swz/design_variation.h"
#include "swz/error.h"
#include "swz/heave_proofs.h"
#include "swz/kinematics.h"
#include "swz/path_check.h"
#include "swz/pose_margins.h"
#include "swz/region_mesh.h"
#include "swz/region_shapes.h"
#include "swz/robot_loader.h"
#include "swz/singularity.h"
#include "swz/slice_boundary.h"
#include "swz/slice_search.h"
#include "swz/swz_run.h"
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

/// The JSON report of `swz pose` as a dict.
py::object PoseReportDict(const RobotModel& model, double alpha_rad, double beta_rad, double z_m,
                          const std::string& branch, const std::string& collision, bool joint_limits,
                          bool pairs, const py::object& mode, double clearance_m, double joint_margin_rad) {
  CheckFinite(alpha_rad, "alpha_rad");
  CheckFinite(beta_rad, "beta_rad");
  CheckFinite(z_m, "z_m");
  PoseCheckOptions options;
  options.mode = BranchArgument(branch, mode);
  options.collision = ParseCollisionBackend(collision, "collision");
  options.joint_limits = joint_limits;
  SetMargins(clearance_m, joint_margin_rad, joint_limits, &options.clearance_margin_m,
             &options.joint_margin_rad);
  PoseJsonOptions json;
  json.pairs = pairs;
  const nlohmann::ordered_json report = PoseReport(model, {alpha_rad, beta_rad, z_m}, options, nullptr, json);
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
                                double joint_margin_rad) {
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
  return options;
}

py::dict SearchSliceDict(const RobotModel& model, double z_m, const std::string& branch,
                         double angle_step_rad, double tolerance_rad, bool include_s3, bool joint_limits,
                         const std::string& collision, const py::object& mode, double clearance_m,
                         double joint_margin_rad) {
  CheckHeaves(model, z_m, z_m, "z_m", "z_m");
  SliceSearchOptions options = SliceOptions(BranchArgument(branch, mode), angle_step_rad, tolerance_rad,
                                            joint_limits, collision, clearance_m, joint_margin_rad);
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
                    double joint_margin_rad) {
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
  const std::vector<double>& under = radius[include_s3 ? "s3" : "s2"];
  const std::optional<SwzCylinder> largest = LargestVolumeCylinder(z, under);
  d["largest_volume_cylinder"] = CylinderDict(largest);
  if (prove_cylinders) {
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
                   double z_step_m, const py::object& mode, double clearance_m, double joint_margin_rad) {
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
  std::vector<SegmentProof> proofs;
  std::vector<DenseVerdict> dense;
  std::vector<TableVerdict> inside;
  {
    py::gil_scoped_release release;
    const PlatformSpeedTable speeds(model);
    PoseEvaluator evaluator(model, check, &speeds);
    for (py::ssize_t k = 0; k + 1 < x.shape(0); ++k) {
      const PlatformPose from = PoseRow(x, k), to = PoseRow(x, k + 1);
      proofs.push_back(ProveSegment(evaluator, ConstraintLevel::kS3, from, to));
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
                            const std::string& cone_axis, int threads, const py::object& mode) {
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
                           double joint_margin_rad) {
  CheckHeaves(model, z_m, z_m, "z_m", "z_m");
  const SliceSearchOptions options = SliceOptions(BranchArgument(branch, mode), angle_step_rad, tolerance_rad,
                                                  joint_limits, collision, clearance_m, joint_margin_rad);
  SliceBoundary b;
  RegionShapes shapes;
  {
    py::gil_scoped_release release;
    const PlatformSpeedTable speeds(model);
    PoseEvaluator evaluator(model, PoseCheckOptionsFor(options), &speeds);
    b = SearchSliceBoundary(evaluator, z_m, options, directions);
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
                          const py::object& mode, double clearance_m, double joint_margin_rad) {
  const SliceSearchOptions options = SliceOptions(BranchArgument(branch, mode), angle_step_rad, tolerance_rad,
                                                  joint_limits, collision, clearance_m, joint_margin_rad);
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

}  // namespace
/// swz.optimize, in Python: the study runs in the command line's `swz optimize` (pagmo2, the journal, the
/// threads and ranks live there, and the module stays a sibling of the CLI, not a user of its code); its
/// tables come back as NumPy arrays.
constexpr const char* kOptimizePython = R"PY(
def optimize(spec, out, threads=0, fresh=False, executable=None):
    """Runs `swz optimize SPEC --out OUT` (docs/optimize.md) and returns its tables: a dict with
    "evaluations", "pareto" and "convergence" (each a dict of columns, as in the CSV files: NumPy float
    arrays, NaN for an empty cell; text columns as NumPy arrays of str) and "summary" (summary.json as a
    dict). A study already in OUT resumes from its journal (fresh=True: starts over). The swz executable:
    `executable`, else $SWZ_CLI, else the build tree's beside this module (../src/swz), else swz on PATH.
    A bad spec raises ValueError (InputError) with swz's one-line message; a stopped study RuntimeError."""
    import csv, json, os, shutil, subprocess
    import numpy as np
    exe = executable or os.environ.get("SWZ_CLI")
    if not exe:
        beside = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "src", "swz")
        exe = beside if os.path.isfile(beside) else shutil.which("swz")
    if not exe:
        raise RuntimeError("swz.optimize: no swz executable found (pass executable=, or set SWZ_CLI)")
    argv = [str(exe), "optimize", os.fspath(spec), "--out", os.fspath(out), "--quiet", "--threads", str(int(threads))]
    if fresh:
        argv.append("--fresh")
    done = subprocess.run(argv, capture_output=True, text=True)
    if done.returncode == 2:
        message = done.stderr.strip().splitlines()[-1] if done.stderr.strip() else "swz optimize: exit 2"
        raise InputError(message.replace("swz: error: ", "", 1))
    if done.returncode != 0:
        raise RuntimeError("swz optimize: exit %d: %s" % (done.returncode, done.stderr.strip() or done.stdout.strip()))
    def table(name):
        with open(os.path.join(os.fspath(out), name), newline="") as f:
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
    with open(os.path.join(os.fspath(out), "summary.json")) as f:
        summary = json.load(f)
    return {"evaluations": table("evaluations.csv"), "pareto": table("pareto.csv"),
            "convergence": table("convergence.csv"), "summary": summary}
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
        py::arg("clearance_m") = 0.0, py::arg("joint_margin_rad") = 0.0,
        "The report of `swz pose` as a dict, the verdict first (safe, s1_safe, s2_safe, s3_safe, limit, "
        "leg, element): joints and limits, s1_det_m6, s2_det_m6, urdf_joint_positions, and with pairs=True "
        "(swz pose --pairs) every listed pair.");
  m.def("search_slice", &SearchSliceDict, py::arg("robot"), py::arg("z_m"), py::arg("branch") = "out",
        py::arg("angle_step_rad") = kDefaultAngleStepRad, py::arg("tolerance_rad") = kDefaultToleranceRad,
        py::arg("include_s3") = true, py::arg("joint_limits") = true, py::arg("collision") = "fcl",
        py::arg("mode") = py::none(), py::arg("clearance_m") = 0.0, py::arg("joint_margin_rad") = 0.0,
        "The certified radii of one heave slice, as one row of `swz run`: s1, s2, s3 each with the proven "
        "radius_rad, the witness's tilt upper_rad, the limit and the witness pose.");
  m.def("run_swz", &RunSwzDict, py::arg("robot"), py::arg("z_min_m"), py::arg("z_max_m"),
        py::arg("z_step_m") = 5e-4, py::arg("branch") = "out",
        py::arg("angle_step_rad") = kDefaultAngleStepRad, py::arg("tolerance_rad") = kDefaultToleranceRad,
        py::arg("include_s3") = true, py::arg("joint_limits") = true, py::arg("collision") = "fcl",
        py::arg("threads") = 0, py::arg("prove_cylinders") = true, py::arg("cylinder_height_m") = py::none(),
        py::arg("mode") = py::none(), py::arg("clearance_m") = 0.0, py::arg("joint_margin_rad") = 0.0,
        "The safe working zone over a heave range, as swz run's table: NumPy arrays per column, slices.csv's "
        "in radians (z_m, r_s1_rad, r_s1_upper_rad, s1_direction_rad, s1_alpha_rad, s1_beta_rad: the "
        "witness; s1_limit, s1_leg ('leg1'... or None), s1_element as lists; the same for s2, s3; "
        "s2_centre_sign), the largest-volume cylinder on the "
        "slices, and (prove_cylinders) 'cylinders': the largest-volume one and, with cylinder_height_m, the "
        "widest of that height, each with its radius proven for every heave of its range, as swz run's "
        "summary. The GIL is released while it runs.");
  m.def("check_path", &CheckPath, py::arg("robot"), py::arg("poses"), py::arg("table") = py::none(),
        py::arg("branch") = "out", py::arg("collision") = "fcl", py::arg("angle_step_rad") = DegToRad(0.125),
        py::arg("z_step_m") = 5e-4, py::arg("mode") = py::none(), py::arg("clearance_m") = 0.0,
        py::arg("joint_margin_rad") = 0.0,
        "swz path: a chain of straight segments through the rows of an N x 3 array (alpha_rad, beta_rad, "
        "z_m). Per segment a dict: 'proof' ('proven_safe', 'unsafe' or 'unproven': every pose of it, every "
        "heave, S1 + S2 + S3; 'proof_failure': a pose it found failing, 'proof_stuck_at': where an unproven "
        "one stopped), the dense check ('verified_safe', 'poses_checked', 'first_failure'), and "
        "with a run's table (run_swz's dict) 'inside_swz_table'. The GIL is released while it runs.");
  m.def("slice_boundary", &SliceBoundaryDict, py::arg("robot"), py::arg("z_m"),
        py::arg("directions") = kDefaultBoundaryDirections, py::arg("branch") = "out",
        py::arg("angle_step_rad") = kDefaultAngleStepRad, py::arg("tolerance_rad") = kDefaultToleranceRad,
        py::arg("joint_limits") = true, py::arg("collision") = "fcl", py::arg("mode") = py::none(),
        py::arg("clearance_m") = 0.0, py::arg("joint_margin_rad") = 0.0,
        "swz boundary on one slice: per direction (direction_rad) each level's proven radius r_<s>_rad (the "
        "vertices of a star polygon proven whole), its witness tilt and limit, the polygon's centred disk "
        "and area; and inside the SWZ (S3) the largest convex polygon (s3_convex_rad, per direction), "
        "centred ellipse and disk anywhere (alpha, beta, radius). The GIL is released while it runs.");
  m.def("convex_solids", &ConvexSolidsDict, py::arg("robot"), py::arg("z_m"),
        py::arg("directions") = kDefaultBoundaryDirections, py::arg("branch") = "out",
        py::arg("angle_step_rad") = kDefaultAngleStepRad, py::arg("tolerance_rad") = kDefaultToleranceRad,
        py::arg("joint_limits") = true, py::arg("collision") = "fcl", py::arg("threads") = 1,
        py::arg("mode") = py::none(), py::arg("clearance_m") = 0.0, py::arg("joint_margin_rad") = 0.0,
        "swz boundary's convex solids on the slices z_m (increasing): the centred, tilted and elliptic "
        "cylinders and the convex prism, each proven for every heave of its range (kind, z range, shape in "
        "rad, proven_scale, volume_rad2_m and its ratio to the centred cylinder's), and the volume of the "
        "SWZ's mesh (swz_volume_rad2_m). The GIL is released while it runs.");
  m.def("evaluate_design", &EvaluateDesignDict, py::arg("robot"), py::arg("parameters"),
        py::arg("z_min_m") = 0.0, py::arg("z_max_m") = py::none(), py::arg("z_step_m") = 0.02,
        py::arg("branch") = "out", py::arg("angle_step_rad") = DegToRad(1.0),
        py::arg("tolerance_rad") = kDefaultToleranceRad, py::arg("include_s3") = true,
        py::arg("collision") = "fcl", py::arg("cylinder_height_m") = py::none(),
        py::arg("cone_axis") = "reaim", py::arg("threads") = 1, py::arg("mode") = py::none(),
        "One design of a sweep, as swz sweep evaluates it: the robot varied by `parameters` (a dict of "
        "a_m, b_m, l_m, r_m, ball_max_tilt_rad, link_section_scale, active_/passive_lower_rad/upper_rad, "
        "or the sweep spec's names in degrees: ball_max_tilt_deg, active_lower_deg, ...; absent keys keep "
        "the robot's), its curves (z_m, r_s1_rad, r_s2_rad, r_s3_rad, s3_limit) up to "
        "z_max_m (None: the reach l + r), SWZ volume and cylinders. An invalid design gives valid=False "
        "and the reason.");
  m.def(
      "largest_volume_cylinder",
      [](const std::vector<double>& z_m, const std::vector<double>& radius_rad) {
        if (z_m.size() != radius_rad.size()) throw InputError("z_m and radius_rad: not of the same length");
        return CylinderDict(LargestVolumeCylinder(z_m, radius_rad));
      },
      py::arg("z_m"), py::arg("radius_rad"),
      "The cylinder of largest volume under a radius curve (Fig. 5's), or None.");
  // swz.optimize (kOptimizePython): defined in the module's own namespace, InputError in reach.
  py::dict scope = m.attr("__dict__");
  py::exec(kOptimizePython, scope);
}
