// libFuzzer target: the URDF loader and the SRDF reader (collision list, ball cones), then the inverse
// kinematics, body poses and joint limits at a few poses of whatever robot loaded.
//
// Input: URDF text, optionally followed by kSrdfSeparator and SRDF text. Expected outcomes: a model, or
// swz::InputError. Findings: a crash, a sanitizer report, any other exception, a non-finite value in the
// model or in a reachable pose's solution.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_checks.h"
#include "swz/error.h"
#include "swz/joint_limits.h"
#include "swz/kinematics.h"
#include "swz/link_poses.h"
#include "swz/srdf_loader.h"
#include "swz/urdf_loader.h"

namespace {

constexpr const char* kSrdfSeparator = "\n<!--SRDF-->\n";

using swz::fuzz::CheckModel;
using swz::fuzz::Finite;
using swz::fuzz::Require;

void CheckPoses(const swz::RobotModel& m) {
  const swz::WorkingMode mode{swz::Branch::kOut, swz::Branch::kIn, swz::Branch::kOut};
  const double z_mid = 0.5 * (m.active_length_m + m.passive_length_m);
  for (const swz::PlatformPose& x : {swz::PlatformPose{0, 0, z_mid}, swz::PlatformPose{0.2, -0.1, z_mid},
                                     swz::PlatformPose{1.5707963267948966, 1.5707963267948966, z_mid}}) {
    const swz::PoseSolution s = swz::SolvePose(m, x, mode);
    if (!s.reachable) continue;
    Require(Finite(s.gamma_rad) && Finite(s.p_BoPo_B) && Finite(s.R_BP), "non-finite platform pose");
    for (const swz::LegSolution& leg : s.legs) {
      Require(Finite(leg.theta_rad) && Finite(leg.phi_rad) && Finite(leg.q_active_rad) &&
                  Finite(leg.q_passive_rad) && Finite(leg.p_BoAi_B),
              "non-finite leg solution");
    }
    const auto X = swz::BodyPoses(m, s);
    for (const auto& X_B_Body : X) Require(Finite(X_B_Body), "non-finite body pose");
    for (const swz::JointLimitState& j : swz::JointLimitStates(m, s, X)) {
      Require(Finite(j.value_rad) && !std::isnan(j.margin_rad), "non-finite joint value or NaN margin");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t cut = input.find(kSrdfSeparator);
  try {
    swz::RobotModel model = swz::LoadRobotModelFromString(input.substr(0, cut), "fuzz.urdf", "/nonexistent");
    if (cut != std::string::npos) {
      swz::ApplySrdfFromString(input.substr(cut + std::string(kSrdfSeparator).size()), "fuzz.srdf", &model);
    }
    CheckModel(model);
    CheckPoses(model);
  } catch (const swz::InputError&) {
    // The expected outcome for bad input.
  }
  return 0;
}
