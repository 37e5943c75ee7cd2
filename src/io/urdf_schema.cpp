// SPDX-License-Identifier: BSD-3-Clause
#include "io/urdf_schema.h"

#include <algorithm>
#include <initializer_list>

#include <tinyxml2.h>

#include "io/input_limits.h"
#include "io/one_line.h"
#include "swz/error.h"

namespace swz {
namespace {

using Names = std::initializer_list<const char*>;

bool IsExtension(const char* name) {
  return std::string_view(name).find(':') != std::string_view::npos;
}

bool OneOf(const char* name, Names names) {
  return std::any_of(names.begin(), names.end(), [&](const char* n) { return std::string_view(n) == name; });
}

std::string List(Names names) {
  std::string out;
  for (const char* n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

class SchemaCheck {
 public:
  explicit SchemaCheck(const std::string& source) : source_(source) {}

  UrdfShapeCounts Check(const tinyxml2::XMLElement* robot) {
    UrdfShapeCounts counts;
    for (const tinyxml2::XMLElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string_view name = e->Name();
      if (name == "link") {
        Link(e, &counts);
      } else if (name == "joint") {
        Joint(e);
      }
    }
    return counts;
  }

 private:
  [[noreturn]] void Fail(const tinyxml2::XMLElement* e, const std::string& what) const {
    std::string element = "<" + std::string(e->Name());
    if (const char* n = e->Attribute("name")) element += " name='" + std::string(n) + "'";
    throw InputError(source_ + ":" + std::to_string(e->GetLineNum()) + ": " + element + ">: " + what);
  }

  /// Every attribute of `e` is one of `allowed` (or an extension).
  void Attributes(const tinyxml2::XMLElement* e, Names allowed) const {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      if (!OneOf(a->Name(), allowed) && !IsExtension(a->Name())) {
        Fail(e, "unknown attribute '" + std::string(a->Name()) + "'" +
                    (allowed.size() == 0 ? " (it takes none)" : " (the URDF defines " + List(allowed) + ")"));
      }
    }
  }

  /// Every child element of `e` is one of `allowed` (or an extension); those in `once` appear at most
  /// once (urdfdom reads the first and drops the others).
  void Children(const tinyxml2::XMLElement* e, Names allowed, Names once) const {
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (IsExtension(c->Name())) continue;
      if (!OneOf(c->Name(), allowed)) {
        Fail(c, "unknown element inside <" + std::string(e->Name()) + "> (the URDF defines " + List(allowed) +
                    ")");
      }
      if (OneOf(c->Name(), once) && c->NextSiblingElement(c->Name())) {
        Fail(c->NextSiblingElement(c->Name()),
             "a second <" + std::string(c->Name()) + "> inside <" + e->Name() + ">; urdfdom would drop it");
      }
    }
  }

  void Origin(const tinyxml2::XMLElement* parent) const {
    if (const tinyxml2::XMLElement* o = parent->FirstChildElement("origin")) {
      Attributes(o, {"xyz", "rpy"});
      Children(o, {}, {});
    }
  }

  void Shape(const tinyxml2::XMLElement* holder) const {
    Attributes(holder, {"name"});
    Origin(holder);
    const tinyxml2::XMLElement* geometry = holder->FirstChildElement("geometry");
    if (!geometry) Fail(holder, "no <geometry>");
    Attributes(geometry, {});
    int shapes = 0;
    for (const tinyxml2::XMLElement* s = geometry->FirstChildElement(); s; s = s->NextSiblingElement()) {
      if (IsExtension(s->Name())) continue;
      ++shapes;
      const std::string_view type = s->Name();
      if (type == "box") {
        Attributes(s, {"size"});
      } else if (type == "cylinder") {
        Attributes(s, {"radius", "length"});
      } else if (type == "sphere") {
        Attributes(s, {"radius"});
      } else if (type == "mesh") {
        Attributes(s, {"filename", "scale"});
      } else {
        Fail(s, "unknown geometry (the URDF defines box, cylinder, sphere, mesh)");
      }
      Children(s, {}, {});
    }
    if (shapes != 1) {
      Fail(geometry, "holds " + std::to_string(shapes) + " shapes; it must hold exactly one");
    }
  }

  void Link(const tinyxml2::XMLElement* link, UrdfShapeCounts* counts) const {
    Attributes(link, {"name"});
    Children(link, {"inertial", "visual", "collision"}, {"inertial"});
    const char* name = link->Attribute("name");
    const std::string key = name ? name : "";
    int& collisions = counts->collisions[key];
    int& visuals = counts->visuals[key];
    for (const tinyxml2::XMLElement* c = link->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string_view kind = c->Name();
      if (kind == "collision") {
        Children(c, {"origin", "geometry"}, {"origin", "geometry"});
        Shape(c);
        ++collisions;
      } else if (kind == "visual") {
        Children(c, {"origin", "geometry", "material"}, {"origin", "geometry", "material"});
        Shape(c);
        ++visuals;
      }
    }
  }

  void Joint(const tinyxml2::XMLElement* joint) const {
    Attributes(joint, {"name", "type"});
    Children(joint,
             {"origin", "parent", "child", "axis", "limit", "dynamics", "mimic", "calibration",
              "safety_controller"},
             {"origin", "parent", "child", "axis", "limit", "dynamics", "mimic", "calibration",
              "safety_controller"});
    Origin(joint);
    for (const char* end : {"parent", "child"}) {
      if (const tinyxml2::XMLElement* e = joint->FirstChildElement(end)) Attributes(e, {"link"});
    }
    if (const tinyxml2::XMLElement* axis = joint->FirstChildElement("axis")) Attributes(axis, {"xyz"});
    if (const tinyxml2::XMLElement* limit = joint->FirstChildElement("limit")) {
      Attributes(limit, {"lower", "upper", "effort", "velocity"});
    }
  }

  std::string source_;
};

}  // namespace

UrdfShapeCounts CheckUrdfSchema(std::string_view xml, const std::string& source) {
  const std::string text = BlankProcessingInstructions(xml);
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    // urdfdom's TinyXML reads some text that is not XML (an end tag that closes another element).
    const int line = doc.ErrorLineNum();
    throw InputError(source + (line > 0 ? ":" + std::to_string(line) : std::string()) +
                     ": not well-formed XML: " + OneLine(doc.ErrorStr()));
  }
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (!robot || std::string_view(robot->Name()) != "robot") return {};
  return SchemaCheck(source).Check(robot);
}

}  // namespace swz
