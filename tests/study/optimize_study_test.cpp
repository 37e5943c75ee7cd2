// SPDX-License-Identifier: BSD-3-Clause
// The library's optimisation study (study/optimize_study.h), as swz optimize and swz.optimize run it: a
// study stopped by its cap, its journal's last line then torn (a kill mid-write), resumes to the very
// tables of a study run at once, computing only the designs missing; the best design's figure is the one
// EvaluateDesign gives for its parameters.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include <unistd.h>

#include "study/optimize_study.h"
#include "study/optimizer.h"
#include "swz/design_evaluation.h"
#include "swz/design_variation.h"
#include "swz/robot_loader.h"

namespace swz::study {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class OptimizeStudyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!OptimizerBuilt()) GTEST_SKIP() << "built without pagmo2";
    dir_ = fs::temp_directory_path() / ("swz_optimize_study_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const std::string robots = std::string(SWZ_SOURCE_DIR) + "/robots/";
    std::ofstream(dir_ / "spec.json")
        << R"({"robot": ")" << robots << R"(3rrs_iztech.urdf", "srdf": ")" << robots
        << R"(3rrs_iztech.srdf", "algorithm": "cmaes", "population": 6, "generations": 1, "seed": 3,
              "objectives": [{"name": "cylinder_volume", "goal": "maximize"}],
              "parameters": {"a_m": {"range": [0.45, 0.65]}, "r_m": {"range": [0.65, 0.9]}},
              "resolution": {"z_min_m": 0.2, "z_step_m": 0.1, "angle_step_deg": 4.0}})";
    spec_ = LoadOptimizeSpec((dir_ / "spec.json").string());
    base_ = LoadRobot(spec_.sweep.robot_path, spec_.sweep.srdf_path, {});
    PrepareOptimizeStudy(&spec_, base_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  OptimizeOutcome Run(const std::string& folder, int max_new = 0) {
    StudyRunOptions options;
    options.out_dir = (dir_ / folder).string();
    options.spec_argument = (dir_ / "spec.json").string();
    options.threads = 2;
    options.max_new = max_new;
    return RunOptimizeStudy(spec_, base_, options);
  }

  fs::path dir_;
  OptimizeSpec spec_;
  RobotModel base_;
};

TEST_F(OptimizeStudyTest, ResumedAfterATornJournalLineGivesTheTablesOfOneRun) {
  const OptimizeOutcome whole = Run("whole");
  ASSERT_FALSE(whole.stopped);
  ASSERT_EQ(whole.evaluations.size(), 12u);
  EXPECT_EQ(whole.computed, 12);

  const OptimizeOutcome part = Run("resumed", 5);
  ASSERT_TRUE(part.stopped);
  EXPECT_EQ(part.computed, 5);
  EXPECT_FALSE(fs::exists(dir_ / "resumed" / "evaluations.csv"));
  // The last record torn in the middle, without its newline: dropped on resume, its design recomputed.
  const fs::path journal = dir_ / "resumed" / "journal.jsonl";
  std::string text = ReadText(journal);
  ASSERT_EQ(text.back(), '\n');
  const size_t last = text.rfind('\n', text.size() - 2) + 1;
  text.resize(last + (text.size() - last) / 2);
  std::ofstream(journal, std::ios::binary | std::ios::trunc) << text;

  const OptimizeOutcome rest = Run("resumed");
  ASSERT_FALSE(rest.stopped);
  EXPECT_EQ(rest.designs_before, 4u);
  EXPECT_EQ(rest.computed, 8);
  for (const char* table : {"evaluations.csv", "pareto.csv", "convergence.csv"})
    EXPECT_EQ(ReadText(dir_ / "resumed" / table), ReadText(dir_ / "whole" / table)) << table;
  // design_commands.sh names the same designs (its header the same spec).
  EXPECT_EQ(ReadText(dir_ / "resumed" / "design_commands.sh"),
            ReadText(dir_ / "whole" / "design_commands.sh"));
  EXPECT_EQ(rest.best, whole.best);
}

TEST_F(OptimizeStudyTest, TheBestDesignIsEvaluateDesignsFigure) {
  const OptimizeOutcome outcome = Run("best");
  ASSERT_GE(outcome.best, 0);
  const Evaluation& best = outcome.evaluations[static_cast<size_t>(outcome.best)];
  SweepDesign d;
  d.values = best.values;
  const DesignEvaluation direct =
      EvaluateDesign(base_, ToDesignParameters(spec_.sweep, d), spec_.sweep.design);
  ASSERT_TRUE(direct.valid);
  const ObjectiveValues objectives = EvaluateObjectives(spec_, base_, best.values, direct);
  ASSERT_EQ(objectives.values.size(), 1u);
  EXPECT_EQ(objectives.values[0], best.objectives.values[0]);
  // And no other design of the study beats it.
  for (const Evaluation& e : outcome.evaluations) {
    if (e.objectives.feasible) {
      EXPECT_LE(e.objectives.values[0], best.objectives.values[0]) << e.id;
    }
  }
}

}  // namespace
}  // namespace swz::study
