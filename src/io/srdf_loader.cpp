// SPDX-License-Identifier: BSD-3-Clause
// Reads the SRDF beside a 3-RRS URDF (MoveIt's convention, tinyxml2): the disabled collision pairs and
// the ball joints' tilt limits. The convention is documented in include/swz/srdf_loader.h and
// robots/README.md; keep the three in step.
//
// Ball joint ends are named by URDF joint: the fixed joint whose child is a leg's ball frame
// (LegModel::ball_link) or its platform socket (LegModel::socket_link). RobotModel does not keep those
// joint names, so they are read again from the URDF at RobotModel::source_path. When that is not a
// readable URDF file (a model built in code, or loaded from a string), the ball and socket link names
// stand in for the joint names.
#include "swz/srdf_loader.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include <tinyxml2.h>

#include "io/input_limits.h"
#include "io/one_line.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/urdf_loader.h"

namespace swz {
namespace {

namespace fs = std::filesystem;

constexpr char kTiltProperty[] = "ball_max_tilt";
/// Two statements of one ball joint's tilt agree when they differ by at most this much (radians).
constexpr double kTiltAgreementRad = 1e-12;

std::string Q(const std::string& name) {
  return "'" + name + "'";
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// Levenshtein distance of `a` and `b` (insertions, deletions, substitutions; a swap counts 2).
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

bool ReadFile(const std::string& path, std::string* text) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream out;
  out << in.rdbuf();
  if (in.bad()) return false;
  *text = out.str();
  return true;
}

/// A ball joint end that an SRDF <joint_property> may name.
struct BallEnd {
  int leg = 0;
  const char* side = "";  ///< "ball" or "socket", for messages.
};

/// The names a <joint_property> may use for the ball joint ends, keyed by name; `urdf_joints` receives
/// every joint name of the URDF, `have_urdf` whether it could be read.
std::map<std::string, BallEnd> BallEndNames(const RobotModel& model, std::set<std::string>* urdf_joints,
                                            bool* have_urdf) {
  std::map<std::string, BallEnd> ends;
  std::map<std::string, BallEnd> by_link;
  for (int i = 0; i < 3; ++i) {
    by_link[model.legs[i].ball_link] = {i, "ball"};
    by_link[model.legs[i].socket_link] = {i, "socket"};
  }
  std::string text;
  tinyxml2::XMLDocument urdf;
  const tinyxml2::XMLElement* robot = nullptr;
  if (!model.source_path.empty() && ReadFile(model.source_path, &text) &&
      (text = BlankProcessingInstructions(text),
       urdf.Parse(text.data(), text.size()) == tinyxml2::XML_SUCCESS)) {
    robot = urdf.RootElement();
  }
  *have_urdf = robot != nullptr;
  if (!robot) return by_link;  // no URDF to read: the link names stand in
  for (const tinyxml2::XMLElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    if (!name) continue;
    urdf_joints->insert(name);
    const char* type = j->Attribute("type");
    const tinyxml2::XMLElement* child = j->FirstChildElement("child");
    const char* child_link = child ? child->Attribute("link") : nullptr;
    if (!type || std::string(type) != "fixed" || !child_link) continue;
    const auto it = by_link.find(child_link);
    if (it != by_link.end()) ends[name] = it->second;
  }
  return ends;
}

/// Parses a whole attribute as a double (strtod, no trailing characters).
bool ParseDouble(const char* text, double* value) {
  if (!text || !*text) return false;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  while (end && (*end == ' ' || *end == '\t')) ++end;
  if (end == text || !end || *end != '\0') return false;
  *value = v;
  return true;
}

class SrdfReader {
 public:
  SrdfReader(const std::string& source, RobotModel* model) : source_(source), model_(model) {}

  void Read(const std::string& srdf_xml) {
    const std::string xml = BlankProcessingInstructions(srdf_xml);
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
      const int line = doc.ErrorLineNum();
      throw InputError(source_ + (line > 0 ? ":" + std::to_string(line) : std::string()) +
                       ": not valid XML: " + OneLine(doc.ErrorStr()));
    }
    const tinyxml2::XMLElement* root = doc.RootElement();
    if (!root) throw InputError(source_ + ": not valid XML: no root element");
    if (std::string(root->Name()) != "robot") {
      Fail(root, "the root element must be <robot>");
    }
    ends_ = BallEndNames(*model_, &urdf_joints_, &have_urdf_);

    std::vector<DisabledCollision> disabled;
    std::set<std::pair<std::string, std::string>> seen;
    std::array<double, 3> tilt{HUGE_VAL, HUGE_VAL, HUGE_VAL};
    std::array<int, 3> tilt_line{0, 0, 0};
    std::array<std::string, 3> tilt_text;
    for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string name = e->Name();
      if (name == "disable_collisions") {
        const std::string link1 = Link(e, "link1"), link2 = Link(e, "link2");
        if (link1 == link2) Fail(e, "link1 and link2 are the same link " + Q(link1));
        const auto key = link1 < link2 ? std::make_pair(link1, link2) : std::make_pair(link2, link1);
        if (!seen.insert(key).second) continue;  // a repeated pair is harmless
        const char* reason = e->Attribute("reason");
        disabled.push_back({link1, link2, reason ? reason : ""});
      } else if (name == "joint_property") {
        const char* property = e->Attribute("property_name");
        if (!property || std::string(property) != kTiltProperty) {
          CheckForeignProperty(e, property);
          continue;  // not ours
        }
        const BallEnd end = Joint(e);
        const double value = Tilt(e);
        if (tilt_line[end.leg] != 0 && std::abs(value - tilt[end.leg]) > kTiltAgreementRad) {
          Fail(e, "ball_max_tilt " + Q(e->Attribute("value")) + " of the " + end.side +
                      " end disagrees with " + Q(tilt_text[end.leg]) + " stated on line " +
                      std::to_string(tilt_line[end.leg]) + " for the same ball joint (leg " +
                      Q(model_->legs[end.leg].active.name) + ")");
        }
        tilt[end.leg] = value;
        tilt_line[end.leg] = e->GetLineNum();
        tilt_text[end.leg] = e->Attribute("value");
      }
      // group, group_state, virtual_joint, end_effector, passive_joint, ...: not used by swz.
    }

