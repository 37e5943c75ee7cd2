// SPDX-License-Identifier: BSD-3-Clause
// The parts of a URDF that decide the robot's geometry, checked against the URDF schema before urdfdom
// reads them. urdfdom passes over much in silence: a misspelt <colision> or `xzy=` is ignored, a second
// <geometry> or <origin> is dropped, and a malformed <collision> empties its link's collision list with
// only a logged error. Each of these would give swz a smaller robot, hence a larger zone, so each is an
// error here, naming the file, line and element.
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace swz {

/// How many <collision> and <visual> elements each link has in the XML, by link name.
struct UrdfShapeCounts {
  std::map<std::string, int> collisions;
  std::map<std::string, int> visuals;
};

/// Refuses (InputError "SOURCE:LINE: <element>: ...") a <link> or <joint> with a child element or
/// attribute that the URDF schema does not define (names with a namespace prefix, such as
/// <drake:...>, are extensions and pass), or with a repeated <origin>, <geometry>, <axis>, <limit>,
/// <parent> or <child>, or a <geometry> that does not hold exactly one shape. Elements outside
/// <link> and <joint> (<gazebo>, <transmission>, <material>, ...) are not checked: swz does not read
/// them. Refuses text that is not well-formed XML, which urdfdom's TinyXML may still read (an end tag
/// that closes another element). Precondition: `xml` passed CheckXmlLimits and urdfdom's parser.
UrdfShapeCounts CheckUrdfSchema(std::string_view xml, const std::string& source);

}  // namespace swz
