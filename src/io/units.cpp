// SPDX-License-Identifier: BSD-3-Clause
#include "swz/units.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "swz/angles.h"
#include "swz/error.h"

namespace swz {
namespace {

struct Unit {
  const char* suffix;
  double factor;
};
constexpr Unit kLengthUnits[] = {{"m", 1.0}, {"cm", 1e-2}, {"mm", 1e-3}, {"um", 1e-6}, {"\xC2\xB5m", 1e-6}};
constexpr Unit kAngleUnits[] = {
    {"deg", DegToRad(1.0)}, {"rad", 1.0}, {"mrad", 1e-3}, {"\xC2\xB0", DegToRad(1.0)}};

/// Splits "12.5mm" into 12.5 and "mm". @throws InputError when no number leads the text.
std::pair<double, std::string> SplitNumber(const std::string& text, const std::string& option,
                                           const char* kind) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  if (end == begin || text.empty()) {
    throw InputError(option + ": '" + text + "' is not a " + kind);
  }
  std::string suffix(end);
  while (!suffix.empty() && suffix.front() == ' ') suffix.erase(suffix.begin());
  // ERANGE is overflow (the value is +-HUGE_VAL: not finite) or underflow (1e-320: a tiny number, kept
  // as strtod rounds it, for the option's own range check to judge).
  if (!std::isfinite(value) || (errno == ERANGE && std::abs(value) == HUGE_VAL)) {
    throw InputError(option + ": '" + text + "' is not a finite " + kind);
  }
  return {value, suffix};
}

template <size_t N>
double Convert(const std::string& text, const std::string& option, const char* kind, const Unit (&units)[N],
               const char* default_unit, const char* expected) {
  const auto [value, suffix] = SplitNumber(text, option, kind);
  if (suffix.empty()) {
    for (const Unit& u : units) {
      if (std::string(u.suffix) == default_unit) return value * u.factor;
    }
  }
  for (const Unit& u : units) {
    if (suffix == u.suffix) return value * u.factor;
  }
  throw InputError(option + ": unknown " + kind + " unit '" + suffix + "' in '" + text + "' (expected " +
                   expected + ")");
}

}  // namespace

double ParseLength(const std::string& text, const std::string& option) {
  return Convert(text, option, "length", kLengthUnits, "m", "m, cm, mm or um");
}

double ParseAngle(const std::string& text, const std::string& option) {
  return Convert(text, option, "angle", kAngleUnits, "deg", "deg, rad or mrad");
}

double ParseDimensionless(const std::string& text, const std::string& option) {
  const auto [value, suffix] = SplitNumber(text, option, "number");
  if (!suffix.empty()) {
    throw InputError(option + ": '" + text + "' has a unit suffix '" + suffix +
                     "' (expected a dimensionless number)");
  }
  return value;
}

}  // namespace swz