    model_->disabled_collisions = std::move(disabled);
    for (int i = 0; i < 3; ++i) model_->legs[i].ball_max_tilt_rad = tilt[i];
    const char* robot_name = root->Attribute("name");
    model_->srdf_robot_name = robot_name ? robot_name : "";
  }

 private:
  [[noreturn]] void Fail(const tinyxml2::XMLElement* e, const std::string& what) const {
    throw InputError(source_ + ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() + ">: " + what);
  }

  /// The link named by attribute `attribute` of <disable_collisions>; it must be a link of the model.
  std::string Link(const tinyxml2::XMLElement* e, const char* attribute) const {
    const char* link = e->Attribute(attribute);
    if (!link || !*link) Fail(e, std::string("missing attribute ") + attribute);
    if (model_->BodyOfLink(link) < 0) {
      Fail(e, std::string(attribute) + " " + Q(link) + " is not a link of robot " + Q(model_->name));
    }
    return link;
  }

  /// A <joint_property> that is not ball_max_tilt passes (MoveIt's own properties, another tool's) unless
  /// it looks meant for swz: it names a ball joint end, or its name has "tilt" in it or is within a few
  /// typing slips of ball_max_tilt. Either way the cone it was meant to state would silently be missing.
  void CheckForeignProperty(const tinyxml2::XMLElement* e, const char* property) const {
    const std::string name = property ? property : "";
    const char* joint = e->Attribute("joint_name");
    if (joint && ends_.count(joint) != 0) {
      Fail(e, "property " + Q(name) + " on ball joint end " + Q(joint) +
                  " is not one swz reads (a ball joint takes only " + kTiltProperty + ")");
    }
    if (EditDistance(Lower(name), kTiltProperty) <= 3 || Lower(name).find("tilt") != std::string::npos) {
      Fail(e, "unknown property " + Q(name) + "; did you mean " + kTiltProperty + "?");
    }
  }

  /// The ball joint end named by joint_name of a ball_max_tilt <joint_property>.
  BallEnd Joint(const tinyxml2::XMLElement* e) const {
    const char* joint = e->Attribute("joint_name");
    if (!joint || !*joint) Fail(e, "missing attribute joint_name");
    const auto it = ends_.find(joint);
    if (it != ends_.end()) return it->second;
    std::string expected;
    for (const auto& [name, end] : ends_) expected += (expected.empty() ? "" : ", ") + Q(name);
    const bool unknown = have_urdf_ && urdf_joints_.count(joint) == 0;
    Fail(e, "joint " + Q(joint) +
                (unknown ? " is not a joint of robot " + Q(model_->name) : " is not a ball joint end") +
                " (ball_max_tilt belongs on one of " + expected + ")");
  }

  /// The value of a ball_max_tilt <joint_property>: radians, finite, in (0, pi].
  double Tilt(const tinyxml2::XMLElement* e) const {
    const char* text = e->Attribute("value");
    if (!text) Fail(e, "missing attribute value");
    double value = 0;
    if (!ParseDouble(text, &value)) Fail(e, "ball_max_tilt value " + Q(text) + " is not a number");
    if (!std::isfinite(value) || !(value > 0) || !(value <= kPi)) {
      Fail(e, "ball_max_tilt " + Q(text) + " rad must be in (0, pi]");
    }
    return value;
  }

  std::string source_;
  RobotModel* model_;
  std::map<std::string, BallEnd> ends_;
  std::set<std::string> urdf_joints_;
  bool have_urdf_ = false;
};

}  // namespace

std::string DefaultSrdfPath(const std::string& urdf_path) {
  static const std::string kUrdf = ".urdf";
  const size_t slash = urdf_path.find_last_of('/');
  const size_t name_start = slash == std::string::npos ? 0 : slash + 1;
  const size_t name_size = urdf_path.size() - name_start;
  const size_t stem_size = urdf_path.size() - kUrdf.size();
  if (name_size > kUrdf.size() && urdf_path.compare(stem_size, kUrdf.size(), kUrdf) == 0) {
    return urdf_path.substr(0, stem_size) + ".srdf";
  }
  return urdf_path + ".srdf";
}

void ApplySrdfFromString(const std::string& srdf_xml, const std::string& source_name, RobotModel* model) {
  CheckXmlLimits(srdf_xml, source_name, kRobotXmlLimits);
  RobotModel updated = *model;  // all or nothing: *model is untouched when the SRDF is refused
  SrdfReader(source_name, &updated).Read(srdf_xml);
  updated.srdf_path = source_name;
  *model = std::move(updated);
}

void ApplySrdf(const std::string& srdf_path, RobotModel* model) {
  std::string text;
  CheckFileSize(srdf_path, kRobotXmlLimits);
  if (!ReadFile(srdf_path, &text)) throw InputError(srdf_path + ": cannot read file");
  ApplySrdfFromString(text, srdf_path, model);
}

}  // namespace swz
