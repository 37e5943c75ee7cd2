// SPDX-License-Identifier: BSD-3-Clause
// JsonText (src/cli/io/json_text.h) and the signed lines (src/study/checksum.h): what JsonText writes
// parses back to the same values bit for bit, doubles as doubles (-0.0 and the subnormals included);
// strings that need escaping are escaped; and a signed line is verified by the text it carries, however
// its numbers are written, while an edit to that text is refused.
#include "cli/io/json_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/checksum.h"

namespace swz::cli {

using namespace swz::study;
namespace {

using nlohmann::json;

std::uint64_t Bits(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof x);
  return b;
}

TEST(JsonText, DoublesReadBackBitForBitAndAsDoubles) {
  const std::vector<double> values = {0.0,
                                      -0.0,
                                      1.0,
                                      -2.0,
                                      0.1 + 0.2,
                                      1.0 / 3,
                                      1e16,
                                      1e-4,
                                      1e-300,
                                      std::numeric_limits<double>::denorm_min(),
                                      -std::numeric_limits<double>::min(),
                                      std::numeric_limits<double>::max(),
                                      std::nextafter(1.0, 2.0)};
  JsonText t;
  t.BeginArray();
  for (const double x : values) t.Number(x);
  t.EndArray();
  const json back = json::parse(t.Take());
  ASSERT_EQ(back.size(), values.size());
  for (size_t k = 0; k < values.size(); ++k) {
    EXPECT_TRUE(back[k].is_number_float()) << k;  // an integer would lose -0.0's sign
    EXPECT_EQ(Bits(back[k].get<double>()), Bits(values[k])) << k;
  }
  JsonText inf;
  inf.BeginArray().Number(HUGE_VAL).Number(std::nan("")).EndArray();
  EXPECT_EQ(inf.Take(), "[null,null]");
}

TEST(JsonText, ObjectsArraysAndStringsParseBack) {
  const std::vector<std::string> strings = {"",
                                            "base_link#3/leg1_passive_link",
                                            "a \"quoted\" name",
                                            "back\\slash",
                                            "tab\there, newline\n",
                                            std::string("nul\0byte", 8),
                                            "\xC3\xA9t\xC3\xA9 (UTF-8)"};
  JsonText t;
  t.BeginObject();
  t.Key("empty").BeginObject().EndObject();
  t.Key("list").BeginArray();
  for (const std::string& s : strings) t.String(s);
  t.EndArray();
  t.Key("nested").BeginObject().Key("n").Integer(-7).Key("u").Unsigned(1ull << 63).Key("b").Bool(false);
  t.EndObject();
  t.Key("last").Bool(true);
  t.EndObject();
  const json back = json::parse(t.Take());
  EXPECT_TRUE(back.at("empty").is_object() && back.at("empty").empty());
  ASSERT_EQ(back.at("list").size(), strings.size());
  for (size_t k = 0; k < strings.size(); ++k) EXPECT_EQ(back["list"][k].get<std::string>(), strings[k]) << k;
  EXPECT_EQ(back["nested"]["n"].get<long long>(), -7);
  EXPECT_EQ(back["nested"]["u"].get<unsigned long long>(), 1ull << 63);
  EXPECT_FALSE(back["nested"]["b"].get<bool>());
  EXPECT_TRUE(back["last"].get<bool>());
  // Invalid UTF-8 is replaced (as nlohmann dumps it), not written raw.
  JsonText bad;
  bad.String("\xFF");
  json replaced;
  EXPECT_NO_THROW(replaced = json::parse(bad.Take()));
  EXPECT_EQ(replaced.get<std::string>(), "\xEF\xBF\xBD");  // U+FFFD
}

TEST(SignedLine, IsVerifiedByItsOwnTextAndRefusedWhenEdited) {
  const std::string id = "run-identity";
  // Numbers written as nlohmann would not write them: only the text can verify this line.
  const std::string line = SignedLine(R"({"a":1.0e0,"b":[0.10]})", id);
  EXPECT_EQ(line.rfind(R"(,"check":")", std::string::npos), line.size() - 28);  // then 16 digits and "}
  json record = json::parse(line);
  EXPECT_EQ(VerifyAndStripCheck(line, &record, id), LineCheck::kVerified);
  EXPECT_FALSE(record.contains("check"));
  json copied = json::parse(line + "\r");  // a CR that a copy added
  EXPECT_EQ(VerifyAndStripCheck(line + "\r", &copied, id), LineCheck::kVerified);
  // A line signed as before, over the compact JSON, its check among the other members: verified too.
  json old = json::parse(R"({"a":1.0,"z":[0.1]})");
  old["check"] = Fnv1a64Hex(id + "\n" + old.dump());
  const std::string old_line = old.dump();
  ASSERT_LT(old_line.find("check"), old_line.find("\"z\""));
  EXPECT_EQ(VerifyAndStripCheck(old_line, &old, id), LineCheck::kVerified);
  // An edit to the signed text, another identity, a missing check: refused.
  std::string edited = line;
  edited.replace(edited.find("0.10"), 4, "0.11");
  json e = json::parse(edited);
  EXPECT_EQ(VerifyAndStripCheck(edited, &e, id), LineCheck::kMismatch);
  json other = json::parse(line);
  EXPECT_EQ(VerifyAndStripCheck(line, &other, "another run"), LineCheck::kMismatch);
  json none = json::parse(R"({"a":1.0})");
  EXPECT_EQ(VerifyAndStripCheck(R"({"a":1.0})", &none, id), LineCheck::kMissing);
  // An empty object signs as {"check":...}.
  const std::string empty = SignedLine("{}", id);
  json empty_record = json::parse(empty);
  EXPECT_EQ(VerifyAndStripCheck(empty, &empty_record, id), LineCheck::kVerified);
  EXPECT_THROW(SignedLine("[1]", id), std::invalid_argument);
}

}  // namespace
}  // namespace swz::cli
