// SPDX-License-Identifier: BSD-3-Clause
// The command line swz was started with and its version text, as summary.json records them.
#pragma once

#include <string>

namespace swz::cli {

/// Stores argv (main calls it once, before any command runs).
void RecordCommandLine(int argc, char** argv);
/// The recorded command line, each word as ShellQuoted gives it, so that it can be pasted into a shell;
/// "" before RecordCommandLine.
const std::string& CommandLine();
/// What `swz --version` prints: "swz VERSION (git REVISION)".
std::string SwzVersionText();

}  // namespace swz::cli
