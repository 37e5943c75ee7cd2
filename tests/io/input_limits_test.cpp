// SPDX-License-Identifier: BSD-3-Clause
// Input limits (src/io/input_limits.h): files at each limit pass, one step beyond is refused in one line
// naming the file and line, before any parser sees them; and the shipped robot, nested to the limit,
// still loads (the limits do not refuse real files).
#include "io/input_limits.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "input_error_matchers.h"
#include "swz/error.h"
#include "swz/srdf_loader.h"
#include "swz/urdf_loader.h"

namespace swz {
namespace {

std::string Nested(const std::string& open, const std::string& close, int depth) {
  std::string text;
  for (int k = 0; k < depth; ++k) text += open;
  for (int k = 0; k < depth; ++k) text += close;
  return text;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string What(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

constexpr TextLimits kSmall{"test", 1000, 4, 6};

TEST(InputLimits, XmlAtTheDepthLimitPassesOneBeyondIsRefused) {
  EXPECT_NO_THROW(CheckXmlLimits(Nested("<a>", "</a>", 4), "f.xml", kSmall));
  const std::string what = What([] { CheckXmlLimits("<r>\n" + Nested("<a>", "</a>", 4), "f.xml", kSmall); });
  EXPECT_NE(what.find("f.xml:2: XML elements nested deeper than 4 levels"), std::string::npos) << what;
  // Siblings, self-closing elements, and closed elements do not add depth.
  EXPECT_NO_THROW(CheckXmlLimits("<r><a><b/><b/></a><a><b></b></a></r>", "f.xml", kSmall));
  // Tags inside comments, CDATA, processing instructions, the DOCTYPE and attribute values do not count.
  EXPECT_NO_THROW(
      CheckXmlLimits("<?xml version=\"1.0\"?><!DOCTYPE r [<!ELEMENT r ANY>]><r><!-- <a><a><a><a><a> -->"
                     "<![CDATA[<a><a><a><a><a>]]><a x=\"<a>\" y='>'><b></b></a></r>",
                     "f.xml", kSmall));
}

TEST(InputLimits, XmlElementCountAndSize) {
  EXPECT_NO_THROW(CheckXmlLimits("<r><a/><a/><a/><a/><a/></r>", "f.xml", kSmall));  // 6 elements
  EXPECT_NE(What([] {
              CheckXmlLimits("<r><a/><a/><a/><a/><a/><a/></r>", "f.xml", kSmall);
            }).find("f.xml:1: more than 6 elements"),
            std::string::npos);
  EXPECT_NO_THROW(CheckXmlLimits("<r>" + std::string(993, ' ') + "</r>", "f.xml", kSmall));  // 1000 bytes
  EXPECT_NE(What([] {
              CheckXmlLimits("<r>" + std::string(994, ' ') + "</r>", "f.xml", kSmall);
            }).find("f.xml: 0.0 MiB, above the 0.0 MiB limit for a test file"),
            std::string::npos);
  // Unterminated or broken text is the parser's to report, not a crash or a refusal here.
  EXPECT_NO_THROW(CheckXmlLimits("<r><a", "f.xml", kSmall));
  EXPECT_NO_THROW(CheckXmlLimits("<!-- never closed <a><a><a><a><a>", "f.xml", kSmall));
  EXPECT_NO_THROW(CheckXmlLimits("</a></a></a><r></r>", "f.xml", kSmall));
}

TEST(InputLimits, JsonAtTheDepthLimitPassesOneBeyondIsRefused) {
  EXPECT_NO_THROW(CheckJsonLimits(Nested("[", "]", 4), "f.json", kSmall));
  EXPECT_NO_THROW(CheckJsonLimits("{\"a\": [{\"b\": []}], \"c\": \"[[[[[[\"}", "f.json", kSmall));
  EXPECT_NO_THROW(CheckJsonLimits("[\"\\\"[[[[[[\"]", "f.json", kSmall));  // an escaped quote in a string
  const std::string what =
      What([] { CheckJsonLimits("{\n\"a\":" + Nested("[", "]", 4) + "}", "f.json", kSmall); });
  EXPECT_NE(what.find("f.json:2: JSON arrays and objects nested deeper than 4 levels"), std::string::npos)
      << what;
  // One line (a state or journal line): the caller's "file:line" names it.
  EXPECT_NE(What([] {
              CheckJsonLimits(Nested("[", "]", 5), "state.jsonl:7", kSmall);
            }).find("state.jsonl:7: JSON arrays"),
            std::string::npos);
}

TEST(InputLimits, TheIssuesFileNested50000DeepIsRefusedBeforeTinyXmlRecurses) {
  const std::string deep = "<robot name=\"r\">" + Nested("<a>", "</a>", 50000) + "</robot>";
  EXPECT_TRUE(test::ThrowsInputError([&] { LoadRobotModelFromString(deep, "deep.urdf", "."); },
                                     "deep.urdf: XML elements nested deeper than 64 levels"));
}

TEST(InputLimits, TheShippedRobotNestedToTheLimitStillLoads) {
  const std::string urdf = ReadText(std::string(SWZ_SOURCE_DIR) + "/robots/3rrs_iztech.urdf");
  // The deepest element of the shipped URDF is at level 5 (robot/link/collision/geometry/box); an
  // extension element (a prefixed name: an unknown one is refused) nested below a link to level 64 is
  // allowed, to 65 refused.
  const size_t at = urdf.find("</link>");
  ASSERT_NE(at, std::string::npos);
  const std::string at_limit = std::string(urdf).insert(at, Nested("<x:extra>", "</x:extra>", 62));
  const std::string beyond = std::string(urdf).insert(at, Nested("<x:extra>", "</x:extra>", 63));
  const std::string dir = std::string(SWZ_SOURCE_DIR) + "/robots";
  EXPECT_NO_THROW(LoadRobotModelFromString(at_limit, "at_limit.urdf", dir));
  EXPECT_TRUE(test::ThrowsInputError([&] { LoadRobotModelFromString(beyond, "beyond.urdf", dir); },
                                     "nested deeper than 64 levels"));
  RobotModel model = LoadRobotModelFromString(urdf, "robot.urdf", dir);
  EXPECT_TRUE(test::ThrowsInputError(
      [&] {
        ApplySrdfFromString("<robot name=\"r\">" + Nested("<a>", "</a>", 64) + "</robot>", "deep.srdf",
                            &model);
      },
      "deep.srdf: XML elements nested deeper than 64 levels"));
}

TEST(InputLimits, Utf8IsValidatedBeforeTinyXmlSkipsPastTheEnd) {
  // Fuzz finding: urdfdom's TinyXML read past the end of a text cut inside a 4-byte sequence.
  // (The validator itself: Utf8Text.* in tests/io/utf8_text_test.cpp.)
  const std::string finding =
      "<?xml versizon=0 0&//t>\n  <robot name=\"r\"><link name=\" \xF3\xF3\xF3\xF3\xF3";
  EXPECT_TRUE(
      test::ThrowsInputError([&] { CheckXmlLimits(finding, "f.urdf", kRobotXmlLimits); },
                             R"(^f\.urdf:2: not valid UTF-8 \(byte 55\); a URDF/SRDF file must be UTF-8$)"));
  // COLLADA is not held to it (assimp reads its own way).
  EXPECT_NO_THROW(CheckXmlLimits("<a>\xFF</a>", "m.dae", kColladaLimits));
}

}  // namespace
}  // namespace swz
