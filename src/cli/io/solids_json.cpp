// SPDX-License-Identifier: BSD-3-Clause
#include "cli/io/solids_json.h"

#include <cmath>
#include <fstream>

#include "results/results_folder.h"
#include "study/checksum.h"
#include "swz/angles.h"
#include "swz/error.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

nlohmann::json Vector2Deg(const Eigen::Vector2d& v_rad) {
  return nlohmann::json::array({RadToDeg(v_rad.x()), RadToDeg(v_rad.y())});
}

}  // namespace

nlohmann::json SolidJson(const ConvexSolid& s) {
  nlohmann::json j = {{"z_min_m", s.z_min_m},
                      {"z_max_m", s.z_max_m},
                      {"height_m", s.height_m()},
                      {"area_deg2", Rad2ToDeg2(s.AreaRad2())},
                      {"volume_deg2_m", Rad2ToDeg2(s.VolumeRad2M())}};
  switch (s.kind) {
    case SolidKind::kCentredCylinder: j["radius_deg"] = RadToDeg(s.radius_rad); break;
    case SolidKind::kTiltedCylinder:
      j["radius_deg"] = RadToDeg(s.radius_rad);
      j["axis_at_z_min_deg"] = Vector2Deg(s.axis_lo_rad);  // (alpha, beta)
      j["axis_at_z_max_deg"] = Vector2Deg(s.axis_hi_rad);
      break;
    case SolidKind::kEllipticCylinder:
      j["a_deg"] = RadToDeg(s.ellipse.a_rad);
      j["b_deg"] = RadToDeg(s.ellipse.b_rad);
      j["angle_deg"] = RadToDeg(s.ellipse.angle_rad);
      break;
    case SolidKind::kConvexPrism: {
      nlohmann::json radii = nlohmann::json::array();
      for (const SliceRadius& r : s.polygon) radii.push_back(RadToDeg(r.radius_rad));
      j["directions"] = s.polygon.size();
      j["vertex_radius_deg"] = radii;  // vertex k at direction 360 k / directions deg
      break;
    }
  }
  return j;
}

std::vector<ConvexSolid> ReadProvenSolids(const std::string& path, const RobotModel& robot,
                                          const std::string& working_mode, double clearance_margin_m,
                                          double joint_margin_rad, const PoseMargin& pose_margin,
                                          double singularity_margin) {
  const std::string& robot_name = robot.name;
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open (run swz boundary first)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains("solids") || !j["solids"].is_array()) {
    throw InputError(path + ": no 'solids' list (a boundary_summary.json of swz boundary)");
  }
  if (j.value("robot", std::string()) != robot_name) {
    throw InputError(path + ": its solids are of robot '" + j.value("robot", std::string()) + "', not '" +
                     robot_name + "'");
  }
  if (j.value("urdf_fnv1a64", std::string()) != FileFingerprint(robot.source_path) ||
      j.value("srdf_fnv1a64", std::string()) != FileFingerprint(robot.srdf_path) ||
      j.value("meshes_fnv1a64", std::string()) != MeshesFingerprint(robot)) {
    throw InputError(path + ": its solids are of another version of " + robot.source_path +
                     ", its SRDF or its collision meshes (their contents differ): run swz boundary again");
  }
  if (!j.value("joint_limits", false)) {
    throw InputError(path +
                     ": its solids were proven without joint limits (--ignore-joint-limits): they do "
                     "not prove S3");
  }
  {
    // The margins the solids were proven with (absent: before margins existed, none); the JSON's degrees
    // and metres are compared with a relative 1e-9 for their printing.
    const nlohmann::json margins = j.value("margins", nlohmann::json::object());
    const double clearance_m = margins.is_object() ? margins.value("clearance_m", 0.0) : 0.0;
    const double joint_deg = margins.is_object() ? margins.value("joint_margin_deg", 0.0) : 0.0;
    const double singularity = margins.is_object() ? margins.value("singularity_margin", 0.0) : 0.0;
    if (clearance_m < clearance_margin_m * (1 - 1e-9) ||
        DegToRad(joint_deg) < joint_margin_rad * (1 - 1e-9) ||
        singularity < singularity_margin * (1 - 1e-9)) {
      throw InputError(path + ": its solids were proven with margins clearance " +
                       std::to_string(clearance_m) + " m, joint " + std::to_string(joint_deg) +
                       " deg, singularity " + std::to_string(singularity) + ", smaller than those asked");
    }
    const double pose_deg = margins.is_object() ? margins.value("pose_margin_deg", 0.0) : 0.0;
    const double pose_m = margins.is_object() ? margins.value("pose_margin_m", 0.0) : 0.0;
    if (DegToRad(pose_deg) < pose_margin.angle_rad * (1 - 1e-9) ||
        pose_m < pose_margin.length_m * (1 - 1e-9)) {
      throw InputError(path + ": its solids were eroded by the pose margin " + std::to_string(pose_deg) +
                       " deg, " + std::to_string(pose_m) + " m, smaller than the one asked (--pose-margin)");
    }
  }
  if (j.value("working_mode", std::string()) != working_mode) {
    throw InputError(path + ": its solids are of working mode '" + j.value("working_mode", std::string()) +
                     "', not '" + working_mode + "'");
  }
  return ParseProvenSolids(j["solids"], path);  // results/results_folder.h, as swz::SafeZone reads them
}

}  // namespace swz::cli
