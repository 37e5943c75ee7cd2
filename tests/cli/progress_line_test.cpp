// SPDX-License-Identifier: BSD-3-Clause
// The progress line (cli/io/progress.h): its text, the time left from the rate of this stage alone, the
// modes --quiet / --progress / a terminal choose, and counters added from many threads.
#include "cli/io/progress.h"

#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace swz::cli {
namespace {

TEST(ProgressText, SaysFractionItemsElapsedAndTimeLeft) {
  EXPECT_EQ(ProgressText("swz run", "slices", "slices", 1240, 2951, 0, 12.0),
            "swz run: slices 42.0 % (1240/2951 slices), 12 s elapsed, 17 s left");
  // Floored: 100.0 % only when every item is done.
  EXPECT_EQ(ProgressText("swz run", "slices", "slices", 2950, 2951, 0, 1.0).substr(0, 22),
            "swz run: slices 99.9 %");
  EXPECT_EQ(ProgressText("swz sweep", "designs", "designs", 8, 8, 0, 252.0),
            "swz sweep: designs 100.0 % (8/8 designs), 4 min 12 s elapsed, 0 s left");
}

TEST(ProgressText, TimeLeftCountsOnlyTheItemsDoneInThisStage) {
  // 100 of 200 were done before (a resumed run): 10 more in 5 s leave 90 at 2 a second.
  EXPECT_EQ(ProgressText("swz run", "slices", "slices", 110, 200, 100, 5.0),
            "swz run: slices 55.0 % (110/200 slices), 5.0 s elapsed, 45 s left");
  EXPECT_EQ(ProgressText("swz run", "slices", "slices", 100, 200, 100, 5.0),
            "swz run: slices 50.0 % (100/200 slices), 5.0 s elapsed, ? left");
}

TEST(ProgressDuration, ReadsAtEveryScale) {
  EXPECT_EQ(ProgressDuration(0.44), "0.4 s");
  EXPECT_EQ(ProgressDuration(65), "65 s");
  EXPECT_EQ(ProgressDuration(245), "4 min 05 s");
  EXPECT_EQ(ProgressDuration(3 * 3600 + 125), "3 h 02 min");
}

TEST(ProgressMode, QuietSilencesProgressOnlyWhereAsked) {
  EXPECT_EQ(ChooseProgressMode({}, true), ProgressMode::kTerminal);
  EXPECT_EQ(ChooseProgressMode({}, false), ProgressMode::kOff);
  Verbosity progress;
  progress.progress = true;
  EXPECT_EQ(ChooseProgressMode(progress, false), ProgressMode::kLines);
  Verbosity quiet;
  quiet.quiet = true;
  EXPECT_EQ(ChooseProgressMode(quiet, true), ProgressMode::kOff);
}

/// A reporter's output, read back.
std::string Read(std::FILE* file) {
  std::rewind(file);
  std::string text;
  for (int c = std::fgetc(file); c != EOF; c = std::fgetc(file)) text += static_cast<char>(c);
  return text;
}

TEST(Progress, CountsFromManyThreadsAndEndsAtTheTotal) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    Progress progress(ProgressMode::kLines, "swz boundary", file);
    progress.Start("slices", 8000, "slices");
    std::vector<std::thread> workers;
    for (int t = 0; t < 8; ++t) {
      workers.emplace_back([&progress]() {
        for (int i = 0; i < 1000; ++i) progress.Add();
      });
    }
    for (std::thread& t : workers) t.join();
    progress.Finish();
    progress.Finish();  // once only
  }
  const std::string text = Read(file);
  std::fclose(file);
  EXPECT_EQ(text.rfind("swz boundary: slices 100.0 % (8000/8000 slices), ", 0), 0u) << text;
  EXPECT_EQ(text.find('\n'), text.size() - 1) << text;  // one line: the stage ended within a second
}

TEST(Progress, OffWritesNothing) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    Progress progress(ProgressMode::kOff, "swz run", file);
    progress.Start("slices", 10, "slices");
    progress.Add(10);
  }
  EXPECT_EQ(Read(file), "");
  std::fclose(file);
}

}  // namespace
}  // namespace swz::cli
