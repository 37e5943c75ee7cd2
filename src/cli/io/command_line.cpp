// SPDX-License-Identifier: BSD-3-Clause
#include "cli/io/command_line.h"

#include "study/shell_words.h"
#include "swz/git_revision.h"
#include "swz/version.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

std::string& Stored() {
  static std::string line;
  return line;
}

}  // namespace

void RecordCommandLine(int argc, char** argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) line += (i > 0 ? " " : "") + ShellQuoted(argv[i]);
  Stored() = line;
}

const std::string& CommandLine() {
  return Stored();
}

std::string SwzVersionText() {
  return "swz " SWZ_VERSION_STRING " (git " SWZ_GIT_REVISION ")";
}

}  // namespace swz::cli
