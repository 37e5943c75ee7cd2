// SPDX-License-Identifier: BSD-3-Clause
// JSON text written value by value, for records written often (a run's state: one line a slice): about
// half the cost of building an nlohmann::json and dumping it. Strings are escaped by nlohmann.
#pragma once

#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

namespace swz::cli {

/// Appends JSON values to a text. The caller opens and closes the objects and arrays and writes each
/// member's key before its value; the commas between members and elements are added here.
/// Precondition: keys need no escaping (ASCII names).
class JsonText {
 public:
  JsonText& BeginObject() { return Open('{'); }
  JsonText& EndObject() { return Close('}'); }
  JsonText& BeginArray() { return Open('['); }
  JsonText& EndArray() { return Close(']'); }
  JsonText& Key(std::string_view key) {
    Separate();
    text_ += '"';
    text_ += key;
    text_ += "\":";
    after_key_ = true;
    return *this;
  }
  /// Its shortest round-trip form, always with a '.' or an exponent, so that it reads back as a double
  /// (-0.0 included); null when not finite (as nlohmann writes it).
  JsonText& Number(double x) {
    Separate();
    if (!std::isfinite(x)) {
      text_ += "null";
      return *this;
    }
    char digits[32];
    const std::to_chars_result end = std::to_chars(digits, digits + sizeof digits, x);
    const std::string_view written(digits, static_cast<size_t>(end.ptr - digits));
    text_ += written;
    if (written.find_first_of(".e") == std::string_view::npos) text_ += ".0";
    return *this;
  }
  JsonText& Integer(long long x) {
    Separate();
    text_ += std::to_string(x);
    return *this;
  }
  JsonText& Unsigned(unsigned long long x) {
    Separate();
    text_ += std::to_string(x);
    return *this;
  }
  JsonText& Bool(bool b) {
    Separate();
    text_ += b ? "true" : "false";
    return *this;
  }
  /// Printable ASCII other than '"' and '\\' as it is; anything else escaped by nlohmann (invalid UTF-8
  /// replaced, as the run's other JSON files have it).
  JsonText& String(const std::string& s) {
    Separate();
    bool plain = true;
    for (const char c : s) plain = plain && c >= 0x20 && c <= 0x7e && c != '"' && c != '\\';
    if (plain) {
      text_ += '"';
      text_ += s;
      text_ += '"';
    } else {
      text_ += nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    }
    return *this;
  }
  /// The text written, moved out.
  std::string Take() { return std::move(text_); }

 private:
  JsonText& Open(char bracket) {
    Separate();
    text_ += bracket;
    return *this;
  }
  JsonText& Close(char bracket) {
    text_ += bracket;
    after_key_ = false;
    return *this;
  }
  /// Before a value or a key: a comma unless it is the first in its object or array, or a key's value.
  void Separate() {
    if (after_key_) {
      after_key_ = false;
    } else if (!text_.empty() && text_.back() != '{' && text_.back() != '[') {
      text_ += ',';
    }
  }

  std::string text_;
  bool after_key_ = false;
};

}  // namespace swz::cli
