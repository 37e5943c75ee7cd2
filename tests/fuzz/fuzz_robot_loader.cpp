// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the URDF loader and the SRDF reader (collision list, ball cones), then the inverse
// kinematics, body poses and joint limits at a few poses of whatever robot loaded.
//
// Input: URDF text, optionally followed by kSrdfSeparator and SRDF text. Expected outcomes: a model, or
// swz::InputError. Findings: a crash, a sanitizer report, any other exception, a non-finite value in the
// model or in a reachable pose's solution, and a model smaller than its text (issue 37): fewer collision
// shapes than the URDF has <collision> elements in its links, or a ball joint without a cone where the SRDF
// has a property on one of its ends.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include <tinyxml2.h>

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

/// The <collision> elements of the URDF's links, counted by TinyXML-2 apart from the loader; -1 when it
/// cannot read the text (the loader read it some other way: a processing instruction, say).
int CollisionElements(const std::string& urdf) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(urdf.data(), urdf.size()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) return -1;
  int count = 0;
  for (const tinyxml2::XMLElement* link = doc.RootElement()->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    for (const tinyxml2::XMLElement* c = link->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision")) {
      ++count;
    }
  }
  return count;
}

/// Per leg, whether a <joint_property> of the SRDF (any property: a misspelt one included) names one of
/// the leg's ball joint ends, by link name as a URDF that is not a file needs (TinyXML-2 apart from the
/// reader; none when it cannot read the text).
std::array<bool, 3> LegsWithAProperty(const swz::RobotModel& m, const std::string& srdf) {
  std::array<bool, 3> named{false, false, false};
  tinyxml2::XMLDocument doc;
  if (doc.Parse(srdf.data(), srdf.size()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) return named;
  for (const tinyxml2::XMLElement* p = doc.RootElement()->FirstChildElement("joint_property"); p;
       p = p->NextSiblingElement("joint_property")) {
    const char* joint = p->Attribute("joint_name");
    for (int i = 0; i < 3 && joint; ++i) {
      named[i] = named[i] || joint == m.legs[i].ball_link || joint == m.legs[i].socket_link;
    }
  }
  return named;
}

void CheckNoShapeDropped(const swz::RobotModel& m, const std::string& urdf) {
  size_t shapes = 0;
  for (const swz::BodyModel& body : m.bodies) shapes += body.shapes.size();
  const int in_xml = CollisionElements(urdf);
  Require(in_xml < 0 || shapes == static_cast<size_t>(in_xml), "collision shapes dropped or added");
}

/// A property on a ball joint end is ball_max_tilt (a cone) or refused, never dropped.
void CheckNoConeDropped(const swz::RobotModel& m, const std::string& srdf) {
  const std::array<bool, 3> named = LegsWithAProperty(m, srdf);
  for (int i = 0; i < 3; ++i) {
    Require(!named[i] || std::isfinite(m.legs[i].ball_max_tilt_rad),
            "a property on a ball joint end was read as no cone");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t cut = input.find(kSrdfSeparator);
  try {
    const std::string urdf = input.substr(0, cut);
    // The URDF is not a file here: the SRDF names the ball joint ends by their links (srdf_loader.h).
    swz::RobotModel model = swz::LoadRobotModelFromString(urdf, "fuzz.urdf", "/nonexistent");
    CheckNoShapeDropped(model, urdf);
    if (cut != std::string::npos) {
      const std::string srdf = input.substr(cut + std::string(kSrdfSeparator).size());
      swz::ApplySrdfFromString(srdf, "fuzz.srdf", &model);
      CheckNoConeDropped(model, srdf);
    }
    CheckModel(model);
    CheckPoses(model);
  } catch (const swz::InputError&) {
    // The expected outcome for bad input.
  }
  return 0;
}
