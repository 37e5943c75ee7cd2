// SPDX-License-Identifier: BSD-3-Clause
// Names and paths as UTF-8: every JSON file swz writes (nlohmann-json) holds only valid UTF-8, so bytes
// that are not are refused where they come in (a robot, link or joint name, a mesh file name, a path on
// the command line), before anything is computed or written.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace swz {

/// The offset of the first byte of `text` that does not start or continue a well-formed UTF-8 sequence
/// (overlong forms, surrogates and code points above U+10FFFF are not well-formed), or npos.
std::size_t FirstInvalidUtf8Byte(std::string_view text);

/// Refuses (InputError `WHAT "TEXT": not valid UTF-8 at byte N`, each bad byte of TEXT shown as \xHH, N
/// from 0) text that is not valid UTF-8.
void CheckUtf8(std::string_view text, const std::string& what);

}  // namespace swz
