// SPDX-License-Identifier: BSD-3-Clause
// The swz subcommands. Each registers its options on the CLI11 app and returns the callback that runs it.
#pragma once

#include <functional>
#include <string>

namespace CLI {
class App;
}

namespace swz::cli {

struct Verbosity;
/// Adds --quiet, --verbose and --progress (cli/io/progress.h) to a long command (run, boundary, sweep).
void AddVerbosityFlags(CLI::App* cmd, Verbosity* verbosity);

/// Default robot, relative to the working directory (the repository root in the README's commands).
inline constexpr const char* kDefaultRobot = "robots/3rrs_iztech.urdf";

/// Exit codes, one meaning each across the commands (README.md, "Exit codes"): 0 done (for `swz pose` and
/// `swz path`: safe, proven), 1 a bug (internal error), 2 bad input or a failed write, 3 `swz sweep`
/// stopped by --max-designs (resumable), 4 a verdict of unsafe (a failing pose was found), 5 a verdict of
/// unproven (no failing pose found, but the proof did not close), 130 / 143 SIGINT / SIGTERM.
inline constexpr int kExitUnsafe = 4;
/// `swz plan`: no proven path was found within the time budget (3, as a stopped sweep: try again with more).
inline constexpr int kExitNoPath = 3;
inline constexpr int kExitUnproven = 5;

/// Registers `swz run`; the returned function runs it and returns the exit code.
std::function<int()> AddRunCommand(CLI::App& app);
/// Registers `swz pose`.
std::function<int()> AddPoseCommand(CLI::App& app);
/// Registers `swz collision-list`.
std::function<int()> AddCollisionListCommand(CLI::App& app);
/// Registers `swz compare`.
std::function<int()> AddCompareCommand(CLI::App& app);
/// Registers `swz path`.
std::function<int()> AddPathCommand(CLI::App& app);
/// Registers `swz pack`.
std::function<int()> AddPackCommand(CLI::App& app);
/// Registers `swz sweep`.
std::function<int()> AddSweepCommand(CLI::App& app);
/// Registers `swz design`.
std::function<int()> AddDesignCommand(CLI::App& app);
/// Registers `swz optimize` (without pagmo2 it says how to get it, exit 2).
std::function<int()> AddOptimizeCommand(CLI::App& app);
/// Registers `swz boundary`.
std::function<int()> AddBoundaryCommand(CLI::App& app);
/// swz margins: the price of safety, each margin over a range (cli/run/cmd_margins.cpp).
std::function<int()> AddMarginsCommand(CLI::App& app);
/// Registers `swz plan`.
std::function<int()> AddPlanCommand(CLI::App& app);

}  // namespace swz::cli
