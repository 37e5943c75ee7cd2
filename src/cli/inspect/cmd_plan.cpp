// SPDX-License-Identifier: BSD-3-Clause
// swz plan: a proven-safe path between poses (path_planner.h), its joint motion (joint_trajectory.h) as
// CSV and as a ROS-style JointTrajectory (YAML), and an HTML page of the robot moving along it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/io/csv_readers.h"
#include "cli/io/data_folders.h"
#include "cli/io/margin_flags.h"
#include "cli/io/robot_input.h"
#include "cli/io/solids_json.h"
#include "study/margin_options.h"
#include "study/output_files.h"
#include "study/output_target.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/joint_trajectory.h"
#include "swz/path_planner.h"
#include "swz/units.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

struct PlanArguments {
  bool yes = false, no_srdf = false;
  std::string robot = kDefaultRobot, srdf;
  std::string from, to;
  std::vector<std::string> via;
  std::string results;  ///< --results: boundary_summary.json's solids and boundary.csv's region
  std::string solids;
  std::string branch = "out", collision = "fcl";
  std::string clearance = "0", joint_margin = "0";
  double time_budget_s = 1.0;
  int iterations = 300;
  unsigned seed = 1;
  std::string heave_scale = "0.1m";
  std::string max_acceleration = "5rad";  ///< per s^2
  std::string path_csv, csv, yaml, html;
};

nlohmann::ordered_json PoseJson(const PlatformPose& x) {
  return {{"alpha_deg", RadToDeg(x.alpha_rad)}, {"beta_deg", RadToDeg(x.beta_rad)}, {"z_m", x.z_m}};
}

std::string Num(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.9g", v + 0.0);  // + 0.0: no "-0"
  return text;
}

/// The sampling box from a boundary.csv: the heaves of the levels with a safe region (one level's step
/// beyond each end) and their largest S3 radius, plus 10 % and 2 deg.
PlanBounds RegionBounds(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("--results: cannot read " + path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) header.push_back(f);
  }
  const auto column = [&](const std::string& name) {
    const auto at = std::find(header.begin(), header.end(), name);
    if (at == header.end()) throw InputError(path + ": no column " + name);
    return static_cast<size_t>(at - header.begin());
  };
  const size_t z_col = column("z_m"), r_col = column("r_s3_deg");
  double z_lo = HUGE_VAL, z_hi = -HUGE_VAL, z_first = HUGE_VAL, z_second = HUGE_VAL, r_max = 0;
  for (int row = 2; std::getline(in, line); ++row) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (f.size() <= std::max(z_col, r_col))
      throw InputError(path + ": row " + std::to_string(row) + " is short");
    const double z = std::stod(f[z_col]), r = std::stod(f[r_col]);
    if (z < z_first) z_second = z_first, z_first = z;
    if (z > z_first && z < z_second) z_second = z;
    if (r > 0) z_lo = std::min(z_lo, z), z_hi = std::max(z_hi, z), r_max = std::max(r_max, r);
  }
  if (!(z_lo <= z_hi)) throw InputError(path + ": no level has a safe region");
  const double step = std::isfinite(z_second) ? z_second - z_first : 0.0;
  return {DegToRad(std::min(89.0, 1.1 * r_max + 2)), z_lo - step, z_hi + step};
}

std::string TrajectoryCsv(const JointTrajectory& t) {
  std::string out = "time_s";
  for (const std::string& name : t.joint_names) out += "," + name + "_rad";
  for (const std::string& name : t.joint_names) out += "," + name + "_velocity_rad_s";
  out += ",alpha_deg,beta_deg,z_m\n";
  for (size_t k = 0; k < t.time_s.size(); ++k) {
    out += Num(t.time_s[k]);
    for (double q : t.position_rad[k]) out += "," + Num(q);
    for (double v : t.velocity_rad_s[k]) out += "," + Num(v);
    out += "," + Num(RadToDeg(t.poses[k].alpha_rad)) + "," + Num(RadToDeg(t.poses[k].beta_rad)) + "," +
           Num(t.poses[k].z_m) + "\n";
  }
  return out;
}

