// SPDX-License-Identifier: BSD-3-Clause
// Names and paths that are not UTF-8 are refused where they come in (issue 37, item 15).
#include "io/utf8_text.h"

#include <gtest/gtest.h>

#include <string>

#include "swz/error.h"

namespace swz {
namespace {

TEST(Utf8Text, WellFormedTextPasses) {
  for (const std::string text :
       {"", "robot", "caf\xC3\xA9", "\xE2\x82\xAC", "\xF0\x9F\x98\x80", "\xF4\x8F\xBF\xBF"})
    EXPECT_EQ(FirstInvalidUtf8Byte(text), std::string::npos) << text;
}

TEST(Utf8Text, TheFirstBadByteIsFound) {
  EXPECT_EQ(FirstInvalidUtf8Byte("caf\xE9"), 3u);           // Latin-1
  EXPECT_EQ(FirstInvalidUtf8Byte("a\xC3"), 1u);             // cut short
  EXPECT_EQ(FirstInvalidUtf8Byte("\xC0\xAF"), 0u);          // overlong
  EXPECT_EQ(FirstInvalidUtf8Byte("\xE0\x80\xAF"), 0u);      // overlong
  EXPECT_EQ(FirstInvalidUtf8Byte("ab\xED\xA0\x80"), 2u);    // a surrogate
  EXPECT_EQ(FirstInvalidUtf8Byte("\xF4\x90\x80\x80"), 0u);  // above U+10FFFF
  EXPECT_EQ(FirstInvalidUtf8Byte("\x80"), 0u);              // a continuation alone
  EXPECT_EQ(FirstInvalidUtf8Byte("ok\xC3\xA9\xFF"), 4u);
}

TEST(Utf8Text, TheMessageNamesTheElementShowsTheBytesAndTheOffset) {
  try {
    CheckUtf8("caf\xE9-\xFF", "r.urdf: robot name");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "r.urdf: robot name \"caf\\xE9-\\xFF\": not valid UTF-8 at byte 3");
  }
  EXPECT_NO_THROW(CheckUtf8("caf\xC3\xA9", "name"));
}

}  // namespace
}  // namespace swz
