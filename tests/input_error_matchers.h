// SPDX-License-Identifier: BSD-3-Clause
// Assertions on user-input errors, shared by the loader tests.
#pragma once

#include <functional>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "swz/error.h"

namespace swz::test {

/// Passes when `load` throws an InputError whose one-line message contains a match of `pattern`.
inline ::testing::AssertionResult ThrowsInputError(const std::function<void()>& load,
                                                   const std::string& pattern) {
  try {
    load();
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.find('\n') != std::string::npos) {
      return ::testing::AssertionFailure() << "message is not one line: \"" << what << "\"";
    }
    if (std::regex_search(what, std::regex(pattern))) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "message \"" << what << "\" does not match /" << pattern << "/";
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-InputError: " << e.what();
  }
  return ::testing::AssertionFailure() << "did not throw";
}

}  // namespace swz::test