/// trajectory_msgs/JointTrajectory as YAML (what `rostopic echo` / `ros2 topic echo` print).
std::string TrajectoryYaml(const JointTrajectory& t) {
  std::string out =
      "# trajectory_msgs/JointTrajectory written by swz plan (positions rad, velocities rad/s,\n"
      "# accelerations rad/s^2)\nheader:\n  stamp:\n    sec: 0\n    nanosec: 0\n  frame_id: ''\n"
      "joint_names:\n";
  for (const std::string& name : t.joint_names) out += "  - " + name + "\n";
  out += "points:\n";
  const auto list = [](const std::vector<double>& v) {
    std::string s = "[";
    for (size_t j = 0; j < v.size(); ++j) s += (j ? ", " : "") + Num(v[j]);
    return s + "]";
  };
  for (size_t k = 0; k < t.time_s.size(); ++k) {
    const long long ns = std::llround(t.time_s[k] * 1e9);
    out += "  - positions: " + list(t.position_rad[k]) + "\n    velocities: " + list(t.velocity_rad_s[k]) +
           "\n    accelerations: " + list(t.acceleration_rad_s2[k]) + "\n    effort: []\n" +
           "    time_from_start:\n      sec: " + std::to_string(ns / 1000000000) +
           "\n      nanosec: " + std::to_string(ns % 1000000000) + "\n";
  }
  return out;
}

/// JSON inside <script>: "</" written as "<\/" so that no text ends the element.
std::string ScriptJson(const nlohmann::json& j) {
  std::string text = j.dump();
  for (size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3))
    text.insert(at + 1, "\\");
  return text;
}

/// The animation: three.js and urdf-loader (from unpkg, the versions tools/install-deps.sh installs), the
/// URDF's text and every sample's joint values inside the page. window.swzAnimation: setTime(t) (and
/// pause), duration_s, robot, ready.
std::string AnimationHtml(const RobotModel& model, const WorkingMode& mode, const JointTrajectory& t,
                          const std::string& urdf_text) {
  nlohmann::json frames = nlohmann::json::array();
  std::vector<std::string> revolute;
  std::string floating;
  for (size_t k = 0; k < t.time_s.size(); ++k) {
    const ViewerJointValues v = ViewerValues(model, mode, t.poses[k]);
    if (k == 0) revolute = v.revolute_names, floating = v.floating_name;
    nlohmann::json row = v.revolute_rad;
    for (double f : v.floating) row.push_back(f);
    frames.push_back(row);
  }
  const nlohmann::json motion = {{"period_s", t.time_s.size() > 1 ? t.time_s[1] - t.time_s[0] : 0.0},
                                 {"duration_s", t.duration_s()},
                                 {"revolute", revolute},
                                 {"floating", floating},
                                 {"time_s", t.time_s},
                                 {"frames", frames}};
  std::string page = R"HTML(<!doctype html>
<html><head><meta charset="utf-8"><title>swz plan: the robot along a proven path</title>
<style>body{margin:0;overflow:hidden;font-family:sans-serif}#info{position:absolute;top:8px;left:8px;background:#fffd;padding:4px 8px;font-size:14px}</style>
<script type="importmap">
{"imports": {"three": "https://unpkg.com/three@0.187.0/build/three.module.js",
 "three/addons/": "https://unpkg.com/three@0.187.0/examples/jsm/",
 "three/examples/jsm/": "https://unpkg.com/three@0.187.0/examples/jsm/",
 "urdf-loader": "https://unpkg.com/urdf-loader@0.13.1/src/URDFLoader.js"}}
</script></head><body><div id="info">swz plan</div>
<script type="application/json" id="swz-urdf">)HTML";
  page += ScriptJson(urdf_text);
  page += "</script>\n<script type=\"application/json\" id=\"swz-motion\">";
  page += ScriptJson(motion);
  page += R"HTML(</script>
