// SPDX-License-Identifier: BSD-3-Clause
#include "study/margin_options.h"

#include "swz/angles.h"
#include "swz/error.h"
#include "swz/swz_run.h"
#include "swz/units.h"

namespace swz::study {

double ParseSingularityMargin(const std::string& text) {
  const double x = ParseDimensionless(text, "--singularity-margin");
  try {
    ValidateSingularityMargin(x);
  } catch (const OptionValueError& e) {
    throw InputError("--singularity-margin: " + e.problem());
  }
  return x;
}

MarginValues ParseMargins(const std::string& clearance, const std::string& joint_margin, bool joint_limits,
                          const RobotModel& model) {
  MarginValues m;
  m.clearance_m = ParseLength(clearance, "--clearance");
  m.joint_margin_rad = ParseAngle(joint_margin, "--joint-margin");
  try {
    ValidateMargins(m.clearance_m, m.joint_margin_rad);
    CheckJointMarginFits(model, m.joint_margin_rad);
  } catch (const OptionValueError& e) {
    throw InputError(std::string(e.quantity() == std::string(kQuantityClearanceMargin) ? "--clearance"
                                                                                       : "--joint-margin") +
                     ": " + e.problem());
  }
  if (m.joint_margin_rad > 0 && !joint_limits)
    throw InputError("--joint-margin: needs the joint limits (not with --ignore-joint-limits)");
  return m;
}

PoseMargin ParsePoseMargin(const std::string& text, const std::string& flag) {
  PoseMargin m;
  if (text == "0") return m;
  const size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
    throw InputError(flag + ": expected ANGLE,LENGTH (e.g. 0.5deg,2mm) or 0, got '" + text + "'");
  m.angle_rad = ParseAngle(text.substr(0, comma), flag + " (angle)");
  m.length_m = ParseLength(text.substr(comma + 1), flag + " (length)");
  try {
    ValidatePoseMargin(m);
  } catch (const OptionValueError& e) {
    throw InputError(flag + ": " + e.quantity() + " " + e.problem());
  }
  return m;
}

nlohmann::json MarginsJson(double clearance_m, double joint_margin_rad, double singularity_margin,
                           const SingularityReference* reference, const PoseMargin& pose) {
  nlohmann::json j = {{"clearance_m", clearance_m},
                      {"joint_margin_deg", RadToDeg(joint_margin_rad)},
                      {"singularity_margin", singularity_margin}};
  if (singularity_margin > 0 && reference != nullptr) {
    j["singularity_reference"] = {{"home_z_m", reference->home_z_m},
                                  {"sigma_min_m2", reference->sigma_min_m2}};
  }
  j["pose_margin_deg"] = RadToDeg(pose.angle_rad);
  j["pose_margin_m"] = pose.length_m;
  return j;
}

}  // namespace swz::study
