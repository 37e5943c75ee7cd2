// SPDX-License-Identifier: BSD-3-Clause
// Commands that swz prints or stores for people to paste into a POSIX shell.
#pragma once

#include <string>

namespace swz::study {

/// `word` as one shell word: as it is when it holds only [A-Za-z0-9_./+-], else in single quotes (a
/// quote inside as '\''), so that pasting it runs nothing and splits nothing.
std::string ShellQuoted(const std::string& word);

}  // namespace swz::study