<script type="module">
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import URDFLoader from 'urdf-loader';
const urdf = JSON.parse(document.getElementById('swz-urdf').textContent);
const motion = JSON.parse(document.getElementById('swz-motion').textContent);
const robot = new URDFLoader().parse(urdf);
robot.rotation.x = -Math.PI / 2;  // +Z up to three.js's +Y up
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xffffff);
scene.add(robot);
scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 2.5));
const sun = new THREE.DirectionalLight(0xffffff, 2);
sun.position.set(2, 4, 3);
scene.add(sun);
const grid = new THREE.GridHelper(2.4, 12, 0x888888, 0xcccccc);
grid.position.y = -0.21;
scene.add(grid);
const camera = new THREE.PerspectiveCamera(35, innerWidth / innerHeight, 0.05, 20);
camera.position.set(2.1, 1.5, 2.4);
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setSize(innerWidth, innerHeight);
document.body.appendChild(renderer.domElement);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0, 0.35, 0);
controls.update();
const info = document.getElementById('info');
const n = motion.frames.length;
// The joints at time t (s): the samples' values, linear in between.
function setTime(t) {
  const u = Math.min(Math.max(t, 0), motion.duration_s);
  let k = motion.period_s > 0 ? Math.min(Math.floor(u / motion.period_s), n - 1) : 0;
  while (k + 1 < n && motion.time_s[k + 1] <= u) ++k;
  const k1 = Math.min(k + 1, n - 1);
  const span = motion.time_s[k1] - motion.time_s[k];
  const w = span > 0 ? (u - motion.time_s[k]) / span : 0;
  const value = (i) => motion.frames[k][i] * (1 - w) + motion.frames[k1][i] * w;
  motion.revolute.forEach((name, i) => robot.setJointValue(name, value(i)));
  const f = [0, 1, 2, 3, 4, 5].map((i) => value(motion.revolute.length + i));
  robot.joints[motion.floating].setJointValue(...f);
  robot.updateMatrixWorld(true);
  info.textContent = `swz plan: t = ${u.toFixed(2)} s of ${motion.duration_s.toFixed(2)} s`;
  renderer.render(scene, camera);
}
const state = { paused: false, start: performance.now() };
window.swzAnimation = {
  ready: true, robot, duration_s: motion.duration_s,
  setTime: (t) => { state.paused = true; setTime(t); },
  play: () => { state.paused = false; state.start = performance.now(); },
};
addEventListener('resize', () => {
  camera.aspect = innerWidth / innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(innerWidth, innerHeight);
});
renderer.setAnimationLoop(() => {
  if (state.paused) return;
  const t = ((performance.now() - state.start) / 1000) % (motion.duration_s + 1);
  setTime(t);
});
</script></body></html>
)HTML";
  return page;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int RunPlan(const PlanArguments& args) {
  if (!PlannerAvailable()) {
    throw InputError(
        "swz plan: this swz was built without OMPL; install libompl-dev (tools/install-deps.sh) and rebuild");
  }
  const RobotModel model = LoadCommandRobot(FindDataFile(args.robot), args.srdf, args.no_srdf, args.yes);
  if (args.from.empty() || args.to.empty()) throw InputError("--from/--to: both are needed");
  std::vector<PlatformPose> stops = {ParsePose(args.from, "--from")};
  std::vector<std::string> stop_names = {"--from"};
  for (size_t k = 0; k < args.via.size(); ++k) {
    stops.push_back(ParsePose(args.via[k], "--via"));
    stop_names.push_back(args.via.size() == 1 ? "--via" : "--via " + std::to_string(k + 1));
  }
  stops.push_back(ParsePose(args.to, "--to"));
  stop_names.push_back("--to");
  const WorkingMode mode = ParseWorkingMode(args.branch, "--branch");
  const MarginValues margins = ParseMargins(args.clearance, args.joint_margin, true, model);
  if (!(args.time_budget_s > 0) || !std::isfinite(args.time_budget_s))
    throw InputError("--time-budget: must be a positive number of seconds");
  if (args.iterations < 0) throw InputError("--iterations: must be at least 0");
  if (args.seed == 0) throw InputError("--seed: must be positive");
  const double heave_scale = ParseLength(args.heave_scale, "--heave-scale");
  if (!(heave_scale > 0)) throw InputError("--heave-scale: must be positive");
  const double max_acceleration = ParseAngle(args.max_acceleration, "--max-acceleration");
  if (!(max_acceleration > 0)) throw InputError("--max-acceleration: must be positive");
  // Outputs checked before any work: files (or devices), none of them an input or each other.
  std::vector<NamedFile> taken = RobotFiles(model);
  for (const auto& [option, path] : {std::pair<std::string, std::string>{"--path-csv", args.path_csv},
                                     {"--csv", args.csv},
                                     {"--yaml", args.yaml},
                                     {"--html", args.html}}) {
    if (path.empty()) continue;
    CheckOutputTarget(option, path);
    RefuseSameFile(option, path, taken);
    taken.push_back({path, "the " + option + " output"});
  }
  PlanOptions options;
  options.check.mode = mode;
  options.check.collision = ParseCollisionBackend(args.collision, "--collision");
  options.check.clearance_margin_m = margins.clearance_m;
  options.check.joint_margin_rad = margins.joint_margin_rad;
  options.time_budget_s = args.time_budget_s;
  options.optimize_iterations = args.iterations;
  options.seed = args.seed;
  options.heave_scale_m = heave_scale;
  std::string solids_path = args.solids;
  if (solids_path.empty() && !args.results.empty() &&
      std::filesystem::exists(args.results + "/boundary_summary.json")) {
    solids_path = args.results + "/boundary_summary.json";
  }
  if (!solids_path.empty()) {
    options.solids = ReadProvenSolids(solids_path, model, WorkingModeName(mode), margins.clearance_m,
                                      margins.joint_margin_rad);
  }
  std::string bounds_source = "robot";
  if (!args.results.empty()) {
    options.bounds = RegionBounds(args.results + "/boundary.csv");
    bounds_source = args.results + "/boundary.csv";
  } else {
    options.bounds = RobotPlanBounds(model, options.check);
  }
  PlanResult plan;
  try {
    plan = PlanPath(model, stops, options);
  } catch (const PlanStopUnsafe& e) {
    throw InputError(stop_names[e.stop()] + ": " + e.what());
  } catch (const PlanNotFound& e) {
    std::cerr << "swz: no path: " << e.what() << "\n";
    return kExitNoPath;
  }
  const JointTrajectory trajectory = TimeParametrise(model, mode, plan.waypoints, max_acceleration);
  // The report.
  nlohmann::ordered_json legs = nlohmann::ordered_json::array();
  bool deterministic = true;
  for (const PlanLeg& leg : plan.legs) {
    nlohmann::ordered_json l = {{"method", leg.method},
                                {"edges", leg.edges},
                                {"length", leg.length},
                                {"straight_length", leg.straight_length},
                                {"planning_cpu_s", leg.planning_cpu_s}};
    if (leg.method == "planned") {
      l["first_path_length"] = leg.first_path_length;
      l["time_budget_reached"] = leg.time_budget_reached;
    }
    deterministic = deterministic && !leg.time_budget_reached;
    legs.push_back(l);
  }
  nlohmann::ordered_json edges = nlohmann::ordered_json::array();
  for (const PlanEdge& e : plan.edges) {
    edges.push_back({{"from", PoseJson(e.from)},
                     {"to", PoseJson(e.to)},
                     {"proof", e.proof},
                     {"proof_verdicts", e.verdicts}});
  }
  nlohmann::ordered_json waypoints = nlohmann::ordered_json::array();
  for (const PlatformPose& x : plan.waypoints) waypoints.push_back(PoseJson(x));
  nlohmann::ordered_json report = {
      {"verdict", "proven_safe"},
      {"robot", model.source_path},
      {"srdf",
       model.srdf_path.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(model.srdf_path)},
      {"branch", WorkingModeName(mode)},
      {"margins", MarginsJson(margins.clearance_m, margins.joint_margin_rad)},
      {"seed", args.seed},
      {"deterministic", deterministic},
      {"metric",
       {{"heave_scale_m", heave_scale},
        {"distance", "sqrt(dalpha^2 + dbeta^2 + (dz / heave_scale_m)^2), rad"}}},
      {"bounds",
       {{"source", bounds_source},
        {"tilt_max_deg", RadToDeg(options.bounds.tilt_max_rad)},
        {"z_min_m", options.bounds.z_lo_m},
        {"z_max_m", options.bounds.z_hi_m}}},
      {"solids", solids_path.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(solids_path)},
      {"length", plan.length},
      {"straight_length", plan.straight_length},
      {"legs", legs},
      {"waypoints", waypoints},
      {"edges", edges}};
  nlohmann::ordered_json joints = nlohmann::ordered_json::array();
  for (size_t j = 0; j < trajectory.joint_names.size(); ++j) {
    joints.push_back(
        {{"name", trajectory.joint_names[j]}, {"max_velocity_rad_s", trajectory.max_velocity_rad_s[j]}});
  }
  report["trajectory"] = {{"duration_s", trajectory.duration_s()},
                          {"samples", trajectory.time_s.size()},
                          {"max_acceleration_rad_s2", max_acceleration},
                          {"joints", joints},
                          {"waypoint_time_s", trajectory.waypoint_time_s}};
  if (!args.path_csv.empty()) {
    std::string csv = "alpha_deg,beta_deg,z_m\n";
    for (const PlatformPose& x : plan.waypoints)
      csv += Num(RadToDeg(x.alpha_rad)) + "," + Num(RadToDeg(x.beta_rad)) + "," + Num(x.z_m) + "\n";
    WriteFileAtomically(args.path_csv, csv);
  }
  if (!args.csv.empty()) WriteFileAtomically(args.csv, TrajectoryCsv(trajectory));
  if (!args.yaml.empty()) WriteFileAtomically(args.yaml, TrajectoryYaml(trajectory));
  if (!args.html.empty())
    WriteFileAtomically(args.html, AnimationHtml(model, mode, trajectory, ReadText(model.source_path)));
  WriteStandardOutput(report.dump(2) + "\n");
  return 0;
}

}  // namespace

