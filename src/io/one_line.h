// SPDX-License-Identifier: BSD-3-Clause
// A parser's error text made fit for a one-line message (private header of the swz library).
#pragma once

#include <string>

namespace swz {

/// `text` with each line break (CR, LF) turned into a space: TinyXML-2's ErrorStr() can hold them.
inline std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

}  // namespace swz
