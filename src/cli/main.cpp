// SPDX-License-Identifier: BSD-3-Clause
// swz: safe working zones of 3-RRS parallel manipulators. See README.md.
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/io/terminal_text.h"
#include "swz/error.h"
#include "swz/version.h"

namespace {

int Main(int argc, char** argv) {
  CLI::App app{"swz " SWZ_VERSION_STRING
               ": safe working zone (free of loss- and gain-type singularities, link interference and joint "
               "limits) of a 3-RRS parallel "
               "manipulator described in URDF.\nLengths in metres and angles in degrees unless a unit "
               "suffix is given (0.5mm, 1.2m, 0.125deg, 0.002rad)."};
  app.set_version_flag("--version", SWZ_VERSION_STRING);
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
  try {
    if (app.got_subcommand("run")) return run();
    if (app.got_subcommand("pose")) return pose();
    if (app.got_subcommand("collision-list")) return collision_list();
    if (app.got_subcommand("compare")) return compare();
    if (app.got_subcommand("path")) return path();
    if (app.got_subcommand("pack")) return pack();
    if (app.got_subcommand("design")) return design();
    if (app.got_subcommand("sweep")) return sweep();
    if (app.got_subcommand("boundary")) return boundary();
  } catch (const swz::InputError& e) {
    std::cerr << "swz: error: " << swz::cli::TerminalText(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "swz: internal error: " << swz::cli::TerminalText(e.what()) << "\n";
    return 1;
  }
  return 2;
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
