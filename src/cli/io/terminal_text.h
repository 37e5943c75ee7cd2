// SPDX-License-Identifier: BSD-3-Clause
// Text from files (robot, link and joint names, paths) on its way to a terminal.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace swz::cli {

/// `text` with each control character (bytes 0x00-0x1F and 0x7F: NUL, ESC, CR, LF, ...) written as
/// \xNN, so that a name read from a file cannot recolour the terminal, move its cursor, or cut or split
/// a one-line message. Other bytes (UTF-8 included) pass unchanged.
inline std::string TerminalText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7F) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", byte);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace swz::cli
