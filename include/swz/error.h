// SPDX-License-Identifier: BSD-3-Clause
// Errors swz raises: InputError for bad user input (files, options); LogicError for a broken precondition
// or invariant inside the library (a bug: SWZ_DEMAND / SWZ_ASSERT, src/common/demand.h).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace swz {

/// Bad user input: a malformed file, an impossible dimension, an unknown option value.
/// what() is one line that names the file, element or option at fault. The CLI exits with code 2.
class InputError : public std::runtime_error {
 public:
  /// A NUL in `message` (a name or path read from a file) is kept as the text `\x00`: what() is a C string,
  /// which would end there.
  explicit InputError(const std::string& message) : std::runtime_error(WithoutNul(message)) {}

 private:
  static std::string WithoutNul(std::string text) {
    for (std::size_t at = text.find('\0'); at != std::string::npos; at = text.find('\0', at)) {
      text.replace(at, 1, "\\x00");
    }
    return text;
  }
};

/// Bad input in an option of the library (RunOptions, SliceSearchOptions): the message names the
/// quantity ("angle step: must be at most 10 deg"), never a command-line flag; a caller that took the
/// value from a flag or a file key names that instead (quantity() tells which value it was).
class OptionValueError : public InputError {
 public:
  OptionValueError(const std::string& quantity, const std::string& problem)
      : InputError(quantity + ": " + problem), quantity_(quantity), problem_(problem) {}
  const std::string& quantity() const { return quantity_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string quantity_, problem_;
};

/// A broken precondition or invariant inside swz (SWZ_DEMAND, SWZ_ASSERT): a bug of swz or of the code
/// calling it, not bad input. what() names the source file, line and the condition. The CLI exits with
/// code 1.
class LogicError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace swz
