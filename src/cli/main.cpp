// SPDX-License-Identifier: BSD-3-Clause
// swz: safe working zones of 3-RRS parallel manipulators. See README.md.
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/io/command_line.h"
#include "cli/io/terminal_text.h"
#include "io/utf8_text.h"
#include "study/output_files.h"
#include "swz/error.h"
#include "swz/version.h"

namespace {

int Main(int argc, char** argv) {
  CLI::App app{"swz " SWZ_VERSION_STRING
               ": safe working zone (free of loss- and gain-type singularities, link interference and joint "
               "limits) of a 3-RRS parallel "
               "manipulator described in URDF.\nLengths in metres and angles in degrees unless a unit "
               "suffix is given (0.5mm, 1.2m, 0.125deg, 0.002rad)."};
  app.set_version_flag("--version", swz::cli::SwzVersionText());
  swz::cli::RecordCommandLine(argc, argv);
  app.require_subcommand(1);
  const auto run = swz::cli::AddRunCommand(app);
  const auto pose = swz::cli::AddPoseCommand(app);
  const auto collision_list = swz::cli::AddCollisionListCommand(app);
  const auto compare = swz::cli::AddCompareCommand(app);
  const auto path = swz::cli::AddPathCommand(app);
  const auto pack = swz::cli::AddPackCommand(app);
  const auto sweep = swz::cli::AddSweepCommand(app);
  const auto design = swz::cli::AddDesignCommand(app);
  const auto boundary = swz::cli::AddBoundaryCommand(app);
  const auto margins = swz::cli::AddMarginsCommand(app);
  const auto plan = swz::cli::AddPlanCommand(app);
  const auto optimize = swz::cli::AddOptimizeCommand(app);
  // Paths and names given here end up in JSON, which holds only UTF-8: refused before anything is read.
  for (int i = 1; i < argc; ++i) {
    const bool after_option = i > 1 && argv[i - 1][0] == '-' && argv[i][0] != '-';
    try {
      swz::CheckUtf8(argv[i], after_option ? argv[i - 1] : "argument " + std::to_string(i));
    } catch (const swz::InputError& e) {
      std::cerr << "swz: error: " << e.what() << "\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "swz: error: " << swz::cli::TerminalText(e.what()) << " (see swz --help)\n";
    return 2;
  }
  const auto command = [&]() -> int {
    if (app.got_subcommand("run")) return run();
    if (app.got_subcommand("pose")) return pose();
    if (app.got_subcommand("collision-list")) return collision_list();
    if (app.got_subcommand("compare")) return compare();
    if (app.got_subcommand("path")) return path();
    if (app.got_subcommand("pack")) return pack();
    if (app.got_subcommand("design")) return design();
    if (app.got_subcommand("sweep")) return sweep();
    if (app.got_subcommand("optimize")) return optimize();
    if (app.got_subcommand("boundary")) return boundary();
    if (app.got_subcommand("margins")) return margins();
    if (app.got_subcommand("plan")) return plan();
    return 2;
  };
  try {
    const int code = command();
    // What a command printed may still sit in the buffer: a full disk or a closed file is an error too.
    swz::study::CheckStandardOutput();
    return code;
  } catch (const swz::InputError& e) {
    std::cerr << "swz: error: " << swz::cli::TerminalText(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "swz: internal error: " << swz::cli::TerminalText(e.what()) << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Whatever escapes the subcommands' handlers (building the command line, an exception of another type)
  // is still one line and exit code 1, never std::terminate.
  try {
    return Main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "swz: internal error: " << swz::cli::TerminalText(e.what()) << "\n";
  } catch (...) {
    std::cerr << "swz: internal error: unknown exception\n";
  }
  return 1;
}