std::function<int()> AddPlanCommand(CLI::App& app) {
  auto args = std::make_shared<PlanArguments>();
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "Find a path between poses whose every pose (every heave included) is proven safe at S3: straight "
      "when a proven convex solid or the segment proof holds it, else planned with OMPL (RRT-Connect, "
      "RRT*, shortcuts; each edge proven). Writes the joint motion (CSV, JointTrajectory YAML) and an "
      "HTML animation. JSON report on standard output. Exit code 0 with a proven path, 3 when none was "
      "found within the time budget, 2 on bad input (a stop that is not safe among it).");
  cmd->add_option("robot", args->robot, "Robot URDF file")->capture_default_str();
  cmd->add_flag("--yes", args->yes, "Load meshes estimated above 2 million triangles (about 2 GB)");
  cmd->add_option("--from", args->from, "Start pose alpha,beta,z (deg, deg, m unless suffixed)");
  cmd->add_option("--to", args->to, "Goal pose alpha,beta,z");
  cmd->add_option("--via", args->via, "A pose to pass through, in order (repeatable)");
  cmd->add_option("--results", args->results,
                  "A swz boundary folder: its proven convex solids (boundary_summary.json) and its region's "
                  "heaves and tilts (boundary.csv) as the planner's box [default: the box from the robot]");
  cmd->add_option("--solids", args->solids,
                  "Proven convex solids (boundary_summary.json) [default: RESULTS']");
  cmd->add_option("--branch", args->branch, "Working mode")->capture_default_str();
  AddMarginOptions(cmd, &args->clearance, &args->joint_margin);
  AddSrdfOptions(cmd, &args->srdf, &args->no_srdf);
  cmd->add_option("--collision", args->collision, "Interference test: fcl, triangle or both")
      ->capture_default_str();
  cmd->add_option("--time-budget", args->time_budget_s, "Seconds per planned leg (RRT-Connect and RRT*)")
      ->capture_default_str();
  cmd->add_option("--iterations", args->iterations, "RRT* iterations after the first path (0: none)")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "OMPL's seed: the same seed, the same path")->capture_default_str();
  cmd->add_option("--heave-scale", args->heave_scale,
                  "The metric's length: this much heave costs as much as 1 rad of tilt")
      ->capture_default_str();
  cmd->add_option("--max-acceleration", args->max_acceleration,
                  "Every active joint's acceleration bound, per s^2 (angle; bare number = deg)")
      ->capture_default_str();
  cmd->add_option("--path-csv", args->path_csv,
                  "Write the waypoints (alpha_deg,beta_deg,z_m; swz path --poses reads it)");
  cmd->add_option("--csv", args->csv,
                  "Write the joint trajectory: time_s and each active joint's angle and velocity");
  cmd->add_option("--yaml", args->yaml,
                  "Write the joint trajectory as a trajectory_msgs/JointTrajectory (YAML)");
  cmd->add_option("--html", args->html, "Write an HTML page of the robot moving along the path (three.js)");
  return [args]() { return RunPlan(*args); };
}

}  // namespace swz::cli
