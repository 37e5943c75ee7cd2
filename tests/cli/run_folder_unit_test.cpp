// SPDX-License-Identifier: BSD-3-Clause
// The summary's numbers (src/cli/io/run_folder.h): rounded to 12 significant digits they print short,
// a proven radius rounded down never exceeds the value it stands for, and integers and text stay as they
// are; RunFilesIn never lists a path outside its folder.
#include "cli/io/run_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

namespace swz::cli {
namespace {

/// The significant digits of a number as JSON text: its mantissa's, less leading and trailing zeros.
int SignificantDigits(const std::string& number) {
  std::string digits;
  for (const char c : number.substr(0, number.find_first_of("eE"))) {
    if (c >= '0' && c <= '9') digits += c;
  }
  const size_t first = digits.find_first_not_of('0'), last = digits.find_last_not_of('0');
  return first == std::string::npos ? 0 : static_cast<int>(last - first + 1);
}

TEST(RunFolder, RoundedDecimalPrintsShort) {
  EXPECT_EQ(nlohmann::json(RoundedDecimal(0.5499999999999999)).dump(), "0.55");
  EXPECT_EQ(nlohmann::json(RoundedDecimal(120.00000000000001)).dump(), "120.0");
  EXPECT_EQ(nlohmann::json(RoundedDecimal(0.20000000000000007)).dump(), "0.2");
  EXPECT_EQ(RoundedDecimal(1e-9), 1e-9);
  EXPECT_EQ(RoundedDecimal(0.0), 0.0);
  EXPECT_TRUE(std::isnan(RoundedDecimal(NAN)));
}

TEST(RunFolder, RoundedDownNeverAbove) {
  std::mt19937_64 random(36);
  std::uniform_real_distribution<double> exponent(-6, 3), mantissa(1, 10);
  for (int k = 0; k < 100000; ++k) {
    const double x = mantissa(random) * std::pow(10.0, exponent(random));
    const double y = RoundedDown(x);
    ASSERT_LE(y, x) << x;
    ASSERT_GE(y, x * (1 - 2e-11)) << x;  // one unit of the 12th digit at most
    ASSERT_LE(SignificantDigits(DumpShortest(nlohmann::json(y))), 12) << x;
  }
  EXPECT_EQ(RoundedDown(18.896768563681945), 18.8967685636);
  EXPECT_EQ(RoundedDown(5.0), 5.0);
}

TEST(RunFolder, DumpShortestRewritesFloatsOnly) {
  const nlohmann::json j = {{"x", 2.3161919090699998e-06},
                            {"one", 1.0},
                            {"big", 1e300},
                            {"n", -7},
                            {"s", "2.3161919090699998e-06 \"1.50\""},
                            {"list", {-0.5, 0.1}}};
  EXPECT_EQ(DumpShortest(j),
            j.dump(2).replace(j.dump(2).rfind("2.3161919090699998e-06"), 22, "2.31619190907e-06"));
  EXPECT_EQ(nlohmann::json::parse(DumpShortest(j)), j);
  EXPECT_EQ(DumpShortest(nlohmann::json::array({5e-4, 120.0, 1e-9, 0.55, 1e15, -2.5e-6, 0.0})),
            "[\n  0.0005,\n  120.0,\n  1e-09,\n  0.55,\n  1000000000000000.0,\n  -2.5e-06,\n  0.0\n]");
}

TEST(RunFolder, RoundNumbersTouchesFloatsOnly) {
  nlohmann::json j = {{"a", 0.5499999999999999},
                      {"n", 12345678901234567LL},
                      {"noise", 1.19e-14},
                      {"text", "0.5499999999999999"},
                      {"list", {0.20000000000000007, 3}}};
  RoundNumbers(&j);
  EXPECT_EQ(j.dump(),
            R"({"a":0.55,"list":[0.2,3],"n":12345678901234567,"noise":0.0,"text":"0.5499999999999999"})");
}

TEST(RunFolder, RunFilesStayInTheFolder) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("swz_run_folder_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json")
      << R"({"files": ["summary.json", "slices.csv", "../outside.txt", "/etc/hostname", "..", "", 7]})";
  EXPECT_EQ(RunFilesIn(dir.string(), "summary.json", {}),
            (std::vector<std::string>{"summary.json", "slices.csv"}));
  // Without a list (an older summary): the legacy names that exist.
  std::ofstream(dir / "summary.json", std::ios::trunc) << R"({"table": "x"})";
  std::ofstream(dir / "slices.csv") << "z_m\n";
  EXPECT_EQ(RunFilesIn(dir.string(), "summary.json", {"slices.csv", "cross_check_disagreements.csv"}),
            (std::vector<std::string>{"slices.csv"}));
  EXPECT_EQ(RemoveFiles(dir.string(), {"slices.csv", "summary.json"}, {"summary.json"}),
            (std::vector<std::string>{(dir / "slices.csv").string()}));
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  EXPECT_TRUE(RunFilesIn((dir / "nowhere").string(), "summary.json", {"slices.csv"}).empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swz::cli
