// SPDX-License-Identifier: BSD-3-Clause
#include "swz/units.h"

#include <gtest/gtest.h>

#include "swz/angles.h"
#include "swz/error.h"

namespace swz {
namespace {

TEST(Units, LengthsDefaultToMetres) {
  EXPECT_DOUBLE_EQ(ParseLength("1.2", "--z"), 1.2);
  EXPECT_DOUBLE_EQ(ParseLength("1.2m", "--z"), 1.2);
  EXPECT_DOUBLE_EQ(ParseLength("0.5mm", "--z"), 5e-4);
  EXPECT_DOUBLE_EQ(ParseLength("50cm", "--z"), 0.5);
  EXPECT_DOUBLE_EQ(ParseLength("500um", "--z"), 5e-4);
  EXPECT_DOUBLE_EQ(ParseLength("-0.1", "--z"), -0.1);
}

TEST(Units, AnglesDefaultToDegrees) {
  EXPECT_DOUBLE_EQ(ParseAngle("0.125", "--a"), DegToRad(0.125));
  EXPECT_DOUBLE_EQ(ParseAngle("0.125deg", "--a"), DegToRad(0.125));
  EXPECT_DOUBLE_EQ(ParseAngle("0.002rad", "--a"), 0.002);
  EXPECT_DOUBLE_EQ(ParseAngle("2mrad", "--a"), 0.002);
}

TEST(Units, RejectsWhatIsNotAQuantityOfTheRightKind) {
  for (const char* bad : {"", "abc", "1.2deg", "1.2 parsecs", "nan", "inf", "1e999", "mm"}) {
    try {
      ParseLength(bad, "--z-step");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--z-step"), std::string::npos) << e.what();
    }
  }
  for (const char* bad : {"", "x", "1m", "0.1mm", "NaN", "-inf"}) {
    EXPECT_THROW(ParseAngle(bad, "--angle-step"), InputError) << bad;
  }
}

}  // namespace
}  // namespace swz
