// SPDX-License-Identifier: BSD-3-Clause
#include "io/utf8_text.h"

#include <cstdio>

#include "swz/error.h"

namespace swz {

std::size_t FirstInvalidUtf8Byte(std::string_view text) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  std::size_t k = 0;
  while (k < text.size()) {
    const unsigned char lead = byte(k);
    if (lead < 0x80) {
      ++k;
      continue;
    }
    // Sequence length and the range of its second byte (RFC 3629, table 3-7 of the Unicode standard).
    int length = 0;
    unsigned char low = 0x80, high = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      length = 3;
      if (lead == 0xE0) low = 0xA0;   // overlong
      if (lead == 0xED) high = 0x9F;  // surrogates
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      length = 4;
      if (lead == 0xF0) low = 0x90;   // overlong
      if (lead == 0xF4) high = 0x8F;  // above U+10FFFF
    } else {
      return k;
    }
    for (int i = 1; i < length; ++i) {
      const std::size_t at = k + static_cast<std::size_t>(i);
      if (at >= text.size()) return k;
      const unsigned char c = byte(at);
      if (i == 1 ? (c < low || c > high) : (c < 0x80 || c > 0xBF)) return k;
    }
    k += static_cast<std::size_t>(length);
  }
  return std::string_view::npos;
}

void CheckUtf8(std::string_view text, const std::string& what) {
  std::size_t k = FirstInvalidUtf8Byte(text);
  if (k == std::string_view::npos) return;
  const std::size_t first = k;
  // The text as the message shows it: each byte that is not valid UTF-8 as \xHH.
  std::string shown(text.substr(0, k));
  while (k < text.size()) {
    const std::size_t bad = FirstInvalidUtf8Byte(text.substr(k));
    if (bad == std::string_view::npos) {
      shown += text.substr(k);
      break;
    }
    shown += text.substr(k, bad);
    char hex[8];
    std::snprintf(hex, sizeof hex, "\\x%02X",
                  static_cast<unsigned>(static_cast<unsigned char>(text[k + bad])));
    shown += hex;
    k += bad + 1;
  }
  throw InputError(what + " \"" + shown + "\": not valid UTF-8 at byte " + std::to_string(first));
}

}  // namespace swz
