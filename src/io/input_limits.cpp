// SPDX-License-Identifier: BSD-3-Clause
#include "io/input_limits.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "io/utf8_text.h"
#include "swz/error.h"

namespace swz {
namespace {

std::string MiB(std::uintmax_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MiB", static_cast<double>(bytes) / (1 << 20));
  return text;
}

void CheckSize(std::size_t bytes, const std::string& source, const TextLimits& limits) {
  if (bytes > limits.max_bytes) {
    throw InputError(source + ": " + MiB(bytes) + ", above the " + MiB(limits.max_bytes) + " limit for a " +
                     limits.what + " file (docs/bad_input.md)");
  }
}

/// 1-based line of offset `at`.
std::size_t LineAt(std::string_view text, std::size_t at) {
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

[[noreturn]] void TooDeep(std::string_view text, std::size_t at, const std::string& source,
                          const TextLimits& limits, const char* what) {
  // A one-line text (a state or journal line) is named by its caller's "file:line" already.
  const bool one_line = text.find('\n') == std::string_view::npos;
  throw InputError(source + (one_line ? std::string() : ":" + std::to_string(LineAt(text, at))) + ": " +
                   what + " nested deeper than " + std::to_string(limits.max_depth) +
                   " levels, the limit for a " + limits.what +
                   " file (docs/bad_input.md); refused before parsing");
}

/// The offset just past `end` found from `from`, or npos.
std::size_t Past(std::string_view text, std::size_t from, std::string_view end) {
  const std::size_t at = text.find(end, from);
  return at == std::string_view::npos ? at : at + end.size();
}

/// Whether the text starts as UTF-16 or UTF-32 would: a byte-order mark, or '<' beside a NUL.
bool LooksWide(std::string_view text) {
  const auto starts = [&](std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; };
  return starts("\xFF\xFE") || starts("\xFE\xFF") || starts(std::string_view("<\0", 2)) ||
         starts(std::string_view("\0<", 2)) || starts(std::string_view("\0\0", 2));
}

}  // namespace

void CheckXmlLimits(std::string_view xml, const std::string& source, const TextLimits& limits) {
  CheckSize(xml.size(), source, limits);
  if (LooksWide(xml)) {
    throw InputError(source + ": UTF-16 or UTF-32 text; a " + std::string(limits.what) +
                     " file must be UTF-8 (convert it, e.g. with iconv -f UTF-16 -t UTF-8)");
  }
  if (const std::size_t bad = limits.require_utf8 ? FirstInvalidUtf8Byte(xml) : std::string_view::npos;
      bad != std::string_view::npos) {
    throw InputError(source + ":" + std::to_string(LineAt(xml, bad)) + ": not valid UTF-8 (byte " +
                     std::to_string(bad) + "); a " + limits.what + " file must be UTF-8");
  }
  if (const std::size_t nul = xml.find('\0'); nul != std::string_view::npos) {
    throw InputError(source + ":" + std::to_string(LineAt(xml, nul)) + ": a NUL byte (offset " +
                     std::to_string(nul) + "); a " + limits.what + " file is text");
  }
  int depth = 0;
  std::size_t elements = 0;
  std::size_t i = xml.find('<');
  while (i != std::string_view::npos && i + 1 < xml.size()) {
    const std::string_view rest = xml.substr(i);
    std::size_t next;
    if (rest.rfind("<!--", 0) == 0) {
      next = Past(xml, i + 4, "-->");
    } else if (rest.rfind("<![CDATA[", 0) == 0) {
      next = Past(xml, i + 9, "]]>");
    } else if (rest.rfind("<?", 0) == 0) {
      next = Past(xml, i + 2, "?>");
    } else if (rest.rfind("<!", 0) == 0) {  // DOCTYPE, maybe with an internal subset [...]
      int brackets = 0;
      next = std::string_view::npos;
      for (std::size_t k = i + 2; k < xml.size(); ++k) {
        if (xml[k] == '[' && limits.refuse_internal_subset) {
          throw InputError(source + ":" + std::to_string(LineAt(xml, i)) +
                           ": a DOCTYPE with an internal subset ([...], entity declarations), which the XML "
                           "parser cannot read; remove it (and expand any entities it declares)");
        }
        if (xml[k] == ']') --brackets;
        if (xml[k] == '>' && brackets <= 0) {
          next = k + 1;
          break;
        }
      }
    } else {
      // A tag: find its '>' outside quoted attribute values; each '=' outside them is an attribute.
      char quote = 0;
      std::size_t attributes = 0;
      next = std::string_view::npos;
      for (std::size_t k = i + 1; k < xml.size(); ++k) {
        const char c = xml[k];
        if (quote != 0) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '=') {
          if (++attributes > limits.max_attributes) {
            throw InputError(source + ":" + std::to_string(LineAt(xml, i)) + ": an element with more than " +
                             std::to_string(limits.max_attributes) + " attributes, the limit for a " +
                             limits.what + " file (docs/bad_input.md); refused before parsing");
          }
        } else if (c == '>') {
          next = k + 1;
          break;
        }
      }
      if (xml[i + 1] == '/') {
        depth = std::max(0, depth - 1);
      } else {
        if (++elements > limits.max_elements) {
          throw InputError(source + ":" + std::to_string(LineAt(xml, i)) + ": more than " +
                           std::to_string(limits.max_elements) + " elements, the limit for a " + limits.what +
                           " file (docs/bad_input.md); refused before parsing");
        }
        const bool self_closing = next != std::string_view::npos && next >= 2 && xml[next - 2] == '/';
        if (!self_closing && ++depth > limits.max_depth) TooDeep(xml, i, source, limits, "XML elements");
      }
    }
    if (next == std::string_view::npos) return;  // unterminated: the parser reports it
    i = xml.find('<', next);
  }
}

std::string BlankProcessingInstructions(std::string_view xml) {
  std::string out(xml);
  std::size_t i = out.find('<');
  while (i != std::string::npos) {
    std::size_t next = i + 1;
    if (out.compare(i, 4, "<!--") == 0) {
      next = Past(out, i + 4, "-->");
    } else if (out.compare(i, 9, "<![CDATA[") == 0) {
      next = Past(out, i + 9, "]]>");
    } else if (out.compare(i, 2, "<?") == 0) {
      next = Past(out, i + 2, "?>");
      const bool leading =
          out.compare(i, 6, "<?xml ") == 0 && (i == 0 || (i == 3 && out.compare(0, 3, "\xEF\xBB\xBF") == 0));
      if (!leading) {
        const std::size_t end = next == std::string::npos ? out.size() : next;
        for (std::size_t k = i; k < end; ++k) {
          if (out[k] != '\n') out[k] = ' ';
        }
      }
    }
    if (next == std::string::npos) break;
    i = out.find('<', next);
  }
  return out;
}

void CheckJsonLimits(std::string_view json, const std::string& source, const TextLimits& limits) {
  CheckSize(json.size(), source, limits);
  int depth = 0;
  bool in_string = false;
  for (std::size_t k = 0; k < json.size(); ++k) {
    const char c = json[k];
    if (in_string) {
      if (c == '\\') {
        ++k;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limits.max_depth) TooDeep(json, k, source, limits, "JSON arrays and objects");
    } else if (c == ']' || c == '}') {
      depth = std::max(0, depth - 1);
    }
  }
}

void CheckFileSize(const std::string& path, const TextLimits& limits) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec) CheckSize(static_cast<std::size_t>(std::min<std::uintmax_t>(bytes, SIZE_MAX)), path, limits);
}

}  // namespace swz
