// SPDX-License-Identifier: BSD-3-Clause
// Output targets (src/study/output_target.h): a folder is refused, a device or FIFO is written into, a
// link is followed, and a path that names an input is refused however it is spelled (issue 37).
#include "study/output_target.h"

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "study/shell_words.h"
#include "swz/error.h"

namespace swz::cli {

using namespace swz::study;
namespace {

namespace fs = std::filesystem;

class OutputTargets : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("swz_output_target_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string In(const char* name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(OutputTargets, AFolderIsRefusedNamingTheOption) {
  try {
    CheckOutputTarget("--csv", dir_.string());
    FAIL() << "a folder was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--csv: " + dir_.string() + " is a folder, not a file");
  }
}

TEST_F(OutputTargets, FilesAreReplacedFifosAndDevicesWrittenInto) {
  EXPECT_EQ(CheckOutputTarget("--csv", In("new.csv")), OutputKind::kReplace);
  std::ofstream(In("old.csv")) << "x\n";
  EXPECT_EQ(CheckOutputTarget("--csv", In("old.csv")), OutputKind::kReplace);
  ASSERT_EQ(::mkfifo(In("fifo").c_str(), 0600), 0);
  EXPECT_EQ(CheckOutputTarget("--csv", In("fifo")), OutputKind::kWriteInto);
  EXPECT_EQ(CheckOutputTarget("--csv", "/dev/null"), OutputKind::kWriteInto);
  fs::create_symlink("fifo", In("to_fifo"));
  EXPECT_EQ(CheckOutputTarget("--csv", In("to_fifo")), OutputKind::kWriteInto);
}

TEST_F(OutputTargets, LinksAreFollowedToTheFileTheyName) {
  fs::create_directories(dir_ / "sub");
  fs::create_symlink("sub/real.csv", In("link.csv"));  // dangling: names a file not yet there
  EXPECT_EQ(FollowLinks(In("link.csv")), (dir_ / "sub/real.csv").string());
  fs::create_symlink("link.csv", In("link2.csv"));
  EXPECT_EQ(FollowLinks(In("link2.csv")), (dir_ / "sub/real.csv").string());
  EXPECT_EQ(FollowLinks(In("plain.csv")), In("plain.csv"));
  fs::create_symlink("loop_b", In("loop_a"));
  fs::create_symlink("loop_a", In("loop_b"));
  EXPECT_THROW(FollowLinks(In("loop_a")), InputError);
}

TEST_F(OutputTargets, AnInputIsRefusedHoweverItIsSpelled) {
  std::ofstream(In("robot.urdf")) << "<robot/>\n";
  fs::create_symlink("robot.urdf", In("alias.urdf"));
  const std::vector<NamedFile> inputs = {{In("robot.urdf"), "the URDF"}};
  for (const std::string& spelling :
       {In("robot.urdf"), In("alias.urdf"), (dir_ / "." / "robot.urdf").string()}) {
    try {
      RefuseSameFile("--csv", spelling, inputs);
      FAIL() << spelling << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), "--csv: " + spelling + " is the URDF; refusing to overwrite it");
    }
  }
  // A file that does not exist yet is compared by its path.
  EXPECT_TRUE(SameFile(In("summary.json"), (dir_ / "sub" / ".." / "summary.json").string()));
  EXPECT_FALSE(SameFile(In("summary.json"), In("slices.csv")));
  EXPECT_NO_THROW(RefuseSameFile("--csv", In("table.csv"), inputs));
}

TEST(ShellWords, EveryWordPastesAsItself) {
  EXPECT_EQ(ShellQuoted("results/run_1"), "results/run_1");
  EXPECT_EQ(ShellQuoted("r $(touch X)"), "'r $(touch X)'");
  EXPECT_EQ(ShellQuoted("it's"), "'it'\\''s'");
  EXPECT_EQ(ShellQuoted(""), "''");
}

}  // namespace
}  // namespace swz::cli
