// SPDX-License-Identifier: BSD-3-Clause
// --quiet, --verbose and --progress, the same on every long command.
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/io/progress.h"

namespace swz::cli {

void AddVerbosityFlags(CLI::App* cmd, Verbosity* verbosity) {
  CLI::Option* quiet =
      cmd->add_flag("--quiet,-q", verbosity->quiet,
                    "Print nothing but errors (and the table when it goes to standard output): no summary, "
                    "no progress");
  cmd->add_flag("--verbose,-v", verbosity->verbose,
                "Also print each stage's timing and details (the estimate, the slices, the proofs) on "
                "standard error")
      ->excludes(quiet);
  cmd->add_flag("--progress", verbosity->progress,
                "Show progress (fraction done, elapsed, time left) on standard error even when it is not "
                "a terminal: a line a second [default: only on a terminal]")
      ->excludes(quiet);
}

}  // namespace swz::cli
