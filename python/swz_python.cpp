// Python bindings (pybind11): the robot loader, the kinematics, the pose report of `swz pose` and the
// certified slice search, for scripts and notebooks. SI units and radians, as the library; NumPy arrays
// for vectors and matrices. swz::InputError becomes ValueError with the same one-line message.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/inspect/pose_json.h"
#include "swz/cylinders.h"
#include "swz/error.h"
#include "swz/kinematics.h"
#include "swz/pose_margins.h"
#include "swz/robot_loader.h"
#include "swz/singularity.h"
#include "swz/slice_search.h"
#include "swz/swz_run.h"
#include "swz/version.h"

namespace py = pybind11;

namespace swz {
namespace {

py::dict SolvePoseDict(const RobotModel& model, double alpha_rad, double beta_rad, double z_m,
                       const std::string& mode) {
  const PoseSolution s = SolvePose(model, {alpha_rad, beta_rad, z_m}, ParseWorkingMode(mode, "mode"));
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
  d["S1_m6"] = s.reachable ? LossSingularity(model, s) : nan;
  d["S2_m6"] = s.reachable ? GainSingularity(model, s) : nan;
  return d;
}

/// S1 and S2 of N poses (rows alpha_rad, beta_rad, z_m): an N x 2 array, NaN where unreachable.
py::array_t<double> Singularities(const RobotModel& model, const py::array_t<double>& poses,
                                  const std::string& mode) {
  const auto x = poses.unchecked<2>();
  if (x.shape(1) != 3) throw InputError("poses: expected an N x 3 array (alpha_rad, beta_rad, z_m)");
  const WorkingMode working_mode = ParseWorkingMode(mode, "mode");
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

/// The JSON report of `swz pose` as a dict.
py::object PoseReport(const RobotModel& model, double alpha_rad, double beta_rad, double z_m,
                      const std::string& mode, const std::string& collision, bool joint_limits) {
  PoseCheckOptions options;
  options.mode = ParseWorkingMode(mode, "mode");
  options.collision = ParseCollisionBackend(collision, "collision");
  options.joint_limits = joint_limits;
  const nlohmann::json report = cli::PoseReport(model, {alpha_rad, beta_rad, z_m}, options);
  return py::module_::import("json").attr("loads")(report.dump());
}

py::dict RadiusDict(const SliceRadius& r) {
  py::dict d;
  d["radius_rad"] = r.radius_rad;
  d["upper_rad"] = r.upper_rad;
  d["limit"] = LimitKindName(r.limit);
  d["leg"] = r.limiting_leg >= 0 ? py::object(py::int_(r.limiting_leg + 1)) : py::object(py::none());
  d["element"] = r.limiting_element;
  d["witness"] = py::make_tuple(r.limiting_pose.alpha_rad, r.limiting_pose.beta_rad, r.limiting_pose.z_m);
  return d;
}

py::dict SearchSliceDict(const RobotModel& model, double z_m, const std::string& mode, double angle_step_rad,
                         double tolerance_rad, bool include_s3, bool joint_limits,
                         const std::string& collision) {
  SliceSearchOptions options;
  options.mode = ParseWorkingMode(mode, "mode");
  if (!(angle_step_rad > 0 && angle_step_rad <= kMaxAngleStepRad)) {
    throw InputError("angle_step_rad: must be in (0, " + std::to_string(kMaxAngleStepRad) + "]");
  }
  if (!(tolerance_rad > 0 && tolerance_rad <= kMaxToleranceRad)) {
    throw InputError("tolerance_rad: must be in (0, " + std::to_string(kMaxToleranceRad) + "]");
  }
  options.angle_step_rad = angle_step_rad;
  options.tolerance_rad = tolerance_rad;
  options.include_s3 = include_s3;
  options.joint_limits = joint_limits;
  options.collision = ParseCollisionBackend(collision, "collision");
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

/// A whole run over a heave range, as NumPy arrays per column (one entry per slice, increasing z).
py::dict RunSwzDict(const RobotModel& model, double z_min_m, double z_max_m, double z_step_m,
                    const std::string& mode, double angle_step_rad, double tolerance_rad, bool include_s3,
                    bool joint_limits, const std::string& collision, int threads) {
  RunOptions run;
  run.z_min_m = z_min_m;
  run.z_max_m = z_max_m;
  run.z_step_m = z_step_m;
  run.threads = threads;
  run.slice.mode = ParseWorkingMode(mode, "mode");
  run.slice.angle_step_rad = angle_step_rad;
  run.slice.tolerance_rad = tolerance_rad;
  run.slice.include_s3 = include_s3;
  run.slice.joint_limits = joint_limits;
  run.slice.collision = ParseCollisionBackend(collision, "collision");
  RunResult result;
  {
    py::gil_scoped_release release;
    result = RunSafeWorkingZone(model, run);
  }
  const size_t n = result.slices.size();
  std::vector<double> z(n), centre(n);
  std::map<std::string, std::vector<double>> radius, upper;
  std::map<std::string, std::vector<std::string>> limit;
  for (size_t k = 0; k < n; ++k) {
    const SliceResult& r = result.slices[k];
    z[k] = r.z_m;
    centre[k] = r.centre_reachable;
    for (const auto& [name, level] :
         {std::pair<const char*, const SliceRadius*>{"s1", &r.s1}, {"s2", &r.s2}, {"s3", &r.s3}}) {
      radius[name].push_back(level->radius_rad);
      upper[name].push_back(level->upper_rad);
      limit[name].push_back(LimitKindName(level->limit));
    }
  }
  const auto array = [](const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); };
  py::dict d;
  d["z_m"] = array(z);
  d["centre_reachable"] = py::array_t<double>(centre.size(), centre.data()).attr("astype")("bool");
  const char* levels[] = {"s1", "s2", "s3"};
  for (const char* level : levels) {
    if (std::string(level) == "s3" && !include_s3) continue;
    d[("r_" + std::string(level) + "_rad").c_str()] = array(radius[level]);
    d[("r_" + std::string(level) + "_upper_rad").c_str()] = array(upper[level]);
    d[(std::string(level) + "_limit").c_str()] = limit[level];
  }
  d["largest_volume_cylinder"] = CylinderDict(LargestVolumeCylinder(z, radius[include_s3 ? "s3" : "s2"]));
  d["pose_evaluations"] = result.pose_evaluations;
  d["wall_time_s"] = result.wall_time_s;
  return d;
}

}  // namespace
}  // namespace swz

PYBIND11_MODULE(swz, m) {
  using namespace swz;
  m.doc() = "Safe working zones of 3-RRS parallel manipulators (Patel et al. 2017). SI units, radians.";
  m.attr("__version__") = SWZ_VERSION_STRING;
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  py::class_<RobotModel>(m, "RobotModel", "A 3-RRS read from URDF (+ SRDF). Immutable.")
      .def_readonly("name", &RobotModel::name)
      .def_readonly("source_path", &RobotModel::source_path)
      .def_readonly("srdf_path", &RobotModel::srdf_path)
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
      [](const std::string& urdf, const std::string& srdf, bool allow_large_meshes) {
        return LoadRobot(urdf, srdf, {allow_large_meshes});
      },
      py::arg("urdf"), py::arg("srdf") = "", py::arg("allow_large_meshes") = false,
      "Loads a robot (the SRDF beside the URDF when srdf is empty). Raises ValueError on bad input.");
  m.def("solve_pose", &SolvePoseDict, py::arg("robot"), py::arg("alpha_rad"), py::arg("beta_rad"),
        py::arg("z_m"), py::arg("mode") = "out",
        "Parasitic motion, joint angles, ball centres, S1 and S2 of one pose (mode: 'out', 'in' or one "
        "branch per leg, 'out,in,out').");
  m.def("singularities", &Singularities, py::arg("robot"), py::arg("poses"), py::arg("mode") = "out",
        "S1 and S2 (m^6) of the N poses of an N x 3 array (alpha_rad, beta_rad, z_m); NaN if unreachable.");
  m.def("pose_report", &PoseReport, py::arg("robot"), py::arg("alpha_rad"), py::arg("beta_rad"),
        py::arg("z_m"), py::arg("mode") = "out", py::arg("collision") = "fcl", py::arg("joint_limits") = true,
        "The report of `swz pose` as a dict: verdict, joints and limits, S1, S2, every listed pair, and "
        "urdf_joint_positions.");
  m.def("search_slice", &SearchSliceDict, py::arg("robot"), py::arg("z_m"), py::arg("mode") = "out",
        py::arg("angle_step_rad") = kDefaultAngleStepRad, py::arg("tolerance_rad") = kDefaultToleranceRad,
        py::arg("include_s3") = true, py::arg("joint_limits") = true, py::arg("collision") = "fcl",
        "The certified radii of one heave slice, as one row of `swz run`: s1, s2, s3 each with the proven "
        "radius_rad, the witness's tilt upper_rad, the limit and the witness pose.");
  m.def("run_swz", &RunSwzDict, py::arg("robot"), py::arg("z_min_m"), py::arg("z_max_m"),
        py::arg("z_step_m") = 5e-4, py::arg("mode") = "out", py::arg("angle_step_rad") = kDefaultAngleStepRad,
        py::arg("tolerance_rad") = kDefaultToleranceRad, py::arg("include_s3") = true,
        py::arg("joint_limits") = true, py::arg("collision") = "fcl", py::arg("threads") = 0,
        "The safe working zone over a heave range, as swz run's table: NumPy arrays per column (z_m, "
        "r_s1_rad, r_s1_upper_rad, ...; limits as lists of names) and the largest-volume cylinder on the "
        "slices. The GIL is released while it runs.");
  m.def(
      "largest_volume_cylinder",
      [](const std::vector<double>& z_m, const std::vector<double>& radius_rad) {
        if (z_m.size() != radius_rad.size()) throw InputError("z_m and radius_rad: not of the same length");
        return CylinderDict(LargestVolumeCylinder(z_m, radius_rad));
      },
      py::arg("z_m"), py::arg("radius_rad"),
      "The cylinder of largest volume under a radius curve (Fig. 5's), or None.");
}
