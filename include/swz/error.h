// Errors raised for bad user input (files, options). Internal logic errors use assert.
#pragma once

#include <stdexcept>
#include <string>

namespace swz {

/// Bad user input: a malformed file, an impossible dimension, an unknown option value.
/// what() is one line that names the file, element or option at fault. The CLI exits with code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace swz
